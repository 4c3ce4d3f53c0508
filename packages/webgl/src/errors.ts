/**
 * Argument checks of `@kinema/webgl`: each error names the function and shows the value.
 * @module
 */

/** Formats a value for an error message (numbers keep NaN/Infinity and -0, strings are quoted). */
export function show(value: unknown): string {
  if (typeof value === 'number') return Object.is(value, -0) ? '-0' : String(value);
  if (typeof value === 'string') return JSON.stringify(value);
  if (value === null || value === undefined || typeof value === 'boolean' || typeof value === 'bigint') return String(value);
  if (typeof value === 'function') return `function ${value.name || '(anonymous)'}`;
  try {
    const s = JSON.stringify(value);
    if (s !== undefined) return s.length > 120 ? `${s.slice(0, 117)}...` : s;
  } catch {
    /* cyclic or exotic: fall through */
  }
  return Object.prototype.toString.call(value);
}

/** A `TypeError` naming `fn` unless `x` is a stream (an object with a `frames` function). */
export function checkStream(fn: string, name: string, x: unknown): void {
  if (typeof x !== 'object' || x === null || typeof (x as { frames?: unknown }).frames !== 'function') {
    throw new TypeError(`${fn}: ${name} must be a stream, got ${show(x)}`);
  }
}

/** A `TypeError` naming `fn` unless `base` is an array of finite numbers. */
export function checkBase(fn: string, base: unknown): void {
  if (!Array.isArray(base)) throw new TypeError(`${fn}: the base must be an array of numbers, got ${show(base)}`);
  for (let i = 0; i < base.length; i++) {
    const v: unknown = base[i];
    if (typeof v !== 'number' || !Number.isFinite(v)) {
      throw new RangeError(`${fn}: base value ${i} must be a finite number, got ${show(v)}`);
    }
  }
}

/** A `RangeError` naming `fn` unless `x` is a finite number (and, with `min`, `x > min` or `x >= min`). */
export function checkNumber(fn: string, name: string, x: unknown, min?: { readonly value: number; readonly strict: boolean }): void {
  if (typeof x !== 'number' || !Number.isFinite(x)) throw new RangeError(`${fn}: ${name} must be a finite number, got ${show(x)}`);
  if (min && (min.strict ? !(x > min.value) : !(x >= min.value))) {
    throw new RangeError(`${fn}: ${name} must be ${min.strict ? '>' : '>='} ${min.value}, got ${show(x)}`);
  }
}

/** A `RangeError` naming `fn` unless `n` is an integer (optionally at least `min`). */
export function checkInteger(fn: string, name: string, n: unknown, min?: number): void {
  if (typeof n !== 'number' || !Number.isInteger(n)) throw new RangeError(`${fn}: ${name} must be an integer, got ${show(n)}`);
  if (min !== undefined && n < min) throw new RangeError(`${fn}: ${name} must be an integer >= ${min}, got ${show(n)}`);
}
