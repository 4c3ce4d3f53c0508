/**
 * Generators, semantics.md section 5 (the curve table, constant, pointwise shape, the closed
 * forms) and the sliding window of section 9 (the three vectors and the 25/25/25/26 split).
 */
import { describe, expect, test } from 'vitest';
import fc from 'fast-check';
import {
  bSpline,
  baseTranslate,
  baseWith,
  bezier,
  bézier,
  catmullRom,
  constant,
  frames,
  integerInterp,
  linear,
  numberInterp,
  sample,
  slidingWindow,
  take,
  type Interp,
} from '@kinema/core';
import { expectApprox, expectRangeError, expectValues } from './helpers.js';

const N = numberInterp;
const bw4 = baseWith(4);

describe('the curve table of section 5.6 (baseWith(4))', () => {
  const rows: readonly (readonly [string, () => number[], readonly number[]])[] = [
    ['bezier 0 6 0 6', () => sample(bezier(N, 0, 6, 0, 6), bw4), [0, 2.625, 3, 3.375, 6]],
    ['bSpline 0 6 0 6', () => sample(bSpline(N, 0, 6, 0, 6), bw4), [4, 3.6875, 3, 2.3125, 2]],
    ['catmullRom 0 6 0 6', () => sample(catmullRom(N, 0, 6, 0, 6), bw4), [6, 5.0625, 3, 0.9375, 0]],
    ['bezier 0 1 2 3', () => sample(bezier(N, 0, 1, 2, 3), bw4), [0, 0.75, 1.5, 2.25, 3]],
    ['bSpline 0 1 2 3', () => sample(bSpline(N, 0, 1, 2, 3), bw4), [1, 1.25, 1.5, 1.75, 2]],
    ['catmullRom 0 1 2 3', () => sample(catmullRom(N, 0, 1, 2, 3), bw4), [1, 1.25, 1.5, 1.75, 2]],
    ['bezier 0 10 20 0', () => sample(bezier(N, 0, 10, 20, 0), bw4), [0, 7.03125, 11.25, 9.84375, 0]],
    ['catmullRom 0 10 20 0', () => sample(catmullRom(N, 0, 10, 20, 0), bw4), [10, 13.203125, 16.875, 19.609375, 20]],
    ['bSpline 0 10 20 0', () => sample(bSpline(N, 0, 10, 20, 0), bw4), [10, 12.421875, 14.375, 15.390625, 15]],
    ['Integer bezier 0 10 20 0', () => sample(bezier(integerInterp, 0, 10, 20, 0), bw4), [0, 6, 11, 10, 0]],
    ['Integer catmullRom 0 10 20 0', () => sample(catmullRom(integerInterp, 0, 10, 20, 0), bw4), [10, 13, 17, 20, 20]],
    ['Integer bSpline 0 10 20 0', () => sample(bSpline(integerInterp, 0, 10, 20, 0), bw4), [10, 12, 14, 16, 15]],
  ];
  test.each(rows)('%s', (name, f, expected) => {
    // bSpline's parameters (t + 2) / 3 are not dyadic: the paper formula gives exactly 1.75 at
    // t = 0.75 for bSpline 0 1 2 3, the two-sided numberInterp (decision 10) 1.7500000000000002.
    if (name.startsWith('bSpline')) expectApprox(f(), expected, 1e-12);
    else expectValues(f(), expected);
  });

  test('bézier is an alias of bezier', () => {
    expect(bézier).toBe(bezier);
  });
});

describe('constant (section 5.1)', () => {
  test('infinite, ignores the base', () => {
    expect(take(constant(7), bw4, 8)).toEqual([7, 7, 7, 7, 7, 7, 7, 7]);
    expect(frames(constant('c'), []).length).toBe(Infinity);
    expect(frames(constant(1), bw4).at(1e15)).toBe(1);
    expect(constant(0).infinite).toBe(true);
    // @ts-expect-error sample needs a finite stream; the run-time check is what this test holds
    expect(() => sample(constant(1), bw4)).toThrow(RangeError);
  });
});

describe('pointwise generators (section 5)', () => {
  const b = fc.array(fc.double({ min: -2, max: 3, noNaN: true }), { maxLength: 30 });
  const v = fc.double({ min: -100, max: 100, noNaN: true });
  test('one frame per base value, in base order, frame i depends only on base[i]', () => {
    fc.assert(
      fc.property(b, v, v, v, v, (base, p0, p1, p2, p3) => {
        for (const s of [linear(N, p0, p1), bezier(N, p0, p1, p2, p3), catmullRom(N, p0, p1, p2, p3), bSpline(N, p0, p1, p2, p3)]) {
          const all = sample(s, base);
          expect(all).toHaveLength(base.length);
          base.forEach((t, i) => expect(sample(s, [t])[0]).toBe(all[i]));
        }
      }),
      { numRuns: 100 },
    );
  });

  test('catmullRom and bSpline equal their polynomial forms (Double)', () => {
    fc.assert(
      fc.property(fc.double({ min: 0, max: 1, noNaN: true }), v, v, v, v, (t, p0, p1, p2, p3) => {
        const cr = 0.5 * (2 * p1 + (p2 - p0) * t + (2 * p0 - 5 * p1 + 4 * p2 - p3) * t * t + (3 * p1 - p0 - 3 * p2 + p3) * t ** 3);
        const bs = ((1 - t) ** 3 * p0 + (3 * t ** 3 - 6 * t * t + 4) * p1 + (-3 * t ** 3 + 3 * t * t + 3 * t + 1) * p2 + t ** 3 * p3) / 6;
        const be = (1 - t) ** 3 * p0 + 3 * (1 - t) ** 2 * t * p1 + 3 * (1 - t) * t * t * p2 + t ** 3 * p3;
        const scale = 1e-12 * Math.max(1, Math.abs(p0), Math.abs(p1), Math.abs(p2), Math.abs(p3));
        expect(Math.abs(sample(catmullRom(N, p0, p1, p2, p3), [t])[0]! - cr)).toBeLessThanOrEqual(scale);
        expect(Math.abs(sample(bSpline(N, p0, p1, p2, p3), [t])[0]! - bs)).toBeLessThanOrEqual(scale);
        expect(Math.abs(sample(bezier(N, p0, p1, p2, p3), [t])[0]! - be)).toBeLessThanOrEqual(scale);
      }),
      { numRuns: 300 },
    );
  });

  test('end conditions: bezier through c1 and c4, catmullRom through p1 and p2, bSpline at (p0 + 4p1 + p2) / 6', () => {
    expect(sample(bezier(N, 1, 7, -3, 5), [0, 1])).toEqual([1, 5]);
    expect(sample(catmullRom(N, 1, 7, -3, 5), [0, 1])).toEqual([7, -3]);
    expectApprox(sample(bSpline(N, 1, 7, -3, 5), [0, 1]), [(1 + 28 - 3) / 6, (7 - 12 + 5) / 6], 1e-12);
  });

  test('the argument order reaches non-symmetric dictionaries (earlier point first)', () => {
    // A dictionary that records its calls shows the de Casteljau pyramid of section 5.3.
    const calls: string[] = [];
    const rec: Interp<string> = {
      interp: (t, a, b) => {
        calls.push(`${t}:${a}|${b}`);
        return `(${a}${b})`;
      },
    };
    expect(sample(bezier(rec, 'a', 'b', 'c', 'd'), [0.5])).toEqual(['(((ab)(bc))((bc)(cd)))']);
    expect(calls).toEqual(['0.5:a|b', '0.5:b|c', '0.5:c|d', '0.5:(ab)|(bc)', '0.5:(bc)|(cd)', '0.5:((ab)(bc))|((bc)(cd))']);
    calls.length = 0;
    sample(catmullRom(rec, 'a', 'b', 'c', 'd'), [0.5]);
    expect(calls.map((c) => c.split(':')[0])).toEqual(['1.5', '0.5', '-0.5', '0.75', '0.25', '0.5']);
    calls.length = 0;
    sample(bSpline(rec, 'a', 'b', 'c', 'd'), [0.5]);
    expect(calls.map((c) => c.split(':')[0])).toEqual([String(2.5 / 3), '0.5', String(0.5 / 3), '0.75', '0.25', '0.5']);
  });

  test('a non-dictionary first argument throws a TypeError naming the generator', () => {
    expect(() => linear(3 as unknown as Interp<number>, 0, 1)).toThrow(/linear/);
    expect(() => bezier({} as Interp<number>, 0, 1, 2, 3)).toThrow(/bezier/);
  });
});

describe('slidingWindow (section 9, decision 3)', () => {
  test('the three vectors', () => {
    expectApprox(sample(slidingWindow(N, [0, 6, 0, 6, 0, 6]), baseWith(6)), [4, 3, 2, 3, 4, 3, 2]);
    expectValues(sample(slidingWindow(N, [0, 1, 2, 3, 4, 5, 6]), baseWith(8)), [1, 1.5, 2, 2.5, 3, 3.5, 4, 4.5, 5]);
    expectValues(sample(slidingWindow(N, [0, 6, 0, 6]), bw4), [4, 3.6875, 3, 2.3125, 2]);
    expect(sample(slidingWindow(N, [0, 6, 0, 6]), bw4)).toEqual(sample(bSpline(N, 0, 6, 0, 6), bw4));
  });

  // A dictionary whose values are the sets of points that reach them: each frame names its window.
  const union: Interp<string> = { interp: (_t, a, b) => [...new Set([...a, ...b])].sort().join('') };

  test('7 points on baseWith(100) split 25/25/25/26 frames over the windows abcd, bcde, cdef, defg', () => {
    const windows = sample(slidingWindow(union, ['a', 'b', 'c', 'd', 'e', 'f', 'g']), baseWith(100));
    expect(windows).toHaveLength(101);
    const counts: Record<string, number> = {};
    for (const w of windows) counts[w] = (counts[w] ?? 0) + 1;
    expect(counts).toEqual({ abcd: 25, bcde: 25, cdef: 25, defg: 26 });
    // In order: the parameter speed is uniform and each window is contiguous.
    expect(windows.slice(24, 27)).toEqual(['abcd', 'bcde', 'bcde']);
    expect(windows[100]).toBe('defg');
  });

  test('outside [0, 1] it extrapolates the first or last window', () => {
    expect(sample(slidingWindow(union, ['a', 'b', 'c', 'd', 'e']), [-0.5, 1.5])).toEqual(['abcd', 'bcde']);
    const P = [0, 1, 4, 9, 16];
    expectValues(sample(slidingWindow(N, P), [-0.5]), sample(bSpline(N, 0, 1, 4, 9), [-1]), 1e-12);
    expectValues(sample(slidingWindow(N, P), [1.25]), sample(bSpline(N, 1, 4, 9, 16), [1.5]), 1e-12);
  });

  test('adjacent windows meet; each frame is the segment spline at u = t * k - i', () => {
    const P = [0, 3, -2, 5, 1, 8, 2];
    const k = P.length - 3;
    for (let i = 0; i + 1 < k; i++) {
      const end = sample(bSpline(N, P[i]!, P[i + 1]!, P[i + 2]!, P[i + 3]!), [1])[0]!;
      const start = sample(bSpline(N, P[i + 1]!, P[i + 2]!, P[i + 3]!, P[i + 4]!), [0])[0]!;
      expect(Math.abs(end - start)).toBeLessThan(1e-12);
    }
    const base = baseWith(40);
    const got = sample(slidingWindow(N, P), base);
    base.forEach((t, j) => {
      const i = Math.min(k - 1, Math.max(0, Math.floor(t * k)));
      expect(got[j]).toBe(sample(bSpline(N, P[i]!, P[i + 1]!, P[i + 2]!, P[i + 3]!), [t * k - i])[0]);
    });
  });

  test("the 'catmullRom' segment passes through the inner points", () => {
    const P = [0, 1, 4, 9, 16, 25];
    const got = sample(slidingWindow(N, P, 'catmullRom'), [0, 1 / 3, 2 / 3, 1]);
    expectValues(got, [1, 4, 9, 16], 1e-12);
  });

  test('works on any base, pointwise', () => {
    const s = slidingWindow(N, [0, 1, 2, 3, 4, 5, 6]);
    const b = baseTranslate(bw4, 0.1);
    expect(sample(s, b)).toEqual(b.map((t) => sample(s, [t])[0]));
  });

  test('fewer than 4 points, or an unknown segment, throw a RangeError naming slidingWindow', () => {
    expectRangeError(() => slidingWindow(N, [0, 1, 2]), 'slidingWindow', '3');
    expectRangeError(() => slidingWindow(N, []), 'slidingWindow', '0');
    expectRangeError(() => slidingWindow(N, [0, 1, 2, 3], 'hermite' as 'bSpline'), 'slidingWindow', 'hermite');
  });
});
