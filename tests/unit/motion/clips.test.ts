/**
 * Clips over seconds: the laws of `packages/core/src/motion/clips.ts` (durations, seek equals
 * sample, sequence, reverse of a sequence, normalized), held against a reference model written
 * independently (a linear scan over the placed clips of a description tree), plus playing through
 * `run`/`withTime`, the frame-loop `Player` and `createTimeline`.
 */
import { describe, expect, it, test } from 'vitest';
import fc from 'fast-check';
import {
  baseWith,
  clip,
  clipTimes,
  constant,
  createTimeline,
  ease,
  easings,
  frames,
  instantaneous,
  isClip,
  keyframes,
  label,
  linear,
  loop,
  map,
  normalized,
  numberInterp,
  offset,
  overlap,
  pointwise,
  repeatClip,
  reverseClip,
  run,
  sample,
  sampleInto,
  seq,
  sequence,
  track,
  vec2Interp,
  withTime,
  type Clip,
  type Vec2,
} from '@kinema/core';
import { frameTime } from '@kinema/webgl';
import { FakeLoop } from '../webgl/helpers.ts';
import { close, isDyadic } from '../core/helpers.ts';

/** A description of a clip composition, evaluated by the reference model and built with the library. */
type Tree =
  | { kind: 'leaf'; a: number; b: number; d: number; eased: boolean }
  | { kind: 'seq'; parts: Tree[] }
  | { kind: 'overlap'; by: number; parts: Tree[] }
  | { kind: 'offset'; s: number; c: Tree }
  | { kind: 'track'; entries: { c: Tree; start: number }[] }
  | { kind: 'reverse'; c: Tree }
  | { kind: 'repeat'; n: number; yoyo: boolean; c: Tree };

const dur = fc.integer({ min: 0, max: 16 }).map((k) => k / 4); // dyadic durations, 0 allowed
const posDur = fc.integer({ min: 1, max: 16 }).map((k) => k / 4);
const val = fc.integer({ min: -50, max: 50 });

const treeArb: fc.Arbitrary<Tree> = fc.letrec<{ t: Tree }>((tie) => ({
  t: fc.oneof(
    { depthSize: 'small', withCrossShrink: true },
    fc.record({ kind: fc.constant('leaf' as const), a: val, b: val, d: dur, eased: fc.boolean() }),
    fc.record({ kind: fc.constant('seq' as const), parts: fc.array(tie('t'), { minLength: 1, maxLength: 4 }) }),
    fc.record({ kind: fc.constant('track' as const), entries: fc.array(fc.record({ c: tie('t'), start: dur }), { minLength: 1, maxLength: 4 }) }),
    fc.record({ kind: fc.constant('offset' as const), s: dur, c: tie('t') }),
    fc.record({ kind: fc.constant('reverse' as const), c: tie('t') }),
  ),
})).t;

/** Builds the library clip of a tree. */
function build(t: Tree): Clip<number> {
  switch (t.kind) {
    case 'leaf': {
      const x = linear(numberInterp, t.a, t.b);
      return t.eased ? clip(x, t.d, easings.quadIn) : clip(x, t.d);
    }
    case 'seq':
      return sequence(...t.parts.map(build));
    case 'overlap':
      return overlap(t.by, ...t.parts.map(build));
    case 'offset':
      return offset(build(t.c), t.s);
    case 'track':
      return track(t.entries.map((e) => ({ clip: build(e.c), start: e.start })));
    case 'reverse':
      return reverseClip(build(t.c));
    case 'repeat':
      return repeatClip(build(t.c), t.n, { yoyo: t.yoyo });
  }
}

/** The reference duration. */
function refDuration(t: Tree): number {
  switch (t.kind) {
    case 'leaf':
      return t.d;
    case 'seq':
      return t.parts.reduce((s, p) => s + refDuration(p), 0);
    case 'overlap': {
      let start = 0, end = 0;
      t.parts.forEach((p, i) => {
        if (i > 0) start += refDuration(t.parts[i - 1]!) - t.by;
        end = Math.max(end, start + refDuration(p));
      });
      return end;
    }
    case 'offset':
      return t.s + refDuration(t.c);
    case 'track':
      return Math.max(...t.entries.map((e) => e.start + refDuration(e.c)));
    case 'reverse':
      return refDuration(t.c);
    case 'repeat':
      return t.n * refDuration(t.c);
  }
}

/** The reference value at time `s`: placed children scanned linearly for the latest start <= s. */
function refValue(t: Tree, s: number): number {
  const placed = (children: { c: Tree; start: number }[]): number => {
    let win = -1;
    for (let i = 0; i < children.length; i++) if (children[i]!.start <= s && (win < 0 || children[i]!.start >= children[win]!.start)) win = i;
    if (win < 0) {
      // Before every start: the first in start order (ties: the first listed).
      win = 0;
      for (let i = 1; i < children.length; i++) if (children[i]!.start < children[win]!.start) win = i;
    }
    return refValue(children[win]!.c, s - children[win]!.start);
  };
  switch (t.kind) {
    case 'leaf': {
      const u = t.d > 0 ? Math.min(1, Math.max(0, s / t.d)) : s >= 0 ? 1 : 0;
      return numberInterp.interp(t.eased ? easings.quadIn(u) : u, t.a, t.b);
    }
    case 'seq': {
      let start = 0;
      return placed(t.parts.map((c) => ({ c, start: (start += refDuration(c)) - refDuration(c) })));
    }
    case 'offset':
      return placed([{ c: t.c, start: t.s }]);
    case 'track':
      return placed(t.entries);
    case 'reverse':
      return refValue(t.c, refDuration(t.c) - s);
    case 'overlap':
    case 'repeat':
      throw new Error('not in the generated trees');
  }
}

const timeArb = (d: number): fc.Arbitrary<number> =>
  fc.oneof(fc.double({ min: -1, max: d + 1, noNaN: true }), fc.integer({ min: -4, max: 4 * d + 4 }).map((k) => k / 4));

describe('compositions follow the reference model', () => {
  test('durations are computed exactly from the composition', () => {
    fc.assert(fc.property(treeArb, (t) => build(t).duration === refDuration(t)));
  });

  test('the value at any time is the reference model’s (latest start wins, ties to the later entry)', () => {
    fc.assert(
      fc.property(
        treeArb.chain((t) => fc.tuple(fc.constant(t), fc.array(timeArb(refDuration(t)), { minLength: 1, maxLength: 12 }))),
        ([t, ts]) => {
          const c = build(t);
          return ts.every((s) => Object.is(c.point(s), refValue(t, s)));
        },
      ),
    );
  });

  test('seek equals sample: point, frames, sample and sampleInto (the kernel) agree exactly', () => {
    fc.assert(
      fc.property(
        treeArb.chain((t) => fc.tuple(fc.constant(t), fc.array(timeArb(refDuration(t)), { maxLength: 30 }), fc.boolean())),
        ([t, ts, sorted]) => {
          const c = build(t);
          const b = sorted ? [...ts].sort((x, y) => x - y) : ts;
          const s = sample(c, b);
          const into = sampleInto(c, b, new Float64Array(b.length));
          expect(c.width).toBe(1); // every leaf is linear over numbers (eased by the clip): the kernel path
          return b.every((v, i) => Object.is(c.point(v), s[i]) && Object.is(frames(c, [v]).at(0), s[i]) && Object.is(into[i], s[i]));
        },
      ),
    );
  });
});

describe('laws', () => {
  const dyadicTime = fc.integer({ min: -8, max: 80 }).map((k) => k / 8);
  const leaf = fc.record({ a: val, b: val, d: posDur }).map(({ a, b, d }) => clip(linear(numberInterp, a, b), d));

  test('sequence(a, b) is a before a.duration and b after', () => {
    fc.assert(
      fc.property(leaf, leaf, fc.double({ min: -1, max: 10, noNaN: true }), (a, b, t) => {
        const s = sequence(a, b);
        return Object.is(s.point(t), t < a.duration ? a.point(t) : b.point(t - a.duration));
      }),
    );
  });

  test('reverse of a sequence is the sequence of the reverses, except at the joint', () => {
    fc.assert(
      fc.property(leaf, leaf, fc.oneof(dyadicTime, fc.double({ min: -1, max: 10, noNaN: true })), (a, b, t) => {
        const left = reverseClip(sequence(a, b));
        const right = sequence(reverseClip(b), reverseClip(a));
        if (t === b.duration) return Object.is(left.point(t), b.point(0)) && Object.is(right.point(t), a.point(a.duration));
        // Exact on dyadic times; elsewhere d - t and its halves round differently (1e-9 relative).
        const l = left.point(t), r = right.point(t);
        return left.duration === right.duration && (isDyadic(t) ? Object.is(l, r) : close(l, r));
      }),
    );
  });

  test('continuous at the joint: the reverse of a sequence equals the sequence of the reverses everywhere', () => {
    fc.assert(
      fc.property(val, val, val, posDur, posDur, fc.double({ min: -1, max: 10, noNaN: true }), (x, y, z, d1, d2, t) => {
        const a = clip(linear(numberInterp, x, y), d1);
        const b = clip(linear(numberInterp, y, z), d2);
        const l = reverseClip(sequence(a, b)).point(t), r = sequence(reverseClip(b), reverseClip(a)).point(t);
        return isDyadic(t) ? Object.is(l, r) : close(l, r);
      }),
    );
  });

  test('reverseClip is an involution; normalized(c) at u is c at u * duration', () => {
    fc.assert(
      fc.property(treeArb, fc.double({ min: -0.5, max: 1.5, noNaN: true }), (t, u) => {
        const c = build(t);
        const d = c.duration;
        return Object.is(reverseClip(reverseClip(c)).point(u * d), c.point(d - (d - u * d))) && Object.is(normalized(c).point!(u), c.point(u * d));
      }),
    );
  });

  test('overlap: each clip starts `by` before the previous ends; duration as the header says', () => {
    fc.assert(
      fc.property(leaf, leaf, fc.integer({ min: -4, max: 4 }).map((k) => k / 4), (a, b, by) => {
        fc.pre(a.duration - by >= 0);
        const o = overlap(by, a, b);
        const start = a.duration - by;
        return (
          o.duration === Math.max(a.duration, start + b.duration) &&
          Object.is(o.point(start), b.point(0)) &&
          (start === 0 || Object.is(o.point(start / 2), a.point(start / 2)))
        );
      }),
    );
  });

  test('repeatClip: count times, the next repetition wins at a joint, yoyo plays odd passes backwards', () => {
    fc.assert(
      fc.property(leaf, fc.integer({ min: 1, max: 5 }), fc.boolean(), fc.double({ min: -1, max: 30, noNaN: true }), (c, n, yoyo, t) => {
        const r = repeatClip(c, n, { yoyo });
        const d = c.duration;
        expect(r.duration).toBe(n * d);
        let want: number;
        if (t <= 0) want = c.point(t);
        else {
          const k = Math.min(n - 1, Math.floor(t / d));
          const local = t >= n * d ? d + (t - n * d) : t - k * d;
          want = yoyo && k % 2 === 1 ? c.point(d - local) : c.point(local);
        }
        return Object.is(r.point(t), want);
      }),
    );
  });

  it('labels travel with their clip, shifted by its start, mirrored by reverseClip', () => {
    const a = label(clip(linear(numberInterp, 0, 1), 2), 'mid', 1);
    const b = label(clip(linear(numberInterp, 1, 0), 1), 'end');
    const s = sequence(a, b, a);
    expect(s.labels).toEqual({ mid: 4, end: 3 }); // the later 'mid' wins
    expect(reverseClip(s).labels).toEqual({ mid: 1, end: 2 });
    expect(offset(b, 0.5).labels).toEqual({ end: 1.5 });
    expect(Object.isFrozen(s.labels)).toBe(true);
  });

  it('a zero-length clip is an instant: its start value before 0, its end value from 0', () => {
    const set = clip(linear(numberInterp, 3, 7), 0);
    expect(sample(set, [-1, 0, 1])).toEqual([3, 7, 7]);
    expect(sample(sequence(clip(linear(numberInterp, 0, 1), 1), set, clip(constant(9), 1)), [0.5, 1, 1.5])).toEqual([0.5, 9, 9]);
  });

  it('generic values: vector keyframes in a sequence keep the vector kernel', () => {
    const k = keyframes(vec2Interp, [{ value: [0, 0] as Vec2 }, { value: [1, 2] as Vec2, ease: easings.quadOut }, { value: [4, 4] as Vec2 }]);
    const s = sequence(clip(k, 2), reverseClip(clip(k, 1)));
    expect(s.width).toBe(2);
    const b = clipTimes(s, 8);
    expect(Array.from(sampleInto(s, b, new Float64Array(2 * b.length)))).toEqual(sample(s, b).flat());
  });
});

describe('seeking cost: one leaf evaluation per seek, whatever the number of clips', () => {
  it('a sequence of 10^4 clips evaluates exactly one leaf per seek', () => {
    let calls = 0;
    const leaves = Array.from({ length: 10_000 }, (_, i) =>
      clip(
        pointwise((u) => {
          calls++;
          return i + u;
        }),
        0.5 + (i % 3) * 0.25,
      ),
    );
    const s = sequence(...leaves);
    calls = 0;
    for (const t of [0, 1234.5, s.duration / 2, s.duration, s.duration + 1]) s.point(t);
    expect(calls).toBe(5);
    // And the value is the right leaf's.
    let start = 0;
    for (let i = 0; i < 4321; i++) start += 0.5 + (i % 3) * 0.25;
    expect(s.point(start)).toBe(4321);
  });
});

describe('playing a clip', () => {
  const c = sequence(clip(linear(numberInterp, 0, 10), 1), clip(keyframes(numberInterp, [{ value: 10 }, { value: 30 }, { value: 20 }]), 0.5));

  it('through run and withTime on clipTimes (frame k is time k / fps)', () => {
    const log: number[] = [];
    run(withTime(map(c, (v) => () => log.push(v)), instantaneous), clipTimes(c, 10));
    expect(log).toEqual(clipTimes(c, 10).map((t) => c.point(t)));
    expect(log.length).toBe(16);
    expect(log[15]).toBe(20);
  });

  it('through the frame-loop Player: seek(k) and seekTime(seconds)', () => {
    const loop = new FakeLoop();
    const seen: number[] = [];
    const player = run(withTime(map(c, (v) => () => seen.push(v)), frameTime({ loop, fps: 20, autoplay: false, reducedMotion: false })), clipTimes(c, 20));
    expect(player.length).toBe(31);
    player.seekTime(1.25);
    expect(player.frame).toBe(25);
    expect(seen.at(-1)).toBe(c.point(1.25));
    player.seek(10);
    expect(seen.at(-1)).toBe(c.point(0.5));
    player.seekTime(99);
    expect(seen.at(-1)).toBe(20);
    expect(() => player.seekTime(Number.NaN)).toThrow(/^Player.seekTime: seconds must be a finite number, got NaN/);
    player.dispose();
  });

  it('through createTimeline: a clip binds for its duration, through its kernel', () => {
    const tl = createTimeline();
    const o = { x: NaN, y: NaN };
    tl.add(c, o, 'x', { start: 2 });
    tl.add(c, o, 'y', { start: 0, duration: 3 }); // stretched to 3 s
    expect(tl.duration).toBe(3.5);
    for (const t of [0, 2, 2.7, 3.25, 3.5, 9]) {
      tl.seek(t);
      expect(o.x).toBe(c.point(Math.min(c.duration, Math.max(0, t - 2))));
      expect(o.y).toBe(c.point(Math.min(1, Math.max(0, t / 3)) * c.duration));
    }
  });

  it('normalized lets the paper’s combinators act on a whole composition', () => {
    const n = normalized(c);
    expect(sample(ease(n, easings.quadIn), [0, 0.5, 1])).toEqual([c.point(0), c.point(0.25 * 1.5), 20]);
    expect(sample(seq(n, n), baseWith(2))).toEqual([c.point(0), c.point(1.5), c.point(0.75)]);
  });
});

describe('bad input throws at construction', () => {
  const a = clip(linear(numberInterp, 0, 1), 1);
  it.each([
    [() => clip(linear(numberInterp, 0, 1), -1), /^clip: duration must be >= 0 seconds, got -1/],
    [() => clip(linear(numberInterp, 0, 1), Number.NaN), /^clip: duration must be a finite number, got NaN/],
    [() => clip(seq(linear(numberInterp, 0, 1), linear(numberInterp, 1, 0)), 1), /^clip: x must be pointwise/],
    [() => clip(loop(linear(numberInterp, 0, 1)), 1), /^clip: x must be pointwise/],
    [() => sequence(), /^sequence: needs at least one clip/],
    [() => sequence(a, linear(numberInterp, 0, 1) as unknown as Clip<number>), /^sequence: clip 1 must be a clip/],
    [() => track([]), /^track: entries must be a non-empty array/],
    [() => track([{ clip: a, start: -0.5 }]), /^track: entry 0's start must be >= 0 seconds, got -0.5/],
    [() => overlap(2, a, a), /^overlap: clip 1 would start at -1 s/],
    [() => offset(a, -1), /^offset: seconds must be >= 0 seconds, got -1/],
    [() => repeatClip(a, 0), /^repeatClip: count must be an integer >= 1, got 0/],
    [() => repeatClip(clip(constant(1), 0), 2), /^repeatClip: the clip must last longer than 0 s/],
    [() => label(a, ''), /^label: name must be a non-empty string/],
    [() => clipTimes(a, 0), /^clipTimes: fps must be > 0, got 0/],
  ])('%#', (f, message) => {
    expect(f).toThrow(message);
  });

  it('isClip tells clips from other streams', () => {
    expect(isClip(a)).toBe(true);
    expect(isClip(linear(numberInterp, 0, 1))).toBe(false);
    expect(isClip(normalized(a))).toBe(false);
  });
});
