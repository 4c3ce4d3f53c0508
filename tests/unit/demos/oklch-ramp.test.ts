import { fixHues, inSrgbGamut, linear, oklchInterp, sample, srgbToOklab, srgbToOklch } from '@kinema/core';
import type * as THREE from 'three';
import { describe, expect, it } from 'vitest';
import oklchRamp, { base, chroma, pairs, ramps, steps } from '../../../playground/examples/oklch-ramp.ts';
import { fakeStage } from './fake-stage.ts';
import { expectClose } from './helpers.ts';

describe('OKLCH vs OKLab ramps', () => {
  it('both ramps start and end at the pair\u2019s colours, and every OKLCH swatch is in gamut', () => {
    for (let p = 0; p < pairs.length; p++) {
      const { oklab, oklch } = ramps(p);
      for (const r of [sample(oklab, base), sample(oklch, base)]) {
        expect(r).toHaveLength(steps + 1);
        expect(r[0]).toEqual(pairs[p]!.a);
        expect(r[steps]).toEqual(pairs[p]!.b);
      }
      for (const c of sample(oklch, base)) expect(inSrgbGamut(c)).toBe(true);
    }
  });

  it('blue → yellow: OKLab passes near grey, OKLCH keeps its chroma (and stays in gamut by mapping)', () => {
    const { oklab, oklch } = ramps(0);
    const { a, b } = pairs[0]!;
    const mid = oklch.point!(0.5);
    expect(chroma(oklab.point!(0.5))).toBeLessThan(0.06);
    expect(chroma(mid)).toBeGreaterThan(0.12);
    // The unmapped OKLCH middle is outside sRGB; the mapped one keeps its lightness and hue.
    const raw = oklchInterp({ gamut: 'none' }).interp(0.5, a, b);
    expect(inSrgbGamut(raw)).toBe(false);
    // Lightness and hue kept up to the final clip, which moves the colour less than the JND 0.02.
    expect(Math.abs(srgbToOklab(mid)[0] - srgbToOklab(raw)[0])).toBeLessThan(0.02);
    expect(Math.abs(srgbToOklch(mid)[2] - srgbToOklch(raw)[2])).toBeLessThan(5);
  });

  it('the OKLCH hue moves evenly along its arc; white takes blue\u2019s hue; the last pair goes the long way', () => {
    for (let p = 0; p < pairs.length; p++) {
      const { a, b, hue } = pairs[p]!;
      const [x, y] = fixHues(srgbToOklch(a)[2], srgbToOklch(b)[2], hue);
      const raw = sample(linear(oklchInterp({ hue, gamut: 'none' }), a, b), base);
      const shown = sample(ramps(p).oklch, base);
      for (let i = 1; i < steps; i++) {
        const c = raw[i]!;
        if (chroma(c) < 0.02) continue;
        const want = (((x + ((y - x) * i) / steps) % 360) + 360) % 360;
        const d = Math.abs(srgbToOklch(c)[2] - want);
        expect(Math.min(d, 360 - d), `pair ${p} swatch ${i}`).toBeLessThan(1e-6);
        // Gamut mapping keeps the lightness up to its final clip (within the JND of 0.02).
        expect(Math.abs(srgbToOklab(shown[i]!)[0] - srgbToOklab(c)[0])).toBeLessThan(0.02);
      }
    }
    const [x, y] = fixHues(srgbToOklch(pairs[4]!.a)[2], srgbToOklch(pairs[4]!.b)[2], 'longer');
    expect(Math.abs(y - x)).toBeGreaterThan(300);
    const hb = srgbToOklch(pairs[3]!.b)[2];
    for (const c of sample(ramps(3).oklch, base).slice(1)) expectClose(srgbToOklch(c)[2], hb, 1e-2);
  });

  it('paints 160 swatches at once with the ramps\u2019 colours', () => {
    const stage = fakeStage();
    const handle = oklchRamp(stage);
    expect(handle.running).toBe(false);
    const scene = stage.shown!.scene;
    for (const [p, i] of [[0, 0], [0, 7], [3, 15], [4, 9]] as const) {
      const { oklab, oklch } = ramps(p);
      for (const [kind, s] of [['oklab', oklab], ['oklch', oklch]] as const) {
        const quad = scene.getObjectByName(`${kind} ${p} ${i}`) as THREE.Mesh;
        const got = (quad.material as THREE.MeshBasicMaterial).color.clone().convertLinearToSRGB();
        const want = sample(s, base)[i]!.slice(0, 3).map((v) => Math.min(1, Math.max(0, v)));
        expectClose([got.r, got.g, got.b], want, 1e-4);
      }
    }
    expect(stage.plots.size).toBe(2);
  });
});
