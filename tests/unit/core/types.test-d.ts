/**
 * Type tests of the public API of @kinema/core: dictionaries inferred from dictionaries,
 * endpoints typed by the dictionary (NoInfer), streams, zip, and the handles of run.
 */
import { expectTypeOf, test } from 'vitest';
import {
  baseWith,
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
