import { sample, take } from '@kinema/core';
import * as THREE from 'three';
import { describe, expect, it } from 'vitest';
import sceneDemo, { base, rotation, sceneActions, values, zoom } from '../../../playground/examples/scene.ts';
import { fakeStage } from './fake-stage.ts';
import { expectClose } from './helpers.ts';

const rotations = Array.from({ length: 30 }, (_, k) => 12 * k);
// 45, 48, …, 90 on even frames, then 88.5, 85.5, …, 49.5 (frame 30, 46.5, is dropped by loopDropped).
const zooms = [...Array.from({ length: 16 }, (_, k) => 45 + 3 * k), ...Array.from({ length: 14 }, (_, k) => 88.5 - 3 * k)];

describe('Scene.hs', () => {
  it('one pass: 31 rotations 0..360 and the rocking zoom', () => {
    expect(base.length).toBe(31);
    expectClose(sample(rotation, base), [...rotations, 360]);
    expectClose(sample(zoom, base), [...zooms, 46.5]);
  });

  it('the loop has a 30-frame cycle: rotation 0, 12, …, 348 and zoom 45, 48, …, 90, 88.5, …, 49.5', () => {
    const v = take(values, base, 90);
    for (let k = 0; k < 90; k++) {
      expectClose(v[k]![0], rotations[k % 30]!);
      expectClose(v[k]![1], zooms[k % 30]!);
    }
    expect(v[30]).toEqual(v[0]);
    expect(v[59]).toEqual(v[29]);
  });

  it('runs the rotation before setView in every frame', () => {
    const log: string[] = [];
    const f = sceneActions((a) => log.push(`r${a}`), (z) => log.push(`z${z}`)).frames(base);
    f.at(2)();
    f.at(31)();
    expect(log).toEqual(['r24', 'z51', 'r12', 'z48']); // frame 31 is frame 1 again
  });

  it('frame k turns the scene by 12k degrees and sets the fov, whatever ran before', () => {
    const stage = fakeStage();
    const player = sceneDemo(stage);
    expect(player.length).toBe(Infinity);
    const turntable = stage.shown!.scene.getObjectByName('turntable')!;
    const camera = stage.shown!.camera as THREE.PerspectiveCamera;
    for (const k of [0, 7, 29, 30, 15, 44, 1]) {
      player.seek(k);
      expectClose(turntable.rotation.y, THREE.MathUtils.degToRad(rotations[k % 30]!));
      expectClose(camera.fov, zooms[k % 30]!);
      const m = camera.projectionMatrix.elements[5]!;
      expectClose(m, 1 / Math.tan(THREE.MathUtils.degToRad(zooms[k % 30]!) / 2), 1e-6);
    }
    expect(stage.shown!.scene.background).toBeInstanceOf(THREE.Color);
  });
});
