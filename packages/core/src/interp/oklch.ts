/**
 * CSS Color 4 colour interpolation on sRGB `Rgba` values: in sRGB, OKLab or OKLCH, with
 * premultiplied alpha and gamut mapping back into sRGB.
 *
 * What CSS Color 4 defines, and this module does, in this order (§12 "Interpolation"):
 * 1. convert both colours to the interpolation space; in OKLCH a hue is powerless (missing) when
 *    the chroma is at most {@link OKLCH_ACHROMATIC_EPSILON} (§9.4, its table of ε), and its
 *    chroma is then 0;
 * 2. a missing hue takes the other colour's hue (§12.2); both missing: both 0;
 * 3. hue fix-up (§12.4): both hues in [0, 360), then `shorter`, `longer`, `increasing` or
 *    `decreasing` adds 360 to one of them ({@link fixHues});
 * 4. premultiplied (§12.3, an option): every component but the hue times alpha, interpolated,
 *    then divided by the interpolated alpha ("if the interpolated alpha value is zero, the
 *    un-premultiplied value is the premultiplied value");
 * 5. gamut mapping (§13.2, an option, default `'css'`): a result outside sRGB is brought in by
 *    the CSS algorithm ({@link gamutMapSrgb}: OKLCH chroma reduction by binary search, JND 0.02,
 *    ε 0.0001, deltaEOK against the clipped colour).
 *
 * Where Kinema differs from CSS: `t` = 0 and `t` = 1 return copies of the endpoints (so keys of a
 * spline are exact, and a fully transparent endpoint keeps its colour where CSS's premultiplying
 * makes it transparent black); `t` outside [0, 1] extrapolates (alpha too, clamped to [0, 1] only
 * when mapping); results are sRGB numbers, never `oklch()` text. Chromium (156) treats a hue as
 * powerless up to chroma 0.02, not 0.000004: colours of chroma between the two mix differently
 * there (the browser test avoids them and says so).
 *
 * Laws (property-tested): endpoints exact; identity `interp(t, a, a) = a` to 1e-9 for every hue
 * method but `'longer'` (CSS sends equal hues the whole way round); with gamut mapping every
 * result has components in [0, 1] and an in-gamut result is not changed; `interpInto` writes what
 * `interp` returns, also when `out` is `a` or `b`; `prepare(a, b)(t)` and `prepareFill` agree with
 * `interp`; `interpInto` and the `prepareFill` kernel allocate nothing.
 * @module
 */
import { show } from '../errors.js';
import { markKernel, type BaseLike } from '../stream/kernel.js';
import type { Fill, NumericArray } from '../stream/stream.js';
import { color4Interp, numberInterp, type Interp } from './interp.js';
import { oklabInterp, oklabToSrgbInto, srgbToOklabInto, type Rgba } from './oklab.js';
import type { Metric, VectorSpace } from './structure.js';

/** CSS Color 4 hue interpolation methods (§12.4). */
export type HueInterpolation = 'shorter' | 'longer' | 'increasing' | 'decreasing';

/**
 * How results outside the sRGB gamut come back: `'css'` by CSS Color 4's chroma reduction
 * ({@link gamutMapSrgb}), `'clip'` by clamping each of r, g, b (and alpha) to [0, 1], `'none'`
 * left as computed (components may fall below 0 or above 1).
 */
export type GamutMapping = 'css' | 'clip' | 'none';

/** Options of {@link srgbInterp}, {@link oklabInterpWith} and {@link oklchInterp}. */
export interface ColorInterpOptions {
  /** Interpolate premultiplied by alpha, as CSS Color 4 §12.3 (and `color-mix()`) does. Default `false`. */
  readonly premultiplied?: boolean;
  /**
   * Gamut mapping of each result (default `'css'`). Each call of `interp` is mapped, so in a
   * spline every level of the pyramid is: to map only the finished curve, build it with
   * `gamut: 'none'` and `map` the stream through {@link gamutMapSrgb}.
   */
  readonly gamut?: GamutMapping;
}

/** Options of {@link oklchInterp}. */
export interface OklchInterpOptions extends ColorInterpOptions {
  /** Hue interpolation method (default `'shorter'`, as in CSS). */
  readonly hue?: HueInterpolation;
}

/** OKLCH chroma at or below which a hue is powerless: CSS Color 4's ε for OKLCH (0.4 / 100000). */
export const OKLCH_ACHROMATIC_EPSILON = 0.000004;

const DEG = Math.PI / 180;
const JND = 0.02;
const GAMUT_EPSILON = 0.0001;

// Scratch space of the gamut mapper (one thread, no re-entrance).
const mapLab = /* @__PURE__ */ new Float64Array(3);
const mapRgb = /* @__PURE__ */ new Float64Array(3);
const clipRgb = /* @__PURE__ */ new Float64Array(3);

function inUnit(v: number): boolean {
  return v >= 0 && v <= 1;
}

function clamp01(v: number): number {
  return v < 0 ? 0 : v > 1 ? 1 : v;
}

/**
 * True when each of r, g, b is in [0, 1] (alpha is not looked at).
 * @example
 * inSrgbGamut([1, 0.5, 0, 1]); // true
 * inSrgbGamut([1.2, 0.5, 0, 1]); // false
 */
export function inSrgbGamut(c: Rgba | readonly [number, number, number]): boolean {
  return inUnit(c[0]) && inUnit(c[1]) && inUnit(c[2]);
}

/**
 * The spec's `clip(current)` and `delta(clipped, current)`: clamps the sRGB form of the OKLab
 * colour (L, a, b), already in mapRgb, into clipRgb, and returns its deltaEOK from (L, a, b).
 */
function clipDelta(L: number, a: number, b: number): number {
  clipRgb[0] = clamp01(mapRgb[0] as number);
  clipRgb[1] = clamp01(mapRgb[1] as number);
  clipRgb[2] = clamp01(mapRgb[2] as number);
  srgbToOklabInto(mapLab, clipRgb[0] as number, clipRgb[1] as number, clipRgb[2] as number);
  const dL = (mapLab[0] as number) - L;
  const da = (mapLab[1] as number) - a;
  const db = (mapLab[2] as number) - b;
  return Math.sqrt(dL * dL + da * da + db * db);
}

/**
 * CSS Color 4 §13.2 ("CSS gamut map") of the OKLab colour (L, a, b) into sRGB: writes r, g, b
 * into `out[offset..offset + 2]`, allocating nothing.
 */
function cssMapLab(out: NumericArray | number[], offset: number, L: number, a: number, b: number): void {
  // Steps 3 and 4: lightness at or beyond the ends maps to white or black.
  if (L >= 1) {
    out[offset] = 1;
    out[offset + 1] = 1;
    out[offset + 2] = 1;
    return;
  }
  if (L <= 0) {
    out[offset] = 0;
    out[offset + 1] = 0;
    out[offset + 2] = 0;
    return;
  }
  oklabToSrgbInto(mapRgb, L, a, b);
  // Steps 5 and 6: in gamut, unchanged.
  if (inUnit(mapRgb[0] as number) && inUnit(mapRgb[1] as number) && inUnit(mapRgb[2] as number)) {
    out[offset] = mapRgb[0] as number;
    out[offset + 1] = mapRgb[1] as number;
    out[offset + 2] = mapRgb[2] as number;
    return;
  }
  // Steps 11 to 14: close enough once clipped.
  let E = clipDelta(L, a, b);
  if (E >= JND) {
    // Steps 15 to 18: binary search on the OKLCH chroma (same L and hue: a and b scaled).
    const C = Math.sqrt(a * a + b * b);
    let min = 0;
    let max = C;
    let minInGamut = true;
    while (max - min > GAMUT_EPSILON) {
      const chroma = (min + max) / 2;
      const s = chroma / C;
      const ca = a * s;
      const cb = b * s;
      oklabToSrgbInto(mapRgb, L, ca, cb);
      if (minInGamut && inUnit(mapRgb[0] as number) && inUnit(mapRgb[1] as number) && inUnit(mapRgb[2] as number)) {
        min = chroma;
        continue;
      }
      E = clipDelta(L, ca, cb);
      if (E < JND) {
        if (JND - E < GAMUT_EPSILON) break;
        minInGamut = false;
        min = chroma;
      } else {
        max = chroma;
      }
    }
  }
  // Step 19 (and 14.1, 18.4.3.1): the last clipped colour.
  out[offset] = clipRgb[0] as number;
  out[offset + 1] = clipRgb[1] as number;
  out[offset + 2] = clipRgb[2] as number;
}

/**
 * Brings an sRGB colour into the sRGB gamut: `'css'` (default) by CSS Color 4's gamut mapping
 * (§13.2: keep OKLCH lightness and hue, reduce chroma by binary search until the clipped colour
 * is within deltaEOK 0.02 of it; lightness ≥ 1 gives white, ≤ 0 black), `'clip'` by clamping
 * r, g, b to [0, 1]. Alpha is clamped to [0, 1]. An in-gamut colour comes back unchanged.
 * @example
 * gamutMapSrgb([0.5, 0.25, 0.75, 1]); // [0.5, 0.25, 0.75, 1]
 * gamutMapSrgb([1.2, 0.5, -0.1, 1], 'clip'); // [1, 0.5, 0, 1]
 * inSrgbGamut(gamutMapSrgb([1.2, 0.5, -0.1, 1])); // true
 */
export function gamutMapSrgb(c: Rgba, method: 'css' | 'clip' = 'css'): Rgba {
  if (method !== 'css' && method !== 'clip') throw new RangeError(`gamutMapSrgb: method must be 'css' or 'clip', got ${show(method)}`);
  const out: [number, number, number, number] = [0, 0, 0, clamp01(c[3])];
  if (inSrgbGamut(c)) {
    out[0] = c[0];
    out[1] = c[1];
    out[2] = c[2];
  } else if (method === 'clip') {
    out[0] = clamp01(c[0]);
    out[1] = clamp01(c[1]);
    out[2] = clamp01(c[2]);
  } else {
    const lab: [number, number, number] = [0, 0, 0];
    srgbToOklabInto(lab, c[0], c[1], c[2]);
    cssMapLab(out, 0, lab[0], lab[1], lab[2]);
  }
  return out;
}

/**
 * Writes OKLCH `[L, C, H]` (H in degrees, [0, 360)) of the sRGB colour (r, g, b) into `out`,
 * allocating nothing. A powerless hue (chroma ≤ {@link OKLCH_ACHROMATIC_EPSILON}) is `NaN`
 * (CSS `none`), and its chroma 0.
 * @example
 * const lch = new Float64Array(3);
 * srgbToOklchInto(lch, 1, 1, 1);
 * lch[0]; // ≈ 1
 * Number.isNaN(lch[2]); // true (white has no hue)
 */
export function srgbToOklchInto(out: Float64Array | number[], r: number, g: number, b: number): void {
  srgbToOklabInto(out, r, g, b);
  const A = out[1] as number;
  const B = out[2] as number;
  const C = Math.sqrt(A * A + B * B);
  if (C <= OKLCH_ACHROMATIC_EPSILON) {
    out[1] = 0;
    out[2] = NaN;
    return;
  }
  let h = Math.atan2(B, A) / DEG;
  if (h < 0) h += 360;
  if (h >= 360) h -= 360;
  out[1] = C;
  out[2] = h;
}

/**
 * sRGB (0..1) to OKLCH `[L, C, H]`: OKLab in polar form, H in degrees in [0, 360), `NaN` when
 * powerless (an achromatic colour: chroma ≤ {@link OKLCH_ACHROMATIC_EPSILON}, then 0).
 * @example
 * srgbToOklch([1, 0, 0]); // ≈ [0.627955, 0.257683, 29.2339]
 * Number.isNaN(srgbToOklch([0.5, 0.5, 0.5])[2]); // true
 */
export function srgbToOklch(rgb: readonly [number, number, number] | Rgba): [number, number, number] {
  const out: [number, number, number] = [0, 0, 0];
  srgbToOklchInto(out, rgb[0], rgb[1], rgb[2]);
  return out;
}

/**
 * OKLCH `[L, C, H]` (H in degrees; `NaN` reads as 0, a missing hue) to sRGB, not clamped.
 * @example
 * oklchToSrgb([0.5, 0, NaN]); // ≈ [0.3885, 0.3885, 0.3885]
 */
export function oklchToSrgb(lch: readonly [number, number, number]): [number, number, number] {
  const h = Number.isNaN(lch[2]) ? 0 : lch[2] * DEG;
  const out: [number, number, number] = [0, 0, 0];
  oklabToSrgbInto(out, lch[0], lch[1] * Math.cos(h), lch[1] * Math.sin(h));
  return out;
}

/**
 * CSS Color 4 hue fix-up (§12.4): returns `[θ1, θ2]` ready to interpolate linearly. Both hues are
 * first put in [0, 360); a missing hue (`NaN`) takes the other's (§12.2), both missing give 0.
 * - `shorter`: if θ2 − θ1 > 180, θ1 += 360; else if θ2 − θ1 < −180, θ2 += 360;
 * - `longer`: if 0 < θ2 − θ1 < 180, θ1 += 360; else if −180 < θ2 − θ1 ≤ 0, θ2 += 360;
 * - `increasing`: if θ2 < θ1, θ2 += 360;
 * - `decreasing`: if θ1 < θ2, θ1 += 360.
 * @example
 * fixHues(350, 10, 'shorter'); // [350, 370]
 * fixHues(10, 30, 'longer'); // [370, 30]
 * fixHues(NaN, 120, 'longer'); // [120, 480]
 */
export function fixHues(h1: number, h2: number, method: HueInterpolation = 'shorter'): [number, number] {
  checkHue('fixHues', method);
  const out: [number, number] = [0, 0];
  fixHuesInto(out, h1, h2, method);
  return out;
}

function wrap360(h: number): number {
  const r = h % 360;
  return r < 0 ? r + 360 : r;
}

function fixHuesInto(out: { [k: number]: number }, h1: number, h2: number, method: HueInterpolation): void {
  let a = Number.isNaN(h1) ? h2 : h1;
  let b = Number.isNaN(h2) ? h1 : h2;
  if (Number.isNaN(a)) a = b = 0;
  a = wrap360(a);
  b = wrap360(b);
  const d = b - a;
  switch (method) {
    case 'shorter':
      if (d > 180) a += 360;
      else if (d < -180) b += 360;
      break;
    case 'longer':
      if (0 < d && d < 180) a += 360;
      else if (-180 < d && d <= 0) b += 360;
      break;
    case 'increasing':
      if (b < a) b += 360;
      break;
    case 'decreasing':
      if (a < b) a += 360;
      break;
  }
  out[0] = a;
  out[1] = b;
}

function checkHue(fn: string, hue: unknown): asserts hue is HueInterpolation {
  if (hue !== 'shorter' && hue !== 'longer' && hue !== 'increasing' && hue !== 'decreasing') {
    throw new RangeError(`${fn}: hue must be 'shorter', 'longer', 'increasing' or 'decreasing', got ${show(hue)}`);
  }
}

const SRGB = 0;
const OKLAB = 1;
const OKLCH = 2;
type Space = typeof SRGB | typeof OKLAB | typeof OKLCH;

/** A dictionary's settings, fixed at construction. */
interface Mix {
  readonly space: Space;
  readonly hue: HueInterpolation;
  readonly premultiplied: boolean;
  readonly gamut: GamutMapping;
}

/**
 * Writes the interpolation endpoints into E (8 numbers): a's three coordinates and alpha, then
 * b's, in the mix space, hues fixed up, premultiplied if asked.
 */
function endpointsInto(E: Float64Array, m: Mix, a: Rgba, b: Rgba): void {
  if (m.space === SRGB) {
    E[0] = a[0];
    E[1] = a[1];
    E[2] = a[2];
    E[4] = b[0];
    E[5] = b[1];
    E[6] = b[2];
  } else if (m.space === OKLAB) {
    srgbToOklabInto(mapLab, a[0], a[1], a[2]);
    E[0] = mapLab[0] as number;
    E[1] = mapLab[1] as number;
    E[2] = mapLab[2] as number;
    srgbToOklabInto(mapLab, b[0], b[1], b[2]);
    E[4] = mapLab[0] as number;
    E[5] = mapLab[1] as number;
    E[6] = mapLab[2] as number;
  } else {
    srgbToOklchInto(mapLab, a[0], a[1], a[2]);
    E[0] = mapLab[0] as number;
    E[1] = mapLab[1] as number;
    const h1 = mapLab[2] as number;
    srgbToOklchInto(mapLab, b[0], b[1], b[2]);
    E[4] = mapLab[0] as number;
    E[5] = mapLab[1] as number;
    fixHuesInto(mapRgb, h1, mapLab[2] as number, m.hue);
    E[2] = mapRgb[0] as number;
    E[6] = mapRgb[1] as number;
  }
  E[3] = a[3];
  E[7] = b[3];
  if (m.premultiplied) {
    const aa = a[3];
    const ba = b[3];
    E[0] = (E[0] as number) * aa;
    E[1] = (E[1] as number) * aa;
    E[4] = (E[4] as number) * ba;
    E[5] = (E[5] as number) * ba;
    if (m.space !== OKLCH) {
      // The hue is not premultiplied; the other spaces have no hue.
      E[2] = (E[2] as number) * aa;
      E[6] = (E[6] as number) * ba;
    }
  }
}

function lerpE(t: number, x: number, y: number): number {
  return t < 0.5 ? x + (y - x) * t : y - (y - x) * (1 - t);
}

/**
 * The colour at t (not an endpoint) from prepared endpoints E, written into out[offset..+3];
 * allocation-free.
 */
function mixAt(out: NumericArray | number[], offset: number, t: number, E: Float64Array, m: Mix): void {
  let c0 = lerpE(t, E[0] as number, E[4] as number);
  let c1 = lerpE(t, E[1] as number, E[5] as number);
  let c2 = lerpE(t, E[2] as number, E[6] as number);
  let alpha = lerpE(t, E[3] as number, E[7] as number);
  if (m.premultiplied && alpha !== 0) {
    c0 /= alpha;
    c1 /= alpha;
    if (m.space !== OKLCH) c2 /= alpha;
  }
  const gamut = m.gamut;
  if (gamut !== 'none') alpha = clamp01(alpha);
  out[offset + 3] = alpha;
  if (m.space === SRGB) {
    if (gamut === 'none' || (inUnit(c0) && inUnit(c1) && inUnit(c2))) {
      out[offset] = c0;
      out[offset + 1] = c1;
      out[offset + 2] = c2;
    } else if (gamut === 'clip') {
      out[offset] = clamp01(c0);
      out[offset + 1] = clamp01(c1);
      out[offset + 2] = clamp01(c2);
    } else {
      srgbToOklabInto(mapLab, c0, c1, c2);
      cssMapLab(out, offset, mapLab[0] as number, mapLab[1] as number, mapLab[2] as number);
    }
    return;
  }
  if (m.space === OKLCH) {
    const h = c2 * DEG;
    const C = c1;
    c1 = C * Math.cos(h);
    c2 = C * Math.sin(h);
  }
  if (gamut === 'css') {
    cssMapLab(out, offset, c0, c1, c2);
    return;
  }
  oklabToSrgbInto(mapRgb, c0, c1, c2);
  const r = mapRgb[0] as number;
  const g = mapRgb[1] as number;
  const b = mapRgb[2] as number;
  out[offset] = gamut === 'clip' ? clamp01(r) : r;
  out[offset + 1] = gamut === 'clip' ? clamp01(g) : g;
  out[offset + 2] = gamut === 'clip' ? clamp01(b) : b;
}

function copyInto(out: NumericArray | number[], offset: number, c: Rgba): void {
  out[offset] = c[0];
  out[offset + 1] = c[1];
  out[offset + 2] = c[2];
  out[offset + 3] = c[3];
}

/** sRGB componentwise (as `color4Interp(numberInterp)`): vector space and Euclidean metric. */
const srgbStructure = /* @__PURE__ */ color4Interp(numberInterp) as unknown as VectorSpace<Rgba> & Metric<Rgba>;

function structureOf(space: Space): Partial<VectorSpace<Rgba>> & Metric<Rgba> {
  const src: VectorSpace<Rgba> & Metric<Rgba> = space === SRGB ? srgbStructure : oklabInterp;
  const { distance } = src;
  if (space === OKLCH) return { distance };
  const { zero, add, sub, scale, addInto, subInto, scaleInto } = src;
  const out: Partial<VectorSpace<Rgba>> & Metric<Rgba> = { zero, add, sub, scale, distance };
  return { ...out, ...(addInto ? { addInto } : {}), ...(subInto ? { subInto } : {}), ...(scaleInto ? { scaleInto } : {}) };
}

function makeDict(fn: string, space: Space, options: unknown): Interp<Rgba> & Partial<VectorSpace<Rgba>> & Metric<Rgba> {
  if (options !== undefined && (typeof options !== 'object' || options === null)) {
    throw new TypeError(`${fn}: options must be an object, got ${show(options)}`);
  }
  const o = (options ?? {}) as { hue?: unknown; premultiplied?: unknown; gamut?: unknown };
  const hue = o.hue ?? 'shorter';
  if (space === OKLCH) checkHue(fn, hue);
  else if (o.hue !== undefined) throw new TypeError(`${fn}: has no hue option (only oklchInterp does), got hue ${show(o.hue)}`);
  const premultiplied = o.premultiplied ?? false;
  if (typeof premultiplied !== 'boolean') throw new TypeError(`${fn}: premultiplied must be a boolean, got ${show(premultiplied)}`);
  const gamut = o.gamut ?? 'css';
  if (gamut !== 'css' && gamut !== 'clip' && gamut !== 'none') {
    throw new RangeError(`${fn}: gamut must be 'css', 'clip' or 'none', got ${show(gamut)}`);
  }
  const m: Mix = { space, hue: hue as HueInterpolation, premultiplied, gamut };
  // Scratch endpoints for interp / interpInto (filled before any output is written).
  const S = new Float64Array(8);
  const interpInto = (out: Rgba, t: number, a: Rgba, b: Rgba): Rgba => {
    const o4 = out as unknown as number[];
    if (t === 0) copyInto(o4, 0, a);
    else if (t === 1) copyInto(o4, 0, b);
    else {
      endpointsInto(S, m, a, b);
      mixAt(o4, 0, t, S, m);
    }
    return out;
  };
  return {
    ...structureOf(space),
    interp: (t, a, b) => interpInto([0, 0, 0, 0], t, a, b),
    interpInto,
    prepareInto: (a, b) => {
      const E = new Float64Array(8);
      endpointsInto(E, m, a, b);
      const A: Rgba = [a[0], a[1], a[2], a[3]];
      const B: Rgba = [b[0], b[1], b[2], b[3]];
      return (out, t) => {
        const o4 = out as unknown as number[];
        if (t === 0) copyInto(o4, 0, A);
        else if (t === 1) copyInto(o4, 0, B);
        else mixAt(o4, 0, t, E, m);
        return out;
      };
    },
    prepare: (a, b) => {
      const E = new Float64Array(8);
      endpointsInto(E, m, a, b);
      return (t) => {
        const out: [number, number, number, number] = [0, 0, 0, 0];
        if (t === 0) copyInto(out, 0, a);
        else if (t === 1) copyInto(out, 0, b);
        else mixAt(out, 0, t, E, m);
        return out;
      };
    },
    prepareFill: (a, b) => {
      const E = new Float64Array(8);
      endpointsInto(E, m, a, b);
      const A: Rgba = [a[0], a[1], a[2], a[3]];
      const B: Rgba = [b[0], b[1], b[2], b[3]];
      const fill: Fill = markKernel((base: BaseLike, out: NumericArray, offset: number, stride: number) => {
        const n = base.length;
        for (let i = 0, k = offset; i < n; i++, k += stride) {
          const t = base[i] as number;
          if (t === 0) copyInto(out, k, A);
          else if (t === 1) copyInto(out, k, B);
          else mixAt(out, k, t, E, m);
        }
      });
      return { width: 4, fill };
    },
  };
}

/**
 * Interpolates sRGB colours `[r, g, b, a]` in the sRGB numbers themselves (CSS `in srgb`), with
 * CSS Color 4's premultiplied alpha and gamut mapping as options. Without options it is
 * `color4Interp(numberInterp)` plus gamut mapping of overshooting results (splines, `t` outside
 * [0, 1]). Also its vector space and metric (sRGB components, alpha included), which are the
 * space's exact linear structure: neither premultiplied nor gamut-mapped.
 * @example
 * srgbInterp().interp(0.5, [1, 0, 0, 1], [0, 0, 1, 1]); // [0.5, 0, 0.5, 1]
 * srgbInterp({ premultiplied: true }).interp(0.5, [1, 0, 0, 1], [0, 0, 1, 0]); // [1, 0, 0, 0.5]
 */
export function srgbInterp(options?: ColorInterpOptions): Interp<Rgba> & VectorSpace<Rgba> & Metric<Rgba> {
  return makeDict('srgbInterp', SRGB, options) as Interp<Rgba> & VectorSpace<Rgba> & Metric<Rgba>;
}

/**
 * {@link oklabInterp} with CSS Color 4's options (CSS `in oklab`): premultiplied alpha, and gamut
 * mapping of results outside sRGB (default `'css'`; `oklabInterpWith({ gamut: 'none' })` gives
 * the values of `oklabInterp`). Also `oklabInterp`'s vector space (in OKLab) and metric (deltaEOK
 * with alpha), exact: neither premultiplied nor gamut-mapped.
 * @example
 * oklabInterpWith().interp(0.5, [1, 0, 0, 1], [0, 0, 1, 1]); // ≈ [0.5504, 0.3256, 0.6365, 1]
 * inSrgbGamut(oklabInterpWith().interp(1.5, [1, 0, 0, 1], [0, 0, 1, 1])); // true
 */
export function oklabInterpWith(options?: ColorInterpOptions): Interp<Rgba> & VectorSpace<Rgba> & Metric<Rgba> {
  return makeDict('oklabInterpWith', OKLAB, options) as Interp<Rgba> & VectorSpace<Rgba> & Metric<Rgba>;
}

/**
 * Interpolates sRGB colours `[r, g, b, a]` in OKLCH (CSS `in oklch <hue> hue`), exactly as CSS
 * Color 4 defines it: a powerless hue for achromatic colours takes the other colour's hue, then
 * the `hue` fix-up (`'shorter'` default, `'longer'`, `'increasing'`, `'decreasing'`), optional
 * premultiplied alpha, and gamut mapping back into sRGB (default `'css'`, CSS Color 4 §13.2).
 * Returns sRGB. A metric (deltaEOK with alpha, as `oklabInterp.distance`) but no vector space:
 * hue is an angle. See the module notes for where it differs from CSS (exact endpoints, Chromium's
 * larger achromatic threshold).
 * @example
 * const I = oklchInterp();
 * I.interp(0.5, [1, 1, 1, 1], [1, 0, 0, 1]); // ≈ [1, 0.6314, 0.5695, 1] (white's hue is red's)
 * oklchInterp({ hue: 'longer', gamut: 'none' }).interp(0.5, [1, 0, 0, 1], [0, 0, 1, 1])[1] > 0.3; // true (through green)
 */
export function oklchInterp(options?: OklchInterpOptions): Interp<Rgba> & Metric<Rgba> {
  return makeDict('oklchInterp', OKLCH, options);
}
