/**
 * Orientation along a path: `pathRotation(path, options)` is the stream of rotations (`Quat`)
 * that turn an object so its forward axis lies along the path's tangent, with its up axis as
 * close to `up` as a rotation-minimising frame allows.
 *
 * Method: the tangent is `derivative(path, vec3Interp)` (exact for the spline generators). At
 * `samples + 1` equally spaced parameters in `[0, 1]`, a rotation-minimising frame is carried
 * along by the double-reflection method (Wang, Jüttler, Zheng, Liu, "Computation of rotation
 * minimizing frames", ACM TOG 2008), starting from `up` made orthogonal to the first tangent.
 * It turns the normal only as much as the tangent turns, so it never flips, not even where the
 * tangent is parallel to `up` (where a `lookAt` with a fixed up vector spins by 180°). For a
 * closed path (a closed `slidingWindow`, or `closed: true`) the frame's twist after one loop
 * (its holonomy) is spread evenly over the loop, so frame 1 equals frame 0 and the rotation is
 * periodic. Between nodes the normal is interpolated and then made orthogonal to the exact
 * tangent there, so the forward axis is the tangent to rounding at every base value.
 *
 * Conventions: three.js's, `+Y` up; with `forward: '+z'` (default, what `Object3D.lookAt` does
 * for meshes) the object's `+Z` axis follows the tangent, with `'-z'` its `−Z` axis does (cameras).
 * Where the tangent vanishes (a cusp, a stop) the last non-zero tangent is kept.
 *
 * Laws (tested): unit quaternions; the forward axis is the unit tangent (to 1e-9); the frame is
 * continuous (no step between neighbouring base values larger than the path's own turning), also
 * through vertical tangents; closed paths give periodic rotations.
 * @module
 */
import { show } from '../errors.js';
import { vec3Interp, type Vec3 } from '../interp/interp.js';
import type { Quat } from '../quat/quat.js';
import { derivative } from './derivative.js';
import { isPeriodic } from './arc-length.js';
import { checkStream, pointwise, type Stream } from './stream.js';

/** Options of {@link pathRotation}. */
export interface PathRotationOptions {
  /** The up direction the frame starts from (made orthogonal to the first tangent); default `[0, 1, 0]`. */
  readonly up?: Vec3;
  /** Which local axis follows the tangent: `'+z'` (meshes, default) or `'-z'` (cameras). */
  readonly forward?: '+z' | '-z';
  /** Spread the loop's twist so the rotation is periodic; default: whether `path` is periodic (a closed `slidingWindow`, or `constantSpeed` of one). */
  readonly closed?: boolean;
  /** Nodes of the rotation-minimising frame over `[0, 1]` (default 1024). */
  readonly samples?: number;
}

type V3 = [number, number, number];
const dot = (a: readonly number[], b: readonly number[]) => (a[0] as number) * (b[0] as number) + (a[1] as number) * (b[1] as number) + (a[2] as number) * (b[2] as number);
const cross = (a: readonly number[], b: readonly number[]): V3 => [
  (a[1] as number) * (b[2] as number) - (a[2] as number) * (b[1] as number),
  (a[2] as number) * (b[0] as number) - (a[0] as number) * (b[2] as number),
  (a[0] as number) * (b[1] as number) - (a[1] as number) * (b[0] as number),
];
const unit = (a: readonly number[]): V3 => {
  const n = Math.hypot(a[0] as number, a[1] as number, a[2] as number);
  return [(a[0] as number) / n, (a[1] as number) / n, (a[2] as number) / n];
};

/** The quaternion `[w, x, y, z]` of the rotation with columns `X, Y, Z` (Shepperd's method). */
function quatOfBasis(X: readonly number[], Y: readonly number[], Z: readonly number[]): Quat {
  const m00 = X[0] as number, m10 = X[1] as number, m20 = X[2] as number;
  const m01 = Y[0] as number, m11 = Y[1] as number, m21 = Y[2] as number;
  const m02 = Z[0] as number, m12 = Z[1] as number, m22 = Z[2] as number;
  const tr = m00 + m11 + m22;
  if (tr > 0) {
    const s = 0.5 / Math.sqrt(tr + 1);
    return [0.25 / s, (m21 - m12) * s, (m02 - m20) * s, (m10 - m01) * s];
  }
  if (m00 > m11 && m00 > m22) {
    const s = 2 * Math.sqrt(1 + m00 - m11 - m22);
    return [(m21 - m12) / s, 0.25 * s, (m01 + m10) / s, (m02 + m20) / s];
  }
  if (m11 > m22) {
    const s = 2 * Math.sqrt(1 + m11 - m00 - m22);
    return [(m02 - m20) / s, (m01 + m10) / s, 0.25 * s, (m12 + m21) / s];
  }
  const s = 2 * Math.sqrt(1 + m22 - m00 - m11);
  return [(m10 - m01) / s, (m02 + m20) / s, (m12 + m21) / s, 0.25 * s];
}

/**
 * Rotations along `path` that face its tangent (see the module notes): a rotation-minimising
 * frame from `up`, which does not flip at vertical tangents, periodic for closed paths.
 * @example
 * const q = sample(pathRotation(linear(vec3Interp, [0, 0, 0], [1, 0, 0])), [0.5])[0];
 * q; // ≈ [0.7071067811865476, 0, 0.7071067811865475, 0]
 */
export function pathRotation(path: Stream<Vec3>, options: PathRotationOptions = {}): Stream<Quat> {
  checkStream('pathRotation', 'path', path);
  const point = path.point;
  if (typeof point !== 'function') throw new TypeError(`pathRotation: path must be a pointwise stream of Vec3, got ${show(path)}`);
  const up = options.up ?? [0, 1, 0];
  if (!Array.isArray(up) || up.length !== 3 || !up.every((c) => Number.isFinite(c)) || Math.hypot(...up) === 0) {
    throw new RangeError(`pathRotation: up must be a non-zero finite [x, y, z], got ${show(up)}`);
  }
  const forward = options.forward ?? '+z';
  if (forward !== '+z' && forward !== '-z') throw new RangeError(`pathRotation: forward must be '+z' or '-z', got ${show(forward)}`);
  const n = options.samples ?? 1024;
  if (!Number.isInteger(n) || n < 2) throw new RangeError(`pathRotation: samples must be an integer >= 2, got ${show(n)}`);
  const closed = options.closed ?? isPeriodic(path);
  const tangentStream = derivative(path, vec3Interp);
  const tangentAt = tangentStream.point as (t: number) => Vec3;

  // Tangents (the last non-zero one where they vanish) and points at the nodes.
  const X: V3[] = [];
  const T: V3[] = [];
  let last: V3 | undefined;
  for (let i = 0; i <= n; i++) {
    const t = i / n;
    X.push([...point(t)] as V3);
    const d = tangentAt(t);
    if (Math.hypot(d[0], d[1], d[2]) > 0) last = unit(d);
    T.push(last ?? [0, 0, 1]);
  }
  // Tangents before the first non-zero one take it.
  const firstNonZero = T.findIndex((_, i) => Math.hypot(...tangentAt(i / n)) > 0);
  for (let i = 0; i < firstNonZero; i++) T[i] = T[firstNonZero] as V3;

  // The first normal: `up` without its tangent part (another axis if up is along the tangent).
  const t0 = T[0] as V3;
  let r: V3 = [up[0] - dot(up, t0) * t0[0], up[1] - dot(up, t0) * t0[1], up[2] - dot(up, t0) * t0[2]];
  if (Math.hypot(...r) < 1e-9) {
    const alt: V3 = Math.abs(t0[2]) < 0.9 ? [0, 0, 1] : [1, 0, 0];
    r = [alt[0] - dot(alt, t0) * t0[0], alt[1] - dot(alt, t0) * t0[1], alt[2] - dot(alt, t0) * t0[2]];
  }
  r = unit(r);
  const R: V3[] = [r];
  for (let i = 0; i < n; i++) {
    const x0 = X[i] as V3, x1 = X[i + 1] as V3, ti = T[i] as V3, t1 = T[i + 1] as V3;
    const v1: V3 = [x1[0] - x0[0], x1[1] - x0[1], x1[2] - x0[2]];
    const c1 = dot(v1, v1);
    let rL: V3 = r, tL: V3 = ti;
    if (c1 > 0) {
      const a = (2 / c1) * dot(v1, r), b = (2 / c1) * dot(v1, ti);
      rL = [r[0] - a * v1[0], r[1] - a * v1[1], r[2] - a * v1[2]];
      tL = [ti[0] - b * v1[0], ti[1] - b * v1[1], ti[2] - b * v1[2]];
    }
    const v2: V3 = [t1[0] - tL[0], t1[1] - tL[1], t1[2] - tL[2]];
    const c2 = dot(v2, v2);
    if (c2 > 0) {
      const a = (2 / c2) * dot(v2, rL);
      rL = [rL[0] - a * v2[0], rL[1] - a * v2[1], rL[2] - a * v2[2]];
    }
    // Keep it exactly orthonormal against the tangent (rounding drifts over many steps).
    r = unit([rL[0] - dot(rL, t1) * t1[0], rL[1] - dot(rL, t1) * t1[1], rL[2] - dot(rL, t1) * t1[2]]);
    R.push(r);
  }
  if (closed) {
    // The twist from the transported normal at t = 1 back to the first one, about the tangent.
    const tn = T[n] as V3;
    const rn = R[n] as V3;
    const r0 = R[0] as V3;
    const phi = Math.atan2(dot(cross(rn, r0), tn), dot(rn, r0));
    for (let i = 1; i <= n; i++) {
      const a = (phi * i) / n;
      const ti = T[i] as V3, ri = R[i] as V3;
      const c = Math.cos(a), s = Math.sin(a);
      const b = cross(ti, ri);
      R[i] = unit([c * ri[0] + s * b[0], c * ri[1] + s * b[1], c * ri[2] + s * b[2]]);
    }
  }
  const sign = forward === '+z' ? 1 : -1;
  const frameAt = (tangent: readonly number[], normal: readonly number[]): Quat => {
    const Z = unit(tangent).map((c) => sign * c) as V3;
    const Y = unit([normal[0]! - dot(normal, Z) * Z[0], normal[1]! - dot(normal, Z) * Z[1], normal[2]! - dot(normal, Z) * Z[2]]);
    return quatOfBasis(cross(Y, Z), Y, Z);
  };
  return pointwise((t) => {
    let u = t;
    if (closed) u = t - Math.floor(t);
    const s = Math.min(n, Math.max(0, u * n));
    const i = Math.min(n - 1, Math.floor(s));
    const w = s - i;
    const ra = R[i] as V3, rb = R[i + 1] as V3;
    const normal = [ra[0] + (rb[0] - ra[0]) * w, ra[1] + (rb[1] - ra[1]) * w, ra[2] + (rb[2] - ra[2]) * w];
    const d = tangentAt(t);
    const tangent = Math.hypot(d[0], d[1], d[2]) > 0 ? d : (T[w < 0.5 ? i : i + 1] as V3);
    return frameAt(tangent, normal);
  });
}
