/**
 * Measures how long the editor takes to have its TypeScript types ready in development: starts
 * the Vite dev server (`playground/vite.config.ts`, a fresh dependency cache unless `--warm`),
 * opens `index.html` in headless Chromium and reports the time from navigation to
 * `document.documentElement.dataset.types === "ready"`, with the number of requests the page
 * and its worker made.
 *
 * With `--verbose`: the slowest requests, and the worker's own timings (when it started, when
 * TypeScript and its other modules had loaded and run, how long building the environment took).
 * `KINEMA_DEV_STATIC=0` measures the dev server without `dev-static.ts` (TypeScript through the
 * dependency optimiser), to compare.
 *
 * Usage: `node playground/scripts/types-ready.mjs [--warm] [--runs N] [--verbose]`
 */
import { basename, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';
import { createServer } from 'vite';
import puppeteer from 'puppeteer';

const root = fileURLToPath(new URL('..', import.meta.url));
const warm = process.argv.includes('--warm');
const runsArg = process.argv.indexOf('--runs');
const runs = runsArg > 0 ? Number(process.argv[runsArg + 1]) : 2;

const server = await createServer({
  root,
  configFile: fileURLToPath(new URL('../vite.config.ts', import.meta.url)),
  logLevel: 'warn',
  // A dependency cache of its own, so a cold measurement does not clear the dev server's.
  cacheDir: resolve(root, 'node_modules', `.vite-types-ready-${basename(resolve(root, '..'))}`),
  optimizeDeps: warm ? {} : { force: true },
  server: { host: '127.0.0.1', port: 0 },
});
await server.listen();
const address = server.httpServer?.address();
const url = `http://127.0.0.1:${typeof address === 'object' && address ? address.port : 0}/index.html?example=simple&frame=0`;
const browser = await puppeteer.launch({ headless: true, args: ['--no-sandbox', '--use-angle=swiftshader', '--enable-unsafe-swiftshader'] });
try {
  for (let i = 0; i < runs; i++) {
    const page = await browser.newPage();
    let requests = 0;
    const t0 = Date.now();
    const started = new Map();
    const slow = [];
    page.on('request', (r) => {
      requests++;
      started.set(r, Date.now());
    });
    page.on('requestfinished', (r) => {
      const s = started.get(r) ?? t0;
      slow.push({ url: r.url().replace(/^https?:\/\/[^/]+/, '').slice(0, 90), start: s - t0, end: Date.now() - t0 });
    });
    await page.goto(url, { waitUntil: 'load', timeout: 600_000 });
    const loaded = Date.now() - t0;
    await page.waitForFunction(() => document.documentElement.dataset.types === 'ready', { timeout: 600_000, polling: 50 });
    const ready = Date.now() - t0;
    const timing = await page.waitForFunction(() => document.documentElement.dataset.typesTiming, { timeout: 600_000, polling: 50 }).then((h) => h.jsonValue());
    console.log(`run ${i + 1}: page load ${(loaded / 1000).toFixed(1)} s, types ready ${(ready / 1000).toFixed(1)} s, ${requests} page requests (worker requests not counted by puppeteer)`);
    if (process.argv.includes('--verbose')) {
      const t = JSON.parse(timing);
      console.log(`  worker started ${(t.workerStart / 1000).toFixed(1)} s, its modules (TypeScript) evaluated ${(t.evaluated / 1000).toFixed(1)} s, environment built in ${(t.environment / 1000).toFixed(1)} s, ready ${(t.ready / 1000).toFixed(1)} s (page clock)`);
      for (const x of slow.sort((a, b) => b.end - b.start - (a.end - a.start)).slice(0, 8)) console.log(`  ${(x.start / 1000).toFixed(1)}–${(x.end / 1000).toFixed(1)} s  ${x.url}`);
      console.log(`  last request finished at ${(Math.max(...slow.map((x) => x.end)) / 1000).toFixed(1)} s`);
    }
    await page.close();
  }
} finally {
  await browser.close();
  await server.close();
}
