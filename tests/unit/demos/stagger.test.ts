import { easings, frames } from '@kinema/core';
import type * as THREE from 'three';
import { describe, expect, it } from 'vitest';
import stagger, { base, count, delay, duration, height, side, staggered } from '../../../playground/examples/stagger.ts';
import { fakeStage } from './fake-stage.ts';
import { expectClose } from './helpers.ts';

const centre = 44; // one of the four centre columns
const corner = 0;

describe('Stagger', () => {
  it('delays grow from the centre (≈0.04) to the corners (0.5)', () => {
    expect(count).toBe(100);
    expectClose(delay(corner), 0.5, 1e-12);
    expectClose(delay(side * side - 1), 0.5, 1e-12);
    expect(delay(centre)).toBeLessThan(0.06);
    for (let i = 0; i < count; i++) expect(delay(i)).toBeGreaterThanOrEqual(0);
  });

  it('a staggered column holds 0 before its delay and 1 after delay + duration', () => {
    for (const i of [centre, corner, 17]) {
      const s = staggered(i, easings.backOut);
      expect(s.point).toBeUndefined(); // withBase is not pointwise in general
      const f = frames(s, base);
      for (let k = 0; k < f.length; k++) {
        const t = base[k]!;
        const u = (t - delay(i)) / duration;
        const want = u <= 0 ? 0 : u >= 1 ? 1 : easings.backOut(u);
        expectClose(f.at(k), want, 1e-9);
      }
    }
  });

  it('one cycle: 91 frames rising, 90 falling, then it starts again at 0', () => {
    for (const i of [centre, corner]) {
      const f = frames(height(i), base);
      expect(f.length).toBe(Infinity);
      expectClose(f.at(0), 0, 1e-12);
      expectClose(f.at(90), 1, 1e-12); // every column is up at the end of the rise
      expect(f.at(181)).toBe(f.at(0));
      expect(f.at(181 + 45)).toBe(f.at(45));
    }
    // The centre rises first: a third of the way in, it is up while the corner has not moved.
    const c = frames(height(centre), base);
    const k = frames(height(corner), base);
    expect(c.at(30)).toBeGreaterThan(0.5);
    expectClose(k.at(30), 0, 1e-12);
    // Falling: the centre falls first too.
    expect(c.at(91 + 60)).toBeLessThan(k.at(91 + 60));
  });

  it('frame k sets every column\u2019s scale from its height', () => {
    const stage = fakeStage();
    const player = stagger(stage);
    const scene = stage.shown!.scene;
    for (const k of [0, 30, 90, 150, 181, 60]) {
      player.seek(k);
      for (const i of [centre, corner, 73]) {
        const column = scene.getObjectByName(`column${i}`) as THREE.Mesh;
        expectClose(column.scale.y, 0.1 + 2.5 * Math.max(0, frames(height(i), base).at(k)), 1e-12);
      }
    }
  });
});
