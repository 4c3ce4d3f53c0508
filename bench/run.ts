/**
 * `npm run bench`: Kinema's fast paths, its generic path, the peers and a hand-written
 * allocation-free loop, per workload, in one process. Prints one table per workload and a
 * summary, and writes the same numbers to `bench/results.json` (full runs only).
 *
 * Usage: `npm run bench` (all), `npm run bench -- W2 W6a` (some, no JSON written).
 * Environment: `BENCH_ROUNDS` (default 7), `BENCH_WARMUP` (default 2).
 *
 * The script builds the packages and compiles the bench with tsc, then runs plain Node on the
 * output, so Kinema is measured as a consumer gets it (`dist/`, like the peers' published
 * builds). Not through tsx: its esbuild transform keeps function names by wrapping every
 * function expression in a `__name(…)` call, which costs about half a microsecond per closure
 * created and would be charged to the generic path.
 */
import { writeFileSync } from 'node:fs';
import { cpus, loadavg, totalmem } from 'node:os';
import { basename, dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { measure, table, type Workload, type WorkloadResult } from './harness.js';
import { w1, w1n, w2, w2n, w3, w4, w5, w7, w7c } from './sampling.js';
import { stopPeerTickers, w6a, w6b } from './animations.js';
import { w8 } from './access.js';
import { w9, w10 } from './motion.js';
import { w11, w12 } from './geometry.js';
import { w13 } from './scenes.js';

const all: Record<string, () => Workload> = { W1: w1, W2: w2, W3: w3, W4: w4, W5: w5, W6a: w6a, W6b: w6b, W7: w7, W7c: w7c, W8: w8, W9: w9, W10: w10, W11: w11, W12: w12, W13: w13, W1n: w1n, W2n: w2n };
const rounds = Number(process.env['BENCH_ROUNDS'] ?? 7);
const warmup = Number(process.env['BENCH_WARMUP'] ?? 2);
const picked = process.argv.slice(2);
for (const id of picked) if (!(id in all)) throw new Error(`bench: unknown workload ${id}; known: ${Object.keys(all).join(', ')}`);
const ids = picked.length > 0 ? picked : Object.keys(all);

const log = (line: string): void => {
  process.stdout.write(`${line}\n`);
};
const began = Date.now();
const loadAtStart = loadavg();
log(`Kinema bench: node ${process.version}, ${cpus().length} × ${cpus()[0]?.model ?? 'unknown CPU'}, ${(totalmem() / 2 ** 30).toFixed(0)} GiB`);
log(`${rounds} timed rounds after ${warmup} warm-up runs; median ns per sample (min–max); ratio to the fastest hand loop of the same round; heap Δ is heapUsed after one run minus before it (after a full GC; GCs = collections during that run)\n`);

const results: WorkloadResult[] = [];
for (const id of ids) {
  const t0 = Date.now();
  const w = (all[id] as () => Workload)();
  const r = await measure(w, rounds, warmup, log);
  stopPeerTickers();
  results.push(r);
  for (const line of table(r, id === 'W8' ? 'ratio to 1e3' : 'ratio to hand')) log(line);
  log(`  (${((Date.now() - t0) / 1000).toFixed(1)} s)\n`);
}

// Summary: the Kinema fast path (first 'kinema' row) against its target, the generic path, the best peer.
log('Summary (median ratio to the hand loop of the same round)');
const rows = results.map((r) => {
  const fast = r.variants.find((v) => v.kind === 'kinema');
  const gen = r.variants.find((v) => v.kind === 'generic');
  const peers = r.variants.filter((v) => v.kind === 'peer');
  const best = peers.length > 0 ? peers.reduce((a, b) => (a.ratioMedian <= b.ratioMedian ? a : b)) : undefined;
  const flat = r.id === 'W8' ? `max bucket / 1e3 bucket ${Math.max(...r.variants.map((v) => v.ratioMedian)).toFixed(2)}` : '';
  return [
    r.id,
    fast ? fast.ratioMedian.toFixed(2) : '–',
    r.target !== null ? `≤ ${r.target}` : 'flat',
    r.target !== null && fast ? (fast.ratioMedian <= r.target ? 'met' : 'MISSED') : flat,
    gen ? gen.ratioMedian.toFixed(1) : '–',
    best ? `${best.ratioMedian.toFixed(1)} (${best.name})` : '–',
    r.variants.every((v) => v.agrees) ? 'yes' : 'NO',
  ];
});
const head = ['id', 'kinema fast', 'target', '', 'generic', 'best peer', 'all agree'];
const widths = head.map((h, k) => Math.max(h.length, ...rows.map((row) => (row[k] as string).length)));
for (const row of [head, ...rows]) log(row.map((c, k) => c.padEnd(widths[k] as number)).join('  '));
const seconds = (Date.now() - began) / 1000;
log(`\ntotal ${seconds.toFixed(0)} s`);

if (picked.length === 0) {
  // `npm run bench` runs the tsc output in bench/.out; the results sit next to the sources.
  const here = dirname(fileURLToPath(import.meta.url));
  const file = join(basename(here) === '.out' ? dirname(here) : here, 'results.json');
  const json = {
    date: new Date().toISOString(),
    node: process.version,
    cpu: cpus()[0]?.model ?? 'unknown',
    cores: cpus().length,
    /** 1, 5 and 15 minute load averages when the run started and when it ended (a shared machine inflates every time). */
    loadAverage: loadAtStart,
    loadAverageAtEnd: loadavg(),
    rounds,
    warmup,
    seconds,
    note: 'ns per sample (W6: per animation per frame; W8: per access); ratio = variant time / fastest hand loop in the same round (W8: / the 1e3 bucket); heapDelta in bytes over one run, gcs = collections during it',
    workloads: results,
  };
  writeFileSync(file, `${JSON.stringify(json, null, 2)}\n`);
  log(`wrote ${file}`);
}
if (!results.every((r) => r.variants.every((v) => v.agrees))) {
  log('some variants disagree with their reference: see the ! lines above');
  process.exitCode = 1;
}
