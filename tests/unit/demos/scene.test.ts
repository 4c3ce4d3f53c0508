import { sample, take } from '@kinema/core';
import * as THREE from 'three';
import { describe, expect, it } from 'vitest';
import sceneDemo, { base, rotation, sceneActions, values, zoom } from '../../../playground/examples/scene.ts';
import { fakeStage } from './fake-stage.ts';
import { expectClose } from './helpers.ts';

/** Frames per cycle: `baseWith(180)` (the paper's 30, slowed down to 6 s per turn). */
const N = 180;
const rotations = Array.from({ length: N }, (_, k) => (360 * k) / N);
// 45 → 90 on the even parameters (N/2 + 1 frames), then back down on the odd ones; the last,
// 45 + 45/N, is dropped by loopDropped.
const zooms = [...Array.from({ length: N / 2 + 1 }, (_, k) => 45 + (45 * 2 * k) / N), ...Array.from({ length: N / 2 - 1 }, (_, j) => 45 + (45 * (N - 1 - 2 * j)) / N)];

describe('Scene.hs', () => {
  it('one pass: 181 rotations 0..360 and the rocking zoom', () => {
    expect(base.length).toBe(N + 1);
    expectClose(sample(rotation, base), [...rotations, 360]);
    expectClose(sample(zoom, base), [...zooms, 45 + 45 / N]);
  });

  it('the loop has a 180-frame cycle: rotation 0, 2, …, 358 and zoom 45, 45.5, …, 90, 89.75, …, 45.75', () => {
    const v = take(values, base, 3 * N);
    for (let k = 0; k < 3 * N; k++) {
      expectClose(v[k]![0], rotations[k % N]!);
      expectClose(v[k]![1], zooms[k % N]!);
    }
    expect(v[N]).toEqual(v[0]);
    expect(v[2 * N - 1]).toEqual(v[N - 1]);
  });

  it('runs the rotation before setView in every frame', () => {
    const log: [string, number][] = [];
    const f = sceneActions((a) => log.push(['r', a]), (z) => log.push(['z', z])).frames(base);
    f.at(2)();
    f.at(N + 1)();
    // Frame N + 1 is frame 1 again.
    expect(log.map(([k]) => k)).toEqual(['r', 'z', 'r', 'z']);
    expectClose(log.map(([, v]) => v), [4, 46, 2, 45.5]);
  });

  it('frame k turns the scene by 12k degrees and sets the fov, whatever ran before', () => {
    const stage = fakeStage();
    const player = sceneDemo(stage);
    expect(player.length).toBe(Infinity);
    const turntable = stage.shown!.scene.getObjectByName('turntable')!;
    const camera = stage.shown!.camera as THREE.PerspectiveCamera;
    for (const k of [0, 42, 179, 180, 91, 300, 1]) {
      player.seek(k);
      expectClose(turntable.rotation.y, THREE.MathUtils.degToRad(rotations[k % N]!));
      expectClose(camera.fov, zooms[k % N]!);
      const m = camera.projectionMatrix.elements[5]!;
      expectClose(m, 1 / Math.tan(THREE.MathUtils.degToRad(zooms[k % N]!) / 2), 1e-6);
    }
    expect(stage.shown!.scene.background).toBeInstanceOf(THREE.Color);
  });
});
