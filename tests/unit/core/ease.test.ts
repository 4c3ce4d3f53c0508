/**
 * Easing: the named easings (endpoints, symmetry, known values), CSS `steps()` for every jump
 * position, CSS `cubic-bezier()` against an independent bisection on the parametric curve
 * (including the CSS rules for extending the curve outside [0, 1]), and `ease` as a base remap.
 */
import { describe, expect, test } from 'vitest';
import fc from 'fast-check';
import {
  baseTranslate,
  baseWith,
  cubicBezierEasing,
  ease,
  easings,
  linear,
  numberInterp,
  sample,
  seq,
  steps,
  type EasingName,
  type StepPosition,
} from '@kinema/core';
import { close, expectApprox, expectRangeError } from './helpers.js';

const names = Object.keys(easings) as EasingName[];
const unit = fc.double({ min: 0, max: 1, noNaN: true });

describe('easings', () => {
  test('the set has every family in, out and inOut', () => {
    for (const fam of ['quad', 'cubic', 'quart', 'quint', 'sine', 'expo', 'circ', 'back', 'elastic', 'bounce']) {
      for (const v of ['In', 'Out', 'InOut']) expect(names).toContain(`${fam}${v}`);
    }
    expect(names).toContain('linear');
  });

  test.each(names)('%s maps 0 to 0 and 1 to 1', (name) => {
    const e = easings[name];
    expect(Math.abs(e(0))).toBeLessThanOrEqual(1e-12);
    expect(Math.abs(e(1) - 1)).toBeLessThanOrEqual(1e-12);
  });

  test.each(names.filter((n) => n.endsWith('InOut')))('%s is symmetric: e(1 - t) = 1 - e(t)', (name) => {
    const e = easings[name];
    // Only where 1 - t is exact: expo and elastic jump at 0 (Penner's e(0) = 0 special case), so
    // t = 5e-324 with 1 - t rounding to 1 would test the rounding, not the easing.
    const exact = unit.filter((t) => 1 - (1 - t) === t);
    fc.assert(fc.property(exact, (t) => Math.abs(e(1 - t) - (1 - e(t))) <= 1e-12));
    expect(Math.abs(e(0.5) - 0.5)).toBeLessThanOrEqual(1e-12);
  });

  test.each(names.filter((n) => n.endsWith('Out') && !n.endsWith('InOut')))('%s is the mirror of its In', (name) => {
    const out = easings[name];
    const inn = easings[name.replace(/Out$/, 'In') as EasingName];
    fc.assert(fc.property(unit, (t) => Math.abs(out(t) - (1 - inn(1 - t))) <= 1e-12));
  });

  describe('outside [0, 1]: the tangent at the nearer end (held where it is vertical)', () => {
    const finite = fc.double({ noNaN: true, noDefaultInfinity: true });
    // Snapshot of the formulas inside [0, 1], independent of the extension code.
    const slopes = (name: EasingName): [number, number] => {
      const e = easings[name];
      const h = 1e-7;
      return [(e(h) - e(0)) / h, (e(1) - e(1 - h)) / h];
    };
    test('inside [0, 1] every easing is bit for bit what it was before the extension', () => {
      // The formulas as they were: exact ends, else the in-form, its mirror, its two halves.
      const C1 = 1.70158, C3 = C1 + 1;
      const bounceOut = (t: number): number => {
        const n1 = 7.5625, d1 = 2.75;
        if (t < 1 / d1) return n1 * t * t;
        if (t < 2 / d1) return n1 * (t -= 1.5 / d1) * t + 0.75;
        if (t < 2.5 / d1) return n1 * (t -= 2.25 / d1) * t + 0.9375;
        return n1 * (t -= 2.625 / d1) * t + 0.984375;
      };
      const forms: Record<string, (t: number) => number> = {
        quad: (t) => t * t,
        cubic: (t) => t * t * t,
        quart: (t) => t * t * t * t,
        quint: (t) => t * t * t * t * t,
        sine: (t) => 1 - Math.cos((t * Math.PI) / 2),
        expo: (t) => (t === 0 ? 0 : 2 ** (10 * t - 10)),
        circ: (t) => 1 - Math.sqrt(1 - t * t),
        back: (t) => C3 * t * t * t - C1 * t * t,
        elastic: (t) => (t === 0 ? 0 : t === 1 ? 1 : -(2 ** (10 * t - 10)) * Math.sin((t * 10 - 10.75) * ((2 * Math.PI) / 3))),
        bounce: (t) => 1 - bounceOut(1 - t),
      };
      const pin = (f: (t: number) => number) => (t: number) => (t === 0 ? 0 : t === 1 ? 1 : f(t));
      const old: Record<string, (t: number) => number> = { linear: (t) => t };
      for (const [fam, f] of Object.entries(forms)) {
        old[`${fam}In`] = pin(f);
        old[`${fam}Out`] = pin((t) => 1 - f(1 - t));
        old[`${fam}InOut`] = pin((t) => (t < 0.5 ? f(2 * t) / 2 : 1 - f(2 - 2 * t) / 2));
      }
      expect(Object.keys(old).sort()).toEqual([...names].sort());
      fc.assert(fc.property(fc.constantFrom(...names), unit, (name, t) => Object.is(easings[name](t), old[name]!(t))), { numRuns: 5000 });
    });
    test.each(names)('%s is finite for every finite input', (name) => {
      const e = easings[name];
      fc.assert(fc.property(finite, (t) => Number.isFinite(e(t))), { numRuns: 300 });
      for (const t of [-Number.MAX_VALUE, -1e300, -1, 2, 1e300, Number.MAX_VALUE]) expect(Number.isFinite(e(t)), `${name}(${t})`).toBe(true);
    });
    test.each(names)('%s is continuous at 0 and 1, and a straight line beyond', (name) => {
      const e = easings[name];
      for (const d of [1e-12, 1e-9]) {
        expect(Math.abs(e(-d) - e(0)), `${name}(-${d})`).toBeLessThanOrEqual(10 * d);
        expect(Math.abs(e(1 + d) - e(1)), `${name}(1 + ${d})`).toBeLessThanOrEqual(10 * d);
      }
      const out = fc.double({ min: 1e-3, max: 1e3, noNaN: true });
      fc.assert(
        fc.property(out, out, (a, b) => close(e(-a) * b, e(-b) * a, 1e-9) && close((e(1 + a) - 1) * b, (e(1 + b) - 1) * a, 1e-9)),
        { numRuns: 100 },
      );
    });
    const smoothEnds: readonly EasingName[] = names.filter((n) => !/^(circ|expo|elastic)/.test(n));
    test.each(smoothEnds)('%s keeps its slope across 0 and 1 (C1 there)', (name) => {
      const e = easings[name];
      const [s0, s1] = slopes(name);
      expect(Math.abs(e(-1) - -s0), `${name} below 0`).toBeLessThanOrEqual(1e-5 * Math.max(1, Math.abs(s0)));
      expect(Math.abs(e(2) - (1 + s1)), `${name} above 1`).toBeLessThanOrEqual(1e-5 * Math.max(1, Math.abs(s1)));
    });
    test('expo and elastic continue with the slope of their formula (their ends are pinned to 0 and 1)', () => {
      const ln = 10 * Math.LN2;
      expectApprox(easings.expoIn(-1), -ln * 2 ** -10);
      expectApprox(easings.expoIn(2), 1 + ln);
      expectApprox(easings.expoOut(-1), -ln);
      expectApprox(easings.expoOut(2), 1 + ln * 2 ** -10);
      expectApprox(easings.elasticIn(2), 1 + ln);
      expectApprox(easings.elasticOut(-1), -ln);
      // Slope of -2^(10t-10) sin((10t - 10.75) 2π/3) at 0, by a finite difference of the formula.
      const f = (t: number) => -(2 ** (10 * t - 10)) * Math.sin((t * 10 - 10.75) * ((2 * Math.PI) / 3));
      const h = 1e-7;
      expect(Math.abs(easings.elasticIn(-1) + (f(h) - f(0)) / h)).toBeLessThan(1e-6);
    });
    test("circ holds its end where its tangent is vertical (the issue's base gives finite values)", () => {
      expect(easings.circIn(1.5)).toBe(1);
      expect(easings.circIn(-0.5)).toBe(0);
      expect(easings.circOut(-0.5)).toBe(0);
      expect(easings.circOut(1.5)).toBe(1);
      expect(easings.circInOut(-0.5)).toBe(0);
      expect(easings.circInOut(1.5)).toBe(1);
      const x = linear(numberInterp, 0, 10);
      const b = baseTranslate(baseWith(4), 0.5);
      for (const e of [easings.circIn, easings.circOut, easings.circInOut]) {
        const got = sample(ease(x, e), b);
        expect(got.every(Number.isFinite), got.join()).toBe(true);
        expect(got.slice(2)).toEqual([10, 10, 10]);
      }
      expect(sample(ease(x, easings.circIn), b).map((v) => Math.round(v * 100) / 100)).toEqual([1.34, 3.39, 10, 10, 10]);
    });
    test('the examples of the docs', () => {
      expect(easings.quadIn(2)).toBe(3);
      expect(easings.quadIn(-1)).toBe(0);
      expect(easings.circIn(1.5)).toBe(1);
      expect([-0.5, 1.5].map(steps(2))).toEqual([-0.5, 1.5]);
      expect(cubicBezierEasing(0, 1.5, 1, 1.5)(2)).toBe(1);
      expect(cubicBezierEasing(0, 0, 0, 0)(-1)).toBe(-1);
    });
  });

  test('known values (Penner / easings.net formulas)', () => {
    const c1 = 1.70158;
    const c3 = c1 + 1;
    const cases: readonly (readonly [EasingName, number, number])[] = [
      ['linear', 0.3, 0.3],
      ['quadIn', 0.5, 0.25],
      ['quadOut', 0.5, 0.75],
      ['quadInOut', 0.25, 0.125],
      ['cubicIn', 0.5, 0.125],
      ['cubicOut', 0.5, 0.875],
      ['cubicInOut', 0.25, 0.0625],
      ['quartIn', 0.5, 0.0625],
      ['quintIn', 0.5, 0.03125],
      ['quintOut', 0.5, 0.96875],
      ['sineIn', 0.5, 1 - Math.cos(Math.PI / 4)],
      ['sineInOut', 0.25, -(Math.cos(Math.PI * 0.25) - 1) / 2],
      ['expoIn', 0.5, 2 ** -5],
      ['expoOut', 0.5, 1 - 2 ** -5],
      ['circIn', 0.5, 1 - Math.sqrt(0.75)],
      ['backIn', 0.5, c3 * 0.125 - c1 * 0.25],
      ['backOut', 0.5, 1 + c3 * (-0.5) ** 3 + c1 * 0.25],
      ['elasticOut', 0.5, 2 ** -5 * Math.sin((5 - 0.75) * ((2 * Math.PI) / 3)) + 1],
      ['elasticIn', 0.25, -(2 ** (2.5 - 10)) * Math.sin((2.5 - 10.75) * ((2 * Math.PI) / 3))],
      ['bounceOut', 0.5, 0.765625],
      ['bounceOut', 0.2, 7.5625 * 0.04],
      ['bounceOut', 0.9, 7.5625 * (0.9 - 2.25 / 2.75) ** 2 + 0.9375],
      ['bounceIn', 0.5, 1 - 0.765625],
    ];
    for (const [name, t, v] of cases) expect(Math.abs(easings[name](t) - v), `${name}(${t})`).toBeLessThanOrEqual(1e-12);
  });
});

describe('steps (CSS steps())', () => {
  const ts = [0, 0.1, 0.24, 0.25, 0.3, 0.5, 0.74, 0.75, 0.99, 1];
  const table: Record<StepPosition, readonly number[]> = {
    'jump-end': [0, 0, 0, 0.25, 0.25, 0.5, 0.5, 0.75, 0.75, 1],
    end: [0, 0, 0, 0.25, 0.25, 0.5, 0.5, 0.75, 0.75, 1],
    'jump-start': [0.25, 0.25, 0.25, 0.5, 0.5, 0.75, 0.75, 1, 1, 1],
    start: [0.25, 0.25, 0.25, 0.5, 0.5, 0.75, 0.75, 1, 1, 1],
    'jump-none': [0, 0, 0, 1 / 3, 1 / 3, 2 / 3, 2 / 3, 1, 1, 1],
    'jump-both': [0.2, 0.2, 0.2, 0.4, 0.4, 0.6, 0.6, 0.8, 0.8, 1],
  };
  test.each(Object.keys(table) as StepPosition[])('steps(4, %s)', (pos) => {
    expect(ts.map(steps(4, pos))).toEqual(table[pos]);
  });
  test('the default is jump-end; other counts', () => {
    expect([0, 0.3, 0.6, 1].map(steps(2))).toEqual([0, 0, 0.5, 1]);
    expect([0, 0.5, 0.99, 1].map(steps(1))).toEqual([0, 0, 0, 1]);
    expect([0, 0.49, 0.5, 1].map(steps(1, 'jump-start'))).toEqual([1, 1, 1, 1]);
    expect([0, 0.49, 0.5, 1].map(steps(1, 'jump-both'))).toEqual([0.5, 0.5, 0.5, 1]);
    expect([0, 0.49, 0.5, 1].map(steps(2, 'jump-none'))).toEqual([0, 0, 1, 1]);
  });
  test('outside [0, 1]: the step algorithm with the before flag unset (the staircase goes on)', () => {
    expect([-1, -0.5, -0.25, -0.1, 1.1, 1.25, 1.5, 2].map(steps(4))).toEqual([-1, -0.5, -0.25, -0.25, 1, 1.25, 1.5, 2]);
    expect([-0.5, -0.25, -0.1, 1.1, 1.5].map(steps(4, 'jump-start'))).toEqual([-0.25, 0, 0, 1.25, 1.75]);
    expect([-0.5, -0.1, 1.1, 1.5].map(steps(4, 'jump-both'))).toEqual([-0.2, 0, 1, 1.4]);
    expect([-0.5, -0.1, 1.1, 1.5].map(steps(4, 'jump-none'))).toEqual([-2 / 3, -1 / 3, 4 / 3, 2]);
    expect(steps(3)(Number.MAX_VALUE)).toBe(Number.MAX_VALUE);
    expect(steps(3)(-Number.MAX_VALUE)).toBe(-Number.MAX_VALUE);
  });
  test('bad arguments throw a RangeError naming steps and the value', () => {
    expectRangeError(() => steps(0), 'steps', '0');
    expectRangeError(() => steps(2.5), 'steps', '2.5');
    expectRangeError(() => steps(1, 'jump-none'), 'steps', '1');
    expectRangeError(() => steps(3, 'middle' as StepPosition), 'steps', 'middle');
  });
});

describe('cubicBezierEasing (CSS cubic-bezier())', () => {
  /** Independent reference: Bernstein form, x(s) bisected 200 times on [0, 1], then y(s). */
  function reference(x1: number, y1: number, x2: number, y2: number, x: number): number {
    const bern = (p1: number, p2: number, s: number) => 3 * (1 - s) ** 2 * s * p1 + 3 * (1 - s) * s * s * p2 + s ** 3;
    let lo = 0;
    let hi = 1;
    for (let i = 0; i < 200; i++) {
      const mid = (lo + hi) / 2;
      if (bern(x1, x2, mid) < x) lo = mid;
      else hi = mid;
    }
    return bern(y1, y2, (lo + hi) / 2);
  }
  const curves: Record<string, readonly [number, number, number, number]> = {
    ease: [0.25, 0.1, 0.25, 1],
    'ease-in': [0.42, 0, 1, 1],
    'ease-out': [0, 0, 0.58, 1],
    'ease-in-out': [0.42, 0, 0.58, 1],
    linear: [0, 0, 1, 1],
    'back (y outside [0, 1])': [0.68, -0.55, 0.265, 1.55],
    'x1 = x2 = 1': [1, 0, 1, 1],
  };
  test.each(Object.keys(curves))('%s within 1e-6 of the reference on [0, 1]', (name) => {
    const [x1, y1, x2, y2] = curves[name]!;
    const e = cubicBezierEasing(x1, y1, x2, y2);
    expect(e(0)).toBe(0);
    expect(e(1)).toBe(1);
    for (let i = 0; i <= 1000; i++) {
      const t = i / 1000;
      expect(Math.abs(e(t) - reference(x1, y1, x2, y2, t)), `${name} at ${t}`).toBeLessThanOrEqual(1e-6);
    }
    fc.assert(fc.property(unit, (t) => Math.abs(e(t) - reference(x1, y1, x2, y2, t)) <= 1e-6), { numRuns: 200 });
  });
  /**
   * Exact reference for curves on a grid (x1, x2 multiples of 2^-10, x a multiple of 2^-30): x(s)
   * compared with x in integers (BigInt) while s = k / 2^60 is bisected, so the root is known to
   * 2^-60 even where x(s) is flat, which no floating-point bisection achieves; then y(s).
   */
  function exactReference(X1: number, y1: number, X2: number, y2: number, M: number): number {
    const D = 1n << 60n;
    const x1 = BigInt(X1), x2 = BigInt(X2), m = BigInt(M);
    const target = m << (180n + 10n - 30n);
    const xOf = (S: bigint) => 3n * (D - S) ** 2n * S * x1 + 3n * (D - S) * S * S * x2 + S ** 3n * 1024n;
    let lo = 0n, hi = D;
    while (hi - lo > 1n) {
      const mid = (lo + hi) >> 1n;
      if (xOf(mid) < target) lo = mid;
      else hi = mid;
    }
    const s = Number(lo) / 2 ** 60;
    return 3 * (1 - s) ** 2 * s * y1 + 3 * (1 - s) * s * s * y2 + s ** 3;
  }
  const grid = fc.integer({ min: 0, max: 1024 });
  const yGrid = fc.integer({ min: -2048, max: 3072 }).map((k) => k / 1024);
  test('within 1e-9 of the exact root on any curve, flat ones included (x1 = 0, x1 = 1 and x2 = 0, …)', () => {
    const flat = fc.constantFrom([0, 0], [1024, 0], [0, 1024], [1024, 1024], [0, 512], [1024, 512]);
    fc.assert(
      fc.property(fc.oneof(fc.tuple(grid, grid), flat), yGrid, yGrid, fc.integer({ min: 1, max: 2 ** 30 - 1 }), ([X1, X2], y1, y2, M) => {
        const got = cubicBezierEasing(X1 / 1024, y1, X2 / 1024, y2)(M / 2 ** 30);
        const want = exactReference(X1, y1, X2, y2, M);
        return Math.abs(got - want) <= 1e-9;
      }),
      { numRuns: 2000 },
    );
    // The middle of the flattest curve is exact; the start of x1 = x2 = 0 follows the cube root.
    expect(cubicBezierEasing(1, 0, 0, 1)(0.5)).toBe(0.5);
    expect(Math.abs(cubicBezierEasing(0, 2, 0, -1)(2 ** -30) - exactReference(0, 2, 0, -1, 1))).toBeLessThan(1e-12);
  });
  test('ease(0.5) is about 0.8024 (CSS ease)', () => {
    expect(Math.abs(cubicBezierEasing(0.25, 0.1, 0.25, 1)(0.5) - 0.8024033877399112)).toBeLessThan(1e-6);
  });
  test("outside [0, 1] the curve continues along Blink's end gradients (cubic_bezier.cc InitGradients)", () => {
    // t < 0: y1/x1 if x1 > 0; else y2/x2 if y1 = 0 and x2 > 0; else 1 if y1 = y2 = 0; else 0.
    expectApprox(cubicBezierEasing(0.25, 0.1, 0.25, 1)(-0.5), (0.1 / 0.25) * -0.5);
    expectApprox(cubicBezierEasing(0, 0, 0.58, 1)(-0.5), (1 / 0.58) * -0.5);
    expect(cubicBezierEasing(0, 0.5, 0, 1)(-0.5)).toBe(0);
    // P1 shares only the x of P0: the tangent is vertical, held flat (not through P2 as css-easing-1's text says).
    expect(cubicBezierEasing(0, 1.5, 1, 1.5)(-0.5)).toBe(0);
    expect(cubicBezierEasing(0, -0.5, 1, -0.5)(-0.5)).toBe(0);
    // Linear-equivalent curves continue with slope 1.
    expect(cubicBezierEasing(0, 0, 0, 0)(-0.5)).toBe(-0.5);
    expect(cubicBezierEasing(0, 0, 0, 0)(1.5)).toBe(1.5);
    expect(cubicBezierEasing(1, 1, 1, 1)(-0.5)).toBe(-0.5);
    expect(cubicBezierEasing(1, 1, 1, 1)(1.5)).toBe(1.5);
    expect(cubicBezierEasing(0, 0, 1, 1)(-2)).toBe(-2);
    // t > 1: (y2-1)/(x2-1) if x2 < 1; else (y1-1)/(x1-1) if y2 = 1 and x1 < 1; else 1 if y1 = y2 = 1; else 0.
    expectApprox(cubicBezierEasing(0.25, 0.1, 0.25, 1)(1.5), 1);
    expectApprox(cubicBezierEasing(0.42, 0, 1, 1)(1.5), 1 + (1 / 0.58) * 0.5);
    expectApprox(cubicBezierEasing(0.68, -0.55, 0.265, 1.55)(2), 1 + ((1 - 1.55) / (1 - 0.265)) * 1);
    expect(cubicBezierEasing(1, 0, 1, 0.5)(1.5)).toBe(1);
    expect(cubicBezierEasing(0, 1.5, 1, 1.5)(1.5)).toBe(1);
    expect(cubicBezierEasing(0.5, 1, 0.5, 0)(1.5)).toBe(1 + 2 * 0.5);
    expect(cubicBezierEasing(0, -0.5, 1, -0.5)(1.5)).toBe(1);
  });
  test('the extension is the gradient rule for every curve, and continuous at 0 and 1', () => {
    const gradients = (x1: number, y1: number, x2: number, y2: number): [number, number] => [
      x1 > 0 ? y1 / x1 : y1 === 0 && x2 > 0 ? y2 / x2 : y1 === 0 && y2 === 0 ? 1 : 0,
      x2 < 1 ? (y2 - 1) / (x2 - 1) : y2 === 1 && x1 < 1 ? (y1 - 1) / (x1 - 1) : y2 === 1 && y1 === 1 ? 1 : 0,
    ];
    const cx = fc.oneof(fc.constantFrom(0, 1, 0.5), unit);
    const cy = fc.oneof(fc.constantFrom(0, 1, 1.5, -0.5), fc.double({ min: -3, max: 3, noNaN: true }));
    const out = fc.double({ min: 1e-6, max: 1e6, noNaN: true });
    fc.assert(
      fc.property(cx, cy, cx, cy, out, (x1, y1, x2, y2, d) => {
        const e = cubicBezierEasing(x1, y1, x2, y2);
        const [g0, g1] = gradients(x1, y1, x2, y2);
        return close(e(-d), g0 === 0 ? 0 : g0 * -d) && close(e(1 + d), g1 === 0 ? 1 : 1 + g1 * d) && e(0) === 0 && e(1) === 1;
      }),
      { numRuns: 500 },
    );
  });
  test('huge finite control points give finite values, never NaN (Bernstein form; extensions saturate)', () => {
    const ts = [-1e308, -2, -0.5, 0, 1e-9, 0.25, 0.5, 0.75, 1 - 1e-9, 1, 1.5, 1e308];
    for (const [y1, y2] of [[1e308, -1e308], [Number.MAX_VALUE, Number.MAX_VALUE], [-Number.MAX_VALUE, Number.MAX_VALUE], [1e308, 1]]) {
      for (const [x1, x2] of [[0.5, 0.5], [5e-324, 1 - 2 ** -53], [0, 1], [1, 0]]) {
        const e = cubicBezierEasing(x1!, y1!, x2!, y2!);
        for (const t of ts) expect(Number.isFinite(e(t)), `cubicBezierEasing(${x1}, ${y1}, ${x2}, ${y2})(${t}) = ${e(t)}`).toBe(true);
      }
    }
    // The curve: y(1/2) = 3/8 (y1 + y2) + 1/8 = 1/8, x(1/2) = 1/2.
    expectApprox(cubicBezierEasing(0.5, 1e308, 0.5, -1e308)(0.5), 0.125);
    expect(cubicBezierEasing(1e-300, 1e308, 0.5, 1)(-1)).toBe(-Number.MAX_VALUE);
  });
  test('NaN input throws a RangeError naming the curve (never a made-up number)', () => {
    expectRangeError(() => cubicBezierEasing(0.25, 0.1, 0.25, 1)(NaN), 'cubicBezierEasing(0.25, 0.1, 0.25, 1)', 'NaN');
    expectRangeError(() => steps(3)(NaN), 'steps(3, jump-end)', 'NaN');
    expectRangeError(() => easings.linear(NaN), 'easings.linear', 'NaN');
    for (const name of names) expectRangeError(() => easings[name](NaN), `easings.${name}`, 'NaN');
  });
  test('x1 or x2 outside [0, 1], or non-finite, throws a RangeError naming it', () => {
    expectRangeError(() => cubicBezierEasing(-0.1, 0, 1, 1), 'cubicBezierEasing', '-0.1');
    expectRangeError(() => cubicBezierEasing(0, 0, 1.5, 1), 'cubicBezierEasing', '1.5');
    expectRangeError(() => cubicBezierEasing(0, NaN, 1, 1), 'cubicBezierEasing', 'NaN');
    expect(() => cubicBezierEasing(0, -5, 1, 7)).not.toThrow();
  });
});

describe('ease(x, e) remaps the base', () => {
  const x = linear(numberInterp, 0, 1);
  test('pointwise streams', () => {
    expect(sample(ease(x, easings.quadIn), baseWith(2))).toEqual([0, 0.25, 1]);
    expect(sample(ease(linear(numberInterp, 10, 20), easings.cubicOut), baseWith(2))).toEqual([10, 18.75, 20]);
    expect(sample(ease(x, (t) => t), baseWith(7))).toEqual(sample(x, baseWith(7)));
    expect(sample(ease(x, steps(2)), baseTranslate(baseWith(4), 0))).toEqual([0, 0, 0.5, 0.5, 1]);
  });
  test('a whole sequence: the eased base is riffled', () => {
    const s = seq(linear(numberInterp, 0, 10), linear(numberInterp, 100, 200));
    const b = baseWith(4);
    expect(sample(ease(s, easings.quadIn), b)).toEqual(sample(s, b.map(easings.quadIn)));
    expect(sample(ease(s, easings.quadIn), b)).toEqual([0, 2.5, 10, 100 + 100 * 0.0625, 100 + 100 * 0.5625]);
  });
  test('a non-function easing throws a TypeError naming ease', () => {
    expect(() => ease(x, 2 as unknown as (t: number) => number)).toThrow(/ease/);
  });
});
