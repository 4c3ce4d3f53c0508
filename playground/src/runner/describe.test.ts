import * as core from '@kinema/core';
import { baseWith, describe as describeStream, type Description } from '@kinema/core';
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { parseRunnerMessage, parseTimeline } from '../shared/validate.js';
import { callEnd, layoutTimeline, locateCall, recordingCore, timelineOf } from './describe.js';
import { evaluate, transpile } from './evaluate.js';

/** Builds `source` with the recording view of core; returns its exports. */
function build(source: string): Record<string, unknown> {
  let code = '';
  let recording = true;
  const view = recordingCore({ ...core }, source, () => code, () => recording);
  code = transpile(source);
  const mod = evaluate(code, new Map<string, unknown>([['@kinema/core', view]]), () => {});
  recording = false;
  return mod as Record<string, unknown>;
}

/** The text of `source` in a described part's source range. */
function textOf(source: string, d: Description): string {
  const s = d.source;
  if (!s) return '';
  const lines = source.split('\n');
  let from = 0;
  for (let i = 0; i < s.line - 1; i++) from += (lines[i] as string).length + 1;
  let to = 0;
  for (let i = 0; i < (s.endLine ?? s.line) - 1; i++) to += (lines[i] as string).length + 1;
  return source.slice(from + s.column - 1, to + (s.endColumn ?? s.column) - 1);
}

const PROGRAM = `import { linear, numberInterp, seq, rock as swing } from '@kinema/core';
import * as K from '@kinema/core';
const a = linear(numberInterp, 0, 1), b = linear(numberInterp, 1, 0);
export const x = seq(swing(a), K.repeat(
  b, 2));`;

describe('source locations of Kinema calls', () => {
  it('each part carries the exact range of the call that built it (aliases, namespaces, two calls on a line, multi-line calls)', () => {
    const x = build(PROGRAM)['x'] as core.Stream<number>;
    const d = describeStream(x);
    expect(textOf(PROGRAM, d)).toBe('seq(swing(a), K.repeat(\n  b, 2))');
    expect(textOf(PROGRAM, d.children[0] as Description)).toBe('swing(a)');
    expect(textOf(PROGRAM, d.children[0]?.children[0] as Description)).toBe('linear(numberInterp, 0, 1)');
    expect(textOf(PROGRAM, d.children[1] as Description)).toBe('K.repeat(\n  b, 2)');
    expect(textOf(PROGRAM, d.children[1]?.children[0] as Description)).toBe('linear(numberInterp, 1, 0)');
    expect(d.children[1]?.children[0]?.source).toEqual({ line: 3, column: 43, endLine: 3, endColumn: 69 });
  });

  it('records nothing once the program is built', () => {
    let recording = true;
    const view = recordingCore({ ...core }, '', () => '', () => recording);
    recording = false;
    expect(describeStream(view.linear(core.numberInterp, 0, 1)).source).toBeUndefined();
  });

  it('callEnd skips strings and comments; locateCall gives null for a line without the call', () => {
    const s = "f(')', /* ) */ g(1), \"(\") + 1";
    expect(s.slice(0, callEnd(s, 0))).toBe("f(')', /* ) */ g(1), \"(\")");
    expect(locateCall('const a = 1;', 'const a = 1;', 'linear', 1, 5)).toBeNull();
  });
});

describe('layoutTimeline', () => {
  const a = core.linear(core.numberInterp, 0, 1);
  it('puts seq halves side by side on one row and zip parts on rows of their own', () => {
    const t = layoutTimeline(describeStream(core.seq(a, core.map(core.zip(a, a), ([p]) => p)), baseWith(6)), 7);
    expect(t.blocks.map((b) => [b.kind, b.row, b.start, b.end, b.parent])).toEqual([
      ['seq', 0, 0, 7, -1],
      ['linear', 1, 0, 4, 0],
      ['map', 1, 4, 7, 0],
      ['zip', 2, 4, 7, 2],
      ['linear', 3, 4, 7, 3],
      ['linear', 4, 4, 7, 3],
    ]);
    expect(t.rows).toBe(5);
    expect(t.blocks[0]?.last).toBe(5);
    expect(t.blocks[2]?.last).toBe(5);
  });

  it('blocks on one row never overlap, and lie inside their parent (property)', () => {
    const leaf = fc.constant(a);
    const tree = fc.letrec<{ s: core.Stream<number> }>((tie) => ({
      s: fc.oneof(
        { maxDepth: 4, depthIdentifier: 'layout' },
        leaf,
        fc.tuple(tie('s'), tie('s')).map(([x, y]) => core.seq(x, y)),
        fc.tuple(tie('s'), tie('s')).map(([x, y]) => core.map(core.zip(x, y), ([p]) => p)),
        tie('s').map((x) => core.rock(x)),
        fc.tuple(tie('s'), fc.integer({ min: 1, max: 3 })).map(([x, n]) => core.repeat(x, n)),
      ),
    })).s;
    fc.assert(
      fc.property(tree, fc.integer({ min: 1, max: 40 }), (x, n) => {
        const t = layoutTimeline(describeStream(x, baseWith(n)), core.frames(x, baseWith(n)).length);
        for (const b of t.blocks) {
          const p = t.blocks[b.parent];
          if (p) {
            expect(b.row).toBeGreaterThan(p.row);
            expect(b.start >= p.start && b.end <= p.end).toBe(true);
          }
          for (const c of t.blocks) if (c !== b && c.row === b.row) expect(c.end <= b.start || c.start >= b.end).toBe(true);
        }
        expect(parseTimeline(t)).toEqual(t);
      }),
      { numRuns: 150 },
    );
  });

  it('timelineOf describes a sequence; a repeat carries its period', () => {
    const q = core.withTime(core.map(core.repeat(a, 3), () => () => {}), core.instantaneous);
    const t = timelineOf(q, baseWith(3), 12);
    expect(t?.blocks.map((b) => [b.kind, b.start, b.end, b.period])).toEqual([
      ['withTime', 0, 12, null],
      ['map', 0, 12, null],
      ['repeat', 0, 12, 4],
      ['linear', 0, 4, null],
    ]);
    expect(timelineOf({}, baseWith(2), 3)?.blocks).toEqual([]);
  });
});

describe('parseTimeline: the editor checks what the runner sends', () => {
  const good = layoutTimeline(describeStream(core.seq(core.linear(core.numberInterp, 0, 1), core.linear(core.numberInterp, 0, 1)), baseWith(4)), 5);
  const msg = (timeline: unknown) => ({ kinema: 1, type: 'timeline', id: 3, timeline });
  it('accepts a laid-out timeline and null, and rebuilds it from known fields', () => {
    expect(parseRunnerMessage(msg(good))).toEqual({ kinema: 1, type: 'timeline', id: 3, timeline: good });
    expect(parseRunnerMessage(msg(null))).toEqual({ kinema: 1, type: 'timeline', id: 3, timeline: null });
    const extra = { ...good, blocks: good.blocks.map((b) => ({ ...b, evil: '<img>' })), __proto__: { polluted: true } };
    const parsed = parseRunnerMessage(msg(extra));
    expect(parsed && 'timeline' in parsed ? Object.keys(parsed.timeline?.blocks[0] ?? {}) : []).not.toContain('evil');
  });

  it('drops forged shapes', () => {
    const b0 = good.blocks[0] as object;
    const forged: unknown[] = [
      { ...good, blocks: Array.from({ length: 601 }, () => b0) },
      { ...good, rows: 41 },
      { ...good, blocks: [{ ...b0, row: 5 }] },
      { ...good, blocks: [{ ...b0, parent: 0 }] },
      { ...good, blocks: [{ ...b0, last: 7 }] },
      { ...good, blocks: [{ ...b0, start: -1 }] },
      { ...good, blocks: [{ ...b0, end: NaN }] },
      { ...good, blocks: [{ ...b0, kind: '<script>' }] },
      { ...good, blocks: [{ ...b0, label: 'x'.repeat(201) }] },
      { ...good, blocks: [{ ...b0, source: { line: 0, column: 1, endLine: 1, endColumn: 1 } }] },
      { ...good, blocks: [{ ...b0, period: 0 }] },
      { ...good, length: -1 },
      'timeline',
    ];
    for (const f of forged) expect(parseRunnerMessage(msg(f)), JSON.stringify(f).slice(0, 80)).toBeNull();
  });
});
