/**
 * Easing as a stream combinator: `ease(x, easing)` feeds `x` the base `b.map(easing)`, so any
 * stream (a curve, a slerp, a whole sequence of pointwise streams) can be eased.
 *
 * Laws: every easing maps 0 to 0 and 1 to 1 (`steps` with `'jump-start'`/`'jump-both'` and
 * the CSS `'start'` jump excepted at 0); `ease(x, t => t)` equals `x`; `inOut` variants are
 * symmetric: `e(1 - t) = 1 - e(t)`.
 *
 * Outside [0, 1] (the input an overshooting easing feeds another), every easing here is defined
 * and finite for every finite input, and meets its value at 0 and at 1 (continuous there):
 * - the named {@link easings} continue along their tangent at the nearer end, as CSS extends
 *   `cubic-bezier()`: `e(t) = e'(0) t` below 0 and `e(t) = 1 + e'(1) (t - 1)` above 1, with the
 *   one-sided derivative of the formula inside; where that tangent is vertical (`circIn` at 1,
 *   `circOut` at 0, `circInOut` at both) the end value is held, as CSS does for a vertical end
 *   tangent. So `easings.quadIn(-1)` is 0 and `easings.quadIn(2)` is 3;
 * - {@link cubicBezierEasing} follows Blink's endpoint-gradient rule (see there);
 * - {@link steps} follows css-easing-1 with the before flag unset (the staircase continues);
 * - results beyond ±`Number.MAX_VALUE` saturate there (Chromium's `ToFinite`).
 *
 * NaN input is a caller's bug (streams refuse NaN base values where they are sampled): every
 * easing here throws a `RangeError` naming itself for it, rather than returning a number made up
 * from NaN. The check is one comparison on the path the value already takes.
 * @module
 */
import { checkFinite, checkFunction, checkInteger, show } from '../errors.js';
import { describeAs } from './described.js';
import { withInPlace } from './easing-in-place.js';
import { KIND_EASE, Node, type Op } from './node.js';
import { easeFill, withFill } from './combinator-fill.js';
import { checkStream, type InfiniteStream, type Stream } from './stream.js';

/**
 * A map from a base value (usually in [0, 1]) to a base value.
 *
 * Every easing the library builds ({@link easings}, {@link steps}, {@link cubicBezierEasing},
 * `cssEasing`, `linearEasing`, `springEasing`) also carries an in-place form (`easingInPlace`),
 * which the per-frame loops (`createTimeline`'s runs and bindings, `@kinema/webgl`'s buffer
 * bindings, the `ease`, keyframe and clip kernels) call instead, with the same values: it passes
 * no number across the call, so those loops allocate nothing whatever V8 inlines. A function of
 * your own works everywhere an easing is taken, but is called as `e(u)`: where V8 does not inline
 * that call (a loop that sees many different easings), each call boxes its number (a 16-byte heap
 * number per call). Where that matters, use a library easing: `cssEasing('cubic-bezier(…)')` or
 * `linearEasing([…])` approximate most custom curves.
 */
export type Easing = (t: number) => number;

/**
 * Remaps the base through `easing` before `x` sees it.
 * @example
 * sample(ease(linear(numberInterp, 0, 1), easings.quadIn), baseWith(2)); // [0, 0.25, 1]
 */
export function ease<A>(x: InfiniteStream<A>, easing: Easing): InfiniteStream<A>;
/** Remaps the base through `easing` before `x` sees it. */
export function ease<A>(x: Stream<A>, easing: Easing): Stream<A>;
export function ease<A>(x: Stream<A>, easing: Easing): Stream<A> {
  checkStream('ease', 'x', x);
  checkFunction('ease', 'easing', easing);
  return withFill(new Node<A>(KIND_EASE, EASE, x.infinite, x, undefined, easing, 0, !!x.point), easeFill(x, easing));
}

/** `ease`'s part of the combinator machinery (`node.ts`): its input sees the eased base. */
const EASE: Op = {
  base: (x, b) => {
    const f = x.fn as (t: number) => number;
    return b.map((t) => f(t));
  },
};

const MAX = Number.MAX_VALUE;
/** Chromium's `ToFinite`: ±Infinity saturates at ±`Number.MAX_VALUE`. */
const toFinite = (v: number): number => (v > MAX ? MAX : v < -MAX ? -MAX : v);
/** The tangent below 0: `g t` (0 when flat, even for t = -Infinity). */
const below = (g: number, t: number): number => (g === 0 ? 0 : toFinite(g * t));
/** The tangent above 1: `1 + g (t - 1)` (1 when flat). */
const above = (g: number, t: number): number => (g === 0 ? 1 : toFinite(1 + g * (t - 1)));

/** The error for a NaN (or non-numeric) input to the easing `name`. */
export function easingInputError(name: string, t: unknown): RangeError {
  return new RangeError(`${name}: input must be a number, got ${show(t)}`);
}

/**
 * `f` on (0, 1), exactly 0 at 0 and 1 at 1 (`1 - cos(π/2)` and friends miss them by an ulp or
 * two), the tangents of slope `g0` below 0 and `g1` above 1 (a non-finite slope holds the end),
 * and a `RangeError` for NaN.
 */
const extended = (name: string, f: Easing, g0: number, g1: number): Easing => {
  const s0 = Number.isFinite(g0) ? g0 : 0;
  const s1 = Number.isFinite(g1) ? g1 : 0;
  return (t) => {
    if (t > 0 && t < 1) return f(t);
    if (t <= 0) return t === 0 ? 0 : below(s0, t);
    if (t >= 1) return t === 1 ? 1 : above(s1, t);
    throw easingInputError(name, t);
  };
};

/**
 * The in/out/inOut variants of the in-form `f` (family `fam` of {@link penner}), whose one-sided
 * slopes are `d0` at 0 and `d1` at 1, each with its in-place form.
 */
const inOf = (name: string, fam: number, f: Easing, d0: number, d1: number): { in: Easing; out: Easing; inOut: Easing } => ({
  in: pennerOf(`easings.${name}In`, fam, IN, extended(`easings.${name}In`, f, d0, d1), d0, d1),
  out: pennerOf(`easings.${name}Out`, fam, OUT, extended(`easings.${name}Out`, (t) => 1 - f(1 - t), d1, d0), d1, d0),
  inOut: pennerOf(`easings.${name}InOut`, fam, IN_OUT, extended(`easings.${name}InOut`, (t) => (t < 0.5 ? f(2 * t) / 2 : 1 - f(2 - 2 * t) / 2), d0, d0), d0, d0),
});

// Variants and families of the in-place Penner easings (small integers: no boxing across a call).
const IN = 0, OUT = 1, IN_OUT = 2;
const QUAD = 0, CUBIC = 1, QUART = 2, QUINT = 3, SINE = 4, EXPO = 5, CIRC = 6, BACK = 7, ELASTIC = 8, BOUNCE = 9;

/** Registers the in-place form of the Penner easing `e` (variant `variant` of family `fam`, end slopes `g0`, `g1`). */
function pennerOf(name: string, fam: number, variant: number, e: Easing, g0: number, g1: number): Easing {
  const K = Float64Array.of(Number.isFinite(g0) ? g0 : 0, Number.isFinite(g1) ? g1 : 0);
  return withInPlace(e, (U, n) => penner(U, n, K, fam, variant, name));
}

/**
 * The in-place form of every Penner easing: `U[0 .. n - 1]` through variant `variant` of family
 * `fam`, with end slopes `K[0]` (below 0) and `K[1]` (above 1). The same operations in the same
 * order as the plain easings (`extended` over `inOf`'s variants of the in-forms, `bounceOut`),
 * written out in one body so no double crosses a call (tested `Object.is`-equal to them).
 */
function penner(U: Float64Array, n: number, K: Float64Array, fam: number, variant: number, name: string): void {
  const s0 = K[0] as number, s1 = K[1] as number;
  for (let i = 0; i < n; i++) {
    const t = U[i] as number;
    if (t > 0 && t < 1) {
      // The in-form's argument x and its value y = f(x).
      const x = variant === IN ? t : variant === OUT ? 1 - t : t < 0.5 ? 2 * t : 2 - 2 * t;
      let y: number;
      switch (fam) {
        case QUAD: y = x * x; break;
        case CUBIC: y = x * x * x; break;
        case QUART: y = x * x * x * x; break;
        case QUINT: y = x * x * x * x * x; break;
        case SINE: y = 1 - Math.cos((x * Math.PI) / 2); break;
        case EXPO: y = x === 0 ? 0 : 2 ** (10 * x - 10); break;
        case CIRC: y = 1 - Math.sqrt(1 - x * x); break;
        case BACK: y = C3 * x * x * x - C1 * x * x; break;
        case ELASTIC: y = x === 0 ? 0 : x === 1 ? 1 : -(2 ** (10 * x - 10)) * Math.sin((x * 10 - 10.75) * W); break;
        default: {
          // BOUNCE: 1 - bounceOut(1 - x).
          let b = 1 - x;
          let o: number;
          if (b < 1 / 2.75) o = 7.5625 * b * b;
          else if (b < 2 / 2.75) o = 7.5625 * (b -= 1.5 / 2.75) * b + 0.75;
          else if (b < 2.5 / 2.75) o = 7.5625 * (b -= 2.25 / 2.75) * b + 0.9375;
          else o = 7.5625 * (b -= 2.625 / 2.75) * b + 0.984375;
          y = 1 - o;
        }
      }
      U[i] = variant === IN ? y : variant === OUT ? 1 - y : t < 0.5 ? y / 2 : 1 - y / 2;
    } else if (t <= 0) {
      if (t === 0 || s0 === 0) U[i] = 0;
      else {
        const v = s0 * t;
        U[i] = v > MAX ? MAX : v < -MAX ? -MAX : v;
      }
    } else if (t >= 1) {
      if (t === 1 || s1 === 0) U[i] = 1;
      else {
        const v = 1 + s1 * (t - 1);
        U[i] = v > MAX ? MAX : v < -MAX ? -MAX : v;
      }
    } else throw easingInputError(name, t);
  }
}

const C1 = 1.70158;
const C3 = C1 + 1;
const bounceOut: Easing = (t) => {
  const n1 = 7.5625;
  const d1 = 2.75;
  if (t < 1 / d1) return n1 * t * t;
  if (t < 2 / d1) return n1 * (t -= 1.5 / d1) * t + 0.75;
  if (t < 2.5 / d1) return n1 * (t -= 2.25 / d1) * t + 0.9375;
  return n1 * (t -= 2.625 / d1) * t + 0.984375;
};

const W = (2 * Math.PI) / 3;
/** The slope of Penner's elastic in-form `-2^(10t-10) sin((10t - 10.75) W)` at `t`. */
const elasticSlope = (t: number): number => {
  const a = (10 * t - 10.75) * W;
  return -(2 ** (10 * t - 10)) * (10 * Math.LN2 * Math.sin(a) + 10 * W * Math.cos(a));
};
/** bounceOut's slope at 1 (its last parabola), = the in-form's slope at 0. */
const BOUNCE_SLOPE = 2 * 7.5625 * (1 - 2.625 / 2.75);

const quad = /* @__PURE__ */ inOf('quad', QUAD, (t) => t * t, 0, 2);
const cubic = /* @__PURE__ */ inOf('cubic', CUBIC, (t) => t * t * t, 0, 3);
const quart = /* @__PURE__ */ inOf('quart', QUART, (t) => t * t * t * t, 0, 4);
const quint = /* @__PURE__ */ inOf('quint', QUINT, (t) => t * t * t * t * t, 0, 5);
const sine = /* @__PURE__ */ inOf('sine', SINE, (t) => 1 - Math.cos((t * Math.PI) / 2), 0, Math.PI / 2);
const expo = /* @__PURE__ */ inOf('expo', EXPO, (t) => (t === 0 ? 0 : 2 ** (10 * t - 10)), 10 * Math.LN2 * 2 ** -10, 10 * Math.LN2);
// circ's tangent at 1 is vertical: the end value is held beyond it.
const circ = /* @__PURE__ */ inOf('circ', CIRC, (t) => 1 - Math.sqrt(1 - t * t), 0, Infinity);
const back = /* @__PURE__ */ inOf('back', BACK, (t) => C3 * t * t * t - C1 * t * t, 0, 3 * C3 - 2 * C1);
const elastic = /* @__PURE__ */ inOf(
  'elastic',
  ELASTIC,
  (t) => (t === 0 ? 0 : t === 1 ? 1 : -(2 ** (10 * t - 10)) * Math.sin((t * 10 - 10.75) * W)),
  /* @__PURE__ */ elasticSlope(0),
  /* @__PURE__ */ elasticSlope(1),
);
const bounce = /* @__PURE__ */ inOf('bounce', BOUNCE, (t) => 1 - bounceOut(1 - t), BOUNCE_SLOPE, 0);

/**
 * The usual easing set (Penner's, as in CSS and every tweening library), each in/out/inOut.
 * Outside [0, 1] each continues along its end tangent (held where that is vertical), see the
 * module header; NaN throws a `RangeError`.
 * @example
 * easings.cubicOut(0.5); // 0.875
 * easings.quadIn(2); // 3
 * easings.circIn(1.5); // 1
 */
export const easings = {
  linear: /* @__PURE__ */ withInPlace(
    ((t: number) => {
      if (t === t) return t;
      throw easingInputError('easings.linear', t);
    }) as Easing,
    (U, n) => {
      for (let i = 0; i < n; i++) if (!((U[i] as number) === (U[i] as number))) throw easingInputError('easings.linear', U[i]);
    },
  ),
  quadIn: quad.in, quadOut: quad.out, quadInOut: quad.inOut,
  cubicIn: cubic.in, cubicOut: cubic.out, cubicInOut: cubic.inOut,
  quartIn: quart.in, quartOut: quart.out, quartInOut: quart.inOut,
  quintIn: quint.in, quintOut: quint.out, quintInOut: quint.inOut,
  sineIn: sine.in, sineOut: sine.out, sineInOut: sine.inOut,
  expoIn: expo.in, expoOut: expo.out, expoInOut: expo.inOut,
  circIn: circ.in, circOut: circ.out, circInOut: circ.inOut,
  backIn: back.in, backOut: back.out, backInOut: back.inOut,
  elasticIn: elastic.in, elasticOut: elastic.out, elasticInOut: elastic.inOut,
  bounceIn: bounce.in, bounceOut: bounce.out, bounceInOut: bounce.inOut,
} as const satisfies Record<string, Easing>;

/** The name of an easing in {@link easings}. */
export type EasingName = keyof typeof easings;

/** Where `steps` jumps, as CSS `steps(n, <jump>)`. */
export type StepPosition = 'jump-start' | 'jump-end' | 'jump-none' | 'jump-both' | 'start' | 'end';

/**
 * CSS `steps(n, position)`: a staircase of `n` steps (default `'jump-end'`).
 *
 * Outside [0, 1] it is css-easing-1's step algorithm with the before flag unset (what Blink
 * computes for a keyframe easing fed an overshooting effect easing in the active phase): the
 * staircase goes on, `floor(t n)` (+ 1 for a start jump) over the number of jumps, not clamped
 * below 0 for t < 0 nor above the last jump for t > 1. NaN throws a `RangeError`.
 * @example
 * [0, 0.3, 0.6, 1].map(steps(2)); // [0, 0, 0.5, 1]
 * [-0.5, 1.5].map(steps(2)); // [-0.5, 1.5]
 */
export function steps(n: number, position: StepPosition = 'jump-end'): Easing {
  const pos = position === 'start' ? 'jump-start' : position === 'end' ? 'jump-end' : position;
  if (!['jump-start', 'jump-end', 'jump-none', 'jump-both'].includes(pos)) {
    throw new RangeError(`steps: position must be jump-start, jump-end, jump-none, jump-both, start or end, got ${show(position)}`);
  }
  checkInteger('steps', 'n', n, pos === 'jump-none' ? 2 : 1);
  const jumps = pos === 'jump-both' ? n + 1 : pos === 'jump-none' ? n - 1 : n;
  const startJump = pos === 'jump-start' || pos === 'jump-both';
  const name = `steps(${n}, ${position})`;
  const e = (t: number): number => {
    if (!(t === t)) throw easingInputError(name, t);
    let step = Math.floor(t * n);
    if (startJump) step += 1;
    if (t >= 0 && step < 0) step = 0;
    if (t <= 1 && step > jumps) step = jumps;
    return toFinite(step / jumps);
  };
  // The in-place form: the same steps, written out (see `easing-in-place.ts`).
  const a = (U: Float64Array, m: number): void => {
    for (let i = 0; i < m; i++) {
      const t = U[i] as number;
      if (!(t === t)) throw easingInputError(name, t);
      let step = Math.floor(t * n);
      if (startJump) step += 1;
      if (t >= 0 && step < 0) step = 0;
      if (t <= 1 && step > jumps) step = jumps;
      const v = step / jumps;
      U[i] = v > MAX ? MAX : v < -MAX ? -MAX : v;
    }
  };
  return describeAs(withInPlace(e, a), () => ({ kind: name }));
}

/**
 * CSS `cubic-bezier(x1, y1, x2, y2)`: the timing curve through (0, 0), (x1, y1), (x2, y2),
 * (1, 1), solved for x by Newton's method with a bisection fallback (error below 1e-7).
 * `x1` and `x2` must lie in [0, 1], as CSS requires.
 *
 * Outside [0, 1] the curve continues along a straight line through its end point, with Blink's
 * end gradients (`ui/gfx/geometry/cubic_bezier.cc`, which Gecko, WebKit and the css-easing
 * web-platform-tests agree with):
 * - below 0: `y1 / x1` if `x1 > 0`; else `y2 / x2` if `y1 = 0` and `x2 > 0`; else 1 if
 *   `y1 = y2 = 0` (`cubic-bezier(0, 0, 0, 0)` is linear); else 0 (a vertical tangent is held flat);
 * - above 1: `(y2 - 1) / (x2 - 1)` if `x2 < 1`; else `(y1 - 1) / (x1 - 1)` if `y2 = 1` and
 *   `x1 < 1`; else 1 if `y1 = y2 = 1`; else 0.
 *
 * So `cubic-bezier(0, 1.5, 1, 1.5)` holds 0 below 0 and 1 above 1. Huge finite control points
 * (up to `Number.MAX_VALUE`) give finite values: the curve's y is evaluated in a form that
 * cannot overflow (Blink instead saturates its polynomial coefficients, so beyond about 1e307
 * it differs), and an extension beyond ±`Number.MAX_VALUE` saturates there, as in Blink. NaN
 * input throws a `RangeError`.
 * @example
 * cubicBezierEasing(0.25, 0.1, 0.25, 1)(0.5); // ≈ 0.8024 (CSS `ease`)
 * cubicBezierEasing(0, 1.5, 1, 1.5)(2); // 1
 * cubicBezierEasing(0, 0, 0, 0)(-1); // -1
 */
export function cubicBezierEasing(x1: number, y1: number, x2: number, y2: number): Easing {
  checkFinite('cubicBezierEasing', 'x1', x1);
  checkFinite('cubicBezierEasing', 'y1', y1);
  checkFinite('cubicBezierEasing', 'x2', x2);
  checkFinite('cubicBezierEasing', 'y2', y2);
  if (x1 < 0 || x1 > 1) throw new RangeError(`cubicBezierEasing: x1 must be in [0, 1], got ${show(x1)}`);
  if (x2 < 0 || x2 > 1) throw new RangeError(`cubicBezierEasing: x2 must be in [0, 1], got ${show(x2)}`);
  const name = `cubicBezierEasing(${show(x1)}, ${show(y1)}, ${show(x2)}, ${show(y2)})`;
  // Blink's InitGradients, branch for branch.
  const g0 = x1 > 0 ? y1 / x1 : y1 === 0 && x2 > 0 ? y2 / x2 : y1 === 0 && y2 === 0 ? 1 : 0;
  const g1 = x2 < 1 ? (y2 - 1) / (x2 - 1) : y2 === 1 && x1 < 1 ? (y1 - 1) / (x1 - 1) : y2 === 1 && y1 === 1 ? 1 : 0;
  // y(s) = 3 s (1 - s) ((1 - s) y1 + s y2) + s^3: a convex combination of y1 and y2 times at most
  // 3/4, so finite for every finite y1, y2 (halved first: (1 - s) + s may round above 1).
  const h1 = y1 / 2, h2 = y2 / 2;
  const Y = (s: number) => {
    const r = 1 - s;
    return 6 * s * r * (r * h1 + s * h2) + s * s * s;
  };
  const cx = 3 * x1, bx = 3 * (x2 - x1) - cx, ax = 1 - cx - bx;
  const X = (s: number) => ((ax * s + bx) * s + cx) * s;
  const dX = (s: number) => (3 * ax * s + 2 * bx) * s + cx;
  // x(s) = x is solved by Newton where x(s) is steep, else in closed form, else by bisection (see
  // `solve`). The closed form keeps its accuracy where an iterative solver cannot: where x(s) is
  // flat (x1 = 0 at the start, x1 = 1 and x2 = 0 in the middle) an error of 1e-16 in x is one of
  // 1e-6 in s, and in y.
  // Depressed cubic (a cubic x(s)): s = u - a / 3 with u^3 + p u + q = 0, q = q0 - x / ax.
  const a = bx / ax, b = cx / ax;
  const p = b - (a * a) / 3;
  const q0 = (2 * a * a * a) / 27 - (a * b) / 3;
  const closed = (x: number): number => {
    if (Math.abs(ax) < 1e-12) {
      // At most quadratic: bx s^2 + cx s = x, in the form without cancellation (cx >= 0).
      if (Math.abs(bx) < 1e-12) return x / cx;
      return (2 * x) / (cx + Math.sqrt(Math.max(0, cx * cx + 4 * bx * x)));
    }
    const q = q0 - x / ax;
    const disc = (q * q) / 4 + (p * p * p) / 27;
    if (disc >= 0) {
      const A = -Math.sign(q) * Math.cbrt(Math.abs(q) / 2 + Math.sqrt(disc));
      return A + (A === 0 ? 0 : -p / (3 * A)) - a / 3;
    }
    // Three real roots: the one in [0, 1] (the nearest, against rounding at the ends).
    const r = 2 * Math.sqrt(-p / 3);
    const phi = Math.acos(Math.min(1, Math.max(-1, (3 * q) / (p * r)))) / 3;
    let best = NaN, gap = Infinity;
    for (let k = 0; k < 3; k++) {
      const root = r * Math.cos(phi - (2 * Math.PI * k) / 3) - a / 3;
      const g = root < 0 ? -root : root > 1 ? root - 1 : 0;
      if (g < gap) {
        gap = g;
        best = root;
      }
    }
    return best;
  };
  const solve = (x: number): number => {
    // Newton from s = x first (three or four steps on most curves), trusted only where x(s) is
    // steep enough (|x'(s)| >= 0.01) for its residual to bound the error in s.
    let s = x;
    for (let i = 0; i < 8; i++) {
      const d = dX(s);
      if (!(Math.abs(d) >= 1e-2)) break;
      const step = (X(s) - x) / d;
      s -= step;
      if (!(s >= 0 && s <= 1)) break;
      if (Math.abs(step) < 1e-14) return s;
    }
    // The closed form, kept when its residual is at rounding level (near a double root, at an end
    // where x(s) is flat, the sign of its discriminant is not reliable), then Newton-polished.
    s = Math.min(1, Math.max(0, closed(x)));
    if (Math.abs(X(s) - x) <= 1e-15) {
      for (let i = 0; i < 2; i++) {
        const d = dX(s);
        if (!(Math.abs(d) > 1e-3)) break;
        const next = s - (X(s) - x) / d;
        if (!(next >= 0 && next <= 1) || !(Math.abs(X(next) - x) <= Math.abs(X(s) - x))) break;
        s = next;
      }
      return s;
    }
    // Else bisection to 2^-60 in s.
    let lo = 0, hi = 1;
    for (let i = 0; i < 60; i++) {
      const mid = (lo + hi) / 2;
      if (X(mid) < x) lo = mid;
      else hi = mid;
    }
    return (lo + hi) / 2;
  };
  // The in-place form's coefficients (`bezierAt`).
  const P = Float64Array.of(ax, bx, cx, h1, h2, a, p, q0);
  const e = (t: number): number => {
    if (t > 0 && t < 1) return Y(solve(t));
    if (t <= 0) return t === 0 ? 0 : below(g0, t);
    if (t >= 1) return t === 1 ? 1 : above(g1, t);
    throw easingInputError(name, t);
  };
  // The in-place form: the same solver, the ends written out (see `easing-in-place.ts`).
  const inPlace = (U: Float64Array, n: number): void => {
    for (let i = 0; i < n; i++) {
      const t = U[i] as number;
      if (t > 0 && t < 1) bezierAt(P, U, i);
      else if (t <= 0) {
        if (t === 0 || g0 === 0) U[i] = 0;
        else {
          const v = g0 * t;
          U[i] = v > MAX ? MAX : v < -MAX ? -MAX : v;
        }
      } else if (t >= 1) {
        if (t === 1 || g1 === 0) U[i] = 1;
        else {
          const v = 1 + g1 * (t - 1);
          U[i] = v > MAX ? MAX : v < -MAX ? -MAX : v;
        }
      } else throw easingInputError(name, t);
    }
  };
  return describeAs(withInPlace(e, inPlace), () => ({ kind: name }));
}

/**
 * One cubic-Bézier timing value, in place: `U[i]` (an x in (0, 1)) becomes y(s) where x(s) = x.
 * `P` holds `[ax, bx, cx, y1 / 2, y2 / 2, a, p, q0]` (see `cubicBezierEasing`). The operations of
 * the plain easing's `solve`, `closed`, `X`, `dX` and `Y`, in the same order, written out in one
 * body so no double crosses a call (the plain easing keeps its closures, which V8 runs faster one
 * value at a time; the two are tested `Object.is`-equal).
 */
function bezierAt(P: Float64Array, U: Float64Array, i: number): void {
  const x = U[i] as number;
  const ax = P[0] as number, bx = P[1] as number, cx = P[2] as number;
  // Newton from s = x first (three or four steps on most curves), trusted only where x(s) is
  // steep enough (|x'(s)| >= 0.01) for its residual to bound the error in s.
  let s = x;
  let done = false;
  for (let k = 0; k < 8; k++) {
    const d = (3 * ax * s + 2 * bx) * s + cx;
    if (!(Math.abs(d) >= 1e-2)) break;
    const step = (((ax * s + bx) * s + cx) * s - x) / d;
    s -= step;
    if (!(s >= 0 && s <= 1)) break;
    if (Math.abs(step) < 1e-14) {
      done = true;
      break;
    }
  }
  if (!done) {
    // The closed form, kept when its residual is at rounding level (near a double root, at an end
    // where x(s) is flat, the sign of its discriminant is not reliable), then Newton-polished.
    let c: number;
    if (Math.abs(ax) < 1e-12) {
      // At most quadratic: bx s^2 + cx s = x, in the form without cancellation (cx >= 0).
      c = Math.abs(bx) < 1e-12 ? x / cx : (2 * x) / (cx + Math.sqrt(Math.max(0, cx * cx + 4 * bx * x)));
    } else {
      const a = P[5] as number, p = P[6] as number;
      const q = (P[7] as number) - x / ax;
      const disc = (q * q) / 4 + (p * p * p) / 27;
      if (disc >= 0) {
        const A = -Math.sign(q) * Math.cbrt(Math.abs(q) / 2 + Math.sqrt(disc));
        c = A + (A === 0 ? 0 : -p / (3 * A)) - a / 3;
      } else {
        // Three real roots: the one in [0, 1] (the nearest, against rounding at the ends).
        const r = 2 * Math.sqrt(-p / 3);
        const phi = Math.acos(Math.min(1, Math.max(-1, (3 * q) / (p * r)))) / 3;
        let best = NaN, gap = Infinity;
        for (let k = 0; k < 3; k++) {
          const root = r * Math.cos(phi - (2 * Math.PI * k) / 3) - a / 3;
          const g = root < 0 ? -root : root > 1 ? root - 1 : 0;
          if (g < gap) {
            gap = g;
            best = root;
          }
        }
        c = best;
      }
    }
    s = Math.min(1, Math.max(0, c));
    if (Math.abs(((ax * s + bx) * s + cx) * s - x) <= 1e-15) {
      for (let k = 0; k < 2; k++) {
        const d = (3 * ax * s + 2 * bx) * s + cx;
        if (!(Math.abs(d) > 1e-3)) break;
        const rs = ((ax * s + bx) * s + cx) * s - x;
        const next = s - rs / d;
        if (!(next >= 0 && next <= 1) || !(Math.abs(((ax * next + bx) * next + cx) * next - x) <= Math.abs(rs))) break;
        s = next;
      }
    } else {
      // Else bisection to 2^-60 in s.
      let lo = 0, hi = 1;
      for (let k = 0; k < 60; k++) {
        const mid = (lo + hi) / 2;
        if (((ax * mid + bx) * mid + cx) * mid < x) lo = mid;
        else hi = mid;
      }
      s = (lo + hi) / 2;
    }
  }
  const r = 1 - s;
  U[i] = 6 * s * r * (r * (P[3] as number) + s * (P[4] as number)) + s * s * s;
}
