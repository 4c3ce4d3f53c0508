/**
 * Kernels of combinators: `seq`, `reverse` (so `rock`), `ease` and `zip` of streams that have
 * kernels get one too, so `sampleInto` writes a composed scene (`rock(ease(bezier(…), e))`,
 * `seq(linear(…), bezier(…))`, `zip(position, scale)`) straight into the caller's buffer.
 *
 * Laws (property-tested in `tests/unit/core/combinator-fill.test.ts` against the generic path,
 * `frames(x, b).at(i)` flattened):
 * - `seq(x, y)`: frames `0 .. ⌈n/2⌉ - 1` are `x`'s kernel on the even-position base values, the
 *   rest `y`'s on the odd-position ones (the riffle split); both must have the same width;
 * - `reverse(x)`: `x`'s kernel, its frames then reversed in place (frame `i` is `x`'s frame
 *   `n - 1 - i`, whatever `x` is);
 * - `ease(x, e)`: `x`'s kernel on the base values mapped through `e`;
 * - `zip(x, y)`: each frame is `x`'s components then `y`'s (the layout of a pair, as
 *   `tupleInterp`'s), width `x.width + y.width`;
 * - every kernel here keeps one frame per base value (as every kernel does); the split and
 *   eased base values go into scratch
 *   `Float64Array`s owned by the kernel and reused while the base length stays the same, so
 *   sampling a base of the same length every frame allocates nothing.
 *
 * This module imports no dictionary.
 * @module
 */
import { easingInPlace } from './easing-in-place.js';
import { kernelOf, markKernel, type BaseLike, type Kernel } from './kernel.js';
import type { Fill, NumericArray, Stream } from './stream.js';

/** The fill extras of a combinator's stream (empty when an input has no kernel). */
export type CombinatorFill = { fill?: Fill; width?: number };

/** The input's fill as something that reads a `Float64Array` base (a user's fill gets a copy as an array). */
function reader(x: Stream<unknown>): Kernel | undefined {
  const f = x.fill;
  if (!f || x.width === undefined) return undefined;
  const k = kernelOf(f);
  if (k) return k;
  return (base, out, offset, stride) => f(base instanceof Float64Array ? Array.from(base) : base, out, offset, stride);
}

/**
 * A scratch `Float64Array` of exactly `n` values, reused while `n` is one of the last two lengths
 * asked for (a kernel shared by both halves of a `rock` or `seq` alternates two lengths).
 */
class Scratch {
  a = new Float64Array(0);
  b = new Float64Array(0);
  of(n: number): Float64Array {
    if (this.a.length === n) return this.a;
    if (this.b.length !== n) this.b = new Float64Array(n);
    const t = this.a;
    this.a = this.b;
    this.b = t;
    return this.a;
  }
}

/** `seq(x, y)`'s kernel: the riffle split into two scratch bases, then each side's kernel. */
export function seqFill(x: Stream<unknown>, y: Stream<unknown>): CombinatorFill {
  const kx = reader(x), ky = reader(y);
  if (!kx || !ky || x.width !== y.width) return {};
  const w = x.width as number;
  const even = new Scratch(), odd = new Scratch();
  const fill = markKernel((base: BaseLike, out: NumericArray, offset: number, stride: number): void => {
    const n = base.length;
    const h = (n + 1) >> 1;
    const e = even.of(h), o = odd.of(n - h);
    for (let i = 0, j = 0; j < h; i += 2, j++) e[j] = base[i] as number;
    for (let i = 1, j = 0; j < n - h; i += 2, j++) o[j] = base[i] as number;
    kx(e, out, offset, stride);
    ky(o, out, offset + h * stride, stride);
  });
  return { fill, width: w };
}

/** `reverse(x)`'s kernel: `x`'s kernel, then its frames reversed in place in `out`. */
export function reverseFill(x: Stream<unknown>): CombinatorFill {
  const kx = reader(x);
  if (!kx) return {};
  const w = x.width as number;
  const fill = markKernel((base: BaseLike, out: NumericArray, offset: number, stride: number): void => {
    const n = base.length;
    kx(base, out, offset, stride);
    for (let i = 0, j = n - 1; i < j; i++, j--) {
      const p = offset + i * stride, q = offset + j * stride;
      for (let k = 0; k < w; k++) {
        const v = out[p + k] as number;
        out[p + k] = out[q + k] as number;
        out[q + k] = v;
      }
    }
  });
  return { fill, width: w };
}

/**
 * `ease(x, e)`'s kernel: `x`'s kernel on the eased base values. A library easing maps the scratch
 * base in place with one call (`easingInPlace`: no double crosses a call, so nothing is boxed
 * whatever V8 inlines); a user's easing is called per value.
 */
export function easeFill(x: Stream<unknown>, easing: (t: number) => number): CombinatorFill {
  const kx = reader(x);
  if (!kx) return {};
  const r = new Scratch();
  const a = easingInPlace(easing);
  const fill = markKernel((base: BaseLike, out: NumericArray, offset: number, stride: number): void => {
    const n = base.length;
    const b = r.of(n);
    if (a !== undefined) {
      for (let i = 0; i < n; i++) b[i] = base[i] as number;
      a(b, n);
    } else for (let i = 0; i < n; i++) b[i] = easing(base[i] as number);
    kx(b, out, offset, stride);
  });
  return { fill, width: x.width as number };
}

/** `zip(x, y)`'s kernel: `x`'s components then `y`'s in each frame. */
export function zipFill(x: Stream<unknown>, y: Stream<unknown>): CombinatorFill {
  const kx = reader(x), ky = reader(y);
  if (!kx || !ky) return {};
  const wx = x.width as number;
  const fill = markKernel((base: BaseLike, out: NumericArray, offset: number, stride: number): void => {
    kx(base, out, offset, stride);
    ky(base, out, offset + wx, stride);
  });
  return { fill, width: wx + (y.width as number) };
}

/** Sets a combinator stream's `fill` and `width` from `extras` (when present); returns the stream. */
export function withFill<S extends Stream<unknown>>(s: S, extras: CombinatorFill): S {
  if (extras.fill && extras.width !== undefined) {
    const t = s as { fill?: Fill; width?: number };
    t.fill = extras.fill;
    t.width = extras.width;
  }
  return s;
}
