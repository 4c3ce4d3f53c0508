/**
 * Perceptual colour interpolation: sRGB in, OKLab in the middle, sRGB out.
 *
 * Laws: endpoints exact (`interp(0, a, b)` is a copy of `a`, `interp(1, a, b)` of `b`); the
 * sRGB ↔ OKLab round trip agrees to 1e-9; alpha is interpolated linearly.
 * @module
 */
import { show } from '../errors.js';
import { lerp, type Interp } from './interp.js';
import type { Metric, VectorSpace } from './structure.js';
import { markKernel } from '../stream/kernel.js';

/**
 * The largest magnitude of an `oklabInterp` component: OKLab raises linear light to the power
 * 2.4 and back, so larger components could overflow in a curve's pyramid.
 */
const OKLAB_MAX = 1e6;

function checkRgba(fn: string, name: string, v: unknown): void {
  const ok =
    Array.isArray(v) &&
    v.length === 4 &&
    v.every((c: unknown) => typeof c === 'number' && Math.abs(c) <= OKLAB_MAX);
  if (!ok) throw new TypeError(`${fn}: ${name} must be an sRGB colour [r, g, b, a] of 4 finite numbers within ±1e6, got ${show(v)}`);
}

/** An sRGB colour with alpha, each component in 0..1: `[r, g, b, a]`. */
export type Rgba = readonly [number, number, number, number];

/**
 * The sRGB transfer function's inverse (electro-optical): an sRGB component to linear light.
 * Odd-symmetric (`srgbToLinear(-c) === -srgbToLinear(c)`), so it is a bijection of ℝ and
 * out-of-gamut values round-trip; {@link linearToSrgb} is its inverse to rounding.
 * Unlike three.js's `SRGBToLinear`, which is linear below zero, negative inputs mirror the curve.
 * @example
 * srgbToLinear(0); // 0
 * srgbToLinear(1); // 1
 * srgbToLinear(0.5); // ≈ 0.214041
 * srgbToLinear(-0.5); // ≈ -0.214041
 */
export function srgbToLinear(c: number): number {
  const a = Math.abs(c);
  const v = a <= 0.04045 ? a / 12.92 : ((a + 0.055) / 1.055) ** 2.4;
  return c < 0 ? -v : v;
}

/**
 * The sRGB transfer function (opto-electronic): linear light to an sRGB component. Odd-symmetric,
 * the inverse of {@link srgbToLinear} to rounding.
 * @example
 * linearToSrgb(0); // 0
 * linearToSrgb(1); // ≈ 1
 * linearToSrgb(0.214041); // ≈ 0.5
 */
export function linearToSrgb(c: number): number {
  const a = Math.abs(c);
  const v = a <= 0.0031308 ? a * 12.92 : 1.055 * a ** (1 / 2.4) - 0.055;
  return c < 0 ? -v : v;
}

/**
 * Writes OKLab `[L, a, b]` of the sRGB colour `(r, g, b)` (0..1) into `out`, allocating nothing
 * (Björn Ottosson's matrices). The allocation-free form of {@link srgbToOklab}.
 * @example
 * const lab = new Float64Array(3);
 * srgbToOklabInto(lab, 1, 1, 1);
 * Array.from(lab); // ≈ [1, 0, 0]
 */
export function srgbToOklabInto(out: Float64Array | number[], r0: number, g0: number, b0: number): void {
  const r = srgbToLinear(r0);
  const g = srgbToLinear(g0);
  const b = srgbToLinear(b0);
  const l = Math.cbrt(0.4122214708 * r + 0.5363325363 * g + 0.0514459929 * b);
  const m = Math.cbrt(0.2119034982 * r + 0.6806995451 * g + 0.1073969566 * b);
  const s = Math.cbrt(0.0883024619 * r + 0.2817188376 * g + 0.6299787005 * b);
  out[0] = 0.2104542553 * l + 0.793617785 * m - 0.0040720468 * s;
  out[1] = 1.9779984951 * l - 2.428592205 * m + 0.4505937099 * s;
  out[2] = 0.0259040371 * l + 0.7827717662 * m - 0.808675766 * s;
}

/**
 * Writes sRGB `[r, g, b]` (not clamped) of the OKLab colour `(L, A, B)` into `out`, allocating
 * nothing. The allocation-free form of {@link oklabToSrgb}.
 * @example
 * const rgb = new Float64Array(3);
 * oklabToSrgbInto(rgb, 1, 0, 0);
 * Array.from(rgb); // ≈ [1, 1, 1]
 */
export function oklabToSrgbInto(out: Float64Array | number[], L: number, A: number, B: number): void {
  // The exact (double) inverses of the forward matrices above: Ottosson's published inverses are
  // rounded to about 1e-8, which alone breaks the 1e-9 round trip by up to 2e-6 in dark channels.
  const l = (0.9999999984505199 * L + 0.39633779217376786 * A + 0.2158037580607588 * B) ** 3;
  const m = (1.0000000088817607 * L - 0.10556134232365634 * A - 0.0638541747717059 * B) ** 3;
  const s = (1.000000054672411 * L - 0.08948418209496577 * A - 1.291485537864092 * B) ** 3;
  out[0] = linearToSrgb(4.076741661347994 * l - 3.3077115904081933 * m + 0.23096992872942784 * s);
  out[1] = linearToSrgb(-1.268438004092176 * l + 2.6097574006633715 * m - 0.34131939631021946 * s);
  out[2] = linearToSrgb(-0.004196086541837046 * l - 0.7034186144594494 * m + 1.7076147009309446 * s);
}

/**
 * sRGB (0..1) to OKLab `[L, a, b]` (Björn Ottosson's matrices).
 * @example
 * srgbToOklab([1, 1, 1]); // ≈ [1, 0, 0]
 */
export function srgbToOklab(rgb: readonly [number, number, number] | Rgba): [number, number, number] {
  const out: [number, number, number] = [0, 0, 0];
  srgbToOklabInto(out, rgb[0], rgb[1], rgb[2]);
  return out;
}

/**
 * OKLab `[L, a, b]` to sRGB (0..1, not clamped: out-of-gamut colours come back outside 0..1).
 * @example
 * oklabToSrgb([1, 0, 0]); // ≈ [1, 1, 1]
 */
export function oklabToSrgb(lab: readonly [number, number, number]): [number, number, number] {
  const out: [number, number, number] = [0, 0, 0];
  oklabToSrgbInto(out, lab[0], lab[1], lab[2]);
  return out;
}

function oklabAt(t: number, a: Rgba, b: Rgba, la: readonly number[], lb: readonly number[]): Rgba {
  if (t === 0) return [a[0], a[1], a[2], a[3]];
  if (t === 1) return [b[0], b[1], b[2], b[3]];
  const rgb = oklabToSrgb([lerp(t, la[0] as number, lb[0] as number), lerp(t, la[1] as number, lb[1] as number), lerp(t, la[2] as number, lb[2] as number)]);
  return [rgb[0], rgb[1], rgb[2], lerp(t, a[3], b[3])];
}

/**
 * Interpolates sRGB colours `[r, g, b, a]` (0..1) through OKLab, which keeps perceived
 * lightness even (no muddy midpoints); returns sRGB. `prepare`, `prepareInto` and `prepareFill`
 * convert the endpoints once; `interpInto`/`prepareInto` and the `prepareFill` kernel (so
 * `linear(oklabInterp, a, b)` in `sampleInto`, `createTimeline` and `@kinema/webgl`'s `bindColor`)
 * allocate nothing, and the kernel writes exactly what `interp` returns.
 *
 * Also a vector space in OKLab (values stay sRGB `Rgba`: `add(a, b)` is the sRGB colour of
 * `OKLab(a) + OKLab(b)`, alpha added; `zero` is `[0, 0, 0, 0]`, OKLab's origin; sRGB ↔ OKLab is
 * a bijection of ℝ³, so the axioms hold to the conversions' rounding, 1e-9) and a metric: the
 * Euclidean distance of `[L, a, b, alpha]` (ΔE_OK with alpha as a fourth coordinate, so colours
 * differing only in alpha are apart).
 *
 * Generators accept colours of 4 finite components within ±1e6 (a `TypeError` otherwise).
 * @example
 * oklabInterp.distance([1, 1, 1, 1], [0, 0, 0, 1]); // ≈ 1
 * oklabInterp.interp(0.5, [1, 0, 0, 1], [0, 0, 1, 1]); // ≈ [0.5504, 0.3256, 0.6365, 1] (not the sRGB [0.5, 0, 0.5, 1])
 */
export const oklabInterp: Interp<Rgba> & VectorSpace<Rgba> & Metric<Rgba> = {
  interp: (t, a, b) => oklabAt(t, a, b, srgbToOklab(a), srgbToOklab(b)),
  prepare: (a, b) => {
    const la = srgbToOklab(a);
    const lb = srgbToOklab(b);
    return (t) => oklabAt(t, a, b, la, lb);
  },
  interpInto: (out, t, a, b) => {
    srgbToOklabInto(labA, a[0], a[1], a[2]);
    srgbToOklabInto(labB, b[0], b[1], b[2]);
    return oklabInto(out, t, a, b, labA, labB);
  },
  prepareInto: (a, b) => {
    const la = new Float64Array(3);
    const lb = new Float64Array(3);
    srgbToOklabInto(la, a[0], a[1], a[2]);
    srgbToOklabInto(lb, b[0], b[1], b[2]);
    const a0 = a[0], a1 = a[1], a2 = a[2], a3 = a[3], b0 = b[0], b1 = b[1], b2 = b[2], b3 = b[3];
    return (out, t) => {
      const o = out as unknown as number[];
      if (t === 0) {
        o[0] = a0; o[1] = a1; o[2] = a2; o[3] = a3;
        return out;
      }
      if (t === 1) {
        o[0] = b0; o[1] = b1; o[2] = b2; o[3] = b3;
        return out;
      }
      oklabToSrgbInto(o, lerp(t, la[0] as number, lb[0] as number), lerp(t, la[1] as number, lb[1] as number), lerp(t, la[2] as number, lb[2] as number));
      o[3] = lerp(t, a3, b3);
      return out;
    };
  },
  // The bulk kernel of `linear(oklabInterp, a, b)`: sRGB `[r, g, b, a]` per frame, the same
  // arithmetic as `interp` (endpoints exact), so `sampleInto`, `createTimeline` and the webgl
  // bindings write it without allocating.
  prepareFill: (a, b) => {
    const la = new Float64Array(3);
    const lb = new Float64Array(3);
    srgbToOklabInto(la, a[0], a[1], a[2]);
    srgbToOklabInto(lb, b[0], b[1], b[2]);
    const a0 = a[0], a1 = a[1], a2 = a[2], a3 = a[3], b0 = b[0], b1 = b[1], b2 = b[2], b3 = b[3];
    const La = la[0] as number, Aa = la[1] as number, Ba = la[2] as number;
    const Lb = lb[0] as number, Ab = lb[1] as number, Bb = lb[2] as number;
    const dL = Lb - La, dA = Ab - Aa, dB = Bb - Ba, d3 = b3 - a3;
    // oklabToSrgbInto and linearToSrgb written out, term for term: a call the compiler does not
    // inline boxes its number arguments (an allocation per frame).
    const fill = markKernel((base, out, offset, stride) => {
      const n = base.length;
      for (let i = 0, o = offset; i < n; i++, o += stride) {
        const t = base[i] as number;
        if (t === 0) {
          out[o] = a0; out[o + 1] = a1; out[o + 2] = a2; out[o + 3] = a3;
          continue;
        }
        if (t === 1) {
          out[o] = b0; out[o + 1] = b1; out[o + 2] = b2; out[o + 3] = b3;
          continue;
        }
        const lo = t < 0.5, s = 1 - t;
        const L = lo ? La + dL * t : Lb - dL * s;
        const A = lo ? Aa + dA * t : Ab - dA * s;
        const B = lo ? Ba + dB * t : Bb - dB * s;
        const l = (0.9999999984505199 * L + 0.39633779217376786 * A + 0.2158037580607588 * B) ** 3;
        const m = (1.0000000088817607 * L - 0.10556134232365634 * A - 0.0638541747717059 * B) ** 3;
        const q = (1.000000054672411 * L - 0.08948418209496577 * A - 1.291485537864092 * B) ** 3;
        const r = 4.076741661347994 * l - 3.3077115904081933 * m + 0.23096992872942784 * q;
        const g = -1.268438004092176 * l + 2.6097574006633715 * m - 0.34131939631021946 * q;
        const bl = -0.004196086541837046 * l - 0.7034186144594494 * m + 1.7076147009309446 * q;
        const ar = Math.abs(r), ag = Math.abs(g), ab = Math.abs(bl);
        const vr = ar <= 0.0031308 ? ar * 12.92 : 1.055 * ar ** (1 / 2.4) - 0.055;
        const vg = ag <= 0.0031308 ? ag * 12.92 : 1.055 * ag ** (1 / 2.4) - 0.055;
        const vb = ab <= 0.0031308 ? ab * 12.92 : 1.055 * ab ** (1 / 2.4) - 0.055;
        out[o] = r < 0 ? -vr : vr;
        out[o + 1] = g < 0 ? -vg : vg;
        out[o + 2] = bl < 0 ? -vb : vb;
        out[o + 3] = lo ? a3 + d3 * t : b3 - d3 * s;
      }
    });
    return { width: 4, fill };
  },
  zero: [0, 0, 0, 0],
  add: (a, b) => labCombine([0, 0, 0, 0], a, b, 1, 1),
  sub: (a, b) => labCombine([0, 0, 0, 0], a, b, 1, -1),
  scale: (s, a) => labCombine([0, 0, 0, 0], a, a, s, 0),
  addInto: (out, a, b) => labCombine(out, a, b, 1, 1),
  subInto: (out, a, b) => labCombine(out, a, b, 1, -1),
  scaleInto: (out, s, a) => labCombine(out, a, a, s, 0),
  distance: (a, b) => {
    srgbToOklabInto(labA, a[0], a[1], a[2]);
    srgbToOklabInto(labB, b[0], b[1], b[2]);
    const dL = (labA[0] as number) - (labB[0] as number);
    const dA = (labA[1] as number) - (labB[1] as number);
    const dB = (labA[2] as number) - (labB[2] as number);
    const dAlpha = a[3] - b[3];
    return Math.sqrt(dL * dL + dA * dA + dB * dB + dAlpha * dAlpha);
  },
  check: checkRgba,
};

// Module scratch for the allocation-free paths (JavaScript is single-threaded, no re-entrancy).
const labA = /* @__PURE__ */ new Float64Array(3);
const labB = /* @__PURE__ */ new Float64Array(3);

function oklabInto(out: Rgba, t: number, a: Rgba, b: Rgba, la: Float64Array, lb: Float64Array): Rgba {
  const o = out as unknown as number[];
  if (t === 0) {
    o[0] = a[0]; o[1] = a[1]; o[2] = a[2]; o[3] = a[3];
    return out;
  }
  if (t === 1) {
    o[0] = b[0]; o[1] = b[1]; o[2] = b[2]; o[3] = b[3];
    return out;
  }
  const a3 = a[3], b3 = b[3];
  oklabToSrgbInto(o, lerp(t, la[0] as number, lb[0] as number), lerp(t, la[1] as number, lb[1] as number), lerp(t, la[2] as number, lb[2] as number));
  o[3] = lerp(t, a3, b3);
  return out;
}

/** `out = sRGB(s·OKLab(a) + r·OKLab(b))`, alpha `s·a + r·b`; `out` may be `a` or `b`. */
function labCombine(out: Rgba | [number, number, number, number], a: Rgba, b: Rgba, s: number, r: number): Rgba {
  srgbToOklabInto(labA, a[0], a[1], a[2]);
  srgbToOklabInto(labB, b[0], b[1], b[2]);
  const alpha = s * a[3] + r * b[3];
  const o = out as unknown as number[];
  oklabToSrgbInto(o, s * (labA[0] as number) + r * (labB[0] as number), s * (labA[1] as number) + r * (labB[1] as number), s * (labA[2] as number) + r * (labB[2] as number));
  o[3] = alpha;
  return out;
}
