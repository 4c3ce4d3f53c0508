/**
 * Kernels of products (`tupleInterp`, `structInterp`, `arrayInterp`): a flat layout when every
 * field has one, and a bulk `linear` kernel (`prepareFill`) when every field has a flat layout or
 * a bulk kernel of its own (quaternion slerp, OKLab, byte colours).
 *
 * The layout of a product value is the concatenation of its fields' layouts, in field order
 * (tuple positions; `Object.keys` of a struct's dictionaries; array elements): field `k` takes
 * `width(k)` components starting at the sum of the widths before it. Nested products nest their
 * layouts the same way, so `{ pos: Vec3, scale: number }` is 4 components `[x, y, z, scale]`.
 *
 * Laws (property-tested in `tests/unit/core/product-fill.test.ts`):
 * - `read(write(v))` is `v` fieldwise, and `write` then `read` of every field at its offset
 *   is the field's own `write`/`read`;
 * - `prepareFill(a, b).fill(base, out, offset, stride)` writes, for base value `i`, the layout of
 *   `interp(base[i], a, b)` at `offset + i * stride` (exactly: each field's kernel writes what
 *   its `interp` gives, a flat field by the formula of `lerp`);
 * - the kernels allocate nothing per call (unless a field's `prepareFill` is a user's, which is
 *   given the base as a plain array).
 *
 * This module imports no dictionary (a product's dictionary imports it), so the imports point one
 * way.
 * @module
 */
import { kernelOf, markKernel, type BaseLike, type Kernel } from '../stream/kernel.js';
import type { Fill, NumericArray } from '../stream/stream.js';

/** The flat layout members a product reads from its fields (what `FlatLayout<A>` has). */
export interface FieldFlat {
  readonly size: number;
  readonly write: (value: never, out: { [k: number]: number }, offset: number) => void;
  readonly read: (src: ArrayLike<number>, offset: number) => unknown;
}

/** The members of a field's dictionary that the product kernels use. */
export interface FillField {
  readonly flat?: FieldFlat;
  readonly prepareFill?: (a: never, b: never) => { readonly width: number; readonly fill: Fill };
}

type Rec = Record<string | number, unknown>;

/**
 * The flat layout of a product whose fields are `dicts[k]` at `keys[k]`, when every field has
 * one (else `undefined`); `make()` builds an empty value (an array or an object).
 */
export function productFlat(keys: readonly (string | number)[], dicts: readonly FillField[], make: () => Rec): FieldFlat | undefined {
  if (!dicts.every((d) => d.flat !== undefined)) return undefined;
  const flats = dicts.map((d) => d.flat as FieldFlat);
  const n = keys.length;
  const offsets = new Array<number>(n);
  let size = 0;
  for (let k = 0; k < n; k++) {
    offsets[k] = size;
    size += (flats[k] as FieldFlat).size;
  }
  return {
    size,
    write: (value: never, out, offset) => {
      const v = value as Rec;
      for (let k = 0; k < n; k++) (flats[k] as FieldFlat).write(v[keys[k] as string | number] as never, out, offset + (offsets[k] as number));
    },
    read: (src, offset) => {
      const o = make();
      for (let k = 0; k < n; k++) o[keys[k] as string | number] = (flats[k] as FieldFlat).read(src, offset + (offsets[k] as number));
      return o;
    },
  };
}

/** One part of a composite kernel: a field's own kernel, or a block of consecutive flat components. */
interface Part {
  /** Offset of the part within a frame. */
  readonly at: number;
  readonly width: number;
  /** A bulk kernel of the field's own (quaternions, colours), or `null` for a flat block. */
  readonly kernel: Kernel | null;
  /** A user's fill (reads plain arrays only), or `null`. */
  readonly user: Fill | null;
  /** For a flat block: `[a0, b0, d0, a1, b1, d1, …]` with `d = b - a`. */
  readonly C: Float64Array | null;
}

/**
 * The bulk `linear` kernel of a product from `a` to `b` (see the module notes), when every field
 * (`fields[k]`, from `as[k]` to `bs[k]`) has a flat layout or a
 * `prepareFill` of its own; else `undefined`. Consecutive flat fields share one block.
 */
export function productLinearFill(fields: readonly FillField[], as: readonly unknown[], bs: readonly unknown[]): { readonly width: number; readonly fill: Fill } | undefined {
  const parts: Part[] = [];
  let width = 0;
  let block: number[] | null = null;
  let blockAt = 0;
  const close = (): void => {
    if (block !== null) {
      parts.push({ at: blockAt, width: block.length / 3, kernel: null, user: null, C: Float64Array.from(block) });
      block = null;
    }
  };
  for (let k = 0; k < fields.length; k++) {
    const d = fields[k] as FillField;
    const a = as[k], b = bs[k];
    if (d.flat) {
      const w = d.flat.size;
      const tmp = new Float64Array(2 * w);
      d.flat.write(a as never, tmp, 0);
      d.flat.write(b as never, tmp, w);
      if (block === null) {
        block = [];
        blockAt = width;
      }
      for (let c = 0; c < w; c++) {
        const x = tmp[c] as number, y = tmp[w + c] as number;
        block.push(x, y, y - x);
      }
      width += w;
    } else if (d.prepareFill) {
      close();
      const p = d.prepareFill(a as never, b as never);
      const kernel = kernelOf(p.fill) ?? null;
      parts.push({ at: width, width: p.width, kernel, user: kernel === null ? p.fill : null, C: null });
      width += p.width;
    } else return undefined;
  }
  close();
  const m = parts.length;
  const fill = markKernel((base: BaseLike, out: NumericArray, offset: number, stride: number): void => {
    for (let j = 0; j < m; j++) {
      const p = parts[j] as Part;
      if (p.C !== null) flatLinear(base, out, offset + p.at, stride, p.C, p.width);
      else if (p.kernel !== null) p.kernel(base, out, offset + p.at, stride);
      // A user's fill reads plain arrays (the one case that copies the base).
      else (p.user as Fill)(base instanceof Float64Array ? Array.from(base) : base, out, offset + p.at, stride);
    }
  });
  return { width, fill };
}

/** `lerp` per component of a flat block (`C` as in {@link Part}), frames `stride` apart. */
function flatLinear(base: BaseLike, out: NumericArray, offset: number, stride: number, C: Float64Array, w: number): void {
  const n = base.length;
  for (let i = 0, o = offset; i < n; i++, o += stride) {
    const t = base[i] as number;
    if (t < 0.5) {
      for (let k = 0, c = 0; k < w; k++, c += 3) out[o + k] = (C[c] as number) + (C[c + 2] as number) * t;
    } else {
      const s = 1 - t;
      for (let k = 0, c = 0; k < w; k++, c += 3) out[o + k] = (C[c + 1] as number) - (C[c + 2] as number) * s;
    }
  }
}
