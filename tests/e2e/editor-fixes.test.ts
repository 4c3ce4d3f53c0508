/**
 * Regression tests of the editor page's keyboard and status bugs: Ctrl+Enter in the editor runs
 * the program once (not twice); a runner error without a line is shown in the error panel with no
 * line marker (it used to be marked on line 1); the arrow and Home/End keys step frames after a
 * click on the loop box or the speed menu; the header says "paused" while the player is paused.
 */
import { afterAll, beforeAll, describe, expect, inject, it } from 'vitest';
import type { Browser, Page } from 'puppeteer';
import { EVENT_TIMEOUT, gotoReady, launchBrowser, openPage } from './helpers.js';
import { clearFlags, cursorToEnd, pasteProgram, waitReadyAgain, withControl } from './editor-helpers.js';

const base = inject('playgroundUrl');
let browser: Browser;
let page: Page;

beforeAll(async () => {
  browser = await launchBrowser();
  ({ page } = await openPage(browser, 1400, 1000));
});
afterAll(async () => {
  await browser?.close();
});

const loads = (target: Page): Promise<number> => target.evaluate(() => Number(document.documentElement.dataset.loads ?? '0'));
const status = (target: Page): Promise<string> => target.$eval('[data-testid="status"]', (e) => e.textContent ?? '');

async function waitReadout(target: Page, want: string): Promise<void> {
  await target.waitForFunction((w: string) => document.querySelector('[data-testid="frame-readout"]')?.textContent === w, { timeout: EVENT_TIMEOUT, polling: 50 }, want);
}

describe('editor page fixes', () => {
  it('runs the program once on Ctrl+Enter in the editor', async () => {
    await page.evaluateOnNewDocument(() => localStorage.setItem('kinema:autorun', 'false'));
    await gotoReady(page, `${base}index.html?example=simple&frame=0`);
    expect(await page.$eval('[data-testid="autorun"]', (e) => (e as HTMLInputElement).checked)).toBe(false);
    await cursorToEnd(page);
    const before = await loads(page);
    await clearFlags(page);
    // Both runs (the editor's keymap and the page's listener) would happen in this one key event.
    await withControl(page, 'Enter');
    await waitReadyAgain(page);
    expect(await loads(page)).toBe(before + 1);
    // Outside the editor Ctrl+Enter runs too, once.
    await page.click('[data-testid="frame-readout"]');
    await clearFlags(page);
    await withControl(page, 'Enter');
    await waitReadyAgain(page);
    expect(await loads(page)).toBe(before + 2);
  });

  it('shows an error without a line in the error panel, with no line marker', async () => {
    await clearFlags(page);
    await pasteProgram(page, "import type { Stage } from '@kinema/webgl';\n\nexport default function (stage: Stage) {\n  throw 42;\n}\n");
    await page.click('[data-testid="run"]');
    await page.waitForFunction(() => document.documentElement.dataset.lastLoad === 'error', { timeout: EVENT_TIMEOUT, polling: 50 });
    const panel = await page.$eval('[data-testid="error-panel"]', (e) => (e as HTMLElement).innerText);
    expect(panel).toContain('42');
    expect(panel).not.toMatch(/^line \d/);
    // The runtime linter ran for this error and marked no line.
    await page.waitForFunction(() => (document.documentElement.dataset.errorMarker ?? '') !== '', { timeout: EVENT_TIMEOUT, polling: 50 });
    expect(await page.evaluate(() => document.documentElement.dataset.errorMarker)).toBe('none');
    await page.evaluate(() => new Promise((ok) => requestAnimationFrame(() => requestAnimationFrame(ok))));
    expect(await page.$$eval('[data-testid="editor"] .cm-lintRange-error', (els) => els.length)).toBe(0);

    // An error with a line is still marked at it (line 4: the throw).
    await clearFlags(page);
    await pasteProgram(page, "import type { Stage } from '@kinema/webgl';\n\nexport default function (stage: Stage) {\n  throw new Error('boom');\n}\n");
    await page.click('[data-testid="run"]');
    await page.waitForFunction(() => document.documentElement.dataset.lastLoad === 'error', { timeout: EVENT_TIMEOUT, polling: 50 });
    await page.waitForFunction(() => (document.documentElement.dataset.errorMarker ?? '') !== '', { timeout: EVENT_TIMEOUT, polling: 50 });
    expect(await page.evaluate(() => document.documentElement.dataset.errorMarker)).toBe('4');
  });

  it('steps frames with the arrow and Home/End keys after a click on the loop box or the speed menu', async () => {
    await gotoReady(page, `${base}index.html?example=scene&frame=0`);
    await waitReadout(page, '0');
    await page.click('[data-testid="loop"]');
    await page.click('[data-testid="loop"]');
    expect(await page.$eval('[data-testid="loop"]', (e) => (e as HTMLInputElement).checked)).toBe(true);
    await page.keyboard.press('ArrowRight');
    await waitReadout(page, '1');
    await page.keyboard.press('ArrowLeft');
    await waitReadout(page, '0');

    // The speed menu keeps the focus after it was used.
    await page.focus('[data-testid="speed"]');
    await page.keyboard.press('ArrowRight');
    await waitReadout(page, '1');
    await page.keyboard.press('End');
    const last = await page.$eval('[data-testid="scrubber"]', (e) => (e as HTMLInputElement).max);
    await waitReadout(page, last);
    await page.keyboard.press('Home');
    await waitReadout(page, '0');
    expect(await page.$eval('[data-testid="speed"]', (e) => (e as HTMLSelectElement).value)).toBe('1');

  });

  it('says paused in the header while the player is paused', async () => {
    await gotoReady(page, `${base}index.html?example=scene&frame=0`);
    await page.waitForFunction(() => document.querySelector('[data-testid="status"]')?.textContent === '✓ paused', { timeout: EVENT_TIMEOUT, polling: 50 }).catch(async () => {
      throw new Error(`status is "${await status(page)}" while paused`);
    });
    await page.click('[data-testid="play"]');
    await page.waitForFunction(() => document.querySelector('[data-testid="status"]')?.textContent === '✓ running', { timeout: EVENT_TIMEOUT, polling: 50 });
    await page.click('[data-testid="play"]');
    await page.waitForFunction(() => document.querySelector('[data-testid="status"]')?.textContent === '✓ paused', { timeout: EVENT_TIMEOUT, polling: 50 });
  });
});
