/**
 * `oklchInterp` held against Chromium's `color-mix(in oklch <hue> hue, a, b p%)`, read back from
 * `getComputedStyle(el).color` as `oklch(L C H / α)`, over 160 colour pairs, four parameters and
 * all four hue methods (2560 mixes in one page evaluation), opaque and translucent (`color-mix`
 * always premultiplies, so translucent pairs are held against `premultiplied: true`).
 *
 * Compared in OKLab (Chromium's `oklch(L C H)` put in Cartesian form), so a hue is weighted by its
 * chroma. Tolerance: deltaEOK ≤ 1e-4. Chromium serialises 6 significant digits (±5e-7 on L and
 * C, ±5e-4° on H), but its own sRGB → OKLCH conversion (float32, through XYZ-D50 and back) is off
 * by about 2e-5 in L and C and 0.01° in hue, grey by a chroma of 3.5e-5. The worst deltaEOK seen
 * (printed by the test) is 5.6e-5 opaque and 8.8e-5 translucent, on Chromium 156.
 *
 * Left out, and why: colours with OKLCH chroma between 0.000004 (CSS Color 4's ε, Kinema) and 0.02
 * (Chromium 156 calls these achromatic too, and drops their hue); hue pairs within 0.5° of a tie
 * (a difference of 0 or 180°, where float32 rounding can choose the other arc).
 */
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { fixHues, inSrgbGamut, oklchInterp, srgbToOklab, srgbToOklch, type HueInterpolation, type Rgba } from '@kinema/core';
import { colorMixes, launchOracle, parseCssColor, type Oracle } from './oracle.js';

const HUES: readonly HueInterpolation[] = ['shorter', 'longer', 'increasing', 'decreasing'];
const TS = [0.1, 0.3, 0.5, 0.85];
const TOLERANCE = 1e-4;

let oracle: Oracle;
beforeAll(async () => {
  oracle = await launchOracle();
});
afterAll(async () => {
  await oracle?.close();
});

/** A small deterministic generator (no randomness between runs). */
function lcg(seed: number): () => number {
  let s = seed >>> 0;
  return () => {
    s = (Math.imul(s, 1664525) + 1013904223) >>> 0;
    return s / 2 ** 32;
  };
}

function usable(c: Rgba): boolean {
  const C = srgbToOklch(c)[1];
  return C === 0 || C > 0.025;
}

function hueTie(a: Rgba, b: Rgba): boolean {
  const h1 = srgbToOklch(a)[2];
  const h2 = srgbToOklch(b)[2];
  if (Number.isNaN(h1) || Number.isNaN(h2)) return false;
  const d = Math.abs(h1 - h2) % 360;
  return d < 0.5 || Math.abs(d - 180) < 0.5 || d > 359.5;
}

function pairs(seed: number, n: number, translucent: boolean): [Rgba, Rgba][] {
  const rnd = lcg(seed);
  const out: [Rgba, Rgba][] = [];
  const named: [Rgba, Rgba][] = [
    [[1, 0, 0, 1], [0, 0, 1, 1]],
    [[1, 1, 1, 1], [1, 0, 0, 1]],
    [[0, 0, 0, 1], [0.2, 0.8, 0.3, 1]],
    [[0.5, 0.5, 0.5, 1], [0.9, 0.6, 0.1, 1]],
    [[0, 1, 0, 1], [1, 0, 1, 1]],
    [[0.2, 0.2, 0.2, 1], [0.8, 0.8, 0.8, 1]],
  ];
  if (!translucent) out.push(...named);
  while (out.length < n) {
    const colour = (): Rgba => {
      // Some greys (exact), the rest random.
      if (rnd() < 0.1) {
        const g = Math.round(rnd() * 1000) / 1000;
        return [g, g, g, translucent ? 0.1 + 0.9 * rnd() : 1];
      }
      return [rnd(), rnd(), rnd(), translucent ? 0.1 + 0.9 * rnd() : 1];
    };
    const a = colour();
    const b = colour();
    if (usable(a) && usable(b) && !hueTie(a, b)) out.push([a, b]);
  }
  return out;
}

const css = (c: Rgba) => `color(srgb ${c[0]} ${c[1]} ${c[2]} / ${c[3]})`;

/** Chromium's oklch(L C H / α) as OKLab [L, a, b] and α. */
function chromiumLab(text: string): { lab: [number, number, number]; alpha: number; hue: number; chroma: number } {
  const p = parseCssColor(text);
  if (p.space !== 'oklch') throw new Error(`expected an oklch() serialisation, got ${text}`);
  const [L, C, H] = p.coords as [number, number, number];
  const h = Number.isNaN(H) ? 0 : (H * Math.PI) / 180;
  return { lab: [L, C * Math.cos(h), C * Math.sin(h)], alpha: p.alpha, hue: H, chroma: C };
}

interface Case {
  readonly a: Rgba;
  readonly b: Rgba;
  readonly t: number;
  readonly hue: HueInterpolation;
}

async function run(cases: readonly Case[], premultiplied: boolean): Promise<{ compared: number; outOfGamut: number; worst: number; failures: string[] }> {
  const texts = cases.map(({ a, b, t, hue }) => `color-mix(in oklch ${hue} hue, ${css(a)}, ${css(b)} ${t * 100}%)`);
  const got = await colorMixes(oracle.page, texts);
  let worst = 0;
  let compared = 0;
  let outOfGamut = 0;
  const failures: string[] = [];
  cases.forEach(({ a, b, t, hue }, i) => {
    const ours = oklchInterp({ hue, premultiplied, gamut: 'none' }).interp(t, a, b);
    const chromium = chromiumLab(got[i] as string);
    if (!inSrgbGamut(ours)) {
      // color-mix does not gamut map, so even these agree unmapped; the mapped ones are not comparable.
      outOfGamut++;
    } else {
      // In gamut, the default (gamut-mapping) dictionary gives the same colour.
      expect(oklchInterp({ hue, premultiplied }).interp(t, a, b)).toEqual(ours);
    }
    const lab = srgbToOklab(ours);
    const d = Math.hypot(lab[0] - chromium.lab[0], lab[1] - chromium.lab[1], lab[2] - chromium.lab[2]);
    compared++;
    worst = Math.max(worst, d);
    const alphaOk = Math.abs(ours[3] - chromium.alpha) <= 1e-5;
    if (!(d <= TOLERANCE) || !alphaOk) failures.push(`${texts[i]} → ${got[i]}; Kinema ${JSON.stringify(ours)} (deltaEOK ${d.toExponential(2)})`);
  });
  return { compared, outOfGamut, worst, failures };
}

function casesOf(list: readonly [Rgba, Rgba][]): Case[] {
  const cases: Case[] = [];
  for (const [a, b] of list) for (const hue of HUES) for (const t of TS) cases.push({ a, b, t, hue });
  return cases;
}

describe('oklchInterp against Chromium color-mix(in oklch … hue)', () => {
  it('opaque pairs, all four hue methods: deltaEOK within 1e-4', async () => {
    const r = await run(casesOf(pairs(11, 120, false)), false);
    console.info(`oklch oracle (opaque): ${r.compared} mixes, ${r.outOfGamut} outside sRGB, worst deltaEOK ${r.worst.toExponential(2)}`);
    expect(r.failures, r.failures.slice(0, 5).join('\n')).toEqual([]);
    expect(r.compared).toBe(120 * 16);
    // Plenty inside the gamut, where the default (mapping) dictionary is what is compared.
    expect(r.compared - r.outOfGamut).toBeGreaterThan(600);
  });

  it('translucent pairs against premultiplied: true (color-mix premultiplies)', async () => {
    const r = await run(casesOf(pairs(23, 40, true)), true);
    console.info(`oklch oracle (translucent): ${r.compared} mixes, worst deltaEOK ${r.worst.toExponential(2)}`);
    expect(r.failures, r.failures.slice(0, 5).join('\n')).toEqual([]);
  });

  it('the hue methods really differ, and a grey takes the other colour\u2019s hue', async () => {
    const red: Rgba = [1, 0, 0, 1];
    const blue: Rgba = [0, 0, 1, 1];
    const texts = HUES.map((hue) => `color-mix(in oklch ${hue} hue, ${css(red)}, ${css(blue)} 50%)`);
    texts.push(`color-mix(in oklch, ${css([1, 1, 1, 1])}, ${css(red)} 50%)`, `color-mix(in oklch longer hue, ${css([1, 1, 1, 1])}, ${css(red)} 50%)`);
    const got = (await colorMixes(oracle.page, texts)).map(chromiumLab);
    const hr = srgbToOklch(red)[2];
    const hb = srgbToOklch(blue)[2];
    HUES.forEach((hue, i) => {
      const [x, y] = fixHues(hr, hb, hue);
      const want = ((((x + y) / 2) % 360) + 360) % 360;
      expect(Math.abs((got[i] as { hue: number }).hue - want), hue).toBeLessThan(0.05);
    });
    expect(Math.abs((got[4] as { hue: number }).hue - hr)).toBeLessThan(0.05);
    expect(Math.abs((got[5] as { hue: number }).hue - (hr + 180))).toBeLessThan(0.05);
  });
});
