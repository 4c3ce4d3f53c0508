/**
 * Programs of the user's own on the editor page (playground/src/editor/programs.ts): New,
 * Rename, Duplicate and Delete (with Undo) persist across a reload; an edited gallery example is
 * marked and Reset brings its original back; a new program never overwrites an example's edit;
 * a share link opens as an unsaved program of its own with its title (kept as a draft until
 * saved or discarded), and Save keeps it as a new program without touching the saved one it came
 * from.
 */
import LZString from 'lz-string';
import { afterAll, beforeAll, describe, expect, inject, it } from 'vitest';
import type { Browser, Page } from 'puppeteer';
import { EVENT_TIMEOUT, gotoReady, launchBrowser, openPage } from './helpers.js';
import { colourProgram as program, pasteProgram } from './editor-helpers.js';

const base = inject('playgroundUrl');
let browser: Browser;
let page: Page;
let errors: string[];

beforeAll(async () => {
  browser = await launchBrowser();
  ({ page, errors } = await openPage(browser, 1400, 1000));
  // A clean origin: no programs, no edits.
  await gotoReady(page, `${base}index.html?example=simple&frame=0`);
  await page.evaluate(() => localStorage.clear());
  await gotoReady(page, `${base}index.html?example=simple&frame=0`);
});
afterAll(async () => {
  await browser?.close();
});

const A = program('0x223344');
const B = program('0x553311');
const C = program('0x115533');

async function clearReady(target: Page): Promise<void> {
  await target.evaluate(() => {
    delete document.documentElement.dataset.ready;
  });
}
async function waitReady(target: Page): Promise<void> {
  await target.waitForFunction(() => document.documentElement.dataset.ready === 'true', { timeout: EVENT_TIMEOUT, polling: 50 });
}
/** Runs `action` and waits until the program it starts has drawn. */
async function andDrawn(target: Page, action: () => Promise<unknown>): Promise<void> {
  await clearReady(target);
  await action();
  await waitReady(target);
}

function editorText(target: Page): Promise<string> {
  return target.$$eval('[data-testid="editor"] .cm-line', (lines) => lines.map((line) => line.textContent ?? '').join('\n'));
}
/** The programs list: titles in order, the open one starred, unsaved ones marked. */
function programList(target: Page): Promise<string[]> {
  return target.$$eval('[data-testid="program-item"]', (items) =>
    items.map((b) => `${b.getAttribute('aria-current') === 'true' ? '*' : ''}${b.querySelector('.g-title')?.textContent ?? ''}${b.getAttribute('data-draft') ? ' [unsaved]' : ''}`),
  );
}
async function waitList(target: Page, expected: string[]): Promise<void> {
  await target.waitForFunction(
    (want: string[]) =>
      JSON.stringify(
        Array.from(document.querySelectorAll('[data-testid="program-item"]')).map(
          (b) => `${b.getAttribute('aria-current') === 'true' ? '*' : ''}${b.querySelector('.g-title')?.textContent ?? ''}${b.getAttribute('data-draft') ? ' [unsaved]' : ''}`,
        ),
      ) === JSON.stringify(want),
    { timeout: EVENT_TIMEOUT, polling: 50 },
    expected,
  );
  expect(await programList(target)).toEqual(expected);
}
/** The stored source of the program titled `title` (from the versioned index). */
function storedSource(target: Page, title: string): Promise<string | null> {
  return target.evaluate((t: string) => {
    const index = JSON.parse(localStorage.getItem('kinema:programs') ?? '{"programs":[]}') as { version: number; programs: { id: string; title: string }[] };
    const p = index.programs.find((q) => q.title === t);
    return p ? localStorage.getItem(`kinema:program:${p.id}`) : null;
  }, title);
}
async function rename(target: Page, title: string): Promise<void> {
  const input = await target.waitForSelector('[data-testid="program-title-input"]', { timeout: EVENT_TIMEOUT });
  await target.waitForFunction(() => document.activeElement?.getAttribute('data-testid') === 'program-title-input', { timeout: EVENT_TIMEOUT });
  await input?.evaluate((el) => (el as HTMLInputElement).select());
  await target.keyboard.type(title);
  await target.keyboard.press('Enter');
  await target.waitForSelector('[data-testid="program-title-input"]', { hidden: true, timeout: EVENT_TIMEOUT });
}
async function reload(target: Page): Promise<void> {
  await gotoReady(target, target.url());
}

describe('programs of your own', () => {
  it('New, Rename, Duplicate and Delete (with Undo) persist across reloads', async () => {
    expect(await programList(page)).toEqual([]);
    await andDrawn(page, () => page.click('[data-testid="program-new"]'));
    await rename(page, 'Orbit');
    await waitList(page, ['*Orbit']);
    expect(new URL(page.url()).searchParams.get('program')).toMatch(/^p[a-z0-9]+$/);
    expect(await editorText(page)).toContain('export default function program');
    await andDrawn(page, () => pasteProgram(page, A));
    expect(await storedSource(page, 'Orbit')).toBe(A);

    await reload(page);
    await waitList(page, ['*Orbit']);
    expect(await editorText(page)).toBe(A);
    expect(await page.title()).toBe('Orbit · Kinema playground');

    await andDrawn(page, () => page.click('[data-testid="program-duplicate"]'));
    await waitList(page, ['Orbit', '*Orbit (copy)']);
    expect(await editorText(page)).toBe(A);
    await page.click('[data-testid="program-rename"]');
    await rename(page, 'Comet');
    await waitList(page, ['Orbit', '*Comet']);
    await andDrawn(page, () => pasteProgram(page, B));
    // Renaming to a title that is taken gives a unique one.
    await page.click('[data-testid="program-rename"]');
    await rename(page, 'orbit');
    await waitList(page, ['Orbit', '*orbit (2)']);
    await page.click('[data-testid="program-rename"]');
    await rename(page, 'Comet');

    await reload(page);
    await waitList(page, ['Orbit', '*Comet']);
    expect(await editorText(page)).toBe(B);
    expect(await storedSource(page, 'Orbit')).toBe(A);

    // Delete, then Undo: back at its place, with its text.
    await andDrawn(page, () => page.click('[data-testid="program-delete"]'));
    await waitList(page, ['*Orbit']);
    expect(await page.$eval('[data-testid="program-deleted"]', (el) => el.textContent)).toContain('Comet');
    await andDrawn(page, () => page.click('[data-testid="program-undo"]'));
    await waitList(page, ['Orbit', '*Comet']);
    expect(await editorText(page)).toBe(B);
    await reload(page);
    await waitList(page, ['Orbit', '*Comet']);

    // Delete for good: gone after a reload.
    await andDrawn(page, () => page.click('[data-testid="program-delete"]'));
    await waitList(page, ['*Orbit']);
    await reload(page);
    await waitList(page, ['*Orbit']);
    expect(await editorText(page)).toBe(A);
    expect(errors).toEqual([]);
  });

  it('marks an edited example, keeps it apart from programs, and Reset brings the original back', async () => {
    const simple = '[data-testid="gallery-item"][data-slug="simple"]';
    await andDrawn(page, () => page.click(simple));
    expect(await page.$eval(simple, (el) => el.getAttribute('data-edited'))).toBeNull();
    const original = await editorText(page);
    expect(original).toContain('Simple.hs');
    await andDrawn(page, () => pasteProgram(page, C));
    await page.waitForSelector(`${simple}[data-edited="true"] [data-testid="edited-mark"]`, { timeout: EVENT_TIMEOUT });
    // Programs of one's own are untouched by the example's edit.
    expect(await storedSource(page, 'Orbit')).toBe(A);
    await waitList(page, ['Orbit']);

    // A new program is a program of its own: Simple keeps its edited copy.
    await andDrawn(page, () => page.click('[data-testid="program-new"]'));
    await rename(page, 'Scratch');
    await waitList(page, ['Orbit', '*Scratch']);
    await reload(page);
    await page.waitForSelector(`${simple}[data-edited="true"]`, { timeout: EVENT_TIMEOUT });
    await andDrawn(page, () => page.click(simple));
    expect(await editorText(page)).toBe(C);
    expect(await page.$eval('[data-testid="reset"]', (el) => (el as HTMLButtonElement).disabled)).toBe(false);

    await andDrawn(page, () => page.click('[data-testid="reset"]'));
    await page.waitForSelector(`${simple}:not([data-edited])`, { timeout: EVENT_TIMEOUT });
    expect(await editorText(page)).toBe(original);
    await reload(page);
    expect(await page.$eval(simple, (el) => el.getAttribute('data-edited'))).toBeNull();
    // Reset does not apply to a program of one's own.
    await andDrawn(page, () => page.click('[data-testid="program-item"]'));
    expect(await page.$eval('[data-testid="reset"]', (el) => (el as HTMLButtonElement).disabled)).toBe(true);
    expect(errors).toEqual([]);
  });

  it('opens a share link as an unsaved program with its title; Save keeps it and overwrites nothing', async () => {
    // Share from the saved program "Orbit": the link carries its title.
    await andDrawn(page, () => page.click('[data-testid="program-item"]'));
    await waitList(page, ['*Orbit', 'Scratch']);
    await page.click('[data-testid="share"]');
    const link = await page.$eval('[data-testid="share-link"]', (el) => (el as HTMLInputElement).value);
    expect(link).toMatch(/#code=[^&]+&frame=\d+&title=Orbit$/);

    await gotoReady(page, `${base}index.html?from=link${new URL(link).hash}`);
    await waitList(page, ['*Orbit [unsaved]', 'Orbit', 'Scratch']);
    expect(await editorText(page)).toBe(A);
    expect(await page.$eval('[data-testid="program-save"]', (el) => el.textContent)).toBe('Save');
    // Edits of the unsaved program change no saved one.
    await andDrawn(page, () => pasteProgram(page, B));
    expect(await storedSource(page, 'Orbit')).toBe(A);
    await page.click('[data-testid="program-save"]');
    await waitList(page, ['Orbit', 'Scratch', '*Orbit (2)']);
    expect(new URL(page.url()).searchParams.get('program')).toMatch(/^p/);
    expect(new URL(page.url()).hash).toBe('');

    await reload(page);
    await waitList(page, ['Orbit', 'Scratch', '*Orbit (2)']);
    expect(await editorText(page)).toBe(B);
    expect(await storedSource(page, 'Orbit')).toBe(A);
    expect(await storedSource(page, 'Orbit (2)')).toBe(B);

    // A link without a title: the program's meta.title names it; not saved, it stays as an
    // unsaved draft (a reload keeps it) until it is discarded.
    const titled = program('0x331155', 'Linked');
    await gotoReady(page, `${base}index.html?from=link2#code=${LZString.compressToEncodedURIComponent(titled)}&frame=3`);
    await waitList(page, ['*Linked [unsaved]', 'Orbit', 'Scratch', 'Orbit (2)']);
    expect(await page.$eval('[data-testid="frame-readout"]', (el) => el.textContent)).toBe('3');
    await gotoReady(page, `${base}index.html`);
    await waitList(page, ['*Linked [unsaved]', 'Orbit', 'Scratch', 'Orbit (2)']);
    expect(await editorText(page)).toBe(titled);
    await andDrawn(page, () => page.click('[data-testid="program-delete"]'));
    await waitList(page, ['*Orbit', 'Scratch', 'Orbit (2)']);
    expect(errors).toEqual([]);
  });

  it('survives an unreadable list of programs without losing one', async () => {
    await page.evaluate(() => localStorage.setItem('kinema:programs', '{"version":1,"programs":[{"id":'));
    await gotoReady(page, `${base}index.html`);
    // Rebuilt from the stored programs (in id order, titles from meta.title or "Recovered program"), the old text kept.
    const titles = (await programList(page)).map((t) => t.replace(/^\*/, ''));
    expect(titles).toHaveLength(3);
    expect(new Set(titles)).toEqual(new Set(['Recovered program', 'Recovered program (2)', 'Recovered program (3)']));
    expect(await page.$eval('[data-testid="programs-notice"]', (el) => el.textContent)).toContain('rebuilt');
    expect(await page.evaluate(() => localStorage.getItem('kinema:programs:corrupt'))).toBe('{"version":1,"programs":[{"id":');
    const sources = await page.evaluate(() =>
      Object.keys(localStorage)
        .filter((k) => k.startsWith('kinema:program:'))
        .map((k) => localStorage.getItem(k)),
    );
    expect(sources).toHaveLength(3);
    expect(sources).toContain(A);
    expect(sources).toContain(B);
    expect(errors).toEqual([]);
  });
});
