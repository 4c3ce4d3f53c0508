/**
 * Bulk slerp kernel behind `quatSlerp.prepareFill` and `quatSlerpShortest.prepareFill`, so
 * `sampleInto(linear(quatSlerp, a, b), base, out)` writes four components `[w, x, y, z]` per
 * frame with the angle computed once per pair and no allocation.
 *
 * Law: the kernel writes exactly (bit for bit) what `quatSlerp.interp(t, a, b)` returns, in every
 * regime of the generic path: the sine formula, the normalised lerp for (near-)identical inputs
 * and the perpendicular great circle for antipodal ones.
 *
 * `quat.ts` (the dictionaries) imports this kernel; the kernel imports no dictionary, so it
 * names the quaternion type structurally (`Quat` is `readonly [number, number, number, number]`).
 * @module
 */
import { show } from '../errors.js';
import { markKernel, type BaseLike } from '../stream/kernel.js';
import type { Fill, NumericArray } from '../stream/stream.js';

/** A quaternion `[w, x, y, z]`, `Quat` of `quat.ts`. */
type Quat = readonly [number, number, number, number];

/** `qnormalize` with the same arithmetic and error, written into `P` at `at`. */
function normalizeInto(q: Quat, P: Float64Array, at: number): void {
  const n = Math.sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
  if (!(n > 0) || !Number.isFinite(n)) throw new RangeError(`qnormalize: cannot normalise ${show(q)} (length ${n})`);
  P[at] = q[0] / n;
  P[at + 1] = q[1] / n;
  P[at + 2] = q[2] / n;
  P[at + 3] = q[3] / n;
}

/**
 * The slerp from `a` to `b` as a typed-array kernel (four numbers per frame, `[w, x, y, z]`).
 * `shortest` negates `b` when the dot product is negative, as `quatSlerpShortest` does.
 * @example
 * const k = slerpFill([1, 0, 0, 0], [0, 1, 0, 0], false);
 * const out = new Float64Array(12);
 * k.fill([0, 0.5, 1], out, 0, 4);
 * out; // ≈ [1, 0, 0, 0, 0.7071, 0.7071, 0, 0, 0, 1, 0, 0]
 */
export function slerpFill(a: Quat, b: Quat, shortest: boolean): { readonly width: 4; readonly fill: Fill } {
  // P = [p0..p3, q0..q3, theta, sin(theta)]
  const P = new Float64Array(10);
  normalizeInto(a, P, 0);
  normalizeInto(b, P, 4);
  let d = P[0]! * P[4]! + P[1]! * P[5]! + P[2]! * P[6]! + P[3]! * P[7]!;
  if (shortest && d < 0) {
    for (let k = 4; k < 8; k++) P[k] = -P[k]!;
    d = -d;
  }
  d = Math.min(1, Math.max(-1, d));
  const theta = Math.acos(d);
  const st = Math.sin(theta);
  P[8] = theta;
  P[9] = st;
  // An obtuse angle renormalises, as quatSlerp does (see quat.ts: acos is ill-conditioned near -1).
  const kernel = st >= 1e-9 ? (d < 0 ? slerpSineRenormalised : slerpSine) : d > 0 ? slerpNlerp : slerpAntipodal;
  const fill = markKernel((base, out, offset, stride) => kernel(base, out, offset, stride, P));
  const regime: SlerpRegime = kernel === slerpSine ? 'sine' : kernel === slerpSineRenormalised ? 'sine-renormalised' : kernel === slerpNlerp ? 'nlerp' : 'antipodal';
  slerps.set(fill, { P, regime });
  return { width: 4, fill };
}

/**
 * Which formula a slerp kernel evaluates: `'sine'` (`wa = sin((1 - u)θ) / sin θ`,
 * `wb = sin(uθ) / sin θ`, `r = wa·p + wb·q`), `'sine-renormalised'` (the same, then `r / |r|`
 * except at `u` = 0 and 1; an obtuse angle), `'nlerp'` (near-identical ends) or `'antipodal'`.
 */
export type SlerpRegime = 'sine' | 'sine-renormalised' | 'nlerp' | 'antipodal';

const slerps = new WeakMap<object, { readonly P: Float64Array; readonly regime: SlerpRegime }>();

/**
 * The parameters of a slerp kernel made by {@link slerpFill}: `P = [p0..p3, q0..q3, θ, sin θ]`
 * (normalised ends `[w, x, y, z]`, `q` negated for the shortest arc) and its regime; `undefined`
 * for any other fill. Read-only for callers (the kernel reads the same array).
 */
export function slerpParametersOf(fill: Fill): { readonly P: Float64Array; readonly regime: SlerpRegime } | undefined {
  return slerps.get(fill);
}

function slerpSine(base: BaseLike, out: NumericArray, offset: number, stride: number, P: Float64Array): void {
  const p0 = P[0]!, p1 = P[1]!, p2 = P[2]!, p3 = P[3]!;
  const q0 = P[4]!, q1 = P[5]!, q2 = P[6]!, q3 = P[7]!;
  const theta = P[8]!, st = P[9]!;
  const n = base.length;
  for (let i = 0, o = offset; i < n; i++, o += stride) {
    const u = base[i] as number;
    const wa = Math.sin((1 - u) * theta) / st;
    const wb = Math.sin(u * theta) / st;
    out[o] = wa * p0 + wb * q0;
    out[o + 1] = wa * p1 + wb * q1;
    out[o + 2] = wa * p2 + wb * q2;
    out[o + 3] = wa * p3 + wb * q3;
  }
}

/**
 * Writes `r / |r|` to `out[o .. o + 3]`, with `qnormalize`'s check and message; no allocation
 * unless it throws (a leaf the per-value loops below share).
 */
function storeNormalised(out: NumericArray, o: number, r0: number, r1: number, r2: number, r3: number): void {
  const len = Math.sqrt(r0 * r0 + r1 * r1 + r2 * r2 + r3 * r3);
  if (!(len > 0) || !Number.isFinite(len)) throw new RangeError(`qnormalize: cannot normalise ${show([r0, r1, r2, r3])} (length ${len})`);
  out[o] = r0 / len;
  out[o + 1] = r1 / len;
  out[o + 2] = r2 / len;
  out[o + 3] = r3 / len;
}

function slerpSineRenormalised(base: BaseLike, out: NumericArray, offset: number, stride: number, P: Float64Array): void {
  const p0 = P[0]!, p1 = P[1]!, p2 = P[2]!, p3 = P[3]!;
  const q0 = P[4]!, q1 = P[5]!, q2 = P[6]!, q3 = P[7]!;
  const theta = P[8]!, st = P[9]!;
  const n = base.length;
  for (let i = 0, o = offset; i < n; i++, o += stride) {
    const u = base[i] as number;
    const wa = Math.sin((1 - u) * theta) / st;
    const wb = Math.sin(u * theta) / st;
    const r0 = wa * p0 + wb * q0, r1 = wa * p1 + wb * q1, r2 = wa * p2 + wb * q2, r3 = wa * p3 + wb * q3;
    if (u === 0 || u === 1) {
      out[o] = r0;
      out[o + 1] = r1;
      out[o + 2] = r2;
      out[o + 3] = r3;
      continue;
    }
    storeNormalised(out, o, r0, r1, r2, r3);
  }
}

function slerpNlerp(base: BaseLike, out: NumericArray, offset: number, stride: number, P: Float64Array): void {
  const p0 = P[0]!, p1 = P[1]!, p2 = P[2]!, p3 = P[3]!;
  const q0 = P[4]!, q1 = P[5]!, q2 = P[6]!, q3 = P[7]!;
  const n = base.length;
  for (let i = 0, o = offset; i < n; i++, o += stride) {
    const u = base[i] as number;
    if (u === 0) {
      out[o] = p0;
      out[o + 1] = p1;
      out[o + 2] = p2;
      out[o + 3] = p3;
      continue;
    }
    const r0 = p0 + (q0 - p0) * u, r1 = p1 + (q1 - p1) * u, r2 = p2 + (q2 - p2) * u, r3 = p3 + (q3 - p3) * u;
    storeNormalised(out, o, r0, r1, r2, r3);
  }
}

function slerpAntipodal(base: BaseLike, out: NumericArray, offset: number, stride: number, P: Float64Array): void {
  const p0 = P[0]!, p1 = P[1]!, p2 = P[2]!, p3 = P[3]!;
  // Any great circle through p and -p: the one through the perpendicular [-p1, p0, -p3, p2].
  const e0 = -p1, e1 = p0, e2 = -p3, e3 = p2;
  const n = base.length;
  for (let i = 0, o = offset; i < n; i++, o += stride) {
    const u = base[i] as number;
    const c = Math.cos(Math.PI * u);
    const s = Math.sin(Math.PI * u);
    out[o] = c * p0 + s * e0;
    out[o + 1] = c * p1 + s * e1;
    out[o + 2] = c * p2 + s * e2;
    out[o + 3] = c * p3 + s * e3;
  }
}
