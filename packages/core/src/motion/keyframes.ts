/**
 * Keyframes for one property, as the Web Animations API computes them: `keyframes(I, frames)`
 * is a pointwise stream whose value at base value `p` is the spec's *effect value of a keyframe
 * effect* at iteration progress `p` (Web Animations 1, §4.4 "The effect value of a keyframe
 * effect"), with `I.interp` as the interpolation procedure.
 *
 * The model, step by step:
 * - Offsets (`at`) lie in [0, 1] and never decrease. Missing offsets are computed as
 *   Web Animations computes them: the first keyframe gets 0, the last 1, and a run of keyframes
 *   without offsets between two with offsets is spread evenly between them.
 * - The keyframes with `at` 0 and 1 must exist (Web Animations would add a neutral keyframe
 *   holding the element's underlying value; a stream has none, so this is an error here).
 * - Segment: at `p` in [0, 1), the segment runs from the last keyframe with offset `<= p` (and
 *   `< 1`) to the next one. Its distance `(p - start) / (end - start)` goes through the `ease`
 *   of the keyframe the segment starts at (the last keyframe's `ease` is never used).
 * - Jumps: two keyframes at one offset make a jump; at exactly that offset the later keyframe
 *   wins (the value is right-continuous), as in Web Animations.
 * - Outside [0, 1] (what an overshooting effect easing such as `ease(x, easings.backOut)` feeds
 *   it), the first or last segment extrapolates: its distance goes below 0 or above 1, through
 *   that segment's easing, then through `I.interp`. When several keyframes share offset 0, every
 *   `p < 0` gives the first keyframe's value; when several share offset 1, every `p >= 1` gives
 *   the last one's.
 *
 * Laws (property-tested in `tests/unit/motion/keyframes.test.ts`):
 * - a keyframe with offset `o` that is the last one at `o` (and `o < 1`) is the value at `o`
 *   (exactly, when its ease maps 0 to 0); the last keyframe is the value at 1;
 * - two keyframes `{ value: a }, { value: b }` with no easing equal `linear(I, a, b)` everywhere;
 * - on a segment, the value is `I.interp(ease(u), a, b)` with `u` the distance in that segment;
 * - seeking is O(log k) for k keyframes (a binary search over a segment table; ascending bases
 *   walk it, O(1) per base value);
 * - over a flat dictionary (`numberInterp`, `vec2Interp` … `vec4Interp`, `color4Interp(numberInterp)`)
 *   the stream has a kernel, so `sampleInto` and `createTimeline` use it; the kernel writes
 *   exactly the numbers `sample` gives (the same `lerp`, the same branches).
 *
 * Differences from browsers: browsers interpolate numbers as `a + (b - a) * p`, Kinema's
 * dictionaries with the two-sided `lerp` (exact at both ends); the two differ by an ulp or so.
 * @module
 */
import { checkFunction, show } from '../errors.js';
import type { Interp } from '../interp/interp.js';
import { describeAs } from '../stream/described.js';
import type { Easing } from '../stream/ease.js';
import { easingInPlace, type EasingInPlace } from '../stream/easing-in-place.js';
import { markKernel, type BaseLike } from '../stream/kernel.js';
import { pointwise, type NumericArray, type Stream } from '../stream/stream.js';

/** One keyframe: a value, its offset in [0, 1] (computed when missing), the easing to the next. */
export interface Keyframe<A> {
  /** Offset in [0, 1]; when missing, spaced as Web Animations computes it. */
  readonly at?: number;
  /** The value at this keyframe. */
  readonly value: A;
  /** Shapes the segment from this keyframe to the next (default linear). */
  readonly ease?: Easing;
}

/** The computed offsets of `frames` (validated), as Web Animations computes missing ones. */
function computedOffsets(fn: string, frames: readonly Keyframe<unknown>[]): number[] {
  const n = frames.length;
  const o = new Array<number>(n);
  let previous = -Infinity;
  for (let i = 0; i < n; i++) {
    const f: unknown = frames[i];
    if (typeof f !== 'object' || f === null || !('value' in f)) {
      throw new TypeError(`${fn}: keyframe ${i} must be an object { at?, value, ease? }, got ${show(f)}`);
    }
    const k = f as Keyframe<unknown>;
    if (k.ease !== undefined) checkFunction(fn, `keyframe ${i}'s ease`, k.ease);
    const at: unknown = k.at;
    if (at === undefined) {
      o[i] = NaN;
      continue;
    }
    if (typeof at !== 'number' || !(at >= 0 && at <= 1)) {
      throw new RangeError(`${fn}: keyframe ${i}'s offset must be a number in [0, 1], got ${show(at)}`);
    }
    if (at < previous) {
      throw new RangeError(`${fn}: offsets must not decrease, but keyframe ${i} has ${show(at)} after ${show(previous)}`);
    }
    previous = at;
    o[i] = at;
  }
  if (Number.isNaN(o[0])) o[0] = 0;
  if (Number.isNaN(o[n - 1])) o[n - 1] = 1;
  if (o[0] !== 0) {
    throw new RangeError(
      `${fn}: the first keyframe's offset must be 0, got ${show(o[0])} (Web Animations would start from the underlying value, which a stream does not have)`,
    );
  }
  if (o[n - 1] !== 1) {
    throw new RangeError(
      `${fn}: the last keyframe's offset must be 1, got ${show(o[n - 1])} (Web Animations would end on the underlying value, which a stream does not have)`,
    );
  }
  // Runs of missing offsets, spread evenly between the known ones around them.
  for (let a = 0; a < n - 1; ) {
    let b = a + 1;
    while (Number.isNaN(o[b])) b++;
    const oa = o[a] as number, ob = o[b] as number, m = b - a;
    for (let i = a + 1; i < b; i++) o[i] = oa + ((ob - oa) * (i - a)) / m;
    a = b;
  }
  return o;
}

/**
 * The segment table of a keyframe list: the segments a progress value can fall in (consecutive
 * keyframes with different offsets), in order, with strictly increasing starts.
 */
interface Segments {
  /** Start offsets. */
  readonly S: Float64Array;
  /** Widths (end offset - start offset, > 0). */
  readonly W: Float64Array;
  /** Index of the keyframe each segment starts at. */
  readonly from: Int32Array;
  /** Easing of each segment, `null` when linear. */
  readonly E: (Easing | null)[];
  /** Several keyframes at offset 0 (every p < 0 gives the first one). */
  readonly holdFirst: boolean;
  /** Several keyframes at offset 1 (every p >= 1 gives the last one). */
  readonly holdLast: boolean;
}

function segmentsOf(offsets: readonly number[], frames: readonly Keyframe<unknown>[]): Segments {
  const n = offsets.length;
  const S: number[] = [], W: number[] = [], from: number[] = [], E: (Easing | null)[] = [];
  for (let i = 0; i + 1 < n; i++) {
    const a = offsets[i] as number, b = offsets[i + 1] as number;
    if (b > a) {
      S.push(a);
      W.push(b - a);
      from.push(i);
      E.push((frames[i] as Keyframe<unknown>).ease ?? null);
    }
  }
  return {
    S: Float64Array.from(S),
    W: Float64Array.from(W),
    from: Int32Array.from(from),
    E,
    holdFirst: offsets[1] === 0,
    holdLast: offsets[n - 2] === 1,
  };
}

/** The segment `p` falls in (see the module notes): a binary search, O(log k). */
function segmentAt(S: Float64Array, p: number): number {
  const last = S.length - 1;
  if (!(p >= (S[1] ?? Infinity))) return 0; // p < second start, p < 0 or NaN
  if (p >= (S[last] as number)) return last;
  let lo = 1, hi = last; // S[lo] <= p < S[hi]
  while (hi - lo > 1) {
    const mid = (lo + hi) >> 1;
    if ((S[mid] as number) <= p) lo = mid;
    else hi = mid;
  }
  return lo;
}

/**
 * Keyframes for one property, following the Web Animations keyframe model (see the module notes):
 * offsets in [0, 1] that never decrease (missing ones spaced as Web Animations computes them),
 * one easing per segment, jumps where two keyframes share an offset, extrapolation along the first
 * or last segment outside [0, 1]. Generic over the dictionary: numbers, vectors, quaternions
 * (`quatSlerp`), colours (`oklabInterp`), structs. Over a flat dictionary it has a kernel.
 *
 * Needs at least two keyframes, the first at offset 0 and the last at 1 (given or computed).
 * @example
 * const x = keyframes(numberInterp, [{ value: 0 }, { at: 0.25, value: 100 }, { value: 50 }]);
 * sample(x, [0, 0.125, 0.25, 0.625, 1]); // [0, 50, 100, 75, 50]
 * const jump = keyframes(numberInterp, [{ value: 0 }, { at: 0.5, value: 1 }, { at: 0.5, value: 5 }, { value: 6 }]);
 * sample(jump, [0.25, 0.5, 0.75]); // [0.5, 5, 5.5]
 */
export function keyframes<A>(I: Interp<A>, frames: readonly Keyframe<NoInfer<A>>[]): Stream<A> {
  const fn = 'keyframes';
  if (typeof I !== 'object' || I === null || typeof (I as { interp?: unknown }).interp !== 'function') {
    throw new TypeError(`${fn}: the first argument must be an Interp dictionary ({ interp(t, a, b) }), got ${show(I)}`);
  }
  if (!Array.isArray(frames)) throw new TypeError(`${fn}: frames must be an array of keyframes, got ${show(frames)}`);
  if (frames.length < 2) {
    throw new RangeError(`${fn}: needs at least 2 keyframes (a stream has no underlying value to start or end on), got ${frames.length}`);
  }
  const offsets = computedOffsets(fn, frames);
  const seg = segmentsOf(offsets, frames);
  const values = frames.map((f) => f.value) as A[];
  const first = values[0] as A;
  const lastValue = values[values.length - 1] as A;
  const { S, W, from, E, holdFirst, holdLast } = seg;
  const M = S.length;
  // One prepared interpolation per segment (a slerp angle, a colour conversion done once).
  const P = new Array<(u: number) => A>(M);
  for (let m = 0; m < M; m++) {
    const a = values[from[m] as number] as A;
    const b = values[(from[m] as number) + 1] as A;
    P[m] = I.prepare ? I.prepare(a, b) : (u: number) => I.interp(u, a, b);
  }
  const point = (p: number): A => {
    if (holdFirst && p < 0) return first;
    if (holdLast && p >= 1) return lastValue;
    const m = M === 1 ? 0 : segmentAt(S, p);
    let u = (p - (S[m] as number)) / (W[m] as number);
    const e = E[m] as Easing | null;
    if (e !== null) u = e(u);
    return (P[m] as (u: number) => A)(u);
  };
  return describeAs(pointwise(point, I.flat ? keyframesFill(I, values, seg) : {}), () => ({
    kind: 'keyframes',
    params: { count: values.length, offsets },
    children: Array.from({ length: M }, (_, m) => {
      const i = from[m] as number;
      const e = E[m] as Easing | null;
      const params: Record<string, unknown> = { from: values[i], to: values[i + 1] };
      if (e !== null) params.ease = e;
      return { spec: { kind: 'segment', params }, window: [S[m] as number, (S[m] as number) + (W[m] as number)] as const };
    }),
  }));
}

/** The kernel over a flat dictionary: the same segment search and `lerp` as the generic path. */
function keyframesFill<A>(I: Interp<A>, values: readonly A[], seg: Segments): { fill: ReturnType<typeof markKernel>; width: number } {
  const flat = I.flat as NonNullable<Interp<A>['flat']>;
  const w = flat.size;
  const { S, W, from, E, holdFirst, holdLast } = seg;
  const M = S.length;
  // C[(m * w + k) * 3 + 0..2] = a, b, b - a of component k of segment m.
  const C = new Float64Array(M * w * 3);
  const va = new Float64Array(w), vb = new Float64Array(w);
  for (let m = 0; m < M; m++) {
    flat.write(values[from[m] as number] as A, va, 0);
    flat.write(values[(from[m] as number) + 1] as A, vb, 0);
    for (let k = 0; k < w; k++) {
      const c = (m * w + k) * 3;
      C[c] = va[k] as number;
      C[c + 1] = vb[k] as number;
      C[c + 2] = (vb[k] as number) - (va[k] as number);
    }
  }
  const F = new Float64Array(w), L = new Float64Array(w);
  flat.write(values[0] as A, F, 0);
  flat.write(values[values.length - 1] as A, L, 0);
  const eased = E.some((e) => e !== null);
  const A = E.map((e) => (e !== null ? (easingInPlace(e) ?? null) : null));
  const table: Table = { S, W, E, A, C, F, L, M, w, holdFirst, holdLast, eased, U: new Float64Array(1) };
  const kernel = w === 1 ? kf1 : kfN;
  return { fill: markKernel((base, out, offset, stride) => kernel(base, out, offset, stride, table)), width: w };
}

interface Table {
  readonly S: Float64Array;
  readonly W: Float64Array;
  readonly E: readonly (Easing | null)[];
  /** The in-place forms of the library's easings in `E` (called on `U`: no double crosses the call). */
  readonly A: readonly (EasingInPlace | null)[];
  readonly U: Float64Array;
  readonly C: Float64Array;
  readonly F: Float64Array;
  readonly L: Float64Array;
  readonly M: number;
  readonly w: number;
  readonly holdFirst: boolean;
  readonly holdLast: boolean;
  readonly eased: boolean;
}

/** The segment of `p`, starting from the previous one (ascending bases: O(1) per value). */
function walk(S: Float64Array, M: number, m: number, p: number): number {
  // p in segment m: S[m] <= p < S[m + 1] (segment 0 takes p < 0, the last takes p >= its start).
  if (m > 0 && !(p >= (S[m] as number))) return M === 1 ? 0 : segmentAt(S, p);
  if (m + 1 < M && p >= (S[m + 1] as number)) {
    // Most often the next segment; else search.
    if (m + 2 >= M || p < (S[m + 2] as number)) return m + 1;
    return segmentAt(S, p);
  }
  return m;
}

function kf1(base: BaseLike, out: NumericArray, offset: number, stride: number, T: Table): void {
  const { S, W, E, A, U, C, M, holdFirst, holdLast, eased } = T;
  const f0 = T.F[0] as number, l0 = T.L[0] as number;
  const n = base.length;
  let m = 0;
  for (let i = 0, o = offset; i < n; i++, o += stride) {
    const p = base[i] as number;
    if (holdFirst && p < 0) {
      out[o] = f0;
      continue;
    }
    if (holdLast && p >= 1) {
      out[o] = l0;
      continue;
    }
    m = walk(S, M, m, p);
    let u = (p - (S[m] as number)) / (W[m] as number);
    if (eased) {
      const a = A[m] as EasingInPlace | null;
      if (a !== null) {
        U[0] = u;
        a(U, 1);
        u = U[0] as number;
      } else {
        const e = E[m] as Easing | null;
        if (e !== null) u = e(u);
      }
    }
    const c = 3 * m;
    out[o] = u < 0.5 ? (C[c] as number) + (C[c + 2] as number) * u : (C[c + 1] as number) - (C[c + 2] as number) * (1 - u);
  }
}

function kfN(base: BaseLike, out: NumericArray, offset: number, stride: number, T: Table): void {
  const { S, W, E, A, U, C, F, L, M, w, holdFirst, holdLast, eased } = T;
  const n = base.length;
  let m = 0;
  for (let i = 0, o = offset; i < n; i++, o += stride) {
    const p = base[i] as number;
    if (holdFirst && p < 0) {
      for (let k = 0; k < w; k++) out[o + k] = F[k] as number;
      continue;
    }
    if (holdLast && p >= 1) {
      for (let k = 0; k < w; k++) out[o + k] = L[k] as number;
      continue;
    }
    m = walk(S, M, m, p);
    let u = (p - (S[m] as number)) / (W[m] as number);
    if (eased) {
      const a = A[m] as EasingInPlace | null;
      if (a !== null) {
        U[0] = u;
        a(U, 1);
        u = U[0] as number;
      } else {
        const e = E[m] as Easing | null;
        if (e !== null) u = e(u);
      }
    }
    if (u < 0.5) {
      for (let k = 0, c = 3 * w * m; k < w; k++, c += 3) out[o + k] = (C[c] as number) + (C[c + 2] as number) * u;
    } else {
      const s = 1 - u;
      for (let k = 0, c = 3 * w * m; k < w; k++, c += 3) out[o + k] = (C[c + 1] as number) - (C[c + 2] as number) * s;
    }
  }
}
