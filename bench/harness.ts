/**
 * The measuring harness: verify, warm up, then time every variant of a workload once per round,
 * in a rotated order so no variant always runs first or last; report medians and the ratio to
 * the best hand loop of the same round, plus the heap growth of one run.
 */
import { PerformanceObserver } from 'node:perf_hooks';

/** What a variant is, for the table. */
/** `info` rows are shown but never used as the reference. */
export type Kind = 'hand' | 'kinema' | 'generic' | 'peer' | 'info';

/** One way of computing a workload. */
export interface Variant {
  readonly name: string;
  readonly kind: Kind;
  /** Untimed preparation before each run (create tweens, reset objects). */
  readonly setup?: () => void;
  /** The timed work. */
  readonly run: () => void;
  /** The values of the last run, in the workload's reference layout (untimed). */
  readonly output: () => ArrayLike<number>;
}

/** A workload: several variants that must compute the same values. */
export interface Workload {
  readonly id: string;
  readonly title: string;
  /** Samples per run (ns per sample = run time / samples). */
  readonly samples: number;
  /** Kinema fast-path target (ratio to the hand loop), if any. */
  readonly target?: number;
  /** Ratio bound for the generic path, if any. */
  readonly genericBound?: number;
  /** Absolute tolerance, scaled by max(1, |reference|) (default 1e-6). */
  readonly tolerance?: number;
  readonly variants: readonly Variant[];
  /** Ratios are to this variant's time instead of the fastest hand loop (W8: the first bucket). */
  readonly ratioTo?: string;
  /** Per-variant reference values; without it every variant is checked against the first. */
  readonly references?: ReadonlyMap<string, () => ArrayLike<number>>;
}

/** Measured numbers of one variant. */
export interface VariantResult {
  readonly name: string;
  readonly kind: Kind;
  readonly nsMedian: number;
  readonly nsMin: number;
  readonly nsMax: number;
  readonly ratioMedian: number;
  readonly ratioMin: number;
  readonly ratioMax: number;
  /** heapUsed after one run minus before it (after a full GC), in bytes. */
  readonly heapDelta: number;
  /** Garbage collections during that run (0 means the delta is the allocation). */
  readonly gcs: number;
  /** Largest scaled difference from the reference variant. */
  readonly maxError: number;
  readonly agrees: boolean;
  /** Timed rounds this variant ran (slow ones run fewer). */
  readonly rounds: number;
}

/** Measured numbers of one workload. */
export interface WorkloadResult {
  readonly id: string;
  readonly title: string;
  readonly samples: number;
  readonly target: number | null;
  readonly genericBound: number | null;
  readonly rounds: number;
  readonly variants: readonly VariantResult[];
}

const gc: () => void =
  typeof globalThis.gc === 'function'
    ? (globalThis.gc as () => void)
    : () => {
        throw new Error('bench: run node with --expose-gc (npm run bench does)');
      };

let gcCount = 0;
const observer = new PerformanceObserver((list) => {
  gcCount += list.getEntries().length;
});
observer.observe({ entryTypes: ['gc'] });

// GC entries reach the observer asynchronously: give them time to arrive.
/** A run longer than this (ms) marks a variant slow: no extra warm-up, SLOW_ROUNDS timed rounds. */
const SLOW_MS = 300;
const SLOW_ROUNDS = 3;

const tick = (): Promise<void> => new Promise((r) => setTimeout(r, 30));

function median(xs: readonly number[]): number {
  const s = [...xs].sort((a, b) => a - b);
  const m = s.length >> 1;
  return s.length % 2 === 1 ? (s[m] as number) : ((s[m - 1] as number) + (s[m] as number)) / 2;
}

function maxScaledError(ref: ArrayLike<number>, out: ArrayLike<number>): number {
  if (ref.length !== out.length) return Infinity;
  let e = 0;
  for (let i = 0; i < ref.length; i++) {
    const r = ref[i] as number;
    const d = Math.abs((out[i] as number) - r) / Math.max(1, Math.abs(r));
    if (!(d <= e)) e = d; // NaN propagates as the worst
  }
  return e;
}

function timeOnce(v: Variant): number {
  v.setup?.();
  gc();
  const t0 = process.hrtime.bigint();
  v.run();
  const t1 = process.hrtime.bigint();
  return Number(t1 - t0);
}

/** One run with its heap growth (heapUsed after minus before, after a full GC) and GC count. */
async function heapOf(v: Variant): Promise<{ delta: number; gcs: number; ns: number }> {
  v.setup?.();
  gc();
  await tick();
  const g0 = gcCount;
  const h0 = process.memoryUsage().heapUsed;
  const t0 = process.hrtime.bigint();
  v.run();
  const t1 = process.hrtime.bigint();
  const h1 = process.memoryUsage().heapUsed;
  await tick();
  return { delta: h1 - h0, gcs: gcCount - g0, ns: Number(t1 - t0) };
}

/** Runs one workload: verify, warm up, measure heap, then the timed rounds. */
export async function measure(w: Workload, rounds: number, warmup: number, log: (line: string) => void): Promise<WorkloadResult> {
  const tol = w.tolerance ?? 1e-6;
  // 1. Verification before any timing: every variant against its reference (default: the first).
  //    Its run is also the first warm-up; a variant whose run takes longer than SLOW_MS is slow.
  let ref: number[] | undefined;
  const errors = new Map<string, number>();
  const slow = new Set<string>();
  const heap = new Map<string, { delta: number; gcs: number }>();
  for (const v of w.variants) {
    const h = await heapOf(v);
    const ms = h.ns / 1e6;
    // The reference loops are never slow: every round needs them (on a loaded machine a hand
    // loop's first, unoptimised run can pass SLOW_MS).
    if (ms > SLOW_MS && v.kind !== 'hand' && v.name !== w.ratioTo) {
      // Slow variants allocate per sample anyway: their first run's heap growth is reported.
      slow.add(v.name);
      heap.set(v.name, h);
    }
    const got = v.output();
    const own = w.references?.get(v.name);
    if (!own && ref === undefined) ref = Array.from(got);
    const e = maxScaledError(own ? own() : (ref as number[]), got);
    errors.set(v.name, e);
    if (!(e <= tol)) log(`  ! ${w.id} ${v.name}: differs from its reference by ${e} (tolerance ${tol})`);
  }
  // 2. Warm-up, so every variant is optimised before it is timed (slow ones are warm already).
  for (let r = 0; r < warmup; r++) for (const v of w.variants) if (!slow.has(v.name)) timeOnce(v);
  // 3. Heap growth of one warm run after a full GC (no GC during it: the delta is what it allocated).
  for (const v of w.variants) if (!slow.has(v.name)) heap.set(v.name, await heapOf(v));
  // 4. Timed rounds, rotated order.
  const times = new Map<string, number[]>(w.variants.map((v) => [v.name, []]));
  const ratios = new Map<string, number[]>(w.variants.map((v) => [v.name, []]));
  const n = w.variants.length;
  for (let r = 0; r < rounds; r++) {
    const round = new Map<string, number>();
    for (let j = 0; j < n; j++) {
      const v = w.variants[(j + r) % n] as Variant;
      // Slow variants (generic paths, string-based peers) run only the first SLOW_ROUNDS rounds.
      if (slow.has(v.name) && r >= SLOW_ROUNDS) continue;
      round.set(v.name, timeOnce(v) / w.samples);
    }
    const denom = w.ratioTo !== undefined
      ? (round.get(w.ratioTo) as number)
      : Math.min(...w.variants.filter((v) => v.kind === 'hand').map((v) => round.get(v.name) as number));
    for (const v of w.variants) {
      const ns = round.get(v.name);
      if (ns === undefined) continue;
      times.get(v.name)?.push(ns);
      ratios.get(v.name)?.push(ns / denom);
    }
    await tick();
  }
  const variants = w.variants.map((v): VariantResult => {
    const ts = times.get(v.name) as number[];
    const rs = ratios.get(v.name) as number[];
    const h = heap.get(v.name) as { delta: number; gcs: number };
    const e = errors.get(v.name) as number;
    return {
      name: v.name,
      kind: v.kind,
      nsMedian: median(ts),
      nsMin: Math.min(...ts),
      nsMax: Math.max(...ts),
      ratioMedian: median(rs),
      ratioMin: Math.min(...rs),
      ratioMax: Math.max(...rs),
      heapDelta: h.delta,
      gcs: h.gcs,
      maxError: e,
      agrees: e <= tol,
      rounds: ts.length,
    };
  });
  return { id: w.id, title: w.title, samples: w.samples, target: w.target ?? null, genericBound: w.genericBound ?? null, rounds, variants };
}

function fmt(x: number, digits = 2): string {
  if (!Number.isFinite(x)) return String(x);
  if (x >= 1000) return x.toFixed(0);
  if (x >= 100) return x.toFixed(1);
  return x.toFixed(digits);
}

function bytes(b: number): string {
  const a = Math.abs(b);
  if (a < 10 * 1024) return `${b} B`;
  if (a < 10 * 1024 * 1024) return `${(b / 1024).toFixed(0)} KB`;
  return `${(b / 1024 / 1024).toFixed(0)} MB`;
}

/** The table of one workload, as text lines. */
export function table(r: WorkloadResult, ratioLabel = 'ratio to hand'): string[] {
  const rows = r.variants.map((v) => [
    v.name,
    fmt(v.nsMedian),
    `${fmt(v.nsMin)}–${fmt(v.nsMax)}`,
    fmt(v.ratioMedian),
    `${fmt(v.ratioMin)}–${fmt(v.ratioMax)}`,
    bytes(v.heapDelta),
    String(v.gcs),
    v.agrees ? (v.maxError === 0 ? 'exact' : v.maxError.toExponential(0)) : `DIFFERS ${v.maxError.toExponential(1)}`,
    String(v.rounds),
  ]);
  const head = ['variant', 'ns/sample', '(min–max)', ratioLabel, '(min–max)', 'heap Δ/run', 'GCs', 'agreement', 'rounds'];
  const widths = head.map((h, k) => Math.max(h.length, ...rows.map((row) => (row[k] as string).length)));
  const line = (cells: string[]) => cells.map((c, k) => (k === 0 ? c.padEnd(widths[k] as number) : c.padStart(widths[k] as number))).join('  ');
  const out = [`${r.id}  ${r.title}`, line(head), ...rows.map(line)];
  const fast = r.variants.filter((v) => v.kind === 'kinema');
  if (r.target !== null && fast.length > 0) {
    const best = fast[0] as VariantResult;
    out.push(`  target: ${best.name} ≤ ${r.target}× → ${fmt(best.ratioMedian)}× ${best.ratioMedian <= r.target ? 'met' : `MISSED by ${fmt(best.ratioMedian - r.target)}`}`);
  }
  const gen = r.variants.filter((v) => v.kind === 'generic');
  if (r.genericBound !== null) {
    for (const g of gen) {
      out.push(`  generic bound: ${g.name} ≤ ${r.genericBound}× → ${fmt(g.ratioMedian)}× ${g.ratioMedian <= r.genericBound ? 'met' : `MISSED by ${fmt(g.ratioMedian - r.genericBound)}`}`);
    }
  }
  return out;
}
