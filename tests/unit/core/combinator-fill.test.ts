/**
 * Kernels of combinators (`stream/combinator-fill.ts`): `seq`, `reverse`, `rock`, `ease` and
 * `zip` over streams with kernels write, through `sampleInto`, what the generic path gives
 * (`frames(x, b).at(i)`, nested pairs flattened), for random expressions and bases of every
 * length (0, 1, 2 included); the kernels allocate nothing once warm on a base of one length.
 */
import { describe, expect, test } from 'vitest';
import fc from 'fast-check';
import {
  baseWith,
  bezier,
  ease,
  easings,
  frames,
  linear,
  map,
  numberInterp,
  reverse,
  rock,
  sampleInto,
  seq,
  typedBase,
  vec2Interp,
  vec3Interp,
  zip,
  type Stream,
} from '@kinema/core';
import { randomBase, smallDouble } from '../arbitraries.js';

type S = Stream<unknown>;

const point = (w: number): fc.Arbitrary<unknown> => (w === 1 ? smallDouble : fc.array(smallDouble, { minLength: w, maxLength: w }));
const dictOf = (w: number) => (w === 1 ? numberInterp : w === 2 ? vec2Interp : vec3Interp) as unknown as Parameters<typeof linear>[0];

/** A leaf of width `w` with a kernel: `linear` or `bezier` over a flat dictionary. */
const leaf = (w: number): fc.Arbitrary<S> =>
  fc.oneof(
    fc.tuple(point(w), point(w)).map(([a, b]) => linear(dictOf(w), a as never, b as never) as S),
    fc.array(point(w), { minLength: 4, maxLength: 4 }).map((p) => bezier(dictOf(w), p[0] as never, p[1] as never, p[2] as never, p[3] as never) as S),
  );

const easingArb = fc.constantFrom(easings.quadIn, easings.cubicInOut, easings.sineOut, easings.backOut, (t: number) => t);

/** Random expressions of width `w` over kernel leaves, up to `depth` combinators deep. */
function expr(w: number, depth: number): fc.Arbitrary<S> {
  if (depth === 0) return leaf(w);
  const sub = expr(w, depth - 1);
  const options: fc.Arbitrary<S>[] = [
    leaf(w),
    fc.tuple(sub, sub).map(([x, y]) => seq(x, y)),
    sub.map((x) => reverse(x)),
    sub.map((x) => rock(x)),
    fc.tuple(sub, easingArb).map(([x, e]) => ease(x, e)),
  ];
  if (w >= 2) options.push(fc.integer({ min: 1, max: w - 1 }).chain((k) => fc.tuple(expr(k, depth - 1), expr(w - k, depth - 1)).map(([x, y]) => zip(x, y) as S)));
  return fc.oneof(...options);
}

const flatten = (v: unknown, out: number[]): void => {
  if (typeof v === 'number') out.push(v);
  else for (const e of v as readonly unknown[]) flatten(e, out);
};

function reference(x: S, b: readonly number[]): number[] {
  const f = frames(x, b);
  const out: number[] = [];
  for (let i = 0; i < f.length; i++) flatten(f.at(i), out);
  return out;
}

const bases = fc.oneof(randomBase, fc.constantFrom([], [0.5], [0, 1], [1, 0]), fc.integer({ min: 1, max: 30 }).map((n) => baseWith(n)));

describe('combinator kernels equal the generic path', () => {
  test('random seq / reverse / rock / ease / zip expressions over kernel leaves', () => {
    fc.assert(
      fc.property(fc.integer({ min: 1, max: 3 }).chain((w) => fc.tuple(fc.constant(w), expr(w, 3))), bases, ([w, x], b) => {
        expect(typeof x.fill).toBe('function');
        expect(x.width).toBe(w);
        const ref = reference(x, b);
        expect(ref.length).toBe(w * b.length);
        const out = new Float64Array(ref.length);
        sampleInto(x as Stream<number>, b, out);
        const scale = Math.max(1, ...ref.map(Math.abs));
        for (let i = 0; i < ref.length; i++) expect(Math.abs((out[i] as number) - (ref[i] as number))).toBeLessThanOrEqual(1e-12 * scale);
        // With a stride, an offset and a typedBase: the same numbers at their places.
        const st = w + 2;
        const wide = new Float64Array(3 + st * b.length);
        sampleInto(x as Stream<number>, typedBase(b), wide, st, 3);
        for (let i = 0; i < b.length; i++) {
          for (let k = 0; k < w; k++) expect(Math.abs((wide[3 + i * st + k] as number) - (ref[i * w + k] as number))).toBeLessThanOrEqual(1e-12 * scale);
        }
        // Sampled twice on the same base: the reused scratch gives the same values.
        const again = new Float64Array(ref.length);
        sampleInto(x as Stream<number>, b, again);
        expect(Array.from(again)).toEqual(Array.from(out));
      }),
      { numRuns: 400 },
    );
  });

  test('linear leaves give exactly the generic values (seq, rock, ease, zip add no rounding)', () => {
    fc.assert(
      fc.property(smallDouble, smallDouble, smallDouble, smallDouble, bases, easingArb, (a, b, c, d, base, e) => {
        const x = rock(ease(seq(linear(numberInterp, a, b), linear(numberInterp, c, d)), e));
        const z = zip(x, reverse(linear(numberInterp, b, c)));
        expect(Array.from(sampleInto(x, base, new Float64Array(base.length)))).toEqual(reference(x, base));
        expect(Array.from(sampleInto(z as unknown as Stream<number>, base, new Float64Array(2 * base.length)))).toEqual(reference(z, base));
      }),
    );
  });

  test('no kernel when an input has none (map), or when seq joins different widths', () => {
    const m = map(linear(numberInterp, 0, 1), (v) => v * 2);
    expect(seq(m, linear(numberInterp, 0, 1)).fill).toBeUndefined();
    expect(reverse(m).fill).toBeUndefined();
    expect(ease(m, easings.quadIn).fill).toBeUndefined();
    expect(seq(linear(numberInterp, 0, 1) as Stream<unknown>, linear(vec3Interp, [0, 0, 0], [1, 1, 1]) as Stream<unknown>).fill).toBeUndefined();
  });

  test('example: rock(ease(linear)) on baseWith(4)', () => {
    const x = rock(ease(linear(numberInterp, 0, 8), easings.quadIn));
    expect(Array.from(sampleInto(x, baseWith(4), new Float64Array(5)))).toEqual([0, 2, 8, 4.5, 0.5]);
  });
});

// Allocation of a warm composed kernel is measured in a fresh `node --expose-gc` process with a
// GC count, where the optimising compiler's state is the path's own: `composedKernel` in
// `tests/unit/webgl/alloc-probe.ts` (run by `zero-alloc.test.ts`).
