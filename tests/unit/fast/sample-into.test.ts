/**
 * The fast paths of `sampleInto` agree with the generic path (`sample`): linear, slerp and byte
 * kernels exactly, the cubic curves within 1e-12 relative (power basis versus de Casteljau);
 * strides, offsets, `Float64Array` and `typedBase` bases; bad bases are refused before writing.
 */
import { describe, expect, test } from 'vitest';
import fc from 'fast-check';
import {
  baseWith,
  bezier,
  bSpline,
  byteInterp,
  catmullRom,
  color4Interp,
  linear,
  map,
  numberInterp,
  quatFromAxisAngle,
  quatSlerp,
  quatSlerpShortest,
  sample,
  sampleInto,
  slidingWindow,
  typedBase,
  vec2Interp,
  vec3Interp,
  vec4Interp,
  type NumericStream,
  type Quat,
  type Stream,
  type Vec3,
} from '@kinema/core';

const finite = fc.double({ min: -1e3, max: 1e3, noNaN: true, noDefaultInfinity: true });
const vec3 = fc.tuple(finite, finite, finite);
const params = fc.array(fc.double({ min: -0.5, max: 1.5, noNaN: true, noDefaultInfinity: true }), { minLength: 1, maxLength: 40 });

/** Largest |a - b| / max(1, scale) over the flattened generic frames. */
function flatError(x: NumericStream, base: readonly number[], out: ArrayLike<number>, scale: number, stride?: number, offset = 0): number {
  const frames = sample(x as Stream<number | ArrayLike<number>>, base) as (number | readonly number[])[];
  let e = 0;
  frames.forEach((v, i) => {
    const comps = typeof v === 'number' ? [v] : v;
    const st = stride ?? comps.length;
    comps.forEach((c, k) => {
      const d = Math.abs((out[offset + i * st + k] as number) - c) / Math.max(1, scale);
      if (!(d <= e)) e = d;
    });
  });
  return e;
}

function flatExact(x: NumericStream, base: readonly number[], out: ArrayLike<number>): boolean {
  const frames = sample(x as Stream<number | ArrayLike<number>>, base) as (number | readonly number[])[];
  return frames.flatMap((v) => (typeof v === 'number' ? [v] : [...v])).every((c, j) => Object.is(out[j], c) || out[j] === c);
}

describe('linear kernels are bit-exact with the generic path', () => {
  test('numberInterp on typed bases, ascending (split at 0.5, two plain loops) or in any order', () => {
    fc.assert(
      fc.property(finite, finite, params, fc.boolean(), (a, b, values, ascending) => {
        const base = ascending ? [...values].sort((p, q) => p - q) : values;
        const x = linear(numberInterp, a, b);
        const out = sampleInto(x, typedBase(base), new Float64Array(base.length));
        return flatExact(x, base, out);
      }),
    );
    // The split sits exactly at 0.5 and at the ends.
    for (const base of [[0.5, 0.5, 1], [0, 0.25, 0.4999999999999999], [0.5], [], [-3, 0.5, 9], [0.7, 0.2]]) {
      const x = linear(numberInterp, 0.1, 0.7);
      expect(flatExact(x, base, sampleInto(x, typedBase(base), new Float64Array(base.length)))).toBe(true);
    }
  });

  test.each([
    ['numberInterp', numberInterp, 1.5, -2.25],
    ['vec2Interp', vec2Interp, [0, 1], [3, -1]],
    ['vec3Interp', vec3Interp, [0.1, 0.2, 0.3], [7, -8, 9]],
    ['vec4Interp', vec4Interp, [1, 2, 3, 4], [4, 3, 2, 1]],
    ['color4Interp(numberInterp)', color4Interp(numberInterp), [1, 0, 0, 1], [0, 0.5, 1, 0.25]],
  ] as const)('%s on baseWith(37), number[], Float64Array and typedBase', (_name, I, a, b) => {
    const x = linear(I as never, a as never, b as never) as NumericStream;
    const base = baseWith(37);
    const w = typeof a === 'number' ? 1 : a.length;
    for (const bs of [base, Float64Array.from(base), typedBase(base)]) {
      const out = sampleInto(x, bs, new Float64Array(base.length * w));
      expect(flatExact(x, base, out)).toBe(true);
    }
  });

  test('property: any endpoints, any base values (extrapolation included)', () => {
    fc.assert(
      fc.property(vec3, vec3, params, (a, b, ts) => {
        const x = linear(vec3Interp, a, b);
        const out = sampleInto(x, ts, new Float64Array(3 * ts.length));
        return flatExact(x, ts, out);
      }),
    );
  });
});

describe('cubic kernels agree with de Casteljau within 1e-12 relative', () => {
  const kinds = { bezier, catmullRom, bSpline } as const;
  test.each(Object.keys(kinds))('%s over vec3 and numbers', (kind) => {
    const make = kinds[kind as keyof typeof kinds];
    fc.assert(
      fc.property(vec3, vec3, vec3, vec3, params, (p0, p1, p2, p3, ts) => {
        const scale = Math.max(...[p0, p1, p2, p3].flat().map(Math.abs));
        const x = make(vec3Interp, p0, p1, p2, p3);
        const out = sampleInto(x, ts, new Float64Array(3 * ts.length));
        const s = make(numberInterp, p0[0], p1[0], p2[0], p3[0]);
        const out1 = sampleInto(s, ts, new Float64Array(ts.length));
        return flatError(x, ts, out, scale) <= 1e-12 && flatError(s, ts, out1, scale) <= 1e-12;
      }),
    );
  });

  test('slidingWindow, both segment kinds, 50 points', () => {
    const pts: Vec3[] = Array.from({ length: 50 }, (_, i) => [Math.sin(i), Math.cos(0.3 * i), 0.1 * i]);
    const base = baseWith(997);
    for (const seg of ['bSpline', 'catmullRom'] as const) {
      const x = slidingWindow(vec3Interp, pts, seg);
      const out = sampleInto(x, typedBase(base), new Float32Array(3 * base.length));
      expect(flatError(x, base, out, 1)).toBeLessThan(1e-6); // Float32 output
      const out64 = sampleInto(x, base, new Float64Array(3 * base.length));
      expect(flatError(x, base, out64, 5)).toBeLessThan(1e-12);
      const s = slidingWindow(numberInterp, pts.map((p) => p[1]), seg);
      expect(flatError(s, base, sampleInto(s, base, new Float64Array(base.length)), 1)).toBeLessThan(1e-12);
    }
  });

  test('the paper vectors: bezier(0, 6, 0, 6) on baseWith(4)', () => {
    const out = sampleInto(bezier(numberInterp, 0, 6, 0, 6), baseWith(4), new Float64Array(5));
    expect(Array.from(out)).toEqual([0, 2.625, 3, 3.375, 6]);
  });
});

describe('quaternion slerp kernel', () => {
  const unit = fc
    .tuple(finite, finite, finite, finite)
    .filter((q) => Math.hypot(...q) > 1e-3)
    .map((q): Quat => q);
  test('writes exactly what quatSlerp and quatSlerpShortest give', () => {
    fc.assert(
      fc.property(unit, unit, params, (a, b, ts) => {
        for (const I of [quatSlerp, quatSlerpShortest]) {
          const x = linear(I, a, b);
          if (!flatExact(x, ts, sampleInto(x, ts, new Float64Array(4 * ts.length)))) return false;
        }
        return true;
      }),
    );
  });

  test('identical, near-identical, antipodal and obtuse pairs', () => {
    const p = quatFromAxisAngle([1, 2, 3], 0.7);
    const pairs: [Quat, Quat][] = [
      [p, p],
      [p, [p[0], p[1] + 1e-12, p[2], p[3]]],
      [p, [-p[0], -p[1], -p[2], -p[3]]],
      [p, quatFromAxisAngle([-3, 1, 0.5], 5.9)],
      [[2, 0, 0, 0], [0, 0, 0, 3]],
    ];
    const base = baseWith(64);
    for (const [a, b] of pairs) {
      for (const I of [quatSlerp, quatSlerpShortest]) {
        const x = linear(I, a, b);
        expect(flatExact(x, base, sampleInto(x, typedBase(base), new Float64Array(4 * base.length)))).toBe(true);
      }
    }
  });

  test('the zero quaternion is refused at construction, naming linear and the argument', () => {
    expect(() => linear(quatSlerp, [0, 0, 0, 0], [1, 0, 0, 0])).toThrow(/^linear: a must be a non-zero quaternion/);
  });
});

describe('byte colour kernel', () => {
  const byte = fc.integer({ min: 0, max: 255 });
  const rgba = fc.tuple(byte, byte, byte, byte);
  test('same bytes as color4Interp(byteInterp), into Uint8ClampedArray, Uint8Array and Float64Array', () => {
    fc.assert(
      fc.property(rgba, rgba, params, (a, b, ts) => {
        const x = linear(color4Interp(byteInterp), a, b);
        const frames = sample(x, ts).flat();
        for (const out of [new Uint8ClampedArray(4 * ts.length), new Uint8Array(4 * ts.length), new Float64Array(4 * ts.length)]) {
          sampleInto(x, ts, out);
          if (!frames.every((v, j) => out[j] === v)) return false;
        }
        return true;
      }),
    );
  });

  test('ties round half to even and extrapolation wraps modulo 256', () => {
    const x = linear(color4Interp(byteInterp), [0, 1, 0, 250], [1, 2, 3, 255]);
    const ts = [0.5, 0.5, 2.5 / 3, 3];
    const out = sampleInto(x, ts, new Uint8ClampedArray(16));
    expect(Array.from(out)).toEqual(sample(x, ts).flat());
    expect(Array.from(out.subarray(0, 4))).toEqual([0, 2, 2, 252]); // 0.5 → 0, 1.5 → 2, 1.5 → 2, 252.5 → 252
    expect(out[15]).toBe(265 % 256); // 250 + 3 * 5 = 265 wraps to 9
  });
});

describe('sampleInto plumbing', () => {
  test('stride and offset write into an interleaved buffer and leave the gaps alone', () => {
    const x = bezier(vec3Interp, [0, 0, 0], [1, 2, 3], [4, 5, 6], [7, 8, 9]);
    const base = baseWith(5);
    const out = new Float64Array(2 + 6 * 5 + 3).fill(-1);
    sampleInto(x, base, out, 5, 2);
    expect(flatError(x, base, out, 9, 5, 2)).toBeLessThan(1e-12);
    expect(out[0]).toBe(-1);
    expect(out[1]).toBe(-1);
    expect(out[2 + 3]).toBe(-1);
    expect(out[2 + 4]).toBe(-1);
  });

  test('a non-kernel stream takes the generic path with the same values', () => {
    const x = map(linear(vec3Interp, [0, 0, 0], [3, 6, 9]), (v) => v);
    const out = sampleInto(x, typedBase(baseWith(3)), new Float64Array(12));
    expect(Array.from(out)).toEqual([0, 0, 0, 1, 2, 3, 2, 4, 6, 3, 6, 9]);
  });

  test('bad base values are refused with their index, before anything is written', () => {
    const x = linear(numberInterp, 0, 1);
    for (const bad of [[0, 0.5, NaN], Float64Array.of(0, Infinity)]) {
      const out = new Float64Array(3).fill(7);
      expect(() => sampleInto(x, bad as number[], out)).toThrow(/sampleInto: base value \d+ must be a finite number/);
      expect(Array.from(out)).toEqual([7, 7, 7]);
    }
    expect(() => sampleInto(x, [0, '0.5' as unknown as number], new Float64Array(2))).toThrow(/base value 1/);
    expect(() => typedBase([0, -Infinity])).toThrow(/typedBase: base value 1/);
    expect(() => sampleInto(x, 'nope' as unknown as number[], new Float64Array(2))).toThrow(TypeError);
  });

  test('typedBase is a validated copy: later changes to the source do not reach it', () => {
    const src = [0, 0.5, 1];
    const tb = typedBase(src);
    src[1] = NaN;
    expect(tb.length).toBe(3);
    expect(tb.at(1)).toBe(0.5);
    expect(tb.toArray()).toEqual([0, 0.5, 1]);
    expect(() => tb.at(3)).toThrow(RangeError);
    expect(Array.from(sampleInto(linear(numberInterp, 0, 4), tb, new Float64Array(3)))).toEqual([0, 2, 4]);
  });
});
