/**
 * The postMessage protocol between the editor page and the sandboxed runner iframe.
 *
 * The editor sends commands, each with a sequence number `seq`; the runner acknowledges every
 * command (`ack`) as soon as it has handled it and sends a `heartbeat` twice a second, so the
 * editor can tell a hung runner (an endless loop) from a busy one. Every message carries
 * `kinema: 1` so stray messages (extensions, devtools) are ignored.
 * @module
 */

/** Marker carried by every protocol message. */
export const TAG = 1;

/** Where an evaluation failed. */
export type ErrorPhase = 'syntax' | 'module' | 'build' | 'first-frame' | 'frame' | 'loop' | 'timeout';

/** An error of a program, with its 1-based source line when known. */
export interface ProgramError {
  readonly message: string;
  readonly phase: ErrorPhase;
  readonly line: number | null;
  readonly column: number | null;
}

/** One sampled value plot. */
export interface PlotData {
  readonly name: string;
  /** Frames of the stream on the plot's base (before down-sampling); may be a cap for infinite streams. */
  readonly length: number;
  /** Frame index of each sample (down-sampled to at most a few thousand). */
  readonly index: readonly number[];
  /** One series per numeric component. */
  readonly series: readonly { readonly label: string; readonly values: readonly number[] }[];
  /** `true` when the plot's base is the run's base, so frame k of the player is sample k. */
  readonly sameBase: boolean;
  /** Why (part of) the stream is not plotted, e.g. non-numeric values. */
  readonly note: string | null;
}

/** What the runner's transport is doing. */
export interface TransportState {
  readonly frame: number;
  readonly length: number;
  readonly fps: number;
  readonly time: number;
  readonly playing: boolean;
  readonly speed: number;
  readonly repeat: boolean;
  /** `false` when the program returned no player (e.g. an instantaneous run). */
  readonly hasPlayer: boolean;
}

/** Load a program; the runner keeps the current one unless the new one builds and draws. */
export interface LoadCommand {
  readonly type: 'load';
  readonly id: number;
  readonly source: string;
  readonly frame: number;
  readonly playing: boolean;
  readonly speed: number;
  readonly repeat: boolean;
}

/** Commands of the editor page (without their sequence number). */
export type Command =
  | LoadCommand
  | { readonly type: 'play' }
  | { readonly type: 'pause' }
  | { readonly type: 'toggle' }
  | { readonly type: 'seek'; readonly frame: number }
  | { readonly type: 'step'; readonly n: number }
  | { readonly type: 'speed'; readonly value: number }
  | { readonly type: 'repeat'; readonly value: boolean }
  | { readonly type: 'export' }
  | { readonly type: 'ping' };

/** A command as sent. */
export type ToRunner = Command & { readonly kinema: typeof TAG; readonly seq: number };

/** Messages of the runner. */
export type FromRunnerBody =
  | { readonly type: 'hello' }
  | { readonly type: 'ack'; readonly seq: number }
  | { readonly type: 'heartbeat' }
  | { readonly type: 'state'; readonly state: TransportState }
  | { readonly type: 'loaded'; readonly id: number; readonly ok: true }
  | { readonly type: 'loaded'; readonly id: number; readonly ok: false; readonly error: ProgramError; readonly output: readonly string[] }
  | { readonly type: 'error'; readonly error: ProgramError }
  | { readonly type: 'print'; readonly lines: readonly string[]; readonly reset: boolean }
  | { readonly type: 'plots'; readonly plots: readonly PlotData[] }
  | { readonly type: 'drawn'; readonly id: number; readonly frame: number }
  | { readonly type: 'export'; readonly seq: number; readonly dataUrl: string; readonly width: number; readonly height: number }
  | { readonly type: 'probe'; readonly localStorage: string };

/** A runner message as sent. */
export type FromRunner = FromRunnerBody & { readonly kinema: typeof TAG };

/** `true` when `data` looks like a protocol message. */
export function isProtocolMessage(data: unknown): data is { kinema: typeof TAG; type: string } {
  return typeof data === 'object' && data !== null && (data as { kinema?: unknown }).kinema === TAG && typeof (data as { type?: unknown }).type === 'string';
}
