/**
 * Type tests of springs and noise: the value type comes from the dictionary, endpoints and
 * velocity are typed by it (NoInfer), noiseVec's size picks a tuple type.
 */
import { expectTypeOf, test } from 'vitest';
import {
  noise,
  noiseVec,
  numberInterp,
  quatSlerp,
  retarget,
  spring,
  springEasing,
  vec3Interp,
  type Easing,
  type Quat,
  type Spring,
  type Stream,
  type Vec2,
  type Vec3,
  type Vec4,
} from '@kinema/core';

test('spring infers its value type from the dictionary', () => {
  expectTypeOf(spring(numberInterp, 0, 1)).toEqualTypeOf<Spring<number>>();
  expectTypeOf(spring(vec3Interp, [0, 0, 0], [1, 2, 3], { velocity: [0, 1, 0] })).toEqualTypeOf<Spring<Vec3>>();
  expectTypeOf(spring(quatSlerp, [1, 0, 0, 0], [0, 1, 0, 0])).toEqualTypeOf<Spring<Quat>>();
  expectTypeOf(retarget(spring(numberInterp, 0, 1), 0.2, 5)).toEqualTypeOf<Spring<number>>();
  expectTypeOf(spring(numberInterp, 0, 1)).toMatchTypeOf<Stream<number>>();
  expectTypeOf(spring(vec3Interp, [0, 0, 0], [1, 2, 3]).valueAt).returns.toEqualTypeOf<Vec3>();
  // @ts-expect-error: the target must be a value of the dictionary
  spring(numberInterp, 0, 'one');
  // @ts-expect-error: the velocity too
  spring(vec3Interp, [0, 0, 0], [1, 1, 1], { velocity: 3 });
  // @ts-expect-error: a dictionary without a vector space (no zero/add/…)
  spring({ interp: (t: number, a: number, b: number) => a + (b - a) * t }, 0, 1);
});

test('springEasing is an Easing with a duration', () => {
  expectTypeOf(springEasing()).toMatchTypeOf<Easing>();
  expectTypeOf(springEasing().duration).toEqualTypeOf<number>();
});

test('noise streams', () => {
  expectTypeOf(noise()).toEqualTypeOf<Stream<number>>();
  expectTypeOf(noiseVec(2)).toEqualTypeOf<Stream<Vec2>>();
  expectTypeOf(noiseVec(3, { seed: 1 })).toEqualTypeOf<Stream<Vec3>>();
  expectTypeOf(noiseVec(4)).toEqualTypeOf<Stream<Vec4>>();
  expectTypeOf(noiseVec(5 as number)).toEqualTypeOf<Stream<readonly number[]>>();
});
