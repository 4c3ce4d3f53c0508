/**
 * The frame-loop time on a fake loop and a fake clock: frame order, the fixed-rate mapping from
 * wall time to frames (independent of the display rate), callback semantics (Execute every display
 * frame, Advance per period), transport (pause, seek, step, speed, repeat), 'end', hidden-tab
 * policies, reduced motion, and that dispose() leaves nothing behind.
 */
import { describe, expect, test } from 'vitest';
import fc from 'fast-check';
import { baseWith, callbackTime, linear, loop as loopStream, map, numberInterp, run, withTime, type Action, type Frames } from '@kinema/core';
import { frameTime, prefersReducedMotion, type FrameTimeOptions, type Player } from '@kinema/webgl';
import { FakeLoop, FakeVisibility, loggingFrames } from './helpers.js';

interface Rig {
  loop: FakeLoop;
  vis: FakeVisibility;
  log: number[];
  player: Player;
  renders: number;
}

function rig(n: number, options: Partial<FrameTimeOptions> = {}): Rig {
  const loop = new FakeLoop();
  const vis = new FakeVisibility();
  const log: number[] = [];
  const r = { loop, vis, log, renders: 0 } as Rig;
  const time = frameTime({ loop, visibility: vis, onRender: () => void (r.renders += 1), ...options });
  r.player = time.start(loggingFrames(n, log));
  return r;
}

/** Ticks a display of `hz` from 0 to `untilMs` (first tick at 0 anchors) and records the frame after each tick. */
function display(r: Rig, hz: number, untilMs: number): Map<number, number> {
  const seen = new Map<number, number>();
  for (let k = 0; (k * 1000) / hz <= untilMs; k++) {
    const t = (k * 1000) / hz;
    r.loop.at(t);
    seen.set(t, r.player.frame);
  }
  return seen;
}

describe('starting a run', () => {
  test('executes and renders frame 0 at once, then plays on the loop', () => {
    const r = rig(10);
    expect(r.log).toEqual([0]);
    expect(r.renders).toBe(1);
    expect(r.player.frame).toBe(0);
    expect(r.player.playing).toBe(true);
    expect(r.player.running).toBe(true);
    expect(r.loop.running).toBe(true);
    expect(r.player.length).toBe(10);
    expect(r.player.fps).toBe(30);
  });
  test('autoplay: false shows frame 0 paused, with no loop running', () => {
    const r = rig(10, { autoplay: false });
    expect(r.log).toEqual([0]);
    expect(r.player.playing).toBe(false);
    expect(r.loop.running).toBe(false);
  });
  test('run(withTime(actions, frameTime), base) returns the player and drives core streams', () => {
    const loop = new FakeLoop();
    const values: number[] = [];
    const time = frameTime({ loop, fps: 10 });
    const player = run(withTime(map(linear(numberInterp, 0, 5), (v) => () => void values.push(v)), time), baseWith(10));
    expect(player.length).toBe(11);
    loop.at(0);
    loop.at(250); // 2.5 frames at 10 fps
    expect(values).toEqual([0, 1]);
    expect(player.frame).toBe(2);
    expect(player.time).toBeCloseTo(0.2, 12);
  });
});

describe('order within a display frame', () => {
  test("action, then onRender, then the 'frame' event", () => {
    const loop = new FakeLoop();
    const order: string[] = [];
    const frames: Frames<Action> = { length: 5, at: (i) => () => void order.push(`action ${i}`) };
    const time = frameTime({ loop, fps: 10, onRender: () => void order.push('render') });
    const player = time.start(frames);
    player.on('frame', (k) => void order.push(`frame ${k}`));
    loop.at(0);
    loop.at(100);
    expect(order).toEqual(['action 0', 'render', 'action 1', 'render', 'frame 1']);
  });
});

describe('fixed-rate mapping from wall time to frames', () => {
  test('the same frame at the same wall time at 30, 60 and 144 Hz', () => {
    const runs = [30, 60, 144].map((hz) => {
      const r = rig(1000, { fps: 30 });
      return { hz, r, seen: display(r, hz, 3000) };
    });
    // Every 1000/6 ms is a display frame at all three rates (the same double: k * 1000 / hz).
    for (let m = 0; m <= 18; m++) {
      const t = (m * 1000) / 6;
      for (const { hz, seen } of runs) {
        expect(seen.has(t), `${hz} Hz has a display frame at ${t} ms`).toBe(true);
        expect(seen.get(t), `${hz} Hz at ${t} ms`).toBe(5 * m); // floor(t * 30 / 1000)
      }
    }
  });
  test('each display frame shows floor(elapsed * fps / 1000) and executes only when it changes', () => {
    for (const hz of [30, 60, 144]) {
      const r = rig(1000, { fps: 30 });
      const seen = display(r, hz, 1000);
      for (const [t, f] of seen) expect(f, `${hz} Hz at ${t}`).toBe(Math.floor((t * 30) / 1000 + 1e-9));
      // No frame runs twice and none is skipped when the display is at least as fast as fps.
      expect(r.log).toEqual(Array.from({ length: 31 }, (_, i) => i));
    }
  });
  test('property: at any fps, display rate and speed, the frame is floor(elapsed * fps * speed / 1000)', () => {
    fc.assert(
      fc.property(
        fc.integer({ min: 1, max: 240 }),
        fc.integer({ min: 20, max: 240 }),
        fc.double({ min: 0.05, max: 4, noNaN: true }),
        fc.integer({ min: 1, max: 400 }),
        (fps, hz, speed, ticks) => {
          const r = rig(Infinity, { fps, speed });
          for (let k = 0; k <= ticks; k++) {
            const t = (k * 1000) / hz;
            r.loop.at(t);
            const x = (t * fps * speed) / 1000;
            // Either side of a boundary that floating point cannot settle.
            expect([Math.floor(x - 1e-6), Math.floor(x + 1e-6)]).toContain(r.player.frame);
          }
        },
      ),
      { numRuns: 60 },
    );
  });
  test('a slower display skips frames (actions set state idempotently) but keeps time', () => {
    const r = rig(1000, { fps: 60 });
    display(r, 30, 500);
    expect(r.log).toEqual(Array.from({ length: 16 }, (_, i) => 2 * i));
  });
});

describe('callback mode (the paper Callback: Execute every display frame, Advance per period)', () => {
  test('executes the current frame on every display frame and advances once per period', () => {
    const r = rig(100, { mode: 'callback', period: 100 });
    expect(r.player.fps).toBe(10);
    const seen = display(r, 60, 1000);
    // One execution at the start plus one per display frame.
    expect(r.log.length).toBe(1 + seen.size);
    expect(r.renders).toBe(1 + seen.size);
    for (const [t, f] of seen) expect(f).toBe(Math.floor(t / 100 + 1e-9));
  });
  test('matches core callbackTime driven by the same Execute/Advance directives', () => {
    const r = rig(6, { mode: 'callback', period: 50 });
    const cb = callbackTime();
    const coreLog: number[] = [];
    cb.start(loggingFrames(6, coreLog));
    cb.dispatch('execute'); // the run shows its first frame
    let advanced = 0;
    for (let t = 0; t <= 400; t += 20) {
      r.loop.at(t);
      // The paper's host: one Advance per elapsed period, then Execute on the display frame.
      for (; advanced < Math.floor(t / 50); advanced++) cb.dispatch('advance');
      cb.dispatch('execute');
    }
    // Display frames at 0..300 ms execute what the paper's Callback executes; at 300 ms the player
    // reaches the end and stops, leaving the held last frame drawn.
    expect(r.log.length).toBe(1 + 16);
    expect(r.log).toEqual(coreLog.slice(0, r.log.length));
    expect(coreLog.slice(r.log.length).every((k) => k === 5)).toBe(true);
    expect(r.log.at(-1)).toBe(5);
  });
  test("holds the last frame at the end and emits 'end' once", () => {
    const r = rig(4, { mode: 'callback', period: 100 });
    let ends = 0;
    r.player.on('end', () => void (ends += 1));
    display(r, 50, 1000);
    expect(r.player.frame).toBe(3);
    expect(ends).toBe(1);
    expect(r.player.playing).toBe(false);
    expect(r.log.filter((k) => k > 3)).toEqual([]);
  });
  test('repeat wraps in callback mode', () => {
    const r = rig(4, { mode: 'callback', period: 100, repeat: true });
    r.loop.at(0);
    r.loop.at(450);
    expect(r.player.frame).toBe(0);
    r.loop.at(650);
    expect(r.player.frame).toBe(2);
  });
});

describe('transport', () => {
  test('pause keeps the frame; play resumes from it with no jump', () => {
    const r = rig(100, { fps: 10 });
    r.loop.at(0);
    r.loop.at(350);
    expect(r.player.frame).toBe(3);
    r.player.pause();
    expect(r.player.playing).toBe(false);
    expect(r.loop.running).toBe(false);
    r.loop.skip(10_000);
    r.player.play();
    expect(r.loop.running).toBe(true);
    r.loop.tick(0); // anchors
    expect(r.player.frame).toBe(3);
    r.loop.tick(100);
    expect(r.player.frame).toBe(4);
    expect(r.log).toEqual([0, 3, 4]); // 350 ms at 10 fps jumps straight to frame 3
  });
  test('seek executes and renders frame k in O(1) and keeps the play state', () => {
    let calls = 0;
    const log: number[] = [];
    const frames: Frames<Action> = {
      length: Infinity,
      at: (i) => {
        calls += 1;
        return () => void log.push(i);
      },
    };
    const loop = new FakeLoop();
    let renders = 0;
    const player = frameTime({ loop, fps: 10, onRender: () => void (renders += 1) }).start(frames);
    const seen: number[] = [];
    player.on('frame', (k) => void seen.push(k));
    calls = 0;
    player.seek(1_000_000_000);
    expect(calls).toBe(1);
    expect(log.at(-1)).toBe(1_000_000_000);
    expect(renders).toBe(2);
    expect(seen).toEqual([1_000_000_000]);
    expect(player.playing).toBe(true);
    loop.at(0);
    loop.at(100);
    expect(player.frame).toBe(1_000_000_001);
    player.pause();
    player.seek(5);
    expect(player.playing).toBe(false);
    expect(player.frame).toBe(5);
  });
  test('seek refuses bad frames with a RangeError naming Player.seek and the value', () => {
    const r = rig(10);
    for (const bad of [-1, 10, 1.5, Number.NaN, Infinity]) {
      expect(() => r.player.seek(bad)).toThrow(RangeError);
    }
    expect(() => r.player.seek(10)).toThrow(/Player\.seek: frame must be an integer in \[0, 10\), got 10/);
    expect(() => r.player.seek(-1)).toThrow(/got -1/);
    expect(() => r.player.seek('3' as unknown as number)).toThrow(/got "3"/);
  });
  test('step pauses and moves by n, clamped without repeat, wrapped with it', () => {
    const r = rig(5);
    r.player.step();
    expect(r.player.playing).toBe(false);
    expect(r.player.frame).toBe(1);
    r.player.step(10);
    expect(r.player.frame).toBe(4);
    r.player.step(-2);
    expect(r.player.frame).toBe(2);
    r.player.step(-10);
    expect(r.player.frame).toBe(0);
    expect(r.log).toEqual([0, 1, 4, 2, 0]);
    r.player.repeat = true;
    r.player.step(-1);
    expect(r.player.frame).toBe(4);
    r.player.step(3);
    expect(r.player.frame).toBe(2);
    expect(() => r.player.step(0.5)).toThrow(/Player\.step: n must be an integer, got 0\.5/);
  });
  test('render executes and renders the current frame again', () => {
    const r = rig(5, { autoplay: false });
    r.player.seek(3);
    const before = r.renders;
    r.player.render();
    expect(r.log).toEqual([0, 3, 3]);
    expect(r.renders).toBe(before + 1);
  });
  test('speed scales time, and a change mid-play is continuous', () => {
    const r = rig(1000, { fps: 10, speed: 2 });
    r.loop.at(0);
    r.loop.at(500);
    expect(r.player.frame).toBe(10);
    r.player.speed = 0.5;
    r.loop.at(500); // same time: no jump
    expect(r.player.frame).toBe(10);
    r.loop.at(700);
    expect(r.player.frame).toBe(11);
    r.loop.at(1000);
    expect(r.player.frame).toBe(12);
    r.player.speed = 0;
    r.loop.at(5000);
    expect(r.player.frame).toBe(12);
    expect(() => (r.player.speed = Number.NaN)).toThrow(/Player\.speed/);
  });
  test("negative speed plays backwards and ends on frame 0 with 'end'", () => {
    const r = rig(10, { fps: 10, autoplay: false });
    r.player.seek(5);
    r.player.speed = -1;
    let ends = 0;
    r.player.on('end', () => void (ends += 1));
    r.player.play();
    r.loop.at(0);
    expect(r.player.frame).toBe(5);
    r.loop.at(100); // frame 5 is shown for its whole duration backwards too
    expect(r.player.frame).toBe(4);
    r.loop.at(550);
    expect(r.player.frame).toBe(0);
    expect(ends).toBe(0);
    r.loop.at(600);
    expect(r.player.frame).toBe(0);
    expect(ends).toBe(1);
    expect(r.player.playing).toBe(false);
    expect(r.log).toEqual([0, 5, 4, 0]);
  });
  test('a player whose speed starts negative starts on the last frame', () => {
    const r = rig(10, { fps: 10, speed: -1 });
    expect(r.log).toEqual([9]);
    r.loop.at(0);
    r.loop.at(250);
    expect(r.player.frame).toBe(7);
  });
  test('negative speed with repeat wraps to the last frame', () => {
    const r = rig(4, { fps: 10, speed: -1, repeat: true });
    r.loop.at(0);
    r.loop.at(450);
    expect(r.player.frame).toBe(3);
    r.loop.at(550);
    expect(r.player.frame).toBe(2);
  });
});

describe('the end of a finite stream', () => {
  test("without repeat: hold the last frame, stop, emit 'end' once, resolve done", async () => {
    const r = rig(5, { fps: 10 });
    const ends: number[] = [];
    r.player.on('end', () => void ends.push(r.player.frame));
    let resolved = false;
    void r.player.done.then(() => (resolved = true));
    for (let t = 0; t <= 2000; t += 50) r.loop.at(t);
    expect(r.log).toEqual([0, 1, 2, 3, 4]);
    expect(ends).toEqual([4]);
    expect(r.player.playing).toBe(false);
    expect(r.player.running).toBe(false);
    expect(r.loop.running).toBe(false);
    await r.player.done;
    expect(resolved).toBe(true);
  });
  test('play after the end starts again from frame 0', () => {
    const r = rig(3, { fps: 10 });
    for (let t = 0; t <= 500; t += 50) r.loop.at(t);
    expect(r.player.frame).toBe(2);
    r.player.play();
    expect(r.player.frame).toBe(0);
    expect(r.player.running).toBe(true);
    r.loop.at(1000);
    r.loop.at(1100);
    expect(r.player.frame).toBe(1);
  });
  test('with repeat: wrap k mod length, never end', () => {
    const r = rig(4, { fps: 10, repeat: true });
    let ends = 0;
    r.player.on('end', () => void (ends += 1));
    for (let t = 0; t <= 1000; t += 100) r.loop.at(t);
    expect(r.log).toEqual([0, 1, 2, 3, 0, 1, 2, 3, 0, 1, 2]);
    expect(ends).toBe(0);
    expect(r.player.playing).toBe(true);
  });
  test('repeat can be switched while playing', () => {
    const r = rig(4, { fps: 10, repeat: true });
    r.loop.at(0);
    r.loop.at(500);
    expect(r.player.frame).toBe(1);
    r.player.repeat = false;
    r.loop.at(900);
    expect(r.player.frame).toBe(3);
    expect(r.player.playing).toBe(false);
  });
  test('an infinite stream never ends', () => {
    const loop = new FakeLoop();
    const values: number[] = [];
    const player = run(
      withTime(
        map(loopStream(linear(numberInterp, 0, 3)), (v) => () => void values.push(v)),
        frameTime({ loop, fps: 10 }),
      ),
      baseWith(3),
    );
    expect(player.length).toBe(Infinity);
    for (let t = 0; t <= 10_000; t += 100) loop.at(t);
    expect(player.frame).toBe(100);
    expect(player.playing).toBe(true);
    expect(values.slice(0, 9)).toEqual([0, 1, 2, 3, 0, 1, 2, 3, 0]);
  });
  test('an empty stream: done at once, nothing runs, seek refuses', async () => {
    const r = rig(0);
    expect(r.log).toEqual([]);
    expect(r.player.running).toBe(false);
    expect(r.player.playing).toBe(false);
    await r.player.done;
    expect(() => r.player.seek(0)).toThrow(RangeError);
  });
});

describe('hidden-tab policies', () => {
  test("'pause' (default): no advance while hidden, resume where it was on return", () => {
    const r = rig(1000, { fps: 10 });
    r.loop.at(0);
    r.loop.at(300);
    expect(r.player.frame).toBe(3);
    r.vis.set(true);
    expect(r.loop.running).toBe(false);
    r.loop.skip(60_000);
    r.vis.set(false);
    expect(r.loop.running).toBe(true);
    r.loop.tick(16);
    expect(r.player.frame).toBe(3);
    r.loop.tick(100);
    expect(r.player.frame).toBe(4);
    expect(r.player.playing).toBe(true);
  });
  test("'pause': a run started while hidden waits for the page", () => {
    const loop = new FakeLoop();
    const vis = new FakeVisibility();
    vis.hidden = true;
    const player = frameTime({ loop, visibility: vis, fps: 10 }).start(loggingFrames(10, []));
    expect(player.playing).toBe(true);
    expect(loop.running).toBe(false);
    vis.set(false);
    expect(loop.running).toBe(true);
  });
  test("'catch-up': on return, jump to where wall time says", () => {
    const r = rig(1000, { fps: 10, hidden: 'catch-up' });
    r.loop.at(0);
    r.loop.at(300);
    r.vis.set(true);
    r.loop.at(400); // a loop that still ticks while hidden draws nothing
    expect(r.log).toEqual([0, 3]);
    r.loop.skip(5000);
    r.vis.set(false);
    r.loop.at(5450);
    expect(r.player.frame).toBe(54);
  });
  test("'clamp': a display-frame step longer than maxStep counts as maxStep", () => {
    const r = rig(1000, { fps: 10, hidden: 'clamp', maxStep: 200 });
    for (const t of [0, 100, 200, 300]) r.loop.at(t);
    expect(r.player.frame).toBe(3);
    r.loop.at(60_300); // a minute with no display frames
    expect(r.player.frame).toBe(5);
    r.loop.at(60_400);
    expect(r.player.frame).toBe(6);
    expect(r.vis.listeners.size).toBe(0); // visibility is not needed for 'clamp'
  });
});

describe('reduced motion', () => {
  test('true with reducedMotionFrame: that frame is held for the whole run, which still ends on time', () => {
    const r = rig(10, { fps: 10, reducedMotion: true, reducedMotionFrame: 7 });
    expect(r.log).toEqual([7]);
    expect(r.player.frame).toBe(0);
    expect(r.player.reducedMotion).toBe(true);
    expect(r.player.playing).toBe(true);
    const ends: number[] = [];
    r.player.on('end', () => void ends.push(r.loop.now));
    for (let t = 0; t <= 1000; t += 100) r.loop.at(t);
    expect(new Set(r.log)).toEqual(new Set([7])); // nothing but frame 7 ever runs
    expect(r.player.frame).toBe(9);
    expect(ends).toEqual([1000]); // as without reduced motion: frame 9 covers [900, 1000)
  });
  test('a function is asked when each run starts; the held frame is clamped to the stream', () => {
    let reduce = false;
    const loop = new FakeLoop();
    const log: number[] = [];
    const time = frameTime({ loop, reducedMotion: () => reduce, reducedMotionFrame: 50 });
    expect(time.start(loggingFrames(10, log)).reducedMotion).toBe(false);
    reduce = true;
    log.length = 0;
    const player = time.start(loggingFrames(10, log));
    expect(player.reducedMotion).toBe(true);
    expect(log).toEqual([9]);
  });
  test('prefersReducedMotion reads matchMedia each time, false without it', () => {
    let matches = false;
    const queries: string[] = [];
    const q = prefersReducedMotion({
      matchMedia: (query) => {
        queries.push(query);
        return { matches };
      },
    });
    expect(q()).toBe(false);
    matches = true;
    expect(q()).toBe(true);
    expect(queries).toEqual(['(prefers-reduced-motion: reduce)', '(prefers-reduced-motion: reduce)']);
    expect(prefersReducedMotion({} as never)()).toBe(false);
    expect(prefersReducedMotion()()).toBe(false); // node: no matchMedia
  });
});

describe('dispose and independence', () => {
  test('dispose stops the loop, unsubscribes visibility, removes listeners, resolves done', async () => {
    const r = rig(100, { fps: 10 });
    const events: string[] = [];
    r.player.on('frame', (k) => void events.push(`frame ${k}`));
    r.player.on('end', () => void events.push('end'));
    const stale = r.loop.callback!;
    expect(r.vis.listeners.size).toBe(1);
    r.player.dispose();
    expect(r.loop.running).toBe(false);
    expect(r.vis.listeners.size).toBe(0);
    expect(r.player.running).toBe(false);
    expect(r.player.playing).toBe(false);
    await r.player.done;
    // Nothing fires any more: not a stale loop callback, not the transport, not visibility.
    stale(1000);
    stale(2000);
    r.player.play();
    r.player.seek(5);
    r.player.step();
    r.player.render();
    r.vis.set(true);
    r.vis.set(false);
    expect(r.loop.running).toBe(false);
    expect(events).toEqual([]);
    expect(r.log).toEqual([0]);
    r.player.dispose(); // idempotent
    expect(r.loop.stops).toBe(1);
  });
  test('a run whose first frame throws leaves nothing behind', () => {
    const loop = new FakeLoop();
    const vis = new FakeVisibility();
    const time = frameTime({ loop, visibility: vis });
    const bad: Frames<Action> = {
      length: 3,
      at: () => () => {
        throw new Error('frame 0 failed');
      },
    };
    expect(() => time.start(bad)).toThrow('frame 0 failed');
    expect(vis.listeners.size).toBe(0);
    expect(loop.running).toBe(false);
    const log: number[] = [];
    time.start(loggingFrames(3, log)); // the time is still usable
    expect(log).toEqual([0]);
  });
  test('stop() is dispose()', () => {
    const r = rig(10);
    r.player.stop();
    expect(r.player.running).toBe(false);
    expect(r.loop.running).toBe(false);
    expect(r.vis.listeners.size).toBe(0);
  });
  test('a listener can unsubscribe', () => {
    const r = rig(10, { fps: 10 });
    const seen: number[] = [];
    const off = r.player.on('frame', (k) => void seen.push(k));
    r.loop.at(0);
    r.loop.at(100);
    off();
    r.loop.at(200);
    expect(seen).toEqual([1]);
    expect(() => r.player.on('nope' as 'end', () => {})).toThrow(/Player\.on: event must be 'frame' or 'end', got "nope"/);
  });
  test('a new run on the same time disposes the previous player', () => {
    const loop = new FakeLoop();
    const vis = new FakeVisibility();
    const time = frameTime({ loop, visibility: vis, fps: 10 });
    const a: number[] = [];
    const b: number[] = [];
    const p1 = time.start(loggingFrames(10, a));
    const p2 = time.start(loggingFrames(10, b));
    expect(p1.running).toBe(false);
    expect(p2.running).toBe(true);
    expect(vis.listeners.size).toBe(1);
    loop.at(0);
    loop.at(100);
    expect(a).toEqual([0]);
    expect(b).toEqual([0, 1]);
  });
  test('two frameTime instances are independent', () => {
    const r1 = rig(100, { fps: 10 });
    const r2 = rig(100, { fps: 20 });
    r1.loop.at(0);
    r1.loop.at(500);
    r2.player.pause();
    expect(r1.player.frame).toBe(5);
    expect(r2.player.frame).toBe(0);
    expect(r1.player.playing).toBe(true);
    r1.player.dispose();
    expect(r2.player.running).toBe(true);
  });
});

describe('option checks', () => {
  test('bad options are errors naming frameTime and the value', () => {
    const loop = new FakeLoop();
    expect(() => frameTime({} as FrameTimeOptions)).toThrow(/frameTime: loop must be a FrameLoop/);
    expect(() => frameTime({ loop, fps: 0 })).toThrow(/frameTime: fps must be > 0, got 0/);
    expect(() => frameTime({ loop, period: -1 })).toThrow(/frameTime: period must be > 0, got -1/);
    expect(() => frameTime({ loop, speed: Number.NaN })).toThrow(/frameTime: speed must be a finite number, got NaN/);
    expect(() => frameTime({ loop, mode: 'fast' as 'callback' })).toThrow(/frameTime: mode must be 'fixed-rate' or 'callback', got "fast"/);
    expect(() => frameTime({ loop, hidden: 'skip' as 'pause' })).toThrow(/frameTime: hidden must be/);
    expect(() => frameTime({ loop, reducedMotionFrame: 1.5 })).toThrow(/frameTime: reducedMotionFrame must be an integer, got 1\.5/);
    expect(() => frameTime({ loop }).start({} as Frames<Action>)).toThrow(/frameTime\.start: actions must be Frames/);
  });
});
