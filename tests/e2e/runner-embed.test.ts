/**
 * The standalone runner as an embed: `runner.html?example=…` and `runner.html#code=…`, top-level
 * and in an iframe, honour `prefers-reduced-motion: reduce` as `<kinema-player>` does (no
 * autoplay; the program's own reduced form if it has one, else a still frame; a Play control
 * starts it) and play without it; and the editor's **Embed** button copies an `<iframe>` snippet
 * that, put into a blank page of the same server, plays the program (a gallery example and an
 * edited program), its pixels those of the program.
 */
import LZString from 'lz-string';
import { afterAll, beforeAll, describe, expect, inject, it } from 'vitest';
import type { Browser, Frame, Page } from 'puppeteer';
import { PNG } from 'pngjs';
import { canvasPixels, compareImages, EVENT_TIMEOUT, gotoReady, launchBrowser, openPage } from './helpers.js';
import { pasteProgram } from './editor-helpers.js';

const base = inject('playgroundUrl');
let browser: Browser;

beforeAll(async () => {
  browser = await launchBrowser();
});
afterAll(async () => {
  await browser?.close();
});

/**
 * A program whose frames paint the background red and move a square; its own reduced form
 * (`onReducedMotion`) paints it green and keeps the square still.
 */
const WITH_REDUCED = `import { baseWith, linear, map, numberInterp, onReducedMotion, run, withTime } from '@kinema/core';
import type { Stage } from '@kinema/webgl';
import * as THREE from 'three';

export default function (stage: Stage) {
  const scene = new THREE.Scene();
  scene.background = new THREE.Color(0x000000);
  const camera = new THREE.OrthographicCamera(-2, 2, 1.25, -1.25, 0.1, 10);
  camera.position.z = 5;
  const box = new THREE.Mesh(new THREE.PlaneGeometry(0.5, 0.5), new THREE.MeshBasicMaterial({ color: 0xffffff }));
  scene.add(box);
  stage.show(scene, camera);
  const x = linear(numberInterp, -1, 1);
  const moving = map(x, (v) => () => { (scene.background as THREE.Color).setHex(0xff0000); box.position.x = v; });
  const calm = map(x, () => () => { (scene.background as THREE.Color).setHex(0x00ff00); box.position.x = 0; });
  return run(withTime(onReducedMotion(moving, calm), stage.time), baseWith(120));
}`;

interface RunnerFacts {
  frame: number;
  playing: boolean;
  reduced: boolean;
}
function facts(target: Page | Frame): Promise<RunnerFacts> {
  return target.evaluate(() => {
    const p = (window as unknown as { __kinemaRunner?: { stage: { player: { frame: number; playing: boolean; reducedMotion: boolean } | null } } }).__kinemaRunner?.stage.player;
    return { frame: p?.frame ?? -1, playing: p?.playing ?? false, reduced: p?.reducedMotion ?? false };
  });
}
/** Waits for `n` animation frames of `target` (an event count, not a time). */
function animationFrames(target: Page | Frame, n: number): Promise<void> {
  return target.evaluate(
    (count: number) =>
      new Promise<void>((done) => {
        let k = 0;
        const tick = (): void => {
          if (++k >= count) done();
          else requestAnimationFrame(tick);
        };
        requestAnimationFrame(tick);
      }),
    n,
  );
}
const ready = (target: Page | Frame): Promise<unknown> => target.waitForFunction(() => document.documentElement.dataset['ready'] === 'true', { timeout: EVENT_TIMEOUT, polling: 50 });
const advancesTo = (target: Page | Frame, k: number): Promise<unknown> =>
  target.waitForFunction(
    (n: number) => ((window as unknown as { __kinemaRunner?: { stage: { player: { frame: number } | null } } }).__kinemaRunner?.stage.player?.frame ?? 0) >= n,
    { timeout: EVENT_TIMEOUT, polling: 50 },
    k,
  );

/** The RGBA of the canvas's drawing buffer at (x, y). */
async function pixelAt(target: Page | Frame, x: number, y: number): Promise<number[]> {
  const png = PNG.sync.read(await canvasPixels(target));
  const i = (y * png.width + x) * 4;
  return Array.from(png.data.subarray(i, i + 4));
}

/** Serves `html` at `path` of the preview server's origin (a blank page of the same server). */
async function servePage(page: Page, path: string, html: string): Promise<string> {
  const url = new URL(path, base).href;
  await page.setRequestInterception(true);
  page.on('request', (req) => {
    if (req.isInterceptResolutionHandled()) return;
    if (req.url() === url) void req.respond({ status: 200, contentType: 'text/html; charset=utf-8', body: html, headers: { 'cache-control': 'no-store' } });
    else void req.continue();
  });
  return url;
}
async function iframeIn(page: Page, selector = 'iframe'): Promise<Frame> {
  const handle = await page.waitForSelector(selector, { timeout: EVENT_TIMEOUT });
  const frame = await handle?.contentFrame();
  if (!frame) throw new Error(`${selector}: no frame`);
  return frame;
}

describe('the standalone runner honours reduced motion', () => {
  it('top-level runner.html?example=scene: no autoplay under reduce (Play starts it); plays without', async () => {
    const { page, errors } = await openPage(browser, 800, 500);
    await page.emulateMediaFeatures([{ name: 'prefers-reduced-motion', value: 'reduce' }]);
    await gotoReady(page, `${base}runner.html?example=scene`);
    const first = await facts(page);
    expect(first).toEqual({ frame: 0, playing: false, reduced: true });
    await animationFrames(page, 30);
    expect(await facts(page)).toEqual(first);
    // A play control lets the user start it.
    const play = await page.waitForSelector('[data-testid="runner-play"]', { visible: true, timeout: EVENT_TIMEOUT });
    expect(await play?.evaluate((b) => b.getAttribute('aria-pressed'))).toBe('false');
    await play?.click();
    await page.waitForFunction(() => document.querySelector('[data-testid="runner-play"]')?.getAttribute('aria-pressed') === 'true', { timeout: EVENT_TIMEOUT });
    expect((await facts(page)).playing).toBe(true);
    await play?.click();
    await page.waitForFunction(() => document.querySelector('[data-testid="runner-play"]')?.getAttribute('aria-pressed') === 'false', { timeout: EVENT_TIMEOUT });
    expect((await facts(page)).playing).toBe(false);

    // With frame=k the still frame is frame k: the same pixels as frame k without reduced motion.
    await gotoReady(page, `${base}runner.html?example=scene&frame=30`);
    expect(await facts(page)).toEqual({ frame: 30, playing: false, reduced: true });
    const stillAt30 = await canvasPixels(page);
    await animationFrames(page, 10);
    expect((await facts(page)).frame).toBe(30);

    await page.emulateMediaFeatures([{ name: 'prefers-reduced-motion', value: 'no-preference' }]);
    await gotoReady(page, `${base}runner.html?example=scene&frame=30`);
    expect(await facts(page)).toEqual({ frame: 30, playing: false, reduced: false });
    const frame30 = compareImages(stillAt30, await canvasPixels(page));
    expect(frame30.same, `${frame30.differing} pixels differ from frame 30`).toBe(true);
    await gotoReady(page, `${base}runner.html?example=scene`);
    await advancesTo(page, 3);
    expect(await facts(page)).toMatchObject({ playing: true, reduced: false });
    // Playing on its own, the runner shows no control over the canvas.
    expect(await page.$('[data-testid="runner-play"]:not([hidden])')).toBeNull();
    expect(errors).toEqual([]);
    await page.close();
  });

  it('framed ?example= and #code=: still under reduce, the program\'s own reduced form shown; without reduce both play', async () => {
    const code = LZString.compressToEncodedURIComponent(WITH_REDUCED);
    const html = `<!doctype html><title>embeds</title><link rel="icon" href="data:,"><body style="margin:0">
<iframe id="ex" src="${base}runner.html?example=scene" width="320" height="200" sandbox="allow-scripts" style="border:0"></iframe>
<iframe id="code" src="${base}runner.html#code=${code}" width="320" height="200" sandbox="allow-scripts" style="border:0"></iframe>
</body>`;
    for (const reduce of [true, false]) {
      const { page, errors } = await openPage(browser, 800, 500);
      await page.emulateMediaFeatures([{ name: 'prefers-reduced-motion', value: reduce ? 'reduce' : 'no-preference' }]);
      const url = await servePage(page, `/__embeds-${reduce ? 'reduce' : 'motion'}.html`, html);
      await page.goto(url, { waitUntil: 'load' });
      const ex = await iframeIn(page, 'iframe#ex');
      const shared = await iframeIn(page, 'iframe#code');
      await ready(ex);
      await ready(shared);
      if (reduce) {
        const a = await facts(ex);
        const b = await facts(shared);
        expect(a).toEqual({ frame: 0, playing: false, reduced: true });
        expect(b).toEqual({ frame: 0, playing: false, reduced: true });
        await animationFrames(shared, 30);
        expect(await facts(ex)).toEqual(a);
        expect(await facts(shared)).toEqual(b);
        // The program's own reduced form: green, not the red of its moving frames.
        expect(await pixelAt(shared, 4, 4)).toEqual([0, 255, 0, 255]);
        // Play (in the frame) starts the reduced form.
        await (await shared.waitForSelector('[data-testid="runner-play"]', { visible: true, timeout: EVENT_TIMEOUT }))?.click();
        await advancesTo(shared, 3);
        expect(await facts(shared)).toMatchObject({ playing: true, reduced: true });
        expect(await pixelAt(shared, 4, 4)).toEqual([0, 255, 0, 255]);
      } else {
        await advancesTo(ex, 3);
        await advancesTo(shared, 3);
        expect(await facts(shared)).toMatchObject({ playing: true, reduced: false });
        expect(await pixelAt(shared, 4, 4)).toEqual([255, 0, 0, 255]);
      }
      expect(errors).toEqual([]);
      await page.close();
    }
  });
});

describe('the editor\'s Embed button', () => {
  /** Opens `url` in the editor, runs `prepare`, clicks Embed and returns the snippet it copied. */
  async function copiedSnippet(page: Page, url: string, prepare: () => Promise<void> = async () => {}): Promise<string> {
    await gotoReady(page, url);
    await prepare();
    await page.evaluate(() => {
      const w = window as unknown as { __copied?: string };
      delete w.__copied;
      navigator.clipboard.writeText = async (text: string): Promise<void> => {
        w.__copied = text;
      };
    });
    await page.click('[data-testid="embed"]');
    await page.waitForFunction(() => typeof (window as unknown as { __copied?: string }).__copied === 'string', { timeout: EVENT_TIMEOUT, polling: 50 });
    const snippet = await page.evaluate(() => (window as unknown as { __copied: string }).__copied);
    // The field shows the same text.
    expect(await page.$eval('[data-testid="share-link"]', (el) => (el as HTMLInputElement).value)).toBe(snippet);
    return snippet;
  }

  /** Puts `snippet` into a blank page of the preview server; the iframe's frame once drawn. */
  async function embedded(snippet: string, name: string): Promise<{ page: Page; frame: Frame; errors: string[] }> {
    const { page, errors } = await openPage(browser, 900, 600);
    const url = await servePage(page, `/__embed-${name}.html`, `<!doctype html><title>embed</title><link rel="icon" href="data:,"><body style="margin:0">${snippet}</body>`);
    await page.goto(url, { waitUntil: 'load' });
    const frame = await iframeIn(page);
    await ready(frame);
    return { page, frame, errors };
  }

  it('a gallery example: the snippet plays it in a blank page, its frames those of the example', async () => {
    const { page: editor, errors } = await openPage(browser, 1400, 900);
    const snippet = await copiedSnippet(editor, `${base}index.html?example=scene&frame=0`);
    expect(snippet).toMatch(/^<iframe src="http:\/\/127\.0\.0\.1:\d+\/runner\.html#code=[^"]+" width="640" height="400" sandbox="allow-scripts" style="border: 0" title="Kinema: Scene"><\/iframe>$/);
    const code = /#code=([^"]+)/.exec(snippet)?.[1] ?? '';
    expect(LZString.decompressFromEncodedURIComponent(code)).toContain("title: 'Scene'");
    const { page, frame, errors: embedErrors } = await embedded(snippet, 'example');
    await advancesTo(frame, 3);
    expect(await frame.$eval('canvas', (c) => [(c as HTMLCanvasElement).width, (c as HTMLCanvasElement).height])).toEqual([640, 400]);
    // Frame 20 of the embed is frame 20 of the example.
    await frame.evaluate(() => {
      const p = (window as unknown as { __kinemaRunner: { stage: { player: { pause(): void; seek(k: number): void } } } }).__kinemaRunner.stage.player;
      p.pause();
      p.seek(20);
    });
    const embeddedPixels = await canvasPixels(frame);
    const direct = await browser.newPage();
    await direct.setViewport({ width: 640, height: 400, deviceScaleFactor: 1 });
    await gotoReady(direct, `${base}runner.html?example=scene&frame=20`);
    const diff = compareImages(embeddedPixels, await canvasPixels(direct));
    expect(diff.same, `${diff.differing} pixels differ from runner.html?example=scene&frame=20`).toBe(true);
    await direct.close();
    expect(embedErrors).toEqual([]);
    expect(errors).toEqual([]);
    await page.close();
    await editor.close();
  });

  it('an edited program: the snippet carries the edit and plays it', async () => {
    const EDITED = WITH_REDUCED.replace('0xff0000', '0x3366cc');
    const { page: editor, errors } = await openPage(browser, 1400, 900);
    const snippet = await copiedSnippet(editor, `${base}index.html?example=simple&frame=0`, async () => {
      await editor.evaluate(() => {
        delete document.documentElement.dataset['ready'];
      });
      await pasteProgram(editor, EDITED);
      await ready(editor);
    });
    const code = /#code=([^"]+)/.exec(snippet)?.[1] ?? '';
    expect(LZString.decompressFromEncodedURIComponent(code)).toBe(EDITED);
    const { page, frame, errors: embedErrors } = await embedded(snippet, 'edited');
    await advancesTo(frame, 3);
    // The edit's colour, and the square moving.
    expect(await pixelAt(frame, 4, 4)).toEqual([0x33, 0x66, 0xcc, 255]);
    const x0 = await frame.evaluate(() => (window as unknown as { __kinemaRunner: { scene: { children: { position: { x: number } }[] } } }).__kinemaRunner.scene.children[0]?.position.x ?? NaN);
    const k0 = (await facts(frame)).frame;
    await advancesTo(frame, k0 + 3);
    const x1 = await frame.evaluate(() => (window as unknown as { __kinemaRunner: { scene: { children: { position: { x: number } }[] } } }).__kinemaRunner.scene.children[0]?.position.x ?? NaN);
    expect(x1).not.toBe(x0);
    expect(embedErrors).toEqual([]);
    expect(errors).toEqual([]);
    await page.close();
    await editor.close();
  });
});
