/** derivative: exact hodographs of the spline generators against finite differences, the central difference elsewhere. */
import { describe, expect, test } from 'vitest';
import fc from 'fast-check';
import {
  baseWith,
  bezier,
  bSpline,
  catmullRom,
  derivative,
  ease,
  easings,
  linear,
  map,
  numberInterp,
  pointwise,
  quatSlerp,
  sample,
  sampleInto,
  slidingWindow,
  vec2Interp,
  vec3Interp,
  type Stream,
  type Vec3,
} from '@kinema/core';

const coord = fc.double({ min: -10, max: 10, noNaN: true });
const point: fc.Arbitrary<Vec3> = fc.tuple(coord, coord, coord);
const param = fc.double({ min: 0.001, max: 0.999, noNaN: true });

/** A fourth-order central difference (error O(h⁴)), independent of the library's. */
function fd(x: Stream<Vec3>, t: number): number[] {
  const h = 1e-4;
  const [a, b, c, d] = sample(x, [t - 2 * h, t - h, t + h, t + 2 * h]) as Vec3[];
  return [0, 1, 2].map((k) => ((a as Vec3)[k]! - 8 * (b as Vec3)[k]! + 8 * (c as Vec3)[k]! - (d as Vec3)[k]!) / (12 * h));
}
const close = (a: readonly number[], b: readonly number[], tol: number) => a.every((v, k) => Math.abs(v - (b[k] as number)) <= tol * (1 + Math.abs(b[k] as number)));

describe('exact hodographs', () => {
  test('bezier, catmullRom (alpha 0, 0.5, 1), bSpline: against finite differences', () => {
    fc.assert(
      fc.property(point, point, point, point, param, fc.constantFrom(0, 0.5, 1), (p0, p1, p2, p3, t, alpha) => {
        for (const x of [bezier(vec3Interp, p0, p1, p2, p3), catmullRom(vec3Interp, p0, p1, p2, p3, { alpha }), bSpline(vec3Interp, p0, p1, p2, p3)]) {
          expect(close(sample(derivative(x), [t])[0] as Vec3, fd(x, t), 1e-6)).toBe(true);
        }
      }),
    );
  });
  test('slidingWindow: open, through the ends, closed; B-spline and Catmull-Rom windows', () => {
    fc.assert(
      fc.property(fc.array(point, { minLength: 4, maxLength: 8 }), param, (ps, t) => {
        const n = ps.length;
        // Each curve with its number of segments (a window of 4 points per segment).
        const xs: [Stream<Vec3>, number][] = [
          [slidingWindow(vec3Interp, ps), n - 3],
          [slidingWindow(vec3Interp, ps, 'catmullRom'), n - 3],
          [slidingWindow(vec3Interp, ps, 'catmullRom', { alpha: 0.5, throughEnds: true }), n - 1],
          [slidingWindow(vec3Interp, ps, 'catmullRom', { alpha: 1, closed: true }), n],
          [slidingWindow(vec3Interp, ps, 'bSpline', { closed: true }), n],
        ];
        for (const [x, m] of xs) {
          // At the middle of a segment, 1/(2m) >= 1/16 from the joins, so the difference's
          // stencil (±2e-4) stays inside one polynomial piece. At a join it need not agree:
          // non-uniform (alpha > 0) Catmull-Rom windows give every segment the same share of t,
          // so they are only G¹ there (the speed jumps by the ratio of the knot intervals). A
          // fixed grid of probes hit the joins j/8 of closed 8-point windows.
          const s = (Math.min(m - 1, Math.floor(t * m)) + 0.5) / m;
          expect(close(sample(derivative(x), [s])[0] as Vec3, fd(x, s), 1e-5)).toBe(true);
        }
      }),
    );
  });
  test('values by hand, and the kernel', () => {
    expect(sample(derivative(bezier(numberInterp, 0, 1, 2, 3)), baseWith(2))).toEqual([3, 3, 3]);
    // catmullRom(0, 6, 0, 6): tangents (p2 − p0)/2 = 0 at both ends.
    expect(sample(derivative(catmullRom(numberInterp, 0, 6, 0, 6)), [0, 1])).toEqual([0, 0]);
    // A window over k = 4 segments runs 4 segments per unit of t.
    expect(sample(derivative(slidingWindow(numberInterp, [0, 1, 2, 3, 4, 5, 6])), [0.3])[0]).toBeCloseTo(4, 12);
    const x = derivative(slidingWindow(vec3Interp, [[0, 0, 0], [1, 2, 0], [3, 1, 1], [4, 4, 4], [0, 5, 1]], 'catmullRom', { alpha: 0.5, closed: true }));
    const base = [0, 0.2, 0.55, 0.9, 1.3];
    const out = new Float64Array(15);
    sampleInto(x, base, out);
    sample(x, base).forEach((v, i) => expect(Array.from(out.subarray(3 * i, 3 * i + 3))).toEqual([...(v as Vec3)]));
  });
});

describe('central difference', () => {
  test('any pointwise stream over a vector space (map, ease, user streams)', () => {
    fc.assert(
      fc.property(fc.double({ min: -2, max: 2, noNaN: true }), (t) => {
        const x = pointwise((u): readonly [number, number] => [Math.sin(u), u * u * u]);
        const [dx, dy] = sample(derivative(x, vec2Interp), [t])[0] as readonly [number, number];
        return Math.abs(dx - Math.cos(t)) < 1e-9 && Math.abs(dy - 3 * t * t) < 1e-8 * (1 + t * t);
      }),
    );
    const e = ease(linear(numberInterp, 0, 2), easings.quadIn);
    expect(sample(derivative(e, numberInterp), [0.5])[0]).toBeCloseTo(2, 9);
    const m = map(linear(numberInterp, 0, 1), (v) => v * v);
    expect(sample(derivative(m, numberInterp), [0.25])[0]).toBeCloseTo(0.5, 9);
    expect(sample(derivative(linear(vec3Interp, [0, 0, 0], [1, 2, 3]), vec3Interp), [0.5])[0]).toEqual([1, 2, 3]);
  });
  test('quaternions: the chart velocity of a slerp from the identity is its log', () => {
    const x = linear(quatSlerp, [1, 0, 0, 0], [Math.cos(0.5), Math.sin(0.5), 0, 0]);
    const d = sample(derivative(x, quatSlerp), [0.3])[0] as readonly number[];
    // exp of [0, 0.5, 0, 0]: the derivative of the chart coordinates (0.5 t about x).
    expect(d[0]).toBeCloseTo(Math.cos(0.5), 8);
    expect(d[1]).toBeCloseTo(Math.sin(0.5), 8);
  });
  test('errors', () => {
    expect(() => derivative(map(linear(numberInterp, 0, 1), (v) => v))).toThrow(/^derivative: a stream without an exact hodograph needs a vector-space dictionary/);
    expect(() => derivative({ frames: () => ({ length: 0, at: () => 0 }), infinite: false }, numberInterp)).toThrow(/^derivative: x must be a pointwise stream/);
  });
});
