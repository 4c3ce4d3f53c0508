/** Quaternions, semantics.md section 10 (decision 8): the basics, slerp and every edge case. */
import { describe, expect, test } from 'vitest';
import { qadd, qdot, qmul, qnormalize, qscale, quatFromAxisAngle, quatSlerp, quatSlerpShortest, type Quat } from '@kinema/core';
import { expectApprox, expectRangeError } from './helpers.js';

const norm = (q: Quat) => Math.sqrt(qdot(q, q));
const S = quatSlerp.interp;
const SS = quatSlerpShortest.interp;

describe('basics', () => {
  test('qscale, qadd, qdot, qnormalize', () => {
    expect(qscale(2, [1, -2, 3, 0.5])).toEqual([2, -4, 6, 1]);
    expect(qadd([1, 0, 0, 0], [0, 1, 2, 3])).toEqual([1, 1, 2, 3]);
    expect(qdot([1, 2, 3, 4], [1, 1, 1, 1])).toBe(10);
    expect(qnormalize([2, 0, 0, 0])).toEqual([1, 0, 0, 0]);
    expect(qnormalize([0, 3, 0, 4])).toEqual([0, 0.6, 0, 0.8]);
  });

  test('qmul: i*j = k, j*k = i, k*i = j, i*i = -1, ij = -ji, identity', () => {
    const one: Quat = [1, 0, 0, 0];
    const i: Quat = [0, 1, 0, 0];
    const j: Quat = [0, 0, 1, 0];
    const k: Quat = [0, 0, 0, 1];
    expect(qmul(i, j)).toEqual([0, 0, 0, 1]);
    expect(qmul(j, k)).toEqual([0, 1, 0, 0]);
    expect(qmul(k, i)).toEqual([0, 0, 1, 0]);
    expect(qmul(j, i)).toEqual([0, 0, 0, -1]);
    expect(qmul(i, i)).toEqual([-1, 0, 0, 0]);
    expect(qmul(k, k)).toEqual([-1, 0, 0, 0]);
    expect(qmul(one, [0.5, 1, 2, 3])).toEqual([0.5, 1, 2, 3]);
    expect(qmul([0.5, 1, 2, 3], one)).toEqual([0.5, 1, 2, 3]);
    // Composition: two quarter turns about z make a half turn.
    const qz = quatFromAxisAngle([0, 0, 2], Math.PI / 2);
    expectApprox(qmul(qz, qz), [0, 0, 0, 1], 1e-15);
  });

  test('the zero quaternion throws a RangeError (qnormalize and slerp)', () => {
    expectRangeError(() => qnormalize([0, 0, 0, 0]), 'qnormalize', '[0,0,0,0]');
    expect(() => S(0.5, [0, 0, 0, 0], [1, 0, 0, 0])).toThrow(RangeError);
    expect(() => S(0.5, [1, 0, 0, 0], [0, 0, 0, 0])).toThrow(RangeError);
    expect(() => quatSlerp.prepare?.([0, 0, 0, 0], [1, 0, 0, 0])).toThrow(RangeError);
    expect(() => qnormalize([NaN, 0, 0, 0])).toThrow(RangeError);
    expect(() => quatFromAxisAngle([0, 0, 0], 1)).toThrow(/quatFromAxisAngle/);
  });
});

describe('slerp (section 10)', () => {
  test('basic vectors', () => {
    expectApprox(S(0.5, [1, 0, 0, 0], [0, 1, 0, 0]), [Math.SQRT1_2, Math.SQRT1_2, 0, 0]);
    expectApprox(S(0.25, [1, 0, 0, 0], [0, 1, 0, 0]), [0.9238795325112867, 0.3826834323650898, 0, 0]);
  });

  test('slerp 0 q1 q2 is norm q1, not q1; slerp 1 is norm q2', () => {
    expect(S(0, [2, 0, 0, 0], [0, 1, 0, 0])).toEqual([1, 0, 0, 0]);
    expect(S(1, [2, 0, 0, 0], [0, 3, 0, 0])).toEqual([0, 1, 0, 0]);
  });

  test('identical or parallel inputs give norm q (no NaN)', () => {
    const q: Quat = [1, 2, 3, 4];
    const n = qnormalize(q);
    for (const t of [0, 0.25, 0.5, 1, 1.5, -0.5]) {
      const r = S(t, q, q);
      expect(r.every(Number.isFinite)).toBe(true);
      expectApprox(r, n, 1e-12);
    }
    expectApprox(S(0.5, [1, 0, 0, 0], [2, 0, 0, 0]), [1, 0, 0, 0]);
    // The dot of the normalised inputs can round above 1: clamped, still no NaN.
    const p = qnormalize([0.1, 0.7, 0.3, 0.2]);
    expect(S(0.3, p, [p[0], p[1], p[2], p[3]]).every(Number.isFinite)).toBe(true);
  });

  test('antipodal inputs give a unit quaternion on a great circle through both', () => {
    for (const q1 of [[1, 0, 0, 0], [0.5, 0.5, 0.5, 0.5], [0, 0, 0.6, 0.8]] as Quat[]) {
      const q2 = qscale(-1, q1);
      const mid = S(0.5, q1, q2);
      expect(Math.abs(norm(mid) - 1)).toBeLessThan(1e-12);
      expect(Math.abs(qdot(mid, q1))).toBeLessThan(1e-12); // half way: perpendicular to both ends
      expectApprox(S(0, q1, q2), q1, 1e-12);
      expectApprox(S(1, q1, q2), q2, 1e-12);
      for (const t of [0.1, 0.3, 0.7]) {
        const r = S(t, q1, q2);
        expect(Math.abs(norm(r) - 1)).toBeLessThan(1e-12);
        expect(Math.abs(qdot(r, q1) - Math.cos(Math.PI * t))).toBeLessThan(1e-12);
      }
    }
  });

  test('the long way (faithful) and the shortest path', () => {
    expectApprox(S(0.5, [1, 0, 0, 0], [-0.8, 0.6, 0, 0]), [0.316228, 0.948683, 0, 0], 2e-6);
    expectApprox(SS(0.5, [1, 0, 0, 0], [-0.8, 0.6, 0, 0]), [0.948683, -0.316228, 0, 0], 2e-6);
    expectApprox(S(0.5, [1, 0, 0, 0], [-0.8, 0.6, 0, 0]), [1 / Math.sqrt(10), 3 / Math.sqrt(10), 0, 0]);
    expectApprox(SS(0.5, [1, 0, 0, 0], [-0.8, 0.6, 0, 0]), [3 / Math.sqrt(10), -1 / Math.sqrt(10), 0, 0]);
    // With a positive dot both agree.
    expect(SS(0.3, [1, 0, 0, 0], [0.8, 0.6, 0, 0])).toEqual(S(0.3, [1, 0, 0, 0], [0.8, 0.6, 0, 0]));
    // Antipodal under shortest becomes the identical case: constant.
    expectApprox(SS(0.5, [1, 0, 0, 0], [-1, 0, 0, 0]), [1, 0, 0, 0]);
    // At t = 1 the shortest path ends at -q2: the same rotation.
    expectApprox(SS(1, [1, 0, 0, 0], [-0.8, 0.6, 0, 0]), [0.8, -0.6, 0, 0]);
  });

  test('extrapolation stays on the great circle (1.5 and -0.5)', () => {
    expectApprox(S(1.5, [1, 0, 0, 0], [0, 1, 0, 0]), [-0.707107, 0.707107, 0, 0], 1e-6);
    expectApprox(S(-0.5, [1, 0, 0, 0], [0, 1, 0, 0]), [0.707107, -0.707107, 0, 0], 1e-6);
    expectApprox(S(-0.5, [1, 0, 0, 0], [0, 1, 0, 0]), [Math.SQRT1_2, -Math.SQRT1_2, 0, 0]);
  });

  test('prepare agrees with interp', () => {
    const a: Quat = [0.9, 0.1, -0.3, 0.2];
    const b: Quat = [-0.2, 0.5, 0.5, 0.6];
    for (const d of [quatSlerp, quatSlerpShortest]) {
      const f = d.prepare?.(a, b);
      expect(f).toBeTypeOf('function');
      for (const t of [0, 0.2, 0.5, 1, 1.7]) expect(f?.(t)).toEqual(d.interp(t, a, b));
    }
  });

  test('quatFromAxisAngle', () => {
    expectApprox(quatFromAxisAngle([0, 0, 1], Math.PI), [Math.cos(Math.PI / 2), 0, 0, 1]);
    expectApprox(quatFromAxisAngle([2, 0, 0], Math.PI / 2), [Math.SQRT1_2, Math.SQRT1_2, 0, 0]);
  });
});
