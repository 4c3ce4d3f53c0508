/**
 * The timeline panel (playground/src/editor/timeline.ts) on a known program: its blocks (count,
 * kinds, labels, widths proportional to lengths), the playhead following play and seek, click and
 * drag seeking to the frame under the pointer, block → code selection and code → block
 * highlighting, and the window of an infinite run shared with the scrubber.
 */
import { afterAll, beforeAll, describe, expect, inject, it } from 'vitest';
import type { Browser, Frame, Page } from 'puppeteer';
import { EVENT_TIMEOUT, canvasPixels, compareImages, gotoReady, launchBrowser, openPage } from './helpers.js';
import { pasteProgram } from './editor-helpers.js';

const base = inject('playgroundUrl');
let browser: Browser;
let page: Page;
let errors: string[];

beforeAll(async () => {
  browser = await launchBrowser();
  ({ page, errors } = await openPage(browser, 1400, 1100));
  await gotoReady(page, `${base}index.html?example=simple&frame=0`);
});
afterAll(async () => {
  await browser?.close();
});

/** 61 frames: rock(go) on the 21 even base values (11 + 10), repeat(back, 2) on the 20 odd ones (2 × 20). */
const PROGRAM = `import { baseWith, linear, map, numberInterp, repeat, rock, run, seq, withTime } from '@kinema/core';
import type { Stage } from '@kinema/webgl';
import * as THREE from 'three';

const go = linear(numberInterp, -1.5, 1.5);
const back = linear(numberInterp, 1.5, 0);
const motion = seq(rock(go), repeat(back, 2));

export default function (stage: Stage) {
  const scene = new THREE.Scene();
  const camera = new THREE.OrthographicCamera(-2, 2, 1.25, -1.25, 0.1, 10);
  camera.position.z = 5;
  const box = new THREE.Mesh(new THREE.PlaneGeometry(1, 1), new THREE.MeshBasicMaterial({ color: 0xffcc00 }));
  scene.add(box);
  stage.show(scene, camera);
  return run(withTime(map(motion, (x) => () => { box.position.x = x; }), stage.time), baseWith(40));
}`;

const LOOPING = `import { baseWith, linear, loop, map, numberInterp, run, withTime } from '@kinema/core';
import type { Stage } from '@kinema/webgl';
import * as THREE from 'three';

export default function (stage: Stage) {
  const scene = new THREE.Scene();
  const camera = new THREE.OrthographicCamera(-2, 2, 1.25, -1.25, 0.1, 10);
  stage.show(scene, camera);
  plot('v', linear(numberInterp, 0, 1));
  stage.plot('palette', linear(numberInterp, 0, 1), baseWith(7));
  return run(withTime(map(loop(linear(numberInterp, 0, 1)), (v) => () => { scene.userData.v = v; }), stage.time), baseWith(9));
}`;

interface KinemaWindow {
  readonly __kinema: { state(): { frame: number; playing: boolean } };
}

async function clearFlags(target: Page): Promise<void> {
  await target.evaluate(() => {
    delete document.documentElement.dataset.ready;
  });
}

async function waitReadyAgain(target: Page): Promise<void> {
  await target.waitForFunction(() => document.documentElement.dataset.ready === 'true', { timeout: EVENT_TIMEOUT, polling: 50 });
}

/** Replaces the document as a paste does, then waits for the program to draw and its timeline to arrive. */
async function load(target: Page, source: string, blocks: number): Promise<void> {
  await clearFlags(target);
  await pasteProgram(target, source);
  await waitReadyAgain(target);
  await target.waitForFunction((n: number) => document.querySelector('[data-testid="timeline"]')?.getAttribute('data-blocks') === String(n), { timeout: EVENT_TIMEOUT, polling: 50 }, blocks);
}

function playerFrame(target: Page): Promise<number> {
  return target.evaluate(() => (window as unknown as KinemaWindow).__kinema.state().frame);
}

async function waitFrame(target: Page, frame: number): Promise<void> {
  await target.waitForFunction(
    (f: number) =>
      (window as unknown as KinemaWindow).__kinema.state().frame === f &&
      document.querySelector('[data-testid="timeline-playhead"]')?.getAttribute('data-frame') === String(f),
    { timeout: EVENT_TIMEOUT, polling: 50 },
    frame,
  );
}

interface BlockInfo {
  kind: string;
  label: string;
  start: number;
  end: string;
  width: number;
  left: number;
  index: number;
}

function blocks(target: Page): Promise<BlockInfo[]> {
  return target.$$eval('[data-testid="timeline-block"]', (els) =>
    els.map((e) => {
      const r = e.getBoundingClientRect();
      const d = (e as HTMLElement).dataset;
      return { kind: d.kind ?? '', label: e.textContent ?? '', start: Number(d.start), end: d.end ?? '', width: r.width, left: r.left, index: Number(d.index) };
    }),
  );
}

/** The client x of the middle of frame `f` of the tracks (of `n` frames shown). */
async function frameX(target: Page, f: number, n: number): Promise<{ x: number; y: number }> {
  const r = await target.$eval('[data-testid="timeline-tracks"]', (e) => {
    const b = e.getBoundingClientRect();
    return { left: b.left, width: b.width, top: b.top };
  });
  return { x: r.left + ((f + 0.5) / n) * r.width, y: r.top + 4 };
}

describe('timeline panel', () => {
  it('draws the tracks and blocks of the sequence, widths proportional to lengths', async () => {
    await load(page, PROGRAM, 9);
    const bs = await blocks(page);
    expect(bs.map((b) => b.kind)).toEqual(['withTime', 'map', 'seq', 'rock', 'linear', 'reverse', 'linear', 'repeat', 'linear']);
    expect(bs.map((b) => [b.start, b.end])).toEqual([
      [0, '61'], [0, '61'], [0, '61'], [0, '21'], [0, '11'], [11, '21'], [11, '21'], [21, '61'], [21, '41'],
    ]);
    expect(bs[7]?.label).toBe('repeat(count: 2)');
    expect(bs[4]?.label).toBe('linear(from: -1.5, to: 1.5)');
    const whole = bs[0]?.width as number;
    for (const b of bs) {
      const frames = Number(b.end) - b.start;
      expect(Math.abs(b.width - (frames / 61) * whole), `${b.kind} width`).toBeLessThan(1.5);
    }
    // The second pass of the repeat is drawn as a ghost of the first.
    const ghosts = await page.$$eval('.timeline-block.ghost', (els) => els.map((e) => (e as HTMLElement).dataset.start));
    expect(ghosts).toEqual(['41']);
    expect(errors).toEqual([]);
  });

  it('seeks to the frame under a click and a drag, and the playhead follows', async () => {
    await load(page, PROGRAM, 9);
    const at30 = await frameX(page, 30, 61);
    await page.mouse.click(at30.x, at30.y);
    await waitFrame(page, 30);
    const at10 = await frameX(page, 10, 61);
    const at50 = await frameX(page, 50, 61);
    await page.mouse.move(at10.x, at10.y);
    await page.mouse.down();
    await waitFrame(page, 10);
    await page.mouse.move(at50.x, at50.y, { steps: 8 });
    await page.mouse.up();
    await waitFrame(page, 50);
    // The playhead sits over frame 50.
    const head = await page.$eval('[data-testid="timeline-playhead"]', (e) => e.getBoundingClientRect().left);
    expect(Math.abs(head - at50.x)).toBeLessThan(3);
  });

  it('moves the playhead while playing', async () => {
    await load(page, PROGRAM, 9);
    const at0 = await frameX(page, 0, 61);
    await page.mouse.click(at0.x, at0.y);
    await waitFrame(page, 0);
    await page.click('[data-testid="play"]');
    await page.waitForFunction(() => Number(document.querySelector('[data-testid="timeline-playhead"]')?.getAttribute('data-frame')) > 3, { timeout: EVENT_TIMEOUT, polling: 50 });
    await page.click('[data-testid="play"]');
    await page.waitForFunction(() => !(window as unknown as KinemaWindow).__kinema.state().playing, { timeout: EVENT_TIMEOUT, polling: 50 });
    const f = await playerFrame(page);
    await waitFrame(page, f);
  });

  it('clicking a block selects the code that built it; the cursor in code highlights its blocks', async () => {
    await load(page, PROGRAM, 9);
    const repeatBlock = (await blocks(page)).find((b) => b.kind === 'repeat') as BlockInfo;
    await page.mouse.click(repeatBlock.left + 5, (await page.$eval('[data-testid="timeline-block"][data-kind="repeat"]', (e) => e.getBoundingClientRect().top)) + 5);
    await page.waitForFunction(() => document.querySelector('[data-testid="editor"] .cm-kinema-block')?.textContent === 'repeat(back, 2)', { timeout: EVENT_TIMEOUT, polling: 50 });
    const selected = await page.evaluate(() => window.getSelection()?.toString() ?? '');
    expect(selected).toBe('repeat(back, 2)');

    // The cursor inside `rock(go)` highlights the rock block (the innermost call around it).
    const where = await page.$$eval('[data-testid="editor"] .cm-line', (lines) => {
      const line = lines.find((l) => (l.textContent ?? '').startsWith('const motion')) as HTMLElement;
      const walker = document.createTreeWalker(line, NodeFilter.SHOW_TEXT);
      let offset = (line.textContent ?? '').indexOf('rock(go)') + 2;
      for (let n = walker.nextNode(); n; n = walker.nextNode()) {
        const len = (n.textContent ?? '').length;
        if (offset < len) {
          const range = document.createRange();
          range.setStart(n, offset);
          range.setEnd(n, offset + 1);
          const r = range.getBoundingClientRect();
          return { x: r.left + r.width / 2, y: r.top + r.height / 2 };
        }
        offset -= len;
      }
      return null;
    });
    expect(where).not.toBeNull();
    await page.mouse.click(where!.x, where!.y);
    await page.waitForFunction(
      () => Array.from(document.querySelectorAll('[data-testid="timeline-block"].current')).map((e) => (e as HTMLElement).dataset.kind).join(',') === 'rock',
      { timeout: EVENT_TIMEOUT, polling: 50 },
    );
    expect(errors).toEqual([]);
  });

  it('an infinite run is shown over a window that the scrubber shares', async () => {
    await load(page, LOOPING, 4);
    const bs = await blocks(page);
    expect(bs.map((b) => [b.kind, b.end])).toEqual([['withTime', 'Infinity'], ['map', 'Infinity'], ['loop', 'Infinity'], ['linear', '10']]);
    // The window: 100 frames.
    await page.$eval('[data-testid="timeline-window"]', (e) => {
      const input = e as HTMLInputElement;
      input.value = '100';
      input.dispatchEvent(new Event('change', { bubbles: true }));
    });
    await page.waitForFunction(() => document.querySelector('[data-testid="timeline"]')?.getAttribute('data-shown') === '100', { timeout: EVENT_TIMEOUT, polling: 50 });
    expect(await page.$eval('[data-testid="scrubber"]', (e) => (e as HTMLInputElement).max)).toBe('99');
    // Ghosts of the loop's passes: 10 frames each, so passes at 10, 20, …, 90.
    const ghosts = await page.$$eval('.timeline-block.ghost', (els) => els.map((e) => Number((e as HTMLElement).dataset.start)));
    expect(ghosts).toEqual([10, 20, 30, 40, 50, 60, 70, 80, 90]);
    const at95 = await frameX(page, 95, 100);
    await page.mouse.click(at95.x, at95.y);
    await waitFrame(page, 95);
    expect(await page.$eval('[data-testid="scrubber"]', (e) => (e as HTMLInputElement).value)).toBe('95');
    expect(await page.$eval('[data-testid="frame-readout"]', (e) => e.textContent)).toBe('95');
    // Ten frames on: frame 105 is frame 5 of the window's second pass, on the scrubber and the readout.
    await page.keyboard.down('Shift');
    await page.keyboard.press('ArrowRight');
    await page.keyboard.up('Shift');
    await page.waitForFunction(() => (window as unknown as KinemaWindow).__kinema.state().frame === 105, { timeout: EVENT_TIMEOUT, polling: 50 });
    await page.waitForFunction(() => document.querySelector('[data-testid="frame-readout"]')?.textContent === '5', { timeout: EVENT_TIMEOUT, polling: 50 });
    expect(await page.$eval('[data-testid="scrubber"]', (e) => (e as HTMLInputElement).value)).toBe('5');
    expect(await page.$eval('[data-testid="timeline-playhead"]', (e) => (e as HTMLElement).dataset.frame)).toBe('5');
    expect(errors).toEqual([]);
  });

  it('a palette plot (a base of its own) has no moving playhead; a plot over the run has one', async () => {
    await load(page, LOOPING, 4);
    await page.waitForFunction(() => document.querySelectorAll('[data-testid="plot"]').length === 2, { timeout: EVENT_TIMEOUT, polling: 50 });
    const kinds = await page.$$eval('[data-testid="plot"]', (els) => els.map((e) => [(e as HTMLElement).dataset.name, (e as HTMLElement).dataset.playhead]));
    expect(kinds).toEqual([['v', 'moving'], ['palette', 'none']]);
    const plotPixels = (name: string): Promise<string> =>
      page.$eval(`[data-testid="plot"][data-name="${name}"] canvas`, (c) => (c as HTMLCanvasElement).toDataURL());
    // Frames shown: the window of this infinite run (as the previous test may have set it).
    const shown = Number(await page.$eval('[data-testid="timeline"]', (e) => (e as HTMLElement).dataset.shown));
    const at2 = await frameX(page, 2, shown);
    await page.mouse.click(at2.x, at2.y);
    await waitFrame(page, 2);
    const [v2, p2] = [await plotPixels('v'), await plotPixels('palette')];
    const at7 = await frameX(page, 7, shown);
    await page.mouse.click(at7.x, at7.y);
    await waitFrame(page, 7);
    await page.waitForFunction(
      (before: string) => (document.querySelector('[data-testid="plot"][data-name="v"] canvas') as HTMLCanvasElement).toDataURL() !== before,
      { timeout: EVENT_TIMEOUT, polling: 'raf' },
      v2,
    );
    expect(await plotPixels('palette'), 'no playhead moved on the palette').toBe(p2);
  });
});

/** The runner iframe's frame. */
async function runner(target: Page): Promise<Frame> {
  const handle = await target.waitForSelector('[data-testid="runner"]', { timeout: EVENT_TIMEOUT });
  const frame = await handle?.contentFrame();
  if (!frame) throw new Error('runner: the iframe has no frame');
  return frame;
}

/** Toggles `box` (trail or onion) and waits until the runner drew the overlays it asked for. */
async function toggle(target: Page, box: 'trail' | 'onion', expected: string): Promise<void> {
  await target.click(`[data-testid="${box}"]`);
  const r = await runner(target);
  await r.waitForFunction((want: string) => document.documentElement.dataset.overlay === want, { timeout: EVENT_TIMEOUT, polling: 50 }, expected);
}

describe('motion trail and onion skin', () => {
  it('draw the moved box\'s path and ghosts, and restore the frame exactly when switched off', async () => {
    await load(page, PROGRAM, 9);
    const at30 = await frameX(page, 30, 61);
    await page.mouse.click(at30.x, at30.y);
    await waitFrame(page, 30);
    const plain = await canvasPixels(await runner(page));

    await toggle(page, 'trail', 'trail:1'); // one moved object: the box
    const withTrail = await canvasPixels(await runner(page));
    expect(compareImages(plain, withTrail).differing, 'the trail is drawn').toBeGreaterThan(200);
    expect(await playerFrame(page), 'sampling the cycle restored the frame').toBe(30);

    await toggle(page, 'onion', 'trail+onion:1');
    const withBoth = await canvasPixels(await runner(page));
    expect(compareImages(withTrail, withBoth).differing, 'the ghosts are drawn').toBeGreaterThan(200);

    await toggle(page, 'trail', '+onion:1');
    await toggle(page, 'onion', ':0');
    expect(compareImages(plain, await canvasPixels(await runner(page))).differing, 'the frame is as before').toBe(0);
    expect(await playerFrame(page)).toBe(30);
    expect(errors).toEqual([]);
  });
});
