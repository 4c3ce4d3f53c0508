/**
 * `describe(x, base?)` (packages/core/src/stream/describe.ts): the tree follows the construction,
 * lengths agree with `frames(x, base).length`, spans nest and place `seq`/clip/keyframe parts,
 * printing is stable, describing changes no frame value, and trees are bounded.
 */
import fc from 'fast-check';
import { describe as group, expect, test } from 'vitest';
import {
  annotate,
  baseDownSample,
  baseWith,
  bezier,
  bSpline,
  catmullRom,
  clip,
  clipTimes,
  constant,
  createTimeline,
  cssEasing,
  describe,
  descriptionLabel,
  ease,
  easings,
  formatDescription,
  frames,
  instantaneous,
  keyframes,
  linear,
  loop,
  loopDropped,
  makeStream,
  map,
  normalized,
  numberInterp,
  overlap,
  par,
  parSequences,
  repeat,
  repeatClip,
  repeatDropped,
  reverse,
  rock,
  sample,
  seq,
  sequence,
  slidingWindow,
  steps,
  take,
  timerTime,
  track,
  withBase,
  withTime,
  zip,
  type Base,
  type Description,
  type Stream,
} from '@kinema/core';
import { anyBase, smallDouble } from '../arbitraries.js';

/** The kinds of a tree, as a nested structure. */
interface Shape {
  readonly kind: string;
  readonly children: readonly Shape[];
}
const shape = (d: Description): Shape => ({ kind: d.kind, children: d.children.map(shape) });
const all = (d: Description): Description[] => [d, ...d.children.flatMap(all)];

interface Built {
  readonly stream: Stream<number>;
  readonly shape: Shape;
  readonly label: string;
}
const built = (stream: Stream<number>, kind: string, children: readonly Built[], label: string): Built =>
  ({ stream, shape: { kind, children: children.map((c) => c.shape) }, label, [fc.toStringMethod]: () => label }) as Built;

const leaf: fc.Arbitrary<Built> = fc.oneof(
  fc.tuple(smallDouble, smallDouble).map(([a, b]) => built(linear(numberInterp, a, b), 'linear', [], `linear(${a}, ${b})`)),
  fc.tuple(smallDouble, smallDouble, smallDouble, smallDouble).map((p) => built(bezier(numberInterp, ...p), 'bezier', [], 'bezier')),
  fc.tuple(smallDouble, smallDouble, smallDouble, smallDouble).map((p) => built(catmullRom(numberInterp, ...p), 'catmullRom', [], 'catmullRom')),
  fc.tuple(smallDouble, smallDouble, smallDouble, smallDouble).map((p) => built(bSpline(numberInterp, ...p), 'bSpline', [], 'bSpline')),
  fc.array(smallDouble, { minLength: 4, maxLength: 7 }).map((p) => built(slidingWindow(numberInterp, p), 'slidingWindow', [], 'slidingWindow')),
  fc.integer({ min: 0, max: 4 }).map((n) => built(makeStream((b) => ({ length: b.length + n, at: (i) => i })), 'stream', [], `makeStream(+${n})`)),
);

/** Random finite compositions with the tree each should describe as. */
const composed: fc.Arbitrary<Built> = fc.letrec<{ s: Built }>((tie) => ({
  s: fc.oneof(
    { maxDepth: 4, depthIdentifier: 'described' },
    leaf,
    tie('s').map((x) => built(map(x.stream, (v) => 2 * v), 'map', [x], `map(${x.label})`)),
    fc.tuple(tie('s'), tie('s')).map(([x, y]) => built(map(zip(x.stream, y.stream), ([a, b]) => a - b), 'map', [built(zip(x.stream, y.stream) as never, 'zip', [x, y], '')], `zip(${x.label}, ${y.label})`)),
    fc.tuple(tie('s'), tie('s')).map(([x, y]) => built(seq(x.stream, y.stream), 'seq', [x, y], `seq(${x.label}, ${y.label})`)),
    tie('s').map((x) => built(rock(x.stream), 'rock', [x, built(reverse(x.stream), 'reverse', [x], '')], `rock(${x.label})`)),
    tie('s').map((x) => built(reverse(x.stream), 'reverse', [x], `reverse(${x.label})`)),
    fc.tuple(tie('s'), fc.integer({ min: 0, max: 3 })).map(([x, n]) => built(repeat(x.stream, n), 'repeat', [x], `repeat(${x.label}, ${n})`)),
    fc.tuple(tie('s'), fc.integer({ min: 0, max: 3 })).map(([x, n]) => built(repeatDropped(x.stream, n), 'repeatDropped', [x], `repeatDropped(${x.label}, ${n})`)),
    tie('s').map((x) => built(withBase(x.stream, (b) => baseDownSample(b, 2)), 'withBase', [x], `withBase(${x.label})`)),
    tie('s').map((x) => built(ease(x.stream, easings.quadInOut), 'ease', [x], `ease(${x.label})`)),
  ),
})).s;

/** Whether the frames of `x` on `base` can be read (empty passes and the like throw). */
function lengthOf(x: Stream<unknown>, base: Base): number | undefined {
  try {
    return frames(x, base).length;
  } catch {
    return undefined;
  }
}

group('describe: the tree follows the construction', () => {
  test('kinds and children match how the stream was built (property)', () => {
    fc.assert(
      fc.property(composed, (x) => {
        expect(shape(describe(x.stream))).toEqual(x.shape);
      }),
      { numRuns: 300 },
    );
  });

  test('generators carry their arguments as given', () => {
    const p = [0, 1, 2, 3] as const;
    expect(describe(linear(numberInterp, 2, 5)).params).toEqual({ from: 2, to: 5 });
    expect(describe(bezier(numberInterp, ...p)).params).toEqual({ c1: 0, c2: 1, c3: 2, c4: 3 });
    expect(describe(catmullRom(numberInterp, ...p)).params).toEqual({ p0: 0, p1: 1, p2: 2, p3: 3 });
    expect(describe(catmullRom(numberInterp, ...p, { alpha: 0.5 })).params).toEqual({ p0: 0, p1: 1, p2: 2, p3: 3, alpha: 0.5 });
    expect(describe(bSpline(numberInterp, ...p)).params).toEqual({ p0: 0, p1: 1, p2: 2, p3: 3 });
    expect(describe(slidingWindow(numberInterp, [0, 1, 2, 3, 4], 'catmullRom', { closed: true })).params).toEqual({ points: 5, segment: 'catmullRom', closed: true });
    expect(describe(constant(7)).params).toEqual({ value: 7 });
    expect(describe(repeat(linear(numberInterp, 0, 1), 3)).params).toEqual({ count: 3 });
    const f = (v: number) => v + 1;
    expect(describe(map(linear(numberInterp, 0, 1), f)).params).toEqual({ f });
    expect(describe(ease(linear(numberInterp, 0, 1), easings.backOut)).params).toEqual({ easing: easings.backOut });
  });

  test('a user stream is { kind: "stream" }; loops, par and sequences have their kinds', () => {
    const user = makeStream((b) => ({ length: b.length, at: (i) => i }));
    expect(describe(user)).toEqual({ kind: 'stream', params: {}, children: [] });
    const a = linear(numberInterp, 0, 1);
    expect(shape(describe(loop(a)))).toEqual({ kind: 'loop', children: [{ kind: 'linear', children: [] }] });
    expect(describe(loopDropped(a)).kind).toBe('loopDropped');
    const act = map(a, () => () => {});
    expect(shape(describe(par(act, act)))).toEqual({ kind: 'par', children: [shape(describe(act)), shape(describe(act))] });
    const q = withTime(act, instantaneous);
    const d = describe(q, baseWith(4));
    expect(d.kind).toBe('withTime');
    expect(d.params.time).toBe(instantaneous);
    expect(descriptionLabel(d)).toBe('withTime(time: instantaneous)');
    expect(d.length).toBe(5);
    expect(describe(parSequences(q, q)).children.map((c) => c.kind)).toEqual(['withTime', 'withTime']);
    expect(descriptionLabel(describe(withTime(act, timerTime({ period: 50 }))))).toBe('withTime(time: timerTime(period: 50))');
  });

  test('easings are shown by name', () => {
    const a = linear(numberInterp, 0, 1);
    expect(descriptionLabel(describe(ease(a, easings.cubicOut)))).toBe('ease(easing: cubicOut)');
    expect(descriptionLabel(describe(ease(a, steps(4))))).toBe('ease(easing: steps(4, jump-end))');
    expect(descriptionLabel(describe(ease(a, cssEasing('ease-in'))))).toBe('ease(easing: cssEasing("ease-in"))');
    expect(descriptionLabel(describe(ease(a, (t) => t)))).toBe('ease(easing: ƒ)');
  });
});

group('describe: lengths and spans on a base', () => {
  test('the root length is frames(x, base).length; a seq is the sum of its parts (property)', () => {
    fc.assert(
      fc.property(composed, anyBase, (x, base) => {
        const n = lengthOf(x.stream, base);
        const d = describe(x.stream, base);
        if (n !== undefined) expect(d.length).toBe(n);
        for (const e of all(d)) {
          if (e.kind === 'seq' && e.children.every((c) => c.length !== undefined)) {
            expect(e.length).toBe((e.children[0]?.length as number) + (e.children[1]?.length as number));
          }
        }
      }),
      { numRuns: 300 },
    );
  });

  test('every part shows inside its parent, seq parts side by side (property)', () => {
    fc.assert(
      fc.property(composed, anyBase, (x, base) => {
        if (lengthOf(x.stream, base) === undefined) return;
        const d = describe(x.stream, base);
        expect(d.span).toEqual([0, d.length]);
        const check = (e: Description): void => {
          for (const c of e.children) {
            if (e.span && c.span) {
              expect(c.span[0]).toBeGreaterThanOrEqual(e.span[0]);
              expect(c.span[1]).toBeLessThanOrEqual(e.span[1]);
            }
            check(c);
          }
          if (e.kind === 'seq' && e.span) {
            const [a, b] = e.children as [Description, Description];
            expect(a.span?.[0]).toBe(e.span[0]);
            expect(b.span?.[0]).toBe(Math.min(e.span[0] + (a.length as number), e.span[1]));
          }
        };
        check(d);
      }),
      { numRuns: 300 },
    );
  });

  test('without a base only infinite streams have a length', () => {
    expect(describe(linear(numberInterp, 0, 1)).length).toBeUndefined();
    expect(describe(loop(linear(numberInterp, 0, 1))).length).toBe(Infinity);
    expect(describe(constant(1)).length).toBe(Infinity);
  });

  test('repeat and loop have a period; a loop is infinite', () => {
    const a = linear(numberInterp, 0, 1);
    const r = describe(repeat(a, 3), baseWith(4));
    expect([r.length, r.period, r.children[0]?.span]).toEqual([15, 5, [0, 5]]);
    const rd = describe(repeatDropped(a, 3), baseWith(4));
    expect([rd.length, rd.period]).toEqual([12, 4]);
    const l = describe(loopDropped(a), baseWith(4));
    expect([l.length, l.period, l.span]).toEqual([Infinity, 4, [0, Infinity]]);
  });

  test('clips on a sequence show over frames proportional to their durations', () => {
    const a = clip(linear(numberInterp, 0, 1), 1);
    const b = clip(linear(numberInterp, 1, 0), 2);
    const s = sequence(a, b);
    const base = clipTimes(s, 10); // 0, 0.1, …, 3: 31 frames
    const d = describe(map(s, (v) => () => void v), base);
    const seqD = d.children[0] as Description;
    expect(seqD.kind).toBe('sequence');
    expect(seqD.duration).toBe(3);
    expect(seqD.children.map((c) => c.span)).toEqual([[0, 10], [10, 31]]);
    expect(seqD.children.map((c) => c.duration)).toEqual([1, 2]);
    // The leaf inside a clip shows only where the clip does.
    expect(seqD.children[1]?.children[0]?.span).toEqual([10, 31]);
    const o = describe(overlap(0.5, a, b), clipTimes(2.5, 2)); // 0, 0.5, …, 2.5
    expect(o.kind).toBe('overlap');
    expect(o.params).toEqual({ seconds: 0.5 });
    expect(o.children.map((c) => c.span)).toEqual([[0, 2], [1, 6]]);
    const t = describe(track([{ clip: a, start: 2 }, { clip: b, start: 0 }]), [0, 1, 2, 3]);
    expect(t.children.map((c) => c.span)).toEqual([[0, 2], [2, 4]]); // start order
  });

  test('repeatClip, reverseClip, normalized and keyframe segments', () => {
    const a = clip(linear(numberInterp, 0, 1), 1);
    const r = describe(repeatClip(a, 3, { yoyo: true }), clipTimes(3, 2)); // 0, 0.5, …, 3
    expect(r.params).toEqual({ count: 3, yoyo: true });
    expect(r.children.map((c) => c.span)).toEqual([[0, 2], [2, 4], [4, 7]]);
    const n = describe(normalized(a), baseWith(4));
    expect([n.kind, n.duration, n.children[0]?.kind]).toEqual(['normalized', 1, 'clip']);
    const k = describe(keyframes(numberInterp, [{ value: 0 }, { at: 0.25, value: 1, ease: easings.quadIn }, { value: 5 }]), baseWith(8));
    expect(k.params.count).toBe(3);
    expect(k.children.map((c) => [c.kind, c.span])).toEqual([['segment', [0, 2]], ['segment', [2, 9]]]);
    expect(k.children[1]?.params).toEqual({ from: 1, to: 5, ease: easings.quadIn });
  });

  test('a timeline shows each binding from its start to its end (seconds)', () => {
    const tl = createTimeline();
    tl.add(linear(numberInterp, 0, 1), { x: 0 }, 'x', { start: 1, duration: 1 });
    tl.add(clip(linear(numberInterp, 0, 1), 3), { y: 0 }, 'y');
    const d = describe(tl, [0, 0.5, 1, 1.5, 2, 2.5, 3]);
    expect([d.kind, d.params, d.duration]).toEqual(['timeline', { bindings: 2 }, 3]);
    expect(d.children.map((c) => [c.kind, c.span])).toEqual([['linear', [2, 4]], ['normalized', [0, 7]]]); // half-open windows; the last one closed
  });
});

group('describe: costs and guarantees', () => {
  test('describing changes no frame value (property)', () => {
    fc.assert(
      fc.property(composed, anyBase, (x, base) => {
        const n = lengthOf(x.stream, base);
        if (n === undefined) return;
        const before = take(x.stream, base, n);
        describe(x.stream, base);
        describe(x.stream);
        expect(take(x.stream, base, n)).toEqual(before);
      }),
      { numRuns: 200 },
    );
  });

  test('trees are bounded: a doubling DAG and a deep chain', () => {
    let x: Stream<number> = linear(numberInterp, 0, 1);
    for (let i = 0; i < 30; i++) x = seq(x, x);
    const d = describe(x, baseWith(8), { maxNodes: 200 });
    const nodes = all(d);
    expect(nodes.filter((e) => !e.truncated).length).toBeLessThanOrEqual(200);
    expect(nodes.some((e) => e.truncated)).toBe(true);
    expect(d.length).toBe(frames(x, baseWith(8)).length);
    let y: Stream<number> = linear(numberInterp, 0, 1);
    for (let i = 0; i < 10_000; i++) y = map(y, (v) => v);
    const e = describe(y, baseWith(2));
    expect(e.length).toBe(3);
    const chain: Description[] = [];
    for (let c: Description | undefined = e; c; c = c.children[0]) chain.push(c);
    expect(chain.length).toBe(65); // 64 levels, then the cut
    expect(chain.filter((c) => c.truncated).length).toBe(1);
    expect(chain[64]?.truncated).toBe(true);
  });

  test('annotate adds a label and a source; frames are unchanged', () => {
    const x = linear(numberInterp, 0, 10);
    expect(annotate(x, { label: 'fade', source: { line: 3, column: 7, endLine: 3, endColumn: 30 } })).toBe(x);
    const d = describe(seq(x, x), baseWith(2));
    expect(d.children[0]?.label).toBe('fade');
    expect(d.children[0]?.source).toEqual({ line: 3, column: 7, endLine: 3, endColumn: 30 });
    expect(sample(x, baseWith(2))).toEqual([0, 5, 10]);
  });

  test('bad input: a clear error naming the function and the value', () => {
    expect(() => describe(null as never)).toThrow(/^describe: x must be a stream, a sequence or a timeline, got null/);
    expect(() => describe(linear(numberInterp, 0, 1), [NaN])).toThrow(/^describe: base value 0/);
    expect(() => describe(linear(numberInterp, 0, 1), baseWith(2), { maxNodes: 0 })).toThrow(RangeError);
    expect(() => annotate(linear(numberInterp, 0, 1), { source: { line: 0, column: 1 } })).toThrow(/^annotate: source.line/);
    expect(() => annotate(linear(numberInterp, 0, 1), { label: 5 as never })).toThrow(/^annotate: label must be a string, got 5/);
  });
});

group('formatDescription: stable text', () => {
  test('a rock and a repeat', () => {
    const a = linear(numberInterp, 0, 1);
    expect(formatDescription(describe(seq(rock(a), repeat(ease(a, easings.quadIn), 2)), baseWith(6)))).toBe(
      [
        'seq · 10 frames · frames 0–10',
        '  rock · 4 frames · frames 0–4',
        '    linear(from: 0, to: 1) · 2 frames · frames 0–2',
        '    reverse · 2 frames · frames 2–4',
        '      linear(from: 0, to: 1) · 2 frames · frames 2–4',
        '  repeat(count: 2) · 6 frames · frames 4–10 · period 3',
        '    ease(easing: quadIn) · 3 frames · frames 4–7',
        '      linear(from: 0, to: 1) · 3 frames · frames 4–7',
      ].join('\n'),
    );
  });

  test('a sequence of clips, a loop and no base', () => {
    const c = sequence(clip(linear(numberInterp, 0, 1), 1), clip(keyframes(numberInterp, [{ value: 0 }, { value: 1 }]), 0.5, easings.sineOut));
    expect(formatDescription(describe(c, clipTimes(c, 4)))).toBe(
      [
        'sequence · 7 frames · frames 0–7 · 1.5 s',
        '  clip(duration: 1) · 7 frames · frames 0–4 · 1 s',
        '    linear(from: 0, to: 1) · 7 frames · frames 0–4',
        '  clip(duration: 0.5, ease: sineOut) · 7 frames · frames 4–7 · 0.5 s',
        '    keyframes(count: 2, offsets: [0, 1]) · 7 frames · frames 4–7',
        '      segment(from: 0, to: 1) · 7 frames · frames 4–7',
      ].join('\n'),
    );
    expect(formatDescription(describe(loop(zip(linear(numberInterp, 0.123456789, 2), constant([1, 2, 3, 4, 5])))))).toBe(
      ['loop · Infinity frames', '  zip', '    linear(from: 0.123457, to: 2)', '    constant(value: [1, 2, 3, 4, … 5 items]) · Infinity frames'].join('\n'),
    );
  });
});
