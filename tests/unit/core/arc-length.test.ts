/**
 * arcLength and constantSpeed: closed-form lengths (line, circle arc, helix, a slerp's angle),
 * equal distances per base step within the tolerance, ease along the curve, the kernel path,
 * and three.js's getPointAt / getSpacedPoints with arcLengthDivisions raised.
 */
import { describe, expect, test } from 'vitest';
import fc from 'fast-check';
import { CatmullRomCurve3, Vector3 } from 'three';
import {
  arcLength,
  arcLengthTable,
  baseWith,
  constantSpeed,
  ease,
  easings,
  linear,
  numberInterp,
  pointwise,
  quatAngle,
  quatFromAxisAngle,
  quatSlerp,
  sample,
  sampleInto,
  slidingWindow,
  vec2Interp,
  vec3Interp,
  type Vec3,
} from '@kinema/core';
import { expectRangeError, loopPoints } from './helpers.js';

/** A quarter circle of radius r, traversed unevenly (angle π/2 · t²). */
const arc = (r: number) => pointwise((t): readonly [number, number] => [r * Math.cos((Math.PI / 2) * t * t), r * Math.sin((Math.PI / 2) * t * t)]);
/** A helix: two turns of radius 2, rise 3, traversed unevenly. */
const helix = pointwise((t): Vec3 => {
  const a = 4 * Math.PI * (0.5 * t + 0.5 * t * t * t);
  return [2 * Math.cos(a), 2 * Math.sin(a), 3 * (0.5 * t + 0.5 * t * t * t)];
});

describe('arcLength: closed forms', () => {
  test('a straight line, a circle arc, a helix, a slerp', { timeout: 30_000 }, () => {
    expect(Math.abs(arcLength(linear(vec3Interp, [1, 2, 3], [4, 6, 15]), vec3Interp) - 13)).toBeLessThan(1e-12);
    for (const r of [0.01, 1, 100]) {
      expect(Math.abs(arcLength(arc(r), vec2Interp) - (Math.PI / 2) * r)).toBeLessThanOrEqual(1e-7 * r);
      expect(Math.abs(arcLength(arc(r), vec2Interp, { tolerance: 1e-9 * r }) - (Math.PI / 2) * r)).toBeLessThanOrEqual(1e-9 * r);
    }
    const L = Math.hypot(4 * Math.PI * 2, 3);
    expect(Math.abs(arcLength(helix, vec3Interp) - L)).toBeLessThanOrEqual(1e-7 * L);
    expect(Math.abs(arcLength(helix, vec3Interp, { tolerance: 1e-9 }) - L)).toBeLessThanOrEqual(1e-9);
    expect(Math.abs(arcLength(helix, vec3Interp, { tolerance: 1e-4 }) - L)).toBeLessThanOrEqual(1e-4);
    const q = quatFromAxisAngle([1, 1, 0], 2.5);
    expect(Math.abs(arcLength(linear(quatSlerp, [1, 0, 0, 0], q), quatSlerp) - 2.5)).toBeLessThan(1e-9);
  });
  test('the table is increasing from 0 to the length', () => {
    const tab = arcLengthTable(helix, vec3Interp);
    expect(tab.t[0]).toBe(0);
    expect(tab.t[tab.t.length - 1]).toBe(1);
    expect(tab.s[0]).toBe(0);
    expect(tab.s[tab.s.length - 1]).toBe(tab.length);
    let increasing = true;
    for (let i = 1; i < tab.t.length; i++) increasing &&= (tab.t[i] as number) > (tab.t[i - 1] as number) && (tab.s[i] as number) >= (tab.s[i - 1] as number);
    expect(increasing).toBe(true);
    expect(tab.t.length).toBeLessThan(40_000);
  });
  test('bad input', () => {
    expect(() => arcLength(linear(numberInterp, 0, 1), { interp: numberInterp.interp } as never)).toThrow(/^arcLength: the dictionary must have a metric/);
    expectRangeError(() => constantSpeed(linear(numberInterp, 0, 1), numberInterp, { tolerance: -1 }), 'constantSpeed', '-1');
    expect(() => arcLength({ frames: () => ({ length: 0, at: () => 0 }), infinite: false }, numberInterp)).toThrow(/^arcLength: x must be a pointwise stream/);
  });
});

describe('constantSpeed', () => {
  test('circle arc: the angle is linear in u, within the tolerance', () => {
    for (const tolerance of [1e-3, 1e-6, 1e-9]) {
      const x = constantSpeed(arc(1), vec2Interp, { tolerance });
      for (let i = 0; i <= 200; i++) {
        const u = i / 200;
        const [px, py] = sample(x, [u])[0] as readonly [number, number];
        const angle = Math.atan2(py, px);
        expect(Math.abs(angle - (Math.PI / 2) * u)).toBeLessThanOrEqual(tolerance);
      }
    }
  });
  test('helix: equal base steps cover equal distances (chords of a fine base), within tolerance', () => {
    const L = Math.hypot(8 * Math.PI, 3);
    const tolerance = 1e-7;
    const x = constantSpeed(helix, vec3Interp, { tolerance });
    // On a helix arc length is proportional to the height z (rise 3 of L).
    for (let i = 0; i <= 500; i++) {
      const u = i / 500;
      const p = sample(x, [u])[0] as Vec3;
      expect(Math.abs((p[2] / 3) * L - u * L)).toBeLessThanOrEqual(tolerance);
    }
  });
  test('quaternions: equal angles per step', () => {
    const q = quatFromAxisAngle([0, 1, 0], 3);
    const x = constantSpeed(ease(linear(quatSlerp, [1, 0, 0, 0], q), easings.cubicInOut), quatSlerp, { tolerance: 1e-9 });
    const v = sample(x, baseWith(30));
    for (let i = 0; i < 30; i++) expect(Math.abs(quatAngle(v[i] as never, v[i + 1] as never) - 0.1)).toBeLessThan(2e-9);
  });
  test('composes with ease: at u it is at arc length e(u)·L', () => {
    const x = ease(constantSpeed(arc(1), vec2Interp), easings.quadIn);
    fc.assert(
      fc.property(fc.double({ min: 0, max: 1, noNaN: true }), (u) => {
        const [px, py] = sample(x, [u])[0] as readonly [number, number];
        return Math.abs(Math.atan2(py, px) - (Math.PI / 2) * u * u) <= 1e-8;
      }),
    );
  });
  test('the kernel path equals the point path; a closed spline wraps with period 1', () => {
    const ps = loopPoints;
    const loop = slidingWindow(vec3Interp, ps, 'catmullRom', { alpha: 0.5, closed: true });
    const x = constantSpeed(loop, vec3Interp);
    const base = [0, 0.1, 0.25, 0.5, 0.99, 1, 1.25, -0.75];
    const out = new Float64Array(3 * base.length);
    sampleInto(x, base, out);
    const ref = sample(x, base);
    ref.forEach((p, i) => (p as Vec3).forEach((c, k) => expect(Math.abs(c - (out[3 * i + k] as number))).toBeLessThan(1e-12)));
    expect(Math.abs((ref[6] as Vec3)[0] - (ref[2] as Vec3)[0])).toBeLessThan(1e-9);
    expect(Math.abs((ref[7] as Vec3)[1] - (ref[2] as Vec3)[1])).toBeLessThan(1e-9);
  });
  test('a constant stream stays put; outside [0, 1] an open stream continues with the end slope', () => {
    expect(sample(constantSpeed(linear(numberInterp, 3, 3), numberInterp), [0, 0.5, 1])).toEqual([3, 3, 3]);
    const x = constantSpeed(linear(numberInterp, 0, 10), numberInterp);
    const [a, b] = sample(x, [-0.5, 1.5]);
    expect(a).toBeCloseTo(-5, 9);
    expect(b).toBeCloseTo(15, 9);
  });
});

describe('against three.js getPointAt / getSpacedPoints', () => {
  test('a centripetal path, open and closed: to three.js precision at 100 000 divisions', () => {
    const ps: Vec3[] = [
      [0, 0, 0],
      [1, 4, 0],
      [5, 4, 2],
      [6, 0, -1],
      [9, 1, 0],
    ];
    for (const closed of [false, true]) {
      const curve = new CatmullRomCurve3(ps.map((p) => new Vector3(...p)), closed, 'centripetal');
      curve.arcLengthDivisions = 100_000;
      const x = constantSpeed(slidingWindow(vec3Interp, ps, 'catmullRom', closed ? { alpha: 0.5, closed } : { alpha: 0.5, throughEnds: true }), vec3Interp);
      const L = curve.getLength();
      // three's length is a chord sum over 100 000 divisions: below the true length by O(h²).
      expect(Math.abs(arcLength(slidingWindow(vec3Interp, ps, 'catmullRom', closed ? { alpha: 0.5, closed } : { alpha: 0.5, throughEnds: true }), vec3Interp) - L)).toBeLessThan(1e-6 * L);
      const spaced = curve.getSpacedPoints(40);
      const mine = sample(x, baseWith(40));
      // three inverts its table linearly between chord nodes: positions agree to about L / 100 000².
      spaced.forEach((p, i) => expect(p.distanceTo(new Vector3(...(mine[i] as Vec3)))).toBeLessThan(1e-6 * L));
      for (const u of [0.123, 0.5, 0.877]) expect(curve.getPointAt(u).distanceTo(new Vector3(...(sample(x, [u])[0] as Vec3)))).toBeLessThan(1e-6 * L);
    }
  });
});
