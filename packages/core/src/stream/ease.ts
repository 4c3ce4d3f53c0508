/**
 * Easing as a stream combinator: `ease(x, easing)` feeds `x` the base `b.map(easing)`, so any
 * stream (a curve, a slerp, a whole sequence of pointwise streams) can be eased.
 *
 * Laws: every easing maps 0 to 0 and 1 to 1 (`steps` with `'jump-start'`/`'jump-both'` and
 * the CSS `'start'` jump excepted at 0); `ease(x, t => t)` equals `x`; `inOut` variants are
 * symmetric: `e(1 - t) = 1 - e(t)`.
 * @module
 */
import { checkFinite, checkFunction, checkInteger, show } from '../errors.js';
import { checkStream, makeStream, type Stream } from './stream.js';

/** A map from a base value (usually in [0, 1]) to a base value. */
export type Easing = (t: number) => number;

/**
 * Remaps the base through `easing` before `x` sees it.
 * @example
 * sample(ease(linear(numberInterp, 0, 1), easings.quadIn), baseWith(2)); // [0, 0.25, 1]
 */
export function ease<A>(x: Stream<A>, easing: Easing): Stream<A> {
  checkStream('ease', 'x', x);
  checkFunction('ease', 'easing', easing);
  const px = x.point;
  return makeStream(
    (base) => x.frames(base.map((t) => easing(t))),
    { infinite: x.infinite, ...(px ? { point: (t: number) => px(easing(t)) } : {}) },
  );
}

/** Pins the endpoints exactly: `1 - cos(π/2)` and friends miss 0 and 1 by an ulp or two. */
const exactEnds = (f: Easing): Easing => (t) => (t === 0 ? 0 : t === 1 ? 1 : f(t));

const inOf = (f: Easing): { in: Easing; out: Easing; inOut: Easing } => ({
  in: exactEnds(f),
  out: exactEnds((t) => 1 - f(1 - t)),
  inOut: exactEnds((t) => (t < 0.5 ? f(2 * t) / 2 : 1 - f(2 - 2 * t) / 2)),
});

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

const quad = inOf((t) => t * t);
const cubic = inOf((t) => t * t * t);
const quart = inOf((t) => t * t * t * t);
const quint = inOf((t) => t * t * t * t * t);
const sine = inOf((t) => 1 - Math.cos((t * Math.PI) / 2));
const expo = inOf((t) => (t === 0 ? 0 : 2 ** (10 * t - 10)));
const circ = inOf((t) => 1 - Math.sqrt(1 - t * t));
const back = inOf((t) => C3 * t * t * t - C1 * t * t);
const elastic = inOf((t) => (t === 0 ? 0 : t === 1 ? 1 : -(2 ** (10 * t - 10)) * Math.sin((t * 10 - 10.75) * ((2 * Math.PI) / 3))));
const bounce = inOf((t) => 1 - bounceOut(1 - t));

/**
 * The usual easing set (Penner's, as in CSS and every tweening library), each in/out/inOut.
 * @example
 * easings.cubicOut(0.5); // 0.875
 */
export const easings = {
  linear: ((t: number) => t) as Easing,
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
 * @example
 * [0, 0.3, 0.6, 1].map(steps(2)); // [0, 0, 0.5, 1]
 */
export function steps(n: number, position: StepPosition = 'jump-end'): Easing {
  const pos = position === 'start' ? 'jump-start' : position === 'end' ? 'jump-end' : position;
  if (!['jump-start', 'jump-end', 'jump-none', 'jump-both'].includes(pos)) {
    throw new RangeError(`steps: position must be jump-start, jump-end, jump-none, jump-both, start or end, got ${show(position)}`);
  }
  checkInteger('steps', 'n', n, pos === 'jump-none' ? 2 : 1);
  const jumps = pos === 'jump-both' ? n + 1 : pos === 'jump-none' ? n - 1 : n;
  const startJump = pos === 'jump-start' || pos === 'jump-both';
  return (t) => {
    let step = Math.floor(t * n);
    if (startJump) step += 1;
    if (t >= 0 && step < 0) step = 0;
    if (t <= 1 && step > jumps) step = jumps;
    return step / jumps;
  };
}

/**
 * CSS `cubic-bezier(x1, y1, x2, y2)`: the timing curve through (0, 0), (x1, y1), (x2, y2),
 * (1, 1), solved for x by Newton's method with a bisection fallback (error below 1e-7).
 * `x1` and `x2` must lie in [0, 1], as CSS requires.
 * @example
 * cubicBezierEasing(0.25, 0.1, 0.25, 1)(0.5); // ≈ 0.8024 (CSS `ease`)
 */
export function cubicBezierEasing(x1: number, y1: number, x2: number, y2: number): Easing {
  checkFinite('cubicBezierEasing', 'x1', x1);
  checkFinite('cubicBezierEasing', 'y1', y1);
  checkFinite('cubicBezierEasing', 'x2', x2);
  checkFinite('cubicBezierEasing', 'y2', y2);
  if (x1 < 0 || x1 > 1) throw new RangeError(`cubicBezierEasing: x1 must be in [0, 1], got ${show(x1)}`);
  if (x2 < 0 || x2 > 1) throw new RangeError(`cubicBezierEasing: x2 must be in [0, 1], got ${show(x2)}`);
  const cx = 3 * x1, bx = 3 * (x2 - x1) - cx, ax = 1 - cx - bx;
  const cy = 3 * y1, by = 3 * (y2 - y1) - cy, ay = 1 - cy - by;
  const X = (s: number) => ((ax * s + bx) * s + cx) * s;
  const Y = (s: number) => ((ay * s + by) * s + cy) * s;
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
  return (t) => {
    // Outside [0, 1], CSS extends the curve along the end tangent: through P1 (else P2) at the start,
    // through P2 (else P1) at the end, flat when both control points sit on the end's x.
    if (t <= 0) return t === 0 ? 0 : (x1 > 0 ? y1 / x1 : x2 > 0 ? y2 / x2 : 0) * t;
    if (t >= 1) return t === 1 ? 1 : 1 + (x2 < 1 ? (1 - y2) / (1 - x2) : x1 < 1 ? (1 - y1) / (1 - x1) : 0) * (t - 1);
    return Y(solve(t));
  };
}
