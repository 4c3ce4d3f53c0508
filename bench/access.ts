/**
 * W8: random access into a composition six combinators deep (loop, map, zip, seq, rock,
 * withBase), `frames(x, base).at(i)` for random `i` in four buckets up to 10^12. The time per
 * access must not grow with `i`: every combinator maps the index arithmetically.
 */
import { baseDownSample, baseWith, frames, linear, loop, map, numberInterp, rock, sample, seq, withBase, zip } from '@kinema/core';
import type { Variant, Workload } from './harness.js';

const ACCESSES = 200_000;

export function w8(): Workload {
  const base = baseWith(99);
  const inner = map(
    zip(seq(rock(linear(numberInterp, 0, 1)), withBase(linear(numberInterp, 2, 3), (b) => baseDownSample(b, 2))), linear(numberInterp, 10, 20)),
    ([a, b]) => a + b,
  );
  const x = loop(inner);
  const period = sample(inner, base);
  const L = period.length;
  const f = frames(x, base);
  // Deterministic random indices (xorshift), uniform in [10^k / 10, 10^k).
  let s = 0x9e3779b9 >>> 0;
  const rand = (): number => {
    s ^= s << 13;
    s >>>= 0;
    s ^= s >>> 17;
    s ^= s << 5;
    s >>>= 0;
    return s / 2 ** 32;
  };
  const buckets = [3, 6, 9, 12].map((k) => {
    const hi = 10 ** k;
    const lo = hi / 10;
    return { k, idx: Float64Array.from({ length: ACCESSES }, () => Math.floor(lo + rand() * (hi - lo))) };
  });
  const variants: Variant[] = buckets.map(({ k, idx }) => {
    const out = new Float64Array(ACCESSES);
    return {
      name: `frames(x, base).at(i), i ~ 1e${k}`,
      kind: 'kinema',
      run: () => {
        for (let j = 0; j < ACCESSES; j++) out[j] = f.at(idx[j] as number);
      },
      output: () => out,
    };
  });
  // The reference: the same indices into one materialised period (i mod L).
  const references = new Map(buckets.map(({ idx }, j) => [variants[j]!.name, () => idx.map((i) => period[i % L] as number)] as const));
  return {
    id: 'W8',
    title: `random access into loop(map(zip(seq(rock(linear), withBase(linear)), linear))) on baseWith(99) (period ${L}), ns per access`,
    samples: ACCESSES,
    ratioTo: variants[0]!.name,
    variants,
    references,
  };
}
