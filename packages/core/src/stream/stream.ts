/**
 * Streams: the paper's `InterpStream a = Base -> [a]`, made lazy and random-access.
 *
 * A {@link Stream} applied to a {@link Base} gives {@link Frames}: `length` (possibly `Infinity`)
 * and `at(i)`, which computes frame `i` without computing frames `0..i-1` and without
 * materialising the list.
 *
 * Laws (tested with fast-check in `tests/unit/laws`):
 * - `frames(x, b).at(i)` equals `sample(x, b)[i]` for every finite `x`, base `b` and `0 <= i < length`.
 * - `take(x, b, n)` is the first `min(n, length)` frames.
 * - A pointwise stream (one with `point`) has exactly one frame per base value:
 *   `frames(x, b).at(i) = x.point(b[i])`.
 * - {@link InfiniteStream} (`constant`, `loop`, `loopDropped`) is infinite on every base;
 *   `sample` takes a {@link FiniteStream}, so passing one is a compile-time error, and a
 *   `Stream` that is infinite at run time gives a `RangeError`.
 * - Applying a combinator expression costs time linear in its DAG, each shared sub-stream
 *   applied once per sub-base, and works at any nesting depth (see `stream/node.ts`).
 * @module
 */
import { MAX_BASE_VALUE, checkFunction, checkInteger, checkOptions, checkSize, show } from '../errors.js';

/** The parameter values a stream is sampled on (the paper's `type Base = [Double]`). */
export type Base = readonly number[];

/** The frames of a stream on one base: random access, `length` may be `Infinity`. */
export interface Frames<A> {
  /** Number of frames; `Infinity` for an infinite stream. */
  readonly length: number;
  /** Frame `i` (0-based), computed on demand. */
  at(i: number): A;
}

/**
 * A lazy, random-access stream of values of type `A` (the paper's `InterpStream a`).
 *
 * Build streams with the generators (`constant`, `linear`, `bezier`, …) and combinators
 * (`zip`, `map`, `seq`, …); apply them with `frames`, `sample`, `take` or `run`.
 */
export interface Stream<A> {
  /** Applies the stream to a base (no validation: use {@link frames} from user code). */
  readonly frames: (base: Base) => Frames<A>;
  /** `true` when the stream is infinite on every base (`constant`, `loop`, …). */
  readonly infinite: boolean;
  /**
   * Present when the stream is pointwise: frame `i` on base `b` is `point(b[i])`, one frame per
   * base value. Fast paths and plots use it.
   */
  readonly point?: (t: number) => A;
  /**
   * Present on numeric streams with a flat layout: writes `width` numbers per base value into
   * `out`, starting at `offset`, frames `stride` apart. Used by {@link sampleInto}.
   */
  readonly fill?: Fill;
  /** Number of numeric components per frame for {@link Stream.fill} (1 for scalars). */
  readonly width?: number;
}

declare const infiniteMark: unique symbol;

/**
 * A stream the compiler knows is infinite on every base: what `constant`, `loop` and
 * `loopDropped` return, and what `map`, `zip`, `ease`, `withBase` and `par` keep when their
 * inputs are all infinite. Passing one where a finite stream is needed (`sample`, `reverse`,
 * `rock`, `repeat`, `repeatDropped`, `loopDropped`, the first argument of `seq`) is a compile-time
 * error. A plain `Stream<A>` may be finite or infinite; run-time checks cover it.
 * @example
 * const forever: InfiniteStream<number> = loop(linear(numberInterp, 0, 1));
 * forever.infinite; // true
 */
export interface InfiniteStream<A> extends Stream<A> {
  readonly infinite: true;
  /** A mark in the types only (no run-time property) that tells infinite streams apart. */
  readonly [infiniteMark]: true;
}

/**
 * What a parameter that needs a finite stream accepts: any `Stream<A>` except one the compiler
 * knows is infinite ({@link InfiniteStream}). A `Stream<A>` that is infinite at run time is
 * refused there, with a `RangeError` or `TypeError` naming the function.
 */
export type FiniteStream<A> = Stream<A> & { readonly [infiniteMark]?: never };

/** Types a stream known to be infinite as one (for the library's own generators and combinators). */
export function asInfinite<A>(x: Stream<A>): InfiniteStream<A> {
  return x as InfiniteStream<A>;
}

/** A bulk kernel writing a numeric stream sampled on `base` into a typed array. */
export type Fill = (base: Base, out: NumericArray, offset: number, stride: number) => void;

/** Typed (or plain) arrays that {@link sampleInto} can write into. */
export type NumericArray =
  | Float64Array
  | Float32Array
  | Int8Array
  | Int16Array
  | Int32Array
  | Uint8Array
  | Uint8ClampedArray
  | Uint16Array
  | Uint32Array
  | number[];

/** The element type of a stream. */
export type StreamValue<S> = S extends Stream<infer A> ? A : never;

/** Optional parts of a stream beyond `frames`. */
export interface StreamExtras<A> {
  readonly infinite?: boolean;
  readonly point?: (t: number) => A;
  readonly fill?: Fill;
  readonly width?: number;
}

/**
 * Makes a stream from its frames function (for user-defined generators and combinators).
 * @example
 * const squares = makeStream((b) => ({ length: b.length, at: (i) => b[i] * b[i] }));
 * sample(squares, baseWith(2)); // [0, 0.25, 1]
 */
export function makeStream<A>(framesOf: (base: Base) => Frames<A>, extras: StreamExtras<A> = {}): Stream<A> {
  checkFunction('makeStream', 'framesOf', framesOf);
  checkOptions('makeStream', extras);
  return streamOf(framesOf, extras);
}

/** {@link makeStream} without its checks (for callers whose arguments pass them by construction). */
function streamOf<A>(framesOf: (base: Base) => Frames<A>, extras: StreamExtras<A>): Stream<A> {
  const s: {
    frames: (base: Base) => Frames<A>;
    infinite: boolean;
    point?: (t: number) => A;
    fill?: Fill;
    width?: number;
  } = { frames: framesOf, infinite: extras.infinite ?? false };
  if (extras.point) s.point = extras.point;
  if (extras.fill) s.fill = extras.fill;
  if (extras.width !== undefined) s.width = extras.width;
  return s;
}

/**
 * Makes a pointwise stream: one frame per base value, frame `i` is `f(base[i])`.
 * Every generator except `constant` is pointwise.
 * @example
 * sample(pointwise((t) => 2 * t), baseWith(2)); // [0, 1, 2]
 */
export function pointwise<A>(f: (t: number) => A, extras: Omit<StreamExtras<A>, 'point' | 'infinite'> = {}): Stream<A> {
  checkFunction('pointwise', 'f', f);
  checkOptions('pointwise', extras);
  const s = streamOf((base) => new PointFrames(f, base), { ...extras, point: f });
  plainPointwise.add(s);
  return s;
}

/** Streams made by {@link pointwise}: their frames are exactly `point` at each base value. */
const plainPointwise = new WeakSet<object>();

/**
 * `true` for a stream made by {@link pointwise} (every generator): its frames on any base are
 * `point` at each value, so a combinator may read `point` instead of applying it.
 */
export function isPlainPointwise(x: Stream<unknown>): boolean {
  return plainPointwise.has(x);
}

/** The frames of a pointwise stream: one object, no closure, per application. */
class PointFrames<A> implements Frames<A> {
  readonly length: number;
  constructor(
    private readonly f: (t: number) => A,
    private readonly base: Base,
  ) {
    this.length = base.length;
  }
  at(i: number): A {
    return this.f(this.base[i] as number);
  }
}

/**
 * Throws a `TypeError` naming `fn` when a base is not an array, a `RangeError` when it has more
 * than `MAX_SIZE` values or a value that is not a finite number within `±MAX_BASE_VALUE`.
 */
export function checkBase(fn: string, base: unknown): asserts base is Base {
  if (!Array.isArray(base)) throw new TypeError(`${fn}: the base must be an array of numbers, got ${show(base)}`);
  checkSize(fn, 'the number of base values', base.length);
  for (let i = 0; i < base.length; i++) {
    const v: unknown = base[i];
    if (typeof v !== 'number' || !(Math.abs(v) <= MAX_BASE_VALUE)) {
      throw new RangeError(`${fn}: base value ${i} must be a finite number within ±2^53, got ${show(v)}`);
    }
  }
}

/**
 * Throws a `TypeError` naming `fn` unless `f` is a `Frames` object: an `at` function and a
 * `length` that is a non-negative integer or `Infinity` (what a user's `makeStream` must return).
 */
export function checkFrames(fn: string, f: unknown): asserts f is Frames<unknown> {
  const ok =
    typeof f === 'object' &&
    f !== null &&
    typeof (f as { at?: unknown }).at === 'function' &&
    typeof (f as { length?: unknown }).length === 'number' &&
    ((f as { length: number }).length === Infinity || (Number.isInteger((f as { length: number }).length) && (f as { length: number }).length >= 0));
  if (!ok) throw new TypeError(`${fn}: the stream's frames must be { length, at(i) } with an integer length >= 0 or Infinity, got ${show(f)}`);
}

/** Throws a `TypeError` naming `fn` unless `x` is a stream. */
export function checkStream(fn: string, name: string, x: unknown): asserts x is Stream<unknown> {
  if (typeof x !== 'object' || x === null || typeof (x as { frames?: unknown }).frames !== 'function') {
    throw new TypeError(`${fn}: ${name} must be a stream, got ${show(x)}`);
  }
}

/** Frames whose `at` checks its index (what {@link frames} returns). */
class CheckedFrames<A> implements Frames<A> {
  readonly length: number;
  constructor(
    private readonly fn: string,
    private readonly inner: Frames<A>,
  ) {
    this.length = inner.length;
  }
  at(i: number): A {
    if (!Number.isInteger(i) || i < 0 || i >= this.length) {
      throw new RangeError(`${this.fn}: frame index must be an integer in [0, ${this.length}), got ${show(i)}`);
    }
    return this.inner.at(i);
  }
}

/**
 * Applies `x` to `base`, giving random-access frames. `at(i)` throws a `RangeError` for an index
 * outside `[0, length)`.
 * @example
 * frames(linear(numberInterp, 0, 4), baseWith(4)).at(3); // 3
 */
export function frames<A>(x: Stream<A>, base: Base): Frames<A> {
  checkStream('frames', 'x', x);
  checkBase('frames', base);
  const f = x.frames(base);
  checkFrames('frames', f);
  return new CheckedFrames('frames', f);
}

/**
 * All frames of `x` on `base`, as an array. A `RangeError` if the stream is infinite on it, or
 * has more than `MAX_SIZE` frames on it.
 * @example
 * sample(linear(numberInterp, 0, 5), baseWith(10)); // [0, 0.5, 1, 1.5, 2, 2.5, 3, 3.5, 4, 4.5, 5]
 */
export function sample<A>(x: FiniteStream<A>, base: Base): A[] {
  checkStream('sample', 'x', x);
  checkBase('sample', base);
  const f = x.frames(base);
  checkFrames('sample', f);
  if (f.length === Infinity) {
    throw new RangeError('sample: the stream is infinite on this base; use take(x, base, n) or frames(x, base).at(i)');
  }
  checkSize('sample', 'the number of frames', f.length);
  const out = new Array<A>(f.length);
  for (let i = 0; i < f.length; i++) out[i] = f.at(i);
  return out;
}

/**
 * The first `n` frames of `x` on `base` (fewer if the stream is shorter). Works on infinite
 * streams. A `RangeError` when that is more than `MAX_SIZE` frames.
 * @example
 * take(loop(linear(numberInterp, 0, 4)), baseWith(4), 7); // [0, 1, 2, 3, 4, 0, 1]
 */
export function take<A>(x: Stream<A>, base: Base, n: number): A[] {
  checkStream('take', 'x', x);
  checkBase('take', base);
  checkInteger('take', 'n', n, 0);
  const f = x.frames(base);
  checkFrames('take', f);
  const m = Math.min(n, f.length);
  checkSize('take', 'the number of frames', m);
  const out = new Array<A>(m);
  for (let i = 0; i < m; i++) out[i] = f.at(i);
  return out;
}
