/**
 * A driver for many concurrent animations: bind pointwise streams to properties of plain objects
 * (or three.js `position`s, materials, …), then `seek(t)` writes every bound value for time `t`
 * (seconds), like a paused tween timeline. Built for thousands of bindings per frame: a seek
 * allocates nothing when the streams are scalar, or numeric tuples with a kernel (`linear`,
 * `bezier`, `catmullRom`, `bSpline`, `slidingWindow` over a flat dictionary, `linear` over
 * `quatSlerp`).
 *
 * Timing: a binding with `start` s0 and `duration` d shows its stream at base value
 * `u = clamp((t - s0) * (1 / d), 0, 1)` (then eased, if it has an easing): before its start it holds
 * the first value, after its end the last. Stagger by giving bindings different starts.
 *
 * A stream over a product dictionary with a kernel (a struct of vectors and numbers) binds one key
 * per component of its flat layout: `target[keys[k]]` is component `k` of the frame's layout.
 *
 * Laws (tested): after `seek(t)`, `target[key]` equals `frames(x, [u]).at(0)` for each binding
 * (exactly for `linear` streams; a curve stream with a kernel agrees within about 1e-15 relative,
 * as `sampleInto` does); bindings are written in the order they were added; a removed binding is
 * never written again.
 *
 * Settled bindings are not rewritten: a binding whose clamped progress `u` is 0 or 1 and was the
 * same at the binding's previous write (it is before its start or past its end, and was at the
 * last seek) is skipped, as GSAP skips the tweens a playhead does not cross. Its target still
 * holds that value, so the law above holds whatever the order of seeks, as long as nothing else
 * writes the target: bindings of this timeline that share a (target, key) are always written (so
 * the later one still wins), and after writing a bound property yourself, or from another timeline
 * or library, call {@link Timeline.invalidate} to have the next seek write everything again.
 * Whole blocks of 16 settled bindings are skipped without reading their records (see `BLOCK`), so
 * a frame where half of 10^5 staggered tweens have not started or have ended costs about half.
 *
 * How a seek is fast: consecutive `linear` bindings over a flat dictionary with the same keys
 * (the tween case) form a run whose starts, inverse durations and coefficients sit in flat arrays;
 * one loop per run evaluates `lerp` inline and stores each key by name. The loop is generated once
 * per key set with `new Function`, so every store is a monomorphic named store rather than a
 * keyed store through a variable key; where a Content-Security-Policy forbids `new Function`, linear
 * bindings are written one by one through their kernels, as other bindings are (kernel or `point`).
 *
 * Allocation: a seek allocates nothing for runs, tuple kernels (named stores generated per key
 * set) and groups, with or without easings, when the easings are the library's (`easings.*`,
 * `steps`, `cubicBezierEasing`, `cssEasing`, `linearEasing`, `springEasing`): their in-place forms
 * (`easingInPlace`, looked up when a binding is added) map a scratch `Float64Array`, so no double
 * crosses the call and nothing is boxed whether or not V8 inlines the easing. A user's own easing
 * is called as `e(u)` (from a small in-place wrapper, `inPlaceOf`): where V8 leaves that call out
 * of line (it sees many different easings), each call boxes its number, 16 bytes per such binding
 * and seek.
 * Use a library easing (a `cssEasing('cubic-bezier(…)')` or `linearEasing([…])` fits most curves)
 * where that matters.
 *
 * Groups: `attach(group)` adds a {@link TimelineGroup} that writes itself with a loop of its own
 * (buffer bindings write typed arrays this way); it is sought at its place in the binding order,
 * and `remove` takes it out like any binding.
 * @module
 */
import { MAX_SIZE, checkFinite, checkFunction, checkOptions, show } from '../errors.js';
import type { DescribedSpec } from '../stream/described.js';
import type { Easing } from '../stream/ease.js';
import { inPlaceOf, type EasingInPlace } from '../stream/easing-in-place.js';
import { linearCoefficientsOf } from '../stream/fill.js';
import { kernelOf, type Kernel } from '../stream/kernel.js';
import { checkStream, type Fill, type Stream } from '../stream/stream.js';
import { clipNormalizer } from '../motion/clip-mark.js';
import type { Clip } from '../motion/clips.js';

/** Timing of one binding (see {@link Timeline.add}). */
export interface BindingOptions {
  /** Time in seconds at which the binding starts (default 0). Stagger with `start: i * each`. */
  readonly start?: number;
  /** Seconds from base value 0 to base value 1 (default 1, or a clip's duration; must be > 0, with `1 / duration` and `start + duration` finite). */
  readonly duration?: number;
  /** Optional easing of the base value (`easings.cubicOut`, `cubicBezierEasing(…)`, …). */
  readonly ease?: Easing;
}

/** A binding made by {@link Timeline.add}: pass it to {@link Timeline.remove}. */
export interface Binding {
  /** Start time in seconds. */
  readonly start: number;
  /** Duration in seconds. */
  readonly duration: number;
  /** `start + duration`. */
  readonly end: number;
  /** The property or properties written. */
  readonly keys: readonly string[];
  /** `true` until the binding is removed from its timeline. */
  readonly bound: boolean;
}

/**
 * A group of bindings that writes itself with a loop of its own (`@kinema/webgl`'s buffer
 * bindings: instance matrices, attribute arrays), driven by a timeline through
 * {@link Timeline.attach}: each {@link Timeline.seek} calls `group.seek(t)` at the group's place
 * in the binding order. A group's `seek` should allocate nothing and must not throw for a finite
 * `t` (the timeline checks `t`).
 */
export interface TimelineGroup {
  /**
   * Writes the group's values for time `t` (seconds). It may skip values that are settled and
   * were written at the group's previous seek (see the module notes), until `invalidate`.
   */
  seek(t: number): void;
  /** Makes the next `seek` write every value of the group (see {@link Timeline.invalidate}); optional. */
  invalidate?(): void;
  /** The earliest start of the group's bindings, in seconds. */
  readonly start: number;
  /** The latest end of the group's bindings, in seconds. */
  readonly end: number;
  /** What the group writes, for {@link Binding.keys} (e.g. `['instanceMatrix']`). */
  readonly keys: readonly string[];
}

/** Many (stream, target, key) bindings driven together by time (see {@link createTimeline}). */
export interface Timeline {
  /**
   * Binds a pointwise stream to `target[key]` (a number stream), or to `target[keys[k]]` for each
   * component `k` of a numeric tuple stream (`['x', 'y', 'z']` for a `Vec3` stream). Throws when
   * the stream is not pointwise or its value does not fit the keys, when `options` is not an
   * object, `start` is not finite, `duration` is not a finite number > 0 with a finite inverse
   * and a finite end, a key is `"__proto__"`, or the timeline already holds `MAX_SIZE` bindings.
   */
  add(stream: Stream<number>, target: object, key: string, options?: BindingOptions): Binding;
  add(stream: Stream<ArrayLike<number>>, target: object, keys: readonly string[], options?: BindingOptions): Binding;
  /**
   * Binds a stream with a kernel over a product dictionary (`linear` over `structInterp({ pos:
   * vec3Interp, scale: numberInterp })`, `bezier` over a `tupleInterp` of numbers, …) to one key
   * per component of its flat layout (the fields' components concatenated in field order).
   */
  add(stream: Stream<object>, target: object, keys: readonly string[], options?: BindingOptions): Binding;
  /**
   * Adds a group that writes itself (see {@link TimelineGroup}): every later seek calls
   * `group.seek(t)` in binding order. Throws a `TypeError` when `group` has no `seek` function or
   * finite `start` ≤ `end`, or it is already attached to this timeline.
   */
  attach(group: TimelineGroup): Binding;
  /** Removes a binding (the others keep their order); returns `false` if it was not in this timeline. */
  remove(binding: Binding): boolean;
  /** Removes every binding. */
  clear(): void;
  /**
   * Writes every binding's value at time `t` (seconds), skipping settled bindings already written
   * with the same value (see the module notes); allocation-free for kernel streams.
   */
  seek(t: number): void;
  /**
   * Makes the next {@link Timeline.seek} write every binding (and every value of every attached
   * group with an `invalidate`), settled or not: call it after writing a bound property from
   * outside this timeline.
   * @example
   * const tl = createTimeline();
   * const dot = { x: 0 };
   * tl.add(linear(numberInterp, 0, 10), dot, 'x');
   * tl.seek(2);
   * dot.x = 99;
   * tl.seek(3); // settled since the last seek: not rewritten
   * dot.x; // 99
   * tl.invalidate();
   * tl.seek(3);
   * dot.x; // 10
   */
  invalidate(): void;
  /** The time of the latest {@link Timeline.seek} (0 before any). */
  readonly time: number;
  /** The latest end of any binding, in seconds (0 when empty). */
  readonly duration: number;
  /** Number of bindings. */
  readonly size: number;
}

type Target = Record<string, unknown>;

/** The loop of a linear run (see the module notes): writes the `n` bindings of a run at time `t`. */
type RunWriter = (t: number, n: number, R: Float64Array, T: Target[], E: (EasingInPlace | null)[], U: Float64Array, S: Uint8Array, B: Float64Array, F: Uint8Array) => void;

/**
 * Bindings per block of a linear run. A block keeps its earliest start and the latest time from
 * which all its bindings are settled at their end (`B`), and flags (`F`): `BLOCK_START` when every
 * binding of it was last written at u = 0, `BLOCK_END` at u = 1, `BLOCK_SHARED` when one is SHARED.
 * A seek at or before the block's earliest start with `BLOCK_START` set (or at or after its end
 * time with `BLOCK_END`) skips the whole block without reading its records: staggered tweens that
 * have not started or have ended cost nothing, and the bindings keep their order.
 */
const BLOCK = 16;
const BLOCK_START = 1;
const BLOCK_END = 2;
const BLOCK_SHARED = 4;

/**
 * The earliest time from which a binding is settled at its end: the least `e >= end` found with
 * `(e - start) * inv >= 1` (u is non-decreasing in t, both roundings being monotonic), or
 * Infinity when none is found within a few steps up (the block is then never skipped at its end).
 */
function settledEndOf(start: number, inv: number, end: number): number {
  let e = end;
  for (let k = 0; k < 64; k++) {
    if ((e - start) * inv >= 1) return e;
    e = e + Math.abs(e) * 2.220446049250313e-16 + 5e-324;
  }
  return Infinity;
}

/**
 * A binding's settled state, one byte per binding: what it last wrote (`SETTLED_START`: u = 0,
 * `SETTLED_END`: u = 1, `MOVING`: anything else or nothing yet), or'ed with `SHARED` when it must
 * always be written (another binding of the timeline writes one of its keys on the same target).
 * A binding is skipped when its new u is 0 or 1 and equals the state (a `SHARED` state never does).
 */
const SETTLED_START = 0;
const SETTLED_END = 1;
const MOVING = 2;
const SHARED = 4;

/**
 * Consecutive linear bindings with the same keys. A run without eased bindings uses the loop
 * without the easing test; the first eased binding switches it to the eased loop (so bindings that
 * alternate eased and not stay one run: a run of one binding per call would box numbers).
 */
interface LinearRun {
  readonly linear: true;
  readonly signature: string;
  write: RunWriter;
  eased: boolean;
  /** Components per binding. */
  readonly w: number;
  /** Bindings in the run; the record array has room for more (grown by doubling). */
  n: number;
  /**
   * One record of `2 + 2 * w` numbers per binding, read front to back by the loop: the start, the
   * inverse duration, then `a` and `b` of each component (of `linearCoefficientsOf`'s `[a, b, b - a]`:
   * the loop computes `b - a`, the same double, so a record is 8 numbers for a vec3, not 11, and a
   * seek of 10^5 bindings reads 2.4 MB less). One array instead of
   * three parallel ones: the loop reads one stream of memory, and its speed no longer depends on
   * where three separately grown arrays happen to lie (parallel arrays grown by doubling made the
   * loop about 30 % slower than fresh ones).
   */
  R: Float64Array;
  /** The bindings' settled states (see `MOVING`), grown with `R`. */
  S: Uint8Array;
  /** Per block of `BLOCK` bindings: its earliest start and its settled-end time (see `BLOCK`). */
  B: Float64Array;
  /** Per block: `BLOCK_START | BLOCK_END | BLOCK_SHARED` flags. */
  F: Uint8Array;
  readonly T: Target[];
  /** The bindings' easings in their in-place forms (`inPlaceOf`; `null`: none), called on a scratch. */
  readonly E: (EasingInPlace | null)[];
}

function grown(a: Float64Array, size: number): Float64Array {
  const b = new Float64Array(Math.max(size, 2 * a.length));
  b.set(a);
  return b;
}

function grownBytes(a: Uint8Array, size: number): Uint8Array {
  const b = new Uint8Array(Math.max(size, 2 * a.length));
  b.set(a);
  return b;
}

/** Consecutive other bindings, written one by one. */
interface SlotRun {
  readonly linear: false;
  readonly slots: Slot[];
}

/** An attached group (see {@link TimelineGroup}). */
interface GroupRun {
  readonly linear: null;
  readonly group: TimelineGroup;
}

type Run = LinearRun | SlotRun | GroupRun;

/** The binding of an attached group. */
class GroupSlot implements Binding {
  index: number;
  constructor(
    readonly group: TimelineGroup,
    index: number,
  ) {
    this.index = index;
  }
  get start(): number {
    return this.group.start;
  }
  get end(): number {
    return this.group.end;
  }
  get duration(): number {
    return this.group.end - this.group.start;
  }
  get keys(): readonly string[] {
    return this.group.keys;
  }
  get bound(): boolean {
    return this.index >= 0;
  }
}

const writers = new Map<string, RunWriter>();
/** Generated loops kept at most (key sets are few in practice; past this, bindings are written one by one). */
const MAX_GENERATED = 256;
let generated: boolean | undefined;

/**
 * The loop for `keys`, generated once per key set; `undefined` where code generation is off (a
 * Content-Security-Policy) or past `MAX_GENERATED` key sets: those bindings are written one by one.
 */
function runWriter(keys: readonly string[], eased: boolean, signature: string): RunWriter | undefined {
  const known = writers.get(signature);
  if (known) return known;
  const w = keys.length;
  let write: RunWriter | undefined;
  const generate = generated !== false && writers.size < MAX_GENERATED;
  if (generate) {
    const lo: string[] = [];
    const hi: string[] = [];
    keys.forEach((key, k) => {
      const name = JSON.stringify(key);
      const a = `R[r+${2 * k + 2}]`;
      const b = `R[r+${2 * k + 3}]`;
      lo.push(`o[${name}]=${a}+(${b}-${a})*u;`);
      hi.push(`o[${name}]=${b}-(${b}-${a})*s;`);
    });
    // The loop's source, without spaces (it ships in the bundle as a string, which no minifier
    // shrinks): per binding, u = clamp((t - start) * inverse duration, 0, 1) and its settled state
    // c (skip when it is what the binding last wrote), eased if the run is, then lerp.
    // An eased binding calls its easing's in-place form on U: no double crosses the call.
    // Blocks of BLOCK bindings: a settled block already written so is skipped whole (see BLOCK).
    const stride = 2 + 2 * w;
    const body = `"use strict";for(let b=0,j=0;j<n;b++,j+=${BLOCK}){const f=F[b],b0=B[2*b],b1=B[2*b+1];if(f<4&&(f&1&&t<=b0||f&2&&t>=b1))continue;const m=j+${BLOCK}<n?j+${BLOCK}:n;for(let i=j,r=j*${stride};i<m;i++,r+=${stride}){let u=(t-R[r])*R[r+1],c=2;if(u<=0){u=0;c=0}else if(u>=1){u=1;c=1}const p=S[i];if(c<2&&p===c)continue;S[i]=c|p&4;${eased ? 'const e=E[i];if(e){U[0]=u;e(U,1);u=U[0]}' : ''}const o=T[i];if(u<0.5){${lo.join('')}}else{const s=1-u;${hi.join('')}}}F[b]=f&4|(t<=b0?1:0)|(t>=b1?2:0)}`;
    try {
      write = new Function('t', 'n', 'R', 'T', 'E', 'U', 'S', 'B', 'F', body) as RunWriter;
      generated = true;
    } catch {
      generated = false;
    }
  }
  if (write !== undefined) writers.set(signature, write);
  return write;
}

/** Stores a tuple kernel's frame `B[0 .. w - 1]` into `o` by name (see {@link storeFor}). */
type Store = (o: Target, B: Float64Array) => void;

const stores = new Map<string, Store>();

/**
 * The named-store function of a key set, generated once per key set like the run loops (`null`
 * when code generation is off or past the cap): a keyed store through a variable key goes through a
 * generic stub that boxes each number, one allocation per component and frame.
 */
function storeFor(keys: readonly string[]): Store | null {
  const signature = JSON.stringify(keys);
  const known = stores.get(signature);
  if (known) return known;
  if (generated === false || stores.size >= MAX_GENERATED) return null;
  try {
    const body = `"use strict";${keys.map((key, k) => `o[${JSON.stringify(key)}]=B[${k}];`).join('')}`;
    const store = new Function('o', 'B', body) as Store;
    stores.set(signature, store);
    return store;
  } catch {
    generated = false;
    return null;
  }
}

/** One binding; every instance has the same shape so the seek loop stays monomorphic. */
class Slot implements Binding {
  index: number;
  /** The named stores of a tuple binding's keys (`null`: keyed stores). */
  store: Store | null = null;
  /** `ease` in its in-place form (`inPlaceOf`: the library's own, or a loop calling a user's). */
  readonly easeInPlace: EasingInPlace | null;
  readonly inv: number;
  readonly end: number;
  /** Settled state (see `MOVING`) when the slot is written one by one. */
  state = MOVING;
  /** Where a linear run holds this slot's state (`null`: the slot holds it). */
  run: LinearRun | null = null;
  /** This slot's index in `run`. */
  runIndex = 0;
  constructor(
    readonly start: number,
    readonly duration: number,
    readonly ease: Easing | null,
    readonly point: (t: number) => unknown,
    readonly fill: Fill | null,
    readonly kernel: Kernel | null,
    readonly width: number,
    readonly linear: Float64Array | null,
    readonly target: Target,
    readonly key: string,
    readonly keys: readonly string[],
    index: number,
  ) {
    this.index = index;
    this.easeInPlace = ease !== null ? inPlaceOf(ease) : null;
    this.inv = 1 / duration;
    this.end = start + duration;
  }
  get bound(): boolean {
    return this.index >= 0;
  }
}

/**
 * Creates an empty timeline of bindings. Seeking allocates nothing for kernel streams eased or not
 * by the library's easings; a binding eased by a user's own function may box one number per seek
 * where V8 does not inline the call (see the module notes and {@link Easing}).
 * @example
 * const tl = createTimeline();
 * const dots = Array.from({ length: 1000 }, () => ({ x: 0 }));
 * dots.forEach((d, i) => tl.add(linear(numberInterp, 0, 100), d, 'x', { start: i * 0.002, duration: 1 }));
 * tl.seek(0.5);
 * dots[0].x; // 50
 * dots[500].x; // 0 (it starts at 1 s)
 */
export function createTimeline(): Timeline {
  const slots: (Slot | GroupSlot)[] = [];
  // One-value bases and a scratch frame for tuple kernels: reused, so seeking allocates nothing.
  // The library's kernels read a Float64Array (keeping them monomorphic), a user's fill an array.
  const one = new Float64Array(1);
  const oneArray: number[] = [0];
  let scratch = new Float64Array(4);
  // The latest seek's time, in a typed array: a double kept in a closure variable is boxed, one
  // heap number per seek.
  const time = new Float64Array(1);
  // Null after a removal until the next seek rebuilds it.
  let runs: Run[] | null = [];
  // The bindings of each (target, key): a second bound binding of the same pair makes them SHARED.
  let owners = new WeakMap<object, Map<string, Slot[]>>();

  /** Marks `slot` as always written (it shares a key on its target). */
  function share(slot: Slot): void {
    slot.state |= SHARED;
    if (slot.run !== null) {
      slot.run.S[slot.runIndex] = (slot.run.S[slot.runIndex] as number) | SHARED;
      const b = Math.floor(slot.runIndex / BLOCK);
      slot.run.F[b] = (slot.run.F[b] as number) | BLOCK_SHARED;
    }
  }

  function add(stream: Stream<number> | Stream<ArrayLike<number>> | Stream<object>, target: object, keyOrKeys: string | readonly string[], options: BindingOptions = {}): Binding {
    checkStream('Timeline.add', 'stream', stream);
    checkOptions('Timeline.add', options);
    if (slots.length >= MAX_SIZE) throw new RangeError(`Timeline.add: a timeline holds at most MAX_SIZE (${MAX_SIZE}) bindings`);
    // A clip (seconds) binds as its normalized stream, lasting its duration unless told otherwise.
    const normalize = clipNormalizer(stream) as ((c: Clip<unknown>) => Stream<unknown>) | undefined;
    const asClip = normalize ? (stream as unknown as Clip<unknown>) : null;
    const s = (asClip && normalize ? normalize(asClip) : stream) as Stream<number | ArrayLike<number>>;
    if (typeof target !== 'object' || target === null) {
      throw new TypeError(`Timeline.add: target must be an object, got ${show(target)}`);
    }
    const point = s.point;
    if (!point) {
      throw new TypeError('Timeline.add: the stream must be pointwise (made by linear, bezier, … or map, zip, ease of them); seq, loop and other whole-base combinators have no value per time');
    }
    const start = options.start ?? 0;
    const duration = options.duration ?? (asClip ? asClip.duration : 1);
    checkFinite('Timeline.add', 'options.start', start);
    checkFinite('Timeline.add', 'options.duration', duration);
    if (!(duration > 0)) throw new RangeError(`Timeline.add: options.duration must be > 0, got ${show(duration)}`);
    if (!Number.isFinite(1 / duration)) throw new RangeError(`Timeline.add: options.duration ${show(duration)} is too small (1 / duration overflows)`);
    if (!Number.isFinite(start + duration)) {
      throw new RangeError(`Timeline.add: options.start + options.duration must be finite, got ${show(start)} + ${show(duration)}`);
    }
    const ease = options.ease ?? null;
    if (ease !== null) checkFunction('Timeline.add', 'options.ease', ease);
    const probe = point(0);
    let fill: Fill | null = null;
    let width = 0;
    let keys: readonly string[];
    let key = '';
    if (typeof keyOrKeys === 'string') {
      if (typeof probe !== 'number') throw new TypeError(`Timeline.add: a single key needs a number stream, got a frame ${show(probe)}`);
      key = keyOrKeys;
      keys = [key];
    } else {
      if (!Array.isArray(keyOrKeys) || keyOrKeys.length === 0 || keyOrKeys.some((k) => typeof k !== 'string')) {
        throw new TypeError(`Timeline.add: key must be a string or a non-empty array of strings, got ${show(keyOrKeys)}`);
      }
      // A kernel of the keys' width binds whatever its frames are (a struct writes its flat layout).
      const flatWidth = s.fill !== undefined && s.width === keyOrKeys.length;
      if (!flatWidth && (probe === null || typeof probe !== 'object' || probe.length !== keyOrKeys.length)) {
        throw new TypeError(`Timeline.add: keys ${show(keyOrKeys)} need frames of ${keyOrKeys.length} numbers, got ${show(probe)}`);
      }
      keys = keyOrKeys.slice();
      width = keys.length;
      if (s.fill && s.width === width) fill = s.fill;
      if (width > scratch.length) scratch = new Float64Array(width);
    }
    if (keys.includes('__proto__')) throw new TypeError('Timeline.add: the key "__proto__" cannot be written (it would set the prototype)');
    const kernel = fill !== null ? (kernelOf(fill) ?? null) : null;
    const C = s.fill ? linearCoefficientsOf(s.fill) : undefined;
    const linear = C !== undefined && C.length === 3 * keys.length ? C : null;
    const slot = new Slot(start, duration, ease, point, fill, kernel, width, linear, target as Target, key, keys, slots.length);
    boundStreams.set(slot, s);
    if (width > 0 && linear === null) slot.store = storeFor(keys);
    let owned = owners.get(target);
    if (owned === undefined) owners.set(target, (owned = new Map()));
    for (const k of keys) {
      const list = (owned.get(k) ?? []).filter((other) => other.bound);
      if (list.length > 0) {
        for (const other of list) share(other);
        slot.state |= SHARED;
      }
      list.push(slot);
      owned.set(k, list);
    }
    slots.push(slot);
    if (runs !== null) place(runs, slot);
    return slot;
  }

  function attach(group: TimelineGroup): Binding {
    if (typeof group !== 'object' || group === null || typeof (group as { seek?: unknown }).seek !== 'function') {
      throw new TypeError(`Timeline.attach: group must be an object with a seek function, got ${show(group)}`);
    }
    const { start, end } = group;
    if (!Number.isFinite(start) || !Number.isFinite(end) || !(start <= end)) {
      throw new TypeError(`Timeline.attach: group.start and group.end must be finite with start <= end, got ${show(start)} and ${show(end)}`);
    }
    if (slots.some((s) => s instanceof GroupSlot && s.group === group)) throw new TypeError('Timeline.attach: this group is already attached to this timeline');
    if (slots.length >= MAX_SIZE) throw new RangeError(`Timeline.attach: a timeline holds at most MAX_SIZE (${MAX_SIZE}) bindings`);
    const slot = new GroupSlot(group, slots.length);
    slots.push(slot);
    if (runs !== null) place(runs, slot);
    return slot;
  }

  /** Appends `slot` to the plan: to the last run when it fits, else as a new run. */
  function place(plan: Run[], slot: Slot | GroupSlot): void {
    if (slot instanceof GroupSlot) {
      plan.push({ linear: null, group: slot.group });
      return;
    }
    const last = plan[plan.length - 1];
    // A slot placed anew (a rebuilt plan) writes at the next seek.
    slot.state = MOVING | (slot.state & SHARED);
    const eased = slot.ease !== null;
    const signature = JSON.stringify(slot.keys);
    const joins = slot.linear !== null && last !== undefined && last.linear === true && last.signature === signature ? last : null;
    // A run's loop (the eased one once an eased binding joins), or none: written one by one.
    const write = slot.linear === null ? undefined : joins === null || (eased && !joins.eased) ? runWriter(slot.keys, eased || (joins?.eased ?? false), `${eased || joins?.eased ? 'e' : 'p'}${signature}`) : joins.write;
    if (write === undefined) {
      slot.run = null;
      if (last !== undefined && last.linear === false) last.slots.push(slot);
      else plan.push({ linear: false, slots: [slot] });
      return;
    }
    let run: LinearRun;
    if (joins !== null) run = joins;
    else {
      const w = slot.keys.length;
      run = { linear: true, signature, write, eased, w, n: 0, R: new Float64Array(8 * (2 + 2 * w)), S: new Uint8Array(8), B: new Float64Array(2), F: new Uint8Array(1), T: [], E: [] };
      plan.push(run);
    }
    run.write = write;
    if (eased) run.eased = true;
    const stride = 2 + 2 * run.w;
    const j = run.n++;
    const r = stride * j;
    if (r + stride > run.R.length) run.R = grown(run.R, r + stride);
    if (j >= run.S.length) run.S = grownBytes(run.S, j + 1);
    run.S[j] = slot.state;
    slot.run = run;
    slot.runIndex = j;
    const b = Math.floor(j / BLOCK);
    if (2 * b + 2 > run.B.length) run.B = grown(run.B, 2 * b + 2);
    if (b >= run.F.length) run.F = grownBytes(run.F, b + 1);
    if (j % BLOCK === 0) {
      run.B[2 * b] = Infinity;
      run.B[2 * b + 1] = -Infinity;
      run.F[b] = 0;
    }
    if (slot.start < (run.B[2 * b] as number)) run.B[2 * b] = slot.start;
    const settled = settledEndOf(slot.start, slot.inv, slot.end);
    if (settled > (run.B[2 * b + 1] as number)) run.B[2 * b + 1] = settled;
    // The new binding has written nothing yet; a SHARED one is never skipped.
    run.F[b] = ((run.F[b] as number) & BLOCK_SHARED) | ((slot.state & SHARED) !== 0 ? BLOCK_SHARED : 0);
    run.R[r] = slot.start;
    run.R[r + 1] = slot.inv;
    // `[a, b]` per component: the loop computes `b - a` itself, the same double the coefficients
    // hold, and reads a third less memory per binding.
    const C = slot.linear as Float64Array;
    for (let k = 0; k < run.w; k++) {
      run.R[r + 2 + 2 * k] = C[3 * k] as number;
      run.R[r + 3 + 2 * k] = C[3 * k + 1] as number;
    }
    run.T.push(slot.target);
    run.E.push(slot.easeInPlace);
  }

  /** The plan of runs, rebuilt after a removal. */
  function plan(): Run[] {
    if (runs === null) {
      runs = [];
      for (const slot of slots) place(runs, slot);
    }
    return runs;
  }

  function remove(binding: Binding): boolean {
    if (!(binding instanceof Slot) && !(binding instanceof GroupSlot)) return false;
    const i = binding.index;
    if (i < 0 || slots[i] !== binding) return false;
    // Keep the order of the others: a splice is O(n) but removal is rare next to seeking.
    slots.splice(i, 1);
    for (let j = i; j < slots.length; j++) (slots[j] as Slot | GroupSlot).index = j;
    binding.index = -1;
    if (binding instanceof Slot) unshare(binding);
    runs = null;
    return true;
  }

  function clear(): void {
    for (const s of slots) s.index = -1;
    slots.length = 0;
    runs = [];
    owners = new WeakMap();
  }

  /** After `removed` left: a binding that no longer shares any key with another stops being SHARED. */
  function unshare(removed: Slot): void {
    const owned = owners.get(removed.target);
    if (owned === undefined) return;
    const near = new Set<Slot>();
    for (const k of removed.keys) {
      const list = (owned.get(k) ?? []).filter((other) => other.bound);
      owned.set(k, list);
      for (const other of list) near.add(other);
    }
    for (const other of near) {
      if (other.keys.every((k) => (owned.get(k) ?? []).filter((x) => x.bound).length <= 1)) other.state &= ~SHARED;
    }
  }

  function invalidate(): void {
    for (const slot of slots) {
      if (slot instanceof GroupSlot) slot.group.invalidate?.();
      else slot.state = MOVING | (slot.state & SHARED);
    }
    if (runs === null) return;
    for (const run of runs) {
      if (run.linear !== true) continue;
      const S = run.S;
      for (let i = 0; i < run.n; i++) S[i] = MOVING | ((S[i] as number) & SHARED);
      const F = run.F;
      for (let b = 0; b < F.length; b++) F[b] = (F[b] as number) & BLOCK_SHARED;
    }
  }

  function seek(t: number): void {
    checkFinite('Timeline.seek', 't', t);
    time[0] = t;
    for (const run of plan()) {
      if (run.linear) run.write(t, run.n, run.R, run.T, run.E, one, run.S, run.B, run.F);
      else if (run.linear === false) writeSlots(run.slots, t);
      else run.group.seek(t);
    }
  }

  function writeSlots(list: Slot[], t: number): void {
    const n = list.length;
    for (let i = 0; i < n; i++) {
      const s = list[i] as Slot;
      let u = (t - s.start) * s.inv;
      let c = MOVING;
      if (u <= 0) {
        u = 0;
        c = SETTLED_START;
      } else if (u >= 1) {
        u = 1;
        c = SETTLED_END;
      }
      const p = s.state;
      if (c < MOVING && p === c) continue;
      s.state = c | (p & SHARED);
      if (s.easeInPlace !== null) {
        one[0] = u;
        s.easeInPlace(one, 1);
        u = one[0] as number;
      }
      if (s.width === 0) {
        s.target[s.key] = s.point(u);
      } else if (s.kernel !== null) {
        one[0] = u;
        s.kernel(one, scratch, 0, s.width);
        if (s.store !== null) s.store(s.target, scratch);
        else {
          const keys = s.keys;
          for (let k = 0; k < s.width; k++) s.target[keys[k] as string] = scratch[k];
        }
      } else if (s.fill !== null) {
        oneArray[0] = u;
        s.fill(oneArray, scratch, 0, s.width);
        if (s.store !== null) s.store(s.target, scratch);
        else {
          const keys = s.keys;
          for (let k = 0; k < s.width; k++) s.target[keys[k] as string] = scratch[k];
        }
      } else {
        const v = s.point(u) as ArrayLike<number>;
        const keys = s.keys;
        for (let k = 0; k < s.width; k++) s.target[keys[k] as string] = v[k];
      }
    }
  }

  const tl: Timeline = {
    add: add as Timeline['add'],
    attach,
    remove,
    clear,
    seek,
    invalidate,
    get time() {
      return time[0] as number;
    },
    get duration() {
      let d = 0;
      for (const s of slots) if (s.end > d) d = s.end;
      return d;
    },
    get size() {
      return slots.length;
    },
  };
  timelines.set(tl, slots);
  return tl;
}

/** The bindings of each timeline, for {@link timelineDescriber} (what `describe` shows). */
const timelines = new WeakMap<object, readonly (Slot | GroupSlot)[]>();

/**
 * How a timeline made by {@link createTimeline} describes itself, for `describe`
 * (`stream/describe.ts`), else `undefined`. It lives here rather than in a thunk registered by
 * each timeline, so a program that never describes pays nothing for it. Described over seconds:
 * each binding shows its stream from its start to its end.
 */
export function timelineDescriber(x: object): (() => DescribedSpec) | undefined {
  const slots = timelines.get(x);
  if (slots === undefined) return undefined;
  const tl = x as Timeline;
  return () => ({
    kind: 'timeline',
    params: { bindings: slots.length },
    duration: tl.duration,
    // Attached groups (buffer bindings) write themselves: they have no stream to describe.
    children: slots.filter((sl): sl is Slot => sl instanceof Slot).map((sl) => ({
      of: boundStreams.get(sl),
      base: (b: readonly number[]) =>
        b.map((t) => {
          let u = (t - sl.start) * sl.inv;
          u = u <= 0 ? 0 : u >= 1 ? 1 : u;
          return sl.ease !== null ? sl.ease(u) : u;
        }),
      window: [sl.start, sl.end] as const,
    })),
  });
}

/** The stream each binding was added with (for `describe`). */
const boundStreams = new WeakMap<Slot, Stream<unknown>>();
