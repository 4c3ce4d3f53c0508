/**
 * Frame-exact export of a range of frames: a PNG sequence in a zip (fflate) or a video (WebM with
 * VP9/VP8, MP4 with H.264) encoded through WebCodecs and muxed by mediabunny, all in the editor.
 *
 * Every frame is sought, not played: for output frame j the editor asks the runner to seek program
 * frame `frames[j]` and draw it at the export size (`export-frame`), and waits for the reply that
 * echoes that request (its `seq`, frame and size); any other reply is dropped. Nothing depends on
 * time, so the file is the same on a slow machine. The runner only sends pixels; the editor builds
 * every file (PNG, zip, video) and downloads it from a `blob:` URL it made.
 *
 * Laws (property-tested in `export.test.ts`):
 * - {@link outputFrames}`(from, to, programFps, fps)` has `max(1, round((to − from + 1) · fps /
 *   programFps))` entries, starts at `from`, never decreases, stays within `[from, to]`, and entry
 *   j is `from + floor(j · programFps / fps)`: output frame j, shown at time j / fps, is the
 *   program frame on screen at that time. With `fps = programFps` it is exactly `from, …, to`.
 * - A zip holds one PNG per output frame, named by output index in order, each decoding to the
 *   runner's pixels byte for byte, with fixed timestamps: the same frames give the same bytes.
 * - A cancelled or failed export downloads nothing, and the runner gets `export-end` (its size,
 *   frame and play state back) unless it was replaced.
 * @module
 */
import { Zip, ZipPassThrough } from 'fflate';
import { LIMITS, type Command, type FromRunner } from '../shared/protocol.js';
import { encodePng } from './png.js';
import type { Restart, RunnerHostEvents } from './runner-host.js';

/** The file formats of an export. */
export type ExportFormat = 'png-zip' | 'webm' | 'mp4';

/** What to export. Frames are the program's frames; `fps` is the output's frame rate. */
export interface ExportSettings {
  readonly from: number;
  readonly to: number;
  readonly fps: number;
  readonly width: number;
  readonly height: number;
  readonly format: ExportFormat;
}

/** The most output frames one export may have (the file is built in memory). */
export const MAX_EXPORT_FRAMES = 3600;
/** The highest output frame rate. */
export const MAX_EXPORT_FPS = 240;

/**
 * The program frame shown by each output frame: output frame j (at time j / `fps`) shows program
 * frame `from + floor(j · programFps / fps)`, for `max(1, round((to − from + 1) · fps / programFps))`
 * output frames, so the output lasts as long as the range does at the program's own rate.
 */
export function outputFrames(from: number, to: number, programFps: number, fps: number): number[] {
  const span = to - from + 1;
  const n = Math.max(1, Math.round((span * fps) / programFps));
  const out = new Array<number>(n);
  const step = programFps / fps;
  for (let j = 0; j < n; j++) {
    // The epsilon keeps j · step on an integer when rounding put it just below one (e.g. 3 · (1/3)·3).
    out[j] = Math.min(to, from + Math.floor(j * step + 1e-9));
  }
  return out;
}

/** The number of output frames of `settings` (see {@link outputFrames}). */
export function outputFrameCount(settings: Pick<ExportSettings, 'from' | 'to' | 'fps'>, programFps: number): number {
  return Math.max(1, Math.round(((settings.to - settings.from + 1) * settings.fps) / programFps));
}

/**
 * Why `settings` cannot be exported from a sequence of `length` frames (Infinity for a stream), or
 * `null` when they can. Sizes are bounded by the protocol's `LIMITS`.
 */
export function settingsProblem(settings: ExportSettings, length: number, programFps: number): string | null {
  const { from, to, fps, width, height } = settings;
  if (!Number.isSafeInteger(from) || from < 0) return `From must be a frame number (0 or more), not ${String(from)}`;
  if (!Number.isSafeInteger(to)) return length === Infinity ? 'An infinite sequence needs an explicit range: set To' : `To must be a frame number, not ${String(to)}`;
  if (to < from) return `To (${to}) is before From (${from})`;
  if (length !== Infinity && to > length - 1) return `To (${to}) is past the last frame (${Math.max(0, length - 1)})`;
  if (!Number.isFinite(fps) || fps <= 0 || fps > MAX_EXPORT_FPS) return `fps must be a number in (0, ${MAX_EXPORT_FPS}], not ${String(fps)}`;
  if (!Number.isInteger(width) || !Number.isInteger(height) || width < 1 || height < 1) return `The size must be whole pixels, not ${String(width)} × ${String(height)}`;
  if (width > LIMITS.exportSide || height > LIMITS.exportSide) return `The size is limited to ${LIMITS.exportSide} × ${LIMITS.exportSide}`;
  if (width * height * 4 > LIMITS.exportBytes) return `${width} × ${height} is more than ${LIMITS.exportBytes / 4 / 2 ** 20} Mpx a frame`;
  const n = outputFrameCount(settings, programFps);
  if (n > MAX_EXPORT_FRAMES) return `${n} frames is more than ${MAX_EXPORT_FRAMES} in one export`;
  return null;
}

/** A file name part made of `title`: lower case, letters, digits and dashes (camel case split). */
export function slugOf(title: string): string {
  const slug = title
    .replace(/([a-z0-9])([A-Z])/g, '$1-$2') // BezCurveTime: bez-curve-time
    .normalize('NFKD')
    .replace(/[\u0300-\u036f]/g, '')
    .toLowerCase()
    .replace(/[^a-z0-9]+/g, '-')
    .slice(0, 60)
    .replace(/^-+|-+$/g, '');
  return slug || 'program';
}

/** The extension of a format's file. */
export function extensionOf(format: ExportFormat): string {
  return format === 'png-zip' ? 'zip' : format;
}

/** The download's name: `<title>-frames-<from>-<to>-<fps>fps.<ext>`. */
export function exportFileName(title: string, settings: ExportSettings): string {
  const fps = Number.isInteger(settings.fps) ? String(settings.fps) : settings.fps.toFixed(3).replace(/0+$/, '').replace('.', '_');
  return `${slugOf(title)}-frames-${settings.from}-${settings.to}-${fps}fps.${extensionOf(settings.format)}`;
}

// ---------------------------------------------------------------- the runner's frames

/** What an export needs of the runner host (a `RunnerHost`, or a fake in tests). */
export interface ExportHost {
  /** Sends a command; its sequence number, or `null` when the runner is not connected. */
  send(command: Command): number | null;
  /** Follows every valid runner message and restart; returns the removal. */
  listen(events: Partial<RunnerHostEvents>): () => void;
}

/** Why an export ended without a file. */
export class ExportError extends Error {
  constructor(
    message: string,
    /** `'cancelled'`: the user cancelled; `'failed'`: anything else. */
    readonly kind: 'cancelled' | 'failed' = 'failed',
  ) {
    super(message);
    this.name = 'ExportError';
  }
}

const RESTART_CAUSE: Record<Restart['reason'], string> = {
  hang: 'it stopped responding',
  'build-timeout': 'a build took too long',
  navigated: 'the program navigated its frame',
  flood: 'it flooded the editor with messages',
  invalid: 'it sent malformed messages',
};

/**
 * The runner's side of one export: `begin`, then `frame` for each frame (each reply matched to its
 * request), then `end`. Fails every waiting request when the runner is replaced, when a new
 * program is loaded, or when a frame's action throws.
 */
export class RunnerFrames {
  private readonly waiting = new Map<number, { frame: number; width: number; height: number; resolve: (p: Uint8Array) => void; reject: (e: ExportError) => void }>();
  private failure: ExportError | null = null;
  private readonly unlisten: () => void;
  private replaced = false;

  constructor(private readonly host: ExportHost) {
    this.unlisten = host.listen({
      message: (msg) => this.onMessage(msg),
      restarted: (r) => {
        this.replaced = true;
        this.fail(new ExportError(`The runner was replaced during the export (${RESTART_CAUSE[r.reason]}); nothing was saved.`));
      },
    });
  }

  /** Pauses the program and opens the runner's export session. */
  begin(): void {
    if (this.host.send({ type: 'export-begin' }) === null) this.fail(new ExportError('The runner is not ready yet; try again when the program runs.'));
    this.check();
  }

  private check(): void {
    if (this.failure) throw this.failure;
  }

  private fail(e: ExportError): void {
    if (this.failure) return;
    this.failure = e;
    for (const w of this.waiting.values()) w.reject(e);
    this.waiting.clear();
  }

  private onMessage(msg: FromRunner): void {
    // Any load during the export (even one that was on its way when it began) swaps the program.
    if (msg.type === 'progress' || msg.type === 'loaded') {
      this.fail(new ExportError('The program was run again during the export; nothing was saved.'));
      return;
    }
    if (msg.type === 'error') {
      this.fail(new ExportError(`A frame of the program threw during the export: ${msg.error.message}`));
      return;
    }
    if (msg.type !== 'export-frame') return;
    const w = this.waiting.get(msg.seq);
    // A reply nobody asked for (or a forged one) is dropped.
    if (!w || w.frame !== msg.frame) return;
    this.waiting.delete(msg.seq);
    if (msg.width !== w.width || msg.height !== w.height) {
      const e = new ExportError(`The runner could not draw ${w.width} × ${w.height} (it drew ${msg.width} × ${msg.height}); try a smaller size.`);
      w.reject(e);
      this.fail(e);
      return;
    }
    w.resolve(new Uint8Array(msg.pixels));
  }

  /** Program frame `frame` drawn at `width × height`, as RGBA rows. */
  frame(frame: number, width: number, height: number): Promise<Uint8Array> {
    if (this.failure) return Promise.reject(this.failure);
    return new Promise((resolve, reject) => {
      const seq = this.host.send({ type: 'export-frame', frame, width, height });
      if (seq === null) {
        reject(new ExportError('The runner is not connected.'));
        return;
      }
      this.waiting.set(seq, { frame, width, height, resolve, reject });
    });
  }

  /** Drops the requests still waiting (their replies will be dropped too). */
  abort(e: ExportError): void {
    this.fail(e);
  }

  /** Closes the session: the runner gets its size, frame and play state back. */
  end(): void {
    this.unlisten();
    this.waiting.clear();
    // A replaced runner has no session; the new one plays the restored program as it is.
    if (!this.replaced) this.host.send({ type: 'export-end' });
  }
}

// ---------------------------------------------------------------- file builders

/** Where encoded frames go. */
export interface FrameSink {
  /** Adds output frame `index` (RGBA rows). */
  add(pixels: Uint8Array, index: number): Promise<void>;
  /** The finished file. */
  finish(): Promise<Blob>;
  /** Discards everything. */
  cancel(): Promise<void>;
}

/** A fixed modification time for zip entries (the DOS epoch), so equal frames give equal bytes. */
const ZIP_MTIME = new Date(1980, 0, 1, 0, 0, 0);

/** A zip of PNGs named `<prefix>-<index>.png` (index zero-padded to the width of `count − 1`). */
export function zipSink(prefix: string, count: number, width: number, height: number): FrameSink {
  const chunks: Uint8Array[] = [];
  let error: Error | null = null;
  let finished: (() => void) | null = null;
  const zip = new Zip((err, data, final) => {
    if (err) error = err;
    else chunks.push(data);
    if (final) finished?.();
  });
  const digits = Math.max(4, String(count - 1).length);
  let cancelled = false;
  return {
    async add(pixels, index) {
      if (cancelled) return;
      const entry = new ZipPassThrough(`${prefix}-${String(index).padStart(digits, '0')}.png`);
      entry.mtime = ZIP_MTIME;
      zip.add(entry);
      entry.push(encodePng(pixels, width, height), true);
      if (error) throw error;
    },
    finish() {
      return new Promise<Blob>((resolve, reject) => {
        finished = () => (error ? reject(error) : resolve(new Blob(chunks as BlobPart[], { type: 'application/zip' })));
        zip.end();
      });
    },
    async cancel() {
      cancelled = true;
      zip.terminate();
      chunks.length = 0;
    },
  };
}

/** The codecs tried for each video format, best first (mediabunny's names). */
export const VIDEO_CODECS = { webm: ['vp9', 'vp8'], mp4: ['avc'] } as const;

/** Whether a video format can be encoded at a size: its codec, or why not. */
export type VideoSupport = { readonly ok: true; readonly codec: 'vp9' | 'vp8' | 'avc' } | { readonly ok: false; readonly reason: string };

/** Asks WebCodecs (`VideoEncoder.isConfigSupported`, through mediabunny) which codec of `format` encodes `width × height`. */
export async function videoSupport(format: 'webm' | 'mp4', width: number, height: number, fps: number): Promise<VideoSupport> {
  if (typeof VideoEncoder === 'undefined') return { ok: false, reason: 'this browser has no WebCodecs VideoEncoder' };
  if (!Number.isInteger(width) || !Number.isInteger(height) || width < 1 || height < 1) return { ok: false, reason: 'the size is not valid' };
  const mb = await import('mediabunny');
  for (const codec of VIDEO_CODECS[format]) {
    try {
      if (await mb.canEncodeVideo(codec, { width, height, quality: mb.QUALITY_HIGH, ...(Number.isFinite(fps) && fps > 0 ? { frameRate: fps } : {}) })) return { ok: true, codec };
    } catch {
      // An option this codec refuses: try the next one.
    }
  }
  const names = { webm: 'VP9 or VP8', mp4: 'H.264' }[format];
  return { ok: false, reason: `this browser cannot encode ${names} at ${width} × ${height}` };
}

/** A WebM or MP4 file of the frames, encoded by WebCodecs and muxed by mediabunny. */
export async function videoSink(format: 'webm' | 'mp4', codec: 'vp9' | 'vp8' | 'avc', width: number, height: number, fps: number): Promise<FrameSink> {
  const mb = await import('mediabunny');
  const target = new mb.BufferTarget();
  const output = new mb.Output({ format: format === 'webm' ? new mb.WebMOutputFormat() : new mb.Mp4OutputFormat({ fastStart: 'in-memory' }), target });
  const source = new mb.VideoSampleSource({ codec, quality: mb.QUALITY_HIGH, sizeChangeBehavior: 'deny' });
  output.addVideoTrack(source, { frameRate: fps });
  await output.start();
  return {
    async add(pixels, index) {
      const sample = new mb.VideoSample(pixels, { format: 'RGBA', codedWidth: width, codedHeight: height, timestamp: index / fps, duration: 1 / fps });
      try {
        await source.add(sample);
      } finally {
        sample.close();
      }
    },
    async finish() {
      source.close();
      await output.finalize();
      const buffer = target.buffer;
      if (!buffer) throw new ExportError('The video muxer produced no file.');
      return new Blob([buffer], { type: format === 'webm' ? 'video/webm' : 'video/mp4' });
    },
    async cancel() {
      if (output.state !== 'canceled' && output.state !== 'finalized') await output.cancel();
    },
  };
}

// ---------------------------------------------------------------- the pipeline

/** Progress of an export: output frames done of all. */
export type ExportProgress = (done: number, total: number) => void;

/** How many frame requests may be out at once (the runner answers them in order). */
export const PIPELINE_DEPTH = 2;

/**
 * Exports `settings` of a program running at `programFps`: opens the runner's session, requests
 * each output frame's program frame (at most {@link PIPELINE_DEPTH} at once, each reply matched to
 * its request), hands the pixels in order to `sink`, and returns the finished file. On `signal`'s
 * abort or any failure the sink is cancelled and an {@link ExportError} thrown; the runner's
 * session is closed in every case.
 */
export async function runExport(host: ExportHost, settings: ExportSettings, programFps: number, sink: FrameSink, progress: ExportProgress, signal: AbortSignal): Promise<Blob> {
  const frames = outputFrames(settings.from, settings.to, programFps, settings.fps);
  const runner = new RunnerFrames(host);
  const cancelled = (): ExportError => new ExportError('Export cancelled; nothing was saved.', 'cancelled');
  // Cancelling fails the requests out at once; their replies, when they come, are dropped.
  const onAbort = (): void => runner.abort(cancelled());
  const stopIfCancelled = (): void => {
    if (signal.aborted) throw cancelled();
  };
  signal.addEventListener('abort', onAbort);
  try {
    stopIfCancelled();
    runner.begin();
    const inFlight: Promise<Uint8Array>[] = [];
    let next = 0;
    const request = (): void => {
      const k = frames[next++] as number;
      const p = runner.frame(k, settings.width, settings.height);
      // Rejections are read in order below; this keeps an early one from counting as unhandled.
      p.catch(() => {});
      inFlight.push(p);
    };
    progress(0, frames.length);
    for (let j = 0; j < frames.length; j++) {
      while (next < frames.length && inFlight.length < PIPELINE_DEPTH) request();
      const pixels = await (inFlight.shift() as Promise<Uint8Array>);
      stopIfCancelled();
      await sink.add(pixels, j);
      stopIfCancelled();
      progress(j + 1, frames.length);
    }
    const blob = await sink.finish();
    stopIfCancelled();
    return blob;
  } catch (e) {
    await sink.cancel().catch(() => {});
    if (signal.aborted) throw new ExportError('Export cancelled; nothing was saved.', 'cancelled');
    if (e instanceof ExportError) throw e;
    throw new ExportError(`The export failed: ${e instanceof Error ? e.message : String(e)}`);
  } finally {
    signal.removeEventListener('abort', onAbort);
    runner.end();
  }
}
