/**
 * Arc length and constant speed over any metric: `arcLength(x, D)` measures a pointwise stream
 * on `[0, 1]` with the dictionary's `distance`, and `constantSpeed(x, D)` reparameterises it so
 * that equal steps of the base cover equal distances (equal rotation angles for quaternions,
 * equal ΔE_OK for OKLab colours).
 *
 * Method (adaptive chord refinement with Richardson extrapolation, the metric analogue of
 * adaptive Simpson): `[0, 1]` starts as 16 equal intervals (so closed loops, whose end chord is
 * 0, are not missed); an interval of chord `L1` is split at its midpoint into chords of sum
 * `L2`. For a curve with continuous curvature the chord sum's error falls by 4 per halving, so
 * `(L2 − L1) / 3` estimates the error of `L2` and `L2 + (L2 − L1) / 3` is the extrapolated
 * length. An interval is accepted when that estimate is within its share of the budget
 * (`tolerance / 4` spread over `[0, 1]` by parameter width) and, for the tables that
 * `constantSpeed` and `arcLengthTable` invert, its two halves differ from an even split by at
 * most `tolerance / 4` (so linear interpolation inside a half inverts the length to
 * about `tolerance / 16`); intervals narrower than 2⁻³⁰ are accepted as they are (a kink or a
 * discontinuity: the stream's own, not resolvable by refinement). The even-split test makes the
 * table grow as `1/√tolerance` (about 26 000 nodes for the uneven helix of the tests at the
 * default): the price of a per-frame inversion that is one binary search and one division.
 *
 * What the tolerance means: for every base value `u` in `[0, 1]`, the arc length of `x` from
 * `x(0)` to `constantSpeed(x, D)` at `u` differs from `u · L` (`L` the true length) by at most
 * `tolerance`, in the metric's units (so radians for quaternions), and `arcLength` is within
 * `tolerance / 4` of `L`. Like every adaptive quadrature, the bound rests on the error estimate,
 * which holds for curves that are C² between the refinement's nodes (all splines here; a
 * stream that oscillates faster than the initial 16 intervals can fool it). The default tolerance
 * is `1e-7` times the chord sum of the 16 initial intervals (so relative to the size of the curve).
 *
 * Laws (tested): a straight line, a circle arc, a helix against their closed-form lengths;
 * against three.js's `getPointAt`/`getSpacedPoints` with `arcLengthDivisions` raised; composing
 * with `ease` eases along the curve (`ease(constantSpeed(x, D), e)` at `u` is at arc length
 * `e(u) · L`); base values outside `[0, 1]` continue with the end segments' slope (a periodic
 * spline stream, such as a closed `slidingWindow`, wraps with period 1 instead).
 * @module
 */
import { checkFinite, show } from '../errors.js';
import type { Metric } from '../interp/structure.js';
import { kernelOf } from './kernel.js';
import { splineInfo } from './generators.js';
import { checkStream, pointwise, type Base, type NumericArray, type Stream } from './stream.js';

/** Options of {@link arcLength} and {@link constantSpeed}. */
export interface ArcLengthOptions {
  /**
   * The error bound, absolute, in the metric's units (see the module notes). Defaults to `1e-7`
   * times the curve's coarse length (its chord sum over 16 equal intervals).
   */
  readonly tolerance?: number;
}

/** The arc-length table of a stream: parameter nodes and the cumulative length at each. */
export interface ArcLengthTable {
  /** Parameter nodes, increasing from 0 to 1. */
  readonly t: Float64Array;
  /** Cumulative arc length at each node (`s[0] = 0`, the last is the total length). */
  readonly s: Float64Array;
  /** The total length. */
  readonly length: number;
}

const INITIAL = 16;
const MIN_WIDTH = 2 ** -30;

function check<A>(fn: string, x: Stream<A>, D: Metric<A>, options: ArcLengthOptions | undefined): { point: (t: number) => A; tolerance: number | undefined } {
  checkStream(fn, 'x', x);
  const point = x.point;
  if (typeof point !== 'function') throw new TypeError(`${fn}: x must be a pointwise stream (a generator, map or ease of one), got ${show(x)}`);
  if (typeof D !== 'object' || D === null || typeof (D as { distance?: unknown }).distance !== 'function') {
    throw new TypeError(`${fn}: the dictionary must have a metric (distance(a, b)), got ${show(D)}`);
  }
  const tol = options?.tolerance;
  if (tol !== undefined) {
    checkFinite(fn, 'tolerance', tol);
    if (!(tol > 0)) throw new RangeError(`${fn}: tolerance must be positive, got ${show(tol)}`);
  }
  return { point, tolerance: tol };
}

/**
 * Builds the arc-length table of `x` on `[0, 1]` over the metric `D` (see the module notes for
 * the method and what `tolerance` means).
 * @example
 * arcLengthTable(linear(vec2Interp, [0, 0], [3, 4]), vec2Interp).length; // ≈ 5
 */
export function arcLengthTable<A>(x: Stream<A>, D: Metric<A>, options?: ArcLengthOptions): ArcLengthTable {
  const { point, tolerance } = check('arcLengthTable', x, D, options);
  return buildTable('arcLengthTable', point, D, tolerance, true);
}

function buildTable<A>(fn: string, point: (t: number) => A, D: Metric<A>, tolerance: number | undefined, invert: boolean): ArcLengthTable {
  const d = D.distance;
  const ts: number[] = [];
  const ps: A[] = [];
  for (let i = 0; i <= INITIAL; i++) {
    ts.push(i / INITIAL);
    ps.push(point(i / INITIAL));
  }
  let coarse = 0;
  for (let i = 0; i < INITIAL; i++) coarse += d(ps[i] as A, ps[i + 1] as A);
  if (!Number.isFinite(coarse)) throw new RangeError(`${fn}: the stream's distances are not finite (coarse length ${coarse})`);
  const tol = tolerance ?? 1e-7 * coarse;
  const T: number[] = [0];
  const S: number[] = [0];
  let total = 0;
  // Depth-first refinement, left to right, so nodes come out in order.
  const stack: { a: number; b: number; pa: A; pb: A; chord: number }[] = [];
  for (let i = INITIAL - 1; i >= 0; i--) {
    stack.push({ a: ts[i] as number, b: ts[i + 1] as number, pa: ps[i] as A, pb: ps[i + 1] as A, chord: d(ps[i] as A, ps[i + 1] as A) });
  }
  while (stack.length > 0) {
    const { a, b, pa, pb, chord } = stack.pop() as (typeof stack)[number];
    const m = 0.5 * (a + b);
    const pm = point(m);
    const c1 = d(pa, pm);
    const c2 = d(pm, pb);
    const l2 = c1 + c2;
    const err = (l2 - chord) / 3;
    const budget = (tol / 4) * (b - a);
    if ((Math.abs(err) <= budget && (!invert || Math.abs(c1 - c2) <= tol / 2)) || b - a <= MIN_WIDTH || tol === 0) {
      // Accept: the halves with the extrapolated correction spread over them by length.
      const k = l2 > 0 ? 1 + err / l2 : 1;
      total += c1 * k;
      T.push(m);
      S.push(total);
      total += c2 * k;
      T.push(b);
      S.push(total);
    } else {
      stack.push({ a: m, b, pa: pm, pb, chord: c2 });
      stack.push({ a, b: m, pa, pb: pm, chord: c1 });
    }
  }
  return { t: Float64Array.from(T), s: Float64Array.from(S), length: total };
}

/**
 * The arc length of the pointwise stream `x` over `t ∈ [0, 1]`, measured with `D.distance`
 * (radians of rotation for quaternions). Within `tolerance / 4` (see the module notes).
 * @example
 * arcLength(linear(vec2Interp, [0, 0], [3, 4]), vec2Interp); // ≈ 5
 * arcLength(linear(quatSlerp, [1, 0, 0, 0], [0, 0, 0, 1]), quatSlerp); // ≈ 3.141592653589793
 */
export function arcLength<A>(x: Stream<A>, D: Metric<A>, options?: ArcLengthOptions): number {
  const { point, tolerance } = check('arcLength', x, D, options);
  return buildTable('arcLength', point, D, tolerance, false).length;
}

/** The parameter at which the arc length is `u · L`, by binary search and linear interpolation. */
function inverter(table: ArcLengthTable, periodic: boolean): (u: number) => number {
  const { t: T, s: S, length: L } = table;
  const n = T.length - 1;
  if (!(L > 0)) return (u) => u; // a constant stream: any parameter is at length 0
  const slope0 = ((T[1] as number) - (T[0] as number)) / ((S[1] as number) - (S[0] as number) || 1);
  const slope1 = ((T[n] as number) - (T[n - 1] as number)) / ((S[n] as number) - (S[n - 1] as number) || 1);
  const inside = (s: number): number => {
    let lo = 0;
    let hi = n;
    while (hi - lo > 1) {
      const mid = (lo + hi) >> 1;
      if ((S[mid] as number) <= s) lo = mid;
      else hi = mid;
    }
    const s0 = S[lo] as number;
    const ds = (S[hi] as number) - s0;
    const t0 = T[lo] as number;
    return ds > 0 ? t0 + ((T[hi] as number) - t0) * ((s - s0) / ds) : t0;
  };
  if (periodic) {
    return (u) => {
      const f = Math.floor(u);
      const r = u - f;
      return r === 0 ? u : f + inside(r * L);
    };
  }
  return (u) => {
    if (u <= 0) return u === 0 ? 0 : u * L * slope0;
    if (u >= 1) return u === 1 ? 1 : 1 + (u - 1) * L * slope1;
    return inside(u * L);
  };
}

/**
 * `x` reparameterised by arc length over the metric `D`: at base value `u` it is at arc length
 * `u · L` from `x(0)`, within `tolerance` (see the module notes), so equal base steps cover equal
 * distances (equal rotation angles for quaternions). `ease(constantSpeed(x, D), e)` eases along
 * the curve. A numeric stream with a kernel keeps one (`sampleInto`): the reparameterised base
 * goes to `x`'s kernel through a reused buffer. The table is built once, here.
 * @example
 * const x = constantSpeed(linear(numberInterp, 0, 10), numberInterp);
 * sample(x, baseWith(4)); // ≈ [0, 2.5, 5, 7.5, 10]
 */
export function constantSpeed<A>(x: Stream<A>, D: Metric<A>, options?: ArcLengthOptions): Stream<A> {
  const { point, tolerance } = check('constantSpeed', x, D, options);
  const table = buildTable('constantSpeed', point, D, tolerance, true);
  const periodic = isPeriodic(x);
  const tOf = inverter(table, periodic);
  const kernel = x.fill ? kernelOf(x.fill) : undefined;
  const extras: { fill?: (base: Base, out: NumericArray, offset: number, stride: number) => void; width?: number } = {};
  if (kernel && x.width !== undefined) {
    let scratch = new Float64Array(0);
    extras.fill = (base, out, offset, stride) => {
      if (scratch.length !== base.length) scratch = new Float64Array(base.length);
      for (let i = 0; i < base.length; i++) scratch[i] = tOf(base[i] as number);
      kernel(scratch, out, offset, stride);
    };
    extras.width = x.width;
  }
  const y = pointwise((u) => point(tOf(u)), extras);
  if (periodic) periodicStreams.add(y);
  return y;
}

const periodicStreams = new WeakSet<object>();

/**
 * Whether `x` is known to be periodic with period 1: a closed `slidingWindow`, or
 * `constantSpeed` of one. (`pathRotation` closes its frame for these by default.)
 */
export function isPeriodic(x: Stream<unknown>): boolean {
  return (splineInfo(x)?.periodic ?? false) || periodicStreams.has(x);
}
