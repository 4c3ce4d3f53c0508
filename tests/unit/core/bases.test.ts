/** Bases, semantics.md section 7 (every row) and the argument checks of decision 11. */
import { describe, expect, test } from 'vitest';
import {
  baseBy,
  baseDownSample,
  baseRotate,
  baseScale,
  baseTranslate,
  baseWith,
  frames,
  linear,
  numberInterp,
  repeat,
  sample,
  take,
} from '@kinema/core';
import { expectRangeError, expectValues } from './helpers.js';

const bw4 = baseWith(4);
const bw10 = baseWith(10);

describe('baseWith', () => {
  test('n + 1 values i / n, each correctly rounded', () => {
    expect(baseWith(4)).toEqual([0, 0.25, 0.5, 0.75, 1]);
    expect(baseWith(1)).toEqual([0, 1]);
    expect(baseWith(3)).toEqual([0, 0.3333333333333333, 0.6666666666666666, 1]);
    expect(baseWith(10)).toEqual([0, 0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9, 1]);
    const b = baseWith(180);
    expect(b).toHaveLength(181);
    for (let i = 0; i <= 180; i++) expect(b[i]).toBe(i / 180);
  });

  test('only i / n reproduces the paper print of linear 0 5 on baseWith 10', () => {
    expect(sample(linear(numberInterp, 0, 5), bw10)).toEqual([0, 0.5, 1, 1.5, 2, 2.5, 3, 3.5, 4, 4.5, 5]);
  });

  test.each([0, -1, 2.5, NaN, Infinity])('baseWith(%d) throws a RangeError naming it and the value', (n) => {
    expectRangeError(() => baseWith(n), 'baseWith', String(n));
  });
  test('baseWith of a non-number throws a RangeError showing the value', () => {
    expectRangeError(() => baseWith('4' as unknown as number), 'baseWith', '"4"');
  });
});

describe('baseBy', () => {
  test('the table of section 7', () => {
    expect(baseBy(0.25)).toEqual([0, 0.25, 0.5, 0.75, 1]);
    expect(baseBy(0.1)).toEqual([0, 0.1, 0.2, 0.30000000000000004, 0.4, 0.5, 0.6000000000000001, 0.7000000000000001, 0.8, 0.9, 1]);
    expect(baseBy(0.3)).toEqual([0, 0.3, 0.6, 0.8999999999999999]);
    expect(baseBy(0.4)).toEqual([0, 0.4, 0.8]);
    expect(baseBy(0.6)).toEqual([0, 0.6, 1.2]); // the Haskell enumFromThenTo quirk: overshoots 1
    expect(baseBy(1)).toEqual([0, 1]);
    expect(baseBy(2)).toEqual([0, 2]);
  });

  test('baseBy(0.01) has 101 values k * 0.01 ending at 1 (BezCurve)', () => {
    const b = baseBy(0.01);
    expect(b).toHaveLength(101);
    expect(b[100]).toBe(1);
    for (let k = 0; k <= 100; k++) expect(b[k]).toBe(k * 0.01);
  });

  test.each([0, -0.5, NaN, Infinity, -Infinity])('baseBy(%d) throws a RangeError naming it and the value', (s) => {
    expectRangeError(() => baseBy(s), 'baseBy', String(s));
  });
});

describe('baseTranslate and baseScale', () => {
  test('the table of section 7', () => {
    expect(baseTranslate(bw4, 1)).toEqual([1, 1.25, 1.5, 1.75, 2]);
    expect(baseTranslate(bw4, -0.5)).toEqual([-0.5, -0.25, 0, 0.25, 0.5]);
    expect(baseScale(bw4, 2)).toEqual([0, 0.5, 1, 1.5, 2]);
    expect(baseScale(bw4, 0.5)).toEqual([0, 0.125, 0.25, 0.375, 0.5]);
  });
  test('streams on them (section 12)', () => {
    const x = linear(numberInterp, 0, 4);
    expect(sample(x, baseTranslate(bw4, 1))).toEqual([4, 5, 6, 7, 8]);
    expect(sample(x, baseScale(bw4, 2))).toEqual([0, 2, 4, 6, 8]);
  });
  test('a non-finite amount or base value throws', () => {
    expectRangeError(() => baseTranslate(bw4, NaN), 'baseTranslate', 'NaN');
    expectRangeError(() => baseScale(bw4, Infinity), 'baseScale', 'Infinity');
    expectRangeError(() => baseScale([0, NaN], 2), 'baseScale', 'NaN');
  });
});

describe('baseRotate (decision 5: left rotation, k = s mod n, non-negative)', () => {
  const rows: readonly (readonly [number, readonly number[]])[] = [
    [0, [0, 0.25, 0.5, 0.75, 1]],
    [1, [0.25, 0.5, 0.75, 1, 0]],
    [2, [0.5, 0.75, 1, 0, 0.25]],
    [4, [1, 0, 0.25, 0.5, 0.75]],
    [5, [0, 0.25, 0.5, 0.75, 1]],
    [6, [0.25, 0.5, 0.75, 1, 0]],
    [-1, [1, 0, 0.25, 0.5, 0.75]],
    [-6, [1, 0, 0.25, 0.5, 0.75]],
  ];
  test.each(rows)('s = %d on baseWith(4)', (s, expected) => {
    expect(baseRotate(bw4, s)).toEqual(expected);
  });
  test('an empty base stays empty; the input is not mutated', () => {
    expect(baseRotate([], 3)).toEqual([]);
    const b = [0, 0.5, 1];
    baseRotate(b, 1);
    expect(b).toEqual([0, 0.5, 1]);
  });
  test.each([0.5, NaN, Infinity])('s = %d throws a RangeError naming baseRotate and the value', (s) => {
    expectRangeError(() => baseRotate(bw4, s), 'baseRotate', String(s));
  });
});

describe('baseDownSample (decision 5: indices 0, s, 2s, …)', () => {
  const rows: readonly (readonly [number, readonly number[]])[] = [
    [1, [0, 0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9, 1]],
    [2, [0, 0.2, 0.4, 0.6, 0.8, 1]],
    [3, [0, 0.3, 0.6, 0.9]],
    [4, [0, 0.4, 0.8]],
    [5, [0, 0.5, 1]],
    [10, [0, 1]],
  ];
  test.each(rows)('s = %d on baseWith(10)', (s, expected) => {
    expectValues(baseDownSample(bw10, s), expected);
    expect(baseDownSample(bw10, s)).toEqual(bw10.filter((_, i) => i % s === 0));
  });
  test('s = 2 on baseWith(4), s larger than the base, the empty base', () => {
    expect(baseDownSample(bw4, 2)).toEqual([0, 0.5, 1]);
    expect(baseDownSample(bw4, 99)).toEqual([0]);
    expect(baseDownSample([], 3)).toEqual([]);
  });
  test.each([0, -2, 1.5, NaN])('s = %d throws a RangeError naming baseDownSample and the value', (s) => {
    expectRangeError(() => baseDownSample(bw10, s), 'baseDownSample', String(s));
  });
});

describe('other argument checks (decision 11)', () => {
  const x = linear(numberInterp, 0, 1);
  test.each([-1, 1.5, NaN])('repeat(x, %d) throws a RangeError naming repeat and the value', (n) => {
    expectRangeError(() => repeat(x, n), 'repeat', String(n));
  });
  test('NaN or infinite base values are refused where a stream is sampled', () => {
    expectRangeError(() => sample(x, [0, NaN]), 'sample', 'NaN');
    expectRangeError(() => frames(x, [Infinity]), 'frames', 'Infinity');
    expectRangeError(() => take(x, [0, -Infinity], 1), 'take', '-Infinity');
  });
  test('frames(x, b).at(i) refuses an index out of range', () => {
    const f = frames(x, bw4);
    expectRangeError(() => f.at(5), 'frames', '5');
    expectRangeError(() => f.at(-1), 'frames', '-1');
    expectRangeError(() => f.at(1.5), 'frames', '1.5');
    expect(() => take(x, bw4, -1)).toThrow(RangeError);
  });
});
