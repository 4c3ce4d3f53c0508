/**
 * Seeded noise streams: smooth, deterministic, seekable pseudo-random motion keyed by the base
 * value (jitter, wobble, hand-held cameras, flicker), for numbers and vectors.
 *
 * One octave is 1-D gradient noise (Perlin's construction on the line): at every integer lattice
 * point i a gradient g_i in [−1, 1) drawn from a hash of (seed, channel, octave, i), and between
 * two lattice points, with s = x − i and the quintic fade φ(s) = 6s⁵ − 15s⁴ + 10s³,
 *
 *   n(x) = 2·((1 − φ(s))·g_i·s + φ(s)·g_{i+1}·(s − 1)),
 *
 * which is C2 (φ′ and φ″ vanish at the lattice points). Octave o (0-based) evaluates n at
 * x_o = t·frequency·lacunarity^o + δ_o (δ_o in [0, 1) a hashed offset, so no channel sits at 0 at
 * every lattice point), weighted by gain^o; the sum is divided by Σ gain^o.
 *
 * Hashing: the seed (any safe integer) starts a splitmix32 sequence (Weyl increment 0x9e3779b9,
 * Wellons's `lowbias32` finaliser) that gives one 32-bit key per (channel, octave); a lattice
 * point's gradient is the finaliser applied to the key mixed with the two 32-bit halves of i.
 * No dependency and no state: every value is a pure function of (options, t).
 *
 * Laws (property-tested in `tests/unit/core/noise.test.ts`):
 * - determinism: equal options give equal values, whatever order frames are sought in;
 * - range: every value lies in [−1, 1] (|n| ≤ 2·max over s of (s(1 − φ) + (1 − s)φ) = 1, at
 *   s = 1/2 with g_i = 1, g_{i+1} = −1; the weighted mean of octaves stays inside);
 * - Lipschitz continuity: |N(t) − N(t′)| ≤ {@link noiseLipschitz}(options)·|t − t′|, where one
 *   octave's slope is at most {@link NOISE_SLOPE} per lattice cell;
 * - frequency scaling: `noise({ ...o, frequency: f })` at t equals `noise({ ...o, frequency: 1 })`
 *   at f·t exactly;
 * - channel c of `noiseVec` is an independent noise (its own keys); channel 0 equals `noise`.
 * @module
 */
import { checkFinite, checkInteger, show } from '../errors.js';
import type { Vec2, Vec3, Vec4 } from '../interp/interp.js';
import { markKernel } from './kernel.js';
import { pointwise, type Stream } from './stream.js';

/** Options of {@link noise} and {@link noiseVec}. */
export interface NoiseOptions {
  /** Any safe integer (default 0). Different seeds give unrelated noise. */
  readonly seed?: number;
  /** Lattice cells per unit of base value, > 0 (default 1): the rate of the slowest octave. */
  readonly frequency?: number;
  /** Number of octaves summed, an integer in [1, 32] (default 1). */
  readonly octaves?: number;
  /** Frequency ratio between successive octaves, > 0 (default 2). */
  readonly lacunarity?: number;
  /** Amplitude ratio between successive octaves, > 0 (default 0.5). */
  readonly gain?: number;
}

/**
 * The largest slope of one octave, per lattice cell: the maximum over s in [0, 1] of
 * 2·(|1 − φ − sφ′| + |φ + (s − 1)φ′|) (the gradients at ±1), reached at s* = 1/2 ± √3/6, where
 * it is 2·(2φ(s*) − 1 + (2s* − 1)·φ′(s*)) ≈ 2.6943 (the derivative of that expression is
 * 120·s(1 − s)·(−6s² + 6s − 1), zero exactly there).
 */
export const NOISE_SLOPE: number = (() => {
  const s = 0.5 + Math.sqrt(3) / 6;
  const f = s * s * s * (s * (s * 6 - 15) + 10);
  const df = 30 * s * s * (1 - s) * (1 - s);
  return 2 * (2 * f - 1 + (2 * s - 1) * df);
})();

/** Wellons's lowbias32 finaliser: a bijection on 32-bit integers with strong avalanche. */
function mix32(x: number): number {
  x ^= x >>> 16;
  x = Math.imul(x, 0x7feb352d);
  x ^= x >>> 15;
  x = Math.imul(x, 0x846ca68b);
  x ^= x >>> 16;
  return x >>> 0;
}

const TWO32 = 4294967296;

interface Resolved {
  readonly seed: number;
  readonly frequency: number;
  readonly octaves: number;
  readonly lacunarity: number;
  readonly gain: number;
}

function resolve(fn: string, options: unknown): Resolved {
  if (typeof options !== 'object' || options === null) throw new TypeError(`${fn}: options must be an object, got ${show(options)}`);
  const o = options as NoiseOptions;
  const seed = o.seed ?? 0;
  if (typeof seed !== 'number' || !Number.isSafeInteger(seed)) throw new RangeError(`${fn}: seed must be a safe integer, got ${show(seed)}`);
  const frequency = o.frequency ?? 1;
  checkFinite(fn, 'frequency', frequency);
  if (!(frequency > 0)) throw new RangeError(`${fn}: frequency must be > 0, got ${show(frequency)}`);
  const octaves = o.octaves ?? 1;
  checkInteger(fn, 'octaves', octaves, 1);
  if (octaves > 32) throw new RangeError(`${fn}: octaves must be at most 32, got ${show(octaves)}`);
  const lacunarity = o.lacunarity ?? 2;
  checkFinite(fn, 'lacunarity', lacunarity);
  if (!(lacunarity > 0)) throw new RangeError(`${fn}: lacunarity must be > 0, got ${show(lacunarity)}`);
  const gain = o.gain ?? 0.5;
  checkFinite(fn, 'gain', gain);
  if (!(gain > 0)) throw new RangeError(`${fn}: gain must be > 0, got ${show(gain)}`);
  return { seed, frequency, octaves, lacunarity, gain };
}

/** Per-octave tables of one channel: keys, offsets, frequency multipliers and weights. */
interface Channel {
  readonly keys: Uint32Array;
  readonly offsets: Float64Array;
  readonly rates: Float64Array;
  readonly weights: Float64Array;
}

/** Keys for `channels × octaves` from the seed's splitmix32 sequence. */
function channels(r: Resolved, count: number): Channel[] {
  let state = mix32((r.seed | 0) ^ 0x5bd1e995);
  state = mix32((state + (Math.floor(r.seed / TWO32) | 0)) >>> 0);
  const next = (): number => {
    state = (state + 0x9e3779b9) >>> 0;
    return mix32(state);
  };
  let sum = 0;
  for (let o = 0, w = 1; o < r.octaves; o++, w *= r.gain) sum += w;
  const out: Channel[] = [];
  for (let c = 0; c < count; c++) {
    const keys = new Uint32Array(r.octaves);
    const offsets = new Float64Array(r.octaves);
    const rates = new Float64Array(r.octaves);
    const weights = new Float64Array(r.octaves);
    for (let o = 0, rate = 1, w = 1; o < r.octaves; o++, rate *= r.lacunarity, w *= r.gain) {
      keys[o] = next();
      offsets[o] = next() / TWO32;
      rates[o] = rate;
      weights[o] = w / sum;
    }
    out.push({ keys, offsets, rates, weights });
  }
  return out;
}

/** The gradient at lattice point `i` (an integer-valued double) for `key`, in [−1, 1). */
function gradient(key: number, i: number): number {
  const lo = i | 0;
  const hi = Math.floor(i / TWO32) | 0;
  const h = mix32((mix32((key ^ lo) >>> 0) + hi) >>> 0);
  return h / 2147483648 - 1;
}

/** One octave of gradient noise at `x`. */
function octave(key: number, x: number): number {
  const i = Math.floor(x);
  const s = x - i;
  const f = s * s * s * (s * (s * 6 - 15) + 10);
  return 2 * ((1 - f) * gradient(key, i) * s + f * gradient(key, i + 1) * (s - 1));
}

/** The fractal sum of one channel at base value `t`, frequency already applied: `x = t·frequency`. */
function fractal(ch: Channel, x: number): number {
  const { keys, offsets, rates, weights } = ch;
  let v = 0;
  for (let o = 0; o < keys.length; o++) v += (weights[o] as number) * octave(keys[o] as number, x * (rates[o] as number) + (offsets[o] as number));
  return v;
}

/**
 * A smooth, seeded noise stream of numbers in [−1, 1], keyed by the base value (pointwise, so
 * any frame is computed on its own; `sampleInto` takes an allocation-free kernel). See the module
 * comment for the construction and its laws.
 * @example
 * const n = noise({ seed: 7, frequency: 4, octaves: 3 });
 * n.point!(0.3) === n.point!(0.3); // true
 * Math.abs(n.point!(0.3)) <= 1; // true
 * noise({ seed: 7, frequency: 4 }).point!(0.3) === noise({ seed: 7 }).point!(4 * 0.3); // true
 */
export function noise(options: NoiseOptions = {}): Stream<number> {
  const r = resolve('noise', options);
  const [ch] = channels(r, 1) as [Channel];
  const freq = r.frequency;
  const f = (t: number): number => fractal(ch, t * freq);
  const fill = markKernel((base, out, offset, stride) => {
    for (let i = 0, o = offset; i < base.length; i++, o += stride) out[o] = fractal(ch, (base[i] as number) * freq);
  });
  return pointwise(f, { fill, width: 1 });
}

/**
 * A seeded noise stream of `size`-component vectors, one independent noise per component (each
 * channel has its own keys, so components are decorrelated); component 0 equals {@link noise}
 * with the same options. Values in [−1, 1] per component.
 * @example
 * const jitter = noiseVec(3, { seed: 1, frequency: 2 });
 * jitter.point!(0.25).length; // 3
 * jitter.point!(0.25)[0] === noise({ seed: 1, frequency: 2 }).point!(0.25); // true
 */
export function noiseVec(size: 2, options?: NoiseOptions): Stream<Vec2>;
export function noiseVec(size: 3, options?: NoiseOptions): Stream<Vec3>;
export function noiseVec(size: 4, options?: NoiseOptions): Stream<Vec4>;
export function noiseVec(size: number, options?: NoiseOptions): Stream<readonly number[]>;
export function noiseVec(size: number, options: NoiseOptions = {}): Stream<readonly number[]> {
  checkInteger('noiseVec', 'size', size, 1);
  const r = resolve('noiseVec', options);
  const chs = channels(r, size);
  const freq = r.frequency;
  const f = (t: number): readonly number[] => {
    const x = t * freq;
    const out = new Array<number>(size);
    for (let c = 0; c < size; c++) out[c] = fractal(chs[c] as Channel, x);
    return out;
  };
  const fill = markKernel((base, out, offset, stride) => {
    for (let i = 0, o = offset; i < base.length; i++, o += stride) {
      const x = (base[i] as number) * freq;
      for (let c = 0; c < size; c++) out[o + c] = fractal(chs[c] as Channel, x);
    }
  });
  return pointwise(f, { fill, width: size });
}

/**
 * A Lipschitz constant of a noise stream in its base value:
 * NOISE_SLOPE · frequency · Σ (gain·lacunarity)^o / Σ gain^o.
 * @example
 * noiseLipschitz({ frequency: 3 }); // ≈ 8.0829
 */
export function noiseLipschitz(options: NoiseOptions = {}): number {
  const r = resolve('noiseLipschitz', options);
  let num = 0, den = 0;
  for (let o = 0, w = 1, rate = 1; o < r.octaves; o++, w *= r.gain, rate *= r.lacunarity) {
    num += w * rate;
    den += w;
  }
  return (NOISE_SLOPE * r.frequency * num) / den;
}
