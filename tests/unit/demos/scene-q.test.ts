import { bSplineAt, frames, qdot, qnormalize, quatSlerp, sample, type Quat } from '@kinema/core';
import * as THREE from 'three';
import { describe, expect, it } from 'vitest';
import sceneQ, { base, halfPi, orientation, points, qRotateAxisAngle } from '../../../playground/examples/scene-q.ts';
import { fakeStage } from './fake-stage.ts';
import { expectClose } from './helpers.ts';

describe('SceneQ.hs', () => {
  it('uses the paper\u2019s control points literally (halfPi = 3.14159 / 2)', () => {
    expect(halfPi).toBe(1.570795);
    expect(points).toHaveLength(7);
    expect(points[0]).toEqual([1, 0, 0, 0]);
    expect(points[4]).toEqual([halfPi, 1, 1, 0]);
    expectClose(qnormalize(points[1]!), [0.843563, 0, 0, 0.53703], 1e-6);
    expectClose(qnormalize(points[4]!), [0.743177, 0.473122, 0.473122, 0], 1e-6);
  });

  it('gives 101 unit quaternions on baseWith 100', () => {
    const q = sample(orientation, base);
    expect(q).toHaveLength(101);
    for (const v of q) expectClose(Math.sqrt(qdot(v, v)), 1, 1e-12);
  });

  it('frame 0 is (0.921342, 0.098616, 0, 0.376036): a turn of 52.789020°', () => {
    const q0 = frames(orientation, base).at(0);
    expectClose(q0, [0.921342, 0.098616, 0, 0.376036], 1e-6);
    const { axis, angle } = qRotateAxisAngle(q0);
    expectClose(THREE.MathUtils.radToDeg(angle), 52.78902, 1e-6);
    expectClose(axis, [0.098616 / Math.hypot(0.098616, 0.376036), 0, 0.376036 / Math.hypot(0.098616, 0.376036)], 1e-5);
  });

  it('splits the 101 frames 25/25/25/26 over the four windows, meeting at the junctions', () => {
    const counts = [0, 0, 0, 0];
    for (const t of base) counts[Math.min(3, Math.floor(t * 4))]! += 1;
    expect(counts).toEqual([25, 25, 25, 26]);
    const P = points as Quat[];
    for (let i = 0; i < 3; i++) {
      const end = bSplineAt(quatSlerp, 1, P[i]!, P[i + 1]!, P[i + 2]!, P[i + 3]!);
      const start = bSplineAt(quatSlerp, 0, P[i + 1]!, P[i + 2]!, P[i + 3]!, P[i + 4]!);
      expectClose(end, start, 1e-9);
      // The stream at the junction parameter is the next window's start.
      expectClose(frames(orientation, base).at(25 * (i + 1)), start, 1e-12);
    }
  });

  it('consecutive frames are close (a smooth turn, no jumps)', () => {
    const q = sample(orientation, base);
    for (let k = 1; k < q.length; k++) expect(Math.abs(qdot(q[k - 1]!, q[k]!))).toBeGreaterThan(0.995);
  });

  it('frame k sets the model to qRotate of the k-th quaternion', () => {
    const stage = fakeStage();
    const player = sceneQ(stage);
    expect(player.length).toBe(101);
    const model = stage.shown!.scene.getObjectByName('model')!;
    for (const k of [0, 50, 100, 24, 25]) {
      player.seek(k);
      const { axis, angle } = qRotateAxisAngle(frames(orientation, base).at(k));
      const want = new THREE.Quaternion().setFromAxisAngle(new THREE.Vector3(...axis), angle);
      expectClose(model.quaternion.toArray(), want.toArray(), 1e-12);
    }
  });

  it('played to the end, it holds the last frame (101 frames, once)', () => {
    const stage = fakeStage(640, 400, 30);
    const player = sceneQ(stage);
    const model = stage.shown!.scene.getObjectByName('model')!;
    player.play();
    for (let t = 0; t <= 5000; t += 1000 / 60) stage.loop.tick(t);
    expect(player.frame).toBe(100);
    expect(player.playing).toBe(false);
    const { axis, angle } = qRotateAxisAngle(frames(orientation, base).at(100));
    expectClose(model.quaternion.toArray(), new THREE.Quaternion().setFromAxisAngle(new THREE.Vector3(...axis), angle).toArray(), 1e-12);
  });

  it('qRotate of a zero axis is no turn', () => {
    expect(qRotateAxisAngle([1, 0, 0, 0])).toEqual({ axis: [1, 0, 0], angle: 0 });
  });
});
