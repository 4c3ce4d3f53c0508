import { frames, run, sample, timerTime, withTime, type Scheduler, type Vec3 } from '@kinema/core';
import type * as THREE from 'three';
import { describe, expect, it } from 'vitest';
import bezCurveTime, { base, fps, frameActions, slot, triples, type PointsTarget } from '../../../playground/examples/bez-curve-time.ts';
import { base as stillBase, bez, bsp, cr } from '../../../playground/examples/bez-curve.ts';
import { fakeStage } from './fake-stage.ts';
import { expectClose } from './helpers.ts';

/** A fake clock: timers run when `advance` passes their due time. */
function fakeScheduler() {
  let now = 0;
  let queue: { at: number; fn: () => void; id: number }[] = [];
  let next = 1;
  const scheduler: Scheduler = {
    setTimeout(fn, ms) {
      const id = next++;
      queue.push({ at: now + ms, fn, id });
      return id;
    },
    clearTimeout(token) {
      queue = queue.filter((q) => q.id !== token);
    },
  };
  return {
    scheduler,
    get now() {
      return now;
    },
    /** Runs every due timer, in order, until the queue is empty. */
    runAll() {
      while (queue.length > 0) {
        queue.sort((a, b) => a.at - b.at);
        const q = queue.shift()!;
        now = q.at;
        q.fn();
      }
    },
  };
}

function recorder() {
  const log: { i: number; v: Vec3 }[] = [];
  const target: PointsTarget = { vertex: (i, v) => log.push({ i, v }) };
  return { log, target };
}

describe('BezCurveTime.hs', () => {
  it('has 21 frames on baseWith 20, one triple each, the same curves as BezCurve', () => {
    expect(base.length).toBe(21);
    expect(sample(slot, base)).toEqual(Array.from({ length: 21 }, (_, i) => i));
    const t = sample(triples, base);
    expect(t).toHaveLength(21);
    // baseWith 20 is every fifth value of baseBy 0.01 (up to rounding of the parameter).
    const b = sample(bez, stillBase);
    const s = sample(bsp, stillBase);
    const c = sample(cr, stillBase);
    for (let k = 0; k <= 20; k++) {
      expectClose(t[k]![0][0], b[5 * k]!, 1e-12);
      expectClose(t[k]![0][1], s[5 * k]!, 1e-12);
      expectClose(t[k]![1], c[5 * k]!, 1e-12);
    }
  });

  it('plays at 5 fps (200 ms per frame)', () => {
    expect(fps).toBe(5);
    expect(1000 / fps).toBe(200);
  });

  it('on a timer time: frames at 0, 200, …, 4000 ms and 20 flushes (FakeTime)', () => {
    const clock = fakeScheduler();
    const times: number[] = [];
    let flushes = 0;
    const red = recorder();
    const yel = recorder();
    const blu = recorder();
    const time = timerTime({ period: 1000 / fps, scheduler: clock.scheduler, onFlush: () => (flushes += 1), onFrame: () => times.push(clock.now) });
    const handle = run(withTime(frameActions(red.target, yel.target, blu.target), time), base);
    expect(times).toEqual([0]); // the first frame runs at once
    clock.runAll();
    expect(times).toEqual(Array.from({ length: 21 }, (_, k) => 200 * k));
    expect(flushes).toBe(20);
    expect(handle.running).toBe(false);
    expect(red.log.map((e) => e.i)).toEqual(Array.from({ length: 21 }, (_, k) => k));
    const t = sample(triples, base);
    expect(red.log.map((e) => e.v)).toEqual(t.map((p) => p[0][0]));
    expect(yel.log.map((e) => e.v)).toEqual(t.map((p) => p[0][1]));
    expect(blu.log.map((e) => e.v)).toEqual(t.map((p) => p[1]));
  });

  it('played on the stage at 5 fps, display frames 200 ms apart step one frame each, then it holds', () => {
    const stage = fakeStage(640, 400, fps);
    const player = bezCurveTime(stage);
    const scene = stage.shown!.scene;
    const red = scene.getObjectByName('bezier') as THREE.Points;
    player.play();
    const shown: number[] = [];
    for (let t = 0; t <= 4400; t += 100) {
      stage.loop.tick(t);
      if (t % 200 === 0) shown.push(red.geometry.drawRange.count);
    }
    // Display frames at 0, 200, …, 4000 ms show 1, 2, …, 21 points; afterwards the last frame holds.
    expect(shown).toEqual([...Array.from({ length: 21 }, (_, k) => k + 1), 21, 21]);
    expect(player.frame).toBe(20);
    expect(player.playing).toBe(false);
  });

  it('frame k shows triples 0..k in red, yellow, blue, exactly also after seeking', () => {
    const stage = fakeStage(640, 400, fps);
    const player = bezCurveTime(stage);
    expect(player.length).toBe(21);
    const scene = stage.shown!.scene;
    const objs = ['bezier', 'bSpline', 'catmullRom'].map((n) => scene.getObjectByName(n) as THREE.Points);
    expect(objs.map((o) => (o.material as THREE.PointsMaterial).color.getHex())).toEqual([0xff0000, 0xffff00, 0x0000ff]);
    const all = frames(triples, base);
    for (const k of [0, 20, 3, 11, 0, 19]) {
      player.seek(k);
      for (const o of objs) expect(o.geometry.drawRange.count).toBe(k + 1);
      for (let j = 0; j <= k; j++) {
        const pos = objs[0]!.geometry.getAttribute('position');
        expectClose([pos.getX(j), pos.getY(j), pos.getZ(j)], all.at(j)[0][0], 1e-6);
        const posB = objs[2]!.geometry.getAttribute('position');
        expectClose([posB.getX(j), posB.getY(j), posB.getZ(j)], all.at(j)[1], 1e-6);
      }
    }
  });
});
