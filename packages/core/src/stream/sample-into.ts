/**
 * Bulk sampling of numeric streams into caller-owned typed arrays.
 *
 * Law: `sampleInto(x, b, out, stride)` writes the same numbers as `sample(x, b)` flattened
 * (component `k` of frame `i` at `offset + i * stride + k`). Streams built by `linear`, `bezier`,
 * `catmullRom`, `bSpline` and `slidingWindow` over a flat dictionary, and `linear` over a
 * dictionary with a bulk kernel (`quatSlerp`, `quatSlerpShortest`, `color4Interp(byteInterp)`),
 * take an allocation-free kernel: `linear` and the quaternion and byte kernels write exactly what
 * `sample` gives; the cubic curves agree within about 1e-15 relative to the size of their control
 * points (power basis instead of de Casteljau, see `stream/fill.ts`). Any other stream of numbers
 * or numeric tuples takes the generic path (`frames(x, b).at(i)`, copied).
 * @module
 */
import { MAX_BASE_VALUE, checkInteger, checkSize, show } from '../errors.js';
import { typedBaseValues, type TypedBase } from '../fast/typed-base.js';
import { provideLinearLoops } from './fill.js';
import { kernelOf } from './kernel.js';
import { checkFrames, checkStream, type Base, type NumericArray, type Stream } from './stream.js';

/** Streams whose frames are numbers or fixed-size numeric tuples. */
export type NumericStream = Stream<number> | Stream<ArrayLike<number>>;

/** Index of the first value of a `Float64Array` base outside `±MAX_BASE_VALUE` (or NaN), or -1: one monomorphic pass. */
function firstBadF64(base: Float64Array): number {
  const n = base.length;
  for (let i = 0; i < n; i++) {
    const v = base[i] as number;
    if (!(v <= MAX_BASE_VALUE && v >= -MAX_BASE_VALUE)) return i;
  }
  return -1;
}

/** Index of the first value of an array base that is not a finite number within `±MAX_BASE_VALUE`, or -1. */
function firstBadArray(base: Base): number {
  const n = base.length;
  for (let i = 0; i < n; i++) {
    const v = base[i];
    if (typeof v !== 'number' || !(v <= MAX_BASE_VALUE && v >= -MAX_BASE_VALUE)) return i;
  }
  return -1;
}

/**
 * Array bases validated by an earlier call, with their length then. An array is checked in full
 * the first time `sampleInto` sees it and again whenever its length has changed; see
 * {@link sampleInto} for what a value changed in place afterwards does.
 */
const validated = new WeakMap<Base, number>();

/** An array or a typed array of numbers (not a `DataView`, not a BigInt array): what `sampleInto` writes into. */
function isNumericArray(out: unknown): out is NumericArray {
  if (Array.isArray(out)) return true;
  return ArrayBuffer.isView(out) && !(out instanceof DataView) && !(out instanceof BigInt64Array) && !(out instanceof BigUint64Array);
}

/**
 * Writes every frame of a numeric stream on `base` into `out`: frame `i`, component `k` at
 * `offset + i * stride + k`. `stride` defaults to the number of components. Returns `out`.
 *
 * A stream over a product dictionary with a kernel (`linear` over a `structInterp`, `tupleInterp`
 * or `arrayInterp` of flat or kernel fields; any generator over a product of flat fields) writes
 * its fields' components concatenated in field order (`{ pos: Vec3, scale: number }` as
 * `[x, y, z, scale]`); on the generic path a frame must be a number or an array of numbers.
 *
 * `base` may be an array of numbers, a `Float64Array` of them, or a {@link TypedBase} (validated
 * once, so it is not checked again). Sampling through a kernel allocates nothing. A base value
 * that is not a finite number within `±MAX_BASE_VALUE` throws a `RangeError` naming its index,
 * before anything is written. When bases are checked: a `Float64Array` on every call (one cheap
 * pass); for a stream with a kernel, a plain array the first time `sampleInto` sees that array
 * object, and again whenever its length differs from then, so sampling the same array every frame
 * costs no re-validation (the generic path checks it on every call). A
 * value written into an already checked array in place is trusted: if it is not a finite number
 * the frames it feeds come out non-finite (NaN, or a clamped end segment for ±Infinity), never an
 * exception from inside a kernel and never a write outside `out`'s checked range. To change a base
 * in place between calls, use a `Float64Array` (checked every call) or a fresh array; so do a base or a stream of more than `MAX_SIZE` values or frames,
 * an `out` that is not an array or typed array of numbers (`TypeError`), and, on the generic
 * path, a frame that is neither a number nor an array of numbers (`TypeError`).
 * @example
 * sampleInto(linear(vec3Interp, [0, 0, 0], [1, 2, 3]), baseWith(2), new Float32Array(9)); // [0,0,0, .5,1,1.5, 1,2,3]
 */
export function sampleInto<T extends NumericArray>(x: NumericStream | Stream<object>, base: Base | Float64Array | TypedBase, out: T, stride?: number, offset = 0): T {
  checkStream('sampleInto', 'x', x);
  const trusted = typedBaseValues(base);
  const raw = trusted ?? base;
  if (!(raw instanceof Float64Array) && !Array.isArray(raw)) {
    throw new TypeError(`sampleInto: the base must be an array of numbers, a Float64Array or a typedBase, got ${show(base)}`);
  }
  if (!isNumericArray(out)) throw new TypeError(`sampleInto: out must be an array or a typed array of numbers, got ${show(out)}`);
  checkInteger('sampleInto', 'offset', offset, 0);
  if (!trusted) {
    checkSize('sampleInto', 'the number of base values', raw.length);
    if (raw instanceof Float64Array) {
      const bad = firstBadF64(raw);
      if (bad >= 0) throw new RangeError(`sampleInto: base value ${bad} must be a finite number within ±2^53, got ${show(raw[bad])}`);
    } else if (!(x.fill && x.width !== undefined) || validated.get(raw) !== raw.length) {
      const bad = firstBadArray(raw);
      if (bad >= 0) throw new RangeError(`sampleInto: base value ${bad} must be a finite number within ±2^53, got ${show(raw[bad])}`);
      validated.set(raw, raw.length);
    }
  }
  const s = x as Stream<number | ArrayLike<number>>;
  const n = raw.length;
  if (s.fill && s.width !== undefined) {
    const st = stride ?? s.width;
    checkInteger('sampleInto', 'stride', st, s.width);
    need(out, n, st, s.width, offset);
    // The bulk driver brings `linear`'s per-width loops (see `provideLinearLoops` in `fill.ts`).
    provideLinearLoops();
    const kernel = kernelOf(s.fill);
    if (kernel) kernel(raw, out, offset, st);
    else s.fill(raw instanceof Float64Array ? Array.from(raw) : raw, out, offset, st);
    return out;
  }
  const b = raw instanceof Float64Array ? Array.from(raw) : raw;
  const f = s.frames(b);
  checkFrames('sampleInto', f);
  if (f.length === Infinity) throw new RangeError('sampleInto: the stream is infinite on this base');
  const m = f.length;
  checkSize('sampleInto', 'the number of frames', m);
  if (m === 0) return out;
  const first = numericFrame(f.at(0), 0);
  const width = typeof first === 'number' ? 1 : first.length;
  const st = stride ?? width;
  checkInteger('sampleInto', 'stride', st, width);
  need(out, m, st, width, offset);
  for (let i = 0, o = offset; i < m; i++, o += st) {
    const v = i === 0 ? first : numericFrame(f.at(i), i);
    if (typeof v === 'number') out[o] = v;
    else {
      if (v.length !== width) throw new RangeError(`sampleInto: frame ${i} has ${v.length} components, frame 0 has ${width}`);
      for (let k = 0; k < width; k++) out[o + k] = v[k] as number;
    }
  }
  return out;
}

/** `v` when it is a number or an array-like of numbers, else a `TypeError` naming frame `i`. */
function numericFrame(v: unknown, i: number): number | ArrayLike<number> {
  if (typeof v === 'number') return v;
  if (typeof v === 'object' && v !== null && typeof (v as { length?: unknown }).length === 'number') {
    const a = v as ArrayLike<unknown>;
    for (let k = 0; k < a.length; k++) {
      if (typeof a[k] !== 'number') throw new TypeError(`sampleInto: frame ${i} must be a number or an array of numbers, got ${show(v)}`);
    }
    return a as ArrayLike<number>;
  }
  throw new TypeError(`sampleInto: frame ${i} must be a number or an array of numbers, got ${show(v)}`);
}

function need(out: NumericArray, frames: number, stride: number, width: number, offset: number): void {
  const required = frames === 0 ? 0 : offset + (frames - 1) * stride + width;
  if (out.length < required) {
    throw new RangeError(`sampleInto: out has ${out.length} slots, ${frames} frames need ${required} (${show({ stride, width, offset })})`);
  }
}
