/**
 * The docs site as the built playground serves it (`docs/`, copied there by
 * `playground/docs-plugin.ts`): the index and every guide page load, and so does every page
 * their content links to (status 200, no console error, no CSP violation, the linked anchor is on
 * the page); `api-index.json` names an entry for every runtime export of both packages and each
 * entry's page and anchor exist; the editor's "Docs" link opens the site, and a hover tooltip's
 * "Reference" link lands on the hovered symbol's entry. Then the documented snippets that need a
 * page (`needsBrowser`) run here, in Chromium, with the Node test's extraction and checks.
 */
import { fileURLToPath } from 'node:url';
import ts from 'typescript';
import { afterAll, beforeAll, describe, expect, inject, it } from 'vitest';
import type { Browser, Page } from 'puppeteer';
import * as core from '@kinema/core';
import * as webgl from '@kinema/webgl';
import { EVENT_TIMEOUT, gotoReady, launchBrowser, openPage } from './helpers.js';
import { allSnippets, difference, needsBrowser, pageMarkup, prepare, siblingOf } from '../unit/docs/snippets.js';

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
    // Every linked page is fetched (200, and its anchor is an id on it); the first page of each
    // kind (functions/, interfaces/, types/, variables/, modules/) is also opened in the browser:
    // pages of one kind share one template, so their scripts and policy behave the same.
    const kinds = new Set<string>();
    const fetched = new Map<string, string>();
    for (const link of queue) {
      const u = new URL(link);
      if (u.origin !== new URL(base).origin) continue; // external sites (none are expected)
      if (!u.pathname.startsWith(new URL(docs).pathname)) {
        outside.push(link);
        continue;
      }
      if (visited.has(link)) continue;
      visited.add(link);
      const pageUrl = link.split('#')[0] as string;
      if (!fetched.has(pageUrl)) {
        const r = await fetch(pageUrl);
        expect(r.status, pageUrl).toBe(200);
        fetched.set(pageUrl, await r.text());
        followed += 1;
        const kind = u.pathname.slice(new URL(docs).pathname.length).split('/')[0] ?? '';
        if (kind.length > 0 && !u.pathname.endsWith(kind) && !kinds.has(kind)) {
          kinds.add(kind);
          await visit(link);
        }
      }
      if (u.hash !== '') {
        const id = decodeURIComponent(u.hash.slice(1));
        expect(fetched.get(pageUrl)?.includes(`id="${id}"`), `${link}: no element #${id}`).toBe(true);
      }
    }
    expect([...kinds].sort()).toEqual(expect.arrayContaining(['functions', 'interfaces', 'variables']));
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

// ---------------------------------------------------------------------------------------------
// Page snippets: the documented code that needs a page (`needsBrowser` in
// tests/unit/docs/snippets.ts: `document`, `customElements`, `<kinema-player>`), run in Chromium
// with the same extraction and checks as the Node test, on the packages' `dist` builds through an
// import map, with a real canvas, stage, scene, camera, mesh and material as the fixture.

const staticUrl = inject('staticUrl');
const root = fileURLToPath(new URL('../../', import.meta.url));
const snippets = allSnippets(root);
const pageSnippets = snippets.filter((s) => needsBrowser(s, snippets));
/** The page the snippets run on (served by request interception, on the static server's origin). */
const SNIPPET_PAGE = `${staticUrl}tests/e2e/embed/__docs-snippet.html`;
const SNIPPET_HTML = `<!doctype html><html lang="en"><head><meta charset="utf-8"><link rel="icon" href="data:,">
<script type="importmap">${JSON.stringify({
  imports: {
    '@kinema/core': '/packages/core/dist/index.js',
    '@kinema/webgl': '/packages/webgl/dist/index.js',
    '@kinema/webgl/element': '/packages/webgl/dist/element.js',
    three: '/node_modules/three/build/three.module.js',
    'three/addons/': '/node_modules/three/examples/jsm/',
  },
})}</script></head><body><div id="app"></div><canvas width="640" height="400" style="width:640px;height:400px"></canvas></body></html>`;

/**
 * The files next to the snippet page: every named block of the guide (`<!-- file: spin.js -->`),
 * by its name, so a snippet that loads a program by URL (`<kinema-player src="./spin.js">`)
 * finds the guide's program there.
 */
const SNIPPET_DIR = SNIPPET_PAGE.slice(0, SNIPPET_PAGE.lastIndexOf('/') + 1);
const namedFiles = new Map(
  snippets
    .filter((s) => s.kind === 'markdown' && s.name !== undefined && s.file.startsWith('docs/guide/'))
    .map((s) => [`${SNIPPET_DIR}${s.name}`, ts.transpileModule(s.code, { compilerOptions: { target: ts.ScriptTarget.ES2022, module: ts.ModuleKind.ESNext } }).outputText] as const),
);

/** What a page run reports: checked values (special numbers encoded), and errors. */
interface PageRun {
  readonly checks: { snippet: number; index: number; value: unknown }[];
  readonly errors: string[];
}

/** Decodes the page's encoding of values that JSON cannot carry. */
function decode(v: unknown): unknown {
  if (Array.isArray(v)) return v.map(decode);
  if (typeof v === 'object' && v !== null) {
    const o = v as Record<string, unknown>;
    if (typeof o['__num'] === 'string') return Number(o['__num']);
    if (o['__undefined'] === true) return undefined;
    return Object.fromEntries(Object.entries(o).map(([k, x]) => [k, decode(x)]));
  }
  return v;
}

describe('page snippets of the docs, in Chromium', () => {
  it('has the packages built (tsc) for the import map', () => {
    expect(inject('packagesError')).toBe('');
  });

  for (const snippet of pageSnippets) {
    it(`${snippet.file}:${snippet.line}`, async () => {
      const sp = await browser.newPage();
      const pageErrors: string[] = [];
      sp.on('console', (m) => void (m.type() === 'error' && pageErrors.push(`console.error: ${m.text()}`)));
      sp.on('pageerror', (e) => void pageErrors.push(`pageerror: ${e instanceof Error ? e.message : String(e)}`));
      await sp.setRequestInterception(true);
      sp.on('request', (r) => {
        const file = namedFiles.get(r.url().split(/[?#]/)[0] as string);
        if (r.url() === SNIPPET_PAGE) void r.respond({ status: 200, contentType: 'text/html; charset=utf-8', body: SNIPPET_HTML });
        else if (file !== undefined) void r.respond({ status: 200, contentType: 'text/javascript; charset=utf-8', body: file });
        else void r.continue();
      });
      try {
        await sp.goto(SNIPPET_PAGE, { waitUntil: 'load', timeout: EVENT_TIMEOUT });
        // The snippet and the named blocks of its file (for relative imports), prepared in Node.
        const family = [snippet, ...snippets.filter((s) => s !== snippet && s.file === snippet.file && s.name !== undefined)];
        const prepared = family.map((s) => prepare(s));
        // Relative imports, resolved here (`siblingOf`): block → specifier → block.
        const links = family.map((s) => {
          const out: Record<string, number> = {};
          for (const m of s.code.matchAll(/from\s+['"](\.{1,2}\/[^'"]+)['"]/g)) {
            const sib = siblingOf(s, m[1] as string, snippets);
            if (sib) out[m[1] as string] = family.indexOf(sib);
          }
          return out;
        });
        const job = {
          markup: pageMarkup(root, snippet),
          blocks: family.map((s, i) => ({ name: s.name ?? null, body: prepared[i]!.body, hasDefault: prepared[i]!.hasDefault, links: links[i]! })),
          tsdocWebgl: snippet.kind === 'tsdoc' && snippet.pkg === '@kinema/webgl',
          tsdocCore: snippet.kind === 'tsdoc' && snippet.pkg === '@kinema/core',
        };
        const run = (await sp.evaluate(async (j) => {
          const checks: { snippet: number; index: number; value: unknown }[] = [];
          const errors: string[] = [];
          const encode = (v: unknown, depth = 0): unknown => {
            if (typeof v === 'number') return Number.isFinite(v) && !Object.is(v, -0) ? v : { __num: Object.is(v, -0) ? '-0' : String(v) };
            if (v === undefined) return { __undefined: true };
            if (depth > 6 || v === null || typeof v !== 'object') return typeof v === 'function' ? `[function ${(v as { name?: string }).name ?? ''}]` : v;
            if (ArrayBuffer.isView(v)) return Array.from(v as unknown as ArrayLike<number>).map((x) => encode(x, depth + 1));
            if (Array.isArray(v)) return v.map((x) => encode(x, depth + 1));
            if (v instanceof Node) return `[${v.nodeName}]`;
            return Object.fromEntries(Object.keys(v).map((k) => [k, encode((v as Record<string, unknown>)[k], depth + 1)]));
          };
          // `import()` written as text: the test file's own dynamic imports are rewritten by Vite.
          const load = new Function('s', 'return import(s)') as (s: string) => Promise<unknown>;
          const known = new Set(['@kinema/core', '@kinema/webgl', '@kinema/webgl/element', 'three', 'three/addons/geometries/TeapotGeometry.js']);
          const core = (await load('@kinema/core')) as Record<string, unknown>;
          const webgl = (await load('@kinema/webgl')) as Record<string, (...a: unknown[]) => unknown>;
          const element = (j.tsdocWebgl ? await load('@kinema/webgl/element') : {}) as Record<string, unknown>; // the custom element's exports
          const THREE = (await load('three')) as Record<string, new (...a: unknown[]) => Record<string, unknown>>;
          const canvas = document.querySelector('canvas') as HTMLCanvasElement;
          // The page's own markup (a multi-file example's index.html), before the canvas.
          if (j.markup) document.body.insertAdjacentHTML('afterbegin', j.markup);
          const stage = webgl['createStage']!(canvas, { time: { reducedMotion: false } }) as Record<string, (...a: unknown[]) => unknown>;
          const scene = new THREE['Scene']!();
          const camera = new THREE['PerspectiveCamera']!(45, 640 / 400, 0.1, 100);
          const material = new THREE['MeshStandardMaterial']!();
          const mesh = new THREE['Mesh']!(new THREE['BoxGeometry']!(), material);
          (scene['add'] as (o: unknown) => void)(mesh);
          stage['show']!(scene, camera);
          const fixture = { canvas, stage, scene, camera, mesh, material, renderer: stage['renderer'], plot: (n: unknown, s: unknown, b: unknown) => stage['plot']!(n, s, b) };
          const scope: Record<string, unknown> = { ...(j.tsdocWebgl ? { ...THREE, THREE, ...core, ...webgl, ...element } : j.tsdocCore ? core : {}), ...fixture };
          const names = Object.keys(scope).filter((n) => /^[A-Za-z_$][\w$]*$/.test(n));
          const ran = new Map<number, Promise<Record<string, unknown>>>();
          const execute = async (b: number): Promise<Record<string, unknown>> => {
            const block = j.blocks[b]!;
            const pending: Promise<unknown>[] = [];
            const check = (index: number, actual: unknown): unknown => {
              const record = (value: unknown) => void checks.push({ snippet: b, index, value: encode(value) });
              if (typeof actual === 'object' && actual !== null && typeof (actual as { then?: unknown }).then === 'function') pending.push(Promise.resolve(actual).then(record, (e: unknown) => void errors.push(`statement ${index} rejected: ${String(e)}`)));
              else record(actual);
              return actual;
            };
            const importModule = async (spec: string): Promise<unknown> => {
              if (spec.startsWith('.')) {
                const k = block.links[spec];
                if (k === undefined || k < 0) throw new Error(`import of "${spec}": no block of the file is that file`);
                if (!ran.has(k)) ran.set(k, execute(k));
                return ran.get(k);
              }
              if (!known.has(spec)) throw new Error(`import of "${spec}": not one of the repo's modules`);
              return load(spec);
            };
            const fn = new Function('__scope', '__check', '__import', `const { ${names.join(', ')} } = __scope;\nreturn (async () => {\n${block.body}\n})();`) as (s: unknown, c: unknown, i: unknown) => Promise<Record<string, unknown>>;
            const exports = await fn(scope, check, importModule);
            await Promise.all(pending);
            return exports;
          };
          try {
            const exports = await execute(0);
            if (j.blocks[0]!.hasDefault) await (exports['default'] as (s: unknown) => unknown)(stage);
            // Let the page run its frames and element callbacks once before judging it.
            await new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r)));
          } catch (e) {
            errors.push(`the snippet threw ${(e as Error)?.name ?? 'an error'}: ${(e as Error)?.message ?? String(e)}`);
          }
          return { checks, errors };
        }, job)) as PageRun;
        const failures = run.errors.map((e) => `${snippet.file}:${snippet.line}: ${e}`);
        const statements = prepared[0]!.statements;
        const seen = new Set<number>();
        for (const c of run.checks) {
          if (c.snippet !== 0) continue;
          const st = statements[c.index]!;
          seen.add(c.index);
          const d = difference(decode(c.value), st.expected, st.approx);
          if (d) failures.push(`${snippet.file}:${st.line}: \`${st.source}\` states ${st.approx ? '≈ ' : ''}${st.expectedText}: ${d}`);
        }
        statements.forEach((st, i) => void (!seen.has(i) && failures.push(`${snippet.file}:${st.line}: \`${st.source}\` states ${st.expectedText} but never ran`)));
        failures.push(...prepared.flatMap((p) => p.problems));
        failures.push(...pageErrors.map((e) => `${snippet.file}:${snippet.line}: ${e}`));
        if (failures.length > 0) throw new Error(`${failures.length} failure(s) in the snippet at ${snippet.file}:${snippet.line}:\n${failures.join('\n')}\n--- snippet ---\n${snippet.code}`);
      } finally {
        await sp.close();
      }
    });
  }
});
