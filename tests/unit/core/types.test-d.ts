/**
 * Type tests of the public API of @kinema/core: dictionaries inferred from dictionaries,
 * endpoints typed by the dictionary (NoInfer), streams, zip, and the handles of run.
 */
import { expectTypeOf, test } from 'vitest';
import {
  baseWith,
  ease,
  loop,
  loopDropped,
  par,
  repeat,
  repeatDropped,
  reverse,
  rock,
  seq,
  take,
  withBase,
  type FiniteStream,
  type InfiniteStream,
  callbackTime,
  constant,
  frames,
  instantaneous,
  linear,
  map,
  numberInterp,
  run,
  sample,
  structInterp,
  timerTime,
  tupleInterp,
  vec3Interp,
  withTime,
  zip,
  type CallbackHandle,
  type Frames,
  type Interp,
  type RunHandle,
  type Stream,
  type TimerHandle,
  type Vec3,
  type VectorSpace,
  type Metric,
  integerInterp,
  arrayInterp,
} from '@kinema/core';

test('structInterp infers the record type', () => {
  expectTypeOf(structInterp({ pos: vec3Interp, alpha: numberInterp })).toEqualTypeOf<Interp<{ pos: Vec3; alpha: number }> & VectorSpace<{ pos: Vec3; alpha: number }> & Metric<{ pos: Vec3; alpha: number }>>();
  expectTypeOf(structInterp({ pos: vec3Interp, n: integerInterp })).toEqualTypeOf<Interp<{ pos: Vec3; n: number }>>();
});

test('tupleInterp infers a readonly tuple', () => {
  expectTypeOf(tupleInterp(numberInterp, vec3Interp)).toEqualTypeOf<Interp<readonly [number, Vec3]> & VectorSpace<readonly [number, Vec3]> & Metric<readonly [number, Vec3]>>();
  expectTypeOf(arrayInterp(vec3Interp).distance).toEqualTypeOf<(a: readonly Vec3[], b: readonly Vec3[]) => number>();
});

test('linear takes its type from the dictionary', () => {
  expectTypeOf(linear(vec3Interp, [0, 0, 0], [1, 2, 3])).toEqualTypeOf<Stream<Vec3>>();
  expectTypeOf(linear(numberInterp, 0, 1)).toEqualTypeOf<Stream<number>>();
  // @ts-expect-error a 2-tuple is not a Vec3
  linear(vec3Interp, [0, 0], [1, 2, 3]);
  // @ts-expect-error a string is not a number
  linear(numberInterp, 'a', 1);
  // @ts-expect-error the record needs both fields
  linear(structInterp({ pos: vec3Interp, alpha: numberInterp }), { pos: [0, 0, 0] }, { pos: [1, 1, 1], alpha: 1 });
});

test('zip pairs, map transforms, frames and sample keep the element type', () => {
  const x = linear(numberInterp, 0, 1);
  const y = linear(vec3Interp, [0, 0, 0], [1, 2, 3]);
  expectTypeOf(zip(x, y)).toEqualTypeOf<Stream<readonly [number, Vec3]>>();
  expectTypeOf(zip(x, constant('c'))).toEqualTypeOf<Stream<readonly [number, string]>>();
  expectTypeOf(map(x, (v) => `${v}`)).toEqualTypeOf<Stream<string>>();
  expectTypeOf(frames(y, baseWith(2))).toEqualTypeOf<Frames<Vec3>>();
  expectTypeOf(sample(x, baseWith(2))).toEqualTypeOf<number[]>();
});

test('run returns the handle of the time', () => {
  const acts = map(linear(numberInterp, 0, 1), (v) => () => void v);
  const b = baseWith(4);
  expectTypeOf(run(withTime(acts, timerTime()), b)).toEqualTypeOf<TimerHandle>();
  expectTypeOf(run(withTime(acts, constant(timerTime())), b)).toEqualTypeOf<TimerHandle>();
  expectTypeOf(run(withTime(acts, instantaneous), b)).toEqualTypeOf<RunHandle>();
  expectTypeOf(run(withTime(acts, callbackTime()), b)).toEqualTypeOf<CallbackHandle>();
  // @ts-expect-error a stream of numbers is not an action stream
  withTime(linear(numberInterp, 0, 1), instantaneous);
});

test('constant, loop and loopDropped are infinite in the types; map, zip, ease, withBase and par of infinite ones stay so', () => {
  const x = linear(numberInterp, 0, 1);
  expectTypeOf(constant(1)).toEqualTypeOf<InfiniteStream<number>>();
  expectTypeOf(loop(x)).toEqualTypeOf<InfiniteStream<number>>();
  expectTypeOf(loopDropped(x)).toEqualTypeOf<InfiniteStream<number>>();
  expectTypeOf(map(loop(x), (v) => `${v}`)).toEqualTypeOf<InfiniteStream<string>>();
  expectTypeOf(zip(constant(1), loop(x))).toEqualTypeOf<InfiniteStream<readonly [number, number]>>();
  expectTypeOf(ease(loop(x), (t) => t)).toEqualTypeOf<InfiniteStream<number>>();
  expectTypeOf(withBase(loop(x), (b) => b)).toEqualTypeOf<InfiniteStream<number>>();
  const act = map(x, () => () => {});
  expectTypeOf(par(loop(act), constant(() => {}))).toEqualTypeOf<InfiniteStream<() => void>>();
  // zip with a finite stream has the finite one's length (semantics.md 6.1): not known infinite.
  expectTypeOf(zip(x, constant('c'))).toEqualTypeOf<Stream<readonly [number, string]>>();
  expectTypeOf(map(x, (v) => v)).toEqualTypeOf<Stream<number>>();
  // An InfiniteStream is a Stream: everything that takes either takes it.
  expectTypeOf(take(loop(x), baseWith(2), 3)).toEqualTypeOf<number[]>();
  expectTypeOf(frames(constant(1), baseWith(2))).toEqualTypeOf<Frames<number>>();
  expectTypeOf(seq(x, loop(x))).toEqualTypeOf<Stream<number>>();
});

test('a known infinite stream where a finite one is needed is a compile-time error', () => {
  const x = linear(numberInterp, 0, 1);
  const b = baseWith(2);
  // @ts-expect-error sample needs a finite stream
  void (() => sample(constant(1), b));
  // @ts-expect-error sample needs a finite stream (map keeps infiniteness)
  void (() => sample(map(loop(x), (v) => v), b));
  // @ts-expect-error reverse needs a finite stream
  void (() => reverse(loop(x)));
  // @ts-expect-error rock needs a finite stream
  void (() => rock(loopDropped(x)));
  // @ts-expect-error repeat needs a finite stream
  void (() => repeat(constant(1), 2));
  // @ts-expect-error repeatDropped needs a finite stream
  void (() => repeatDropped(loop(x), 2));
  // @ts-expect-error loopDropped needs a finite stream
  void (() => loopDropped(constant(1)));
  // @ts-expect-error seq's first argument must be finite
  void (() => seq(loop(x), x));
  // @ts-expect-error seq's first argument must be finite (zip of two infinite ones is infinite)
  void (() => seq(zip(constant(1), constant(2)), zip(x, x)));
  // A plain Stream may be either: it compiles, and run-time checks refuse an infinite one.
  const either: Stream<number> = loop(x);
  expectTypeOf(sample(either, b)).toEqualTypeOf<number[]>();
  expectTypeOf(rock(x)).toEqualTypeOf<Stream<number>>();
  expectTypeOf<Stream<number>>().toMatchTypeOf<FiniteStream<number>>();
  expectTypeOf<InfiniteStream<number>>().not.toMatchTypeOf<FiniteStream<number>>();
});
