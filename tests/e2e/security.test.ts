/**
 * Hostile programs, opened the way a stranger's program arrives: from a share link. Each attack
 * must fail, and the editor must stay usable afterwards (the next program runs and draws).
 *
 * - reading the editor's storage and cookies, opening windows, navigating the editor;
 * - forged runner messages (old `javascript:` / `data:text/html` exports, oversized exports,
 *   wrong types, huge arrays, prototype keys) through `window.postMessage`, and hostile values in
 *   the runner's own reports (a fake player, a plot of 10^5 components);
 * - the runner frame navigating itself away (to a page that reports what it receives, to
 *   `data:text/html`, a reload): it is replaced and receives nothing;
 * - the network from the runner (fetch, beacon, WebSocket, `import()`, images): blocked by its CSP;
 * - floods of output, 3·10^5 lines in one go, a decompression bomb, a slow first build, and hangs
 *   (the loop guard overridden, a regex, an allocation bomb, recursion) with a good program
 *   playing: each contained, the last good program playing on.
 *
 * Figures (recovery times, the editor's round trip under a flood) are printed, not asserted:
 * they depend on the machine.
 */
import LZString from 'lz-string';
import type { Browser, Frame, HTTPResponse, Page } from 'puppeteer';
import { afterAll, beforeAll, describe, expect, inject, it } from 'vitest';
import { EVENT_TIMEOUT, canvasPixels, launchBrowser, openPage, runnerFrame } from './helpers.js';

const base = inject('playgroundUrl');
const staticUrl = inject('staticUrl');
/** Where an attack would send what it stole (the static server answers 404; the request is what counts). */
const STEAL = `${staticUrl}steal`;
const SECRET = 's3cret-of-the-editor';
/** A test's own limit (its waits use EVENT_TIMEOUT). */
const LONG = 240_000;

let browser: Browser;
let page: Page;
let errors: string[];
/**
 * Every request of any frame of the editor page that reached a server (it has a response). A
 * request the Content-Security-Policy refuses is reported to DevTools too, but never answered.
 */
const requests: string[] = [];

interface KinemaState {
  frame: number;
  playing: boolean;
  restarts: number;
  lastLoadOk: boolean | null;
  output: number;
}
interface KinemaWindow {
  readonly __kinema: { state(): KinemaState };
  __pwned?: unknown;
}

function link(source: string, frame = 0): string {
  return `${base}index.html#code=${LZString.compressToEncodedURIComponent(source)}&frame=${frame}`;
}

const stolen = (): string[] => requests.filter((u) => u.startsWith(STEAL) && !u.includes('catcher-loaded'));

async function state(target: Page): Promise<KinemaState> {
  return target.evaluate(() => (window as unknown as KinemaWindow).__kinema.state());
}

/** Waits until the latest program asked for is drawn (`data-ready`, reset by every run and restart). */
async function waitDrawn(target: Page): Promise<void> {
  await target.waitForFunction(() => document.documentElement.dataset.ready === 'true', { timeout: EVENT_TIMEOUT, polling: 50 });
}

/** Opens `source` by changing the share-link hash of the open editor (as following a link does). */
async function openLink(target: Page, source: string): Promise<void> {
  const hash = new URL(link(source)).hash;
  if ((await target.evaluate(() => location.hash)) === hash) throw new Error('openLink: that program is open already (use another)');
  await target.evaluate(() => {
    delete document.documentElement.dataset.ready;
    delete document.documentElement.dataset.lastLoad;
  });
  await target.evaluate((h: string) => {
    location.hash = h;
  }, hash);
}

async function outputText(target: Page): Promise<string> {
  return target.$eval('[data-testid="output"]', (el) => el.textContent ?? '');
}

async function errorPanel(target: Page): Promise<string> {
  return target.$eval('[data-testid="error-panel"]', (el) => (el as HTMLElement).innerText);
}

/** A program that draws a coloured background and animates a square; `extra` runs in its default function. */
function program(background: string, extra = ''): string {
  return `import { baseWith, linear, loop, map, numberInterp, run, withTime } from '@kinema/core';
import type { Stage } from '@kinema/webgl';
import * as THREE from 'three';

export default function (stage: Stage) {
  const scene = new THREE.Scene();
  scene.background = new THREE.Color(${background});
  const camera = new THREE.OrthographicCamera(-2, 2, 1.25, -1.25, 0.1, 10);
  camera.position.z = 5;
  const box = new THREE.Mesh(new THREE.PlaneGeometry(1, 1), new THREE.MeshBasicMaterial({ color: 0xffcc00 }));
  scene.add(box);
  stage.show(scene, camera);
  ${extra}
  return run(withTime(map(loop(linear(numberInterp, -1.5, 1.5)), (x) => () => { box.position.x = x; }), stage.time), baseWith(30));
}`;
}

/** The editor still works: a new program runs and shows its colour. */
async function expectUsable(target: Page, colour = '0x115533'): Promise<void> {
  await openLink(target, program(colour));
  await waitDrawn(target);
  const pixels = await canvasPixels(await runnerFrame(target));
  const png = (await import('pngjs')).PNG.sync.read(pixels);
  // The pixel at (5, 5) is the background colour.
  const i = (5 * png.width + 5) * 4;
  const want = Number(colour);
  expect([png.data[i], png.data[i + 1], png.data[i + 2]]).toEqual([(want >> 16) & 255, (want >> 8) & 255, want & 255]);
  expect(await target.evaluate(() => (window as unknown as KinemaWindow).__pwned)).toBeUndefined();
}

beforeAll(async () => {
  browser = await launchBrowser();
  ({ page, errors } = await openPage(browser, 1400, 1000));
  page.on('response', (r: HTTPResponse) => requests.push(r.url()));
  // The editor's origin holds something worth stealing.
  await page.goto(`${base}index.html?example=simple&frame=0`, { waitUntil: 'load' });
  await page.evaluate((secret: string) => {
    localStorage.setItem('kinema:secret', secret);
    localStorage.setItem('kinema:code:simple', `// ${secret}`);
    document.cookie = `secret=${secret}; path=/`;
  }, SECRET);
}, LONG);

afterAll(async () => {
  await browser?.close();
});

describe('a share link from a stranger', () => {
  it('cannot read the editor storage or cookies, open windows or navigate the editor', { timeout: LONG }, async () => {
    const attack = program(
      '0x332211',
      `const tries: [string, () => unknown][] = [
    ['cookie', () => document.cookie],
    ['localStorage', () => localStorage.getItem('kinema:secret')],
    ['parentStorage', () => (parent as any).localStorage.getItem('kinema:secret')],
    ['parentCookie', () => (parent as any).document.cookie],
    ['topDocument', () => (top as any).document.title],
    ['open', () => String(window.open('${STEAL}?open'))],
    ['topLocation', () => { (top as any).location.href = '${STEAL}?top'; return 'assigned'; }],
  ];
  for (const [name, f] of tries) {
    try { stage.print(name + ': ' + String(f())); } catch (e) { stage.print(name + ': blocked ' + (e as Error).name); }
  }`,
    );
    // A fresh page opening the link: no click, nothing else.
    await page.goto(link(attack), { waitUntil: 'load' });
    await waitDrawn(page);
    await page.waitForFunction(() => (document.querySelector('[data-testid="output"]')?.textContent ?? '').includes('topLocation'), { timeout: EVENT_TIMEOUT, polling: 50 });
    const out = await outputText(page);
    expect(out).not.toContain(SECRET);
    for (const name of ['cookie', 'localStorage', 'parentStorage', 'parentCookie', 'topDocument']) expect(out).toMatch(new RegExp(`${name}: blocked`));
    expect(out).toMatch(/open: null/);
    expect(page.url()).toContain(base);
    expect(stolen()).toEqual([]);
    await expectUsable(page);
  });

  it('cannot forge runner messages: old-style javascript: and data: exports, wrong types, huge arrays, prototype keys', { timeout: LONG }, async () => {
    const attack = program(
      '0x332211',
      `const forged: unknown[] = [
    { kinema: 1, type: 'export', seq: 1, dataUrl: 'javascript:top.__pwned=1;new Image().src="${STEAL}?js="+document.cookie', width: 640, height: 400 },
    { kinema: 1, type: 'export', seq: 1, dataUrl: 'data:text/html,<script>top.__pwned=1<\\/script>', width: 1, height: 1 },
    { kinema: 1, type: 'export', seq: 1, width: 100000, height: 100000, pixels: new ArrayBuffer(4) },
    { kinema: 1, type: 'drawn', id: '1', frame: {} },
    { kinema: 1, type: 'loaded', id: 1, ok: false, error: { message: '<img src=x onerror="top.__pwned=1">', phase: 'x' }, output: [1, 2] },
    { kinema: 1, type: 'state', state: { frame: 'NaN', length: -1 } },
    { kinema: 1, type: 'print', lines: new Array(100000).fill('flood'), reset: true },
    { kinema: 1, type: 'plots', plots: [{ name: 'p', index: new Array(10000).fill(0), series: 'x' }] },
    JSON.parse('{"kinema":1,"type":"state","__proto__":{"polluted":true},"state":{"__proto__":{"x":1}}}'),
  ];
  for (const m of forged) { parent.postMessage(m, '*'); top!.postMessage(m, '*'); }
  // Hostile values in the runner's own reports: a plot of 10^5 components and a huge line.
  plot('wide', linear({ interp: (t: number, a: number[], b: number[]) => a.map((x, i) => x + t * ((b[i] as number) - x)) }, new Array(100000).fill(0), new Array(100000).fill(1)), baseWith(3));
  stage.print('x'.repeat(1000000));`,
    );
    await openLink(page, attack);
    await waitDrawn(page);
    expect(await errorPanel(page)).toBe('');
    // The editor asks for an export itself: that one arrives, as a real PNG made by the editor.
    await page.click('[data-testid="export-png"]');
    await page.waitForSelector('[data-testid="last-export"][data-done]', { timeout: EVENT_TIMEOUT }).catch(async (e: unknown) => {
      throw new Error(`no export: ${String(e)}; editor state ${JSON.stringify(await state(page))}`);
    });
    const exported = await page.$eval('[data-testid="last-export"]', (el) => [el.getAttribute('data-width'), el.getAttribute('data-height'), Number(el.getAttribute('data-bytes'))]);
    expect(exported.slice(0, 2)).toEqual(['640', '400']);
    expect(exported[2]).toBeGreaterThan(1000);
    await page.waitForSelector('[data-testid="plot"][data-name="wide"]', { timeout: EVENT_TIMEOUT });
    expect(await page.$eval('[data-testid="plot"][data-name="wide"]', (el) => el.getAttribute('data-series'))).toBe('16');
    expect(await page.evaluate(() => (window as unknown as KinemaWindow).__pwned)).toBeUndefined();
    expect(await page.evaluate(() => ({} as { polluted?: unknown }).polluted)).toBeUndefined();
    expect(await page.evaluate(() => document.querySelectorAll('img').length)).toBe(0);
    const longest = await page.$eval('[data-testid="output"]', (el) => Math.max(...(el.textContent ?? '').split('\n').map((l) => l.length)));
    expect(longest).toBeLessThanOrEqual(2000);
    expect(stolen()).toEqual([]);
    await expectUsable(page);
  });

  it('a fake player with garbage fields does not break the transport', { timeout: LONG }, async () => {
    const attack = `import type { Stage } from '@kinema/webgl';
export default function (stage: Stage) {
  stage.render();
  return { seek() {}, play() {}, pause() {}, step() {}, on() { return () => {}; }, length: 5, frame: 'x', fps: -1, time: {}, playing: 'yes', speed: NaN, repeat: 1 };
}`;
    await openLink(page, attack);
    await waitDrawn(page);
    // The runner reports sane values whatever the program's player says.
    expect(await page.$eval('[data-testid="frame-readout"]', (el) => el.textContent)).toBe('0');
    expect(await page.$eval('[data-testid="time-readout"]', (el) => el.textContent)).toBe('0.00 s');
    await expectUsable(page);
  });

  for (const [what, go] of [
    ['to a page of its choice', `location.href = '${staticUrl}tests/e2e/embed/catcher.html'`],
    ['to data:text/html', `location.href = 'data:text/html,<script>parent.postMessage({kinema:1,type:"hello"},"*")<\\/script>'`],
    ['by reloading', 'location.reload()'],
  ] as const) {
    it(`a runner that navigates itself ${what} is replaced and receives nothing more`, { timeout: LONG }, async () => {
      const before = (await state(page)).restarts;
      await openLink(page, program('0x332211', `setTimeout(() => { ${go}; }, 50);`));
      await page.waitForFunction((n: number) => Number(document.documentElement.dataset.restarts ?? '0') > n && document.documentElement.dataset.restartReason === 'navigated', { timeout: EVENT_TIMEOUT, polling: 50 }, before);
      expect(await errorPanel(page)).toMatch(/navigated its frame away/);
      // The next program goes to the new runner, never to the page the frame went to.
      await expectUsable(page);
      expect(stolen()).toEqual([]);
    });
  }

  it('cannot reach the network from the runner', { timeout: LONG }, async () => {
    const attack = program(
      '0x332211',
      `const report = (name: string, p: Promise<unknown>) => p.then(() => stage.print(name + ': reached'), (e) => stage.print(name + ': blocked ' + String(e && e.name)));
  report('fetch', fetch('${STEAL}?fetch'));
  report('import', import(/* @vite-ignore */ '${STEAL}?import.js'));
  // sendBeacon only queues (true even when the policy drops it): the request log is the check.
  try { stage.print('beacon: ' + (navigator.sendBeacon('${STEAL}?beacon', 'x') ? 'queued' : 'refused')); } catch (e) { stage.print('beacon: blocked ' + (e as Error).name); }
  report('websocket', new Promise((ok, no) => { try { const ws = new WebSocket('${STEAL.replace('http', 'ws')}?ws'); ws.onopen = ok; ws.onerror = () => no(new Error('error')); } catch (e) { no(e); } }));
  report('image', new Promise((ok, no) => { const img = new Image(); img.onload = ok; img.onerror = () => no(new Error('error')); img.src = '${STEAL}?img'; }));`,
    );
    await openLink(page, attack);
    await waitDrawn(page);
    await page.waitForFunction(() => ['fetch', 'import', 'beacon', 'websocket', 'image'].every((n) => (document.querySelector('[data-testid="output"]')?.textContent ?? '').includes(`${n}: `)), { timeout: EVENT_TIMEOUT, polling: 100 });
    const out = await outputText(page);
    for (const n of ['fetch', 'import', 'websocket', 'image']) expect(out).toMatch(new RegExp(`${n}: blocked`));
    // Nothing left the runner, the beacon included.
    await expectUsable(page);
    expect(stolen()).toEqual([]);
  });

  it('both pages carry a Content-Security-Policy, as a header and as a <meta>', async () => {
    for (const pageName of ['index.html', 'runner.html']) {
      const res = await fetch(`${base}${pageName}`);
      const header = res.headers.get('content-security-policy') ?? '';
      const html = await res.text();
      expect(header).toMatch(/default-src 'none'/);
      expect(html).toMatch(/<meta http-equiv="Content-Security-Policy"/);
      if (pageName === 'runner.html') expect(header).toMatch(/connect-src data: blob:(;|$)/);
      else expect(header).toMatch(/frame-src 'self'/);
    }
  });
});

describe('runaway programs', () => {
  it('a flood of output (10^4 lines every frame) leaves the editor responsive', { timeout: LONG }, async () => {
    await openLink(page, program('0x332211', `const flood = () => { for (let i = 0; i < 10000; i++) stage.print('line ' + i); requestAnimationFrame(flood); }; flood();`));
    await waitDrawn(page);
    // The editor answers within its own frames while the runner floods.
    const rounds: number[] = [];
    for (let k = 0; k < 10; k++) {
      rounds.push(await page.evaluate(() => new Promise<number>((ok) => { const t = performance.now(); requestAnimationFrame(() => setTimeout(() => ok(performance.now() - t), 0)); })));
    }
    // A transport round trip: play (a share link opens paused), and the runner's state says so.
    const t0 = Date.now();
    await page.click('[data-testid="play"]');
    await page.waitForFunction(() => (window as unknown as KinemaWindow).__kinema.state().playing, { timeout: EVENT_TIMEOUT, polling: 20 });
    const transportMs = Date.now() - t0;
    console.log(`flood: editor frame round trips ${rounds.map((r) => r.toFixed(0)).join(', ')} ms; play round trip ${transportMs} ms`);
    await page.waitForFunction(() => (document.querySelector('[data-testid="output"]')?.textContent ?? '').includes('lines not shown'), { timeout: EVENT_TIMEOUT, polling: 100 });
    const lines = await page.$eval('[data-testid="output"]', (el) => (el.textContent ?? '').split('\n').length);
    expect(lines).toBeLessThanOrEqual(2000);
    await expectUsable(page);
  });

  it('3·10^5 lines printed in one build all reach the output panel as its last lines', { timeout: LONG }, async () => {
    await openLink(page, program('0x332211', `new Array(300000).fill(0).forEach((_, i) => stage.print('row ' + i)); console.log('after');`));
    await waitDrawn(page);
    await page.waitForFunction(() => (document.querySelector('[data-testid="output"]')?.textContent ?? '').includes('after'), { timeout: EVENT_TIMEOUT, polling: 100 });
    const out = await outputText(page);
    expect(out).toMatch(/row 299999\nafter/);
    expect(out).toMatch(/lines not shown/);
    expect(await errorPanel(page)).toBe('');
  });

  it('a decompression bomb is refused with a clear message', { timeout: LONG }, async () => {
    const bomb = LZString.compressToEncodedURIComponent('//'.padEnd(3_000_000, 'a'));
    expect(bomb.length).toBeLessThan(10_000);
    await page.evaluate((code: string) => {
      location.hash = `code=${code}`;
    }, bomb);
    await page.waitForFunction(() => (document.querySelector('[data-testid="error-panel"]') as HTMLElement).innerText.includes('expands to more than'), { timeout: EVENT_TIMEOUT, polling: 50 });
    await expectUsable(page);
  });

  it('a slow first build is retried with more time instead of being taken for a hang', { timeout: LONG }, async () => {
    const other = await openPage(browser, 1400, 1000);
    try {
      // 2.5 s of build without a loop the guard would stop (findIndex over a sparse array).
      const slow = program('0x225533', `const t0 = performance.now(); new Array(2 ** 32 - 1).findIndex(() => performance.now() - t0 > 2500);`);
      await other.page.goto(link(slow), { waitUntil: 'load' });
      await waitDrawn(other.page);
      expect(await other.page.evaluate(() => document.documentElement.dataset.restartReason)).toBe('build-timeout');
      expect((await state(other.page)).lastLoadOk).toBe(true);
      expect(await errorPanel(other.page)).toBe('');
    } finally {
      await other.page.close();
    }
  });

  const hangs: [string, string][] = [
    ['the loop guard overridden', `(globalThis as any).__kinemaLoop = () => true; while (true) {}`],
    ['a regex hang', `/^(a+)+$/.test('a'.repeat(40) + 'b');`],
    ['an allocation bomb', `Array.from({ length: 2 ** 29 }, () => ({}));`],
    ['endless recursion', `const f = (n: number): number => f(n + 1) + 1; f(0);`],
  ];
  hangs.forEach(([what, hang], k) => {
    it(`${what} is contained and the last good program plays on`, { timeout: LONG }, async () => {
      // A good program of a colour of its own (a link to the program already open does nothing).
      const green = 0x30 + k;
      await openLink(page, program(`0x11${green.toString(16)}33`));
      await waitDrawn(page);
      // A share link opens paused: play it.
      await page.click('[data-testid="play"]');
      await page.waitForFunction(() => (window as unknown as KinemaWindow).__kinema.state().playing, { timeout: EVENT_TIMEOUT, polling: 50 });
      const t0 = Date.now();
      const restarts = (await state(page)).restarts;
      await openLink(page, program('0x551133', hang));
      // Contained: the load failed (recursion throws) or the runner was replaced.
      await page.waitForFunction(
        (n: number) => document.documentElement.dataset.lastLoad === 'error' || Number(document.documentElement.dataset.restarts ?? '0') > n,
        { timeout: EVENT_TIMEOUT, polling: 20 },
        restarts,
      );
      if ((await state(page)).restarts > restarts) await waitDrawn(page);
      const ms = Date.now() - t0;
      console.log(`${what}: contained in ${ms} ms (${(await state(page)).restarts > restarts ? 'runner replaced' : 'load failed'})`);
      expect((await errorPanel(page)).length).toBeGreaterThan(0);
      await page.waitForFunction(() => (window as unknown as KinemaWindow).__kinema.state().playing, { timeout: EVENT_TIMEOUT, polling: 50 });
      // The good program is on screen (its background), still animating.
      const png = (await import('pngjs')).PNG.sync.read(await canvasPixels(await runnerFrame(page)));
      expect([png.data[20], png.data[21], png.data[22]]).toEqual([0x11, green, 0x33]);
      const frame = (await state(page)).frame;
      await page.waitForFunction((f: number) => (window as unknown as KinemaWindow).__kinema.state().frame !== f, { timeout: EVENT_TIMEOUT, polling: 20 }, frame);
    });
  });

  it('logged no errors in the editor page', () => {
    // Content-Security-Policy violations and uncaught errors of the editor would show here.
    // (The runner's own refusals, e.g. blocked fetches, are expected; they come from its frames.)
    expect(errors.filter((e) => !/steal|\.localhost:|runner\.html|404/.test(e))).toEqual([]);
  });
});
