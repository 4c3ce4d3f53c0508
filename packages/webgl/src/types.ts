/**
 * The public shapes of `@kinema/webgl`'s time and stage: the contract between the adapter, the
 * gallery examples, the playground and the tests. Implementations live beside this file.
 * @module
 */
import type { Base, FramePolicy, RunHandle, Stream, Time } from '@kinema/core';
import type { Camera, Scene, WebGLRenderer } from 'three';

/**
 * A source of display frames: `renderer.setAnimationLoop`, `requestAnimationFrame`, or a fake in
 * tests. A loop may serve several subscribers (`rafLoop` and `rendererLoop` do): `start(cb)` adds
 * `cb`, `stop(cb)` removes only `cb`, `stop()` removes them all. A player always stops with its
 * own callback, so any number of `frameTime`s can share one such loop. A loop that keeps a single
 * callback (ignoring the argument of `stop`) must drive one `frameTime` only.
 */
export interface FrameLoop {
  /** Starts calling `callback(timeMs)` once per display frame (timeMs: a monotonic clock, ms). Starting a callback twice is one subscription. */
  start(callback: (timeMs: number) => void): void;
  /** Stops calling `callback`, or every callback when it is omitted. Idempotent. */
  stop(callback?: (timeMs: number) => void): void;
}

/** Whether the page is hidden, and a way to hear when that changes (`document.visibilityState`, or a fake). */
export interface VisibilitySource {
  /** `true` while the page is hidden. */
  readonly hidden: boolean;
  /** Calls `fn` when `hidden` changes; returns an unsubscribe function. */
  onChange(fn: () => void): () => void;
}

/** What a frame-loop time does with the time a hidden tab was away. */
export type HiddenPolicy = 'pause' | 'catch-up' | 'clamp';

/** Options of `frameTime`. */
export interface FrameTimeOptions {
  /** The display frame source (inject a fake in tests). */
  readonly loop: FrameLoop;
  /**
   * `'fixed-rate'` (default): `fps` frames per second of wall time, whatever the display rate.
   * `'callback'`: the paper's Callback: every display frame executes the current frame, and one
   * Advance happens per `period` ms.
   */
  readonly mode?: 'fixed-rate' | 'callback';
  /** Frames per second of wall time in fixed-rate mode. Default 30. */
  readonly fps?: number;
  /** Milliseconds per Advance in callback mode. Default 1000 / 30. */
  readonly period?: number;
  /** At the end of a finite stream: `true` wraps to frame 0, `false` (default) holds the last frame. */
  readonly repeat?: boolean;
  /** Playback speed; negative plays backwards. Default 1. */
  readonly speed?: number;
  /** Start playing when `run` is called. Default true. */
  readonly autoplay?: boolean;
  /** Hidden-tab policy. Default `'pause'`. */
  readonly hidden?: HiddenPolicy;
  /** Largest wall-time step (ms) taken in one display frame under `'clamp'`. Default 100. */
  readonly maxStep?: number;
  /** The visibility source; default `document` when there is one. */
  readonly visibility?: VisibilitySource;
  /**
   * Whether reduced motion applies to a run: a boolean, or a function asked at the start of each
   * run. Default `prefersReducedMotion()`: the page's `(prefers-reduced-motion: reduce)` media
   * query (false where there is no `matchMedia`, e.g. Node). Pass `false` to always play as written.
   */
  readonly reducedMotion?: boolean | (() => boolean);
  /**
   * What a run plays under reduced motion, unless its action stream carries its own reduced form
   * (core's `onReducedMotion`): core's `reduceFrames(actions, policy)`. Default `{ kind: 'jump' }`
   * (every frame is the last frame: the end state at once, events at their usual times).
   */
  readonly reducedMotionPolicy?: FramePolicy;
  /**
   * When given, reduced motion holds this frame (clamped to the stream) for the whole run, instead
   * of the policy. Also the frame an infinite stream holds (default 0).
   */
  readonly reducedMotionFrame?: number;
  /** Called after each executed frame action (a stage renders its scene here). */
  readonly onRender?: () => void;
}

/** Events a player emits. */
export interface PlayerEvents {
  /** A frame was executed (and rendered); the argument is its index. */
  readonly frame: (frame: number) => void;
  /** A finite stream reached its last frame while playing forward (or frame 0 backward) without repeat. */
  readonly end: () => void;
}

/** The handle of a run on a frame-loop time: a transport over random-access frames. */
export interface Player extends RunHandle {
  /** Starts or resumes playback. */
  play(): void;
  /** Pauses, keeping the current frame. */
  pause(): void;
  /** Moves by `n` frames (default 1; negative steps back), executes and renders that frame. Pauses. */
  step(n?: number): void;
  /** Jumps to frame `k` in O(1), executes and renders it. Keeps the play state. */
  seek(frame: number): void;
  /**
   * Jumps to the frame showing time `seconds` (frame `k` covers `[k / fps, (k + 1) / fps)`, so
   * `floor(seconds * fps)`, clamped to the frames), executes and renders it, like {@link Player.seek}.
   * With a clip sampled on `clipTimes(c, fps)`, `seekTime(t)` shows `c` at the frame time at or before `t`.
   */
  seekTime(seconds: number): void;
  /** Executes and renders the current frame again. */
  render(): void;
  /** Playback speed (negative plays backwards). */
  speed: number;
  /** Wrap at the end (`true`) or hold the last frame (`false`). */
  repeat: boolean;
  /** Current frame index. */
  readonly frame: number;
  /** Current time in seconds (`frame / fps`). */
  readonly time: number;
  /** Number of frames (may be `Infinity`). */
  readonly length: number;
  /** Frames per second of this player. */
  readonly fps: number;
  /** `true` while playing. */
  readonly playing: boolean;
  /** `true` when reduced motion applied at the start of this run, so it plays its reduced form. */
  readonly reducedMotion: boolean;
  /** Subscribes to an event; returns an unsubscribe function. */
  on<E extends keyof PlayerEvents>(event: E, fn: PlayerEvents[E]): () => void;
  /** Stops the loop, removes every listener and releases the frames. Idempotent. */
  dispose(): void;
}

/** A frame-loop time: `run(withTime(actions, time), base)` returns a {@link Player}. */
export type FrameTime = Time<Player>;

/** Options of `createStage`. */
export interface StageOptions {
  /** Drawing-buffer width in CSS pixels. Default: the canvas's `clientWidth` or 640. */
  readonly width?: number;
  /** Drawing-buffer height in CSS pixels. Default: the canvas's `clientHeight` or 400. */
  readonly height?: number;
  /** Device pixel ratio. Default 1 (deterministic pixels). */
  readonly pixelRatio?: number;
  /** Antialiasing. Default true. */
  readonly antialias?: boolean;
  /** Keep the drawing buffer for screenshots and PNG export. Default true. */
  readonly preserveDrawingBuffer?: boolean;
  /** Frame loop; default the renderer's `setAnimationLoop`. */
  readonly loop?: FrameLoop;
  /**
   * A renderer to draw with instead of creating one (the stage configures it, owns it and disposes
   * it). Lets hosts share a renderer and lets Node tests inject a renderer-like object.
   */
  readonly renderer?: WebGLRenderer;
  /**
   * Options passed to the stage's frame-loop time (loop and onRender are the stage's), including
   * its reduced-motion behaviour (`reducedMotion`, `reducedMotionPolicy`, `reducedMotionFrame`).
   */
  readonly time?: Omit<FrameTimeOptions, 'loop' | 'onRender'>;
  /** Where `stage.print` writes. Default: `console.log`. */
  readonly print?: (line: string) => void;
  /** Where `stage.plot` registers plots. Default: ignored. */
  readonly plot?: (name: string, stream: Stream<unknown>, base: Base | undefined) => void;
}

/** One canvas, one renderer, one frame loop, one frame-loop time: what an example draws on. */
export interface Stage {
  /** The canvas. */
  readonly canvas: HTMLCanvasElement;
  /** The renderer drawing on it. */
  readonly renderer: WebGLRenderer;
  /** Width in CSS pixels. */
  readonly width: number;
  /** Height in CSS pixels. */
  readonly height: number;
  /** The stage's frame-loop time: `run(withTime(actions, stage.time), base)` returns a {@link Player}. */
  readonly time: FrameTime;
  /** The player of the latest run on `time`, or `null`. */
  readonly player: Player | null;
  /** Sets what `render` draws: after every frame's action the stage renders `scene` with `camera`. */
  show(scene: Scene, camera: Camera): void;
  /** Renders the shown scene now. */
  render(): void;
  /** Text output (Simple prints its squares here). */
  print(line: string): void;
  /** Registers a value plot of `stream` over `base` (default: the base of the latest run). */
  plot<A>(name: string, stream: Stream<A>, base?: Base): void;
  /** Disposes the player, the loop and the renderer. Idempotent. */
  dispose(): void;
}
