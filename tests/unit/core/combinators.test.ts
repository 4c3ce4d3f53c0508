/**
 * Stream combinators, semantics.md section 6 and the quick table of section 12: zip truncation,
 * map, repeat and repeatDropped (decision 2), loops and their empty passes (decision 4), the
 * riffle split of seq and its non-associativity, reverse, rock, par, and the Texture.hs frame
 * counts of section 6.7.
 */
import { describe, expect, test } from 'vitest';
import {
  baseDownSample,
  baseRotate,
  baseWith,
  constant,
  frames,
  instantaneous,
  linear,
  loop,
  loopDropped,
  map,
  numberInterp,
  par,
  repeat,
  repeatDropped,
  reverse,
  rock,
  run,
  sample,
  seq,
  take,
  unriffle,
  withBase,
  withTime,
  zip,
  type Stream,
} from '@kinema/core';
import { expectApprox, expectRangeError, expectValues } from './helpers.js';

const N = numberInterp;
const lin = (a: number, b: number) => linear(N, a, b);
const bw4 = baseWith(4);
const bw10 = baseWith(10);

describe('section 12 quick table (x = linear 0 4, y = linear 10 20, baseWith(4))', () => {
  const x = lin(0, 4);
  const y = lin(10, 20);
  test('every row', () => {
    expect(sample(x, bw4)).toEqual([0, 1, 2, 3, 4]);
    expect(sample(zip(x, y), bw4)).toEqual([[0, 10], [1, 12.5], [2, 15], [3, 17.5], [4, 20]]);
    expect(sample(map(x, (v) => v * 2), bw4)).toEqual([0, 2, 4, 6, 8]);
    expect(sample(repeat(x, 2), bw4)).toEqual([0, 1, 2, 3, 4, 0, 1, 2, 3, 4]);
    expect(sample(repeatDropped(x, 2), bw4)).toEqual([0, 1, 2, 3, 0, 1, 2, 3]);
    expect(take(loop(x), bw4, 12)).toEqual([0, 1, 2, 3, 4, 0, 1, 2, 3, 4, 0, 1]);
    expect(take(loopDropped(x), bw4, 12)).toEqual([0, 1, 2, 3, 0, 1, 2, 3, 0, 1, 2, 3]);
    expect(sample(seq(x, y), bw4)).toEqual([0, 2, 4, 12.5, 17.5]);
    expect(sample(reverse(x), bw4)).toEqual([4, 3, 2, 1, 0]);
    expect(sample(rock(x), bw4)).toEqual([0, 2, 4, 3, 1]);
    expect(sample(withBase(x, (b) => baseRotate(b, 1)), bw4)).toEqual([1, 2, 3, 4, 0]);
    expect(sample(withBase(x, (b) => baseDownSample(b, 2)), bw4)).toEqual([0, 2, 4]);
    expect(sample(zip(x, constant('c')), bw4)).toHaveLength(5);
  });
});

describe('zip (section 6.1)', () => {
  test('truncates to the shorter stream: downsampled, constant, both constant', () => {
    const x = lin(0, 4);
    expect(sample(zip(withBase(x, (b) => baseDownSample(b, 2)), lin(10, 20)), bw4)).toEqual([[0, 10], [2, 12.5], [4, 15]]);
    expect(sample(zip(lin(10, 20), withBase(x, (b) => baseDownSample(b, 2))), bw4)).toEqual([[10, 0], [12.5, 2], [15, 4]]);
    expect(sample(zip(x, constant('c')), bw4)).toEqual([[0, 'c'], [1, 'c'], [2, 'c'], [3, 'c'], [4, 'c']]);
    expect(sample(zip(constant('c'), x), bw4)).toEqual([['c', 0], ['c', 1], ['c', 2], ['c', 3], ['c', 4]]);
    const cc = zip(constant(1), constant(2));
    expect(frames(cc, bw4).length).toBe(Infinity);
    expect(cc.infinite).toBe(true);
    expect(take(cc, bw4, 2)).toEqual([[1, 2], [1, 2]]);
    expect(zip(x, constant(1)).infinite).toBe(false);
  });
  test('nests left-associated as in BezCurve: ((bez, bsp), cr)', () => {
    const z = zip(zip(lin(0, 1), lin(1, 2)), lin(2, 3));
    expect(sample(z, baseWith(1))).toEqual([[[0, 1], 2], [[1, 2], 3]]);
  });
});

describe('map (section 6.2)', () => {
  test('pointwise and left-associative (Simple.hs)', () => {
    expect(sample(map(map(lin(0, 10), (v) => v * v), (v) => `${v}`), baseWith(2))).toEqual(['0', '25', '100']);
  });
  test('a non-function throws a TypeError naming map', () => {
    expect(() => map(lin(0, 1), 3 as unknown as (v: number) => number)).toThrow(/map/);
  });
});

describe('repeat and repeatDropped (sections 6.4, 6.5; decision 2)', () => {
  const x = lin(0, 360);
  test('repeat of linear 0 360, 3 times and 0 times', () => {
    expect(sample(x, bw4)).toEqual([0, 90, 180, 270, 360]);
    expect(sample(repeat(x, 3), bw4)).toEqual([0, 90, 180, 270, 360, 0, 90, 180, 270, 360, 0, 90, 180, 270, 360]);
    expect(sample(repeat(x, 0), bw4)).toEqual([]);
    expect(sample(repeat(x, 1), bw4)).toEqual([0, 90, 180, 270, 360]);
  });
  test('repeatDropped drops the last frame of every repetition, the final one included', () => {
    expect(sample(repeatDropped(x, 3), bw4)).toEqual([0, 90, 180, 270, 0, 90, 180, 270, 0, 90, 180, 270]);
    expect(sample(repeatDropped(x, 1), bw4)).toEqual([0, 90, 180, 270]);
    expect(sample(repeatDropped(x, 0), bw4)).toEqual([]);
    expect(sample(repeatDropped(x, 2), [0.5])).toEqual([]);
  });
  test('repeat of an infinite stream stays infinite; repeatDropped of one throws (decision 4)', () => {
    // @ts-expect-error repeat needs a finite stream (checked at run time too)
    expect(take(repeat(constant(5), 2), bw4, 3)).toEqual([5, 5, 5]);
    // @ts-expect-error a finite stream is needed; the run-time check is what this test holds
    expect(repeat(constant(5), 2).infinite).toBe(true);
    // @ts-expect-error a finite stream is needed; the run-time check is what this test holds
    expect(repeat(constant(5), 0).infinite).toBe(false);
    // @ts-expect-error a finite stream is needed; the run-time check is what this test holds
    expect(sample(repeat(constant(5), 0), bw4)).toEqual([]);
    // @ts-expect-error repeatDropped needs a finite stream
    expectRangeError(() => repeatDropped(constant(5), 2), 'repeatDropped');
    // @ts-expect-error a finite stream is needed; the run-time check is what this test holds
    expectRangeError(() => repeatDropped(loop(x), 2), 'repeatDropped');
  });
  test.each([-1, 2.5])('repeatDropped(x, %d) throws a RangeError showing the value', (n) => {
    expectRangeError(() => repeatDropped(x, n), 'repeatDropped', String(n));
  });
});

describe('loop and loopDropped (section 6.6; decision 4)', () => {
  const x = lin(0, 360);
  test('take 12 of inf and infD on linear 0 360', () => {
    expect(take(loop(x), bw4, 12)).toEqual([0, 90, 180, 270, 360, 0, 90, 180, 270, 360, 0, 90]);
    expect(take(loopDropped(x), bw4, 12)).toEqual([0, 90, 180, 270, 0, 90, 180, 270, 0, 90, 180, 270]);
    expect(frames(loop(x), bw4).length).toBe(Infinity);
    // @ts-expect-error sample needs a finite stream
    expect(() => sample(loop(x), bw4)).toThrow(RangeError);
  });
  test('an empty pass throws a RangeError on first access and never spins', () => {
    const empty = loop(x);
    const f = frames(empty, []); // building the frames is fine, Haskell's cycle [] fails on the first pull
    expect(f.length).toBe(Infinity);
    expectRangeError(() => f.at(0), 'loop');
    expectRangeError(() => take(empty, [], 1), 'loop');
    expect(take(empty, [], 0)).toEqual([]);
    expectRangeError(() => frames(loopDropped(x), [0.5]).at(0), 'loopDropped');
    expectRangeError(() => frames(loopDropped(x), []).at(3), 'loopDropped');
    expectRangeError(() => frames(loop(repeat(x, 0)), bw4).at(0), 'loop');
  });
  test('loop of an infinite stream is that stream; loopDropped of one throws', () => {
    expect(take(loop(constant(3)), bw4, 2)).toEqual([3, 3]);
    // @ts-expect-error loopDropped needs a finite stream
    expectRangeError(() => loopDropped(constant(3)), 'loopDropped');
  });
  test('inf (rock x) is seamless, infD (rock x) drops the 1 (section 6.9)', () => {
    expect(take(loop(rock(lin(0, 4))), bw4, 10)).toEqual([0, 2, 4, 3, 1, 0, 2, 4, 3, 1]);
    expect(take(loopDropped(rock(lin(0, 4))), bw4, 8)).toEqual([0, 2, 4, 3, 0, 2, 4, 3]);
  });
});

describe('seq: the riffle split (section 6.7)', () => {
  test('unriffle', () => {
    expect(unriffle(bw4)).toEqual([[0, 0.5, 1], [0.25, 0.75]]);
    expectValues(unriffle(bw10), [[0, 0.2, 0.4, 0.6, 0.8, 1], [0.1, 0.3, 0.5, 0.7, 0.9]]);
    expect(unriffle([])).toEqual([[], []]);
    expect(unriffle([7])).toEqual([[7], []]);
  });
  test('linear 0 10 >>>> linear 100 200 on baseWith 4, 10, 3, [0.5] and []', () => {
    const s = seq(lin(0, 10), lin(100, 200));
    expect(sample(s, bw4)).toEqual([0, 5, 10, 125, 175]);
    expectValues(sample(s, bw10), [0, 2, 4, 6, 8, 10, 110, 130, 150, 170, 190]);
    expectValues(sample(s, baseWith(3)), [0, 6.666666666666666, 133.33333333333331, 200]);
    expect(sample(s, [0.5])).toEqual([5]);
    expect(sample(s, [])).toEqual([]);
  });
  test('not associative (baseWith 8)', () => {
    const x = lin(0, 8);
    const y = lin(100, 108);
    const z = lin(200, 208);
    const b8 = baseWith(8);
    expect(sample(seq(x, seq(y, z)), b8)).toEqual([0, 2, 4, 6, 8, 101, 105, 203, 207]);
    expect(sample(seq(seq(x, y), z), b8)).toEqual([0, 4, 8, 102, 106, 201, 203, 205, 207]);
  });
  test('constant >>>> y is refused when built (it would never reach y); x >>>> constant is infinite', () => {
    // @ts-expect-error seq's first argument must be finite; untyped callers get a TypeError when it is built
    expect(() => seq(constant(1), lin(5, 6))).toThrow(TypeError);
    expect(() => seq(loop(lin(0, 1)) as Stream<number>, lin(5, 6))).toThrow(/^seq: the first argument is infinite/);
    const s = seq(lin(0, 4), constant(9));
    expect(frames(s, bw4).length).toBe(Infinity);
    expect(take(s, bw4, 5)).toEqual([0, 2, 4, 9, 9]);
  });
});

describe('reverse and rock (sections 6.8, 6.9)', () => {
  test('reverse reverses the output', () => {
    expect(sample(reverse(lin(0, 5)), bw10)).toEqual([5, 4.5, 4, 3.5, 3, 2.5, 2, 1.5, 1, 0.5, 0]);
    expect(sample(reverse(seq(lin(0, 10), lin(100, 200))), bw4)).toEqual([175, 125, 10, 5, 0]);
    expect(sample(reverse(lin(0, 1)), [])).toEqual([]);
  });
  test('reverse of a known infinite stream throws a RangeError naming reverse', () => {
    // @ts-expect-error reverse needs a finite stream
    expectRangeError(() => reverse(constant(1)), 'reverse');
    // @ts-expect-error a finite stream is needed; the run-time check is what this test holds
    expectRangeError(() => reverse(loop(lin(0, 1))), 'reverse');
    // @ts-expect-error rock needs a finite stream
    expectRangeError(() => rock(constant(1)), 'rock');
    // Infinite only on a base: refused when the frames are built, not by hanging.
    expectRangeError(() => frames(reverse(seq(lin(0, 1), constant(2))), bw4), 'reverse');
  });
  test('rock on baseWith 4, 8 and 10', () => {
    expect(sample(rock(lin(0, 4)), bw4)).toEqual([0, 2, 4, 3, 1]);
    expect(sample(rock(lin(0, 8)), baseWith(8))).toEqual([0, 2, 4, 6, 8, 7, 5, 3, 1]);
    expect(sample(rock(lin(0, 10)), bw10)).toEqual([0, 2, 4, 6, 8, 10, 9, 7, 5, 3, 1]);
  });
});

describe('riffle on odd and tiny bases', () => {
  test('rock and seq on baseWith 3, [0.5] and []', () => {
    expectValues(sample(rock(lin(0, 3)), baseWith(3)), [0, 2, 3, 1]);
    expect(sample(rock(lin(0, 3)), [0.5])).toEqual([1.5]);
    expect(sample(rock(lin(0, 3)), [])).toEqual([]);
    expect(sample(seq(lin(0, 1), lin(5, 6)), baseWith(3))).toHaveLength(4);
  });
});

describe('par (section 6.10)', () => {
  test('s1 before s2 at each step: a0 b0 a1 b2 a2 b4 a3 b3 a4 b1', () => {
    const log: string[] = [];
    const say = (tag: string) => (v: number) => () => {
      log.push(`${tag}${v}`);
    };
    const s1 = map(lin(0, 4), say('a'));
    const s2 = map(rock(lin(0, 4)), say('b'));
    run(withTime(par(s1, s2), instantaneous), bw4);
    expect(log.join(' ')).toBe('a0 b0 a1 b2 a2 b4 a3 b3 a4 b1');
  });
  test('truncates to the shorter; frames build actions lazily', () => {
    const log: string[] = [];
    const s1 = map(lin(0, 4), (v) => () => log.push(`a${v}`));
    const s2 = map(withBase(lin(0, 4), (b) => baseDownSample(b, 2)), (v) => () => log.push(`b${v}`));
    const p = par(s1, s2);
    expect(frames(p, bw4).length).toBe(3);
    expect(log).toEqual([]);
    run(withTime(p, instantaneous), bw4);
    expect(log).toEqual(['a0', 'b0', 'a1', 'b2', 'a2', 'b4']);
    const inf = par(constant(() => log.push('c')), s1);
    expect(frames(inf, bw4).length).toBe(5);
  });
});

describe('Texture.hs frame counts (section 6.7)', () => {
  // Tagged rotations: each frame is [axis, angle].
  const rot = (axis: 'Z' | 'Y' | 'X'): Stream<readonly [string, number]> => map(lin(0, 360), (a) => [axis, a] as const);
  const texture = seq(withBase(rot('Z'), (b) => baseDownSample(b, 2)), seq(rot('Y'), rot('X')));
  const b180 = baseWith(180);
  test('Z:Y:X = 46:45:45 frames, 8 degrees per frame each', () => {
    const f = sample(texture, b180);
    const byAxis = (a: string) => f.filter((p) => p[0] === a).map((p) => p[1]);
    const z = byAxis('Z');
    const y = byAxis('Y');
    const x = byAxis('X');
    expect([z.length, y.length, x.length]).toEqual([46, 45, 45]);
    // The base values i / 180 are not dyadic: angles agree to rounding (1e-12).
    expectApprox(z, Array.from({ length: 46 }, (_, i) => 8 * i));
    expectApprox(y, Array.from({ length: 45 }, (_, i) => 2 + 8 * i));
    expectApprox(x, Array.from({ length: 45 }, (_, i) => 6 + 8 * i));
    expect(f.map((p) => p[0]).join('')).toBe('Z'.repeat(46) + 'Y'.repeat(45) + 'X'.repeat(45));
  });
  test('without the downsample Z gets 91 frames against 90 for Y and X', () => {
    const f = sample(seq(rot('Z'), seq(rot('Y'), rot('X'))), b180);
    expect(f.filter((p) => p[0] === 'Z')).toHaveLength(91);
    expect(f.filter((p) => p[0] !== 'Z')).toHaveLength(90);
  });
  test('under infD the cycle is 135 frames (Z 46, Y 45, X 44), restarting at Z 0', () => {
    const f = frames(loopDropped(texture), b180);
    const cycle = Array.from({ length: 135 }, (_, i) => f.at(i));
    expect(cycle.filter((p) => p[0] === 'X')).toHaveLength(44);
    expect(cycle[134]?.[0]).toBe('X');
    expectApprox(cycle[134]?.[1], 350);
    expect(f.at(135)).toEqual(['Z', 0]);
    expect(f.at(135 * 1e9 + 1)).toEqual(cycle[1]);
  });
});
