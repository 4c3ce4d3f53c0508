import { sample } from '@kinema/core';
import type * as THREE from 'three';
import { describe, expect, it } from 'vitest';
import oklabRamp, { base, lightness, pairs, ramps, steps } from '../../../playground/examples/oklab-ramp.ts';
import { fakeStage } from './fake-stage.ts';
import { expectClose } from './helpers.ts';

describe('OKLab vs sRGB ramps', () => {
  it('both ramps start and end at the pair\u2019s colours', () => {
    for (let p = 0; p < pairs.length; p++) {
      const { srgb, oklab } = ramps(p);
      for (const r of [sample(srgb, base), sample(oklab, base)]) {
        expect(r).toHaveLength(steps + 1);
        expectClose(r[0]!, pairs[p]![0], 1e-9);
        expectClose(r[steps]!, pairs[p]![1], 1e-9);
      }
    }
  });

  it('the sRGB middle of black → white is 0.5 grey; in OKLab lightness is linear in t', () => {
    const bw = ramps(2);
    expectClose(sample(bw.srgb, base)[0]!, [0, 0, 0, 1]);
    expectClose(bw.srgb.point!(0.5), [0.5, 0.5, 0.5, 1], 1e-12);
    for (let p = 0; p < pairs.length; p++) {
      const [a, b] = pairs[p]!;
      const L = sample(ramps(p).oklab, base).map(lightness);
      L.forEach((l, i) => expectClose(l, lightness(a) + ((lightness(b) - lightness(a)) * i) / steps, 1e-6));
    }
  });

  it('blue → yellow: the sRGB blend dips in lightness, the OKLab blend does not', () => {
    const { srgb, oklab } = ramps(0);
    const [a, b] = pairs[0]!;
    const mid = (lightness(a) + lightness(b)) / 2;
    expect(lightness(srgb.point!(0.5))).toBeLessThan(mid - 0.03);
    expectClose(lightness(oklab.point!(0.5)), mid, 1e-6);
  });

  it('paints 160 swatches at once with the ramps\u2019 colours', () => {
    const stage = fakeStage();
    const handle = oklabRamp(stage);
    expect(handle.running).toBe(false);
    const scene = stage.shown!.scene;
    for (const [p, i] of [[0, 0], [0, 7], [3, 15], [4, 9]] as const) {
      const { srgb, oklab } = ramps(p);
      for (const [kind, s] of [['srgb', srgb], ['oklab', oklab]] as const) {
        const quad = scene.getObjectByName(`${kind} ${p} ${i}`) as THREE.Mesh;
        const got = (quad.material as THREE.MeshBasicMaterial).color.clone().convertLinearToSRGB();
        const want = sample(s, base)[i]!.slice(0, 3).map((v) => Math.min(1, Math.max(0, v)));
        expectClose([got.r, got.g, got.b], want, 1e-4); // three's sRGB ↔ linear round trip
      }
    }
    expect(stage.plots.size).toBe(2);
  });
});
