/**
 * What `tupleInterp`, `structInterp` and `color4Interp` derive from their fields, beyond
 * `interp`: `interpInto`, `prepare` and `prepareInto` always; the vector space when every field
 * has one; the metric when every field has one.
 *
 * Laws (property-tested in `tests/unit/core/structure-laws.test.ts` and `product.test.ts`):
 * - every derived operation is the fieldwise operation: `add(a, b)[k]` is `D[k].add(a[k], b[k])`,
 *   `zero[k]` is `D[k].zero`, `interpInto(out, t, a, b)[k]` equals `D[k].interp(t, a[k], b[k])`;
 * - the metric is the Euclidean (ℓ²) product metric `√(Σ D[k].distance(a[k], b[k])²)`, a metric
 *   whenever every field's is;
 * - `interpInto` and `prepareInto(a, b)(out, t)` write into `out`'s fields in place (a field
 *   whose dictionary has `interpInto`/`prepareInto` is itself written in place, other fields are
 *   assigned), so a product of numbers, vectors, quaternions and colours allocates nothing per
 *   call; `out` may be `a` or `b`.
 * @module
 */
import type { Metric, VectorSpace } from './structure.js';

/**
 * The members of a field's dictionary that a product derives from: those of `Interp<A>`
 * (`interp.ts`, which imports this module; so this one names them here, and imports no
 * dictionary: the imports point one way). Every `Interp<A>` is a `Field<A>`.
 */
interface Field<A> {
  readonly interp: (t: number, a: A, b: A) => A;
  readonly interpInto?: (out: A, t: number, a: A, b: A) => A;
  readonly prepare?: (a: A, b: A) => (t: number) => A;
  readonly prepareInto?: (a: A, b: A) => (out: A, t: number) => A;
}

type Loose = Field<unknown> & Partial<VectorSpace<unknown>> & Partial<Metric<unknown>>;
type Rec = Record<string | number, unknown>;
type Into = (out: unknown, t: number) => unknown;

/** The derived members of a product over `keys`, `make()` building an empty value. */
export interface ProductParts<T> {
  readonly interpInto: (out: T, t: number, a: T, b: T) => T;
  readonly prepare: (a: T, b: T) => (t: number) => T;
  readonly prepareInto: (a: T, b: T) => (out: T, t: number) => T;
  readonly vectorSpace?: VectorSpace<T>;
  readonly metric?: Metric<T>;
}

/** A field's prepared writer: writes in place when its dictionary can, else returns the value. */
function fieldInto(d: Loose, a: unknown, b: unknown): Into {
  if (d.prepareInto) return d.prepareInto(a, b) as Into;
  const into = d.interpInto;
  if (into) return (o, t) => into(o, t, a, b);
  if (d.prepare) {
    const p = d.prepare(a, b);
    return (_o, t) => p(t);
  }
  const f = d.interp;
  return (_o, t) => f(t, a, b);
}

/**
 * Derives `interpInto`, `prepare`, `prepareInto`, and when every field has them the vector
 * space and the metric, for a product whose fields are `dicts[k]` at `keys[k]`; `make()` builds
 * a fresh empty value (an array or an object) for the operations that return fresh values.
 */
export function productParts<T>(keys: readonly (string | number)[], dicts: readonly unknown[], make: () => Rec): ProductParts<T> {
  const D = dicts as readonly Loose[];
  const n = keys.length;
  const interpInto = (out: T, t: number, a: T, b: T): T => {
    const o = out as unknown as Rec, x = a as unknown as Rec, y = b as unknown as Rec;
    for (let k = 0; k < n; k++) {
      const key = keys[k] as string | number;
      const d = D[k] as Loose;
      o[key] = d.interpInto ? d.interpInto(o[key], t, x[key], y[key]) : d.interp(t, x[key] as never, y[key] as never);
    }
    return out;
  };
  const prepare = (a: T, b: T): ((t: number) => T) => {
    const x = a as unknown as Rec, y = b as unknown as Rec;
    const fs = D.map((d, k) => {
      const key = keys[k] as string | number;
      if (d.prepare) return d.prepare(x[key], y[key]);
      const f = d.interp;
      const p = x[key], q = y[key];
      return (t: number) => f(t, p as never, q as never);
    });
    return (t) => {
      const o = make();
      for (let k = 0; k < n; k++) o[keys[k] as string | number] = (fs[k] as (t: number) => unknown)(t);
      return o as unknown as T;
    };
  };
  const prepareInto = (a: T, b: T): ((out: T, t: number) => T) => {
    const x = a as unknown as Rec, y = b as unknown as Rec;
    const fs = D.map((d, k) => fieldInto(d, x[keys[k] as string | number], y[keys[k] as string | number]));
    return (out, t) => {
      const o = out as unknown as Rec;
      for (let k = 0; k < n; k++) {
        const key = keys[k] as string | number;
        o[key] = (fs[k] as Into)(o[key], t);
      }
      return out;
    };
  };
  const parts: { -readonly [K in keyof ProductParts<T>]: ProductParts<T>[K] } = { interpInto, prepare, prepareInto };

  if (D.every((d) => typeof d.add === 'function' && typeof d.sub === 'function' && typeof d.scale === 'function' && 'zero' in d)) {
    const zero = make();
    for (let k = 0; k < n; k++) zero[keys[k] as string | number] = (D[k] as Loose).zero;
    const binary = (op: 'add' | 'sub', opInto: 'addInto' | 'subInto') => ({
      fresh: (a: T, b: T): T => {
        const o = make(), x = a as unknown as Rec, y = b as unknown as Rec;
        for (let k = 0; k < n; k++) {
          const key = keys[k] as string | number;
          o[key] = ((D[k] as Loose)[op] as (a: unknown, b: unknown) => unknown)(x[key], y[key]);
        }
        return o as unknown as T;
      },
      into: (out: T, a: T, b: T): T => {
        const o = out as unknown as Rec, x = a as unknown as Rec, y = b as unknown as Rec;
        for (let k = 0; k < n; k++) {
          const key = keys[k] as string | number;
          const d = D[k] as Loose;
          const f = d[opInto];
          o[key] = f ? f(o[key], x[key], y[key]) : (d[op] as (a: unknown, b: unknown) => unknown)(x[key], y[key]);
        }
        return out;
      },
    });
    const add = binary('add', 'addInto');
    const sub = binary('sub', 'subInto');
    parts.vectorSpace = {
      zero: zero as unknown as T,
      add: add.fresh,
      sub: sub.fresh,
      scale: (s, a) => {
        const o = make(), x = a as unknown as Rec;
        for (let k = 0; k < n; k++) {
          const key = keys[k] as string | number;
          o[key] = ((D[k] as Loose).scale as (s: number, a: unknown) => unknown)(s, x[key]);
        }
        return o as unknown as T;
      },
      addInto: add.into,
      subInto: sub.into,
      scaleInto: (out, s, a) => {
        const o = out as unknown as Rec, x = a as unknown as Rec;
        for (let k = 0; k < n; k++) {
          const key = keys[k] as string | number;
          const d = D[k] as Loose;
          o[key] = d.scaleInto ? d.scaleInto(o[key], s, x[key]) : (d.scale as (s: number, a: unknown) => unknown)(s, x[key]);
        }
        return out;
      },
    };
  }
  if (D.every((d) => typeof d.distance === 'function')) {
    parts.metric = {
      distance: (a, b) => {
        const x = a as unknown as Rec, y = b as unknown as Rec;
        if (n === 1) return ((D[0] as Loose).distance as (a: unknown, b: unknown) => number)(x[keys[0] as string | number], y[keys[0] as string | number]);
        let s = 0;
        for (let k = 0; k < n; k++) {
          const key = keys[k] as string | number;
          const d = ((D[k] as Loose).distance as (a: unknown, b: unknown) => number)(x[key], y[key]);
          s += d * d;
        }
        return Math.sqrt(s);
      },
    };
  }
  return parts;
}

function sameLength(fn: string, a: readonly unknown[], b: readonly unknown[]): void {
  if (a.length !== b.length) throw new RangeError(`${fn}: arrays must have the same length, got ${a.length} and ${b.length}`);
}

/**
 * What `arrayInterp(dict)` derives: `interpInto`, `prepare`, `prepareInto` elementwise, and the
 * vector space (when `dict` has one) and the ℓ² metric (when `dict` has one). The vector space's
 * `zero` is the empty array, which acts as the zero of every length: `add(a, [])` and
 * `sub(a, [])` are copies of `a`, `sub([], a)` is `scale(-1, a)`, and the laws hold for arrays of
 * one length together with it (an all-zero array of that length equals `[]` for them). Arrays
 * of different non-zero lengths are a `RangeError` naming the operation.
 */
export function arrayParts<A>(dict: Field<A>): ProductParts<readonly A[]> {
  const d = dict as unknown as Loose;
  const f = d.interp;
  type T = readonly A[];
  const interpInto = (out: T, t: number, a: T, b: T): T => {
    sameLength('arrayInterp', a, b);
    sameLength('arrayInterp.interpInto', out, a);
    const o = out as unknown[];
    const into = d.interpInto;
    for (let k = 0; k < a.length; k++) o[k] = into ? into(o[k], t, a[k], b[k]) : f(t, a[k] as never, b[k] as never);
    return out;
  };
  const prepare = (a: T, b: T): ((t: number) => T) => {
    sameLength('arrayInterp', a, b);
    const fs = a.map((x, k) => {
      if (d.prepare) return d.prepare(x, b[k]);
      const y = b[k];
      return (t: number) => f(t, x as never, y as never);
    });
    return (t) => fs.map((g) => g(t)) as T;
  };
  const prepareInto = (a: T, b: T): ((out: T, t: number) => T) => {
    sameLength('arrayInterp', a, b);
    const fs = a.map((x, k) => fieldInto(d, x, b[k]));
    return (out, t) => {
      sameLength('arrayInterp.prepareInto', out, a);
      const o = out as unknown[];
      for (let k = 0; k < fs.length; k++) o[k] = (fs[k] as Into)(o[k], t);
      return out;
    };
  };
  const parts: { -readonly [K in keyof ProductParts<T>]: ProductParts<T>[K] } = { interpInto, prepare, prepareInto };
  const { add, sub, scale } = d;
  if (add && sub && scale && 'zero' in d) {
    const zero: T = Object.freeze([]) as T;
    const scaleArr = (s: number, a: T): T => a.map((x) => scale(s, x)) as T;
    const binary = (op: (a: unknown, b: unknown) => unknown, name: string, zeroLeft: (b: T) => T) => (a: T, b: T): T => {
      if (b.length === 0) return a.slice();
      if (a.length === 0) return zeroLeft(b);
      sameLength(`arrayInterp.${name}`, a, b);
      return a.map((x, k) => op(x, b[k])) as T;
    };
    const addA = binary(add, 'add', (b) => b.slice());
    const subA = binary(sub, 'sub', (b) => scaleArr(-1, b));
    parts.vectorSpace = { zero, add: addA, sub: subA, scale: scaleArr };
  }
  const dist = d.distance;
  if (dist) {
    const zeroOf = 'zero' in d ? d.zero : undefined;
    parts.metric = {
      distance: (a, b) => {
        if (a.length !== b.length && zeroOf !== undefined && (a.length === 0 || b.length === 0)) {
          // The empty array is the zero of every length.
          const v = a.length === 0 ? b : a;
          let s = 0;
          for (const x of v) {
            const e = dist(x, zeroOf);
            s += e * e;
          }
          return Math.sqrt(s);
        }
        sameLength('arrayInterp.distance', a, b);
        let s = 0;
        for (let k = 0; k < a.length; k++) {
          const e = dist(a[k], b[k]);
          s += e * e;
        }
        return Math.sqrt(s);
      },
    };
  }
  return parts;
}
