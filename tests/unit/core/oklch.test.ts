/**
 * OKLCH / OKLab / sRGB dictionaries with CSS Color 4 options: culori 4.0.2 as a second oracle
 * (OKLCH mixes, premultiplied alpha), a literal transliteration of CSS Color 4 §13.2 over culori's
 * conversions for gamut mapping, the hue fix-up table, and the laws of the module header.
 */
import fc from 'fast-check';
import {
  fixupHueDecreasing,
  fixupHueIncreasing,
  fixupHueLonger,
  fixupHueShorter,
  interpolate,
  interpolateWithPremultipliedAlpha,
  oklab as toCuloriOklab,
  oklch as toCuloriOklch,
  rgb as toCuloriRgb,
} from 'culori';
import {
  OKLCH_ACHROMATIC_EPSILON,
  baseWith,
  fixHues,
  gamutMapSrgb,
  inSrgbGamut,
  linear,
  oklabInterp,
  oklabInterpWith,
  oklchInterp,
  oklchToSrgb,
  sample,
  sampleInto,
  srgbInterp,
  srgbToOklab,
  srgbToOklch,
  catmullRom,
  type HueInterpolation,
  type Interp,
  type Rgba,
} from '@kinema/core';
import { describe, expect, it } from 'vitest';
import { rgba, smallDouble, unitParam } from '../arbitraries.ts';
import { metricLaws, vectorSpaceLaws } from './structure-helpers.js';

// The vector-space and metric laws of structure.ts for the option-taking dictionaries.
vectorSpaceLaws({ name: 'srgbInterp()', dict: srgbInterp(), value: rgba, scalar: smallDouble });
metricLaws({ name: 'srgbInterp()', dict: srgbInterp(), value: rgba, scalar: smallDouble });
vectorSpaceLaws({ name: 'oklabInterpWith({ premultiplied })', dict: oklabInterpWith({ premultiplied: true }), value: rgba, scalar: fc.double({ min: -1, max: 1, noNaN: true }) });
metricLaws({ name: 'oklabInterpWith({ premultiplied })', dict: oklabInterpWith({ premultiplied: true }), value: rgba, scalar: smallDouble });
// OKLCH has a metric only (hue is an angle); the law helpers take the OKLab structure's shape.
metricLaws({ name: 'oklchInterp()', dict: { ...oklabInterp, distance: oklchInterp().distance }, value: rgba, scalar: smallDouble });

const HUES: readonly HueInterpolation[] = ['shorter', 'longer', 'increasing', 'decreasing'];
const FIXUP = { shorter: fixupHueShorter, longer: fixupHueLonger, increasing: fixupHueIncreasing, decreasing: fixupHueDecreasing };

const opaque = rgba.map(([r, g, b]) => [r, g, b, 1] as Rgba);
/** Colours whose OKLCH chroma is well above both achromatic thresholds (culori has none). */
const chromatic = opaque.filter((c) => srgbToOklch(c)[1] > 0.03);
const interior = fc.double({ min: 0.001, max: 0.999, noNaN: true });

function deltaEOK(x: readonly number[], y: readonly number[]): number {
  const p = srgbToOklab([x[0]!, x[1]!, x[2]!]);
  const q = srgbToOklab([y[0]!, y[1]!, y[2]!]);
  return Math.hypot(p[0] - q[0], p[1] - q[1], p[2] - q[2]);
}

function maxDiff(x: readonly number[], y: readonly number[]): number {
  let m = 0;
  for (let i = 0; i < x.length; i++) m = Math.max(m, Math.abs(x[i]! - y[i]!));
  return m;
}

describe('conversions', () => {
  it('srgbToOklch is OKLab in polar form (culori agrees), with a powerless hue for greys', () => {
    fc.assert(
      fc.property(chromatic, (c) => {
        const [L, C, H] = srgbToOklch(c);
        const ref = toCuloriOklch({ mode: 'rgb', r: c[0], g: c[1], b: c[2] });
        // culori rounds Ottosson's matrices differently: about 1e-9 apart.
        expect(Math.abs(L - ref.l)).toBeLessThan(1e-7);
        expect(Math.abs(C - ref.c)).toBeLessThan(1e-7);
        expect(Math.abs(H - ref.h!)).toBeLessThan(1e-4);
        expect(H >= 0 && H < 360).toBe(true);
        expect(maxDiff(oklchToSrgb([L, C, H]), c)).toBeLessThan(1e-9);
      }),
    );
    for (const g of [0, 0.2, 0.5, 1]) {
      const [L, C, H] = srgbToOklch([g, g, g]);
      expect(C).toBe(0);
      expect(H).toBeNaN();
      expect(L).toBeCloseTo(srgbToOklab([g, g, g])[0], 12);
    }
    // Just above the threshold the hue is kept.
    expect(OKLCH_ACHROMATIC_EPSILON).toBe(0.000004);
    expect(srgbToOklch([0.5, 0.5, 0.5005])[2]).not.toBeNaN();
  });
});

describe('fixHues (CSS Color 4 §12.4)', () => {
  it('follows the table of each method', () => {
    expect(fixHues(10, 30)).toEqual([10, 30]);
    expect(fixHues(350, 10, 'shorter')).toEqual([350, 370]);
    expect(fixHues(10, 350, 'shorter')).toEqual([370, 350]);
    expect(fixHues(0, 180, 'shorter')).toEqual([0, 180]); // exactly 180: no change
    expect(fixHues(180, 0, 'shorter')).toEqual([180, 0]);
    expect(fixHues(10, 30, 'longer')).toEqual([370, 30]);
    expect(fixHues(30, 10, 'longer')).toEqual([30, 370]);
    expect(fixHues(30, 30, 'longer')).toEqual([30, 390]); // −180 < 0 ≤ 0: the whole way round
    expect(fixHues(200, 20, 'longer')).toEqual([200, 20]); // −180 exactly: no change
    expect(fixHues(20, 200, 'longer')).toEqual([20, 200]);
    expect(fixHues(30, 10, 'increasing')).toEqual([30, 370]);
    expect(fixHues(10, 30, 'increasing')).toEqual([10, 30]);
    expect(fixHues(10, 30, 'decreasing')).toEqual([370, 30]);
    expect(fixHues(30, 10, 'decreasing')).toEqual([30, 10]);
    expect(fixHues(-30, 400, 'shorter')).toEqual([330, 400]); // normalised to [0, 360) first
    expect(fixHues(NaN, 120, 'shorter')).toEqual([120, 120]);
    expect(fixHues(120, NaN, 'increasing')).toEqual([120, 120]);
    expect(fixHues(NaN, NaN, 'longer')).toEqual([0, 360]);
  });

  it('keeps θ2 − θ1 in each method\u2019s range', () => {
    const h = fc.integer({ min: 0, max: 359_999 }).map((k) => k / 1000);
    fc.assert(
      fc.property(h, h, (a, b) => {
        const d = (m: HueInterpolation) => {
          const [x, y] = fixHues(a, b, m);
          return y - x;
        };
        expect(Math.abs(d('shorter'))).toBeLessThanOrEqual(180);
        const l = d('longer');
        // The spec's pseudo-code sends equal hues to a difference of 360 (its range says [180, 360)).
        // b + 360 − a rounds: 359.989 + 360 − 359.989 is 360 + 6e-14, so allow one ulp of 720.
        const eps = 1.2e-13;
        expect((l > -360 && l <= -180) || (l >= 180 && l <= 360 + eps)).toBe(true);
        if (Math.abs(l - 360) <= eps) expect(a).toBe(b);
        expect(d('increasing') >= 0 && d('increasing') < 360).toBe(true);
        expect(d('decreasing') > -360 && d('decreasing') <= 0).toBe(true);
      }),
    );
  });

  it('rejects an unknown method', () => {
    expect(() => fixHues(0, 1, 'clockwise' as HueInterpolation)).toThrow(/^fixHues: hue must be .*"clockwise"/);
  });
});

describe('oklchInterp', () => {
  it('equals culori\u2019s OKLCH interpolation for every hue method (chromatic colours, no mapping)', () => {
    for (const hue of HUES) {
      const I = oklchInterp({ hue, gamut: 'none' });
      fc.assert(
        fc.property(chromatic, chromatic, interior, (a, b, t) => {
          const [, , h1] = srgbToOklch(a);
          const [, , h2] = srgbToOklch(b);
          // culori keeps equal hues in 'longer' (CSS goes round), and ties at ±180 are arbitrary.
          fc.pre(Math.abs(h1 - h2) > 1e-6 && Math.abs(Math.abs(h1 - h2) - 180) > 1e-6);
          const f = interpolate([{ mode: 'rgb', r: a[0], g: a[1], b: a[2] }, { mode: 'rgb', r: b[0], g: b[1], b: b[2] }], 'oklch', {
            h: { fixup: FIXUP[hue] },
          });
          const ref = toCuloriRgb(f(t));
          // culori derives its OKLab matrices differently (about 3e-8 apart in OKLab), which the
          // sRGB transfer curve amplifies to about 2e-6 in sRGB: compared in OKLab.
          expect(deltaEOK(I.interp(t, a, b), [ref.r, ref.g, ref.b])).toBeLessThan(1e-6);
        }),
        { numRuns: 200 },
      );
    }
  });

  it('takes the other colour\u2019s hue when one is achromatic', () => {
    const red: Rgba = [1, 0, 0, 1];
    const [, C, H] = srgbToOklch(red);
    for (const hue of ['shorter', 'increasing', 'decreasing'] as const) {
      for (const grey of [[1, 1, 1, 1], [0, 0, 0, 1], [0.4, 0.4, 0.4, 1]] as Rgba[]) {
        const I = oklchInterp({ hue, gamut: 'none' });
        for (const t of [0.25, 0.5, 0.9]) {
          const got = srgbToOklch(I.interp(t, grey, red));
          expect(got[2]).toBeCloseTo(H, 9);
          expect(got[1]).toBeCloseTo(C * t, 9);
          const back = srgbToOklch(I.interp(t, red, grey));
          expect(back[2]).toBeCloseTo(H, 9);
        }
      }
    }
    // 'longer' sends equal hues the whole way round, as CSS does: half-way is the opposite hue.
    const mid = srgbToOklch(oklchInterp({ hue: 'longer', gamut: 'none' }).interp(0.5, [1, 1, 1, 1], red));
    expect(mid[2]).toBeCloseTo(H + 180, 9);
    // Two greys: the hue is missing on both sides and the mix is grey.
    const g = oklchInterp({ gamut: 'none' }).interp(0.3, [0.2, 0.2, 0.2, 1], [0.9, 0.9, 0.9, 1]);
    expect(srgbToOklch(g)[1]).toBe(0);
    expect(Math.abs(g[0] - g[1]) + Math.abs(g[1] - g[2])).toBeLessThan(1e-6);
  });

  it('goes the chosen way round: red → blue', () => {
    const red: Rgba = [1, 0, 0, 1];
    const blue: Rgba = [0, 0, 1, 1];
    const h = (hue: HueInterpolation) => srgbToOklch(oklchInterp({ hue, gamut: 'none' }).interp(0.5, red, blue))[2];
    const hr = srgbToOklch(red)[2];
    const hb = srgbToOklch(blue)[2];
    expect(h('shorter')).toBeCloseTo((hr + 360 + hb) / 2, 6); // through magenta, about 326.6
    expect(h('longer')).toBeCloseTo((hr + hb) / 2, 6); // through green, about 146.6
    expect(h('increasing')).toBeCloseTo((hr + hb) / 2, 6);
    expect(h('decreasing')).toBeCloseTo((hr + 360 + hb) / 2, 6);
    expect(h('shorter')).toBeCloseTo(326.643, 2);
  });
});

describe('premultiplied alpha (CSS Color 4 §12.3)', () => {
  const translucent = rgba.filter((c) => srgbToOklch(c)[1] > 0.03 && c[3] > 0.01);
  it('matches culori\u2019s premultiplied interpolation in sRGB and OKLab', () => {
    // (culori premultiplies the hue too, which CSS does not: OKLCH is checked by hand below.)
    const cases: [string, Interp<Rgba>][] = [
      ['rgb', srgbInterp({ premultiplied: true, gamut: 'none' })],
      ['oklab', oklabInterpWith({ premultiplied: true, gamut: 'none' })],
    ];
    for (const [mode, I] of cases) {
      fc.assert(
        fc.property(translucent, translucent, interior, (a, b, t) => {
          fc.pre(Math.abs(Math.abs(srgbToOklch(a)[2] - srgbToOklch(b)[2]) - 180) > 1e-6);
          const f = interpolateWithPremultipliedAlpha(
            [
              { mode: 'rgb', r: a[0], g: a[1], b: a[2], alpha: a[3] },
              { mode: 'rgb', r: b[0], g: b[1], b: b[2], alpha: b[3] },
            ],
            mode,
          );
          const ref = toCuloriRgb(f(t));
          const got = I.interp(t, a, b);
          expect(deltaEOK(got, [ref.r, ref.g, ref.b])).toBeLessThan(1e-6);
          expect(Math.abs(got[3] - (ref.alpha ?? 1))).toBeLessThan(1e-15);
        }),
        { numRuns: 150 },
      );
    }
  });

  it('OKLCH: L and C premultiplied, the hue not', () => {
    const I = oklchInterp({ premultiplied: true, gamut: 'none' });
    fc.assert(
      fc.property(translucent, translucent, interior, (a, b, t) => {
        const [L1, C1, h1] = srgbToOklch(a);
        const [L2, C2, h2] = srgbToOklch(b);
        const [x, y] = fixHues(h1, h2);
        const alpha = a[3] + (b[3] - a[3]) * t;
        const L = (L1 * a[3] * (1 - t) + L2 * b[3] * t) / alpha;
        const C = (C1 * a[3] * (1 - t) + C2 * b[3] * t) / alpha;
        const want = oklchToSrgb([L, C, x + (y - x) * t]);
        const got = I.interp(t, a, b);
        expect(maxDiff(got.slice(0, 3), want)).toBeLessThan(1e-9);
        expect(got[3]).toBeCloseTo(alpha, 14);
      }),
      { numRuns: 150 },
    );
  });

  it('a transparent colour gives only its hue: the other colour\u2019s components hold', () => {
    const I = oklabInterpWith({ premultiplied: true, gamut: 'none' });
    const got = I.interp(0.3, [1, 0, 0, 0], [0, 0.5, 1, 1]);
    expect(maxDiff(got.slice(0, 3), [0, 0.5, 1])).toBeLessThan(1e-9);
    expect(got[3]).toBeCloseTo(0.3, 15);
    // Both transparent: the un-premultiplied value is the premultiplied one (all 0).
    expect(srgbInterp({ premultiplied: true }).interp(0.5, [1, 0, 0, 0], [0, 0, 1, 0])).toEqual([0, 0, 0, 0]);
    // The endpoints stay exact (CSS would give transparent black for a fully transparent one).
    expect(oklchInterp({ premultiplied: true }).interp(0, [1, 0, 0, 0], [0, 0, 1, 1])).toEqual([1, 0, 0, 0]);
    // Not premultiplied, the transparent colour's own colour shows half-way.
    const plain = srgbInterp({ gamut: 'none' }).interp(0.5, [1, 0, 0, 0], [0, 0, 1, 1]);
    expect(plain).toEqual([0.5, 0, 0.5, 0.5]);
  });
});

/** CSS Color 4 §13.2 step by step, in OKLCH with trigonometry, over culori's conversions. */
function specGamutMap(c: readonly [number, number, number]): [number, number, number] {
  const toRgb = (l: number, ch: number, h: number) => {
    const r = toCuloriRgb({ mode: 'oklch', l, c: ch, h });
    return [r.r, r.g, r.b] as [number, number, number];
  };
  const inGamut = (x: readonly number[]) => x.every((v) => v >= 0 && v <= 1);
  const clip = (x: readonly number[]) => x.map((v) => Math.min(1, Math.max(0, v))) as [number, number, number];
  const delta = (x: readonly number[], l: number, ch: number, h: number) => {
    const p = toCuloriOklab({ mode: 'rgb', r: x[0]!, g: x[1]!, b: x[2]! });
    const q = toCuloriOklab({ mode: 'oklch', l, c: ch, h });
    return Math.hypot(p.l - q.l, p.a - q.a, p.b - q.b);
  };
  const o = toCuloriOklch({ mode: 'rgb', r: c[0], g: c[1], b: c[2] });
  const h = o.h ?? 0;
  if (o.l >= 1) return [1, 1, 1];
  if (o.l <= 0) return [0, 0, 0];
  if (inGamut(c)) return [c[0], c[1], c[2]];
  let clipped = clip(toRgb(o.l, o.c, h));
  let E = delta(clipped, o.l, o.c, h);
  if (E < 0.02) return clipped;
  let min = 0;
  let max = o.c;
  let minInGamut = true;
  while (max - min > 0.0001) {
    const chroma = (min + max) / 2;
    const current = toRgb(o.l, chroma, h);
    if (minInGamut && inGamut(current)) {
      min = chroma;
      continue;
    }
    clipped = clip(current);
    E = delta(clipped, o.l, chroma, h);
    if (E < 0.02) {
      if (0.02 - E < 0.0001) return clipped;
      minInGamut = false;
      min = chroma;
    } else {
      max = chroma;
    }
  }
  return clipped;
}

describe('gamut mapping (CSS Color 4 §13.2)', () => {
  const wide = fc.tuple(
    fc.double({ min: -0.5, max: 1.5, noNaN: true }),
    fc.double({ min: -0.5, max: 1.5, noNaN: true }),
    fc.double({ min: -0.5, max: 1.5, noNaN: true }),
    unitParam,
  );
  it('equals a literal transliteration of the algorithm, and lands in gamut', () => {
    // The two conversions differ by about 1e-8, so the results agree to 1e-6 (8e-8 seen), unless
    // a bisection step lands within that of a threshold and the searches part: allow 1 %.
    let runs = 0;
    let parted = 0;
    fc.assert(
      fc.property(wide, (c) => {
        const got = gamutMapSrgb(c);
        expect(inSrgbGamut(got)).toBe(true);
        expect(got[3]).toBe(c[3]);
        const ref = specGamutMap([c[0], c[1], c[2]]);
        runs++;
        if (maxDiff(got.slice(0, 3), ref) > 1e-6) parted++;
      }),
      { numRuns: 500 },
    );
    expect(runs).toBe(500);
    expect(parted).toBeLessThanOrEqual(5);
  });

  it('keeps in-gamut colours, and maps the lightness ends to white and black', () => {
    fc.assert(
      fc.property(rgba, (c) => {
        expect(gamutMapSrgb(c)).toEqual(c);
        expect(gamutMapSrgb(c, 'clip')).toEqual(c);
      }),
    );
    expect(gamutMapSrgb([1.5, 1.2, 1.3, 0.5])).toEqual([1, 1, 1, 0.5]);
    expect(gamutMapSrgb([-0.2, -0.1, -0.3, 1])).toEqual([0, 0, 0, 1]);
    expect(gamutMapSrgb([1.2, 0.5, -0.1, 2], 'clip')).toEqual([1, 0.5, 0, 1]);
    expect(() => gamutMapSrgb([0, 0, 0, 1], 'squash' as 'css')).toThrow(/^gamutMapSrgb: method must be/);
  });

  it('reduces chroma, keeping lightness and hue, within the JND of the clipped colour', () => {
    // A vivid OKLCH green beyond sRGB: oklch(0.8 0.3 140).
    const out: Rgba = [...oklchToSrgb([0.8, 0.3, 140]), 1] as Rgba;
    expect(inSrgbGamut(out)).toBe(false);
    const got = gamutMapSrgb(out);
    const [L, C, H] = srgbToOklch(got);
    expect(Math.abs(L - 0.8)).toBeLessThan(0.02);
    expect(Math.abs(H - 140)).toBeLessThan(3);
    expect(C).toBeLessThan(0.3);
    expect(deltaEOK(got, oklchToSrgb([0.8, C, 140]))).toBeLessThan(0.02);
    // Clipping alone keeps neither: its hue turns further.
    expect(Math.abs(srgbToOklch(gamutMapSrgb(out, 'clip'))[2] - 140)).toBeGreaterThan(Math.abs(H - 140));
  });
});

describe('the dictionaries', () => {
  const all: [string, Interp<Rgba>][] = [
    ...HUES.map((hue) => [`oklch ${hue}`, oklchInterp({ hue })] as [string, Interp<Rgba>]),
    ['oklch premultiplied none', oklchInterp({ premultiplied: true, gamut: 'none' })],
    ['oklab', oklabInterpWith()],
    ['oklab clip premultiplied', oklabInterpWith({ gamut: 'clip', premultiplied: true })],
    ['srgb', srgbInterp()],
    ['srgb none', srgbInterp({ gamut: 'none' })],
  ];
  const anyT = fc.double({ min: -1, max: 2, noNaN: true });

  it('endpoints exact; interpInto (also in place), prepare and prepareFill agree with interp', () => {
    for (const [name, I] of all) {
      fc.assert(
        fc.property(rgba, rgba, anyT, (a, b, t) => {
          expect(I.interp(0, a, b), name).toEqual(a);
          expect(I.interp(1, a, b), name).toEqual(b);
          const want = I.interp(t, a, b);
          expect(I.prepare!(a, b)(t)).toEqual(want);
          const out: [number, number, number, number] = [9, 9, 9, 9];
          expect(I.interpInto!(out, t, a, b)).toBe(out);
          expect(out).toEqual(want);
          const a2: [number, number, number, number] = [...a];
          I.interpInto!(a2, t, a2, b);
          expect(a2).toEqual(want);
          const b2: [number, number, number, number] = [...b];
          I.interpInto!(b2, t, a, b2);
          expect(b2).toEqual(want);
          const pi: [number, number, number, number] = [7, 7, 7, 7];
          expect(I.prepareInto!(a, b)(pi, t)).toBe(pi);
          expect(pi).toEqual(want);
          const { width, fill } = I.prepareFill!(a, b);
          expect(width).toBe(4);
          const buf = new Float64Array(12);
          fill([0, t, 1], buf, 0, 4);
          expect(Array.from(buf)).toEqual([...a, ...want, ...b]);
        }),
        { numRuns: 60 },
      );
    }
  });

  it('identity: interp(t, a, a) is a (all but longer), in gamut when mapping', () => {
    for (const [name, I] of all) {
      fc.assert(
        fc.property(rgba, anyT, (a, t) => {
          const got = I.interp(t, a, a);
          if (!name.includes('none')) expect(inSrgbGamut(got) && got[3] >= 0 && got[3] <= 1, name).toBe(true);
          const lab = srgbToOklab(a);
          if (name.includes('premultiplied') && a[3] < 1e-100) {
            // Transparent: the un-premultiplied value is the premultiplied one, transparent black
            // (and an alpha near underflow loses the colour in premultiplying).
            if (a[3] === 0 && t !== 0 && t !== 1) expect(maxDiff(got, [0, 0, 0, 0]), name).toBe(0);
          } else if (name.startsWith('oklch') && Math.hypot(lab[1], lab[2]) <= OKLCH_ACHROMATIC_EPSILON) {
            // Powerless hue: the colour comes back as its grey (chroma set to 0, as CSS does).
            expect(deltaEOK(got, a), name).toBeLessThan(OKLCH_ACHROMATIC_EPSILON + 1e-9);
          } else if (name !== 'oklch longer') expect(maxDiff(got, a), name).toBeLessThan(1e-9);
        }),
        { numRuns: 80 },
      );
    }
  });

  it('with gamut mapping, every result is in gamut (extrapolating, and through splines)', () => {
    for (const [name, I] of all.filter(([n]) => !n.includes('none'))) {
      fc.assert(
        fc.property(rgba, rgba, anyT, (a, b, t) => {
          const c = I.interp(t, a, b);
          expect(inSrgbGamut(c) && c[3] >= 0 && c[3] <= 1, `${name} ${JSON.stringify(c)}`).toBe(true);
        }),
        { numRuns: 100 },
      );
    }
    // The case: an OKLab Catmull-Rom that overshoots. Unmapped it leaves [0, 1]; mapped it does not.
    const keys: Rgba[] = [[0, 0, 1, 1], [1, 0, 0, 1], [0, 1, 0, 1], [1, 1, 0, 1]];
    const raw = sample(catmullRom(oklabInterp, ...(keys as [Rgba, Rgba, Rgba, Rgba])), baseWith(20));
    expect(raw.some((c) => !inSrgbGamut(c))).toBe(true);
    const mapped = sample(catmullRom(oklabInterpWith(), ...(keys as [Rgba, Rgba, Rgba, Rgba])), baseWith(20));
    expect(mapped.every((c) => inSrgbGamut(c))).toBe(true);
    expect(maxDiff(mapped[0]!, keys[1]!)).toBeLessThan(1e-12);
    expect(maxDiff(mapped[20]!, keys[2]!)).toBeLessThan(1e-12);
  });

  it('an in-gamut result is not changed by mapping; gamut none is oklabInterp', () => {
    fc.assert(
      fc.property(rgba, rgba, interior, (a, b, t) => {
        for (const hue of HUES) {
          const raw = oklchInterp({ hue, gamut: 'none' }).interp(t, a, b);
          if (inSrgbGamut(raw)) expect(oklchInterp({ hue }).interp(t, a, b)).toEqual(raw);
          // Mapping the OKLab result or its sRGB form differ by rounding only.
          else expect(maxDiff(oklchInterp({ hue }).interp(t, a, b), gamutMapSrgb(raw))).toBeLessThan(1e-9);
        }
        const lab = oklabInterpWith({ gamut: 'none' }).interp(t, a, b);
        expect(maxDiff(lab, oklabInterp.interp(t, a, b))).toBeLessThan(1e-12);
        expect(oklabInterpWith({ gamut: 'clip' }).interp(t, a, b)).toEqual(gamutMapSrgb(lab, 'clip'));
      }),
      { numRuns: 100 },
    );
  });

  it('linear streams take the bulk kernel: sampleInto writes what sample gives', () => {
    const x = linear(oklchInterp({ hue: 'longer' }), [0.9, 0.2, 0.1, 1], [0.1, 0.3, 0.9, 0.5]);
    const b = baseWith(10);
    const out = new Float64Array(44);
    sampleInto(x, b, out);
    expect(Array.from(out)).toEqual(sample(x, b).flat());
  });

  it('carry the structure of their space: sRGB componentwise, OKLab in OKLab, OKLCH a metric only', () => {
    const s = srgbInterp({ premultiplied: true });
    const l = oklabInterpWith();
    const c = oklchInterp({ hue: 'longer' });
    fc.assert(
      fc.property(rgba, rgba, (a, b) => {
        expect(s.add(a, b)).toEqual([a[0] + b[0], a[1] + b[1], a[2] + b[2], a[3] + b[3]]);
        expect(s.distance(a, b)).toBeCloseTo(Math.hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2], a[3] - b[3]), 12);
        expect(l.scale(0.5, a)).toEqual(oklabInterp.scale(0.5, a));
        expect(l.distance(a, b)).toBe(oklabInterp.distance(a, b));
        expect(c.distance(a, b)).toBe(oklabInterp.distance(a, b));
        // The vector space is exact: no gamut mapping of its results.
        expect(l.add(a, b)).toEqual(oklabInterp.add(a, b));
      }),
      { numRuns: 50 },
    );
    expect('add' in c).toBe(false);
  });

  it('rejects bad options at construction', () => {
    expect(() => oklchInterp({ hue: 'up' as HueInterpolation })).toThrow(/^oklchInterp: hue must be .*"up"/);
    expect(() => oklchInterp({ gamut: 'fit' as 'css' })).toThrow(/^oklchInterp: gamut must be 'css', 'clip' or 'none', got "fit"/);
    expect(() => srgbInterp({ premultiplied: 1 as unknown as boolean })).toThrow(/^srgbInterp: premultiplied must be a boolean, got 1/);
    expect(() => oklabInterpWith({ hue: 'longer' } as never)).toThrow(TypeError);
    expect(() => oklabInterpWith(null as never)).toThrow(/^oklabInterpWith: options must be an object, got null/);
  });
});
