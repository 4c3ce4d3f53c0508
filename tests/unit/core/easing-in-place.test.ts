/**
 * The in-place forms of the library's easings (`stream/easing-in-place.ts`): for every easing the
 * library builds (`easings.*`, `cubicBezierEasing`, `steps`, `cssEasing`, `linearEasing`,
 * `springEasing`, random parameters for the factories), `easingInPlace(e)(U, n)` maps each
 * `U[i]` to exactly (`Object.is`) `e(U[i])`, throws where `e` throws (NaN), and a user's function
 * has no in-place form. The `ease` kernel and the keyframe and clip kernels that use it write the
 * values the plain easing gives.
 */
import fc from 'fast-check';
import { describe, expect, test } from 'vitest';
import { clip, ease, easingInPlace, easings, frames, keyframes, linear, numberInterp, sampleInto, vec3Interp, type Easing } from '@kinema/core';
import { easingInput, libraryEasing } from '../easing-arbitraries.js';

/** `e(t)`, or the error it throws. */
function outcome(e: Easing, t: number): number | Error {
  try {
    return e(t);
  } catch (err) {
    return err as Error;
  }
}

describe('every library easing has an in-place form with exactly its values', () => {
  test('one value at a time (U[0]), inside and outside [0, 1]', () => {
    fc.assert(
      fc.property(libraryEasing, fc.array(easingInput, { minLength: 1, maxLength: 20 }), ({ e }, ts) => {
        const a = easingInPlace(e);
        if (a === undefined) return false;
        const U = new Float64Array(1);
        return ts.every((t) => {
          U[0] = t;
          a(U, 1);
          return Object.is(U[0], e(t));
        });
      }),
      { numRuns: 400 },
    );
  });

  test('a whole array at once (U[0 .. n - 1]), leaving the rest untouched', () => {
    fc.assert(
      fc.property(libraryEasing, fc.array(easingInput, { minLength: 1, maxLength: 40 }), fc.integer({ min: 0, max: 40 }), ({ e }, ts, k) => {
        const a = easingInPlace(e) as NonNullable<ReturnType<typeof easingInPlace>>;
        const n = Math.min(k, ts.length);
        const U = Float64Array.from(ts);
        a(U, n);
        return ts.every((t, i) => Object.is(U[i], i < n ? e(t) : t));
      }),
    );
  });

  test('NaN throws the same RangeError as the plain easing (springEasing holds 0, as its plain form does)', () => {
    fc.assert(
      fc.property(libraryEasing, ({ e }) => {
        const a = easingInPlace(e) as NonNullable<ReturnType<typeof easingInPlace>>;
        const want = outcome(e, NaN);
        const U = new Float64Array([NaN]);
        let got: number | Error;
        try {
          a(U, 1);
          got = U[0] as number;
        } catch (err) {
          got = err as Error;
        }
        if (want instanceof Error) return got instanceof RangeError && got.message === want.message;
        return Object.is(got, want);
      }),
    );
    expect(() => (easingInPlace(easings.sineInOut) as NonNullable<ReturnType<typeof easingInPlace>>)(new Float64Array([NaN]), 1)).toThrow(/^easings\.sineInOut: input must be a number, got NaN/);
  });

  test('a user function has none; every named easing has its own', () => {
    expect(easingInPlace((t) => t * t)).toBeUndefined();
    expect(easingInPlace(Math.sqrt)).toBeUndefined();
    const forms = new Set(Object.values(easings).map((e) => easingInPlace(e)));
    expect(forms.size).toBe(Object.keys(easings).length);
    expect(forms.has(undefined)).toBe(false);
  });
});

describe('kernels that ease through the in-place forms write the plain easing values', () => {
  test('ease(x, e) sampled into a buffer: x at e(u), exactly', () => {
    fc.assert(
      fc.property(libraryEasing, fc.array(fc.double({ min: -1, max: 2, noNaN: true }), { minLength: 1, maxLength: 30 }), ({ e }, base) => {
        const x = linear(vec3Interp, [0, 1, -2], [3, -1, 5]);
        // frames refuses base values beyond ±2^53 (a cubic-Bézier with a huge y gives them).
        fc.pre(base.every((b) => Math.abs(e(b)) <= 2 ** 53));
        const out = new Float64Array(3 * base.length);
        sampleInto(ease(x, e), base, out);
        return base.every((b, i) => {
          const want = frames(x, [e(b)]).at(0);
          return want.every((v, k) => Object.is(out[3 * i + k], v));
        });
      }),
    );
  });

  test('keyframes with eased segments, sampled into a buffer, equal their frames', () => {
    fc.assert(
      fc.property(libraryEasing, libraryEasing, fc.array(fc.double({ min: -0.5, max: 1.5, noNaN: true }), { minLength: 1, maxLength: 30 }), (e1, e2, base) => {
        const k = keyframes(numberInterp, [{ value: 0, ease: e1.e }, { at: 0.4, value: 2, ease: e2.e }, { value: -1 }]);
        const kv = keyframes(vec3Interp, [{ value: [0, 1, 2], ease: e2.e }, { value: [2, -1, 0] }]);
        const out = new Float64Array(base.length);
        const outV = new Float64Array(3 * base.length);
        sampleInto(k, base, out);
        sampleInto(kv, base, outV);
        const fk = frames(k, base), fv = frames(kv, base);
        return base.every((_, i) => Object.is(out[i], fk.at(i)) && fv.at(i).every((v, c) => Object.is(outV[3 * i + c], v)));
      }),
    );
  });

  test('an eased clip of a curve, sampled into a buffer, equals its frames', () => {
    fc.assert(
      fc.property(libraryEasing, fc.array(fc.double({ min: -1, max: 3, noNaN: true }), { minLength: 1, maxLength: 20 }), ({ e }, base) => {
        const c = clip(linear(vec3Interp, [1, 2, 3], [-1, 0, 4]), 2, e);
        const out = new Float64Array(3 * base.length);
        sampleInto(c, base, out);
        const f = frames(c, base);
        return base.every((_, i) => f.at(i).every((v, k) => Object.is(out[3 * i + k], v)));
      }),
    );
  });
});
