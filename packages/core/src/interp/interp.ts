/**
 * `Interp<A>`: the paper's `class Interp a`, as explicit dictionaries.
 *
 * Laws (property-tested for every dictionary in `tests/unit/laws`):
 * - endpoints: `interp(0, a, b)` equals `a` and `interp(1, a, b)` equals `b` (exactly for numbers
 *   and vectors; rounding dictionaries round; `bytePaperInterp` swaps them, as in the paper);
 * - identity: `interp(t, a, a)` equals `a` for every `t` (exactly for numbers and vectors);
 * - extrapolation: `t` outside `[0, 1]` is allowed and extrapolates;
 * - `interpInto(out, t, a, b)`, when present, writes the same value as `interp(t, a, b)` into
 *   `out`, also when `out` is `a` or `b`.
 * @module
 */
import { checkDict, checkMagnitude, checkSize, show } from '../errors.js';
import type { Fill } from '../stream/stream.js';
import { byteColorFill } from './bytes.js';
import type { AnyMetric, AnyVectorSpace, Metric, VectorSpace } from './structure.js';
import { arrayParts, productParts, type ProductParts } from './product.js';
import { productFlat, productLinearFill, type FillField } from './product-fill.js';

/**
 * A dictionary that says how to interpolate values of type `A` (Haskell: `class Interp a`).
 * `interp(0, a, b)` is `a`, `interp(1, a, b)` is `b`; other `t` blend or extrapolate.
 * @example
 * numberInterp.interp(0.5, 0, 5); // 2.5
 */
export interface Interp<A> {
  /** The interpolation at parameter `t` from `a` (t = 0) to `b` (t = 1). */
  readonly interp: (t: number, a: A, b: A) => A;
  /**
   * Optional allocation-free variant: writes `interp(t, a, b)` into `out` and returns it.
   * `out` may be `a` or `b`. Only for mutable representations (arrays, objects).
   */
  readonly interpInto?: (out: A, t: number, a: A, b: A) => A;
  /**
   * Optional per-pair precomputation: `prepare(a, b)(t)` equals `interp(t, a, b)`, with the work
   * that depends only on `a` and `b` (a slerp angle, a colour conversion) done once.
   */
  readonly prepare?: (a: A, b: A) => (t: number) => A;
  /**
   * Optional prepared, allocation-free variant: `prepareInto(a, b)(out, t)` writes
   * `interp(t, a, b)` into `out` and returns it, with the per-pair work done once (what a
   * per-frame binding of a struct of vectors, quaternions and colours runs).
   */
  readonly prepareInto?: (a: A, b: A) => (out: A, t: number) => A;
  /**
   * Optional flat numeric layout: values are `size` numbers, interpolated independently and
   * linearly (`out[k] = a[k] + (b[k] - a[k]) * t`). Generators use it for typed-array fast paths.
   */
  readonly flat?: FlatLayout<A>;
  /**
   * Optional bulk kernel for `linear(I, a, b)`: `prepareFill(a, b)` gives a {@link Fill} that
   * writes `interp(t, a, b)` for every base value as `width` numbers, with the per-pair work (a
   * slerp angle) done once. `sampleInto` uses it; it must write exactly what `interp` gives.
   */
  readonly prepareFill?: (a: A, b: A) => { readonly width: number; readonly fill: Fill };
  /**
   * Optional validation of one value, run by the generators on each control point when the
   * stream is built (never per frame): throws a `TypeError` or `RangeError` whose message starts
   * with `fn` and names the argument `name` unless `value` is a valid `A`. `like`, when given, is
   * an already checked value the new one must match in shape (the same array length for
   * `arrayInterp`). Every core dictionary has one; combinator dictionaries derive theirs from
   * their fields. A dictionary without it accepts any value (the caller's responsibility).
   * @example
   * let message = '';
   * try { linear(numberInterp, NaN, 1); } catch (e) { message = (e as Error).message; }
   * message; // "linear: a must be a finite number of magnitude at most 1e100, got NaN"
   */
  readonly check?: (fn: string, name: string, value: unknown, like?: A) => void;
}

/** A flat numeric layout of a vector-like type (see {@link Interp.flat}). */
export interface FlatLayout<A> {
  /** Number of components. */
  readonly size: number;
  /** Writes the components of `value` into `out` from `offset`. */
  readonly write: (value: A, out: { [k: number]: number }, offset: number) => void;
  /** Reads a value from `size` components of `src` at `offset`. */
  readonly read: (src: ArrayLike<number>, offset: number) => A;
}

/** Any dictionary, whatever its value type (used as a constraint by the dictionary builders). */
export interface AnyInterp {
  readonly interp: (t: number, a: never, b: never) => unknown;
}

/** The value type of a dictionary. */
export type InterpValue<D> = D extends { readonly interp: (t: number, a: infer A, b: infer _B) => unknown } ? A : never;

/**
 * The paper's `interpF`: the same function with its arguments reordered, `interpF(I, a, b)(t)`.
 * @example
 * interpF(numberInterp, 0, 10)(0.25); // 2.5
 */
export function interpF<A>(I: Interp<A>, a: NoInfer<A>, b: NoInfer<A>): (t: number) => A {
  return (t) => I.interp(t, a, b);
}

/** Linear interpolation exact at both ends and constant when `a === b` (decision 10). */
export function lerp(t: number, a: number, b: number): number {
  return t < 0.5 ? a + (b - a) * t : b - (b - a) * (1 - t);
}

/**
 * Haskell's `round`: round half to even (banker's rounding). `roundHalfEven(2.5) === 2`.
 * @example
 * [0.5, 1.5, 2.5, -2.5].map(roundHalfEven); // [0, 2, 2, -2]
 */
export function roundHalfEven(v: number): number {
  const f = Math.floor(v);
  const d = v - f;
  if (d < 0.5) return f;
  if (d > 0.5) return f + 1;
  return f % 2 === 0 ? f : f + 1;
}

const numberFlat: FlatLayout<number> = {
  size: 1,
  write: (v, out, o) => {
    out[o] = v;
  },
  read: (src, o) => src[o] as number,
};

/**
 * `Interp Double` (and `GLfloat`, `GLdouble`): linear, exact at both ends, extrapolating outside [0, 1].
 * Also the real numbers as a vector space (`zero`, `add`, `sub`, `scale`) with the metric
 * `distance(a, b) = |a − b|`.
 * @example
 * numberInterp.interp(0.5, 0, 5); // 2.5
 * numberInterp.distance(2, -1); // 3
 */
export const numberInterp: Interp<number> & VectorSpace<number> & Metric<number> = {
  interp: lerp,
  flat: numberFlat,
  check: checkMagnitude,
  zero: 0,
  add: (a, b) => a + b,
  sub: (a, b) => a - b,
  scale: (s, a) => s * a,
  distance: (a, b) => Math.abs(a - b),
};

/**
 * `Interp Integer`: the paper's formula `x + (y - x) * t`, rounded half to even once per call
 * (so curves round at every de Casteljau level).
 * @example
 * integerInterp.interp(0.5, 1, 2); // 2
 */
export const integerInterp: Interp<number> = {
  interp: (t, x, y) => roundHalfEven(x + (y - x) * t),
  check: checkMagnitude,
};

function mod256(n: number): number {
  return ((n % 256) + 256) % 256;
}

/**
 * `Interp Word8`, in the corrected orientation: `round(x * (1 - t) + y * t)` half to even,
 * wrapping modulo 256 (decision 7).
 * @example
 * byteInterp.interp(0.25, 0, 255); // 64
 */
export const byteInterp: Interp<number> = {
  interp: (t, x, y) => mod256(roundHalfEven(x * (1 - t) + y * t)),
  check: checkMagnitude,
};

/**
 * The paper's `Interp Word8` with its swapped weights: `round(x * t + y * (1 - t))`, so
 * `interp(0, x, y) === y`. Reproduces the paper's reversed Texture stripe.
 * @example
 * bytePaperInterp.interp(0.25, 0, 255); // 191
 */
export const bytePaperInterp: Interp<number> = {
  interp: (t, x, y) => mod256(roundHalfEven(x * t + y * (1 - t))),
  check: checkMagnitude,
};

/** A 2-D vector `[x, y]`. */
export type Vec2 = readonly [number, number];
/** A 3-D vector or vertex `[x, y, z]` (the paper's `Vertex3`). */
export type Vec3 = readonly [number, number, number];
/** A 4-D vector `[x, y, z, w]`. */
export type Vec4 = readonly [number, number, number, number];

function vecInterp<V extends readonly number[]>(size: number): VecInterp<V> {
  // Array literals for the common sizes: packed double arrays, allocated in one step.
  const interp =
    size === 2
      ? (t: number, a: V, b: V): V => [lerp(t, a[0] as number, b[0] as number), lerp(t, a[1] as number, b[1] as number)] as unknown as V
      : size === 3
        ? (t: number, a: V, b: V): V =>
            [lerp(t, a[0] as number, b[0] as number), lerp(t, a[1] as number, b[1] as number), lerp(t, a[2] as number, b[2] as number)] as unknown as V
        : size === 4
          ? (t: number, a: V, b: V): V =>
              [
                lerp(t, a[0] as number, b[0] as number),
                lerp(t, a[1] as number, b[1] as number),
                lerp(t, a[2] as number, b[2] as number),
                lerp(t, a[3] as number, b[3] as number),
              ] as unknown as V
          : (t: number, a: V, b: V): V => {
              const out: number[] = [];
              for (let k = 0; k < size; k++) out.push(lerp(t, a[k] as number, b[k] as number));
              return out as unknown as V;
            };
  const interpInto = (out: V, t: number, a: V, b: V): V => {
    const o = out as unknown as number[];
    for (let k = 0; k < size; k++) o[k] = lerp(t, a[k] as number, b[k] as number);
    return out;
  };
  const flat: FlatLayout<V> = {
    size,
    write: (v, out, off) => {
      for (let k = 0; k < size; k++) out[off + k] = v[k] as number;
    },
    read: (src, off) => Array.from({ length: size }, (_, k) => src[off + k] as number) as unknown as V,
  };
  const check = (fn: string, name: string, v: unknown): void => {
    if (!isNumberArray(v) || v.length !== size) {
      throw new TypeError(`${fn}: ${name} must be an array of ${size} finite numbers, got ${show(v)}`);
    }
    for (let k = 0; k < size; k++) checkMagnitude(fn, `${name}[${k}]`, v[k]);
  };
  const zero = new Array<number>(size).fill(0) as unknown as V;
  const n = (v: V, k: number) => v[k] as number;
  const map2 = (f: (x: number, y: number) => number) => (a: V, b: V): V => {
    const o = new Array<number>(size);
    for (let k = 0; k < size; k++) o[k] = f(n(a, k), n(b, k));
    return o as unknown as V;
  };
  const add = map2((x, y) => x + y);
  const sub = map2((x, y) => x - y);
  const scale = (s: number, a: V): V => {
    const o = new Array<number>(size);
    for (let k = 0; k < size; k++) o[k] = s * n(a, k);
    return o as unknown as V;
  };
  const addInto = (out: V, a: V, b: V): V => {
    const o = out as unknown as number[];
    for (let k = 0; k < size; k++) o[k] = n(a, k) + n(b, k);
    return out;
  };
  const subInto = (out: V, a: V, b: V): V => {
    const o = out as unknown as number[];
    for (let k = 0; k < size; k++) o[k] = n(a, k) - n(b, k);
    return out;
  };
  const scaleInto = (out: V, s: number, a: V): V => {
    const o = out as unknown as number[];
    for (let k = 0; k < size; k++) o[k] = s * n(a, k);
    return out;
  };
  const distance = (a: V, b: V): number => euclidean(a, b, size);
  const prepareInto = (a: V, b: V) => (out: V, t: number): V => interpInto(out, t, a, b);
  return { interp, interpInto, prepareInto, flat, zero, add, sub, scale, addInto, subInto, scaleInto, distance, check };
}

/** An array or a typed array of numbers (not a `DataView`, not a BigInt array). */
function isNumberArray(v: unknown): v is ArrayLike<unknown> {
  if (Array.isArray(v)) return true;
  return ArrayBuffer.isView(v) && !(v instanceof DataView) && !(v instanceof BigInt64Array) && !(v instanceof BigUint64Array);
}

/** Throws a `TypeError` unless `v` is an array of exactly `n` values (then checks each with `check`, when given). */
function checkArrayOf(fn: string, name: string, v: unknown, n: number, what: string, check: ((fn: string, name: string, value: unknown, like?: never) => void) | undefined, like?: unknown): asserts v is readonly unknown[] {
  if (!isNumberArray(v) || v.length !== n) throw new TypeError(`${fn}: ${name} must be ${what}, got ${show(v)}`);
  if (check) {
    const l = like as ArrayLike<never> | undefined;
    for (let k = 0; k < n; k++) check(fn, `${name}[${k}]`, v[k], l?.[k]);
  }
}

/**
 * The Euclidean distance of the first `size` components, without overflow or underflow for
 * any finite components (scaled by the largest difference, as `Math.hypot` is, but without its
 * arguments array).
 */
export function euclidean(a: ArrayLike<number>, b: ArrayLike<number>, size: number): number {
  let m = 0;
  for (let k = 0; k < size; k++) {
    const d = Math.abs((a[k] as number) - (b[k] as number));
    if (d > m) m = d;
  }
  if (m === 0 || m === Infinity || m !== m) return m;
  if (m > 1e-150 && m < 1e150) {
    let s = 0;
    for (let k = 0; k < size; k++) {
      const d = (a[k] as number) - (b[k] as number);
      s += d * d;
    }
    return Math.sqrt(s);
  }
  let s = 0;
  for (let k = 0; k < size; k++) {
    const d = ((a[k] as number) - (b[k] as number)) / m;
    s += d * d;
  }
  return m * Math.sqrt(s);
}

/** A vector dictionary: interpolation, the vector space ℝⁿ and the Euclidean metric. */
export type VecInterp<V> = Interp<V> & VectorSpace<V> & Metric<V>;

/**
 * Componentwise linear interpolation of `[x, y]`; also the vector space ℝ² (componentwise
 * `add`, `sub`, `scale`, with allocation-free `*Into` forms) and the Euclidean metric.
 * @example
 * vec2Interp.distance([0, 0], [3, 4]); // 5
 */
export const vec2Interp: VecInterp<Vec2> = /* @__PURE__ */ vecInterp<Vec2>(2);
/**
 * Componentwise linear interpolation of `[x, y, z]` (the paper's `Vertex3` instance); also the
 * vector space ℝ³ and the Euclidean metric.
 * @example
 * vec3Interp.interp(0.5, [0, 0, 0], [2, 4, 6]); // [1, 2, 3]
 * vec3Interp.add([1, 2, 3], vec3Interp.scale(2, [1, 1, 1])); // [3, 4, 5]
 */
export const vec3Interp: VecInterp<Vec3> = /* @__PURE__ */ vecInterp<Vec3>(3);
/**
 * Componentwise linear interpolation of `[x, y, z, w]`; also the vector space ℝ⁴ and the
 * Euclidean metric.
 * @example
 * vec4Interp.sub([1, 1, 1, 1], [0, 1, 2, 3]); // [1, 0, -1, -2]
 */
export const vec4Interp: VecInterp<Vec4> = /* @__PURE__ */ vecInterp<Vec4>(4);

/** An RGBA colour of components `C` (the paper's `Color4 a`). */
export type Color4<C> = readonly [C, C, C, C];

/**
 * The paper's `instance Interp a => Interp (Color4 a)`: each of r, g, b, a with `inner`. Also
 * `interpInto`, `prepare` and `prepareInto`, and, when `inner` has them (`numberInterp`), the
 * componentwise vector space of the colour's own space (sRGB components for `Rgba`, not linear
 * light) and the Euclidean metric over all four components, alpha included.
 * @example
 * color4Interp(byteInterp).interp(0.5, [255, 0, 0, 255], [0, 0, 255, 255]); // [128, 0, 128, 255]
 */
export function color4Interp<C>(inner: Interp<C> & VectorSpace<C> & Metric<C>): Interp<Color4<C>> & VectorSpace<Color4<C>> & Metric<Color4<C>>;
export function color4Interp<C>(inner: Interp<C>): Interp<Color4<C>>;
export function color4Interp<C>(inner: Interp<C>): Interp<Color4<C>> {
  checkDict('color4Interp', 'inner', inner);
  const f = inner.interp;
  const ic = inner.check;
  const dict: Record<string, unknown> & { interp: Interp<Color4<C>>['interp']; flat?: FlatLayout<Color4<C>>; prepareFill?: NonNullable<Interp<Color4<C>>['prepareFill']> } = {
    interp: (t, a, b) => [f(t, a[0], b[0]), f(t, a[1], b[1]), f(t, a[2], b[2]), f(t, a[3], b[3])],
    check: (fn: string, name: string, v: unknown, like?: Color4<C>) => checkArrayOf(fn, name, v, 4, 'an RGBA array of 4 components', ic, like),
  };
  // Componentwise structure, as a tuple of four `inner`s (the colour's own space).
  Object.assign(dict, productMembers(productParts<Color4<C>>([0, 1, 2, 3], [inner, inner, inner, inner], () => [] as unknown as Record<number, unknown>)));
  if ((inner as Interp<unknown>) === numberInterp) dict.flat = vec4Interp.flat as unknown as FlatLayout<Color4<C>>;
  // Byte colours (textures, ImageData) get a bulk kernel with byteInterp's exact rounding.
  if ((inner as Interp<unknown>) === byteInterp) dict.prepareFill = byteColorFill as unknown as NonNullable<Interp<Color4<C>>['prepareFill']>;
  return dict as unknown as Interp<Color4<C>>;
}

/** The members of {@link ProductParts} spread into a dictionary (vector space and metric flattened). */
function productMembers<T>(p: ProductParts<T>): Record<string, unknown> {
  return { interpInto: p.interpInto, prepare: p.prepare, prepareInto: p.prepareInto, ...p.vectorSpace, ...p.metric };
}

/**
 * The kernels of a tuple or struct (`product-fill.ts`): the concatenated flat layout when every
 * field has one (so every generator gets a kernel), else a bulk `linear` kernel when every field
 * has a flat layout or a `prepareFill` (quaternions, OKLab, byte colours), else nothing.
 */
function productKernels(keys: readonly (string | number)[], fields: readonly FillField[], make: () => Record<string | number, unknown>): Record<string, unknown> {
  const flat = productFlat(keys, fields, make);
  if (flat) return { flat };
  if (!fields.every((d) => d.flat !== undefined || d.prepareFill !== undefined)) return {};
  const prepareFill = (a: Record<string | number, unknown>, b: Record<string | number, unknown>) =>
    productLinearFill(fields, keys.map((k) => a[k]), keys.map((k) => b[k])) as { width: number; fill: Fill };
  return { prepareFill };
}

/**
 * What a product dictionary carries: `Interp<T>`, plus `VectorSpace<T>` when every field
 * dictionary in `F` (a union) is one, plus `Metric<T>` when every one is.
 */
export type ProductInterp<T, F> = Interp<T> &
  ([F] extends [AnyVectorSpace] ? VectorSpace<T> : unknown) &
  ([F] extends [AnyMetric] ? Metric<T> : unknown);

/**
 * Tuples componentwise, one dictionary per position; the type is inferred from the dictionaries.
 * Derives `interpInto`, `prepare` and `prepareInto` (in place, field by field), and the vector
 * space and Euclidean product metric when every field has them (see {@link ProductInterp}).
 * Kernels (`product-fill.ts`): over flat fields a flat layout, the fields' components
 * concatenated (`tupleInterp(numberInterp, vec2Interp)` is 3 numbers), so every generator gets a
 * `sampleInto`/`createTimeline` kernel; over flat and kernel fields (`quatSlerp`, byte colours) a
 * `linear` kernel (`prepareFill`).
 * @example
 * tupleInterp(numberInterp, vec2Interp).interp(0.5, [0, [0, 0]], [2, [2, 4]]); // [1, [1, 2]]
 */
export function tupleInterp<const D extends readonly AnyInterp[]>(
  ...dicts: D
): ProductInterp<{ readonly [K in keyof D]: InterpValue<D[K]> }, D[number]> {
  type T = { readonly [K in keyof D]: InterpValue<D[K]> };
  dicts.forEach((d, k) => checkDict('tupleInterp', `dictionary ${k}`, d));
  const fs = dicts.map((d) => d.interp as unknown as (t: number, a: unknown, b: unknown) => unknown);
  const checks = dicts.map((d) => (d as { check?: (fn: string, name: string, value: unknown, like?: unknown) => void }).check);
  const n = fs.length;
  const parts = productParts<T>(fs.map((_, k) => k), dicts, () => new Array<unknown>(n) as unknown as Record<number, unknown>);
  return {
    ...productMembers(parts),
    ...productKernels(fs.map((_, k) => k), dicts as unknown as readonly FillField[], () => new Array<unknown>(n) as unknown as Record<number, unknown>),
    check: (fn: string, name: string, v: unknown, like?: T): void => {
      if (!Array.isArray(v) || v.length !== n) throw new TypeError(`${fn}: ${name} must be a tuple (array) of ${n} values, got ${show(v)}`);
      const l = like as readonly unknown[] | undefined;
      for (let k = 0; k < n; k++) checks[k]?.(fn, `${name}[${k}]`, v[k], l?.[k]);
    },
    interp: (t: number, a: T, b: T): T => {
      const aa = a as unknown as readonly unknown[];
      const bb = b as unknown as readonly unknown[];
      const out = new Array<unknown>(n);
      for (let k = 0; k < n; k++) out[k] = (fs[k] as (t: number, a: unknown, b: unknown) => unknown)(t, aa[k], bb[k]);
      return out as unknown as T;
    },
  } as unknown as ProductInterp<T, D[number]>;
}

/**
 * Records field by field, one dictionary per key; the type is inferred from the dictionaries.
 * Derives `interpInto`, `prepare` and `prepareInto` (in place, field by field: a
 * `{ pos: Vec3, q: Quat, c: Rgba }` over `vec3Interp`, `quatSlerp`, `oklabInterp` allocates
 * nothing per `prepareInto` call, its slerp angle and OKLab endpoints computed once), and the
 * vector space and Euclidean product metric when every field has them (see {@link ProductInterp}).
 * Kernels: over flat fields a flat layout, the fields' components concatenated in
 * `Object.keys(dicts)` order (`{ pos: vec3Interp, scale: numberInterp }` is `[x, y, z, scale]`),
 * nested structs and tuples nesting the same way, so every generator gets a kernel; over flat
 * and kernel fields (`quatSlerp`, `oklabInterp`, byte colours) a `linear` kernel (`prepareFill`); a field
 * with neither (`integerInterp`, `smoothInterp`, a user's) leaves the struct on the generic path.
 * @example
 * const I = structInterp({ pos: vec3Interp, alpha: numberInterp }); // an Interp<{ pos: Vec3; alpha: number }>
 * I.interp(0.5, { pos: [0, 0, 0], alpha: 0 }, { pos: [2, 2, 2], alpha: 1 }); // { pos: [1, 1, 1], alpha: 0.5 }
 */
export function structInterp<const D extends { readonly [key: string]: AnyInterp }>(
  dicts: D,
): ProductInterp<{ -readonly [K in keyof D]: InterpValue<D[K]> }, D[keyof D]> {
  type T = { -readonly [K in keyof D]: InterpValue<D[K]> };
  if (typeof dicts !== 'object' || dicts === null || Array.isArray(dicts)) {
    throw new TypeError(`structInterp: the argument must be an object of Interp dictionaries, got ${show(dicts)}`);
  }
  const keys = Object.keys(dicts);
  for (const key of keys) {
    if (key === '__proto__') throw new TypeError('structInterp: "__proto__" cannot be a field (it would set the prototype)');
    checkDict('structInterp', `field ${JSON.stringify(key)}`, dicts[key]);
  }
  const fs = keys.map((k) => (dicts[k] as AnyInterp).interp as unknown as (t: number, a: unknown, b: unknown) => unknown);
  const checks = keys.map((k) => (dicts[k] as { check?: (fn: string, name: string, value: unknown, like?: unknown) => void }).check);
  const parts = productParts<T>(keys, keys.map((k) => dicts[k]), () => ({}));
  return {
    ...productMembers(parts),
    ...productKernels(keys, keys.map((k) => dicts[k]) as unknown as readonly FillField[], () => ({})),
    check: (fn: string, name: string, v: unknown, like?: T): void => {
      if (typeof v !== 'object' || v === null) throw new TypeError(`${fn}: ${name} must be an object with fields ${show(keys)}, got ${show(v)}`);
      const r = v as Record<string, unknown>;
      const l = like as Record<string, unknown> | undefined;
      for (let k = 0; k < keys.length; k++) {
        const key = keys[k] as string;
        if (!(key in r)) throw new TypeError(`${fn}: ${name} has no field ${JSON.stringify(key)}, got ${show(v)}`);
        checks[k]?.(fn, `${name}.${key}`, r[key], l?.[key]);
      }
    },
    interp: (t: number, a: T, b: T): T => {
      const out: Record<string, unknown> = {};
      const ar = a as Record<string, unknown>;
      const br = b as Record<string, unknown>;
      for (let k = 0; k < keys.length; k++) {
        const key = keys[k] as string;
        out[key] = (fs[k] as (t: number, a: unknown, b: unknown) => unknown)(t, ar[key], br[key]);
      }
      return out as T;
    },
  } as unknown as ProductInterp<T, D[keyof D]>;
}

/**
 * Arrays elementwise with one dictionary; both arrays must have the same length. Derives
 * `interpInto`, `prepare`, `prepareInto`, and the vector space (zero: the empty array, the zero
 * of every length) and ℓ² metric when `dict` has them. When `dict` has a flat layout or a
 * `prepareFill`, `linear` over arrays gets a kernel writing the elements' components
 * concatenated (no static flat layout: the length is per value, so the curves stay generic).
 * @example
 * arrayInterp(numberInterp).interp(0.5, [0, 10, 20], [2, 12, 22]); // [1, 11, 21]
 */
export function arrayInterp<D extends AnyInterp>(dict: D): ProductInterp<readonly InterpValue<D>[], D>;
export function arrayInterp<A>(dict: Interp<A>): Interp<readonly A[]> {
  checkDict('arrayInterp', 'dict', dict);
  const f = dict.interp;
  const c = dict.check;
  const field = dict as unknown as FillField;
  const kernels: { prepareFill?: NonNullable<Interp<readonly A[]>['prepareFill']> } = {};
  if (field.flat || field.prepareFill) {
    // The elements' layouts concatenated (one block of components for flat elements).
    kernels.prepareFill = (a, b) => {
      if (a.length !== b.length) throw new RangeError(`arrayInterp: arrays must have the same length, got ${a.length} and ${b.length}`);
      return productLinearFill(new Array<FillField>(a.length).fill(field), a, b) as { width: number; fill: Fill };
    };
  }
  return {
    ...productMembers(arrayParts(dict)),
    ...kernels,
    check: (fn, name, v, like) => {
      if (!Array.isArray(v)) throw new TypeError(`${fn}: ${name} must be an array, got ${show(v)}`);
      checkSize(fn, `the length of ${name},`, v.length);
      if (like !== undefined && v.length !== like.length) {
        throw new RangeError(`${fn}: ${name} must have the length of the first value (${like.length}), got ${v.length} elements`);
      }
      if (c) for (let k = 0; k < v.length; k++) c(fn, `${name}[${k}]`, v[k], like?.[k]);
    },
    interp: (t, a, b) => {
      if (a.length !== b.length) {
        throw new RangeError(`arrayInterp: arrays must have the same length, got ${a.length} and ${b.length}`);
      }
      const out = new Array<A>(a.length);
      for (let k = 0; k < a.length; k++) out[k] = f(t, a[k] as A, b[k] as A);
      return out;
    },
  };
}

/**
 * A dictionary for `B` through a representation `A` (the paper's `newtype` trick the other way
 * round): `interp(t, x, y) = from(dict.interp(t, to(x), to(y)))`.
 * @example
 * const degrees = mapInterp(numberInterp, (d: { deg: number }) => d.deg, (deg) => ({ deg }));
 * degrees.interp(0.5, { deg: 0 }, { deg: 90 }); // { deg: 45 }
 */
export function mapInterp<A, B>(dict: Interp<A>, to: (b: B) => A, from: (a: A) => B): Interp<B> {
  if (typeof to !== 'function') throw new TypeError(`mapInterp: to must be a function, got ${show(to)}`);
  if (typeof from !== 'function') throw new TypeError(`mapInterp: from must be a function, got ${show(from)}`);
  checkDict('mapInterp', 'dict', dict);
  const f = dict.interp;
  const c = dict.check;
  const convert = (fn: string, name: string, v: B): A => {
    try {
      return to(v);
    } catch (e) {
      throw new TypeError(`${fn}: ${name} cannot be converted by mapInterp's to (${e instanceof Error ? e.message : show(e)}), got ${show(v)}`, { cause: e });
    }
  };
  const dictOut: Interp<B> = { interp: (t, x, y) => from(f(t, to(x), to(y))) };
  if (!c) return dictOut;
  return { ...dictOut, check: (fn, name, v, like) => c(fn, name, convert(fn, name, v as B), like === undefined ? undefined : convert(fn, name, like)) };
}

/**
 * The paper's `newtype Smooth` example: numbers eased by smoothstep `t * t * (3 - 2 * t)`.
 * @example
 * smoothInterp.interp(0.25, 0, 1); // 0.15625
 */
export const smoothInterp: Interp<number> = {
  interp: (t, a, b) => lerp(t * t * (3 - 2 * t), a, b),
  check: checkMagnitude,
};
