/**
 * `createTimeline`: after `seek(t)` every bound property holds its stream's value at
 * u = clamp((t - start) / duration, 0, 1) (eased if asked), the same value `frames(x, [u])`
 * gives; staggered starts; tuple streams over several keys; removal; errors.
 */
import { describe, expect, test } from 'vitest';
import fc from 'fast-check';
import {
  bezier,
  createTimeline,
  easings,
  frames,
  linear,
  map,
  numberInterp,
  quatFromAxisAngle,
  quatSlerp,
  seq,
  vec3Interp,
  type Vec3,
} from '@kinema/core';

const u = (t: number, start: number, duration: number): number => Math.min(1, Math.max(0, (t - start) * (1 / duration)));
const at = <A>(x: Parameters<typeof frames<A>>[0], v: number): A => frames(x, [v]).at(0);

describe('seek writes the stream values at the tween time', () => {
  test('staggered scalar tweens agree with frames(x, [u]) at any time', () => {
    fc.assert(
      fc.property(
        fc.array(fc.tuple(fc.double({ min: -5, max: 5, noNaN: true }), fc.double({ min: -5, max: 5, noNaN: true })), { minLength: 1, maxLength: 20 }),
        fc.array(fc.double({ min: -1, max: 12, noNaN: true }), { minLength: 1, maxLength: 10 }),
        (ends, times) => {
          const tl = createTimeline();
          const objs = ends.map(() => ({ x: NaN }));
          const xs = ends.map(([a, b]) => linear(numberInterp, a, b));
          xs.forEach((x, i) => tl.add(x, objs[i]!, 'x', { start: i * 0.25, duration: 1 + (i % 3) }));
          return times.every((t) => {
            tl.seek(t);
            return objs.every((o, i) => Object.is(o.x, at(xs[i]!, u(t, i * 0.25, 1 + (i % 3)))));
          });
        },
      ),
    );
  });

  test('before its start a binding holds the first value, after its end the last', () => {
    const tl = createTimeline();
    const o = { x: 0 };
    tl.add(linear(numberInterp, 10, 20), o, 'x', { start: 2, duration: 4 });
    tl.seek(0);
    expect(o.x).toBe(10);
    tl.seek(3);
    expect(o.x).toBe(12.5);
    tl.seek(100);
    expect(o.x).toBe(20);
    expect(tl.time).toBe(100);
    expect(tl.duration).toBe(6);
  });

  test('tuple streams write their components to several keys (kernel and generic tuples)', () => {
    const tl = createTimeline();
    const a = { x: 0, y: 0, z: 0 };
    const b = { x: 0, y: 0, z: 0 };
    const c = { w: 0, i: 0, j: 0, k: 0 };
    const curve = bezier(vec3Interp, [0, 0, 0], [1, 5, 2], [3, -1, 4], [6, 6, 6]);
    const mapped = map(linear(vec3Interp, [0, 0, 0], [2, 4, 8]), (v): Vec3 => [v[0], v[1] + 1, v[2]]);
    const rot = linear(quatSlerp, quatFromAxisAngle([0, 0, 1], 0), quatFromAxisAngle([0, 1, 1], 2));
    tl.add(curve, a, ['x', 'y', 'z'], { duration: 2 });
    tl.add(mapped, b, ['x', 'y', 'z'], { duration: 2 });
    tl.add(rot, c, ['w', 'i', 'j', 'k'], { duration: 2 });
    for (const t of [0, 0.3, 1, 1.7, 2, 9]) {
      tl.seek(t);
      const v = at(curve, u(t, 0, 2));
      [a.x, a.y, a.z].forEach((got, k) => expect(Math.abs(got - (v[k] as number))).toBeLessThan(1e-12));
      expect([b.x, b.y, b.z]).toEqual(at(mapped, u(t, 0, 2)));
      expect([c.w, c.i, c.j, c.k]).toEqual(at(rot, u(t, 0, 2)));
    }
  });

  test('an easing remaps the base value', () => {
    const tl = createTimeline();
    const o = { opacity: 0 };
    tl.add(linear(numberInterp, 0, 1), o, 'opacity', { duration: 2, ease: easings.quadIn });
    tl.seek(1);
    expect(o.opacity).toBe(0.25);
  });

  test('bindings are written in the order they were added (a later one wins on the same key)', () => {
    const tl = createTimeline();
    const o = { x: 0 };
    tl.add(linear(numberInterp, 0, 1), o, 'x');
    tl.add(linear(numberInterp, 5, 6), o, 'x');
    tl.seek(0.5);
    expect(o.x).toBe(5.5);
  });
});

describe('remove and clear', () => {
  test('a removed binding is never written again; the others keep working', () => {
    const tl = createTimeline();
    const objs = [{ x: 0 }, { x: 0 }, { x: 0 }];
    const bs = objs.map((o, i) => tl.add(linear(numberInterp, i, i + 10), o, 'x'));
    expect(tl.size).toBe(3);
    expect(tl.remove(bs[1]!)).toBe(true);
    expect(bs[1]!.bound).toBe(false);
    expect(tl.remove(bs[1]!)).toBe(false);
    expect(tl.size).toBe(2);
    tl.seek(0.5);
    expect(objs.map((o) => o.x)).toEqual([5, 0, 7]);
    expect(bs[2]!.bound).toBe(true);
    tl.clear();
    expect(tl.size).toBe(0);
    expect(bs[0]!.bound).toBe(false);
    tl.seek(1);
    expect(objs.map((o) => o.x)).toEqual([5, 0, 7]);
    expect(createTimeline().remove(bs[0]!)).toBe(false);
  });
});

describe('errors name the function and the value', () => {
  const tl = createTimeline();
  const num = linear(numberInterp, 0, 1);
  test.each([
    ['a non-stream', () => tl.add(42 as never, {}, 'x'), /Timeline.add: stream must be a stream/],
    ['a non-object target', () => tl.add(num, null as never, 'x'), /Timeline.add: target must be an object/],
    ['a non-pointwise stream', () => tl.add(seq(num, num), {}, 'x'), /must be pointwise/],
    ['a zero duration', () => tl.add(num, {}, 'x', { duration: 0 }), /options.duration must be > 0, got 0/],
    ['a NaN start', () => tl.add(num, {}, 'x', { start: NaN }), /options.start must be a finite number, got NaN/],
    ['a tuple stream on one key', () => tl.add(linear(vec3Interp, [0, 0, 0], [1, 1, 1]) as never, {}, 'x'), /single key needs a number stream/],
    ['too few keys', () => tl.add(linear(vec3Interp, [0, 0, 0], [1, 1, 1]), {}, ['x', 'y']), /need frames of 2 numbers/],
    ['a non-finite seek', () => tl.seek(Infinity), /Timeline.seek: t must be a finite number, got Infinity/],
  ])('%s', (_name, f, message) => {
    expect(f).toThrow(message);
  });
});
