/**
 * The runner's side of the timeline panel: where each Kinema call of a program was made, and the
 * running sequence's description laid out as blocks on rows.
 *
 * Source locations: the program's `@kinema/core` import is a view of core whose builders
 * (generators, combinators, clips, keyframes, times) record their call site on what they return,
 * with `annotate`, while the program builds. The site is the first stack frame in the program;
 * sucrase keeps lines but not columns, so the column is found in the original line as the same
 * occurrence of the called name as in the evaluated line, and the call's end by matching its
 * parentheses. Nothing of this is in the library: it costs the library nothing.
 *
 * Layout (`layoutTimeline`): every part of the description with a non-empty span becomes a block
 * on a row below its parent; the parts under one parent share rows where their spans do not
 * overlap (the two halves of a `seq`) and take rows of their own where they do (`zip`, `par`,
 * overlapping clips), so a block never covers another on its row.
 * @module
 */
import { annotate, describe, descriptionLabel, type Base, type Description, type SourceLocation } from '@kinema/core';
import { LIMITS, type TimelineBlock, type TimelineData } from '../shared/protocol.js';
import { PROGRAM_URL } from './evaluate.js';

/** The core exports whose results get a call site (what builds a stream, a clip, a sequence or a time). */
export const RECORDED = new Set([
  'constant', 'linear', 'bezier', 'catmullRom', 'bSpline', 'slidingWindow', 'makeStream', 'pointwise',
  'zip', 'map', 'withBase', 'repeat', 'repeatDropped', 'loop', 'loopDropped', 'seq', 'reverse', 'rock', 'par', 'ease',
  'withTime', 'parSequences', 'timerTime', 'callbackTime', 'createTimeline',
  'keyframes', 'clip', 'track', 'sequence', 'overlap', 'offset', 'label', 'reverseClip', 'repeatClip', 'normalized',
  'spring', 'retarget', 'noise', 'noiseVec', 'constantSpeed', 'pathRotation', 'derivative', 'reduceMotion', 'onReducedMotion',
]);

const SITE = new RegExp(`${PROGRAM_URL.replace('.', '\\.')}:(\\d+):(\\d+)`);

/** The 1-based line and column of the first program frame of a stack, if any. */
export function programFrame(stack: string): { line: number; column: number } | null {
  const m = SITE.exec(stack);
  return m ? { line: Number(m[1]), column: Number(m[2]) } : null;
}

/** The local names under which `source` imports `name` from `@kinema/core` (`name` itself, aliases, `ns.name`). */
export function localNames(source: string, name: string): string[] {
  const out = new Set<string>([name]);
  const named = /import\s*(?:type\s+)?\{([^}]*)\}\s*from\s*['"]@kinema\/core['"]/g;
  for (let m = named.exec(source); m; m = named.exec(source)) {
    for (const part of (m[1] as string).split(',')) {
      const a = /^\s*(?:type\s+)?([A-Za-z_$][\w$]*)\s+as\s+([A-Za-z_$][\w$]*)\s*$/.exec(part);
      if (a && a[1] === name) out.add(a[2] as string);
    }
  }
  const ns = /import\s*\*\s*as\s+([A-Za-z_$][\w$]*)\s*from\s*['"]@kinema\/core['"]/g;
  for (let m = ns.exec(source); m; m = ns.exec(source)) out.add(`${m[1]}.${name}`);
  return [...out];
}

function escape(s: string): string {
  return s.replace(/[.*+?^${}()|[\]\\]/g, '\\$&');
}

/** Start offsets of the calls `name(` (any of `names`) in `text`, in order. */
function callsIn(text: string, names: readonly string[]): number[] {
  const re = new RegExp(`(?<![\\w$.])(?:${names.map(escape).join('|')})\\s*(?:<[^()]*>)?\\s*\\(`, 'g');
  const out: number[] = [];
  for (let m = re.exec(text); m; m = re.exec(text)) out.push(m.index);
  return out;
}

/** The offset just past the parenthesis closing the one opened at or after `from` (skipping strings and comments), or -1. */
export function callEnd(source: string, from: number): number {
  let i = source.indexOf('(', from);
  if (i < 0) return -1;
  let depth = 0;
  for (; i < source.length; i++) {
    const c = source[i];
    if (c === '"' || c === "'" || c === '`') {
      const q = c;
      for (i++; i < source.length && source[i] !== q; i++) if (source[i] === '\\') i++;
    } else if (c === '/' && source[i + 1] === '/') {
      while (i < source.length && source[i] !== '\n') i++;
    } else if (c === '/' && source[i + 1] === '*') {
      const e = source.indexOf('*/', i + 2);
      i = e < 0 ? source.length : e + 1;
    } else if (c === '(' || c === '[' || c === '{') depth++;
    else if (c === ')' || c === ']' || c === '}') {
      depth--;
      if (depth === 0) return i + 1;
    }
  }
  return -1;
}

/**
 * Where in `source` the call of `name` is that the evaluated code made at (`line`, `column`) of
 * `evaluated` (lines are the same in both). `null` when the line has no such call.
 */
export function locateCall(source: string, evaluated: string, name: string, line: number, column: number): SourceLocation | null {
  const srcLines = source.split('\n');
  const evLines = evaluated.split('\n');
  const src = srcLines[line - 1];
  const ev = evLines[line - 1];
  if (src === undefined || ev === undefined) return null;
  // In the evaluated line the call reads `_core.name.call(void 0, `, `(0, _core.name)(`, `ns.name(` or `name(`.
  const evCalls: number[] = [];
  const re = new RegExp(`(?<![\\w$])(?:[\\w$]+\\.)?${escape(name)}(?:\\.call)?\\s*\\)?\\s*\\(`, 'g');
  for (let m = re.exec(ev); m; m = re.exec(ev)) evCalls.push(m.index);
  // The call the stack points into: the last one starting before the reported column.
  let k = 0;
  for (let j = 0; j < evCalls.length; j++) if ((evCalls[j] as number) < column) k = j;
  const calls = callsIn(src, localNames(source, name));
  const at = calls[Math.min(k, calls.length - 1)];
  if (at === undefined) return null;
  let offset = 0;
  for (let j = 0; j < line - 1; j++) offset += (srcLines[j] as string).length + 1;
  const end = callEnd(source, offset + at);
  const loc: { line: number; column: number; endLine?: number; endColumn?: number } = { line, column: at + 1 };
  if (end > 0) {
    const before = source.slice(0, end);
    loc.endLine = before.split('\n').length;
    loc.endColumn = end - before.lastIndexOf('\n');
  }
  return loc;
}

/**
 * A view of `core` for one program: each export in {@link RECORDED} records its call site on its
 * result while `recording()` says so (the program is being built). Other exports are core's own.
 */
export function recordingCore<T extends object>(core: T, source: string, evaluated: () => string, recording: () => boolean): T {
  const out: Record<string, unknown> = { ...(core as Record<string, unknown>) };
  // A program building streams in a loop pays for at most MAX_RECORDED call sites (the timeline
  // shows at most MAX_BLOCKS parts anyway).
  let left = MAX_RECORDED;
  for (const name of RECORDED) {
    const f = (core as Record<string, unknown>)[name];
    if (typeof f !== 'function') continue;
    const wrapped = function (this: unknown, ...args: unknown[]): unknown {
      const r: unknown = (f as (...a: unknown[]) => unknown).apply(this, args);
      if (left > 0 && recording() && typeof r === 'object' && r !== null) {
        left--;
        const site = programFrame(new Error().stack ?? '');
        const loc = site ? locateCall(source, evaluated(), name, site.line, site.column) : null;
        if (loc) annotate(r, { source: loc });
      }
      return r;
    };
    Object.defineProperty(wrapped, 'name', { value: name });
    out[name] = wrapped;
  }
  return out as T;
}

/** Most call sites recorded per program. */
export const MAX_RECORDED = 2000;

/** Most blocks and rows sent to the editor. */
export const MAX_BLOCKS = 600;
export const MAX_ROWS = 40;

/** Kinds whose block is drawn by its children only when it has a single child with the same span (pure wrappers). */
const KIND_MAX = 40;

function clip(text: string, max: number): string {
  return text.length > max ? `${text.slice(0, max - 1)}…` : text;
}

/** Rows a part takes: its own, then its children's lanes (see the module notes). */
function heights(d: Description, memo: Map<Description, number>): number {
  const known = memo.get(d);
  if (known !== undefined) return known;
  const lanes = lanesOf(d);
  let h = 1;
  for (const lane of lanes) h += Math.max(...lane.map((c) => heights(c, memo)));
  memo.set(d, h);
  return h;
}

function visible(d: Description): boolean {
  return d.span !== undefined && d.span[1] > d.span[0];
}

/** The children of `d` in lanes: each lane holds parts whose spans do not overlap, in order. */
function lanesOf(d: Description): Description[][] {
  const lanes: { end: number; items: Description[] }[] = [];
  for (const c of d.children) {
    if (!visible(c)) continue;
    const [s, e] = c.span as readonly [number, number];
    let lane = lanes.find((l) => l.end <= s);
    if (!lane) lanes.push((lane = { end: -Infinity, items: [] }));
    lane.items.push(c);
    lane.end = e;
  }
  return lanes.map((l) => l.items);
}

/**
 * The blocks of a description (see the module notes), in depth-first order, at most
 * {@link MAX_BLOCKS}, on at most {@link MAX_ROWS} rows.
 */
export function layoutTimeline(d: Description, length: number): TimelineData {
  const blocks: TimelineBlock[] = [];
  const memo = new Map<Description, number>();
  let cut = false;
  const place = (e: Description, row: number, parent: number): void => {
    if (blocks.length >= MAX_BLOCKS || row >= MAX_ROWS) {
      cut = true;
      return;
    }
    const span = e.span as readonly [number, number];
    const index = blocks.length;
    const block: { -readonly [K in keyof TimelineBlock]: TimelineBlock[K] } = {
      row,
      start: span[0],
      end: span[1],
      kind: clip(e.kind, KIND_MAX),
      label: clip(descriptionLabel(e), LIMITS.timelineLabel),
      parent,
      last: index,
      period: e.period !== undefined && e.period > 0 ? e.period : null,
      source: e.source
        ? { line: e.source.line, column: e.source.column, endLine: e.source.endLine ?? e.source.line, endColumn: e.source.endColumn ?? e.source.column + 1 }
        : null,
    };
    blocks.push(block);
    let next = row + 1;
    for (const lane of lanesOf(e)) {
      for (const c of lane) place(c, next, index);
      next += Math.max(...lane.map((c) => heights(c, memo)));
    }
    block.last = blocks.length - 1;
  };
  if (visible(d)) place(d, 0, -1);
  const rows = blocks.reduce((m, b) => Math.max(m, b.row + 1), 0);
  return { length, rows, blocks, note: cut ? `the first ${blocks.length} parts are shown` : null };
}

/** The timeline of a run of `sequence` on `base`, or `null` when it cannot be described. */
export function timelineOf(sequence: unknown, base: Base, length: number): TimelineData | null {
  try {
    return layoutTimeline(describe(sequence as object, base, { maxNodes: MAX_BLOCKS, maxDepth: MAX_ROWS }), length);
  } catch {
    return null;
  }
}
