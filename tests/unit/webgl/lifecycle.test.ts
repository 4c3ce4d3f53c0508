/**
 * Lifecycle: several frame-loop times on one shared loop (rafLoop, rendererLoop), nothing left
 * registered after dispose (animation-frame callbacks, media and visibility listeners, timers,
 * counted on a fake window and document), and a model-based test (fast-check `fc.commands`) in
 * which players on one shared loop are started, paused, sought, stepped, re-run and disposed in
 * random orders, each checked against the same player alone on its own loop.
 */
import { describe, expect, test } from 'vitest';
import fc from 'fast-check';
import { baseWith, linear, map, numberInterp, run, withTime, type Action, type Frames } from '@kinema/core';
import { PerspectiveCamera, Scene, type WebGLRenderer } from 'three';
import { createStage, documentVisibility, frameTime, prefersReducedMotion, rafLoop, rendererLoop, type FrameTime, type Player } from '@kinema/webgl';
import { FakeWindow, loggingFrames } from './helpers.js';

/** A document that counts its visibilitychange listeners. */
class FakeDocument {
  visibilityState = 'visible';
  readonly listeners = new Set<() => void>();
  addEventListener(_type: 'visibilitychange', fn: () => void): void {
    this.listeners.add(fn);
  }
  removeEventListener(_type: 'visibilitychange', fn: () => void): void {
    this.listeners.delete(fn);
  }
}

class FakeRenderer {
  loop: ((t: number) => void) | null = null;
  setPixelRatio(): void {}
  setSize(): void {}
  render(): void {}
  setAnimationLoop(cb: ((t: number) => void) | null): void {
    this.loop = cb;
  }
  dispose(): void {}
}

describe('two frameTimes on one loop', () => {
  test('on a rafLoop both run; pausing or disposing one leaves the other running; one request per display frame', () => {
    const win = new FakeWindow();
    const loop = rafLoop(win);
    const a: number[] = [];
    const b: number[] = [];
    const pa = frameTime({ loop, fps: 10 }).start(loggingFrames(100, a));
    const pb = frameTime({ loop, fps: 20 }).start(loggingFrames(100, b));
    expect(win.frames.size).toBe(1);
    win.frame(0);
    for (let i = 0; i < 5; i++) win.frame(100);
    expect([pa.frame, pb.frame]).toEqual([5, 10]);
    expect(pa.playing && pb.playing).toBe(true);
    pa.pause();
    win.frame(100);
    expect([pa.frame, pb.frame]).toEqual([5, 12]);
    pa.play();
    win.frame(100); // pa re-anchors
    win.frame(100);
    expect([pa.frame, pb.frame]).toEqual([6, 16]);
    pb.dispose();
    win.frame(100);
    expect(pa.frame).toBe(7);
    expect(win.frames.size).toBe(1);
    pa.dispose();
    expect(win.frames.size).toBe(0);
    expect(a).toEqual([0, 1, 2, 3, 4, 5, 6, 7]);
    expect(b.at(-1)).toBe(16);
  });
  test('on a rendererLoop, and two stages sharing one injected loop', () => {
    const r = new FakeRenderer();
    const loop = rendererLoop(r);
    const a: number[] = [];
    const b: number[] = [];
    const pa = frameTime({ loop, fps: 10 }).start(loggingFrames(10, a));
    const pb = frameTime({ loop, fps: 10 }).start(loggingFrames(10, b));
    for (const t of [0, 100, 200]) r.loop!(t);
    expect([pa.frame, pb.frame]).toEqual([2, 2]);
    pa.dispose();
    r.loop!(300);
    expect(pb.frame).toBe(3);
    pb.dispose();
    expect(r.loop).toBeNull();

    const win = new FakeWindow();
    const shared = rafLoop(win);
    const mk = () =>
      createStage({ clientWidth: 1, clientHeight: 1 } as unknown as HTMLCanvasElement, { renderer: new FakeRenderer() as unknown as WebGLRenderer, loop: shared, time: { fps: 10 } });
    const s1 = mk();
    const s2 = mk();
    const v1: number[] = [];
    const v2: number[] = [];
    run(withTime(map(linear(numberInterp, 0, 10), (v) => () => void v1.push(v)), s1.time), baseWith(10));
    const p2 = run(withTime(map(linear(numberInterp, 0, 10), (v) => () => void v2.push(v)), s2.time), baseWith(10));
    win.frame(0);
    win.frame(100);
    s1.dispose(); // must not stop s2's player on the shared loop
    win.frame(100);
    expect(v1).toEqual([0, 1]);
    expect(v2).toEqual([0, 1, 2]);
    expect(p2.playing).toBe(true);
    s2.dispose();
    expect(win.registrations).toBe(0);
  });
  test('a throwing callback does not keep the others from their frame, and the error still surfaces', () => {
    const win = new FakeWindow();
    const loop = rafLoop(win);
    const seen: number[] = [];
    const bad = () => {
      throw new Error('bad frame');
    };
    loop.start(bad);
    loop.start((t) => void seen.push(t));
    expect(() => win.frame(16)).toThrow('bad frame');
    expect(seen).toEqual([16]);
    expect(win.frames.size).toBe(1); // the loop goes on
    loop.stop(bad);
    win.frame(16);
    expect(seen).toEqual([16, 32]);
    loop.stop();
    expect(win.frames.size).toBe(0);
    expect(() => loop.stop(42 as never)).toThrow(/^rafLoop\.stop: callback must be a function or omitted, got 42/);
  });
  test('a callback removed during a dispatch is not called later in it', () => {
    const win = new FakeWindow();
    const loop = rafLoop(win);
    const seen: string[] = [];
    const second = () => void seen.push('second');
    loop.start(() => {
      seen.push('first');
      loop.stop(second);
    });
    loop.start(second);
    win.frame(1);
    win.frame(1);
    expect(seen).toEqual(['first', 'first']);
  });
});

describe('after dispose() nothing remains registered', () => {
  test('a stage on a rafLoop with visibility and a reduced-motion query: zero frames, listeners, timers', () => {
    const win = new FakeWindow();
    const doc = new FakeDocument();
    const stage = createStage({ clientWidth: 1, clientHeight: 1 } as unknown as HTMLCanvasElement, {
      renderer: new FakeRenderer() as unknown as WebGLRenderer,
      loop: rafLoop(win),
      time: { fps: 10, visibility: documentVisibility(doc), reducedMotion: prefersReducedMotion(win), repeat: true },
    });
    stage.show(new Scene(), new PerspectiveCamera());
    const player = run(withTime(map(linear(numberInterp, 0, 1), () => () => {}), stage.time), baseWith(30));
    player.on('frame', () => {});
    player.on('end', () => {});
    win.frame(0);
    win.frame(100);
    expect(win.frames.size).toBe(1);
    expect(doc.listeners.size).toBe(1);
    // A second run replaces the first: still one of each.
    run(withTime(map(linear(numberInterp, 0, 1), () => () => {}), stage.time), baseWith(30));
    expect([win.frames.size, doc.listeners.size]).toEqual([1, 1]);
    stage.dispose();
    expect(win.registrations).toBe(0);
    expect(doc.listeners.size).toBe(0);
  });
  test('property: any sequence of transport calls, then dispose, leaves zero registrations', () => {
    const op = fc.oneof(
      fc.constant('play' as const),
      fc.constant('pause' as const),
      fc.integer({ min: 0, max: 19 }).map((k) => ['seek', k] as const),
      fc.integer({ min: -3, max: 3 }).map((n) => ['step', n] as const),
      fc.integer({ min: 0, max: 400 }).map((ms) => ['tick', ms] as const),
      fc.constant('hide' as const),
      fc.constant('show' as const),
    );
    fc.assert(
      fc.property(fc.array(op, { maxLength: 30 }), fc.constantFrom('pause', 'catch-up', 'clamp') as fc.Arbitrary<'pause' | 'catch-up' | 'clamp'>, (ops, hidden) => {
        const win = new FakeWindow();
        const doc = new FakeDocument();
        const time = frameTime({ loop: rafLoop(win), fps: 10, hidden, visibility: documentVisibility(doc), reducedMotion: prefersReducedMotion(win) });
        const player = time.start(loggingFrames(20, []));
        for (const o of ops) {
          if (o === 'play') player.play();
          else if (o === 'pause') player.pause();
          else if (o === 'hide' || o === 'show') {
            doc.visibilityState = o === 'hide' ? 'hidden' : 'visible';
            for (const fn of [...doc.listeners]) fn();
          } else if (o[0] === 'seek') player.seek(o[1]);
          else if (o[0] === 'step') player.step(o[1]);
          else win.frame(o[1]);
          // While alive: at most one request, and one only when the player is playing.
          expect(win.frames.size).toBeLessThanOrEqual(player.playing ? 1 : 0);
        }
        player.dispose();
        expect(win.registrations).toBe(0);
        expect(doc.listeners.size).toBe(0);
      }),
      { numRuns: 200 },
    );
  });
});

// ---- model-based: players on one shared loop behave as each would alone ----

interface Slot {
  time: FrameTime;
  player: Player;
  log: number[];
}
/** The system: players on one shared rafLoop. The model: the same players, each alone on its own loop. */
interface Real {
  win: FakeWindow;
  slots: Slot[];
}
interface Model {
  wins: FakeWindow[];
  slots: Slot[];
}

const LENGTHS = [12, 7, 30];
const FPS = [10, 24, 60];

function frames(n: number, log: number[]): Frames<Action> {
  return loggingFrames(n, log);
}

function same(m: Model, r: Real): void {
  for (let i = 0; i < m.slots.length; i++) {
    const a = r.slots[i] as Slot;
    const b = m.slots[i] as Slot;
    const what = `player ${i}`;
    expect(a.player.frame, what).toBe(b.player.frame);
    expect(a.player.playing, what).toBe(b.player.playing);
    expect(a.player.running, what).toBe(b.player.running);
    expect(a.player.speed, what).toBe(b.player.speed);
    expect(a.log, what).toEqual(b.log);
  }
  // One animation-frame request serves every playing player; none when none plays.
  const anyPlaying = r.slots.some((s) => s.player.playing);
  expect(r.win.frames.size).toBe(anyPlaying ? 1 : 0);
}

type Cmd = fc.Command<Model, Real>;
const cmd = (label: string, act: (s: Slot, i: number, m: Model, r: Real) => void, slot: number): Cmd => ({
  check: () => true,
  run(m, r) {
    act(m.slots[slot] as Slot, slot, m, r);
    act(r.slots[slot] as Slot, slot, m, r);
    same(m, r);
  },
  toString: () => `${label}(${slot})`,
});

const slotArb = fc.integer({ min: 0, max: LENGTHS.length - 1 });
const commands = fc.commands(
  [
    fc.integer({ min: 0, max: 250 }).map(
      (ms): Cmd => ({
        check: () => true,
        run(m, r) {
          for (const w of m.wins) w.frame(ms);
          r.win.frame(ms);
          same(m, r);
        },
        toString: () => `tick(${ms})`,
      }),
    ),
    slotArb.map((i) => cmd('play', (s) => s.player.play(), i)),
    slotArb.map((i) => cmd('pause', (s) => s.player.pause(), i)),
    fc.tuple(slotArb, fc.nat()).map(([i, k]) => cmd(`seek#${k}`, (s) => s.player.seek(k % s.player.length), i)),
    fc.tuple(slotArb, fc.integer({ min: -4, max: 4 })).map(([i, n]) => cmd(`step#${n}`, (s) => s.player.step(n), i)),
    fc.tuple(slotArb, fc.constantFrom(-2, -1, 0.5, 1, 3)).map(([i, v]) => cmd(`speed#${v}`, (s) => void (s.player.speed = v), i)),
    fc.tuple(slotArb, fc.boolean()).map(([i, v]) => cmd(`repeat#${v}`, (s) => void (s.player.repeat = v), i)),
    slotArb.map((i) => cmd('dispose', (s) => s.player.dispose(), i)),
    slotArb.map((i) =>
      cmd(
        'rerun',
        (s, j) => {
          s.player = s.time.start(frames(LENGTHS[j] as number, s.log));
        },
        i,
      ),
    ),
  ],
  { maxCommands: 60 },
);

describe('players on one shared loop, in random orders', () => {
  test('model-based: each player on the shared loop is the same player alone on its own loop', () => {
    fc.assert(
      fc.property(commands, fc.array(fc.boolean(), { minLength: 3, maxLength: 3 }), (cmds, autoplay) => {
        const setup = () => {
          const win = new FakeWindow();
          const shared = rafLoop(win);
          const wins = LENGTHS.map(() => new FakeWindow());
          const mk = (loop: ReturnType<typeof rafLoop>, i: number): Slot => {
            const time = frameTime({ loop, fps: FPS[i] as number, autoplay: autoplay[i] as boolean, reducedMotion: false });
            const log: number[] = [];
            return { time, log, player: time.start(frames(LENGTHS[i] as number, log)) };
          };
          const real: Real = { win, slots: LENGTHS.map((_, i) => mk(shared, i)) };
          const model: Model = { wins, slots: LENGTHS.map((_, i) => mk(rafLoop(wins[i] as FakeWindow), i)) };
          return { model, real };
        };
        fc.modelRun(setup, cmds);
        // Teardown through the same path: after disposing every player nothing is registered.
        const { model, real } = setup();
        for (const s of [...real.slots, ...model.slots]) s.player.dispose();
        expect(real.win.registrations + model.wins.reduce((n, w) => n + w.registrations, 0)).toBe(0);
      }),
      { numRuns: 200 },
    );
  });
});
