/**
 * Reduced motion in frameTime and createStage, with an injected media query: the default policy
 * (follow `prefers-reduced-motion: reduce`, jump to the end state, keep the run's timing), the
 * other policies, a stage-wide override, and a single stream's own reduced form (onReducedMotion).
 */
import { afterEach, describe, expect, test } from 'vitest';
import fc from 'fast-check';
import { baseWith, linear, loopDropped, map, numberInterp, onReducedMotion, reduceMotion, run, withTime, type FramePolicy } from '@kinema/core';
import type { WebGLRenderer } from 'three';
import { createStage, frameTime, prefersReducedMotion, type FrameTimeOptions, type StageOptions } from '@kinema/webgl';
import { FakeLoop, FakeWindow } from './helpers.js';

/** Runs `linear(0, n)` on `baseWith(n)` at 10 fps; records the values its actions set and the end times. */
function runValues(n: number, options: Omit<FrameTimeOptions, 'loop'>) {
  const loop = new FakeLoop();
  const values: number[] = [];
  const ends: number[] = [];
  const player = run(withTime(map(linear(numberInterp, 0, n), (v) => () => void values.push(v)), frameTime({ loop, fps: 10, ...options })), baseWith(n));
  player.on('end', () => void ends.push(loop.now));
  const play = (untilMs: number) => {
    for (let t = 0; t <= untilMs; t += 100) loop.at(t);
  };
  return { loop, values, ends, player, play };
}

const saved = Object.getOwnPropertyDescriptor(globalThis, 'matchMedia');
afterEach(() => {
  if (saved) Object.defineProperty(globalThis, 'matchMedia', saved);
  else delete (globalThis as { matchMedia?: unknown }).matchMedia;
});

describe('frameTime honours prefers-reduced-motion by default', () => {
  test("the page's query (read at each run): reduce → the end state at once, 'end' on time; no-preference → as written", () => {
    const win = new FakeWindow();
    Object.defineProperty(globalThis, 'matchMedia', { configurable: true, value: (q: string) => win.matchMedia(q) });
    win.reduce = true;
    const r = runValues(10, {});
    expect(r.player.reducedMotion).toBe(true);
    expect(r.values).toEqual([10]); // the end value is shown first
    r.play(1100);
    expect(new Set(r.values)).toEqual(new Set([10]));
    expect(r.ends).toEqual([1100]); // 11 frames at 10 fps, as without reduced motion
    win.reduce = false;
    const s = runValues(10, {});
    expect(s.player.reducedMotion).toBe(false);
    s.play(1100);
    expect(s.values).toEqual([0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10]);
    expect(s.ends).toEqual([1100]);
  });
  test('an injected query (prefersReducedMotion(win)) and an explicit false', () => {
    const win = new FakeWindow();
    win.reduce = true;
    expect(runValues(4, { reducedMotion: prefersReducedMotion(win) }).values).toEqual([4]);
    const off = runValues(4, { reducedMotion: false });
    off.play(400);
    expect(off.values).toEqual([0, 1, 2, 3, 4]);
    expect(win.mediaListeners.size).toBe(0); // the query is read, not watched
  });
});

describe('policies', () => {
  test('hold, shorten and none', () => {
    const hold = runValues(10, { reducedMotion: true, reducedMotionPolicy: { kind: 'hold', at: 0.5 } });
    hold.play(1100);
    expect(new Set(hold.values)).toEqual(new Set([5]));
    expect(hold.ends).toEqual([1100]);
    const short = runValues(10, { reducedMotion: true, reducedMotionPolicy: { kind: 'shorten', by: 5 } });
    expect(short.player.length).toBe(3);
    short.play(300);
    expect(short.values).toEqual([0, 5, 10]);
    expect(short.ends).toEqual([300]);
    const none = runValues(3, { reducedMotion: true, reducedMotionPolicy: { kind: 'none' } });
    none.play(300);
    expect(none.values).toEqual([0, 1, 2, 3]);
    // Precedence: a given reducedMotionFrame over the policy (even 'none').
    const framed = runValues(3, { reducedMotion: true, reducedMotionPolicy: { kind: 'none' }, reducedMotionFrame: 2 });
    framed.play(300);
    expect(new Set(framed.values)).toEqual(new Set([2]));
  });
  test("precedence: the stream's own reduced form over reducedMotionFrame", () => {
    const loop = new FakeLoop();
    const log: string[] = [];
    const x = map(linear(numberInterp, 0, 4), (v) => () => void log.push(`x${v}`));
    const own = map(linear(numberInterp, 0, 4), (v) => () => void log.push(`own${v}`));
    run(withTime(onReducedMotion(x, own), frameTime({ loop, reducedMotion: true, reducedMotionFrame: 3 })), baseWith(4));
    expect(log).toEqual(['own0']);
  });
  test('property: a reduced run plays reduceMotion(x, policy) on the same base, frame for frame', () => {
    const policy: fc.Arbitrary<FramePolicy> = fc.oneof(
      fc.constant({ kind: 'jump' } as const),
      fc.double({ min: 0, max: 1, noNaN: true }).map((at) => ({ kind: 'hold', at }) as const),
      fc.double({ min: 1, max: 20, noNaN: true }).map((by) => ({ kind: 'shorten', by }) as const),
    );
    fc.assert(
      fc.property(fc.integer({ min: 1, max: 40 }), policy, (n, p) => {
        const x = linear(numberInterp, -3, n);
        const loop = new FakeLoop();
        const seen: number[] = [];
        const player = run(withTime(map(x, (v) => () => void seen.push(v)), frameTime({ loop, fps: 10, reducedMotion: true, reducedMotionPolicy: p })), baseWith(n));
        const want = reduceMotion(x, p).frames(baseWith(n));
        expect(player.length).toBe(want.length);
        for (let k = 0; k < want.length; k++) {
          player.seek(k);
          expect(seen.at(-1)).toBe(want.at(k));
        }
      }),
      { numRuns: 100 },
    );
  });
  test('an infinite stream holds reducedMotionFrame (default 0) and does not start its loop', () => {
    const loop = new FakeLoop();
    const values: number[] = [];
    const time = frameTime({ loop, fps: 10, reducedMotion: true });
    const spin = map(loopDropped(linear(numberInterp, 0, 4)), (v) => () => void values.push(v));
    const p = run(withTime(spin, time), baseWith(4));
    expect(values).toEqual([0]);
    expect(p.playing).toBe(false);
    expect(loop.running).toBe(false);
    const q = run(withTime(spin, frameTime({ loop, reducedMotion: true, reducedMotionFrame: 2 })), baseWith(4));
    q.seek(7);
    expect(values).toEqual([0, 2, 2]);
  });
  test('a bad policy is refused when the time is made', () => {
    const loop = new FakeLoop();
    expect(() => frameTime({ loop, reducedMotionPolicy: { kind: 'shorten', by: 0 } })).toThrow(/^frameTime: reducedMotionPolicy is not a policy \(reduceFrames: policy\.by must be >= 1 .*got 0\)/);
    expect(() => frameTime({ loop, reducedMotionPolicy: 'jump' as never })).toThrow(TypeError);
    expect(() => frameTime({ loop, reducedMotionPolicy: { kind: 'amplitude' } as never })).toThrow(/^frameTime: reducedMotionPolicy is not a policy .*"amplitude"/);
  });
});

describe('overrides', () => {
  class FakeRenderer {
    renders = 0;
    setPixelRatio(): void {}
    setSize(): void {}
    render(): void {
      this.renders += 1;
    }
    setAnimationLoop(): void {}
    dispose(): void {}
  }
  const stageOn = (win: FakeWindow, time: StageOptions['time'], loop = new FakeLoop()) => ({
    loop,
    stage: createStage({ clientWidth: 10, clientHeight: 10 } as unknown as HTMLCanvasElement, {
      renderer: new FakeRenderer() as unknown as WebGLRenderer,
      loop,
      time: { fps: 10, reducedMotion: prefersReducedMotion(win), ...time },
    }),
  });

  test("a stage with no reduced-motion options follows the page's query", () => {
    const win = new FakeWindow();
    Object.defineProperty(globalThis, 'matchMedia', { configurable: true, value: (q: string) => win.matchMedia(q) });
    const stage = createStage({ clientWidth: 10, clientHeight: 10 } as unknown as HTMLCanvasElement, {
      renderer: new FakeRenderer() as unknown as WebGLRenderer,
      loop: new FakeLoop(),
    });
    const log: number[] = [];
    const actions = map(linear(numberInterp, 0, 8), (v) => () => void log.push(v));
    win.reduce = true;
    expect(run(withTime(actions, stage.time), baseWith(8)).reducedMotion).toBe(true);
    win.reduce = false;
    expect(run(withTime(actions, stage.time), baseWith(8)).reducedMotion).toBe(false);
    expect(log).toEqual([8, 0]);
  });
  test('a stage follows the query with the default policy, or its own policy, or opts out', () => {
    const win = new FakeWindow();
    win.reduce = true;
    const log: number[] = [];
    const actions = map(linear(numberInterp, 0, 8), (v) => () => void log.push(v));
    const byDefault = stageOn(win, {}).stage;
    expect(run(withTime(actions, byDefault.time), baseWith(8)).reducedMotion).toBe(true);
    expect(log).toEqual([8]);
    log.length = 0;
    const shorter = stageOn(win, { reducedMotionPolicy: { kind: 'shorten', by: 4 } });
    const p = run(withTime(actions, shorter.stage.time), baseWith(8));
    for (let t = 0; t <= 300; t += 100) shorter.loop.at(t);
    expect(log).toEqual([0, 4, 8]);
    expect(p.running).toBe(false);
    log.length = 0;
    const optOut = stageOn(win, { reducedMotion: false });
    run(withTime(actions, optOut.stage.time), baseWith(8));
    for (let t = 0; t <= 800; t += 100) optOut.loop.at(t);
    expect(log).toEqual([0, 1, 2, 3, 4, 5, 6, 7, 8]);
  });
  test("a single stream's own reduced form wins over the stage's policy, and only under reduced motion", () => {
    const win = new FakeWindow();
    const log: number[] = [];
    const wobble = linear(numberInterp, 0, 10);
    const set = (v: number) => () => void log.push(v);
    const actions = onReducedMotion(map(wobble, set), map(reduceMotion(wobble, { kind: 'amplitude', limit: 0.5, interp: numberInterp }), set));
    const { stage, loop } = stageOn(win, { reducedMotionPolicy: { kind: 'jump' } });
    win.reduce = true;
    run(withTime(actions, stage.time), baseWith(2));
    loop.at(0);
    loop.at(100);
    loop.at(200);
    expect(log).toEqual([5, 7.5, 10]);
    log.length = 0;
    win.reduce = false;
    run(withTime(actions, stage.time), baseWith(2));
    loop.at(1000);
    loop.at(1100);
    loop.at(1200);
    expect(log).toEqual([0, 5, 10]);
    // A policy as the override: the action stream itself is re-indexed.
    log.length = 0;
    win.reduce = true;
    run(withTime(onReducedMotion(map(wobble, set), { kind: 'hold', at: 0 }), stage.time), baseWith(2));
    expect(log).toEqual([0]);
  });
});
