/**
 * Composition by time: clips with durations in seconds, placed on a track, sequenced, overlapped,
 * offset, repeated, reversed and labelled.
 *
 * A {@link Clip} is a pointwise stream **over seconds**: its base values are times, so
 * `sample(c, clipTimes(c, 60))` gives its frames at 60 fps and `c.point(t)` is its value at time
 * `t`. It has an exact `duration` (computed from the composition, never declared) and named
 * `labels` (times). Values are a pure function of the time: seeking is sampling.
 *
 * How it relates to the paper's `seq`: `seq(x, y)` splits the *base* riffle-wise, so both halves
 * span the whole base and run at half the frame rate. `sequence(clip(x, d1), clip(y, d2))` splits
 * *time*: `x` plays on [0, d1], `y` on [d1, d1 + d2], each at the frame rate of the base it is
 * sampled on. `normalized(c)` turns a clip back into a stream over [0, 1] (base value `u` shows
 * time `u * duration`), so the paper's combinators (`ease`, `seq`, `rock`, …) apply to it.
 *
 * Placement rule (one track, one value per time): where clips overlap, **the clip with the latest
 * start at or before `t` wins; between two with one start, the later in the composition** (GSAP's
 * rule: a timeline renders its children in start order, so the last one rendered shows). A clip
 * that has ended holds its last value until a later-starting clip begins; before the first start,
 * the first clip holds its first value. A leaf clip holds its first value before 0 and its last
 * after its duration.
 *
 * Laws (property-tested in `tests/unit/motion/clips.test.ts`):
 * - durations: `clip(x, d).duration = d`; `sequence(a, b, …).duration = a.duration + b.duration + …`;
 *   `track(entries).duration = max(start + clip.duration)`; `offset(c, s).duration = s + c.duration`;
 *   `overlap(o, a, b).duration = max(a.duration, a.duration - o + b.duration)`;
 *   `repeatClip(c, n).duration = n * c.duration`; `reverseClip(c).duration = c.duration`;
 * - seek equals sample: `c.point(t) = frames(c, [t]).at(0) = sample(c, base)[i]` when `base[i] = t`,
 *   and `sampleInto` over a clip's kernel writes the same numbers;
 * - sequence: `sequence(a, b).point(t) = t < a.duration ? a.point(t) : b.point(t - a.duration)`;
 * - reverse of a sequence: `reverseClip(sequence(a, b))` equals `sequence(reverseClip(b),
 *   reverseClip(a))` at every time except the joint itself (`b.duration`), where each side shows the
 *   later clip's first value; when `a` ends where `b` starts, they are equal everywhere;
 * - `reverseClip(reverseClip(c)) = c`; `normalized(c).point(u) = c.point(u * c.duration)`;
 * - cost: a track keeps its starts sorted in a `Float64Array`; a seek is one binary search, O(log n)
 *   for n clips (per level of nesting); sampling an ascending base walks the table, O(1) per value.
 * @module
 */
import { checkFinite, checkFunction, checkInteger, show } from '../errors.js';
import { describeAs, describerOf, type DescribedSpec } from '../stream/described.js';
import type { Easing } from '../stream/ease.js';
import { easingInPlace } from '../stream/easing-in-place.js';
import { linearCoefficientsOf } from '../stream/fill.js';
import { kernelOf, markKernel, type BaseLike, type Kernel } from '../stream/kernel.js';
import { checkStream, pointwise, type Fill, type NumericArray, type Stream } from '../stream/stream.js';
import { markClip, clipNormalizer } from './clip-mark.js';

/**
 * A pointwise stream over seconds with an exact duration and named times (labels). Build one with
 * {@link clip}, compose with {@link sequence}, {@link track}, {@link overlap}, {@link offset},
 * {@link repeatClip}, {@link reverseClip}, {@link label}, or {@link score} with GSAP's positions.
 */
export interface Clip<A> extends Stream<A> {
  /** Length in seconds (>= 0), computed from the composition. */
  readonly duration: number;
  /** The value at time `t` (seconds): a pure function of `t`. */
  readonly point: (t: number) => A;
  /** Named times in seconds (frozen). */
  readonly labels: Readonly<Record<string, number>>;
}

/** A clip placed at a start time (seconds) on a {@link track}. */
export interface Placed<A> {
  readonly clip: Clip<A>;
  /** Start time in seconds (>= 0). */
  readonly start: number;
}

/** `true` when `x` is a {@link Clip} made by this module. */
export function isClip(x: unknown): x is Clip<unknown> {
  return clipNormalizer(x) !== undefined;
}

function checkClip(fn: string, name: string, c: unknown): asserts c is Clip<unknown> {
  if (!isClip(c)) throw new TypeError(`${fn}: ${name} must be a clip (made by clip, sequence, track, …), got ${show(c)}`);
}

function checkSeconds(fn: string, name: string, s: unknown): asserts s is number {
  checkFinite(fn, name, s);
  if (s < 0) throw new RangeError(`${fn}: ${name} must be >= 0 seconds, got ${show(s)}`);
}

const NO_LABELS: Readonly<Record<string, number>> = /* @__PURE__ */ Object.freeze({});

/** Brands a time function as a clip (for this folder's modules; not exported from the package). */
export function rawClip<A>(point: (t: number) => A, duration: number, labels: Readonly<Record<string, number>>, fill: { fill?: Fill; width?: number }): Clip<A> {
  const s = pointwise(point, fill) as Stream<A> & { duration: number; labels: Readonly<Record<string, number>>; point: (t: number) => A };
  s.duration = duration;
  s.labels = labels;
  markClip(s, normalized);
  return s;
}

// -------------------------------------------------------------------------------------------
// Kernels that map the base and call an inner kernel: the mapped base lives in a scratch array
// kept by the clip (sized to the latest call), so repeated calls allocate nothing.

type Mapping = 0 | 1 | 2; // 0: clamp(t / d, 0, 1) (leaf); 1: d - t (reverse); 2: u * d (normalized)

function mappedFill(inner: Kernel, width: number, mapping: Mapping, d: number, ease: Easing | null = null): { fill: Fill; width: number } {
  let scratch = new Float64Array(1);
  // A library easing maps the scratch in place (no double crosses a call).
  const inPlace = ease !== null ? easingInPlace(ease) : undefined;
  const fill = markKernel((base: BaseLike, out: NumericArray, offset: number, stride: number) => {
    const n = base.length;
    if (scratch.length !== n) scratch = new Float64Array(n);
    const s = scratch;
    if (mapping === 0) {
      if (d > 0) {
        for (let i = 0; i < n; i++) {
          const u = (base[i] as number) / d;
          s[i] = u <= 0 ? 0 : u >= 1 ? 1 : u;
        }
      } else for (let i = 0; i < n; i++) s[i] = (base[i] as number) >= 0 ? 1 : 0;
      if (inPlace !== undefined) inPlace(s, n);
      else if (ease !== null) for (let i = 0; i < n; i++) s[i] = ease(s[i] as number);
    } else if (mapping === 1) for (let i = 0; i < n; i++) s[i] = d - (base[i] as number);
    else for (let i = 0; i < n; i++) s[i] = (base[i] as number) * d;
    inner(s, out, offset, stride);
  });
  return { fill, width };
}

function kernelFillOf(x: Stream<unknown>): { kernel: Kernel; width: number } | undefined {
  if (!x.fill || x.width === undefined) return undefined;
  const kernel = kernelOf(x.fill);
  return kernel ? { kernel, width: x.width } : undefined;
}

/**
 * A clip of `duration` seconds playing the pointwise stream `x` (defined on [0, 1]): its value at
 * time `t` is `x` at `ease(clamp(t / duration, 0, 1))` (a tween: `ease` defaults to none). A zero
 * duration is an instant (a GSAP `set`): `x(ease(0))` before 0, `x(ease(1))` from 0 on. Keeps
 * `x`'s kernel (the easing included).
 * @example
 * const c = clip(linear(numberInterp, 0, 100), 2);
 * c.duration; // 2
 * sample(c, [0, 0.5, 2, 3]); // [0, 25, 100, 100]
 * sample(clip(linear(numberInterp, 0, 100), 2, easings.quadIn), [1]); // [25]
 */
export function clip<A>(x: Stream<A>, duration: number, ease?: Easing): Clip<A> {
  checkStream('clip', 'x', x);
  const px = x.point;
  if (!px) {
    throw new TypeError('clip: x must be pointwise (made by linear, keyframes, bezier, … or map, zip, ease of them); seq, loop and other whole-base combinators have no value per time');
  }
  checkSeconds('clip', 'duration', duration);
  if (ease !== undefined) checkFunction('clip', 'ease', ease);
  const d = duration;
  const e = ease ?? null;
  const point =
    d > 0
      ? e === null
        ? (t: number): A => {
            const u = t / d;
            return px(u <= 0 ? 0 : u >= 1 ? 1 : u);
          }
        : (t: number): A => {
            const u = t / d;
            return px(e(u <= 0 ? 0 : u >= 1 ? 1 : u));
          }
      : (t: number): A => px(e === null ? (t >= 0 ? 1 : 0) : e(t >= 0 ? 1 : 0));
  const k = kernelFillOf(x);
  const c = rawClip(point, d, NO_LABELS, k ? mappedFill(k.kernel, k.width, 0, d, e) : {});
  const C = k && x.fill ? linearCoefficientsOf(x.fill) : undefined;
  if (k && C && C.length === 3 * k.width) linearLeaves.set(c, { d, ease: e, C, w: k.width });
  return describeAs(c, () => ({
    kind: 'clip',
    params: e === null ? { duration: d } : { duration: d, ease: e },
    duration: d,
    children: [{ of: x, base: (b) => b.map((t) => leafU(d, e, t)) }],
  }));
}

/** Registers the description of a track: its entries in start order, each shown over its own time. */
function describeTrack<A>(c: Clip<A>, S: Float64Array, C: readonly Clip<A>[]): Clip<A> {
  return describeAs(c, () => ({
    kind: 'track',
    duration: c.duration,
    children: C.map((e, k) => {
      const s = S[k] as number;
      return { of: e, base: (b: readonly number[]) => b.map((t) => t - s), window: [s, s + e.duration] as const };
    }),
  }));
}

/** Re-registers a composition made by `track` under its own kind and parameters. */
function renamed<A>(c: Clip<A>, kind: string, params?: Readonly<Record<string, unknown>>): Clip<A> {
  const inner = describerOf(c);
  if (!inner) return c;
  return describeAs(c, (): DescribedSpec => (params ? { ...inner(), kind, params } : { ...inner(), kind }));
}

/** A leaf `clip(linear(I, a, b), d, ease?)` over a flat dictionary: what a track inlines. */
interface LinearLeaf {
  readonly d: number;
  readonly ease: Easing | null;
  /** `[a0, b0, b0 - a0, a1, …]` (see `linearCoefficientsOf`). */
  readonly C: Float64Array;
  readonly w: number;
}
const linearLeaves = new WeakMap<object, LinearLeaf>();

/** The leaf's base value at local time `lt`, exactly as its `point` computes it. */
function leafU(d: number, e: Easing | null, lt: number): number {
  let u: number;
  if (d > 0) {
    u = lt / d;
    u = u <= 0 ? 0 : u >= 1 ? 1 : u;
  } else u = lt >= 0 ? 1 : 0;
  return e !== null ? e(u) : u;
}

/** The index of the entry that wins at `t`: the last start <= t (0 before the first). O(log n). */
function entryAt(S: Float64Array, t: number): number {
  const n = S.length;
  if (!(t >= (S[1] ?? Infinity))) return 0;
  if (t >= (S[n - 1] as number)) return n - 1;
  let lo = 1, hi = n - 1; // S[lo] <= t < S[hi]
  while (hi - lo > 1) {
    const mid = (lo + hi) >> 1;
    if ((S[mid] as number) <= t) lo = mid;
    else hi = mid;
  }
  return lo;
}

/**
 * The entry of `t` for a kernel walking its bases, from the previous entry `k` (`n` = `S.length`):
 * entry k covers S[k] <= t < S[k + 1] (entry 0 also takes t < S[0]). Ascending bases cost O(1)
 * per value (same entry or the next); any other jump searches with `entryAt`.
 */
function walkEntry(S: Float64Array, n: number, k: number, t: number): number {
  const inK = (k === 0 || t >= (S[k] as number)) && (k + 1 >= n || t < (S[k + 1] as number));
  if (inK) return k;
  if (k + 1 < n && t >= (S[k + 1] as number) && (k + 2 >= n || t < (S[k + 2] as number))) return k + 1;
  return entryAt(S, t);
}

function mergeLabels(parts: readonly { readonly labels: Readonly<Record<string, number>>; readonly shift: number }[]): Readonly<Record<string, number>> {
  let any = false;
  const out: Record<string, number> = {};
  for (const { labels, shift } of parts) {
    for (const key of Object.keys(labels)) {
      any = true;
      out[key] = (labels[key] as number) + shift;
    }
  }
  return any ? Object.freeze(out) : NO_LABELS;
}

/**
 * Places clips at start times on one track (the primitive every other composition compiles to).
 * The value at `t` is the winning clip's (see the placement rule in the module notes: the latest
 * start at or before `t`, ties to the later entry) at `t - start`. Labels of the entries are kept,
 * shifted by their starts (a later entry's label of the same name wins). Duration:
 * `max(start + clip.duration)`. Seeking is a binary search over the sorted starts.
 * @example
 * const a = clip(linear(numberInterp, 0, 1), 2);
 * const b = clip(linear(numberInterp, 10, 20), 1);
 * const t = track([{ clip: a, start: 0 }, { clip: b, start: 1.5 }]);
 * t.duration; // 2.5
 * sample(t, [1, 1.5, 2, 3]); // [0.5, 10, 15, 20]
 */
export function track<A>(entries: readonly Placed<A>[]): Clip<A> {
  const fn = 'track';
  if (!Array.isArray(entries) || entries.length === 0) {
    throw new RangeError(`${fn}: entries must be a non-empty array of { clip, start }, got ${Array.isArray(entries) ? '[]' : show(entries)}`);
  }
  const n = entries.length;
  for (let i = 0; i < n; i++) {
    const e: unknown = entries[i];
    if (typeof e !== 'object' || e === null) throw new TypeError(`${fn}: entry ${i} must be { clip, start }, got ${show(e)}`);
    checkClip(fn, `entry ${i}'s clip`, (e as Placed<A>).clip);
    checkSeconds(fn, `entry ${i}'s start`, (e as Placed<A>).start);
  }
  // Stable sort by start: ties keep the composition order, so the later entry wins.
  const order = Array.from({ length: n }, (_, i) => i).sort((i, j) => (entries[i] as Placed<A>).start - (entries[j] as Placed<A>).start || i - j);
  const S = new Float64Array(n);
  const C = new Array<Clip<A>>(n);
  const P = new Array<(t: number) => A>(n);
  let duration = 0;
  for (let k = 0; k < n; k++) {
    const e = entries[order[k] as number] as Placed<A>;
    S[k] = e.start;
    C[k] = e.clip;
    P[k] = e.clip.point;
    const end = e.start + e.clip.duration;
    if (end > duration) duration = end;
  }
  const labels = mergeLabels(entries.map((e) => ({ labels: e.clip.labels, shift: e.start })));
  // Every entry a linear leaf of one width (the tween case): durations, easings and coefficients
  // in flat tables, evaluated inline (no call per level), exactly as the leaves compute.
  const leaves = C.map((c) => linearLeaves.get(c));
  const lw = leaves[0]?.w;
  const flat = lw !== undefined && leaves.every((l) => l !== undefined && l.w === lw);
  const D = new Float64Array(flat ? n : 0);
  const LE: (Easing | null)[] = [];
  const LC = new Float64Array(flat ? 3 * (lw as number) * n : 0);
  if (flat) {
    leaves.forEach((l, k) => {
      const leaf = l as LinearLeaf;
      D[k] = leaf.d;
      LE.push(leaf.ease);
      LC.set(leaf.C, 3 * (lw as number) * k);
    });
  }
  const point =
    flat && lw === 1
      ? ((t: number): number => {
          const k = n === 1 ? 0 : entryAt(S, t);
          const u = leafU(D[k] as number, LE[k] as Easing | null, t - (S[k] as number));
          const c = 3 * k;
          return u < 0.5 ? (LC[c] as number) + (LC[c + 2] as number) * u : (LC[c + 1] as number) - (LC[c + 2] as number) * (1 - u);
        }) as unknown as (t: number) => A
      : n === 1
        ? (t: number): A => (P[0] as (t: number) => A)(t - (S[0] as number))
        : (t: number): A => {
            const k = entryAt(S, t);
            return (P[k] as (t: number) => A)(t - (S[k] as number));
          };
  if (flat) {
    const w = lw as number;
    const fillFlat = markKernel((base, out, offset, stride) => {
      const m = base.length;
      let k = 0;
      for (let i = 0, o = offset; i < m; i++, o += stride) {
        const t = base[i] as number;
        k = walkEntry(S, n, k, t);
        const u = leafU(D[k] as number, LE[k] as Easing | null, t - (S[k] as number));
        if (u < 0.5) for (let j = 0, c = 3 * w * k; j < w; j++, c += 3) out[o + j] = (LC[c] as number) + (LC[c + 2] as number) * u;
        else for (let j = 0, c = 3 * w * k; j < w; j++, c += 3) out[o + j] = (LC[c + 1] as number) - (LC[c + 2] as number) * (1 - u);
      }
    });
    return describeTrack(rawClip(point, duration, labels, { fill: fillFlat, width: w }), S, C);
  }
  // A kernel when every entry has one of the same width.
  const ks = C.map((c) => kernelFillOf(c));
  const w = ks[0]?.width;
  let fill: { fill?: Fill; width?: number } = {};
  if (w !== undefined && ks.every((k) => k !== undefined && k.width === w)) {
    const K = ks.map((k) => (k as { kernel: Kernel }).kernel);
    const one = new Float64Array(1);
    fill = {
      fill: markKernel((base, out, offset, stride) => {
        const m = base.length;
        let k = 0;
        for (let i = 0, o = offset; i < m; i++, o += stride) {
          const t = base[i] as number;
          k = walkEntry(S, n, k, t);
          one[0] = t - (S[k] as number);
          (K[k] as Kernel)(one, out, o, stride);
        }
      }),
      width: w,
    };
  }
  return describeTrack(rawClip(point, duration, labels, fill), S, C);
}

/**
 * Plays clips one after another: each starts when the previous ends. Duration: the sum.
 * At a joint, the later clip wins (its first value).
 * @example
 * const s = sequence(clip(linear(numberInterp, 0, 1), 1), clip(linear(numberInterp, 5, 6), 2));
 * s.duration; // 3
 * sample(s, [0.5, 1, 2, 3]); // [0.5, 5, 5.5, 6]
 */
export function sequence<A>(...parts: readonly Clip<A>[]): Clip<A> {
  if (parts.length === 0) throw new RangeError('sequence: needs at least one clip, got none');
  parts.forEach((c, i) => checkClip('sequence', `clip ${i}`, c));
  let start = 0;
  const t = track(
    parts.map((c) => {
      const e = { clip: c, start };
      start += c.duration;
      return e;
    }),
  );
  return renamed(t, 'sequence');
}

/**
 * Plays clips one after another, each starting `seconds` before the previous one ends (a negative
 * value leaves a gap): GSAP's `'>-=seconds'` chain. Where two overlap, the later one wins.
 * A `RangeError` if a start would fall before 0.
 * @example
 * const o = overlap(0.5, clip(linear(numberInterp, 0, 1), 1), clip(linear(numberInterp, 5, 6), 1));
 * o.duration; // 1.5
 * sample(o, [0.25, 0.5, 1.5]); // [0.25, 5, 6]
 */
export function overlap<A>(seconds: number, ...parts: readonly Clip<A>[]): Clip<A> {
  checkFinite('overlap', 'seconds', seconds);
  if (parts.length === 0) throw new RangeError('overlap: needs at least one clip, got none');
  parts.forEach((c, i) => checkClip('overlap', `clip ${i}`, c));
  let start = 0;
  const t = track(
    parts.map((c, i) => {
      if (i > 0) {
        start = start + (parts[i - 1] as Clip<A>).duration - seconds;
        if (start < 0) throw new RangeError(`overlap: clip ${i} would start at ${show(start)} s, before 0 (overlap ${show(seconds)} s is longer than what precedes it)`);
      }
      return { clip: c, start };
    }),
  );
  return renamed(t, 'overlap', { seconds });
}

/**
 * Delays a clip by `seconds` (>= 0): it holds its first value until then. Duration: `seconds + c.duration`.
 * @example
 * sample(offset(clip(linear(numberInterp, 0, 1), 1), 0.5), [0, 0.5, 1, 1.5]); // [0, 0, 0.5, 1]
 */
export function offset<A>(c: Clip<A>, seconds: number): Clip<A> {
  checkClip('offset', 'c', c);
  checkSeconds('offset', 'seconds', seconds);
  return renamed(track([{ clip: c, start: seconds }]), 'offset', { seconds });
}

/**
 * Adds a label (a named time in seconds, default the clip's end) to a clip; labels travel with the
 * clip through every composition, shifted by its start.
 * @example
 * const c = label(sequence(clip(linear(numberInterp, 0, 1), 1), clip(linear(numberInterp, 1, 0), 1)), 'turn', 1);
 * c.labels.turn; // 1
 * sequence(clip(linear(numberInterp, 0, 0), 0.5), c).labels.turn; // 1.5
 */
export function label<A>(c: Clip<A>, name: string, time: number = c.duration): Clip<A> {
  checkClip('label', 'c', c);
  if (typeof name !== 'string' || name.length === 0) throw new TypeError(`label: name must be a non-empty string, got ${show(name)}`);
  checkFinite('label', 'time', time);
  const labels = Object.freeze({ ...c.labels, [name]: time });
  const l = rawClip(c.point, c.duration, labels, c.fill && c.width !== undefined ? { fill: c.fill, width: c.width } : {});
  return describeAs(l, () => ({ kind: 'label', params: { name, time }, duration: l.duration, children: [{ of: c }] }));
}

/**
 * Plays a clip backwards: the value at `t` is `c` at `duration - t`; labels are mirrored.
 * @example
 * sample(reverseClip(clip(linear(numberInterp, 0, 10), 2)), [0, 0.5, 2]); // [10, 7.5, 0]
 */
export function reverseClip<A>(c: Clip<A>): Clip<A> {
  checkClip('reverseClip', 'c', c);
  const d = c.duration;
  const p = c.point;
  const labels: Record<string, number> = {};
  for (const key of Object.keys(c.labels)) labels[key] = d - (c.labels[key] as number);
  const k = kernelFillOf(c);
  const r = rawClip((t: number) => p(d - t), d, Object.keys(labels).length ? Object.freeze(labels) : NO_LABELS, k ? mappedFill(k.kernel, k.width, 1, d) : {});
  return describeAs(r, () => ({ kind: 'reverseClip', duration: d, children: [{ of: c, base: (b) => b.map((t) => d - t) }] }));
}

/** Options of {@link repeatClip}. */
export interface RepeatOptions {
  /** Every other repetition plays backwards (GSAP's `yoyo`, the paper's `rock` in time). */
  readonly yoyo?: boolean;
}

/**
 * Plays a clip `count` times in a row (GSAP's `repeat: count - 1`), backwards every other time
 * with `yoyo`. Duration: `count * c.duration`. At each joint the next repetition wins.
 * Labels are those of the first repetition.
 * @example
 * const c = clip(linear(numberInterp, 0, 10), 1);
 * sample(repeatClip(c, 2), [0.5, 1, 1.5, 2]); // [5, 0, 5, 10]
 * sample(repeatClip(c, 2, { yoyo: true }), [0.5, 1, 1.5, 2]); // [5, 10, 5, 0]
 */
export function repeatClip<A>(c: Clip<A>, count: number, options: RepeatOptions = {}): Clip<A> {
  checkClip('repeatClip', 'c', c);
  checkInteger('repeatClip', 'count', count, 1);
  const yoyo = options.yoyo ?? false;
  if (typeof yoyo !== 'boolean') throw new TypeError(`repeatClip: options.yoyo must be a boolean, got ${show(yoyo)}`);
  const d = c.duration;
  if (!(d > 0)) throw new RangeError(`repeatClip: the clip must last longer than 0 s, got ${show(d)}`);
  const p = c.point;
  const total = count * d;
  const r = rawClip(
    (t: number) => {
      if (t <= 0) return p(t);
      let k = Math.floor(t / d);
      if (k > count - 1) k = count - 1;
      const local = t >= total ? (t - total) + d : t - k * d;
      return yoyo && (k & 1) === 1 ? p(d - local) : p(local);
    },
    total,
    c.labels,
    {},
  );
  return describeAs(r, () => ({
    kind: 'repeatClip',
    params: yoyo ? { count, yoyo } : { count },
    duration: total,
    // One part per repetition (the first 64), each over its own time.
    children: Array.from({ length: Math.min(count, 64) }, (_, k) => ({
      of: c,
      base: (b: readonly number[]) => b.map((t) => (yoyo && (k & 1) === 1 ? d - (t - k * d) : t - k * d)),
      window: [k * d, (k + 1) * d] as const,
    })),
  }));
}

/**
 * The clip as a stream over [0, 1]: base value `u` shows time `u * duration` (so `baseWith(n)`
 * gives n + 1 evenly spaced frames of the whole clip). Use it to apply the paper's combinators
 * (`ease` a whole composition, `seq`, `rock`) or to bind a clip in `createTimeline`. Keeps the
 * clip's kernel.
 * @example
 * sample(normalized(clip(linear(numberInterp, 0, 10), 4)), baseWith(4)); // [0, 2.5, 5, 7.5, 10]
 */
export function normalized<A>(c: Clip<A>): Stream<A> {
  checkClip('normalized', 'c', c);
  const d = c.duration;
  const p = c.point;
  const k = kernelFillOf(c);
  const s = pointwise((u: number) => p(u * d), k ? mappedFill(k.kernel, k.width, 2, d) : {});
  return describeAs(s, () => ({ kind: 'normalized', duration: d, children: [{ of: c, base: (b) => b.map((u) => u * d) }] }));
}

/**
 * The times (seconds) at which to sample a clip at `fps` frames per second: `k / fps` for
 * `k = 0, 1, …` while below the duration, then the duration itself (so the last frame is the
 * clip's end). `run(withTime(map(c, act), time), clipTimes(c, fps))` plays it; frame `k` is
 * time `k / fps`.
 * @example
 * clipTimes(clip(linear(numberInterp, 0, 1), 0.1), 30); // [0, 0.03333333333333333, 0.06666666666666667, 0.1]
 */
export function clipTimes(c: Clip<unknown> | number, fps: number): number[] {
  const d = typeof c === 'number' ? c : (checkClip('clipTimes', 'c', c), c.duration);
  checkSeconds('clipTimes', 'duration', d);
  checkFinite('clipTimes', 'fps', fps);
  if (!(fps > 0)) throw new RangeError(`clipTimes: fps must be > 0, got ${show(fps)}`);
  const out: number[] = [];
  // Within a millionth of a frame of the end counts as the end (no extra sliver frame).
  const n = Math.ceil(d * fps - 1e-6);
  for (let k = 0; k < n; k++) out.push(k / fps);
  out.push(d);
  return out;
}
