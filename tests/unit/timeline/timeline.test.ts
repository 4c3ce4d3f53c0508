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

describe('settled bindings are not rewritten', () => {
  /** A target that counts the writes to x (a setter works with the generated named stores). */
  const counter = () => {
    const o = { writes: 0, value: NaN };
    Object.defineProperty(o, 'x', {
      set(v: number) {
        o.writes++;
        o.value = v;
      },
      get() {
        return o.value;
      },
    });
    return o as typeof o & { x: number };
  };

  test.each([
    ['a linear run', () => linear(numberInterp, 0, 10)],
    ['bindings written one by one', () => map(linear(numberInterp, 0, 1), (v: number) => v * 10)],
  ])('%s: written once per settled state, again when moving or invalidated', (_, make) => {
    const tl = createTimeline();
    const os = Array.from({ length: 50 }, () => counter());
    os.forEach((o, i) => tl.add(make(), o, 'x', { start: i * 0.01, duration: 1 }));
    tl.seek(-1);
    expect(os.map((o) => [o.writes, o.x])).toEqual(os.map(() => [1, 0]));
    tl.seek(-0.5); // still before every start
    expect(os.every((o) => o.writes === 1)).toBe(true);
    tl.seek(5);
    tl.seek(6); // past every end: the second seek writes nothing
    expect(os.map((o) => [o.writes, o.x])).toEqual(os.map(() => [2, 10]));
    tl.seek(0.5); // moving (i < 50 starts by 0.49): every one written
    expect(os.every((o) => o.writes === 3)).toBe(true);
    tl.seek(0.5); // moving bindings are written on every seek
    expect(os.every((o) => o.writes === 4)).toBe(true);
    os[7]!.value = 99; // a write from outside the timeline
    tl.seek(9);
    tl.seek(9);
    expect(os.every((o) => o.writes === 5)).toBe(true);
    os[7]!.value = 99;
    tl.seek(9);
    expect(os[7]!.x).toBe(99);
    tl.invalidate();
    tl.seek(9);
    expect(os.map((o) => [o.writes, o.x])).toEqual(os.map(() => [6, 10]));
  });

  test('blocks of settled bindings are skipped whole, and every seek of any sequence still leaves each target at its value', () => {
    fc.assert(
      fc.property(
        fc.integer({ min: 1, max: 90 }),
        fc.boolean(),
        fc.array(fc.double({ min: -1, max: 4, noNaN: true }), { minLength: 1, maxLength: 12 }),
        fc.nat(89),
        fc.integer({ min: -1, max: 11 }),
        (n, sorted, times, late, invalidateAt) => {
          const tl = createTimeline();
          const objs = Array.from({ length: n + 1 }, () => ({ x: NaN, y: NaN, z: NaN }));
          const timing = (i: number) => ({ start: sorted ? i * 0.03 : ((i * 37) % 23) * 0.1 - 0.5, duration: 0.05 + ((i * 13) % 7) * 0.2 });
          const streamOf = (i: number) => linear(vec3Interp, [i, -i, 0.5], [2 * i + 1, i / 3, -4]);
          for (let i = 0; i < n; i++) tl.add(streamOf(i), objs[i]!, ['x', 'y', 'z'], timing(i));
          return times.every((t, q) => {
            if (q === 1 && late < n) tl.add(streamOf(n), objs[n]!, ['x', 'y', 'z'], timing(late)); // joins the last block after a seek
            if (q === invalidateAt) tl.invalidate();
            tl.seek(t);
            const count = q >= 1 && late < n ? n + 1 : n;
            for (let i = 0; i < count; i++) {
              const { start, duration } = timing(i === n ? late : i);
              const want = at(streamOf(i), u(t, start, duration));
              const o = objs[i]!;
              if (!Object.is(o.x, want[0]) || !Object.is(o.y, want[1]) || !Object.is(o.z, want[2])) return false;
            }
            return true;
          });
        },
      ),
      { numRuns: 150 },
    );
  });

  test('bindings of one timeline that share a key on a target are always written, so the later one wins as before', () => {
    const tl = createTimeline();
    const o = { x: NaN, y: NaN, z: NaN };
    tl.add(linear(numberInterp, 0, 1), o, 'x', { start: 0, duration: 1 });
    tl.add(linear(vec3Interp, [5, 6, 7], [8, 9, 10]), o, ['x', 'y', 'z'], { start: 2, duration: 1 });
    const other = { x: NaN };
    tl.add(linear(numberInterp, 0, 1), other, 'x', { start: 0, duration: 1 });
    for (const t of [0.5, 0.6, 5, 5, 0.5, -1, -1]) {
      o.x = NaN; // scribbled, yet rewritten: o's bindings share x
      tl.seek(t);
      expect(o.x).toBe(5 + 3 * u(t, 2, 1)); // the later binding, settled or not
      expect(other.x).toBe(u(t, 0, 1)); // alone on its key: skipped when settled, still right
    }
    other.x = NaN;
    tl.seek(-1); // settled at its start since the last seek: not rewritten
    expect(other.x).toBe(NaN);
    o.x = NaN;
    tl.seek(-1);
    expect(o.x).toBe(5);
  });

  test('after a removal the next seek writes every binding; a re-added key shares with the bound ones only', () => {
    const tl = createTimeline();
    const o = { x: NaN };
    const a = tl.add(linear(numberInterp, 0, 1), o, 'x', { duration: 1 });
    const b = tl.add(linear(numberInterp, 5, 6), o, 'x', { start: 2, duration: 1 });
    tl.remove(b);
    tl.seek(9);
    expect(o.x).toBe(1);
    o.x = 42;
    tl.seek(9);
    expect(o.x).toBe(42); // a alone on x again: settled, not rewritten
    tl.add(linear(numberInterp, 7, 8), o, 'x', { start: 3, duration: 1 });
    for (const t of [9, 9, 0.5, 0.5]) {
      tl.seek(t);
      expect(o.x).toBe(7 + u(t, 3, 1)); // the new one shares x with a: both written, the later wins
    }
    expect(tl.remove(a)).toBe(true);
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

describe('runs of linear bindings', () => {
  /** A random binding: a linear scalar, a linear vec3, a Bézier vec3 or a mapped scalar, eased or not. */
  const binding = fc.record({
    kind: fc.constantFrom('lin1', 'lin3', 'bez3', 'map1'),
    a: fc.double({ min: -5, max: 5, noNaN: true }),
    b: fc.double({ min: -5, max: 5, noNaN: true }),
    start: fc.double({ min: 0, max: 3, noNaN: true }),
    duration: fc.double({ min: 0.1, max: 3, noNaN: true }),
    eased: fc.boolean(),
    target: fc.nat(3),
  });
  type B = { kind: string; a: number; b: number; start: number; duration: number; eased: boolean; target: number };
  const streamOf = (b: B) =>
    b.kind === 'lin1'
      ? linear(numberInterp, b.a, b.b)
      : b.kind === 'map1'
        ? map(linear(numberInterp, b.a, b.b), (v: number) => 2 * v)
        : b.kind === 'lin3'
          ? linear(vec3Interp, [b.a, b.b, 1], [b.b, b.a, -1])
          : bezier(vec3Interp, [b.a, 0, 0], [b.b, 1, 0], [0, b.a, 1], [1, 1, b.b]);

  /** The reference: write every binding in order through frames(x, [u]). */
  function reference(bs: readonly B[], t: number): Record<string, number>[] {
    const objs = [0, 1, 2, 3].map(() => ({ x: NaN, y: NaN, z: NaN }) as Record<string, number>);
    for (const b of bs) {
      let v = u(t, b.start, b.duration);
      if (b.eased) v = easings.cubicInOut(v);
      const f = at(streamOf(b) as never, v) as number | Vec3;
      const o = objs[b.target]!;
      if (typeof f === 'number') o['x'] = f;
      else [o['x'], o['y'], o['z']] = f;
    }
    return objs;
  }

  test('any mix of bindings, with removals, writes what frames(x, [u]) gives, in order', () => {
    fc.assert(
      fc.property(
        fc.array(binding, { minLength: 1, maxLength: 30 }),
        fc.array(fc.nat(29), { maxLength: 6 }),
        fc.array(fc.double({ min: -1, max: 7, noNaN: true }), { minLength: 1, maxLength: 5 }),
        fc.array(fc.boolean(), { minLength: 5, maxLength: 5 }),
        (bs, removals, times, scribbles) => {
          const tl = createTimeline();
          const objs = [0, 1, 2, 3].map(() => ({ x: NaN, y: NaN, z: NaN }) as Record<string, number>);
          const handles = bs.map((b) => {
            const opts = { start: b.start, duration: b.duration, ...(b.eased ? { ease: easings.cubicInOut } : {}) };
            const x = streamOf(b);
            return b.kind.endsWith('3')
              ? tl.add(x as ReturnType<typeof linear<Vec3>>, objs[b.target]!, ['x', 'y', 'z'], opts)
              : tl.add(x as ReturnType<typeof linear<number>>, objs[b.target]!, 'x', opts);
          });
          tl.seek(times[0]!); // builds the plan before the removals
          const kept = bs.filter((_, i) => !removals.includes(i));
          for (const i of new Set(removals)) if (i < handles.length) tl.remove(handles[i]!);
          return times.every((t, q) => {
            // Settled bindings are not rewritten, so the targets keep what the last seek wrote;
            // after a write from outside, invalidate() makes the next seek write everything.
            if (scribbles[q]) {
              for (const o of objs) o['x'] = o['y'] = o['z'] = NaN;
              tl.invalidate();
            }
            tl.seek(t);
            const want = reference(kept, t);
            return objs.every((o, j) =>
              (['x', 'y', 'z'] as const).every((k) => {
                const got = o[k]!;
                const w = want[j]![k]!;
                // A key no kept binding writes holds what a removed one last wrote, until a scribble.
                if (Number.isNaN(w) && !scribbles.slice(0, q + 1).some(Boolean)) return true;
                return Object.is(got, w) || Math.abs(got - w) <= 1e-12; // exact for linear, 1e-15-ish for the Bézier kernel
              }),
            );
          });
        },
      ),
    );
  });

  test('linear bindings are exact, and bindings added after a seek join the plan', () => {
    const tl = createTimeline();
    const o = { x: NaN, y: NaN, z: NaN };
    const x = linear(vec3Interp, [0.1, 0.2, 0.3], [0.7, -0.4, 3]);
    tl.add(x, o, ['x', 'y', 'z'], { duration: 3 });
    for (const t of [0, 0.3, 1.5, 1.6, 2.9, 3]) {
      tl.seek(t);
      expect([o.x, o.y, o.z]).toEqual(at(x, u(t, 0, 3)));
    }
    const p = { x: NaN };
    tl.add(linear(numberInterp, 1, 2), p, 'x', { start: 1 });
    tl.seek(1.5);
    expect(p.x).toBe(1.5);
    expect([o.x, o.y, o.z]).toEqual(at(x, 0.5));
  });

  test('keys that are not identifiers are written as they are', () => {
    const tl = createTimeline();
    const o: Record<string, number> = {};
    const keys = ['a"b', "c'd\\", '0', 'line\nbreak'];
    tl.add(linear(numberInterp, 0, 2), o, keys[0]!);
    tl.add(linear({ ...vec3Interp }, [0, 0, 0], [2, 4, 6]), o, keys.slice(1));
    tl.seek(0.5);
    expect(o).toEqual({ 'a"b': 1, "c'd\\": 1, '0': 2, 'line\nbreak': 3 });
  });

  test('hundreds of distinct key sets (past the cache of generated loops) are all written', () => {
    const tl = createTimeline();
    const o: Record<string, number> = {};
    for (let i = 0; i < 300; i++) {
      tl.add(linear(numberInterp, i, i + 1), o, `k${i}`);
      tl.add(linear(numberInterp, 0, 10), o, 'shared'); // breaks the run: every k<i> gets a run of its own
    }
    tl.seek(0.25);
    for (let i = 0; i < 300; i++) expect(o[`k${i}`]).toBe(i + 0.25);
    expect(o['shared']).toBe(2.5);
  });

  test('without code generation (a Content-Security-Policy) the same values are written', async () => {
    const { vi } = await import('vitest');
    const original = globalThis.Function;
    vi.resetModules();
    let refused = 0;
    const blocked = function () {
      refused++;
      throw new EvalError('Refused to evaluate a string as JavaScript');
    } as unknown as FunctionConstructor;
    globalThis.Function = blocked;
    try {
      const core = await import('@kinema/core');
      const tl = core.createTimeline();
      const objs = [{ x: NaN, y: NaN }, { x: NaN, y: NaN }];
      tl.add(core.linear(core.vec2Interp, [0, 10], [1, 20]), objs[0]!, ['x', 'y'], { duration: 2 });
      tl.add(core.linear(core.numberInterp, 5, 6), objs[1]!, 'x', { ease: core.easings.quadIn });
      tl.seek(1);
      expect(objs).toEqual([{ x: 0.5, y: 15 }, { x: 6, y: NaN }]);
      tl.seek(0.5);
      expect(objs[1]!.x).toBe(5.25);
      expect(refused).toBeGreaterThan(0);
    } finally {
      globalThis.Function = original;
      vi.resetModules();
    }
  });
});
