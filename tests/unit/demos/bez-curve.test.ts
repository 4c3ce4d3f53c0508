import { instantaneous, run, sample, withTime, type Vec3 } from '@kinema/core';
import type * as THREE from 'three';
import { describe, expect, it } from 'vitest';
import bezCurve, { base, bez, bsp, cr, curveActions, curves, curveSequences } from '../../../playground/examples/bez-curve.ts';
import { fakeStage } from './fake-stage.ts';
import { expectClose } from './helpers.ts';

// Spec §11.2: [t, bezier, bSpline, catmullRom], to 6 decimals.
const table: [number, Vec3, Vec3, Vec3][] = [
  [0, [-4, -4, 0], [-1.666667, 1.333333, 0], [-2, 4, 0]],
  [0.01, [-3.939404, -3.764768, 0], [-1.636567, 1.332539, 0], [-1.969702, 3.997616, 0]],
  [0.1, [-3.344, -2.048, 0], [-1.357333, 1.258667, 0], [-1.672, 3.776, 0]],
  [0.25, [-2.1875, -0.5, 0], [-0.864583, 0.916667, 0], [-1.09375, 2.75, 0]],
  [0.5, [0, 0, 0], [0, 0, 0], [0, 0, 0]],
  [0.75, [2.1875, 0.5, 0], [0.864583, -0.916667, 0], [1.09375, -2.75, 0]],
  [1, [4, 4, 0], [1.666667, -1.333333, 0], [2, -4, 0]],
];

describe('BezCurve.hs', () => {
  it('samples 101 points per curve on baseBy 0.01', () => {
    expect(base.length).toBe(101);
    expect(base[100]).toBe(1);
    for (const c of [bez, bsp, cr]) expect(sample(c, base)).toHaveLength(101);
    expect(sample(curves, base)).toHaveLength(101);
  });

  it('matches the spec table at t = 0, 0.01, 0.1, 0.25, 0.5, 0.75, 1', () => {
    const b = sample(bez, base);
    const s = sample(bsp, base);
    const c = sample(cr, base);
    for (const [t, vb, vs, vc] of table) {
      const i = Math.round(t * 100);
      expectClose(b[i] as Vec3, vb, 1e-6);
      expectClose(s[i] as Vec3, vs, 1e-6);
      expectClose(c[i] as Vec3, vc, 1e-6);
    }
    // Endpoints of the Bézier and the Catmull-Rom are exact.
    expect(b[0]).toEqual([-4, -4, 0]);
    expect(b[100]).toEqual([4, 4, 0]);
    expect(c[0]).toEqual([-2, 4, 0]);
  });

  it('the zipped stream nests as ((bezier, bSpline), catmullRom)', () => {
    const z = sample(curves, base);
    expect(z[25]).toEqual([[sample(bez, base)[25], sample(bsp, base)[25]], sample(cr, base)[25]]);
  });

  it('the paper\u2019s two spellings draw the same 303 vertices in the same order', () => {
    const drawnBy = (go: (rp: (v: Vec3) => () => void) => void) => {
      const out: Vec3[] = [];
      go((v) => () => out.push(v));
      return out;
    };
    const tied = drawnBy((rp) => run(withTime(curveActions(rp), instantaneous), base));
    const parallel = drawnBy((rp) => run(curveSequences(rp), base));
    expect(tied).toHaveLength(303);
    expect(parallel).toEqual(tied);
    expect(tied.slice(0, 3)).toEqual([sample(bez, base)[0], sample(bsp, base)[0], sample(cr, base)[0]]);
  });

  it('draws 303 points, at once, in the order Bézier, B-spline, Catmull-Rom', () => {
    const stage = fakeStage();
    const handle = bezCurve(stage);
    expect(handle.running).toBe(false);
    const points = stage.shown?.scene.getObjectByName('curves') as THREE.Points;
    const geometry = points.geometry;
    expect(geometry.drawRange.count).toBe(303);
    const pos = geometry.getAttribute('position');
    const b = sample(bez, base);
    const s = sample(bsp, base);
    const c = sample(cr, base);
    for (const i of [0, 1, 37, 100]) {
      expectClose([pos.getX(3 * i), pos.getY(3 * i), pos.getZ(3 * i)], b[i] as Vec3, 1e-6);
      expectClose([pos.getX(3 * i + 1), pos.getY(3 * i + 1), pos.getZ(3 * i + 1)], s[i] as Vec3, 1e-6);
      expectClose([pos.getX(3 * i + 2), pos.getY(3 * i + 2), pos.getZ(3 * i + 2)], c[i] as Vec3, 1e-6);
    }
    expect((points.material as THREE.PointsMaterial).color.getHex()).toBe(0xffffff);
  });
});
