/**
 * Catmull-Rom in three parameterisations, closed and through its ends: values against three.js's
 * CatmullRomCurve3 (0.187.0), the kernels against the pyramid, and today's defaults unchanged.
 */
import { describe, expect, test } from 'vitest';
import fc from 'fast-check';
import { CatmullRomCurve3, Vector3 } from 'three';
import {
  baseWith,
  catmullRom,
  catmullRomAt,
  catmullRomKnotsAt,
  numberInterp,
  quatSlerp,
  sample,
  sampleInto,
  slidingWindow,
  vec3Interp,
  type Vec3,
} from '@kinema/core';
import { expectRangeError, loopPoints } from './helpers.js';

const coord = fc.double({ min: -10, max: 10, noNaN: true });
const point: fc.Arbitrary<Vec3> = fc.tuple(coord, coord, coord);
const points = (min: number) => fc.array(point, { minLength: min, maxLength: 9 });
const param = fc.double({ min: 0, max: 1, noNaN: true });

function relClose(a: readonly number[], b: readonly number[], scale: number, tol = 1e-12): boolean {
  return a.every((v, k) => Math.abs(v - (b[k] as number)) <= tol * (1 + scale));
}
const scaleOf = (ps: readonly Vec3[]) => Math.max(1, ...ps.flat().map(Math.abs));

describe('against three.js CatmullRomCurve3', () => {
  for (const [curveType, alpha] of [
    ['centripetal', 0.5],
    ['chordal', 1],
    ['catmullrom', 0],
  ] as const) {
    for (const closed of [false, true]) {
      test(`${curveType}, ${closed ? 'closed' : 'open (throughEnds)'}: value by value`, () => {
        fc.assert(
          fc.property(points(closed ? 2 : 2), fc.array(param, { minLength: 1, maxLength: 20 }), (ps, ts) => {
            const curve = new CatmullRomCurve3(
              ps.map((p) => new Vector3(...p)),
              closed,
              curveType,
              0.5,
            );
            const x = slidingWindow(vec3Interp, ps, 'catmullRom', closed ? { alpha, closed } : { alpha, throughEnds: true });
            const mine = sample(x, ts);
            const out = new Float64Array(3 * ts.length);
            sampleInto(x, ts, out);
            const s = scaleOf(ps);
            ts.forEach((t, i) => {
              const ref = curve.getPoint(t).toArray();
              expect(relClose(mine[i] as Vec3, ref, s)).toBe(true);
              expect(relClose(Array.from(out.subarray(3 * i, 3 * i + 3)), ref, s)).toBe(true);
            });
          }),
        );
      });
    }
  }
  test('a fixed path, by hand: the centripetal loop of the gallery', () => {
    const ps = loopPoints;
    const curve = new CatmullRomCurve3(ps.map((p) => new Vector3(...p)), true, 'centripetal');
    const x = slidingWindow(vec3Interp, ps, 'catmullRom', { alpha: 0.5, closed: true });
    for (let i = 0; i <= 100; i++) {
      const t = i / 100;
      expect(relClose(sample(x, [t])[0] as Vec3, curve.getPoint(t).toArray(), 4, 1e-14)).toBe(true);
    }
  });
});

describe('properties', () => {
  test('every window passes through its inner points exactly, for every alpha', () => {
    fc.assert(
      fc.property(point, point, point, point, fc.double({ min: 0, max: 1, noNaN: true }), (p0, p1, p2, p3, alpha) => {
        const x = catmullRom(vec3Interp, p0, p1, p2, p3, { alpha });
        const [a, b] = sample(x, [0, 1]);
        const z = (v: readonly number[]) => v.map((c) => c + 0);
        expect(z(a as Vec3)).toEqual(z(p1));
        expect(z(b as Vec3)).toEqual(z(p2));
      }),
    );
  });
  test('alpha 0 is the uniform pyramid; catmullRomKnotsAt with unit knots is catmullRomAt', () => {
    fc.assert(
      fc.property(coord, coord, coord, coord, param, (a, b, c, d, t) => {
        expect(catmullRomKnotsAt(numberInterp, t, a, b, c, d, 1, 1, 1)).toBe(catmullRomAt(numberInterp, t, a, b, c, d));
      }),
    );
    expect(sample(catmullRom(numberInterp, 0, 6, 0, 6, { alpha: 0 }), baseWith(4))).toEqual([6, 5.0625, 3, 0.9375, 0]);
    expect(sample(slidingWindow(numberInterp, [0, 1, 2, 3, 4, 5, 6], 'catmullRom', {}), baseWith(2))).toEqual(sample(slidingWindow(numberInterp, [0, 1, 2, 3, 4, 5, 6], 'catmullRom'), baseWith(2)));
  });
  test('closed windows are periodic with period 1 and continuous at the seam', () => {
    fc.assert(
      fc.property(points(3), param, fc.integer({ min: -3, max: 3 }), (ps, t, k) => {
        const x = slidingWindow(vec3Interp, ps, 'catmullRom', { alpha: 0.5, closed: true });
        const [a, b] = sample(x, [t, t + k]);
        expect(relClose(a as Vec3, b as Vec3, scaleOf(ps), 1e-9 * (1 + Math.abs(k)))).toBe(true);
        const [s0, s1] = sample(x, [0, 1 - 1e-12]);
        expect(relClose(s0 as Vec3, s1 as Vec3, scaleOf(ps), 1e-6)).toBe(true);
      }),
    );
    const B = slidingWindow(numberInterp, [0, 6, 0, 6], 'bSpline', { closed: true });
    // Window 0 of a closed B-spline is [p3, p0, p1, p2] = [6, 0, 6, 0]: (6 + 4·0 + 6) / 6 = 2.
    expect(sample(B, [0, 1, 0.25])).toEqual([2, 2, 4]);
  });
  test('other dictionaries: a centripetal quaternion window passes through its keys', () => {
    const qs = [
      [1, 0, 0, 0],
      [0.8, 0.6, 0, 0],
      [0, 1, 0, 0],
      [0, 0.6, 0.8, 0],
    ] as const;
    const x = slidingWindow(quatSlerp, qs, 'catmullRom', { alpha: 0.5, throughEnds: true });
    const v = sample(x, [0, 1 / 3, 2 / 3, 1]);
    v.forEach((q, i) => (q as readonly number[]).forEach((c, k) => expect(c).toBeCloseTo((qs[i] as readonly number[])[k] as number, 12)));
  });
  test('bad options are errors at construction', () => {
    expectRangeError(() => catmullRom(vec3Interp, [0, 0, 0], [1, 0, 0], [2, 0, 0], [3, 0, 0], { alpha: 2 }), 'catmullRom', '2');
    expect(() => catmullRom({ interp: numberInterp.interp }, 0, 1, 2, 3, { alpha: 0.5 })).toThrow(/^catmullRom: alpha 0.5 needs a dictionary with a metric/);
    expectRangeError(() => slidingWindow(numberInterp, [0, 1, 2], 'bSpline', { throughEnds: true }), 'slidingWindow');
    expectRangeError(() => slidingWindow(numberInterp, [0, 1, 2], 'catmullRom', { throughEnds: true, closed: true }), 'slidingWindow');
    expectRangeError(() => slidingWindow(numberInterp, [0], 'catmullRom', { closed: true }), 'slidingWindow', '1');
    expectRangeError(() => slidingWindow(numberInterp, [0, 1, 2], 'catmullRom'), 'slidingWindow', '3');
  });
});
