/**
 * The docs site as the built playground serves it (`docs/`, copied there by
 * `playground/docs-plugin.ts`): the index and every guide page load, and so does every page
 * their content links to (status 200, no console error, no CSP violation, the linked anchor is on
 * the page); `api-index.json` names an entry for every runtime export of both packages and each
 * entry's page and anchor exist; the editor's "Docs" link opens the site, and a hover tooltip's
 * "Reference" link lands on the hovered symbol's entry.
 */
import { afterAll, beforeAll, describe, expect, inject, it } from 'vitest';
import type { Browser, Page } from 'puppeteer';
import * as core from '@kinema/core';
import * as webgl from '@kinema/webgl';
import { EVENT_TIMEOUT, gotoReady, launchBrowser, openPage } from './helpers.js';

const base = inject('playgroundUrl');
const docs = `${base}docs/`;
let browser: Browser;
let page: Page;
let errors: string[];

beforeAll(async () => {
  browser = await launchBrowser();
  ({ page, errors } = await openPage(browser, 1400, 1000));
  await page.setCacheEnabled(false); // every visit is a real request (no 304 from the cache)
});
afterAll(async () => {
  await browser?.close();
});

/** Opens `url`, checks the status and the anchor, and returns the page's content links. */
async function visit(url: string): Promise<string[]> {
  errors.length = 0;
  const response = await page.goto(url, { waitUntil: 'load', timeout: EVENT_TIMEOUT });
  expect(response?.status(), url).toBe(200);
  const hash = new URL(url).hash;
  if (hash) {
    const id = decodeURIComponent(hash.slice(1));
    expect(await page.evaluate((i) => document.getElementById(i) !== null, id), `${url}: no element #${id}`).toBe(true);
  }
  // Content links only: the navigation tree (every page of the site) is rendered from the same
  // index, so following the content of the index and the guide reaches every kind of page.
  const links = await page.$$eval('.col-content a[href], .tsd-page-toolbar a[href]', (as) => as.map((a) => (a as HTMLAnchorElement).href));
  expect(errors, `${url}: console errors`).toEqual([]);
  return links;
}

describe('the docs site in the built playground', () => {
  it('serves the index and every guide page, and every page they link to', async () => {
    const start = await visit(docs);
    const guide = [...new Set(start.filter((u) => u.startsWith(`${docs}documents/`)).map((u) => u.split('#')[0] as string))];
    // The index links every guide page: the four ideas, the Haskell table, the recipes.
    expect(guide.length).toBeGreaterThanOrEqual(8);
    const visited = new Set<string>([docs, `${docs}index.html`]);
    const queue = [...start];
    for (const g of guide) {
      visited.add(g);
      queue.push(...(await visit(g)));
    }
    const outside: string[] = [];
    let followed = 0;
    for (const link of queue) {
      const u = new URL(link);
      if (u.origin !== new URL(base).origin) continue; // external sites (none are expected)
      if (!u.pathname.startsWith(new URL(docs).pathname)) {
        outside.push(link);
        continue;
      }
      if (visited.has(link)) continue;
      visited.add(link);
      // Pages already seen are re-checked only for their anchor.
      const pageUrl = link.split('#')[0] as string;
      if (visited.has(pageUrl) && link.includes('#')) {
        await page.goto(pageUrl, { waitUntil: 'load', timeout: EVENT_TIMEOUT });
        const id = decodeURIComponent(u.hash.slice(1));
        expect(await page.evaluate((i) => document.getElementById(i) !== null, id), `${link}: no element #${id}`).toBe(true);
        continue;
      }
      visited.add(pageUrl);
      await visit(link);
      followed += 1;
    }
    expect(followed).toBeGreaterThan(30);
    // The one way out of the site is the toolbar's link back to the playground.
    for (const link of new Set(outside)) {
      const r = await fetch(link);
      expect(r.status, link).toBe(200);
    }
  });

  it('api-index.json names an entry for every export of both packages, each on its page', async () => {
    const r = await fetch(`${docs}api-index.json`);
    expect(r.status).toBe(200);
    const index = (await r.json()) as Record<string, string>;
    const missing = [
      ...Object.keys(core).map((k) => `@kinema/core:${k}`),
      ...Object.keys(webgl).map((k) => `@kinema/webgl:${k}`),
    ].filter((k) => !(k in index));
    expect(missing).toEqual([]);
    // Type-only exports are there too (runtime keys cannot list them).
    expect(index['@kinema/core:Stream']).toMatch(/^interfaces\/.*Stream\.html$/);
    expect(index['@kinema/webgl:Stage.show']).toMatch(/Stage\.html#show$/);
    // Every distinct page is served; a sample of anchors is on its page.
    const pages = [...new Set(Object.values(index).map((u) => u.split('#')[0] as string))];
    for (const p of pages) expect((await fetch(`${docs}${p}`)).status, p).toBe(200);
    for (const key of ['@kinema/core:linear', '@kinema/webgl:createStage', '@kinema/core:Interp.interp', '@kinema/webgl:Player.seek']) {
      const url = index[key];
      expect(url, key).toBeDefined();
      await visit(`${docs}${url}`);
    }
  });

  it("the editor's Docs link opens the site, and a hover's Reference link lands on the symbol's entry", async () => {
    await gotoReady(page, `${base}index.html?example=simple&frame=0`);
    const docsHref = await page.$eval('[data-testid="docs-link"]', (a) => (a as HTMLAnchorElement).href);
    expect(docsHref).toBe(docs);
    await page.waitForFunction(() => document.documentElement.dataset.types === 'ready', { timeout: EVENT_TIMEOUT, polling: 100 });

    // Hover `linear` in `export const counts = linear(integerInterp, 0, 10);`.
    const box = await page.evaluate(() => {
      for (const line of Array.from(document.querySelectorAll('[data-testid="editor"] .cm-line'))) {
        const text = line.textContent ?? '';
        const at = text.indexOf('= linear(');
        if (at < 0) continue;
        const walker = document.createTreeWalker(line, NodeFilter.SHOW_TEXT);
        let offset = 0;
        for (let n = walker.nextNode(); n; n = walker.nextNode()) {
          const len = n.textContent?.length ?? 0;
          const i = at + 2 - offset;
          if (i >= 0 && i < len) {
            const range = document.createRange();
            range.setStart(n, i);
            range.setEnd(n, Math.min(len, i + 3));
            const r = range.getBoundingClientRect();
            return { x: r.left + r.width / 2, y: r.top + r.height / 2 };
          }
          offset += len;
        }
      }
      return null;
    });
    expect(box, 'the line with `= linear(` in the editor').not.toBeNull();
    const link = await (async () => {
      // Hover tooltips appear after a pause of the pointer; nudge it until one with a link shows.
      for (let attempt = 0; attempt < 20; attempt++) {
        await page.mouse.move(box!.x + (attempt % 2), box!.y);
        const found = await page
          .waitForSelector('.kinema-hover [data-testid="doc-link"]', { timeout: 5_000 })
          .catch(() => null);
        if (found) return found;
      }
      return null;
    })();
    expect(link, 'a Reference link in the hover tooltip').not.toBeNull();
    const { href, key } = await link!.evaluate((a) => ({ href: (a as HTMLAnchorElement).href, key: (a as HTMLElement).dataset.key }));
    expect(key).toBe('@kinema/core:linear');
    expect(href).toBe(`${docs}functions/_kinema_core.linear.html#linear`);
    await visit(href);
    expect(await page.$eval('.tsd-page-title h1', (h) => h.textContent ?? '')).toContain('linear');
  });
});
