/**
 * Textures from streams (the paper's Texture.hs: a 1-D stripe filled with
 * `bezier red yellow green blue` on `baseWith 32`).
 *
 * Law: texel `i` is frame `i` of the stream, each component clamped to 0..255 and rounded (byte
 * streams such as `color4Interp(byteInterp)` are written unchanged).
 * @module
 */
import type { Base, Color4, Stream } from '@kinema/core';
import { DataTexture, RGBAFormat, SRGBColorSpace, UnsignedByteType } from 'three';
import { checkBase, checkInteger, checkStream, show } from './errors.js';

function toByte(fn: string, i: number, v: unknown): number {
  if (typeof v !== 'number' || !Number.isFinite(v)) throw new RangeError(`${fn}: frame ${i} has a non-finite component ${show(v)}`);
  return v <= 0 ? 0 : v >= 255 ? 255 : Math.round(v);
}

function texelCount(fn: string, stream: Stream<Color4<number>>, base: Base, width: number | undefined): number {
  checkStream(fn, 'stream', stream);
  checkBase(fn, base);
  const n = stream.frames(base).length;
  if (width === undefined) {
    if (n === Infinity) throw new RangeError(`${fn}: the stream is infinite on this base; pass a width`);
    return n;
  }
  checkInteger(fn, 'width', width, 1);
  if (width > n) throw new RangeError(`${fn}: width ${width} needs ${width} frames, the stream has ${n} on this base`);
  return width;
}

function writeTexels(fn: string, stream: Stream<Color4<number>>, base: Base, count: number, out: Uint8Array | Uint8ClampedArray): void {
  const f = stream.frames(base);
  for (let i = 0, o = 0; i < count; i++, o += 4) {
    const c: unknown = f.at(i);
    if (!Array.isArray(c) || c.length !== 4) throw new TypeError(`${fn}: frame ${i} must be a Color4 [r, g, b, a], got ${show(c)}`);
    out[o] = toByte(fn, i, c[0]);
    out[o + 1] = toByte(fn, i, c[1]);
    out[o + 2] = toByte(fn, i, c[2]);
    out[o + 3] = toByte(fn, i, c[3]);
  }
}

/**
 * Writes the first `width` frames (default: all) of a `Color4` byte stream on `base` into `out` as
 * RGBA texels (4 bytes each); returns `out`. For a 2-D `w × h` texture, give a stream of `w·h`
 * frames in row-major order.
 * @example
 * const [red, yellow, green, blue]: Color4[] = [[255, 0, 0, 255], [255, 255, 0, 255], [0, 255, 0, 255], [0, 0, 255, 255]];
 * const data = fillTextureData(bezier(color4Interp(byteInterp), red, yellow, green, blue), baseWith(32), new Uint8Array(33 * 4));
 * Array.from(data.subarray(0, 8)); // [255, 0, 0, 255, 254, 23, 0, 255]
 */
export function fillTextureData<T extends Uint8Array | Uint8ClampedArray>(stream: Stream<Color4<number>>, base: Base, out: T, width?: number): T {
  const fn = 'fillTextureData';
  if (!(out instanceof Uint8Array) && !(out instanceof Uint8ClampedArray)) {
    throw new TypeError(`${fn}: out must be a Uint8Array or Uint8ClampedArray, got ${show(out)}`);
  }
  const count = texelCount(fn, stream, base, width);
  if (out.length < count * 4) throw new RangeError(`${fn}: out has ${out.length} bytes, ${count} texels need ${count * 4}`);
  writeTexels(fn, stream, base, count, out);
  return out;
}

/** Options of {@link fillDataTexture}. */
export interface DataTextureOptions {
  /** Number of texels (the stripe width); default the frame count. The first `width` frames are used. */
  readonly width?: number;
  /** A texture to refill in place (its data array is reused when the size matches). */
  readonly texture?: DataTexture;
}

/**
 * A `width × 1` RGBA `UnsignedByte` `DataTexture` from the first `width` frames of a `Color4` byte
 * stream (Texture.hs's stripe: 33 colours on `baseWith(32)`, `width: 32` takes the first 32, as
 * OpenGL does). A new texture is tagged sRGB (the bytes are display colours). Sets `needsUpdate`.
 * @example
 * const [red, yellow, green, blue]: Color4[] = [[255, 0, 0, 255], [255, 255, 0, 255], [0, 255, 0, 255], [0, 0, 255, 255]];
 * const stripe = fillDataTexture(bezier(color4Interp(byteInterp), red, yellow, green, blue), baseWith(32), { width: 32 });
 * stripe.image.width; // 32
 */
export function fillDataTexture(stream: Stream<Color4<number>>, base: Base, options: DataTextureOptions = {}): DataTexture {
  const fn = 'fillDataTexture';
  if (typeof options !== 'object' || options === null) throw new TypeError(`${fn}: options must be an object, got ${show(options)}`);
  const { texture } = options;
  if (texture !== undefined && (texture as { isDataTexture?: unknown }).isDataTexture !== true) {
    throw new TypeError(`${fn}: options.texture must be a THREE.DataTexture, got ${show(texture)}`);
  }
  const count = texelCount(fn, stream, base, options.width);
  if (texture) {
    const image = texture.image as { data: unknown; width: number; height: number };
    let data = image.data;
    if (!((data instanceof Uint8Array || data instanceof Uint8ClampedArray) && data.length === count * 4 && image.height === 1)) {
      data = new Uint8Array(count * 4);
      // A GPU texture keeps its size once uploaded: release it so the next upload allocates anew.
      texture.dispose();
    }
    writeTexels(fn, stream, base, count, data as Uint8Array);
    texture.image = { data: data as Uint8Array, width: count, height: 1 };
    texture.needsUpdate = true;
    return texture;
  }
  const data = new Uint8Array(count * 4);
  writeTexels(fn, stream, base, count, data);
  const tex = new DataTexture(data, count, 1, RGBAFormat, UnsignedByteType);
  tex.colorSpace = SRGBColorSpace;
  tex.needsUpdate = true;
  return tex;
}
