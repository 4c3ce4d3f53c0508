/**
 * Time, semantics.md section 8: instantaneous, the timer time (the paper's FakeTime) on a fake
 * scheduler, the callback time's Execute/Advance state machine (decision 9), parSequences, and
 * Simple.hs / the paper's first example printed Haskell-style.
 */
import { describe, expect, test } from 'vitest';
import {
  baseWith,
  callbackTime,
  constant,
  instantaneous,
  integerInterp,
  linear,
  loop,
  map,
  numberInterp,
  par,
  parSequences,
  run,
  timerTime,
  withTime,
  zip,
  type Scheduler,
  type Stream,
  type Action,
} from '@kinema/core';

const lin = (a: number, b: number) => linear(numberInterp, a, b);

/** A deterministic scheduler with a virtual clock: `advance(ms)` fires due callbacks in order. */
function fakeScheduler() {
  let now = 0;
  let seq = 0;
  const pending = new Map<number, { at: number; fn: () => void; order: number }>();
  const scheduler: Scheduler = {
    setTimeout(fn, ms) {
      const id = ++seq;
      pending.set(id, { at: now + ms, fn, order: id });
      return id;
    },
    clearTimeout(token) {
      pending.delete(token as number);
    },
  };
  return {
    scheduler,
    get now() {
      return now;
    },
    get pending() {
      return pending.size;
    },
    advance(ms: number) {
      const end = now + ms;
      for (;;) {
        let next: [number, { at: number; fn: () => void; order: number }] | undefined;
        for (const e of pending) if (e[1].at <= end && (!next || e[1].at < next[1].at || (e[1].at === next[1].at && e[1].order < next[1].order))) next = e;
        if (!next) break;
        pending.delete(next[0]);
        now = next[1].at;
        next[1].fn();
      }
      now = end;
    },
  };
}

/** Haskell's `show` for Double: fixed for 0.1 <= |x| < 10^7 (integral values get ".0"), else d.ddde<n>. */
function showDouble(x: number): string {
  const a = Math.abs(x);
  if (x === 0) return Object.is(x, -0) ? '-0.0' : '0.0';
  if (a >= 0.1 && a < 1e7) {
    const s = String(x);
    return s.includes('.') ? s : `${s}.0`;
  }
  const [m, e] = x.toExponential().split('e') as [string, string];
  return `${m.includes('.') ? m : `${m}.0`}e${Number(e)}`;
}

describe('instantaneous (section 8.2)', () => {
  test('the paper first example prints 0.0 0.5 … 5.0, all before run returns', () => {
    const out: string[] = [];
    const h = run(withTime(map(lin(0, 5), (v) => () => out.push(showDouble(v))), instantaneous), baseWith(10));
    expect(out).toEqual(['0.0', '0.5', '1.0', '1.5', '2.0', '2.5', '3.0', '3.5', '4.0', '4.5', '5.0']);
    expect(h.running).toBe(false);
    return h.done;
  });

  test('Simple.hs: 11 lines 0 1 4 … 100 (Integer)', () => {
    const out: string[] = [];
    run(withTime(map(map(linear(integerInterp, 0, 10), (v) => v ** 2), (v) => () => out.push(String(v))), instantaneous), baseWith(10));
    expect(out.join(' ')).toBe('0 1 4 9 16 25 36 49 64 81 100');
  });

  test('showDouble follows Haskell show', () => {
    expect([0.05, 1e7, 5, 0.1, 123.25, 1.5e-10].map(showDouble)).toEqual(['5.0e-2', '1.0e7', '5.0', '0.1', '123.25', '1.5e-10']);
  });

  test('in order; with constant(instantaneous) as the paper writes it too', () => {
    const log: number[] = [];
    run(withTime(map(lin(0, 4), (v) => () => log.push(v)), constant(instantaneous)), baseWith(4));
    expect(log).toEqual([0, 1, 2, 3, 4]);
  });

  test('an infinite stream throws a RangeError before any action runs', () => {
    let ran = 0;
    expect(() => run(withTime(loop(map(lin(0, 1), () => () => ran++)), instantaneous), baseWith(2))).toThrow(RangeError);
    expect(ran).toBe(0);
  });

  test('a time stream that is not constant: the first frame gives the time, zip truncates', () => {
    const log: number[] = [];
    const times: Stream<typeof instantaneous> = map(lin(0, 1), () => instantaneous);
    run(withTime(loop(map(lin(0, 2), (v) => () => log.push(v))), times), baseWith(2));
    expect(log).toEqual([0, 1, 2]);
  });

  test('bad arguments', () => {
    expect(() => withTime(map(lin(0, 1), () => () => {}), constant(5) as never)).toThrow(TypeError);
    expect(() => withTime(5 as never, instantaneous)).toThrow(/withTime/);
    expect(() => run({} as never, baseWith(1))).toThrow(/run/);
    expect(() => run(withTime(map(lin(0, 1), () => () => {}), instantaneous), [NaN])).toThrow(RangeError);
  });
});

describe('timerTime (section 8.3, FakeTime)', () => {
  const acts = (clock: { now: number }, log: string[], n: number): Stream<Action> =>
    map(linear(integerInterp, 0, n - 1), () => () => log.push(`act@${clock.now}`));

  test('4 frames: act@0 flush@0 act@200 flush@200 act@400 flush@400 act@600, then done', async () => {
    const clock = fakeScheduler();
    const log: string[] = [];
    const frames: number[] = [];
    const time = timerTime({ scheduler: clock.scheduler, onFlush: () => log.push(`flush@${clock.now}`), onFrame: (i) => frames.push(i) });
    const h = run(withTime(acts(clock, log, 4), constant(time)), baseWith(3));
    // The first frame runs synchronously, then run returns.
    expect(log).toEqual(['act@0', 'flush@0']);
    expect(h.frame).toBe(0);
    expect(h.running).toBe(true);
    clock.advance(199);
    expect(log).toHaveLength(2);
    clock.advance(1000);
    expect(log.join(' ')).toBe('act@0 flush@0 act@200 flush@200 act@400 flush@400 act@600');
    expect(frames).toEqual([0, 1, 2, 3]);
    expect(h.frame).toBe(3);
    expect(h.running).toBe(false);
    expect(clock.pending).toBe(0);
    await h.done;
  });

  test('BezCurveTime: 21 frames at 0, 200, …, 4000 ms with 20 flushes', () => {
    const clock = fakeScheduler();
    const log: string[] = [];
    let flushes = 0;
    run(withTime(acts(clock, log, 21), timerTime({ scheduler: clock.scheduler, onFlush: () => flushes++ })), baseWith(20));
    clock.advance(10000);
    expect(log).toEqual(Array.from({ length: 21 }, (_, i) => `act@${200 * i}`));
    expect(flushes).toBe(20);
  });

  test('the period is a parameter', () => {
    const clock = fakeScheduler();
    const log: string[] = [];
    run(withTime(acts(clock, log, 3), timerTime({ scheduler: clock.scheduler, period: 33 })), baseWith(2));
    clock.advance(1000);
    expect(log).toEqual(['act@0', 'act@33', 'act@66']);
  });

  test('stop() cancels the pending frame, is idempotent, and resolves done', async () => {
    const clock = fakeScheduler();
    const log: string[] = [];
    const h = run(withTime(acts(clock, log, 4), timerTime({ scheduler: clock.scheduler })), baseWith(3));
    clock.advance(200);
    h.stop();
    h.stop();
    expect(clock.pending).toBe(0);
    clock.advance(1000);
    expect(log).toEqual(['act@0', 'act@200']);
    expect(h.running).toBe(false);
    await h.done;
  });

  test('an infinite stream runs until stopped; an empty one finishes at once', async () => {
    const clock = fakeScheduler();
    let n = 0;
    const h = run(withTime(loop(map(lin(0, 1), () => () => n++)), timerTime({ scheduler: clock.scheduler })), baseWith(1));
    clock.advance(200 * 50);
    expect(n).toBe(51);
    h.stop();
    clock.advance(1000);
    expect(n).toBe(51);
    const e = run(withTime(map(lin(0, 1), () => () => n++), timerTime({ scheduler: clock.scheduler })), []);
    expect(e.running).toBe(false);
    expect(e.frame).toBe(-1);
    await e.done;
  });

  test('a negative or non-finite period throws a RangeError naming timerTime', () => {
    expect(() => timerTime({ period: -1 })).toThrow(/timerTime.*-1/);
    expect(() => timerTime({ period: NaN })).toThrow(/timerTime.*NaN/);
  });
});

describe('callbackTime (section 8.4, decision 9)', () => {
  const frames = (log: string[], tag = 'f') => map(linear(integerInterp, 0, 3), (v) => () => log.push(`${tag}${v}`));

  test('E E A E A A E A E A E gives f0 f0 f1 f3 f3 f3 (the last frame is held)', async () => {
    const log: string[] = [];
    const cb = callbackTime();
    const h = run(withTime(frames(log), constant(cb)), baseWith(3));
    expect(log).toEqual([]); // nothing runs until a directive arrives
    let resolved = false;
    void h.done.then(() => (resolved = true));
    const dirs = 'E E A E A A E A E A E'.split(' ');
    for (const d of dirs) cb.dispatch(d === 'E' ? 'execute' : 'advance');
    expect(log.join(' ')).toBe('f0 f0 f1 f3 f3 f3');
    expect(cb.frame).toBe(3);
    expect(h.frame).toBe(3);
    expect(cb.length).toBe(4);
    await h.done;
    expect(resolved).toBe(true);
  });

  test('a second run replaces the first', () => {
    const log: string[] = [];
    const cb = callbackTime();
    const h1 = run(withTime(frames(log, 'a'), cb), baseWith(3));
    cb.dispatch('advance');
    const h2 = run(withTime(frames(log, 'b'), cb), baseWith(3));
    cb.dispatch('execute');
    cb.dispatch('advance');
    cb.dispatch('execute');
    expect(log).toEqual(['b0', 'b1']);
    expect(h1.running).toBe(false);
    expect(h2.running).toBe(true);
    expect(h1.frame).toBe(1);
    h1.stop(); // stopping the replaced run leaves the current one alone
    cb.dispatch('execute');
    expect(log).toEqual(['b0', 'b1', 'b1']);
    expect(h2.running).toBe(true);
    return h1.done; // the replaced run is finished
  });

  test('stop() from inside a frame action: no later frame runs', () => {
    const clock = fakeScheduler();
    const log: number[] = [];
    let handle: { stop(): void } | undefined;
    const acts = map(linear(integerInterp, 0, 5), (v) => () => {
      log.push(v);
      if (v === 2) handle?.stop();
    });
    handle = run(withTime(acts, timerTime({ scheduler: clock.scheduler })), baseWith(5));
    clock.advance(5000);
    expect(log).toEqual([0, 1, 2]);
  });

  test('two callback times are independent (no module-level state)', () => {
    const log: string[] = [];
    const c1 = callbackTime();
    const c2 = callbackTime();
    run(withTime(frames(log, 'a'), c1), baseWith(3));
    run(withTime(frames(log, 'b'), c2), baseWith(3));
    c1.dispatch('advance');
    c1.dispatch('advance');
    c1.dispatch('execute');
    c2.dispatch('execute');
    expect(log).toEqual(['a2', 'b0']);
    expect([c1.frame, c2.frame]).toEqual([2, 0]);
  });

  test('no run installed, stop, an infinite stream, a bad directive', () => {
    const log: string[] = [];
    const cb = callbackTime();
    cb.dispatch('execute');
    expect(cb.frame).toBe(-1);
    expect(cb.length).toBe(0);
    const h = run(withTime(frames(log), cb), baseWith(3));
    h.stop();
    cb.dispatch('execute');
    expect(log).toEqual([]);
    expect(h.running).toBe(false);
    run(withTime(loop(frames(log)), cb), baseWith(3));
    for (let i = 0; i < 9; i++) cb.dispatch('advance');
    cb.dispatch('execute');
    expect(log).toEqual(['f1']);
    expect(cb.length).toBe(Infinity);
    expect(() => cb.dispatch('redraw' as 'execute')).toThrow(/callbackTime.*redraw/);
  });
});

describe('parSequences (section 6.11)', () => {
  test('both actions per frame, left first, truncating to the shorter', () => {
    const log: string[] = [];
    const q1 = withTime(map(lin(0, 4), (v) => () => log.push(`a${v}`)), instantaneous);
    const q2 = withTime(map(lin(0, 2), (v) => () => log.push(`b${v}`)), constant(instantaneous));
    run(parSequences(q1, q2), baseWith(2));
    expect(log).toEqual(['a0', 'b0', 'a2', 'b1', 'a4', 'b2']);
    log.length = 0;
    const short = withTime(
      map(zip(lin(0, 1), lin(0, 1)), () => () => log.push('s')),
      instantaneous,
    );
    const q3 = withTime(par(map(lin(0, 1), () => () => log.push('p')), map(constant(0), () => () => {})), instantaneous);
    run(parSequences(short, q3), baseWith(3));
    expect(log).toEqual(['s', 'p', 's', 'p', 's', 'p', 's', 'p']);
  });

  test('the three copies of instantaneous of BezCurve: same as pairing then tie', () => {
    const a: string[] = [];
    const b: string[] = [];
    const rp = (out: string[], tag: string) => (v: number) => () => out.push(`${tag}${v}`);
    const q = parSequences(
      parSequences(withTime(map(lin(0, 2), rp(a, 'x')), instantaneous), withTime(map(lin(0, 4), rp(a, 'y')), instantaneous)),
      withTime(map(lin(0, 6), rp(a, 'z')), instantaneous),
    );
    run(q, baseWith(2));
    const tied = map(zip(zip(lin(0, 2), lin(0, 4)), lin(0, 6)), ([[x, y], z]) => () => {
      rp(b, 'x')(x)();
      rp(b, 'y')(y)();
      rp(b, 'z')(z)();
    });
    run(withTime(tied, instantaneous), baseWith(2));
    expect(a).toEqual(b);
    expect(a.slice(0, 3)).toEqual(['x0', 'y0', 'z0']);
  });

  test('different times throw', () => {
    const x = map(lin(0, 1), () => () => {});
    expect(() => parSequences(withTime(x, instantaneous), withTime(x, callbackTime()))).toThrow(/parSequences/);
    expect(() => parSequences(withTime(x, callbackTime()), withTime(x, callbackTime()))).toThrow(/parSequences/);
    const cb = callbackTime();
    expect(() => parSequences(withTime(x, cb), withTime(x, constant(cb)))).not.toThrow();
  });
});
