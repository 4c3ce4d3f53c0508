import { derivative, frames, qmul, quatAngle, sample, vec3Interp, type Quat, type Vec3 } from '@kinema/core';
import { CatmullRomCurve3, Vector3 } from 'three';
import { describe, expect, it } from 'vitest';
import constantSpeedFlight, { base, even, facing, keys, path } from '../../../playground/examples/constant-speed-flight.ts';
import { fakeStage } from './fake-stage.ts';

function rotate(q: Quat, v: Vec3): Vec3 {
  const r = qmul(qmul(q, [0, v[0], v[1], v[2]]), [q[0], -q[1], -q[2], -q[3]]);
  return [r[1], r[2], r[3]];
}

describe('Constant-speed flight', () => {
  it('the loop is three.js centripetal closed CatmullRomCurve3 through the keys', () => {
    const curve = new CatmullRomCurve3(keys.map((k) => new Vector3(...k)), true, 'centripetal');
    const f = frames(path, base);
    for (let i = 0; i <= 360; i += 7) {
      const ref = curve.getPoint(i / 360).toArray();
      (f.at(i) as Vec3).forEach((c, k) => expect(Math.abs(c - (ref[k] as number))).toBeLessThan(1e-12));
    }
    keys.forEach((k, i) => (frames(path, [i / keys.length]).at(0) as Vec3).forEach((c, j) => expect(c).toBeCloseTo(k[j] as number, 12)));
  });
  it('equal frames cover equal distances (within the tolerance) and the lap closes', () => {
    // The arc between frames, as the chord sum of 20 sub-steps (chord error O(h²) relative: ~1e-6 here).
    const fine = sample(even, Array.from({ length: 7201 }, (_, i) => i / 7200));
    const arcs: number[] = [];
    for (let f = 0; f < 360; f++) {
      let s = 0;
      for (let j = 20 * f; j < 20 * f + 20; j++) s += Math.hypot(fine[j + 1]![0] - fine[j]![0], fine[j + 1]![1] - fine[j]![1], fine[j + 1]![2] - fine[j]![2]);
      arcs.push(s);
    }
    const mean = arcs.reduce((a, b) => a + b, 0) / arcs.length;
    for (const a of arcs) expect(Math.abs(a - mean) / mean).toBeLessThan(2e-5);
    const v = sample(even, base);
    (v[360] as Vec3).forEach((c, k) => expect(c).toBeCloseTo((v[0] as Vec3)[k] as number, 9));
  });
  it('faces forward with no flip, and the rotation closes with the lap', () => {
    const q = sample(facing, base);
    const d = sample(derivative(even, vec3Interp), base);
    q.forEach((r, i) => {
      const z = rotate(r, [0, 0, 1]);
      const t = d[i] as Vec3;
      const n = Math.hypot(...t);
      t.forEach((c, k) => expect(Math.abs(c / n - (z[k] as number))).toBeLessThan(1e-6));
    });
    // No flip (a flip is a half turn): the sharpest bend of the loop turns the plane 0.22 rad in a frame.
    for (let i = 1; i < q.length; i++) expect(quatAngle(q[i - 1] as Quat, q[i] as Quat)).toBeLessThan(0.3);
    expect(quatAngle(q[0] as Quat, q[360] as Quat)).toBeLessThan(1e-9);
  });
  it('the scene: seeking a frame puts the plane where the stream says', () => {
    const stage = fakeStage();
    const player = constantSpeedFlight(stage);
    player.seek(90);
    const scene = stage.shown?.scene;
    const plane = scene?.getObjectByName('paper plane');
    expect(plane).toBeDefined();
    const p = frames(even, base).at(90) as Vec3;
    expect(plane?.position.toArray().map((c, k) => Math.abs(c - (p[k] as number)) < 1e-9)).toEqual([true, true, true]);
    stage.dispose();
  });
});
