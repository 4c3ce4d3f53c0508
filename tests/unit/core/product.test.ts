/**
 * The derived interpInto / prepare / prepareInto of tupleInterp, structInterp, arrayInterp and
 * color4Interp, and the fields' own (quaternion slerp, OKLab): same values as interp, written in
 * place, and no allocation per call on the prepared path.
 */
import { getHeapStatistics } from 'node:v8';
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
  vec3Interp,
  type Quat,
  type Rgba,
  type Vec3,
} from '@kinema/core';
import { extrapParam, quat, rgba, vec3, smallDouble } from '../arbitraries.js';

const S = structInterp({ pos: vec3Interp, q: quatSlerp, c: oklabInterp });
type Value = { pos: Vec3; q: Quat; c: Rgba };
const value = fc.record({ pos: vec3, q: quat, c: rgba });
const copy = (v: Value): Value => ({ pos: [...v.pos], q: [...v.q], c: [...v.c] });

describe('fields write in place exactly what interp gives', () => {
  test('quatSlerp and quatSlerpShortest: interpInto and prepareInto are bit-identical to interp', () => {
    for (const I of [quatSlerp, quatSlerpShortest]) {
      fc.assert(
        fc.property(quat, quat, extrapParam, (a, b, t) => {
          const ref = I.interp(t, a, b);
          const out: [number, number, number, number] = [9, 9, 9, 9];
          expect(I.interpInto?.(out, t, a, b)).toBe(out);
          expect(out).toEqual(ref);
          const o2: [number, number, number, number] = [9, 9, 9, 9];
          expect(I.prepareInto?.(a, b)(o2, t)).toEqual(ref);
        }),
      );
      // The edge cases: identical, antipodal, and out aliasing a.
      for (const [a, b] of [
        [[1, 0, 0, 0], [1, 0, 0, 0]],
        [[1, 0, 0, 0], [-1, 0, 0, 0]],
        [[0, 0.6, 0.8, 0], [0, -0.6, -0.8, 0]],
      ] as [Quat, Quat][]) {
        for (const t of [0, 0.25, 0.5, 1]) {
          const out = [...a] as [number, number, number, number];
          expect(I.interpInto?.(out, t, out, b)).toEqual(I.interp(t, a, b));
        }
      }
    }
  });
  test('oklabInterp: interpInto and prepareInto are bit-identical to interp, also aliased', () => {
    fc.assert(
      fc.property(rgba, rgba, extrapParam, (a, b, t) => {
        const ref = oklabInterp.interp(t, a, b);
        expect(oklabInterp.interpInto?.([0, 0, 0, 0], t, a, b)).toEqual(ref);
        expect(oklabInterp.prepareInto?.(a, b)([0, 0, 0, 0], t)).toEqual(ref);
        const out = [...b] as [number, number, number, number];
        expect(oklabInterp.interpInto?.(out, t, a, out)).toEqual(ref);
      }),
    );
  });
});

describe('products', () => {
  test('structInterp: interpInto, prepare and prepareInto equal interp; out keeps its field objects', () => {
    fc.assert(
      fc.property(value, value, extrapParam, (a, b, t) => {
        const ref = S.interp(t, a, b);
        const out = copy(a);
        const { pos, q, c } = out;
        expect(S.interpInto?.(out, t, a, b)).toBe(out);
        expect(out).toEqual(ref);
        expect(out.pos).toBe(pos);
        expect(out.q).toBe(q);
        expect(out.c).toBe(c);
        expect(S.prepare?.(a, b)(t)).toEqual(ref);
        const o2 = copy(b);
        const f = S.prepareInto?.(a, b);
        expect(f?.(o2, t)).toBe(o2);
        expect(o2).toEqual(ref);
        // out aliasing a.
        const al = copy(a);
        expect(S.interpInto?.(al, t, al, b)).toEqual(ref);
      }),
    );
  });
  test('tupleInterp and arrayInterp and color4Interp: the same', () => {
    const T = tupleInterp(numberInterp, vec3Interp, quatSlerpShortest);
    fc.assert(
      fc.property(smallDouble, vec3, quat, smallDouble, vec3, quat, extrapParam, (x, v, q, y, w, p, t) => {
        const a = [x, v, q] as const;
        const b = [y, w, p] as const;
        const ref = T.interp(t, a, b);
        const out = [0, [0, 0, 0], [0, 0, 0, 0]] as unknown as typeof a;
        expect(T.interpInto?.(out, t, a, b)).toEqual(ref);
        expect(T.prepareInto?.(a, b)([0, [0, 0, 0], [0, 0, 0, 0]] as unknown as typeof a, t)).toEqual(ref);
        expect(T.prepare?.(a, b)(t)).toEqual(ref);
      }),
    );
    const A = arrayInterp(vec3Interp);
    fc.assert(
      fc.property(fc.array(fc.tuple(vec3, vec3), { maxLength: 5 }), extrapParam, (pairs, t) => {
        const a = pairs.map((p) => p[0]);
        const b = pairs.map((p) => p[1]);
        const ref = A.interp(t, a, b);
        const out = a.map((): Vec3 => [0, 0, 0]);
        expect(A.interpInto?.(out, t, a, b)).toEqual(ref);
        expect(A.prepareInto?.(a, b)(a.map((): Vec3 => [0, 0, 0]), t)).toEqual(ref);
        expect(A.prepare?.(a, b)(t)).toEqual(ref);
      }),
    );
    expect(() => A.interpInto?.([], 0.5, [[0, 0, 0]], [[1, 1, 1]])).toThrow(/^arrayInterp\.interpInto: arrays must have the same length/);
    const C = color4Interp(numberInterp);
    fc.assert(fc.property(rgba, rgba, extrapParam, (a, b, t) => {
      expect(C.interpInto?.([0, 0, 0, 0], t, a, b)).toEqual(C.interp(t, a, b));
    }));
  });

  test('prepareInto of { pos: Vec3, q: Quat, c: Rgba } allocates nothing per call (heap delta over 10^6 calls)', () => {
    const a: Value = { pos: [0, 0, 0], q: [1, 0, 0, 0], c: [1, 0, 0, 1] };
    const b: Value = { pos: [1, 2, 3], q: [0, 0.6, 0.8, 0], c: [0, 0, 1, 0.5] };
    const f = S.prepareInto;
    if (!f) throw new Error('structInterp has no prepareInto');
    const step = f(a, b);
    const out = copy(a);
    const N = 1_000_000;
    let sum = 0;
    // Warm up (compilation allocates), then measure.
    for (let i = 0; i < 20_000; i++) sum += step(out, i / 20_000).pos[0];
    // A fresh { pos, q, c } per call would be about 10^6 × (3 arrays + 1 object) ≈ 200 MB; a
    // young-generation scavenge could hide some, so the bound is generous but far below that.
    // Up to three windows: on a loaded machine the optimised code can arrive during the first (the
    // interpreter boxes numbers); a path that allocates per call grows the heap in every window.
    let least = Infinity;
    for (let w = 0; w < 3 && !(least < 4_000_000); w++) {
      const before = getHeapStatistics().used_heap_size;
      for (let i = 0; i < N; i++) sum += step(out, i / N).q[1];
      least = Math.min(least, getHeapStatistics().used_heap_size - before);
    }
    expect(least).toBeLessThan(4_000_000);
    expect(Number.isFinite(sum)).toBe(true);
    expect(out).toEqual(S.interp((N - 1) / N, a, b));
  });
});
