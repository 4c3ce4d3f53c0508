/**
 * Drives every entry of tests/fixtures/vectors.json (the public vectors of semantics.md). Each key
 * is an expression in the API names of section 14; an explicit table maps it to a thunk (no eval),
 * and the test fails if a key has no thunk or a thunk no key.
 */
import { readFileSync } from 'node:fs';
import { describe, expect, test } from 'vitest';
import {
  bSpline,
  baseBy,
  baseDownSample,
  baseRotate,
  baseScale,
  baseTranslate,
  baseWith,
  bezier,
  byteInterp,
  bytePaperInterp,
  catmullRom,
  integerInterp,
  linear,
  loop,
  loopDropped,
  map,
  numberInterp,
  quatSlerp,
  repeat,
  repeatDropped,
  reverse,
  rock,
  sample,
  seq,
  slidingWindow,
  take,
  withBase,
  zip,
} from '@kinema/core';
import { expectValues } from './helpers.js';

type Vectors = Record<string, Record<string, unknown>>;
const vectors = JSON.parse(readFileSync(new URL('../../fixtures/vectors.json', import.meta.url), 'utf8')) as Vectors;

const N = numberInterp;
const lin = (a: number, b: number) => linear(N, a, b);
const b4 = baseWith(4);
const x = lin(0, 4);
const y = lin(10, 20);
const byte = (t: number, a: number, c: number) => () => ({
  byteInterp: byteInterp.interp(t, a, c),
  bytePaperInterp: bytePaperInterp.interp(t, a, c),
});

const thunks: Record<string, Record<string, () => unknown>> = {
  bases: {
    'baseWith(1)': () => baseWith(1),
    'baseWith(3)': () => baseWith(3),
    'baseWith(4)': () => baseWith(4),
    'baseWith(10)': () => baseWith(10),
    'baseBy(0.25)': () => baseBy(0.25),
    'baseBy(0.1)': () => baseBy(0.1),
    'baseBy(0.3)': () => baseBy(0.3),
    'baseBy(0.4)': () => baseBy(0.4),
    'baseBy(0.6)': () => baseBy(0.6),
    'baseBy(1)': () => baseBy(1),
    'baseBy(2)': () => baseBy(2),
    'baseTranslate(baseWith(4), 1)': () => baseTranslate(baseWith(4), 1),
    'baseScale(baseWith(4), 2)': () => baseScale(baseWith(4), 2),
    'baseRotate(baseWith(4), 1)': () => baseRotate(baseWith(4), 1),
    'baseRotate(baseWith(4), -1)': () => baseRotate(baseWith(4), -1),
    'baseRotate(baseWith(4), 6)': () => baseRotate(baseWith(4), 6),
    'baseDownSample(baseWith(10), 3)': () => baseDownSample(baseWith(10), 3),
    'baseDownSample(baseWith(10), 4)': () => baseDownSample(baseWith(10), 4),
  },
  streams_on_baseWith4: {
    'x = linear(numberInterp, 0, 4)': () => sample(x, b4),
    'zip(x, y) with y = linear(numberInterp, 10, 20)': () => sample(zip(x, y), b4),
    'map(x, v => 2 * v)': () => sample(map(x, (v) => 2 * v), b4),
    'repeat(x, 2)': () => sample(repeat(x, 2), b4),
    'repeatDropped(x, 2)': () => sample(repeatDropped(x, 2), b4),
    'take(loop(x), b, 12)': () => take(loop(x), b4, 12),
    'take(loopDropped(x), b, 12)': () => take(loopDropped(x), b4, 12),
    'seq(x, y)': () => sample(seq(x, y), b4),
    'reverse(x)': () => sample(reverse(x), b4),
    'rock(x)': () => sample(rock(x), b4),
    'withBase(x, b => baseRotate(b, 1))': () => sample(withBase(x, (b) => baseRotate(b, 1)), b4),
    'withBase(x, b => baseDownSample(b, 2))': () => sample(withBase(x, (b) => baseDownSample(b, 2)), b4),
  },
  riffle: {
    'seq(linear(0,10), linear(100,200)) on baseWith(10)': () => sample(seq(lin(0, 10), lin(100, 200)), baseWith(10)),
    'seq(linear(0,10), linear(100,200)) on baseWith(3)': () => sample(seq(lin(0, 10), lin(100, 200)), baseWith(3)),
    'seq(linear(0,8), seq(linear(100,108), linear(200,208))) on baseWith(8)': () =>
      sample(seq(lin(0, 8), seq(lin(100, 108), lin(200, 208))), baseWith(8)),
    'seq(seq(linear(0,8), linear(100,108)), linear(200,208)) on baseWith(8)': () =>
      sample(seq(seq(lin(0, 8), lin(100, 108)), lin(200, 208)), baseWith(8)),
    'rock(linear(0,10)) on baseWith(10)': () => sample(rock(lin(0, 10)), baseWith(10)),
  },
  curves_on_baseWith4: {
    'bezier(numberInterp, 0, 6, 0, 6)': () => sample(bezier(N, 0, 6, 0, 6), b4),
    'bSpline(numberInterp, 0, 6, 0, 6)': () => sample(bSpline(N, 0, 6, 0, 6), b4),
    'catmullRom(numberInterp, 0, 6, 0, 6)': () => sample(catmullRom(N, 0, 6, 0, 6), b4),
    'bezier(numberInterp, 0, 10, 20, 0)': () => sample(bezier(N, 0, 10, 20, 0), b4),
    'catmullRom(numberInterp, 0, 10, 20, 0)': () => sample(catmullRom(N, 0, 10, 20, 0), b4),
    'bSpline(numberInterp, 0, 10, 20, 0)': () => sample(bSpline(N, 0, 10, 20, 0), b4),
    'bezier(integerInterp, 0, 10, 20, 0)': () => sample(bezier(integerInterp, 0, 10, 20, 0), b4),
    'catmullRom(integerInterp, 0, 10, 20, 0)': () => sample(catmullRom(integerInterp, 0, 10, 20, 0), b4),
    'bSpline(integerInterp, 0, 10, 20, 0)': () => sample(bSpline(integerInterp, 0, 10, 20, 0), b4),
    'slidingWindow(numberInterp, [0,6,0,6,0,6]) on baseWith(6)': () => sample(slidingWindow(N, [0, 6, 0, 6, 0, 6]), baseWith(6)),
    'slidingWindow(numberInterp, [0,1,2,3,4,5,6]) on baseWith(8)': () =>
      sample(slidingWindow(N, [0, 1, 2, 3, 4, 5, 6]), baseWith(8)),
  },
  integer: {
    'linear(integerInterp, 0, 5) on baseWith(10)': () => sample(linear(integerInterp, 0, 5), baseWith(10)),
    'linear(integerInterp, 1, 2) on baseWith(2)': () => sample(linear(integerInterp, 1, 2), baseWith(2)),
    'linear(integerInterp, -5, 5) on baseWith(4)': () => sample(linear(integerInterp, -5, 5), baseWith(4)),
    'Simple: map(linear(integerInterp, 0, 10), v => v * v) on baseWith(10)': () =>
      sample(map(linear(integerInterp, 0, 10), (v) => v * v), baseWith(10)),
  },
  byte: {
    'interp(0.5, 0, 255)': byte(0.5, 0, 255),
    'interp(0.25, 0, 255)': byte(0.25, 0, 255),
    'interp(0, 10, 20)': byte(0, 10, 20),
    'interp(1, 10, 20)': byte(1, 10, 20),
    'interp(0.3, 100, 200)': byte(0.3, 100, 200),
    'interp(0.5, 0, 253)': byte(0.5, 0, 253),
    'interp(0.5, 0, 1)': byte(0.5, 0, 1),
    'interp(1.5, 0, 255)': byte(1.5, 0, 255),
    'interp(-0.5, 0, 255)': byte(-0.5, 0, 255),
  },
  quaternion_wxyz: {
    'quatSlerp(0.5, [1,0,0,0], [0,1,0,0])': () => quatSlerp.interp(0.5, [1, 0, 0, 0], [0, 1, 0, 0]),
    'quatSlerp(0.25, [1,0,0,0], [0,1,0,0])': () => quatSlerp.interp(0.25, [1, 0, 0, 0], [0, 1, 0, 0]),
    'quatSlerp(0, [2,0,0,0], [0,1,0,0])': () => quatSlerp.interp(0, [2, 0, 0, 0], [0, 1, 0, 0]),
    'quatSlerp(1.5, [1,0,0,0], [0,1,0,0])': () => quatSlerp.interp(1.5, [1, 0, 0, 0], [0, 1, 0, 0]),
  },
};

const sections = Object.keys(vectors).filter((k) => !k.startsWith('_'));

test('every vector key has a thunk and every thunk a vector key', () => {
  expect(Object.keys(thunks).sort()).toEqual(sections.slice().sort());
  for (const s of sections) {
    expect(Object.keys(thunks[s] ?? {}).sort(), s).toEqual(Object.keys(vectors[s] ?? {}).sort());
  }
});

for (const s of sections) {
  describe(s, () => {
    for (const [key, expected] of Object.entries(vectors[s] ?? {})) {
      test(key, () => {
        const thunk = thunks[s]?.[key];
        expect(thunk, `no thunk for ${s} / ${key}`).toBeTypeOf('function');
        expectValues((thunk as () => unknown)(), expected);
      });
    }
  });
}
