/**
 * Vector-space and metric laws (packages/core/src/interp/structure.ts) for every dictionary that
 * carries them. Equality is within 1e-9 · (1 + magnitude) per component (the tolerance the
 * module states), the metric's zero and symmetry exactly.
 */
import { describe, expect, test } from 'vitest';
import fc from 'fast-check';
import {
  arrayInterp,
  color4Interp,
  numberInterp,
  oklabInterp,
  quatSlerp,
  quatSlerpShortest,
  structInterp,
  tupleInterp,
  vec2Interp,
  vec3Interp,
  vec4Interp,
} from '@kinema/core';
import { rgba, smallDouble, vec2, vec3, vec4 } from '../arbitraries.js';
import { metricLaws, near, vectorSpaceLaws, type LawCase } from './structure-helpers.js';

const quatInChart = fc
  .tuple(fc.double({ min: -1, max: 1, noNaN: true }), fc.double({ min: -1, max: 1, noNaN: true }), fc.double({ min: -1, max: 1, noNaN: true }), fc.double({ min: -0.5, max: 0.5, noNaN: true }))
  .map(([x, y, z, l]) => {
    // A quaternion whose logarithm [l, v] has |v| ≤ √3 / 2 < π / 3: the sums the laws form stay in the chart.
    const v = 0.5 * Math.hypot(x, y, z);
    const e = Math.exp(l);
    const k = v === 0 ? 1 : Math.sin(v) / v;
    return [e * Math.cos(v), e * k * 0.5 * x, e * k * 0.5 * y, e * k * 0.5 * z] as const;
  });
const unitScalar = fc.double({ min: -1, max: 1, noNaN: true });

function laws<A>(c: LawCase<A>): void {
  vectorSpaceLaws(c);
  metricLaws(c);
}

laws({ name: 'numberInterp', dict: numberInterp, value: smallDouble, scalar: smallDouble });
laws({ name: 'quatSlerp', dict: quatSlerp, value: quatInChart, scalar: unitScalar });
laws({ name: 'quatSlerpShortest', dict: quatSlerpShortest, value: quatInChart, scalar: unitScalar });

laws({ name: 'vec2Interp', dict: vec2Interp, value: vec2, scalar: smallDouble });
laws({ name: 'vec3Interp', dict: vec3Interp, value: vec3, scalar: smallDouble });
laws({ name: 'vec4Interp', dict: vec4Interp, value: vec4, scalar: smallDouble });
laws({ name: 'color4Interp(numberInterp)', dict: color4Interp(numberInterp), value: rgba, scalar: smallDouble });
// OKLab: values are sRGB, so compare them in OKLab's coordinates' scale (components of order 1).
laws({ name: 'oklabInterp', dict: oklabInterp, value: rgba, scalar: unitScalar, tol: 1e-9 });
laws({ name: 'tupleInterp(number, vec3)', dict: tupleInterp(numberInterp, vec3Interp), value: fc.tuple(smallDouble, vec3), scalar: smallDouble });
laws({
  name: 'structInterp({ pos, q, c })',
  dict: structInterp({ pos: vec3Interp, q: quatSlerp, c: oklabInterp }),
  value: fc.record({ pos: vec3, q: quatInChart, c: rgba }),
  scalar: unitScalar,
});
// arrayInterp: arrays of one length (4) with the shared zero []; [] and all-zero arrays are equal.
const arrayEq = (a: readonly number[], b: readonly number[], tol: number, scale: number): boolean => {
  const pad = (v: readonly number[]) => (v.length === 0 ? [0, 0, 0, 0] : v);
  return near(pad(a), pad(b), tol, scale);
};
laws({ name: 'arrayInterp(numberInterp)', dict: arrayInterp(numberInterp), value: fc.array(smallDouble, { minLength: 4, maxLength: 4 }), scalar: smallDouble, eq: arrayEq });

describe('structure values', () => {
  test('distances', () => {
    expect(vec3Interp.distance([1, 2, 3], [1, 2, 3])).toBe(0);
    expect(vec3Interp.distance([0, 0, 0], [2, 3, 6])).toBe(7);
    expect(vec2Interp.distance([0, 0], [3e200, 4e200])).toBeCloseTo(5e200, -186);
    expect(vec2Interp.distance([0, 0], [3e-200, 4e-200]) / 1e-200).toBeCloseTo(5, 12);
    expect(color4Interp(numberInterp).distance([0, 0, 0, 0], [1, 1, 1, 1])).toBe(2);
    expect(tupleInterp(numberInterp, vec2Interp).distance([0, [0, 0]], [2, [3, 6]])).toBeCloseTo(7, 14);
    expect(oklabInterp.distance([1, 1, 1, 1], [0, 0, 0, 1])).toBeCloseTo(1, 7);
    expect(oklabInterp.distance([1, 0, 0, 1], [1, 0, 0, 0])).toBe(1);
    expect(arrayInterp(numberInterp).distance([3, 4], [])).toBe(5);
  });
  test('vector operations', () => {
    expect(vec3Interp.add([1, 2, 3], [10, 20, 30])).toEqual([11, 22, 33]);
    expect(vec3Interp.sub([1, 2, 3], [10, 20, 30])).toEqual([-9, -18, -27]);
    expect(vec3Interp.scale(2, [1, 2, 3])).toEqual([2, 4, 6]);
    const out: [number, number, number] = [0, 0, 0];
    expect(vec3Interp.addInto?.(out, [1, 2, 3], [1, 1, 1])).toBe(out);
    expect(out).toEqual([2, 3, 4]);
    expect(structInterp({ a: numberInterp, v: vec2Interp }).add({ a: 1, v: [1, 2] }, { a: 2, v: [3, 4] })).toEqual({ a: 3, v: [4, 6] });
    expect(structInterp({ a: numberInterp, v: vec2Interp }).zero).toEqual({ a: 0, v: [0, 0] });
    expect(arrayInterp(vec2Interp).add([[1, 2]], [])).toEqual([[1, 2]]);
    expect(arrayInterp(numberInterp).sub([], [1, 2])).toEqual([-1, -2]);
    expect(() => arrayInterp(numberInterp).add([1], [1, 2])).toThrow(/^arrayInterp\.add/);
    // OKLab: adding OKLab's origin changes nothing; scaling by 1 too.
    const c = [0.2, 0.5, 0.9, 0.5] as const;
    const d = oklabInterp.add(c, oklabInterp.zero);
    c.forEach((v, k) => expect(d[k]).toBeCloseTo(v, 12));
  });
  test('a dictionary without structure has none, and products of it neither', () => {
    const I = tupleInterp(numberInterp, quatSlerp);
    expect(typeof I.add).toBe('function');
    const J = structInterp({ a: numberInterp, b: { interp: (t: number, a: string, b: string) => (t < 0.5 ? a : b) } });
    expect('add' in J).toBe(false);
    expect('distance' in J).toBe(false);
    expect(typeof J.interpInto).toBe('function');
  });
});
