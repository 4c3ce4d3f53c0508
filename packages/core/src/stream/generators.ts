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
 *
 * Errors: each generator checks its control points when it is called, with the dictionary's
 * `check` (shape and finite components for every core dictionary), and its point count: a
 * `TypeError`/`RangeError` naming the generator and the argument, never a NaN frame later. With
 * the core dictionaries, control values within `MAX_MAGNITUDE` on bases within `MAX_BASE_VALUE`
 * give finite frames.
 * @module
 */
import { checkDict as checkDictionary, checkSize, show } from '../errors.js';
import type { Interp } from '../interp/interp.js';
import { describeAs } from './described.js';
import { asInfinite, makeStream, pointwise, type InfiniteStream, type Stream } from './stream.js';
import { curveFill, linearFill } from './fill.js';
import { bSplineAt, catmullRomAt, checkAlpha, windowSpline, type CatmullRomOptions, type SlidingWindowOptions } from './splines.js';

export { bSplineAt, catmullRomAt };

const constants = new WeakMap<object, { readonly value: unknown }>();

/**
 * Lifts a value to an infinite stream that ignores the base (the paper's `constant`).
 * `zip(x, constant(c))` has the length of `x`.
 * @example
 * take(constant(7), baseWith(4), 3); // [7, 7, 7]
 */
export function constant<A>(a: A): InfiniteStream<A> {
  const at = (): A => a;
  const s = makeStream<A>(() => ({ length: Infinity, at }), { infinite: true, point: at });
  constants.set(s, { value: a });
  describeAs(s, () => ({ kind: 'constant', params: { value: a } }));
  return asInfinite(s);
}

/** The value of a stream made by {@link constant}, or `undefined` for any other stream. */
export function constantValue<A>(x: Stream<A>): { readonly value: A } | undefined {
  return constants.get(x) as { readonly value: A } | undefined;
}

/**
 * Interpolates from `a` to `b` along the base (the paper's `linear`).
 * @example
 * sample(linear(numberInterp, 0, 5), baseWith(10)); // [0, 0.5, 1, 1.5, 2, 2.5, 3, 3.5, 4, 4.5, 5]
 */
export function linear<A>(I: Interp<A>, a: NoInfer<A>, b: NoInfer<A>): Stream<A> {
  checkDict('linear', I);
  checkPoints('linear', I, arguments.length - 1, ['a', 'b'], [a, b]);
  const f = I.prepare ? I.prepare(a, b) : (t: number) => I.interp(t, a, b);
  return describeAs(pointwise(f, linearFill(I, a, b)), () => ({ kind: 'linear', params: { from: a, to: b } }));
}

/** The de Casteljau evaluation of a cubic Bézier with `interp` at every level. */
export function bezierAt<A>(I: Interp<A>, t: number, c1: A, c2: A, c3: A, c4: A): A {
  const f = I.interp;
  const p12 = f(t, c1, c2);
  const p23 = f(t, c2, c3);
  const p34 = f(t, c3, c4);
  return f(t, f(t, p12, p23), f(t, p23, p34));
}

/**
 * Cubic Bézier through `c1` (t = 0) and `c4` (t = 1), by de Casteljau with `interp` at every level
 * (the paper's `bézier`).
 * @example
 * sample(bezier(numberInterp, 0, 6, 0, 6), baseWith(4)); // [0, 2.625, 3, 3.375, 6]
 */
export function bezier<A>(I: Interp<A>, c1: NoInfer<A>, c2: NoInfer<A>, c3: NoInfer<A>, c4: NoInfer<A>): Stream<A> {
  checkDict('bezier', I);
  checkPoints('bezier', I, arguments.length - 1, ['c1', 'c2', 'c3', 'c4'], [c1, c2, c3, c4]);
  const s = registerSpline(pointwise((t) => bezierAt(I, t, c1, c2, c3, c4), curveFill('bezier', I, [c1, c2, c3, c4])), I, {
    quads: [[c1, c2, c3, c4]],
    knots: new Float64Array([1, 1, 1]),
    kind: 'bezier',
    periodic: false,
  });
  return describeAs(s, () => ({ kind: 'bezier', params: { c1, c2, c3, c4 } }));
}

/**
 * Uniform Catmull-Rom segment from `p1` (t = 0) to `p2` (t = 1), tangents `(p2 - p0) / 2` and
 * `(p3 - p1) / 2` for numbers (the paper's `catmullRom`). `options.alpha` picks the knot
 * parameterisation: 0 uniform (default), 0.5 centripetal, 1 chordal (knot intervals
 * `distance(p_i, p_{i+1})^alpha`; above 0 the dictionary needs a metric), equal to three.js's
 * `CatmullRomCurve3` segment between `p1` and `p2` (see `splines.ts`).
 * @example
 * sample(catmullRom(numberInterp, 0, 1, 2, 3, { alpha: 0.5 }), baseWith(2)); // [1, 1.5, 2]
 * sample(catmullRom(numberInterp, 0, 6, 0, 6), baseWith(4)); // [6, 5.0625, 3, 0.9375, 0]
 */
export function catmullRom<A>(I: Interp<A>, p0: NoInfer<A>, p1: NoInfer<A>, p2: NoInfer<A>, p3: NoInfer<A>, options: CatmullRomOptions = {}): Stream<A> {
  checkDict('catmullRom', I);
  checkPoints('catmullRom', I, arguments.length - 1, ['p0', 'p1', 'p2', 'p3'], [p0, p1, p2, p3]);
  const alpha = checkAlpha('catmullRom', I, (options as CatmullRomOptions | undefined)?.alpha);
  if (alpha === 0) {
    const s = pointwise((t) => catmullRomAt(I, t, p0, p1, p2, p3), curveFill('catmullRom', I, [p0, p1, p2, p3]));
    registerSpline(s, I, { quads: [[p0, p1, p2, p3]], knots: new Float64Array([1, 1, 1]), kind: 'catmullRom', periodic: false });
    return describeAs(s, () => ({ kind: 'catmullRom', params: { p0, p1, p2, p3 } }));
  }
  const w = windowSpline(I, [p0, p1, p2, p3], 'catmullRom', alpha, false, false);
  const s = pointwise(w.at, w.fill);
  registerSpline(s, I, w);
  return describeAs(s, () => ({ kind: 'catmullRom', params: { p0, p1, p2, p3, alpha } }));
}

/**
 * Uniform cubic B-spline segment over four control points (the paper's `bSpline`); it does not
 * pass through them: `C(0) = (p0 + 4 p1 + p2) / 6`.
 * @example
 * sample(bSpline(numberInterp, 0, 6, 0, 6), baseWith(4)); // [4, 3.6875, 3, 2.3125, 2]
 */
export function bSpline<A>(I: Interp<A>, p0: NoInfer<A>, p1: NoInfer<A>, p2: NoInfer<A>, p3: NoInfer<A>): Stream<A> {
  checkDict('bSpline', I);
  checkPoints('bSpline', I, arguments.length - 1, ['p0', 'p1', 'p2', 'p3'], [p0, p1, p2, p3]);
  const s = registerSpline(pointwise((t) => bSplineAt(I, t, p0, p1, p2, p3), curveFill('bSpline', I, [p0, p1, p2, p3])), I, {
    quads: [[p0, p1, p2, p3]],
    knots: new Float64Array([1, 1, 1]),
    kind: 'bSpline',
    periodic: false,
  });
  return describeAs(s, () => ({ kind: 'bSpline', params: { p0, p1, p2, p3 } }));
}

/** Which spline a sliding window uses for each window of four points. */
export type WindowSegment = 'bSpline' | 'catmullRom';

/**
 * The paper's `buildSlidingWindow` (without the action: `map` it): a spline over every four
 * consecutive points, `k = n - 3` segments, with one global parameter (decision 3): base value
 * `t` falls in segment `i = clamp(floor(t * k), 0, k - 1)` at `u = t * k - i`.
 *
 * `options` (Catmull-Rom windows; see `splines.ts`): `alpha` 0 uniform (default), 0.5
 * centripetal, 1 chordal; `throughEnds: true` runs from the first point to the last (`n − 1`
 * segments, phantom end points as three.js makes them); `closed: true` (also for B-splines) joins
 * the last point to the first, `n` segments, periodic in `t` with period 1. With these, the
 * values equal three.js's `CatmullRomCurve3(points, closed, 'centripetal' | 'chordal')`.
 * Without options, today's curve.
 * @example
 * sample(slidingWindow(numberInterp, [0, 1, 2, 3, 4, 5, 6]), baseWith(8)); // [1, 1.5, 2, 2.5, 3, 3.5, 4, 4.5, 5]
 * sample(slidingWindow(numberInterp, [0, 2, 4], 'catmullRom', { throughEnds: true, alpha: 0.5 }), baseWith(2)); // [0, 2, 4]
 */
export function slidingWindow<A>(I: Interp<A>, points: readonly NoInfer<A>[], segment: WindowSegment = 'bSpline', options: SlidingWindowOptions = {}): Stream<A> {
  checkDict('slidingWindow', I);
  if (segment !== 'bSpline' && segment !== 'catmullRom') {
    throw new RangeError(`slidingWindow: segment must be 'bSpline' or 'catmullRom', got ${show(segment)}`);
  }
  if (typeof options !== 'object' || options === null) throw new TypeError(`slidingWindow: options must be an object, got ${show(options)}`);
  const alpha = checkAlpha('slidingWindow', I, options.alpha);
  const closed = options.closed ?? false;
  const throughEnds = options.throughEnds ?? false;
  if (typeof closed !== 'boolean') throw new TypeError(`slidingWindow: closed must be a boolean, got ${show(closed)}`);
  if (typeof throughEnds !== 'boolean') throw new TypeError(`slidingWindow: throughEnds must be a boolean, got ${show(throughEnds)}`);
  if (segment === 'bSpline' && (alpha !== 0 || throughEnds)) {
    throw new RangeError(`slidingWindow: alpha and throughEnds are options of 'catmullRom' windows, got segment 'bSpline' with ${show(options)}`);
  }
  if (closed && throughEnds) throw new RangeError('slidingWindow: throughEnds is for open windows (a closed one passes through every point)');
  const min = closed || throughEnds ? 2 : 4;
  if (!Array.isArray(points) || points.length < min) {
    throw new RangeError(`slidingWindow: needs at least ${min} points, got ${Array.isArray(points) ? points.length : show(points)}`);
  }
  checkSize('slidingWindow', 'the number of points', points.length);
  if (I.check) for (let j = 0; j < points.length; j++) I.check('slidingWindow', `points[${j}]`, points[j], j > 0 ? points[0] : undefined);
  const describeWindow = () => {
    const params: Record<string, unknown> = { points: points.length, segment };
    if (alpha !== 0) params.alpha = alpha;
    if (closed) params.closed = true;
    if (throughEnds) params.throughEnds = true;
    return { kind: 'slidingWindow', params };
  };
  if (alpha !== 0 || closed || throughEnds) {
    const w = windowSpline(I, points.slice() as A[], segment, alpha, closed, throughEnds);
    const s = pointwise(w.at, w.fill);
    registerSpline(s, I, w);
    return describeAs(s, describeWindow);
  }
  const P = points.slice() as A[];
  const k = P.length - 3;
  const at = segment === 'bSpline' ? bSplineAt : catmullRomAt;
  const quads: [A, A, A, A][] = [];
  for (let i = 0; i < k; i++) quads.push([P[i] as A, P[i + 1] as A, P[i + 2] as A, P[i + 3] as A]);
  return describeAs(registerSpline(pointwise(
    (t) => {
      const s = t * k;
      const i = Math.min(k - 1, Math.max(0, Math.floor(s)));
      return at(I, s - i, P[i] as A, P[i + 1] as A, P[i + 2] as A, P[i + 3] as A);
    },
    curveFill(segment === 'bSpline' ? 'windowBSpline' : 'windowCatmullRom', I, P),
  ), I, { quads, knots: new Float64Array(3 * k).fill(1), kind: segment, periodic: false }), describeWindow);
}

/** What `derivative` and `arcLength` know of a spline stream: its windows and knot intervals. */
export interface SplineInfo<A> {
  readonly dict: Interp<A>;
  readonly quads: readonly (readonly A[])[];
  readonly knots: Float64Array;
  readonly kind: 'bSpline' | 'catmullRom' | 'bezier';
  readonly periodic: boolean;
}

const splines = new WeakMap<object, SplineInfo<unknown>>();

function registerSpline<A>(s: Stream<A>, dict: Interp<A>, w: Omit<SplineInfo<A>, 'dict'>): Stream<A> {
  splines.set(s, { dict, quads: w.quads, knots: w.knots, kind: w.kind, periodic: w.periodic } as SplineInfo<unknown>);
  return s;
}

/** The windows of a stream made by `bezier`, `catmullRom`, `bSpline` or `slidingWindow`, else `undefined`. */
export function splineInfo<A>(x: Stream<A>): SplineInfo<A> | undefined {
  return splines.get(x) as SplineInfo<A> | undefined;
}

function checkDict(fn: string, I: unknown): void {
  checkDictionary(fn, 'the first argument', I);
}

/**
 * The checks of a generator's control points: all `names.length` of them given (`given` counts
 * the arguments after the dictionary), each valid for the dictionary and shaped like the first.
 */
function checkPoints<A>(fn: string, I: Interp<A>, given: number, names: readonly string[], points: readonly A[]): void {
  if (given < names.length) {
    throw new TypeError(`${fn}: needs ${names.length} control points (${names.join(', ')}) after the dictionary, got ${Math.max(0, given)}`);
  }
  const check = I.check;
  if (check) for (let j = 0; j < points.length; j++) check(fn, names[j] as string, points[j], j > 0 ? points[0] : undefined);
}

