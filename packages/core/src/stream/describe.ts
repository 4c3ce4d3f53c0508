/**
 * A stream describes itself: `describe(x, base?)` gives a small tree of {@link Description}s (the
 * kind of each part, its parameters, its inputs, and on a base its length in frames and the frames
 * it shows in), and `formatDescription` prints it as indented text.
 *
 * How it costs nothing when unused: combinators build nodes that keep their kind and inputs
 * (`stream/node.ts`); generators and the clip and keyframe builders register a lazy thunk when
 * they are called (`stream/described.ts`); a timeline keeps its bindings, described by
 * `timelineDescriber` in `timeline/timeline.ts`, which only `describe` imports. Nothing is
 * evaluated until `describe` runs, and nothing runs per frame.
 *
 * Laws (property-tested in `tests/unit/core/describe.test.ts`):
 * - the tree follows the construction: `describe(seq(x, y)).children` are `describe(x)` and
 *   `describe(y)`, `describe(linear(I, a, b))` is `{ kind: 'linear', params: { from: a, to: b } }`;
 * - on a base, every part's `length` is its own frame count on the base it sees, so the root's is
 *   `frames(x, base).length` (`Infinity` for an infinite stream); without a base only infinite
 *   streams have a length;
 * - spans: the root shows in `[0, length)`; `seq(x, y)` puts `x` at its start and `y` after
 *   `x`'s length; `repeat`/`loop` put their input's first pass at their start (`period` frames
 *   per pass); a clip on a track, a keyframe segment or a timeline binding shows where the base
 *   values fall in its window; a part never shows outside its parent;
 * - describing reads no frame and changes no frame value; a tree has at most `maxNodes` parts
 *   and `maxDepth` levels (the rest is cut, `truncated: true`), so a deep or shared (DAG)
 *   expression is described in bounded time.
 * @module
 */
import { checkInteger, checkOptions, show } from '../errors.js';
import { annotationOf, describerOf, setAnnotation, type DescribedChild, type DescribedSpec, type SourceLocation } from './described.js';
import { easings } from './ease.js';
import { KIND_EASE, KIND_LOOP, KIND_LOOP_DROPPED, KIND_MAP, KIND_PAR, KIND_REPEAT, KIND_REPEAT_DROPPED, KIND_REVERSE, KIND_SEQ, KIND_WITH_BASE, KIND_ZIP, Node } from './node.js';
import { timelineDescriber } from '../timeline/timeline.js';
import { checkBase, type Base, type Stream } from './stream.js';

export type { SourceLocation } from './described.js';

/**
 * One part of a described stream (see {@link describe}).
 *
 * `kind` names the generator or combinator (`'linear'`, `'seq'`, `'rock'`, `'clip'`, `'track'`,
 * `'keyframes'`, `'withTime'`, `'timeline'`, …; `'stream'` for a user's `makeStream`), `params` its
 * arguments as given (control points, counts, easing names), `children` its inputs in argument
 * order.
 */
export interface Description {
  /** The generator, combinator or builder that made this part. */
  readonly kind: string;
  /** Its arguments (values as given; functions by name). */
  readonly params: Readonly<Record<string, unknown>>;
  /** Its inputs, in argument order. */
  readonly children: readonly Description[];
  /** Frames of this part on the base it sees (when `describe` was given a base; `Infinity` when infinite). */
  readonly length?: number;
  /** The frames of the root in which this part shows, `[first, end)` (on a base; `end` may be `Infinity`). */
  readonly span?: readonly [number, number];
  /** Frames per pass of `repeat`, `repeatDropped`, `loop`, `loopDropped` (on a base). */
  readonly period?: number;
  /** Seconds, for clips, keyframe-free compositions and timelines. */
  readonly duration?: number;
  /** A name given with {@link annotate}. */
  readonly label?: string;
  /** Where the code that built it is (given with {@link annotate}). */
  readonly source?: SourceLocation;
  /** `true` when the tree was cut here (past `maxNodes` or `maxDepth`). */
  readonly truncated?: true;
}

/** Options of {@link describe}. */
export interface DescribeOptions {
  /** Most parts in the tree (default 1000). */
  readonly maxNodes?: number;
  /** Most levels in the tree (default 64). */
  readonly maxDepth?: number;
}

/** What {@link describe} takes: a stream, a sequence (from `withTime`), or a timeline (from `createTimeline`). */
export type Describable = Stream<unknown> | { readonly actions: Stream<unknown>; readonly time: unknown } | object;

const NAMES: Record<number, string> = {
  [KIND_MAP]: 'map',
  [KIND_ZIP]: 'zip',
  [KIND_WITH_BASE]: 'withBase',
  [KIND_EASE]: 'ease',
  [KIND_REPEAT]: 'repeat',
  [KIND_REPEAT_DROPPED]: 'repeatDropped',
  [KIND_LOOP]: 'loop',
  [KIND_LOOP_DROPPED]: 'loopDropped',
  [KIND_SEQ]: 'seq',
  [KIND_REVERSE]: 'reverse',
  [KIND_PAR]: 'par',
};

let easingNames: Map<unknown, string> | undefined;

/** How `x` describes itself: its registered thunk, or a timeline's own description. */
function specOf(x: object): (() => DescribedSpec) | undefined {
  return describerOf(x) ?? timelineDescriber(x);
}

/** The name of an easing or function: `'quadIn'`, `'steps(4, jump-end)'`, a function's own name, or `'ƒ'`. */
function functionName(f: unknown): string {
  easingNames ??= new Map(Object.entries(easings).map(([k, v]) => [v, k]));
  const known = easingNames.get(f);
  if (known !== undefined) return known;
  if (typeof f === 'function' || (typeof f === 'object' && f !== null)) {
    const spec = specOf(f as object);
    if (spec) return descriptionLabel(finish(spec(), [], undefined, undefined, undefined, undefined));
  }
  return typeof f === 'function' && f.name ? f.name : 'ƒ';
}

interface Budget {
  left: number;
  readonly maxDepth: number;
}

type Range = readonly [number, number];

function isStream(x: unknown): x is Stream<unknown> {
  return typeof x === 'object' && x !== null && typeof (x as { frames?: unknown }).frames === 'function';
}

function isSequence(x: unknown): x is { actions: Stream<unknown>; time: unknown } {
  return typeof x === 'object' && x !== null && !isStream(x) && isStream((x as { actions?: unknown }).actions) && 'time' in x;
}

function cut(r: Range | undefined, limit: Range | undefined): Range | undefined {
  if (r === undefined || limit === undefined) return r;
  const a = Math.min(Math.max(r[0], limit[0]), limit[1]);
  const b = Math.max(a, Math.min(r[1], limit[1]));
  return [a, b];
}

/** A stream's own frame count on `base`, `undefined` if applying it throws. */
function lengthOn(x: Stream<unknown>, base: Base): number | undefined {
  try {
    const n = x.frames(base).length;
    return typeof n === 'number' ? n : undefined;
  } catch {
    return undefined;
  }
}

function mapped(f: ((b: Base) => Base) | undefined, base: Base | undefined): Base | undefined {
  if (base === undefined || f === undefined) return base;
  try {
    const b = f(base);
    return Array.isArray(b) ? b : undefined;
  } catch {
    return undefined;
  }
}

/** The frames `[first, end)` of `base` whose values fall in `[from, to)` (`to` included when `closed`). */
function windowFrames(base: Base, from: number, to: number, closed: boolean): Range {
  let first = -1;
  let last = -1;
  for (let j = 0; j < base.length; j++) {
    const v = base[j] as number;
    if (v >= from && (v < to || (closed && v <= to))) {
      if (first < 0) first = j;
      last = j;
    }
  }
  if (first < 0) {
    // No value inside: an empty range where the window would begin.
    let j = 0;
    while (j < base.length && (base[j] as number) < from) j++;
    return [j, j];
  }
  return [first, last + 1];
}

function finish(
  spec: { kind: string; params?: Readonly<Record<string, unknown>> | undefined; duration?: number | undefined },
  children: Description[],
  length: number | undefined,
  span: Range | undefined,
  period: number | undefined,
  x: object | undefined,
): Description {
  const d: {
    kind: string;
    params: Readonly<Record<string, unknown>>;
    children: readonly Description[];
    length?: number;
    span?: readonly [number, number];
    period?: number;
    duration?: number;
    label?: string;
    source?: SourceLocation;
  } = { kind: spec.kind, params: spec.params ?? {}, children };
  if (length !== undefined) d.length = length;
  if (span !== undefined) d.span = span;
  if (period !== undefined) d.period = period;
  if (spec.duration !== undefined) d.duration = spec.duration;
  const note = x ? annotationOf(x) : undefined;
  if (note?.label !== undefined) d.label = note.label;
  if (note?.source !== undefined) d.source = note.source;
  return d;
}

function truncated(): Description {
  return { kind: '…', params: {}, children: [], truncated: true };
}

/**
 * Describes `x` (the part shown from root frame `at`, within `limit`) on `base` (`undefined`: no base).
 */
function build(x: unknown, base: Base | undefined, at: number | undefined, limit: Range | undefined, depth: number, budget: Budget): Description {
  if (budget.left <= 0 || depth >= budget.maxDepth) return truncated();
  budget.left--;
  const spec = typeof x === 'object' && x !== null ? specOf(x)?.() : typeof x === 'function' ? specOf(x)?.() : undefined;
  if (x instanceof Node && (spec === undefined || spec.structural === true)) return node(x, spec?.kind, spec?.params, base, at, limit, depth, budget);
  if (spec !== undefined) return leaf(x as object, spec, base, at, limit, depth, budget);
  if (isSequence(x)) {
    const child = build(x.actions, base, at, limit, depth + 1, budget);
    return finish({ kind: 'withTime', params: { time: x.time } }, [child], child.length, child.span, undefined, x);
  }
  if (isStream(x)) {
    const length = base !== undefined ? lengthOn(x, base) : x.infinite ? Infinity : undefined;
    return finish({ kind: 'stream' }, [], length, spanOf(at, length, limit), undefined, x);
  }
  return finish({ kind: typeof x === 'object' && x !== null ? 'object' : typeof x }, [], undefined, undefined, undefined, undefined);
}

function spanOf(at: number | undefined, length: number | undefined, limit: Range | undefined): Range | undefined {
  if (at === undefined || length === undefined) return undefined;
  return cut([at, at + length], limit);
}

/** A registered part: its own length, and its inputs placed by their windows. */
function leaf(x: object, spec: DescribedSpec, base: Base | undefined, at: number | undefined, limit: Range | undefined, depth: number, budget: Budget): Description {
  const length = isStream(x) ? (base !== undefined ? lengthOn(x, base) : x.infinite ? Infinity : undefined) : base?.length;
  const span = spanOf(at, length, limit);
  const kids = spec.children ?? [];
  let maxTo = -Infinity;
  for (const c of kids) if (c.window && c.window[1] > maxTo) maxTo = c.window[1];
  const children: Description[] = [];
  for (const c of kids) {
    const cb = mapped(c.base, base);
    let lim = span;
    if (c.window && base !== undefined && at !== undefined) {
      const w = windowFrames(base, c.window[0], c.window[1], c.window[1] >= maxTo);
      lim = cut([at + w[0], at + w[1]], span);
    }
    if (c.spec !== undefined) children.push(specChild(c, cb, lim, depth + 1, budget));
    else children.push(build(c.of, cb, at, lim, depth + 1, budget));
  }
  return finish(spec, children, length, span, undefined, x);
}

function specChild(c: DescribedChild, base: Base | undefined, lim: Range | undefined, depth: number, budget: Budget): Description {
  if (budget.left <= 0 || depth >= budget.maxDepth) return truncated();
  budget.left--;
  return finish(c.spec as DescribedSpec, [], base?.length, lim, undefined, undefined);
}

function node(
  x: Node<unknown>,
  kindName: string | undefined,
  extra: Readonly<Record<string, unknown>> | undefined,
  base: Base | undefined,
  at: number | undefined,
  limit: Range | undefined,
  depth: number,
  budget: Budget,
): Description {
  const kind = kindName ?? NAMES[x.kind] ?? 'node';
  let params: Record<string, unknown> = {};
  const children: Description[] = [];
  let length: number | undefined;
  let period: number | undefined;
  const sub = (s: Stream<unknown>, b: Base | undefined, a: number | undefined): Description => build(s, b, a, limit, depth + 1, budget);
  switch (x.kind) {
    case KIND_MAP:
    case KIND_WITH_BASE:
    case KIND_EASE: {
      params = x.kind === KIND_EASE ? { easing: x.fn } : { f: x.fn };
      const b = x.kind === KIND_MAP ? base : x.kind === KIND_EASE ? mapped((bb) => bb.map(x.fn as (t: number) => number), base) : mapped(x.fn as (b: Base) => Base, base);
      const c = sub(x.x, b, at);
      children.push(c);
      length = c.length;
      break;
    }
    case KIND_ZIP:
    case KIND_PAR: {
      const a = sub(x.x, base, at);
      const c = sub(x.y as Stream<unknown>, base, at);
      children.push(a, c);
      length = a.length === undefined || c.length === undefined ? undefined : Math.min(a.length, c.length);
      break;
    }
    case KIND_SEQ: {
      let even: Base | undefined;
      let odd: Base | undefined;
      if (base !== undefined) {
        even = base.filter((_, i) => (i & 1) === 0);
        odd = base.filter((_, i) => (i & 1) === 1);
      }
      const a = sub(x.x, even, at);
      const c = sub(x.y as Stream<unknown>, odd, at !== undefined && a.length !== undefined ? at + a.length : undefined);
      children.push(a, c);
      length = a.length === undefined || c.length === undefined ? undefined : a.length + c.length;
      break;
    }
    case KIND_REPEAT:
    case KIND_REPEAT_DROPPED:
    case KIND_LOOP:
    case KIND_LOOP_DROPPED:
    case KIND_REVERSE: {
      if (x.kind === KIND_REPEAT || x.kind === KIND_REPEAT_DROPPED) params = { count: x.n };
      const c = sub(x.x, base, at);
      children.push(c);
      const L = c.length;
      if (L !== undefined) {
        const dropped = x.kind === KIND_REPEAT_DROPPED || x.kind === KIND_LOOP_DROPPED;
        const p = dropped ? Math.max(0, L - 1) : L;
        if (x.kind === KIND_REVERSE) length = L;
        else if (x.kind === KIND_REPEAT) length = L === Infinity ? Infinity : x.n * L;
        else if (x.kind === KIND_REPEAT_DROPPED) length = x.n * p;
        else length = Infinity;
        if (x.kind !== KIND_REVERSE && L !== Infinity) period = p;
      }
      break;
    }
  }
  if (base === undefined) length = x.infinite ? Infinity : undefined;
  else if (length === undefined) length = lengthOn(x, base);
  const span = spanOf(at, length, limit);
  // An input can reach past a node that shows less of it (`repeat(x, 0)`, `zip` of unequal parts).
  const kids = span === undefined ? children : children.map((c) => clampTo(c, span));
  return finish({ kind, params: extra ? { ...params, ...extra } : params }, kids, length, span, period, x);
}

/** `d` with every span cut to `r` (the same object when nothing reaches past it). */
function clampTo(d: Description, r: Range): Description {
  const s = d.span;
  const inside = s === undefined || (s[0] >= r[0] && s[1] <= r[1]);
  const children = d.children.map((c) => clampTo(c, r));
  if (inside && children.every((c, i) => c === d.children[i])) return d;
  const out: Description = { ...d, children };
  if (s !== undefined) (out as { span?: Range }).span = cut(s, r) as Range;
  return out;
}

/**
 * Describes how `x` was built: a tree of its generators and combinators with their parameters
 * (see {@link Description}). With a `base`, each part also gets its length in frames on the base it
 * sees and the frames of the root it shows in (`span`), which is what a timeline draws. `x` may be
 * a stream, a sequence (`withTime`, `parSequences`) or a timeline (`createTimeline`; its base is in
 * seconds). Costs nothing until called (see the module notes); reads no frame.
 *
 * A `TypeError` when `x` is not an object, a `RangeError` for a bad base or options.
 * @example
 * const d = describe(seq(linear(numberInterp, 0, 1), constant(1)), baseWith(4));
 * d.kind; // 'seq'
 * d.children.map((c) => c.kind); // ['linear', 'constant']
 * d.children[0].span; // [0, 3]
 * describe(rock(linear(numberInterp, 0, 1)), baseWith(4)).length; // 5
 */
export function describe(x: Describable, base?: Base, options: DescribeOptions = {}): Description {
  if ((typeof x !== 'object' && typeof x !== 'function') || x === null) {
    throw new TypeError(`describe: x must be a stream, a sequence or a timeline, got ${show(x)}`);
  }
  if (base !== undefined) checkBase('describe', base);
  checkOptions('describe', options);
  const maxNodes = options.maxNodes ?? 1000;
  const maxDepth = options.maxDepth ?? 64;
  checkInteger('describe', 'options.maxNodes', maxNodes, 1);
  checkInteger('describe', 'options.maxDepth', maxDepth, 1);
  return build(x, base, base !== undefined ? 0 : undefined, undefined, 0, { left: maxNodes, maxDepth });
}

/**
 * Names a stream and/or records where it was built, for {@link describe} (and the playground's
 * timeline, which records every call's place this way). Returns `x` itself; frames are unchanged.
 * A `TypeError` for a bad label or location.
 * @example
 * const x = annotate(linear(numberInterp, 0, 1), { label: 'fade', source: { line: 3, column: 11 } });
 * describe(x).label; // 'fade'
 * describe(x).source; // { line: 3, column: 11 }
 */
export function annotate<S extends object>(x: S, annotation: { readonly label?: string; readonly source?: SourceLocation }): S {
  if ((typeof x !== 'object' && typeof x !== 'function') || x === null) throw new TypeError(`annotate: x must be a stream or a sequence, got ${show(x)}`);
  checkOptions('annotate', annotation);
  const { label, source } = annotation;
  if (label !== undefined && typeof label !== 'string') throw new TypeError(`annotate: label must be a string, got ${show(label)}`);
  if (source !== undefined) {
    if (typeof source !== 'object' || source === null) throw new TypeError(`annotate: source must be { line, column }, got ${show(source)}`);
    checkInteger('annotate', 'source.line', source.line, 1);
    checkInteger('annotate', 'source.column', source.column, 1);
    if (source.endLine !== undefined) checkInteger('annotate', 'source.endLine', source.endLine, 1);
    if (source.endColumn !== undefined) checkInteger('annotate', 'source.endColumn', source.endColumn, 1);
  }
  const a: { label?: string; source?: SourceLocation } = {};
  if (label !== undefined) a.label = label;
  if (source !== undefined) {
    const s: { line: number; column: number; endLine?: number; endColumn?: number } = { line: source.line, column: source.column };
    if (source.endLine !== undefined) s.endLine = source.endLine;
    if (source.endColumn !== undefined) s.endColumn = source.endColumn;
    a.source = s;
  }
  setAnnotation(x, a);
  return x;
}

/** A short, stable text for a value: numbers to 6 significant digits, arrays and objects summarised. */
function formatValue(v: unknown, depth = 0): string {
  if (typeof v === 'number') return Number.isInteger(v) || !Number.isFinite(v) ? String(v) : String(Number(v.toPrecision(6)));
  if (typeof v === 'string') return JSON.stringify(v.length > 40 ? `${v.slice(0, 40)}…` : v);
  if (typeof v === 'boolean' || v === null || v === undefined) return String(v);
  if (typeof v === 'function') return functionName(v);
  if (typeof v !== 'object') return typeof v;
  const spec = specOf(v);
  if (spec) return descriptionLabel(finish(spec(), [], undefined, undefined, undefined, undefined));
  if (isStream(v)) return 'stream';
  if (depth >= 2) return Array.isArray(v) || ArrayBuffer.isView(v) ? '[…]' : '{…}';
  if (Array.isArray(v) || ArrayBuffer.isView(v)) {
    const a = v as ArrayLike<unknown>;
    const items: string[] = [];
    for (let i = 0; i < Math.min(4, a.length); i++) items.push(formatValue(a[i], depth + 1));
    if (a.length > 4) items.push(`… ${a.length} items`);
    return `[${items.join(', ')}]`;
  }
  const keys = Object.keys(v).filter((k) => typeof (v as Record<string, unknown>)[k] !== 'function');
  const items = keys.slice(0, 4).map((k) => `${k}: ${formatValue((v as Record<string, unknown>)[k], depth + 1)}`);
  if (keys.length > 4) items.push('…');
  return `{${items.join(', ')}}`;
}

/**
 * The one-line label of a part: its label or kind, then its parameters, e.g.
 * `linear(from: 0, to: 1)` or `repeat(count: 3)`.
 * @example
 * descriptionLabel(describe(linear(numberInterp, 0, 1))); // 'linear(from: 0, to: 1)'
 */
export function descriptionLabel(d: Description): string {
  const keys = Object.keys(d.params);
  const name = d.label !== undefined ? `${d.label} = ${d.kind}` : d.kind;
  if (keys.length === 0) return name;
  return `${name}(${keys.map((k) => `${k}: ${formatValue(d.params[k])}`).join(', ')})`;
}

/**
 * Prints a description as indented text, one part per line: its label, then `· n frames`,
 * `· frames a–b`, `· period p`, `· d s` and `· line:column` where known.
 * @example
 * formatDescription(describe(seq(linear(numberInterp, 0, 1), linear(numberInterp, 1, 0)), baseWith(2))); // 'seq · 3 frames · frames 0–3\n  linear(from: 0, to: 1) · 2 frames · frames 0–2\n  linear(from: 1, to: 0) · 1 frames · frames 2–3'
 */
export function formatDescription(d: Description): string {
  const lines: string[] = [];
  const walk = (e: Description, indent: number): void => {
    let line = '  '.repeat(indent) + descriptionLabel(e);
    if (e.length !== undefined) line += ` · ${e.length} frames`;
    if (e.span !== undefined) line += ` · frames ${e.span[0]}–${e.span[1]}`;
    if (e.period !== undefined) line += ` · period ${e.period}`;
    if (e.duration !== undefined) line += ` · ${formatValue(e.duration)} s`;
    if (e.source !== undefined) line += ` · ${e.source.line}:${e.source.column}`;
    lines.push(line);
    for (const c of e.children) walk(c, indent + 1);
  };
  walk(d, 0);
  return lines.join('\n');
}
