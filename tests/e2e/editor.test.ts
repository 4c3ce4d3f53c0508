/**
 * The editor page (index.html) through its DOM: the gallery, edits re-rendering the runner,
 * syntax errors (lint marker at the line, message in the error panel, last good frame kept),
 * recovery from an endless loop, the scrubber against the runner's deterministic URL, share
 * links, plots and PNG export.
 */
import { mkdirSync, readdirSync, readFileSync, rmSync } from 'node:fs';
import { join } from 'node:path';
import { afterAll, beforeAll, beforeEach, describe, expect, inject, it } from 'vitest';
import type { Browser, Frame, Page } from 'puppeteer';
import { canvasPixels, compareImages, gotoReady, launchBrowser, openPage, OUTPUT_DIR, pngSize, EVENT_TIMEOUT } from './helpers.js';
import { exampleSlugs } from './examples.js';
import { pasteProgram } from './editor-helpers.js';

const base = inject('playgroundUrl');
let browser: Browser;
let page: Page;
let errors: string[];

beforeAll(async () => {
  browser = await launchBrowser();
  ({ page, errors } = await openPage(browser, 1400, 1000));
});
afterAll(async () => {
  await browser?.close();
});
beforeEach(() => {
  errors.length = 0;
});

/** A small animated program: a yellow square sliding over a coloured background, with a plot. */
const PROGRAM = `import { baseWith, linear, map, numberInterp, run, withTime } from '@kinema/core';
import type { Stage } from '@kinema/webgl';
import * as THREE from 'three';

const slide = linear(numberInterp, -1.5, 1.5);

export default function (stage: Stage) {
  const scene = new THREE.Scene();
  scene.background = new THREE.Color(BACKGROUND);
  const camera = new THREE.OrthographicCamera(-2, 2, 1.25, -1.25, 0.1, 10);
  camera.position.z = 5;
  const box = new THREE.Mesh(new THREE.PlaneGeometry(1, 1), new THREE.MeshBasicMaterial({ color: 0xffcc00 }));
  scene.add(box);
  stage.show(scene, camera);
  plot('slide', slide);
  return run(withTime(map(slide, (x) => () => { box.position.x = x; }), stage.time), baseWith(30));
}

const BACKGROUND = 0x223344;`;
/** The 1-based line of `plot(...)` in {@link PROGRAM}. */
const PLOT_LINE = PROGRAM.split('\n').findIndex((line) => line.includes("plot('slide'")) + 1;

/** The runner iframe's frame (re-queried: a restart replaces the iframe). */
async function runner(target: Page): Promise<Frame> {
  const handle = await target.waitForSelector('[data-testid="runner"]', { timeout: EVENT_TIMEOUT });
  const frame = await handle?.contentFrame();
  if (!frame) throw new Error('runner: the iframe has no frame');
  return frame;
}

/** Clears the page's ready and last-load flags so the next load can be awaited. */
async function clearFlags(target: Page): Promise<void> {
  await target.evaluate(() => {
    delete document.documentElement.dataset.ready;
    delete document.documentElement.dataset.lastLoad;
  });
}

/** Waits until the last load failed (the runner reported an error). */
async function waitLoadError(target: Page): Promise<void> {
  await target.waitForFunction(() => document.documentElement.dataset.lastLoad === 'error', { timeout: EVENT_TIMEOUT, polling: 50 });
}

/** The editor's text, from its rendered lines (the test programs are short enough to be all rendered). */
function editorText(target: Page): Promise<string> {
  return target.$$eval('[data-testid="editor"] .cm-line', (lines) => lines.map((line) => line.textContent ?? '').join('\n'));
}

/**
 * Loads {@link PROGRAM} into the editor and waits until it drew. Opens the editor (paused, on a
 * deterministic URL) only when the page is not on it already: every load of index.html starts
 * the TypeScript worker, the slowest part of these tests.
 */
async function openWithProgram(target: Page): Promise<void> {
  if (!target.url().includes('/index.html')) await gotoReady(target, `${base}index.html?example=simple&frame=0`);
  await clearFlags(target);
  await pasteProgram(target, PROGRAM);
  await gotoReadyAgain(target);
  expect(await editorText(target)).toBe(PROGRAM);
  expect(await target.evaluate(() => (window as unknown as KinemaWindow).__kinema.state().playing), 'paused').toBe(false);
}

/** The editor page's debugging aid (`window.__kinema`). */
interface KinemaWindow {
  readonly __kinema: { state(): { frame: number; playing: boolean; restarts: number } };
}

/** Waits for the ready flag after {@link clearFlags}. */
async function gotoReadyAgain(target: Page): Promise<void> {
  await target.waitForFunction(() => document.documentElement.dataset.ready === 'true', { timeout: EVENT_TIMEOUT, polling: 50 });
}

describe('editor page', () => {
  it('re-renders the canvas when the code is typed into', async () => {
    await openWithProgram(page);
    const before = await canvasPixels(await runner(page));

    await clearFlags(page);
    await page.click('[data-testid="editor"] .cm-content');
    await page.keyboard.down('Control');
    await page.keyboard.press('End');
    await page.keyboard.up('Control');
    for (let i = 0; i < '223344;'.length; i += 1) await page.keyboard.press('Backspace');
    await page.keyboard.type('aa3311;');
    await gotoReadyAgain(page);
    expect(await editorText(page)).toBe(PROGRAM.replace('0x223344', '0xaa3311'));
    const after = await canvasPixels(await runner(page));
    expect(compareImages(before, after).differing, 'the background changed').toBeGreaterThan(100_000);
    expect(errors).toEqual([]);
  });

  it('marks a syntax error at its line, explains it, and keeps the last good frame', async () => {
    await openWithProgram(page);
    const good = await canvasPixels(await runner(page));

    await clearFlags(page);
    // Click the (short) line itself: long lines wrap, so arrow keys move by visual lines.
    const lines = await page.$$('[data-testid="editor"] .cm-line');
    await lines[PLOT_LINE - 1]?.click();
    await page.keyboard.press('End');
    await page.keyboard.type(' )');
    await waitLoadError(page);

    const panel = await page.$eval('[data-testid="error-panel"]', (el) => (el as HTMLElement).innerText);
    expect(panel).toContain(`line ${PLOT_LINE}`);
    // The lint marker sits on that line: an error range inside it, and a marker in the gutter.
    const marked = await page
      .waitForFunction(
        (line: number) => document.querySelectorAll('[data-testid="editor"] .cm-line')[line - 1]?.querySelector('.cm-lintRange-error') != null,
        { timeout: EVENT_TIMEOUT, polling: 50 },
        PLOT_LINE,
      )
      .then(
        () => true,
        () => false,
      );
    const markedLines = await page.$$eval('[data-testid="editor"] .cm-line', (lines) =>
      lines.flatMap((line, i) => (line.querySelector('.cm-lintRange-error') ? [i + 1] : [])),
    );
    expect(marked, `an error range on line ${PLOT_LINE}; ranges are on lines [${markedLines.join(', ')}]`).toBe(true);
    expect(await page.$('[data-testid="editor"] .cm-lint-marker-error')).not.toBeNull();
    // The runner still shows the last good program's frame.
    expect(compareImages(await canvasPixels(await runner(page)), good).differing).toBe(0);

    // Removing the mistake runs the program again and clears the panel.
    await clearFlags(page);
    await page.keyboard.press('Backspace');
    await page.keyboard.press('Backspace');
    await gotoReadyAgain(page);
    await page.waitForFunction(() => (document.querySelector('[data-testid="error-panel"]') as HTMLElement).innerText.trim() === '', {
      timeout: EVENT_TIMEOUT,
      polling: 50,
    });
    expect(await editorText(page)).toBe(PROGRAM);
  });

  it('recovers from an endless loop and keeps the editor responsive', async () => {
    await openWithProgram(page);
    const good = await canvasPixels(await runner(page));

    await clearFlags(page);
    await pasteProgram(page, `import type { Stage } from '@kinema/webgl';\n\nexport default function (stage: Stage) {\n  while (true) {}\n}`);
    // Either the runner's loop guard stops the loop (the load fails), or the watchdog restarts
    // the silent runner with the last good program.
    await page.waitForFunction(
      () => document.documentElement.dataset.lastLoad === 'error' || Number(document.documentElement.dataset.restarts ?? '0') >= 1,
      { timeout: EVENT_TIMEOUT, polling: 100 },
    );
    if (Number(await page.evaluate(() => document.documentElement.dataset.restarts ?? '0')) >= 1) await gotoReadyAgain(page);
    const panel = await page.$eval('[data-testid="error-panel"]', (el) => (el as HTMLElement).innerText);
    expect(panel).toMatch(/endless loop/);
    expect(compareImages(await canvasPixels(await runner(page)), good).differing, 'the last good program still shows').toBe(0);

    // Typing still works and runs.
    await clearFlags(page);
    await pasteProgram(page, PROGRAM.replace('0x223344', '0x115533'));
    await gotoReadyAgain(page);
    expect(await editorText(page)).toBe(PROGRAM.replace('0x223344', '0x115533'));
    expect(compareImages(await canvasPixels(await runner(page)), good).differing).toBeGreaterThan(100_000);
    expect(await page.$eval('[data-testid="error-panel"]', (el) => (el as HTMLElement).innerText.trim())).toBe('');
  });

  it('renders the scrubber frame k exactly as runner.html?example=…&frame=k', async () => {
    await gotoReady(page, `${base}index.html?example=scene&frame=0`);
    await clearFlags(page);
    await page.$eval('[data-testid="scrubber"]', (el) => {
      const input = el as HTMLInputElement;
      input.value = '21';
      input.dispatchEvent(new Event('input', { bubbles: true }));
      input.dispatchEvent(new Event('change', { bubbles: true }));
    });
    await page.waitForFunction(
      () =>
        document.querySelector('[data-testid="frame-readout"]')?.textContent === '21' &&
        (window as unknown as KinemaWindow).__kinema.state().frame === 21,
      { timeout: EVENT_TIMEOUT, polling: 50 },
    );
    expect(await page.$eval('[data-testid="time-readout"]', (el) => el.textContent)).toBe('0.70 s');
    const scrubbed = await canvasPixels(await runner(page));

    // Step forward and back through the buttons.
    await page.click('[data-testid="step-forward"]');
    await page.waitForFunction(() => document.querySelector('[data-testid="frame-readout"]')?.textContent === '22', { timeout: EVENT_TIMEOUT });
    await page.click('[data-testid="step-back"]');
    await page.waitForFunction(() => document.querySelector('[data-testid="frame-readout"]')?.textContent === '21', { timeout: EVENT_TIMEOUT });
    expect(compareImages(await canvasPixels(await runner(page)), scrubbed).differing).toBe(0);

    const direct = await browser.newPage();
    try {
      await gotoReady(direct, `${base}runner.html?example=scene&frame=21`);
      const diff = compareImages(scrubbed, await canvasPixels(direct));
      expect(diff.same, `scrubbed frame 21 vs runner.html frame 21: ${diff.differing} pixels differ`).toBe(true);
    } finally {
      await direct.close();
    }
    expect(errors).toEqual([]);
  });

  it('round-trips code and frame through a share link', async () => {
    await openWithProgram(page);
    await page.$eval('[data-testid="scrubber"]', (el) => {
      const input = el as HTMLInputElement;
      input.value = '12';
      input.dispatchEvent(new Event('input', { bubbles: true }));
    });
    await page.waitForFunction(() => (window as unknown as KinemaWindow).__kinema.state().frame === 12, {
      timeout: EVENT_TIMEOUT,
      polling: 50,
    });
    const atTwelve = await canvasPixels(await runner(page));
    await page.click('[data-testid="share"]');
    const link = await page.$eval('[data-testid="share-link"]', (el) => (el as HTMLInputElement).value);
    expect(link).toMatch(/#code=[^&]+&frame=12$/);

    const other = await browser.newPage();
    try {
      await other.setViewport({ width: 1400, height: 1000, deviceScaleFactor: 1 });
      await gotoReady(other, link);
      expect(await editorText(other)).toBe(PROGRAM);
      expect(await other.$eval('[data-testid="frame-readout"]', (el) => el.textContent)).toBe('12');
      expect(compareImages(await canvasPixels(await runner(other)), atTwelve).differing).toBe(0);
    } finally {
      await other.close();
    }
    expect(errors).toEqual([]);
  });

  it('shows plots of a program calling plot(...)', async () => {
    await openWithProgram(page);
    await page.waitForSelector('[data-testid="plots"] [data-testid="plot"][data-name="slide"]', { timeout: EVENT_TIMEOUT });
    const names = await page.$$eval('[data-testid="plots"] [data-testid="plot"]', (plots) => plots.map((p) => p.getAttribute('data-name')));
    expect(names).toEqual(['slide']);
    expect(errors).toEqual([]);
  });

  it('exports the canvas as a 640×400 PNG', async () => {
    await openWithProgram(page);
    const downloads = join(OUTPUT_DIR, 'downloads');
    rmSync(downloads, { recursive: true, force: true });
    mkdirSync(downloads, { recursive: true });
    const session = await page.createCDPSession();
    await session.send('Browser.setDownloadBehavior', { behavior: 'allow', downloadPath: downloads });
    try {
      await page.click('[data-testid="export-png"]');
      await page.waitForSelector('[data-testid="last-export"][data-width]', { timeout: EVENT_TIMEOUT });
      const size = await page.$eval('[data-testid="last-export"]', (el) => [el.getAttribute('data-width'), el.getAttribute('data-height')]);
      expect(size).toEqual(['640', '400']);
      // The downloaded file is that PNG, and it shows the runner's frame.
      const file = await waitForFile(downloads, /\.png$/);
      const png = readFileSync(file);
      expect(pngSize(png)).toEqual({ width: 640, height: 400 });
      expect(compareImages(png, await canvasPixels(await runner(page))).same).toBe(true);
    } finally {
      await session.detach();
    }
    expect(errors).toEqual([]);
  });
  it('plays, pauses and plays backwards from the transport bar', async () => {
    await openWithProgram(page);
    const state = () => page.evaluate(() => (window as unknown as KinemaWindow).__kinema.state());
    const readout = () => page.$eval('[data-testid="frame-readout"]', (el) => Number(el.textContent));
    await page.$eval('[data-testid="scrubber"]', (el) => {
      const input = el as HTMLInputElement;
      input.value = '15';
      input.dispatchEvent(new Event('input', { bubbles: true }));
    });
    await page.waitForFunction(() => (window as unknown as KinemaWindow).__kinema.state().frame === 15, { timeout: EVENT_TIMEOUT, polling: 50 });

    await page.click('[data-testid="play"]');
    await page.waitForFunction(() => document.querySelector('[data-testid="play"]')?.getAttribute('aria-pressed') === 'true', { timeout: EVENT_TIMEOUT });
    await page.waitForFunction(() => (window as unknown as KinemaWindow).__kinema.state().frame > 16, { timeout: EVENT_TIMEOUT, polling: 50 });
    await page.click('[data-testid="play"]');
    await page.waitForFunction(() => (window as unknown as KinemaWindow).__kinema.state().playing === false, { timeout: EVENT_TIMEOUT, polling: 50 });
    const paused = await state();
    expect(await readout()).toBe(paused.frame);

    // Speed -1 plays backwards.
    await page.$eval('[data-testid="scrubber"]', (el) => {
      const input = el as HTMLInputElement;
      input.value = '20';
      input.dispatchEvent(new Event('input', { bubbles: true }));
    });
    await page.waitForFunction(() => (window as unknown as KinemaWindow).__kinema.state().frame === 20, { timeout: EVENT_TIMEOUT, polling: 50 });
    await page.select('[data-testid="speed"]', '-1');
    await page.click('[data-testid="play"]');
    await page.waitForFunction(() => (window as unknown as KinemaWindow).__kinema.state().frame < 19, { timeout: EVENT_TIMEOUT, polling: 50 });
    await page.click('[data-testid="play"]');
    await page.waitForFunction(() => (window as unknown as KinemaWindow).__kinema.state().playing === false, { timeout: EVENT_TIMEOUT, polling: 50 });
    await page.select('[data-testid="speed"]', '1');
    expect(errors).toEqual([]);
  });

  it('opens the keyboard help', async () => {
    const panel = '[data-testid="help-panel"]';
    expect(await page.$eval(panel, (el) => (el as HTMLElement).hidden)).toBe(true);
    await page.click('[data-testid="help"]');
    expect(await page.$eval(panel, (el) => (el as HTMLElement).hidden)).toBe(false);
    expect(await page.$eval(panel, (el) => el.textContent)).toContain('Ctrl/Cmd + Enter');
    await page.click('[data-testid="help"]');
    expect(await page.$eval(panel, (el) => (el as HTMLElement).hidden)).toBe(true);
  });

  it('runs on Ctrl+Enter and on the Run button with auto-run off', async () => {
    await openWithProgram(page);
    const first = await canvasPixels(await runner(page));
    await page.click('[data-testid="autorun"]');
    expect(await page.$eval('[data-testid="autorun"]', (el) => (el as HTMLInputElement).checked)).toBe(false);
    try {
      await clearFlags(page);
      await pasteProgram(page, PROGRAM.replace('0x223344', '0x662288'));
      await page.keyboard.down('Control');
      await page.keyboard.press('Enter');
      await page.keyboard.up('Control');
      await gotoReadyAgain(page);
      const second = await canvasPixels(await runner(page));
      expect(compareImages(first, second).differing).toBeGreaterThan(100_000);

      await clearFlags(page);
      await pasteProgram(page, PROGRAM);
      await page.click('[data-testid="run"]');
      await gotoReadyAgain(page);
      expect(compareImages(await canvasPixels(await runner(page)), first).differing).toBe(0);
    } finally {
      await page.click('[data-testid="autorun"]');
    }
    expect(await page.$eval('[data-testid="autorun"]', (el) => (el as HTMLInputElement).checked)).toBe(true);
  });

  it('keeps edits of a gallery example and discards them with Reset', async () => {
    // Earlier tests edited Simple (the page opened on it): Reset brings the original back.
    await clearFlags(page);
    await page.click('[data-testid="gallery-item"][data-slug="simple"]');
    await gotoReadyAgain(page);
    await clearFlags(page);
    await page.click('[data-testid="reset"]');
    await gotoReadyAgain(page);
    const original = await page.$eval('[data-testid="editor"] .cm-content', (el) => el.textContent ?? '');
    expect(original).toContain('Simple.hs');

    await clearFlags(page);
    await pasteProgram(page, PROGRAM);
    await gotoReadyAgain(page);
    // Back and forth through the gallery: the edit is still there (saved in localStorage).
    await clearFlags(page);
    await page.click('[data-testid="gallery-item"][data-slug="bez-curve"]');
    await gotoReadyAgain(page);
    await clearFlags(page);
    await page.click('[data-testid="gallery-item"][data-slug="simple"]');
    await gotoReadyAgain(page);
    expect(await editorText(page)).toBe(PROGRAM);

    await clearFlags(page);
    await page.click('[data-testid="reset"]');
    await gotoReadyAgain(page);
    expect(await page.$eval('[data-testid="editor"] .cm-content', (el) => el.textContent ?? '')).toBe(original);
    expect(errors).toEqual([]);
  });

  it('lists every example in the gallery and loads one on click', async () => {
    const listed = await page.$$eval('[data-testid="gallery-item"]', (items) => items.map((item) => item.getAttribute('data-slug') ?? ''));
    expect([...listed].sort()).toEqual(exampleSlugs());

    await clearFlags(page);
    await page.click('[data-testid="gallery-item"][data-slug="bez-curve"]');
    await gotoReadyAgain(page);
    expect(new URL(page.url()).searchParams.get('example')).toBe('bez-curve');
    expect(await page.$eval('[data-testid="editor"] .cm-content', (el) => el.textContent)).toContain('baseBy(0.01)');
    // The editor's runner draws what runner.html draws.
    const pixels = await canvasPixels(await runner(page));
    const direct = await browser.newPage();
    try {
      await gotoReady(direct, `${base}runner.html?example=bez-curve&frame=0`);
      const diff = compareImages(pixels, await canvasPixels(direct));
      expect(diff.same, `editor's bez-curve vs runner.html: ${diff.differing} pixels differ`).toBe(true);
    } finally {
      await direct.close();
    }
    expect(errors).toEqual([]);
  });
});

/** Polls `dir` until a finished file matching `pattern` appears (downloads land as `.crdownload` first). */
async function waitForFile(dir: string, pattern: RegExp, timeoutMs = 30_000): Promise<string> {
  const until = Date.now() + timeoutMs;
  for (;;) {
    const found = readdirSync(dir).find((name) => pattern.test(name));
    if (found !== undefined) return join(dir, found);
    if (Date.now() > until) throw new Error(`waitForFile: no file matching ${pattern} in ${dir} after ${timeoutMs} ms`);
    await new Promise((ok) => setTimeout(ok, 50));
  }
}
