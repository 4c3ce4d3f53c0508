/**
 * Shared fast-check arbitraries for the property tests: finite doubles in a sane range, bases,
 * quaternions, colours, vectors, and random compositions of numeric streams (a recursive
 * arbitrary over the generators and combinators of @kinema/core). Each composed stream carries a
 * readable label, printed by fast-check in counterexamples.
 */
import fc from 'fast-check';
import {
  bSpline,
  baseDownSample,
  baseRotate,
  baseScale,
  baseWith,
  bezier,
  catmullRom,
  ease,
  easings,
  linear,
  map,
  numberInterp,
  qnormalize,
  repeat,
  repeatDropped,
  reverse,
  rock,
  seq,
  slidingWindow,
  steps,
  withBase,
  zip,
  type Base,
  type Quat,
  type Rgba,
  type Stream,
  type Vec2,
  type Vec3,
  type Vec4,
} from '@kinema/core';

/** Finite doubles in [-1e6, 1e6] (no NaN, no infinities): sane endpoint and control values. */
export const finiteDouble: fc.Arbitrary<number> = fc.double({ min: -1e6, max: 1e6, noNaN: true, noDefaultInfinity: true });

/** Small finite doubles in [-100, 100]. */
export const smallDouble: fc.Arbitrary<number> = fc.double({ min: -100, max: 100, noNaN: true, noDefaultInfinity: true });

/** An interpolation parameter in [0, 1]. */
export const unitParam: fc.Arbitrary<number> = fc.double({ min: 0, max: 1, noNaN: true });

/** An interpolation parameter in [-1, 2] (extrapolating on both sides). */
export const extrapParam: fc.Arbitrary<number> = fc.double({ min: -1, max: 2, noNaN: true });

/** A base value: finite, mostly in [0, 1], sometimes outside (translated or scaled bases). */
export const baseValue: fc.Arbitrary<number> = fc.oneof(unitParam, fc.double({ min: -2, max: 3, noNaN: true }));

/** A random base: an array of finite numbers, in any order, possibly empty. */
export const randomBase: fc.Arbitrary<Base> = fc.array(baseValue, { maxLength: 24 });

/** `baseWith(n)` for a random n in 1..40. */
export const baseWithArb: fc.Arbitrary<Base> = fc.integer({ min: 1, max: 40 }).map((n) => baseWith(n));

/** Either kind of base. */
export const anyBase: fc.Arbitrary<Base> = fc.oneof(randomBase, baseWithArb);

/** A byte 0..255. */
export const byte: fc.Arbitrary<number> = fc.integer({ min: 0, max: 255 });

/** An RGBA colour of bytes. */
export const byteColor: fc.Arbitrary<readonly [number, number, number, number]> = fc.tuple(byte, byte, byte, byte);

/** An sRGB colour with alpha, components in [0, 1]. */
export const rgba: fc.Arbitrary<Rgba> = fc.tuple(unitParam, unitParam, unitParam, unitParam);

/** Vectors of small finite doubles. */
export const vec2: fc.Arbitrary<Vec2> = fc.tuple(smallDouble, smallDouble);
export const vec3: fc.Arbitrary<Vec3> = fc.tuple(smallDouble, smallDouble, smallDouble);
export const vec4: fc.Arbitrary<Vec4> = fc.tuple(smallDouble, smallDouble, smallDouble, smallDouble);

/** A quaternion of length at least 0.1 (not normalised). */
export const quat: fc.Arbitrary<Quat> = fc
  .tuple(fc.double({ min: -1, max: 1, noNaN: true }), fc.double({ min: -1, max: 1, noNaN: true }), fc.double({ min: -1, max: 1, noNaN: true }), fc.double({ min: -1, max: 1, noNaN: true }))
  .filter((q) => Math.hypot(...q) >= 0.1);

/** A unit quaternion. */
export const unitQuat: fc.Arbitrary<Quat> = quat.map((q) => qnormalize(q));

/** A numeric stream with a label naming how it was built (shown in counterexamples). */
export interface LabelledStream {
  readonly label: string;
  readonly stream: Stream<number>;
}

function labelled(label: string, stream: Stream<number>): LabelledStream {
  return { label, stream, [fc.toStringMethod]: () => label } as LabelledStream;
}

const pt = smallDouble;
const fmt = (v: number) => String(Math.round(v * 1000) / 1000);

/** Leaves: the pointwise generators over numbers. */
export const leafStream: fc.Arbitrary<LabelledStream> = fc.oneof(
  fc.tuple(pt, pt).map(([a, b]) => labelled(`linear(${fmt(a)}, ${fmt(b)})`, linear(numberInterp, a, b))),
  fc.tuple(pt, pt, pt, pt).map((p) => labelled(`bezier(${p.map(fmt).join(', ')})`, bezier(numberInterp, ...p))),
  fc.tuple(pt, pt, pt, pt).map((p) => labelled(`catmullRom(${p.map(fmt).join(', ')})`, catmullRom(numberInterp, ...p))),
  fc.tuple(pt, pt, pt, pt).map((p) => labelled(`bSpline(${p.map(fmt).join(', ')})`, bSpline(numberInterp, ...p))),
  fc
    .tuple(fc.array(pt, { minLength: 4, maxLength: 8 }), fc.constantFrom('bSpline' as const, 'catmullRom' as const))
    .map(([p, seg]) => labelled(`slidingWindow([${p.map(fmt).join(', ')}], ${seg})`, slidingWindow(numberInterp, p, seg))),
);

const easingChoice = fc.constantFrom(
  ['quadIn', easings.quadIn] as const,
  ['cubicOut', easings.cubicOut] as const,
  ['sineInOut', easings.sineInOut] as const,
  ['backOut', easings.backOut] as const,
  ['steps(3)', steps(3)] as const,
);

const baseFn = fc.oneof(
  fc.integer({ min: -6, max: 6 }).map((s) => [`baseRotate(${s})`, (b: Base) => baseRotate(b, s)] as const),
  fc.integer({ min: 1, max: 4 }).map((s) => [`baseDownSample(${s})`, (b: Base) => baseDownSample(b, s)] as const),
  fc.double({ min: -2, max: 2, noNaN: true }).map((s) => [`baseScale(${fmt(s)})`, (b: Base) => baseScale(b, s)] as const),
);

/**
 * Random finite compositions of numeric streams: leaves from {@link leafStream}, combined with
 * map, zip (then mapped to a number), seq, rock, reverse, repeat, repeatDropped, withBase
 * (baseRotate / baseDownSample / baseScale) and ease. Depth at most 4, so lengths stay small.
 */
export const composedStream: fc.Arbitrary<LabelledStream> = fc.letrec<{ s: LabelledStream }>((tie) => ({
  s: fc.oneof(
    { maxDepth: 4, depthIdentifier: 'composedStream' },
    leafStream,
    fc.tuple(tie('s'), fc.double({ min: -3, max: 3, noNaN: true }), smallDouble).map(([x, k, c]) =>
      labelled(`map(${x.label}, v => ${fmt(k)} * v + ${fmt(c)})`, map(x.stream, (v) => k * v + c)),
    ),
    fc.tuple(tie('s'), tie('s')).map(([x, y]) =>
      labelled(`map(zip(${x.label}, ${y.label}), ([a, b]) => a - 2 * b)`, map(zip(x.stream, y.stream), ([a, b]) => a - 2 * b)),
    ),
    fc.tuple(tie('s'), tie('s')).map(([x, y]) => labelled(`seq(${x.label}, ${y.label})`, seq(x.stream, y.stream))),
    tie('s').map((x) => labelled(`rock(${x.label})`, rock(x.stream))),
    tie('s').map((x) => labelled(`reverse(${x.label})`, reverse(x.stream))),
    fc.tuple(tie('s'), fc.integer({ min: 0, max: 3 })).map(([x, n]) => labelled(`repeat(${x.label}, ${n})`, repeat(x.stream, n))),
    fc.tuple(tie('s'), fc.integer({ min: 0, max: 3 })).map(([x, n]) =>
      labelled(`repeatDropped(${x.label}, ${n})`, repeatDropped(x.stream, n)),
    ),
    fc.tuple(tie('s'), baseFn).map(([x, [name, f]]) => labelled(`withBase(${x.label}, ${name})`, withBase(x.stream, f))),
    fc.tuple(tie('s'), easingChoice).map(([x, [name, e]]) => labelled(`ease(${x.label}, ${name})`, ease(x.stream, e))),
  ),
})).s;
