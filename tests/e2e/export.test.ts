/**
 * Frame-exact export from the editor (`export-dialog.ts`, `export.ts`): a short clip of the
 * `bez-curve-time` example (6 frames at 160 × 100) as a zip of PNGs, as WebM and as MP4 (H.264
 * where this Chromium's `VideoEncoder.isConfigSupported` says yes; otherwise the option must be
 * disabled with a reason). Downloads are captured with CDP `Browser.setDownloadBehavior` and its
 * download events, never by waiting a fixed time.
 *
 * Checks: the zip holds exactly the frame count of PNGs of the chosen size, one of which equals the
 * deterministic URL `runner.html?example=…&frame=k&width=…&height=…`; the video's frame count,
 * size and duration (parsed by mediabunny's `Input` in a page) are right and one decoded frame
 * (`CanvasSink`, WebCodecs) is within a mean absolute difference of {@link VIDEO_MAD} of the
 * deterministic frame; after an export the runner is back at its frame, play state and size;
 * Cancel mid-export downloads nothing and leaves the runner usable; a runner replaced mid-export
 * (a program that navigates its frame) ends the export with a message and no download.
 */
import { mkdirSync, readFileSync, rmSync } from 'node:fs';
import { join } from 'node:path';
import { unzipSync } from 'fflate';
import { PNG } from 'pngjs';
import type { Browser, CDPSession, Frame, Page } from 'puppeteer';
import { afterAll, beforeAll, describe, expect, inject, it } from 'vitest';
import { canvasPixels, compareImages, EVENT_TIMEOUT, gotoReady, launchBrowser, openPage, OUTPUT_DIR, runnerFrame } from './helpers.js';
import { pasteProgram, setField } from './editor-helpers.js';

const base = inject('playgroundUrl');
const staticUrl = inject('staticUrl');

/** The clip: program frames FROM..TO of `bez-curve-time` (5 fps) at W × H. */
const SLUG = 'bez-curve-time';
const FROM = 2;
const TO = 7;
const FRAMES = TO - FROM + 1;
const FPS = 5;
const W = 160;
const H = 100;
/** The output frame compared with the deterministic URL (program frame FROM + CHECK). */
const CHECK = 3;
/**
 * Largest mean absolute difference (0–255, over R, G and B of every pixel) between a decoded video
 * frame and the exact frame. Lossy 4:2:0 coding of this clip at 160 × 100 measured 0.82 (VP9) and
 * 0.72 (H.264) in Debian Chromium 156 on SwiftShader; the bound leaves room for other encoders. The
 * test also requires the frame two steps on to be further away than the frame asked for.
 */
const VIDEO_MAD = 4;

let browser: Browser;
let page: Page;
let errors: string[];
let cdp: CDPSession;
const downloadDir = join(OUTPUT_DIR, 'export-downloads');
/** Every download the browser began, in order. */
const begun: { guid: string; name: string }[] = [];
const done = new Set<string>();
/** Called on every download event (the waits below re-check their condition). */
const waiters = new Set<() => void>();
function notify(): void {
  for (const w of [...waiters]) w();
}
/** Resolves once `ready()` holds, re-checked on each download event. */
function whenDownload<T>(ready: () => T | undefined): Promise<T> {
  return new Promise((ok) => {
    const check = (): void => {
      const v = ready();
      if (v === undefined) return;
      waiters.delete(check);
      ok(v);
    };
    waiters.add(check);
    check();
  });
}

beforeAll(async () => {
  rmSync(downloadDir, { recursive: true, force: true });
  mkdirSync(downloadDir, { recursive: true });
  browser = await launchBrowser();
  ({ page, errors } = await openPage(browser, 1400, 1000));
  cdp = await browser.target().createCDPSession();
  await cdp.send('Browser.setDownloadBehavior', { behavior: 'allow', downloadPath: downloadDir, eventsEnabled: true });
  cdp.on('Browser.downloadWillBegin', (e: { guid: string; suggestedFilename: string }) => {
    begun.push({ guid: e.guid, name: e.suggestedFilename });
    notify();
  });
  cdp.on('Browser.downloadProgress', (e: { guid: string; state: string }) => {
    if (e.state !== 'completed') return;
    done.add(e.guid);
    notify();
  });
});
afterAll(async () => {
  await browser?.close();
});

/** Waits for download number `index` (0-based) to complete; its file's bytes and name. */
async function download(index: number): Promise<{ name: string; bytes: Buffer }> {
  const started = await whenDownload(() => {
    const d = begun[index];
    return d && done.has(d.guid) ? d : undefined;
  });
  return { name: started.name, bytes: readFileSync(join(downloadDir, started.name)) };
}

interface EditorState {
  frame: number;
  playing: boolean;
  length: number;
}
function state(): Promise<EditorState> {
  return page.evaluate(() => (window as unknown as { __kinema: { state(): EditorState } }).__kinema.state());
}

/** The runner canvas's drawing-buffer size. */
async function runnerCanvasSize(): Promise<[number, number]> {
  return (await runnerFrame(page)).$eval('canvas', (c) => [(c as HTMLCanvasElement).width, (c as HTMLCanvasElement).height] as [number, number]);
}

/** Opens the dialog and fills in the clip. */
async function fillDialog(format: 'png-zip' | 'webm' | 'mp4', from = FROM, to = TO, width = W, height = H): Promise<void> {
  if (!(await page.$eval('[data-testid="export-dialog"]', (d) => (d as HTMLDialogElement).open))) await page.click('[data-testid="export-open"]');
  await setField(page, 'export-from', String(from));
  await setField(page, 'export-to', String(to));
  await setField(page, 'export-width', String(width));
  await setField(page, 'export-height', String(height));
  if (format !== 'png-zip') {
    // The codec check is asynchronous: wait until it answered for this size.
    await page.waitForFunction((f) => !(document.querySelector(`[data-testid="export-format"] option[value="${f}"]`) as HTMLOptionElement).textContent?.includes('checking'), { timeout: EVENT_TIMEOUT, polling: 50 }, format);
  }
  await page.select('[data-testid="export-format"]', format);
}

/** Clicks Export and waits for the export to end; its final state. */
async function exportAndWait(): Promise<string> {
  await page.click('[data-testid="export-start"]');
  await page.waitForFunction(() => ['done', 'failed', 'cancelled'].includes((document.querySelector('[data-testid="export-status"]') as HTMLElement).dataset.state ?? ''), { timeout: EVENT_TIMEOUT, polling: 50 });
  return page.$eval('[data-testid="export-status"]', (el) => `${(el as HTMLElement).dataset.state}: ${el.textContent}`);
}

/** Frame k of the example at W × H from the deterministic URL, as PNG bytes. */
async function deterministicFrame(slug: string, k: number, width = W, height = H): Promise<Buffer> {
  const p = await browser.newPage();
  try {
    await gotoReady(p, `${base}runner.html?example=${slug}&frame=${k}&width=${width}&height=${height}`);
    return await canvasPixels(p);
  } finally {
    await p.close();
  }
}

/** What mediabunny makes of a video file, in a page on the static server (a secure context). */
interface VideoFacts {
  frames: number;
  width: number;
  height: number;
  duration: number;
  codec: string | null;
  /** The decoded output frame {@link CHECK}, RGBA. */
  rgba: number[];
}

async function inspectVideo(bytes: Buffer): Promise<VideoFacts> {
  const p = await browser.newPage();
  try {
    // Any page of the static server's origin (127.0.0.1: a secure context, so WebCodecs exists).
    await p.goto(`${staticUrl}tests/e2e/embed/no-such-page`, { waitUntil: 'load' });
    return await p.evaluate(
      async (moduleUrl, b64, t) => {
        type Mb = typeof import('mediabunny');
        // (A plain import() here would be rewritten by the test runner's transform.)
        const mb = (await (new Function('u', 'return import(u)') as (u: string) => Promise<Mb>)(moduleUrl));
        const data = Uint8Array.from(atob(b64), (c) => c.charCodeAt(0));
        const input = new mb.Input({ source: new mb.BufferSource(data), formats: mb.ALL_FORMATS });
        const track = await input.getPrimaryVideoTrack();
        if (!track) throw new Error('no video track');
        const stats = await track.computePacketStats();
        const duration = await input.computeDuration();
        const sink = new mb.CanvasSink(track, { poolSize: 0 });
        const wrapped = await sink.getCanvas(t);
        if (!wrapped) throw new Error(`no frame at ${t}`);
        const canvas = wrapped.canvas as HTMLCanvasElement;
        const rgba = Array.from(canvas.getContext('2d')!.getImageData(0, 0, canvas.width, canvas.height).data);
        return { frames: stats.packetCount, width: track.displayWidth, height: track.displayHeight, duration, codec: await track.getCodecParameterString(), rgba };
      },
      `${staticUrl}node_modules/mediabunny/dist/bundles/mediabunny.mjs`,
      bytes.toString('base64'),
      (CHECK + 0.5) / FPS,
    );
  } finally {
    await p.close();
  }
}

/** Mean absolute difference over R, G, B of two RGBA images of one size. */
function meanAbsDiff(a: ArrayLike<number>, b: ArrayLike<number>): number {
  expect(a.length).toBe(b.length);
  let sum = 0;
  let n = 0;
  for (let i = 0; i < a.length; i += 4) {
    for (let c = 0; c < 3; c++) sum += Math.abs((a[i + c] as number) - (b[i + c] as number));
    n += 3;
  }
  return sum / n;
}

/** A program whose frames from 3 on reload the runner's frame (a navigation, so the runner is replaced). */
const NAVIGATES_AT_3 = `import { baseWith, linear, map, numberInterp, run, withTime } from '@kinema/core';
import type { Stage } from '@kinema/webgl';
import * as THREE from 'three';

export default function (stage: Stage) {
  const scene = new THREE.Scene();
  scene.background = new THREE.Color(0x223344);
  const camera = new THREE.OrthographicCamera(-2, 2, 1.25, -1.25, 0.1, 10);
  camera.position.z = 5;
  stage.show(scene, camera);
  const k = linear(numberInterp, 0, 10);
  return run(withTime(map(k, (v) => () => { if (v >= 3) location.reload(); }), stage.time), baseWith(10));
}`;

/** Counts download links clicked in the page from now on (the editor's only way to start a download). */
async function countDownloadClicks(): Promise<void> {
  await page.evaluate(() => {
    const w = window as unknown as { __downloadClicks: number; __clickHooked?: boolean };
    w.__downloadClicks = 0;
    if (w.__clickHooked) return;
    w.__clickHooked = true;
    const click = HTMLAnchorElement.prototype.click;
    HTMLAnchorElement.prototype.click = function (this: HTMLAnchorElement) {
      if (this.hasAttribute('download')) w.__downloadClicks++;
      click.call(this);
    };
  });
}

describe('export', () => {
  it('exports a clip as a zip of PNGs: the frame count and size, one frame equal to the deterministic URL, the runner restored', async () => {
    await gotoReady(page, `${base}index.html?example=${SLUG}&frame=4`);
    expect(await state()).toMatchObject({ frame: 4, playing: false });
    await page.click('[data-testid="export-open"]');
    // Defaults: the whole finite sequence at the program's fps and the canvas's size.
    const defaults = await page.$$eval('[data-testid="export-from"], [data-testid="export-to"], [data-testid="export-fps"], [data-testid="export-width"], [data-testid="export-height"]', (els) => els.map((e) => (e as HTMLInputElement).value));
    expect(defaults).toEqual(['0', String((await state()).length - 1), String(FPS), '640', '400']);
    await fillDialog('png-zip');
    expect(await exportAndWait()).toMatch(/^done/);
    const file = await download(0);
    expect(file.name).toBe(`bez-curve-time-frames-${FROM}-${TO}-${FPS}fps.zip`);
    const entries = Object.entries(unzipSync(new Uint8Array(file.bytes)));
    expect(entries.map(([name]) => name)).toEqual(Array.from({ length: FRAMES }, (_, j) => `bez-curve-time-frame-${String(j).padStart(4, '0')}.png`));
    for (const [, png] of entries) expect([PNG.sync.read(Buffer.from(png)).width, PNG.sync.read(Buffer.from(png)).height]).toEqual([W, H]);
    const exported = Buffer.from(entries[CHECK]![1]);
    const reference = await deterministicFrame(SLUG, FROM + CHECK);
    const diff = compareImages(exported, reference);
    expect(diff.sizeMismatch).toBeNull();
    expect(diff.same, `${diff.differing} of ${diff.total} pixels differ`).toBe(true);
    // The frames are the range's frames, not one frame repeated: the first and last differ.
    expect(compareImages(Buffer.from(entries[0]![1]), Buffer.from(entries[FRAMES - 1]![1])).same).toBe(false);
    // The runner is back at its frame, paused, at the canvas size.
    await page.waitForFunction(() => (window as unknown as { __kinema: { state(): EditorState } }).__kinema.state().frame === 4, { timeout: EVENT_TIMEOUT, polling: 50 });
    expect(await state()).toMatchObject({ frame: 4, playing: false });
    expect(await runnerCanvasSize()).toEqual([640, 400]);
    expect(compareImages(await canvasPixels(await runnerFrame(page)), await deterministicFrame(SLUG, 4, 640, 400)).same).toBe(true);
    expect(errors).toEqual([]);
  });

  for (const format of ['webm', 'mp4'] as const) {
    it(`exports the clip as ${format}: frame count, size, duration and one decoded frame close to the deterministic URL`, async () => {
      await fillDialog(format);
      const option = await page.$eval(`[data-testid="export-format"] option[value="${format}"]`, (o) => ({ disabled: (o as HTMLOptionElement).disabled, reason: (o as HTMLOptionElement).title }));
      const supported = await page.evaluate(async (codec) => (await VideoEncoder.isConfigSupported({ codec, width: 160, height: 100, bitrate: 1e6, framerate: 5 })).supported === true, format === 'webm' ? 'vp09.00.10.08' : 'avc1.42001f');
      if (!supported) {
        // The browser cannot: the option says why and cannot be chosen.
        expect(option.disabled).toBe(true);
        expect(option.reason).toMatch(/cannot encode/);
        return;
      }
      expect(option.disabled).toBe(false);
      const before = begun.length;
      expect(await exportAndWait()).toMatch(/^done/);
      const file = await download(before);
      expect(file.name).toBe(`bez-curve-time-frames-${FROM}-${TO}-${FPS}fps.${format}`);
      const facts = await inspectVideo(file.bytes);
      expect({ frames: facts.frames, width: facts.width, height: facts.height }).toEqual({ frames: FRAMES, width: W, height: H });
      expect(facts.duration).toBeCloseTo(FRAMES / FPS, 2);
      expect(facts.codec).toMatch(format === 'webm' ? /^vp(09|8)/ : /^avc1/);
      const reference = PNG.sync.read(await deterministicFrame(SLUG, FROM + CHECK));
      const mad = meanAbsDiff(facts.rgba, reference.data);
      console.info(`${format} (${facts.codec}): mean absolute difference of output frame ${CHECK} from the exact frame: ${mad.toFixed(2)}`);
      expect(mad, `mean absolute difference ${mad.toFixed(2)}`).toBeLessThan(VIDEO_MAD);
      // A neighbouring frame is further away: the decoded frame is the one asked for.
      const neighbour = PNG.sync.read(await deterministicFrame(SLUG, FROM + CHECK + 2));
      expect(meanAbsDiff(facts.rgba, neighbour.data)).toBeGreaterThan(mad);
      expect(await runnerCanvasSize()).toEqual([640, 400]);
      expect(errors).toEqual([]);
    });
  }

  it('needs an explicit range for an infinite stream; Cancel mid-export downloads nothing and leaves the runner usable', async () => {
    await gotoReady(page, `${base}index.html?example=pendulum&frame=12`);
    // (Infinity travels out of the page as null.)
    expect(await state()).toMatchObject({ frame: 12, playing: false, length: null });
    await page.click('[data-testid="export-open"]');
    expect(await page.$eval('[data-testid="export-to"]', (e) => (e as HTMLInputElement).value)).toBe('');
    expect(await page.$eval('[data-testid="export-problem"]', (e) => e.textContent)).toMatch(/infinite sequence needs an explicit range/);
    expect(await page.$eval('[data-testid="export-start"]', (e) => (e as HTMLButtonElement).disabled)).toBe(true);
    await fillDialog('png-zip', 0, 400, 64, 40);
    const downloadsBefore = begun.length;
    await countDownloadClicks();
    // Cancel as soon as the second frame arrived (in the page, so no frame more is asked for first).
    await page.$eval('[data-testid="export-dialog"]', (d) => {
      const cancelAt2 = (e: Event): void => {
        if ((e as CustomEvent<{ done: number }>).detail.done !== 2) return;
        d.removeEventListener('export-progress', cancelAt2);
        (document.querySelector('[data-testid="export-cancel"]') as HTMLButtonElement).click();
      };
      d.addEventListener('export-progress', cancelAt2);
    });
    expect(await exportAndWait()).toMatch(/^cancelled: Export cancelled; nothing was saved/);
    expect(await page.$eval('[data-testid="export-progress"]', (e) => (e as HTMLProgressElement).value)).toBe(2);
    // No download was started by the page, and the browser saw none.
    expect(await page.evaluate(() => (window as unknown as { __downloadClicks: number }).__downloadClicks)).toBe(0);
    expect(begun.length).toBe(downloadsBefore);
    // The runner is back at frame 12, paused, at its size, showing frame 12; and it still steps.
    await page.waitForFunction(() => (window as unknown as { __kinema: { state(): EditorState } }).__kinema.state().frame === 12, { timeout: EVENT_TIMEOUT, polling: 50 });
    expect(await state()).toMatchObject({ frame: 12, playing: false });
    expect(await runnerCanvasSize()).toEqual([640, 400]);
    expect(compareImages(await canvasPixels(await runnerFrame(page)), await deterministicFrame('pendulum', 12, 640, 400)).same).toBe(true);
    await page.click('[data-testid="export-cancel"]'); // closes the dialog
    await page.click('[data-testid="step-forward"]');
    await page.waitForFunction(() => (window as unknown as { __kinema: { state(): EditorState } }).__kinema.state().frame === 13, { timeout: EVENT_TIMEOUT, polling: 50 });
    expect(errors).toEqual([]);
  });

  it('ends with a clear message and no download when the runner is replaced mid-export (the program navigates at frame 3)', async () => {
    // Back to frame 0 first: the pasted program is built at the current frame.
    await page.keyboard.press('Home');
    await page.waitForFunction(() => (window as unknown as { __kinema: { state(): EditorState } }).__kinema.state().frame === 0, { timeout: EVENT_TIMEOUT, polling: 50 });
    await page.evaluate(() => delete document.documentElement.dataset.ready);
    await pasteProgram(page, NAVIGATES_AT_3);
    await page.waitForFunction(() => document.documentElement.dataset.ready === 'true', { timeout: EVENT_TIMEOUT, polling: 50 });
    expect(await state()).toMatchObject({ frame: 0, playing: false });
    const restarts = Number(await page.evaluate(() => document.documentElement.dataset.restarts ?? '0'));
    const downloadsBefore = begun.length;
    await countDownloadClicks();
    await fillDialog('png-zip', 0, 6, 64, 40);
    expect(await exportAndWait()).toMatch(/^failed: The runner was replaced during the export \(the program navigated its frame\); nothing was saved\.$/);
    expect(Number(await page.evaluate(() => document.documentElement.dataset.restarts))).toBeGreaterThan(restarts);
    expect(await page.evaluate(() => (window as unknown as { __downloadClicks: number }).__downloadClicks)).toBe(0);
    expect(begun.length).toBe(downloadsBefore);
  });
});
