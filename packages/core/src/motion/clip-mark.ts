/**
 * The brand of clips, apart from the clip vocabulary: each clip made by `clips.ts` is registered
 * here with the function that turns it into a stream over [0, 1] (`normalized`). A consumer that
 * accepts clips among other streams (`createTimeline`) asks this module, so it does not bring in
 * the clip vocabulary itself: a program that makes no clip pays for none of it.
 *
 * Law: `clipNormalizer(x)` is defined exactly for the clips made by `clips.ts` (and `score.ts`),
 * and then `clipNormalizer(x)(x)` is `normalized(x)`.
 * @module
 */
import type { Stream } from '../stream/stream.js';

const normalizers = new WeakMap<object, (c: never) => Stream<unknown>>();

/** Brands `x` as a clip whose stream over [0, 1] is `normalize(x)` (for `clips.ts`). */
export function markClip<C extends object>(x: C, normalize: (c: C) => Stream<unknown>): void {
  normalizers.set(x, normalize as (c: never) => Stream<unknown>);
}

/** `normalized` for a clip made by `clips.ts`, `undefined` for any other value. */
export function clipNormalizer(x: unknown): ((c: never) => Stream<unknown>) | undefined {
  return typeof x === 'object' && x !== null ? normalizers.get(x) : undefined;
}
