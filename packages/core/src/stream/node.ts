/**
 * How the combinators are applied and read: each combinator builds a {@link Node}, a stream that
 * keeps its kind and its inputs, and three small machines with explicit stacks (no recursion)
 * apply a node to a base, read a frame of the result, and evaluate a pointwise node at a
 * parameter. Generators and user streams are the leaves: the machines call their own `frames`,
 * `at` and `point`.
 *
 * Laws (property-tested in `tests/unit/core/structure.test.ts`; values are exactly those of the
 * direct definitions in semantics.md section 6):
 * - **Cost of application.** Applying a stream to a base applies every distinct (stream,
 *   sub-base) pair of its expression at most once, sub-bases compared by identity and every
 *   empty one equal. A stream used more than once (by two combinators, or twice by one, as
 *   `rock(x)` and `seq(x, x)` use `x`), a stream fed by a `withBase` function, and a stream on an
 *   empty sub-base remember their frames per sub-base for the length of the application (and
 *   forget them after); any other stream is applied once per application of its one user.
 *   `seq` splits a base of at most one value without copying it (`[a]` gives `[a]` itself and
 *   the shared empty base), so an expression of `m` distinct nodes costs O(m · (n + 1)) on a
 *   base of `n` values, plus the work of the leaves and of `withBase`/`ease` functions, and
 *   O(m) on a one-value base (only `ease` and `withBase` functions make new bases). Nested
 *   `rock` or `x = seq(x, x)` no longer doubles per level.
 * - **Depth.** Applying, reading a frame (`at(i)`) and `point(t)` recurse through at most
 *   {@link BUDGET} nested combinators (plain calls, fast for everyday expressions), then use
 *   explicit stacks; the action of a deep `par` runs its parts with a stack too. Nesting is
 *   limited by memory, not by the call stack (depth 10^5 of every combinator is tested).
 * - **Cost of reading.** `at(i)` visits each combinator on the path to the leaves that frame `i`
 *   reads, once: O(1) each for `seq`, `reverse`, `repeat`, `loop`, `withBase` and `ease`
 *   (the last two leave no trace in the frames), so seeking stays O(depth) whatever `i` is, and
 *   a chain of `seq` reads only the sub-streams of non-empty sub-bases along the way (at most
 *   about log2(n) + 1 of them for a base of `n` values, since each `seq` halves its base).
 * - A frame is computed on each access; nothing is cached between accesses (values of impure
 *   `map` functions are recomputed, as before).
 *
 * What is per kind lives with its combinator: each node carries an {@link Op} (how its frames
 * come from its inputs' frames, the base its input sees, the frames classes it reads through),
 * given by the function that builds it (`combinators.ts`, `ease.ts`). This module holds only the
 * machinery every combinator shares, so a program that uses `seq` and `map` does not carry the
 * code of `repeat`, `loop`, `zip` or `par`.
 * @module
 */
import { isPlainPointwise, type Base, type Fill, type Frames, type Stream } from './stream.js';

/**
 * The kinds of {@link Node}, one per combinator: plain numeric constants (not an object or an
 * enum), so bundlers write the numbers where they are used.
 */
export const KIND_MAP = 0;
export const KIND_ZIP = 1;
export const KIND_WITH_BASE = 2;
export const KIND_EASE = 3;
export const KIND_REPEAT = 4;
export const KIND_REPEAT_DROPPED = 5;
export const KIND_LOOP = 6;
export const KIND_LOOP_DROPPED = 7;
export const KIND_SEQ = 8;
export const KIND_REVERSE = 9;
export const KIND_PAR = 10;

/** One of the `KIND_*` constants. */
export type Kind = 0 | 1 | 2 | 3 | 4 | 5 | 6 | 7 | 8 | 9 | 10;

/**
 * What a combinator adds to the shared machinery (see the module notes). A node has one input
 * (`x`) unless it has a second (`y`: `seq`, which splits its base riffle-wise, `zip`, `par`).
 */
export interface Op {
  /** One input: its frames `r` (applied on {@link Op.base}) give the node's; `b` is the node's base length. */
  readonly one?: (x: Node<unknown>, b: number, r: Frames<unknown>) => Frames<unknown>;
  /** Two inputs: the frames of the node from those of `x` (`a`) and `y` (`r`). */
  readonly two?: (x: Node<unknown>, a: Frames<unknown>, r: Frames<unknown>) => Frames<unknown>;
  /** The base the single input sees (`withBase`, `ease`); absent: the node's own. Also: no lazy application. */
  readonly base?: (x: Node<unknown>, b: Base) => Base;
  /** Frames given without applying the input (`repeat(x, 0)`), else `undefined`. */
  readonly pre?: (x: Node<unknown>) => Frames<unknown> | undefined;
}

/**
 * What a stream remembers during one application: its use count, and its frames per sub-base
 * (the first two sub-bases inline, the others in `mMore`), valid while `mEpoch` is the application's.
 */
interface Memo {
  uses: number;
  mEpoch: number;
  mBase: Base | undefined;
  mFrames: Frames<unknown> | undefined;
  mBase2: Base | undefined;
  mFrames2: Frames<unknown> | undefined;
  mMore: Map<Base, Frames<unknown>> | undefined;
}

/** The memo of a leaf stream (a generator or a user stream) taken as input by a combinator. */
class LeafMemo implements Memo {
  uses = 0;
  mEpoch = 0;
  mBase: Base | undefined = undefined;
  mFrames: Frames<unknown> | undefined = undefined;
  mBase2: Base | undefined = undefined;
  mFrames2: Frames<unknown> | undefined = undefined;
  mMore: Map<Base, Frames<unknown>> | undefined = undefined;
}

const leafMemos = new WeakMap<object, LeafMemo>();

/** Counts a use of `x` as an input; returns its memo. */
function use(x: Stream<unknown>): Memo {
  let m: Memo | undefined = x instanceof Node ? x : leafMemos.get(x);
  if (!m) leafMemos.set(x, (m = new LeafMemo()));
  m.uses++;
  return m;
}

/**
 * A combinator's stream: its kind and inputs. `frames` runs {@link applyNode}, `point` (present
 * when the combinator is pointwise over pointwise inputs: `map`, `zip`, `ease`) runs
 * {@link pointOf}.
 */
export class Node<A> implements Stream<A>, Memo {
  readonly frames: (base: Base) => Frames<A>;
  declare readonly point?: (t: number) => A;
  /** Set by `seq`, `reverse`, `ease` and `zip` over inputs with kernels (`combinator-fill.ts`). */
  declare readonly fill?: Fill;
  declare readonly width?: number;
  /** Number of combinators that take this stream as an input (each use counted). */
  uses = 0;
  mEpoch = 0;
  mBase: Base | undefined = undefined;
  mFrames: Frames<unknown> | undefined = undefined;
  mBase2: Base | undefined = undefined;
  mFrames2: Frames<unknown> | undefined = undefined;
  mMore: Map<Base, Frames<unknown>> | undefined = undefined;
  /** The memos of the inputs (the input itself for a node). */
  readonly xm: Memo;
  readonly ym: Memo | undefined;
  /** Nesting of `point` closures below this node ({@link BUDGET} once `point` runs the machine). */
  readonly pointDepth: number = 0;
  /** Every leaf below is a plain pointwise stream (`isPlainPointwise`): see {@link lazyApply}. */
  readonly plain: boolean;
  constructor(
    readonly kind: Kind,
    readonly op: Op,
    readonly infinite: boolean,
    readonly x: Stream<unknown>,
    readonly y: Stream<unknown> | undefined,
    readonly fn: ((v: never) => unknown) | undefined,
    readonly n: number,
    pointwise: boolean,
  ) {
    this.xm = use(x);
    this.ym = y ? use(y) : undefined;
    this.plain = plainStream(x) && (y === undefined || plainStream(y));
    this.frames = (base) => applyRoot(this, base) as Frames<A>;
    if (pointwise) {
      const d = 1 + Math.max(pointDepth(x), y ? pointDepth(y) : 0);
      const self = this as { point?: (t: number) => A; pointDepth: number };
      self.pointDepth = Math.min(d, BUDGET);
      self.point = (d < BUDGET ? shallowPoint(kind, x, y, fn) : (t: number) => pointAt(this, t)) as (t: number) => A;
    }
  }
}

function plainStream(x: Stream<unknown>): boolean {
  return x instanceof Node ? x.plain : isPlainPointwise(x);
}

function pointDepth(x: Stream<unknown>): number {
  return x instanceof Node ? x.pointDepth : 0;
}

/** `point` as a closure over the inputs' `point` (what the combinators always did). */
function shallowPoint(kind: Kind, x: Stream<unknown>, y: Stream<unknown> | undefined, fn: ((v: never) => unknown) | undefined): (t: number) => unknown {
  const px = x.point as (t: number) => unknown;
  if (kind === KIND_ZIP) {
    const py = (y as Stream<unknown>).point as (t: number) => unknown;
    return (t) => [px(t), py(t)] as const;
  }
  const f = fn as (v: unknown) => unknown;
  if (kind === KIND_MAP) return (t) => f(px(t));
  return (t) => px(f(t) as number);
}

/**
 * Nesting up to which frames and `point` are plain closures over their inputs' (what the
 * combinators always built, and what V8 inlines); deeper ones are {@link NodeFrames} and
 * machine-run points, so a call stack never holds more than this many nested combinators.
 */
const BUDGET = 48;

/** The shared empty base: the key of every empty sub-base. */
const EMPTY: Base = Object.freeze([]) as Base;

// ---------------------------------------------------------------------------------------------
// Frames of combinators.

/**
 * How the reading machine steps through deep frames ({@link NodeFrames}): apply a function to the
 * value (`map`), combine two values read at the same index (`zip`, `par`), or map the index
 * (`seq`: into one of two parts; `reverse`; `Mod`: modulo a period, `repeat` and `loop`).
 */
export const F_MAP = 0;
export const F_PAIR = 1;
export const F_SEQ = 2;
export const F_REVERSE = 3;
export const F_MOD = 4;

/** One of the `F_*` constants. */
export type F = 0 | 1 | 2 | 3 | 4;

/** Frames built by a combinator; `at` runs the reading machine ({@link read}). */
class NodeFrames implements Frames<unknown> {
  constructor(
    readonly kind: F,
    readonly length: number,
    readonly a: Frames<unknown> | undefined,
    readonly b: Frames<unknown> | undefined,
    /** Seq: the length of `a`; Reverse: the last index; Mod: the period. */
    readonly n: number,
    /** Map: the function; Pair: how the two values combine. */
    readonly fn: ((v: never, w: never) => unknown) | undefined,
  ) {}
  at(i: number): unknown {
    return read(this, i);
  }
}

/** Frames of `length` whose every `at` throws `error` (an empty `repeat`, a `loop` of nothing). */
export function throwing(length: number, error: (i: number) => never): Frames<unknown> {
  return { length, at: error };
}

function depth(f: Frames<unknown>): number {
  return f instanceof NodeFrames ? BUDGET : f instanceof Small ? f.d : 0;
}

/**
 * Frames of a combinator nested less than {@link BUDGET} deep: `at` calls its inputs' `at`. Each
 * combinator defines its own (in `combinators.ts`), with the constructor {@link SmallFrames}.
 */
export abstract class Small implements Frames<unknown> {
  constructor(
    readonly length: number,
    readonly a: Frames<unknown>,
    /** Nesting of these frames over non-combinator frames. */
    readonly d: number,
  ) {}
  abstract at(i: number): unknown;
}

/** The constructor of a combinator's {@link Small} frames: `b`, `n` and `fn` as in {@link make}. */
export type SmallFrames = new (
  length: number,
  a: Frames<unknown>,
  d: number,
  b: Frames<unknown> | undefined,
  n: number,
  fn: ((v: never, w: never) => unknown) | undefined,
) => Small;

/**
 * The frames of a combinator: its small frames (`small`, calling their inputs' `at`, as the
 * combinators always did) while they nest less than {@link BUDGET} deep, else a
 * {@link NodeFrames} read by the machine as `kind` says.
 */
export function make(
  kind: F,
  small: SmallFrames,
  length: number,
  a: Frames<unknown>,
  b: Frames<unknown> | undefined,
  n: number,
  fn: ((v: never, w: never) => unknown) | undefined,
): Frames<unknown> {
  const d = 1 + Math.max(depth(a), b ? depth(b) : 0);
  return d >= BUDGET ? new NodeFrames(kind, length, a, b, n, fn) : new small(length, a, d, b, n, fn);
}

/** The frames of `f`, which must be finite on this base of `values` values (for `fn`'s error). */
export function finite(fn: string, f: Frames<unknown>, values: number): Frames<unknown> {
  if (f.length === Infinity) {
    throw new RangeError(`${fn}: the stream is infinite on this base (${values} values), so it has no last frame`);
  }
  return f;
}

// ---------------------------------------------------------------------------------------------
// Application: plain recursion for the first levels, then an explicit stack of (node, base,
// state); frames remembered per sub-base for streams used more than once.

/** The current application (outermost `frames` call and the applications nested in it). */
let epoch = 0;
let applying = 0;
/** Memos written in this application, cleared at its end so nothing outlives it. */
const touched: Memo[] = [];

function recall(m: Memo, base: Base): Frames<unknown> | undefined {
  if (m.mEpoch !== epoch) return undefined;
  const key = base.length === 0 ? EMPTY : base;
  return m.mBase === key ? m.mFrames : m.mBase2 === key ? m.mFrames2 : m.mMore?.get(key);
}

function remember(m: Memo, base: Base, f: Frames<unknown>): void {
  const key = base.length === 0 ? EMPTY : base;
  if (m.mEpoch !== epoch) {
    m.mEpoch = epoch;
    m.mBase = key;
    m.mFrames = f;
    m.mBase2 = m.mFrames2 = m.mMore = undefined;
    touched.push(m);
  } else if (m.mBase2 === undefined) {
    m.mBase2 = key;
    m.mFrames2 = f;
  } else (m.mMore ??= new Map()).set(key, f);
}

let half1: Base = EMPTY;
let half2: Base = EMPTY;

/** The riffle split of `seq` into `half1`, `half2`; a base of at most one value is not copied. */
function split(base: Base): void {
  const n = base.length;
  if (n <= 1) {
    half1 = n === 0 ? EMPTY : base;
    half2 = EMPTY;
    return;
  }
  const even = new Array<number>((n + 1) >> 1);
  const odd = new Array<number>(n >> 1);
  for (let i = 0; i < n; i++) {
    if ((i & 1) === 0) even[i >> 1] = base[i] as number;
    else odd[i >> 1] = base[i] as number;
  }
  half1 = even;
  half2 = odd;
}

/** The base that the single input of `x` (not `seq`, `zip`, `par`) sees. */
function inputBase(x: Node<unknown>, b: Base): Base {
  const f = x.op.base;
  return f ? f(x, b) : b;
}

/** The frames of a one-input node from its input's frames `r` (applied on {@link inputBase}). */
function finish1(x: Node<unknown>, b: number, r: Frames<unknown>): Frames<unknown> {
  const one = x.op.one;
  return one ? one(x, b, r) : r; // withBase, ease: the input's frames on the transformed base
}

/** The frames of a two-input node (`seq` with a finite first part, `zip`, `par`). */
function finish2(x: Node<unknown>, a: Frames<unknown>, r: Frames<unknown>): Frames<unknown> {
  return (x.op.two as NonNullable<Op['two']>)(x, a, r);
}

/** `seq`, `zip` and `par` take two inputs; every other combinator one. */
function twoInputs(x: Node<unknown>): boolean {
  return x.y !== undefined;
}

// ---------------------------------------------------------------------------------------------
// Lazy application: over plain pointwise leaves, no sub-base is built at all.

/** Frames of a pointwise stream on a view of a base: frame `i` is `point(base[start + i * step])`. */
class ViewFrames implements Frames<unknown> {
  constructor(
    private readonly point: (t: number) => unknown,
    private readonly base: Base,
    private readonly start: number,
    private readonly step: number,
    readonly length: number,
  ) {}
  at(i: number): unknown {
    return this.point(this.base[this.start + i * this.step] as number);
  }
}

/** Nodes a lazy application may visit before it gives up (a DAG with much sharing, a deep one). */
const LAZY_WORK = 64;
let lazyWork = 0;

/**
 * The frames of `x` on the view `base[start + k * step]`, `k < len`, when every leaf below is a
 * plain pointwise stream and no `withBase` or `ease` of a non-pointwise stream is on the way:
 * a pointwise node or leaf reads `point` at the view's values, `seq` halves the view (even
 * positions: twice the step; odd: one step further), the other combinators wrap their input's
 * frames as the ordinary application does (`finish1`, `finish2`: the same frames, lengths and
 * errors). No array proportional to the base is built, so applying an expression costs O(its
 * size) whatever the base's length. `null` when that does not apply (the ordinary application
 * then runs) or when more than {@link LAZY_WORK} nodes would be visited.
 */
function lazyApply(x: Stream<unknown>, base: Base, start: number, step: number, len: number): Frames<unknown> | null {
  if (++lazyWork > LAZY_WORK) return null;
  if (!(x instanceof Node)) return isPlainPointwise(x) ? new ViewFrames(x.point as (t: number) => unknown, base, start, step, len) : null;
  if (!x.plain) return null;
  if (x.point) return new ViewFrames(x.point, base, start, step, len);
  if (x.op.base) return null; // withBase, ease
  switch (x.kind) {
    case KIND_SEQ: {
      const a = lazyApply(x.x, base, start, 2 * step, (len + 1) >> 1);
      if (a === null || a.length === Infinity) return a;
      const r = lazyApply(x.y as Stream<unknown>, base, start + step, 2 * step, len >> 1);
      return r === null ? null : finish2(x, a, r);
    }
    case KIND_ZIP:
    case KIND_PAR: {
      const a = lazyApply(x.x, base, start, step, len);
      if (a === null) return null;
      const r = lazyApply(x.y as Stream<unknown>, base, start, step, len);
      return r === null ? null : finish2(x, a, r);
    }
    default: {
      const early = x.op.pre?.(x);
      if (early) return early;
      const r = lazyApply(x.x, base, start, step, len);
      return r === null ? null : finish1(x, len, r);
    }
  }
}

/** Applies a node to a base (its `frames`): the outermost call opens an application. */
function applyRoot(x: Node<unknown>, base: Base): Frames<unknown> {
  if (x.plain) {
    lazyWork = 0;
    const f = lazyApply(x, base, 0, 1, base.length);
    if (f !== null) return f;
  }
  if (applying++ === 0) epoch++;
  try {
    return applyTo(x, x, base, BUDGET);
  } finally {
    if (--applying === 0) {
      while (touched.length > 0) {
        const m = touched.pop() as Memo;
        m.mBase = m.mFrames = m.mBase2 = m.mFrames2 = m.mMore = undefined;
      }
    }
  }
}

/** Applies `x` (whose memo is `m`) to `b`, recursing at most `d` levels before the machine. */
function applyTo(x: Stream<unknown>, m: Memo, b: Base, d: number, fromUser = false): Frames<unknown> {
  const shared = m.uses > 1 || fromUser || b.length === 0;
  if (shared) {
    const hit = recall(m, b);
    if (hit) return hit;
  }
  let f: Frames<unknown> | undefined;
  if (!(x instanceof Node)) f = x.frames(b);
  else if (d === 0) f = applyNode(x, b);
  else if ((f = x.op.pre?.(x)) === undefined) {
    if (x.kind === KIND_SEQ) {
      split(b);
      const h2 = half2;
      const a = applyTo(x.x, x.xm, half1, d - 1);
      f = a.length === Infinity ? a : finish2(x, a, applyTo(x.y as Stream<unknown>, x.ym as Memo, h2, d - 1));
    } else if (twoInputs(x)) {
      const a = applyTo(x.x, x.xm, b, d - 1);
      f = finish2(x, a, applyTo(x.y as Stream<unknown>, x.ym as Memo, b, d - 1));
    } else f = finish1(x, b.length, applyTo(x.x, x.xm, inputBase(x, b), d - 1, x.kind === KIND_WITH_BASE));
  }
  if (shared) remember(m, b, f);
  return f;
}

const sNode: (Node<unknown> | undefined)[] = [];
const sBase: (Base | undefined)[] = [];
const sBase2: (Base | undefined)[] = [];
const sLeft: (Frames<unknown> | undefined)[] = [];
const sState: number[] = [];
const sFromUser: boolean[] = [];
let sp = 0;

/** Applies `x` to `base`: the frames at once for a leaf or a remembered pair, else `null` after pushing the node. */
function call(x: Stream<unknown>, m: Memo, base: Base, fromUser = false): Frames<unknown> | null {
  const shared = m.uses > 1 || fromUser || base.length === 0;
  if (shared) {
    const hit = recall(m, base);
    if (hit) return hit;
  }
  if (x instanceof Node) {
    sNode[sp] = x;
    sBase[sp] = base;
    sState[sp] = 0;
    sFromUser[sp] = fromUser;
    sp++;
    return null;
  }
  const f = x.frames(base);
  if (shared) remember(m, base, f);
  return f;
}

/** Applies a node to a base without recursion (for deep expressions). */
function applyNode(root: Node<unknown>, base: Base): Frames<unknown> {
  const bottom = sp;
  try {
    let r = call(root, root, base);
    while (sp > bottom) {
      const i = sp - 1;
      const x = sNode[i] as Node<unknown>;
      const b = sBase[i] as Base;
      let done: Frames<unknown> | undefined;
      if (sState[i] === 0) {
        sState[i] = 1;
        // Frames given without applying the input (repeat(x, 0)), else the (first) input applied.
        if ((done = x.op.pre?.(x)) === undefined) {
          if (x.kind === KIND_SEQ) {
            split(b);
            sBase2[i] = half2;
            if ((r = call(x.x, x.xm, half1)) === null) continue;
          } else if ((r = call(x.x, x.xm, twoInputs(x) ? b : inputBase(x, b), x.kind === KIND_WITH_BASE)) === null) continue;
        }
      }
      if (done === undefined && sState[i] === 1) {
        if (!twoInputs(x)) done = finish1(x, b.length, r!);
        else if (x.kind === KIND_SEQ && r!.length === Infinity) done = r!;
        else {
          sLeft[i] = r!;
          sState[i] = 2;
          if ((r = call(x.y as Stream<unknown>, x.ym as Memo, x.kind === KIND_SEQ ? (sBase2[i] as Base) : b)) === null) continue;
        }
      }
      if (done === undefined) done = finish2(x, sLeft[i] as Frames<unknown>, r!);
      sp = i;
      sNode[i] = undefined;
      sBase[i] = undefined;
      sBase2[i] = undefined;
      sLeft[i] = undefined;
      if (x.uses > 1 || b.length === 0 || sFromUser[i]) remember(x, b, done);
      sFromUser[i] = false;
      r = done;
    }
    return r as Frames<unknown>;
  } catch (e) {
    for (let i = bottom; i < sp; i++) sNode[i] = sBase[i] = sBase2[i] = sLeft[i] = undefined;
    sp = bottom;
    throw e;
  }
}

// ---------------------------------------------------------------------------------------------
// Reading a frame, and evaluating a pointwise node: continuations on an explicit stack.

/** Continuations of the reading machine (numbers, written in place by bundlers): */
/** apply `kObj` (a map function) to the value; */
const K_MAP = 0;
/** the first value of a zip/par is known: read `kObj` (frames) at `kNum`, then combine; */
const K_PAIR_FRAMES = 1;
/** the first value of a pointwise zip is known: evaluate `kObj` (a stream) at `kNum`, then combine; */
const K_ZIP_POINT = 2;
/** combine `kObj` (the first value) with the value (the second) by `kFn`. */
const K_COMBINE = 3;

/** One of the `K_*` continuations. */
type K = 0 | 1 | 2 | 3;

const kOp: K[] = [];
const kObj: unknown[] = [];
const kNum: number[] = [];
const kFn: (((a: never, b: never) => unknown) | undefined)[] = [];
let kp = 0;

function push(op: K, obj: unknown, num: number, fn?: (a: never, b: never) => unknown): void {
  kOp[kp] = op;
  kObj[kp] = obj;
  kNum[kp] = num;
  kFn[kp] = fn;
  kp++;
}

/** The value of a `zip` frame: its two inputs' values, paired. */
export function pair(a: unknown, b: unknown): readonly [unknown, unknown] {
  return [a, b] as const;
}

/**
 * Unwinds the continuations above `bottom` with value `v`: returns the final value, or sets
 * `next` (and `nextNum`) and returns `PENDING` when a second branch must be computed first.
 */
const PENDING: unique symbol = Symbol('pending');
let next: unknown;
let nextNum = 0;

function unwind(bottom: number, v: unknown): unknown {
  while (kp > bottom) {
    const k = kp - 1;
    const op = kOp[k];
    const o = kObj[k];
    switch (op) {
      case K_MAP:
        kObj[k] = undefined;
        kp = k;
        v = (o as (a: unknown) => unknown)(v);
        break;
      case K_COMBINE: {
        const f = kFn[k] as (a: unknown, b: unknown) => unknown;
        kObj[k] = kFn[k] = undefined;
        kp = k;
        v = f(o, v);
        break;
      }
      default:
        kOp[k] = K_COMBINE;
        kObj[k] = v;
        next = o;
        nextNum = kNum[k] as number;
        return PENDING;
    }
  }
  return v;
}

function reset(bottom: number): void {
  for (let k = bottom; k < kp; k++) kObj[k] = kFn[k] = undefined;
  kp = bottom;
}

/** Frame `i` of combinator frames, without recursion. */
function read(root: Frames<unknown>, i: number): unknown {
  const bottom = kp;
  let f: Frames<unknown> = root;
  try {
    for (;;) {
      while (f instanceof NodeFrames) {
        switch (f.kind) {
          case F_MAP:
            push(K_MAP, f.fn, 0);
            f = f.a as Frames<unknown>;
            break;
          case F_PAIR:
            push(K_PAIR_FRAMES, f.b, i, f.fn);
            f = f.a as Frames<unknown>;
            break;
          case F_SEQ:
            if (i < f.n) f = f.a as Frames<unknown>;
            else {
              i -= f.n;
              f = f.b as Frames<unknown>;
            }
            break;
          case F_REVERSE:
            i = f.n - i;
            f = f.a as Frames<unknown>;
            break;
          case F_MOD:
            i %= f.n;
            f = f.a as Frames<unknown>;
            break;
        }
      }
      const v = unwind(bottom, f.at(i));
      if (v !== PENDING) return v;
      f = next as Frames<unknown>;
      i = nextNum;
      next = undefined;
    }
  } catch (e) {
    reset(bottom);
    throw e;
  }
}

/** `point(t)` of a pointwise node (`map`, `zip`, `ease` over pointwise inputs), without recursion. */
function pointAt(root: Node<unknown>, t: number): unknown {
  const bottom = kp;
  let x: Stream<unknown> = root;
  try {
    for (;;) {
      while (x instanceof Node) {
        if (x.kind === KIND_MAP) push(K_MAP, x.fn, 0);
        else if (x.kind === KIND_ZIP) push(K_ZIP_POINT, x.y, t, pair);
        else t = (x.fn as (t: number) => number)(t);
        x = x.x;
      }
      const v = unwind(bottom, (x.point as (t: number) => unknown)(t));
      if (v !== PENDING) return v;
      x = next as Stream<unknown>;
      t = nextNum;
      next = undefined;
    }
  } catch (e) {
    reset(bottom);
    throw e;
  }
}
