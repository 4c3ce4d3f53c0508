import { easings, frames, take } from '@kinema/core';
import type * as THREE from 'three';
import { describe, expect, it } from 'vitest';
import easingsDemo, { base, eased, left, motion, names, right } from '../../../playground/examples/easings.ts';
import { fakeStage } from './fake-stage.ts';
import { expectClose } from './helpers.ts';

describe('Easings', () => {
  it('has one row per easing of the library', () => {
    expect(names).toHaveLength(31);
    expect(names).toContain('bounceOut');
  });

  it('each dot goes left → right with its easing on even frames, back on odd ones, and loops every 121 frames', () => {
    for (const name of names) {
      const e = easings[name];
      const m = take(motion(name), base, 243);
      expectClose(m[0]!, left, 1e-12); // sineOut and backOut give 1e-16 at 0
      expectClose(m[60]!, right, 1e-12);
      for (const k of [0, 10, 33, 60]) expectClose(m[k]!, left + (right - left) * e((2 * k) / 120), 1e-12);
      // Way back: frame 61 + j is the forward curve at the odd parameter (119 - 2j) / 120.
      for (const j of [0, 12, 59]) expectClose(m[61 + j]!, left + (right - left) * e((119 - 2 * j) / 120), 1e-12);
      expect(m[121]).toBe(m[0]);
      expect(m[242]).toBe(m[121]);
    }
  });

  it('one pass of an eased stream is the easing applied to the base', () => {
    const f = frames(eased('cubicInOut'), base);
    expectClose(f.at(30), left + (right - left) * easings.cubicInOut(0.25), 1e-12);
  });

  it('frame k puts every dot at its x', () => {
    const stage = fakeStage();
    const player = easingsDemo(stage);
    const scene = stage.shown!.scene;
    for (const k of [0, 45, 100, 121, 7]) {
      player.seek(k);
      for (const name of ['linear', 'backOut', 'elasticInOut', 'bounceIn'] as const) {
        const dot = scene.getObjectByName(name) as THREE.Mesh;
        expect(dot.position.x).toBe(frames(motion(name), base).at(k));
      }
    }
    expect([...stage.plots.keys()]).toEqual(['cubicInOut', 'backOut', 'elasticOut', 'bounceOut']);
  });
});
