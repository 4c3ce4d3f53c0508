/**
 * Lazy application (`stream/node.ts`, `lazyApply`): an expression over plain pointwise leaves
 * (generators) is applied without building sub-bases: `seq` halves a view of the base by index
 * arithmetic, pointwise nodes (`map`, `zip`, `ease` over pointwise inputs) read `point`. It must
 * equal the reference semantics (semantics.md section 6, modelled over arrays here) and the
 * ordinary application (the same expression over leaves that are not plain, which the machine
 * applies with split arrays), values, lengths and errors, on random bases of every length
 * (0, 1 and 2 included); and it must read no base value while applying.
 */
import { describe, expect, test } from 'vitest';
import fc from 'fast-check';
import {
  baseDownSample,
  ease,
  easings,
  frames,
  linear,
  loop,
  loopDropped,
  makeStream,
  map,
  numberInterp,
  repeat,
  repeatDropped,
  reverse,
  rock,
  seq,
  unriffle,
  withBase,
  zip,
  type Base,
  type Frames,
  type Stream,
} from '@kinema/core';
import { randomBase } from '../arbitraries.js';

type Expr =
  | { k: 'leaf'; a: number; b: number }
  | { k: 'map'; x: Expr; c: number }
  | { k: 'zip'; x: Expr; y: Expr }
  | { k: 'seq'; x: Expr; y: Expr }
  | { k: 'rock'; x: Expr }
  | { k: 'reverse'; x: Expr }
  | { k: 'repeat'; x: Expr; n: number }
  | { k: 'repeatDropped'; x: Expr; n: number }
  | { k: 'ease'; x: Expr }
  | { k: 'down'; x: Expr };

const lerp = (t: number, a: number, b: number): number => numberInterp.interp(t, a, b);

/** semantics.md section 6 over arrays. */
function model(e: Expr, base: Base): number[] {
  switch (e.k) {
    case 'leaf':
      return base.map((t) => lerp(t, e.a, e.b));
    case 'map':
      return model(e.x, base).map((v) => v + e.c);
    case 'zip': {
      const xs = model(e.x, base);
      const ys = model(e.y, base);
      return xs.slice(0, Math.min(xs.length, ys.length)).map((v, i) => v - 2 * (ys[i] as number));
    }
    case 'seq': {
      const [b1, b2] = unriffle(base);
      return [...model(e.x, b1), ...model(e.y, b2)];
    }
    case 'rock': {
      const [b1, b2] = unriffle(base);
      return [...model(e.x, b1), ...model(e.x, b2).reverse()];
    }
    case 'reverse':
      return model(e.x, base).reverse();
    case 'repeat':
      return Array.from({ length: e.n }, () => model(e.x, base)).flat();
    case 'repeatDropped':
      return Array.from({ length: e.n }, () => model(e.x, base).slice(0, -1)).flat();
    case 'ease':
      return model(e.x, base.map(easings.quadIn));
    case 'down':
      return model(e.x, baseDownSample(base, 2));
  }
}

/** A leaf that is not plain pointwise (the ordinary application's path), with the same values. */
function opaque(x: Stream<number>): Stream<number> {
  return makeStream((b) => x.frames(b));
}

function build(e: Expr, plain: boolean): Stream<number> {
  const go = (x: Expr): Stream<number> => build(x, plain);
  switch (e.k) {
    case 'leaf': {
      const s = linear(numberInterp, e.a, e.b);
      return plain ? s : opaque(s);
    }
    case 'map':
      return map(go(e.x), (v) => v + e.c);
    case 'zip':
      return map(zip(go(e.x), go(e.y)), ([a, b]) => a - 2 * b);
    case 'seq':
      return seq(go(e.x), go(e.y));
    case 'rock':
      return rock(go(e.x));
    case 'reverse':
      return reverse(go(e.x));
    case 'repeat':
      return repeat(go(e.x), e.n);
    case 'repeatDropped':
      return repeatDropped(go(e.x), e.n);
    case 'ease':
      return ease(go(e.x), easings.quadIn);
    case 'down':
      return withBase(go(e.x), (b) => baseDownSample(b, 2));
  }
}

const small = fc.integer({ min: -5, max: 5 });
const expr: fc.Arbitrary<Expr> = fc.letrec<{ e: Expr }>((tie) => ({
  e: fc.oneof(
    { maxDepth: 5, depthIdentifier: 'lazy' },
    fc.tuple(small, small).map(([a, b]): Expr => ({ k: 'leaf', a, b })),
    fc.tuple(tie('e'), small).map(([x, c]): Expr => ({ k: 'map', x, c })),
    fc.tuple(tie('e'), tie('e')).map(([x, y]): Expr => ({ k: 'zip', x, y })),
    fc.tuple(tie('e'), tie('e')).map(([x, y]): Expr => ({ k: 'seq', x, y })),
    tie('e').map((x): Expr => ({ k: 'rock', x })),
    tie('e').map((x): Expr => ({ k: 'reverse', x })),
    fc.tuple(tie('e'), fc.integer({ min: 0, max: 3 })).map(([x, n]): Expr => ({ k: 'repeat', x, n })),
    fc.tuple(tie('e'), fc.integer({ min: 0, max: 3 })).map(([x, n]): Expr => ({ k: 'repeatDropped', x, n })),
    tie('e').map((x): Expr => ({ k: 'ease', x })),
    tie('e').map((x): Expr => ({ k: 'down', x })),
  ),
})).e;

const bases = fc.oneof(randomBase, fc.constantFrom<Base>([], [0.5], [0, 1], [1, 0.25]));

function all(f: Frames<number>): number[] {
  return Array.from({ length: f.length }, (_, i) => f.at(i));
}

/** What reading `n` frames gives: the values, or the error's message. */
function outcome(x: Stream<number>, b: Base, n: number): unknown {
  try {
    const f = frames(x, b);
    const vs: unknown[] = [f.length];
    for (let i = 0; i < Math.min(n, f.length); i++) {
      try {
        vs.push(f.at(i));
      } catch (e) {
        vs.push(`at(${i}): ${(e as Error).message}`);
        break;
      }
    }
    return vs;
  } catch (e) {
    return `frames: ${(e as Error).message}`;
  }
}

describe('lazy application equals the reference semantics and the ordinary application', () => {
  test('random expressions on random bases (lengths 0, 1, 2 included): values and lengths equal the model', () => {
    fc.assert(
      fc.property(expr, bases, (e, b) => {
        const want = model(e, b);
        expect(all(frames(build(e, true), b))).toEqual(want);
        expect(all(frames(build(e, false), b))).toEqual(want);
      }),
      { numRuns: 500 },
    );
  });

  test('under loop and loopDropped: the same frames, and the same errors for empty passes, as the ordinary application', () => {
    fc.assert(
      fc.property(expr, bases, fc.boolean(), (e, b, dropped) => {
        const wrap = (s: Stream<number>) => (dropped ? loopDropped(s) : loop(s));
        expect(outcome(wrap(build(e, true)), b, 25)).toEqual(outcome(wrap(build(e, false)), b, 25));
      }),
      { numRuns: 300 },
    );
  });

  test('applying reads no base value: seq, rock, reverse, repeat, zip, map and ease of generators on a counted base', () => {
    let reads = 0;
    const values = Array.from({ length: 1000 }, (_, i) => i / 999);
    const counted = new Proxy(values, {
      get(target, key, receiver) {
        if (typeof key === 'string' && /^\d+$/.test(key)) reads++;
        return Reflect.get(target, key, receiver) as unknown;
      },
    }) as Base;
    const lin = linear(numberInterp, 0, 10);
    const x = repeat(rock(seq(ease(lin, easings.cubicInOut), map(zip(lin, reverse(lin)), ([a, c]) => a + c))), 2);
    const f = x.frames(counted);
    expect(reads).toBe(0);
    expect(f.length).toBe(2000);
    // Reading a frame reads one base value per leaf it uses: frame 3 is the eased leaf at the
    // even position of the even half, base index 4 · 3.
    expect(f.at(3)).toBe(lerp(easings.cubicInOut(12 / 999), 0, 10));
    expect(reads).toBe(1);
  });

  test('a one-value base: seq gives the first part, rock its frame, without reading the base', () => {
    const lin = linear(numberInterp, 0, 10);
    expect(all(frames(seq(lin, linear(numberInterp, 5, 6)), [0.5]))).toEqual([5]);
    expect(all(frames(rock(ease(lin, easings.quadIn)), [0.5]))).toEqual([2.5]);
    expect(all(frames(rock(lin), []))).toEqual([]);
  });
});
