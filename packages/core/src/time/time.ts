/**
 * Running sequences: `withTime` (the paper's `&&&`), `run` (`=>>>=`), `parSequences` (`++=++`),
 * and the times `instantaneous`, `timerTime` (the paper's FakeTime, generalised) and
 * `callbackTime` (the paper's Callback, with Execute/Advance directives).
 *
 * Laws: `run(withTime(x, instantaneous), b)` runs `frames(x, b).at(0)`, …, `at(n - 1)` in order
 * before it returns; a timer time runs frame `i` at `i * period` ms after the start; a callback
 * time runs exactly the current frame on `'execute'` and holds the last frame of a finite stream.
 * State lives in each time instance: there is no module-level global.
 * @module
 */
import { checkFinite, checkFunction, checkOptions, checkSize, show } from '../errors.js';
import { describeAs } from '../stream/described.js';
import { constantValue } from '../stream/generators.js';
import { par } from '../stream/combinators.js';
import { checkBase, checkFrames, checkStream, type Base, type Frames, type Stream } from '../stream/stream.js';
import type { Action, ActionStream, RunHandle, Sequence, Time } from './types.js';

function isTime(x: unknown): x is Time<RunHandle> {
  return typeof x === 'object' && x !== null && typeof (x as { start?: unknown }).start === 'function';
}

/**
 * Ties an action stream to a time (the paper's `x &&& t`). `time` is a time value such as
 * `instantaneous`, or a stream of them (`constant(cb)`, as the paper writes it).
 * @example
 * const s = withTime(map(linear(numberInterp, 0, 5), (v) => () => console.log(v)), instantaneous);
 */
export function withTime<H extends RunHandle>(actions: ActionStream, time: Time<H> | Stream<Time<H>>): Sequence<H> {
  checkStream('withTime', 'actions', actions);
  if (!isTime(time)) {
    checkStream('withTime', 'time', time);
    const c = constantValue(time as Stream<Time<H>>);
    if (c && !isTime(c.value)) throw new TypeError(`withTime: time must be a Time or a stream of Times, got constant(${show(c.value)})`);
  }
  return { actions, time };
}

function resolve<H extends RunHandle>(fn: string, seq: Sequence<H>, base: Base): { time: Time<H>; frames: Frames<Action> } {
  const t = seq.time;
  if (isTime(t)) return { time: t, frames: actionFrames(fn, seq.actions, base) };
  const c = constantValue(t);
  if (c) {
    if (!isTime(c.value)) throw new TypeError(`${fn}: the time must be a Time or a stream of Times, got constant(${show(c.value)})`);
    return { time: c.value, frames: actionFrames(fn, seq.actions, base) };
  }
  // The frames of `zip(actions, t)`, read directly (so `run` does not bring in the combinators):
  // both applied to the base once, as long as the shorter, the time read from frame 0 (a
  // reduced-motion form of the actions' frames is not carried, as through `zip`).
  const af = seq.actions.frames(base);
  checkFrames(fn, af);
  const tf = t.frames(base);
  checkFrames(fn, tf);
  const length = Math.min(af.length, tf.length);
  if (length === 0) throw new RangeError(`${fn}: the time stream has no frames on this base, so there is no time to run on`);
  af.at(0);
  const time = tf.at(0);
  if (!isTime(time)) throw new TypeError(`${fn}: the time stream must yield Times, got ${show(time)}`);
  return { time, frames: new ActionFrames(fn, { length, at: (i) => af.at(i) }) };
}

/** The frames of an action stream, each checked to be a function when it is read. */
function actionFrames(fn: string, actions: ActionStream, base: Base): Frames<Action> {
  const f = actions.frames(base);
  checkFrames(fn, f);
  return new ActionFrames(fn, f);
}

/** The tag under which `onReducedMotion` frames carry their reduced form (see `stream/reduce-motion.ts`). */
const REDUCED = Symbol.for('kinema.reducedMotion');

/**
 * Frames whose `at` throws a `TypeError` naming `run` for a frame that is not an action. A
 * reduced-motion form carried by the inner frames is carried on, checked the same way.
 */
class ActionFrames implements Frames<Action> {
  readonly length: number;
  constructor(
    private readonly fn: string,
    private readonly inner: Frames<Action>,
  ) {
    this.length = inner.length;
    const reduced = (inner as { [REDUCED]?: unknown })[REDUCED];
    if (typeof reduced === 'function') {
      (this as { [REDUCED]?: () => Frames<Action> })[REDUCED] = () => new ActionFrames(fn, (reduced as () => Frames<Action>)());
    }
  }
  at(i: number): Action {
    const a: unknown = this.inner.at(i);
    if (typeof a !== 'function') {
      throw new TypeError(`${this.fn}: frame ${i} of the action stream is ${show(a)}, not an action (a function); map values to actions first, e.g. map(x, (v) => () => use(v))`);
    }
    return a as Action;
  }
}

/**
 * Finalises a sequence with a base and runs it (the paper's `b =>>>= s`). Data first: the
 * sequence, then the base. Returns the time's handle. Every frame of the stream must be an
 * action (a function): reading one that is not throws a `TypeError` naming `run` and the value.
 * @example
 * const printed: number[] = [];
 * run(withTime(map(linear(numberInterp, 0, 5), (v) => () => printed.push(v)), instantaneous), baseWith(10));
 * printed; // [0, 0.5, 1, 1.5, 2, 2.5, 3, 3.5, 4, 4.5, 5]
 */
export function run<H extends RunHandle>(sequence: Sequence<H>, base: Base): H {
  checkSequence('run', 'the first argument', sequence);
  checkBase('run', base);
  const { time, frames } = resolve('run', sequence, base);
  return time.start(frames);
}

/**
 * Parallel sequences (the paper's `q1 ++=++ q2`): at each frame `q1`'s action, then `q2`'s;
 * truncates to the shorter. Both must use the same time.
 * @example
 * const log: string[] = [];
 * const a = map(linear(integerInterp, 0, 4), (v) => () => log.push(`a${v}`));
 * const b = map(linear(integerInterp, 0, 4), (v) => () => log.push(`b${v}`));
 * run(parSequences(withTime(a, instantaneous), withTime(b, instantaneous)), baseWith(2));
 * log; // ['a0', 'b0', 'a2', 'b2', 'a4', 'b4']
 */
export function parSequences<H extends RunHandle>(q1: Sequence<H>, q2: Sequence<H>): Sequence<H> {
  checkSequence('parSequences', 'q1', q1);
  checkSequence('parSequences', 'q2', q2);
  const timeOf = (q: Sequence<H>): unknown => (isTime(q.time) ? q.time : (constantValue(q.time)?.value ?? q.time));
  if (timeOf(q1) !== timeOf(q2)) {
    throw new TypeError('parSequences: both sequences must be tied to the same time');
  }
  return describeAs({ actions: par(q1.actions, q2.actions), time: q1.time }, () => ({ kind: 'parSequences', children: [{ of: q1 }, { of: q2 }] }));
}

/** Throws a `TypeError` naming `fn` unless `q` is a Sequence: an action stream and a time (or a stream of them). */
function checkSequence(fn: string, name: string, q: unknown): asserts q is Sequence<RunHandle> {
  const ok = typeof q === 'object' && q !== null && 'actions' in q && 'time' in q;
  if (!ok) throw new TypeError(`${fn}: ${name} must be a Sequence (from withTime), got ${show(q)}`);
  checkStream(fn, `${name}.actions`, (q as Sequence).actions);
  const t = (q as Sequence).time;
  if (!isTime(t)) checkStream(fn, `${name}.time`, t);
}

function settledHandle(): RunHandle {
  return { done: Promise.resolve(), stop() {}, running: false };
}

/**
 * Runs every action at once, in order, before `run` returns (the paper's `instantaneous`).
 * A `RangeError` for an infinite stream or one of more than `MAX_SIZE` frames, before any
 * action runs.
 * @example
 * run(withTime(map(linear(integerInterp, 0, 10), (v) => () => console.log(v * v)), instantaneous), baseWith(10));
 */
export const instantaneous: Time<RunHandle> = /* @__PURE__ */ describeAs({
  start(actions) {
    if (actions.length === Infinity) {
      throw new RangeError('instantaneous: the stream is infinite, so running it at once would never return');
    }
    checkSize('instantaneous', 'the number of frames', actions.length);
    for (let i = 0; i < actions.length; i++) actions.at(i)();
    return settledHandle();
  },
}, () => ({ kind: 'instantaneous' }));

/** A timer service (`setTimeout`/`clearTimeout`); inject a fake one in tests. */
export interface Scheduler {
  /** Calls `fn` after `ms` milliseconds; returns a token for `clearTimeout`. */
  setTimeout(fn: () => void, ms: number): unknown;
  /** Cancels a pending call. */
  clearTimeout(token: unknown): void;
}

interface TimerGlobals {
  setTimeout(fn: () => void, ms: number): unknown;
  clearTimeout(token: unknown): void;
}

/** The host's `setTimeout`/`clearTimeout`, looked up when first used (safe to import anywhere). */
export const systemScheduler: Scheduler = {
  setTimeout: (fn, ms) => (globalThis as unknown as TimerGlobals).setTimeout(fn, ms),
  clearTimeout: (token) => (globalThis as unknown as TimerGlobals).clearTimeout(token),
};

/** Options of {@link timerTime}. */
export interface TimerTimeOptions {
  /** Milliseconds between frames (the paper's `delay = 200`). Default 200. */
  readonly period?: number;
  /** Timer service; default {@link systemScheduler}. */
  readonly scheduler?: Scheduler;
  /** Called after every frame but the last (the paper's `flush`). */
  readonly onFlush?: () => void;
  /** Called after each frame with its index. */
  readonly onFrame?: (index: number) => void;
}

/** The handle of a timer run. */
export interface TimerHandle extends RunHandle {
  /** Index of the last frame run (-1 before the first). */
  readonly frame: number;
}

/** The longest delay `setTimeout` honours (2^31 - 1 ms, about 24.8 days); hosts fire longer ones at once. */
const MAX_TIMER_DELAY = 2 ** 31 - 1;

/**
 * Frames on a timer: the first runs at once, the next every `period` ms (the paper's FakeTime:
 * `act, flush, wait`, with no flush after the last frame). Infinite streams run until stopped.
 * `options` must be an object; `period` a finite number in [0, 2^31 - 1] ms; `scheduler` an
 * object with `setTimeout` and `clearTimeout`; `onFlush` and `onFrame` functions: otherwise a
 * `TypeError`/`RangeError` naming `timerTime`.
 * @example
 * const points = map(linear(numberInterp, 0, 1), (v) => () => console.log(v));
 * const handle = run(withTime(points, timerTime({ period: 200 })), baseWith(20)); // 21 frames at 0, 200, …, 4000 ms
 * handle.stop();
 */
export function timerTime(options: TimerTimeOptions = {}): Time<TimerHandle> {
  checkOptions('timerTime', options);
  const period = options.period ?? 200;
  checkFinite('timerTime', 'period', period);
  if (period < 0) throw new RangeError(`timerTime: period must be >= 0, got ${show(period)}`);
  if (period > MAX_TIMER_DELAY) throw new RangeError(`timerTime: period must be at most ${MAX_TIMER_DELAY} ms (what setTimeout can wait), got ${show(period)}`);
  const scheduler = options.scheduler ?? systemScheduler;
  if (typeof scheduler !== 'object' || scheduler === null || typeof scheduler.setTimeout !== 'function' || typeof scheduler.clearTimeout !== 'function') {
    throw new TypeError(`timerTime: scheduler must be an object with setTimeout and clearTimeout functions, got ${show(scheduler)}`);
  }
  const { onFlush, onFrame } = options;
  if (onFlush !== undefined) checkFunction('timerTime', 'onFlush', onFlush);
  if (onFrame !== undefined) checkFunction('timerTime', 'onFrame', onFrame);
  return describeAs<Time<TimerHandle>>({
    start(actions) {
      let frame = -1;
      let running = true;
      let token: unknown;
      let resolveDone!: () => void;
      const done = new Promise<void>((r) => (resolveDone = r));
      const finish = () => {
        running = false;
        resolveDone();
      };
      const step = (i: number) => {
        token = undefined;
        if (!running) return;
        actions.at(i)();
        frame = i;
        onFrame?.(i);
        if (i + 1 < actions.length) {
          onFlush?.();
          token = scheduler.setTimeout(() => step(i + 1), period);
        } else finish();
      };
      const handle: TimerHandle = {
        done,
        get running() {
          return running;
        },
        get frame() {
          return frame;
        },
        stop() {
          if (!running) return;
          if (token !== undefined) scheduler.clearTimeout(token);
          finish();
        },
      };
      if (actions.length === 0) finish();
      else step(0);
      return handle;
    },
  }, () => ({ kind: 'timerTime', params: { period } }));
}

/** A directive to a callback time (the paper's `Execute` / `Advance`). */
export type Directive = 'execute' | 'advance';

/** The handle of a callback-time run. */
export interface CallbackHandle extends RunHandle {
  /** Index of the current frame. */
  readonly frame: number;
  /** Number of frames (may be `Infinity`). */
  readonly length: number;
}

/**
 * A callback time (the paper's `Callback`): `run` installs the sequence's frames as this
 * instance's state (replacing an earlier run's); `dispatch('execute')` runs the current frame,
 * `dispatch('advance')` moves to the next, holding the last frame of a finite stream.
 */
export interface CallbackTime extends Time<CallbackHandle> {
  /** Executes or advances the current run; does nothing when no run is installed. */
  dispatch(directive: Directive): void;
  /** Index of the current frame (-1 when no run is installed). */
  readonly frame: number;
  /** Number of frames of the current run (0 when none). */
  readonly length: number;
}

/**
 * Makes a callback time with its own state (decision 9): drive it from any host (a timer,
 * `requestAnimationFrame`, a test) with `dispatch`.
 * @example
 * const seen: number[] = [];
 * const actions = map(linear(integerInterp, 0, 3), (v) => () => seen.push(v));
 * const cb = callbackTime();
 * run(withTime(actions, cb), baseWith(3));
 * cb.dispatch('execute'); cb.dispatch('advance'); cb.dispatch('execute');
 * seen; // [0, 1]
 */
export function callbackTime(): CallbackTime {
  let current: { frames: Frames<Action>; index: number; stopped: boolean; resolve: () => void } | null = null;
  const time: CallbackTime = {
    get frame() {
      return current ? current.index : -1;
    },
    get length() {
      return current ? current.frames.length : 0;
    },
    dispatch(directive) {
      if (directive !== 'execute' && directive !== 'advance') {
        throw new RangeError(`callbackTime.dispatch: directive must be 'execute' or 'advance', got ${show(directive)}`);
      }
      const c = current;
      if (!c || c.frames.length === 0) return;
      if (directive === 'execute') c.frames.at(c.index)();
      else if (c.index + 1 < c.frames.length) {
        c.index += 1;
        if (c.index === c.frames.length - 1) c.resolve();
      }
    },
    start(actions) {
      if (current) current.resolve();
      let resolveDone!: () => void;
      const done = new Promise<void>((r) => (resolveDone = r));
      const state = { frames: actions, index: 0, stopped: false, resolve: resolveDone };
      current = state;
      if (actions.length <= 1) resolveDone();
      return {
        done,
        get running() {
          return current === state && !state.stopped;
        },
        get frame() {
          return state.index;
        },
        get length() {
          return actions.length;
        },
        stop() {
          state.stopped = true;
          if (current === state) current = null;
          resolveDone();
        },
      };
    },
  };
  return describeAs(time, () => ({ kind: 'callbackTime' }));
}
