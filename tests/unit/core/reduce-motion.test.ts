/**
 * reduceMotion, reduceFrames, onReducedMotion and reducedMotionFrames: the laws of
 * `packages/core/src/stream/reduce-motion.ts`, property-tested over random compositions and bases,
 * plus examples and the errors.
 */
import { describe, expect, test } from 'vitest';
import fc from 'fast-check';
import {
  baseWith,
  constant,
  frames,
  linear,
  loop,
  map,
  numberInterp,
  onReducedMotion,
  reduceFrames,
  reduceMotion,
  reducedMotionFrames,
  sample,
  vec3Interp,
  type Base,
  type FramePolicy,
  type Stream,
  type Vec3,
  type VectorSpace,
} from '@kinema/core';
import { anyBase, composedStream, unitParam, vec3 } from '../arbitraries.js';
import { expectRangeError } from './helpers.js';

const runs = { numRuns: 300 };
const shortenBy = fc.oneof(fc.double({ min: 1, max: 50, noNaN: true }), fc.integer({ min: 1, max: 10 }));
const framePolicy: fc.Arbitrary<FramePolicy> = fc.oneof(
  fc.constant({ kind: 'none' } as const),
  fc.constant({ kind: 'jump' } as const),
  unitParam.map((at) => ({ kind: 'hold', at }) as const),
  shortenBy.map((by) => ({ kind: 'shorten', by }) as const),
);

const all = <A>(x: Stream<A>, b: Base): A[] => sample(x, b);

/** Equal as numbers (`===`, so +0 and -0 agree; NaN equals NaN), elementwise through arrays. */
function same(a: unknown, b: unknown): boolean {
  if (typeof a === 'number' && typeof b === 'number') return a === b || (Number.isNaN(a) && Number.isNaN(b));
  if (Array.isArray(a) && Array.isArray(b)) return a.length === b.length && a.every((v, i) => same(v, b[i]));
  return Object.is(a, b);
}
const expectSame = (a: unknown, b: unknown): void => {
  if (!same(a, b)) expect(a).toEqual(b); // fails with a readable diff
};

describe('laws', () => {
  test('jump: every frame is the end value, same length; jump = hold at 1', () => {
    fc.assert(
      fc.property(composedStream, anyBase, ({ stream }, b) => {
        const src = all(stream, b);
        const out = all(reduceMotion(stream, { kind: 'jump' }), b);
        expect(out.length).toBe(src.length);
        for (const v of out) expectSame(v, src.at(-1));
        expectSame(all(reduceMotion(stream, { kind: 'hold', at: 1 }), b), out);
      }),
      runs,
    );
  });
  test('hold at p: one value, frame round(p (L - 1)), everywhere; hold at 0 is the first frame', () => {
    fc.assert(
      fc.property(composedStream, anyBase, unitParam, ({ stream }, b, p) => {
        const src = all(stream, b);
        const out = all(reduceMotion(stream, { kind: 'hold', at: p }), b);
        expect(out.length).toBe(src.length);
        const k = Math.round(p * (src.length - 1));
        for (const v of out) expectSame(v, src[k]);
        const first = all(reduceMotion(stream, { kind: 'hold', at: 0 }), b);
        for (const v of first) expectSame(v, src[0]);
      }),
      runs,
    );
  });
  test('shorten: same first and last frame, never longer, frames of x in order; by 1 is the identity', () => {
    fc.assert(
      fc.property(composedStream, anyBase, shortenBy, ({ stream }, b, by) => {
        const src = all(stream, b);
        const out = all(reduceMotion(stream, { kind: 'shorten', by }), b);
        const L = src.length;
        expect(out.length).toBe(L < 2 ? L : Math.max(2, Math.round((L - 1) / by) + 1));
        expect(out.length).toBeLessThanOrEqual(L);
        if (L > 0) {
          expectSame(out[0], src[0]);
          expectSame(out.at(-1), src.at(-1));
        }
        // Every frame is a frame of x, at non-decreasing indices.
        let last = -1;
        const f = stream.frames(b);
        const g = reduceMotion(stream, { kind: 'shorten', by }).frames(b);
        for (let j = 0; j < g.length; j++) {
          const v = g.at(j);
          let i = last < 0 ? 0 : last;
          while (i < L && !same(f.at(i), v)) i++;
          expect(i).toBeLessThan(L);
          last = i;
        }
        expectSame(all(reduceMotion(stream, { kind: 'shorten', by: 1 }), b), src);
      }),
      runs,
    );
  });
  test('amplitude over numbers: |frame - end| = limit |x - end|, end kept, limit 0 = jump, limit 1 = identity', () => {
    fc.assert(
      fc.property(composedStream, anyBase, unitParam, ({ stream }, b, limit) => {
        const src = all(stream, b);
        const out = all(reduceMotion(stream, { kind: 'amplitude', limit, interp: numberInterp }), b);
        expect(out.length).toBe(src.length);
        if (src.length === 0) return;
        const end = src.at(-1) as number;
        expectSame(out.at(-1), end);
        out.forEach((v, i) => {
          const want = limit * Math.abs((src[i] as number) - end);
          expect(Math.abs(Math.abs(v - end) - want)).toBeLessThanOrEqual(1e-9 * (1 + Math.abs(end) + Math.abs(src[i] as number)));
        });
        expectSame(all(reduceMotion(stream, { kind: 'amplitude', limit: 0, interp: numberInterp }), b), all(reduceMotion(stream, { kind: 'jump' }), b));
        expectSame(all(reduceMotion(stream, { kind: 'amplitude', limit: 1, interp: numberInterp }), b), src);
      }),
      runs,
    );
  });
  test('amplitude through a vector space: c + limit (x - c) per component, end kept, 0 = jump, 1 = identity (to 1e-9)', () => {
    const v3: VectorSpace<Vec3> = {
      zero: [0, 0, 0],
      add: (a, b) => [a[0] + b[0], a[1] + b[1], a[2] + b[2]],
      sub: (a, b) => [a[0] - b[0], a[1] - b[1], a[2] - b[2]],
      scale: (s, a) => [s * a[0], s * a[1], s * a[2]],
    };
    fc.assert(
      fc.property(vec3, vec3, fc.option(vec3, { nil: undefined }), unitParam, fc.integer({ min: 1, max: 30 }), (a, e, c, limit, n) => {
        const x = linear(vec3Interp, a, e);
        const b = baseWith(n);
        const src = sample(x, b);
        const centre = c ?? src.at(-1)!;
        const policy = c === undefined ? { kind: 'amplitude' as const, limit, space: v3 } : { kind: 'amplitude' as const, limit, space: v3, around: c };
        const out = sample(reduceMotion(x, policy), b);
        expect(out.length).toBe(src.length);
        out.forEach((v, i) => v.forEach((vk, k) => expect(Math.abs(vk - (centre[k]! + limit * (src[i]![k]! - centre[k]!)))).toBeLessThanOrEqual(1e-9 * (1 + Math.abs(vk)))));
        if (c === undefined) expectSame(out.at(-1), src.at(-1));
        const id = sample(reduceMotion(x, { kind: 'amplitude', limit: 1, space: v3 }), b);
        id.forEach((v, i) => v.forEach((vk, k) => expect(Math.abs(vk - src[i]![k]!)).toBeLessThanOrEqual(1e-9 * (1 + Math.abs(vk)))));
        expect(sample(reduceMotion(x, { kind: 'amplitude', limit: 0, space: v3 }), b).every((v) => v.every((vk, k) => vk === src.at(-1)![k]))).toBe(true);
        // numberInterp is a vector space too: through it the numeric policy is the interp one.
        const s = linear(numberInterp, a[0], e[0]);
        expect(sample(reduceMotion(s, { kind: 'amplitude', limit, space: numberInterp }), b).every((v, i) => Math.abs(v - sample(reduceMotion(s, { kind: 'amplitude', limit, interp: numberInterp }), b)[i]!) <= 1e-9 * (1 + Math.abs(v)))).toBe(true);
      }),
      { numRuns: 100 },
    );
  });
  test('amplitude over an interpolation dictionary scales each excursion around the end, or around a given centre', () => {
    fc.assert(
      fc.property(vec3, vec3, vec3, unitParam, fc.integer({ min: 1, max: 30 }), (a, e, c, limit, n) => {
        const x = linear(vec3Interp, a, e);
        const b = baseWith(n);
        const src = sample(x, b);
        const out = sample(reduceMotion(x, { kind: 'amplitude', limit, interp: vec3Interp }), b);
        const end = src.at(-1)!;
        out.forEach((v, i) => v.forEach((vk, k) => expect(vk).toBeCloseTo(end[k]! + limit * (src[i]![k]! - end[k]!), 6)));
        const around = sample(reduceMotion(x, { kind: 'amplitude', limit, interp: vec3Interp, around: c }), b);
        around.forEach((v, i) => v.forEach((vk, k) => expect(vk).toBeCloseTo(c[k]! + limit * (src[i]![k]! - c[k]!), 6)));
      }),
      { numRuns: 100 },
    );
  });
  test('reduceFrames(x.frames(b), p) = reduceMotion(x, p).frames(b); none is the identity', () => {
    fc.assert(
      fc.property(composedStream, anyBase, framePolicy, ({ stream }, b, p) => {
        const f = reduceFrames(stream.frames(b), p);
        const g = reduceMotion(stream, p).frames(b);
        expect(f.length).toBe(g.length);
        for (let i = 0; i < f.length; i++) expectSame(f.at(i), g.at(i));
        if (p.kind === 'none') expect(reduceMotion(stream, p)).toBe(stream);
      }),
      runs,
    );
  });
  test('onReducedMotion(x, r): the frames of x; reducedMotionFrames gives r on the same base', () => {
    fc.assert(
      fc.property(composedStream, composedStream, anyBase, framePolicy, ({ stream: x }, { stream: y }, b, p) => {
        const withPolicy = onReducedMotion(x, p);
        expectSame(all(withPolicy, b), all(x, b));
        const r = reducedMotionFrames(withPolicy.frames(b))!;
        expectSame(sampleFrames(r), all(reduceMotion(x, p), b));
        const withStream = onReducedMotion(x, y);
        expectSame(all(withStream, b), all(x, b));
        expectSame(sampleFrames(reducedMotionFrames(withStream.frames(b))!), all(y, b));
        expect(reducedMotionFrames(x.frames(b))).toBeUndefined();
      }),
      runs,
    );
  });
});

function sampleFrames<A>(f: { length: number; at(i: number): A }): A[] {
  return Array.from({ length: f.length }, (_, i) => f.at(i));
}

describe('examples', () => {
  test('the TSDoc examples', () => {
    expect(sample(reduceMotion(linear(numberInterp, 0, 10), { kind: 'jump' }), baseWith(2))).toEqual([10, 10, 10]);
    expect(sample(reduceMotion(linear(numberInterp, 0, 10), { kind: 'hold', at: 0.5 }), baseWith(2))).toEqual([5, 5, 5]);
    expect(sample(reduceMotion(linear(numberInterp, 0, 8), { kind: 'shorten', by: 4 }), baseWith(8))).toEqual([0, 4, 8]);
    expect(sample(reduceMotion(linear(numberInterp, 0, 10), { kind: 'amplitude', limit: 0.1, space: numberInterp }), baseWith(2))).toEqual([9, 9.5, 10]);
    expect(reduceFrames({ length: 3, at: (i) => i }, { kind: 'jump' }).at(0)).toBe(2);
    const calm = onReducedMotion(linear(numberInterp, 0, 10), { kind: 'amplitude', limit: 0.2, interp: numberInterp });
    expect(sample(calm, baseWith(2))).toEqual([0, 5, 10]);
    expect(reducedMotionFrames(calm.frames(baseWith(2)))?.at(0)).toBe(8);
    expect(reducedMotionFrames(linear(numberInterp, 0, 1).frames(baseWith(2)))).toBeUndefined();
  });
  test('the end value is the end on each base; a held frame is computed once', () => {
    let calls = 0;
    const x = map(linear(numberInterp, 0, 1), (v) => (calls++, v));
    const f = frames(reduceMotion(x, { kind: 'jump' }), [0, 0.25, 0.5]);
    expect([f.at(0), f.at(1), f.at(2), f.at(0)]).toEqual([0.5, 0.5, 0.5, 0.5]);
    expect(calls).toBe(1);
  });
  test('amplitude around a centre works on an infinite stream; onReducedMotion keeps point and infinity', () => {
    const x = loop(linear(numberInterp, 0, 10));
    const f = reduceMotion(x, { kind: 'amplitude', limit: 0.5, interp: numberInterp, around: 4 }).frames(baseWith(2));
    expect(f.length).toBe(Infinity);
    expect([f.at(0), f.at(1), f.at(2), f.at(3)]).toEqual([2, 4.5, 7, 2]);
    const y = linear(numberInterp, 0, 2);
    expect(onReducedMotion(y, { kind: 'jump' }).point?.(0.5)).toBe(1);
    expect(onReducedMotion(x, { kind: 'amplitude', limit: 0.5, interp: numberInterp, around: 4 }).infinite).toBe(true);
  });
});

describe('errors at construction', () => {
  const x = linear(numberInterp, 0, 1);
  test('bad policies name the function and the value', () => {
    expect(() => reduceMotion(x, null as never)).toThrow(/^reduceMotion: policy must be an object with a kind .*got null/);
    expectRangeError(() => reduceMotion(x, { kind: 'wobble' } as never), 'reduceMotion: policy.kind', '"wobble"');
    expectRangeError(() => reduceMotion(x, { kind: 'hold', at: 1.5 }), 'reduceMotion: policy.at must be in [0, 1]', '1.5');
    expectRangeError(() => reduceMotion(x, { kind: 'hold', at: Number.NaN }), 'reduceMotion: policy.at', 'NaN');
    expectRangeError(() => reduceMotion(x, { kind: 'shorten', by: 0.5 }), 'reduceMotion: policy.by must be >= 1', '0.5');
    expectRangeError(() => reduceMotion(x, { kind: 'amplitude', limit: -0.1, interp: numberInterp }), 'reduceMotion: policy.limit', '-0.1');
    expect(() => reduceMotion(x, { kind: 'amplitude', limit: 0.5, interp: {} as never })).toThrow(/^reduceMotion: policy\.space \(a VectorSpace\) or policy\.interp \(an Interp dictionary\) is needed, got \{\}/);
    expect(() => reduceMotion(x, { kind: 'amplitude', limit: 0.5, space: { add: () => 0 } as never })).toThrow(/^reduceMotion: policy\.space must be a VectorSpace dictionary/);
    expect(() => reduceMotion({} as never, { kind: 'jump' })).toThrow(/^reduceMotion: x must be a stream, got \{\}/);
    expectRangeError(() => reduceFrames({ length: 1, at: () => 0 }, { kind: 'amplitude', limit: 1, interp: numberInterp } as never), 'reduceFrames: policy.kind', '"amplitude"');
    expect(() => reduceFrames(null as never, { kind: 'jump' })).toThrow(/^reduceFrames: frames must be Frames/);
    expect(() => onReducedMotion(x, { kind: 'hold' } as never)).toThrow(/^onReducedMotion: policy\.at must be a finite number, got undefined/);
  });
  test('jump, hold and shorten refuse infinite streams; amplitude needs a centre for them', () => {
    for (const p of [{ kind: 'jump' }, { kind: 'hold', at: 0.5 }, { kind: 'shorten', by: 2 }] as const) {
      expectRangeError(() => reduceMotion(constant(1), p), `reduceMotion: '${p.kind}' needs a finite stream`);
      expectRangeError(() => reduceFrames({ length: Infinity, at: () => 1 }, p), `reduceFrames: '${p.kind}' needs a finite stream`);
    }
    expectRangeError(() => reduceMotion(loop(x), { kind: 'amplitude', limit: 0.5, interp: numberInterp }), 'reduceMotion: amplitude', 'pass policy.around');
  });
});
