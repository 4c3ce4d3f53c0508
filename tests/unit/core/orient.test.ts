/** pathRotation: forward axis on the tangent, unit length, continuity through vertical tangents, periodic loops. */
import { describe, expect, test } from 'vitest';
import { baseWith, derivative, linear, pathRotation, pointwise, qmul, quatAngle, sample, slidingWindow, vec3Interp, type Quat, type Vec3 } from '@kinema/core';

/** Rotates v by the unit quaternion q. */
function rotate(q: Quat, v: Vec3): Vec3 {
  const r = qmul(qmul(q, [0, v[0], v[1], v[2]]), [q[0], -q[1], -q[2], -q[3]]);
  return [r[1], r[2], r[3]];
}
const unit = (v: readonly number[]) => {
  const n = Math.hypot(...v);
  return v.map((c) => c / n);
};

describe('pathRotation', () => {
  const loop = slidingWindow(
    vec3Interp,
    [
      [0, 0, 0],
      [4, 1, 0],
      [4, 6, 4], // a steep climb
      [4, 12, 4.001], // nearly vertical
      [0, 3, 4],
      [-3, 0, 1],
    ],
    'catmullRom',
    { alpha: 0.5, closed: true },
  );
  test('+Z follows the tangent, quaternions are unit, the frame turns only as much as the path', () => {
    const rot = pathRotation(loop);
    const base = baseWith(2000);
    const qs = sample(rot, base);
    const ts = sample(derivative(loop), base);
    let worst = 0;
    qs.forEach((q, i) => {
      expect(Math.abs(Math.hypot(...q) - 1)).toBeLessThan(1e-12);
      const z = rotate(q, [0, 0, 1]);
      unit(ts[i] as Vec3).forEach((c, k) => expect(Math.abs(c - (z[k] as number))).toBeLessThan(1e-9));
      if (i > 0) {
        // Rotation-minimising: a step turns the frame by the tangent's own turn, plus the share
        // of the loop's spread twist (tiny) and interpolation error; a flip would be about π.
        const turn = Math.acos(Math.min(1, unit(ts[i - 1] as Vec3).reduce((s, c, k) => s + c * (unit(ts[i] as Vec3)[k] as number), 0)));
        worst = Math.max(worst, quatAngle(qs[i - 1] as Quat, q) - turn);
      }
    });
    expect(worst).toBeLessThan(0.01);
  });
  test('a closed path gives a periodic rotation', () => {
    const rot = pathRotation(loop);
    const [a, b, c] = sample(rot, [0, 1, 1.3]);
    expect(quatAngle(a as Quat, b as Quat)).toBeLessThan(1e-9);
    expect(quatAngle(c as Quat, sample(rot, [0.3])[0] as Quat)).toBeLessThan(1e-9);
  });
  test('a vertical climb: lookAt with a fixed up would spin; the frame does not', () => {
    // Up the y axis through a vertical stretch and over the top.
    const path = pointwise((t): Vec3 => [Math.sin(Math.PI * t), 2 * t - 1, 0.2 * t]);
    const qs = sample(pathRotation(path), baseWith(1000));
    for (let i = 1; i < qs.length; i++) expect(quatAngle(qs[i - 1] as Quat, qs[i] as Quat)).toBeLessThan(0.02);
  });
  test('up starts the frame; -z for cameras; a straight line is a constant rotation', () => {
    const rot = sample(pathRotation(linear(vec3Interp, [0, 0, 0], [1, 0, 0])), [0, 0.5, 1]);
    for (const q of rot) {
      expect(rotate(q, [0, 1, 0]).map((c) => Math.round(c * 1e12) / 1e12 + 0)).toEqual([0, 1, 0]);
      expect(rotate(q, [0, 0, 1]).map((c) => Math.round(c * 1e12) / 1e12 + 0)).toEqual([1, 0, 0]);
    }
    const cam = sample(pathRotation(linear(vec3Interp, [0, 0, 0], [1, 0, 0]), { forward: '-z', up: [0, 0, 1] }), [0.5])[0] as Quat;
    expect(rotate(cam, [0, 0, -1]).map((c) => Math.round(c * 1e12) / 1e12 + 0)).toEqual([1, 0, 0]);
    expect(rotate(cam, [0, 1, 0]).map((c) => Math.round(c * 1e12) / 1e12 + 0)).toEqual([0, 0, 1]);
  });
  test('errors', () => {
    expect(() => pathRotation(linear(vec3Interp, [0, 0, 0], [1, 0, 0]), { up: [0, 0, 0] })).toThrow(/^pathRotation: up must be/);
    expect(() => pathRotation(linear(vec3Interp, [0, 0, 0], [1, 0, 0]), { samples: 1 })).toThrow(/^pathRotation: samples/);
  });
});
