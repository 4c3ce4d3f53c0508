import { frames, sample, take } from '@kinema/core';
import * as THREE from 'three';
import { describe, expect, it } from 'vitest';
import pendulum, { amplitude, angle, base, bobPosition, halfSwing, rodLength } from '../../../playground/examples/pendulum.ts';
import { fakeStage } from './fake-stage.ts';
import { expectClose } from './helpers.ts';

describe('Pendulum', () => {
  it('a half swing is harmonic: θ(t) = -A cos(πt)', () => {
    const h = sample(halfSwing, base);
    expect(h).toHaveLength(61);
    h.forEach((v, i) => expectClose(v, -amplitude * Math.cos((Math.PI * i) / 60), 1e-9));
  });

  it('swings out on even parameters and back on odd ones; the period is 61 frames', () => {
    const a = take(angle, base, 200);
    expect(a[0]).toBe(-amplitude);
    expectClose(a[30]!, amplitude, 1e-12);
    expectClose(a[15]!, 0, 1e-9);
    for (let j = 0; j < 30; j++) expectClose(a[31 + j]!, -amplitude * Math.cos((Math.PI * (59 - 2 * j)) / 60), 1e-9);
    expect(a[61]).toBe(a[0]);
    expect(a[122 + 17]).toBe(a[17]);
    // Never beyond the amplitude, and steps are small everywhere, including the turn-arounds.
    for (let k = 1; k < a.length; k++) expect(Math.abs(a[k]! - a[k - 1]!)).toBeLessThan(4);
    expect(Math.max(...a.map(Math.abs))).toBeLessThanOrEqual(amplitude + 1e-12);
  });

  it('bob position follows the angle', () => {
    expectClose(bobPosition(0), [0, -rodLength], 1e-12);
    expectClose(bobPosition(90), [rodLength, 0], 1e-12);
  });

  it('frame k sets the arm\u2019s rotation', () => {
    const stage = fakeStage();
    const player = pendulum(stage);
    const arm = stage.shown!.scene.getObjectByName('arm')!;
    for (const k of [0, 30, 45, 61, 200]) {
      player.seek(k);
      expectClose(arm.rotation.z, THREE.MathUtils.degToRad(frames(angle, base).at(k)), 1e-12);
    }
    expect(stage.plots.has('angle')).toBe(true);
  });
});
