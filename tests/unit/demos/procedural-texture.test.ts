import { baseRotate, frames, sample, take } from '@kinema/core';
import type * as THREE from 'three';
import { describe, expect, it } from 'vitest';
import proceduralTexture, { base, paintTexture, palette, paletteColours, phase, ring, size, wave } from '../../../playground/examples/procedural-texture.ts';
import { fakeStage } from './fake-stage.ts';

const bytes = (c: readonly number[]) => [...c.slice(0, 3).map((v) => Math.round(255 * v)), 255];

describe('Procedural texture', () => {
  it('the ring has 64 parameters 0 … 63/64', () => {
    expect(ring).toHaveLength(64);
    expect(ring[0]).toBe(0);
    expect(ring[63]).toBe(63 / 64);
  });

  it('the palette passes through its four colours at quarter turns and closes', () => {
    const p = frames(palette, ring);
    for (let i = 0; i < 4; i++) {
      const got = p.at(16 * i);
      bytes(paletteColours[i]!).forEach((b, c) => expect(Math.abs((got[c] as number) - b)).toBeLessThanOrEqual(1));
    }
    expect(palette.point!(1)).toEqual(palette.point!(0));
  });

  it('phases 0..63 loop: frame 64 is frame 0', () => {
    expect(take(phase, base, 130)).toEqual([...Array.from({ length: 64 }, (_, k) => k), ...Array.from({ length: 64 }, (_, k) => k), 0, 1]);
  });

  it('row y of frame k is the palette rotated by k + wave(y); frame k + 64 equals frame k', () => {
    const t0 = paintTexture(0, new Uint8Array(size * size * 4));
    const t5 = paintTexture(5, new Uint8Array(size * size * 4));
    const t69 = paintTexture(69, new Uint8Array(size * size * 4));
    expect(t69).toEqual(t5);
    const colours = sample(palette, ring);
    for (const y of [0, 13, 40, 63]) {
      for (const x of [0, 1, 31, 63]) {
        const want0 = colours[(((x + wave(y)) % size) + size) % size]!;
        expect(Array.from(t0.subarray((y * size + x) * 4, (y * size + x) * 4 + 4))).toEqual([...want0]);
        const want5 = colours[(((x + 5 + wave(y)) % size) + size) % size]!;
        expect(Array.from(t5.subarray((y * size + x) * 4, (y * size + x) * 4 + 4))).toEqual([...want5]);
      }
    }
    // baseRotate on a pointwise stream rotates its frames.
    expect(sample(palette, baseRotate(ring, 10))).toEqual([...colours.slice(10), ...colours.slice(0, 10)]);
  });

  it('frame k repaints the texture for phase k', () => {
    const stage = fakeStage();
    const player = proceduralTexture(stage);
    const plane = stage.shown!.scene.getObjectByName('plane') as THREE.Mesh;
    const tex = (plane.material as THREE.MeshBasicMaterial).map as THREE.DataTexture;
    for (const k of [0, 20, 63, 64, 3]) {
      player.seek(k);
      expect(tex.image.data).toEqual(paintTexture(k % 64, new Uint8Array(size * size * 4)));
    }
  });
});
