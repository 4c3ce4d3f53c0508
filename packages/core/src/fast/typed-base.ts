/**
 * Typed bases: a base validated once and held as a private `Float64Array`, so `sampleInto` reads
 * it with no per-call check and no conversion. Use one when the same base is sampled many times
 * (every frame, many streams).
 *
 * Law: `sampleInto(x, typedBase(b), out)` writes exactly what `sampleInto(x, b, out)` writes.
 * @module
 */
import { MAX_BASE_VALUE, checkSize, show } from '../errors.js';
import { markSplitBase } from '../stream/fill.js';
import type { Base } from '../stream/stream.js';

const values = new WeakMap<object, Float64Array>();

/** A validated, immutable base (see {@link typedBase}); `sampleInto` accepts it as a base. */
export interface TypedBase {
  /** Number of base values. */
  readonly length: number;
  /** Base value `i`. */
  at(i: number): number;
  /** The base values as a plain array (a copy), for `frames`, `sample` and the combinators. */
  toArray(): number[];
}

/**
 * Validates a base once (at most `MAX_SIZE` values, each a finite number within
 * `±MAX_BASE_VALUE`) and copies it into a private `Float64Array`; a `RangeError` names the
 * first bad value.
 * @example
 * const b = typedBase(baseWith(1_000_000));
 * sampleInto(linear(numberInterp, 0, 1), b, new Float64Array(b.length)); // no check, no copy per call
 */
export function typedBase(base: Base | Float64Array): TypedBase {
  if (!Array.isArray(base) && !(base instanceof Float64Array)) {
    throw new TypeError(`typedBase: the base must be an array of numbers or a Float64Array, got ${show(base)}`);
  }
  const n = base.length;
  checkSize('typedBase', 'the number of base values', n);
  const v = new Float64Array(n);
  for (let i = 0; i < n; i++) {
    const x: unknown = base[i];
    if (typeof x !== 'number' || !(Math.abs(x) <= MAX_BASE_VALUE)) throw new RangeError(`typedBase: base value ${i} must be a finite number within ±2^53, got ${show(x)}`);
    v[i] = x;
  }
  // Kernels branch on t < 0.5 (the two-sided lerp); on a base split there, they run two plain loops.
  let h = 0;
  while (h < n && (v[h] as number) < 0.5) h++;
  let split = true;
  for (let i = h; i < n && split; i++) split = (v[i] as number) >= 0.5;
  if (split) markSplitBase(v, h);
  const tb: TypedBase = Object.freeze({
    length: n,
    at(i: number): number {
      if (!Number.isInteger(i) || i < 0 || i >= n) throw new RangeError(`typedBase: index must be an integer in [0, ${n}), got ${show(i)}`);
      return v[i] as number;
    },
    toArray: () => Array.from(v),
  });
  values.set(tb, v);
  return tb;
}

/** The private values of a {@link TypedBase}, or `undefined` for anything else. */
export function typedBaseValues(b: unknown): Float64Array | undefined {
  return typeof b === 'object' && b !== null ? values.get(b) : undefined;
}
