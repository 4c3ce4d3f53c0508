/**
 * A fuzzer of `@kinema/core`'s public surface, as untyped JavaScript would use it: random
 * compositions (depth at most 5) of every generator and combinator, over random bases, with
 * random hostile arguments (NaN, ±Infinity, 1e308, -0, undefined, null, strings, wrong-length
 * arrays, objects with prototype keys, huge integers), applied through `frames`, `sample`,
 * `take`, `sampleInto`, `run` and timelines.
 *
 * The oracle, for every case:
 * - it either throws a `TypeError`/`RangeError` whose message starts with a public function's
 *   name and a colon, or returns;
 * - what it returns satisfies the laws of semantics.md: frame counts (pointwise n, zip min, seq
 *   halves, repeat k·L, repeatDropped k·(L−1), loops infinite, take min(n, L)), `frames(x, b).at(i)`
 *   equal to `sample(x, b)[i]`, `sampleInto` equal to `sample` flattened, `run` running every
 *   frame once in order;
 * - every number in every frame is finite, unless the composition holds a value the library
 *   cannot check (a `constant` of a non-finite value) or an easing (easings are checked by their
 *   own tests; see the note at `EASED`);
 * - no case runs longer than `BUDGET_MS` (a hang detector, not a timing assertion).
 *
 * Cases per run: `FUZZ_RUNS` (default 100,000, split over the properties below). On a failure,
 * fast-check prints the seed and path; replay with `FUZZ_SEED=<seed>`.
 */
import fc from 'fast-check';
import { describe, expect, test } from 'vitest';
import * as K from '@kinema/core';
import type { Base, Stream } from '@kinema/core';
import { allFinite, isClearError } from './hostile-calls.js';

// eslint-disable-next-line @typescript-eslint/no-explicit-any
const U = K as any;

/** Per-case budget: a hang detector (a case normally takes well under a millisecond). */
const BUDGET_MS = 250;
const TOTAL = Number(process.env.FUZZ_RUNS ?? 100_000);
const SEED = process.env.FUZZ_SEED === undefined ? undefined : Number(process.env.FUZZ_SEED);
const params = (share: number): fc.Parameters<unknown> => ({ numRuns: Math.max(1, Math.round(TOTAL * share)), ...(SEED === undefined ? {} : { seed: SEED }) });

/** A failed law: an `Error` that is neither a `TypeError` nor a `RangeError`, so it is never taken for a clear error. */
class LawBroken extends Error {}
function law(ok: boolean, what: string): void {
  if (!ok) throw new LawBroken(what);
}

/** Outcomes so far: cases that returned (their laws checked) and cases that threw a clear error. */
const outcomes = { returned: 0, clearError: 0 };

/** Runs one case under the oracle's error rule and the time budget. */
function oracle(label: string, body: () => void): void {
  const t0 = performance.now();
  try {
    body();
    outcomes.returned++;
  } catch (e) {
    outcomes.clearError++;
    if (e instanceof LawBroken) throw new Error(`${label}: ${e.message}`);
    if (!isClearError(e)) throw new Error(`${label}: not a clear error: ${e instanceof Error ? `${e.name}: ${e.message}` : String(e)}`);
  }
  const dt = performance.now() - t0;
  if (dt > BUDGET_MS) throw new Error(`${label}: took ${dt.toFixed(0)} ms (budget ${BUDGET_MS} ms)`);
}

function str(v: unknown): string {
  if (typeof v === 'number') return Object.is(v, -0) ? '-0' : String(v);
  if (typeof v === 'function') return 'fn';
  if (v === undefined) return 'undefined';
  try {
    const s = JSON.stringify(v, (_k, x: unknown) => (typeof x === 'number' && !Number.isFinite(x) ? String(x) : x === undefined ? 'undefined' : x));
    return s === undefined ? String(v) : s.length > 60 ? `${s.slice(0, 57)}...` : s;
  } catch {
    return String(v);
  }
}

// ---------------------------------------------------------------------------------------------
// Hostile scalars.

const protoKeyed = Object.create({ x: 1, 0: 1, length: 4 }) as object;
const hostileScalar: fc.Arbitrary<unknown> = fc.constantFrom<unknown>(
  NaN, Infinity, -Infinity, 1e308, -1e308, -0, 2 ** 53 + 2, 1e21, 5e-324, 2 ** 31, 2 ** 32, -(2 ** 40),
  undefined, null, '1', 'abc', '', {}, [], true, protoKeyed, [NaN], [1, 2], Symbol.iterator,
);
const small = fc.double({ min: -50, max: 50, noNaN: true, noDefaultInfinity: true });
/** A number, sometimes hostile. */
const num: fc.Arbitrary<unknown> = fc.oneof({ weight: 9, arbitrary: small }, { weight: 1, arbitrary: hostileScalar });
/** A count, sometimes hostile (huge, negative, fractional, not a number). */
const count: fc.Arbitrary<unknown> = fc.oneof(
  { weight: 8, arbitrary: fc.integer({ min: 0, max: 4 }) },
  { weight: 1, arbitrary: fc.constantFrom<unknown>(-1, 0.5, NaN, Infinity, 2 ** 24 + 1, 2 ** 31, 2 ** 32, 1e308, '2', null, undefined) },
);

// ---------------------------------------------------------------------------------------------
// Dictionaries and their values.

interface Dict {
  readonly name: string;
  readonly I: K.Interp<unknown>;
  readonly good: fc.Arbitrary<unknown>;
  readonly bad: fc.Arbitrary<unknown>;
}

const tupleOf = (n: number) => fc.array(small, { minLength: n, maxLength: n });
const badVec = (n: number): fc.Arbitrary<unknown> =>
  fc.oneof(
    hostileScalar,
    fc.array(small, { minLength: 0, maxLength: n + 2 }).filter((a) => a.length !== n),
    fc.tuple(tupleOf(n), fc.nat({ max: n - 1 }), hostileScalar).map(([a, k, h]) => Object.assign(a.slice(), { [k]: h })),
  );
const quat = tupleOf(4).filter((q) => Math.hypot(...q) > 0.1);
const unit = fc.double({ min: 0, max: 1, noNaN: true });
const rgba = fc.tuple(unit, unit, unit, unit);
const byte = fc.integer({ min: 0, max: 255 });

function dict(name: string, I: K.Interp<unknown>, good: fc.Arbitrary<unknown>, bad: fc.Arbitrary<unknown>): Dict {
  return { name, I, good, bad };
}
const dicts: readonly Dict[] = [
  dict('numberInterp', K.numberInterp as K.Interp<unknown>, small, hostileScalar),
  dict('integerInterp', K.integerInterp as K.Interp<unknown>, fc.integer({ min: -100, max: 100 }), hostileScalar),
  dict('byteInterp', K.byteInterp as K.Interp<unknown>, byte, hostileScalar),
  dict('bytePaperInterp', K.bytePaperInterp as K.Interp<unknown>, byte, hostileScalar),
  dict('smoothInterp', K.smoothInterp as K.Interp<unknown>, small, hostileScalar),
  dict('vec2Interp', K.vec2Interp as K.Interp<unknown>, tupleOf(2), badVec(2)),
  dict('vec3Interp', K.vec3Interp as K.Interp<unknown>, tupleOf(3), badVec(3)),
  dict('vec4Interp', K.vec4Interp as K.Interp<unknown>, tupleOf(4), badVec(4)),
  dict('color4Interp(numberInterp)', K.color4Interp(K.numberInterp) as K.Interp<unknown>, tupleOf(4), badVec(4)),
  dict('color4Interp(byteInterp)', K.color4Interp(K.byteInterp) as K.Interp<unknown>, fc.tuple(byte, byte, byte, byte), badVec(4)),
  dict('quatSlerp', K.quatSlerp as K.Interp<unknown>, quat, fc.oneof(badVec(4), fc.constant([0, 0, 0, 0]), fc.constant([1e-200, 0, 0, 0]))),
  dict('quatSlerpShortest', K.quatSlerpShortest as K.Interp<unknown>, quat, fc.oneof(badVec(4), fc.constant([0, 0, 0, 0]))),
  dict('oklabInterp', K.oklabInterp as K.Interp<unknown>, rgba, fc.oneof(badVec(4), fc.constant([1e7, 0, 0, 1]))),
  dict(
    'tupleInterp(numberInterp, vec2Interp)',
    K.tupleInterp(K.numberInterp, K.vec2Interp) as K.Interp<unknown>,
    fc.tuple(small, tupleOf(2)),
    fc.oneof(hostileScalar, fc.tuple(hostileScalar, tupleOf(2)), fc.tuple(small, badVec(2)), fc.constant([1])),
  ),
  dict(
    'structInterp({ a: numberInterp, q: quatSlerp })',
    K.structInterp({ a: K.numberInterp, q: K.quatSlerp }) as K.Interp<unknown>,
    fc.record({ a: small, q: quat }),
    fc.oneof(hostileScalar, fc.record({ a: hostileScalar, q: quat }), fc.constant({ a: 1 }), fc.constant(Object.create({ a: 1, q: [1, 0, 0, 0] }) as object), fc.constant({ toString: 1, a: 0 })),
  ),
  dict('arrayInterp(numberInterp)', K.arrayInterp(K.numberInterp) as K.Interp<unknown>, tupleOf(3), fc.oneof(badVec(3), fc.constant('abc'))),
  dict(
    'mapInterp(numberInterp, deg)',
    K.mapInterp(K.numberInterp, (d: { deg: number }) => d.deg, (deg: number) => ({ deg })) as K.Interp<unknown>,
    small.map((deg) => ({ deg })),
    fc.oneof(hostileScalar, hostileScalar.map((deg) => ({ deg }))),
  ),
];

const value = (d: Dict) => fc.oneof({ weight: 12, arbitrary: d.good }, { weight: 1, arbitrary: d.bad });

// ---------------------------------------------------------------------------------------------
// Compositions.

/** A composition: how to build it, its frame count on `n` base values, whether its values can be unchecked garbage. */
interface Node {
  readonly label: string;
  readonly build: () => unknown;
  /** Frame count on a base of `n` values (valid once building and applying succeeded). */
  readonly len: (n: number) => number;
  /** Holds a value no dictionary checked (a non-finite `constant`) or an easing. */
  readonly tainted: boolean;
}

const node = (label: string, build: () => unknown, len: (n: number) => number, tainted: boolean): Node =>
  ({ label, build, len, tainted, [fc.toStringMethod]: () => label }) as Node;
const pointLen = (n: number) => n;
/** A hostile argument as a number for the expected-length formulas (they are only used once the call succeeded). */
const asNum = (v: unknown): number => (typeof v === 'number' ? v : NaN);

const leaf: fc.Arbitrary<Node> = fc.nat({ max: dicts.length - 1 }).chain((k) => {
  const d = dicts[k] as Dict;
  const v = value(d);
  const args = (m: number) => fc.array(v, { minLength: m, maxLength: m });
  // Sometimes fewer control points than the generator needs (arity from untyped code).
  const arity = (m: number) => fc.oneof({ weight: 15, arbitrary: args(m) }, { weight: 1, arbitrary: fc.nat({ max: m - 1 }).chain((j) => args(j)) });
  const call = (g: string, xs: readonly unknown[]) => `${g}(${d.name}, ${xs.map(str).join(', ')})`;
  return fc.oneof(
    arity(2).map((xs) => node(call('linear', xs), () => U.linear(d.I, ...xs), pointLen, false)),
    arity(4).map((xs) => node(call('bezier', xs), () => U.bezier(d.I, ...xs), pointLen, false)),
    arity(4).map((xs) => node(call('catmullRom', xs), () => U.catmullRom(d.I, ...xs), pointLen, false)),
    arity(4).map((xs) => node(call('bSpline', xs), () => U.bSpline(d.I, ...xs), pointLen, false)),
    fc
      .tuple(fc.array(v, { minLength: 0, maxLength: 7 }), fc.oneof({ weight: 8, arbitrary: fc.constantFrom<unknown>('bSpline', 'catmullRom', undefined) }, { weight: 1, arbitrary: hostileScalar }))
      .map(([ps, seg]) => node(`slidingWindow(${d.name}, [${ps.map(str).join(', ')}], ${str(seg)})`, () => U.slidingWindow(d.I, ps, seg), pointLen, false)),
    fc.oneof({ weight: 6, arbitrary: d.good }, { weight: 1, arbitrary: hostileScalar }).map((c) => node(`constant(${str(c)})`, () => K.constant(c), () => Infinity, !allFinite(c))),
  );
});

const notAStream: fc.Arbitrary<Node> = fc
  .constantFrom<unknown>(null, undefined, 3, 'x', {}, { frames: 1 }, [])
  .map((x) => node(`${str(x)} (not a stream)`, () => x, () => 0, false));

/** Functions given to `map`: finite in, finite out. */
const mapFns: readonly (readonly [string, (v: unknown) => unknown])[] = [
  ['v => v', (v) => v],
  ['v => [v, v]', (v) => [v, v]],
  ['v => (typeof v === "number" ? v / 2 + 1 : v)', (v) => (typeof v === 'number' ? v / 2 + 1 : v)],
];

/** Base transformations given to `withBase`: a label, the function, the length it makes of `n` values. */
const baseFns: fc.Arbitrary<readonly [string, (b: Base) => Base, (n: number) => number]> = fc.oneof(
  num.map((s) => [`b => baseRotate(b, ${str(s)})`, (b: Base) => U.baseRotate(b, s), (n: number) => n] as const),
  num.map((s) => [`b => baseDownSample(b, ${str(s)})`, (b: Base) => U.baseDownSample(b, s), (n: number) => Math.ceil(n / asNum(s))] as const),
  num.map((s) => [`b => baseScale(b, ${str(s)})`, (b: Base) => U.baseScale(b, s), (n: number) => n] as const),
  num.map((s) => [`b => baseTranslate(b, ${str(s)})`, (b: Base) => U.baseTranslate(b, s), (n: number) => n] as const),
  fc.constantFrom<unknown>([NaN], 'abc', null, [1e308], [0, undefined]).map((r) => [`() => ${str(r)}`, (() => r) as (b: Base) => Base, () => 0] as const),
);

/**
 * Easings given to `ease`. EASED: compositions with an easing are left out of the finite-value
 * oracle (an easing may leave [0, 1] and feed a curve a large parameter); the error rule and the
 * length laws still apply to them.
 */
const easingChoice = fc.oneof(
  fc.constantFrom(...Object.keys(K.easings)).map((name) => [`easings.${name}`, (K.easings as Record<string, K.Easing>)[name] as K.Easing] as const),
  fc.constant(['steps(3)', K.steps(3)] as const),
  fc.constant(['cubicBezierEasing(0.25, 0.1, 0.25, 1)', K.cubicBezierEasing(0.25, 0.1, 0.25, 1)] as const),
  fc.constantFrom<unknown>(null, 3, 'quadIn').map((e) => [str(e), e as K.Easing] as const),
);

const composition: fc.Arbitrary<Node> = fc.letrec<{ s: Node }>((tie) => ({
  s: fc.oneof(
    { maxDepth: 5, depthIdentifier: 'fuzz', withCrossShrink: true },
    { weight: 6, arbitrary: leaf },
    { weight: 1, arbitrary: notAStream },
    fc.tuple(tie('s'), fc.nat({ max: mapFns.length - 1 })).map(([x, k]) => {
      const [name, f] = mapFns[k] as readonly [string, (v: unknown) => unknown];
      return node(`map(${x.label}, ${name})`, () => U.map(x.build(), f), x.len, x.tainted);
    }),
    fc.tuple(tie('s'), tie('s')).map(([x, y]) => node(`zip(${x.label}, ${y.label})`, () => U.zip(x.build(), y.build()), (n) => Math.min(x.len(n), y.len(n)), x.tainted || y.tainted)),
    fc.tuple(tie('s'), tie('s')).map(([x, y]) =>
      node(`seq(${x.label}, ${y.label})`, () => U.seq(x.build(), y.build()), (n) => {
        const L = x.len(Math.ceil(n / 2));
        return L === Infinity ? Infinity : L + y.len(Math.floor(n / 2));
      }, x.tainted || y.tainted),
    ),
    tie('s').map((x) => node(`rock(${x.label})`, () => U.rock(x.build()), (n) => x.len(Math.ceil(n / 2)) + x.len(Math.floor(n / 2)), x.tainted)),
    tie('s').map((x) => node(`reverse(${x.label})`, () => U.reverse(x.build()), x.len, x.tainted)),
    fc.tuple(tie('s'), count).map(([x, k]) =>
      node(`repeat(${x.label}, ${str(k)})`, () => U.repeat(x.build(), k), (n) => {
        const c = asNum(k);
        if (c === 0) return 0;
        const L = x.len(n);
        return L === Infinity ? Infinity : c * L;
      }, x.tainted),
    ),
    fc.tuple(tie('s'), count).map(([x, k]) =>
      node(`repeatDropped(${x.label}, ${str(k)})`, () => U.repeatDropped(x.build(), k), (n) => asNum(k) * Math.max(0, x.len(n) - 1), x.tainted),
    ),
    tie('s').map((x) => node(`loop(${x.label})`, () => U.loop(x.build()), () => Infinity, x.tainted)),
    tie('s').map((x) => node(`loopDropped(${x.label})`, () => U.loopDropped(x.build()), () => Infinity, x.tainted)),
    fc.tuple(tie('s'), baseFns).map(([x, [name, f, len]]) => node(`withBase(${x.label}, ${name})`, () => U.withBase(x.build(), f), (n) => x.len(len(n)), x.tainted)),
    fc.tuple(tie('s'), easingChoice).map(([x, [name, e]]) => node(`ease(${x.label}, ${name})`, () => U.ease(x.build(), e), x.len, true)),
  ),
})).s;

// ---------------------------------------------------------------------------------------------
// Bases.

interface BaseCase {
  readonly label: string;
  readonly make: () => unknown;
}
const baseCase: fc.Arbitrary<BaseCase> = fc.oneof(
  fc.oneof({ weight: 6, arbitrary: fc.integer({ min: 1, max: 12 }) }, { weight: 1, arbitrary: count }).map((n) => ({ label: `baseWith(${str(n)})`, make: () => U.baseWith(n) })),
  fc.oneof({ weight: 6, arbitrary: fc.double({ min: 0.09, max: 1.5, noNaN: true }) }, { weight: 1, arbitrary: hostileScalar }).map((s) => ({ label: `baseBy(${str(s)})`, make: () => U.baseBy(s) })),
  fc
    .array(fc.oneof({ weight: 15, arbitrary: fc.double({ min: -2, max: 3, noNaN: true }) }, { weight: 1, arbitrary: hostileScalar }), { maxLength: 10 })
    .map((b) => ({ label: str(b), make: () => b })),
  fc.tuple(fc.integer({ min: 1, max: 8 }), num).map(([n, x]) => ({ label: `baseTranslate(baseWith(${n}), ${str(x)})`, make: () => U.baseTranslate(K.baseWith(n), x) })),
  fc.tuple(fc.integer({ min: 1, max: 8 }), num).map(([n, x]) => ({ label: `baseScale(baseWith(${n}), ${str(x)})`, make: () => U.baseScale(K.baseWith(n), x) })),
  fc.constantFrom<unknown>(null, 'abc', { length: 2 }, new Float64Array(3)).map((b) => ({ label: `${str(b)} (not a base)`, make: () => b })),
);

// ---------------------------------------------------------------------------------------------
// Helpers for the laws.

function isStream(x: unknown): x is Stream<unknown> {
  return typeof x === 'object' && x !== null && typeof (x as { frames?: unknown }).frames === 'function';
}

/** Deep equality with `Object.is` on numbers (the same computation twice gives the same bits). */
function same(a: unknown, b: unknown, depth = 0): boolean {
  if (Object.is(a, b)) return true;
  if (typeof a === 'number' || typeof b === 'number') return false;
  if (typeof a !== 'object' || typeof b !== 'object' || a === null || b === null || depth > 8) return false;
  const ka = Object.keys(a);
  const kb = Object.keys(b);
  if (ka.length !== kb.length) return false;
  return ka.every((k) => same((a as Record<string, unknown>)[k], (b as Record<string, unknown>)[k], depth + 1));
}

/** The flat numbers of a frame (a number or an array of numbers), or `undefined` for other frames. */
function flatNumbers(v: unknown): number[] | undefined {
  if (typeof v === 'number') return [v];
  if (Array.isArray(v) && v.every((c) => typeof c === 'number')) return v as number[];
  return undefined;
}

const checkFinite = (n: Node, where: string, v: unknown): void => {
  if (!n.tainted) law(allFinite(v), `${where} is not finite: ${str(v)}`);
};

// ---------------------------------------------------------------------------------------------
// The properties.

type Op = 'frames' | 'sample' | 'take' | 'sampleInto';
const op = fc.constantFrom<Op>('frames', 'sample', 'take', 'sampleInto');
const idx = fc.array(fc.oneof({ weight: 9, arbitrary: fc.nat({ max: 40 }) }, { weight: 1, arbitrary: hostileScalar }), { maxLength: 4 });

let cases = 0;

describe('fuzz: random hostile compositions', () => {
  test('every case is a clear error or frames that keep the laws and stay finite', () => {
    fc.assert(
      fc.property(composition, baseCase, op, idx, count, (x, bc, o, indices, k) => {
        cases++;
        oracle(`${o}(${x.label}, ${bc.label})`, () => {
          const b = bc.make() as Base;
          const s = x.build();
          if (o === 'frames') {
            const f = U.frames(s, b) as K.Frames<unknown>;
            const L = x.len(b.length);
            law(f.length === L, `length ${f.length}, expected ${L}`);
            for (const i of [0, f.length - 1, ...indices]) {
              if (typeof i === 'number' && Number.isInteger(i) && i >= 0 && i < f.length) checkFinite(x, `frame ${i}`, f.at(i));
              else if (!(typeof i === 'number' && i === -1)) {
                let threw = false;
                try {
                  f.at(i as number);
                } catch (e) {
                  threw = true;
                  law(isClearError(e), `at(${str(i)}) threw ${String(e)}`);
                }
                law(threw, `at(${str(i)}) outside [0, ${f.length}) did not throw`);
              }
            }
          } else if (o === 'sample') {
            const xs = U.sample(s, b) as unknown[];
            const L = x.len(b.length);
            law(xs.length === L, `sample length ${xs.length}, expected ${L}`);
            xs.forEach((v, i) => checkFinite(x, `frame ${i}`, v));
            const f = K.frames(s as Stream<unknown>, b);
            for (const i of indices) if (typeof i === 'number' && i < xs.length) law(same(f.at(i), xs[i]), `frames().at(${i}) differs from sample()[${i}]`);
          } else if (o === 'take') {
            const xs = U.take(s, b, k) as unknown[];
            const L = x.len(b.length);
            law(xs.length === Math.min(asNum(k), L), `take length ${xs.length}, expected min(${str(k)}, ${L})`);
            xs.forEach((v, i) => checkFinite(x, `frame ${i}`, v));
          } else {
            const xs = isStream(s) && Array.isArray(b) && x.len(b.length) < 1000 ? (U.sample(s, b) as unknown[]) : null;
            const flat = xs?.map(flatNumbers);
            const w = flat?.[0]?.length ?? 1;
            const out = new Float64Array(Math.max(0, (xs?.length ?? 8) * w));
            U.sampleInto(s, b, out);
            if (xs && flat && flat.every((v) => v !== undefined && v.length === w)) {
              // Kernels agree with the pyramids to ~1e-15 of the control values' size: measure it on a probe.
              let scale = 1;
              for (const v of [...flat, ...K.take(s as Stream<unknown>, [0, 0.25, 0.5, 0.75, 1], 16).map(flatNumbers)]) for (const c of v ?? []) scale = Math.max(scale, Math.abs(c));
              flat.forEach((v, i) =>
                (v as number[]).forEach((c, j) => {
                  const got = out[i * w + j] as number;
                  law(Object.is(got, c) || Math.abs(got - c) <= 1e-9 * scale, `sampleInto[${i * w + j}] = ${got}, sample gives ${c} (scale ${scale})`);
                }),
              );
            }
          }
        });
      }),
      params(0.6),
    );
  }, 300_000);

  test('run: every frame once, in order, or a clear error; timelines write finite values', () => {
    fc.assert(
      fc.property(composition, baseCase, fc.boolean(), fc.record({ start: num, duration: num }, { requiredKeys: [] }), num, (x, bc, asActions, opts, t) => {
        cases++;
        oracle(`run/timeline(${x.label}, ${bc.label})`, () => {
          const b = bc.make() as Base;
          const s = x.build();
          if (asActions) {
            const seen: unknown[] = [];
            const actions = isStream(s) ? K.map(s, (v) => () => void seen.push(v)) : s;
            const L = Array.isArray(b) ? x.len(b.length) : 0;
            if (L === Infinity) {
              let threw = false;
              try {
                U.run(U.withTime(actions, K.instantaneous), b);
              } catch (e) {
                threw = true;
                law(isClearError(e), `run of an infinite stream threw ${String(e)}`);
              }
              law(threw, 'run of an infinite stream on instantaneous returned');
              return;
            }
            U.run(U.withTime(actions, K.instantaneous), b);
            law(seen.length === L, `run ran ${seen.length} frames, expected ${L}`);
            const xs = K.sample(s as Stream<unknown>, b);
            seen.forEach((v, i) => law(same(v, xs[i]), `run frame ${i} differs from sample`));
          } else {
            // A stream of values, not actions, handed to run: a clear error naming run, unless there is no frame.
            const L = Array.isArray(b) && isStream(s) ? x.len(b.length) : 1;
            if (L !== Infinity) {
              try {
                U.run(U.withTime(s, K.instantaneous), b);
                law(L === 0 || (isStream(s) && K.sample(s, b).every((v) => typeof v === 'function')), `run accepted frames that are not actions`);
              } catch (e) {
                if (!isClearError(e)) throw e;
              }
            }
            // Timelines take pointwise streams of numbers or numeric tuples.
            if (isStream(s) && s.point) {
              const probe = flatNumbers(s.point(0));
              const target: Record<string, unknown> = {};
              const tl = K.createTimeline();
              const keys = probe === undefined || probe.length === 1 ? 'v' : probe.map((_, j) => `k${j}`);
              tl.add(s as never, target, keys as never, opts as never);
              tl.seek(t as number);
              checkFinite(x, 'timeline value', target);
            }
          }
        });
      }),
      params(0.25),
    );
  }, 300_000);

  test('dictionaries and generators called directly with hostile values', () => {
    const gen = fc.constantFrom('linear', 'bezier', 'catmullRom', 'bSpline', 'slidingWindow');
    fc.assert(
      fc.property(fc.nat({ max: dicts.length - 1 }), gen, fc.array(fc.oneof(hostileScalar, small, tupleOf(3), tupleOf(4)), { maxLength: 6 }), (k, g, xs) => {
        cases++;
        const d = dicts[k] as Dict;
        oracle(`${g}(${d.name}, ${xs.map(str).join(', ')})`, () => {
          const s = g === 'slidingWindow' ? U.slidingWindow(d.I, xs) : U[g](d.I, ...xs);
          checkFinite(node('', () => s, pointLen, false), 'frames', K.sample(s, K.baseWith(4)));
        });
      }),
      params(0.15),
    );
  }, 300_000);

  test(`at least ${TOTAL} cases ran`, () => {
    expect(cases).toBeGreaterThanOrEqual(TOTAL * 0.99);
    // Both outcomes must be common, or the fuzzer tests only one side of the oracle.
    expect(outcomes.returned).toBeGreaterThan(cases * 0.1);
    expect(outcomes.clearError).toBeGreaterThan(cases * 0.1);
    console.log(`fuzz: ${cases} cases, ${outcomes.returned} returned values that kept the laws, ${outcomes.clearError} threw a clear error`);
  });
});
