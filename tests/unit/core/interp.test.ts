/**
 * Dictionaries, semantics.md section 4: the Double formula, Integer and Word8 rounding (Haskell
 * `round`, half to even), Color4, the vector and builder dictionaries, and OKLab (Ottosson's
 * formulas, written out again here as an independent reference).
 */
import { describe, expect, test } from 'vitest';
import fc from 'fast-check';
import {
  arrayInterp,
  baseWith,
  bezier,
  byteInterp,
  bytePaperInterp,
  color4Interp,
  integerInterp,
  interpF,
  lerp,
  linear,
  mapInterp,
  numberInterp,
  oklabInterp,
  oklabToSrgb,
  roundHalfEven,
  sample,
  smoothInterp,
  srgbToOklab,
  structInterp,
  tupleInterp,
  vec2Interp,
  vec3Interp,
  vec4Interp,
  type Rgba,
} from '@kinema/core';
import { close, expectValues } from './helpers.js';

describe('Double (section 4.2)', () => {
  test('the paper REPL values', () => {
    expect(numberInterp.interp(0, 0, 5)).toBe(0);
    expect(numberInterp.interp(0.5, 0, 5)).toBe(2.5);
    expect(numberInterp.interp(1, 0, 5)).toBe(5);
  });

  test('interpF reorders the arguments', () => {
    expect(interpF(numberInterp, 0, 10)(0.25)).toBe(2.5);
    expect(interpF(integerInterp, 0, 5)(0.5)).toBe(2);
  });

  test('the paper formula x + (y - x) * t: interp(1, 1e20, 1) is 0 for integerInterp', () => {
    // 1e20 + (1 - 1e20) is 0 in doubles; (1 - t) * x + t * y would give 1.
    expect(1e20 + (1 - 1e20) * 1).toBe(0);
    expect(integerInterp.interp(1, 1e20, 1)).toBe(0);
  });

  test('integerInterp rounds the paper formula, not the two-sided form (the 5/6 tie)', () => {
    // Two-sided: 2 - 9 * (1/6) = 0.5000000000000004 rounds to 1; paper: -7 + 9 * (5/6) = 0.5 rounds to 0.
    expect(-7 + 9 * (5 / 6)).toBe(0.5);
    expect(integerInterp.interp(5 / 6, -7, 2)).toBe(0);
  });

  test('numberInterp (decision 10): exact at both ends, constant on equal endpoints, close to the paper formula', () => {
    expect(numberInterp.interp(1, 1e20, 1)).toBe(1);
    expect(numberInterp.interp(0, 1e20, 1)).toBe(1e20);
    expect(numberInterp.interp(0.3, 0.1, 0.1)).toBe(0.1);
    expect(numberInterp.interp(1e6, -3.7, -3.7)).toBe(-3.7);
    fc.assert(
      fc.property(
        fc.double({ min: -1e6, max: 1e6, noNaN: true }),
        fc.double({ min: -1e6, max: 1e6, noNaN: true }),
        fc.double({ min: -2, max: 3, noNaN: true }),
        (a, b, t) => {
          // === rather than Object.is: 0 and -0 are the same endpoint.
          expect(numberInterp.interp(0, a, b) === a).toBe(true);
          expect(numberInterp.interp(1, a, b) === b).toBe(true);
          const paper = a + (b - a) * t;
          // 1e-12 * max(|a|, |b|), scaled by |t| where extrapolating (the error grows with t).
          const tol = 1e-12 * Math.max(Math.abs(a), Math.abs(b)) * Math.max(1, Math.abs(t), Math.abs(1 - t));
          expect(Math.abs(numberInterp.interp(t, a, b) - paper)).toBeLessThanOrEqual(tol);
        },
      ),
    );
  });

  test('lerp is the dictionary function', () => {
    expect(lerp(0.25, 0, 8)).toBe(2);
    expect(numberInterp.interp(0.7, 3, 9)).toBe(lerp(0.7, 3, 9));
  });

  test('smoothInterp is the paper newtype Smooth example', () => {
    expect(smoothInterp.interp(0.25, 0, 1)).toBe(0.15625);
    expect(smoothInterp.interp(0.5, 0, 10)).toBe(5);
    expect(smoothInterp.interp(0, 3, 7)).toBe(3);
    expect(smoothInterp.interp(1, 3, 7)).toBe(7);
  });
});

describe('Integer (section 4.3)', () => {
  test('roundHalfEven is Haskell round', () => {
    expect([0.5, 1.5, 2.5, -2.5, -0.5, -1.5, 3.5, 2.4999, 2.5001, -3.5].map((v) => roundHalfEven(v) + 0)).toEqual([
      0, 2, 2, -2, 0, -2, 4, 2, 3, -4,
    ]);
    expect(roundHalfEven(7)).toBe(7);
    expect(roundHalfEven(-7)).toBe(-7);
  });

  test('the four linear vectors (Math.round would differ)', () => {
    expect(sample(linear(integerInterp, 0, 5), baseWith(10))).toEqual([0, 0, 1, 2, 2, 2, 3, 4, 4, 4, 5]);
    expect(sample(linear(integerInterp, 1, 2), baseWith(2))).toEqual([1, 2, 2]);
    expect(sample(linear(integerInterp, 0, 3), baseWith(4))).toEqual([0, 1, 2, 2, 3]);
    expect(sample(linear(integerInterp, -5, 5), baseWith(4))).toEqual([-5, -2, 0, 2, 5]);
  });

  test('rounds once, on x + (y - x) * t, not x + round((y - x) * t)', () => {
    // x odd with a tie in the difference: 1 + round(0.5) = 1, round(1.5) = 2.
    expect(integerInterp.interp(0.5, 1, 2)).toBe(2);
    expect(integerInterp.interp(0.5, 3, 4)).toBe(4);
    expect(integerInterp.interp(0.5, 3, 6)).toBe(4); // 4.5 -> 4
  });

  test('Simple: 10 * (i / 10) is exactly i for i = 0..10', () => {
    for (let i = 0; i <= 10; i++) expect(10 * (i / 10)).toBe(i);
    expect(sample(linear(integerInterp, 0, 10), baseWith(10))).toEqual([0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10]);
  });
});

describe('Word8 (section 4.4, decisions 6 and 7)', () => {
  // [t, x, y, paper, fixed]
  const rows: readonly (readonly [number, number, number, number, number])[] = [
    [0.5, 0, 255, 128, 128],
    [0.25, 0, 255, 191, 64],
    [0, 10, 20, 20, 10],
    [1, 10, 20, 10, 20],
    [0.3, 100, 200, 170, 130],
    [0.5, 0, 253, 126, 126],
    [0.5, 0, 1, 0, 0],
    [1.5, 0, 255, 128, 126],
    [-0.5, 0, 255, 126, 128],
  ];
  test.each(rows)('interp(%d, %d, %d): paper %d, fixed %d', (t, x, y, paper, fixed) => {
    expect(bytePaperInterp.interp(t, x, y)).toBe(paper);
    expect(byteInterp.interp(t, x, y)).toBe(fixed);
  });

  test('each dictionary rounds its own expression (ties sensitive to the last bit, decision 6)', () => {
    // fixed: 1 * 0.9 + 56 * 0.1 = 6.500000000000001 rounds to 7; 1 + 55 * 0.1 = 6.5 would give 6.
    expect(1 * (1 - 0.1) + 56 * 0.1).toBe(6.500000000000001);
    expect(byteInterp.interp(0.1, 1, 56)).toBe(7);
    expect(byteInterp.interp(0.1, 2, 87)).toBe(11);
    // paper: 2 * 0.1 + 47 * 0.9 = 42.50000000000001 rounds to 43; 47 + (2 - 47) * 0.1 = 42.5 would give 42.
    expect(2 * 0.1 + 47 * (1 - 0.1)).toBe(42.50000000000001);
    expect(bytePaperInterp.interp(0.1, 2, 47)).toBe(43);
    expect(bytePaperInterp.interp(0.1, 3, 158)).toBe(143);
  });

  test('extrapolation wraps modulo 256 into 0..255', () => {
    expect(byteInterp.interp(2, 0, 255)).toBe(510 % 256);
    expect(byteInterp.interp(-1, 0, 255)).toBe(256 - 255);
    expect(byteInterp.interp(-1, 255, 0)).toBe(510 % 256);
    expect(bytePaperInterp.interp(2, 0, 255)).toBe(256 - 255);
  });
});

describe('Color4 and vectors (sections 4.5, 4.6)', () => {
  test('color4Interp is componentwise with the inner dictionary', () => {
    expect(color4Interp(byteInterp).interp(0.5, [255, 0, 0, 255], [0, 0, 255, 255])).toEqual([128, 0, 128, 255]);
    expect(color4Interp(byteInterp).interp(0.25, [0, 10, 100, 0], [255, 20, 200, 255])).toEqual([64, 12, 125, 64]);
    expect(color4Interp(bytePaperInterp).interp(0.25, [0, 10, 100, 0], [255, 20, 200, 255])).toEqual([191, 18, 175, 191]);
    expect(color4Interp(numberInterp).interp(0.5, [0, 0.2, 1, 1], [1, 0.4, 0, 0.5])).toEqual([0.5, 0.30000000000000004, 0.5, 0.75]);
    expect(color4Interp(integerInterp).interp(0.5, [0, 1, 2, 3], [1, 2, 3, 4])).toEqual([0, 2, 2, 4]);
  });

  test('vec dictionaries are componentwise', () => {
    expect(vec2Interp.interp(0.25, [0, 4], [4, 8])).toEqual([1, 5]);
    expect(vec3Interp.interp(0.5, [0, 0, 0], [2, 4, 6])).toEqual([1, 2, 3]);
    expect(vec4Interp.interp(0.75, [0, 0, 0, 4], [4, 8, -4, 0])).toEqual([3, 6, -3, 1]);
  });

  test('interpInto writes in place, also when out is an input', () => {
    const a: [number, number, number] = [0, 0, 0];
    const b: [number, number, number] = [2, 4, 6];
    const into = vec3Interp.interpInto;
    expect(into).toBeTypeOf('function');
    if (!into) return;
    const out: [number, number, number] = [9, 9, 9];
    expect(into(out, 0.5, a, b)).toBe(out);
    expect(out).toEqual([1, 2, 3]);
    expect(into(a, 0.5, a, b)).toBe(a);
    expect(a).toEqual([1, 2, 3]);
    expect(into(b, 0.5, a, b)).toBe(b);
    expect(b).toEqual([1.5, 3, 4.5]);
  });

  test('tupleInterp, structInterp, arrayInterp, mapInterp', () => {
    expect(tupleInterp(numberInterp, vec2Interp).interp(0.5, [0, [0, 0]], [2, [2, 4]])).toEqual([1, [1, 2]]);
    expect(tupleInterp(integerInterp, byteInterp).interp(0.5, [0, 0], [5, 255])).toEqual([2, 128]);
    const S = structInterp({ pos: vec3Interp, alpha: numberInterp });
    expect(S.interp(0.5, { pos: [0, 0, 0], alpha: 0 }, { pos: [2, 2, 2], alpha: 1 })).toEqual({ pos: [1, 1, 1], alpha: 0.5 });
    expect(arrayInterp(numberInterp).interp(0.5, [0, 10, 20], [2, 12, 22])).toEqual([1, 11, 21]);
    expect(arrayInterp(numberInterp).interp(0.5, [], [])).toEqual([]);
    expect(() => arrayInterp(numberInterp).interp(0.5, [1, 2], [1])).toThrow(/arrayInterp.*2.*1/);
    const deg = mapInterp(numberInterp, (d: { deg: number }) => d.deg, (v) => ({ deg: v }));
    expect(deg.interp(0.5, { deg: 0 }, { deg: 90 })).toEqual({ deg: 45 });
    expect(() => mapInterp(numberInterp, 3 as unknown as (x: number) => number, (v: number) => v)).toThrow(TypeError);
  });

  test('the Texture stripe: bezier of Color4 Word8 on baseWith(32), per-level rounding (section 11.7)', () => {
    const C = color4Interp(byteInterp);
    const red = [255, 0, 0, 255] as const;
    const yellow = [255, 255, 0, 255] as const;
    const green = [0, 255, 0, 255] as const;
    const blue = [0, 0, 255, 255] as const;
    const stripe = sample(bezier(C, red, yellow, green, blue), baseWith(32));
    expect(stripe).toHaveLength(33);
    expect(stripe[0]).toEqual([255, 0, 0, 255]);
    expect(stripe[1]).toEqual([254, 23, 0, 255]);
    expect(stripe[32]).toEqual([0, 0, 255, 255]);
    expect(stripe[8]?.[1]).toBe(144); // rounded once would be 143
    const paper = sample(bezier(color4Interp(bytePaperInterp), red, yellow, green, blue), baseWith(32));
    expect(paper).toEqual(stripe.slice().reverse());
  });
});

// ---------------------------------------------------------------------------------------------
// OKLab reference, straight from Björn Ottosson's post "A perceptual color space for image
// processing" (2020): sRGB transfer function, M1 to LMS, cube root, M2.
// The transfer functions are CSS Color 4's sample code (lin_sRGB / gam_sRGB): odd-symmetric, so
// negative values mirror the curve. That matters: an OKLab mix of two in-gamut colours can leave
// the gamut (e.g. [0, 0.2585, 0, 0] -> [0, 0, 1, 0] at t = 0.0565 has linear red just below
// -0.0031308), and a reference that is linear below zero (three.js-style) then differs from the
// mirrored curve by the sRGB curve's jump at the knee (12.92 * 0.0031308 - (1.055 * 0.0031308 **
// (1 / 2.4) - 0.055) = 2.85e-8) plus a term growing with the square of the distance past it.
function refToLinear(c: number): number {
  const a = Math.abs(c);
  return a <= 0.04045 ? c / 12.92 : Math.sign(c) * ((a + 0.055) / 1.055) ** 2.4;
}
function refFromLinear(c: number): number {
  const a = Math.abs(c);
  return a > 0.0031308 ? Math.sign(c) * (1.055 * a ** (1 / 2.4) - 0.055) : 12.92 * c;
}
function refLinearSrgbToOklab(r: number, g: number, b: number): [number, number, number] {
  const l = 0.4122214708 * r + 0.5363325363 * g + 0.0514459929 * b;
  const m = 0.2119034982 * r + 0.6806995451 * g + 0.1073969566 * b;
  const s = 0.0883024619 * r + 0.2817188376 * g + 0.6299787005 * b;
  const l_ = Math.cbrt(l);
  const m_ = Math.cbrt(m);
  const s_ = Math.cbrt(s);
  return [
    0.2104542553 * l_ + 0.793617785 * m_ - 0.0040720468 * s_,
    1.9779984951 * l_ - 2.428592205 * m_ + 0.4505937099 * s_,
    0.0259040371 * l_ + 0.7827717662 * m_ - 0.808675766 * s_,
  ];
}
/** Ottosson's published inverse matrices (rounded to about 1e-8: good to 1e-5 after a mix). */
function refOklabToLinearSrgbPublished(L: number, a: number, b: number): [number, number, number] {
  const l_ = L + 0.3963377774 * a + 0.2158037573 * b;
  const m_ = L - 0.1055613458 * a - 0.0638541728 * b;
  const s_ = L - 0.0894841775 * a - 1.291485548 * b;
  const l = l_ * l_ * l_;
  const m = m_ * m_ * m_;
  const s = s_ * s_ * s_;
  return [
    4.0767416621 * l - 3.3077115913 * m + 0.2309699292 * s,
    -1.2684380046 * l + 2.6097574011 * m - 0.3413193965 * s,
    -0.0041960863 * l - 0.7034186147 * m + 1.707614701 * s,
  ];
}
type M3 = readonly (readonly [number, number, number])[];
const M1: M3 = [
  [0.4122214708, 0.5363325363, 0.0514459929],
  [0.2119034982, 0.6806995451, 0.1073969566],
  [0.0883024619, 0.2817188376, 0.6299787005],
];
const M2: M3 = [
  [0.2104542553, 0.793617785, -0.0040720468],
  [1.9779984951, -2.428592205, 0.4505937099],
  [0.0259040371, 0.7827717662, -0.808675766],
];
/** 3x3 inverse by Gauss-Jordan elimination with partial pivoting. */
function invert(m: M3): number[][] {
  const a = m.map((r, i) => [...r, ...[0, 1, 2].map((j) => (i === j ? 1 : 0))]);
  for (let c = 0; c < 3; c++) {
    let p = c;
    for (let r = c + 1; r < 3; r++) if (Math.abs(a[r]![c]!) > Math.abs(a[p]![c]!)) p = r;
    [a[c], a[p]] = [a[p]!, a[c]!];
    const piv = a[c]![c]!;
    for (let k = 0; k < 6; k++) a[c]![k]! /= piv;
    for (let r = 0; r < 3; r++) {
      if (r === c) continue;
      const f = a[r]![c]!;
      for (let k = 0; k < 6; k++) a[r]![k]! -= f * a[c]![k]!;
    }
  }
  return a.map((r) => r.slice(3));
}
const M1inv = invert(M1);
const M2inv = invert(M2);
const mv = (m: readonly (readonly number[])[], v: readonly number[]): [number, number, number] =>
  [0, 1, 2].map((i) => m[i]![0]! * v[0]! + m[i]![1]! * v[1]! + m[i]![2]! * v[2]!) as [number, number, number];
/** The exact inverse of the forward transform, from the forward matrices inverted here. */
function refOklabToLinearSrgb(L: number, a: number, b: number): [number, number, number] {
  return mv(M1inv, mv(M2inv, [L, a, b]).map((v) => v * v * v));
}
function refMix(t: number, p: Rgba, q: Rgba, published = false): [number, number, number, number] {
  const A = refLinearSrgbToOklab(refToLinear(p[0]), refToLinear(p[1]), refToLinear(p[2]));
  const B = refLinearSrgbToOklab(refToLinear(q[0]), refToLinear(q[1]), refToLinear(q[2]));
  const lin = (published ? refOklabToLinearSrgbPublished : refOklabToLinearSrgb)(A[0] + (B[0] - A[0]) * t, A[1] + (B[1] - A[1]) * t, A[2] + (B[2] - A[2]) * t);
  return [refFromLinear(lin[0]), refFromLinear(lin[1]), refFromLinear(lin[2]), p[3] + (q[3] - p[3]) * t];
}

const unit = fc.double({ min: 0, max: 1, noNaN: true });
const rgba = fc.tuple(unit, unit, unit, unit) as fc.Arbitrary<Rgba>;

describe('OKLab', () => {
  test('round trip sRGB -> OKLab -> sRGB within 1e-9', () => {
    fc.assert(
      fc.property(unit, unit, unit, (r, g, b) => {
        const back = oklabToSrgb(srgbToOklab([r, g, b]));
        for (let k = 0; k < 3; k++) expect(Math.abs((back[k] as number) - [r, g, b][k]!)).toBeLessThanOrEqual(1e-9);
      }),
      { numRuns: 500 },
    );
  });

  test('white has L = 1 and no chroma; black is exactly 0', () => {
    const w = srgbToOklab([1, 1, 1]);
    expect(Math.abs(w[0] - 1)).toBeLessThan(1e-6);
    expect(Math.abs(w[1])).toBeLessThan(1e-6);
    expect(Math.abs(w[2])).toBeLessThan(1e-6);
    expect(srgbToOklab([0, 0, 0]).map((v) => v + 0)).toEqual([0, 0, 0]);
  });

  test('agrees with the published values of the sRGB primaries (1e-5)', () => {
    // Ottosson's OKLab of sRGB red and blue, as listed in CSS Color 4 examples.
    expectValues(srgbToOklab([1, 0, 0]), [0.627955, 0.224863, 0.125846], 2e-5);
    expectValues(srgbToOklab([0, 0, 1]), [0.452014, -0.032457, -0.311528], 2e-5);
  });

  test('agrees with the independent reference conversion', () => {
    fc.assert(
      fc.property(unit, unit, unit, (r, g, b) => {
        const ref = refLinearSrgbToOklab(refToLinear(r), refToLinear(g), refToLinear(b));
        const got = srgbToOklab([r, g, b]);
        for (let k = 0; k < 3; k++) expect(close(got[k] as number, ref[k] as number, 1e-12)).toBe(true);
      }),
      { numRuns: 300 },
    );
  });

  test('endpoints are exact copies', () => {
    fc.assert(
      fc.property(rgba, rgba, (a, b) => {
        const s = oklabInterp.interp(0, a, b);
        expect(s).toEqual(a);
        expect(s).not.toBe(a);
        expect(oklabInterp.interp(1, a, b)).toEqual(b);
        const p = oklabInterp.prepare?.(a, b);
        if (p) {
          expect(p(0)).toEqual(a);
          expect(p(1)).toEqual(b);
        }
      }),
    );
  });

  test('the red -> blue midpoint matches the reference mix (and is not the sRGB midpoint)', () => {
    const red: Rgba = [1, 0, 0, 1];
    const blue: Rgba = [0, 0, 1, 1];
    const mid = oklabInterp.interp(0.5, red, blue);
    const ref = refMix(0.5, red, blue);
    expectValues(mid, ref, 1e-9);
    expectValues(mid, refMix(0.5, red, blue, true), 1e-5);
    // About [0.5504, 0.3256, 0.6365] (culori agrees): a clear purple, far from sRGB's [0.5, 0, 0.5].
    expectValues(mid, [0.5504411, 0.3256207, 0.6365007, 1], 1e-6);
    expect(oklabInterp.prepare?.(red, blue)(0.5)).toEqual(mid);
  });

  test('random mixes match the reference, alpha is linear', () => {
    fc.assert(
      fc.property(rgba, rgba, fc.double({ min: 0, max: 1, noNaN: true }), (a, b, t) => {
        const got = oklabInterp.interp(t, a, b);
        const ref = refMix(t, a, b);
        for (let k = 0; k < 4; k++) expect(Math.abs((got[k] as number) - (ref[k] as number))).toBeLessThanOrEqual(1e-9);
      }),
      { numRuns: 300 },
    );
  });
});
