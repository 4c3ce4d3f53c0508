/**
 * The clip brand (`motion/clip-mark.ts`): every clip the vocabulary makes is recognised by
 * `isClip` and by `createTimeline`, which binds it as `normalized(c)` for `c.duration` seconds
 * without importing the clip vocabulary itself. Property-tested over random compositions.
 */
import fc from 'fast-check';
import { describe, expect, test } from 'vitest';
import { clip, createTimeline, isClip, linear, normalized, numberInterp, offset, overlap, pointwise, repeatClip, reverseClip, sequence, type Clip } from '@kinema/core';

const leaf = fc
  .tuple(fc.double({ min: -100, max: 100, noNaN: true }), fc.double({ min: -100, max: 100, noNaN: true }), fc.double({ min: 0.25, max: 4, noNaN: true }))
  .map(([a, b, d]) => clip(linear(numberInterp, a, b), d));

const composed: fc.Arbitrary<Clip<number>> = fc.letrec<{ c: Clip<number> }>((tie) => ({
  c: fc.oneof(
    { depthSize: 'small', withCrossShrink: true },
    leaf,
    fc.tuple(tie('c'), tie('c')).map(([a, b]) => sequence(a, b)),
    fc.tuple(tie('c'), tie('c')).map(([a, b]) => overlap(0.1, a, b)),
    tie('c').map((c) => reverseClip(c)),
    fc.tuple(tie('c'), fc.double({ min: 0, max: 2, noNaN: true })).map(([c, s]) => offset(c, s)),
    fc.tuple(tie('c'), fc.integer({ min: 1, max: 3 })).map(([c, n]) => repeatClip(c, n)),
  ),
})).c;

describe('the clip brand', () => {
  test('a timeline binds every clip as its normalized stream over its duration (property)', () => {
    fc.assert(
      fc.property(composed, fc.double({ min: -1, max: 2, noNaN: true }), (c, u) => {
        expect(isClip(c)).toBe(true);
        const o = { x: NaN };
        const tl = createTimeline();
        const b = tl.add(c, o, 'x');
        expect(b.duration).toBe(c.duration);
        tl.seek(u * c.duration);
        const clamped = u <= 0 ? 0 : u >= 1 ? 1 : u;
        expect(o.x).toBeCloseTo(normalized(c).point!(clamped), 9);
      }),
    );
  });

  test('a stream that is not a clip is not taken for one', () => {
    const s = pointwise((t) => t);
    expect(isClip(s)).toBe(false);
    expect(isClip({ duration: 1, point: (t: number) => t, frames: () => ({ length: 0, at: () => 0 }) })).toBe(false);
    const o = { x: 0 };
    expect(createTimeline().add(s, o, 'x').duration).toBe(1);
  });
});
