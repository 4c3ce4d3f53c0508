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
