/**
 * Shared pieces of the browser tests: launching Debian Chromium (WebGL on SwiftShader), collecting
 * console errors, waiting for the playground's ready flag, canvas screenshots, and comparing them
 * with the committed references in `__reference__/` (pixelmatch threshold 0.1, at most 0.1 % of
 * the pixels may differ).
 *
 * References: a missing one fails when `CI` is set and is written otherwise; `UPDATE_REFERENCE=1`
 * rewrites them all. A mismatch writes `<name>.actual.png` and `<name>.diff.png` to `__output__/`.
 */
import { mkdirSync, readFileSync, writeFileSync, existsSync } from 'node:fs';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import pixelmatch from 'pixelmatch';
import { PNG } from 'pngjs';
import puppeteer, { type Browser, type ElementHandle, type Frame, type Page } from 'puppeteer';

/** Where the committed reference PNGs live. */
export const REFERENCE_DIR = fileURLToPath(new URL('./__reference__/', import.meta.url));
/** Where mismatching screenshots and their diffs are written (gitignored). */
export const OUTPUT_DIR = fileURLToPath(new URL('./__output__/', import.meta.url));

/** pixelmatch's per-pixel colour threshold. */
export const PIXEL_THRESHOLD = 0.05;
/** Largest fraction of differing pixels that still counts as the same image. */
export const PIXEL_BUDGET = 0.001;

/** Chromium flags: software WebGL through SwiftShader, no network chatter, root-safe. */
export const LAUNCH_ARGS = [
  '--no-sandbox',
  '--disable-quic',
  '--no-first-run',
  '--disable-background-networking',
  '--disable-component-update',
  '--disable-sync',
  '--use-angle=swiftshader',
  '--enable-unsafe-swiftshader',
  '--hide-scrollbars',
  '--force-color-profile=srgb',
];

/** Launches one headless Chromium (the executable comes from the root `.puppeteerrc.cjs`). */
export function launchBrowser(): Promise<Browser> {
  return puppeteer.launch({ headless: true, args: LAUNCH_ARGS });
}

/** A page and the console errors and uncaught exceptions it (or any of its frames) reported. */
export interface WatchedPage {
  readonly page: Page;
  /** Console `error` messages and `pageerror`s, in order. */
  readonly errors: string[];
}

/** Opens a page of the given viewport and records its console errors and page errors. */
export async function openPage(browser: Browser, width = 1280, height = 900): Promise<WatchedPage> {
  const page = await browser.newPage();
  await page.setViewport({ width, height, deviceScaleFactor: 1 });
  const errors: string[] = [];
  page.on('console', (message) => {
    if (message.type() === 'error') errors.push(`console.error: ${message.text()} (${message.location().url ?? '?'})`);
  });
  page.on('pageerror', (error) => errors.push(`pageerror: ${error instanceof Error ? error.message : String(error)}`));
  return { page, errors };
}

/**
 * How long a test waits for an event before it gives up. Tests wait on events (a ready flag, a
 * state report), never for a fixed time; this bound is reached only when the event never comes,
 * so it is generous: a saturated machine is slow, not wrong.
 */
export const EVENT_TIMEOUT = 200_000;

/**
 * Waits until `document.documentElement.dataset.ready === "true"` in `target`: the latest program
 * asked for has drawn its frame (the editor clears the flag on every run and restart).
 */
export async function waitReady(target: Page | Frame, timeout = EVENT_TIMEOUT): Promise<void> {
  await target.waitForFunction(() => document.documentElement.dataset.ready === 'true', { timeout, polling: 50 });
}

/** Navigates to `url` and waits for the ready flag. */
export async function gotoReady(page: Page, url: string, timeout = EVENT_TIMEOUT): Promise<void> {
  await page.goto(url, { waitUntil: 'load', timeout });
  await waitReady(page, timeout);
}

/** Screenshot (PNG bytes) of the first `canvas` in `target`. */
export async function screenshotCanvas(target: Page | Frame, selector = 'canvas'): Promise<Buffer> {
  const canvas = (await target.waitForSelector(selector, { timeout: EVENT_TIMEOUT })) as ElementHandle<Element> | null;
  if (canvas === null) throw new Error(`screenshotCanvas: no element matches ${selector}`);
  return Buffer.from(await canvas.screenshot({ type: 'png' }));
}

/** The drawing buffer of the first `canvas` in `target` as PNG bytes (independent of CSS scaling). */
export async function canvasPixels(target: Page | Frame, selector = 'canvas'): Promise<Buffer> {
  await target.waitForSelector(selector, { timeout: EVENT_TIMEOUT });
  const dataUrl = await target.$eval(selector, (el) => (el as HTMLCanvasElement).toDataURL('image/png'));
  return Buffer.from(dataUrl.slice(dataUrl.indexOf(',') + 1), 'base64');
}

/** Result of comparing two images. */
export interface ImageDiff {
  /** Number of pixels pixelmatch counts as different (all of them when the sizes differ). */
  readonly differing: number;
  /** Pixels in the image. */
  readonly total: number;
  /** `true` when the sizes agree and `differing <= PIXEL_BUDGET * total`. */
  readonly same: boolean;
  /** Size mismatch description, or `null`. */
  readonly sizeMismatch: string | null;
  /** The diff image (PNG bytes), when the sizes agree. */
  readonly diffPng: Buffer | null;
}

/** Compares two PNGs with pixelmatch (threshold {@link PIXEL_THRESHOLD}). */
export function compareImages(a: Buffer, b: Buffer): ImageDiff {
  const x = PNG.sync.read(a);
  const y = PNG.sync.read(b);
  const total = x.width * x.height;
  if (x.width !== y.width || x.height !== y.height) {
    return { differing: total, total, same: false, sizeMismatch: `${x.width}×${x.height} vs ${y.width}×${y.height}`, diffPng: null };
  }
  const diff = new PNG({ width: x.width, height: x.height });
  const differing = pixelmatch(x.data, y.data, diff.data, x.width, x.height, { threshold: PIXEL_THRESHOLD });
  return { differing, total, same: differing <= PIXEL_BUDGET * total, sizeMismatch: null, diffPng: PNG.sync.write(diff) };
}

/** Writes `images` to `__output__/<name>.<key>.png`, for a failure to be looked at; returns each key's path. */
export function keepImages<K extends string>(name: string, images: Record<K, Buffer>): Record<K, string> {
  mkdirSync(OUTPUT_DIR, { recursive: true });
  const paths = {} as Record<K, string>;
  for (const key of Object.keys(images) as K[]) {
    paths[key] = join(OUTPUT_DIR, `${name}.${key}.png`);
    writeFileSync(paths[key], images[key]);
  }
  return paths;
}

/** The mean colour of a PNG as `rgba(r, g, b, a)`, rounded (for failure messages). */
export function meanColour(png: Buffer): string {
  const { data } = PNG.sync.read(png);
  const sum = [0, 0, 0, 0];
  for (let i = 0; i < data.length; i++) sum[i % 4] = (sum[i % 4] as number) + (data[i] as number);
  const n = data.length / 4;
  return `rgba(${sum.map((v) => Math.round(v / n)).join(', ')})`;
}

/** Width and height of a PNG. */
export function pngSize(png: Buffer): { width: number; height: number } {
  const image = PNG.sync.read(png);
  return { width: image.width, height: image.height };
}

/** What happened when a screenshot was checked against its reference. */
export interface ReferenceCheck {
  readonly ok: boolean;
  readonly message: string;
}

/**
 * Checks `png` against `__reference__/<name>.png`: writes the reference when it is missing
 * (outside CI) or when `UPDATE_REFERENCE=1`; on a mismatch writes the actual image and the diff
 * to `__output__/` and names them in the message.
 */
export function checkReference(png: Buffer, name: string): ReferenceCheck {
  const reference = join(REFERENCE_DIR, `${name}.png`);
  if (process.env.UPDATE_REFERENCE === '1' || (!existsSync(reference) && !process.env.CI)) {
    mkdirSync(REFERENCE_DIR, { recursive: true });
    writeFileSync(reference, png);
    return { ok: true, message: `wrote reference ${reference}` };
  }
  if (!existsSync(reference)) {
    return { ok: false, message: `missing reference ${reference} (CI is set; generate it with UPDATE_REFERENCE=1 outside CI and commit it)` };
  }
  const result = compareImages(png, readFileSync(reference));
  if (result.same) return { ok: true, message: `${name}: ${result.differing} of ${result.total} pixels differ` };
  const { actual } = keepImages(name, { actual: png });
  let detail = `size ${result.sizeMismatch ?? ''}`;
  if (result.diffPng !== null) {
    const { diff } = keepImages(name, { diff: result.diffPng });
    const percent = ((100 * result.differing) / result.total).toFixed(3);
    detail = `${result.differing} of ${result.total} pixels (${percent} %, budget ${100 * PIXEL_BUDGET} %) differ; diff: ${diff}`;
  }
  return { ok: false, message: `${name} does not match ${reference}: ${detail}; actual: ${actual}` };
}

/** Number of pixels that differ between two PNGs (for "the animation moves" checks). */
export function differingPixels(a: Buffer, b: Buffer): number {
  return compareImages(a, b).differing;
}

/** An element's box on the page, in CSS pixels. */
export interface Box {
  x: number;
  y: number;
  width: number;
  height: number;
}

/** The box of the first element matching `selector`, waiting for it to appear; throws if it has none (hidden). */
export async function boxOf(target: Page | Frame, selector: string): Promise<Box> {
  const handle = await target.waitForSelector(selector, { timeout: EVENT_TIMEOUT });
  const b = await handle?.boundingBox();
  if (!b) throw new Error(`${selector} has no box (hidden?)`);
  return b;
}

/**
 * The box of `selector` once layout has settled: the same in three animation frames in a row (a
 * view change can move elements again in a later frame, when a resize observer has run).
 */
export async function settledBoxOf(target: Page | Frame, selector: string): Promise<Box> {
  await boxOf(target, selector);
  await target.waitForFunction(
    (sel: string) =>
      new Promise<boolean>((resolve) => {
        const rect = (): string => {
          const r = document.querySelector(sel)?.getBoundingClientRect();
          return r ? `${r.x},${r.y},${r.width},${r.height}` : '';
        };
        let last = rect();
        let same = 0;
        const step = (): void => {
          const now = rect();
          same = now === last && now !== '' ? same + 1 : 0;
          last = now;
          if (same >= 3) resolve(true);
          else requestAnimationFrame(step);
        };
        requestAnimationFrame(step);
      }),
    { timeout: EVENT_TIMEOUT },
    selector,
  );
  return boxOf(target, selector);
}

/** The frame of the playground's runner iframe (`data-testid="runner"`), waiting for it to appear. */
export async function runnerFrame(target: Page): Promise<Frame> {
  const handle = await target.waitForSelector('[data-testid="runner"]', { timeout: EVENT_TIMEOUT });
  const frame = await handle?.contentFrame();
  if (!frame) throw new Error('runnerFrame: the runner iframe has no frame');
  return frame;
}
