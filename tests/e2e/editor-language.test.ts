/**
 * The editor's language features in the browser, against the built playground: completion of a
 * Kinema export that is not imported (with its type and TSDoc, adding the import), parameter help
 * inside a call, the "add missing import" quick fix, go to definition into the library's sources
 * and back, and hover and completion before the types are loaded ("loading types…", then the type).
 * Every step waits on DOM state.
 */
import { afterAll, beforeAll, describe, expect, inject, it } from 'vitest';
import puppeteer, { type Browser, type Page } from 'puppeteer';
import { EVENT_TIMEOUT, gotoReady, LAUNCH_ARGS, openPage } from './helpers.js';
import { clearFlags, cursorToEnd, editorText, pasteProgram, waitReadyAgain, waitTypes, withControl, wordPoint } from './editor-helpers.js';

const base = inject('playgroundUrl');
let browser: Browser;
let page: Page;

beforeAll(async () => {
  // Waits on the types can take minutes on a saturated machine: the protocol must not give up first.
  browser = await puppeteer.launch({ headless: true, args: LAUNCH_ARGS, protocolTimeout: EVENT_TIMEOUT + 60_000 });
  ({ page } = await openPage(browser, 1400, 1000));
  // Auto-run off: these tests edit half-written programs.
  await page.evaluateOnNewDocument(() => localStorage.setItem('kinema:autorun', 'false'));
  await gotoReady(page, `${base}index.html?example=simple&frame=0`);
  await waitTypes(page);
});
afterAll(async () => {
  await browser?.close();
});

/** Waits until the editor's text is `expected`. */
async function waitText(target: Page, expected: string): Promise<void> {
  await target
    .waitForFunction(
      (want: string) =>
        Array.from(document.querySelectorAll('[data-testid="editor"] > .cm-scroller .cm-line'))
          .map((l) => l.textContent ?? '')
          .join('\n') === want,
      { timeout: EVENT_TIMEOUT, polling: 50 },
      expected,
    )
    .catch(async (e: unknown) => {
      throw new Error(`editor text is ${JSON.stringify(await editorText(target))}, want ${JSON.stringify(expected)}: ${String(e)}`);
    });
}

/** The labels of the open completion list. */
function completionLabels(target: Page): Promise<string[]> {
  return target.$$eval('.cm-tooltip-autocomplete li .cm-completionLabel', (els) => els.map((e) => e.textContent ?? ''));
}

describe('editor language features', () => {
  it('completes a Kinema export that is not imported, shows its type and docs, and adds the import', async () => {
    const head = "import { baseWith } from '@kinema/core';\n\nexport const b = baseWith(10);\nexport const s = ";
    await pasteProgram(page, head);
    await waitText(page, head);
    await cursorToEnd(page);
    await page.keyboard.type('linear');
    await page.waitForFunction(
      () => Array.from(document.querySelectorAll('.cm-tooltip-autocomplete li[aria-selected] .cm-completionLabel')).some((e) => e.textContent === 'linear'),
      { timeout: EVENT_TIMEOUT, polling: 50 },
    );
    // The type next to the label, and the TSDoc in the info panel.
    const detail = await page.$eval('.cm-tooltip-autocomplete li[aria-selected] .cm-completionDetail', (e) => e.textContent ?? '');
    expect(detail).toMatch(/Stream<A>/);
    await page.waitForSelector('.cm-completionInfo [data-testid="completion-info"]', { timeout: EVENT_TIMEOUT });
    const info = await page.$eval('.cm-completionInfo [data-testid="completion-info"]', (e) => (e as HTMLElement).innerText);
    expect(info).toContain('function linear');
    expect(info).toContain("Adds import { linear } from '@kinema/core'");
    expect(info.length, 'the TSDoc is shown').toBeGreaterThan(200);
    // The auto-import item links to its reference entry.
    await page.waitForSelector('.cm-completionInfo [data-testid="doc-link"]', { timeout: EVENT_TIMEOUT });
    expect(await page.$eval('.cm-completionInfo [data-testid="doc-link"]', (e) => [(e as HTMLElement).dataset.key, (e as HTMLAnchorElement).href])).toEqual([
      '@kinema/core:linear',
      `${base}docs/functions/_kinema_core.linear.html#linear`,
    ]);

    await page.keyboard.press('Enter');
    await waitText(page, "import { baseWith, linear } from '@kinema/core';\n\nexport const b = baseWith(10);\nexport const s = linear");
  });

  // Enter right after the item shows: also while the list waits for its update after the last
  // keystroke (CodeMirror shows it disabled then), Enter accepts the item shown.
  it('adds a separate import for an export of @kinema/webgl', async () => {
    const head = "import { baseWith } from '@kinema/core';\n\nexport const c = ";
    await pasteProgram(page, head);
    await waitText(page, head);
    await cursorToEnd(page);
    await page.keyboard.type('createSta');
    await page.waitForFunction(
      () => Array.from(document.querySelectorAll('.cm-tooltip-autocomplete li[aria-selected] .cm-completionLabel')).some((e) => e.textContent === 'createStage'),
      { timeout: EVENT_TIMEOUT, polling: 50 },
    );
    // One more letter and Enter at once: the list re-queries the worker for `createStag` (it is
    // incomplete), so Enter arrives while it waits, or just after it updated; either way it
    // accepts the item shown.
    await page.keyboard.type('g');
    await page.keyboard.press('Enter');
    await waitText(page, "import { baseWith } from '@kinema/core';\nimport { createStage } from '@kinema/webgl';\n\nexport const c = createStage");
  });

  it('links completion items and hovers of members to their reference entries', async () => {
    const head = "import { createTimeline } from '@kinema/core';\n\nconst tl = createTimeline();\ntl.add;\nexport const x = tl.";
    await pasteProgram(page, head);
    await waitText(page, head);
    await cursorToEnd(page);
    await page.keyboard.type('see');
    await page.waitForFunction(
      () => Array.from(document.querySelectorAll('.cm-tooltip-autocomplete li[aria-selected] .cm-completionLabel')).some((e) => e.textContent === 'seek'),
      { timeout: EVENT_TIMEOUT, polling: 50 },
    );
    const member = await page.waitForSelector('.cm-completionInfo [data-testid="doc-link"]', { timeout: EVENT_TIMEOUT });
    expect(await member!.evaluate((e) => [(e as HTMLElement).dataset.key, (e as HTMLAnchorElement).href])).toEqual([
      '@kinema/core:Timeline.seek',
      `${base}docs/interfaces/_kinema_core.Timeline.html#seek`,
    ]);
    await page.keyboard.press('Escape');
    await page.waitForFunction(() => document.querySelector('.cm-tooltip-autocomplete') === null, { timeout: EVENT_TIMEOUT, polling: 50 });

    const at = await wordPoint(page, 4, 'add');
    await page.mouse.move(at.x, at.y);
    const hover = await page.waitForSelector('.cm-tooltip-hover [data-testid="doc-link"]', { timeout: EVENT_TIMEOUT });
    expect(await hover!.evaluate((e) => [(e as HTMLElement).dataset.key, (e as HTMLAnchorElement).href])).toEqual([
      '@kinema/core:Timeline.add',
      `${base}docs/interfaces/_kinema_core.Timeline.html#add`,
    ]);
    await page.mouse.move(5, 5);
    await page.waitForFunction(() => document.querySelector('.cm-tooltip-hover') === null, { timeout: EVENT_TIMEOUT, polling: 50 });
  });

  it('shows parameter help inside a call, with the argument being typed highlighted', async () => {
    const head = "import { linear, numberInterp } from '@kinema/core';\n\nexport const s = ";
    await pasteProgram(page, head);
    await waitText(page, head);
    await cursorToEnd(page);
    await page.keyboard.type('linear(');
    await page.waitForSelector('[data-testid="signature-help"] [data-testid="signature-active"]', { timeout: EVENT_TIMEOUT });
    const first = await page.$eval('[data-testid="signature-help"]', (e) => {
      const params = Array.from(e.querySelectorAll('.kinema-signature-param'));
      return { text: (e as HTMLElement).innerText, active: params.findIndex((p) => p.classList.contains('kinema-signature-active')), count: params.length };
    });
    expect(first.text).toMatch(/^linear/);
    expect(first.active).toBe(0);
    expect(first.count).toBeGreaterThanOrEqual(3);

    await page.keyboard.type('numberInterp, ');
    await page.waitForFunction(
      () => {
        const params = Array.from(document.querySelectorAll('[data-testid="signature-help"] .kinema-signature-param'));
        return params.findIndex((p) => p.classList.contains('kinema-signature-active')) === 1;
      },
      { timeout: EVENT_TIMEOUT, polling: 50 },
    );
    // Escape closes it.
    await page.keyboard.press('Escape');
    await page.waitForFunction(() => document.querySelector('[data-testid="signature-help"]') === null, { timeout: EVENT_TIMEOUT, polling: 50 });
  });

  it('offers "add missing import" as a quick fix of an unresolved Kinema name', async () => {
    const program = "import { baseWith } from '@kinema/core';\n\nexport const s = linear(numberInterp, 0, 1);\n";
    await pasteProgram(page, program);
    await waitText(page, program.replace(/\n$/, '\n'));
    await page.waitForFunction(
      () => Array.from(document.querySelectorAll('[data-testid="editor"] .cm-lintRange-error')).some((e) => e.textContent === 'linear'),
      { timeout: EVENT_TIMEOUT, polling: 100 },
    );
    const at = await wordPoint(page, 3, 'linear');
    await page.mouse.move(at.x, at.y);
    const button = await page.waitForFunction(
      () => Array.from(document.querySelectorAll('.cm-tooltip-lint .cm-diagnosticAction')).find((b) => /^(Add|Update) import from "@kinema\/core"$/.test(b.textContent ?? '')) ?? null,
      { timeout: EVENT_TIMEOUT, polling: 50 },
    );
    await (button.asElement() as import('puppeteer').ElementHandle<Element>).click();
    await waitText(page, "import { baseWith, linear } from '@kinema/core';\n\nexport const s = linear(numberInterp, 0, 1);\n");
  });

  it('goes to the definition in the library source and back', async () => {
    const program = "import { linear, numberInterp } from '@kinema/core';\n\nexport const s = linear(numberInterp, 0, 1);\n";
    await pasteProgram(page, program);
    await waitText(page, program);
    // Ctrl+click on the call.
    const at = await wordPoint(page, 3, 'linear');
    await page.keyboard.down('Control');
    await page.mouse.click(at.x, at.y);
    await page.keyboard.up('Control');
    await page.waitForSelector('[data-testid="source-view"]', { timeout: EVENT_TIMEOUT });
    const file = await page.$eval('[data-testid="source-view"]', (e) => e.getAttribute('data-file'));
    expect(file).toMatch(/^@kinema\/core\/src\/.+\.ts$/);
    // The definition is selected and in view.
    await page.waitForFunction(() => document.getSelection()?.toString() === 'linear', { timeout: EVENT_TIMEOUT, polling: 50 });
    const source = await page.$eval('[data-testid="source-view"] .cm-content', (e) => (e as HTMLElement).innerText);
    expect(source).toMatch(/export function linear/);
    // The source is read-only: typing changes nothing.
    await page.keyboard.type('x');
    expect(await page.$eval('[data-testid="source-view"] .cm-content', (e) => (e as HTMLElement).innerText)).toBe(source);
    await page.click('[data-testid="source-back"]');
    await page.waitForFunction(() => document.querySelector('[data-testid="source-view"]') === null, { timeout: EVENT_TIMEOUT, polling: 50 });
    expect(await editorText(page)).toBe(program);

    // F12 on a name with the cursor in it; Escape goes back.
    const at2 = await wordPoint(page, 3, 'numberInterp');
    await page.mouse.click(at2.x, at2.y);
    await page.keyboard.press('F12');
    await page.waitForSelector('[data-testid="source-view"]', { timeout: EVENT_TIMEOUT });
    await page.waitForFunction(() => document.getSelection()?.toString() === 'numberInterp', { timeout: EVENT_TIMEOUT, polling: 50 });
    await page.keyboard.press('Escape');
    await page.waitForFunction(() => document.querySelector('[data-testid="source-view"]') === null, { timeout: EVENT_TIMEOUT, polling: 50 });
  });

  it('answers hover and completion from the API summary before the types are loaded, then shows the type', async () => {
    const fresh = await browser.newPage();
    try {
      await fresh.setViewport({ width: 1400, height: 1000, deviceScaleFactor: 1 });
      await fresh.evaluateOnNewDocument(() => localStorage.setItem('kinema:autorun', 'false'));
      // `types=defer`: the TypeScript worker waits for `__kinema.loadTypes()`.
      await gotoReady(fresh, `${base}index.html?example=simple&frame=0&types=defer`);
      const program = "import { linear, numberInterp } from '@kinema/core';\n\nexport const s = linear(numberInterp, 0, 1);\nexport const ratio = 2;\nexport const t = ";
      await clearFlags(fresh);
      await pasteProgram(fresh, program);
      await waitText(fresh, program);
      expect(await fresh.evaluate(() => document.documentElement.dataset.types)).toBeUndefined();

      // Completion offers Kinema's exports from the summary, marked as such, with type, docs and link;
      // choosing one adds its import.
      await cursorToEnd(fresh);
      await fresh.keyboard.type('createSta');
      await fresh.waitForFunction(
        () => Array.from(document.querySelectorAll('.cm-tooltip-autocomplete li[aria-selected] .cm-completionLabel')).some((e) => e.textContent === 'createStage'),
        { timeout: EVENT_TIMEOUT, polling: 50 },
      );
      expect(await fresh.$eval('.cm-tooltip-autocomplete completion-section', (e) => e.textContent)).toBe('Kinema exports (types loading)');
      expect(await fresh.$eval('.cm-tooltip-autocomplete li[aria-selected] .cm-completionDetail', (e) => e.textContent)).toBe('(canvas: HTMLCanvasElement, options?: StageOptions): Stage');
      await fresh.waitForSelector('.cm-completionInfo [data-testid="doc-link"]', { timeout: EVENT_TIMEOUT });
      const info = await fresh.$eval('.cm-completionInfo', (e) => ({ text: (e as HTMLElement).innerText, key: (e.querySelector('[data-testid="doc-link"]') as HTMLElement).dataset.key }));
      expect(info.text).toContain('function createStage(canvas: HTMLCanvasElement');
      expect(info.text).toContain('types loading — showing the reference');
      expect(info.text).toContain("Adds import { createStage } from '@kinema/webgl'");
      expect(info.key).toBe('@kinema/webgl:createStage');
      await fresh.keyboard.press('Enter');
      const withStage = program.replace("'@kinema/core';\n", "'@kinema/core';\nimport { createStage } from '@kinema/webgl';\n") + 'createStage';
      await waitText(fresh, withStage);
      expect(await fresh.evaluate(() => document.documentElement.dataset.types)).toBeUndefined();

      // Hover over an imported export shows its declaration and docs from the summary; over a
      // local name, "loading types…".
      const local = await wordPoint(fresh, 5, 'ratio');
      await fresh.mouse.move(local.x, local.y);
      await fresh.waitForFunction(() => document.querySelector('.cm-tooltip-hover [data-testid="hover-loading"]')?.textContent === 'loading types…', {
        timeout: EVENT_TIMEOUT,
        polling: 50,
      });
      await fresh.mouse.move(5, 5);
      await fresh.waitForFunction(() => document.querySelector('.cm-tooltip-hover') === null, { timeout: EVENT_TIMEOUT, polling: 50 });
      const at = await wordPoint(fresh, 4, 'linear');
      await fresh.mouse.move(at.x, at.y);
      await fresh.waitForFunction(() => /^function linear<A>\(I: Interp<A>/.test(document.querySelector('.cm-tooltip-hover [data-testid="hover-fallback"]')?.textContent ?? ''), {
        timeout: EVENT_TIMEOUT,
        polling: 50,
      });
      expect(await fresh.$eval('.cm-tooltip-hover', (e) => (e as HTMLElement).innerText)).toContain('types loading — showing the reference');
      await fresh.waitForSelector('.cm-tooltip-hover [data-testid="hover-fallback"] [data-testid="doc-link"][data-key="@kinema/core:linear"]', { timeout: EVENT_TIMEOUT });
      await fresh.evaluate(() => (window as unknown as { __kinema: { loadTypes(): void } }).__kinema.loadTypes());
      await waitTypes(fresh);
      // The same tooltip fills in with the type (an imported name's quick info: `(alias) linear<number>(…)`).
      await fresh.waitForFunction(() => /linear<number>\(I: Interp<number>/.test(document.querySelector('.cm-tooltip-hover')?.textContent ?? ''), { timeout: EVENT_TIMEOUT, polling: 100 });
      expect(await fresh.$('.cm-tooltip-hover [data-testid="hover-fallback"]')).toBeNull();
      await fresh.waitForSelector('.cm-tooltip-hover [data-testid="doc-link"][data-key="@kinema/core:linear"]', { timeout: EVENT_TIMEOUT });

      // Completion works from then on.
      await cursorToEnd(fresh);
      await fresh.keyboard.type(' + 1;');
      await fresh.keyboard.press('Enter');
      await fresh.keyboard.type('export const u = linea');
      await fresh.waitForFunction(() => Array.from(document.querySelectorAll('.cm-tooltip-autocomplete .cm-completionLabel')).some((e) => e.textContent === 'linear'), {
        timeout: EVENT_TIMEOUT,
        polling: 50,
      });
      expect(await completionLabels(fresh)).not.toContain('loading types…');
      // The worker's list: no summary section any more.
      expect(await fresh.$$eval('.cm-tooltip-autocomplete completion-section', (els) => els.map((e) => e.textContent))).not.toContain('Kinema exports (types loading)');
    } finally {
      await fresh.close();
    }
    // A second page loading all the types, on a saturated machine, can take minutes.
  }, 900_000);
});
