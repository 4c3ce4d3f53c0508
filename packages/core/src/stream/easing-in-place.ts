/**
 * In-place forms of the library's easings, for per-frame loops that must not allocate.
 *
 * Why: a loop that calls an easing `e(u)` at a call site that sees many different easings may be
 * optimised without inlining the call, and a double passed to or returned from a call that is not
 * inlined is boxed (one heap number per call). An in-place form `a(U, n)` takes no double and
 * returns none: it maps `U[0 .. n - 1]` (a `Float64Array`) in place, with its arithmetic in its
 * own body (the module-level helpers it calls take their doubles through typed arrays too), so the
 * loop writes `U[0] = u; a(U, 1); u = U[0]` and nothing crosses the call boundary but pointers and
 * small integers, whatever V8 inlines.
 *
 * Every easing this library builds carries one (`easings.*`, `steps`, `cubicBezierEasing`,
 * `cssEasing`, `linearEasing`, `springEasing`); a user's own `(t) => number` has none.
 *
 * Laws (property-tested): for a library easing `e` with in-place form `a`, after `a(U, n)` each
 * `U[i]` (`i < n`) is `Object.is`-equal to `e` of its value before, and `a` throws where `e`
 * throws (a NaN input); `easingInPlace(f)` is `undefined` for any function not built here.
 *
 * This module imports nothing, so the timeline and the kernels can ask it without bringing any
 * easing into a bundle that does not use one.
 * @module
 */

/**
 * The in-place form of a library easing: maps `U[0 .. n - 1]` through the easing, in place.
 * Takes and returns no double, so a loop calling it allocates nothing even when the call is not
 * inlined (see {@link easingInPlace}).
 */
export type EasingInPlace = (U: Float64Array, n: number) => void;

const forms = /* @__PURE__ */ new WeakMap<object, EasingInPlace>();

/** Registers `a` as the in-place form of `easing` (for the library's easing builders); returns `easing`. */
export function withInPlace<E extends (t: number) => number>(easing: E, a: EasingInPlace): E {
  forms.set(easing, a);
  return easing;
}

/**
 * The in-place form of an easing built by this library (`easings.*`, `steps`,
 * `cubicBezierEasing`, `cssEasing`, `linearEasing`, `springEasing`), else `undefined` (a user's
 * function). `a(U, n)` maps `U[0 .. n - 1]` through the easing in place, with exactly the values
 * the easing returns; it passes no double across a call, so a per-frame loop that calls it
 * (`U[0] = u; a(U, 1); u = U[0]`) allocates nothing whether or not V8 inlines the call. Look it
 * up once, when a binding is made, not per frame (it is a `WeakMap` lookup).
 * @example
 * const a = easingInPlace(easings.quadIn);
 * const U = new Float64Array([0.5, 2]);
 * if (a) a(U, 2);
 * Array.from(U); // [0.25, 3]
 * easingInPlace((t) => t * t); // undefined
 */
export function easingInPlace(easing: (t: number) => number): EasingInPlace | undefined {
  return forms.get(easing);
}

/**
 * {@link easingInPlace} of `easing`, or for a user's function a loop calling it (`U[i] =
 * easing(U[i])`: the same values, but its number is boxed where V8 does not inline that call). For
 * the library's per-frame loops, which then call every easing one way.
 */
export function inPlaceOf(easing: (t: number) => number): EasingInPlace {
  return (
    forms.get(easing) ??
    ((U, n) => {
      for (let i = 0; i < n; i++) U[i] = easing(U[i] as number);
    })
  );
}
