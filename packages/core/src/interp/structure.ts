/**
 * Structure a dictionary may carry beyond `interp`: a vector space (`zero`, `add`, `sub`,
 * `scale`) and a metric (`distance`). Springs, derivatives, arc length and constant speed are
 * generic over these.
 *
 * How they attach: as extra members of the value's own dictionary, so one dictionary serves
 * every feature (`numberInterp` is an `Interp<number> & VectorSpace<number> & Metric<number>`,
 * and `arcLength(x, vec3Interp)` needs nothing else). A dictionary that has no such structure
 * (bytes, integers) simply lacks the members; the combinators (`tupleInterp`, `structInterp`,
 * `arrayInterp`) carry them exactly when every field has them.
 *
 * Laws (property-tested for every dictionary in `tests/unit/core/structure-laws.test.ts`), with
 * floating-point equality meaning "within `1e-9 · (1 + |magnitude|)` per component" unless a
 * dictionary says otherwise:
 * - vector space: `add` is associative and commutative, `zero` is its identity,
 *   `add(a, sub(zero, a))` is `zero`, `sub(a, b)` is `add(a, scale(-1, b))`,
 *   `scale(1, a)` is `a`, `scale(s, scale(r, a))` is `scale(s * r, a)`, and `scale` distributes
 *   over `add` and over the sum of scalars;
 * - metric: `distance(a, b) >= 0`, `distance(a, a) === 0` (exactly), symmetry (exactly), and the
 *   triangle inequality `distance(a, c) <= distance(a, b) + distance(b, c)` (within the same
 *   tolerance);
 * - `addInto`, `subInto`, `scaleInto`, when present, write what `add`, `sub`, `scale` return into
 *   `out` and return it; `out` may be one of the arguments.
 * @module
 */

/**
 * A real vector space over values of type `A`: the structure springs, derivatives and finite
 * differences need. Operations return fresh values and never mutate their arguments.
 *
 * Axioms (exact over the reals, within `1e-9 · (1 + |magnitude|)` per component in floating
 * point): `add` associative and commutative with identity `zero`; `sub(a, b) = add(a, scale(-1, b))`;
 * `scale(1, a) = a`; `scale(s, scale(r, a)) = scale(s·r, a)`; `scale(s, add(a, b)) =
 * add(scale(s, a), scale(s, b))`; `scale(s + r, a) = add(scale(s, a), scale(r, a))`.
 * @example
 * numberInterp.add(2, numberInterp.scale(3, 4)); // 14
 */
export interface VectorSpace<A> {
  /** The additive identity. */
  readonly zero: A;
  /** `a + b`. */
  readonly add: (a: A, b: A) => A;
  /** `a − b`. */
  readonly sub: (a: A, b: A) => A;
  /** `s · a`. */
  readonly scale: (s: number, a: A) => A;
  /** Optional allocation-free `add`: writes `a + b` into `out` (which may be `a` or `b`). */
  readonly addInto?: (out: A, a: A, b: A) => A;
  /** Optional allocation-free `sub`: writes `a − b` into `out` (which may be `a` or `b`). */
  readonly subInto?: (out: A, a: A, b: A) => A;
  /** Optional allocation-free `scale`: writes `s · a` into `out` (which may be `a`). */
  readonly scaleInto?: (out: A, s: number, a: A) => A;
}

/**
 * A metric on values of type `A`: `distance(a, b)` is non-negative, zero on equal values,
 * symmetric, and obeys the triangle inequality (within `1e-9 · (1 + distances)` in floating
 * point). Arc length and constant speed are generic over it.
 * @example
 * vec2Interp.distance([0, 0], [3, 4]); // 5
 */
export interface Metric<A> {
  /** The distance from `a` to `b`. */
  readonly distance: (a: A, b: A) => number;
}

/** Any vector-space dictionary, whatever its value type (a constraint for the builders). */
export interface AnyVectorSpace {
  readonly zero: unknown;
  readonly add: (a: never, b: never) => unknown;
  readonly sub: (a: never, b: never) => unknown;
  readonly scale: (s: number, a: never) => unknown;
}

/** Any metric dictionary, whatever its value type (a constraint for the builders). */
export interface AnyMetric {
  readonly distance: (a: never, b: never) => number;
}
