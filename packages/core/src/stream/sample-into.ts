/**
 * Bulk sampling of numeric streams into caller-owned typed arrays.
 *
 * Law: `sampleInto(x, b, out, stride)` writes the same numbers as `sample(x, b)` flattened
 * (component `k` of frame `i` at `offset + i * stride + k`). Streams built by `linear`, `bezier`,
 * `catmullRom`, `bSpline` and `slidingWindow` over a flat dictionary take an allocation-free
 * kernel; any other stream of numbers or numeric tuples takes the generic path.
 * @module
 */
import { checkInteger, show } from '../errors.js';
import { checkBase, checkStream, type Base, type NumericArray, type Stream } from './stream.js';

/** Streams whose frames are numbers or fixed-size numeric tuples. */
export type NumericStream = Stream<number> | Stream<ArrayLike<number>>;

/**
 * Writes every frame of a numeric stream on `base` into `out`: frame `i`, component `k` at
 * `offset + i * stride + k`. `stride` defaults to the number of components. Returns `out`.
 * @example
 * sampleInto(linear(vec3Interp, [0, 0, 0], [1, 2, 3]), baseWith(2), new Float32Array(9)); // [0,0,0, .5,1,1.5, 1,2,3]
 */
export function sampleInto<T extends NumericArray>(x: NumericStream, base: Base, out: T, stride?: number, offset = 0): T {
  checkStream('sampleInto', 'x', x);
  checkBase('sampleInto', base);
  checkInteger('sampleInto', 'offset', offset, 0);
  const s = x as Stream<number | ArrayLike<number>>;
  const n = base.length;
  if (s.fill && s.width !== undefined) {
    const st = stride ?? s.width;
    checkInteger('sampleInto', 'stride', st, s.width);
    need(out, n, st, s.width, offset);
    s.fill(base, out, offset, st);
    return out;
  }
  const f = s.frames(base);
  if (f.length === Infinity) throw new RangeError('sampleInto: the stream is infinite on this base');
  const m = f.length;
  if (m === 0) return out;
  const first = f.at(0);
  const width = typeof first === 'number' ? 1 : first.length;
  const st = stride ?? width;
  checkInteger('sampleInto', 'stride', st, width);
  need(out, m, st, width, offset);
  for (let i = 0, o = offset; i < m; i++, o += st) {
    const v = i === 0 ? first : f.at(i);
    if (typeof v === 'number') out[o] = v;
    else {
      if (v.length !== width) throw new RangeError(`sampleInto: frame ${i} has ${v.length} components, frame 0 has ${width}`);
      for (let k = 0; k < width; k++) out[o + k] = v[k] as number;
    }
  }
  return out;
}

function need(out: NumericArray, frames: number, stride: number, width: number, offset: number): void {
  const required = frames === 0 ? 0 : offset + (frames - 1) * stride + width;
  if (out.length < required) {
    throw new RangeError(`sampleInto: out has ${out.length} slots, ${frames} frames need ${required} (${show({ stride, width, offset })})`);
  }
}
