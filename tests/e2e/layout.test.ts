/**
 * The editor page's layout (playground/src/editor/layout.ts): the panes resize by dragging their
 * handles and with the keyboard, and the sizes survive a reload; the full-size canvas view and
 * Escape; at 1024×768 the canvas and the transport are inside the viewport; at 390×844 the tabs
 * Code / Canvas / Output switch what is shown. The canvas keeps its 640×400 drawing buffer.
 */
import { writeFileSync, mkdirSync } from 'node:fs';
import { join } from 'node:path';
import { afterAll, beforeAll, describe, expect, inject, it } from 'vitest';
import type { Browser, Page } from 'puppeteer';
import { EVENT_TIMEOUT, gotoReady, launchBrowser, openPage, OUTPUT_DIR, boxOf, type Box } from './helpers.js';

const base = inject('playgroundUrl');
let browser: Browser;
let page: Page;
let errors: string[];

beforeAll(async () => {
  browser = await launchBrowser();
  ({ page, errors } = await openPage(browser, 1400, 900));
});
afterAll(async () => {
  await browser?.close();
});

/** Whether `b` lies fully inside a viewport of `w`×`h`. */
function inside(b: Box, w: number, h: number): boolean {
  return b.x >= 0 && b.y >= 0 && b.x + b.width <= w + 0.5 && b.y + b.height <= h + 0.5;
}
async function visible(target: Page, selector: string): Promise<boolean> {
  return target.$eval(selector, (el) => {
    const r = el.getBoundingClientRect();
    return r.width > 0 && r.height > 0 && getComputedStyle(el).visibility !== 'hidden';
  });
}
async function keep(target: Page, name: string): Promise<void> {
  mkdirSync(OUTPUT_DIR, { recursive: true });
  writeFileSync(join(OUTPUT_DIR, `layout-${name}.png`), await target.screenshot({ type: 'png' }));
}
const aria = (target: Page, selector: string): Promise<number> => target.$eval(selector, (el) => Number(el.getAttribute('aria-valuenow')));
describe('layout', () => {
  it('resizes the editor/canvas split by drag and by keyboard, and remembers the sizes', async () => {
    await gotoReady(page, `${base}index.html?example=simple&frame=0`);
    await page.evaluate(() => localStorage.removeItem('kinema:layout'));
    await gotoReady(page, `${base}index.html?example=simple&frame=0`);
    const split = '[data-testid="split-side"]';
    const side0 = (await boxOf(page, '.side')).width;
    const editor0 = (await boxOf(page, '.editor-host')).width;
    const handle = await boxOf(page, split);
    // Drag the handle 200 px to the right: the side column shrinks by 200, the editor grows.
    await page.mouse.move(handle.x + handle.width / 2, handle.y + 100);
    await page.mouse.down();
    await page.mouse.move(handle.x + handle.width / 2 + 100, handle.y + 100, { steps: 4 });
    await page.mouse.move(handle.x + handle.width / 2 + 200, handle.y + 100, { steps: 4 });
    await page.mouse.up();
    await page.waitForFunction((w: number) => Math.abs((document.querySelector('.side') as HTMLElement).getBoundingClientRect().width - (w - 200)) < 2, { timeout: EVENT_TIMEOUT, polling: 50 }, side0);
    expect((await boxOf(page, '.editor-host')).width).toBeCloseTo(editor0 + 200, -1);
    expect(await aria(page, split)).toBe(Math.round(side0 - 200));
    // The canvas followed its pane: narrower, same aspect, drawing buffer unchanged.
    const canvas = await boxOf(page, '.runner-box');
    expect(canvas.width).toBeLessThan(640);
    expect(canvas.width / canvas.height).toBeCloseTo(1.6, 1);
    // The iframe (and the canvas in it) stays 640×400 CSS pixels: only its scale changes.
    expect(await page.$eval('[data-testid="runner"]', (el) => [(el as HTMLElement).offsetWidth, (el as HTMLElement).offsetHeight])).toEqual([640, 400]);
    const iframe = await boxOf(page, '[data-testid="runner"]');
    expect(iframe.width).toBeCloseTo(canvas.width, 0);

    // Keyboard: focus the handle, ← grows the side by 16, Shift+← by 64; frames are not stepped.
    const frameBefore = await page.$eval('[data-testid="frame-readout"]', (el) => el.textContent);
    await page.focus(split);
    await page.keyboard.press('ArrowLeft');
    await page.waitForFunction((s: string, w: number) => Number(document.querySelector(s)?.getAttribute('aria-valuenow')) === w, { timeout: EVENT_TIMEOUT, polling: 50 }, split, Math.round(side0 - 184));
    await page.keyboard.down('Shift');
    await page.keyboard.press('ArrowLeft');
    await page.keyboard.up('Shift');
    await page.waitForFunction((s: string, w: number) => Number(document.querySelector(s)?.getAttribute('aria-valuenow')) === w, { timeout: EVENT_TIMEOUT, polling: 50 }, split, Math.round(side0 - 120));
    expect(await page.$eval('[data-testid="frame-readout"]', (el) => el.textContent)).toBe(frameBefore);

    // The canvas/output split by keyboard: ↑ makes the canvas lower.
    const canvasSplit = '[data-testid="split-canvas"]';
    const h0 = (await boxOf(page, '.runner-box')).height;
    await page.focus(canvasSplit);
    await page.keyboard.down('Shift');
    await page.keyboard.press('ArrowUp');
    await page.keyboard.up('Shift');
    await page.waitForFunction((h: number) => (document.querySelector('.runner-box') as HTMLElement).getBoundingClientRect().height <= h - 60, { timeout: EVENT_TIMEOUT, polling: 50 }, h0);
    const sizes = await page.evaluate(() => JSON.parse(localStorage.getItem('kinema:layout') ?? 'null') as { version: number; side: number; canvas: number });
    expect(sizes.version).toBe(1);
    expect(sizes.side).toBe(Math.round(side0 - 120));

    // A reload keeps them.
    await gotoReady(page, `${base}index.html?example=simple&frame=0`);
    expect(await aria(page, split)).toBe(Math.round(side0 - 120));
    expect(Math.abs((await boxOf(page, '.runner-box')).height - sizes.canvas)).toBeLessThanOrEqual(1);
    expect(Math.abs((await boxOf(page, '.side')).width - (side0 - 120))).toBeLessThan(2);
    // Gallery handle by drag.
    const g0 = (await boxOf(page, '.gallery')).width;
    const gh = await boxOf(page, '[data-testid="split-gallery"]');
    await page.mouse.move(gh.x + 3, gh.y + 200);
    await page.mouse.down();
    await page.mouse.move(gh.x + 3 + 60, gh.y + 200, { steps: 4 });
    await page.mouse.up();
    await page.waitForFunction((w: number) => Math.abs((document.querySelector('.gallery') as HTMLElement).getBoundingClientRect().width - (w + 60)) < 2, { timeout: EVENT_TIMEOUT, polling: 50 }, g0);
    await keep(page, 'resized');
    await page.evaluate(() => localStorage.removeItem('kinema:layout'));
    expect(errors).toEqual([]);
  });

  it('shows the canvas full size, and Escape leaves', async () => {
    await gotoReady(page, `${base}index.html?example=scene&frame=0`);
    const small = await boxOf(page, '.runner-box');
    await page.click('[data-testid="fullsize"]');
    await page.waitForFunction(() => document.querySelector('[data-testid="fullsize"]')?.getAttribute('aria-pressed') === 'true', { timeout: EVENT_TIMEOUT });
    const big = await boxOf(page, '.runner-box');
    const vp = page.viewport() ?? { width: 1400, height: 900 };
    expect(big.width).toBeGreaterThan(small.width);
    expect(inside(big, vp.width, vp.height)).toBe(true);
    expect(inside(await boxOf(page, '.transport'), vp.width, vp.height)).toBe(true);
    // It fills the window in one direction (aspect kept), less the transport and timeline strip under it.
    const strip = (await boxOf(page, '.transport')).height + (await boxOf(page, '[data-testid="timeline"]')).height;
    expect(Math.max(big.width / vp.width, (big.height + strip) / vp.height)).toBeGreaterThan(0.85);
    // The editor is covered: the element at the canvas centre is the runner.
    expect(await page.evaluate((x: number, y: number) => document.elementFromPoint(x, y)?.getAttribute('data-testid'), big.x + big.width / 2, big.y + big.height / 2)).toBe('runner');
    await keep(page, 'full');
    await page.keyboard.press('Escape');
    await page.waitForFunction(() => document.querySelector('[data-testid="fullsize"]')?.getAttribute('aria-pressed') === 'false', { timeout: EVENT_TIMEOUT });
    expect((await boxOf(page, '.runner-box')).width).toBeCloseTo(small.width, 0);
    expect(errors).toEqual([]);
  });

  it('at 1024×768 the canvas and the transport are fully visible', async () => {
    const narrow = await browser.newPage();
    try {
      await narrow.setViewport({ width: 1024, height: 768, deviceScaleFactor: 1 });
      await gotoReady(narrow, `${base}index.html?example=scene&frame=0`);
      for (const selector of ['.runner-box', '[data-testid="runner"]', '.transport', '[data-testid="play"]', '[data-testid="scrubber"]', '[data-testid="speed"]', '[data-testid="loop"]', '[data-testid="fullsize"]', '[data-testid="run"]', '[data-testid="help"]']) {
        const b = await boxOf(narrow, selector);
        expect(inside(b, 1024, 768), `${selector} at ${JSON.stringify(b)}`).toBe(true);
      }
      // The iframe's visible area is the whole canvas (scaled, not cut).
      const frame = await boxOf(narrow, '[data-testid="runner"]');
      const outer = await boxOf(narrow, '.runner-box');
      expect(Math.abs(frame.width - outer.width)).toBeLessThanOrEqual(0.5);
      expect(Math.abs(frame.height - outer.height)).toBeLessThanOrEqual(0.5);
      // Nothing scrolls sideways.
      expect(await narrow.evaluate(() => document.documentElement.scrollWidth)).toBeLessThanOrEqual(1024);
      await keep(narrow, '1024');
    } finally {
      await narrow.close();
    }
  });

  it('at 390×844 tabs switch between code, canvas and output', async () => {
    const phone = await browser.newPage();
    const phoneErrors: string[] = [];
    phone.on('pageerror', (e) => phoneErrors.push(String(e)));
    try {
      await phone.setViewport({ width: 390, height: 844, deviceScaleFactor: 1, isMobile: true, hasTouch: true });
      // A phone opens on the canvas (the runner draws only while it is shown).
      await gotoReady(phone, `${base}index.html?example=simple&frame=0`);
      expect(await visible(phone, '[data-testid="tab-code"]')).toBe(true);
      expect(await phone.$eval('[data-testid="tab-canvas"]', (el) => el.getAttribute('aria-selected'))).toBe('true');
      await phone.waitForFunction(() => (document.querySelector('.runner-box') as HTMLElement).getBoundingClientRect().width > 300, { timeout: EVENT_TIMEOUT, polling: 50 });
      for (const selector of ['.runner-box', '[data-testid="play"]', '[data-testid="scrubber"]']) {
        expect(inside(await boxOf(phone, selector), 390, 844), selector).toBe(true);
      }
      expect(await visible(phone, '[data-testid="editor"]')).toBe(false);
      expect(await visible(phone, '[data-testid="output"]')).toBe(false);
      expect(await phone.evaluate(() => document.documentElement.scrollWidth)).toBeLessThanOrEqual(390);
      await keep(phone, 'phone-canvas');

      await phone.tap('[data-testid="tab-code"]');
      await phone.waitForFunction(() => document.querySelector('[data-testid="tab-code"]')?.getAttribute('aria-selected') === 'true', { timeout: EVENT_TIMEOUT });
      expect(await visible(phone, '[data-testid="editor"]')).toBe(true);
      expect(await visible(phone, '[data-testid="gallery"]')).toBe(true);
      expect(await visible(phone, '.runner-box')).toBe(false);
      expect(inside(await boxOf(phone, '[data-testid="editor"]'), 390, 844)).toBe(true);
      await keep(phone, 'phone-code');

      await phone.tap('[data-testid="tab-output"]');
      await phone.waitForFunction(() => document.querySelector('[data-testid="tab-output"]')?.getAttribute('aria-selected') === 'true', { timeout: EVENT_TIMEOUT });
      expect(await visible(phone, '[data-testid="output"]')).toBe(true);
      expect(await visible(phone, '.runner-box')).toBe(false);
      // Simple prints its squares: they are in the Output tab.
      expect(await phone.$eval('[data-testid="output"]', (el) => el.textContent ?? '')).toContain('100');
      await keep(phone, 'phone-output');

      // Arrow keys move between the tabs.
      await phone.focus('[data-testid="tab-output"]');
      await phone.keyboard.press('ArrowRight');
      await phone.waitForFunction(() => document.querySelector('[data-testid="tab-code"]')?.getAttribute('aria-selected') === 'true', { timeout: EVENT_TIMEOUT });
      expect(await visible(phone, '[data-testid="editor"]')).toBe(true);
      expect(phoneErrors).toEqual([]);
    } finally {
      await phone.close();
    }
  });
});
