/**
 * Eased bindings of `createTimeline` (the library's easings go through their in-place forms, a
 * user's easing is called directly): after `seek(t)` every bound value is exactly (`Object.is`)
 * the stream at `e(u)`, `u = clamp((t - start) / duration, 0, 1)`, for every library easing with
 * random parameters, through each path a binding can take: a run of linear bindings (the generated
 * loop with named stores, and the keyed-store loop used without code generation), and the
 * bindings written one by one (a tuple kernel, a point stream).
 */
import fc from 'fast-check';
import { describe, expect, test, vi } from 'vitest';
import * as kinema from '@kinema/core';
import { easingArbitraries, easingInput, libraryEasing, type LabelledEasing } from '../easing-arbitraries.js';
import { vec3 } from '../arbitraries.js';

type Core = typeof kinema;

const uAt = (t: number, s: number, d: number): number => {
  const u = (t - s) * (1 / d);
  return u <= 0 ? 0 : u >= 1 ? 1 : u;
};

interface Item {
  readonly ease: LabelledEasing | null;
  readonly user: boolean;
  readonly a: readonly [number, number, number];
  readonly b: readonly [number, number, number];
  readonly start: number;
  readonly duration: number;
}

const itemOf = (easing: fc.Arbitrary<LabelledEasing>): fc.Arbitrary<Item> => fc.record({
  ease: fc.option(easing, { nil: null, freq: 4 }),
  user: fc.boolean(),
  a: vec3,
  b: vec3,
  start: fc.double({ min: -1, max: 2, noNaN: true }),
  duration: fc.double({ min: 0.05, max: 3, noNaN: true }),
});
const item = itemOf(libraryEasing);
const times = fc.array(fc.oneof(fc.double({ min: -1, max: 5, noNaN: true }), easingInput.filter((t) => Math.abs(t) < 1e6)), { minLength: 1, maxLength: 6 });

/** The easing a binding gets: the library's, or (when `user`) a user's function with the same values. */
function easeOf(it: Item): kinema.Easing | null {
  if (it.ease === null) return null;
  const e = it.ease.e;
  return it.user ? (t: number) => e(t) : e;
}

/** The eased base value, unless it leaves what `frames` accepts (a huge cubic-Bézier y). */
function easedU(it: Item, t: number): number {
  const u = uAt(t, it.start, it.duration);
  return it.ease === null ? u : it.ease.e(u);
}

/** Seeks a timeline of `items` (one scalar run, one [x, y, z] run, curves and point streams) at each time and compares with the streams' frames. */
function check(core: Core, items: readonly Item[], ts: readonly number[]): boolean {
  const { createTimeline, frames, linear, bezier, map, numberInterp, vec3Interp, sampleInto } = core;
  fc.pre(items.every((it) => ts.every((t) => Math.abs(easedU(it, t)) <= 2 ** 52)));
  const tl = createTimeline();
  const scalar = items.map(() => ({ v: NaN }));
  const tuple = items.map(() => ({ x: NaN, y: NaN, z: NaN }));
  const curve = items.map(() => ({ x: NaN, y: NaN, z: NaN }));
  const point = items.map(() => ({ p: NaN }));
  const sx = items.map((it) => linear(numberInterp, it.a[0], it.b[0]));
  const tx = items.map((it) => linear(vec3Interp, it.a, it.b));
  const cx = items.map((it) => bezier(vec3Interp, it.a, it.b, it.a, it.b));
  const px = items.map((it) => map(linear(numberInterp, it.a[1], it.b[1]), (v) => v * 3 - 1));
  const opts = (it: Item): kinema.BindingOptions => {
    const e = easeOf(it);
    return e === null ? { start: it.start, duration: it.duration } : { start: it.start, duration: it.duration, ease: e };
  };
  items.forEach((it, i) => tl.add(sx[i]!, scalar[i]!, 'v', opts(it)));
  items.forEach((it, i) => tl.add(tx[i]!, tuple[i]!, ['x', 'y', 'z'], opts(it)));
  items.forEach((it, i) => {
    tl.add(cx[i]!, curve[i]!, ['x', 'y', 'z'], opts(it));
    tl.add(px[i]!, point[i]!, 'p', opts(it));
  });
  const out = new Float64Array(3);
  return ts.every((t) => {
    tl.seek(t);
    return items.every((it, i) => {
      const u = easedU(it, t);
      const tv = frames(tx[i]!, [u]).at(0);
      sampleInto(cx[i]!, [u], out);
      return (
        Object.is(scalar[i]!.v, frames(sx[i]!, [u]).at(0)) &&
        Object.is(tuple[i]!.x, tv[0]) && Object.is(tuple[i]!.y, tv[1]) && Object.is(tuple[i]!.z, tv[2]) &&
        Object.is(curve[i]!.x, out[0]) && Object.is(curve[i]!.y, out[1]) && Object.is(curve[i]!.z, out[2]) &&
        Object.is(point[i]!.p, frames(px[i]!, [u]).at(0))
      );
    });
  });
}

describe('eased bindings write the stream at e(u), exactly', () => {
  test('generated run loops and bindings written one by one, library and user easings mixed', () => {
    fc.assert(fc.property(fc.array(item, { minLength: 1, maxLength: 8 }), times, (items, ts) => check(kinema, items, ts)), { numRuns: 300 });
  });

  test('the same without code generation (the keyed-store loop a Content-Security-Policy gets)', async () => {
    const original = globalThis.Function;
    vi.resetModules();
    let refused = 0;
    globalThis.Function = function () {
      refused++;
      throw new EvalError('Refused to evaluate a string as JavaScript');
    } as unknown as FunctionConstructor;
    try {
      const core = (await import('@kinema/core')) as Core;
      // The easings are the fresh module's, so its registry of in-place forms knows them.
      const freshItem = itemOf(easingArbitraries(core).libraryEasing);
      fc.assert(fc.property(fc.array(freshItem, { minLength: 1, maxLength: 6 }), times, (items, ts) => check(core, items, ts)), { numRuns: 150 });
      expect(core.easingInPlace(core.easings.quadIn)).toBeDefined();
      expect(refused).toBeGreaterThan(0);
    } finally {
      globalThis.Function = original;
      vi.resetModules();
    }
  });

  test('a run that alternates library, user and no easing stays one run and keeps every value', () => {
    const { createTimeline, linear, numberInterp, easings, cubicBezierEasing, frames } = kinema;
    const tl = createTimeline();
    const bez = cubicBezierEasing(0.3, -0.4, 0.6, 1.5);
    const eases: (kinema.Easing | null)[] = [easings.backOut, null, (t) => t * t, bez, easings.elasticInOut];
    const dots = Array.from({ length: 50 }, () => ({ x: NaN }));
    const x = linear(numberInterp, -2, 7);
    dots.forEach((d, i) => {
      const e = eases[i % eases.length]!;
      tl.add(x, d, 'x', e === null ? { start: i * 0.01 } : { start: i * 0.01, ease: e });
    });
    for (const t of [0.1, 0.35, 0.5, 0.77, 1.2]) {
      tl.seek(t);
      dots.forEach((d, i) => {
        const e = eases[i % eases.length]!;
        const u = uAt(t, i * 0.01, 1);
        expect(d.x).toBe(frames(x, [e === null ? u : e(u)]).at(0));
      });
    }
  });
});
