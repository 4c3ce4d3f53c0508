/**
 * Laws of the three.js dictionaries: endpoints, identity, interpInto = interp (also when out is a
 * or b), unit-length quaternions, shortest-path dot >= 0, exact OKLab endpoints, and agreement
 * with core's quatSlerp / quatSlerpShortest / srgbToOklab / oklabToSrgb.
 */
import { describe, expect, test } from 'vitest';
import fc from 'fast-check';
import { Color, Euler, Quaternion, SRGBColorSpace, Vector2, Vector3, Vector4 } from 'three';
import * as core from '@kinema/core';
import { oklabInterp, oklabToSrgb, quatSlerp, quatSlerpShortest, srgbToOklab, type Interp, type Quat } from '@kinema/core';
import {
  colorInterp,
  colorOklabInterp,
  eulerInterp,
  oklabToSrgbInto,
  quaternionInterp,
  quaternionShortestInterp,
  srgbToOklabInto,
  vector2Interp,
  vector3Interp,
  vector4Interp,
} from '@kinema/webgl';
import { color, euler, param, parts, sameRotation, unitParam, unitQuaternion, vector2, vector3, vector4 } from './helpers.js';

type Value = Vector2 | Vector3 | Vector4 | Quaternion | Color | Euler;

function clone<T extends Value>(v: T): T {
  return v.clone() as T;
}

/** Asserts two component lists are equal: exactly, or within an absolute `tol`. */
function expectParts(actual: number[], expected: number[], tol: number): void {
  if (tol === 0) {
    expect(actual).toEqual(expected);
    return;
  }
  expect(actual.length).toBe(expected.length);
  actual.forEach((v, k) => expect(Math.abs(v - expected[k]!)).toBeLessThanOrEqual(tol));
}

/** interpInto agrees with interp (exactly unless `tol`): into a fresh value, into a, into b. */
function intoAgrees<T extends Value>(I: Interp<T>, arb: fc.Arbitrary<T>, fresh: () => T, tol = 0): void {
  const into = I.interpInto;
  expect(into).toBeTypeOf('function');
  fc.assert(
    fc.property(arb, arb, param, (a, b, t) => {
      const before = parts(a);
      const expected = parts(I.interp(t, a, b));
      expect(parts(a)).toEqual(before); // interp does not mutate its inputs
      const out = fresh();
      expect(into!(out, t, a, b)).toBe(out);
      expectParts(parts(out), expected, tol);
      const a1 = clone(a);
      expect(into!(a1, t, a1, clone(b))).toBe(a1);
      expectParts(parts(a1), expected, tol);
      const b1 = clone(b);
      expect(into!(b1, t, clone(a), b1)).toBe(b1);
      expectParts(parts(b1), expected, tol);
    }),
  );
}

describe('vector dictionaries', () => {
  const cases = [
    ['vector2Interp', vector2Interp, vector2, () => new Vector2()],
    ['vector3Interp', vector3Interp, vector3, () => new Vector3()],
    ['vector4Interp', vector4Interp, vector4, () => new Vector4()],
  ] as const;
  for (const [name, I, arb, fresh] of cases) {
    const D = I as Interp<Vector2 | Vector3 | Vector4>;
    const A = arb as fc.Arbitrary<Vector2 | Vector3 | Vector4>;
    test(`${name}: endpoints are exact and interp returns a fresh object`, () => {
      fc.assert(
        fc.property(A, A, (a, b) => {
          const r0 = D.interp(0, a, b);
          const r1 = D.interp(1, a, b);
          expect(r0).not.toBe(a);
          expect(r1).not.toBe(b);
          expect(parts(r0)).toEqual(parts(a));
          expect(parts(r1)).toEqual(parts(b));
        }),
      );
    });
    test(`${name}: identity interp(t, a, a) = a exactly`, () => {
      fc.assert(fc.property(A, param, (a, t) => {
        expect(parts(D.interp(t, a, a))).toEqual(parts(a));
      }));
    });
    test(`${name}: componentwise, the midpoint is the mean`, () => {
      const a = fresh().setScalar(2);
      const b = fresh().setScalar(6);
      expect(parts(D.interp(0.5, a, b))).toEqual(parts(fresh().setScalar(4)));
      expect(parts(D.interp(1.5, a, b))).toEqual(parts(fresh().setScalar(8)));
    });
    test(`${name}: interpInto agrees with interp, also when out is a or b`, () => {
      intoAgrees(D, A, fresh as () => Vector2 | Vector3 | Vector4);
    });
    test(`${name}: has a flat layout that round-trips`, () => {
      const flat = D.flat!;
      const v = D.interp(0.25, fresh().setScalar(1), fresh().setScalar(5));
      const buf = new Float64Array(flat.size + 1);
      flat.write(v, buf, 1);
      expect(parts(flat.read(buf, 1))).toEqual(parts(v));
    });
  }
});

const toCore = (q: Quaternion): Quat => [q.w, q.x, q.y, q.z];

describe('quaternionInterp (faithful slerp, like core quatSlerp)', () => {
  test('agrees bit for bit with core quatSlerp', () => {
    fc.assert(
      fc.property(unitQuaternion, unitQuaternion, param, (a, b, t) => {
        const q = quaternionInterp.interp(t, a, b);
        expect(toCore(q)).toEqual(quatSlerp.interp(t, toCore(a), toCore(b)));
      }),
    );
  });
  test('outputs have unit length', () => {
    fc.assert(fc.property(unitQuaternion, unitQuaternion, unitParam, (a, b, t) => {
        expect(Math.abs(quaternionInterp.interp(t, a, b).length() - 1)).toBeLessThan(1e-12);
      }));
  });
  test('endpoints are the normalised inputs, with no hemisphere flip', () => {
    fc.assert(
      fc.property(unitQuaternion, unitQuaternion, (a, b) => {
        const q0 = quaternionInterp.interp(0, a, b);
        const q1 = quaternionInterp.interp(1, a, b);
        for (const [x, y] of [
          [q0, a],
          [q1, b],
        ] as const)
          for (let k = 0; k < 4; k++) expect(Math.abs(parts(x)[k]! - parts(y)[k]!)).toBeLessThan(1e-8);
      }),
    );
    // The long way round: b is on the far hemisphere and stays there.
    const a = new Quaternion(0, 0, 0, 1);
    const b = new Quaternion(0, 0, 0.6, -0.8);
    expect(quaternionInterp.interp(1, a, b).dot(b)).toBeCloseTo(1, 12);
  });
  test('identity: interp(t, a, a) = a', () => {
    fc.assert(fc.property(unitQuaternion, param, (a, t) => {
        expect(sameRotation(quaternionInterp.interp(t, a, a), a, 1e-12)).toBe(true);
      }));
  });
  test('interpInto agrees with interp, also when out is a or b', () => {
    intoAgrees(quaternionInterp, unitQuaternion, () => new Quaternion());
  });
  test('prepare(a, b)(t) equals interp(t, a, b) and returns fresh values', () => {
    fc.assert(
      fc.property(unitQuaternion, unitQuaternion, param, (a, b, t) => {
        const f = quaternionInterp.prepare!(a, b);
        const q = f(t);
        expect(parts(q)).toEqual(parts(quaternionInterp.interp(t, a, b)));
        expect(f(t)).not.toBe(q);
      }),
    );
  });
  test('antipodal inputs take a great circle of unit quaternions, as core does', () => {
    const a = new Quaternion(0.5, 0.5, 0.5, 0.5);
    const b = new Quaternion(-0.5, -0.5, -0.5, -0.5);
    for (const t of [0, 0.25, 0.5, 1]) {
      const q = quaternionInterp.interp(t, a, b);
      expect(toCore(q)).toEqual(quatSlerp.interp(t, toCore(a), toCore(b)));
      expect(q.length()).toBeCloseTo(1, 12);
    }
  });
  test('a zero quaternion is a RangeError naming the dictionary', () => {
    expect(() => quaternionInterp.interp(0.5, new Quaternion(0, 0, 0, 0), new Quaternion())).toThrow(RangeError);
    expect(() => quaternionInterp.interp(0.5, new Quaternion(0, 0, 0, 0), new Quaternion())).toThrow(/quaternionInterp: cannot normalise Quaternion\(0, 0, 0, 0\)/);
    expect(() => quaternionShortestInterp.prepare!(new Quaternion(), new Quaternion(0, 0, 0, 0))).toThrow(/quaternionShortestInterp/);
  });
});

describe('bulk kernels (prepareFill) write exactly what interp gives', () => {
  const base = [0, 0.1, 0.25, 0.5, 0.75, 0.9, 1, 1.5, -0.5];
  test('quaternion dictionaries: [x, y, z, w] per frame', () => {
    for (const I of [quaternionInterp, quaternionShortestInterp]) {
      fc.assert(
        fc.property(unitQuaternion, unitQuaternion, (a, b) => {
          const k = I.prepareFill!(a, b);
          expect(k.width).toBe(4);
          const out = new Float64Array(base.length * 5);
          k.fill(base, out, 1, 5);
          base.forEach((t, i) => expect([...out.slice(1 + 5 * i, 5 + 5 * i)]).toEqual(I.interp(t, a, b).toArray()));
        }),
      );
    }
  });
  test('colorOklabInterp: working-space [r, g, b] per frame', () => {
    fc.assert(
      fc.property(color, color, (a, b) => {
        const k = colorOklabInterp.prepareFill!(a, b);
        expect(k.width).toBe(3);
        const out = new Float64Array(base.length * 3);
        k.fill(base, out, 0, 3);
        base.forEach((t, i) => expect([...out.slice(3 * i, 3 * i + 3)]).toEqual(parts(colorOklabInterp.interp(t, a, b))));
      }),
    );
  });
});

describe('quaternionShortestInterp', () => {
  test('agrees bit for bit with core quatSlerpShortest', () => {
    fc.assert(
      fc.property(unitQuaternion, unitQuaternion, param, (a, b, t) => {
        expect(toCore(quaternionShortestInterp.interp(t, a, b))).toEqual(quatSlerpShortest.interp(t, toCore(a), toCore(b)));
      }),
    );
  });
  test("the endpoints' dot is >= 0, the end is the same rotation as b, outputs are unit", () => {
    fc.assert(
      fc.property(unitQuaternion, unitQuaternion, unitParam, (a, b, t) => {
        const q0 = quaternionShortestInterp.interp(0, a, b);
        const q1 = quaternionShortestInterp.interp(1, a, b);
        expect(q0.dot(q1)).toBeGreaterThanOrEqual(0);
        expect(sameRotation(q1, b, 1e-12)).toBe(true);
        expect(sameRotation(q0, a, 1e-12)).toBe(true);
        expect(Math.abs(quaternionShortestInterp.interp(t, a, b).length() - 1)).toBeLessThan(1e-12);
      }),
    );
  });
  test('turns the short way where the faithful slerp turns the long way', () => {
    const a = new Quaternion(0, 0, 0, 1);
    const b = new Quaternion(0, 0, 0.6, -0.8); // dot -0.8
    const mid = quaternionShortestInterp.interp(0.5, a, b);
    const midLong = quaternionInterp.interp(0.5, a, b);
    expect(Math.abs(mid.angleTo(a))).toBeLessThan(Math.abs(midLong.angleTo(a)));
  });
  test('interpInto agrees with interp, also when out is a or b', () => {
    intoAgrees(quaternionShortestInterp, unitQuaternion, () => new Quaternion());
  });
  test('prepare agrees with interp', () => {
    fc.assert(
      fc.property(unitQuaternion, unitQuaternion, param, (a, b, t) => {
        expect(parts(quaternionShortestInterp.prepare!(a, b)(t))).toEqual(parts(quaternionShortestInterp.interp(t, a, b)));
      }),
    );
  });
});

describe('colorInterp (linear working space)', () => {
  test('endpoints and identity are exact', () => {
    fc.assert(
      fc.property(color, color, param, (a, b, t) => {
        expect(parts(colorInterp.interp(0, a, b))).toEqual(parts(a));
        expect(parts(colorInterp.interp(1, a, b))).toEqual(parts(b));
        expect(parts(colorInterp.interp(t, a, a))).toEqual(parts(a));
      }),
    );
  });
  test('interpolates the stored (linear) components, not the sRGB ones', () => {
    const red = new Color().setRGB(1, 0, 0);
    const blue = new Color().setRGB(0, 0, 1);
    expect(parts(colorInterp.interp(0.5, red, blue))).toEqual([0.5, 0, 0.5]);
    const srgb = { r: 0, g: 0, b: 0 };
    colorInterp.interp(0.5, red, blue).getRGB(srgb, SRGBColorSpace);
    expect(srgb.r).toBeGreaterThan(0.7); // linear 0.5 is a light sRGB value
  });
  test('interpInto agrees with interp, also when out is a or b', () => {
    intoAgrees(colorInterp, color, () => new Color());
  });
});

const srgbColor = (r: number, g: number, b: number): Color => new Color().setRGB(r, g, b, SRGBColorSpace);

describe('colorOklabInterp', () => {
  test("the allocation-free OKLab transforms are core's and equal srgbToOklab / oklabToSrgb", () => {
    expect(srgbToOklabInto).toBe(core.srgbToOklabInto);
    expect(oklabToSrgbInto).toBe(core.oklabToSrgbInto);
    const c = fc.double({ min: -0.2, max: 1.2, noNaN: true });
    fc.assert(
      fc.property(c, c, c, (r, g, b) => {
        const lab = [0, 0, 0];
        srgbToOklabInto(lab, r, g, b);
        expectParts(lab, srgbToOklab([r, g, b]), 0);
        const rgb = [0, 0, 0];
        oklabToSrgbInto(rgb, lab[0]!, lab[1]!, lab[2]!);
        expectParts(rgb, oklabToSrgb(lab as [number, number, number]), 0);
      }),
    );
  });
  test('endpoints are exact copies', () => {
    fc.assert(
      fc.property(color, color, (a, b) => {
        const r0 = colorOklabInterp.interp(0, a, b);
        const r1 = colorOklabInterp.interp(1, a, b);
        expect(r0).not.toBe(a);
        expect(parts(r0)).toEqual(parts(a));
        expect(parts(r1)).toEqual(parts(b));
        const out = new Color();
        expect(parts(colorOklabInterp.interpInto!(out, 0, a, b))).toEqual(parts(a));
        expect(parts(colorOklabInterp.interpInto!(out, 1, a, b))).toEqual(parts(b));
        expect(parts(colorOklabInterp.prepare!(a, b)(0))).toEqual(parts(a));
        expect(parts(colorOklabInterp.prepare!(a, b)(1))).toEqual(parts(b));
      }),
    );
  });
  test('identity holds to rounding', () => {
    fc.assert(
      fc.property(color, unitParam, (a, t) => {
        const r = parts(colorOklabInterp.interp(t, a, a));
        parts(a).forEach((v, k) => expect(Math.abs(r[k]! - v)).toBeLessThan(1e-5));
      }),
    );
  });
  test("agrees with core's oklabInterp on the sRGB values", () => {
    fc.assert(
      fc.property(color, color, unitParam, (a, b, t) => {
        const sa = { r: 0, g: 0, b: 0 };
        const sb = { r: 0, g: 0, b: 0 };
        a.getRGB(sa, SRGBColorSpace);
        b.getRGB(sb, SRGBColorSpace);
        const expected = oklabInterp.interp(t, [sa.r, sa.g, sa.b, 1], [sb.r, sb.g, sb.b, 1]);
        const got = { r: 0, g: 0, b: 0 };
        colorOklabInterp.interp(t, a, b).getRGB(got, SRGBColorSpace);
        // three.js's sRGB transfer approximates the exponent (0.41666), hence the tolerance.
        expect(Math.abs(got.r - expected[0])).toBeLessThan(1e-4);
        expect(Math.abs(got.g - expected[1])).toBeLessThan(1e-4);
        expect(Math.abs(got.b - expected[2])).toBeLessThan(1e-4);
      }),
    );
  });
  test('red to blue passes through a purple brighter than the sRGB mean', () => {
    const mid = { r: 0, g: 0, b: 0 };
    colorOklabInterp.interp(0.5, srgbColor(1, 0, 0), srgbColor(0, 0, 1)).getRGB(mid, SRGBColorSpace);
    // CSS color-mix(in oklab, red, blue): about rgb(140, 83, 162).
    expect(mid.r * 255).toBeCloseTo(140.4, 0);
    expect(mid.g * 255).toBeCloseTo(83.0, 0);
    expect(mid.b * 255).toBeCloseTo(162.3, 0);
    expect(mid.g).toBeGreaterThan(0.25); // the sRGB mean (0.5, 0, 0.5) has no green at all
  });
  test('interpInto and prepare agree with interp, also when out is a or b', () => {
    intoAgrees(colorOklabInterp, color, () => new Color());
    fc.assert(
      fc.property(color, color, param, (a, b, t) => {
        expect(parts(colorOklabInterp.prepare!(a, b)(t))).toEqual(parts(colorOklabInterp.interp(t, a, b)));
      }),
    );
  });
});

describe('eulerInterp (through quaternions, shortest slerp)', () => {
  const q = (e: Euler): Quaternion => new Quaternion().setFromEuler(e);
  test('endpoints are the same rotations as a and b, in the order of a', () => {
    fc.assert(
      fc.property(euler, euler, (a, b) => {
        const e0 = eulerInterp.interp(0, a, b);
        const e1 = eulerInterp.interp(1, a, b);
        expect(e0.order).toBe(a.order);
        expect(e1.order).toBe(a.order);
        expect(sameRotation(q(e0), q(a), 1e-9)).toBe(true);
        expect(sameRotation(q(e1), q(b), 1e-9)).toBe(true);
      }),
    );
  });
  test('identity holds as a rotation', () => {
    fc.assert(
      fc.property(euler, param, (a, t) => {
        expect(sameRotation(q(eulerInterp.interp(t, a, a)), q(a), 1e-9)).toBe(true);
      }),
    );
  });
  test('follows the shortest quaternion slerp', () => {
    fc.assert(
      fc.property(euler, euler, unitParam, (a, b, t) => {
        const expected = quaternionShortestInterp.interp(t, q(a), q(b));
        expect(sameRotation(q(eulerInterp.interp(t, a, b)), expected, 1e-9)).toBe(true);
      }),
    );
  });
  test('a quarter turn about y, halved', () => {
    const e = eulerInterp.interp(0.5, new Euler(0, 0, 0), new Euler(0, Math.PI / 2, 0));
    expect(e.x).toBeCloseTo(0, 12);
    expect(e.y).toBeCloseTo(Math.PI / 4, 12);
    expect(e.z).toBeCloseTo(0, 12);
  });
  test('interpInto agrees with interp, also when out is a or b (orders kept)', () => {
    intoAgrees(eulerInterp, euler, () => new Euler());
    fc.assert(
      fc.property(euler, euler, param, (a, b, t) => {
        const a1 = a.clone();
        eulerInterp.interpInto!(a1, t, a1, b);
        expect(a1.order).toBe(a.order);
      }),
    );
  });
});
