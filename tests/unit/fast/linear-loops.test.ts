/**
 * Which loop a `linear` kernel runs never changes a number. A program that never calls
 * `sampleInto` does not carry `linear`'s per-width loops (`stream/fill.ts`): its kernels run the
 * generic loop, until `sampleInto` has run a kernel, and from then on the loop of their width.
 * Both write exactly what `sample` gives, bit for bit, at any offset and stride.
 *
 * The tests of this file run in order in a module of their own: the first one calls the kernels
 * before anything in this module has called `sampleInto`, so it sees the generic loop; the second
 * calls `sampleInto`, then the same kernels again.
 */
import { describe, expect, test } from 'vitest';
import fc from 'fast-check';
import {
  color4Interp,
  linear,
  numberInterp,
  sample,
  sampleInto,
  tupleInterp,
  typedBase,
  vec2Interp,
  vec3Interp,
  vec4Interp,
  type Interp,
  type Stream,
} from '@kinema/core';
import { randomBase, smallDouble } from '../arbitraries.js';

/** Flat dictionaries of widths 1 to 5 (5: past the per-width loops) with endpoints of that width. */
const dictionaries: readonly { readonly name: string; readonly dict: Interp<unknown>; readonly width: number }[] = [
  { name: 'numberInterp', dict: numberInterp as unknown as Interp<unknown>, width: 1 },
  { name: 'vec2Interp', dict: vec2Interp as unknown as Interp<unknown>, width: 2 },
  { name: 'vec3Interp', dict: vec3Interp as unknown as Interp<unknown>, width: 3 },
  { name: 'vec4Interp', dict: vec4Interp as unknown as Interp<unknown>, width: 4 },
  { name: 'color4Interp(numberInterp)', dict: color4Interp(numberInterp) as unknown as Interp<unknown>, width: 4 },
  { name: 'tupleInterp of five numbers', dict: tupleInterp(numberInterp, numberInterp, numberInterp, numberInterp, numberInterp) as unknown as Interp<unknown>, width: 5 },
];

const endpoint = (width: number): fc.Arbitrary<unknown> => (width === 1 ? smallDouble : fc.array(smallDouble, { minLength: width, maxLength: width }));

interface Case {
  readonly d: number;
  readonly a: unknown;
  readonly b: unknown;
  readonly base: number[];
  readonly offset: number;
  readonly pad: number;
  readonly typed: boolean;
}

const cases: fc.Arbitrary<Case> = fc
  .integer({ min: 0, max: dictionaries.length - 1 })
  .chain((d) => {
    const w = (dictionaries[d] as { width: number }).width;
    return fc.record({
      d: fc.constant(d),
      a: endpoint(w),
      b: endpoint(w),
      base: fc.oneof(randomBase, randomBase.map((b) => [...b].sort((p, q) => p - q))).map((b) => [...b]),
      offset: fc.integer({ min: 0, max: 3 }),
      pad: fc.integer({ min: 0, max: 2 }),
      typed: fc.boolean(),
    });
  });

/** The stream of a case, its kernel's output through `fill` (offset, stride = width + pad) and `sample`'s frames flattened at the same places. */
function run(c: Case, x?: Stream<unknown>): { x: Stream<unknown>; got: Float64Array; want: Float64Array } {
  const { dict, width } = dictionaries[c.d] as { dict: Interp<unknown>; width: number };
  const s = x ?? linear(dict, c.a, c.b);
  expect(s.width).toBe(width);
  const stride = width + c.pad;
  const size = c.offset + c.base.length * stride;
  const got = new Float64Array(size).fill(-7);
  const want = new Float64Array(size).fill(-7);
  // A library kernel reads a Float64Array base as well as an array.
  s.fill!(c.typed ? (Float64Array.from(c.base) as unknown as number[]) : c.base, got, c.offset, stride);
  sample(s, c.base).forEach((v, i) => {
    const comps = typeof v === 'number' ? [v] : (v as readonly number[]);
    comps.forEach((n, k) => (want[c.offset + i * stride + k] = n));
  });
  return { x: s, got, want };
}

const sameBits = (p: Float64Array, q: Float64Array): boolean => p.length === q.length && p.every((v, i) => Object.is(v, q[i]));

describe('linear kernels: the generic loop and the per-width loops write the same numbers', () => {
  const seen: { c: Case; x: Stream<unknown>; got: Float64Array }[] = [];

  test('before sampleInto has run: exactly sample, at every offset and stride', () => {
    fc.assert(
      fc.property(cases, (c) => {
        const r = run(c);
        if (seen.length < 200) seen.push({ c, x: r.x, got: r.got });
        return sameBits(r.got, r.want);
      }),
      { numRuns: 300 },
    );
    expect(seen.length).toBeGreaterThan(50);
  });

  test('after sampleInto has run: the same kernels, and new ones, write the same numbers', () => {
    const x = linear(vec4Interp, [0, 1, 2, 3], [4, 3, 2, 1]);
    const out = sampleInto(x, typedBase([0, 0.25, 0.5, 1]), new Float64Array(16));
    expect(Array.from(out)).toEqual([0, 1, 2, 3, 1, 1.5, 2, 2.5, 2, 2, 2, 2, 4, 3, 2, 1]);
    for (const { c, x: s, got } of seen) expect(sameBits(run(c, s).got, got)).toBe(true);
    fc.assert(
      fc.property(cases, (c) => {
        const r = run(c);
        return sameBits(r.got, r.want);
      }),
      { numRuns: 300 },
    );
  });
});
