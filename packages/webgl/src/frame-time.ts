/**
 * The frame-loop time: `run(withTime(actions, frameTime({ loop })), base)` returns a {@link Player},
 * a transport (play, pause, step, seek, speed, repeat, events) over the random-access frames.
 *
 * Model. The player keeps a continuous position `p` in frames; frame `k` covers `[k, k + 1)`.
 * While playing, `p = p0 + (now - t0) * speed / frameMs` from an anchor `(p0, t0)` that is reset
 * at each play, seek, speed change and return from a hidden tab, so speed changes are continuous
 * and the frame shown at a given wall time does not depend on the display rate. Forward the frame
 * is `floor(p)`; backward it is `ceil(p) - 1` (each frame is shown for its whole duration in both
 * directions), both with a 1e-7 frame tolerance against floating-point error at boundaries.
 *
 * - `'fixed-rate'` (`frameMs = 1000 / fps`): on a display frame where the index changed, the
 *   frame's action runs, then `onRender`, then the `'frame'` event.
 * - `'callback'` (`frameMs = period`, the paper's Callback, spec §8.4): every display frame runs
 *   the current frame (Execute) and renders; the index advances once per `period` ms (Advance).
 *
 * At the end of a finite stream, `repeat` wraps (`k mod length`); otherwise the player holds the
 * last frame (frame 0 backward), stops and emits `'end'` once. Infinite streams never end forward.
 *
 * A run executes and renders its first frame at once (the last one when `speed < 0`). The loop
 * runs only while playing and visible. `play()` after the end starts again from the first frame;
 * `stop()` is `dispose()`.
 *
 * Reduced motion is a transform of the run, not a kill switch. When `reducedMotion` holds at the
 * start of a run (default: the page's `prefers-reduced-motion: reduce`, read through
 * `prefersReducedMotion()` at each run; never in Node), the player plays, with the same transport
 * and events, the frames of:
 * 1. the stream's own reduced form, when the action stream carries one (`onReducedMotion` in core);
 * 2. else frame `reducedMotionFrame`, held for the run's whole length, when that option is given;
 * 3. else `reduceFrames(actions, reducedMotionPolicy)`, default `{ kind: 'jump' }`: every frame is
 *    the last one, so the end state shows at once and `'end'` and `done` still come after the
 *    run's duration. `{ kind: 'hold', at }` holds a frame part of the way, `{ kind: 'shorten',
 *    by }` plays the same path `by` times faster, `{ kind: 'none' }` plays the run as it is.
 * An infinite stream has no end, so under any policy but `'none'` it holds frame
 * `reducedMotionFrame ?? 0` and does not start its loop. `player.reducedMotion` tells which way
 * a run went. The query is not watched: a change applies from the next run.
 *
 * Each `frameTime` has at most one live run: a new run disposes the previous player (as the
 * paper's Callback replaces its state). Two `frameTime`s never share state, and may share one
 * loop: a player subscribes its own callback and stops only that one (`loop.stop(tick)`), so on a
 * multiplexing loop (`rafLoop`, `rendererLoop`) pausing or disposing one never stops another.
 *
 * Allocation: a display frame allocates nothing in the player (its clock state lives in unboxed
 * number fields, listeners are iterated by index); what the frame's action allocates is the
 * action's business (see `bind.ts`).
 * @module
 */
import { reduceFrames, reducedMotionFrames, type Action, type FramePolicy, type Frames } from '@kinema/core';
import type { FrameLoop, FrameTime, FrameTimeOptions, HiddenPolicy, Player, PlayerEvents, VisibilitySource } from './types.js';
import { checkInteger, checkNumber, show } from './errors.js';
import { documentVisibility, prefersReducedMotion } from './loops.js';

/** Tolerance (in frames) against floating-point error at frame boundaries. */
const EPS = 1e-7;

interface Config {
  readonly loop: FrameLoop;
  readonly mode: 'fixed-rate' | 'callback';
  readonly frameMs: number;
  readonly fps: number;
  readonly repeat: boolean;
  readonly speed: number;
  readonly autoplay: boolean;
  readonly hidden: HiddenPolicy;
  readonly maxStep: number;
  readonly visibility: VisibilitySource | undefined;
  readonly reducedMotion: boolean | (() => boolean);
  readonly reducedMotionPolicy: FramePolicy;
  readonly reducedMotionFrame: number | undefined;
  readonly onRender: (() => void) | undefined;
}

function mod(k: number, n: number): number {
  return ((k % n) + n) % n;
}

function checkBoolean(fn: string, name: string, x: unknown): void {
  if (typeof x !== 'boolean') throw new TypeError(`${fn}: ${name} must be a boolean, got ${show(x)}`);
}

function readConfig(options: FrameTimeOptions): Config {
  const fn = 'frameTime';
  if (typeof options !== 'object' || options === null) throw new TypeError(`${fn}: options must be an object with a loop, got ${show(options)}`);
  const { loop } = options;
  if (typeof loop !== 'object' || loop === null || typeof loop.start !== 'function' || typeof loop.stop !== 'function') {
    throw new TypeError(`${fn}: loop must be a FrameLoop ({ start(callback), stop() }), got ${show(loop)}`);
  }
  const mode = options.mode ?? 'fixed-rate';
  if (mode !== 'fixed-rate' && mode !== 'callback') throw new RangeError(`${fn}: mode must be 'fixed-rate' or 'callback', got ${show(mode)}`);
  const fps = options.fps ?? 30;
  checkNumber(fn, 'fps', fps, { value: 0, strict: true });
  const period = options.period ?? 1000 / 30;
  checkNumber(fn, 'period', period, { value: 0, strict: true });
  const repeat = options.repeat ?? false;
  checkBoolean(fn, 'repeat', repeat);
  const speed = options.speed ?? 1;
  checkNumber(fn, 'speed', speed);
  const autoplay = options.autoplay ?? true;
  checkBoolean(fn, 'autoplay', autoplay);
  const hidden = options.hidden ?? 'pause';
  if (hidden !== 'pause' && hidden !== 'catch-up' && hidden !== 'clamp') {
    throw new RangeError(`${fn}: hidden must be 'pause', 'catch-up' or 'clamp', got ${show(hidden)}`);
  }
  const maxStep = options.maxStep ?? 100;
  checkNumber(fn, 'maxStep', maxStep, { value: 0, strict: true });
  const visibility = options.visibility;
  if (visibility !== undefined && (typeof visibility !== 'object' || visibility === null || typeof visibility.onChange !== 'function')) {
    throw new TypeError(`${fn}: visibility must be a VisibilitySource ({ hidden, onChange(fn) }), got ${show(visibility)}`);
  }
  // Default: the page's `prefers-reduced-motion`, read when each run starts (false without a DOM).
  const reducedMotion = options.reducedMotion ?? prefersReducedMotion();
  if (typeof reducedMotion !== 'boolean' && typeof reducedMotion !== 'function') {
    throw new TypeError(`${fn}: reducedMotion must be a boolean or a function, got ${show(reducedMotion)}`);
  }
  const reducedMotionPolicy = options.reducedMotionPolicy ?? DEFAULT_REDUCED_MOTION;
  try {
    reduceFrames(NO_FRAMES, reducedMotionPolicy); // validates the policy now, not at a run
  } catch (e) {
    const message = `${fn}: reducedMotionPolicy is not a policy (${e instanceof Error ? e.message : String(e)})`;
    throw e instanceof TypeError ? new TypeError(message) : new RangeError(message);
  }
  const reducedMotionFrame = options.reducedMotionFrame;
  if (reducedMotionFrame !== undefined) checkInteger(fn, 'reducedMotionFrame', reducedMotionFrame, 0);
  const onRender = options.onRender;
  if (onRender !== undefined && typeof onRender !== 'function') throw new TypeError(`${fn}: onRender must be a function, got ${show(onRender)}`);
  return {
    loop,
    mode,
    frameMs: mode === 'callback' ? period : 1000 / fps,
    fps: mode === 'callback' ? 1000 / period : fps,
    repeat,
    speed,
    autoplay,
    hidden,
    maxStep,
    // The default source looks at `document` now (a call, never at import); none in Node.
    visibility: visibility ?? (hidden === 'clamp' ? undefined : documentVisibility()),
    reducedMotion,
    reducedMotionPolicy,
    reducedMotionFrame,
    onRender,
  };
}

/** The policy `frameTime` applies under reduced motion unless told otherwise: show the end state. */
const DEFAULT_REDUCED_MOTION: FramePolicy = { kind: 'jump' };
const NO_FRAMES: Frames<never> = { length: 0, at: () => undefined as never };

/** Frames that all run frame `k` of `actions` (fetched once, on first use). */
function stillFrames(actions: Frames<Action>, k: number): Frames<Action> {
  let action: Action | null = null;
  return { length: actions.length, at: () => (action ??= actions.at(k)) };
}

/**
 * What a run plays under reduced motion: the stream's own reduced form (`onReducedMotion`), else
 * `reducedMotionFrame` held, else the policy; an infinite stream has no end, so under any policy
 * but `'none'` it holds `reducedMotionFrame ?? 0`. `still` runs change nothing when played.
 */
function reducedRun(actions: Frames<Action>, cfg: Config): { frames: Frames<Action>; still: boolean } {
  const own = reducedMotionFrames(actions);
  if (own !== undefined) {
    checkFrames(own);
    return { frames: own, still: false };
  }
  const policy = cfg.reducedMotionPolicy;
  const L = actions.length;
  if (cfg.reducedMotionFrame === undefined && policy.kind === 'none') return { frames: actions, still: false };
  if (cfg.reducedMotionFrame !== undefined || L === Infinity) {
    const k = cfg.reducedMotionFrame ?? 0;
    return { frames: L === 0 ? actions : stillFrames(actions, L === Infinity ? k : Math.min(k, L - 1)), still: true };
  }
  return { frames: reduceFrames(actions, policy), still: policy.kind !== 'shorten' };
}

function checkFrames(actions: unknown): asserts actions is Frames<Action> {
  const a = actions as { length?: unknown; at?: unknown } | null;
  const ok =
    typeof a === 'object' &&
    a !== null &&
    typeof a.at === 'function' &&
    typeof a.length === 'number' &&
    a.length >= 0 &&
    (Number.isInteger(a.length) || a.length === Infinity);
  if (!ok) throw new TypeError(`frameTime.start: actions must be Frames ({ length, at(i) }), got ${show(actions)}`);
}

/**
 * A frame-loop time with its own state, driven by `options.loop` (a renderer's animation loop,
 * `requestAnimationFrame`, or a fake loop in tests). Its runs return a {@link Player}.
 * @example
 * const time = frameTime({ loop: rafLoop(), fps: 30, repeat: true });
 * const player = run(withTime(map(linear(numberInterp, 0, 360), (a) => () => { mesh.rotation.y = a * Math.PI / 180; }), time), baseWith(30));
 * player.seek(15);
 */
export function frameTime(options: FrameTimeOptions): FrameTime {
  const cfg = readConfig(options);
  let current: Player | null = null;
  return {
    start(actions) {
      checkFrames(actions);
      // One live run per time: the new run replaces the old (spec §8.4).
      current?.dispose();
      const reduced = typeof cfg.reducedMotion === 'function' ? cfg.reducedMotion() === true : cfg.reducedMotion;
      const played = reduced ? reducedRun(actions, cfg) : { frames: actions, still: false };
      let player: Player | null = null; // `let`: a failing first frame disposes before assignment
      player = createPlayer(played.frames, cfg, reduced, played.still, () => {
        if (current === player) current = null;
      });
      current = player;
      return player;
    },
  };
}

function createPlayer(actions: Frames<Action>, cfg: Config, reduced: boolean, still: boolean, onDisposed: () => void): Player {
  const { loop, mode, frameMs, hidden: policy, maxStep, visibility, onRender } = cfg;
  const length = actions.length;
  const finite = length !== Infinity;
  let frames: Frames<Action> | null = actions;

  // Clock state in one object with number fields (NaN = unset): V8 keeps such fields unboxed, so
  // a display frame allocates nothing (closure variables holding doubles would be boxed).
  const c = {
    /** Continuous position in frames; NaN while sitting at the start of `index`'s interval. */
    pos: Number.NaN,
    anchorPos: 0,
    /** Wall time of the anchor; NaN until the next display frame sets it. */
    anchorWall: Number.NaN,
    lastWall: 0,
    /** Current frame index. */
    index: 0,
  };
  let speed = cfg.speed;
  let dir = speed < 0 ? -1 : 1;
  let repeat = cfg.repeat;
  let playing = false;
  let looping = false;
  let suspended = false; // hidden tab under 'pause'
  let hiddenNow = false; // hidden tab under 'catch-up'
  let ended = false;
  let disposed = false;
  let generation = 0; // bumped by transport calls, so a tick notices re-entrant changes

  // Arrays replaced on (un)subscribe, iterated by index: emitting allocates no iterator.
  let frameListeners: readonly PlayerEvents['frame'][] = [];
  let endListeners: readonly PlayerEvents['end'][] = [];
  let resolveDone!: () => void;
  const done = new Promise<void>((r) => (resolveDone = r));
  let unsubscribe: (() => void) | null = null;

  const present = (k: number): void => {
    c.index = k;
    (frames as Frames<Action>).at(k)();
    onRender?.();
    const ls = frameListeners;
    for (let j = 0; j < ls.length; j++) (ls[j] as PlayerEvents['frame'])(k);
  };

  const indexOf = (p: number): number => (dir >= 0 ? Math.floor(p + EPS) : Math.ceil(p - EPS) - 1);

  const stopLoop = (): void => {
    c.anchorWall = Number.NaN;
    if (looping) {
      looping = false;
      loop.stop(tick); // only this player's callback: other times may share the loop
    }
  };

  const startLoop = (): void => {
    if (looping || !playing || suspended || disposed) return;
    looping = true;
    c.anchorWall = Number.NaN;
    loop.start(tick);
  };

  const finishEnd = (): void => {
    playing = false;
    ended = true;
    c.pos = Number.NaN;
    stopLoop();
    const ls = endListeners;
    for (let j = 0; j < ls.length; j++) (ls[j] as PlayerEvents['end'])();
    resolveDone();
  };

  function tick(now: number): void {
    if (disposed || !playing || suspended || typeof now !== 'number' || !Number.isFinite(now)) return;
    if (Number.isNaN(c.anchorWall)) {
      // First display frame after play, seek or a return: the anchor is here, no time has passed.
      c.anchorPos = Number.isNaN(c.pos) ? (dir >= 0 ? c.index : c.index + 1) : c.pos;
      c.pos = c.anchorPos;
      c.anchorWall = now;
      c.lastWall = now;
      if (mode === 'callback' && !hiddenNow) present(c.index);
      return;
    }
    const dt = now - c.lastWall;
    if (dt < 0) c.anchorWall += dt; // a clock going backwards never moves the animation backwards
    else if (policy === 'clamp' && dt > maxStep) c.anchorWall += dt - maxStep;
    c.lastWall = now;
    if (hiddenNow) return; // 'catch-up': time counts, nothing is drawn until the page is back
    const p = c.anchorPos + (now - c.anchorWall) * (speed / frameMs);
    c.pos = p;
    let k = indexOf(p);
    let reachedEnd = false;
    if (k >= length) {
      if (repeat) k = mod(k, length);
      else {
        k = length - 1;
        reachedEnd = true;
      }
    } else if (k < 0) {
      if (repeat && finite) k = mod(k, length);
      else {
        k = 0;
        reachedEnd = true;
      }
    }
    const gen = generation;
    if (mode === 'callback' || k !== c.index) present(k);
    if (disposed || gen !== generation) return;
    if (reachedEnd) finishEnd();
  }

  const checkFrame = (fn: string, k: unknown): number => {
    if (typeof k !== 'number' || !Number.isInteger(k) || k < 0 || k >= length) {
      throw new RangeError(`${fn}: frame must be an integer in [0, ${length}), got ${show(k)}`);
    }
    return k;
  };

  const player: Player = {
    done,
    get running() {
      return !disposed && !ended;
    },
    get frame() {
      return c.index;
    },
    get time() {
      return c.index / cfg.fps;
    },
    get length() {
      return length;
    },
    get fps() {
      return cfg.fps;
    },
    get reducedMotion() {
      return reduced;
    },
    get playing() {
      return playing;
    },
    get speed() {
      return speed;
    },
    set speed(v: number) {
      checkNumber('Player.speed', 'speed', v);
      if (playing && !Number.isNaN(c.anchorWall) && !Number.isNaN(c.pos)) {
        // Re-anchor at the last display frame so the position is continuous.
        c.anchorPos = c.pos;
        c.anchorWall = c.lastWall;
      }
      speed = v;
      if (v !== 0) dir = v < 0 ? -1 : 1;
    },
    get repeat() {
      return repeat;
    },
    set repeat(v: boolean) {
      checkBoolean('Player.repeat', 'repeat', v);
      repeat = v;
    },
    play() {
      if (disposed || length === 0 || playing) return;
      generation++;
      if (ended && finite && !repeat) {
        // Played to the end: play again from the start in the current direction.
        if (speed >= 0 && c.index === length - 1) {
          c.pos = Number.NaN;
          present(0);
        } else if (speed < 0 && c.index === 0) {
          c.pos = Number.NaN;
          present(length - 1);
        }
      }
      if (disposed) return;
      ended = false;
      playing = true;
      startLoop();
    },
    pause() {
      if (!playing) return;
      generation++;
      playing = false;
      stopLoop();
    },
    step(n = 1) {
      if (disposed) return;
      checkInteger('Player.step', 'n', n);
      if (length === 0) return;
      player.pause();
      generation++;
      let k = c.index + n;
      if (finite) k = repeat ? mod(k, length) : Math.min(length - 1, Math.max(0, k));
      else k = Math.max(0, k);
      ended = false;
      c.pos = Number.NaN;
      present(k);
    },
    seek(frame) {
      if (disposed) return;
      const k = checkFrame('Player.seek', frame);
      generation++;
      ended = false;
      c.pos = Number.NaN;
      c.anchorWall = Number.NaN; // if playing, the next display frame re-anchors here
      present(k);
    },
    seekTime(seconds) {
      if (disposed) return;
      checkNumber('Player.seekTime', 'seconds', seconds);
      if (length === 0) return;
      const k = Math.max(0, Math.floor(seconds * cfg.fps + EPS));
      player.seek(finite ? Math.min(length - 1, k) : k);
    },
    render() {
      if (disposed || length === 0) return;
      present(c.index);
    },
    on(event, fn) {
      if (event !== 'frame' && event !== 'end') throw new RangeError(`Player.on: event must be 'frame' or 'end', got ${show(event)}`);
      if (typeof fn !== 'function') throw new TypeError(`Player.on: the listener must be a function, got ${show(fn)}`);
      if (disposed) return () => {};
      if (event === 'frame') {
        const f = fn as PlayerEvents['frame'];
        if (!frameListeners.includes(f)) frameListeners = [...frameListeners, f];
        return () => {
          frameListeners = frameListeners.filter((g) => g !== f);
        };
      }
      const f = fn as PlayerEvents['end'];
      if (!endListeners.includes(f)) endListeners = [...endListeners, f];
      return () => {
        endListeners = endListeners.filter((g) => g !== f);
      };
    },
    dispose() {
      if (disposed) return;
      disposed = true;
      generation++;
      playing = false;
      stopLoop();
      unsubscribe?.();
      unsubscribe = null;
      frameListeners = [];
      endListeners = [];
      frames = null;
      resolveDone();
      onDisposed();
    },
    stop() {
      player.dispose();
    },
  };

  if (visibility && policy !== 'clamp') {
    const sync = (): void => {
      const h = visibility.hidden === true;
      if (policy === 'pause') {
        if (h && !suspended) {
          suspended = true;
          stopLoop(); // `c.pos` keeps the last position: the return resumes from it
        } else if (!h && suspended) {
          suspended = false;
          startLoop();
        }
      } else hiddenNow = h;
    };
    sync();
    unsubscribe = visibility.onChange(sync);
  }

  if (length === 0) {
    ended = true;
    resolveDone();
    return player;
  }
  try {
    // A backward player starts on its last frame; otherwise frame 0 is shown at once. A still
    // infinite run (reduced motion) never changes and never ends, so it does not start the loop.
    present(speed < 0 && finite ? length - 1 : 0);
    if (cfg.autoplay && !disposed && !(still && !finite)) {
      playing = true;
      startLoop();
    }
  } catch (error) {
    // The caller never gets this player, so release what it holds (visibility, loop) now.
    player.dispose();
    throw error;
  }
  return player;
}
