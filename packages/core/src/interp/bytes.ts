/**
 * Bulk kernel behind `color4Interp(byteInterp).prepareFill`: RGBA byte colours along a line,
 * written into a `Uint8ClampedArray` (a canvas `ImageData`, a `DataTexture`) or any numeric
 * array, four components per texel, allocation-free.
 *
 * Law: it writes exactly what `color4Interp(byteInterp).interp(t, a, b)` returns: per component
 * `round(x * (1 - t) + y * t)` half to even, modulo 256. Into a `Uint8ClampedArray`, an in-range
 * value is stored unrounded because the clamped store itself rounds half to even
 * (ECMAScript `ToUint8Clamp`), which is the same rounding; others take the explicit path.
 *
 * `interp.ts` (the byte dictionary) imports this kernel; the kernel imports no dictionary, so it
 * names the colour type structurally (`Color4<number>` is `readonly [number, number, number, number]`).
 * @module
 */
import { markKernel, type BaseLike } from '../stream/kernel.js';
import type { Fill, NumericArray } from '../stream/stream.js';

/** An RGBA byte colour, `Color4<number>` of `interp.ts`. */
type RgbaBytes = readonly [number, number, number, number];

/** `byteInterp`'s arithmetic: round half to even, then wrap modulo 256. */
function byteOf(v: number): number {
  const f = Math.floor(v);
  const d = v - f;
  const r = d < 0.5 ? f : d > 0.5 ? f + 1 : f % 2 === 0 ? f : f + 1;
  return ((r % 256) + 256) % 256;
}

/**
 * The byte-colour line from `a` to `b` as a typed-array kernel (four numbers per texel).
 * @example
 * const k = byteColorFill([255, 0, 0, 255], [0, 0, 255, 255]);
 * const out = new Uint8ClampedArray(12);
 * k.fill([0, 0.5, 1], out, 0, 4);
 * Array.from(out); // [255, 0, 0, 255, 128, 0, 128, 255, 0, 0, 255, 255]
 */
export function byteColorFill(a: RgbaBytes, b: RgbaBytes): { readonly width: 4; readonly fill: Fill } {
  const C = Float64Array.of(a[0], a[1], a[2], a[3], b[0], b[1], b[2], b[3]);
  return {
    width: 4,
    fill: markKernel((base, out, offset, stride) =>
      out instanceof Uint8ClampedArray ? bytesClamped(base, out, offset, stride, C) : bytesAny(base, out, offset, stride, C),
    ),
  };
}

function bytesClamped(base: BaseLike, out: Uint8ClampedArray, offset: number, stride: number, C: Float64Array): void {
  const x0 = C[0]!, x1 = C[1]!, x2 = C[2]!, x3 = C[3]!;
  const y0 = C[4]!, y1 = C[5]!, y2 = C[6]!, y3 = C[7]!;
  const n = base.length;
  for (let i = 0, o = offset; i < n; i++, o += stride) {
    const t = base[i] as number;
    const s = 1 - t;
    const v0 = x0 * s + y0 * t, v1 = x1 * s + y1 * t, v2 = x2 * s + y2 * t, v3 = x3 * s + y3 * t;
    // In [0, 255] the clamped store rounds half to even and wrapping is the identity.
    out[o] = v0 >= 0 && v0 <= 255 ? v0 : byteOf(v0);
    out[o + 1] = v1 >= 0 && v1 <= 255 ? v1 : byteOf(v1);
    out[o + 2] = v2 >= 0 && v2 <= 255 ? v2 : byteOf(v2);
    out[o + 3] = v3 >= 0 && v3 <= 255 ? v3 : byteOf(v3);
  }
}

function bytesAny(base: BaseLike, out: NumericArray, offset: number, stride: number, C: Float64Array): void {
  const x0 = C[0]!, x1 = C[1]!, x2 = C[2]!, x3 = C[3]!;
  const y0 = C[4]!, y1 = C[5]!, y2 = C[6]!, y3 = C[7]!;
  const n = base.length;
  for (let i = 0, o = offset; i < n; i++, o += stride) {
    const t = base[i] as number;
    const s = 1 - t;
    out[o] = byteOf(x0 * s + y0 * t);
    out[o + 1] = byteOf(x1 * s + y1 * t);
    out[o + 2] = byteOf(x2 * s + y2 * t);
    out[o + 3] = byteOf(x3 * s + y3 * t);
  }
}
