/**
 * Stream combinators (paper §2.2.1), all lazy and random-access.
 *
 * | paper | here |
 * | --- | --- |
 * | `x +++ y` (pairing) | `zip(x, y)` |
 * | `x >>> f` | `map(x, f)` |
 * | `n *** x` | `repeat(x, n)` |
 * | `n **** x` | `repeatDropped(x, n)` |
 * | `inf x`, `infD x` | `loop(x)`, `loopDropped(x)` |
 * | `x >>>> y` (riffle split) | `seq(x, y)` |
 * | `(>><<) x` | `rock(x)` |
 * | `rev x` | `reverse(x)` |
 * | `x . baseFn` | `withBase(x, baseFn)` |
 * | `s1 +=+ s2` | `par(s1, s2)` |
 *
 * Laws (property-tested): `reverse(reverse(x)) = x` on finite streams; `map(map(x, f), g) =
 * map(x, v => g(f(v)))`; `length(zip(x, y)) = min`; `length(seq(x, y))` on `n` base values is
 * `length(x on ceil(n/2)) + length(y on floor(n/2))`; `length(repeat(x, n)) = n * length(x)`;
 * `length(repeatDropped(x, n)) = n * (length(x) - 1)`; `loop(x).at(i) = x.at(i mod length)`.
 *
 * Infinite streams: `loop` and `loopDropped` return an {@link InfiniteStream}; `map`, `zip`,
 * `withBase`, `par` (and `ease`) keep it when every input is one (`zip` of a finite and an
 * infinite stream has the finite one's length). `reverse`, `rock`, `repeat`, `repeatDropped`,
 * `loopDropped` and the first argument of `seq` take a {@link FiniteStream}: a known infinite
 * stream there is a compile-time error. At run time `reverse`, `rock`, `repeatDropped` and
 * `loopDropped` throw a `RangeError` for one, `seq` a `TypeError` (it would never reach its
 * second argument), and `repeat` of one stays infinite.
 *
 * Cost and depth (`stream/node.ts`): every combinator builds a node. Applying an expression to a
 * base applies each distinct (stream, sub-base) pair at most once, so time is linear in the
 * size of the expression's DAG (shared sub-streams, as in `rock(x)` or `seq(x, x)`, are applied
 * once per sub-base, not once per path); a base of at most one value is never copied. Applying
 * and reading (`at(i)`, `point(t)`) use explicit stacks past a few dozen levels, so nesting
 * depth is bounded by memory (10^5 of every combinator is tested), and `at(i)` costs one step
 * per combinator on its path whatever `i` is.
 * @module
 */
import { checkFunction, checkInteger, show } from '../errors.js';
import type { Action } from '../time/types.js';
import { describeAs } from './described.js';
import { F_MAP, F_MOD, F_PAIR, F_REVERSE, F_SEQ, KIND_LOOP, KIND_LOOP_DROPPED, KIND_MAP, KIND_PAR, KIND_REPEAT, KIND_REPEAT_DROPPED, KIND_REVERSE, KIND_SEQ, KIND_WITH_BASE, KIND_ZIP, Node, Small, finite, make, pair, throwing, type Op } from './node.js';
import { reverseFill, seqFill, withFill, zipFill } from './combinator-fill.js';
import { asInfinite, checkBase, checkStream, type Base, type FiniteStream, type Frames, type InfiniteStream, type Stream } from './stream.js';

/**
 * Pairs the frames of two streams, truncating to the shorter (the paper's pairing combinator).
 * @example
 * sample(zip(linear(numberInterp, 0, 4), linear(numberInterp, 10, 20)), baseWith(4)); // [[0, 10], [1, 12.5], [2, 15], [3, 17.5], [4, 20]]
 */
export function zip<A, B>(x: InfiniteStream<A>, y: InfiniteStream<B>): InfiniteStream<readonly [A, B]>;
/** Pairs the frames of two streams, truncating to the shorter; infinite when both are. */
export function zip<A, B>(x: Stream<A>, y: Stream<B>): Stream<readonly [A, B]>;
export function zip<A, B>(x: Stream<A>, y: Stream<B>): Stream<readonly [A, B]> {
  checkStream('zip', 'x', x);
  checkStream('zip', 'y', y);
  return withFill(new Node<readonly [A, B]>(KIND_ZIP, ZIP, x.infinite && y.infinite, x, y, undefined, 0, !!x.point && !!y.point), zipFill(x, y));
}

/**
 * Applies `f` to every frame (the paper's `x >>> f`).
 * @example
 * sample(map(linear(numberInterp, 0, 4), (v) => 2 * v), baseWith(4)); // [0, 2, 4, 6, 8]
 */
export function map<A, B>(x: InfiniteStream<A>, f: (a: A) => B): InfiniteStream<B>;
/** Applies `f` to every frame; keeps the length, so an infinite stream stays infinite. */
export function map<A, B>(x: Stream<A>, f: (a: A) => B): Stream<B>;
export function map<A, B>(x: Stream<A>, f: (a: A) => B): Stream<B> {
  checkStream('map', 'x', x);
  checkFunction('map', 'f', f);
  return new Node<B>(KIND_MAP, MAP, x.infinite, x, undefined, f, 0, !!x.point);
}

/**
 * Feeds `x` the transformed base `f(base)` (the paper's composition `x . baseFn`).
 * @example
 * sample(withBase(linear(numberInterp, 0, 4), (b) => baseDownSample(b, 2)), baseWith(4)); // [0, 2, 4]
 */
export function withBase<A>(x: InfiniteStream<A>, f: (base: Base) => Base): InfiniteStream<A>;
/** Feeds `x` the transformed base `f(base)`. */
export function withBase<A>(x: Stream<A>, f: (base: Base) => Base): Stream<A>;
export function withBase<A>(x: Stream<A>, f: (base: Base) => Base): Stream<A> {
  checkStream('withBase', 'x', x);
  checkFunction('withBase', 'f', f);
  return new Node<A>(KIND_WITH_BASE, WITH_BASE, x.infinite, x, undefined, f, 0, false);
}

/**
 * Repeats `x` `n` times (the paper's `n *** x`); `n = 0` gives no frames. Lazy: a huge `n`
 * (`1e16`) costs nothing until frames are read.
 * @example
 * sample(repeat(linear(numberInterp, 0, 4), 2), baseWith(4)); // [0, 1, 2, 3, 4, 0, 1, 2, 3, 4]
 */
export function repeat<A>(x: FiniteStream<A>, n: number): Stream<A> {
  checkStream('repeat', 'x', x);
  checkInteger('repeat', 'n', n, 0);
  return new Node<A>(KIND_REPEAT, REPEAT, x.infinite && n > 0, x, undefined, undefined, n, false);
}

/**
 * Repeats `x` `n` times, dropping the last frame of every repetition (the paper's `n **** x`;
 * decision 2), for loops whose start and end frames are equal.
 * @example
 * sample(repeatDropped(linear(numberInterp, 0, 4), 2), baseWith(4)); // [0, 1, 2, 3, 0, 1, 2, 3]
 */
export function repeatDropped<A>(x: FiniteStream<A>, n: number): Stream<A> {
  checkStream('repeatDropped', 'x', x);
  checkInteger('repeatDropped', 'n', n, 0);
  refuseInfinite('repeatDropped', x);
  return new Node<A>(KIND_REPEAT_DROPPED, REPEAT_DROPPED, false, x, undefined, undefined, n, false);
}

/**
 * Cycles `x` forever (the paper's `inf`). An empty pass throws a `RangeError` on first access.
 * @example
 * take(loop(linear(numberInterp, 0, 4)), baseWith(4), 7); // [0, 1, 2, 3, 4, 0, 1]
 */
export function loop<A>(x: Stream<A>): InfiniteStream<A> {
  checkStream('loop', 'x', x);
  return asInfinite(new Node<A>(KIND_LOOP, LOOP, true, x, undefined, undefined, 0, false));
}

/**
 * Cycles `x` forever, dropping the last frame of each pass (the paper's `infD`): seamless when
 * the first and last frames are equal. A pass of fewer than 2 frames throws a `RangeError` on
 * first access.
 * @example
 * take(loopDropped(linear(numberInterp, 0, 4)), baseWith(4), 6); // [0, 1, 2, 3, 0, 1]
 */
export function loopDropped<A>(x: FiniteStream<A>): InfiniteStream<A> {
  checkStream('loopDropped', 'x', x);
  refuseInfinite('loopDropped', x);
  return asInfinite(new Node<A>(KIND_LOOP_DROPPED, LOOP_DROPPED, true, x, undefined, undefined, 0, false));
}

/** Splits a base riffle-wise: even positions, then odd positions (`unriffle`). The base is checked as `frames` checks it. */
export function unriffle(base: Base): [Base, Base] {
  checkBase('unriffle', base);
  const n = base.length;
  const even = new Array<number>((n + 1) >> 1);
  const odd = new Array<number>(n >> 1);
  for (let i = 0; i < n; i++) {
    if ((i & 1) === 0) even[i >> 1] = base[i] as number;
    else odd[i >> 1] = base[i] as number;
  }
  return [even, odd];
}

/**
 * Sequencing by riffle split (the paper's `x >>>> y`): `x` runs on the base values at even
 * positions, then `y` on those at odd positions. Both halves still span the base's range, so each
 * runs its whole interpolation at half the frame rate. Not associative.
 * @example
 * sample(seq(linear(numberInterp, 0, 10), linear(numberInterp, 100, 200)), baseWith(4)); // [0, 5, 10, 125, 175]
 */
export function seq<A>(x: FiniteStream<A>, y: Stream<A>): Stream<A> {
  checkStream('seq', 'x', x);
  checkStream('seq', 'y', y);
  if (x.infinite) {
    throw new TypeError('seq: the first argument is infinite (constant, loop or built from one), so the second would never be reached');
  }
  return withFill(new Node<A>(KIND_SEQ, SEQ, false, x, y, undefined, 0, false), seqFill(x, y));
}

/**
 * Reverses the frames of a finite stream (the paper's `rev`). A `RangeError` for an infinite one.
 * @example
 * sample(reverse(linear(numberInterp, 0, 4)), baseWith(4)); // [4, 3, 2, 1, 0]
 */
export function reverse<A>(x: FiniteStream<A>): Stream<A> {
  checkStream('reverse', 'x', x);
  refuseInfinite('reverse', x);
  return withFill(new Node<A>(KIND_REVERSE, REVERSE, false, x, undefined, undefined, 0, false), reverseFill(x));
}

/**
 * There and back (the paper's `(>><<) x = x >>>> rev x`): forward on the even positions of the
 * base, backward on the odd ones, so `loop(rock(x))` is seamless.
 * @example
 * sample(rock(linear(numberInterp, 0, 4)), baseWith(4)); // [0, 2, 4, 3, 1]
 */
export function rock<A>(x: FiniteStream<A>): Stream<A> {
  checkStream('rock', 'x', x);
  refuseInfinite('rock', x);
  return describeAs(seq(x, reverse(x)), ROCK);
}

const ROCK = () => ({ kind: 'rock', structural: true });

/**
 * Parallel action streams (the paper's `s1 +=+ s2`): at each frame, `s1`'s action runs before
 * `s2`'s; truncates to the shorter stream.
 * @example
 * const log: string[] = [];
 * const s = par(map(linear(numberInterp, 0, 1), (v) => () => log.push(`a${v}`)), map(linear(numberInterp, 0, 1), (v) => () => log.push(`b${v}`)));
 * run(withTime(s, instantaneous), baseWith(1));
 * log; // ['a0', 'b0', 'a1', 'b1']
 */
export function par(s1: InfiniteStream<Action>, s2: InfiniteStream<Action>): InfiniteStream<Action>;
/** Parallel action streams: `s1`'s action, then `s2`'s, at each frame; truncates to the shorter. */
export function par(s1: Stream<Action>, s2: Stream<Action>): Stream<Action>;
export function par(s1: Stream<Action>, s2: Stream<Action>): Stream<Action> {
  checkStream('par', 's1', s1);
  checkStream('par', 's2', s2);
  return new Node<Action>(KIND_PAR, PAR, s1.infinite && s2.infinite, s1, s2, undefined, 0, false);
}

function refuseInfinite(fn: string, x: Stream<unknown>): void {
  if (x.infinite) {
    throw new RangeError(`${fn}: the stream is infinite (constant, loop or built from one), so it has no last frame`);
  }
}

// ---------------------------------------------------------------------------------------------
// What each combinator adds to the shared machinery of `node.ts` (see its module notes): how its
// frames come from its inputs', and the frames it reads through while nesting is shallow. Each
// is reachable only from its combinator, so a bundle carries only the kinds it uses.

type Fn = ((v: never, w: never) => unknown) | undefined;

class MapFrames extends Small {
  private readonly f: (v: unknown) => unknown;
  constructor(length: number, a: Frames<unknown>, d: number, _b: Frames<unknown> | undefined, _n: number, fn: Fn) {
    super(length, a, d);
    this.f = fn as (v: unknown) => unknown;
  }
  at(i: number): unknown {
    return this.f(this.a.at(i));
  }
}

class ZipFrames extends Small {
  private readonly b: Frames<unknown>;
  constructor(length: number, a: Frames<unknown>, d: number, b: Frames<unknown> | undefined) {
    super(length, a, d);
    this.b = b as Frames<unknown>;
  }
  at(i: number): unknown {
    return [this.a.at(i), this.b.at(i)] as const;
  }
}

class SeqFrames extends Small {
  private readonly b: Frames<unknown>;
  private readonly n: number;
  constructor(length: number, a: Frames<unknown>, d: number, b: Frames<unknown> | undefined, n: number) {
    super(length, a, d);
    this.b = b as Frames<unknown>;
    this.n = n;
  }
  at(i: number): unknown {
    return i < this.n ? this.a.at(i) : this.b.at(i - this.n);
  }
}

class ReverseFrames extends Small {
  private readonly last: number;
  constructor(length: number, a: Frames<unknown>, d: number, _b: Frames<unknown> | undefined, last: number) {
    super(length, a, d);
    this.last = last;
  }
  at(i: number): unknown {
    return this.a.at(this.last - i);
  }
}

/** Frames of `repeat`, `repeatDropped`, `loop` and `loopDropped`: the input's, modulo a period. */
class ModFrames extends Small {
  private readonly period: number;
  constructor(length: number, a: Frames<unknown>, d: number, _b: Frames<unknown> | undefined, period: number) {
    super(length, a, d);
    this.period = period;
  }
  at(i: number): unknown {
    return this.a.at(i % this.period);
  }
}

class ParFrames extends Small {
  private readonly b: Frames<unknown>;
  constructor(length: number, a: Frames<unknown>, d: number, b: Frames<unknown> | undefined) {
    super(length, a, d);
    this.b = b as Frames<unknown>;
  }
  at(i: number): unknown {
    return tie(this.a.at(i) as Action, this.b.at(i) as Action);
  }
}

function tie(a: () => void, b: () => void): () => void {
  // par of streams that are not actions: a clear error when the frame is read, not "a is not a function" when it runs.
  if (typeof a !== 'function') throw new TypeError(`par: a frame of s1 is ${show(a)}, not an action (a function)`);
  if (typeof b !== 'function') throw new TypeError(`par: a frame of s2 is ${show(b)}, not an action (a function)`);
  return () => {
    a();
    b();
  };
}

/** The two halves of each action made by {@link deepTie}. */
const tieParts = new WeakMap<object, readonly [() => void, () => void]>();

/**
 * `a` then `b`, as one action that runs nested ties of its own kind with an explicit stack (a
 * `par` nested 10^5 deep gives an action of 10^5 + 1 parts, run without recursion).
 */
function deepTie(a: () => void, b: () => void): () => void {
  const run = (): void => {
    const stack: (() => void)[] = [run];
    while (stack.length > 0) {
      const f = stack.pop() as () => void;
      const parts = tieParts.get(f);
      if (parts) stack.push(parts[1], parts[0]);
      else f();
    }
  };
  tieParts.set(run, [a, b]);
  return run;
}

function emptyAt(fn: string): (i: number) => never {
  return (i) => {
    throw new RangeError(`${fn}: the stream has no frames, got index ${show(i)}`);
  };
}

function emptyPass(fn: string, length: number): (i: number) => never {
  return () => {
    throw new RangeError(`${fn}: one pass of the stream has ${length} frame(s) on this base, so there is nothing to cycle`);
  };
}

const MAP: Op = { one: (x, _b, r) => make(F_MAP, MapFrames, r.length, r, undefined, 0, x.fn) };

const ZIP: Op = { two: (_x, a, r) => make(F_PAIR, ZipFrames, Math.min(a.length, r.length), a, r, 0, pair) };

const PAR: Op = { two: (_x, a, r) => make(F_PAIR, ParFrames, Math.min(a.length, r.length), a, r, 0, deepTie as Fn) };

const SEQ: Op = { two: (_x, a, r) => make(F_SEQ, SeqFrames, a.length + r.length, a, r, a.length, undefined) };

const REVERSE: Op = { one: (_x, b, r) => make(F_REVERSE, ReverseFrames, finite('reverse', r, b).length, r, undefined, r.length - 1, undefined) };

const WITH_BASE: Op = {
  base: (x, b) => {
    const b2 = (x.fn as (b: Base) => Base)(b);
    checkBase('withBase', b2);
    return b2;
  },
};

const REPEAT: Op = {
  one: (x, _b, r) => (r.length === Infinity ? r : make(F_MOD, ModFrames, x.n * r.length, r, undefined, r.length, undefined)),
  pre: (x) => (x.n === 0 ? throwing(0, emptyAt('repeat')) : undefined),
};

const REPEAT_DROPPED: Op = {
  one: (x, b, r) => {
    const m = Math.max(0, finite('repeatDropped', r, b).length - 1);
    return make(F_MOD, ModFrames, x.n * m, r, undefined, m, undefined);
  },
};

const LOOP: Op = {
  one: (_x, _b, r) => {
    const L = r.length;
    return L === Infinity ? r : L === 0 ? throwing(Infinity, emptyPass('loop', 0)) : make(F_MOD, ModFrames, Infinity, r, undefined, L, undefined);
  },
};

const LOOP_DROPPED: Op = {
  one: (_x, b, r) => {
    const L = finite('loopDropped', r, b).length;
    return L <= 1 ? throwing(Infinity, emptyPass('loopDropped', L)) : make(F_MOD, ModFrames, Infinity, r, undefined, L - 1, undefined);
  },
};
