/**
 * Buffer bindings (`packages/webgl/src/buffers.ts`) and what they stand on in core (`linearForm`,
 * `Timeline.attach`, `oklabInterp`'s kernel): instance matrices equal three.js's
 * `setMatrixAt(i, compose(p, q, s))` for the closed forms (bit for bit at the ends and in the obtuse
 * slerp case, within one float32 ulp between the ends of an acute slerp, whose sine the loop takes
 * inline: `sine.ts`, its accuracy against `Math.sin` tested here) and within float32 rounding for
 * the other streams; attribute items equal the stream's frames; needsUpdate and update ranges;
 * timing as the timeline's; clear errors at bind time.
 */
import fc from 'fast-check';
import { describe, expect, test } from 'vitest';
import {
  bezier,
  createTimeline,
  easings,
  frames,
  linear,
  linearForm,
  map,
  numberInterp,
  oklabInterp,
  quatSlerp,
  quatSlerpShortest,
  sampleInto,
  vec2Interp,
  vec3Interp,
  type Quat,
  type Rgba,
  type Vec3,
} from '@kinema/core';
import { BoxGeometry, BufferAttribute, Color, InstancedMesh, InterleavedBuffer, InterleavedBufferAttribute, Matrix4, MeshBasicMaterial, Quaternion, Vector3 } from 'three';
import { bindAttribute, bindInstanceMatrices, colorInterp, quaternionInterp, seekActions } from '@kinema/webgl';
import { rgba, unitQuat, vec3 } from '../arbitraries.js';
import { sinQuarter } from '../../../packages/webgl/src/sine.js';

const time = fc.double({ min: -1, max: 4, noNaN: true });
const start = fc.double({ min: -1, max: 2, noNaN: true });
const duration = fc.double({ min: 0.05, max: 3, noNaN: true });

/** u as the timeline computes it. */
function uAt(t: number, s: number, d: number): number {
  const u = (t - s) * (1 / d);
  return u <= 0 ? 0 : u >= 1 ? 1 : u;
}

function mesh(n: number): InstancedMesh {
  return new InstancedMesh(new BoxGeometry(), new MeshBasicMaterial(), n);
}

/** What three.js writes for instance `i`: `setMatrixAt(i, compose(p, q, s))`, as float32. */
function threeMatrix(p: Vec3, q: Quat, s: Vec3): Float32Array {
  const m = new InstancedMesh(new BoxGeometry(), new MeshBasicMaterial(), 1);
  m.setMatrixAt(0, new Matrix4().compose(new Vector3(...p), new Quaternion(q[1], q[2], q[3], q[0]), new Vector3(...s)));
  return m.instanceMatrix.array.slice(0, 16) as Float32Array;
}

/** The spacing of float32 numbers at |v| (the smallest normal spacing at 0). */
function ulp32(v: number): number {
  const a = Math.abs(Math.fround(v));
  return a < 2 ** -126 ? 2 ** -149 : 2 ** (Math.floor(Math.log2(a)) - 23);
}

/** Units in the last place of double at |v|. */
function ulp64(v: number): number {
  const a = Math.abs(v);
  return a < 2 ** -1022 ? 2 ** -1074 : 2 ** (Math.floor(Math.log2(a)) - 52);
}

describe('sinQuarter (the instance loop\'s inline sine)', () => {
  test('within 8 ulp of Math.sin on [0, π/2], exact at 0, and odd-polynomial small-angle exact', () => {
    fc.assert(
      fc.property(fc.double({ min: 0, max: Math.PI / 2, noNaN: true }), (x) => Math.abs(sinQuarter(x) - Math.sin(x)) <= 8 * ulp64(Math.sin(x))),
      { numRuns: 20_000 },
    );
    // Small angles too (the slerp of nearly equal rotations), where a relative error matters.
    fc.assert(fc.property(fc.double({ min: 1e-12, max: 1e-3, noNaN: true }), (x) => Math.abs(sinQuarter(x) - Math.sin(x)) <= 8 * ulp64(Math.sin(x))));
    expect(Object.is(sinQuarter(0), 0)).toBe(true);
    expect(Math.abs(sinQuarter(Math.PI / 2) - 1)).toBeLessThanOrEqual(8 * ulp64(1));
  });

  test('the bound can fail: Taylor to x^7 is caught', () => {
    const taylor7 = (x: number): number => x - x ** 3 / 6 + x ** 5 / 120 - x ** 7 / 5040;
    expect(Math.abs(taylor7(1.5) - Math.sin(1.5)) > 8 * ulp64(Math.sin(1.5))).toBe(true);
  });
});

describe('linearForm', () => {
  test('a lerp form is exactly the kernel: a + d·u below 0.5, b - d·(1 - u) above', () => {
    fc.assert(
      fc.property(vec3, vec3, fc.double({ min: -1, max: 2, noNaN: true }), (a, b, u) => {
        const x = linear(vec3Interp, a, b);
        const f = linearForm(x);
        if (f?.kind !== 'lerp') return false;
        const out = new Float64Array(3);
        sampleInto(x, [u], out);
        const C = f.coefficients;
        for (let k = 0; k < 3; k++) {
          const v = u < 0.5 ? C[3 * k]! + C[3 * k + 2]! * u : C[3 * k + 1]! - C[3 * k + 2]! * (1 - u);
          if (!Object.is(v, out[k])) return false;
        }
        return f.width === 3;
      }),
    );
  });

  test('a slerp form is exactly the kernel (sine regime, renormalised for obtuse angles)', () => {
    fc.assert(
      fc.property(unitQuat, unitQuat, fc.boolean(), fc.double({ min: 0, max: 1, noNaN: true }), (a, b, shortest, u) => {
        const x = linear(shortest ? quatSlerpShortest : quatSlerp, a, b);
        const f = linearForm(x);
        if (f?.kind !== 'slerp') return false;
        if (f.regime !== 'sine' && f.regime !== 'sine-renormalised') return true;
        const out = new Float64Array(4);
        sampleInto(x, [u], out);
        const wa = Math.sin((1 - u) * f.theta) / f.sinTheta;
        const wb = Math.sin(u * f.theta) / f.sinTheta;
        const r = [0, 1, 2, 3].map((k) => wa * f.from[k]! + wb * f.to[k]!);
        const len = Math.sqrt(r[0]! * r[0]! + r[1]! * r[1]! + r[2]! * r[2]! + r[3]! * r[3]!);
        const want = f.regime === 'sine-renormalised' && u !== 0 && u !== 1 ? r.map((c) => c / len) : r;
        return want.every((c, k) => Object.is(c, out[k]));
      }),
    );
  });

  test('other streams have no form; copies do not change the stream; a non-stream throws', () => {
    expect(linearForm(bezier(numberInterp, 0, 1, 2, 3))).toBeUndefined();
    expect(linearForm(map(linear(numberInterp, 0, 1), (v) => v * 2))).toBeUndefined();
    const x = linear(vec2Interp, [0, 10], [4, 6]);
    const f = linearForm(x);
    if (f?.kind === 'lerp') f.coefficients.fill(99);
    expect(frames(x, [0.5]).at(0)).toEqual([2, 8]);
    expect(() => linearForm(42)).toThrow(/^linearForm: stream must be a stream, got 42/);
  });
});

describe('oklabInterp kernel', () => {
  test('linear(oklabInterp) has a kernel that writes exactly what interp returns', () => {
    fc.assert(
      fc.property(rgba, rgba, fc.double({ min: -0.5, max: 1.5, noNaN: true }), (a, b, u) => {
        const x = linear(oklabInterp, a, b);
        if (!x.fill || x.width !== 4) return false;
        const out = new Float64Array(4);
        x.fill([u], out, 0, 4);
        const want = oklabInterp.interp(u, a as Rgba, b as Rgba);
        return want.every((c, k) => Object.is(c, out[k]));
      }),
    );
  });
});

describe('Timeline.attach', () => {
  test('a group is sought in binding order, removed like a binding, and checked', () => {
    const tl = createTimeline();
    const log: string[] = [];
    const o = { v: 0 };
    tl.add(linear(numberInterp, 0, 1), o, 'v');
    const g = tl.attach({ seek: (t) => log.push(`g${t}:${o.v}`), start: 0, end: 5, keys: ['k'] });
    expect(g.start).toBe(0);
    expect(g.end).toBe(5);
    expect(g.duration).toBe(5);
    expect(g.keys).toEqual(['k']);
    expect(tl.duration).toBe(5);
    tl.seek(0.5);
    expect(log).toEqual(['g0.5:0.5']);
    expect(tl.remove(g)).toBe(true);
    expect(g.bound).toBe(false);
    tl.seek(1);
    expect(log).toEqual(['g0.5:0.5']);
    expect(() => tl.attach({ seek: 1 } as never)).toThrow(/^Timeline\.attach: group must be an object with a seek function/);
    expect(() => tl.attach({ seek: () => {}, start: 2, end: 1, keys: [] })).toThrow(/^Timeline\.attach: group\.start and group\.end must be finite with start <= end, got 2 and 1/);
    const h = { seek: () => {}, start: 0, end: 1, keys: [] };
    tl.attach(h);
    expect(() => tl.attach(h)).toThrow(/^Timeline\.attach: this group is already attached/);
  });

  test('eased and uneased bindings of the same keys stay one run and keep their values', () => {
    const tl = createTimeline();
    const dots = Array.from({ length: 6 }, () => ({ x: 0 }));
    dots.forEach((d, i) => tl.add(linear(numberInterp, 0, 10), d, 'x', i % 2 ? { ease: easings.quadIn } : {}));
    tl.seek(0.5);
    expect(dots.map((d) => d.x)).toEqual([5, 2.5, 5, 2.5, 5, 2.5]);
  });
});

describe('bindInstanceMatrices', () => {
  test('closed forms: each matrix is what setMatrixAt(compose(p, q, s)) writes (bit for bit at the ends and for obtuse slerps, within a float32 ulp between the ends of an acute one)', () => {
    fc.assert(
      fc.property(
        fc.array(fc.record({ p0: vec3, p1: vec3, q0: unitQuat, q1: unitQuat, s0: vec3, s1: vec3, start, duration, shortest: fc.boolean(), eased: fc.boolean() }), { minLength: 1, maxLength: 6 }),
        time,
        (items, t) => {
          const tl = createTimeline();
          const m = mesh(items.length);
          bindInstanceMatrices(tl, m, (i) => {
            const it = items[i]!;
            return {
              position: linear(vec3Interp, it.p0, it.p1),
              quaternion: linear(it.shortest ? quatSlerpShortest : quatSlerp, it.q0, it.q1),
              scale: linear(vec3Interp, it.s0, it.s1),
              start: it.start,
              duration: it.duration,
              ...(it.eased ? { ease: easings.cubicInOut } : {}),
            };
          });
          tl.seek(t);
          return items.every((it, i) => {
            let u = uAt(t, it.start, it.duration);
            if (it.eased) u = easings.cubicInOut(u);
            const p = frames(linear(vec3Interp, it.p0, it.p1), [u]).at(0);
            const q = frames(linear(it.shortest ? quatSlerpShortest : quatSlerp, it.q0, it.q1), [u]).at(0);
            const s = frames(linear(vec3Interp, it.s0, it.s1), [u]).at(0);
            const want = threeMatrix(p, q, s);
            const got = m.instanceMatrix.array.slice(16 * i, 16 * i + 16);
            // Bit for bit at the ends and in the obtuse case (Math.sin, or no sine at all); between
            // the ends of an acute slerp within one float32 ulp (plus 1e-14 of the scale for entries
            // that cancel to near 0): the inline sine differs from Math.sin by a few ulp of double.
            const form = linearForm(linear(it.shortest ? quatSlerpShortest : quatSlerp, it.q0, it.q1));
            const exact = !(u > 0 && u < 1) || form?.kind !== 'slerp' || form.regime !== 'sine';
            const scale = Math.max(...it.s0.map(Math.abs), ...it.s1.map(Math.abs));
            return want.every((v, k) => (exact || k >= 12 ? Object.is(v, got[k]) : Math.abs(v - (got[k] as number)) <= ulp32(v) + 1e-14 * scale));
          });
        },
      ),
    );
  });

  test('between the ends of an acute slerp the matrices are almost always bit for bit three.js\'s', () => {
    // 2000 instances at an interior u each: count the entries that differ at all from compose().
    const n = 2000;
    const rnd = (k: number): number => Math.sin(k * 12.9898) * 43758.5453 - Math.floor(Math.sin(k * 12.9898) * 43758.5453);
    const items = Array.from({ length: n }, (_, i) => {
      const axis = [rnd(4 * i) - 0.5, rnd(4 * i + 1) - 0.5, rnd(4 * i + 2) - 0.5];
      const len = Math.hypot(...axis);
      const angle = 3 * rnd(4 * i + 3);
      const h = angle / 2;
      const q1: Quat = [Math.cos(h), (Math.sin(h) * axis[0]!) / len, (Math.sin(h) * axis[1]!) / len, (Math.sin(h) * axis[2]!) / len];
      return { q1, u: 0.01 + 0.98 * rnd(7 * i + 5) };
    });
    const tl = createTimeline();
    const m = mesh(n);
    bindInstanceMatrices(tl, m, (i) => ({ quaternion: linear(quatSlerpShortest, [1, 0, 0, 0], items[i]!.q1), start: -items[i]!.u, duration: 1 }));
    tl.seek(0);
    let differ = 0;
    let worst = 0;
    items.forEach((it, i) => {
      const q = frames(linear(quatSlerpShortest, [1, 0, 0, 0], it.q1), [uAt(0, -it.u, 1)]).at(0);
      const want = threeMatrix([0, 0, 0], q, [1, 1, 1]);
      for (let k = 0; k < 16; k++) {
        const d = Math.abs((want[k] as number) - (m.instanceMatrix.array[16 * i + k] as number));
        if (d > 0) differ++;
        worst = Math.max(worst, d / ulp32(want[k] as number));
      }
    });
    expect(worst).toBeLessThanOrEqual(1);
    expect(differ).toBeLessThan(0.01 * 16 * n);
  });


  test('other streams (a curve, three.js quaternions, a mapped stream) agree to float32 rounding', () => {
    fc.assert(
      fc.property(vec3, vec3, vec3, unitQuat, unitQuat, fc.double({ min: 0, max: 1, noNaN: true }), (a, b, c, q0, q1, t) => {
        const tl = createTimeline();
        const m = mesh(1);
        const position = bezier(vec3Interp, a, b, c, a);
        const tq0 = new Quaternion(q0[1], q0[2], q0[3], q0[0]);
        const tq1 = new Quaternion(q1[1], q1[2], q1[3], q1[0]);
        const quaternion = linear(quaternionInterp, tq0, tq1);
        const scale = map(linear(numberInterp, 1, 2), (v): Vec3 => [v, v, 1]);
        bindInstanceMatrices(tl, m, () => ({ position, quaternion, scale }));
        tl.seek(t);
        const p = frames(position, [t]).at(0);
        const q = frames(quaternion, [t]).at(0);
        const s = frames(scale, [t]).at(0);
        const want = threeMatrix(p, [q.w, q.x, q.y, q.z], s);
        const got = m.instanceMatrix.array;
        return want.every((v, k) => Math.abs(v - got[k]!) <= 1e-5 * (1 + Math.abs(v)));
      }),
    );
  });

  test('missing streams hold the bind-time transform; a range binds only its instances; needsUpdate once per seek', () => {
    const m = mesh(4);
    const held = new Matrix4().compose(new Vector3(1, 2, 3), new Quaternion().setFromAxisAngle(new Vector3(0, 1, 0), 0.7), new Vector3(2, 2, 2));
    for (let i = 0; i < 4; i++) m.setMatrixAt(i, held);
    const tl = createTimeline();
    const v0 = m.instanceMatrix.version;
    bindInstanceMatrices(tl, m, () => ({ position: linear(vec3Interp, [0, 0, 0], [10, 0, 0]) }), { first: 1, count: 2 });
    tl.seek(0.5);
    expect(m.instanceMatrix.version).toBe(v0 + 1);
    const a = m.instanceMatrix.array;
    expect([a[16 + 12], a[16 + 13], a[16 + 14]]).toEqual([5, 0, 0]);
    const rest = new Float32Array(held.elements);
    for (const i of [0, 3]) expect(Array.from(a.slice(16 * i, 16 * i + 16))).toEqual(Array.from(rest));
    // Rotation and scale held, to float32 rounding of the decomposition.
    for (let k = 0; k < 12; k++) expect(a[16 + k]).toBeCloseTo(rest[k]!, 5);
    // A partial group asks three.js to upload only its range, once however often it seeks.
    tl.seek(0.7);
    expect(m.instanceMatrix.updateRanges).toEqual([{ start: 16, count: 32 }]);
  });

  test('bad input is a clear error at bind time', () => {
    const tl = createTimeline();
    const m = mesh(2);
    const p = linear(vec3Interp, [0, 0, 0], [1, 1, 1]);
    expect(() => bindInstanceMatrices({} as never, m, () => ({}))).toThrow(/^bindInstanceMatrices: timeline must be a Timeline/);
    expect(() => bindInstanceMatrices(tl, {} as never, () => ({}))).toThrow(/^bindInstanceMatrices: mesh must be a THREE\.InstancedMesh, got \{\}/);
    expect(() => bindInstanceMatrices(tl, m, 3 as never)).toThrow(/^bindInstanceMatrices: motion must be a function of the item index, got 3/);
    expect(() => bindInstanceMatrices(tl, m, () => 5 as never)).toThrow(/^bindInstanceMatrices: motion\(0\) must be an object/);
    expect(() => bindInstanceMatrices(tl, m, () => ({ position: linear(numberInterp, 0, 1) as never }))).toThrow(/^bindInstanceMatrices: motion\(0\)\.position must have \[x, y, z\] or THREE\.Vector3 frames, got 0/);
    expect(() => bindInstanceMatrices(tl, m, () => ({ quaternion: p as never }))).toThrow(/^bindInstanceMatrices: motion\(0\)\.quaternion must have Quat/);
    expect(() => bindInstanceMatrices(tl, m, () => ({ position: p, duration: 0 }))).toThrow(/^bindInstanceMatrices: item 0: duration must be a finite number > 0, got 0/);
    expect(() => bindInstanceMatrices(tl, m, () => ({ position: p, start: NaN }))).toThrow(/^bindInstanceMatrices: item 0: start must be a finite number, got NaN/);
    expect(() => bindInstanceMatrices(tl, m, () => ({ position: p }), { count: 3 })).toThrow(/^bindInstanceMatrices: options\.count must be an integer in \[0, 2\]/);
    expect(() => bindInstanceMatrices(tl, m, () => ({ position: p }), { first: -1 })).toThrow(/^bindInstanceMatrices: options\.first must be an integer in \[0, 2\], got -1/);
    expect(() => bindInstanceMatrices(tl, m, () => ({ position: { frames: () => ({ length: 0, at: () => 0 }), infinite: false } as never }))).toThrow(/^bindInstanceMatrices: motion\(0\)\.position must be pointwise/);
    expect(tl.size).toBe(0);
  });
});

describe('bindAttribute', () => {
  test('each item equals its stream frame at its u (float32), closed forms and others', () => {
    fc.assert(
      fc.property(fc.array(fc.record({ a: vec3, b: vec3, c: vec3, curve: fc.boolean(), start, duration }), { minLength: 1, maxLength: 8 }), time, (items, t) => {
        const tl = createTimeline();
        const attr = new BufferAttribute(new Float32Array(3 * items.length), 3);
        const streams = items.map((it) => (it.curve ? bezier(vec3Interp, it.a, it.b, it.c, it.a) : linear(vec3Interp, it.a, it.b)));
        bindAttribute(tl, attr, (i) => ({ stream: streams[i]!, start: items[i]!.start, duration: items[i]!.duration }));
        tl.seek(t);
        return items.every((it, i) => {
          const out = new Float32Array(3);
          sampleInto(streams[i]!, [uAt(t, it.start, it.duration)], out);
          return [0, 1, 2].every((k) => Object.is(out[k], attr.array[3 * i + k]));
        });
      }),
    );
  });

  test('scalar items, colours, interleaved attributes, ranges and needsUpdate', () => {
    const tl = createTimeline();
    const sizes = new BufferAttribute(new Float32Array(3), 1);
    bindAttribute(tl, sizes, (i) => ({ stream: linear(numberInterp, i, 10 * i), duration: 2 }));
    const colors = new BufferAttribute(new Float32Array(6), 3);
    bindAttribute(tl, colors, () => ({ stream: linear(colorInterp, new Color(1, 0, 0), new Color(0, 0, 1)) }));
    const data = new InterleavedBuffer(new Float32Array(2 * 5), 5);
    const inter = new InterleavedBufferAttribute(data, 2, 3);
    bindAttribute(tl, inter, (i) => ({ stream: linear(vec2Interp, [0, 0], [4, 8 * i]) }), { first: 1 });
    const v = sizes.version;
    const dv = data.version;
    tl.seek(1);
    expect(Array.from(sizes.array)).toEqual([0, 5.5, 11]);
    expect(Array.from(colors.array)).toEqual([0, 0, 1, 0, 0, 1]);
    expect(Array.from(data.array)).toEqual([0, 0, 0, 0, 0, 0, 0, 0, 4, 8]);
    expect(sizes.version).toBe(v + 1);
    expect(data.version).toBe(dv + 1);
    expect(tl.duration).toBe(2);
  });

  test('bad input is a clear error at bind time', () => {
    const tl = createTimeline();
    const attr = new BufferAttribute(new Float32Array(6), 3);
    expect(() => bindAttribute(tl, {} as never, () => ({ stream: linear(numberInterp, 0, 1) }))).toThrow(/^bindAttribute: attribute must be a THREE\.BufferAttribute/);
    expect(() => bindAttribute(tl, new BufferAttribute(new Uint8Array(3), 3, true), () => ({ stream: linear(vec3Interp, [0, 0, 0], [1, 1, 1]) }))).toThrow(/^bindAttribute: attribute is normalized/);
    expect(() => bindAttribute(tl, attr, () => ({ stream: linear(vec2Interp, [0, 0], [1, 1]) }))).toThrow(/^bindAttribute: item\(0\)\.stream must have frames of 3 numbers .*got \[0,0\]/);
    expect(() => bindAttribute(tl, attr, () => ({ stream: 7 as never }))).toThrow(/^bindAttribute: item\(0\)\.stream must be a stream, got 7/);
    expect(() => bindAttribute(tl, attr, () => ({ stream: linear(vec3Interp, [0, 0, 0], [1, 1, 1]), ease: 3 as never }))).toThrow(/^bindAttribute: item 0: ease must be a function, got 3/);
    expect(tl.size).toBe(0);
  });
});

describe('settled items are not rewritten (instance matrices and attributes)', () => {
  const item = fc.record({ p0: vec3, p1: vec3, q0: unitQuat, q1: unitQuat, start, duration, eased: fc.boolean(), curve: fc.boolean() });
  type Item = typeof item extends fc.Arbitrary<infer T> ? T : never;
  const bindBoth = (tl: ReturnType<typeof createTimeline>, items: readonly Item[]) => {
    const m = mesh(items.length);
    bindInstanceMatrices(tl, m, (i) => {
      const it = items[i]!;
      return {
        position: it.curve ? bezier(vec3Interp, it.p0, it.p1, it.p0, it.p1) : linear(vec3Interp, it.p0, it.p1),
        quaternion: linear(quatSlerpShortest, it.q0, it.q1),
        start: it.start,
        duration: it.duration,
        ...(it.eased ? { ease: easings.backOut } : {}),
      };
    });
    const points = new BufferAttribute(new Float32Array(3 * items.length), 3);
    bindAttribute(tl, points, (i) => {
      const it = items[i]!;
      return { stream: it.curve ? map(linear(vec3Interp, it.p0, it.p1), (v) => [v[1], v[0], v[2]] as Vec3) : linear(vec3Interp, it.p1, it.p0), start: it.start, duration: it.duration };
    });
    return { m, points };
  };

  test('after any sequence of seeks each array is what a fresh timeline seeking the last time writes, bit for bit', () => {
    fc.assert(
      // Up to 40 items: several blocks of the loop (16 items each), skipped whole when settled.
      fc.property(fc.array(item, { minLength: 1, maxLength: 40 }), fc.array(time, { minLength: 1, maxLength: 8 }), (items, times) => {
        const tl = createTimeline();
        const { m, points } = bindBoth(tl, items);
        return times.every((t) => {
          tl.seek(t);
          const fresh = createTimeline();
          const want = bindBoth(fresh, items);
          fresh.seek(t);
          return (
            m.instanceMatrix.array.every((v, k) => Object.is(v, want.m.instanceMatrix.array[k])) &&
            points.array.every((v, k) => Object.is(v, want.points.array[k]))
          );
        });
      }),
      { numRuns: 50 },
    );
  });

  test('a seek with every item settled as before writes nothing and asks for no upload; invalidate() writes them again', () => {
    const tl = createTimeline();
    const m = mesh(3);
    bindInstanceMatrices(tl, m, (i) => ({ position: linear(vec3Interp, [0, 0, 0], [i, 1, 2]), start: i, duration: 1 }));
    const points = new BufferAttribute(new Float32Array(6), 3);
    bindAttribute(tl, points, (i) => ({ stream: linear(vec3Interp, [0, 0, 0], [1, 2, 3 + i]) }));
    tl.seek(9);
    const mv = m.instanceMatrix.version, pv = points.version;
    m.instanceMatrix.array[12] = -7;
    points.array[0] = -7;
    tl.seek(9);
    tl.seek(10);
    expect([m.instanceMatrix.version, points.version]).toEqual([mv, pv]);
    expect([m.instanceMatrix.array[12], points.array[0]]).toEqual([-7, -7]);
    tl.invalidate();
    tl.seek(10);
    expect([m.instanceMatrix.version, points.version]).toEqual([mv + 1, pv + 1]);
    expect([m.instanceMatrix.array[12], points.array[0]]).toEqual([0, 1]);
    // One instance moving: written, and an upload asked for.
    tl.seek(2.5);
    expect(m.instanceMatrix.version).toBe(mv + 2);
    expect(m.instanceMatrix.array[2 * 16 + 12]).toBe(1);
  });

  test('groups whose elements overlap (on one mesh, from two timelines too) are always written, as before', () => {
    const m = mesh(4);
    const a = createTimeline();
    const b = createTimeline();
    bindInstanceMatrices(a, m, () => ({ position: linear(vec3Interp, [0, 0, 0], [1, 0, 0]) }), { first: 0, count: 3 });
    bindInstanceMatrices(b, m, () => ({ position: linear(vec3Interp, [5, 0, 0], [6, 0, 0]) }), { first: 2, count: 2 });
    // A third group on other elements of another mesh stays skippable.
    const other = mesh(1);
    const c = createTimeline();
    bindInstanceMatrices(c, other, () => ({ position: linear(vec3Interp, [0, 0, 0], [3, 0, 0]) }));
    for (let round = 0; round < 2; round++) {
      a.seek(5);
      b.seek(5);
      expect(m.instanceMatrix.array[2 * 16 + 12]).toBe(6);
      b.seek(5);
      a.seek(5); // a settled since its last seek, yet written: it shares instance 2 with b
      expect(m.instanceMatrix.array[2 * 16 + 12]).toBe(1);
      c.seek(5);
      other.instanceMatrix.array[12] = -1;
      c.seek(5);
      expect(other.instanceMatrix.array[12]).toBe(-1);
    }
  });
});

describe('seekActions', () => {
  test('frame i seeks the timeline to base[i] seconds; actions are reused', () => {
    const tl = createTimeline();
    const attr = new BufferAttribute(new Float32Array(3), 3);
    bindAttribute(tl, attr, () => ({ stream: linear(vec3Interp, [0, 0, 0], [2, 4, 6]), duration: 2 }));
    const fx = frames(seekActions(tl), [0, 1, 2]);
    fx.at(1)();
    expect(Array.from(attr.array)).toEqual([1, 2, 3]);
    expect(tl.time).toBe(1);
    expect(fx.at(2)).toBe(fx.at(2));
    expect(() => seekActions({} as never)).toThrow(/^seekActions: timeline must be a Timeline/);
  });
});
