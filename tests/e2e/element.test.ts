/**
 * Embedding, as a user does it: every snippet of `docs/guide/embedding.md` (extracted from the
 * markdown, so the guide cannot drift) runs here, and `<kinema-player>` is checked attribute by
 * attribute in Chromium.
 *
 * Pages are served from a virtual site (puppeteer request interception): the guide's files at the
 * paths it names, `/node_modules/@kinema/{core,webgl}/dist/` from the packages' `dist` builds,
 * `/node_modules/three/` from the installed three.js, and `/playground/` from the playground build
 * of the global setup (its `examples/<slug>.js` modules and `runner.html`).
 *
 * - The plain page: a program by URL, an inline program and a gallery example each draw, in one
 *   page with one three.js (no "Multiple instances of Three.js" warning).
 * - The iframes: `runner.html?example=scene` and a share link's `#code=` play, framed, fitted.
 * - The Vite app: built by Vite from the guide's files, it contains exactly one copy of three.js
 *   and plays.
 * - `<kinema-player>`: frame, speed, loop, autoplay, controls, two independent players, reduced
 *   motion, removal (WebGL context lost, no frame action after it, re-adding works), errors.
 * Tests wait on events and page state, never for a fixed time.
 */
import { mkdirSync, readFileSync, readdirSync, rmSync, statSync, writeFileSync } from 'node:fs';
import { extname, join, normalize, resolve, sep } from 'node:path';
import { fileURLToPath } from 'node:url';
import { PNG } from 'pngjs';
import type { Browser, Frame, Page } from 'puppeteer';
import { build } from 'vite';
import { afterAll, beforeAll, describe, expect, inject, it } from 'vitest';
import { decodeSharedProgram } from '../../playground/src/shared/share-code.js';
import { EVENT_TIMEOUT, compareImages, launchBrowser, openPage } from './helpers.js';

const root = resolve(fileURLToPath(new URL('../..', import.meta.url)));
const playgroundDist = join(root, 'tests', 'e2e', '__output__', 'playground-dist');
const guidePath = join(root, 'docs', 'guide', 'embedding.md');
const SITE = inject('staticUrl').replace(/\/$/, '');
const hasPlayground = inject('playgroundUrl') !== '';

/** The guide's named snippets: `<!-- file: name -->` followed by a fenced block. */
function guideFiles(): Map<string, string> {
  const md = readFileSync(guidePath, 'utf8');
  const files = new Map<string, string>();
  const re = /<!-- file: ([^\s]+) -->\s*\n```(\w+)\n([\s\S]*?)\n```/g;
  for (let m = re.exec(md); m; m = re.exec(md)) files.set(m[1] as string, `${m[3] as string}\n`);
  return files;
}
const guide = guideFiles();
function snippet(name: string): string {
  const s = guide.get(name);
  if (s === undefined) throw new Error(`docs/guide/embedding.md has no snippet "${name}"`);
  return s;
}

const MIME: Record<string, string> = {
  '.html': 'text/html; charset=utf-8',
  '.js': 'text/javascript; charset=utf-8',
  '.map': 'application/json',
  '.json': 'application/json',
  '.css': 'text/css',
  '.png': 'image/png',
  '.svg': 'image/svg+xml',
  '.wasm': 'application/wasm',
};

/** Folders of the virtual site that map to folders on disk. */
const MOUNTS: readonly (readonly [string, string])[] = [
  ['/node_modules/@kinema/core/dist/', join(root, 'packages', 'core', 'dist')],
  ['/node_modules/@kinema/webgl/dist/', join(root, 'packages', 'webgl', 'dist')],
  ['/node_modules/three/', join(root, 'node_modules', 'three')],
  ['/playground/', playgroundDist],
];

function fromDisk(path: string, extra: readonly (readonly [string, string])[]): Buffer | null {
  for (const [prefix, dir] of [...extra, ...MOUNTS]) {
    if (!path.startsWith(prefix)) continue;
    const file = normalize(join(dir, path.slice(prefix.length)));
    if (!file.startsWith(dir + sep)) return null;
    try {
      return statSync(file).isFile() ? readFileSync(file) : null;
    } catch {
      return null;
    }
  }
  return null;
}

/** Serves `files` (path → text) and the mounts on {@link SITE} to `page`. */
async function serve(page: Page, files: ReadonlyMap<string, string>, extra: readonly (readonly [string, string])[] = []): Promise<void> {
  await page.setRequestInterception(true);
  page.on('request', (req) => {
    if (req.isInterceptResolutionHandled()) return;
    const url = new URL(req.url());
    if (url.origin !== SITE) {
      void req.continue();
      return;
    }
    const path = decodeURIComponent(url.pathname);
    if (path === '/favicon.ico') {
      void req.respond({ status: 204, body: '' });
      return;
    }
    const text = files.get(path);
    const body = text ?? fromDisk(path, extra);
    if (body === null) {
      void req.respond({ status: 404, contentType: 'text/plain', body: `not found: ${path}` });
      return;
    }
    void req.respond({ status: 200, contentType: MIME[extname(path)] ?? 'application/octet-stream', body, headers: { 'cache-control': 'no-store' } });
  });
}

let browser: Browser;
beforeAll(async () => {
  browser = await launchBrowser();
});
afterAll(async () => {
  await browser?.close();
});

it('has the packages built (tsc)', () => {
  expect(inject('packagesError')).toBe('');
});

/** A page that records console errors, page errors and three.js's multiple-instances warning. */
async function open(width = 1200, height = 900): Promise<{ page: Page; errors: string[]; warnings: string[] }> {
  const { page, errors } = await openPage(browser, width, height);
  const warnings: string[] = [];
  page.on('console', (m) => {
    if (m.type() === 'warn') warnings.push(m.text());
  });
  return { page, errors, warnings };
}

/** Waits for `<kinema-player id>` to have drawn its first frame (its `ready` promise). */
async function ready(page: Page, id: string): Promise<void> {
  await page.waitForFunction((i: string) => (document.getElementById(i) as { player?: unknown } | null)?.player != null, { timeout: EVENT_TIMEOUT, polling: 50 }, id);
}

/** Reads a property path of the element `id` (e.g. `player.frame`). */
function read<T>(page: Page, id: string, expr: string): Promise<T> {
  return page.evaluate(`(() => { const el = document.getElementById(${JSON.stringify(id)}); return ${expr}; })()`) as Promise<T>;
}

/** The element's drawing buffer as PNG bytes. */
async function pixels(target: Page | Frame, id: string): Promise<Buffer> {
  const url = (await target.evaluate(`document.getElementById(${JSON.stringify(id)}).stage.canvas.toDataURL('image/png')`)) as string;
  return Buffer.from(url.slice(url.indexOf(',') + 1), 'base64');
}

/** Pixels that differ from the top-left one: a blank canvas has none. */
function nonBlank(png: Buffer): number {
  const img = PNG.sync.read(png);
  const d = img.data;
  let n = 0;
  for (let i = 4; i < d.length; i += 4) {
    if (Math.abs((d[i] as number) - (d[0] as number)) + Math.abs((d[i + 1] as number) - (d[1] as number)) + Math.abs((d[i + 2] as number) - (d[2] as number)) > 24) n++;
  }
  return n;
}

const MULTIPLE = 'Multiple instances of Three.js';

describe('the guide (docs/guide/embedding.md), run verbatim', () => {
  it('has the snippets the guide promises', () => {
    expect([...guide.keys()].sort()).toEqual(['iframe.html', 'index.html', 'share.html', 'spin.js', 'vite-app/index.html', 'vite-app/main.js']);
  });

  it.runIf(hasPlayground)('plain page: a program by URL, an inline program and a gallery example play, with one three.js', async () => {
    const { page, errors, warnings } = await open();
    await serve(page, new Map([['/index.html', snippet('index.html')], ['/spin.js', snippet('spin.js')]]));
    await page.goto(`${SITE}/index.html`, { waitUntil: 'load' });
    for (const id of ['by-url', 'inline', 'gallery']) await ready(page, id);
    // By URL: autoplay + loop + controls.
    await page.waitForFunction(() => (document.getElementById('by-url') as unknown as { player: { frame: number } }).player.frame >= 3, { timeout: EVENT_TIMEOUT, polling: 50 });
    expect(await read(page, 'by-url', '[el.player.playing, el.player.repeat, el.shadowRoot.querySelector(".controls").hidden]')).toEqual([true, true, false]);
    // Inline: paused on its frame attribute.
    expect(await read(page, 'inline', '[el.player.frame, el.player.playing, el.player.length]')).toEqual([10, false, 31]);
    // Gallery: Scene, paused on frame 0, from the built playground's examples/scene.js.
    expect(await read(page, 'gallery', '[el.player.frame, el.player.playing]')).toEqual([0, false]);
    for (const id of ['by-url', 'inline', 'gallery']) expect(nonBlank(await pixels(page, id)), id).toBeGreaterThan(500);
    expect(warnings.filter((w) => w.includes(MULTIPLE))).toEqual([]);
    expect(await page.evaluate(() => (window as { __THREE__?: string }).__THREE__)).toBe('187');
    expect(errors).toEqual([]);
    await page.close();
  });

  it.runIf(hasPlayground)('iframes: runner.html?example=scene and a share link play standalone, fitted to the frame', async () => {
    // The share snippet's code is the editor's share code of a real program.
    const code = /#code=([^"&]+)/.exec(snippet('share.html'))?.[1] ?? '';
    const decoded = decodeSharedProgram(code);
    expect(decoded.ok && decoded.source.includes('export default function')).toBe(true);
    for (const [file, id] of [['iframe.html', 'scene'], ['share.html', 'shared']] as const) {
      const { page, errors } = await open();
      await serve(page, new Map([[`/${file}`, snippet(file)]]));
      await page.goto(`${SITE}/${file}`, { waitUntil: 'load' });
      const handle = await page.waitForSelector(`iframe#${id}`);
      const frame = await handle?.contentFrame();
      if (!frame) throw new Error(`${file}: no frame`);
      await frame.waitForFunction(() => document.documentElement.dataset['ready'] === 'true', { timeout: EVENT_TIMEOUT, polling: 50 });
      // It plays: the frame advances without any message from a parent editor.
      await frame.waitForFunction(() => ((window as { __kinemaRunner?: { stage: { player: { frame: number } | null } } }).__kinemaRunner?.stage.player?.frame ?? 0) >= 3, { timeout: EVENT_TIMEOUT, polling: 50 });
      const size = await frame.evaluate(() => {
        const c = document.querySelector('canvas') as HTMLCanvasElement;
        return [c.width, c.height, c.clientWidth, c.clientHeight];
      });
      expect(size, file).toEqual([480, 300, 480, 300]);
      const url = (await frame.evaluate(() => (document.querySelector('canvas') as HTMLCanvasElement).toDataURL('image/png'))) as string;
      expect(nonBlank(Buffer.from(url.slice(url.indexOf(',') + 1), 'base64')), file).toBeGreaterThan(500);
      expect(errors, file).toEqual([]);
      await page.close();
    }
  });

  it('Vite app: the guide\'s app builds with exactly one copy of three.js, and plays', async () => {
    const app = join(root, 'tests', 'e2e', '__output__', 'vite-app');
    rmSync(app, { recursive: true, force: true });
    mkdirSync(app, { recursive: true });
    writeFileSync(join(app, 'index.html'), snippet('vite-app/index.html'));
    writeFileSync(join(app, 'main.js'), snippet('vite-app/main.js'));
    writeFileSync(join(app, 'spin.js'), snippet('spin.js'));
    // The app also imports every entry point and three itself, as the issue's user did.
    writeFileSync(join(app, 'all.js'), "import * as core from '@kinema/core';\nimport * as webgl from '@kinema/webgl';\nimport * as element from '@kinema/webgl/element';\nimport * as THREE from 'three';\nwindow.__entries = [Object.keys(core).length, Object.keys(webgl).length, Object.keys(element).length, THREE.REVISION];\n");
    writeFileSync(join(app, 'main.js'), `${snippet('vite-app/main.js')}import './all.js';\n`);
    const outDir = join(app, 'dist');
    await build({ root: app, configFile: false, logLevel: 'warn', base: '/', build: { outDir, emptyOutDir: true, chunkSizeWarningLimit: 4000, rolldownOptions: { checks: { bundlerTimings: false } } } });
    const js = readdirSync(join(outDir, 'assets')).filter((f) => f.endsWith('.js'));
    const text = js.map((f) => readFileSync(join(outDir, 'assets', f), 'utf8')).join('\n');
    // three.js's core module holds the warning once per copy bundled.
    expect(text.split(MULTIPLE).length - 1).toBe(1);
    expect(text.includes('kinema-player')).toBe(true); // the element's module was not tree-shaken away

    const { page, errors, warnings } = await open();
    await serve(page, new Map(), [['/', outDir]]);
    await page.goto(`${SITE}/index.html`, { waitUntil: 'load' });
    await page.waitForFunction(() => document.querySelector('#app kinema-player') !== null, { timeout: EVENT_TIMEOUT });
    await page.evaluate(() => {
      (document.querySelector('#app kinema-player') as HTMLElement).id = 'mounted';
    });
    for (const id of ['mounted', 'declared']) {
      await ready(page, id);
      await page.waitForFunction((i: string) => (document.getElementById(i) as unknown as { player: { frame: number } }).player.frame >= 3, { timeout: EVENT_TIMEOUT, polling: 50 }, id);
      expect(nonBlank(await pixels(page, id)), id).toBeGreaterThan(500);
    }
    expect(await page.evaluate(() => (window as { __entries?: unknown[] }).__entries?.[3])).toBe('187');
    expect(warnings.filter((w) => w.includes(MULTIPLE))).toEqual([]);
    expect(errors).toEqual([]);
    await page.close();
  });
});

/** The guide's import map, for the element tests' own pages. */
const importMap = /<script type="importmap">[\s\S]*?<\/script>/.exec(snippet('index.html'))?.[0] ?? '';

/**
 * A test program of `n` frames (infinite when `n` is 0): a square moving left to right, whose
 * frame actions count themselves in `window.__calls[name]`; `throwAt` makes frame k throw.
 */
function program(name: string, n: number, throwAt = -1): string {
  return `
import { baseWith, linear, loopDropped, map, numberInterp, run, withTime, onReducedMotion } from '@kinema/core';
import * as THREE from 'three';
export default function (stage) {
  const scene = new THREE.Scene();
  scene.background = new THREE.Color(0x101010);
  const camera = new THREE.OrthographicCamera(-2, 2, 1.25, -1.25, 0.1, 10);
  camera.position.z = 5;
  const box = new THREE.Mesh(new THREE.PlaneGeometry(0.5, 0.5), new THREE.MeshBasicMaterial({ color: 0x33ccff }));
  scene.add(box);
  stage.show(scene, camera);
  window.__calls = window.__calls || {};
  window.__calls[${JSON.stringify(name)}] = 0;
  const x = linear(numberInterp, -1.5, 1.5);
  let k = 0;
  const actions = map(x, (v) => () => {
    window.__calls[${JSON.stringify(name)}]++;
    // Frames from throwAt on throw (a busy display may skip frames, so not only throwAt itself).
    if (${throwAt} >= 0 && v >= -1.5 + 3 * ${throwAt} / ${Math.max(1, n - 1)} - 1e-9) throw new Error('a late frame broke');
    box.position.set(v, 0, 0);
  });
  return run(withTime(${n === 0 ? 'loopDropped(actions)' : 'actions'}, stage.time), ${n === 0 ? 'baseWith(60)' : `baseWith(${n - 1})`});
}
`;
}

/** A page with the guide's import map, the element defined, and `body`; programs served at /p/<name>.js. */
async function elementPage(body: string, programs: Record<string, string> = {}, reduced = false): Promise<{ page: Page; errors: string[] }> {
  const { page, errors } = await open();
  if (reduced) await page.emulateMediaFeatures([{ name: 'prefers-reduced-motion', value: 'reduce' }]);
  const html = `<!doctype html><html><head><meta charset="utf-8">${importMap}<script type="module">import '@kinema/webgl/element';</script></head><body>${body}</body></html>`;
  const files = new Map<string, string>([['/t.html', html]]);
  for (const [k, v] of Object.entries(programs)) files.set(`/p/${k}.js`, v);
  await serve(page, files);
  await page.goto(`${SITE}/t.html`, { waitUntil: 'load' });
  return { page, errors };
}

/** Waits until `cond` (an expression over `el`, the element `id`) holds. */
async function until(page: Page, id: string, cond: string): Promise<void> {
  await page.waitForFunction(`(() => { const el = document.getElementById(${JSON.stringify(id)}); return !!(el && (${cond})); })()`, { timeout: EVENT_TIMEOUT, polling: 30 });
}

/** Resolves after `n` animation frames of the page (a wait on the browser's own events). */
function frames(page: Page, n: number): Promise<unknown> {
  return page.evaluate((k: number) => new Promise((ok) => {
    let left = k;
    const tick = (): void => {
      if (--left <= 0) ok(null);
      else requestAnimationFrame(tick);
    };
    requestAnimationFrame(tick);
  }), n);
}

describe('<kinema-player>', () => {
  it('frame: shows that frame paused; changing the attribute seeks; the pixels follow', async () => {
    const { page, errors } = await elementPage('<kinema-player id="a" src="/p/a.js" frame="5" width="320" height="200"></kinema-player>', { a: program('a', 30) });
    await ready(page, 'a');
    expect(await read(page, 'a', '[el.player.frame, el.player.playing, el.player.length]')).toEqual([5, false, 30]);
    const at5 = await pixels(page, 'a');
    expect(nonBlank(at5)).toBeGreaterThan(500);
    await page.evaluate(() => document.getElementById('a')?.setAttribute('frame', '25'));
    expect(await read(page, 'a', 'el.player.frame')).toBe(25);
    const at25 = await pixels(page, 'a');
    expect(compareImages(at5, at25).differing).toBeGreaterThan(500);
    await page.evaluate(() => document.getElementById('a')?.setAttribute('frame', '5'));
    expect(compareImages(await pixels(page, 'a'), at5).differing).toBe(0);
    // Past the end clamps to the last frame.
    await page.evaluate(() => document.getElementById('a')?.setAttribute('frame', '1000'));
    expect(await read(page, 'a', 'el.player.frame')).toBe(29);
    expect(errors).toEqual([]);
    await page.close();
  });

  it('autoplay, loop and speed: attributes set the player, and changes apply to the live one', async () => {
    const { page, errors } = await elementPage(
      '<kinema-player id="still" src="/p/p.js"></kinema-player>' +
        '<kinema-player id="once" src="/p/p.js" autoplay speed="4"></kinema-player>' +
        '<kinema-player id="looped" src="/p/p.js" autoplay loop speed="-2"></kinema-player>',
      { p: program('p', 12) },
    );
    for (const id of ['still', 'once', 'looped']) await ready(page, id);
    expect(await read(page, 'still', '[el.player.playing, el.player.repeat, el.player.speed]')).toEqual([false, false, 1]);
    expect(await read(page, 'once', '[el.player.repeat, el.player.speed]')).toEqual([false, 4]);
    expect(await read(page, 'looped', '[el.player.repeat, el.player.speed]')).toEqual([true, -2]);
    // Without loop a finite run plays to its last frame and stops there.
    await until(page, 'once', '!el.player.playing && el.player.frame === 11');
    // With loop (backwards at speed -2) it wraps and keeps playing: record the frames it shows.
    await page.evaluate(() => {
      const el = document.getElementById('looped') as unknown as { player: { on(e: 'frame', f: (k: number) => void): void } };
      const seen: number[] = [];
      (window as { __seen?: number[] }).__seen = seen;
      el.player.on('frame', (k) => seen.push(k));
    });
    await page.waitForFunction(() => {
      const s = (window as { __seen?: number[] }).__seen ?? [];
      return s.some((k, i) => i > 0 && k > (s[i - 1] as number)); // a wrap from frame 0 to the end
    }, { timeout: EVENT_TIMEOUT, polling: 30 });
    expect(await read(page, 'looped', 'el.player.playing')).toBe(true);
    // Live changes.
    await page.evaluate(() => {
      const el = document.getElementById('still') as HTMLElement;
      el.setAttribute('speed', '3');
      el.setAttribute('loop', '');
      el.setAttribute('autoplay', '');
    });
    expect(await read(page, 'still', '[el.player.speed, el.player.repeat, el.player.playing]')).toEqual([3, true, true]);
    await page.evaluate(() => document.getElementById('still')?.removeAttribute('loop'));
    expect(await read(page, 'still', 'el.player.repeat')).toBe(false);
    expect(errors).toEqual([]);
    await page.close();
  });

  it('controls: play/pause button and scrubber drive the player, and show its frame', async () => {
    const { page, errors } = await elementPage('<kinema-player id="c" src="/p/c.js" controls loop></kinema-player><kinema-player id="n" src="/p/c.js"></kinema-player>', { c: program('c', 40) });
    await ready(page, 'c');
    await ready(page, 'n');
    expect(await read(page, 'n', 'el.shadowRoot.querySelector(".controls").hidden')).toBe(true);
    expect(await read(page, 'c', '[el.shadowRoot.querySelector(".controls").hidden, el.shadowRoot.querySelector("input").max, el.shadowRoot.querySelector("output").textContent]')).toEqual([false, '39', '0 / 39']);
    // The scrubber seeks (and pauses).
    await page.evaluate(() => {
      const input = (document.getElementById('c') as HTMLElement).shadowRoot?.querySelector('input') as HTMLInputElement;
      input.value = '17';
      input.dispatchEvent(new Event('input'));
    });
    expect(await read(page, 'c', '[el.player.frame, el.player.playing, el.shadowRoot.querySelector("output").textContent]')).toEqual([17, false, '17 / 39']);
    // The button plays, then pauses; its label follows.
    await page.evaluate(() => ((document.getElementById('c') as HTMLElement).shadowRoot?.querySelector('button') as HTMLButtonElement).click());
    expect(await read(page, 'c', '[el.player.playing, el.shadowRoot.querySelector("button").getAttribute("aria-label")]')).toEqual([true, 'Pause']);
    await until(page, 'c', 'el.player.frame !== 17');
    await until(page, 'c', 'el.shadowRoot.querySelector("input").value === String(el.player.frame)');
    await page.evaluate(() => ((document.getElementById('c') as HTMLElement).shadowRoot?.querySelector('button') as HTMLButtonElement).click());
    expect(await read(page, 'c', '[el.player.playing, el.shadowRoot.querySelector("button").getAttribute("aria-label")]')).toEqual([false, 'Play']);
    // Removing the attribute hides them.
    await page.evaluate(() => document.getElementById('c')?.removeAttribute('controls'));
    expect(await read(page, 'c', 'el.shadowRoot.querySelector(".controls").hidden')).toBe(true);
    expect(errors).toEqual([]);
    await page.close();
  });

  it('two on one page are independent: own canvas, stage and player', async () => {
    const { page, errors } = await elementPage('<kinema-player id="a" src="/p/t.js" autoplay loop></kinema-player><kinema-player id="b" src="/p/t.js" frame="20"></kinema-player>', { t: program('t', 60) });
    await ready(page, 'a');
    await ready(page, 'b');
    expect(await page.evaluate(() => {
      const [a, b] = ['a', 'b'].map((i) => document.getElementById(i) as unknown as { stage: { canvas: unknown; renderer: unknown }; player: unknown });
      return [a?.stage.canvas !== b?.stage.canvas, a?.stage.renderer !== b?.stage.renderer, a?.player !== b?.player];
    })).toEqual([true, true, true]);
    const b20 = await pixels(page, 'b');
    await until(page, 'a', 'el.player.frame >= 5');
    expect(await read(page, 'b', '[el.player.frame, el.player.playing]')).toEqual([20, false]);
    expect(compareImages(await pixels(page, 'b'), b20).differing).toBe(0);
    // Pausing a does not touch b; playing b does not touch a.
    await page.evaluate(() => {
      const a = document.getElementById('a') as unknown as { player: { pause(): void; seek(k: number): void } };
      a.player.pause();
      a.player.seek(20);
      (document.getElementById('b') as unknown as { player: { play(): void } }).player.play();
    });
    await until(page, 'b', 'el.player.frame >= 24');
    expect(await read(page, 'a', '[el.player.frame, el.player.playing]')).toEqual([20, false]);
    // Same program, same frame: a at 20 is b's frame 20.
    expect(compareImages(await pixels(page, 'a'), b20).differing).toBe(0);
    expect(errors).toEqual([]);
    await page.close();
  });

  it('reduced motion: no autoplay; a still frame (the end state, or the frame attribute), or the program\'s own reduced form', async () => {
    const reducedProgram = program('r', 30).replace(
      'return run(withTime(actions, stage.time), baseWith(29));',
      // Its own reduced form: frame 7 of the motion, held.
      'return run(withTime(onReducedMotion(actions, map(linear(numberInterp, 0, 0), () => () => { window.__calls.r++; box.position.set(-1.5 + 3 * 7 / 29, 0, 0); })), stage.time), baseWith(29));',
    );
    expect(reducedProgram).toContain('onReducedMotion(actions');
    const body = '<kinema-player id="end" src="/p/p.js" autoplay loop></kinema-player><kinema-player id="at" src="/p/p.js" autoplay frame="12"></kinema-player><kinema-player id="own" src="/p/r.js" autoplay></kinema-player>';
    const progs = { p: program('p', 30), r: reducedProgram };
    const { page, errors } = await elementPage(body, progs, true);
    for (const id of ['end', 'at', 'own']) await ready(page, id);
    expect(await read(page, 'end', '[el.player.playing, el.player.reducedMotion]')).toEqual([false, true]);
    expect(await read(page, 'at', '[el.player.playing, el.player.reducedMotion]')).toEqual([false, true]);
    expect(await read(page, 'own', '[el.player.playing, el.player.reducedMotion]')).toEqual([false, true]);
    const reduced = { end: await pixels(page, 'end'), at: await pixels(page, 'at'), own: await pixels(page, 'own') };
    expect(await page.evaluate(() => window.matchMedia('(prefers-reduced-motion: reduce)').matches)).toBe(true);
    // The same pages without reduced motion, sought to the frames the reduced forms show.
    const normal = await elementPage(body.replaceAll(' autoplay', ''), progs, false);
    for (const id of ['end', 'at', 'own']) await ready(normal.page, id);
    for (const [id, k] of [['end', 29], ['at', 12], ['own', 7]] as const) {
      await normal.page.evaluate((i: string, f: number) => (document.getElementById(i) as unknown as { player: { seek(f: number): void } }).player.seek(f), id, k);
      expect(await read(normal.page, id, 'el.player.reducedMotion')).toBe(false);
      const seen = await pixels(normal.page, id);
      if (compareImages(reduced[id], seen).differing !== 0) {
        writeFileSync(join(root, 'tests', 'e2e', '__output__', `reduced-${id}.png`), reduced[id]);
        writeFileSync(join(root, 'tests', 'e2e', '__output__', `reduced-${id}.expected.png`), seen);
      }
      expect(compareImages(reduced[id], seen).differing, id).toBe(0);
    }
    expect(compareImages(reduced.end, reduced.at).differing).toBeGreaterThan(100);
    expect(errors).toEqual([]);
    expect(normal.errors).toEqual([]);
    await page.close();
    await normal.page.close();
  });

  it('removal releases everything: context lost, no frame action after it; re-adding plays again', async () => {
    const { page, errors } = await elementPage('<kinema-player id="r" src="/p/r.js" autoplay loop></kinema-player>', { r: program('r', 0) });
    await ready(page, 'r');
    await page.waitForFunction(() => ((window as { __calls?: Record<string, number> }).__calls?.['r'] ?? 0) >= 5, { timeout: EVENT_TIMEOUT, polling: 30 });
    const lost = await page.evaluate(() => {
      const el = document.getElementById('r') as unknown as HTMLElement & { stage: { canvas: HTMLCanvasElement; renderer: { getContext(): WebGLRenderingContext } } };
      const canvas = el.stage.canvas;
      const gl = el.stage.renderer.getContext();
      (window as { __old?: unknown }).__old = { canvas, gl };
      const event = new Promise<boolean>((ok) => canvas.addEventListener('webglcontextlost', () => ok(true), { once: true }));
      el.remove();
      return event.then((e) => [e, gl.isContextLost(), canvas.isConnected]);
    });
    expect(lost).toEqual([true, true, false]);
    const callsAtRemoval = await page.evaluate(() => (window as { __calls?: Record<string, number> }).__calls?.['r']);
    await frames(page, 20);
    expect(await page.evaluate(() => (window as { __calls?: Record<string, number> }).__calls?.['r'])).toBe(callsAtRemoval);
    expect(errors).toEqual([]);
    await page.close();
  });

  it('re-adding a removed element loads it again on a new canvas', async () => {
    const { page, errors } = await elementPage('<kinema-player id="r" src="/p/r.js" autoplay loop></kinema-player>', { r: program('r', 0) });
    await ready(page, 'r');
    const first = await page.evaluate(() => {
      const el = document.getElementById('r') as unknown as HTMLElement & { stage: { canvas: HTMLCanvasElement } };
      (window as { __first?: HTMLCanvasElement }).__first = el.stage.canvas;
      el.remove();
      (window as { __el?: HTMLElement }).__el = el;
      return [(el as unknown as { player: unknown }).player, (el as unknown as { stage: unknown }).stage];
    });
    expect(first).toEqual([null, null]);
    await page.evaluate(() => document.body.append((window as unknown as { __el: HTMLElement }).__el));
    await ready(page, 'r');
    await until(page, 'r', 'el.player.frame >= 3 && el.player.playing');
    expect(await page.evaluate(() => {
      const el = document.getElementById('r') as unknown as { stage: { canvas: HTMLCanvasElement; renderer: { getContext(): WebGLRenderingContext } } };
      return [el.stage.canvas !== (window as unknown as { __first: HTMLCanvasElement }).__first, el.stage.renderer.getContext().isContextLost()];
    })).toEqual([true, false]);
    expect(nonBlank(await pixels(page, 'r'))).toBeGreaterThan(500);
    expect(errors).toEqual([]);
    await page.close();
  });

  it('inline programs (text content or <script type="text/kinema">) and mountPlayer({ code }) run as blob: modules through the import map', async () => {
    const code = program('i', 20);
    const { page, errors } = await elementPage(
      `<kinema-player id="text" frame="3">${code}</kinema-player><kinema-player id="script" frame="3"><script type="text/kinema">${code}</script></kinema-player><div id="host"></div>`,
    );
    await ready(page, 'text');
    await ready(page, 'script');
    // A string, so that the test's own transform leaves the page's import() alone.
    await page.evaluate(`import('@kinema/webgl/element').then(({ mountPlayer }) => { mountPlayer(document.getElementById('host'), { code: ${JSON.stringify(code)}, frame: 3 }).id = 'mounted'; })`);
    await ready(page, 'mounted');
    const a = await pixels(page, 'text');
    expect(nonBlank(a)).toBeGreaterThan(500);
    expect(compareImages(await pixels(page, 'script'), a).differing).toBe(0);
    expect(compareImages(await pixels(page, 'mounted'), a).differing).toBe(0);
    expect(errors).toEqual([]);
    await page.close();
  });

  it('errors: a missing module, a program that throws while building or in a frame: a message in the element and an error event, nothing uncaught', async () => {
    const building = 'export default function () { throw new Error("no scene today"); }';
    const { page, errors } = await open();
    const html = `<!doctype html><html><head><meta charset="utf-8">${importMap}<script>
      window.__errors = [];
      document.addEventListener('error', (e) => { if (e.target.localName === 'kinema-player') window.__errors.push([e.target.id, e.detail.error.message]); }, true);
    </script><script type="module">import '@kinema/webgl/element';</script></head><body>
      <kinema-player id="missing" src="/p/missing.js"></kinema-player>
      <kinema-player id="build" src="/p/build.js"></kinema-player>
      <kinema-player id="nodefault" src="/p/nodefault.js"></kinema-player>
      <kinema-player id="frame" src="/p/frame.js" frame="2" autoplay></kinema-player>
      <kinema-player id="empty"></kinema-player>
    </body></html>`;
    await serve(page, new Map([['/t.html', html], ['/p/build.js', building], ['/p/nodefault.js', 'export const x = 1;'], ['/p/frame.js', program('f', 10, 6)]]));
    await page.goto(`${SITE}/t.html`, { waitUntil: 'load' });
    await page.waitForFunction(() => ((window as { __errors?: unknown[] }).__errors ?? []).length >= 5, { timeout: 60_000, polling: 50 }).catch(async (e: unknown) => {
      throw new Error(`errors seen: ${JSON.stringify(await page.evaluate(() => (window as { __errors?: unknown[] }).__errors))}; console: ${JSON.stringify(errors)}`, { cause: e });
    });
    const got = new Map(await page.evaluate(() => (window as unknown as { __errors: [string, string][] }).__errors));
    expect(got.get('missing')).toMatch(/^<kinema-player>: src "\/p\/missing.js" failed to load/);
    expect(got.get('build')).toBe('<kinema-player>: src "/p/build.js" failed while building: no scene today');
    expect(got.get('nodefault')).toMatch(/^<kinema-player>: src "\/p\/nodefault.js" must export a default function/);
    expect(got.get('frame')).toBe('<kinema-player>: a frame of the program threw: a late frame broke');
    expect(got.get('empty')).toMatch(/^<kinema-player>: no program/);
    // Shown in the element; the frame that threw paused its player on that frame.
    for (const id of got.keys()) expect(await read(page, id, 'el.shadowRoot.querySelector(".error").hidden === false && el.shadowRoot.querySelector(".error").textContent === el.error.message'), id).toBe(true);
    expect(await read(page, 'frame', 'el.player.playing')).toBe(false);
    expect(await read(page, 'frame', 'el.player.frame')).toBeGreaterThanOrEqual(6);
    // The only console error is the browser's own 404 report; nothing uncaught.
    expect(errors.filter((e) => !/404|Failed to load resource|Failed to fetch dynamically imported module/.test(e))).toEqual([]);
    await page.close();
  });
});
