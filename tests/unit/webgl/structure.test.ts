/** Vector-space and metric laws of the three.js dictionaries (packages/webgl/src/structure.ts), and prepareInto. */
import { describe, expect, test } from 'vitest';
import fc from 'fast-check';
import { Color, Quaternion, SRGBColorSpace, Vector2, Vector3, Vector4 } from 'three';
import { oklabInterp, quatAngle, quatSlerp } from '@kinema/core';
import {
  colorInterp,
  colorOklabInterp,
  quaternionInterp,
  quaternionShortestInterp,
  vector2Interp,
  vector3Interp,
  vector4Interp,
} from '@kinema/webgl';
import { metricLaws, near, vectorSpaceLaws, type LawCase } from '../core/structure-helpers.js';
import { parts } from './helpers.js';

const small = fc.double({ min: -100, max: 100, noNaN: true });
const unit = fc.double({ min: 0, max: 1, noNaN: true });
const eq = (a: Parameters<typeof parts>[0], b: Parameters<typeof parts>[0], tol: number, scale: number) => near(parts(a), parts(b), tol, scale);

function laws<A extends Parameters<typeof parts>[0]>(c: Omit<LawCase<A>, 'eq'>): void {
  vectorSpaceLaws({ ...c, eq });
  metricLaws(c);
}

const linearColor = fc.tuple(unit, unit, unit).map(([r, g, b]) => {
  const c = new Color();
  c.r = r;
  c.g = g;
  c.b = b;
  return c;
});
const srgbColor = fc.tuple(unit, unit, unit).map(([r, g, b]) => new Color().setRGB(r, g, b, SRGBColorSpace));
const quatInChart = fc.tuple(fc.double({ min: -1, max: 1, noNaN: true }), fc.double({ min: -1, max: 1, noNaN: true }), fc.double({ min: -1, max: 1, noNaN: true })).map(([x, y, z]) => {
  const v = 0.5 * Math.hypot(x, y, z);
  const k = v === 0 ? 0.5 : (0.5 * Math.sin(v)) / v;
  return new Quaternion(k * x, k * y, k * z, Math.cos(v));
});

laws({ name: 'vector2Interp', dict: vector2Interp, value: fc.tuple(small, small).map(([x, y]) => new Vector2(x, y)), scalar: small });
laws({ name: 'vector3Interp', dict: vector3Interp, value: fc.tuple(small, small, small).map(([x, y, z]) => new Vector3(x, y, z)), scalar: small });
laws({ name: 'vector4Interp', dict: vector4Interp, value: fc.tuple(small, small, small, small).map(([x, y, z, w]) => new Vector4(x, y, z, w)), scalar: small });
laws({ name: 'colorInterp', dict: colorInterp, value: linearColor, scalar: small });
laws({ name: 'colorOklabInterp', dict: colorOklabInterp, value: srgbColor, scalar: fc.double({ min: -1, max: 1, noNaN: true }) });
laws({ name: 'quaternionInterp', dict: quaternionInterp, value: quatInChart, scalar: fc.double({ min: -1, max: 1, noNaN: true }) });
laws({ name: 'quaternionShortestInterp', dict: quaternionShortestInterp, value: quatInChart, scalar: fc.double({ min: -1, max: 1, noNaN: true }) });

describe('agreement with core and values', () => {
  test('quaternion distance is core quatAngle; vector distance is Euclidean; OKLab distance is core oklabInterp (no alpha)', () => {
    fc.assert(
      fc.property(quatInChart, quatInChart, (p, q) => {
        expect(quaternionInterp.distance(p, q)).toBe(quatAngle([p.w, p.x, p.y, p.z], [q.w, q.x, q.y, q.z]));
        const s = quaternionInterp.scale(0.5, q);
        const ref = quatSlerp.interp(0.5, [1, 0, 0, 0], [q.w, q.x, q.y, q.z]);
        expect(near([s.w, s.x, s.y, s.z], ref, 1e-12, 1)).toBe(true);
      }),
    );
    expect(vector3Interp.distance(new Vector3(0, 0, 0), new Vector3(2, 3, 6))).toBe(7);
    const a = new Color().setRGB(1, 0.5, 0, SRGBColorSpace);
    const b = new Color().setRGB(0, 0.2, 1, SRGBColorSpace);
    expect(colorOklabInterp.distance(a, b)).toBeCloseTo(oklabInterp.distance([1, 0.5, 0, 1], [0, 0.2, 1, 1]), 4);
  });
  test('*Into write in place what the fresh forms return', () => {
    const a = new Vector3(1, 2, 3);
    const o = new Vector3();
    expect(vector3Interp.addInto?.(o, a, a)).toBe(o);
    expect(o.toArray()).toEqual([2, 4, 6]);
    const q = new Quaternion(0, 0, Math.SQRT1_2, Math.SQRT1_2);
    const oq = new Quaternion();
    expect(quaternionInterp.scaleInto?.(oq, 2, q)).toBe(oq);
    expect(parts(oq)).toEqual(parts(quaternionInterp.scale(2, q)));
    expect(() => (vector3Interp.zero as Vector3).set(1, 1, 1)).toThrow(TypeError);
  });
  test('prepareInto of quaternions and OKLab colours equals interp', () => {
    fc.assert(
      fc.property(quatInChart, quatInChart, unit, srgbColor, srgbColor, (p, q, t, c, d) => {
        for (const I of [quaternionInterp, quaternionShortestInterp]) {
          expect(parts(I.prepareInto?.(p, q)(new Quaternion(), t) as Quaternion)).toEqual(parts(I.interp(t, p, q)));
        }
        expect(parts(colorOklabInterp.prepareInto?.(c, d)(new Color(), t) as Color)).toEqual(parts(colorOklabInterp.interp(t, c, d)));
      }),
    );
  });
});
