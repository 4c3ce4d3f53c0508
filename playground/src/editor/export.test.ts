import fc from 'fast-check';
import { unzipSync } from 'fflate';
import { PNG } from 'pngjs';
import { describe, expect, it } from 'vitest';
import { LIMITS, type Command, type FromRunner } from '../shared/protocol.js';
import {
  ExportError,
  exportFileName,
  MAX_EXPORT_FRAMES,
  outputFrameCount,
  outputFrames,
  runExport,
  settingsProblem,
  slugOf,
  zipSink,
  type ExportHost,
  type ExportSettings,
} from './export.js';
import { crc32, encodePng } from './png.js';
import type { Restart, RunnerHostEvents } from './runner-host.js';

describe('outputFrames', () => {
  it('is from..to when the output runs at the program fps', () => {
    fc.assert(
      fc.property(fc.nat(1000), fc.nat(300), fc.double({ min: 1, max: 240, noNaN: true }), (from, span, fps) => {
        expect(outputFrames(from, from + span, fps, fps)).toEqual(Array.from({ length: span + 1 }, (_, i) => from + i));
      }),
    );
  });

  it('has round(span · fps / programFps) entries (at least one), starts at from, never decreases, stays in [from, to], and entry j is from + floor(j · programFps / fps)', () => {
    fc.assert(
      fc.property(fc.nat(1000), fc.nat(60), fc.integer({ min: 1, max: 60 }), fc.integer({ min: 1, max: 60 }), (from, span, programFps, fps) => {
        const to = from + span;
        const frames = outputFrames(from, to, programFps, fps);
        expect(frames.length).toBe(Math.max(1, Math.round(((span + 1) * fps) / programFps)));
        expect(frames.length).toBe(outputFrameCount({ from, to, fps }, programFps));
        expect(frames[0]).toBe(from);
        for (let j = 0; j < frames.length; j++) {
          const k = frames[j] as number;
          expect(k).toBeGreaterThanOrEqual(from);
          expect(k).toBeLessThanOrEqual(to);
          if (j > 0) expect(k).toBeGreaterThanOrEqual(frames[j - 1] as number);
          // Integer rates: the exact rational floor.
          expect(k).toBe(Math.min(to, from + Math.floor((j * programFps) / fps)));
        }
      }),
    );
  });

  it('halves and doubles as expected', () => {
    expect(outputFrames(0, 9, 30, 15)).toEqual([0, 2, 4, 6, 8]);
    expect(outputFrames(0, 2, 10, 20)).toEqual([0, 0, 1, 1, 2, 2]);
    expect(outputFrames(4, 4, 30, 1)).toEqual([4]);
  });
});

describe('settingsProblem', () => {
  const ok: ExportSettings = { from: 0, to: 9, fps: 30, width: 640, height: 400, format: 'png-zip' };
  it('accepts the defaults of a finite sequence', () => {
    expect(settingsProblem(ok, 10, 30)).toBeNull();
  });
  it('says what is wrong', () => {
    expect(settingsProblem({ ...ok, to: NaN }, Infinity, 30)).toMatch(/infinite sequence needs an explicit range/);
    expect(settingsProblem({ ...ok, to: 1e6 }, Infinity, 30)).toMatch(/more than 3600/);
    expect(settingsProblem({ ...ok, to: 10 }, 10, 30)).toMatch(/past the last frame \(9\)/);
    expect(settingsProblem({ ...ok, from: 5, to: 4 }, 10, 30)).toMatch(/before From/);
    expect(settingsProblem({ ...ok, from: -1 }, 10, 30)).toMatch(/From must be/);
    expect(settingsProblem({ ...ok, from: 0.5 }, 10, 30)).toMatch(/From must be/);
    expect(settingsProblem({ ...ok, fps: 0 }, 10, 30)).toMatch(/fps must be/);
    expect(settingsProblem({ ...ok, fps: NaN }, 10, 30)).toMatch(/fps must be/);
    expect(settingsProblem({ ...ok, width: LIMITS.exportSide + 1 }, 10, 30)).toMatch(/limited to 8192/);
    expect(settingsProblem({ ...ok, width: 8192, height: 8192 }, 10, 30)).toMatch(/Mpx a frame/);
    expect(settingsProblem({ ...ok, height: 0 }, 10, 30)).toMatch(/whole pixels/);
    expect(settingsProblem({ ...ok, to: MAX_EXPORT_FRAMES - 1 }, Infinity, 30)).toBeNull();
  });
});

describe('file names', () => {
  it('derive from the title, range and fps', () => {
    expect(exportFileName('Bez Curve (Time)', { from: 0, to: 20, fps: 5, width: 1, height: 1, format: 'png-zip' })).toBe('bez-curve-time-frames-0-20-5fps.zip');
    expect(exportFileName('Scène', { from: 3, to: 8, fps: 29.97, width: 1, height: 1, format: 'webm' })).toBe('scene-frames-3-8-29_97fps.webm');
    expect(exportFileName('BezCurveTime', { from: 0, to: 20, fps: 5, width: 1, height: 1, format: 'png-zip' })).toBe('bez-curve-time-frames-0-20-5fps.zip');
    expect(exportFileName('', { from: 0, to: 1, fps: 30, width: 1, height: 1, format: 'mp4' })).toBe('program-frames-0-1-30fps.mp4');
  });
  it('are made of lower-case letters, digits and dashes', () => {
    fc.assert(
      fc.property(fc.string({ unit: 'binary', maxLength: 120 }), (t) => {
        expect(slugOf(t)).toMatch(/^[a-z0-9]+(-[a-z0-9]+)*$/);
        expect(slugOf(t).length).toBeLessThanOrEqual(60);
      }),
    );
    expect(slugOf(`${'a'.repeat(59)} b`)).toBe('a'.repeat(59));
  });
});

describe('encodePng', () => {
  it('decodes (pngjs) to the same RGBA bytes', () => {
    fc.assert(
      fc.property(
        fc.integer({ min: 1, max: 9 }).chain((w) => fc.integer({ min: 1, max: 9 }).chain((h) => fc.tuple(fc.constant(w), fc.constant(h), fc.uint8Array({ minLength: w * h * 4, maxLength: w * h * 4 })))),
        ([w, h, px]) => {
          const png = PNG.sync.read(Buffer.from(encodePng(px, w, h)));
          expect([png.width, png.height]).toEqual([w, h]);
          expect(new Uint8Array(png.data)).toEqual(px);
        },
      ),
      { numRuns: 200 },
    );
  });
  it('refuses pixels that do not fit the size', () => {
    expect(() => encodePng(new Uint8Array(7), 1, 2)).toThrow(/^encodePng: 7 bytes are not 1 × 2 RGBA pixels/);
  });
  it('computes the standard CRC-32', () => {
    expect(crc32(new TextEncoder().encode('123456789'))).toBe(0xcbf43926);
  });
});

/**
 * A runner stand-in: answers `export-frame` asynchronously with pixels that encode the frame
 * number, and can be told to send forged replies first, to restart, or to draw the wrong size.
 */
class FakeRunner implements ExportHost {
  sent: (Command & { seq: number })[] = [];
  private seq = 0;
  private listeners = new Set<Partial<RunnerHostEvents>>();
  forge = false;
  wrongSize = false;
  /** Called after each frame reply is delivered. */
  afterReply: ((frame: number) => void) | null = null;

  send(command: Command): number {
    const seq = ++this.seq;
    this.sent.push({ ...command, seq });
    if (command.type === 'export-frame') {
      const { frame, width, height } = command;
      setTimeout(() => {
        if (this.forge) {
          // Unrequested replies: another seq, and the right seq with another frame. Both dropped.
          this.emit({ kinema: 1, type: 'export-frame', seq: seq + 1000, frame, width, height, pixels: pixelsOf(frame + 1, width, height).buffer });
          this.emit({ kinema: 1, type: 'export-frame', seq, frame: frame + 1, width, height, pixels: pixelsOf(frame + 1, width, height).buffer });
        }
        const w = this.wrongSize ? width + 1 : width;
        this.emit({ kinema: 1, type: 'export-frame', seq, frame, width: w, height, pixels: pixelsOf(frame, w, height).buffer });
        this.afterReply?.(frame);
      }, 0);
    }
    return seq;
  }
  listen(events: Partial<RunnerHostEvents>): () => void {
    this.listeners.add(events);
    return () => this.listeners.delete(events);
  }
  emit(msg: FromRunner): void {
    for (const l of this.listeners) l.message?.(msg);
  }
  restart(r: Restart): void {
    for (const l of this.listeners) l.restarted?.(r);
  }
  types(): string[] {
    return this.sent.map((c) => (c.type === 'export-frame' ? `frame ${c.frame}` : c.type));
  }
}

/** Pixels whose every byte says which frame they are (and an opaque alpha). */
function pixelsOf(frame: number, width: number, height: number): Uint8Array<ArrayBuffer> {
  const px = new Uint8Array(width * height * 4);
  for (let i = 0; i < px.length; i += 4) {
    px[i] = frame & 0xff;
    px[i + 1] = (frame >> 8) & 0xff;
    px[i + 2] = i & 0xff;
    px[i + 3] = 255;
  }
  return px;
}

const settings: ExportSettings = { from: 3, to: 8, fps: 10, width: 4, height: 3, format: 'png-zip' };

async function filesOf(blob: Blob): Promise<Record<string, Uint8Array>> {
  return unzipSync(new Uint8Array(await blob.arrayBuffer()));
}

describe('runExport', () => {
  it('seeks every frame, matches each reply to its request, and zips one PNG per frame in order', async () => {
    const host = new FakeRunner();
    host.forge = true;
    const progress: number[] = [];
    const blob = await runExport(host, settings, 10, zipSink('clip-frame', 6, 4, 3), (d) => progress.push(d), new AbortController().signal);
    expect(host.types()).toEqual(['export-begin', 'frame 3', 'frame 4', 'frame 5', 'frame 6', 'frame 7', 'frame 8', 'export-end']);
    expect(progress).toEqual([0, 1, 2, 3, 4, 5, 6]);
    const files = await filesOf(blob);
    expect(Object.keys(files)).toEqual(['clip-frame-0000.png', 'clip-frame-0001.png', 'clip-frame-0002.png', 'clip-frame-0003.png', 'clip-frame-0004.png', 'clip-frame-0005.png']);
    Object.values(files).forEach((png, j) => {
      const image = PNG.sync.read(Buffer.from(png));
      expect([image.width, image.height]).toEqual([4, 3]);
      expect(new Uint8Array(image.data)).toEqual(pixelsOf(3 + j, 4, 3));
    });
  });

  it('gives the same bytes for the same frames', async () => {
    const a = await runExport(new FakeRunner(), settings, 10, zipSink('x', 6, 4, 3), () => {}, new AbortController().signal);
    const b = await runExport(new FakeRunner(), settings, 10, zipSink('x', 6, 4, 3), () => {}, new AbortController().signal);
    expect(new Uint8Array(await a.arrayBuffer())).toEqual(new Uint8Array(await b.arrayBuffer()));
  });

  it('resamples to another fps by program frame', async () => {
    const host = new FakeRunner();
    await runExport(host, { ...settings, from: 0, to: 9, fps: 5 }, 10, zipSink('x', 5, 4, 3), () => {}, new AbortController().signal);
    expect(host.types()).toEqual(['export-begin', 'frame 0', 'frame 2', 'frame 4', 'frame 6', 'frame 8', 'export-end']);
  });

  it('stops requesting on cancel, builds no file and closes the session', async () => {
    const host = new FakeRunner();
    const controller = new AbortController();
    host.afterReply = (frame) => {
      if (frame === 4) controller.abort();
    };
    let finished = false;
    const sink = zipSink('x', 6, 4, 3);
    const wrapped = { ...sink, finish: () => ((finished = true), sink.finish()) };
    const error = await runExport(host, settings, 10, wrapped, () => {}, controller.signal).catch((e: unknown) => e);
    expect(error).toBeInstanceOf(ExportError);
    expect((error as ExportError).kind).toBe('cancelled');
    expect(finished).toBe(false);
    const types = host.types();
    expect(types.at(-1)).toBe('export-end');
    // At most the pipeline's depth of requests past the cancelled one.
    expect(types.filter((t) => t.startsWith('frame')).length).toBeLessThanOrEqual(4);
  });

  it('fails with a message when the runner is replaced mid-export, and sends nothing to the new one', async () => {
    const host = new FakeRunner();
    host.afterReply = (frame) => {
      if (frame === 5) host.restart({ reason: 'navigated', pending: null, restored: 'last-good', playing: false });
    };
    const error = await runExport(host, settings, 10, zipSink('x', 6, 4, 3), () => {}, new AbortController().signal).catch((e: unknown) => e);
    expect(error).toBeInstanceOf(ExportError);
    expect((error as ExportError).kind).toBe('failed');
    expect((error as Error).message).toMatch(/runner was replaced during the export \(the program navigated its frame\)/);
    expect(host.types()).not.toContain('export-end');
  });

  it('fails when the program is run again, when a frame throws, or when the runner drew another size', async () => {
    const run = async (setup: (h: FakeRunner) => void): Promise<string> => {
      const host = new FakeRunner();
      setup(host);
      const e = await runExport(host, settings, 10, zipSink('x', 6, 4, 3), () => {}, new AbortController().signal).catch((x: unknown) => x);
      expect(e).toBeInstanceOf(ExportError);
      expect(host.types().at(-1)).toBe('export-end');
      return (e as Error).message;
    };
    expect(await run((h) => (h.afterReply = () => h.emit({ kinema: 1, type: 'loaded', id: 9, ok: true })))).toMatch(/run again/);
    expect(await run((h) => (h.afterReply = () => h.emit({ kinema: 1, type: 'error', error: { message: 'boom', phase: 'frame', line: 3, column: 1 } })))).toMatch(/threw during the export: boom/);
    expect(await run((h) => (h.wrongSize = true))).toMatch(/could not draw 4 × 3 \(it drew 5 × 3\)/);
  });
});
