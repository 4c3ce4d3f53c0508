/**
 * `npm run bench:browser`: Kinema against GSAP, anime.js and Motion in headless Chromium (Debian's
 * `/usr/bin/chromium`, WebGL on SwiftShader, through puppeteer). Bundles `bench/browser/page.ts`
 * (with `@kinema/core` and `@kinema/webgl` from source) with esbuild, serves it on 127.0.0.1 with
 * cross-origin isolation (so `performance.now()` has 5 µs resolution instead of 100 µs), and for
 * each case (Object3D positions, instance matrices, point positions, colours) and N = 10^3, 10^4,
 * 10^5:
 *
 * 1. builds Kinema's workload and keeps its values at several times; builds each peer's and checks
 *    its values equal Kinema's within {@link TOLERANCE} (a peer that differs is reported and not
 *    timed); each library's workload is built and timed in a freshly loaded page (a new
 *    JavaScript context), so none runs in the garbage or the hidden classes of another;
 * 2. times rounds of frames: script time per frame = one `performance.now()` pair around a round's
 *    update calls / frames (the libraries' update for the frame plus the writes into three.js, no
 *    rendering); reports the median over rounds and the min–max spread;
 * 3. reads the heap (CDP `HeapProfiler.collectGarbage` + `Runtime.getHeapUsage`) after a forced GC
 *    before and after the timed rounds.
 *
 * Writes `bench/browser-results.json` and prints a table with each case's ratio to the fastest
 * peer. Options: `--quick` (fewer rounds), `--runs R` (repeat the whole suite R times in one
 * browser session and report the spread of the medians across runs), `--soak` (Kinema only: 10^6
 * frames of each case at N = 10^3, the heap after a forced GC every 10^5 frames, and its slope),
 * `--cases a,b`, `--libs a,b`, `--sizes 1000,10000`, `--profile` (a CPU profile of one more round of
 * each timed workload, in `bench/.out/profiles/`, and its top functions by self time), `--update`
 * (keep the rows of `bench/browser-results.json` for the cases and sizes not measured now, and
 * record each part's date and load in `meta.parts`: a long run at large N and a later one at small
 * N make one table), `--append` (as `--update`, but the rows of the cases and sizes measured now
 * are kept too and the new runs numbered after them: runs at large N, which take many minutes each,
 * can be made one at a time).
 */
import { createServer, type Server } from 'node:http';
import { existsSync, mkdirSync, readFileSync, writeFileSync } from 'node:fs';
import { loadavg } from 'node:os';
import { fileURLToPath } from 'node:url';
import { build } from 'esbuild';
import puppeteer, { type Page } from 'puppeteer';
import type { BenchApi, CaseName, Lib } from './page.js';

const here = fileURLToPath(new URL('.', import.meta.url));
const root = fileURLToPath(new URL('../../', import.meta.url));
const out = `${root}bench/.out/browser-bundle/`;

/** Largest absolute difference allowed between a peer's values and Kinema's (anime.js rounds to 4 decimals). */
export const TOLERANCE = 1e-4;

const LAUNCH_ARGS = [
  '--no-sandbox',
  '--disable-quic',
  '--no-first-run',
  '--disable-background-networking',
  '--disable-component-update',
  '--disable-sync',
  '--use-angle=swiftshader',
  '--enable-unsafe-swiftshader',
];

function arg(name: string): string | undefined {
  const k = process.argv.indexOf(name);
  return k >= 0 ? process.argv[k + 1] : undefined;
}
const flag = (name: string): boolean => process.argv.includes(name);

const quick = flag('--quick');
const soak = flag('--soak');
const profile = flag('--profile');
const runs = Number(arg('--runs') ?? 1);
const update = flag('--update') || flag('--append');
const append = flag('--append');
const CASES: CaseName[] = (arg('--cases')?.split(',') as CaseName[] | undefined) ?? ['object3d', 'instanced', 'points', 'colors'];
const LIBS: Lib[] = (arg('--libs')?.split(',') as Lib[] | undefined) ?? ['kinema', 'gsap', 'anime', 'motion'];
const SIZES: number[] = arg('--sizes')?.split(',').map(Number) ?? [1_000, 10_000, 100_000];
const ROUNDS = quick ? 3 : 7;
/** Longest warm-up and longest round of one workload (ms): a round stops after the frame that passes it. */
const BUDGET_MS = 400;
/**
 * Shortest timed round (ms): a round runs more whole loops until it lasts this long, so each
 * library's 7 rounds span about 2 s and its median is not taken inside one slow spell of a shared
 * machine (spells of a few seconds, in which the same loop runs about 1.6× slower).
 */
const MIN_ROUND_MS = quick ? 50 : 250;
/** Shortest warm-up of one workload (ms), whatever its frame count (the same for every library). */
const WARM_MS = quick ? 300 : 1000;

/**
 * Frames per timed round: whole loops of the animation (120 frames, 2 s), so every round sees the
 * same mix of instances before, inside and after their intervals (a round of 12 frames at one
 * phase of the loop did a quarter or three quarters of the work of another), and enough that a
 * round of the fastest library lasts well over the timer resolution. A slow library's round
 * still ends at the budget.
 */
function framesPerRound(n: number): number {
  return n <= 1_000 ? 480 : 120;
}

async function bundle(): Promise<void> {
  mkdirSync(out, { recursive: true });
  await build({
    entryPoints: [`${here}page.ts`],
    bundle: true,
    format: 'esm',
    platform: 'browser',
    target: 'es2022',
    conditions: ['kinema-source'],
    outfile: `${out}page.js`,
    logLevel: 'warning',
  });
  writeFileSync(`${out}index.html`, '<!doctype html><meta charset="utf-8"><title>kinema bench</title><link rel="icon" href="data:,"><script type="module" src="./page.js"></script>\n');
}

function serve(): Promise<{ server: Server; url: string }> {
  const server = createServer((req, res) => {
    const name = req.url === '/' || req.url === undefined ? 'index.html' : req.url.replace(/^\//, '').split('?')[0];
    if (name !== 'index.html' && name !== 'page.js') {
      res.writeHead(404).end();
      return;
    }
    res.writeHead(200, {
      'content-type': name.endsWith('.js') ? 'text/javascript' : 'text/html',
      // Cross-origin isolation: precise performance.now() (and performance.measureUserAgentSpecificMemory).
      'cross-origin-opener-policy': 'same-origin',
      'cross-origin-embedder-policy': 'require-corp',
    });
    res.end(readFileSync(`${out}${name}`));
  });
  return new Promise((resolve) => server.listen(0, '127.0.0.1', () => {
    const address = server.address();
    resolve({ server, url: `http://127.0.0.1:${typeof address === 'object' && address ? address.port : 0}/` });
  }));
}

interface Stats {
  readonly median: number;
  readonly min: number;
  readonly max: number;
}

function stats(xs: readonly number[]): Stats {
  const s = [...xs].sort((a, b) => a - b);
  const m = s.length % 2 ? (s[(s.length - 1) / 2] as number) : ((s[s.length / 2 - 1] as number) + (s[s.length / 2] as number)) / 2;
  return { median: m, min: s[0] as number, max: s[s.length - 1] as number };
}

interface Row {
  readonly run: number;
  readonly case: CaseName;
  readonly n: number;
  readonly lib: Lib;
  readonly setupMs: number;
  readonly check: { readonly maxDiff: number; readonly ok: boolean; readonly at: number; readonly index: number; readonly got: number; readonly want: number } | null;
  /** Script time per frame (ms), per round. */
  readonly rounds: readonly number[];
  readonly perFrameMs: Stats | null;
  /** Used JS heap (bytes) after a forced GC, before and after the timed rounds. */
  readonly heap: { readonly before: number; readonly after: number } | null;
}

async function heapAfterGc(page: Page): Promise<number> {
  const cdp = await page.createCDPSession();
  await cdp.send('HeapProfiler.collectGarbage');
  await cdp.send('HeapProfiler.collectGarbage');
  const { usedSize } = await cdp.send('Runtime.getHeapUsage');
  await cdp.detach();
  return usedSize;
}

const call = <K extends keyof BenchApi>(page: Page, name: K, ...args: Parameters<BenchApi[K]>): Promise<ReturnType<BenchApi[K]>> =>
  page.evaluate((n, a) => {
    const api = (globalThis as unknown as { kinemaBench: Record<string, (...x: unknown[]) => unknown> }).kinemaBench;
    return (api[n] as (...x: unknown[]) => unknown)(...a);
  }, name, args as unknown[]) as Promise<ReturnType<BenchApi[K]>>;

interface ProfileNode {
  readonly id: number;
  readonly callFrame: { readonly functionName: string; readonly url: string; readonly lineNumber: number; readonly columnNumber: number };
  readonly hitCount?: number;
}

/**
 * `--profile`: one more round of the current workload under the CDP CPU profiler (100 µs
 * sampling); writes `bench/.out/profiles/<name>.cpuprofile` (open it in Chrome's DevTools) and
 * prints the functions with the most self time (lines and columns of the bundle `page.js`).
 */
async function profileRounds(page: Page, name: string, frames: number): Promise<void> {
  const cdp = await page.createCDPSession();
  await cdp.send('Profiler.enable');
  await cdp.send('Profiler.setSamplingInterval', { interval: 100 });
  await cdp.send('Profiler.start');
  await call(page, 'time', 0, 3, frames, BUDGET_MS);
  const { profile: p } = (await cdp.send('Profiler.stop')) as unknown as { profile: { nodes: ProfileNode[] } };
  await cdp.detach();
  mkdirSync(`${root}bench/.out/profiles`, { recursive: true });
  writeFileSync(`${root}bench/.out/profiles/${name}.cpuprofile`, JSON.stringify(p));
  const self = new Map<string, number>();
  let total = 0;
  for (const node of p.nodes) {
    const f = node.callFrame;
    const key = `${f.functionName || '(anonymous)'} ${f.url.split('/').pop() ?? ''}:${f.lineNumber + 1}:${f.columnNumber + 1}`;
    self.set(key, (self.get(key) ?? 0) + (node.hitCount ?? 0));
    total += node.hitCount ?? 0;
  }
  const top = [...self].sort((a, b) => b[1] - a[1]).slice(0, 8);
  process.stderr.write(`  profile ${name} (${total} samples):\n${top.map(([k, c]) => `    ${((100 * c) / total).toFixed(1)}% ${k}`).join('\n')}\n`);
}

/** Reloads the page: a fresh JavaScript context, so no workload runs in the heap or hidden classes another left. */
async function fresh(page: Page): Promise<void> {
  await page.reload();
  await page.waitForFunction(() => 'kinemaBench' in globalThis && (globalThis as unknown as { crossOriginIsolated: boolean }).crossOriginIsolated === true, { timeout: 60_000 });
}

async function suite(page: Page, run: number): Promise<Row[]> {
  const rows: Row[] = [];
  for (const kind of CASES) {
    for (const n of SIZES) {
      // Kinema first: its values are the reference of the check.
      const libs: Lib[] = ['kinema', ...LIBS.filter((l) => l !== 'kinema')];
      for (const lib of libs) {
        // Each library in a fresh page: after a peer's 10^5 animations, the next workload on the
        // same page ran up to 4.8× slower (its garbage collected during the timed rounds, and field
        // representations of three.js classes generalised by another library's writes).
        await fresh(page);
        if (lib !== 'kinema') {
          // The reference: Kinema's values, built in this page (the peer's setup disposes the
          // workload, and the forced GC before the timed rounds collects it).
          await call(page, 'setup', kind, 'kinema', n);
          await call(page, 'keepReference');
        }
        const setupMs = await call(page, 'setup', kind, lib, n);
        let check: Row['check'] = null;
        if (lib === 'kinema') await call(page, 'keepReference');
        else {
          const c = await call(page, 'compare');
          check = { ...c, ok: c.maxDiff <= TOLERANCE };
        }
        if ((check !== null && !check.ok) || !LIBS.includes(lib)) {
          rows.push({ run, case: kind, n, lib, setupMs, check, rounds: [], perFrameMs: null, heap: null });
          if (check !== null && !check.ok) process.stderr.write(`bench:browser: ${lib} ${kind} N=${n} differs from Kinema by ${check.maxDiff} (at t=${check.at}, value ${check.index}: ${check.got} vs ${check.want}); not timed\n`);
          continue;
        }
        const frames = framesPerRound(n);
        const before = await heapAfterGc(page);
        const rounds = await call(page, 'time', Math.max(2 * frames, 30), ROUNDS, frames, BUDGET_MS, WARM_MS, MIN_ROUND_MS);
        const after = await heapAfterGc(page);
        if (profile) await profileRounds(page, `${kind}-${n}-${lib}`, frames);
        rows.push({ run, case: kind, n, lib, setupMs, check, rounds, perFrameMs: stats(rounds), heap: { before, after } });
        process.stderr.write(`  ${kind} N=${n} ${lib}: ${stats(rounds).median.toFixed(4)} ms/frame${check ? ` (max diff ${check.maxDiff.toExponential(1)})` : ''}\n`);
      }
      await call(page, 'dispose');
    }
  }
  return rows;
}

interface Ratio {
  readonly case: CaseName;
  readonly n: number;
  readonly kinemaMs: number;
  readonly fastestPeer: Lib | null;
  readonly peerMs: number | null;
  /** Fastest peer's median / Kinema's median, per run. */
  readonly ratios: readonly number[];
  readonly ratio: Stats | null;
  /** Kinema's median per frame, per run. */
  readonly kinemaRuns: readonly number[];
}

const CASE_ORDER: readonly CaseName[] = ['object3d', 'instanced', 'points', 'colors'];

/** Each (case, N) of `rows` with the ratio of its fastest peer to Kinema in each of its runs. */
function ratios(rows: readonly Row[]): Ratio[] {
  const outRows: Ratio[] = [];
  const pairs = [...new Set(rows.map((x) => `${x.case} ${x.n}`))]
    .map((k) => k.split(' ') as [CaseName, string])
    .map(([c, n]) => [c, Number(n)] as const)
    .sort((a, b) => CASE_ORDER.indexOf(a[0]) - CASE_ORDER.indexOf(b[0]) || a[1] - b[1]);
  for (const [kind, n] of pairs) {
    const per: number[] = [];
    const kin: number[] = [];
    let fastest: Lib | null = null;
    let peerMs: number | null = null;
    const pairRows = rows.filter((x) => x.case === kind && x.n === n);
    for (const r of [...new Set(pairRows.map((x) => x.run))].sort((a, b) => a - b)) {
      const mine = pairRows.filter((x) => x.run === r);
      const k = mine.find((x) => x.lib === 'kinema')?.perFrameMs?.median;
      const peers = mine.filter((x) => x.lib !== 'kinema' && x.perFrameMs !== null).sort((a, b) => (a.perFrameMs as Stats).median - (b.perFrameMs as Stats).median);
      const best = peers[0];
      if (k === undefined) continue;
      kin.push(k);
      if (best) {
        per.push((best.perFrameMs as Stats).median / k);
        fastest = best.lib;
        peerMs = (best.perFrameMs as Stats).median;
      }
    }
    outRows.push({ case: kind, n, kinemaMs: kin.length ? stats(kin).median : NaN, fastestPeer: fastest, peerMs, ratios: per, ratio: per.length ? stats(per) : null, kinemaRuns: kin });
  }
  return outRows;
}

function table(rows: readonly Row[], rs: readonly Ratio[]): string {
  const fmt = (x: number | undefined): string => (x === undefined || Number.isNaN(x) ? '–' : x < 0.1 ? x.toFixed(4) : x < 10 ? x.toFixed(3) : x.toFixed(1));
  const lines = ['| case | N | Kinema | GSAP | anime.js | Motion | fastest peer / Kinema |', '| --- | ---: | ---: | ---: | ---: | ---: | ---: |'];
  for (const r of rs) {
    const cell = (lib: Lib): string => {
      const ms = rows.filter((x) => x.case === r.case && x.n === r.n && x.lib === lib && x.perFrameMs !== null).map((x) => (x.perFrameMs as Stats).median);
      if (ms.length === 0) return rows.some((x) => x.case === r.case && x.n === r.n && x.lib === lib && x.check && !x.check.ok) ? 'differs' : '–';
      return fmt(stats(ms).median);
    };
    const ratio = r.ratio ? `${r.ratio.median.toFixed(1)}× (${r.ratio.min.toFixed(1)}–${r.ratio.max.toFixed(1)})` : '–';
    lines.push(`| ${r.case} | ${r.n.toLocaleString('en')} | ${cell('kinema')} | ${cell('gsap')} | ${cell('anime')} | ${cell('motion')} | ${ratio} |`);
  }
  return lines.join('\n');
}

/** Least-squares slope of `[x, y]` samples, per unit of x. */
function slope(samples: readonly (readonly [number, number])[]): number {
  const n = samples.length;
  const mx = samples.reduce((s, [x]) => s + x, 0) / n;
  const my = samples.reduce((s, [, y]) => s + y, 0) / n;
  let num = 0;
  let den = 0;
  for (const [x, y] of samples) {
    num += (x - mx) * (y - my);
    den += (x - mx) * (x - mx);
  }
  return den === 0 ? 0 : num / den;
}

async function soakRun(page: Page): Promise<unknown[]> {
  const total = quick ? 200_000 : 1_000_000;
  const chunk = total / 10;
  const results = [];
  for (const kind of CASES) {
    await call(page, 'setup', kind, 'kinema', 1_000);
    await call(page, 'frames', 0, chunk); // warm-up, not sampled
    const samples: [number, number][] = [];
    const t0 = Date.now();
    for (let from = chunk; from < total + chunk; from += chunk) {
      await call(page, 'frames', from, from + chunk);
      samples.push([from + chunk - chunk, await heapAfterGc(page)]);
    }
    const perChunk = slope(samples.map(([f, h]) => [f / 100_000, h]));
    results.push({ case: kind, n: 1_000, frames: total, bytesPer1e5Frames: perChunk, samples, seconds: (Date.now() - t0) / 1000 });
    process.stderr.write(`  soak ${kind}: heap slope ${perChunk.toFixed(0)} bytes per 10^5 frames over ${total} frames\n`);
  }
  await call(page, 'dispose');
  return results;
}

async function main(): Promise<void> {
  const t0 = Date.now();
  await bundle();
  const { server, url } = await serve();
  const browser = await puppeteer.launch({ headless: true, args: LAUNCH_ARGS, protocolTimeout: 0 });
  try {
    const page = await browser.newPage();
    const errors: string[] = [];
    page.on('pageerror', (e) => errors.push(String(e)));
    page.on('console', (m) => {
      if (m.type() === 'error') errors.push(m.text());
    });
    await page.goto(url);
    await page.waitForFunction(() => 'kinemaBench' in globalThis && (globalThis as unknown as { crossOriginIsolated: boolean }).crossOriginIsolated === true, { timeout: 60_000 });
    const version = await browser.version();
    const meta = {
      date: new Date().toISOString(),
      /** 1, 5 and 15 minute load averages at the start (a shared machine inflates every time). */
      loadAverage: loadavg(),
      browser: version,
      userAgent: await browser.userAgent(),
      quick,
      rounds: ROUNDS,
      framesPerRound: Object.fromEntries(SIZES.map((n) => [n, framesPerRound(n)])),
      tolerance: TOLERANCE,
      warmUpMs: WARM_MS,
      minRoundMs: MIN_ROUND_MS,
      measure: 'script time per frame: performance.now() around a round of update calls / frames (no rendering); median over rounds, min-max spread',
      versions: { gsap: '3.15.1', animejs: '4.5.0', motion: '15.0.2', three: '0.187.0' },
    };
    if (soak) {
      const soakResults = await soakRun(page);
      writeFileSync(`${root}bench/browser-soak.json`, `${JSON.stringify({ meta, soak: soakResults }, null, 2)}\n`);
      process.stdout.write(`${JSON.stringify(soakResults.map((s) => ({ ...(s as object), samples: undefined })), null, 2)}\n`);
    } else {
      const rows: Row[] = [];
      for (let r = 0; r < runs; r++) {
        process.stderr.write(`run ${r + 1} of ${runs}\n`);
        rows.push(...(await suite(page, r)));
      }
      const file = `${root}bench/browser-results.json`;
      const part = { date: meta.date, loadAverage: meta.loadAverage, loadAverageAtEnd: loadavg(), cases: CASES, sizes: SIZES, libs: LIBS, runs, minRoundMs: MIN_ROUND_MS, seconds: (Date.now() - t0) / 1000 };
      let all = rows;
      let parts = [part];
      if (update && existsSync(file)) {
        const old = JSON.parse(readFileSync(file, 'utf8')) as { meta: { parts?: (typeof part)[] } & typeof part; rows: Row[] };
        const measured = (x: Row): boolean => CASES.includes(x.case) && SIZES.includes(x.n);
        if (append) {
          const next = (x: Row): number => 1 + Math.max(-1, ...old.rows.filter((o) => o.case === x.case && o.n === x.n).map((o) => o.run));
          all = [...old.rows, ...rows.map((x) => ({ ...x, run: x.run + next(x) }))];
        } else all = [...old.rows.filter((x) => !measured(x)), ...rows];
        // Parts that still have rows in the table: a (case, N) belongs to the newest part that
        // measured it (with --append, to every part that did), and a part left with none is dropped.
        const legacy = { ...old.meta, cases: [...new Set(old.rows.map((x) => x.case))], sizes: [...new Set(old.rows.map((x) => x.n))] };
        const covered = new Set(append ? [] : CASES.flatMap((c) => SIZES.map((n) => `${c} ${n}`)));
        const kept: (typeof part)[] = [];
        for (const p of [...(old.meta.parts ?? [legacy])].reverse()) {
          const pairs = (p.cases ?? CASE_ORDER).flatMap((c) => (p.sizes ?? []).map((n) => `${c} ${n}`));
          const own = pairs.filter((k) => !covered.has(k) && all.some((x) => `${x.case} ${x.n}` === k));
          if (own.length > 0) kept.unshift(p);
          if (!append) for (const k of pairs) covered.add(k);
        }
        parts = [...kept, part];
      }
      const rs = ratios(all);
      writeFileSync(file, `${JSON.stringify({ meta: { ...meta, runs, seconds: part.seconds, loadAverageAtEnd: part.loadAverageAtEnd, parts }, ratios: rs, rows: all }, null, 2)}\n`);
      process.stdout.write(`${table(all, rs)}\n`);
    }
    if (errors.length) throw new Error(`bench:browser: the page reported errors:\n${errors.join('\n')}`);
  } finally {
    await browser.close();
    server.close();
  }
}

await main();
