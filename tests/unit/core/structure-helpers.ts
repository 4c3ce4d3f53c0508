/**
 * Property-test suites for the vector-space and metric laws of packages/core/src/interp/structure.ts,
 * shared by the core and webgl tests. Equality is within tol · (1 + magnitude) per component.
 */
import { describe, expect, test } from 'vitest';
import fc from 'fast-check';
import type { Metric, VectorSpace } from '@kinema/core';

/** Largest magnitude of the numbers in a value (for the relative tolerance). */
export function magnitude(v: unknown): number {
  if (typeof v === 'number') return Math.abs(v);
  if (Array.isArray(v)) return v.reduce((m: number, x: unknown) => Math.max(m, magnitude(x)), 0);
  if (typeof v === 'object' && v !== null) return Object.values(v).reduce((m: number, x: unknown) => Math.max(m, magnitude(x)), 0);
  return 0;
}

/** Componentwise closeness within tol · (1 + scale). */
export function near(a: unknown, b: unknown, tol: number, scale: number): boolean {
  if (typeof a === 'number' && typeof b === 'number') return Math.abs(a - b) <= tol * (1 + scale);
  if (Array.isArray(a) && Array.isArray(b)) return a.length === b.length && a.every((x, k) => near(x, b[k], tol, scale));
  if (typeof a === 'object' && a !== null && typeof b === 'object' && b !== null) {
    const ka = Object.keys(a);
    return ka.length === Object.keys(b).length && ka.every((k) => near((a as Record<string, unknown>)[k], (b as Record<string, unknown>)[k], tol, scale));
  }
  return false;
}

export interface LawCase<A> {
  readonly name: string;
  readonly dict: VectorSpace<A> & Metric<A>;
  readonly value: fc.Arbitrary<A>;
  readonly scalar: fc.Arbitrary<number>;
  readonly tol?: number;
  /** Equality of values (defaults to componentwise `near`). */
  readonly eq?: (a: A, b: A, tol: number, scale: number) => boolean;
}

export function vectorSpaceLaws<A>(c: LawCase<A>): void {
  const V = c.dict;
  const tol = c.tol ?? 1e-9;
  const eq = c.eq ?? near;
  const mag = (...vs: unknown[]) => Math.max(...vs.map(magnitude));
  describe(`${c.name}: vector space`, () => {
    test('add is associative and commutative, zero is its identity', () => {
      fc.assert(
        fc.property(c.value, c.value, c.value, (a, b, d) => {
          const m = mag(a, b, d);
          expect(eq(V.add(V.add(a, b), d), V.add(a, V.add(b, d)), tol, m)).toBe(true);
          expect(eq(V.add(a, b), V.add(b, a), tol, m)).toBe(true);
          expect(eq(V.add(a, V.zero), a, tol, m)).toBe(true);
          expect(eq(V.add(V.zero, a), a, tol, m)).toBe(true);
        }),
      );
    });
    test('inverses: a + (0 − a) = 0, a − b = a + (−1)·b, (a − b) + b = a', () => {
      fc.assert(
        fc.property(c.value, c.value, (a, b) => {
          const m = mag(a, b);
          expect(eq(V.add(a, V.sub(V.zero, a)), V.zero, tol, m)).toBe(true);
          expect(eq(V.sub(a, b), V.add(a, V.scale(-1, b)), tol, m)).toBe(true);
          expect(eq(V.add(V.sub(a, b), b), a, tol, m)).toBe(true);
        }),
      );
    });
    test('scale: 1·a = a, s·(r·a) = (s·r)·a, distributive over both sums', () => {
      fc.assert(
        fc.property(c.value, c.value, c.scalar, c.scalar, (a, b, s, r) => {
          const m = mag(a, b) * Math.max(1, Math.abs(s), Math.abs(r)) ** 2;
          expect(eq(V.scale(1, a), a, tol, m)).toBe(true);
          expect(eq(V.scale(s, V.scale(r, a)), V.scale(s * r, a), tol, m)).toBe(true);
          expect(eq(V.scale(s, V.add(a, b)), V.add(V.scale(s, a), V.scale(s, b)), tol, m)).toBe(true);
          expect(eq(V.scale(s + r, a), V.add(V.scale(s, a), V.scale(r, a)), tol, m)).toBe(true);
        }),
      );
    });
  });
}

export function metricLaws<A>(c: LawCase<A>): void {
  const M = c.dict;
  const tol = c.tol ?? 1e-9;
  describe(`${c.name}: metric`, () => {
    test('non-negative, d(a, a) = 0 exactly, symmetric exactly', () => {
      fc.assert(
        fc.property(c.value, c.value, (a, b) => {
          expect(M.distance(a, b)).toBeGreaterThanOrEqual(0);
          expect(M.distance(a, a)).toBe(0);
          expect(M.distance(a, b)).toBe(M.distance(b, a));
        }),
      );
    });
    test('triangle inequality', () => {
      fc.assert(
        fc.property(c.value, c.value, c.value, (a, b, d) => {
          const ab = M.distance(a, b);
          const bd = M.distance(b, d);
          return M.distance(a, d) <= ab + bd + tol * (1 + ab + bd);
        }),
      );
    });
  });
}

