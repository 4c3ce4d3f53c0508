/**
 * Reduced motion as a transform: `reduceMotion(x, policy)` is a stream that moves less than `x`
 * (or not at all) while keeping what a reader of the animation needs: its end state, and for the
 * frame policies its place in time. `onReducedMotion(x, reduced)` attaches a stream's own reduced
 * form for the times that honour `prefers-reduced-motion` (`frameTime` in `@kinema/webgl`), and
 * `reduceFrames` is the same transform on frames, for times.
 *
 * Policies (`x` has `L` frames on a base, `end` is its last frame, `at(i)` its frame `i`):
 * - `{ kind: 'none' }`: `x` unchanged.
 * - `{ kind: 'jump' }`: `L` frames, each `end` (the run keeps its length, nothing moves).
 * - `{ kind: 'hold', at: p }` (`p` in [0, 1]): `L` frames, each `at(round(p * (L - 1)))`.
 * - `{ kind: 'shorten', by: k }` (`k >= 1`): `L' = max(2, round((L - 1) / k) + 1)` frames when
 *   `L >= 2` (else `L`); frame `j` is `at(round(j * (L - 1) / (L' - 1)))`: the same path, `k`
 *   times faster, from the same first frame to the same last frame.
 * - `{ kind: 'amplitude', limit: a, space: V, around?: c }` (`a` in [0, 1]): frame `i` is
 *   `V.add(c, V.scale(a, V.sub(at(i), c)))`, `c` defaulting to `end`: every excursion from the
 *   end value scaled by `a`. With `interp: I` instead of a vector space, frame `i` is
 *   `I.interp(a, c, at(i))` (the same over a linear dictionary; along the geodesic for slerp).
 *
 * Laws (property-tested in `tests/unit/core/reduce-motion.test.ts`), on every base:
 * - jump gives the end value everywhere and keeps the length; jump = hold at 1;
 * - hold gives one value everywhere and keeps the length; hold at 0 gives the first frame;
 * - shorten keeps the first and the last frame, never lengthens, and `by: 1` is the identity;
 *   every frame of the result is a frame of `x` (no new values), in the same order;
 * - amplitude keeps the length and the end value, `limit: 0` is jump, `limit: 1` is the identity
 *   (exactly through `interp` when `interp(t, a, a) = a` and `interp(1, a, b) = b`, as for
 *   `numberInterp`; within floating-point error through a vector space), and
 *   `|frame - end| = limit * |at(i) - end|` (per component over a vector space);
 * - `reduceFrames(x.frames(b), p)` is `reduceMotion(x, p).frames(b)` for the frame policies;
 * - `onReducedMotion(x, r)` has the frames of `x`; `reducedMotionFrames` of them is `r` on the
 *   same base (`reduceMotion(x, r)` when `r` is a policy).
 *
 * Every frame stays random access (O(1) per frame); no policy touches a global. jump, hold and
 * shorten need a finite stream (an infinite one has no end to jump to: a `RangeError` at
 * construction), amplitude over an infinite stream needs `around`.
 * @module
 */
import { checkFinite, show } from '../errors.js';
import type { Interp } from '../interp/interp.js';
import type { VectorSpace } from '../interp/structure.js';
import { checkStream, makeStream, type Base, type Frames, type Stream } from './stream.js';

/** A reduced-motion policy that needs no dictionary: it only re-indexes frames (so it applies to action streams too). */
export type FramePolicy =
  | { readonly kind: 'none' }
  | { readonly kind: 'jump' }
  | { readonly kind: 'hold'; readonly at: number }
  | { readonly kind: 'shorten'; readonly by: number };

/**
 * Limits the motion of a stream to `limit` times its excursion around `around` (default: the end
 * value), scaling through a vector space (`space`) or an interpolation dictionary (`interp`).
 */
export type AmplitudePolicy<A> =
  | {
      readonly kind: 'amplitude';
      /** The fraction of every excursion kept, in [0, 1]. */
      readonly limit: number;
      /** Scales a value around the centre: `add(centre, scale(limit, sub(value, centre)))`. */
      readonly space: VectorSpace<A>;
      /** The centre of the motion; default the stream's last frame on each base. */
      readonly around?: A;
    }
  | {
      readonly kind: 'amplitude';
      /** The fraction of every excursion kept, in [0, 1]. */
      readonly limit: number;
      /** Scales a value around the centre: `interp(limit, centre, value)`. */
      readonly interp: Interp<A>;
      /** The centre of the motion; default the stream's last frame on each base. */
      readonly around?: A;
    };

/** A policy for {@link reduceMotion}. */
export type ReduceMotionPolicy<A> = FramePolicy | AmplitudePolicy<A>;

/** Checked form of a policy. */
type Checked<A> =
  | { readonly kind: 'none' }
  | { readonly kind: 'jump' }
  | { readonly kind: 'hold'; readonly at: number }
  | { readonly kind: 'shorten'; readonly by: number }
  | { readonly kind: 'amplitude'; readonly limit: number; readonly lerp: (t: number, a: A, b: A) => A; readonly around: { value: A } | null };

function checkPolicy<A>(fn: string, policy: unknown, allowAmplitude: boolean): Checked<A> {
  const kinds = allowAmplitude ? "'none', 'jump', 'hold', 'shorten' or 'amplitude'" : "'none', 'jump', 'hold' or 'shorten'";
  if (typeof policy !== 'object' || policy === null) throw new TypeError(`${fn}: policy must be an object with a kind (${kinds}), got ${show(policy)}`);
  const p = policy as { kind?: unknown; at?: unknown; by?: unknown; limit?: unknown; interp?: unknown; space?: unknown; around?: unknown };
  switch (p.kind) {
    case 'none':
    case 'jump':
      return { kind: p.kind };
    case 'hold':
      checkFinite(fn, 'policy.at', p.at);
      if (p.at < 0 || p.at > 1) throw new RangeError(`${fn}: policy.at must be in [0, 1], got ${show(p.at)}`);
      return { kind: 'hold', at: p.at };
    case 'shorten':
      checkFinite(fn, 'policy.by', p.by);
      if (p.by < 1) throw new RangeError(`${fn}: policy.by must be >= 1 (the factor the duration is divided by), got ${show(p.by)}`);
      return { kind: 'shorten', by: p.by };
    case 'amplitude': {
      if (!allowAmplitude) break;
      checkFinite(fn, 'policy.limit', p.limit);
      if (p.limit < 0 || p.limit > 1) throw new RangeError(`${fn}: policy.limit must be in [0, 1], got ${show(p.limit)}`);
      let lerp: (t: number, a: A, b: A) => A;
      if (p.space !== undefined) {
        const V = p.space as Partial<VectorSpace<A>> | null;
        if (typeof V !== 'object' || V === null || typeof V.add !== 'function' || typeof V.sub !== 'function' || typeof V.scale !== 'function') {
          throw new TypeError(`${fn}: policy.space must be a VectorSpace dictionary (with add, sub, scale), got ${show(p.space)}`);
        }
        const { add, sub, scale } = V as VectorSpace<A>;
        lerp = (t, c, v) => add(c, scale(t, sub(v, c)));
      } else {
        const I = p.interp as { interp?: unknown } | null | undefined;
        if (typeof I !== 'object' || I === null || typeof I.interp !== 'function') {
          throw new TypeError(`${fn}: policy.space (a VectorSpace) or policy.interp (an Interp dictionary) is needed, got ${show(p.interp)}`);
        }
        lerp = I.interp as (t: number, a: A, b: A) => A;
      }
      return { kind: 'amplitude', limit: p.limit, lerp, around: 'around' in p && p.around !== undefined ? { value: p.around as A } : null };
    }
    default:
      break;
  }
  throw new RangeError(`${fn}: policy.kind must be ${kinds}, got ${show(p.kind)}`);
}

/** Length of `shorten(by)` on `L` frames. */
function shortLength(L: number, by: number): number {
  return L < 2 ? L : Math.max(2, Math.round((L - 1) / by) + 1);
}

/** The frames of a re-indexing policy over `fx` (finite). */
class HeldFrames<A> implements Frames<A> {
  readonly length: number;
  private cached = false;
  private value: A | undefined;
  constructor(
    private readonly fx: Frames<A>,
    private readonly index: number,
  ) {
    this.length = fx.length;
  }
  at(_i: number): A {
    // Computed once, on first access: every frame is the same value.
    if (!this.cached) {
      this.value = this.fx.at(this.index);
      this.cached = true;
    }
    return this.value as A;
  }
}

class ShortFrames<A> implements Frames<A> {
  readonly length: number;
  private readonly ratio: number;
  constructor(
    private readonly fx: Frames<A>,
    by: number,
  ) {
    const L = fx.length;
    this.length = shortLength(L, by);
    this.ratio = this.length < 2 ? 1 : (L - 1) / (this.length - 1);
  }
  at(j: number): A {
    return this.fx.at(j === this.length - 1 ? this.fx.length - 1 : Math.round(j * this.ratio));
  }
}

class AmplitudeFrames<A> implements Frames<A> {
  readonly length: number;
  private centre: { value: A } | null;
  constructor(
    private readonly fn: string,
    private readonly fx: Frames<A>,
    private readonly limit: number,
    private readonly lerp: (t: number, a: A, b: A) => A,
    around: { value: A } | null,
  ) {
    this.length = fx.length;
    this.centre = around;
  }
  at(i: number): A {
    let c = this.centre;
    if (c === null) {
      if (this.length === 0 || this.length === Infinity) {
        throw new RangeError(`${this.fn}: amplitude needs the end value, and the stream has ${this.length} frames on this base; pass policy.around`);
      }
      c = this.centre = { value: this.fx.at(this.length - 1) };
    }
    return this.lerp(this.limit, c.value, this.fx.at(i));
  }
}

function applyChecked<A>(fn: string, fx: Frames<A>, p: Checked<A>): Frames<A> {
  if (p.kind === 'none') return fx;
  if (p.kind === 'amplitude') return new AmplitudeFrames(fn, fx, p.limit, p.lerp, p.around);
  const L = fx.length;
  if (L === Infinity) throw new RangeError(`${fn}: '${p.kind}' needs a finite stream, and this one is infinite on this base`);
  if (p.kind === 'shorten') return new ShortFrames(fx, p.by);
  if (L === 0) return fx;
  return new HeldFrames(fx, p.kind === 'jump' ? L - 1 : Math.round(p.at * (L - 1)));
}

/**
 * Reduces the motion of `x` by `policy` (see the module header for each policy and its laws):
 * `'jump'` to the end value, `'hold'` at a fraction of the way, `'shorten'` by a factor, or
 * limit the `'amplitude'` around the end value. The result is a new stream; `x` is unchanged.
 * The frame policies keep the stream's length (but `'shorten'`), so a run of the result takes as
 * long as a run of `x` and fires the same events.
 * @example
 * sample(reduceMotion(linear(numberInterp, 0, 10), { kind: 'jump' }), baseWith(2)); // [10, 10, 10]
 * sample(reduceMotion(linear(numberInterp, 0, 10), { kind: 'hold', at: 0.5 }), baseWith(2)); // [5, 5, 5]
 * sample(reduceMotion(linear(numberInterp, 0, 8), { kind: 'shorten', by: 4 }), baseWith(8)); // [0, 4, 8]
 * sample(reduceMotion(linear(numberInterp, 0, 10), { kind: 'amplitude', limit: 0.1, space: numberInterp }), baseWith(2)); // [9, 9.5, 10]
 */
export function reduceMotion<A>(x: Stream<A>, policy: ReduceMotionPolicy<A>): Stream<A> {
  const fn = 'reduceMotion';
  checkStream(fn, 'x', x);
  const p = checkPolicy<A>(fn, policy, true);
  if (p.kind === 'none') return x;
  if (x.infinite && p.kind !== 'amplitude') {
    throw new RangeError(`${fn}: '${p.kind}' needs a finite stream, and this one is infinite (constant, loop or built from one)`);
  }
  if (x.infinite && p.kind === 'amplitude' && p.around === null) {
    throw new RangeError(`${fn}: amplitude around the end value needs a finite stream; this one is infinite, so pass policy.around`);
  }
  return makeStream((base: Base) => applyChecked(fn, x.frames(base), p), { infinite: x.infinite });
}

/**
 * The frame policies of {@link reduceMotion} applied to frames (for a `Time`, which sees frames,
 * not streams): `reduceFrames(x.frames(b), p)` has the frames of `reduceMotion(x, p)` on `b`.
 * A `RangeError` for `'jump'`, `'hold'` or `'shorten'` on infinite frames.
 * @example
 * reduceFrames({ length: 3, at: (i) => i }, { kind: 'jump' }).at(0); // 2
 */
export function reduceFrames<A>(frames: Frames<A>, policy: FramePolicy): Frames<A> {
  const fn = 'reduceFrames';
  const f = frames as { length?: unknown; at?: unknown } | null;
  if (typeof f !== 'object' || f === null || typeof f.at !== 'function' || typeof f.length !== 'number') {
    throw new TypeError(`${fn}: frames must be Frames ({ length, at(i) }), got ${show(frames)}`);
  }
  return applyChecked(fn, frames, checkPolicy<A>(fn, policy, false));
}

/** Where frames of an {@link onReducedMotion} stream keep their reduced form. */
const REDUCED: unique symbol = Symbol.for('kinema.reducedMotion') as never;

interface Tagged<A> extends Frames<A> {
  readonly [REDUCED]: () => Frames<A>;
}

class OverrideFrames<A> implements Tagged<A> {
  readonly length: number;
  readonly [REDUCED]: () => Frames<A>;
  constructor(
    private readonly fx: Frames<A>,
    reduced: () => Frames<A>,
  ) {
    this.length = fx.length;
    this[REDUCED] = reduced;
  }
  at(i: number): A {
    return this.fx.at(i);
  }
}

/**
 * `x`, carrying its own reduced-motion form for the times that honour reduced motion: a policy
 * (as for {@link reduceMotion}) or another stream. A frame-loop time (`frameTime` in
 * `@kinema/webgl`) under `prefers-reduced-motion` plays `reduced` instead of applying its own
 * policy; every other use of the stream sees `x`. Put it outermost on the action stream given
 * to `withTime` (a `map` over it makes new frames, which do not carry the override).
 * @example
 * const wobble = linear(numberInterp, 0, 10);
 * const calm = onReducedMotion(wobble, { kind: 'amplitude', limit: 0.2, interp: numberInterp });
 * sample(calm, baseWith(2)); // [0, 5, 10]
 * reducedMotionFrames(calm.frames(baseWith(2)))?.at(0); // 8
 */
export function onReducedMotion<A>(x: Stream<A>, reduced: ReduceMotionPolicy<A> | Stream<A>): Stream<A> {
  const fn = 'onReducedMotion';
  checkStream(fn, 'x', x);
  let alt: Stream<A>;
  if (typeof reduced === 'object' && reduced !== null && typeof (reduced as { frames?: unknown }).frames === 'function') alt = reduced as Stream<A>;
  else {
    checkPolicy<A>(fn, reduced, true);
    alt = reduceMotion(x, reduced as ReduceMotionPolicy<A>);
  }
  const extras: { infinite: boolean; point?: (t: number) => A; fill?: NonNullable<Stream<A>['fill']>; width?: number } = { infinite: x.infinite };
  if (x.point) extras.point = x.point;
  if (x.fill) extras.fill = x.fill;
  if (x.width !== undefined) extras.width = x.width;
  return makeStream((base: Base) => {
    let cache: Frames<A> | null = null;
    return new OverrideFrames(x.frames(base), () => (cache ??= alt.frames(base)));
  }, extras);
}

/**
 * The reduced form that {@link onReducedMotion} attached to these frames (on the same base), or
 * `undefined` when the stream carries none. Times call it when reduced motion applies.
 * @example
 * reducedMotionFrames(linear(numberInterp, 0, 1).frames(baseWith(2))); // undefined
 */
export function reducedMotionFrames<A>(frames: Frames<A>): Frames<A> | undefined {
  const get = (frames as Partial<Tagged<A>> | null)?.[REDUCED];
  return typeof get === 'function' ? get() : undefined;
}
