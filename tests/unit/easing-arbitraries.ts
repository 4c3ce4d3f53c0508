/**
 * fast-check arbitraries of the library's easings: every named easing, and the factories with
 * random parameters (`cubicBezierEasing`, `steps`, `cssEasing`, `linearEasing`, `springEasing`),
 * each labelled for counterexamples. Shared by the in-place form tests and the eased-path tests.
 */
import fc from 'fast-check';
import * as kinema from '@kinema/core';
import type { Easing, LinearStop, StepPosition } from '@kinema/core';

/** A library easing and how it was made. */
export interface LabelledEasing {
  readonly label: string;
  readonly e: Easing;
}

const labelled = (label: string, e: Easing): LabelledEasing => ({ label, e, toString: () => label }) as LabelledEasing;

/** The easing arbitraries built with `core`'s functions (a module instance of its own, e.g. after `vi.resetModules()`). */
export function easingArbitraries(core: typeof kinema): { namedEasing: fc.Arbitrary<LabelledEasing>; libraryEasing: fc.Arbitrary<LabelledEasing> } {
  const { cssEasing, cubicBezierEasing, easings, linearEasing, springEasing, steps } = core;
  /** Every easing of `easings`. */
  const namedEasing: fc.Arbitrary<LabelledEasing> = fc.constantFrom(...(Object.keys(easings) as (keyof typeof easings)[])).map((k) => labelled(`easings.${k}`, easings[k]));

  const unit = fc.double({ min: 0, max: 1, noNaN: true });

  /** `cubicBezierEasing(x1, y1, x2, y2)` with x in [0, 1] and y in [-3, 3] (now and then a huge y). */
  const bezierEasing: fc.Arbitrary<LabelledEasing> = fc
    .tuple(fc.oneof(unit, fc.constantFrom(0, 1)), fc.oneof(fc.double({ min: -3, max: 3, noNaN: true }), fc.constantFrom(0, 1, 1e300)), fc.oneof(unit, fc.constantFrom(0, 1)), fc.oneof(fc.double({ min: -3, max: 3, noNaN: true }), fc.constantFrom(0, 1, -1e300)))
    .map(([x1, y1, x2, y2]) => labelled(`cubicBezierEasing(${x1}, ${y1}, ${x2}, ${y2})`, cubicBezierEasing(x1, y1, x2, y2)));

  const POSITIONS: readonly StepPosition[] = ['jump-start', 'jump-end', 'jump-none', 'jump-both', 'start', 'end'];

  /** `steps(n, position)`. */
  const stepsEasing: fc.Arbitrary<LabelledEasing> = fc
    .tuple(fc.integer({ min: 2, max: 40 }), fc.constantFrom(...POSITIONS))
    .map(([n, p]) => labelled(`steps(${n}, ${p})`, steps(n, p)));

  /** `cssEasing` of keywords, functions and `linear()` text. */
  const cssTextEasing: fc.Arbitrary<LabelledEasing> = fc
    .constantFrom('ease', 'ease-in', 'ease-out', 'ease-in-out', 'step-start', 'step-end', 'linear', 'cubic-bezier(.2, 1.4, .6, 1)', 'steps(4, jump-both)', 'linear(0, 0.25 75%, 1)', 'linear(0, 1 50% 50%, 0.3, 1)', 'linear(1, -1 20%, 2)')
    .map((text) => labelled(`cssEasing(${JSON.stringify(text)})`, cssEasing(text)));

  const stop: fc.Arbitrary<LinearStop> = fc.oneof(
    fc.double({ min: -2, max: 2, noNaN: true }),
    fc.record({ value: fc.double({ min: -2, max: 2, noNaN: true }), at: fc.double({ min: -0.5, max: 1.5, noNaN: true }) }),
    fc.record({ value: fc.double({ min: -2, max: 2, noNaN: true }), at: fc.tuple(fc.double({ min: -0.5, max: 1.5, noNaN: true }), fc.double({ min: -0.5, max: 1.5, noNaN: true })) }),
  );

  /** `linearEasing(stops)` with 2 to 6 random stops. */
  const linearStopsEasing: fc.Arbitrary<LabelledEasing> = fc
    .array(stop, { minLength: 2, maxLength: 6 })
    .map((stops) => labelled(`linearEasing(${JSON.stringify(stops)})`, linearEasing(stops)));

  /** `springEasing` with physical parameters (every regime) or a bounce, and an initial velocity. */
  const springEasingArb: fc.Arbitrary<LabelledEasing> = fc.oneof(
    fc
      .record({ stiffness: fc.double({ min: 1, max: 1000, noNaN: true }), damping: fc.double({ min: 0.5, max: 80, noNaN: true }), mass: fc.double({ min: 0.1, max: 5, noNaN: true }), velocity: fc.double({ min: -20, max: 20, noNaN: true }) })
      .map((o) => labelled(`springEasing(${JSON.stringify(o)})`, springEasing(o))),
    fc.double({ min: -0.9, max: 0.9, noNaN: true }).map((bounce) => labelled(`springEasing({ bounce: ${bounce} })`, springEasing({ bounce }))),
  );

  /** Any library easing. */
  const libraryEasing: fc.Arbitrary<LabelledEasing> = fc.oneof(namedEasing, bezierEasing, stepsEasing, cssTextEasing, linearStopsEasing, springEasingArb);
  return { namedEasing, libraryEasing };
}

const mine = /* @__PURE__ */ easingArbitraries(kinema);
/** Every easing of `easings`. */
export const namedEasing: fc.Arbitrary<LabelledEasing> = mine.namedEasing;
/** Any library easing (`easings.*`, and the factories with random parameters). */
export const libraryEasing: fc.Arbitrary<LabelledEasing> = mine.libraryEasing;

/** An easing input: mostly in [0, 1], sometimes outside (an overshooting easing's output), the ends and their neighbours. */
export const easingInput: fc.Arbitrary<number> = fc.oneof(
  fc.double({ min: 0, max: 1, noNaN: true }),
  fc.double({ min: -3, max: 4, noNaN: true }),
  fc.constantFrom(0, -0, 1, 0.5, Number.MIN_VALUE, 1 - 2 ** -53, 1 + 2 ** -52, -1e300, 1e300),
  fc.double({ noNaN: true }),
);
