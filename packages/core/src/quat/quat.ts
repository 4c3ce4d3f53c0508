/**
 * The paper's quaternion sub-library: `Quat = [w, x, y, z]`, `<*>` (`qscale`), `<+>` (`qadd`),
 * `<.>` (`qdot`), `norm` (`qnormalize`), the Hamilton product (`qmul`) and slerp.
 *
 * Laws (property-tested): slerp of unit quaternions has unit length; `quatSlerp(0, p, q)` is
 * `qnormalize(p)` and `quatSlerp(1, p, q)` is `qnormalize(q)`; `quatSlerpShortest` never turns
 * more than 180° (the dot of its endpoints is made non-negative).
 * @module
 */
import { checkMagnitude, show } from '../errors.js';
import type { Interp } from '../interp/interp.js';
import type { Metric, VectorSpace } from '../interp/structure.js';
import { slerpFill } from './slerp.js';

/** A quaternion `[w, x, y, z]` (the paper's `Quat (w, x, y, z)`). */
export type Quat = readonly [number, number, number, number];

/**
 * Scalar times quaternion (the paper's `x <*> q`).
 * @example
 * qscale(2, [1, 0, 0, 0]); // [2, 0, 0, 0]
 */
export function qscale(s: number, q: Quat): Quat {
  return [s * q[0], s * q[1], s * q[2], s * q[3]];
}

/**
 * Componentwise sum (the paper's `p <+> q`).
 * @example
 * qadd([1, 0, 0, 0], [0, 1, 0, 0]); // [1, 1, 0, 0]
 */
export function qadd(p: Quat, q: Quat): Quat {
  return [p[0] + q[0], p[1] + q[1], p[2] + q[2], p[3] + q[3]];
}

/**
 * 4-D dot product (the paper's `p <.> q`).
 * @example
 * qdot([1, 2, 3, 4], [1, 1, 1, 1]); // 10
 */
export function qdot(p: Quat, q: Quat): number {
  return p[0] * q[0] + p[1] * q[1] + p[2] * q[2] + p[3] * q[3];
}

/**
 * Normalises to unit length (the paper's `norm`); a `RangeError` for the zero quaternion.
 * @example
 * qnormalize([2, 0, 0, 0]); // [1, 0, 0, 0]
 */
export function qnormalize(q: Quat): Quat {
  const n = Math.sqrt(qdot(q, q));
  if (!(n > 0) || !Number.isFinite(n)) {
    throw new RangeError(`qnormalize: cannot normalise ${show(q)} (length ${n})`);
  }
  return [q[0] / n, q[1] / n, q[2] / n, q[3] / n];
}

/**
 * Hamilton product `p * q` (apply `q`, then `p`).
 * @example
 * qmul([0, 1, 0, 0], [0, 1, 0, 0]); // [-1, 0, 0, 0]  (i * i = -1)
 */
export function qmul(p: Quat, q: Quat): Quat {
  const [pw, px, py, pz] = p;
  const [qw, qx, qy, qz] = q;
  return [
    pw * qw - px * qx - py * qy - pz * qz,
    pw * qx + px * qw + py * qz - pz * qy,
    pw * qy - px * qz + py * qw + pz * qx,
    pw * qz + px * qy - py * qx + pz * qw,
  ];
}

/**
 * Quaternion from an axis (need not be unit) and an angle in radians.
 * @example
 * quatFromAxisAngle([0, 0, 1], Math.PI); // ≈ [0, 0, 0, 1]
 */
export function quatFromAxisAngle(axis: readonly [number, number, number], angle: number): Quat {
  const n = Math.hypot(axis[0], axis[1], axis[2]);
  if (!(n > 0)) throw new RangeError(`quatFromAxisAngle: the axis must be non-zero, got ${show(axis)}`);
  const s = Math.sin(angle / 2) / n;
  return [Math.cos(angle / 2), axis[0] * s, axis[1] * s, axis[2] * s];
}

/**
 * The conjugate `[w, −x, −y, −z]`; for a unit quaternion, the inverse rotation.
 * @example
 * qconjugate([1, 2, 3, 4]); // [1, -2, -3, -4]
 */
export function qconjugate(q: Quat): Quat {
  return [q[0], -q[1], -q[2], -q[3]];
}

/**
 * The multiplicative inverse `conj(q) / |q|²`, so `qmul(q, qinverse(q))` is `[1, 0, 0, 0]`
 * (to rounding); a `RangeError` for the zero quaternion (or a non-finite one).
 * @example
 * qinverse([1, 1, 1, 1]); // [0.25, -0.25, -0.25, -0.25]
 */
export function qinverse(q: Quat): Quat {
  const n2 = qdot(q, q);
  if (!(n2 > 0) || !Number.isFinite(n2)) throw new RangeError(`qinverse: cannot invert ${show(q)} (squared length ${n2})`);
  return [q[0] / n2, -q[1] / n2, -q[2] / n2, -q[3] / n2];
}

/** `ln |q|`, exactly 0 when the squared length rounds to 1, without overflow for huge inputs. */
function logNorm(w: number, x: number, y: number, z: number): number {
  const s = w * w + x * x + y * y + z * z;
  return s >= 1e-300 && s <= 1e300 ? 0.5 * Math.log(s) : Math.log(Math.hypot(w, x, y, z));
}

/**
 * The quaternion logarithm, the inverse of {@link qexp}: for `q = |q|·[cos φ, sin φ·n̂]` with a
 * unit axis `n̂` and `φ ∈ [0, π]`, `qlog(q) = [ln |q|, φ·n̂]`. For a unit quaternion (a rotation
 * by `θ` about `n̂`, `φ = θ/2`) it is the pure quaternion `[0, θ/2·n̂]`: the rotation's tangent
 * vector at the identity, halved. The scalar part `ln |q|` is exactly 0 when `|q|²` rounds to 1.
 *
 * Numerics: `φ = atan2(|v|, w)` and the axis `v/|v|` are accurate for every `|v|`, with no
 * cancellation near the identity (`|v| → 0`: no series is needed, `φ·v/|v| → v/w`); tiny and
 * subnormal vector parts are rescaled before the axis is taken.
 * At the antipode (`v = 0`, `w < 0`) the axis is undetermined and the x axis is taken:
 * `qlog([-1, 0, 0, 0])` is `[0, π, 0, 0]`. A `RangeError` for the zero quaternion or a
 * non-finite one.
 * @example
 * qlog([Math.SQRT1_2, Math.SQRT1_2, 0, 0]); // ≈ [0, 0.7853981633974483, 0, 0]
 * qlog([1, 0, 0, 0]); // [0, 0, 0, 0]
 */
export function qlog(q: Quat): Quat {
  const [w, x, y, z] = q;
  const v = Math.hypot(x, y, z);
  const n = Math.hypot(w, v);
  if (!(n > 0) || !Number.isFinite(n)) throw new RangeError(`qlog: the logarithm needs a non-zero finite quaternion, got ${show(q)}`);
  const l = logNorm(w, x, y, z);
  if (v === 0) {
    if (w > 0) return [l, 0, 0, 0];
    return [l, Math.PI, 0, 0];
  }
  const phi = Math.atan2(v, w);
  if (v < 1e-150) {
    // Tiny (even subnormal) vector parts: take the axis from a rescaled copy, keeping its digits.
    const X = x * 2 ** 600, Y = y * 2 ** 600, Z = z * 2 ** 600;
    const V = Math.hypot(X, Y, Z);
    return [l, phi * (X / V), phi * (Y / V), phi * (Z / V)];
  }
  return [l, phi * (x / v), phi * (y / v), phi * (z / v)];
}

/**
 * The quaternion exponential: `qexp([a, v]) = e^a·[cos |v|, sin |v|·v/|v|]`, the inverse of
 * {@link qlog} (`qexp(qlog(q))` is `q` to rounding, and `qlog(qexp(p))` is `p` when `|v| < π`).
 * For a pure quaternion `[0, θ/2·n̂]` it is the unit quaternion of the rotation by `θ` about `n̂`.
 * `sin |v| / |v|` is accurate for every `|v|` (the limit 1 at `|v| = 0`). A `RangeError` for a
 * non-finite input.
 * @example
 * qexp([0, Math.PI / 4, 0, 0]); // ≈ [0.7071067811865476, 0.7071067811865475, 0, 0]
 * qexp([0, 0, 0, 0]); // [1, 0, 0, 0]
 */
export function qexp(p: Quat): Quat {
  const [a, x, y, z] = p;
  if (!Number.isFinite(a) || !Number.isFinite(x) || !Number.isFinite(y) || !Number.isFinite(z)) {
    throw new RangeError(`qexp: the exponential needs a finite quaternion, got ${show(p)}`);
  }
  const r = Math.hypot(x, y, z);
  const e = a === 0 ? 1 : Math.exp(a);
  if (r === 0) return [e, 0, 0, 0];
  const k = (e * Math.sin(r)) / r;
  return [e * Math.cos(r), k * x, k * y, k * z];
}

/** The `check` of the quaternion dictionaries: 4 finite components within `MAX_MAGNITUDE`, not all zero. */
function checkQuat(fn: string, name: string, q: unknown): void {
  if (!Array.isArray(q) || q.length !== 4) throw new TypeError(`${fn}: ${name} must be a quaternion [w, x, y, z] of 4 finite numbers, got ${show(q)}`);
  for (let k = 0; k < 4; k++) checkMagnitude(fn, `${name}[${k}]`, q[k]);
  const n = Math.sqrt(qdot(q as unknown as Quat, q as unknown as Quat));
  if (!(n > 0)) throw new RangeError(`${fn}: ${name} must be a non-zero quaternion (its length is ${n}), got ${show(q)}`);
}

/** Precomputes the slerp between two quaternions: the angle is computed once per pair. */
function slerpPair(a: Quat, b: Quat, shortest: boolean): (u: number) => Quat {
  const p = qnormalize(a);
  let q = qnormalize(b);
  let d = qdot(p, q);
  if (shortest && d < 0) {
    q = [-q[0], -q[1], -q[2], -q[3]];
    d = -d;
  }
  d = Math.min(1, Math.max(-1, d));
  const theta = Math.acos(d);
  const st = Math.sin(theta);
  if (st < 1e-9) {
    if (d > 0) {
      // Identical or parallel: normalised lerp.
      return (u) => {
        const r: Quat = [p[0] + (q[0] - p[0]) * u, p[1] + (q[1] - p[1]) * u, p[2] + (q[2] - p[2]) * u, p[3] + (q[3] - p[3]) * u];
        return u === 0 ? p : qnormalize(r);
      };
    }
    // Antipodal: any great circle through p and -p; take the one through a perpendicular.
    const perp: Quat = [-p[1], p[0], -p[3], p[2]];
    return (u) => {
      const c = Math.cos(Math.PI * u);
      const s = Math.sin(Math.PI * u);
      return [c * p[0] + s * perp[0], c * p[1] + s * perp[1], c * p[2] + s * perp[2], c * p[3] + s * perp[3]];
    };
  }
  // With an obtuse angle, acos near -1 is ill-conditioned: sin θ, and so both weights, can be off
  // by eps / (1 + dot) (a 1e-3 length error a few 1e-7 rad from antipodal). Their ratio stays
  // accurate, so renormalising puts the result back on the unit sphere; the endpoints stay exact.
  const renormalise = d < 0;
  return (u) => {
    const wa = Math.sin((1 - u) * theta) / st;
    const wb = Math.sin(u * theta) / st;
    const r: Quat = [wa * p[0] + wb * q[0], wa * p[1] + wb * q[1], wa * p[2] + wb * q[2], wa * p[3] + wb * q[3]];
    return renormalise && u !== 0 && u !== 1 ? qnormalize(r) : r;
  };
}

/**
 * Slerp state for the allocation-free paths: `[p0..p3, q0..q3, θ, sin θ, mode]` with mode 0 for
 * the weighted form (1 when it renormalises), 2 for the normalised lerp, 3 for antipodal inputs.
 * Exactly the arithmetic of `slerpPair`, so `interpInto` and `prepareInto` write what `interp` gives.
 */
function slerpSetup(S: Float64Array, a: Quat, b: Quat, shortest: boolean, fn: string): void {
  const na = Math.sqrt(qdot(a, a));
  const nb = Math.sqrt(qdot(b, b));
  if (!(na > 0) || !Number.isFinite(na)) throw new RangeError(`${fn}: cannot normalise ${show(a)} (length ${na})`);
  if (!(nb > 0) || !Number.isFinite(nb)) throw new RangeError(`${fn}: cannot normalise ${show(b)} (length ${nb})`);
  const p0 = a[0] / na, p1 = a[1] / na, p2 = a[2] / na, p3 = a[3] / na;
  let q0 = b[0] / nb, q1 = b[1] / nb, q2 = b[2] / nb, q3 = b[3] / nb;
  let d = p0 * q0 + p1 * q1 + p2 * q2 + p3 * q3;
  if (shortest && d < 0) {
    q0 = -q0; q1 = -q1; q2 = -q2; q3 = -q3;
    d = -d;
  }
  d = Math.min(1, Math.max(-1, d));
  const theta = Math.acos(d);
  const st = Math.sin(theta);
  S[0] = p0; S[1] = p1; S[2] = p2; S[3] = p3;
  S[4] = q0; S[5] = q1; S[6] = q2; S[7] = q3;
  S[8] = theta;
  S[9] = st;
  S[10] = st < 1e-9 ? (d > 0 ? 2 : 3) : d < 0 ? 1 : 0;
}

function slerpEval(S: Float64Array, out: Quat, u: number): Quat {
  const o = out as unknown as number[];
  const p0 = S[0] as number, p1 = S[1] as number, p2 = S[2] as number, p3 = S[3] as number;
  const q0 = S[4] as number, q1 = S[5] as number, q2 = S[6] as number, q3 = S[7] as number;
  const mode = S[10] as number;
  let r0: number, r1: number, r2: number, r3: number;
  let normalise: boolean;
  if (mode === 3) {
    const c = Math.cos(Math.PI * u);
    const s = Math.sin(Math.PI * u);
    o[0] = c * p0 - s * p1; o[1] = c * p1 + s * p0; o[2] = c * p2 - s * p3; o[3] = c * p3 + s * p2;
    return out;
  }
  if (mode === 2) {
    r0 = p0 + (q0 - p0) * u; r1 = p1 + (q1 - p1) * u; r2 = p2 + (q2 - p2) * u; r3 = p3 + (q3 - p3) * u;
    normalise = u !== 0;
    if (!normalise) {
      r0 = p0; r1 = p1; r2 = p2; r3 = p3;
    }
  } else {
    const theta = S[8] as number, st = S[9] as number;
    const wa = Math.sin((1 - u) * theta) / st;
    const wb = Math.sin(u * theta) / st;
    r0 = wa * p0 + wb * q0; r1 = wa * p1 + wb * q1; r2 = wa * p2 + wb * q2; r3 = wa * p3 + wb * q3;
    normalise = mode === 1 && u !== 0 && u !== 1;
  }
  if (normalise) {
    const n = Math.sqrt(r0 * r0 + r1 * r1 + r2 * r2 + r3 * r3);
    o[0] = r0 / n; o[1] = r1 / n; o[2] = r2 / n; o[3] = r3 / n;
  } else {
    o[0] = r0; o[1] = r1; o[2] = r2; o[3] = r3;
  }
  return out;
}

const slerpScratch = /* @__PURE__ */ new Float64Array(11);

function slerpInto(shortest: boolean, fn: string): (out: Quat, t: number, a: Quat, b: Quat) => Quat {
  return (out, t, a, b) => {
    slerpSetup(slerpScratch, a, b, shortest, fn);
    return slerpEval(slerpScratch, out, t);
  };
}

function slerpPrepareInto(shortest: boolean, fn: string): (a: Quat, b: Quat) => (out: Quat, t: number) => Quat {
  return (a, b) => {
    const S = new Float64Array(11);
    slerpSetup(S, a, b, shortest, fn);
    return (out, t) => slerpEval(S, out, t);
  };
}

/**
 * The rotation angle between the rotations of `p` and `q` (either need not be unit), in
 * radians in `[0, π]`: `2·acos(|p̂·q̂|)`, computed stably as `4·atan2(|q̂ − p̂|, |q̂ + p̂|)` after
 * turning `q̂` into `p̂`'s hemisphere (acos loses half the digits near 1). `q` and `−q` are the
 * same rotation, at distance 0. A metric on rotations.
 * @example
 * quatAngle([1, 0, 0, 0], [0, 0, 0, 1]); // ≈ 3.141592653589793
 * quatAngle([1, 0, 0, 0], [-1, 0, 0, 0]); // 0
 */
export function quatAngle(p: Quat, q: Quat): number {
  const np = Math.hypot(p[0], p[1], p[2], p[3]);
  let nq = Math.hypot(q[0], q[1], q[2], q[3]);
  if (p[0] * q[0] + p[1] * q[1] + p[2] * q[2] + p[3] * q[3] < 0) nq = -nq;
  const a0 = p[0] / np, a1 = p[1] / np, a2 = p[2] / np, a3 = p[3] / np;
  const b0 = q[0] / nq, b1 = q[1] / nq, b2 = q[2] / nq, b3 = q[3] / nq;
  const d = Math.hypot(b0 - a0, b1 - a1, b2 - a2, b3 - a3);
  const s = Math.hypot(b0 + a0, b1 + a1, b2 + a2, b3 + a3);
  return 4 * Math.atan2(d, s);
}

/**
 * Quaternions as a vector space through the logarithm chart at the identity, and the rotation
 * angle as their metric: `zero` is the identity `[1, 0, 0, 0]`, `add(p, q) = qexp(qlog p + qlog q)`,
 * `sub(p, q) = qexp(qlog p − qlog q)`, `scale(s, q) = qexp(s·qlog q)` (for a unit `q`, the
 * rotation about the same axis by `s` times the angle), `distance` is {@link quatAngle}.
 * The axioms hold (to 1e-9) on quaternions whose logarithms, and the sums of them a law forms,
 * stay inside the chart (vector part of length below π: every quaternion off the negative real
 * axis); `add` is the chart's sum, commutative, not the Hamilton product.
 */
const quatStructure: VectorSpace<Quat> & Metric<Quat> = {
  zero: [1, 0, 0, 0],
  add: (p, q) => {
    const a = qlog(p);
    const b = qlog(q);
    return qexp([a[0] + b[0], a[1] + b[1], a[2] + b[2], a[3] + b[3]]);
  },
  sub: (p, q) => {
    const a = qlog(p);
    const b = qlog(q);
    return qexp([a[0] - b[0], a[1] - b[1], a[2] - b[2], a[3] - b[3]]);
  },
  scale: (s, q) => {
    const a = qlog(q);
    return qexp([s * a[0], s * a[1], s * a[2], s * a[3]]);
  },
  distance: quatAngle,
};

/**
 * The paper's `instance Interp Quaternion where interp = slerp`, with numerical guards
 * (decision 8): inputs normalised, dot clamped to [-1, 1], normalised lerp for (near-)identical
 * inputs, a perpendicular great circle for antipodal ones, no hemisphere flip (it may turn the
 * long way, as the paper's does).
 *
 * Also a vector space through the logarithm chart at the identity (`zero = [1, 0, 0, 0]`,
 * `add(p, q) = qexp(qlog p + qlog q)`, `sub` likewise, `scale(s, q) = qexp(s·qlog q)`: the
 * rotation about the same axis by `s` times the angle; the axioms hold while the logarithms stay
 * below π in length), with the rotation angle {@link quatAngle} as its metric.
 * @example
 * quatSlerp.interp(0.5, [1, 0, 0, 0], [0, 1, 0, 0]); // ≈ [0.7071, 0.7071, 0, 0]
 */
export const quatSlerp: Interp<Quat> & VectorSpace<Quat> & Metric<Quat> = /* @__PURE__ */ (() => ({
  ...quatStructure,
  interp: (t, a, b) => slerpPair(a, b, false)(t),
  prepare: (a, b) => slerpPair(a, b, false),
  interpInto: slerpInto(false, 'quatSlerp'),
  prepareInto: slerpPrepareInto(false, 'quatSlerp'),
  prepareFill: (a, b) => slerpFill(a, b, false),
  check: checkQuat,
}))();

/**
 * Slerp along the shorter arc: the second quaternion is negated when the dot product is
 * negative (`q` and `-q` are the same rotation). The "newtype" variant of {@link quatSlerp}.
 * @example
 * quatSlerpShortest.interp(0.5, [1, 0, 0, 0], [-0.8, 0.6, 0, 0]); // ≈ [0.9487, -0.3162, 0, 0]
 */
export const quatSlerpShortest: Interp<Quat> & VectorSpace<Quat> & Metric<Quat> = /* @__PURE__ */ (() => ({
  ...quatStructure,
  interp: (t, a, b) => slerpPair(a, b, true)(t),
  prepare: (a, b) => slerpPair(a, b, true),
  interpInto: slerpInto(true, 'quatSlerpShortest'),
  prepareInto: slerpPrepareInto(true, 'quatSlerpShortest'),
  prepareFill: (a, b) => slerpFill(a, b, true),
  check: checkQuat,
}))();
