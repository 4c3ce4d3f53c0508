/**
 * What the user sees stays usable and unchanged: the full-size canvas view keeps the transport
 * and the timeline (a click on the timeline seeks there; the strip can be hidden and shown), an
 * export at another size leaves the visible canvas as it was (its box and its pixels, before,
 * during and after), and opening a second share link keeps the first shared program, edits
 * included, as an unsaved draft that survives a reload, a gallery example, Discard (with Undo)
 * and Save.
 */
import LZString from 'lz-string';
import { afterAll, beforeAll, describe, expect, inject, it } from 'vitest';
import type { Browser, Frame, Page } from 'puppeteer';
import { compareImages, EVENT_TIMEOUT, keepImages, meanColour, gotoReady, launchBrowser, openPage, boxOf, settledBoxOf, type Box, runnerFrame } from './helpers.js';
import { colourProgram as program, editorText, pasteProgram, setField } from './editor-helpers.js';

const base = inject('playgroundUrl');
let browser: Browser;
let page: Page;
let errors: string[];

beforeAll(async () => {
  browser = await launchBrowser();
  ({ page, errors } = await openPage(browser, 1600, 1000));
});
afterAll(async () => {
  await browser?.close();
});

function inside(b: Box, w: number, h: number): boolean {
  return b.x >= 0 && b.y >= 0 && b.width > 0 && b.height > 0 && b.x + b.width <= w + 0.5 && b.y + b.height <= h + 0.5;
}
interface EditorState {
  frame: number;
  playing: boolean;
  length: number | null;
}
function state(): Promise<EditorState> {
  return page.evaluate(() => (window as unknown as { __kinema: { state(): EditorState } }).__kinema.state());
}
const readout = (): Promise<string> => page.$eval('[data-testid="frame-readout"]', (el) => el.textContent ?? '');

describe('full-size canvas view', () => {
  it('keeps the transport and the timeline in view; a click on the timeline seeks; the strip can be hidden', async () => {
    await gotoReady(page, `${base}index.html?example=bez-curve-time&frame=0`);
    await page.waitForFunction(() => Number(document.querySelector('[data-testid="timeline"]')?.getAttribute('data-blocks')) > 0, { timeout: EVENT_TIMEOUT, polling: 50 });
    const small = await boxOf(page, '.runner-box');
    await page.click('[data-testid="fullsize"]');
    await page.waitForFunction(() => document.querySelector('[data-testid="fullsize"]')?.getAttribute('aria-pressed') === 'true', { timeout: EVENT_TIMEOUT });
    const vp = { width: 1600, height: 1000 };
    const big = await settledBoxOf(page, '.runner-box');
    const tracks = await settledBoxOf(page, '[data-testid="timeline-tracks"]');
    const transport = await settledBoxOf(page, '.transport');
    // The canvas is larger than in the normal view; transport and timeline are inside the window.
    expect(big.width).toBeGreaterThan(small.width);
    expect(inside(big, vp.width, vp.height)).toBe(true);
    expect(inside(transport, vp.width, vp.height)).toBe(true);
    expect(inside(tracks, vp.width, vp.height)).toBe(true);
    expect(tracks.height).toBeGreaterThanOrEqual(16);
    // The canvas does not cover them: they are below it, and on top where they are.
    expect(big.y + big.height).toBeLessThanOrEqual(Math.min(transport.y, tracks.y) + 0.5);
    const shown = Number(await page.$eval('[data-testid="timeline"]', (e) => (e as HTMLElement).dataset.shown));
    expect(shown).toBe((await state()).length);
    const x = tracks.x + tracks.width * 0.7;
    const y = tracks.y + Math.min(8, tracks.height / 2);
    expect(await page.evaluate((px: number, py: number) => document.elementFromPoint(px, py)?.closest('[data-testid="timeline-tracks"]') !== null, x, y)).toBe(true);
    // A click seeks to the frame under the pointer.
    const expected = Math.floor(((x - tracks.x) / tracks.width) * shown);
    expect(expected).toBeGreaterThan(0);
    await page.mouse.click(x, y);
    await page.waitForFunction((f: string) => document.querySelector('[data-testid="frame-readout"]')?.textContent === f, { timeout: EVENT_TIMEOUT, polling: 50 }, String(expected));
    expect(await readout()).toBe(String(expected));
    expect((await state()).frame).toBe(expected);
    expect(await page.$eval('[data-testid="timeline-playhead"]', (e) => (e as HTMLElement).dataset.frame)).toBe(String(expected));

    // The strip can be hidden (the canvas takes its room) and shown again; the choice is remembered.
    await page.click('[data-testid="fullsize-timeline"]');
    await page.waitForFunction(() => document.querySelector('[data-testid="fullsize-timeline"]')?.getAttribute('aria-pressed') === 'false', { timeout: EVENT_TIMEOUT });
    expect(await page.$eval('[data-testid="timeline"]', (e) => e.getBoundingClientRect().height)).toBe(0);
    const bigger = await boxOf(page, '.runner-box');
    expect(bigger.height).toBeGreaterThanOrEqual(big.height);
    expect(inside(await boxOf(page, '.transport'), vp.width, vp.height)).toBe(true);
    await page.click('[data-testid="fullsize-timeline"]');
    await page.waitForFunction(() => document.querySelector('[data-testid="fullsize-timeline"]')?.getAttribute('aria-pressed') === 'true', { timeout: EVENT_TIMEOUT });
    expect(inside(await boxOf(page, '[data-testid="timeline-tracks"]'), vp.width, vp.height)).toBe(true);

    await page.keyboard.press('Escape');
    await page.waitForFunction(() => document.querySelector('[data-testid="fullsize"]')?.getAttribute('aria-pressed') === 'false', { timeout: EVENT_TIMEOUT });
    expect((await boxOf(page, '.runner-box')).width).toBeCloseTo(small.width, 0);
    // In the normal view the strip's toggle is not shown, and the timeline is in the side column.
    expect(await page.$eval('[data-testid="fullsize-timeline"]', (e) => e.getBoundingClientRect().width)).toBe(0);
    expect(errors).toEqual([]);
  });
});

describe('export leaves the visible canvas as it was', () => {
  it('the canvas box and its pixels are the same before, during (at a progress event) and after an export at another size', async () => {
    await gotoReady(page, `${base}index.html?example=pendulum&frame=12`);
    const runner = await runnerFrame(page);
    const canvasBox = (): Promise<number[]> =>
      runner.$eval('canvas', (c) => {
        const r = c.getBoundingClientRect();
        return [r.x, r.y, r.width, r.height, (c as HTMLCanvasElement).clientWidth, (c as HTMLCanvasElement).clientHeight];
      });
    const frameBox0 = await boxOf(page, '[data-testid="runner"]');
    const canvas0 = await canvasBox();
    expect(canvas0.slice(2)).toEqual([640, 400, 640, 400]);
    await page.click('[data-testid="export-open"]');
    // A long export at another aspect (square), cancelled once measured.
    await setField(page, 'export-from', '0');
    await setField(page, 'export-to', '2000');
    await setField(page, 'export-width', '480');
    await setField(page, 'export-height', '480');
    await page.select('[data-testid="export-format"]', 'png-zip');
    // The dialog floats beside the runner: it must not overlap the canvas for the screenshots.
    const dialog = await boxOf(page, '[data-testid="export-dialog"]');
    expect(dialog.x + dialog.width).toBeLessThan(frameBox0.x);
    // What the user sees of the runner: taken once the runner has painted a frame (two animation
    // frames in it), and without `captureBeyondViewport` (the clip is inside the viewport), which
    // would resize the page for the capture and ask the busy runner for a frame at a new size.
    const shot = async (): Promise<Buffer> => {
      await runner.evaluate(() => new Promise<void>((done) => requestAnimationFrame(() => requestAnimationFrame(() => done()))));
      return Buffer.from(await page.screenshot({ type: 'png', clip: frameBox0, captureBeyondViewport: false }));
    };
    /** What was over the canvas, for a failure's message. */
    const onScreen = (): Promise<string> =>
      runner.evaluate(() => {
        const still = document.querySelector('[data-export-still]');
        const gl = document.querySelector('canvas')?.getContext('webgl2');
        return `still ${still ? 'shown' : 'absent'}, context ${gl ? (gl.isContextLost() ? 'lost' : 'live') : 'none'}`;
      });
    const before = await shot();
    await page.$eval('[data-testid="export-dialog"]', (d) => {
      const w = window as unknown as { __atProgress?: number[] };
      const at = (e: Event): void => {
        if ((e as CustomEvent<{ done: number }>).detail.done !== 3) return;
        d.removeEventListener('export-progress', at);
        const r = (document.querySelector('[data-testid="runner"]') as HTMLElement).getBoundingClientRect();
        w.__atProgress = [r.x, r.y, r.width, r.height];
      };
      d.addEventListener('export-progress', at);
    });
    await page.click('[data-testid="export-start"]');
    await page.waitForFunction(() => (window as unknown as { __atProgress?: number[] }).__atProgress !== undefined, { timeout: EVENT_TIMEOUT, polling: 20 });
    expect(await page.evaluate(() => (window as unknown as { __atProgress: number[] }).__atProgress)).toEqual([frameBox0.x, frameBox0.y, frameBox0.width, frameBox0.height]);
    const during = await shot();
    const duringCanvas = await canvasBox();
    const duringBuffer = await runner.$eval('canvas', (c) => [(c as HTMLCanvasElement).width, (c as HTMLCanvasElement).height]);
    // Still exporting (so the measurements above were taken during the export).
    expect(await page.$eval('[data-testid="export-status"]', (e) => (e as HTMLElement).dataset.state)).toBe('running');
    expect(duringBuffer).toEqual([480, 480]); // the export draws at its size into the drawing buffer …
    expect(duringCanvas).toEqual(canvas0); // … the canvas's box is unchanged …
    const seen = compareImages(before, during);
    if (!seen.same) keepImages('export-during', { before, during });
    expect(seen.same, `${seen.differing} of ${seen.total} pixels changed on screen during the export (mean colour ${meanColour(before)} before, ${meanColour(during)} during; ${await onScreen()}; images in __output__/export-during.*)`).toBe(true); // … and so is what it shows
    expect(await runner.evaluate(() => document.documentElement.dataset.exporting)).toBe('true');
    await page.click('[data-testid="export-cancel"]');
    await page.waitForFunction(() => (document.querySelector('[data-testid="export-status"]') as HTMLElement).dataset.state === 'cancelled', { timeout: EVENT_TIMEOUT, polling: 50 });
    await runner.waitForFunction(() => document.documentElement.dataset.exporting === undefined, { timeout: EVENT_TIMEOUT, polling: 50 });
    expect(await canvasBox()).toEqual(canvas0);
    expect(await runner.$eval('canvas', (c) => [(c as HTMLCanvasElement).width, (c as HTMLCanvasElement).height])).toEqual([640, 400]);
    expect(await runner.$$eval('canvas', (cs) => cs.length)).toBe(1);
    const afterShot = await shot();
    const after = compareImages(before, afterShot);
    if (!after.same) keepImages('export-after', { before, after: afterShot });
    expect(after.same, `${after.differing} pixels differ after the export (mean colour ${meanColour(before)} before, ${meanColour(afterShot)} after; images in __output__/export-after.*)`).toBe(true);
    expect((await state()).frame).toBe(12);
    await page.click('[data-testid="export-cancel"]'); // closes the dialog
    expect(errors).toEqual([]);
  });
});


/** The programs list: titles in order, the open one starred, unsaved ones marked. */
async function waitList(expected: string[]): Promise<void> {
  await page
    .waitForFunction(
      (want: string) =>
        JSON.stringify(
          Array.from(document.querySelectorAll('[data-testid="program-item"]')).map(
            (b) => `${b.getAttribute('aria-current') === 'true' ? '*' : ''}${b.querySelector('.g-title')?.textContent ?? ''}${b.getAttribute('data-draft') ? ' [unsaved]' : ''}`,
          ),
        ) === want,
      { timeout: EVENT_TIMEOUT, polling: 50 },
      JSON.stringify(expected),
    )
    .catch(() => undefined);
  const now = await page.$$eval('[data-testid="program-item"]', (items) =>
    items.map((b) => `${b.getAttribute('aria-current') === 'true' ? '*' : ''}${b.querySelector('.g-title')?.textContent ?? ''}${b.getAttribute('data-draft') ? ' [unsaved]' : ''}`),
  );
  expect(now).toEqual(expected);
}
async function andDrawn(action: () => Promise<unknown>): Promise<void> {
  await page.evaluate(() => {
    delete document.documentElement.dataset.ready;
  });
  await action();
  await page.waitForFunction(() => document.documentElement.dataset.ready === 'true', { timeout: EVENT_TIMEOUT, polling: 50 });
}

describe('share links keep what the user built', () => {
  it('a second share link (or an example) keeps the first shared program, edited, as an unsaved draft; reload, Discard with Undo, Save', async () => {
    await gotoReady(page, `${base}index.html?example=simple&frame=0`);
    await page.evaluate(() => localStorage.clear());
    const A = program('0x223344', 'Alpha');
    const A2 = program('0x446622', 'Alpha');
    const B = program('0x553311', 'Beta');
    await gotoReady(page, `${base}index.html?from=a#code=${LZString.compressToEncodedURIComponent(A)}&frame=0`);
    await waitList(['*Alpha [unsaved]']);
    await andDrawn(() => pasteProgram(page, A2));
    expect(await editorText(page)).toBe(A2);

    // Link B: A (with its edit) is still in the list, unsaved, and opens with its edit.
    await gotoReady(page, `${base}index.html?from=b#code=${LZString.compressToEncodedURIComponent(B)}&frame=0`);
    await waitList(['Alpha [unsaved]', '*Beta [unsaved]']);
    expect(await editorText(page)).toBe(B);
    await andDrawn(() => page.click('[data-testid="program-item"][data-draft]:not([aria-current])'));
    await waitList(['*Alpha [unsaved]', 'Beta [unsaved]']);
    expect(await editorText(page)).toBe(A2);

    // A reload keeps both (and what was open).
    await gotoReady(page, page.url());
    await waitList(['*Alpha [unsaved]', 'Beta [unsaved]']);
    expect(await editorText(page)).toBe(A2);
    // A gallery example does not drop them either.
    await andDrawn(() => page.click('[data-testid="gallery-item"][data-slug="scene"]'));
    await gotoReady(page, `${base}index.html`);
    await waitList(['Alpha [unsaved]', 'Beta [unsaved]']);
    expect(new URL(page.url()).searchParams.get('example') ?? (await page.evaluate(() => localStorage.getItem('kinema:last')))).toBe('scene');

    // Opening link B again goes back to its draft instead of adding a copy.
    await gotoReady(page, `${base}index.html?from=b2#code=${LZString.compressToEncodedURIComponent(B)}&frame=0`);
    await waitList(['Alpha [unsaved]', '*Beta [unsaved]']);

    // Discard (with Undo) and Save.
    expect(await page.$eval('[data-testid="program-delete"]', (b) => b.textContent)).toBe('Discard');
    await andDrawn(() => page.click('[data-testid="program-delete"]'));
    await waitList(['*Alpha [unsaved]']);
    expect(await page.$eval('[data-testid="program-deleted"]', (e) => e.textContent)).toContain('Discarded “Beta”');
    await andDrawn(() => page.click('[data-testid="program-undo"]'));
    await waitList(['Alpha [unsaved]', '*Beta [unsaved]']);
    await andDrawn(() => page.click('[data-testid="program-item"][data-draft]:not([aria-current])'));
    await page.click('[data-testid="program-save"]');
    await waitList(['Beta [unsaved]', '*Alpha']);
    await gotoReady(page, page.url());
    await waitList(['Beta [unsaved]', '*Alpha']);
    expect(await editorText(page)).toBe(A2);
    const stored = await page.evaluate(() => JSON.parse(localStorage.getItem('kinema:programs') ?? 'null') as { version: number; programs: { title: string; draft?: boolean }[] });
    expect(stored.version).toBe(1);
    expect(stored.programs.map((p) => [p.title, p.draft === true])).toEqual([
      ['Beta', true],
      ['Alpha', false],
    ]);
    await page.evaluate(() => localStorage.clear());
    expect(errors).toEqual([]);
  });
});
