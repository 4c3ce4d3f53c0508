/**
 * Buffer bindings: streams written straight into GPU-bound arrays by a `createTimeline`, one loop
 * per group, for tens of thousands of objects per frame.
 *
 * - {@link bindInstanceMatrices}: per instance a position, a rotation and a scale stream, composed
 *   into the column-major 4×4 matrix at `instanceMatrix.array[16 i .. 16 i + 15]`, exactly as
 *   `Matrix4.compose` and `InstancedMesh.setMatrixAt` would write it, with no `Matrix4` or
 *   `Object3D` per frame.
 * - {@link bindAttribute}: per item `i` a stream of `itemSize` numbers written at item `i` of any
 *   `BufferAttribute` (or `InterleavedBufferAttribute`): point positions, colours, sizes, …
 * - {@link seekActions}: the frames of a `Player` run that seek a timeline (frame `i` seeks to
 *   `base[i]` seconds), so a timeline plays, pauses and scrubs with the player.
 *
 * Each group is attached to the timeline ({@link Timeline.attach}): every `seek(t)` writes the
 * group's values for `t` at its place in the binding order, then sets `needsUpdate` once on the
 * attribute (and, when the group covers only part of it, adds its update range if that range is
 * not already pending). Timing is the timeline's: item `i` with start `s` and duration `d` shows
 * its streams at `u = clamp((t - s) / d, 0, 1)`, eased if it has an easing.
 *
 * Laws (tested): after `seek(t)`, instance `i`'s matrix equals (as `Float32`) what
 * `setMatrixAt(i, new Matrix4().compose(p, q, s))` writes for the streams' values at `u`: bit for
 * bit for `linear` over a flat dictionary and for `quatSlerp`/`quatSlerpShortest` at `u` = 0 and 1
 * and in the obtuse (renormalised) case; between the ends of an acute slerp each entry is within
 * one `Float32` ulp of it and almost always equal (the loop takes the sine inline, within 8 ulp of
 * `Math.sin` in double, see `sine.ts`; `Math.sin` is a call out of the loop that took half its time
 * at 10^5 instances in Chromium); a curve with a kernel agrees within its kernel's 1e-15;
 * attribute item `i` equals the stream's value at `u` component by component; values not bound
 * hold what the instance had when it was bound.
 *
 * How a seek is fast and allocation-free: at bind time every stream is reduced to numbers in
 * typed arrays: `linear` over a flat dictionary to its `[a, b, b - a]` triples (instance matrices:
 * to its ends `[a, b]`, `b - a` recomputed, the same double), `linear` over core's slerp to its
 * ends, angle and sine (`linearForm`); the loop then evaluates `lerp` and the sine slerp inline and
 * stores into the array directly. An instance matrix group keeps each instance's numbers in one
 * record (24 numbers, read front to back), and an instance before its start or after its end takes
 * no sine (its weights are exactly (1, 0) or (0, 1)). Other streams (curves, `map`ped streams,
 * this package's quaternion dictionaries) are evaluated per item through their kernel into a
 * scratch buffer (allocation-free) or, without a kernel, through `point` (one value per frame).
 * Only a partial group's update range (three.js's `addUpdateRange` pushes a `{ start, count }`
 * object, once per rendered frame) allocates.
 * @module
 */
import { easingInPlace, linearForm, type ActionStream, type EasingInPlace, type Binding, type Easing, type Fill, type Stream, type Timeline, type TimelineGroup, makeStream, type Action } from '@kinema/core';
import { Matrix4, Quaternion, Vector3, type BufferAttribute, type InstancedMesh, type InterleavedBufferAttribute } from 'three';
import { checkStream, show } from './errors.js';
import { sinQuarter } from './sine.js';

/** Timing of one item or instance (as `BindingOptions` from `@kinema/core` of `Timeline.add`). */
export interface ItemTiming {
  /** Seconds at which the item starts (default 0). */
  readonly start?: number;
  /** Seconds from base value 0 to 1 (default 1; > 0, with a finite inverse and end). */
  readonly duration?: number;
  /** Optional easing of the base value. */
  readonly ease?: Easing;
}

/** What one instance of {@link bindInstanceMatrices} shows; a missing stream holds the instance's value at bind time. */
export interface InstanceMotion extends ItemTiming {
  /** Position: `[x, y, z]` or `THREE.Vector3` frames. */
  readonly position?: Stream<readonly [number, number, number] | Vector3>;
  /** Rotation: a core `Quat` (`[w, x, y, z]`) or `THREE.Quaternion` frames. */
  readonly quaternion?: Stream<readonly [number, number, number, number] | Quaternion>;
  /** Scale: `[x, y, z]` or `THREE.Vector3` frames. */
  readonly scale?: Stream<readonly [number, number, number] | Vector3>;
}

/** A three.js value that writes its components into an array (`Vector2/3/4`, `Color`, `Quaternion`). */
export interface ArrayWritable {
  toArray(array: number[], offset?: number): unknown;
}

/**
 * What item `i` of {@link bindAttribute} shows: `itemSize` numbers per frame (a number when
 * `itemSize` is 1, an array, or a three.js value written with its `toArray`).
 */
export interface ItemMotion extends ItemTiming {
  readonly stream: Stream<number> | Stream<ArrayLike<number>> | Stream<ArrayWritable>;
}

/** Which items a buffer binding covers (default: all of the attribute's or mesh's). */
export interface BufferRange {
  /** First item or instance (default 0). */
  readonly first?: number;
  /** Number of items or instances (default: up to the end: `attribute.count` / `mesh.count`). */
  readonly count?: number;
}

/** The attribute a group writes, seen through what it needs. */
interface Sink {
  readonly array: { [i: number]: number; readonly length: number };
  /** Called once per seek: needsUpdate (and the update range of a partial group). */
  readonly touch: () => void;
}

// ---------------------------------------------------------------------------------------------
// Checks (bind time only)

function checkIndexRange(fn: string, range: BufferRange | undefined, total: number): { first: number; count: number } {
  if (range === undefined) return { first: 0, count: total };
  if (typeof range !== 'object' || range === null) throw new TypeError(`${fn}: options must be an object, got ${show(range)}`);
  const first = range.first ?? 0;
  if (typeof first !== 'number' || !Number.isInteger(first) || first < 0 || first > total) {
    throw new RangeError(`${fn}: options.first must be an integer in [0, ${total}], got ${show(first)}`);
  }
  const count = range.count ?? total - first;
  if (typeof count !== 'number' || !Number.isInteger(count) || count < 0 || first + count > total) {
    throw new RangeError(`${fn}: options.count must be an integer in [0, ${total - first}] (first ${first} of ${total}), got ${show(count)}`);
  }
  return { first, count };
}

function checkTimeline(fn: string, timeline: unknown): asserts timeline is Timeline {
  if (typeof timeline !== 'object' || timeline === null || typeof (timeline as { attach?: unknown }).attach !== 'function') {
    throw new TypeError(`${fn}: timeline must be a Timeline (from createTimeline), got ${show(timeline)}`);
  }
}

function checkFunctionArg(fn: string, name: string, f: unknown): asserts f is (i: number) => unknown {
  if (typeof f !== 'function') throw new TypeError(`${fn}: ${name} must be a function of the item index, got ${show(f)}`);
}

/** Reads and checks one item's timing (the checks of `Timeline.add`). */
function timingOf(fn: string, i: number, m: ItemTiming): { start: number; inv: number; end: number; ease: Easing | null } {
  const start = m.start ?? 0;
  const duration = m.duration ?? 1;
  if (typeof start !== 'number' || !Number.isFinite(start)) throw new RangeError(`${fn}: item ${i}: start must be a finite number, got ${show(start)}`);
  if (typeof duration !== 'number' || !(duration > 0) || !Number.isFinite(duration)) {
    throw new RangeError(`${fn}: item ${i}: duration must be a finite number > 0, got ${show(duration)}`);
  }
  const inv = 1 / duration;
  if (!Number.isFinite(inv)) throw new RangeError(`${fn}: item ${i}: duration ${show(duration)} is too small (1 / duration overflows)`);
  const end = start + duration;
  if (!Number.isFinite(end)) throw new RangeError(`${fn}: item ${i}: start + duration must be finite, got ${show(start)} + ${show(duration)}`);
  const ease = m.ease ?? null;
  if (ease !== null && typeof ease !== 'function') throw new TypeError(`${fn}: item ${i}: ease must be a function, got ${show(ease)}`);
  return { start, inv, end, ease };
}

function isVector3(v: unknown): v is Vector3 {
  return typeof v === 'object' && v !== null && (v as { isVector3?: unknown }).isVector3 === true;
}

function isQuaternion(v: unknown): v is Quaternion {
  return typeof v === 'object' && v !== null && (v as { isQuaternion?: unknown }).isQuaternion === true;
}

function isNumbers(v: unknown, n: number): v is ArrayLike<number> {
  if ((!Array.isArray(v) && !ArrayBuffer.isView(v)) || (v as ArrayLike<unknown>).length !== n) return false;
  for (let k = 0; k < n; k++) if (typeof (v as ArrayLike<unknown>)[k] !== 'number') return false;
  return true;
}

/** A pointwise stream's `point`, or a `TypeError` naming `fn`. */
function pointOf(fn: string, what: string, stream: unknown): (u: number) => unknown {
  checkStream(fn, what, stream);
  const point = (stream as Stream<unknown>).point;
  if (typeof point !== 'function') {
    throw new TypeError(`${fn}: ${what} must be pointwise (made by linear, bezier, … or map, zip, ease of them); seq, loop and other whole-base combinators have no value per time`);
  }
  return point;
}

// ---------------------------------------------------------------------------------------------
// Generic channels: per-item evaluation for streams without a closed form

/**
 * Evaluates a channel at `U[0]` into `out[0 .. width - 1]` (allocation-free when the stream has a
 * kernel). The base value travels in `U`, not as an argument: a number passed to a call the
 * compiler does not inline is boxed (an allocation per item and frame).
 */
type Channel = (out: Float64Array) => void;

const U = /* @__PURE__ */ new Float64Array(1);
/**
 * The eased loops' scratch: a library easing maps `EU[0]` through its in-place form
 * (`easingInPlace`), so no double crosses the call and nothing is boxed when V8 does not inline it.
 */
const EU = /* @__PURE__ */ new Float64Array(1);

/**
 * Settled states of a group's items, as a timeline's (see `@kinema/core`'s timeline notes): what
 * an item last wrote (`SETTLED_START`: u = 0, `SETTLED_END`: u = 1, `MOVING`: other or nothing
 * yet), or'ed with `SHARED` when another group writes the same elements (then never skipped).
 */
const SETTLED_START = 0;
const SETTLED_END = 1;
const MOVING = 2;
const SHARED = 4;

/** The elements `[from, to)` of an array that a live group writes, and that group's states. */
interface WrittenRange {
  readonly from: number;
  readonly to: number;
  readonly states: WeakRef<Uint8Array>;
}

/**
 * The element ranges bound by each live group, per written array: groups whose ranges overlap are
 * SHARED. Held weakly (a dropped timeline's groups leave the list at the next bind).
 */
const writers = /* @__PURE__ */ new WeakMap<object, WrittenRange[]>();

/**
 * The settled states of `n` items of a group writing elements `[from, to)` of `array`, marked
 * SHARED (for good) when another live group writes any of those elements.
 */
function statesOf(array: object, from: number, to: number, n: number): Uint8Array {
  const S = new Uint8Array(n).fill(MOVING);
  const live: WrittenRange[] = [];
  for (const other of writers.get(array) ?? []) {
    const T = other.states.deref();
    if (T === undefined) continue;
    live.push(other);
    if (!(other.from < to && from < other.to)) continue;
    for (let j = 0; j < T.length; j++) T[j] = (T[j] as number) | SHARED;
    S.fill(MOVING | SHARED);
  }
  if (to > from) live.push({ from, to, states: new WeakRef(S) });
  writers.set(array, live);
  return S;
}

/**
 * Items per block of a group's loop. Each block keeps its earliest start and the time from which
 * all its items are settled at their end, and flags: `BLOCK_START` when every item of it was last
 * written at u = 0, `BLOCK_END` at u = 1 (never set in a SHARED group). A seek at or before the
 * block's start with `BLOCK_START` (or at or after its end time with `BLOCK_END`) skips the block
 * without reading its records.
 */
const BLOCK = 16;
const BLOCK_START = 1;
const BLOCK_END = 2;

/**
 * Block bounds and flags for `n` items whose starts and inverse durations are `TI[2j]`,
 * `TI[2j + 1]`. The end time of an item is the least `e >= start + 1 / inv` found with
 * `(e - start) * inv >= 1` (u is non-decreasing in t), else Infinity.
 */
function blocksOf(TI: Float64Array, n: number): { bounds: Float64Array; flags: Uint8Array } {
  const nb = Math.ceil(n / BLOCK);
  const bounds = new Float64Array(2 * nb);
  for (let b = 0; b < nb; b++) {
    let lo = Infinity, hi = -Infinity;
    for (let j = b * BLOCK; j < Math.min(n, (b + 1) * BLOCK); j++) {
      const s = TI[2 * j] as number, inv = TI[2 * j + 1] as number;
      let e = s + 1 / inv;
      let k = 0;
      for (; k < 64 && !((e - s) * inv >= 1); k++) e = e + Math.abs(e) * 2.220446049250313e-16 + 5e-324;
      if (k === 64) e = Infinity;
      if (s < lo) lo = s;
      if (e > hi) hi = e;
    }
    bounds[2 * b] = lo;
    bounds[2 * b + 1] = hi;
  }
  return { bounds, flags: new Uint8Array(nb) };
}

/** Makes every item of `S` write at the next seek (keeping SHARED). */
function invalidateStates(S: Uint8Array): void {
  for (let j = 0; j < S.length; j++) S[j] = MOVING | ((S[j] as number) & SHARED);
}
const oneBase: number[] = [0];

/** {@link ArrayWritable} as called here (three.js's `toArray` writes any array-like). */
interface ToArray {
  toArray(array: Float64Array, offset?: number): unknown;
}

function hasToArray(v: unknown): v is ToArray {
  return typeof v === 'object' && v !== null && typeof (v as { toArray?: unknown }).toArray === 'function' && !Array.isArray(v) && !ArrayBuffer.isView(v);
}

/** The number of components a frame has: 1 for a number, its length, or what its `toArray` writes. */
function widthOf(v: unknown): number {
  if (typeof v === 'number') return 1;
  if (hasToArray(v)) {
    const probe = new Float64Array(16).fill(NaN);
    v.toArray(probe);
    let n = 0;
    while (n < 16 && !Number.isNaN(probe[n])) n++;
    return n;
  }
  if (Array.isArray(v) || ArrayBuffer.isView(v)) {
    const a = v as ArrayLike<unknown>;
    for (let k = 0; k < a.length; k++) if (typeof a[k] !== 'number') return -1;
    return a.length;
  }
  return -1;
}

/**
 * A channel of `width` numbers. For array frames and kernels, `order` maps output component k to
 * the frame's component: `out[k] = frame[order[k]]` (a Quat `[w, x, y, z]` written as
 * `[x, y, z, w]`); a three.js value writes itself with `toArray` (its own component order).
 */
function channelOf(stream: Stream<unknown>, point: (u: number) => unknown, width: number, order: readonly number[]): Channel {
  const fill: Fill | undefined = stream.fill;
  if (fill !== undefined && stream.width === width) {
    const buf = new Float64Array(width);
    return (out) => {
      oneBase[0] = U[0] as number;
      fill(oneBase, buf, 0, width);
      for (let k = 0; k < width; k++) out[k] = buf[order[k] as number] as number;
    };
  }
  return (out) => {
    const v = point(U[0] as number);
    if (typeof v === 'number') out[0] = v;
    else if (hasToArray(v)) v.toArray(out);
    else for (let k = 0; k < width; k++) out[k] = (v as ArrayLike<number>)[order[k] as number] as number;
  };
}

const XYZ = [0, 1, 2] as const;
const QUAT_WXYZ_TO_XYZW = [1, 2, 3, 0] as const;
const XYZW = [0, 1, 2, 3] as const;

// ---------------------------------------------------------------------------------------------
// Instance matrices

/** Numbers per instance in the seek loop's record (see `bindInstanceMatrices`). */
const R_STRIDE = 22;
/** Flags of an instance: an easing, quatSlerp's renormalised (obtuse) case, a channel without a closed form. */
const F_EASED = 1;
const F_RENORM = 2;
const F_GENERIC = 4;

/**
 * Binds every instance `i` in `[first, first + count)` of `mesh` to `motion(i)` (a position, a
 * rotation and a scale stream, each optional, and the instance's timing) and attaches the group
 * to `timeline`: each `timeline.seek(t)` composes the 4×4 matrices straight into
 * `mesh.instanceMatrix.array` (column-major, 16 numbers per instance, as `Matrix4.compose`) and
 * sets `mesh.instanceMatrix.needsUpdate` when it wrote any. An instance that is settled (before
 * its start or past its end) and was so at the group's previous seek is not rewritten, as the
 * timeline's own bindings (see `Timeline.invalidate` after writing its matrices yourself); groups
 * whose instances overlap on one mesh are always written. A missing stream holds the instance's position,
 * rotation or scale at bind time (`getMatrixAt` + `decompose`). Returns the group's binding
 * (`timeline.remove(binding)` detaches it).
 *
 * Fastest: `linear(vec3Interp | vector3Interp, …)` positions and scales and
 * `linear(quatSlerp | quatSlerpShortest, …)` rotations; any other pointwise stream works through
 * its kernel or `point` (see the module notes). Where Kinema differs from three.js on purpose:
 * between the ends of an acute slerp the loop takes its sine inline rather than calling
 * `Math.sin`, so a matrix entry can differ from `setMatrixAt(i, compose(…))` by one `Float32` ulp
 * (rarely: the sine is within 8 ulp of double).
 *
 * Throws (at bind time, naming `bindInstanceMatrices` and the value) when `timeline` is not a
 * timeline, `mesh` not an `InstancedMesh`, `motion` not a function, `options.first`/`count` out
 * of range, or an instance's motion is not an object, a stream is not pointwise or its frames
 * are not of the right shape, or its timing is bad.
 * @example
 * const tl = createTimeline();
 * const mesh = new InstancedMesh(new BoxGeometry(), new MeshBasicMaterial(), 2);
 * bindInstanceMatrices(tl, mesh, (i) => ({ position: linear(vec3Interp, [0, 0, 0], [10, i, 0]), start: 0, duration: 2 }));
 * tl.seek(1);
 * mesh.instanceMatrix.array[12]; // 5
 * mesh.instanceMatrix.array[16 + 13]; // 0.5
 */
export function bindInstanceMatrices(timeline: Timeline, mesh: InstancedMesh, motion: (i: number) => InstanceMotion, options?: BufferRange): Binding {
  const fn = 'bindInstanceMatrices';
  checkTimeline(fn, timeline);
  if (typeof mesh !== 'object' || mesh === null || (mesh as { isInstancedMesh?: unknown }).isInstancedMesh !== true) {
    throw new TypeError(`${fn}: mesh must be a THREE.InstancedMesh, got ${show(mesh)}`);
  }
  checkFunctionArg(fn, 'motion', motion);
  const attribute = mesh.instanceMatrix;
  const { first, count } = checkIndexRange(fn, options, mesh.count);
  const N = count;
  // One record of R_STRIDE numbers per instance, read front to back by the seek loop (one stream
  // of memory instead of five): start, inverse duration, the position and scale ends per
  // component (`[ax, bx, ay, by, az, bz]`; `b - a` is recomputed, the same double `lerp` uses),
  // the slerp ends in three.js order (px, py, pz, pw, qx, qy, qz, qw), theta and sin theta.
  // F holds the rare cases per instance (renormalised slerp, an easing, a stream without a closed
  // form), so the common instance costs one test of F.
  const R = new Float64Array(R_STRIDE * N);
  const TI = new Float64Array(2 * N);
  const F = new Uint8Array(N);
  const E: (Easing | null)[] = new Array<Easing | null>(N).fill(null);
  // The in-place forms of the library's easings (`easingInPlace`, called on `EU`); `null` for a user's easing.
  const A: (EasingInPlace | null)[] = new Array<EasingInPlace | null>(N).fill(null);
  const G: ({ p: Channel | null; q: Channel | null; s: Channel | null } | undefined)[] = new Array(N);
  let start = Infinity;
  let end = -Infinity;
  const m = new Matrix4();
  const p0 = new Vector3();
  const q0 = new Quaternion();
  const s0 = new Vector3();
  for (let j = 0; j < N; j++) {
    const i = first + j;
    const mo: unknown = motion(i);
    if (typeof mo !== 'object' || mo === null) throw new TypeError(`${fn}: motion(${i}) must be an object { position?, quaternion?, scale?, start?, duration?, ease? }, got ${show(mo)}`);
    const mi = mo as InstanceMotion;
    const timing = timingOf(fn, i, mi);
    const r = R_STRIDE * j;
    TI[2 * j] = timing.start;
    TI[2 * j + 1] = timing.inv;
    E[j] = timing.ease;
    A[j] = timing.ease !== null ? (easingInPlace(timing.ease) ?? null) : null;
    let flags = timing.ease !== null ? F_EASED : 0;
    if (timing.start < start) start = timing.start;
    if (timing.end > end) end = timing.end;
    mesh.getMatrixAt(i, m);
    m.decompose(p0, q0, s0);
    const vec = (name: 'position' | 'scale', c: number, hold: Vector3): Channel | null => {
      const stream = mi[name];
      if (stream === undefined) {
        R[c] = R[c + 1] = hold.x;
        R[c + 2] = R[c + 3] = hold.y;
        R[c + 4] = R[c + 5] = hold.z;
        return null;
      }
      const point = pointOf(fn, `motion(${i}).${name}`, stream);
      const probe = point(0);
      if (!isVector3(probe) && !isNumbers(probe, 3)) throw new TypeError(`${fn}: motion(${i}).${name} must have [x, y, z] or THREE.Vector3 frames, got ${show(probe)}`);
      const form = linearForm(stream);
      if (form !== undefined && form.kind === 'lerp' && form.width === 3) {
        const k = form.coefficients;
        for (let d = 0; d < 3; d++) {
          const a = k[3 * d] as number, b = k[3 * d + 1] as number;
          // The kernel's d is b - a; a coefficient triple that is not (a, b, b - a) stays generic.
          if (!Object.is(k[3 * d + 2], b - a)) return channelOf(stream as Stream<unknown>, point, 3, XYZ);
          R[c + 2 * d] = a;
          R[c + 2 * d + 1] = b;
        }
        return null;
      }
      return channelOf(stream as Stream<unknown>, point, 3, XYZ);
    };
    const gp = vec('position', r, p0);
    const gs = vec('scale', r + 6, s0);
    let gq: Channel | null = null;
    const qs = mi.quaternion;
    const o = r + 12;
    if (qs === undefined) {
      // Held: both ends are the held value and theta = 0 marks it (the seek loop takes weights (1, 0)).
      R[o] = R[o + 4] = q0.x;
      R[o + 1] = R[o + 5] = q0.y;
      R[o + 2] = R[o + 6] = q0.z;
      R[o + 3] = R[o + 7] = q0.w;
      R[o + 8] = 0;
      R[o + 9] = 1;
    } else {
      const point = pointOf(fn, `motion(${i}).quaternion`, qs);
      const probe = point(0);
      const three = isQuaternion(probe);
      if (!three && !isNumbers(probe, 4)) throw new TypeError(`${fn}: motion(${i}).quaternion must have Quat [w, x, y, z] or THREE.Quaternion frames, got ${show(probe)}`);
      const form = three ? undefined : linearForm(qs);
      if (form !== undefined && form.kind === 'slerp' && (form.regime === 'sine' || form.regime === 'sine-renormalised')) {
        const f = form.from, t = form.to;
        R[o] = f[1] as number;
        R[o + 1] = f[2] as number;
        R[o + 2] = f[3] as number;
        R[o + 3] = f[0] as number;
        R[o + 4] = t[1] as number;
        R[o + 5] = t[2] as number;
        R[o + 6] = t[3] as number;
        R[o + 7] = t[0] as number;
        R[o + 8] = form.theta;
        R[o + 9] = form.sinTheta;
        if (form.regime === 'sine-renormalised') flags |= F_RENORM;
      } else {
        gq = channelOf(qs as Stream<unknown>, point, 4, three ? XYZW : QUAT_WXYZ_TO_XYZW);
        R[o + 9] = 1;
      }
    }
    if (gp !== null || gq !== null || gs !== null) {
      G[j] = { p: gp, q: gq, s: gs };
      flags |= F_GENERIC;
    }
    F[j] = flags;
  }
  const array = attribute.array as Float32Array;
  const touch = touchOf(attribute, 16 * first, 16 * count, 16 * mesh.count);
  const tmp = new Float64Array(4);
  const offset = 16 * first;
  const S = statesOf(array, offset, offset + 16 * N, N);
  const { bounds: BB, flags: BF } = blocksOf(TI, N);

  const seek = (t: number): void => {
    const M = array;
    let wrote = false;
    for (let b = 0, j0 = 0; j0 < N; b++, j0 += BLOCK) {
      // A block of settled instances all written so at an earlier seek: skipped whole.
      const bf = BF[b] as number, b0 = BB[2 * b] as number, b1 = BB[2 * b + 1] as number;
      if (((bf & BLOCK_START) !== 0 && t <= b0) || ((bf & BLOCK_END) !== 0 && t >= b1)) continue;
      const j1 = j0 + BLOCK < N ? j0 + BLOCK : N;
      for (let j = j0, r = j0 * R_STRIDE, k = offset + 16 * j0; j < j1; j++, r += R_STRIDE, k += 16) {
        let u = (t - (TI[2 * j] as number)) * (TI[2 * j + 1] as number);
        // Settled (u clamped to 0 or 1) and written so at the last seek: the matrix is already there.
        let c = MOVING;
        if (u <= 0) {
          u = 0;
          c = SETTLED_START;
        } else if (u >= 1) {
          u = 1;
          c = SETTLED_END;
        }
        const p = S[j] as number;
        if (c < MOVING && p === c) continue;
        S[j] = c | (p & SHARED);
        wrote = true;
        const flags = F[j] as number;
        if ((flags & F_EASED) !== 0) {
          const a = A[j] as EasingInPlace | null;
          if (a !== null) {
            EU[0] = u;
            a(EU, 1);
            u = EU[0] as number;
          } else u = (E[j] as Easing)(u);
        }
        const su = 1 - u;
        const ax = R[r] as number, bx = R[r + 1] as number;
        const ay = R[r + 2] as number, by = R[r + 3] as number;
        const az = R[r + 4] as number, bz = R[r + 5] as number;
        const fx = R[r + 6] as number, gx = R[r + 7] as number;
        const fy = R[r + 8] as number, gy = R[r + 9] as number;
        const fz = R[r + 10] as number, gz = R[r + 11] as number;
        let px: number, py: number, pz: number, sx: number, sy: number, sz: number;
        if (u < 0.5) {
          px = ax + (bx - ax) * u;
          py = ay + (by - ay) * u;
          pz = az + (bz - az) * u;
          sx = fx + (gx - fx) * u;
          sy = fy + (gy - fy) * u;
          sz = fz + (gz - fz) * u;
        } else {
          px = bx - (bx - ax) * su;
          py = by - (by - ay) * su;
          pz = bz - (bz - az) * su;
          sx = gx - (gx - fx) * su;
          sy = gy - (gy - fy) * su;
          sz = gz - (gz - fz) * su;
        }
        const theta = R[r + 20] as number;
        const st = R[r + 21] as number;
        // At u = 0 and u = 1 (an instance before its start or after its end) the sine weights are
        // exactly (1, 0) and (0, 1): sin θ / sin θ is 1 and sin 0 is 0, so no sine is taken.
        let wa: number, wb: number;
        if (theta === 0 || u === 0) {
          wa = 1;
          wb = 0;
        } else if (u === 1) {
          wa = 0;
          wb = 1;
        } else if ((flags & F_RENORM) === 0 && u > 0 && u < 1) {
          // The acute case (θ ≤ π/2) inside the interval, so both angles lie in [0, π/2]: the sine
          // inline. An easing that overshoots (u outside [0, 1]) takes Math.sin.
          const is = 1 / st;
          wa = sinQuarter(su * theta) * is;
          wb = sinQuarter(u * theta) * is;
        } else {
          wa = Math.sin(su * theta) / st;
          wb = Math.sin(u * theta) / st;
        }
        let x = wa * (R[r + 12] as number) + wb * (R[r + 16] as number);
        let y = wa * (R[r + 13] as number) + wb * (R[r + 17] as number);
        let z = wa * (R[r + 14] as number) + wb * (R[r + 18] as number);
        let w = wa * (R[r + 15] as number) + wb * (R[r + 19] as number);
        if (flags > F_EASED) {
          if ((flags & F_RENORM) !== 0 && u !== 0 && u !== 1) {
            // quatSlerp's obtuse case: its `qnormalize` (a division per component, as core's kernel).
            const len = Math.sqrt(w * w + x * x + y * y + z * z);
            w /= len;
            x /= len;
            y /= len;
            z /= len;
          }
          const g = G[j];
          if (g !== undefined) {
            if (g.p !== null) {
              U[0] = u;
              g.p(tmp);
              px = tmp[0] as number;
              py = tmp[1] as number;
              pz = tmp[2] as number;
            }
            if (g.s !== null) {
              U[0] = u;
              g.s(tmp);
              sx = tmp[0] as number;
              sy = tmp[1] as number;
              sz = tmp[2] as number;
            }
            if (g.q !== null) {
              U[0] = u;
              g.q(tmp);
              x = tmp[0] as number;
              y = tmp[1] as number;
              z = tmp[2] as number;
              w = tmp[3] as number;
            }
          }
        }
        // Matrix4.compose, term for term.
        const x2 = x + x, y2 = y + y, z2 = z + z;
        const xx = x * x2, xy = x * y2, xz = x * z2;
        const yy = y * y2, yz = y * z2, zz = z * z2;
        const wx = w * x2, wy = w * y2, wz = w * z2;
        M[k] = (1 - (yy + zz)) * sx;
        M[k + 1] = (xy + wz) * sx;
        M[k + 2] = (xz - wy) * sx;
        M[k + 3] = 0;
        M[k + 4] = (xy - wz) * sy;
        M[k + 5] = (1 - (xx + zz)) * sy;
        M[k + 6] = (yz + wx) * sy;
        M[k + 7] = 0;
        M[k + 8] = (xz + wy) * sz;
        M[k + 9] = (yz - wx) * sz;
        M[k + 10] = (1 - (xx + yy)) * sz;
        M[k + 11] = 0;
        M[k + 12] = px;
        M[k + 13] = py;
        M[k + 14] = pz;
        M[k + 15] = 1;
      }
      BF[b] = ((S[j0] as number) & SHARED) !== 0 ? 0 : (t <= b0 ? BLOCK_START : 0) | (t >= b1 ? BLOCK_END : 0);
    }
    if (wrote) touch();
  };
  const invalidate = (): void => {
    invalidateStates(S);
    BF.fill(0);
  };
  return timeline.attach(groupOf(seek, invalidate, N === 0 ? 0 : start, N === 0 ? 0 : end, ['instanceMatrix']));
}

function groupOf(seek: (t: number) => void, invalidate: () => void, start: number, end: number, keys: readonly string[]): TimelineGroup {
  return { seek, invalidate, start, end, keys };
}

/**
 * The once-per-seek upload request of a group writing `count` numbers from `offset` of an array of
 * `total`: `needsUpdate = true`, plus the update range when the group covers only part of it.
 */
function touchOf(attribute: BufferAttribute | InterleavedBufferAttribute, offset: number, count: number, total: number): () => void {
  const target: { needsUpdate: boolean; updateRanges: { start: number; count: number }[]; addUpdateRange(start: number, count: number): void } =
    (attribute as InterleavedBufferAttribute).isInterleavedBufferAttribute === true ? (attribute as InterleavedBufferAttribute).data : (attribute as BufferAttribute);
  if (offset === 0 && count >= total) {
    return () => {
      target.needsUpdate = true;
    };
  }
  return () => {
    const ranges = target.updateRanges;
    let pending = false;
    for (let r = 0; r < ranges.length; r++) {
      const range = ranges[r] as { start: number; count: number };
      if (range.start === offset && range.count === count) {
        pending = true;
        break;
      }
    }
    if (!pending) target.addUpdateRange(offset, count);
    target.needsUpdate = true;
  };
}

// ---------------------------------------------------------------------------------------------
// Attributes

/**
 * Binds every item `i` in `[first, first + count)` of `attribute` to `item(i)` (a stream of
 * `itemSize` numbers per frame, or of numbers when `itemSize` is 1, and the item's timing) and
 * attaches the group to `timeline`: each `timeline.seek(t)` writes item `i`'s value at
 * `array[i * itemSize + k]` (an interleaved attribute: at its stride and offset) and sets
 * `needsUpdate` (on the interleaved buffer for an interleaved attribute) when it wrote any. Settled
 * items already written so are skipped, as in {@link bindInstanceMatrices}. Colours: a
 * `colorInterp` stream writes working-space `[r, g, b]` (three.js's colour-attribute layout).
 * Returns the group's binding (`timeline.remove(binding)` detaches it).
 *
 * Throws (at bind time, naming `bindAttribute` and the value) when `timeline` is not a timeline,
 * `attribute` not a `BufferAttribute` or is `normalized` (integer arrays read as 0..1: bind a
 * float attribute), `item` not a function, the range is out of bounds, or an item's stream is not
 * pointwise, its frames do not have `itemSize` numbers, or its timing is bad.
 * @example
 * const tl = createTimeline();
 * const points = new BufferAttribute(new Float32Array(6), 3);
 * bindAttribute(tl, points, (i) => ({ stream: linear(vec3Interp, [0, 0, 0], [2, 4, 8 * i]) }));
 * tl.seek(0.5);
 * Array.from(points.array); // [1, 2, 0, 1, 2, 4]
 * points.version; // 1
 */
export function bindAttribute(timeline: Timeline, attribute: BufferAttribute | InterleavedBufferAttribute, item: (i: number) => ItemMotion, options?: BufferRange): Binding {
  const fn = 'bindAttribute';
  checkTimeline(fn, timeline);
  const a = attribute as Partial<BufferAttribute> & Partial<InterleavedBufferAttribute>;
  const interleaved = typeof a === 'object' && a !== null && a.isInterleavedBufferAttribute === true;
  if (typeof a !== 'object' || a === null || (a.isBufferAttribute !== true && !interleaved)) {
    throw new TypeError(`${fn}: attribute must be a THREE.BufferAttribute or InterleavedBufferAttribute, got ${show(attribute)}`);
  }
  if (a.normalized === true) throw new TypeError(`${fn}: attribute is normalized (an integer array read as 0..1); bind a float attribute instead, got itemSize ${show(a.itemSize)} normalized true`);
  checkFunctionArg(fn, 'item', item);
  const w = a.itemSize as number;
  const total = a.count as number;
  const { first, count } = checkIndexRange(fn, options, total);
  const array = (interleaved ? (a.data as InterleavedBufferAttribute['data']).array : a.array) as Float32Array;
  const stride = interleaved ? (a.data as InterleavedBufferAttribute['data']).stride : w;
  const base = interleaved ? (a.offset as number) : 0;
  const N = count;
  const T0 = new Float64Array(N);
  const I = new Float64Array(N);
  const E: (Easing | null)[] = new Array<Easing | null>(N).fill(null);
  const A: (EasingInPlace | null)[] = new Array<EasingInPlace | null>(N).fill(null);
  let eased = false;
  const C = new Float64Array(3 * w * N);
  const G: (Channel | undefined)[] = new Array(N);
  let generic = 0;
  let start = Infinity;
  let end = -Infinity;
  const order = Array.from({ length: w }, (_, k) => k);
  for (let j = 0; j < N; j++) {
    const i = first + j;
    const mo: unknown = item(i);
    if (typeof mo !== 'object' || mo === null) throw new TypeError(`${fn}: item(${i}) must be an object { stream, start?, duration?, ease? }, got ${show(mo)}`);
    const mi = mo as ItemMotion;
    const timing = timingOf(fn, i, mi);
    T0[j] = timing.start;
    I[j] = timing.inv;
    E[j] = timing.ease;
    if (timing.ease !== null) {
      eased = true;
      A[j] = easingInPlace(timing.ease) ?? null;
    }
    if (timing.start < start) start = timing.start;
    if (timing.end > end) end = timing.end;
    const point = pointOf(fn, `item(${i}).stream`, mi.stream);
    const probe = point(0);
    if (widthOf(probe) !== w) {
      throw new TypeError(`${fn}: item(${i}).stream must have frames of ${w === 1 ? 'one number' : `${w} numbers (or a three.js value of ${w} components)`} (the attribute's itemSize), got ${show(probe)}`);
    }
    const form = linearForm(mi.stream);
    if (form !== undefined && form.kind === 'lerp' && form.width === w) C.set(form.coefficients, 3 * w * j);
    else {
      G[j] = channelOf(mi.stream as Stream<unknown>, point, w, order);
      generic++;
    }
  }
  const touch = touchOf(attribute, interleaved ? 0 : first * w, interleaved ? (a.data as InterleavedBufferAttribute['data']).array.length : count * w, interleaved ? (a.data as InterleavedBufferAttribute['data']).array.length : total * w);
  const tmp = new Float64Array(w);
  const from = base + first * stride;
  const S = statesOf(array, from, from + (N === 0 ? 0 : (N - 1) * stride + w), N);
  const writeGeneric = (j: number, o: number): void => {
    (G[j] as Channel)(tmp);
    for (let k = 0; k < w; k++) array[o + k] = tmp[k] as number;
  };
  // One loop per width (1 to 4), so each is monomorphic with its stores unrolled.
  let seek: (t: number) => void;
  if (w === 3) {
    seek = (t) => {
      let wrote = false;
      for (let j = 0, o = base + first * stride; j < N; j++, o += stride) {
        let u = (t - (T0[j] as number)) * (I[j] as number);
        let state = MOVING;
        if (u <= 0) {
          u = 0;
          state = SETTLED_START;
        } else if (u >= 1) {
          u = 1;
          state = SETTLED_END;
        }
        const p = S[j] as number;
        if (state < MOVING && p === state) continue;
        S[j] = state | (p & SHARED);
        wrote = true;
        if (eased) {
          const a = A[j] as EasingInPlace | null;
          if (a !== null) {
            EU[0] = u;
            a(EU, 1);
            u = EU[0] as number;
          } else {
            const e = E[j] as Easing | null;
            if (e !== null) u = e(u);
          }
        }
        if (generic !== 0 && G[j] !== undefined) {
          U[0] = u;
          writeGeneric(j, o);
          continue;
        }
        const c = 9 * j;
        if (u < 0.5) {
          array[o] = (C[c] as number) + (C[c + 2] as number) * u;
          array[o + 1] = (C[c + 3] as number) + (C[c + 5] as number) * u;
          array[o + 2] = (C[c + 6] as number) + (C[c + 8] as number) * u;
        } else {
          const s = 1 - u;
          array[o] = (C[c + 1] as number) - (C[c + 2] as number) * s;
          array[o + 1] = (C[c + 4] as number) - (C[c + 5] as number) * s;
          array[o + 2] = (C[c + 7] as number) - (C[c + 8] as number) * s;
        }
      }
      if (wrote) touch();
    };
  } else {
    seek = (t) => {
      let wrote = false;
      for (let j = 0, o = base + first * stride; j < N; j++, o += stride) {
        let u = (t - (T0[j] as number)) * (I[j] as number);
        let state = MOVING;
        if (u <= 0) {
          u = 0;
          state = SETTLED_START;
        } else if (u >= 1) {
          u = 1;
          state = SETTLED_END;
        }
        const p = S[j] as number;
        if (state < MOVING && p === state) continue;
        S[j] = state | (p & SHARED);
        wrote = true;
        if (eased) {
          const a = A[j] as EasingInPlace | null;
          if (a !== null) {
            EU[0] = u;
            a(EU, 1);
            u = EU[0] as number;
          } else {
            const e = E[j] as Easing | null;
            if (e !== null) u = e(u);
          }
        }
        if (generic !== 0 && G[j] !== undefined) {
          U[0] = u;
          writeGeneric(j, o);
          continue;
        }
        const s = 1 - u;
        for (let k = 0, c = 3 * w * j; k < w; k++, c += 3) {
          array[o + k] = u < 0.5 ? (C[c] as number) + (C[c + 2] as number) * u : (C[c + 1] as number) - (C[c + 2] as number) * s;
        }
      }
      if (wrote) touch();
    };
  }
  return timeline.attach(groupOf(seek, () => invalidateStates(S), N === 0 ? 0 : start, N === 0 ? 0 : end, [interleaved ? 'data' : 'array']));
}

// ---------------------------------------------------------------------------------------------
// Player integration

/**
 * An action stream whose frame `i` seeks `timeline` to `base[i]` seconds, for `run` on a
 * frame-loop time: the returned `Player` then plays, pauses, steps and scrubs the timeline (and
 * with it every buffer binding). Each frame's action is made once and reused, so playing
 * allocates nothing after the first pass. Throws a `TypeError` naming `seekActions` when
 * `timeline` is not a timeline.
 * @example
 * const tl = createTimeline();
 * const dot = { x: 0 };
 * tl.add(linear(numberInterp, 0, 10), dot, 'x', { duration: 2 });
 * const frames0 = frames(seekActions(tl), [0, 0.5, 1]);
 * frames0.at(2)();
 * dot.x; // 5
 */
export function seekActions(timeline: Timeline): ActionStream {
  checkTimeline('seekActions', timeline);
  return makeStream<Action>((base) => {
    const n = base.length;
    const cache = new Array<Action | undefined>(n);
    const make = (i: number): Action => {
      const t = base[i] as number;
      return () => timeline.seek(t);
    };
    return { length: n, at: (i: number): Action => cache[i] ?? (cache[i] = make(i)) };
  });
}
