/**
 * The paper's quaternion sub-library: `Quat = [w, x, y, z]`, `<*>` (`qscale`), `<+>` (`qadd`),
 * `<.>` (`qdot`), `norm` (`qnormalize`), the Hamilton product (`qmul`) and slerp.
 *
 * Laws (property-tested): slerp of unit quaternions has unit length; `quatSlerp(0, p, q)` is
 * `qnormalize(p)` and `quatSlerp(1, p, q)` is `qnormalize(q)`; `quatSlerpShortest` never turns
 * more than 180° (the dot of its endpoints is made non-negative).
 * @module
 */
import { show } from '../errors.js';
import type { Interp } from '../interp/interp.js';
import { slerpFill } from '../fast/slerp.js';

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
 * The paper's `instance Interp Quaternion where interp = slerp`, with numerical guards
 * (decision 8): inputs normalised, dot clamped to [-1, 1], normalised lerp for (near-)identical
 * inputs, a perpendicular great circle for antipodal ones, no hemisphere flip (it may turn the
 * long way, as the paper's does).
 * @example
 * quatSlerp.interp(0.5, [1, 0, 0, 0], [0, 1, 0, 0]); // [0.7071…, 0.7071…, 0, 0]
 */
export const quatSlerp: Interp<Quat> = {
  interp: (t, a, b) => slerpPair(a, b, false)(t),
  prepare: (a, b) => slerpPair(a, b, false),
  prepareFill: (a, b) => slerpFill(a, b, false),
};

/**
 * Slerp along the shorter arc: the second quaternion is negated when the dot product is
 * negative (`q` and `-q` are the same rotation). The "newtype" variant of {@link quatSlerp}.
 * @example
 * quatSlerpShortest.interp(0.5, [1, 0, 0, 0], [-0.8, 0.6, 0, 0]); // [0.9487, -0.3162, 0, 0]
 */
export const quatSlerpShortest: Interp<Quat> = {
  interp: (t, a, b) => slerpPair(a, b, true)(t),
  prepare: (a, b) => slerpPair(a, b, true),
  prepareFill: (a, b) => slerpFill(a, b, true),
};
