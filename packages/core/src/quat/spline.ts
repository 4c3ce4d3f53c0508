/**
 * Smooth rotations through many keys: hemisphere alignment (the glTF double-cover fix), Shoemake's
 * `squad` with its inner control points, and `quatSpline`, a C1 quaternion spline through keys as
 * a pointwise stream.
 *
 * Why squad (C1) and not a C2 spline: squad interpolates the keys exactly, in closed form, and is
 * local (a key moves two segments). C2 on the rotation sphere through given keys (Kim–Kim–Shin
 * cumulative B-splines made interpolating, or spherical "natural" splines) needs the control
 * points from a nonlinear system solved by iteration, so its keys are met only to a tolerance;
 * the cumulative B-spline that needs no solve is C2 but does not pass through its keys.
 *
 * The spline: segment i from key q_i to q_{i+1} over its parameter interval [t_i, t_{i+1}],
 * `squad(u, q_i, b_i, a_{i+1}, q_{i+1})` at u = (t − t_i) / (t_{i+1} − t_i). With L± the
 * logarithms of the relative rotations to the neighbours, `L+ = log(q_i⁻¹ q_{i+1})`,
 * `L− = log(q_i⁻¹ q_{i−1})`, over intervals Δ+ and Δ−, the key's angular velocity (in its own
 * frame, as a pure quaternion: half the body angular velocity) is taken as
 * `V_i = (Δ− · L+/Δ+ − Δ+ · L−/Δ−) / (Δ+ + Δ−)` (the derivative of the parabola through the
 * three keys in the log chart; `(L+ − L−) / 2` on uniform keys), and the control points are
 * `b_i = q_i exp((V_i Δ+ − L+) / 2)` (outgoing) and `a_i = q_i exp(−(V_i Δ− + L−) / 2)`
 * (incoming). On uniform keys both are Shoemake's `q_i exp(−(L+ + L−) / 4)`. Since
 * `squad′(0) = q_i (L+ + 2 log(q_i⁻¹ b_i))` and `squad′(1) = q_{i+1} (log(q_i⁻¹ q_{i+1}) −
 * 2 log(q_{i+1}⁻¹ a_{i+1}))` per unit u, both sides of a key have the derivative q_i V_i per unit
 * t: the curve is C1, its angular velocity continuous. (Where very uneven times around a large
 * turn would put a control point more than 90° from its key, outside the logarithm's principal
 * range, V is scaled down just enough, the same on both sides, so the curve stays C1.)
 * End keys of an open spline take
 * `V = L+/Δ+` (the slerp's velocity: b_0 = q_0), so the spline starts and ends like slerp.
 *
 * Laws (property-tested): every value has unit length (to 1e-12); the spline passes through every
 * key (aligned to its predecessor's hemisphere); the angular velocity is continuous at every key
 * (one-sided differences agree); on keys equally spaced along one great circle it is that
 * constant-speed slerp; `quatAlign` changes only signs and leaves no negative dot between
 * neighbours; the stream's `fill` kernel writes exactly what its `point` returns.
 * @module
 */
import { show } from '../errors.js';
import { markKernel, type BaseLike } from '../stream/kernel.js';
import { pointwise, type NumericArray, type Stream } from '../stream/stream.js';
import { qexp, qlog, qmul, quatSlerp, type Quat } from './quat.js';

function checkQuat(fn: string, what: string, q: unknown): Quat {
  if (!Array.isArray(q) || q.length !== 4 || !q.every((v) => typeof v === 'number' && Number.isFinite(v))) {
    throw new TypeError(`${fn}: ${what} must be a quaternion [w, x, y, z] of finite numbers, got ${show(q)}`);
  }
  const n = Math.hypot(q[0], q[1], q[2], q[3]);
  if (!(n > 0) || !Number.isFinite(n)) throw new RangeError(`${fn}: ${what} must be non-zero, got ${show(q)}`);
  return q as unknown as Quat;
}

function unit(q: Quat): Quat {
  const n = Math.hypot(q[0], q[1], q[2], q[3]);
  return [q[0] / n, q[1] / n, q[2] / n, q[3] / n];
}

/** `−q`, with `0 − v` so that zero components stay `+0`. */
function neg(q: Quat): Quat {
  return [0 - q[0], 0 - q[1], 0 - q[2], 0 - q[3]];
}

function dot(p: Quat, q: Quat): number {
  return p[0] * q[0] + p[1] * q[1] + p[2] * q[2] + p[3] * q[3];
}

function conj(q: Quat): Quat {
  return [q[0], -q[1], -q[2], -q[3]];
}

/**
 * Aligns a key sequence to one hemisphere, the double-cover fix glTF players need: `q` and `−q`
 * are the same rotation, and slerping to the "wrong" sign turns the long way round. Walking from
 * the first key, each key whose dot with its (already aligned) predecessor is negative is
 * negated; nothing else changes. Returns a new array.
 * @example
 * quatAlign([[1, 0, 0, 0], [-0.8, -0.6, 0, 0], [0.6, 0.8, 0, 0]]); // [[1, 0, 0, 0], [0.8, 0.6, 0, 0], [0.6, 0.8, 0, 0]]
 */
export function quatAlign(keys: readonly Quat[]): Quat[] {
  if (!Array.isArray(keys)) throw new TypeError(`quatAlign: keys must be an array of quaternions, got ${show(keys)}`);
  const out: Quat[] = [];
  keys.forEach((k, i) => {
    const q = checkQuat('quatAlign', `key ${i}`, k);
    const prev = out[i - 1];
    out.push(prev !== undefined && dot(prev, q) < 0 ? neg(q) : [q[0], q[1], q[2], q[3]]);
  });
  return out;
}

/**
 * Faithful slerp of unit quaternions (no hemisphere flip), the angle taken stably by atan2:
 * writes slerp(t, p, q) into dst[o..o + 3], allocating nothing (but for exact antipodes).
 */
function slerpTo(dst: { [k: number]: number }, o: number, t: number, p: ArrayLike<number>, q: ArrayLike<number>): void {
  const p0 = p[0] as number, p1 = p[1] as number, p2 = p[2] as number, p3 = p[3] as number;
  const q0 = q[0] as number, q1 = q[1] as number, q2 = q[2] as number, q3 = q[3] as number;
  if (t === 0 || t === 1) {
    dst[o] = t === 0 ? p0 : q0;
    dst[o + 1] = t === 0 ? p1 : q1;
    dst[o + 2] = t === 0 ? p2 : q2;
    dst[o + 3] = t === 0 ? p3 : q3;
    return;
  }
  const d0 = q0 - p0, d1 = q1 - p1, d2 = q2 - p2, d3 = q3 - p3;
  const s0 = q0 + p0, s1 = q1 + p1, s2 = q2 + p2, s3 = q3 + p3;
  const dn = Math.sqrt(d0 * d0 + d1 * d1 + d2 * d2 + d3 * d3);
  const sn = Math.sqrt(s0 * s0 + s1 * s1 + s2 * s2 + s3 * s3);
  let r0: number, r1: number, r2: number, r3: number;
  if (sn < 1e-9) {
    // Antipodal: the guarded great circle of quatSlerp.
    const r = quatSlerp.interp(t, [p0, p1, p2, p3], [q0, q1, q2, q3]);
    r0 = r[0];
    r1 = r[1];
    r2 = r[2];
    r3 = r[3];
  } else {
    const theta = 2 * Math.atan2(dn, sn);
    if (theta < 1e-9) {
      r0 = p0 + d0 * t;
      r1 = p1 + d1 * t;
      r2 = p2 + d2 * t;
      r3 = p3 + d3 * t;
    } else {
      const st = Math.sin(theta);
      const wa = Math.sin((1 - t) * theta) / st;
      const wb = Math.sin(t * theta) / st;
      r0 = wa * p0 + wb * q0;
      r1 = wa * p1 + wb * q1;
      r2 = wa * p2 + wb * q2;
      r3 = wa * p3 + wb * q3;
    }
  }
  // Renormalised, so the length is 1 to rounding whatever the angle.
  const n = Math.sqrt(r0 * r0 + r1 * r1 + r2 * r2 + r3 * r3);
  dst[o] = r0 / n;
  dst[o + 1] = r1 / n;
  dst[o + 2] = r2 / n;
  dst[o + 3] = r3 / n;
}

// Scratch for squadTo (single-threaded, no re-entrance).
const squadA = /* @__PURE__ */ new Float64Array(4);
const squadB = /* @__PURE__ */ new Float64Array(4);

/** squad(t, q0, a, b, q1) into dst[o..o + 3], allocating nothing. */
function squadTo(dst: { [k: number]: number }, o: number, t: number, q0: Quat, a: Quat, b: Quat, q1: Quat): void {
  slerpTo(squadA, 0, t, q0, q1);
  slerpTo(squadB, 0, t, a, b);
  slerpTo(dst, o, 2 * t * (1 - t), squadA, squadB);
}

/**
 * Shoemake's spherical quadrangle interpolation: `slerp(2t(1 − t), slerp(t, q0, q1),
 * slerp(t, a, b))` (faithful slerps, unit inputs assumed: normalise first). It passes through `q0`
 * at t = 0 and `q1` at t = 1; the control points `a`, `b` shape the tangents there
 * ({@link squadControlPoint}). With `a = q0` and `b = q1` it is the slerp from `q0` to `q1`.
 * @example
 * squad(0.5, [1, 0, 0, 0], [1, 0, 0, 0], [0, 1, 0, 0], [0, 1, 0, 0]); // ≈ [0.7071, 0.7071, 0, 0]
 */
export function squad(t: number, q0: Quat, a: Quat, b: Quat, q1: Quat): Quat {
  const out: [number, number, number, number] = [0, 0, 0, 0];
  squadTo(out, 0, t, q0, a, b, q1);
  return out;
}

/**
 * Shoemake's inner control point of key `q` between its neighbours `prev` and `next` (uniform key
 * spacing): `q exp(−(log(q⁻¹ next) + log(q⁻¹ prev)) / 4)`. The squad through keys with these
 * points is C1. The neighbours are taken in `q`'s hemisphere; inputs are normalised.
 * @example
 * squadControlPoint([1, 0, 0, 0], [Math.SQRT1_2, Math.SQRT1_2, 0, 0], [0, 1, 0, 0]); // ≈ [0.7071, 0.7071, 0, 0] (evenly spaced: the key itself)
 */
export function squadControlPoint(prev: Quat, q: Quat, next: Quat): Quat {
  const k = unit(checkQuat('squadControlPoint', 'q', q));
  let p = unit(checkQuat('squadControlPoint', 'prev', prev));
  let n = unit(checkQuat('squadControlPoint', 'next', next));
  if (dot(k, p) < 0) p = neg(p);
  if (dot(k, n) < 0) n = neg(n);
  const ki = conj(k);
  const lp = qlog(qmul(ki, p));
  const ln = qlog(qmul(ki, n));
  return unit(qmul(k, qexp([0, -(lp[1] + ln[1]) / 4, -(lp[2] + ln[2]) / 4, -(lp[3] + ln[3]) / 4])));
}

const CONTROL_LIMIT = Math.PI / 2;

/** The largest s in [0, 1] with |a + s·b| ≤ π/2, given |a| ≤ π/2 (a root of a quadratic). */
function largestScale(a: readonly number[], b: readonly number[]): number {
  const bb = (b[0] as number) ** 2 + (b[1] as number) ** 2 + (b[2] as number) ** 2;
  const ab = (a[0] as number) * (b[0] as number) + (a[1] as number) * (b[1] as number) + (a[2] as number) * (b[2] as number);
  const aa = (a[0] as number) ** 2 + (a[1] as number) ** 2 + (a[2] as number) ** 2;
  const R2 = CONTROL_LIMIT * CONTROL_LIMIT;
  if (bb + 2 * ab + aa <= R2) return 1;
  const disc = ab * ab - bb * (aa - R2);
  return Math.max(0, Math.min(1, (-ab + Math.sqrt(Math.max(0, disc))) / bb));
}

/** Options of {@link quatSpline}. */
export interface QuatSplineOptions {
  /**
   * The parameter of each key, strictly increasing (for a closed spline one more: the parameter
   * at which the loop is back at the first key). Default: evenly spaced over [0, 1].
   */
  readonly times?: readonly number[];
  /** A loop: the last key runs on to the first, C1 there too. Default `false`. */
  readonly closed?: boolean;
}

interface Segment {
  readonly t0: number;
  readonly inv: number;
  readonly q0: Quat;
  readonly b: Quat;
  readonly a: Quat;
  readonly q1: Quat;
}

function vec(q: Quat): [number, number, number] {
  return [q[1], q[2], q[3]];
}

/**
 * A C1 quaternion spline through `keys` (squad with tangents from the neighbouring keys; see the
 * module notes), as a pointwise stream of unit quaternions, with a bulk kernel (`fill`, width 4)
 * so `sampleInto` and `bindQuaternion` write it without allocating: base value `t` is a parameter in the
 * keys' `times` (default evenly spaced over [0, 1]). Keys are normalised and aligned to one
 * hemisphere first ({@link quatAlign}), so it never turns the long way between neighbours; each
 * key is met exactly as aligned. Outside the first and last times an open spline holds its end
 * keys, a closed one repeats. Angular velocity is continuous at every key (and at the seam of a
 * closed one). At least 2 keys (3 for `closed`).
 * @example
 * const keys: Quat[] = [[1, 0, 0, 0], quatFromAxisAngle([0, 0, 1], 1), quatFromAxisAngle([0, 1, 0], 1)];
 * const s = quatSpline(keys);
 * s.point!(0.5); // ≈ [0.8776, 0, 0, 0.4794] (the middle key)
 * sample(s, baseWith(4)).length; // 5
 */
export function quatSpline(keys: readonly Quat[], options: QuatSplineOptions = {}): Stream<Quat> {
  if (!Array.isArray(keys)) throw new TypeError(`quatSpline: keys must be an array of quaternions, got ${show(keys)}`);
  if (typeof options !== 'object' || options === null) throw new TypeError(`quatSpline: options must be an object, got ${show(options)}`);
  const closed = options.closed ?? false;
  if (typeof closed !== 'boolean') throw new TypeError(`quatSpline: closed must be a boolean, got ${show(closed)}`);
  const n = keys.length;
  if (n < (closed ? 3 : 2)) throw new RangeError(`quatSpline: needs at least ${closed ? 3 : 2} keys${closed ? ' when closed' : ''}, got ${n}`);
  const aligned = quatAlign(keys).map(unit);
  const segCount = closed ? n : n - 1;
  let times: number[];
  if (options.times === undefined) {
    times = Array.from({ length: segCount + 1 }, (_, i) => i / segCount);
  } else {
    const given: unknown = options.times;
    if (!Array.isArray(given) || given.length !== segCount + 1) {
      throw new RangeError(
        `quatSpline: times must be an array of ${segCount + 1} numbers (${closed ? 'one per key and one to close the loop' : 'one per key'}), got ${show(given)}`,
      );
    }
    for (let i = 0; i < given.length; i++) {
      const v: unknown = given[i];
      if (typeof v !== 'number' || !Number.isFinite(v)) throw new RangeError(`quatSpline: times[${i}] must be a finite number, got ${show(v)}`);
      if (i > 0 && !(v > (given[i - 1] as number))) throw new RangeError(`quatSpline: times must increase strictly, got ${show(given)}`);
    }
    times = given.slice() as number[];
  }
  // The key sequence walked by the segments: for a loop, key 0 again at the end, in the
  // hemisphere of the last key (which may be −q0: the double cover).
  const Q: Quat[] = aligned.slice();
  if (closed) {
    const first = aligned[0] as Quat;
    Q.push(dot(aligned[n - 1] as Quat, first) < 0 ? neg(first) : first);
  }
  const m = Q.length; // segCount + 1
  // Per key: the outgoing and incoming control points.
  const outCtl: Quat[] = new Array<Quat>(m);
  const inCtl: Quat[] = new Array<Quat>(m);
  const logRel = (from: Quat, to: Quat): [number, number, number] => {
    const t = dot(from, to) < 0 ? neg(to) : to;
    return vec(qlog(qmul(conj(from), t)));
  };
  for (let i = 0; i < m; i++) {
    const q = Q[i] as Quat;
    // Neighbours: for a loop the keys wrap (key m − 1 is key 0 again).
    const hasPrev = closed || i > 0;
    const hasNext = closed || i < m - 1;
    const prevIdx = i > 0 ? i - 1 : m - 2;
    const nextIdx = i < m - 1 ? i + 1 : 1;
    const dPlus = hasNext ? (i < m - 1 ? (times[i + 1] as number) - (times[i] as number) : (times[1] as number) - (times[0] as number)) : 0;
    const dMinus = hasPrev ? (i > 0 ? (times[i] as number) - (times[i - 1] as number) : (times[m - 1] as number) - (times[m - 2] as number)) : 0;
    const Lp = hasNext ? logRel(q, Q[nextIdx] as Quat) : null;
    const Lm = hasPrev ? logRel(q, Q[prevIdx] as Quat) : null;
    let V: [number, number, number];
    if (Lp && Lm) {
      const s = dPlus + dMinus;
      V = [0, 1, 2].map((k) => ((dMinus * (Lp[k] as number)) / dPlus - (dPlus * (Lm[k] as number)) / dMinus) / s) as [number, number, number];
    } else if (Lp) {
      V = [Lp[0] / dPlus, Lp[1] / dPlus, Lp[2] / dPlus];
    } else {
      const L = Lm as [number, number, number];
      V = [-L[0] / dMinus, -L[1] / dMinus, -L[2] / dMinus];
    }
    // The control offsets X+ = (V Δ+ − L+) / 2 and X− = −(V Δ− + L−) / 2 must stay principal
    // logarithms for the tangents to be V on both sides; very uneven times around a large turn can
    // push one past that, so V is scaled down (the same V on both sides: still C1) until neither
    // is more than 90° (|X| ≤ π/2; at V = 0 both are at most π/4).
    let k = 1;
    if (Lp) k = Math.min(k, largestScale([-Lp[0] / 2, -Lp[1] / 2, -Lp[2] / 2], [(V[0] * dPlus) / 2, (V[1] * dPlus) / 2, (V[2] * dPlus) / 2]));
    if (Lm) k = Math.min(k, largestScale([-Lm[0] / 2, -Lm[1] / 2, -Lm[2] / 2], [(-V[0] * dMinus) / 2, (-V[1] * dMinus) / 2, (-V[2] * dMinus) / 2]));
    if (k < 1) V = [V[0] * k, V[1] * k, V[2] * k];
    if (Lp) outCtl[i] = unit(qmul(q, qexp([0, (V[0] * dPlus - Lp[0]) / 2, (V[1] * dPlus - Lp[1]) / 2, (V[2] * dPlus - Lp[2]) / 2])));
    if (Lm) inCtl[i] = unit(qmul(q, qexp([0, -(V[0] * dMinus + Lm[0]) / 2, -(V[1] * dMinus + Lm[1]) / 2, -(V[2] * dMinus + Lm[2]) / 2])));
  }
  const segments: Segment[] = [];
  for (let i = 0; i < segCount; i++) {
    const q0 = Q[i] as Quat;
    const q1 = Q[i + 1] as Quat;
    // Control points follow their key's sign in this segment (q1 is in q0's hemisphere).
    const b = outCtl[i] as Quat;
    const a = inCtl[i + 1] as Quat;
    const t0 = times[i] as number;
    segments.push({ t0, inv: 1 / ((times[i + 1] as number) - t0), q0, b, a, q1 });
  }
  const first = times[0] as number;
  const last = times[segCount] as number;
  const period = last - first;
  /** The value at t into dst[o..o + 3]: the one evaluation behind both the point and the kernel. */
  const at = (dst: { [k: number]: number }, o: number, t: number): void => {
    let s = t;
    let end: Quat | null = null;
    if (closed) s = first + ((((t - first) % period) + period) % period);
    else if (s <= first) end = Q[0] as Quat;
    else if (s >= last) end = Q[m - 1] as Quat;
    if (end === null) {
      // Binary search for the segment containing s.
      let lo = 0;
      let hi = segCount - 1;
      while (lo < hi) {
        const mid = (lo + hi + 1) >> 1;
        if ((segments[mid] as Segment).t0 <= s) lo = mid;
        else hi = mid - 1;
      }
      const g = segments[lo] as Segment;
      const u = (s - g.t0) * g.inv;
      if (u !== 0) {
        squadTo(dst, o, u, g.q0, g.b, g.a, g.q1);
        return;
      }
      end = g.q0;
    }
    dst[o] = end[0];
    dst[o + 1] = end[1];
    dst[o + 2] = end[2];
    dst[o + 3] = end[3];
  };
  const f = (t: number): Quat => {
    const out: [number, number, number, number] = [0, 0, 0, 0];
    at(out, 0, t);
    return out;
  };
  // The bulk kernel (sampleInto, bindQuaternion): four numbers per frame, allocation-free.
  const fill = markKernel((base: BaseLike, out: NumericArray, offset: number, stride: number) => {
    const n = base.length;
    for (let i = 0, k = offset; i < n; i++, k += stride) at(out, k, base[i] as number);
  });
  return pointwise(f, { fill, width: 4 });
}
