/**
 * The demo programs' values, semantics.md section 11, from pure streams (no OpenGL): BezCurve's
 * three curves, Scene's rotation and zoom, SceneQ's quaternion sliding window.
 */
import { describe, expect, test } from 'vitest';
import {
  bSpline,
  baseBy,
  baseWith,
  bezier,
  catmullRom,
  frames,
  instantaneous,
  linear,
  loopDropped,
  map,
  numberInterp,
  par,
  qdot,
  qnormalize,
  quatSlerp,
  rock,
  run,
  sample,
  slidingWindow,
  take,
  vec3Interp,
  withTime,
  zip,
  type Quat,
  type Vec3,
} from '@kinema/core';
import { expectApprox } from './helpers.js';

describe('BezCurve (section 11.2)', () => {
  const c1: Vec3 = [-4, -4, 0];
  const c2: Vec3 = [-2, 4, 0];
  const c3: Vec3 = [2, -4, 0];
  const c4: Vec3 = [4, 4, 0];
  const curves = zip(zip(bezier(vec3Interp, c1, c2, c3, c4), bSpline(vec3Interp, c1, c2, c3, c4)), catmullRom(vec3Interp, c1, c2, c3, c4));
  const table: readonly (readonly [number, Vec3, Vec3, Vec3])[] = [
    [0, [-4, -4, 0], [-1.666667, 1.333333, 0], [-2, 4, 0]],
    [1, [-3.939404, -3.764768, 0], [-1.636567, 1.332539, 0], [-1.969702, 3.997616, 0]],
    [10, [-3.344, -2.048, 0], [-1.357333, 1.258667, 0], [-1.672, 3.776, 0]],
    [25, [-2.1875, -0.5, 0], [-0.864583, 0.916667, 0], [-1.09375, 2.75, 0]],
    [50, [0, 0, 0], [0, 0, 0], [0, 0, 0]],
    [75, [2.1875, 0.5, 0], [0.864583, -0.916667, 0], [1.09375, -2.75, 0]],
    [100, [4, 4, 0], [1.666667, -1.333333, 0], [2, -4, 0]],
  ];
  const f = frames(curves, baseBy(0.01));
  test('101 frames on baseBy(0.01), three points each: 303 points', () => {
    expect(f.length).toBe(101);
    const points: Vec3[] = [];
    const rp = (v: Vec3) => () => points.push(v);
    run(withTime(map(curves, ([[b, s], c]) => () => (rp(b)(), rp(s)(), rp(c)())), instantaneous), baseBy(0.01));
    expect(points).toHaveLength(303);
    expect(points.slice(0, 3)).toEqual([[-4, -4, 0], f.at(0)[0][1], [-2, 4, 0]]);
  });
  test.each(table)('frame %d (t = k / 100)', (k, bez, bsp, cr) => {
    const [[b, s], c] = f.at(k);
    expectApprox(b, bez, 1e-6);
    expectApprox(s, bsp, 1e-6);
    expectApprox(c, cr, 1e-6);
  });
  test('BezCurveTime: 21 frames on baseWith(20)', () => {
    expect(frames(curves, baseWith(20)).length).toBe(21);
  });
});

describe('Scene (section 11.4)', () => {
  const rotation = linear(numberInterp, 0, 360);
  const zoom = rock(linear(numberInterp, 45, 90));
  const b30 = baseWith(30);
  test('one pass: 31 frames; rotation 0, 12, …, 360', () => {
    expectApprox(sample(rotation, b30), Array.from({ length: 31 }, (_, i) => 12 * i));
  });
  test('zoom: 45, 48, …, 90 (16 frames), then 88.5, 85.5, …, 46.5 (15 frames)', () => {
    const z = sample(zoom, b30);
    expect(z).toHaveLength(31);
    expectApprox(z.slice(0, 16), Array.from({ length: 16 }, (_, i) => 45 + 3 * i));
    expectApprox(z.slice(16), Array.from({ length: 15 }, (_, i) => 88.5 - 3 * i));
  });
  test('infD cycles in 30 frames: the rotation is seamless, the zoom jumps 49.5 -> 45', () => {
    const log: string[] = [];
    const s = loopDropped(
      par(
        map(rotation, (a) => () => log.push(`r${Math.round(a)}`)),
        map(zoom, (v) => () => log.push(`z${v.toFixed(1)}`)),
      ),
    );
    const f = frames(s, b30);
    expect(f.length).toBe(Infinity);
    for (let i = 28; i < 32; i++) f.at(i)();
    expect(log).toEqual(['r336', 'z52.5', 'r348', 'z49.5', 'r0', 'z45.0', 'r12', 'z48.0']);
    const r = take(loopDropped(rotation), b30, 61);
    expect(r[30]).toBe(0);
    expect(r[60]).toBe(0);
  });
});

describe('SceneQ (section 11.5)', () => {
  const halfPi = 3.14159 / 2;
  const a: Quat = [1, 0, 0, 0];
  const axes: readonly (readonly [number, number, number])[] = [[0, 0, 1], [1, 0, 0], [0, 1, 0], [1, 1, 0], [0, 1, 1], [1, 0, 1]];
  const points: Quat[] = [a, ...axes.map((ax): Quat => [halfPi, ax[0], ax[1], ax[2]])];
  const s = slidingWindow(quatSlerp, points);
  const f = sample(s, baseWith(100));
  test('norm b and norm e', () => {
    expectApprox(qnormalize(points[1]!), [0.843563, 0, 0, 0.53703], 1e-6);
    expectApprox(qnormalize(points[4]!), [0.743177, 0.473122, 0.473122, 0], 1e-6);
  });
  test('101 frames, all unit length; frame 0 and its qRotate angle', () => {
    expect(f).toHaveLength(101);
    for (const q of f) expect(Math.abs(Math.sqrt(qdot(q, q)) - 1)).toBeLessThan(1e-12);
    expectApprox(f[0], [0.921342, 0.098616, 0, 0.376036], 1e-6);
    expect(Math.abs((f[0]![0] * 180) / Math.PI - 52.78902)).toBeLessThan(1e-5);
  });
  test('junctions: segment i at u = 1 equals segment i + 1 at u = 0', () => {
    for (let i = 0; i < 3; i++) {
      const end = sample(bSpline(quatSlerp, points[i]!, points[i + 1]!, points[i + 2]!, points[i + 3]!), [1])[0]!;
      const start = sample(bSpline(quatSlerp, points[i + 1]!, points[i + 2]!, points[i + 3]!, points[i + 4]!), [0])[0]!;
      expectApprox(end, start, 1e-12);
    }
  });
});
