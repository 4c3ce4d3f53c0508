/**
 * Catmull-Rom in all three parameterisations (uniform `alpha = 0`, centripetal `0.5`, chordal
 * `1`), closed windows and windows through their end points: the options of `catmullRom` and
 * `slidingWindow`.
 *
 * The curve through `p1` (u = 0) and `p2` (u = 1) of a window `p0..p3` uses the knot intervals
 * `dt_i = distance(p_i, p_{i+1})^alpha` and the Barry–Goldman pyramid with `interp` at every
 * level, so it works for any dictionary with a metric (for `alpha = 0`, any dictionary). As in
 * three.js's `CatmullRomCurve3`, an interval below 1e-4 (repeated points) is replaced: the middle
 * one by 1, an outer one by the middle one. `throughEnds` adds the phantom points `2 p0 − p1` and
 * `2 p_{n−1} − p_{n−2}` (as `interp(2, p1, p0)`), so the curve runs from the first point to the
 * last one; `closed` joins the last point to the first and makes the stream periodic in its
 * parameter (period 1). These are three.js's constructions, value for value.
 *
 * Laws (tested): a window passes through `p1` at u = 0 and `p2` at u = 1 (exactly: `interp`'s
 * endpoint and identity laws); `alpha = 0` is today's uniform `catmullRomAt`; over vector
 * dictionaries the values equal three.js's `CatmullRomCurve3` (`centripetal`, `chordal`, and
 * `catmullrom` with tension 0.5 for uniform), open and closed, to 1e-12 relative; the kernels
 * (`sampleInto`) agree with the pyramid to 1e-12.
 * @module
 */
import { show } from '../errors.js';
import type { Interp } from '../interp/interp.js';
import type { Metric } from '../interp/structure.js';
import { segmentTableFill, type FillExtras } from './fill.js';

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

/** Options of `catmullRom` and `slidingWindow`'s Catmull-Rom windows. */
export interface CatmullRomOptions {
  /**
   * Knot exponent: 0 uniform (the default, the paper's curve), 0.5 centripetal (three.js's default,
   * no cusps or self-intersections within a segment), 1 chordal. Any value in [0, 1]; above 0 the
   * dictionary needs a `distance`.
   */
  readonly alpha?: number;
}

/** Options of `slidingWindow`. */
export interface SlidingWindowOptions extends CatmullRomOptions {
  /** Joins the last point to the first: `n` segments over `n` points, periodic with period 1. */
  readonly closed?: boolean;
  /**
   * Catmull-Rom only, open windows: passes through the first and last points (phantom end points
   * `2 p0 − p1` and `2 p_{n−1} − p_{n−2}`, `n − 1` segments), as three.js's `CatmullRomCurve3`.
   */
  readonly throughEnds?: boolean;
}

/** The three knot intervals of a window, with three.js's guard for repeated points. */
export function knotIntervals<A>(D: Metric<A>, alpha: number, p0: A, p1: A, p2: A, p3: A, out: Float64Array): Float64Array {
  let dt0 = D.distance(p0, p1) ** alpha;
  let dt1 = D.distance(p1, p2) ** alpha;
  let dt2 = D.distance(p2, p3) ** alpha;
  if (dt1 < 1e-4) dt1 = 1;
  if (dt0 < 1e-4) dt0 = dt1;
  if (dt2 < 1e-4) dt2 = dt1;
  out[0] = dt0;
  out[1] = dt1;
  out[2] = dt2;
  return out;
}

/**
 * The Barry–Goldman pyramid of a non-uniform Catmull-Rom window with knot intervals
 * `dt0, dt1, dt2`, from `p1` (u = 0) to `p2` (u = 1), with `interp` at every level. With all
 * three intervals 1 it is {@link catmullRomAt}'s uniform curve.
 * @example
 * catmullRomKnotsAt(numberInterp, 0.5, 0, 1, 2, 3, 1, 1, 1); // 1.5
 */
export function catmullRomKnotsAt<A>(I: Interp<A>, u: number, p0: A, p1: A, p2: A, p3: A, dt0: number, dt1: number, dt2: number): A {
  const f = I.interp;
  // Knots t0 = -dt0, t1 = 0, t2 = dt1, t3 = dt1 + dt2; the parameter is t = u·dt1.
  const t = u * dt1;
  const a1 = f((t + dt0) / dt0, p0, p1);
  const a2 = f(u, p1, p2);
  const a3 = f((t - dt1) / dt2, p2, p3);
  const b1 = f((t + dt0) / (dt0 + dt1), a1, a2);
  const b2 = f(t / (dt1 + dt2), a2, a3);
  return f(u, b1, b2);
}

/** Power-basis coefficients of one component of a non-uniform Catmull-Rom window (three.js's Hermite form). */
export function catmullRomCoefficients(x0: number, x1: number, x2: number, x3: number, dt0: number, dt1: number, dt2: number, C: Float64Array, at: number): void {
  const m1 = ((x1 - x0) / dt0 - (x2 - x0) / (dt0 + dt1) + (x2 - x1) / dt1) * dt1;
  const m2 = ((x2 - x1) / dt1 - (x3 - x1) / (dt1 + dt2) + (x3 - x2) / dt2) * dt1;
  C[at] = x1;
  C[at + 1] = m1;
  C[at + 2] = -3 * x1 + 3 * x2 - 2 * m1 - m2;
  C[at + 3] = 2 * x1 - 2 * x2 + m1 + m2;
}

function bSplineCoefficients(p0: number, p1: number, p2: number, p3: number, C: Float64Array, at: number): void {
  C[at] = (p0 + 4 * p1 + p2) / 6;
  C[at + 1] = 0.5 * (p2 - p0);
  C[at + 2] = 0.5 * (p0 + p2) - p1;
  C[at + 3] = (p3 - p0 + 3 * (p1 - p2)) / 6;
}

/** Checks `alpha` and that the dictionary has a metric when it is needed; returns `alpha`. */
export function checkAlpha(fn: string, I: unknown, alpha: unknown): number {
  if (alpha === undefined) return 0;
  if (typeof alpha !== 'number' || !(alpha >= 0 && alpha <= 1)) throw new RangeError(`${fn}: alpha must be a number in [0, 1], got ${show(alpha)}`);
  if (alpha > 0 && typeof (I as { distance?: unknown }).distance !== 'function') {
    throw new TypeError(`${fn}: alpha ${alpha} needs a dictionary with a metric (distance(a, b)), got ${show(I)}`);
  }
  return alpha;
}

/** A spline over windows: the evaluator, its kernel, its segments (for tangents and arc length). */
export interface WindowSpline<A> {
  readonly at: (t: number) => A;
  readonly fill: FillExtras;
  /** The windows' four points each, and their knot intervals (all 1 when uniform). */
  readonly quads: readonly (readonly [A, A, A, A])[];
  readonly knots: Float64Array;
  readonly kind: 'bSpline' | 'catmullRom';
  readonly periodic: boolean;
}

/**
 * Builds the windows of `points` (after the checks of `slidingWindow`): open (`n − 3` windows),
 * through the ends (`n − 1`) or closed (`n`), each a Catmull-Rom window with knot exponent
 * `alpha` or a uniform B-spline window.
 */
export function windowSpline<A>(I: Interp<A>, points: readonly A[], kind: 'bSpline' | 'catmullRom', alpha: number, closed: boolean, throughEnds: boolean): WindowSpline<A> {
  const n = points.length;
  const quads: [A, A, A, A][] = [];
  if (closed) {
    for (let i = 0; i < n; i++) quads.push([points[(i - 1 + n) % n] as A, points[i] as A, points[(i + 1) % n] as A, points[(i + 2) % n] as A]);
  } else {
    const P = throughEnds ? [I.interp(2, points[1] as A, points[0] as A), ...points, I.interp(2, points[n - 2] as A, points[n - 1] as A)] : points;
    for (let i = 0; i + 3 < P.length; i++) quads.push([P[i] as A, P[i + 1] as A, P[i + 2] as A, P[i + 3] as A]);
  }
  const k = quads.length;
  const knots = new Float64Array(3 * k).fill(1);
  if (kind === 'catmullRom' && alpha > 0) {
    const D = I as unknown as Metric<A>;
    const tmp = new Float64Array(3);
    for (let j = 0; j < k; j++) {
      const q = quads[j] as [A, A, A, A];
      knotIntervals(D, alpha, q[0], q[1], q[2], q[3], tmp);
      knots.set(tmp, 3 * j);
    }
  }
  const uniform = kind === 'bSpline' || alpha === 0;
  const segAt = (j: number, u: number): A => {
    const q = quads[j] as [A, A, A, A];
    if (kind === 'bSpline') return bSplineAt(I, u, q[0], q[1], q[2], q[3]);
    if (uniform) return catmullRomAt(I, u, q[0], q[1], q[2], q[3]);
    return catmullRomKnotsAt(I, u, q[0], q[1], q[2], q[3], knots[3 * j] as number, knots[3 * j + 1] as number, knots[3 * j + 2] as number);
  };
  const at = closed
    ? (t: number): A => {
        const s = t * k;
        const f = Math.floor(s);
        let j = f % k;
        if (j < 0) j += k;
        return segAt(j, s - f);
      }
    : (t: number): A => {
        const s = t * k;
        const j = Math.min(k - 1, Math.max(0, Math.floor(s)));
        return segAt(j, s - j);
      };
  const fill = segmentTableFill(
    I,
    quads,
    (j, _k, p, C, off) => {
      if (kind === 'bSpline') bSplineCoefficients(p[0] as number, p[1] as number, p[2] as number, p[3] as number, C, off);
      else catmullRomCoefficients(p[0] as number, p[1] as number, p[2] as number, p[3] as number, knots[3 * j] as number, knots[3 * j + 1] as number, knots[3 * j + 2] as number, C, off);
    },
    closed,
  );
  return { at, fill, quads, knots, kind, periodic: closed };
}
