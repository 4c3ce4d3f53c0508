/**
 * Generators (paper §2.3): `constant`, `linear`, `bezier`, `catmullRom`, `bSpline` and the
 * sliding window over many points (`buildSlidingWindow`).
 *
 * Every generator except `constant` is pointwise: exactly one frame per base value, in base
 * order, frame `i` depending only on `base[i]`. All curves are written only in terms of
 * `interp`, so they work for any dictionary (quaternions, bytes, colours, user types); rounding
 * dictionaries round at every level, as in the paper.
 *
 * Laws: `linear(I, a, b)` at t = 0 is `a` and at t = 1 is `b`; `bezier` passes through `c1` and
 * `c4`; `catmullRom` passes through `p1` (t = 0) and `p2` (t = 1); adjacent sliding-window
 * B-spline segments meet.
 * @module
 */
import { show } from '../errors.js';
import type { Interp } from '../interp/interp.js';
import { makeStream, pointwise, type Stream } from './stream.js';
import { curveFill, linearFill } from './fill.js';

const constants = new WeakMap<object, { readonly value: unknown }>();

/**
 * Lifts a value to an infinite stream that ignores the base (the paper's `constant`).
 * `zip(x, constant(c))` has the length of `x`.
 * @example
 * take(constant(7), baseWith(4), 3); // [7, 7, 7]
 */
export function constant<A>(a: A): Stream<A> {
  const at = (): A => a;
  const s = makeStream<A>(() => ({ length: Infinity, at }), { infinite: true, point: at });
  constants.set(s, { value: a });
  return s;
}

/** The value of a stream made by {@link constant}, or `undefined` for any other stream. */
export function constantValue<A>(x: Stream<A>): { readonly value: A } | undefined {
  return constants.get(x) as { readonly value: A } | undefined;
}

/**
 * Interpolates from `a` to `b` along the base (the paper's `linear`).
 * @example
 * sample(linear(numberInterp, 0, 5), baseWith(10)); // [0, 0.5, 1, …, 5]
 */
export function linear<A>(I: Interp<A>, a: NoInfer<A>, b: NoInfer<A>): Stream<A> {
  checkDict('linear', I);
  const f = I.prepare ? I.prepare(a, b) : (t: number) => I.interp(t, a, b);
  return pointwise(f, linearFill(I, a, b));
}

/** The de Casteljau evaluation of a cubic Bézier with `interp` at every level. */
export function bezierAt<A>(I: Interp<A>, t: number, c1: A, c2: A, c3: A, c4: A): A {
  const f = I.interp;
  const p12 = f(t, c1, c2);
  const p23 = f(t, c2, c3);
  const p34 = f(t, c3, c4);
  return f(t, f(t, p12, p23), f(t, p23, p34));
}

/** The Barry–Goldman pyramid of a uniform Catmull-Rom segment (p1 at t = 0, p2 at t = 1). */
export function catmullRomAt<A>(I: Interp<A>, t: number, p0: A, p1: A, p2: A, p3: A): A {
  const f = I.interp;
  const a1 = f(t + 1, p0, p1);
  const a2 = f(t, p1, p2);
  const a3 = f(t - 1, p2, p3);
  const b1 = f((t + 1) / 2, a1, a2);
  const b2 = f(t / 2, a2, a3);
  return f(t, b1, b2);
}

/** De Boor's evaluation of a uniform cubic B-spline segment (knots 0..7 at u = 3 + t). */
export function bSplineAt<A>(I: Interp<A>, t: number, p0: A, p1: A, p2: A, p3: A): A {
  const f = I.interp;
  const d1 = f((t + 2) / 3, p0, p1);
  const d2 = f((t + 1) / 3, p1, p2);
  const d3 = f(t / 3, p2, p3);
  const e2 = f((t + 1) / 2, d1, d2);
  const e3 = f(t / 2, d2, d3);
  return f(t, e2, e3);
}

/**
 * Cubic Bézier through `c1` (t = 0) and `c4` (t = 1), by de Casteljau with `interp` at every level
 * (the paper's `bézier`).
 * @example
 * sample(bezier(numberInterp, 0, 6, 0, 6), baseWith(4)); // [0, 2.625, 3, 3.375, 6]
 */
export function bezier<A>(I: Interp<A>, c1: NoInfer<A>, c2: NoInfer<A>, c3: NoInfer<A>, c4: NoInfer<A>): Stream<A> {
  checkDict('bezier', I);
  return pointwise((t) => bezierAt(I, t, c1, c2, c3, c4), curveFill('bezier', I, [c1, c2, c3, c4]));
}

/**
 * Uniform Catmull-Rom segment from `p1` (t = 0) to `p2` (t = 1), tangents `(p2 - p0) / 2` and
 * `(p3 - p1) / 2` for numbers (the paper's `catmullRom`).
 * @example
 * sample(catmullRom(numberInterp, 0, 6, 0, 6), baseWith(4)); // [6, 5.0625, 3, 0.9375, 0]
 */
export function catmullRom<A>(I: Interp<A>, p0: NoInfer<A>, p1: NoInfer<A>, p2: NoInfer<A>, p3: NoInfer<A>): Stream<A> {
  checkDict('catmullRom', I);
  return pointwise((t) => catmullRomAt(I, t, p0, p1, p2, p3), curveFill('catmullRom', I, [p0, p1, p2, p3]));
}

/**
 * Uniform cubic B-spline segment over four control points (the paper's `bSpline`); it does not
 * pass through them: `C(0) = (p0 + 4 p1 + p2) / 6`.
 * @example
 * sample(bSpline(numberInterp, 0, 6, 0, 6), baseWith(4)); // [4, 3.6875, 3, 2.3125, 2]
 */
export function bSpline<A>(I: Interp<A>, p0: NoInfer<A>, p1: NoInfer<A>, p2: NoInfer<A>, p3: NoInfer<A>): Stream<A> {
  checkDict('bSpline', I);
  return pointwise((t) => bSplineAt(I, t, p0, p1, p2, p3), curveFill('bSpline', I, [p0, p1, p2, p3]));
}

/** Which spline a sliding window uses for each window of four points. */
export type WindowSegment = 'bSpline' | 'catmullRom';

/**
 * The paper's `buildSlidingWindow` (without the action: `map` it): a spline over every four
 * consecutive points, `k = n - 3` segments, with one global parameter (decision 3): base value
 * `t` falls in segment `i = clamp(floor(t * k), 0, k - 1)` at `u = t * k - i`.
 * @example
 * sample(slidingWindow(numberInterp, [0, 1, 2, 3, 4, 5, 6]), baseWith(8)); // [1, 1.5, 2, …, 5]
 */
export function slidingWindow<A>(I: Interp<A>, points: readonly NoInfer<A>[], segment: WindowSegment = 'bSpline'): Stream<A> {
  checkDict('slidingWindow', I);
  if (!Array.isArray(points) || points.length < 4) {
    throw new RangeError(`slidingWindow: needs at least 4 points, got ${Array.isArray(points) ? points.length : show(points)}`);
  }
  if (segment !== 'bSpline' && segment !== 'catmullRom') {
    throw new RangeError(`slidingWindow: segment must be 'bSpline' or 'catmullRom', got ${show(segment)}`);
  }
  const P = points.slice() as A[];
  const k = P.length - 3;
  const at = segment === 'bSpline' ? bSplineAt : catmullRomAt;
  return pointwise(
    (t) => {
      const s = t * k;
      const i = Math.min(k - 1, Math.max(0, Math.floor(s)));
      return at(I, s - i, P[i] as A, P[i + 1] as A, P[i + 2] as A, P[i + 3] as A);
    },
    curveFill(segment === 'bSpline' ? 'windowBSpline' : 'windowCatmullRom', I, P),
  );
}

function checkDict(fn: string, I: unknown): void {
  if (typeof I !== 'object' || I === null || typeof (I as { interp?: unknown }).interp !== 'function') {
    throw new TypeError(`${fn}: the first argument must be an Interp dictionary ({ interp(t, a, b) }), got ${show(I)}`);
  }
}

