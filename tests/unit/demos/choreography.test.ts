import { cssEasing, frames, quatFromAxisAngle, stagger } from '@kinema/core';
import type * as THREE from 'three';
import { describe, expect, it } from 'vitest';
import choreography, {
  blockScore,
  blue,
  cell,
  count,
  drop,
  dropDelays,
  duration,
  fps,
  high,
  labels,
  lift,
  liftDelays,
  orange,
  times,
  turn,
  turnDelays,
} from '../../../playground/examples/choreography.ts';
import { fakeStage } from './fake-stage.ts';
import { expectClose } from './helpers.ts';

const centre = 19; // row 2, col 3 of the 5 x 8 grid
const corner = 0;

describe('Choreography', () => {
  it('the drop keyframes: falls from high, lands at 60 %, bounces to 0.5 at 80 %, rests at 0', () => {
    expect(drop.duration).toBe(1.2);
    expect(drop.point(0)).toBe(high);
    expectClose(drop.point(0.6 * 1.2), 0, 1e-12);
    expectClose(drop.point(0.8 * 1.2), 0.5, 1e-12);
    expect(drop.point(1.2)).toBe(0);
    // The fall is CSS ease-in over the first segment.
    expectClose(drop.point(0.36), high + (0 - high) * cssEasing('ease-in')(0.5), 1e-12);
    // The lift overshoots above high (cubic-bezier with y2 = 1.4) and lands on it.
    expect(Math.max(...Array.from({ length: 101 }, (_, k) => lift.point(k / 100)))).toBeGreaterThan(high);
    expect(lift.point(1)).toBe(high);
  });

  it('staggers: the drop from the centre, the turn from the end along x, the lift from the edges', () => {
    expect(dropDelays).toEqual(stagger(count, { amount: 0.9, grid: [5, 8], from: 'center' }));
    expect(Math.min(...dropDelays)).toBe(dropDelays[centre]);
    expect(Math.max(...dropDelays)).toBeCloseTo(0.9, 12);
    expect(dropDelays[corner]).toBeCloseTo(0.9, 12);
    expect(turnDelays[7]).toBe(0); // the last column turns first
    expect(turnDelays[0]).toBeCloseTo(0.64, 12);
    expect(turnDelays[8]).toBe(turnDelays[0]); // the same column, the next row
    expect(liftDelays[corner]).toBe(0); // the edges lift first
    expect(Math.max(...liftDelays)).toBeCloseTo(0.8, 12);
  });

  it('each block’s score places its clips at its label plus its stagger', () => {
    for (const i of [corner, centre, 33]) {
      const s = blockScore(i);
      expect(s.labels).toEqual(labels);
      expect(s.entries.map((e) => [e.track, e.start])).toEqual([
        ['y', labels.drop + dropDelays[i]!],
        ['turn', labels.turn + turnDelays[i]!],
        ['colour', labels.turn + turnDelays[i]!],
        ['y', labels.lift + liftDelays[i]!],
      ]);
      // Values are pure functions of time.
      const t = labels.drop + dropDelays[i]! + 0.5;
      expectClose(s.point(t).y, drop.point(0.5), 1e-12);
      const tt = labels.turn + turnDelays[i]! + 0.7;
      s.track('turn').point(tt).forEach((q, k) => expectClose(q, turn.point(0.7)[k]!, 1e-12));
      expect(s.point(labels.turn + turnDelays[i]! + 0.4 * 1.4).colour.map((c) => Math.round(c * 1e9) / 1e9)).toEqual(orange.map((c) => Math.round(c * 1e9) / 1e9));
    }
  });

  it('starts and ends hovering, blue, a half turn (which looks like none): the loop is seamless', () => {
    expect(duration).toBeCloseTo(6.2, 12);
    expect(times.length).toBe(187);
    for (let i = 0; i < count; i++) {
      const s = blockScore(i);
      expect(s.point(0).y).toBe(high);
      expect(s.point(duration).y).toBe(high);
      expect(s.point(0).colour).toEqual(blue);
      s.point(duration).colour.forEach((c, k) => expectClose(c, blue[k]!, 1e-12));
      const half = quatFromAxisAngle([0, 1, 0], Math.PI);
      s.point(duration).turn.forEach((q, k) => expectClose(q, half[k]!, 1e-12));
    }
  });

  it('frame k sets every block from its score at time k / fps', () => {
    const stage = fakeStage();
    const player = choreography(stage);
    const scene = stage.shown!.scene;
    expect(player.length).toBe(Infinity);
    for (const k of [0, 45, 60, 110, 150, 186, 186 + 60, 7]) {
      player.seek(k);
      const t = times[k % 186]!;
      expect(t).toBeCloseTo((k % 186) / fps, 12);
      for (const i of [corner, centre, 27]) {
        const block = scene.getObjectByName(`block${i}`) as THREE.Mesh;
        const v = blockScore(i).point(t);
        const [x, z] = cell(i);
        expect([block.position.x, block.position.y, block.position.z]).toEqual([x, v.y, z]);
        expectClose(block.quaternion.w, v.turn[0], 1e-12);
        expectClose(block.quaternion.y, v.turn[2], 1e-12);
      }
    }
    expect(frames(blockScore(centre).track('y'), times).length).toBe(187);
  });
});
