/**
 * The shapes of time (paper §2.5): actions, run handles, times and sequences.
 * @module
 */
import type { Stream } from '../stream/stream.js';
import type { Frames } from '../stream/stream.js';

/** A side effect run at one frame (the paper's `Action = IO ()`). */
export type Action = () => void;

/** A stream of actions (the paper's `ActionStream`). */
export type ActionStream = Stream<Action>;

/** What `run` returns: a way to stop the run and to learn when it has finished. */
export interface RunHandle {
  /** Resolves when the last frame of a finite stream has run, or when the run is stopped. */
  readonly done: Promise<void>;
  /** Stops the run: no further frame runs. Idempotent. */
  stop(): void;
  /** `true` until the run has finished or been stopped. */
  readonly running: boolean;
}

/**
 * An interpretation of time (the paper's `class Time t`): how the frames of a sequence are run.
 * `H` is the handle its runs return (a `Player` for the three.js frame loop).
 */
export interface Time<H extends RunHandle = RunHandle> {
  /** Runs the action frames according to this time; returns the run's handle. */
  readonly start: (actions: Frames<Action>) => H;
}

/**
 * An action stream tied to a time (the paper's `Sequence`, made by `x &&& t`, here `withTime`).
 */
export interface Sequence<H extends RunHandle = RunHandle> {
  /** The actions, one per frame. */
  readonly actions: ActionStream;
  /** The time: a time value, or a stream of them (the paper's `constant cb`, `instantaneous`). */
  readonly time: Time<H> | Stream<Time<H>>;
}
