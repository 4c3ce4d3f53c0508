/**
 * Typed-array kernels for numeric generators (used by `sampleInto` and `createTimeline`). Present
 * when the dictionary has a flat layout (`numberInterp`, `vec2Interp`, `vec3Interp`, `vec4Interp`,
 * `color4Interp(numberInterp)`) or a bulk kernel of its own (`Interp.prepareFill`: quaternion
 * slerp, byte colours).
 *
 * How the kernels are fast: the factory converts the control points once into per-component
 * power-basis coefficients (the Bernstein, Catmull-Rom or B-spline matrix times the points), so a
 * sample costs one Horner evaluation per component; each width has its own monomorphic loop that
 * writes a whole frame at a time; the base has been validated before (one check per base value
 * in `sampleInto`, none for a `typedBase`), so the loops do no checks.
 *
 * Agreement with the generic path (`sample`, which runs the dictionary's pyramids): `linear` is
 * bit-exact (same formula, same branches); the cubic curves and windows agree within about 1e-15
 * relative to the magnitude of the control points, endpoints included (Horner in the power basis
 * and de Casteljau round differently; `sample` stays the reference for exact endpoints).
 * @module
 */
import type { Interp } from '../interp/interp.js';
import { markKernel, type BaseLike } from './kernel.js';
import type { Base, Fill, NumericArray } from './stream.js';

/** Fill extras for a stream (spread into `pointwise`). */
export type FillExtras = { fill?: Fill; width?: number };

const linears = new WeakMap<object, Float64Array>();

/**
 * The coefficients `[a0, b0, d0, a1, b1, d1, …]` (`d = b - a`, one triple per component) of a
 * `linear` kernel over a flat dictionary, else `undefined`. `createTimeline` evaluates such
 * bindings inline, with exactly the formula of `lerp`.
 */
export function linearCoefficientsOf(fill: Fill): Float64Array | undefined {
  return linears.get(fill);
}

/** Component-major flat values of `points` (`V[k * n + j]` is component `k` of point `j`). */
function flatten<A>(I: Interp<A>, points: readonly A[]): { V: Float64Array; w: number } {
  const flat = I.flat;
  if (!flat) throw new TypeError('flatten: the dictionary has no flat layout');
  const w = flat.size;
  const n = points.length;
  const V = new Float64Array(w * n);
  const tmp = new Float64Array(w);
  for (let j = 0; j < n; j++) {
    flat.write(points[j] as A, tmp, 0);
    for (let k = 0; k < w; k++) V[k * n + j] = tmp[k] as number;
  }
  return { V, w };
}

// ---------------------------------------------------------------------------------------------
// linear: C = [a0, b0, d0, a1, b1, d1, …] with d = b - a; exactly `lerp` per component.
//
// Which loops a bundle carries: a `linear` kernel runs the generic `linN` until `sampleInto`
// (the bulk driver) has run a kernel, which calls `provideLinearLoops` first; from then on each
// kernel runs the loop of its width (`lin1` … `lin4`). On a typed base split at 0.5, `lin1` runs
// the split loops, which `typedBase` provides (`markSplitBase`). Every loop writes exactly
// `lerp`, bit for bit, so this changes which code is bundled and how fast a kernel is, never a
// value: a program that only binds `linear` streams to a timeline (which evaluates their
// coefficients inline) carries none of the per-width loops. (A kernel's own first calls before
// `sampleInto` ran keep looking the loop up, one array read per call, until it is there.)

/** One of `linear`'s loops: writes the line with coefficients `C` (`w` components) on `base`. */
type LinearLoop = (base: BaseLike, out: NumericArray, offset: number, stride: number, C: Float64Array, w: number) => void;

/** The loops by width (index `w`; `linN` past 4), once `sampleInto` has run a kernel (see {@link provideLinearLoops}). */
let linearLoops: readonly LinearLoop[] | undefined;

/**
 * Called by `sampleInto` before it runs a kernel: `linear` kernels run the loop of their width
 * from then on (a call, not a module-level statement, so the module stays free of effects).
 */
export function provideLinearLoops(): void {
  linearLoops ??= [linN, lin1, lin2, lin3, lin4];
}

/** For the values of a typed base split at 0.5 (all below, then all at or above): the split index. */
const splits = new WeakMap<Float64Array, number>();

/** {@link splitLerp}, once a split typed base has been made (see {@link markSplitBase}). */
let splitLoops: typeof splitLerp | undefined;

/**
 * Records that the values of a typed base are below 0.5 before index `h` and at or above it from
 * there, so `lin1` runs the split loops on them; `typedBase` calls it (which is what brings those
 * loops into a bundle).
 */
export function markSplitBase(values: Float64Array, h: number): void {
  splits.set(values, h);
  splitLoops = splitLerp;
}

/** The linear kernel, for dictionaries with a flat layout or their own `prepareFill`. */
export function linearFill<A>(I: Interp<A>, a: A, b: A): FillExtras {
  if (I.prepareFill) {
    const k = I.prepareFill(a, b);
    return { fill: k.fill, width: k.width };
  }
  const flat = I.flat;
  if (!flat) return {};
  // The two points' layouts side by side (not `flatten`, so a program whose only generator is
  // `linear` does not carry it).
  const w = flat.size;
  const P = new Float64Array(2 * w);
  flat.write(a, P, 0);
  flat.write(b, P, w);
  const C = new Float64Array(3 * w);
  for (let k = 0; k < w; k++) {
    const x = P[k] as number;
    const y = P[w + k] as number;
    C[3 * k] = x;
    C[3 * k + 1] = y;
    C[3 * k + 2] = y - x;
  }
  // The loop of this width, looked up on each call until `sampleInto` has provided the loops.
  let loop: LinearLoop | undefined;
  const fill = markKernel((base, out, offset, stride) => ((loop ??= linearLoops?.[w]) ?? linN)(base, out, offset, stride, C, w));
  linears.set(fill, C);
  return { fill, width: w };
}

function lin1(base: BaseLike, out: NumericArray, offset: number, stride: number, C: Float64Array): void {
  const a = C[0] as number, b = C[1] as number, d = C[2] as number;
  const n = base.length;
  if (offset === 0 && stride === 1) {
    // Indexing both arrays by i lets the compiler drop work that a separate out index keeps.
    const h = base instanceof Float64Array ? splits.get(base) : undefined;
    if (h !== undefined) {
      // A typed base split at 0.5: each side of lerp in a loop of its own, no test per sample.
      (splitLoops as typeof splitLerp)(base as Float64Array, out, a, b, d, h, n);
      return;
    }
    // Both sides computed, then selected: a conditional move instead of a branch.
    for (let i = 0; i < n; i++) {
      const t = base[i] as number;
      const lo = a + d * t;
      const hi = b - d * (1 - t);
      out[i] = t < 0.5 ? lo : hi;
    }
    return;
  }
  for (let i = 0, o = offset; i < n; i++, o += stride) {
    const t = base[i] as number;
    out[o] = t < 0.5 ? a + d * t : b - d * (1 - t);
  }
}

/**
 * `lerp` on a base split at `h` (see {@link markSplitBase}). Float64Array → Float64Array (the
 * usual case) has a copy of its own, so its loads and stores stay monomorphic whatever other
 * arrays the kernels see.
 */
function splitLerp(base: Float64Array, out: NumericArray, a: number, b: number, d: number, h: number, n: number): void {
  if (out instanceof Float64Array) splitLin64(base, out, a, b, d, h, n);
  else splitLin(base, out, a, b, d, h, n);
}

/*
 * The split loops, unrolled by eight with the eight loads before the eight stores, the highest
 * index first: V8 then checks the bounds of a group once and does not reload the base after each
 * store (about 1.6× faster than one sample per iteration; measured with `npm run bench -- W1`).
 * Exactly `lerp`: `a + d t` below the split, `b - d (1 - t)` from it.
 */
function splitLin64(base: Float64Array, out: Float64Array, a: number, b: number, d: number, h: number, n: number): void {
  let i = 0;
  for (const h8 = h - 7; i < h8; i += 8) {
    const t7 = base[i + 7] as number, t0 = base[i] as number, t1 = base[i + 1] as number, t2 = base[i + 2] as number;
    const t3 = base[i + 3] as number, t4 = base[i + 4] as number, t5 = base[i + 5] as number, t6 = base[i + 6] as number;
    out[i + 7] = a + d * t7; out[i] = a + d * t0; out[i + 1] = a + d * t1; out[i + 2] = a + d * t2;
    out[i + 3] = a + d * t3; out[i + 4] = a + d * t4; out[i + 5] = a + d * t5; out[i + 6] = a + d * t6;
  }
  for (; i < h; i++) out[i] = a + d * (base[i] as number);
  for (const n8 = n - 7; i < n8; i += 8) {
    const t7 = base[i + 7] as number, t0 = base[i] as number, t1 = base[i + 1] as number, t2 = base[i + 2] as number;
    const t3 = base[i + 3] as number, t4 = base[i + 4] as number, t5 = base[i + 5] as number, t6 = base[i + 6] as number;
    out[i + 7] = b - d * (1 - t7); out[i] = b - d * (1 - t0); out[i + 1] = b - d * (1 - t1); out[i + 2] = b - d * (1 - t2);
    out[i + 3] = b - d * (1 - t3); out[i + 4] = b - d * (1 - t4); out[i + 5] = b - d * (1 - t5); out[i + 6] = b - d * (1 - t6);
  }
  for (; i < n; i++) out[i] = b - d * (1 - (base[i] as number));
}

/** {@link splitLin64} for any other output array (a copy, so each keeps its own type feedback). */
function splitLin(base: BaseLike, out: NumericArray, a: number, b: number, d: number, h: number, n: number): void {
  let i = 0;
  for (const h8 = h - 7; i < h8; i += 8) {
    const t7 = base[i + 7] as number, t0 = base[i] as number, t1 = base[i + 1] as number, t2 = base[i + 2] as number;
    const t3 = base[i + 3] as number, t4 = base[i + 4] as number, t5 = base[i + 5] as number, t6 = base[i + 6] as number;
    out[i + 7] = a + d * t7; out[i] = a + d * t0; out[i + 1] = a + d * t1; out[i + 2] = a + d * t2;
    out[i + 3] = a + d * t3; out[i + 4] = a + d * t4; out[i + 5] = a + d * t5; out[i + 6] = a + d * t6;
  }
  for (; i < h; i++) out[i] = a + d * (base[i] as number);
  for (const n8 = n - 7; i < n8; i += 8) {
    const t7 = base[i + 7] as number, t0 = base[i] as number, t1 = base[i + 1] as number, t2 = base[i + 2] as number;
    const t3 = base[i + 3] as number, t4 = base[i + 4] as number, t5 = base[i + 5] as number, t6 = base[i + 6] as number;
    out[i + 7] = b - d * (1 - t7); out[i] = b - d * (1 - t0); out[i + 1] = b - d * (1 - t1); out[i + 2] = b - d * (1 - t2);
    out[i + 3] = b - d * (1 - t3); out[i + 4] = b - d * (1 - t4); out[i + 5] = b - d * (1 - t5); out[i + 6] = b - d * (1 - t6);
  }
  for (; i < n; i++) out[i] = b - d * (1 - (base[i] as number));
}

function lin2(base: BaseLike, out: NumericArray, offset: number, stride: number, C: Float64Array): void {
  const a0 = C[0] as number, b0 = C[1] as number, d0 = C[2] as number;
  const a1 = C[3] as number, b1 = C[4] as number, d1 = C[5] as number;
  const n = base.length;
  for (let i = 0, o = offset; i < n; i++, o += stride) {
    const t = base[i] as number;
    if (t < 0.5) {
      out[o] = a0 + d0 * t;
      out[o + 1] = a1 + d1 * t;
    } else {
      const s = 1 - t;
      out[o] = b0 - d0 * s;
      out[o + 1] = b1 - d1 * s;
    }
  }
}

function lin3(base: BaseLike, out: NumericArray, offset: number, stride: number, C: Float64Array): void {
  const a0 = C[0] as number, b0 = C[1] as number, d0 = C[2] as number;
  const a1 = C[3] as number, b1 = C[4] as number, d1 = C[5] as number;
  const a2 = C[6] as number, b2 = C[7] as number, d2 = C[8] as number;
  const n = base.length;
  for (let i = 0, o = offset; i < n; i++, o += stride) {
    const t = base[i] as number;
    if (t < 0.5) {
      out[o] = a0 + d0 * t;
      out[o + 1] = a1 + d1 * t;
      out[o + 2] = a2 + d2 * t;
    } else {
      const s = 1 - t;
      out[o] = b0 - d0 * s;
      out[o + 1] = b1 - d1 * s;
      out[o + 2] = b2 - d2 * s;
    }
  }
}

function lin4(base: BaseLike, out: NumericArray, offset: number, stride: number, C: Float64Array): void {
  const a0 = C[0] as number, b0 = C[1] as number, d0 = C[2] as number;
  const a1 = C[3] as number, b1 = C[4] as number, d1 = C[5] as number;
  const a2 = C[6] as number, b2 = C[7] as number, d2 = C[8] as number;
  const a3 = C[9] as number, b3 = C[10] as number, d3 = C[11] as number;
  const n = base.length;
  for (let i = 0, o = offset; i < n; i++, o += stride) {
    const t = base[i] as number;
    if (t < 0.5) {
      out[o] = a0 + d0 * t;
      out[o + 1] = a1 + d1 * t;
      out[o + 2] = a2 + d2 * t;
      out[o + 3] = a3 + d3 * t;
    } else {
      const s = 1 - t;
      out[o] = b0 - d0 * s;
      out[o + 1] = b1 - d1 * s;
      out[o + 2] = b2 - d2 * s;
      out[o + 3] = b3 - d3 * s;
    }
  }
}

function linN(base: BaseLike, out: NumericArray, offset: number, stride: number, C: Float64Array, w: number): void {
  const n = base.length;
  for (let i = 0, o = offset; i < n; i++, o += stride) {
    const t = base[i] as number;
    for (let k = 0; k < w; k++) {
      const a = C[3 * k] as number, b = C[3 * k + 1] as number, d = C[3 * k + 2] as number;
      out[o + k] = t < 0.5 ? a + d * t : b - d * (1 - t);
    }
  }
}

// ---------------------------------------------------------------------------------------------
// Cubic curves in power basis.

type CurveKind = 'bezier' | 'catmullRom' | 'bSpline' | 'windowBSpline' | 'windowCatmullRom';
type Segment = 'bezier' | 'catmullRom' | 'bSpline';

/**
 * Power-basis coefficients `[c0, c1, c2, c3]` of one cubic segment over `p0..p3`, written into
 * `C` at `at`: the segment is `c0 + t (c1 + t (c2 + t c3))` for t in [0, 1].
 */
function coefficients(seg: Segment, p0: number, p1: number, p2: number, p3: number, C: Float64Array, at: number): void {
  if (seg === 'bezier') {
    C[at] = p0;
    C[at + 1] = 3 * (p1 - p0);
    C[at + 2] = 3 * (p2 - 2 * p1 + p0);
    C[at + 3] = p3 - p0 + 3 * (p1 - p2);
  } else if (seg === 'catmullRom') {
    // Uniform Catmull-Rom from p1 to p2, tangents (p2 - p0) / 2 and (p3 - p1) / 2.
    C[at] = p1;
    C[at + 1] = 0.5 * (p2 - p0);
    C[at + 2] = p0 - 2.5 * p1 + 2 * p2 - 0.5 * p3;
    C[at + 3] = 0.5 * (p3 - p0) + 1.5 * (p1 - p2);
  } else {
    // Uniform cubic B-spline: ((p0 + 4 p1 + p2) + 3 (p2 - p0) t + 3 (p0 - 2 p1 + p2) t² + (p3 - p0 + 3 (p1 - p2)) t³) / 6.
    C[at] = (p0 + 4 * p1 + p2) / 6;
    C[at + 1] = 0.5 * (p2 - p0);
    C[at + 2] = 0.5 * (p0 + p2) - p1;
    C[at + 3] = (p3 - p0 + 3 * (p1 - p2)) / 6;
  }
}

/** The curve kernel (four points, or a sliding window over many), for flat dictionaries. */
export function curveFill<A>(kind: CurveKind, I: Interp<A>, points: readonly A[]): FillExtras {
  if (!I.flat) return {};
  const { V, w } = flatten(I, points);
  const n = points.length;
  if (kind === 'windowBSpline' || kind === 'windowCatmullRom') {
    // Segment-major table: T[(j * w + k) * 4 + m] is coefficient m of component k of segment j.
    const seg: Segment = kind === 'windowBSpline' ? 'bSpline' : 'catmullRom';
    const segments = n - 3;
    const T = new Float64Array(segments * w * 4);
    for (let j = 0; j < segments; j++) {
      for (let k = 0; k < w; k++) {
        const r = k * n + j;
        coefficients(seg, V[r] as number, V[r + 1] as number, V[r + 2] as number, V[r + 3] as number, T, (j * w + k) * 4);
      }
    }
    const kernel = w === 1 ? win1 : w === 3 ? win3 : winN;
    const fill = markKernel((base, out, offset, stride) => kernel(base, out, offset, stride, T, segments, w));
    return { fill, width: w };
  }
  // Four points: C[4k..4k+3] are the power-basis coefficients of component k.
  const seg = kind as Segment;
  const C = new Float64Array(4 * w);
  for (let k = 0; k < w; k++) {
    const r = k * n;
    coefficients(seg, V[r] as number, V[r + 1] as number, V[r + 2] as number, V[r + 3] as number, C, 4 * k);
  }
  const kernel = w === 1 ? cub1 : w === 3 ? cub3 : cubN;
  const fill = markKernel((base, out, offset, stride) => kernel(base, out, offset, stride, C, w));
  return { fill, width: w };
}

function cub1(base: BaseLike, out: NumericArray, offset: number, stride: number, C: Float64Array): void {
  const c0 = C[0] as number, c1 = C[1] as number, c2 = C[2] as number, c3 = C[3] as number;
  const n = base.length;
  if (offset === 0 && stride === 1) {
    for (let i = 0; i < n; i++) {
      const t = base[i] as number;
      out[i] = c0 + t * (c1 + t * (c2 + t * c3));
    }
    return;
  }
  for (let i = 0, o = offset; i < n; i++, o += stride) {
    const t = base[i] as number;
    out[o] = c0 + t * (c1 + t * (c2 + t * c3));
  }
}

function cub3(base: BaseLike, out: NumericArray, offset: number, stride: number, C: Float64Array): void {
  const x0 = C[0] as number, x1 = C[1] as number, x2 = C[2] as number, x3 = C[3] as number;
  const y0 = C[4] as number, y1 = C[5] as number, y2 = C[6] as number, y3 = C[7] as number;
  const z0 = C[8] as number, z1 = C[9] as number, z2 = C[10] as number, z3 = C[11] as number;
  const n = base.length;
  for (let i = 0, o = offset; i < n; i++, o += stride) {
    const t = base[i] as number;
    out[o] = x0 + t * (x1 + t * (x2 + t * x3));
    out[o + 1] = y0 + t * (y1 + t * (y2 + t * y3));
    out[o + 2] = z0 + t * (z1 + t * (z2 + t * z3));
  }
}

function cubN(base: BaseLike, out: NumericArray, offset: number, stride: number, C: Float64Array, w: number): void {
  const n = base.length;
  for (let i = 0, o = offset; i < n; i++, o += stride) {
    const t = base[i] as number;
    for (let k = 0, c = 0; k < w; k++, c += 4) {
      out[o + k] = (C[c] as number) + t * ((C[c + 1] as number) + t * ((C[c + 2] as number) + t * (C[c + 3] as number)));
    }
  }
}

function win1(base: BaseLike, out: NumericArray, offset: number, stride: number, T: Float64Array, segments: number): void {
  const n = base.length;
  const last = segments - 1;
  for (let i = 0, o = offset; i < n; i++, o += stride) {
    const t = base[i] as number;
    const s = t * segments;
    let j = Math.floor(s);
    j = j < 0 ? 0 : j > last ? last : j;
    const u = s - j;
    const c = 4 * j;
    out[o] = (T[c] as number) + u * ((T[c + 1] as number) + u * ((T[c + 2] as number) + u * (T[c + 3] as number)));
  }
}

function win3(base: BaseLike, out: NumericArray, offset: number, stride: number, T: Float64Array, segments: number): void {
  const n = base.length;
  const last = segments - 1;
  for (let i = 0, o = offset; i < n; i++, o += stride) {
    const t = base[i] as number;
    const s = t * segments;
    let j = Math.floor(s);
    j = j < 0 ? 0 : j > last ? last : j;
    const u = s - j;
    const c = 12 * j;
    out[o] = (T[c] as number) + u * ((T[c + 1] as number) + u * ((T[c + 2] as number) + u * (T[c + 3] as number)));
    out[o + 1] = (T[c + 4] as number) + u * ((T[c + 5] as number) + u * ((T[c + 6] as number) + u * (T[c + 7] as number)));
    out[o + 2] = (T[c + 8] as number) + u * ((T[c + 9] as number) + u * ((T[c + 10] as number) + u * (T[c + 11] as number)));
  }
}

function winN(base: BaseLike, out: NumericArray, offset: number, stride: number, T: Float64Array, segments: number, w: number): void {
  const n = base.length;
  const last = segments - 1;
  for (let i = 0, o = offset; i < n; i++, o += stride) {
    const t = base[i] as number;
    const s = t * segments;
    let j = Math.floor(s);
    j = j < 0 ? 0 : j > last ? last : j;
    const u = s - j;
    for (let k = 0, c = 4 * w * j; k < w; k++, c += 4) {
      out[o + k] = (T[c] as number) + u * ((T[c + 1] as number) + u * ((T[c + 2] as number) + u * (T[c + 3] as number)));
    }
  }
}

// ---------------------------------------------------------------------------------------------
// Tables of arbitrary cubic segments (non-uniform Catmull-Rom, closed windows).

/**
 * A window kernel over `segments` cubic segments of `w` components, from their power-basis
 * coefficients: `coefficientsOf(j, k, p, C, at)` writes the four coefficients of component `k` of
 * segment `j` into `C` at `at`, given that component of the segment's four points in `p`.
 * `quads[j]` are the four points of segment `j`. With `periodic`, base value `t` is taken modulo
 * 1 (a closed curve); otherwise the first and last segments extrapolate, as the other windows do.
 * For dictionaries without a flat layout, no kernel (`{}`).
 */
export function segmentTableFill<A>(
  I: Interp<A>,
  quads: readonly (readonly A[])[],
  coefficientsOf: (j: number, k: number, p: Float64Array, C: Float64Array, at: number) => void,
  periodic: boolean,
): FillExtras {
  if (!I.flat) return {};
  const segments = quads.length;
  const w = I.flat.size;
  const T = new Float64Array(segments * w * 4);
  const p = new Float64Array(4);
  for (let j = 0; j < segments; j++) {
    const { V } = flatten(I, quads[j] as readonly A[]);
    for (let k = 0; k < w; k++) {
      for (let m = 0; m < 4; m++) p[m] = V[k * 4 + m] as number;
      coefficientsOf(j, k, p, T, (j * w + k) * 4);
    }
  }
  const fill = periodic
    ? markKernel((base, out, offset, stride) => winPeriodic(base, out, offset, stride, T, segments, w))
    : markKernel((base, out, offset, stride) => (w === 1 ? win1 : w === 3 ? win3 : winN)(base, out, offset, stride, T, segments, w));
  return { fill, width: w };
}

function winPeriodic(base: BaseLike, out: NumericArray, offset: number, stride: number, T: Float64Array, segments: number, w: number): void {
  const n = base.length;
  for (let i = 0, o = offset; i < n; i++, o += stride) {
    const t = base[i] as number;
    const s = t * segments;
    const f = Math.floor(s);
    const u = s - f;
    let j = f % segments;
    if (j < 0) j += segments;
    for (let k = 0, c = 4 * w * j; k < w; k++, c += 4) {
      out[o + k] = (T[c] as number) + u * ((T[c + 1] as number) + u * ((T[c + 2] as number) + u * (T[c + 3] as number)));
    }
  }
}
