/**
 * `sampleInto`'s base checks: a `Float64Array` on every call; a plain array once per array object
 * (and again when its length changes) for streams with a kernel; every call on the generic path.
 * The split linear kernel (`typedBase` split at 0.5, unrolled by eight) writes exactly `lerp`.
 */
import { describe, expect, test } from 'vitest';
import fc from 'fast-check';
import { baseWith, lerp, linear, map, numberInterp, sample, sampleInto, typedBase, vec3Interp } from '@kinema/core';
import { randomBase, smallDouble } from '../arbitraries.js';

describe('sampleInto on a plain array validates it once per array object', () => {
  test('the same array sampled again gives the same values (the cached check changes nothing)', () => {
    fc.assert(
      fc.property(smallDouble, smallDouble, randomBase, (a, b, base) => {
        const x = linear(numberInterp, a, b);
        const b1 = base.slice();
        const first = Array.from(sampleInto(x, b1, new Float64Array(b1.length)));
        const second = Array.from(sampleInto(x, b1, new Float64Array(b1.length)));
        expect(second).toEqual(first);
        expect(first).toEqual(sample(x, b1));
      }),
    );
  });

  test('a length change re-validates: a bad value pushed after the first call is a RangeError naming its index', () => {
    fc.assert(
      fc.property(randomBase, fc.constantFrom(NaN, Infinity, -Infinity, 2 ** 60), (base, bad) => {
        const x = linear(vec3Interp, [0, 0, 0], [1, 2, 3]);
        const b = base.slice();
        sampleInto(x, b, new Float64Array(3 * b.length));
        b.push(bad);
        expect(() => sampleInto(x, b, new Float64Array(3 * b.length))).toThrow(new RegExp(`^sampleInto: base value ${b.length - 1} must be a finite number`));
      }),
    );
  });

  test('a value changed in place after the first call is trusted: a NaN gives NaN components, no exception, nothing written outside out', () => {
    const x = linear(numberInterp, 0, 10);
    const b = [0, 0.25, 0.5, 0.75, 1];
    const out = new Float64Array(7).fill(-1);
    sampleInto(x, b, out);
    b[2] = NaN;
    sampleInto(x, b, out);
    expect(Array.from(out)).toEqual([0, 2.5, NaN, 7.5, 10, -1, -1]);
  });

  test('the generic path (no kernel) checks a plain array on every call', () => {
    const x = map(linear(numberInterp, 0, 10), (v) => v + 1);
    const b = [0, 0.5, 1];
    sampleInto(x, b, new Float64Array(3));
    b[1] = NaN;
    expect(() => sampleInto(x, b, new Float64Array(3))).toThrow(/^sampleInto: base value 1 /);
  });

  test('a Float64Array is checked on every call', () => {
    const x = linear(numberInterp, 0, 10);
    const b = Float64Array.of(0, 0.5, 1);
    sampleInto(x, b, new Float64Array(3));
    b[1] = Infinity;
    expect(() => sampleInto(x, b, new Float64Array(3))).toThrow(/^sampleInto: base value 1 .*Infinity/);
  });
});

describe('the split linear kernel', () => {
  test('on sorted typed bases of every length, into Float64Array, Float32Array and number[], it writes exactly lerp', () => {
    fc.assert(
      fc.property(smallDouble, smallDouble, fc.array(fc.double({ min: -2, max: 3, noNaN: true }), { maxLength: 40 }), (a, b, values) => {
        const sorted = values.slice().sort((p, q) => p - q);
        const tb = typedBase(sorted);
        const x = linear(numberInterp, a, b);
        const ref = sorted.map((t) => lerp(t, a, b));
        expect(Array.from(sampleInto(x, tb, new Float64Array(sorted.length)))).toEqual(ref);
        expect(Array.from(sampleInto(x, tb, new Float32Array(sorted.length)))).toEqual(ref.map(Math.fround));
        expect(sampleInto(x, tb, new Array<number>(sorted.length).fill(0))).toEqual(ref);
      }),
    );
  });

  test('on baseWith(n) for n up to 40 (both sides, both remainders)', () => {
    for (let n = 1; n <= 40; n++) {
      const b = baseWith(n);
      const x = linear(numberInterp, -1.25, 3.5);
      expect(Array.from(sampleInto(x, typedBase(b), new Float64Array(b.length)))).toEqual(b.map((t) => lerp(t, -1.25, 3.5)));
    }
  });
});
