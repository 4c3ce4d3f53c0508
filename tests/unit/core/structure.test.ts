/**
 * The application laws of the combinators (module header of `stream/node.ts`): every distinct
 * (stream, sub-base) pair is applied at most once per application, so nested `rock` and
 * `x = seq(x, x)` cost time linear in the expression, not 2^depth; depth 10^5 of every
 * combinator applies and reads; a 10^4-clip `seq` fold gives the values computed directly from
 * the riffle split of semantics.md section 6.7. Values are checked against a direct array model
 * of section 6 (the reference), on random expressions with shared sub-streams.
 */
import { describe, expect, test } from 'vitest';
import fc from 'fast-check';
import {
  baseDownSample,
  baseRotate,
  baseWith,
  ease,
  easings,
  frames,
  linear,
  loop,
  map,
  numberInterp,
  par,
  repeat,
  repeatDropped,
  reverse,
  rock,
  sample,
  seq,
  take,
  unriffle,
  withBase,
  zip,
  type Base,
  type Stream,
} from '@kinema/core';
import { randomBase } from '../arbitraries.js';

/** A leaf that counts its applications and records each sub-base it sees (empty ones as one). */
function countingLeaf(a = 0, b = 1): { stream: Stream<number>; calls: () => number; bases: Base[] } {
  const inner = linear(numberInterp, a, b);
  const bases: Base[] = [];
  const stream: Stream<number> = {
    infinite: false,
    frames: (base) => {
      bases.push(base);
      return inner.frames(base);
    },
  };
  return { stream, calls: () => bases.length, bases };
}

/** How many of `bases` are the same sub-base (identity; every empty base is one). */
function repeats(bases: readonly Base[]): number {
  const seen = new Set<Base | 'empty'>();
  let dup = 0;
  for (const b of bases) {
    const k = b.length === 0 ? 'empty' : b;
    if (seen.has(k)) dup++;
    seen.add(k);
  }
  return dup;
}

const lerp = (t: number, a: number, b: number): number => numberInterp.interp(t, a, b);

// ---------------------------------------------------------------------------------------------
// A direct model of semantics.md section 6 over arrays, memoised by content so nested sharing
// stays cheap (the model is the reference for values, not for cost).

type Expr =
  | { k: 'leaf'; a: number; b: number }
  | { k: 'map'; x: Expr; c: number }
  | { k: 'zip'; x: Expr; y: Expr }
  | { k: 'seq'; x: Expr; y: Expr }
  | { k: 'rock'; x: Expr }
  | { k: 'reverse'; x: Expr }
  | { k: 'repeat'; x: Expr; n: number }
  | { k: 'repeatDropped'; x: Expr; n: number }
  | { k: 'down'; x: Expr }
  | { k: 'rotate'; x: Expr }
  | { k: 'ease'; x: Expr }
  | { k: 'self'; x: Expr; how: 'seq' | 'zip' };

function model(e: Expr, base: Base, memo = new Map<Expr, Map<string, number[]>>()): number[] {
  let m = memo.get(e);
  if (!m) memo.set(e, (m = new Map()));
  const key = base.join(',');
  const hit = m.get(key);
  if (hit) return hit;
  const go = (x: Expr, b: Base): number[] => model(x, b, memo);
  let out: number[];
  switch (e.k) {
    case 'leaf':
      out = base.map((t) => lerp(t, e.a, e.b));
      break;
    case 'map':
      out = go(e.x, base).map((v) => v + e.c);
      break;
    case 'zip': {
      const xs = go(e.x, base);
      const ys = go(e.y, base);
      out = xs.slice(0, Math.min(xs.length, ys.length)).map((v, i) => v - 2 * (ys[i] as number));
      break;
    }
    case 'seq':
    case 'rock':
    case 'self': {
      const [b1, b2] = unriffle(base);
      if (e.k === 'self' && e.how === 'zip') {
        const xs = go(e.x, base);
        out = xs.map((v) => v - 2 * v);
        break;
      }
      const first = e.k === 'seq' ? e.x : e.x;
      const second = e.k === 'seq' ? go(e.y, b2) : e.k === 'rock' ? go(e.x, b2).slice().reverse() : go(e.x, b2);
      out = [...go(first, b1), ...second];
      break;
    }
    case 'reverse':
      out = go(e.x, base).slice().reverse();
      break;
    case 'repeat':
      out = Array.from({ length: e.n }, () => go(e.x, base)).flat();
      break;
    case 'repeatDropped':
      out = Array.from({ length: e.n }, () => go(e.x, base).slice(0, -1)).flat();
      break;
    case 'down':
      out = go(e.x, baseDownSample(base, 2));
      break;
    case 'rotate':
      out = go(e.x, baseRotate(base, 1));
      break;
    case 'ease':
      out = go(e.x, base.map(easings.quadIn));
      break;
  }
  m.set(key, out);
  return out;
}

/** Builds the stream of an expression; every leaf counts into `log`, shared nodes are shared. */
function build(e: Expr, log: Base[][], made = new Map<Expr, Stream<number>>()): Stream<number> {
  const hit = made.get(e);
  if (hit) return hit;
  const go = (x: Expr): Stream<number> => build(x, log, made);
  let s: Stream<number>;
  switch (e.k) {
    case 'leaf': {
      const leaf = countingLeaf(e.a, e.b);
      log.push(leaf.bases);
      s = leaf.stream;
      break;
    }
    case 'map':
      s = map(go(e.x), (v) => v + e.c);
      break;
    case 'zip':
      s = map(zip(go(e.x), go(e.y)), ([a, b]) => a - 2 * b);
      break;
    case 'seq':
      s = seq(go(e.x), go(e.y));
      break;
    case 'rock':
      s = rock(go(e.x));
      break;
    case 'reverse':
      s = reverse(go(e.x));
      break;
    case 'repeat':
      s = repeat(go(e.x), e.n);
      break;
    case 'repeatDropped':
      s = repeatDropped(go(e.x), e.n);
      break;
    case 'down':
      s = withBase(go(e.x), (b) => baseDownSample(b, 2));
      break;
    case 'rotate':
      s = withBase(go(e.x), (b) => baseRotate(b, 1));
      break;
    case 'ease':
      s = ease(go(e.x), easings.quadIn);
      break;
    case 'self': {
      const x = go(e.x);
      s = e.how === 'seq' ? seq(x, x) : map(zip(x, x), ([a, b]) => a - 2 * b);
      break;
    }
  }
  made.set(e, s);
  return s;
}

const small = fc.integer({ min: -5, max: 5 });
const expr: fc.Arbitrary<Expr> = fc.letrec<{ e: Expr }>((tie) => ({
  e: fc.oneof(
    { maxDepth: 6, depthIdentifier: 'expr' },
    fc.tuple(small, small).map(([a, b]): Expr => ({ k: 'leaf', a, b })),
    fc.tuple(tie('e'), small).map(([x, c]): Expr => ({ k: 'map', x, c })),
    fc.tuple(tie('e'), tie('e')).map(([x, y]): Expr => ({ k: 'zip', x, y })),
    fc.tuple(tie('e'), tie('e')).map(([x, y]): Expr => ({ k: 'seq', x, y })),
    tie('e').map((x): Expr => ({ k: 'rock', x })),
    tie('e').map((x): Expr => ({ k: 'reverse', x })),
    fc.tuple(tie('e'), fc.integer({ min: 0, max: 2 })).map(([x, n]): Expr => ({ k: 'repeat', x, n })),
    fc.tuple(tie('e'), fc.integer({ min: 0, max: 2 })).map(([x, n]): Expr => ({ k: 'repeatDropped', x, n })),
    tie('e').map((x): Expr => ({ k: 'down', x })),
    tie('e').map((x): Expr => ({ k: 'rotate', x })),
    tie('e').map((x): Expr => ({ k: 'ease', x })),
    fc.tuple(tie('e'), fc.constantFrom('seq' as const, 'zip' as const)).map(([x, how]): Expr => ({ k: 'self', x, how })),
  ),
})).e;

/** Wraps an expression `levels` times in self-sharing nodes (`seq(x, x)` or `rock(x)`). */
const nested = fc.tuple(expr, fc.array(fc.constantFrom('seqSelf', 'rock', 'zipSelf'), { maxLength: 12 })).map(([e, levels]) =>
  levels.reduce<Expr>((x, l) => (l === 'rock' ? { k: 'rock', x } : { k: 'self', x, how: l === 'seqSelf' ? 'seq' : 'zip' }), e),
);

describe('application: values as the direct definitions, each (stream, sub-base) applied once', () => {
  test('random expressions with shared sub-streams: sample and every at(i) equal the model; no leaf sees a sub-base twice', () => {
    fc.assert(
      fc.property(nested, randomBase, (e, b) => {
        const log: Base[][] = [];
        const s = build(e, log);
        const want = model(e, b);
        const got = sample(s, b);
        expect(got).toEqual(want);
        for (const bases of log) {
          expect(repeats(bases)).toBe(0);
          bases.length = 0;
        }
        const f = frames(s, b);
        for (const bases of log) expect(repeats(bases)).toBe(0);
        expect(f.length).toBe(want.length);
        for (let i = 0; i < want.length; i++) expect(f.at(i)).toBe(want[i]);
      }),
      { numRuns: 300 },
    );
  });

  test.each([20, 22, 1000])('rock nested %i deep on baseWith(4): the leaf runs at most once per distinct sub-base', (depth) => {
    const leaf = countingLeaf(0, 4);
    let x = leaf.stream;
    for (let k = 0; k < depth; k++) x = rock(x);
    const b = baseWith(4);
    const got = sample(x, b);
    const model: Expr = Array.from({ length: depth }).reduce<Expr>((e) => ({ k: 'rock', x: e }), { k: 'leaf', a: 0, b: 4 });
    expect(got).toEqual(modelOf(model, b));
    expect(repeats(leaf.bases)).toBe(0);
    // Five values split into at most six distinct sub-bases (five singletons and the empty one).
    expect(leaf.calls()).toBeLessThanOrEqual(6);
  });

  test('x = seq(x, x) 20 deep, and on a base of 33 values: leaf applications bounded by the distinct sub-bases', () => {
    for (const n of [4, 32]) {
      const leaf = countingLeaf(1, 2);
      let x = leaf.stream;
      for (let k = 0; k < 20; k++) x = seq(x, x);
      const b = baseWith(n);
      const e = Array.from({ length: 20 }).reduce<Expr>((y) => ({ k: 'self', x: y, how: 'seq' }), { k: 'leaf', a: 1, b: 2 });
      expect(sample(x, b)).toEqual(modelOf(e, b));
      expect(repeats(leaf.bases)).toBe(0);
      expect(leaf.calls()).toBeLessThanOrEqual(n + 2);
    }
  });

  test('empty sub-bases from withBase share one key; nothing is remembered between applications', () => {
    const leaf = countingLeaf();
    const empty = withBase(leaf.stream, () => []);
    let x: Stream<number> = empty;
    for (let k = 0; k < 30; k++) x = seq(x, x);
    expect(sample(x, baseWith(3))).toEqual([]);
    expect(leaf.calls()).toBe(1);
    expect(sample(x, baseWith(3))).toEqual([]);
    expect(leaf.calls()).toBe(2); // a new application applies again: frames depend only on the call
  });

  test('a throwing leaf leaves the machines usable (their stacks are reset)', () => {
    const bad: Stream<number> = {
      infinite: false,
      frames: () => {
        throw new RangeError('bad leaf');
      },
    };
    let x: Stream<number> = bad;
    for (let k = 0; k < 500; k++) x = map(x, (v) => v);
    expect(() => frames(x, baseWith(2))).toThrow('bad leaf');
    const boom = map(linear(numberInterp, 0, 1), (v) => {
      if (v > 0.5) throw new RangeError('bad value');
      return v;
    });
    let y = boom;
    for (let k = 0; k < 500; k++) y = map(y, (v) => v);
    const f = frames(y, baseWith(2));
    expect(() => f.at(2)).toThrow('bad value');
    expect(f.at(0)).toBe(0);
    expect(sample(rock(linear(numberInterp, 0, 4)), baseWith(4))).toEqual([0, 2, 4, 3, 1]);
  });

  test('impure map functions run on every access, as before (nothing cached per frame)', () => {
    let n = 0;
    const x = map(linear(numberInterp, 0, 1), (v) => (n++, v));
    const f = frames(seq(x, x), baseWith(2));
    f.at(0);
    f.at(0);
    f.at(2);
    expect(n).toBe(3);
  });
});

function modelOf(e: Expr, b: Base): number[] {
  return model(e, b);
}

// ---------------------------------------------------------------------------------------------

const DEEP = 100_000;
const lin = linear(numberInterp, 0, 4);
const bw4 = baseWith(4);
const lin04 = [0, 1, 2, 3, 4];

describe(`depth ${DEEP}: applying and reading without a stack overflow`, { timeout: 120_000 }, () => {
  test('map: frames, at, sample and point', () => {
    let x = lin;
    for (let k = 0; k < DEEP; k++) x = map(x, (v) => v + 1);
    expect(sample(x, bw4)).toEqual(lin04.map((v) => v + DEEP));
    expect(frames(x, bw4).at(3)).toBe(3 + DEEP);
    expect(x.point?.(0.5)).toBe(2 + DEEP);
  });
  test('seq, as a left fold and as a right fold', () => {
    let l: Stream<number> = lin;
    let r: Stream<number> = lin;
    for (let k = 0; k < DEEP; k++) {
      l = seq(l, lin);
      r = seq(lin, r);
    }
    // Left fold: the last clip takes the odd half, and so on down; the first clips get nothing.
    expect(sample(l, bw4)).toEqual([0, 4, 2, 1, 3]);
    expect(frames(l, bw4).at(4)).toBe(3);
    expect(sample(r, bw4)).toEqual([0, 2, 4, 1, 3]);
    expect(frames(r, bw4).at(2)).toBe(4);
  });
  test('repeat and repeatDropped', () => {
    let x: Stream<number> = lin;
    let y: Stream<number> = repeat(lin, 2);
    for (let k = 0; k < DEEP; k++) {
      x = repeat(x, 1);
      y = repeatDropped(y, 1);
    }
    expect(sample(x, bw4)).toEqual(lin04);
    expect(frames(x, bw4).at(4)).toBe(4);
    expect(sample(y, bw4)).toEqual([]);
  });
  test('withBase', () => {
    let x: Stream<number> = lin;
    for (let k = 0; k < DEEP; k++) x = withBase(x, (b) => b);
    expect(sample(x, bw4)).toEqual(lin04);
    expect(frames(x, bw4).at(1)).toBe(1);
  });
  test('reverse (an even number of times is the identity, an odd one reverses)', () => {
    let x: Stream<number> = lin;
    for (let k = 0; k < DEEP; k++) x = reverse(x);
    expect(sample(x, bw4)).toEqual(lin04);
    expect(sample(reverse(x), bw4)).toEqual([4, 3, 2, 1, 0]);
    expect(frames(reverse(x), bw4).at(1)).toBe(3);
  });
  test('zip, nested on either side', () => {
    let x: Stream<unknown> = lin;
    let y: Stream<unknown> = lin;
    for (let k = 0; k < DEEP; k++) {
      x = zip(x, lin);
      y = zip(lin, y);
    }
    const f = frames(x, bw4);
    let v = f.at(3);
    let depth = 0;
    while (Array.isArray(v)) {
      expect(v[1]).toBe(3);
      v = v[0];
      depth++;
    }
    expect([depth, v]).toEqual([DEEP, 3]);
    let w = frames(y, bw4).at(2);
    depth = 0;
    while (Array.isArray(w)) {
      expect(w[0]).toBe(2);
      w = w[1];
      depth++;
    }
    expect([depth, w]).toEqual([DEEP, 2]);
    let p = x.point?.(0.25);
    depth = 0;
    while (Array.isArray(p)) {
      p = p[0];
      depth++;
    }
    expect([depth, p]).toEqual([DEEP, 1]);
  });
  test('ease', () => {
    let x: Stream<number> = lin;
    for (let k = 0; k < DEEP; k++) x = ease(x, (t) => t);
    expect(sample(x, bw4)).toEqual(lin04);
    expect(frames(x, bw4).at(2)).toBe(2);
    expect(x.point?.(0.75)).toBe(3);
  });
  test('loop', () => {
    let x: Stream<number> = lin;
    for (let k = 0; k < DEEP; k++) x = loop(x);
    expect(take(x, bw4, 7)).toEqual([0, 1, 2, 3, 4, 0, 1]);
    expect(frames(x, bw4).at(1e12 + 3)).toBe(3);
  });
  test('par: the action of a frame runs every part, in order, without recursion', () => {
    const log: number[] = [];
    const act = map(linear(numberInterp, 0, 4), (v) => () => void log.push(v));
    let s: Stream<() => void> = act;
    for (let k = 0; k < DEEP; k++) s = par(s, act);
    frames(s, bw4).at(2)();
    expect(log).toEqual(Array.from({ length: DEEP + 1 }, () => 2));
  });
  test('a mixed chain of every combinator', () => {
    let x: Stream<number> = lin;
    for (let k = 0; k < DEEP / 5; k++) x = ease(withBase(reverse(reverse(map(x, (v) => v))), (b) => b), (t) => t);
    expect(sample(x, bw4)).toEqual(lin04);
  });
});

describe('a seq fold of 10^4 clips', { timeout: 120_000 }, () => {
  const K = 10_000;
  const clip = (k: number): Stream<number> => linear(numberInterp, k, k + 1);
  /** The frames the riffle split gives directly: the clip k of a left fold sees these sub-bases. */
  function direct(base: Base, leftFold: boolean): number[] {
    const parts: Base[] = new Array<Base>(K);
    let b = base;
    if (leftFold) {
      for (let k = K - 1; k >= 1; k--) {
        const [even, odd] = unriffle(b);
        parts[k] = odd;
        b = even;
      }
      parts[0] = b;
    } else {
      for (let k = 0; k < K - 1; k++) {
        const [even, odd] = unriffle(b);
        parts[k] = even;
        b = odd;
      }
      parts[K - 1] = b;
    }
    return parts.flatMap((p, k) => p.map((t) => lerp(t, k, k + 1)));
  }
  test.each([
    ['left', true],
    ['right', false],
  ])('%s fold on baseWith(5000): sample and random at(i) equal the direct riffle split', (_, leftFold) => {
    let x = clip(leftFold ? 0 : K - 1);
    if (leftFold) for (let k = 1; k < K; k++) x = seq(x, clip(k));
    else for (let k = K - 2; k >= 0; k--) x = seq(clip(k), x);
    const b = baseWith(5000);
    const want = direct(b, leftFold);
    expect(want.length).toBe(5001);
    expect(sample(x, b)).toEqual(want);
    const f = frames(x, b);
    for (let j = 0; j < 200; j++) {
      const i = (j * 7919) % want.length;
      expect(f.at(i)).toBe(want[i]);
    }
  });
});

describe('seq refuses an infinite first argument when built', () => {
  test('a TypeError naming seq, for constant, loop and map of one', () => {
    const x = linear(numberInterp, 0, 1);
    for (const inf of [loop(x), map(loop(x), (v) => v)] as Stream<number>[]) {
      expect(() => seq(inf, x)).toThrow(TypeError);
      expect(() => seq(inf, x)).toThrow(/^seq: the first argument is infinite/);
    }
    expect(take(seq(x, loop(x)), baseWith(2), 4)).toEqual([0, 1, 0.5, 0.5]);
  });
});
