/**
 * Bases: the parameter values a stream is sampled on (paper §2.4), and their transformations.
 *
 * Laws: `baseWith(n)` has `n + 1` values `i / n`; `baseRotate(b, s)` is a permutation of `b` and
 * `baseRotate(b, length)` is `b`; `baseDownSample(b, 1)` is `b`; `baseTranslate` and
 * `baseScale` are pointwise.
 *
 * Errors: every base has at most `MAX_SIZE` values, each a finite number within
 * `±MAX_BASE_VALUE`; a function whose result would break that throws a `RangeError` naming
 * itself and the value (`baseWith(2 ** 32)`, `baseTranslate(b, 1e308)`), at once.
 * @module
 */
import { MAX_BASE_VALUE, MAX_SIZE, checkFinite, checkInteger, show } from '../errors.js';
import { checkBase, type Base } from '../stream/stream.js';

/**
 * A unit basis with `n` steps: `[0, 1/n, 2/n, …, 1]` (`n + 1` values, each the correctly rounded `i / n`).
 * `n` is an integer from 1 to `MAX_SIZE - 1`, else a `RangeError`.
 * @example
 * baseWith(4); // [0, 0.25, 0.5, 0.75, 1]
 */
export function baseWith(n: number): Base {
  if (typeof n !== 'number' || !Number.isInteger(n) || n < 1) {
    throw new RangeError(`baseWith: n must be a positive integer, got ${show(n)}`);
  }
  if (n >= MAX_SIZE) throw new RangeError(`baseWith: n must be at most MAX_SIZE - 1 (${MAX_SIZE - 1}), so the base has at most MAX_SIZE values, got ${show(n)}`);
  const out = new Array<number>(n + 1);
  for (let i = 0; i <= n; i++) out[i] = i / n;
  return out;
}

/**
 * A unit basis stepped by `s`: Haskell's `[0, s .. 1]`, values `k * s` while `k * s <= 1 + s / 2`
 * (so it can overshoot 1, as Haskell's does). A step giving more than `MAX_SIZE` values is a `RangeError`.
 * @example
 * baseBy(0.25); // [0, 0.25, 0.5, 0.75, 1]
 */
export function baseBy(s: number): Base {
  if (typeof s !== 'number' || !Number.isFinite(s) || !(s > 0)) {
    throw new RangeError(`baseBy: the step must be a finite number > 0, got ${show(s)}`);
  }
  const limit = 1 + s / 2;
  const n = Math.floor(limit / s) + 1;
  if (!(n <= MAX_SIZE)) throw new RangeError(`baseBy: the step ${show(s)} gives more than MAX_SIZE (${MAX_SIZE}) values`);
  const out: number[] = [];
  for (let k = 0; k * s <= limit; k++) {
    if (k === MAX_SIZE) throw new RangeError(`baseBy: the step ${show(s)} gives more than MAX_SIZE (${MAX_SIZE}) values`);
    out.push(k * s);
  }
  return out;
}

/**
 * Adds `x` to each base value. A `RangeError` when a result leaves `±MAX_BASE_VALUE`.
 * @example
 * baseTranslate(baseWith(4), 1); // [1, 1.25, 1.5, 1.75, 2]
 */
export function baseTranslate(b: Base, x: number): Base {
  checkBase('baseTranslate', b);
  checkFinite('baseTranslate', 'x', x);
  return checkedResult('baseTranslate', b.map((v) => v + x), x);
}

/**
 * Multiplies each base value by `x`. A `RangeError` when a result leaves `±MAX_BASE_VALUE`.
 * @example
 * baseScale(baseWith(4), 2); // [0, 0.5, 1, 1.5, 2]
 */
export function baseScale(b: Base, x: number): Base {
  checkBase('baseScale', b);
  checkFinite('baseScale', 'x', x);
  return checkedResult('baseScale', b.map((v) => v * x), x);
}

/**
 * Rotates left by `s` steps, circular-list fashion: `drop k b ++ take k b` with `k = s mod n`
 * (non-negative, so `s = -1` moves the last value to the front).
 * @example
 * baseRotate(baseWith(4), 1); // [0.25, 0.5, 0.75, 1, 0]
 */
export function baseRotate(b: Base, s: number): Base {
  checkBase('baseRotate', b);
  checkInteger('baseRotate', 's', s);
  const n = b.length;
  if (n === 0) return [];
  const k = ((s % n) + n) % n;
  return [...b.slice(k), ...b.slice(0, k)];
}

/**
 * Keeps every `s`-th value, starting with the first (indices 0, s, 2s, …).
 * @example
 * baseDownSample(baseWith(10), 5); // [0, 0.5, 1]
 */
export function baseDownSample(b: Base, s: number): Base {
  checkBase('baseDownSample', b);
  checkInteger('baseDownSample', 's', s, 1);
  const out: number[] = [];
  for (let i = 0; i < b.length; i += s) out.push(b[i] as number);
  return out;
}

/** `out`, after checking that every value stays within `±MAX_BASE_VALUE` (a `RangeError` naming `fn` and `x`). */
function checkedResult(fn: string, out: number[], x: number): Base {
  for (let i = 0; i < out.length; i++) {
    const v = out[i] as number;
    if (!(Math.abs(v) <= MAX_BASE_VALUE)) {
      throw new RangeError(`${fn}: x = ${show(x)} makes base value ${i} ${show(v)}, outside ±MAX_BASE_VALUE (2^53)`);
    }
  }
  return out;
}
