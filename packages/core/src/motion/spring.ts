/**
 * Springs: easings and streams that follow the damped harmonic oscillator
 * m·x″ + d·x′ + k·(x − target) = 0 from x(0) = start with x′(0) = `velocity`, in closed form
 * (`motion/oscillator.ts`: all three regimes as one formula, continuous through critical damping),
 * plus `retarget`, which interrupts a spring mid-flight with a new target, keeping value and
 * velocity.
 *
 * Options are physical (`{ stiffness, damping, mass }`, Motion's and anime.js's defaults 100, 10
 * and 1) or perceptual, never both:
 *
 * - `{ duration, bounce }` is anime.js 4's mapping (its `duration` in seconds here, not ms):
 *   mass 1, stiffness (2π / duration)², damping ratio ζ = 1 − bounce for bounce ≥ 0 and
 *   ζ = 1 / (1 + bounce) for bounce < 0, so damping = 2ζ·2π / duration. `duration` is the period
 *   of the undamped spring (default 0.628 s), bounce is in (−1, 1) (default 0.5).
 * - `{ visualDuration, bounce }` is Motion's: the same with duration = 1.2 × visualDuration
 *   (Motion: stiffness (2π / (1.2 visualDuration))², damping 2(1 − bounce)√stiffness), defaults
 *   0.3 s and bounce 0.3. Motion clamps ζ to [0.05, 1]; here bounce < 0 over-damps, as in anime.js.
 * - The way back, for any mass (see {@link springParameters}): ω0 = √(k/m), ζ = d / (2√(km)),
 *   duration = 2π / ω0, bounce = 1 − ζ for ζ ≤ 1 and 1/ζ − 1 for ζ > 1 (anime.js's
 *   `calculateBDFromSD`, which assumes m = 1).
 *
 * Differences from the peers: anime.js rounds stiffness and damping to three decimals, clamps
 * damping to 300 and ignores `velocity` for perceptual options; Motion's own `duration` option
 * (Framer's, a Newton search for the stiffness whose envelope falls to 0.001 at `duration`) is not
 * offered (use `visualDuration`). Kinema keeps `velocity` with every kind of option: it is an
 * initial condition, and `retarget` needs it.
 *
 * Settling and landing. A spring is *settled* from its `settleTime` Ts on: the last time at which
 * a rigorous envelope of |x − target| reaches `restDelta` or one of |x′| reaches `restSpeed`
 * (both found exactly, see `motion/oscillator.ts`); after Ts both stay below their thresholds
 * forever. Its `duration` is T = Ts + π/ω0 (half an undamped period): over [Ts, T] the
 * displacement is faded out by the quintic smootherstep h(s) = 6s⁵ − 15s⁴ + 10s³,
 * s = (t − Ts) / (T − Ts), so the spring lands exactly on its target at T and rests there. The
 * fade changes the motion by at most `restDelta` and keeps it C2: value, velocity and
 * acceleration are continuous at Ts and at T (where all three are those of the resting target).
 * Before Ts the values are the exact solution.
 *
 * Laws (property-tested in `tests/unit/motion/spring-easing.test.ts` and `spring.test.ts`):
 * - values and velocities on [0, Ts] match a fine RK4 integration of the ODE within 1e-6 of the
 *   motion's scale; within `restDelta` on [Ts, T];
 * - base 0 gives the start exactly, base ≥ 1 the target exactly; time T is base 1;
 * - continuity in ζ through 1 (no precision lost near critical damping);
 * - seeking is O(1): every value is a pure function of its base value (O(log n) for a chain of
 *   n retargets);
 * - `retarget(s, τ, c)` equals `s` before τ, and its value and velocity at τ are those of `s`.
 * @module
 */
import { show } from '../errors.js';
import { numberInterp, vec2Interp, vec3Interp, vec4Interp, type FlatLayout } from '../interp/interp.js';
import type { Metric, VectorSpace } from '../interp/structure.js';
import type { Easing } from '../stream/ease.js';
import { withInPlace } from '../stream/easing-in-place.js';
import { markKernel } from '../stream/kernel.js';
import { pointwise, type Fill, type Stream } from '../stream/stream.js';
import { Oscillator, type SpringRegime } from './oscillator.js';

export type { SpringRegime } from './oscillator.js';

/** Spring shape options: physical or perceptual (never both), and the rest thresholds. */
export interface SpringOptions {
  /** Spring constant k (default 100). Physical. */
  readonly stiffness?: number;
  /** Damping coefficient d, > 0 (default 10). Physical. */
  readonly damping?: number;
  /** Mass m (default 1). Physical. */
  readonly mass?: number;
  /** anime.js's perceptual duration in seconds: the undamped period 2π/ω0 (default 0.628). Perceptual. */
  readonly duration?: number;
  /** Motion's visual duration in seconds: `duration` = 1.2 × `visualDuration`. Perceptual. */
  readonly visualDuration?: number;
  /** Bounciness in (−1, 1): 0 is critically damped, > 0 oscillates, < 0 over-damps. Perceptual. */
  readonly bounce?: number;
  /** Displacement below which the spring counts as settled (see the module comment). */
  readonly restDelta?: number;
  /** Speed (per second) below which the spring counts as settled. */
  readonly restSpeed?: number;
}

/** The physical parameters of a spring and their perceptual equivalents. */
export interface SpringParameters {
  readonly stiffness: number;
  readonly damping: number;
  readonly mass: number;
  /** ζ = d / (2√(km)): below 1 the spring oscillates. */
  readonly dampingRatio: number;
  /** √(k/m), radians per second. */
  readonly naturalFrequency: number;
  /** anime.js's perceptual duration 2π/ω0, seconds. */
  readonly duration: number;
  /** 1 − ζ for ζ ≤ 1, 1/ζ − 1 for ζ > 1. */
  readonly bounce: number;
  readonly regime: SpringRegime;
}

const PHYSICAL = ['stiffness', 'damping', 'mass'] as const;
const PERCEPTUAL = ['duration', 'visualDuration', 'bounce'] as const;

function positive(fn: string, name: string, v: unknown): number {
  if (typeof v !== 'number' || !Number.isFinite(v) || !(v > 0)) {
    throw new RangeError(`${fn}: ${name} must be a finite number > 0, got ${show(v)}`);
  }
  return v;
}

/** Resolves options to stiffness, damping and mass, checking them (`fn` names the caller). */
export function resolveSpring(fn: string, options: unknown): { stiffness: number; damping: number; mass: number } {
  if (typeof options !== 'object' || options === null) throw new TypeError(`${fn}: options must be an object, got ${show(options)}`);
  const o = options as Record<string, unknown>;
  const has = (k: string) => o[k] !== undefined;
  const physical = PHYSICAL.some(has);
  const perceptual = PERCEPTUAL.some(has);
  if (physical && perceptual) {
    throw new RangeError(
      `${fn}: give physical options (stiffness, damping, mass) or perceptual ones (duration or visualDuration, bounce), not both, got ${show(options)}`,
    );
  }
  if (perceptual) {
    if (has('duration') && has('visualDuration')) {
      throw new RangeError(`${fn}: give duration (anime.js) or visualDuration (Motion), not both, got ${show(options)}`);
    }
    const period = has('duration')
      ? positive(fn, 'duration', o.duration)
      : has('visualDuration')
        ? 1.2 * positive(fn, 'visualDuration', o.visualDuration)
        : 0.628;
    const bounce = has('bounce') ? o.bounce : has('visualDuration') ? 0.3 : 0.5;
    if (typeof bounce !== 'number' || !(bounce > -1 && bounce < 1)) {
      throw new RangeError(`${fn}: bounce must be a number in (-1, 1), got ${show(bounce)}`);
    }
    const w0 = (2 * Math.PI) / period;
    const zeta = bounce >= 0 ? 1 - bounce : 1 / (1 + bounce);
    return { stiffness: w0 * w0, damping: 2 * zeta * w0, mass: 1 };
  }
  return {
    stiffness: has('stiffness') ? positive(fn, 'stiffness', o.stiffness) : 100,
    damping: has('damping') ? positive(fn, 'damping', o.damping) : 10,
    mass: has('mass') ? positive(fn, 'mass', o.mass) : 1,
  };
}

/**
 * The physical parameters that spring options resolve to, with their perceptual equivalents (the
 * mapping of the module comment, both ways).
 * @example
 * springParameters({ duration: 1, bounce: 0 }).dampingRatio; // 1
 * springParameters({ stiffness: 100, damping: 10 }).bounce; // 0.5
 * springParameters({ visualDuration: 0.5, bounce: 0.25 }).duration; // 0.6
 */
export function springParameters(options: SpringOptions = {}): SpringParameters {
  const { stiffness, damping, mass } = resolveSpring('springParameters', options);
  return describe(new Oscillator(stiffness, damping, mass));
}

function describe(o: Oscillator): SpringParameters {
  const w0 = Math.sqrt(o.omega2);
  const z = o.zeta;
  return {
    stiffness: o.stiffness,
    damping: o.damping,
    mass: o.mass,
    dampingRatio: z,
    naturalFrequency: w0,
    duration: (2 * Math.PI) / w0,
    bounce: z <= 1 ? 1 - z : 1 / z - 1,
    regime: o.regime,
  };
}

/** Default thresholds, as fractions of the motion's scale (anime.js's rest threshold for delta). */
export const REST_DELTA = 5e-4;
export const REST_SPEED = 5e-3;

/**
 * Settle time, landing window and the landed evaluation of one spring piece over scalars
 * (`u0`, `v0` are displacement and velocity at its start; norms for vectors are the caller's).
 */
export class Landing {
  /** Ts. */
  readonly settleTime: number;
  /** T = Ts + W. */
  readonly duration: number;
  /** W = π/ω0. */
  readonly window: number;
  constructor(
    readonly osc: Oscillator,
    normU0: number,
    normW: number,
    normV0: number,
    normWv: number,
    restDelta: number,
    restSpeed: number,
    fn: string,
    atRest = false,
  ) {
    const ts = atRest ? 0 : Math.max(osc.settle(normU0, normW, restDelta), osc.settle(normV0, normWv, restSpeed));
    this.window = atRest ? 0 : Math.PI / Math.sqrt(osc.omega2);
    this.settleTime = ts;
    this.duration = ts + this.window;
    if (!Number.isFinite(this.duration)) {
      throw new RangeError(`${fn}: the spring never settles (settle time ${show(ts)}); check stiffness, damping and mass`);
    }
  }

  /**
   * The fade factor 1 − h and its time derivative −h′ at local time `t` (in [0, T)), written into
   * `out[0]`, `out[1]`.
   */
  fade(t: number, out: Float64Array): void {
    if (t <= this.settleTime) {
      out[0] = 1;
      out[1] = 0;
      return;
    }
    const s = (t - this.settleTime) / this.window;
    const q = 1 - s;
    out[0] = 1 - s * s * s * (10 - 15 * s + 6 * s * s);
    out[1] = (-30 * s * s * q * q) / this.window;
  }
}

/** An easing that follows a spring from 0 to 1; see {@link springEasing}. */
export interface SpringEasing extends Easing {
  /** Seconds from start to landing (base 1): `settleTime` plus half an undamped period. */
  readonly duration: number;
  /** Seconds after which |x − 1| ≤ `restDelta` and |x′| ≤ `restSpeed` hold forever. */
  readonly settleTime: number;
  /** The resolved parameters. */
  readonly parameters: SpringParameters;
  /** The initial velocity, in distances (from 0 to 1) per second. */
  readonly velocity: number;
  /** The value `seconds` after the start (held at 0 before it, at 1 from `duration` on). */
  valueAt(seconds: number): number;
  /** The velocity (per second) `seconds` after the start (0 outside [0, `duration`)). */
  velocityAt(seconds: number): number;
}

/**
 * A spring as an easing from 0 to 1: base value t is time t × `duration` seconds; 0 maps to 0,
 * 1 and beyond to exactly 1 (the landing of the module comment). `velocity` is in distances per
 * second (1 = the whole way in one second, as in anime.js), `restDelta` (default 5e-4) and
 * `restSpeed` (default 5e-3 per second) are fractions of the distance.
 * @example
 * const e = springEasing({ stiffness: 100, damping: 20 }); // a critically damped spring
 * e(0); // 0
 * e(1); // 1
 * e.valueAt(0.1); // ≈ 0.2642
 * e.duration; // ≈ 1.3141
 * sample(ease(linear(numberInterp, 0, 10), springEasing({ bounce: 0.5 })), baseWith(2)).length; // 3
 */
export function springEasing(options: SpringOptions & { readonly velocity?: number } = {}): SpringEasing {
  const fn = 'springEasing';
  const { stiffness, damping, mass } = resolveSpring(fn, options);
  const v0 = options.velocity ?? 0;
  if (typeof v0 !== 'number' || !Number.isFinite(v0)) throw new RangeError(`${fn}: velocity must be a finite number, got ${show(v0)}`);
  const restDelta = options.restDelta === undefined ? REST_DELTA : positive(fn, 'restDelta', options.restDelta);
  const restSpeed = options.restSpeed === undefined ? REST_SPEED : positive(fn, 'restSpeed', options.restSpeed);
  const osc = new Oscillator(stiffness, damping, mass);
  const u0 = -1;
  const { alpha, omega2 } = osc;
  const land = new Landing(osc, 1, Math.abs(v0 + alpha * u0), Math.abs(v0), Math.abs(omega2 * u0 + alpha * v0), restDelta, restSpeed, fn);
  const T = land.duration;
  const fade = new Float64Array(2);
  const disp = (t: number): number => {
    osc.basis(t);
    return u0 * (osc.ec + alpha * osc.es) + v0 * osc.es;
  };
  const valueAt = (t: number): number => {
    if (!(t > 0)) return 0;
    if (t >= T) return 1;
    const u = disp(t);
    land.fade(t, fade);
    return 1 + u * (fade[0] as number);
  };
  const velocityAt = (t: number): number => {
    if (t < 0 || !(t < T)) return 0;
    osc.basis(t);
    const es = osc.es;
    const u = u0 * (osc.ec + alpha * es) + v0 * es;
    const du = v0 * (osc.ec - alpha * es) - omega2 * u0 * es;
    land.fade(t, fade);
    return du * (fade[0] as number) + u * (fade[1] as number);
  };
  const easing = (t: number): number => (t <= 0 ? 0 : t >= 1 ? 1 : valueAt(t * T));
  // The in-place form (see `stream/easing-in-place.ts`): [α, β², β, γ, r1, T, u0, v0, Ts, W].
  const P = new Float64Array(10);
  P.set(osc.packed());
  P[5] = T;
  P[6] = u0;
  P[7] = v0;
  P[8] = land.settleTime;
  P[9] = land.window;
  withInPlace(easing, (U, n) => {
    for (let i = 0; i < n; i++) springAt(P, U, i);
  });
  return Object.assign(easing, {
    duration: T,
    settleTime: land.settleTime,
    parameters: describe(osc),
    velocity: v0,
    valueAt,
    velocityAt,
  });
}

/**
 * `springEasing`'s value at `U[i]`, in place: `P` is `[α, β², β, γ, r1, T, u0, v0, Ts, W]`. The
 * operations of `easing` → `valueAt` → `Oscillator.basis` and `Landing.fade`, in the same order,
 * written out in one body so no double crosses a call (tested `Object.is`-equal to the easing).
 */
function springAt(P: Float64Array, U: Float64Array, i: number): void {
  const x = U[i] as number;
  if (x <= 0) {
    U[i] = 0;
    return;
  }
  if (x >= 1) {
    U[i] = 1;
    return;
  }
  const T = P[5] as number;
  const t = x * T;
  if (!(t > 0)) {
    U[i] = 0;
    return;
  }
  if (t >= T) {
    U[i] = 1;
    return;
  }
  // Oscillator.basis(t).
  const alpha = P[0] as number, beta2 = P[1] as number;
  const z = beta2 * t * t;
  let ec: number, es: number;
  if (z < 1e-2 && z > -1e-2) {
    const e = Math.exp(-alpha * t);
    ec = e * (1 - (z / 2) * (1 - (z / 12) * (1 - (z / 30) * (1 - (z / 56) * (1 - (z / 90) * (1 - z / 132))))));
    es = e * t * (1 - (z / 6) * (1 - (z / 20) * (1 - (z / 42) * (1 - (z / 72) * (1 - (z / 110) * (1 - z / 156))))));
  } else if (z > 0) {
    const beta = P[2] as number;
    const e = Math.exp(-alpha * t);
    const bt = beta * t;
    ec = e * Math.cos(bt);
    es = (e * Math.sin(bt)) / beta;
  } else {
    const g = P[3] as number;
    const e1 = Math.exp(-(P[4] as number) * t);
    const m = Math.expm1(-2 * g * t);
    ec = e1 * (1 + (1 + m)) * 0.5;
    es = (-e1 * m) / (2 * g);
  }
  const u = (P[6] as number) * (ec + alpha * es) + (P[7] as number) * es;
  // Landing.fade(t).
  const ts = P[8] as number;
  let f0 = 1;
  if (!(t <= ts)) {
    const s = (t - ts) / (P[9] as number);
    f0 = 1 - s * s * s * (10 - 15 * s + 6 * s * s);
  }
  U[i] = 1 + u * f0;
}

// ---------------------------------------------------------------------------------------------
// Springs over any vector space with a metric, and retargeting.

/** Options of {@link spring}: a shape, an initial velocity and absolute rest thresholds. */
export interface SpringStreamOptions<A> extends SpringOptions {
  /**
   * The initial velocity, a value of the vector space per second (default `zero`). `restDelta`
   * and `restSpeed` are absolute here, in the metric's units (defaults: 5e-4 and 5e-3 per second
   * times `distance(a, b)`, or times |velocity| / ω0 when `a` and `b` are equal).
   */
  readonly velocity?: A;
}

/** Options of {@link retarget}: a new shape (default: the interrupted piece's), no velocity. */
export type RetargetOptions = SpringOptions;

/**
 * A spring motion: a pointwise stream whose base value t is time t × `duration` seconds, with
 * its value and velocity at any time. Made by {@link spring} and {@link retarget}.
 */
export interface Spring<A> extends Stream<A> {
  readonly point: (t: number) => A;
  /** Seconds from the start to the landing on `target` (base value 1). */
  readonly duration: number;
  /** Where the motion ends (the last target). */
  readonly target: A;
  /** The value `seconds` after the start (the start before 0, `target` from `duration` on). */
  valueAt(seconds: number): A;
  /** The velocity per second `seconds` after the start (the initial velocity at 0, `zero` before 0 and from `duration` on). */
  velocityAt(seconds: number): A;
  /** When each piece starts, in seconds (`[0]` for a spring, one more per retarget). */
  readonly starts: readonly number[];
}

type Space<A> = VectorSpace<A> & Metric<A>;

/** One spring piece of a motion: from `a` with velocity `v` towards `b`, starting at `t0`. */
class Piece<A> {
  readonly delta: A;
  readonly hasV: boolean;
  readonly land: Landing;
  private readonly fade = new Float64Array(2);
  constructor(
    readonly S: Space<A>,
    readonly t0: number,
    readonly a: A,
    readonly b: A,
    readonly v: A,
    readonly shape: { stiffness: number; damping: number; mass: number },
    readonly thresholds: { restDelta: number | undefined; restSpeed: number | undefined },
    fn: string,
  ) {
    const osc = new Oscillator(shape.stiffness, shape.damping, shape.mass);
    // Norms ‖x‖ = distance(zero, x), evaluated on scaled-down values so that a metric that wraps
    // (the rotation angle of a quaternion chart) stays in its homogeneous range; exact (to
    // rounding) for linear spaces.
    const norm = (x: A): number => 4 * S.distance(S.zero, S.scale(0.25, x));
    const combo = (s1: number, x: A, n1: number, s2: number, y: A, n2: number): number => {
      const m = Math.abs(s1) * n1 + Math.abs(s2) * n2;
      return m > 0 ? m * S.distance(S.zero, S.add(S.scale(s1 / m, x), S.scale(s2 / m, y))) : 0;
    };
    this.delta = S.sub(a, b);
    const nu = norm(this.delta);
    const nv = norm(v);
    if (!Number.isFinite(nu)) throw new RangeError(`${fn}: the distance from start to target must be finite, got ${show(nu)}`);
    if (!Number.isFinite(nv)) throw new RangeError(`${fn}: the velocity must have a finite norm, got ${show(nv)}`);
    this.hasV = nv > 0;
    const { alpha, omega2 } = osc;
    const nw = this.hasV ? combo(1, v, nv, alpha, this.delta, nu) : alpha * nu;
    const nwv = this.hasV ? combo(omega2, this.delta, nu, alpha, v, nv) : omega2 * nu;
    // Default thresholds are relative to the motion's scale: the norms are divided by it (so a
    // tiny scale cannot underflow a threshold to 0), given ones are absolute.
    const ref = nu > 0 ? nu : nv / Math.sqrt(omega2);
    const sd = thresholds.restDelta === undefined ? 1 / ref : 1;
    const ss = thresholds.restSpeed === undefined ? 1 / ref : 1;
    const rd = thresholds.restDelta ?? REST_DELTA;
    const rs = thresholds.restSpeed ?? REST_SPEED;
    // At rest on the target (ref = 0): nothing moves, the duration is 0.
    this.land = new Landing(osc, nu * sd, nw * sd, nv * ss, nwv * ss, rd, rs, fn, ref === 0);
  }

  /** P, Q and the fade at local time `t` in (0, T): writes [f0·P, f0·Q] or their derivatives. */
  coefficients(t: number, out: Float64Array, derivative: boolean): void {
    const osc = this.land.osc;
    osc.basis(t);
    const { alpha, omega2 } = osc;
    const ec = osc.ec, es = osc.es;
    const P = ec + alpha * es, Q = es;
    this.land.fade(t, this.fade);
    const f0 = this.fade[0] as number, f1 = this.fade[1] as number;
    if (!derivative) {
      out[0] = P;
      out[1] = Q;
      out[2] = f0;
    } else {
      out[0] = -omega2 * es * f0 + P * f1;
      out[1] = (ec - alpha * es) * f0 + Q * f1;
      out[2] = 1;
    }
  }

  value(t: number, c: Float64Array): A {
    const S = this.S;
    if (!(t > 0)) return this.a;
    if (t >= this.land.duration) return this.b;
    this.coefficients(t, c, false);
    const P = c[0] as number, Q = c[1] as number, f0 = c[2] as number;
    let u = S.scale(P, this.delta);
    if (this.hasV) u = S.add(u, S.scale(Q, this.v));
    if (f0 !== 1) u = S.scale(f0, u);
    return S.add(this.b, u);
  }

  velocity(t: number, c: Float64Array): A {
    const S = this.S;
    if (t < 0) return this.v;
    if (t === 0) return this.hasV ? this.v : S.zero;
    if (t >= this.land.duration) return S.zero;
    this.coefficients(t, c, true);
    const dP = c[0] as number, dQ = c[1] as number;
    let w = S.scale(dP, this.delta);
    if (this.hasV) w = S.add(w, S.scale(dQ, this.v));
    return w;
  }
}

/** The internals of every spring motion made here (for `retarget`). */
const motions = new WeakMap<object, { readonly S: Space<unknown>; readonly pieces: readonly Piece<unknown>[] }>();

/** Dictionaries whose vector-space operations are componentwise on their flat layout. */
function componentwise(S: object): S is Space<number | readonly number[]> & { readonly flat: FlatLayout<unknown> } {
  const flat = (S as { flat?: FlatLayout<unknown> }).flat;
  return flat !== undefined && COMPONENTWISE.has(S);
}
const COMPONENTWISE = new Set<object>([numberInterp, vec2Interp, vec3Interp, vec4Interp]);

function motionOf<A>(S: Space<A>, pieces: readonly Piece<A>[]): Spring<A> {
  const first = pieces[0] as Piece<A>;
  const last = pieces[pieces.length - 1] as Piece<A>;
  const D = last.t0 + last.land.duration;
  const starts = pieces.map((p) => p.t0);
  const c = new Float64Array(3);
  const indexAt = (t: number): number => {
    // The last piece starting at or before t (binary search: O(log n) for n pieces).
    let lo = 0, hi = pieces.length - 1;
    while (lo < hi) {
      const mid = (lo + hi + 1) >> 1;
      if ((pieces[mid] as Piece<A>).t0 <= t) lo = mid;
      else hi = mid - 1;
    }
    return lo;
  };
  const pieceAt = (t: number): Piece<A> => pieces[indexAt(t)] as Piece<A>;
  const valueAt = (t: number): A => {
    if (!(t > 0)) return first.a;
    if (t >= D) return last.b;
    const p = pieceAt(t);
    return p.value(t - p.t0, c);
  };
  const velocityAt = (t: number): A => {
    if (t < 0) return S.zero;
    if (!(t < D)) return S.zero;
    const p = pieceAt(t);
    return p.velocity(t - p.t0, c);
  };
  // A motion of duration 0 (at rest, or a start so close to the target that its norm rounds to 0)
  // is on its target for every u > 0, as the kernel below writes it.
  const point = (u: number): A => (u <= 0 ? first.a : u >= 1 || D === 0 ? last.b : valueAt(u * D));
  const extras: { fill?: Fill; width?: number } = {};
  if (componentwise(S)) {
    const flat = (S as unknown as { flat: FlatLayout<A> }).flat;
    const w = flat.size;
    // Per piece: a, b, delta, v as flat component arrays.
    const F = pieces.map((p) => {
      const arr = new Float64Array(4 * w);
      flat.write(p.a, arr, 0);
      flat.write(p.b, arr, w);
      flat.write(p.delta, arr, 2 * w);
      flat.write(p.hasV ? p.v : p.delta, arr, 3 * w);
      return arr;
    });
    const fill = markKernel((base, out, offset, stride) => {
      const n = base.length;
      for (let i = 0, o = offset; i < n; i++, o += stride) {
        const u = base[i] as number;
        let src: Float64Array, from = 0, P = 0, Q = 0, f0 = 1, moving = false, hasV = false;
        if (u <= 0) src = F[0] as Float64Array;
        else if (u >= 1) {
          src = F[F.length - 1] as Float64Array;
          from = w;
        } else {
          const t = u * D;
          if (t >= D) {
            src = F[F.length - 1] as Float64Array;
            from = w;
          } else {
            const j = indexAt(t);
            const p = pieces[j] as Piece<A>;
            src = F[j] as Float64Array;
            const local = t - p.t0;
            if (!(local > 0)) from = 0;
            else if (local >= p.land.duration) from = w;
            else {
              p.coefficients(local, c, false);
              P = c[0] as number;
              Q = c[1] as number;
              f0 = c[2] as number;
              moving = true;
              hasV = p.hasV;
            }
          }
        }
        if (!moving) {
          for (let k = 0; k < w; k++) out[o + k] = src[from + k] as number;
          continue;
        }
        for (let k = 0; k < w; k++) {
          let x = P * (src[2 * w + k] as number);
          if (hasV) x = x + Q * (src[3 * w + k] as number);
          if (f0 !== 1) x = f0 * x;
          out[o + k] = (src[w + k] as number) + x;
        }
      }
    });
    extras.fill = fill;
    extras.width = w;
  }
  const stream = pointwise(point, extras);
  const m: Spring<A> = {
    ...stream,
    point,
    duration: D,
    target: last.b,
    valueAt,
    velocityAt,
    starts,
  };
  motions.set(m, { S: S as Space<unknown>, pieces: pieces as readonly Piece<unknown>[] });
  return m;
}

function checkSpace(fn: string, S: unknown): void {
  const o = S as Record<string, unknown> | null;
  if (
    typeof S !== 'object' ||
    o === null ||
    !('zero' in o) ||
    typeof o.add !== 'function' ||
    typeof o.sub !== 'function' ||
    typeof o.scale !== 'function' ||
    typeof o.distance !== 'function'
  ) {
    throw new TypeError(`${fn}: the first argument must be a vector space with a metric ({ zero, add, sub, scale, distance }), got ${show(S)}`);
  }
}

function thresholdsOf(fn: string, o: SpringOptions): { restDelta: number | undefined; restSpeed: number | undefined } {
  return {
    restDelta: o.restDelta === undefined ? undefined : positive(fn, 'restDelta', o.restDelta),
    restSpeed: o.restSpeed === undefined ? undefined : positive(fn, 'restSpeed', o.restSpeed),
  };
}

/**
 * A spring from `a` to `b` over any vector space with a metric (`numberInterp`, vectors,
 * user dictionaries): x(t) = b + P(t)·(a − b) + Q(t)·velocity, with the scalar solutions P and Q
 * of the module comment, so every component moves on the same clock and a velocity that is not
 * along b − a curves the path. Base value t is time t × `duration`; base 0 is `a`, base 1 is `b`
 * exactly. The settle time uses the metric's norm ‖x‖ = distance(zero, x) and the thresholds of
 * {@link SpringStreamOptions}; the bound behind it is rigorous where the vector space is linear
 * and distance(a, b) = ‖a − b‖ (numbers, vectors, colours in their own space). Over
 * `quatSlerp`, whose vector space is the logarithm chart at the identity, the spring runs in
 * that chart (unit quaternions throughout, landing exactly on `b`) and the bound holds in the
 * chart's coordinates. Over `numberInterp` and the `vecN` dictionaries, `sampleInto` takes an
 * allocation-free kernel that writes exactly what `sample` gives.
 * @example
 * const s = spring(numberInterp, 0, 100, { stiffness: 100, damping: 20 });
 * s.point(0); // 0
 * s.point(1); // 100
 * s.valueAt(0.1); // ≈ 26.4241
 * s.duration; // ≈ 1.3141
 */
export function spring<A>(S: VectorSpace<A> & Metric<A>, a: NoInfer<A>, b: NoInfer<A>, options: SpringStreamOptions<NoInfer<A>> = {}): Spring<A> {
  const fn = 'spring';
  checkSpace(fn, S);
  const shape = resolveSpring(fn, options);
  const v = options.velocity === undefined ? S.zero : options.velocity;
  return motionOf(S, [new Piece(S, 0, a, b, v, shape, thresholdsOf(fn, options), fn)]);
}

/**
 * Interrupts a spring motion at `at` seconds with a new `target`: the result equals `motion`
 * before `at`, and from `at` on is a new spring that starts from `motion`'s value and velocity
 * there (a C1 join: value and velocity continuous), towards `target`. The shape defaults to that
 * of the piece it interrupts (thresholds too); the velocity is always the join's. Pieces of
 * `motion` starting at or after `at` are dropped. Deterministic and seekable: the result is a
 * pure function of time, with one binary search over its pieces.
 * @example
 * const s = spring(numberInterp, 0, 10, { stiffness: 100, damping: 10 });
 * const r = retarget(s, 0.2, -5);
 * r.valueAt(0.1) === s.valueAt(0.1); // true
 * r.valueAt(0.2) === s.valueAt(0.2); // true
 * r.velocityAt(0.2) === s.velocityAt(0.2); // true
 * r.target; // -5
 */
export function retarget<A>(motion: Spring<A>, at: number, target: NoInfer<A>, options?: RetargetOptions): Spring<A> {
  const fn = 'retarget';
  const m = motions.get(motion as object) as { readonly S: Space<A>; readonly pieces: readonly Piece<A>[] } | undefined;
  if (!m) throw new TypeError(`retarget: motion must be a spring made by spring() or retarget(), got ${show(motion)}`);
  if (typeof at !== 'number' || !Number.isFinite(at) || at < 0) throw new RangeError(`retarget: at must be a finite number of seconds >= 0, got ${show(at)}`);
  if (options !== undefined && (options as { velocity?: unknown }).velocity !== undefined) {
    throw new RangeError(`retarget: the velocity is the interrupted motion's; options must not set it, got ${show(options)}`);
  }
  const { S, pieces } = m;
  const kept = pieces.filter((p) => p.t0 < at);
  const last = (kept.length > 0 ? kept[kept.length - 1] : pieces[0]) as Piece<A>;
  const shape = options === undefined ? last.shape : resolveSpring(fn, options);
  const thresholds = options === undefined ? last.thresholds : thresholdsOf(fn, options);
  const a = motion.valueAt(at);
  const v = motion.velocityAt(at);
  return motionOf(S, [...kept, new Piece(S, at, a, target, v, shape, thresholds, fn)]);
}
