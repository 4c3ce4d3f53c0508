import { frames, sample } from '@kinema/core';
import type * as THREE from 'three';
import { describe, expect, it } from 'vitest';
import simple, { barLayout, base, counts, squares } from '../../../playground/examples/simple.ts';
import { fakeStage } from './fake-stage.ts';

const expected = [0, 1, 4, 9, 16, 25, 36, 49, 64, 81, 100];

describe('Simple.hs', () => {
  it('squares 0..10 on baseWith 10: eleven values', () => {
    expect(base.length).toBe(11);
    expect(sample(counts, base)).toEqual([0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10]);
    expect(sample(squares, base)).toEqual(expected);
  });

  it('prints 0 1 4 … 100 through stage.print, in order, at once', () => {
    const stage = fakeStage();
    const handle = simple(stage);
    expect(stage.printed).toEqual(expected.map(String));
    expect(handle.running).toBe(false);
    expect(stage.renders).toBeGreaterThanOrEqual(1);
  });

  it('draws bar i with the height of the i-th square', () => {
    const stage = fakeStage();
    simple(stage);
    const scene = stage.shown?.scene as THREE.Scene;
    expect(scene).toBeTruthy();
    for (let i = 0; i <= 10; i++) {
      const bar = scene.getObjectByName(`bar${i}`) as THREE.Mesh;
      expect(bar.visible).toBe(true);
      const v = frames(squares, base).at(i);
      expect(bar.scale.y).toBe(barLayout(i, v).height);
      expect(bar.position.x).toBe(barLayout(i, v).x);
    }
    expect((scene.getObjectByName('bar10') as THREE.Mesh).scale.y).toBe(10);
  });

  it('registers a plot of the squares', () => {
    const stage = fakeStage();
    simple(stage);
    const plot = stage.plots.get('square');
    expect(plot && sample(plot.stream, plot.base ?? base)).toEqual(expected);
  });
});
