/**
 * The postMessage protocol between the editor page and the sandboxed runner iframe.
 *
 * The channel is a `MessagePort` handed to the runner once, when its page has loaded and before
 * any program ran ({@link ConnectMessage}); nothing else travels over `window.postMessage`, so a
 * page the runner frame is navigated to never receives a command. The editor treats everything
 * that arrives on the port as untrusted: `validate.ts` checks each message against the schema
 * below (types, sizes, enums) and builds a fresh object from the fields it knows.
 *
 * The editor sends commands, each with a sequence number `seq`; the runner acknowledges every
 * command (`ack`) as soon as it has handled it and sends a `heartbeat` twice a second, so the
 * editor can tell a hung runner (an endless loop) from a busy one. Every message carries
 * `kinema: 1`.
 * @module
 */

/** Marker carried by every protocol message. */
export const TAG = 1;

/** The one message sent over `window.postMessage`: it transfers the runner's end of the channel. */
export interface ConnectMessage {
  readonly kinema: typeof TAG;
  readonly type: 'connect';
}

/**
 * Size limits of runner messages. The runner keeps within them (it truncates and batches); the
 * editor drops any message beyond them.
 */
export const LIMITS = {
  /** Characters of one output line, of an error message, of a plot name or note. */
  line: 2000,
  /** Lines in one `print` message, and in the output of a failed load. */
  printLines: 1000,
  /** Plots in one `plots` message. */
  plots: 32,
  /** Series in one plot. */
  series: 16,
  /** Samples in one plot series (and in its index). */
  samples: 4096,
  /** Width or height of an exported frame, in pixels. */
  exportSide: 8192,
  /** Bytes of one exported frame (RGBA). */
  exportBytes: 64 * 1024 * 1024,
  /** Blocks in one `timeline` message. */
  timelineBlocks: 600,
  /** Rows of a timeline. */
  timelineRows: 40,
  /** Characters of a timeline block's label. */
  timelineLabel: 200,
} as const;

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

/**
 * Steps of building a load, reported as each begins. The editor's watchdog gives each step its own
 * limit: the steps that run the program's code (`module`, `build`, `first-frame`) get the short
 * build limit, the runner's own heavy steps (`transpile`, `stage`: creating the WebGL context,
 * `compile`: compiling the shown scene's shaders) a long one, so a slow machine is not taken for a
 * hung program.
 */
export type LoadStep = 'transpile' | 'module' | 'stage' | 'build' | 'compile' | 'first-frame';

/** The steps that run program code. */
export const PROGRAM_STEPS: readonly LoadStep[] = ['module', 'build', 'first-frame'];

/** Where the code that built a timeline block is (1-based lines and columns; the end is exclusive). */
export interface SourceRange {
  readonly line: number;
  readonly column: number;
  readonly endLine: number;
  readonly endColumn: number;
}

/** One block of the timeline: a part of the running sequence's description (see `runner/describe.ts`). */
export interface TimelineBlock {
  /** Row, 0 at the top. */
  readonly row: number;
  /** First frame it shows in. */
  readonly start: number;
  /** Frame after the last it shows in (`Infinity` for a loop). */
  readonly end: number;
  /** The generator or combinator (`'seq'`, `'clip'`, …). */
  readonly kind: string;
  /** Its one-line description. */
  readonly label: string;
  /** Index of the parent block (-1 for the root). */
  readonly parent: number;
  /** Index of the last block of its subtree (itself when it has no children). */
  readonly last: number;
  /** Frames per pass of a `repeat` or `loop` (its first pass is its subtree), else `null`. */
  readonly period: number | null;
  /** The code that built it, when known. */
  readonly source: SourceRange | null;
}

/** The running sequence as a timeline. */
export interface TimelineData {
  /** Frames of the run (`Infinity` for an infinite one). */
  readonly length: number;
  /** Rows used. */
  readonly rows: number;
  readonly blocks: readonly TimelineBlock[];
  /** Why some of it is not shown, or `null`. */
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
  /** The loop guard's limit while this program builds, in ms (0: the normal limit). */
  readonly loopLimitMs: number;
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
  | ExportBeginCommand
  | ExportFrameCommand
  | { readonly type: 'export-end' }
  /** Motion trail and onion skin of the moved objects; `window`: the frames of an infinite run's cycle. */
  | { readonly type: 'overlay'; readonly trail: boolean; readonly onion: boolean; readonly window: number }
  | { readonly type: 'ping' };

/**
 * Starts a frame-exact export: the runner pauses the live program and remembers its frame and play
 * state, which `export-end` restores (with the canvas size). A new load ends the session too.
 */
export interface ExportBeginCommand {
  readonly type: 'export-begin';
}

/**
 * One frame of an export: the runner seeks frame `frame` (clamped to the sequence like `seek`),
 * draws it at `width × height` and replies with an `export-frame` report echoing the three fields.
 * Nothing in the pipeline depends on time, so the pixels are those of frame `frame` on any machine.
 */
export interface ExportFrameCommand {
  readonly type: 'export-frame';
  readonly frame: number;
  readonly width: number;
  readonly height: number;
}

/** A command as sent. */
export type ToRunner = Command & { readonly kinema: typeof TAG; readonly seq: number };

/** Messages of the runner. */
export type FromRunnerBody =
  | { readonly type: 'hello' }
  /** `ms`: how long the runner took to handle the command (its own measure of how busy it is). */
  | { readonly type: 'ack'; readonly seq: number; readonly ms: number }
  | { readonly type: 'heartbeat' }
  | { readonly type: 'progress'; readonly id: number; readonly step: LoadStep }
  | { readonly type: 'state'; readonly state: TransportState }
  | { readonly type: 'loaded'; readonly id: number; readonly ok: true }
  | { readonly type: 'loaded'; readonly id: number; readonly ok: false; readonly error: ProgramError; readonly output: readonly string[] }
  | { readonly type: 'error'; readonly error: ProgramError }
  | { readonly type: 'print'; readonly lines: readonly string[]; readonly reset: boolean }
  | { readonly type: 'plots'; readonly plots: readonly PlotData[] }
  | { readonly type: 'drawn'; readonly id: number; readonly frame: number }
  /** The live program's timeline (`null`: it made no run that can be described). */
  | { readonly type: 'timeline'; readonly id: number; readonly timeline: TimelineData | null }
  /** The canvas as RGBA pixels, rows top to bottom (`width * height * 4` bytes); the editor encodes the PNG. */
  | { readonly type: 'export'; readonly seq: number; readonly width: number; readonly height: number; readonly pixels: ArrayBuffer }
  /** Frame `frame` of an export drawn at `width × height`, as RGBA rows top to bottom; echoes its `export-frame` command. */
  | { readonly type: 'export-frame'; readonly seq: number; readonly frame: number; readonly width: number; readonly height: number; readonly pixels: ArrayBuffer }
  | { readonly type: 'probe'; readonly localStorage: string };

/** A runner message as sent. */
export type FromRunner = FromRunnerBody & { readonly kinema: typeof TAG };

/** `true` when `data` looks like a protocol message (the runner's check of the editor's commands). */
export function isProtocolMessage(data: unknown): data is { kinema: typeof TAG; type: string } {
  return typeof data === 'object' && data !== null && (data as { kinema?: unknown }).kinema === TAG && typeof (data as { type?: unknown }).type === 'string';
}
