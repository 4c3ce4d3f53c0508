/**
 * What every typed-array kernel of this library shares: the base type a kernel reads
 * ({@link BaseLike}), the kernel signature ({@link Kernel}) and the mark that tells this
 * library's kernels from a user's `fill` ({@link markKernel}, {@link kernelOf}).
 *
 * This module imports no dictionary, so a dictionary's own kernel (the slerp kernel in
 * `quat/slerp.ts`, the byte-colour kernel in `interp/bytes.ts`, …) can use it while its
 * dictionary imports the kernel: the imports point one way.
 *
 * Law: `kernelOf(markKernel(k)) === k`, and `kernelOf(f)` is `undefined` for any `f` not marked.
 * @module
 */
import type { Base, Fill, NumericArray } from './stream.js';

/** What a kernel reads its parameter values from: a base, or a `Float64Array` of them. */
export type BaseLike = Base | Float64Array;

/** A kernel of this library: it also reads `Float64Array` bases, and trusts them to be finite. */
export type Kernel = (base: BaseLike, out: NumericArray, offset: number, stride: number) => void;

const kernels = new WeakSet<object>();

/** Marks `fill` as one of this library's kernels (see {@link Kernel}); returns it. */
export function markKernel(fill: Kernel): Fill {
  kernels.add(fill);
  return fill as Fill;
}

/** The fill as a {@link Kernel} when it is one of this library's, else `undefined` (a user's). */
export function kernelOf(fill: Fill): Kernel | undefined {
  return kernels.has(fill) ? (fill as Kernel) : undefined;
}
