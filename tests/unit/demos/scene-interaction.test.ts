import { take } from '@kinema/core';
import * as THREE from 'three';
import { describe, expect, it } from 'vitest';
import sceneDemo, * as scene from '../../../playground/examples/scene.ts';
import sceneInteraction, * as inter from '../../../playground/examples/scene-interaction.ts';
import { fakeStage } from './fake-stage.ts';
import { expectClose } from './helpers.ts';

describe('SceneInteraction.hs', () => {
  it('its streams are exactly Scene\u2019s', () => {
    expect(inter.base).toEqual(scene.base);
    expect(take(inter.values, inter.base, 95)).toEqual(take(scene.values, scene.base, 95));
    const log = (out: string[]) => [(a: number) => out.push(`r${a}`), (z: number) => out.push(`z${z}`)] as const;
    const a: string[] = [];
    const b: string[] = [];
    const fa = inter.sceneActions(...log(a)).frames(inter.base);
    const fb = scene.sceneActions(...log(b)).frames(scene.base);
    for (let k = 0; k < 65; k++) {
      fa.at(k)();
      fb.at(k)();
    }
    expect(a).toEqual(b);
  });

  it('backgroundFor is proportional to x / width, clamped', () => {
    expect(inter.backgroundFor(0, 640)).toEqual([...inter.leftColour]);
    expect(inter.backgroundFor(640, 640)).toEqual([...inter.rightColour]);
    expectClose(
      inter.backgroundFor(160, 640),
      inter.leftColour.map((l, i) => l + (inter.rightColour[i]! - l) * 0.25),
      1e-12,
    );
    expect(inter.backgroundFor(-50, 640)).toEqual([...inter.leftColour]);
    expect(inter.backgroundFor(9999, 640)).toEqual([...inter.rightColour]);
    expect(() => inter.backgroundFor(10, 0)).toThrow(/backgroundFor: width must be > 0, got 0/);
  });

  it('shows the same frames as Scene', () => {
    const s1 = fakeStage();
    const s2 = fakeStage();
    const p1 = sceneDemo(s1);
    const p2 = sceneInteraction(s2);
    const t1 = s1.shown!.scene.getObjectByName('turntable')!;
    const t2 = s2.shown!.scene.getObjectByName('turntable')!;
    for (const k of [0, 3, 17, 29, 30, 41]) {
      p1.seek(k);
      p2.seek(k);
      expect(t2.rotation.y).toBe(t1.rotation.y);
      expect((s2.shown!.camera as THREE.PerspectiveCamera).fov).toBe((s1.shown!.camera as THREE.PerspectiveCamera).fov);
    }
  });

  it('dragging in X changes the background and nothing else; listeners go with the player', async () => {
    const stage = fakeStage(640, 400);
    const player = sceneInteraction(stage);
    const sc = stage.shown!.scene;
    const turntable = sc.getObjectByName('turntable')!;
    const camera = stage.shown!.camera as THREE.PerspectiveCamera;
    player.seek(7);
    const before = { frame: player.frame, rot: turntable.rotation.y, fov: camera.fov };
    const bg = () => (sc.background as THREE.Color).clone();
    const want = (x: number) => new THREE.Color().setRGB(...inter.backgroundFor(x, 640), THREE.SRGBColorSpace);

    const c0 = bg();
    stage.fakeCanvas.pointer('pointermove', 500); // not pressed: nothing happens
    expect(bg().equals(c0)).toBe(true);
    stage.fakeCanvas.pointer('pointerdown', 320);
    expect(bg().equals(want(320))).toBe(true);
    expect(stage.fakeCanvas.captured.has(1)).toBe(true);
    expect(stage.fakeCanvas.style.touchAction).toBe('none');
    stage.fakeCanvas.pointer('pointermove', 480);
    expect(bg().equals(want(480))).toBe(true);
    stage.fakeCanvas.pointer('pointerup', 480);
    stage.fakeCanvas.pointer('pointermove', 100);
    expect(bg().equals(want(480))).toBe(true);
    expect({ frame: player.frame, rot: turntable.rotation.y, fov: camera.fov }).toEqual(before);

    // The background survives frame changes: the stream never touches it.
    player.seek(12);
    expect(bg().equals(want(480))).toBe(true);

    expect(stage.fakeCanvas.listeners).toBeGreaterThan(0);
    player.dispose();
    await player.done;
    await Promise.resolve();
    expect(stage.fakeCanvas.listeners).toBe(0);
    expect(stage.fakeCanvas.style.touchAction).toBe('');
  });
});
