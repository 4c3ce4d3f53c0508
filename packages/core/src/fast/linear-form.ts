/**
 * The closed form of a `linear` stream's kernel, for drivers that evaluate many such streams in
 * one loop of their own (`createTimeline`'s linear runs; `@kinema/webgl`'s buffer bindings, which
 * write instance matrices and attribute arrays).
 *
 * Laws (tested): for a `'lerp'` form, component `k` of frame `u` is exactly
 * `u < 0.5 ? a + d·u : b - d·(1 - u)` with `[a, b, d] = coefficients[3k .. 3k + 2]`, bit for bit what
 * the stream's kernel writes (and `lerp`); for a `'slerp'` form with regime `'sine'`, frame `u` is
 * exactly `wa·from + wb·to` with `wa = sin((1 - u)·theta) / sinTheta`, `wb = sin(u·theta) / sinTheta`
 * (`'sine-renormalised'`: that, divided by its length unless `u` is 0 or 1), again bit for bit the
 * kernel's frame. The arrays returned are copies: changing them changes no stream.
 * @module
 */
import { checkStream } from '../stream/stream.js';
import { linearCoefficientsOf } from '../stream/fill.js';
import { slerpParametersOf, type SlerpRegime } from '../quat/slerp.js';

/** A `linear` stream's kernel as numbers (see {@link linearForm}). */
export type LinearForm =
  | {
      /** Componentwise `lerp` (a dictionary with a flat layout). */
      readonly kind: 'lerp';
      /** Components per frame. */
      readonly width: number;
      /** `[a0, b0, d0, a1, b1, d1, …]`: the ends and `d = b - a`, one triple per component. */
      readonly coefficients: Float64Array;
    }
  | {
      /** Quaternion slerp (`quatSlerp`, `quatSlerpShortest`): frames are `[w, x, y, z]`. */
      readonly kind: 'slerp';
      readonly width: 4;
      /** The normalised first end `[w, x, y, z]`. */
      readonly from: Float64Array;
      /** The normalised last end (negated for the shortest arc when the dot product was negative). */
      readonly to: Float64Array;
      /** The angle between `from` and `to` (radians). */
      readonly theta: number;
      /** `Math.sin(theta)`. */
      readonly sinTheta: number;
      /** The formula the kernel uses (only `'sine'` and `'sine-renormalised'` are the sine formula). */
      readonly regime: SlerpRegime;
    };

/**
 * The closed form of `stream` when it is `linear` over a dictionary with a flat layout (a
 * `'lerp'` form) or over `quatSlerp`/`quatSlerpShortest` (a `'slerp'` form); `undefined` for any
 * other stream (curves, mapped or combined streams, a user's dictionary). Throws a `TypeError`
 * naming `linearForm` when `stream` is not a stream.
 * @example
 * const f = linearForm(linear(vec2Interp, [0, 10], [4, 6]));
 * f?.kind; // 'lerp'
 * Array.from(f?.kind === 'lerp' ? f.coefficients : []); // [0, 4, 4, 10, 6, -4]
 * linearForm(bezier(numberInterp, 0, 1, 2, 3)); // undefined
 * const q = linearForm(linear(quatSlerp, [1, 0, 0, 0], [0, 0, 1, 0]));
 * q?.kind === 'slerp' ? q.theta : 0; // ≈ 1.570796
 */
export function linearForm(stream: unknown): LinearForm | undefined {
  checkStream('linearForm', 'stream', stream);
  const { fill, point } = stream;
  if (typeof fill !== 'function' || typeof point !== 'function') return undefined;
  const C = linearCoefficientsOf(fill);
  if (C !== undefined) return { kind: 'lerp', width: C.length / 3, coefficients: C.slice() };
  const s = slerpParametersOf(fill);
  if (s !== undefined) {
    const P = s.P;
    return { kind: 'slerp', width: 4, from: P.slice(0, 4), to: P.slice(4, 8), theta: P[8] as number, sinTheta: P[9] as number, regime: s.regime };
  }
  return undefined;
}
