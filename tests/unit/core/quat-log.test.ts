/** qconjugate, qinverse, qlog, qexp, quatAngle: values, edge cases and round-trip laws. */
import { describe, expect, test } from 'vitest';
import fc from 'fast-check';
import { qconjugate, qdot, qexp, qinverse, qlog, qmul, qnormalize, quatAngle, quatFromAxisAngle, quatSlerp, type Quat } from '@kinema/core';
import { quat, unitQuat } from '../arbitraries.js';
import { expectApprox, expectRangeError } from './helpers.js';

const close4 = (a: Quat, b: Quat, tol: number) => a.every((v, k) => Math.abs(v - (b[k] as number)) <= tol);

describe('qconjugate and qinverse', () => {
  test('values', () => {
    expect(qconjugate([1, 2, 3, 4])).toEqual([1, -2, -3, -4]);
    expect(qinverse([1, 1, 1, 1])).toEqual([0.25, -0.25, -0.25, -0.25]);
    expect(qinverse([0, 2, 0, 0])).toEqual([0, -0.5, -0, -0]);
  });
  test('q * q⁻¹ = q⁻¹ * q = 1, and q⁻¹ = conj(q) for unit q', () => {
    fc.assert(
      fc.property(quat, (q) => {
        expect(close4(qmul(q, qinverse(q)), [1, 0, 0, 0], 1e-12)).toBe(true);
        expect(close4(qmul(qinverse(q), q), [1, 0, 0, 0], 1e-12)).toBe(true);
      }),
    );
    fc.assert(fc.property(unitQuat, (q) => close4(qinverse(q), qconjugate(q), 1e-15)));
  });
  test('the zero quaternion throws', () => {
    expectRangeError(() => qinverse([0, 0, 0, 0]), 'qinverse', '[0,0,0,0]');
  });
});

describe('qlog and qexp', () => {
  test('a rotation by θ about n is [0, θ/2·n]', () => {
    expect(qlog([1, 0, 0, 0])).toEqual([0, 0, 0, 0]);
    expectApprox(qlog(quatFromAxisAngle([0, 0, 1], Math.PI / 2)), [0, 0, 0, Math.PI / 4], 1e-15);
    expectApprox(qlog(quatFromAxisAngle([1, 2, 2], 2)), [0, 1 / 3, 2 / 3, 2 / 3], 1e-15);
    expectApprox(qexp([0, 0, 0, Math.PI / 4]), quatFromAxisAngle([0, 0, 1], Math.PI / 2), 1e-15);
    expect(qexp([0, 0, 0, 0])).toEqual([1, 0, 0, 0]);
    expectApprox(qexp([Math.log(2), 0, 0, 0]), [2, 0, 0, 0], 1e-15);
  });
  test('unit quaternions have a pure logarithm (scalar part 0 to rounding)', () => {
    fc.assert(fc.property(unitQuat, (q) => Math.abs(qlog(q)[0]) <= 4e-16));
  });
  test('non-unit quaternions: the scalar part is ln |q|', () => {
    expectApprox(qlog([0, 0, 3, 4]), [Math.log(5), 0, 0.3 * Math.PI, 0.4 * Math.PI], 1e-15);
    expectApprox(qexp(qlog([0, 0, 3, 4])), [0, 0, 3, 4], 1e-14);
  });
  test('near the identity: no cancellation (the vector part is exact to relative 1e-15)', () => {
    for (const e of [1e-3, 1e-8, 1e-12, 1e-20, 1e-200, 5e-324]) {
      const q: Quat = [Math.cos(e), Math.sin(e), 0, 0];
      const l = qlog(q);
      expect(Math.abs(l[1] - e)).toBeLessThanOrEqual(1e-15 * e);
      const back = qexp([0, e, 0, 0]);
      expect(back[1]).toBe(Math.sin(e));
      expect(back[0]).toBe(Math.cos(e));
    }
  });
  test('near the antipode: the angle tends to π with the right axis; exactly antipodal picks x', () => {
    expect(qlog([-1, 0, 0, 0])).toEqual([0, Math.PI, 0, 0]);
    expect(qlog([-2, 0, 0, 0])).toEqual([Math.log(2), Math.PI, 0, 0]);
    expectApprox(qlog([-1, 5e-324, 0, 0]), [0, Math.PI, 0, 0], 1e-15);
    for (const e of [1e-3, 1e-9, 1e-300]) {
      const q: Quat = [-Math.cos(e), 0, Math.sin(e), 0];
      const l = qlog(q);
      expect(Math.abs(l[2] - (Math.PI - e))).toBeLessThanOrEqual(1e-15);
      expect(l[1]).toBe(0);
      expectApprox(qexp(l), q, 1e-15);
    }
  });
  test('qexp(qlog(q)) = q for every non-zero q; qlog(qexp(p)) = p while |v| < π', () => {
    fc.assert(
      fc.property(quat, (q) => {
        const n = Math.sqrt(qdot(q, q));
        const r = qexp(qlog(q));
        return close4(r, q, 1e-14 * n);
      }),
    );
    const pure = fc.tuple(fc.double({ min: -3, max: 3, noNaN: true }), fc.double({ min: -1.7, max: 1.7, noNaN: true }), fc.double({ min: -1.7, max: 1.7, noNaN: true }), fc.double({ min: -1.7, max: 1.7, noNaN: true }));
    fc.assert(
      fc.property(pure, (p) => {
        fc.pre(Math.hypot(p[1], p[2], p[3]) < 3.1);
        return close4(qlog(qexp(p)), p, 1e-12);
      }),
    );
  });
  test('qexp(s·qlog q) is the rotation by s·θ about the same axis (slerp from the identity)', () => {
    fc.assert(
      fc.property(unitQuat, fc.double({ min: 0, max: 1, noNaN: true }), (q, s) => {
        // Slerp's sin θ is ill-conditioned within 1e-6 of the antipode (its own docs: renormalised there).
        fc.pre(q[0] > -0.999);
        const l = qlog(q);
        const viaLog = qexp([0, s * l[1], s * l[2], s * l[3]]);
        return close4(viaLog, quatSlerp.interp(s, [1, 0, 0, 0], q), 1e-9);
      }),
    );
  });
  test('bad input throws a RangeError naming the function', () => {
    expectRangeError(() => qlog([0, 0, 0, 0]), 'qlog', '[0,0,0,0]');
    expect(() => qlog([Infinity, 0, 0, 0])).toThrow(/^qlog/);
    expect(() => qexp([NaN, 0, 0, 0])).toThrow(/^qexp/);
    expect(() => qexp([0, Infinity, 0, 0])).toThrow(RangeError);
  });
});

describe('quatAngle', () => {
  test('values: the rotation angle, q and −q at distance 0, non-unit inputs normalised', () => {
    expect(quatAngle([1, 0, 0, 0], [1, 0, 0, 0])).toBe(0);
    expect(quatAngle([1, 0, 0, 0], [-1, 0, 0, 0])).toBe(0);
    expect(quatAngle([2, 0, 0, 0], [0, 0, 0, 3])).toBeCloseTo(Math.PI, 15);
    expect(quatAngle([1, 0, 0, 0], quatFromAxisAngle([0, 1, 0], 1.25))).toBeCloseTo(1.25, 15);
    expect(quatAngle([1, 0, 0, 0], quatFromAxisAngle([0, 1, 0], 2 * Math.PI - 1.25))).toBeCloseTo(1.25, 14);
  });
  test('tiny angles are accurate (acos would lose them)', () => {
    for (const e of [1e-5, 1e-9, 1e-14]) {
      const q = quatFromAxisAngle([1, 1, 0], e);
      expect(Math.abs(quatAngle([1, 0, 0, 0], q) - e)).toBeLessThanOrEqual(1e-15 * e + 1e-300);
    }
  });
  test('equals 2·acos(|p·q|) on unit quaternions', () => {
    fc.assert(
      fc.property(unitQuat, unitQuat, (p, q) => {
        const ref = 2 * Math.acos(Math.min(1, Math.abs(qdot(qnormalize(p), qnormalize(q)))));
        return Math.abs(quatAngle(p, q) - ref) <= 1e-7;
      }),
    );
  });
});
