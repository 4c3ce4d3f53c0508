/**
 * `npm run bench:tables`: the README's performance tables, generated from the results files.
 *
 * - Node (`bench/results.json`, `npm run bench`): per workload, Kinema's fastest fast path, the
 *   fastest hand loop, their ratio against the workload's target, the tightest `info` hand loop
 *   (arrays as closure constants) where there is one, and the fastest peer with its ratio to
 *   Kinema (nanoseconds per sample, medians over rounds).
 * - Browser (`bench/browser-results.json`, `npm run bench:browser`): per case and N, each
 *   library's median script time per frame (the median over runs of each run's median over
 *   rounds), Kinema's spread across runs, and the fastest peer's time / Kinema's per run (median
 *   and min–max).
 *
 * Prints both tables; with `--write`, replaces the text between `<!-- bench:node -->` and
 * `<!-- /bench:node -->` (and `bench:browser`) in `README.md`.
 * @module
 */
import { readFileSync, writeFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';

const root = fileURLToPath(new URL('../', import.meta.url));

interface NodeVariant {
  readonly name: string;
  readonly kind: 'hand' | 'kinema' | 'generic' | 'peer' | 'info';
  readonly nsMedian: number;
  readonly agrees: boolean;
}
interface NodeWorkload {
  readonly id: string;
  readonly title: string;
  readonly target?: number;
  readonly variants: readonly NodeVariant[];
}
interface NodeResults {
  readonly date: string;
  readonly node: string;
  readonly cpu: string;
  readonly rounds: number;
  readonly loadAverage?: readonly number[];
  readonly workloads: readonly NodeWorkload[];
}

type Lib = 'kinema' | 'gsap' | 'anime' | 'motion';
interface BrowserRow {
  readonly run: number;
  readonly case: string;
  readonly n: number;
  readonly lib: Lib;
  readonly perFrameMs: { readonly median: number } | null;
  readonly check: { readonly ok: boolean } | null;
}
interface BrowserRatio {
  readonly case: string;
  readonly n: number;
  readonly fastestPeer: Lib | null;
  readonly ratio: { readonly median: number; readonly min: number; readonly max: number } | null;
  readonly kinemaRuns: readonly number[];
}
interface BrowserPart {
  readonly date: string;
  readonly loadAverage?: readonly number[];
  readonly sizes?: readonly number[];
  readonly cases?: readonly string[];
  readonly runs: number;
  readonly seconds?: number;
}
interface BrowserResults {
  readonly meta: { readonly date: string; readonly browser: string; readonly runs: number; readonly quick: boolean; readonly rounds: number; readonly loadAverage?: readonly number[]; readonly seconds?: number; readonly parts?: readonly BrowserPart[] };
  readonly ratios: readonly BrowserRatio[];
  readonly rows: readonly BrowserRow[];
}

function median(xs: readonly number[]): number {
  const s = [...xs].sort((a, b) => a - b);
  if (s.length === 0) return NaN;
  return s.length % 2 ? (s[(s.length - 1) / 2] as number) : ((s[s.length / 2 - 1] as number) + (s[s.length / 2] as number)) / 2;
}

/** Three significant digits (four below 0.1). */
function fmt(x: number): string {
  if (!Number.isFinite(x)) return '–';
  return x < 0.1 ? x.toFixed(4) : x < 10 ? x.toFixed(3) : x < 100 ? x.toFixed(1) : x.toFixed(0);
}

const fastest = (vs: readonly NodeVariant[]): NodeVariant | undefined => [...vs].sort((a, b) => a.nsMedian - b.nsMedian)[0];

/** The Node table (ns per sample). */
export function nodeTable(r: NodeResults): string {
  const lines = [
    `Node ${r.node}, ${r.cpu}, ${r.date.slice(0, 16).replace('T', ' ')} UTC, median of ${r.rounds} rounds${r.loadAverage ? `, load average ${r.loadAverage.map((x) => x.toFixed(1)).join(' / ')}` : ''}; ns per sample (W6: per animation and frame):`,
    '',
    '| workload | Kinema | hand loop | Kinema / hand (target) | closure-constant loop | fastest peer | peer / Kinema |',
    '| --- | ---: | ---: | ---: | ---: | --- | ---: |',
  ];
  for (const w of r.workloads) {
    const k = fastest(w.variants.filter((v) => v.kind === 'kinema'));
    const h = fastest(w.variants.filter((v) => v.kind === 'hand'));
    if (!k || !h) continue;
    const c = fastest(w.variants.filter((v) => v.kind === 'info' && /closure constant/.test(v.name)));
    const p = fastest(w.variants.filter((v) => v.kind === 'peer' && v.agrees));
    const ratio = k.nsMedian / h.nsMedian;
    const target = w.target === undefined || w.target === null ? '' : ` (≤ ${w.target}${ratio <= w.target ? '' : ', missed'})`;
    lines.push(
      `| ${w.id}: ${w.title} | ${fmt(k.nsMedian)} | ${fmt(h.nsMedian)} | ${ratio.toFixed(2)}×${target} | ${c ? `${fmt(c.nsMedian)} (${(k.nsMedian / c.nsMedian).toFixed(2)}×)` : '–'} | ${p ? `${p.name} ${fmt(p.nsMedian)}` : '–'} | ${p ? `${(p.nsMedian / k.nsMedian).toFixed(1)}×` : '–'} |`,
    );
  }
  return lines.join('\n');
}

const CASES: Record<string, string> = { object3d: 'Object3D positions', instanced: 'instance matrices', points: 'point positions', colors: 'colours' };

/** The browser table (ms of script per frame). */
export function browserTable(r: BrowserResults): string {
  const m = r.meta;
  const lines = [
    m.parts && m.parts.length > 1
      ? `${m.browser}, headless, ${m.rounds} rounds per run${m.quick ? ' (--quick)' : ''}, in ${m.parts.length} parts: ${m.parts.map((p) => `${p.cases && p.cases.length < Object.keys(CASES).length ? `${p.cases.map((c) => CASES[c] ?? c).join(', ')} ` : ''}${p.sizes ? `N = ${p.sizes.map((n) => n.toLocaleString('en')).join(', ')}` : 'all N'} at ${p.date.slice(0, 16).replace('T', ' ')} UTC, ${p.runs} run${p.runs === 1 ? '' : 's'}${p.loadAverage ? `, load average ${p.loadAverage.map((x) => x.toFixed(1)).join(' / ')} at the start` : ''}${p.seconds ? `, ${Math.round(p.seconds)} s` : ''}`).join('; ')}; ms of script per frame, median over runs of each run's median:`
      : `${m.browser}, headless, ${m.date.slice(0, 16).replace('T', ' ')} UTC, ${m.runs} run${m.runs === 1 ? '' : 's'}${m.quick ? ' (--quick)' : ''} of ${m.rounds} rounds${m.loadAverage ? `, load average ${m.loadAverage.map((x) => x.toFixed(1)).join(' / ')} (1 / 5 / 15 min) at the start` : ''}${m.seconds ? `, ${Math.round(m.seconds)} s` : ''}; ms of script per frame, median over runs of each run's median:`,
    '',
    '| case | N | Kinema (runs: min–max) | GSAP | anime.js | Motion | fastest peer / Kinema, median (min–max over runs) |',
    '| --- | ---: | ---: | ---: | ---: | ---: | ---: |',
  ];
  for (const q of r.ratios) {
    const cell = (lib: Lib): string => {
      const mine = r.rows.filter((x) => x.case === q.case && x.n === q.n && x.lib === lib);
      const ms = mine.filter((x) => x.perFrameMs !== null).map((x) => (x.perFrameMs as { median: number }).median);
      if (ms.length === 0) return mine.some((x) => x.check && !x.check.ok) ? 'differs' : '–';
      return fmt(median(ms));
    };
    const k = q.kinemaRuns;
    const kin = k.length === 0 ? '–' : k.length === 1 ? fmt(k[0] as number) : `${fmt(median(k))} (${fmt(Math.min(...k))}–${fmt(Math.max(...k))})`;
    const ratio = q.ratio ? `${q.ratio.median.toFixed(1)}× (${q.ratio.min.toFixed(1)}–${q.ratio.max.toFixed(1)})${q.fastestPeer ? ` vs ${q.fastestPeer === 'anime' ? 'anime.js' : q.fastestPeer === 'gsap' ? 'GSAP' : 'Motion'}` : ''}` : '–';
    lines.push(`| ${CASES[q.case] ?? q.case} | ${q.n.toLocaleString('en')} | ${kin} | ${cell('gsap')} | ${cell('anime')} | ${cell('motion')} | ${ratio} |`);
  }
  return lines.join('\n');
}

function replaceBetween(text: string, name: string, body: string): string {
  const open = `<!-- ${name} -->`;
  const close = `<!-- /${name} -->`;
  const a = text.indexOf(open);
  const b = text.indexOf(close);
  if (a < 0 || b < a) throw new Error(`bench:tables: README.md has no ${open} … ${close} block`);
  return `${text.slice(0, a + open.length)}\n${body}\n${text.slice(b)}`;
}

function main(): void {
  const node = JSON.parse(readFileSync(`${root}bench/results.json`, 'utf8')) as NodeResults;
  const browser = JSON.parse(readFileSync(`${root}bench/browser-results.json`, 'utf8')) as BrowserResults;
  const n = nodeTable(node);
  const b = browserTable(browser);
  process.stdout.write(`${n}\n\n${b}\n`);
  if (process.argv.includes('--write')) {
    let readme = readFileSync(`${root}README.md`, 'utf8');
    readme = replaceBetween(readme, 'bench:node', n);
    readme = replaceBetween(readme, 'bench:browser', b);
    writeFileSync(`${root}README.md`, readme);
  }
}

main();
