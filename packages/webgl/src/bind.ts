/**
 * Bindings: action streams that write a stream's values into three.js objects in place
 * (`object.position.set(...)`, never `object.position = ...`).
 *
 * Allocation. When the stream is pointwise with a bulk kernel (`linear`, `bezier`, `catmullRom`,
 * `bSpline`, `slidingWindow` over a dictionary with a flat layout: core's `numberInterp`,
 * `vec2Interp`/`vec3Interp`/`vec4Interp`, `color4Interp(numberInterp)`, this package's
 * `vector*Interp` and `colorInterp`; and `linear` over a dictionary with `prepareFill`: core's
 * `quatSlerp`/`quatSlerpShortest`, this package's quaternion dictionaries and
 * `colorOklabInterp`), frame `i` is evaluated by that kernel on the one base value `base[i]`
 * into a scratch buffer made once per run, and each frame's action is made once and reused:
 * after the first pass over the frames, playing allocates nothing (measured with
 * `node --trace-gc`: no collection over 2·10⁶ frames for each of these dictionaries). Any other
 * stream (sliding-window slerps, `map`ped or combined streams) allocates what
 * its frame allocates (one value) plus one action closure per executed frame.
 * @module
 */
import { makeStream, type Action, type ActionStream, type Fill, type Quat, type Rgba, type Stream, type Vec3 } from '@kinema/core';
import { ColorManagement, LinearSRGBColorSpace, SRGBColorSpace, type Color, type Euler, type Object3D, type Quaternion, type Vector3 } from 'three';
import { checkStream, show } from './errors.js';

interface FlatWrite {
  /** Whether a flat kernel of this many components can be written. */
  readonly accepts: (width: number) => boolean;
  /**
   * Writes `width` components from `buf`; `first` is the stream's value at the first base value,
   * for writers whose layout depends on the value type (a `Quat` or a `THREE.Quaternion`).
   */
  readonly write: (buf: Float64Array, width: number, first: unknown) => void;
  /** Whether the writer needs `first` (computed once per run). */
  readonly needsFirst?: boolean;
}

function binding<V>(fn: string, stream: Stream<V>, write: (v: V) => void, flat: FlatWrite | undefined): ActionStream {
  checkStream(fn, 'stream', stream);
  const { point, fill, width } = stream;
  const kernel: { fill: Fill; width: number } | null =
    flat && point && fill && width !== undefined && flat.accepts(width) ? { fill, width } : null;
  return makeStream<Action>(
    (base) => {
      if (kernel && flat) {
        // Pointwise: frame i depends on base[i] only, so the kernel runs on a one-value base.
        const n = base.length;
        const one = [0];
        const buf = new Float64Array(kernel.width);
        const cache = new Array<Action | undefined>(n);
        const first: unknown = flat.needsFirst && n > 0 && point ? point(base[0] as number) : undefined;
        const make = (i: number): Action => () => {
          one[0] = base[i] as number;
          kernel.fill(one, buf, 0, kernel.width);
          flat.write(buf, kernel.width, first);
        };
        // `at` captures nothing per call (a closure over `i` here would allocate a context on
        // every call, even on a cache hit), so a cached frame costs no allocation.
        const at = (i: number): Action => cache[i] ?? (cache[i] = make(i));
        return { length: n, at };
      }
      const fx = stream.frames(base);
      return { length: fx.length, at: (i) => () => write(fx.at(i)) };
    },
    { infinite: stream.infinite },
  );
}

function isVector3(v: unknown): v is Vector3 {
  return typeof v === 'object' && v !== null && (v as { isVector3?: unknown }).isVector3 === true;
}

function vectorTarget(fn: string, object: unknown, key: 'position' | 'scale'): Vector3 {
  const target = (object as Partial<Record<typeof key, unknown>> | null)?.[key];
  if (!isVector3(target)) throw new TypeError(`${fn}: object must be a THREE.Object3D (with a Vector3 ${key}), got ${show(object)}`);
  return target;
}

function vec3Binding(fn: string, stream: Stream<Vec3 | Vector3>, target: Vector3): ActionStream {
  return binding<Vec3 | Vector3>(
    fn,
    stream,
    (v) => {
      if (isVector3(v)) target.copy(v);
      else target.set(v[0], v[1], v[2]);
    },
    { accepts: (w) => w === 3, write: (b) => target.set(b[0] as number, b[1] as number, b[2] as number) },
  );
}

/**
 * Writes each frame's vector (`[x, y, z]` or a `THREE.Vector3`) into `object.position`, in place.
 * @example
 * run(withTime(bindPosition(linear(vec3Interp, [0, 0, 0], [1, 2, 3]), mesh), stage.time), baseWith(30));
 */
export function bindPosition(stream: Stream<Vec3 | Vector3>, object: Object3D): ActionStream {
  return vec3Binding('bindPosition', stream, vectorTarget('bindPosition', object, 'position'));
}

/**
 * Writes each frame's vector (`[x, y, z]` or a `THREE.Vector3`) into `object.scale`, in place.
 * @example
 * bindScale(linear(vec3Interp, [1, 1, 1], [2, 2, 2]), mesh);
 */
export function bindScale(stream: Stream<Vec3 | Vector3>, object: Object3D): ActionStream {
  return vec3Binding('bindScale', stream, vectorTarget('bindScale', object, 'scale'));
}

/**
 * The fields a three.js `Quaternion` (`_x`, `_y`, `_z`, `_w`) or `Euler` (`_x`, `_y`, `_z`) keeps
 * behind its accessors, and the callback its `set` calls (three.js 0.187's `set`, written out).
 */
interface ThreeXyzw {
  _x: number;
  _y: number;
  _z: number;
  _w: number;
  _onChangeCallback(): void;
}

function isQuaternion(v: unknown): v is Quaternion {
  return typeof v === 'object' && v !== null && (v as { isQuaternion?: unknown }).isQuaternion === true;
}

/**
 * Writes each frame's rotation into `object.quaternion`, in place. A core `Quat` is
 * `[w, x, y, z]` (the paper's order) and is written as `quaternion.set(x, y, z, w)`; a
 * `THREE.Quaternion` is copied. three.js keeps `object.rotation` in sync.
 * @example
 * const keys: Quat[] = [[1, 0, 0, 0], [0.7071, 0, 0.7071, 0], [0, 0, 1, 0], [0.7071, 0, -0.7071, 0], [1, 0, 0, 0]];
 * bindQuaternion(slidingWindow(quatSlerp, keys), mesh);
 */
export function bindQuaternion(stream: Stream<Quat | Quaternion>, object: Object3D): ActionStream {
  const target = (object as { quaternion?: unknown } | null)?.quaternion;
  if (!isQuaternion(target)) throw new TypeError(`bindQuaternion: object must be a THREE.Object3D (with a quaternion), got ${show(object)}`);
  return binding<Quat | Quaternion>(
    'bindQuaternion',
    stream,
    (v) => {
      if (isQuaternion(v)) target.copy(v);
      else target.set(v[1], v[2], v[3], v[0]);
    },
    {
      // A bulk kernel (`linear(quatSlerp, …)`, `linear(quaternionInterp, …)`) writes the
      // components in its value type's order: `[w, x, y, z]` for a Quat, `[x, y, z, w]` for a
      // THREE.Quaternion; the first frame's value tells which.
      accepts: (w) => w === 4,
      needsFirst: true,
      // What `target.set(x, y, z, w)` does, with the numbers stored here: `set` is too large to be
      // inlined past the compiler's budget, and a call that is not inlined boxes each number
      // passed to it (an allocation per component and frame). The change callback (three.js's
      // Euler sync) is called with no numbers.
      write: (b, _w, first) => {
        const q = target as unknown as ThreeXyzw;
        const three = isQuaternion(first);
        q._x = b[three ? 0 : 1] as number;
        q._y = b[three ? 1 : 2] as number;
        q._z = b[three ? 2 : 3] as number;
        q._w = b[three ? 3 : 0] as number;
        q._onChangeCallback();
      },
    },
  );
}

function isEuler(v: unknown): v is Euler {
  return typeof v === 'object' && v !== null && (v as { isEuler?: unknown }).isEuler === true;
}

/**
 * Writes each frame's Euler angles (radians `[x, y, z]`, keeping the object's rotation order, or a
 * `THREE.Euler`, copied with its order) into `object.rotation`, in place.
 * @example
 * bindRotation(map(linear(numberInterp, 0, 2 * Math.PI), (a) => [0, a, 0] as const), mesh);
 */
export function bindRotation(stream: Stream<Vec3 | Euler>, object: Object3D): ActionStream {
  const target = (object as { rotation?: unknown } | null)?.rotation;
  if (!isEuler(target)) throw new TypeError(`bindRotation: object must be a THREE.Object3D (with an Euler rotation), got ${show(object)}`);
  return binding<Vec3 | Euler>(
    'bindRotation',
    stream,
    (v) => {
      if (isEuler(v)) target.copy(v);
      else target.set(v[0], v[1], v[2]);
    },
    {
      accepts: (w) => w === 3,
      // `target.set(x, y, z)` with the numbers stored here (see bindQuaternion: no boxed arguments).
      write: (b) => {
        const e = target as unknown as ThreeXyzw;
        e._x = b[0] as number;
        e._y = b[1] as number;
        e._z = b[2] as number;
        e._onChangeCallback();
      },
    },
  );
}

function isColor(v: unknown): v is Color {
  return typeof v === 'object' && v !== null && (v as { isColor?: unknown }).isColor === true;
}

/**
 * Writes each frame's colour into `color`, in place: an `Rgba` (sRGB, 0..1; alpha ignored) with
 * `setRGB(r, g, b, SRGBColorSpace)`, a `THREE.Color` with `copy`. Flat kernels of width 4 are
 * sRGB `Rgba`; of width 3 (`colorInterp`'s layout) working-space `[r, g, b]`.
 * @example
 * bindColor(linear(oklabInterp, [1, 0, 0, 1], [0, 0, 1, 1]), material.color);
 */
export function bindColor(stream: Stream<Rgba | Color>, color: Color): ActionStream {
  if (!isColor(color)) throw new TypeError(`bindColor: color must be a THREE.Color, got ${show(color)}`);
  return binding<Rgba | Color>(
    'bindColor',
    stream,
    (v) => {
      if (isColor(v)) color.copy(v);
      else color.setRGB(v[0], v[1], v[2], SRGBColorSpace);
    },
    {
      accepts: (w) => w === 3 || w === 4,
      write: (b, w) => {
        if (w === 4) {
          if (ColorManagement.enabled && ColorManagement.workingColorSpace === LinearSRGBColorSpace) {
            // setRGB(r, g, b, SRGBColorSpace) into a linear-sRGB working space, written out with
            // three.js's own SRGBToLinear: its call chain, when not inlined, boxes each number.
            const r = b[0] as number, g = b[1] as number, bl = b[2] as number;
            color.r = r < 0.04045 ? r * 0.0773993808 : Math.pow(r * 0.9478672986 + 0.0521327014, 2.4);
            color.g = g < 0.04045 ? g * 0.0773993808 : Math.pow(g * 0.9478672986 + 0.0521327014, 2.4);
            color.b = bl < 0.04045 ? bl * 0.0773993808 : Math.pow(bl * 0.9478672986 + 0.0521327014, 2.4);
          } else color.setRGB(b[0] as number, b[1] as number, b[2] as number, SRGBColorSpace);
        } else {
          color.r = b[0] as number;
          color.g = b[1] as number;
          color.b = b[2] as number;
        }
      },
    },
  );
}

/** A uniform value `bindUniform` updates in place (`Vector2/3/4`, `Color`, `Quaternion`, `Matrix3/4`, …). */
export interface CopyableValue<T> {
  copy(value: T): unknown;
  fromArray(array: ArrayLike<number>): unknown;
}

function isArrayLikeNumbers(v: unknown): v is ArrayLike<number> {
  return Array.isArray(v) || ArrayBuffer.isView(v);
}

/**
 * Writes each frame's value into `uniform.value`: numbers and booleans are assigned; objects
 * (`Vector3`, `Color`, `Matrix4`, …) are updated in place, with `copy` for a value of their type
 * and `fromArray` for a numeric array (three.js component order; a colour's are working-space).
 * @example
 * const material = new ShaderMaterial({ uniforms: { uProgress: { value: 0 } } });
 * bindUniform(linear(numberInterp, 0, 1), material.uniforms.uProgress);
 */
export function bindUniform(stream: Stream<number>, uniform: { value: number }): ActionStream;
export function bindUniform(stream: Stream<boolean>, uniform: { value: boolean }): ActionStream;
export function bindUniform<T extends CopyableValue<T>>(stream: Stream<NoInfer<T> | readonly number[]>, uniform: { value: T }): ActionStream;
export function bindUniform(stream: Stream<unknown>, uniform: { value: unknown }): ActionStream {
  if (typeof uniform !== 'object' || uniform === null || !('value' in uniform)) {
    throw new TypeError(`bindUniform: uniform must be an object with a value ({ value }), got ${show(uniform)}`);
  }
  const u = uniform as { value: unknown };
  const copyable = (x: unknown): x is CopyableValue<unknown> =>
    typeof x === 'object' && x !== null && typeof (x as { copy?: unknown }).copy === 'function' && typeof (x as { fromArray?: unknown }).fromArray === 'function';
  const initial = u.value;
  const flat: FlatWrite | undefined =
    typeof initial === 'number'
      ? { accepts: (w) => w === 1, write: (b) => void (u.value = b[0]) }
      : copyable(initial)
        ? { accepts: () => true, write: (b) => void (u.value as CopyableValue<unknown>).fromArray(b) }
        : undefined;
  return binding<unknown>(
    'bindUniform',
    stream,
    (v) => {
      const cur = u.value;
      if (copyable(cur) && typeof v === 'object' && v !== null) {
        if (isArrayLikeNumbers(v)) cur.fromArray(v);
        else cur.copy(v);
      } else u.value = v;
    },
    flat,
  );
}
