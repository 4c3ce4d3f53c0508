/**
 * Argument checks shared by every module. Each error names the function and shows the value,
 * and is thrown at construction time (the earliest point), never deep inside a frame.
 * @module
 */

/** Formats a value for an error message: numbers keep their sign and NaN/Infinity, strings are quoted. */
export function show(value: unknown): string {
  if (typeof value === 'number') return Object.is(value, -0) ? '-0' : String(value);
  if (typeof value === 'string') return JSON.stringify(value);
  if (typeof value === 'bigint') return `${value}n`;
  if (value === null || value === undefined || typeof value === 'boolean') return String(value);
  if (typeof value === 'function') return `function ${value.name || '(anonymous)'}`;
  try {
    const s = JSON.stringify(value);
    if (s !== undefined) return s.length > 120 ? `${s.slice(0, 117)}...` : s;
  } catch {
    /* fall through: cyclic or exotic */
  }
  return Object.prototype.toString.call(value);
}

/** Throws a `RangeError` naming `fn` unless `n` is an integer (optionally at least `min`). */
export function checkInteger(fn: string, name: string, n: unknown, min?: number): asserts n is number {
  if (typeof n !== 'number' || !Number.isInteger(n)) {
    throw new RangeError(`${fn}: ${name} must be an integer, got ${show(n)}`);
  }
  if (min !== undefined && n < min) {
    throw new RangeError(`${fn}: ${name} must be an integer >= ${min}, got ${show(n)}`);
  }
}

/** Throws a `RangeError` naming `fn` unless `x` is a finite number. */
export function checkFinite(fn: string, name: string, x: unknown): asserts x is number {
  if (typeof x !== 'number' || !Number.isFinite(x)) {
    throw new RangeError(`${fn}: ${name} must be a finite number, got ${show(x)}`);
  }
}

/** Throws a `TypeError` naming `fn` unless `f` is a function. */
export function checkFunction(fn: string, name: string, f: unknown): asserts f is (...args: never[]) => unknown {
  if (typeof f !== 'function') throw new TypeError(`${fn}: ${name} must be a function, got ${show(f)}`);
}

/**
 * The size cap: at most `MAX_SIZE` (2^24 = 16,777,216) values in a base (`baseWith`, `baseBy`,
 * `typedBase`, any base a stream is applied to), frames materialised at once (`sample`, `take`,
 * `sampleInto`), control points of a `slidingWindow` and elements of an `arrayInterp` value,
 * bindings of a timeline. Past it, the function throws a `RangeError` naming itself and the
 * size, at once, instead of running for minutes or running out of memory. Lazy lengths are not
 * capped: `repeat(x, 1e16)` and `loop(x)` cost nothing until frames are read.
 * @example
 * MAX_SIZE; // 16777216
 */
export const MAX_SIZE = 2 ** 24;

/**
 * The largest magnitude of a base value: every base value must be a finite number in
 * `[-MAX_BASE_VALUE, MAX_BASE_VALUE]` (2^53, the range of exact integers), or the function that
 * receives or makes the base throws a `RangeError`. With {@link MAX_MAGNITUDE}, this bound keeps
 * every generator's result finite, extrapolation included.
 * @example
 * MAX_BASE_VALUE; // 9007199254740992
 */
export const MAX_BASE_VALUE = 2 ** 53;

/**
 * The largest magnitude of a number in a value given to a core dictionary (`numberInterp`,
 * `vec3Interp`, quaternion, colour components…): `1e100`. Generators refuse larger control
 * values with a `RangeError`; below it, curves evaluated on bases within {@link MAX_BASE_VALUE}
 * stay finite (no overflow to Infinity, no NaN from `Infinity - Infinity`).
 * @example
 * MAX_MAGNITUDE; // 1e100
 */
export const MAX_MAGNITUDE = 1e100;

/** Throws a `RangeError` naming `fn` when `n` (a count of `what`) is more than {@link MAX_SIZE}. */
export function checkSize(fn: string, what: string, n: number): void {
  if (n > MAX_SIZE) throw new RangeError(`${fn}: ${what} ${show(n)} is more than MAX_SIZE (${MAX_SIZE})`);
}

/** Throws a `RangeError` naming `fn` unless `x` is a finite number of magnitude at most {@link MAX_MAGNITUDE}. */
export function checkMagnitude(fn: string, name: string, x: unknown): asserts x is number {
  if (typeof x !== 'number' || !(Math.abs(x) <= MAX_MAGNITUDE)) {
    throw new RangeError(`${fn}: ${name} must be a finite number of magnitude at most 1e100, got ${show(x)}`);
  }
}

/** Throws a `TypeError` naming `fn` unless `options` is `undefined` or a non-null object (not an array or function). */
export function checkOptions(fn: string, options: unknown): asserts options is object | undefined {
  if (options !== undefined && (typeof options !== 'object' || options === null || Array.isArray(options))) {
    throw new TypeError(`${fn}: options must be an object, got ${show(options)}`);
  }
}

/** Throws a `TypeError` naming `fn` unless `I` is an `Interp` dictionary (an object with an `interp` function). */
export function checkDict(fn: string, name: string, I: unknown): void {
  if (typeof I !== 'object' || I === null || typeof (I as { interp?: unknown }).interp !== 'function') {
    throw new TypeError(`${fn}: ${name} must be an Interp dictionary ({ interp(t, a, b) }), got ${show(I)}`);
  }
}
