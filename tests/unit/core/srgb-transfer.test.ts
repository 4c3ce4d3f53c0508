// The sRGB transfer functions core exports (and the OKLab interpolation and webgl's colour
// structure use): the piecewise curve of IEC 61966-2-1 on 0..1, mirrored below zero, and each
// the other's inverse.
import { describe, expect, test } from 'vitest';
import fc from 'fast-check';
import { linearToSrgb, srgbToLinear } from '@kinema/core';

// IEC 61966-2-1 as written (for c ≥ 0), independent of the implementation's shape.
const refToLinear = (c: number): number => (c <= 0.04045 ? c / 12.92 : Math.pow((c + 0.055) / 1.055, 2.4));
const refFromLinear = (c: number): number => (c <= 0.0031308 ? 12.92 * c : 1.055 * Math.pow(c, 1 / 2.4) - 0.055);

const unit = fc.double({ min: 0, max: 1, noNaN: true });
const wide = fc.double({ min: -1e6, max: 1e6, noNaN: true });

describe('srgbToLinear / linearToSrgb', () => {
  test('fixed points and known values', () => {
    expect(srgbToLinear(0)).toBe(0);
    expect(srgbToLinear(1)).toBe(1);
    expect(linearToSrgb(0)).toBe(0);
    expect(linearToSrgb(1)).toBeCloseTo(1, 15);
    expect(srgbToLinear(0.5)).toBeCloseTo(0.21404114048223255, 15);
    expect(srgbToLinear(0.04045)).toBeCloseTo(0.04045 / 12.92, 15);
    expect(linearToSrgb(0.0031308)).toBeCloseTo(0.0031308 * 12.92, 15);
  });

  test('agree with the standard curve on 0..1', () => {
    fc.assert(
      fc.property(unit, (c) => {
        expect(Math.abs(srgbToLinear(c) - refToLinear(c))).toBeLessThanOrEqual(1e-15);
        expect(Math.abs(linearToSrgb(c) - refFromLinear(c))).toBeLessThanOrEqual(1e-15);
      }),
    );
  });

  test('are odd: f(-c) = -f(c)', () => {
    fc.assert(
      fc.property(wide, (c) => {
        // `===`, so a zero's sign is not asked about.
        expect(srgbToLinear(-c) === -srgbToLinear(c)).toBe(true);
        expect(linearToSrgb(-c) === -linearToSrgb(c)).toBe(true);
      }),
    );
  });

  test('are each the other inverse to rounding (relative 1e-12) on ±1e6', () => {
    fc.assert(
      fc.property(wide, (c) => {
        const tol = 1e-12 * Math.max(1, Math.abs(c));
        expect(Math.abs(linearToSrgb(srgbToLinear(c)) - c)).toBeLessThanOrEqual(tol);
        expect(Math.abs(srgbToLinear(linearToSrgb(c)) - c)).toBeLessThanOrEqual(tol);
      }),
    );
  });

  test('are increasing', () => {
    fc.assert(
      fc.property(wide, wide, (a, b) => {
        fc.pre(a < b);
        expect(srgbToLinear(a)).toBeLessThanOrEqual(srgbToLinear(b));
        expect(linearToSrgb(a)).toBeLessThanOrEqual(linearToSrgb(b));
      }),
    );
  });
});
