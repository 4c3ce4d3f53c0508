/**
 * Comparison helpers for the core tests: dyadic numbers (short binary fractions such as 2.625)
 * compare exactly, every other number with relative tolerance 1e-9 (semantics.md, section 1).
 */
import { expect } from 'vitest';
import type { Vec3 } from '@kinema/core';

/**
 * Five control points of a closed path that leaves its first plane (the centripetal loop the
 * spline and arc-length tests share): [0,0,0] → [4,1,0] → [4,1,4] → [0,3,4] → [-3,0,1].
 */
export const loopPoints: readonly Vec3[] = Object.freeze([
  [0, 0, 0],
  [4, 1, 0],
  [4, 1, 4],
  [0, 3, 4],
  [-3, 0, 1],
] as const);

/** True when `x` is a short binary fraction (at most 20 bits after the point), so exact in doubles. */
export function isDyadic(x: number): boolean {
  return Number.isFinite(x) && Math.abs(x) < 2 ** 30 && Number.isInteger(x * 2 ** 20);
}

/** Relative closeness: |a - b| <= tol * max(1, |a|, |b|). */
export function close(a: number, b: number, tol = 1e-9): boolean {
  if (Object.is(a, b)) return true;
  return Math.abs(a - b) <= tol * Math.max(1, Math.abs(a), Math.abs(b));
}

/** Describes where `actual` first differs from `expected`, or returns `null` when they match. */
export function mismatch(actual: unknown, expected: unknown, tol = 1e-9, path = '$', exactDyadic = true): string | null {
  if (typeof expected === 'number') {
    if (typeof actual !== 'number') return `${path}: expected number ${expected}, got ${String(actual)}`;
    if (exactDyadic && isDyadic(expected)) {
      // -0 and 0 are the same value here: JSON cannot tell them apart.
      return actual === expected ? null : `${path}: expected exactly ${expected}, got ${actual}`;
    }
    return close(actual, expected, tol) ? null : `${path}: expected ${expected} (rel ${tol}), got ${actual}`;
  }
  if (Array.isArray(expected)) {
    if (!Array.isArray(actual)) return `${path}: expected an array, got ${JSON.stringify(actual)}`;
    if (actual.length !== expected.length) {
      return `${path}: expected length ${expected.length}, got ${actual.length} (${JSON.stringify(actual)})`;
    }
    for (let i = 0; i < expected.length; i++) {
      const m = mismatch(actual[i], expected[i], tol, `${path}[${i}]`, exactDyadic);
      if (m) return m;
    }
    return null;
  }
  if (typeof expected === 'object' && expected !== null) {
    if (typeof actual !== 'object' || actual === null) return `${path}: expected an object, got ${String(actual)}`;
    const ek = Object.keys(expected).sort();
    const ak = Object.keys(actual).sort();
    if (ek.join() !== ak.join()) return `${path}: expected keys ${ek.join()}, got ${ak.join()}`;
    for (const k of ek) {
      const m = mismatch((actual as Record<string, unknown>)[k], (expected as Record<string, unknown>)[k], tol, `${path}.${k}`, exactDyadic);
      if (m) return m;
    }
    return null;
  }
  return Object.is(actual, expected) ? null : `${path}: expected ${String(expected)}, got ${String(actual)}`;
}

/** Asserts `actual` matches `expected`: dyadic numbers exactly, others within `tol` (relative). */
export function expectValues(actual: unknown, expected: unknown, tol = 1e-9): void {
  const m = mismatch(actual, expected, tol);
  expect(m, m ?? '').toBeNull();
}

/** Asserts that `f` throws a `RangeError` whose message names `fn` and contains `shown`. */
export function expectRangeError(f: () => unknown, fn: string, shown?: string): void {
  let caught: unknown;
  try {
    f();
  } catch (e) {
    caught = e;
  }
  expect(caught, `${fn} should throw`).toBeInstanceOf(RangeError);
  const msg = (caught as Error).message;
  expect(msg).toContain(fn);
  if (shown !== undefined) expect(msg).toContain(shown);
}

/**
 * Asserts `actual` is within `tol` (relative, absolute below 1) of `expected`, dyadic or not: for
 * values computed through non-dyadic intermediates, where decision 10 lets `numberInterp` differ
 * from the paper formula in the last bits.
 */
export function expectApprox(actual: unknown, expected: unknown, tol = 1e-12): void {
  const m = mismatch(actual, expected, tol, '$', false);
  expect(m, m ?? '').toBeNull();
}
