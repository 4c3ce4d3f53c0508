import { frames, qdot, sample, take, type Quat } from '@kinema/core';
import * as THREE from 'three';
import { describe, expect, it } from 'vitest';
import cameraFlight, { base, closed, flight, keyCount, keyOrientations, keyPoints, orientation, position } from '../../../playground/examples/camera-flight.ts';
import { fakeStage } from './fake-stage.ts';
import { expectClose } from './helpers.ts';

const angleBetween = (p: Quat, q: Quat) => 2 * Math.acos(Math.min(1, Math.abs(qdot(p, q))));

describe('Camera flight', () => {
  it('closes a key list for the sliding window', () => {
    expect(closed([1, 2, 3, 4])).toEqual([4, 1, 2, 3, 4, 1, 2]);
  });

  it('the path passes through every key point (Catmull-Rom), one key every 60 frames', () => {
    const f = frames(position, base);
    expect(f.length).toBe(481);
    for (let i = 0; i < keyCount; i++) expectClose(f.at(60 * i), keyPoints[i]!, 1e-12);
    expect(f.at(480)).toEqual(f.at(0));
  });

  it('the orientations are unit quaternions that turn smoothly', () => {
    const q = sample(orientation, base);
    for (const v of q) expectClose(Math.sqrt(qdot(v, v)), 1, 1e-12);
    const steps = q.slice(1).map((v, k) => angleBetween(q[k]!, v));
    const maxStep = Math.max(...steps);
    expect(maxStep).toBeLessThan(THREE.MathUtils.degToRad(1.5));
    // C2 smoothness: the turn per frame changes by tiny amounts, also at the 8 junctions.
    for (let k = 1; k < steps.length; k++) expect(Math.abs(steps[k]! - steps[k - 1]!)).toBeLessThan(THREE.MathUtils.degToRad(0.05));
  });

  it('a B-spline of rotations smooths the keys instead of passing through them', () => {
    const q0 = frames(orientation, base).at(0);
    const off = angleBetween(q0, keyOrientations[0]!);
    expect(off).toBeGreaterThan(1e-3);
    expect(off).toBeLessThan(THREE.MathUtils.degToRad(20));
  });

  it('loops seamlessly: the lap is 480 frames and the last frame of a lap is the first', () => {
    const o = frames(orientation, base);
    expect(angleBetween(o.at(480), o.at(0))).toBeLessThan(1e-6);
    const v = take(flight, base, 961);
    expect(v[480]).toEqual(v[0]);
    expect(v[960]).toEqual(v[0]);
  });

  it('frame k places the camera at the k-th position and orientation', () => {
    const stage = fakeStage();
    const player = cameraFlight(stage);
    const camera = stage.shown!.camera;
    for (const k of [0, 123, 479, 480, 60]) {
      player.seek(k);
      const [p, [w, x, y, z]] = frames(flight, base).at(k);
      expect(camera.position.toArray()).toEqual([...p]);
      expect(camera.quaternion.toArray()).toEqual([x, y, z, w]);
    }
  });
});
