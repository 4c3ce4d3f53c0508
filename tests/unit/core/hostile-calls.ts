/**
 * A catalogue of hostile calls to `@kinema/core`, as untyped JavaScript would make them, and a
 * classifier: each call gives a clear error (a `TypeError`/`RangeError` whose message starts with
 * a public function's name), a sensible value (finite numbers wherever numbers are due), silent
 * garbage (NaN, Infinity, strings where numbers are due) or an internal error (anything else:
 * "Cannot read properties of undefined", "Invalid array length", a stack overflow).
 *
 * `hostile.test.ts` requires every call to be a clear error or a sensible value.
 */
import * as K from '@kinema/core';

/** How a call came out. */
export type Outcome = 'error' | 'sensible' | 'garbage' | 'internal';

/** One hostile call: its source text and a thunk. */
export interface HostileCall {
  readonly label: string;
  readonly run: () => unknown;
}

/** The public names an error message may start with (the function's name, then `:`). */
export const publicNames: readonly string[] = [
  ...Object.keys(K),
  'Timeline.add',
  'Timeline.seek',
  'Timeline.remove',
  'callbackTime.dispatch',
  'typedBase.at',
];

/** True when `e` is a `TypeError`/`RangeError` whose message starts with `name:` for a public name. */
export function isClearError(e: unknown): boolean {
  if (!(e instanceof TypeError || e instanceof RangeError)) return false;
  const m = /^([A-Za-z_$][\w$]*(?:\.[\w$]+)?):/.exec(e.message);
  return m !== null && publicNames.includes(m[1] as string);
}

/** True when every number inside `v` (arrays, plain objects, a depth of 6) is finite and no string, undefined or null sits where a value is due. */
export function allFinite(v: unknown, depth = 0): boolean {
  if (typeof v === 'number') return Number.isFinite(v);
  if (typeof v === 'function' || typeof v === 'boolean') return true;
  if (v === null || v === undefined || typeof v === 'string' || typeof v === 'bigint' || typeof v === 'symbol') return false;
  if (depth > 6) return true;
  if (Array.isArray(v) || ArrayBuffer.isView(v)) {
    for (const x of v as ArrayLike<unknown> as unknown[]) if (!allFinite(x, depth + 1)) return false;
    return true;
  }
  for (const k of Object.keys(v as object)) if (!allFinite((v as Record<string, unknown>)[k], depth + 1)) return false;
  return true;
}

/** A short rendering of a value for labels and details. */
function show(v: unknown): string {
  if (typeof v === 'number') return Object.is(v, -0) ? '-0' : String(v);
  if (typeof v === 'function') return 'function';
  try {
    const s = JSON.stringify(v, (_k, x: unknown) => (typeof x === 'number' && !Number.isFinite(x) ? String(x) : x));
    if (s !== undefined) return s.length > 100 ? `${s.slice(0, 97)}...` : s;
  } catch {
    /* cyclic */
  }
  return String(v);
}

function isStream(v: unknown): v is K.Stream<unknown> {
  return typeof v === 'object' && v !== null && typeof (v as { frames?: unknown }).frames === 'function';
}

/** Forces a result: a stream is applied to `baseWith(4)` and its first 8 frames read. */
function force(v: unknown): unknown {
  if (isStream(v)) {
    const f = K.frames(v, K.baseWith(4));
    const out: unknown[] = [];
    for (let i = 0; i < Math.min(8, f.length); i++) out.push(f.at(i));
    return out;
  }
  return v;
}

/** Classifies one call. */
export function classify(call: HostileCall): { outcome: Outcome; detail: string } {
  try {
    const v = force(call.run());
    if (allFinite(v)) return { outcome: 'sensible', detail: show(v) };
    return { outcome: 'garbage', detail: show(v) };
  } catch (e) {
    const msg = e instanceof Error ? `${e.name}: ${e.message}` : String(e);
    return { outcome: isClearError(e) ? 'error' : 'internal', detail: msg };
  }
}

// Untyped access: the calls below are what JavaScript without types can do.
// eslint-disable-next-line @typescript-eslint/no-explicit-any
const U = K as any;

const hostileNumbers: readonly unknown[] = [NaN, Infinity, -Infinity, 1e308, -1e308, undefined, null, '1', 'abc', {}, [], true, 2 ** 53 + 2, 1e21];
const hostileCounts: readonly unknown[] = [NaN, Infinity, -1, 0.5, 2 ** 31, 2 ** 32, 1e308, '3', null, undefined];

function calls(): HostileCall[] {
  const list: HostileCall[] = [];
  const add = (label: string, run: () => unknown) => list.push({ label, run });
  const s = (v: unknown) => (typeof v === 'number' ? show(v) : v === undefined ? 'undefined' : show(v));

  // Generators over numbers.
  for (const h of hostileNumbers) {
    add(`linear(numberInterp, ${s(h)}, 1)`, () => U.linear(K.numberInterp, h, 1));
    add(`bezier(numberInterp, 0, ${s(h)}, 1, 2)`, () => U.bezier(K.numberInterp, 0, h, 1, 2));
    add(`catmullRom(numberInterp, 0, 1, 2, ${s(h)})`, () => U.catmullRom(K.numberInterp, 0, 1, 2, h));
    add(`bSpline(numberInterp, ${s(h)}, 1, 2, 3)`, () => U.bSpline(K.numberInterp, h, 1, 2, 3));
    add(`slidingWindow(numberInterp, [0, 1, ${s(h)}, 3, 4])`, () => U.slidingWindow(K.numberInterp, [0, 1, h, 3, 4]));
  }
  add('linear(numberInterp, 1e308, -1e308)', () => U.linear(K.numberInterp, 1e308, -1e308));
  add('linear(integerInterp, NaN, 1)', () => U.linear(K.integerInterp, NaN, 1));
  add('linear(byteInterp, "a", 1)', () => U.linear(K.byteInterp, 'a', 1));
  add('linear(smoothInterp, 0, undefined)', () => U.linear(K.smoothInterp, 0, undefined));
  add('bezier(numberInterp, 0, 1)', () => U.bezier(K.numberInterp, 0, 1));
  add('bezier(numberInterp)', () => U.bezier(K.numberInterp));
  add('catmullRom(numberInterp, 0, 1, 2)', () => U.catmullRom(K.numberInterp, 0, 1, 2));
  add('bSpline(numberInterp, 0)', () => U.bSpline(K.numberInterp, 0));
  add('slidingWindow(numberInterp, [0, 1, 2])', () => U.slidingWindow(K.numberInterp, [0, 1, 2]));
  add('slidingWindow(numberInterp, "abcd")', () => U.slidingWindow(K.numberInterp, 'abcd'));
  add('slidingWindow(numberInterp, [0, 1, 2, 3], "cubic")', () => U.slidingWindow(K.numberInterp, [0, 1, 2, 3], 'cubic'));
  add('slidingWindow(numberInterp, new Array(2 ** 25).fill(0))', () => U.slidingWindow(K.numberInterp, new Array(2 ** 25).fill(0)));
  add('linear(undefined, 0, 1)', () => U.linear(undefined, 0, 1));
  add('linear({}, 0, 1)', () => U.linear({}, 0, 1));

  // Vectors, colours, quaternions.
  add('linear(vec3Interp, [0, 0], [1, 1, 1])', () => U.linear(K.vec3Interp, [0, 0], [1, 1, 1]));
  add('linear(vec3Interp, 0, 1)', () => U.linear(K.vec3Interp, 0, 1));
  add('linear(vec3Interp, undefined, undefined)', () => U.linear(K.vec3Interp, undefined, undefined));
  add('linear(vec3Interp, [0, 0, NaN], [1, 1, 1])', () => U.linear(K.vec3Interp, [0, 0, NaN], [1, 1, 1]));
  add('linear(vec3Interp, [0, 0, "0"], [1, 1, 1])', () => U.linear(K.vec3Interp, [0, 0, '0'], [1, 1, 1]));
  add('linear(vec2Interp, [0, 0, 0], [1, 1])', () => U.linear(K.vec2Interp, [0, 0, 0], [1, 1]));
  add('linear(vec4Interp, {0: 1, 1: 2, 2: 3, 3: 4}, [0, 0, 0, 0])', () => U.linear(K.vec4Interp, { 0: 1, 1: 2, 2: 3, 3: 4 }, [0, 0, 0, 0]));
  add('bezier(vec3Interp, [0, 0, 0])', () => U.bezier(K.vec3Interp, [0, 0, 0]));
  add('bezier(vec3Interp, [0,0,0], [1,1,1], [2,2,2], [3,3])', () => U.bezier(K.vec3Interp, [0, 0, 0], [1, 1, 1], [2, 2, 2], [3, 3]));
  add('slidingWindow(vec2Interp, [[0,0],[1,1],[2],[3,3]])', () => U.slidingWindow(K.vec2Interp, [[0, 0], [1, 1], [2], [3, 3]]));
  add('linear(color4Interp(numberInterp), [0,0,0], [1,1,1,1])', () => U.linear(K.color4Interp(K.numberInterp), [0, 0, 0], [1, 1, 1, 1]));
  add('linear(color4Interp(byteInterp), [0,0,0,NaN], [1,1,1,1])', () => U.linear(K.color4Interp(K.byteInterp), [0, 0, 0, NaN], [1, 1, 1, 1]));
  add('color4Interp(undefined)', () => U.color4Interp(undefined));
  add('linear(quatSlerp, [1, 0, 0], [0, 1, 0, 0])', () => U.linear(K.quatSlerp, [1, 0, 0], [0, 1, 0, 0]));
  add('linear(quatSlerp, [0, 0, 0, 0], [1, 0, 0, 0])', () => U.linear(K.quatSlerp, [0, 0, 0, 0], [1, 0, 0, 0]));
  add('linear(quatSlerp, [NaN, 0, 0, 0], [1, 0, 0, 0])', () => U.linear(K.quatSlerp, [NaN, 0, 0, 0], [1, 0, 0, 0]));
  add('linear(quatSlerp, [1e308, 1e308, 0, 0], [1, 0, 0, 0])', () => U.linear(K.quatSlerp, [1e308, 1e308, 0, 0], [1, 0, 0, 0]));
  add('bezier(quatSlerpShortest, [1,0,0,0], [0,1,0,0], [0,0,1,0], "q")', () => U.bezier(K.quatSlerpShortest, [1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], 'q'));
  add('linear(oklabInterp, [1, 0, 0], [0, 0, 1, 1])', () => U.linear(K.oklabInterp, [1, 0, 0], [0, 0, 1, 1]));
  add('linear(oklabInterp, [1e308, 0, 0, 1], [0, 0, 1, 1])', () => U.linear(K.oklabInterp, [1e308, 0, 0, 1], [0, 0, 1, 1]));
  add('linear(oklabInterp, [NaN, 0, 0, 1], [0, 0, 1, 1])', () => U.linear(K.oklabInterp, [NaN, 0, 0, 1], [0, 0, 1, 1]));

  // Combinator dictionaries.
  add('tupleInterp(numberInterp, undefined)', () => U.tupleInterp(K.numberInterp, undefined));
  add('linear(tupleInterp(numberInterp, vec2Interp), [0, [0, 0]], [1, [1]])', () => U.linear(K.tupleInterp(K.numberInterp, K.vec2Interp), [0, [0, 0]], [1, [1]]));
  add('linear(tupleInterp(numberInterp), 0, 1)', () => U.linear(K.tupleInterp(K.numberInterp), 0, 1));
  add('structInterp(null)', () => U.structInterp(null));
  add('structInterp({ a: 1 })', () => U.structInterp({ a: 1 }));
  add('linear(structInterp({ a: numberInterp }), { a: 0 }, {})', () => U.linear(K.structInterp({ a: K.numberInterp }), { a: 0 }, {}));
  add('linear(structInterp({ a: numberInterp }), { a: 0 }, Object.create({ a: 1 }))', () => U.linear(K.structInterp({ a: K.numberInterp }), { a: 0 }, Object.create({ a: 1 })));
  add('linear(structInterp({ a: numberInterp }), null, { a: 1 })', () => U.linear(K.structInterp({ a: K.numberInterp }), null, { a: 1 }));
  add('linear(structInterp({ toString: numberInterp }), {}, { toString: 1 })', () => U.linear(K.structInterp({ toString: K.numberInterp }), {}, { toString: 1 }));
  add('arrayInterp(null)', () => U.arrayInterp(null));
  add('linear(arrayInterp(numberInterp), [0, 1], [0, 1, 2])', () => U.linear(K.arrayInterp(K.numberInterp), [0, 1], [0, 1, 2]));
  add('linear(arrayInterp(numberInterp), [0, NaN], [0, 1])', () => U.linear(K.arrayInterp(K.numberInterp), [0, NaN], [0, 1]));
  add('linear(arrayInterp(numberInterp), "ab", "cd")', () => U.linear(K.arrayInterp(K.numberInterp), 'ab', 'cd'));
  add('mapInterp(undefined, x => x, x => x)', () => U.mapInterp(undefined, (x: unknown) => x, (x: unknown) => x));
  add('linear(mapInterp(numberInterp, d => d.deg, deg => ({ deg })), { deg: NaN }, { deg: 1 })', () =>
    U.linear(K.mapInterp(K.numberInterp, (d: { deg: number }) => d.deg, (deg: number) => ({ deg })), { deg: NaN }, { deg: 1 }),
  );

  // Bases.
  for (const h of hostileCounts) add(`baseWith(${s(h)})`, () => U.baseWith(h));
  add('baseWith(2 ** 24)', () => U.baseWith(2 ** 24));
  add('baseWith(1e8)', () => U.baseWith(1e8));
  for (const h of [NaN, 0, -1, Infinity, 1e-308, 5e-324, 1e-9, '0.5', null]) add(`baseBy(${s(h)})`, () => U.baseBy(h));
  for (const h of hostileNumbers) {
    add(`baseTranslate(baseWith(4), ${s(h)})`, () => U.baseTranslate(K.baseWith(4), h));
    add(`baseScale(baseWith(4), ${s(h)})`, () => U.baseScale(K.baseWith(4), h));
  }
  add('baseScale([1e300], 1e10)', () => U.baseScale([1e300], 1e10));
  add('baseTranslate([1e308], 1e308)', () => U.baseTranslate([1e308], 1e308));
  for (const h of [NaN, 0.5, Infinity, '1', null, 2 ** 60]) add(`baseRotate(baseWith(4), ${s(h)})`, () => U.baseRotate(K.baseWith(4), h));
  for (const h of [NaN, 0, -1, 0.5, Infinity, '2', null, 2 ** 60]) add(`baseDownSample(baseWith(4), ${s(h)})`, () => U.baseDownSample(K.baseWith(4), h));
  for (const b of [null, undefined, 'abc', [NaN], [0, Infinity], [0, '1'], [0, undefined], { length: 2, 0: 0, 1: 1 }, [1e308]]) {
    add(`baseTranslate(${s(b)}, 0)`, () => U.baseTranslate(b, 0));
    add(`sample(linear(numberInterp, 0, 1), ${s(b)})`, () => U.sample(K.linear(K.numberInterp, 0, 1), b));
  }
  add('sample(bezier(numberInterp, 0, 10, 0, 10), [1e308])', () => U.sample(K.bezier(K.numberInterp, 0, 10, 0, 10), [1e308]));
  add('sample(linear(numberInterp, 0, 10), [1e307])', () => U.sample(K.linear(K.numberInterp, 0, 10), [1e307]));

  // Combinators.
  const x = K.linear(K.numberInterp, 0, 4);
  for (const h of [undefined, null, 1, 'x', {}, { frames: 1 }]) {
    add(`map(${s(h)}, v => v)`, () => U.map(h, (v: unknown) => v));
    add(`zip(x, ${s(h)})`, () => U.zip(x, h));
    add(`seq(${s(h)}, x)`, () => U.seq(h, x));
    add(`reverse(${s(h)})`, () => U.reverse(h));
    add(`rock(${s(h)})`, () => U.rock(h));
    add(`loop(${s(h)})`, () => U.loop(h));
  }
  add('map(x, 3)', () => U.map(x, 3));
  add('withBase(x, null)', () => U.withBase(x, null));
  add('withBase(x, () => [NaN])', () => U.withBase(x, () => [NaN]));
  add('withBase(x, () => "abc")', () => U.withBase(x, () => 'abc'));
  for (const h of hostileCounts) {
    add(`repeat(x, ${s(h)})`, () => U.repeat(x, h));
    add(`repeatDropped(x, ${s(h)})`, () => U.repeatDropped(x, h));
  }
  add('reverse(constant(1))', () => U.reverse(K.constant(1)));
  add('rock(loop(x))', () => U.rock(K.loop(x)));
  add('loop(repeat(x, 0))', () => K.take(K.loop(K.repeat(x, 0)), K.baseWith(4), 3));
  add('loopDropped(withBase(x, () => [0]))', () => K.take(K.loopDropped(K.withBase(x, () => [0])), K.baseWith(4), 3));
  add('unriffle(null)', () => U.unriffle(null));
  add('unriffle([NaN, 1])', () => U.unriffle([NaN, 1]));
  add('par(x, x) run', () => K.run(K.withTime(U.par(x, x), K.instantaneous), K.baseWith(2)));

  // Sampling.
  for (const h of hostileCounts) add(`take(x, baseWith(4), ${s(h)})`, () => U.take(x, K.baseWith(4), h));
  add('take(constant(1), baseWith(4), 2 ** 32)', () => U.take(K.constant(1), K.baseWith(4), 2 ** 32));
  add('take(constant(1), baseWith(4), 2 ** 31)', () => U.take(K.constant(1), K.baseWith(4), 2 ** 31));
  add('sample(repeat(x, 2 ** 30), baseWith(4))', () => U.sample(K.repeat(x, 2 ** 30), K.baseWith(4)));
  add('sample(constant(1), baseWith(4))', () => U.sample(K.constant(1), K.baseWith(4)));
  for (const h of [NaN, -1, 0.5, 5, Infinity, '0', null]) add(`frames(x, baseWith(4)).at(${s(h)})`, () => U.frames(x, K.baseWith(4)).at(h));
  add('sample(makeStream(() => null), baseWith(4))', () => U.sample(U.makeStream(() => null), K.baseWith(4)));
  add('take(makeStream(() => ({ length: -1, at: () => 0 })), baseWith(4), 2)', () => U.take(K.makeStream(() => ({ length: -1, at: () => 0 })), K.baseWith(4), 2));
  add('makeStream(null)', () => U.makeStream(null));
  add('pointwise(3)', () => U.pointwise(3));
  add('frames(x, baseWith(4)) of makeStream(() => 5)', () => U.frames(U.makeStream(() => 5), K.baseWith(4)).at(0));
  add('sampleInto(x, baseWith(4), null)', () => U.sampleInto(x, K.baseWith(4), null));
  add('sampleInto(x, baseWith(4), undefined)', () => U.sampleInto(x, K.baseWith(4), undefined));
  add('sampleInto(x, baseWith(4), {})', () => U.sampleInto(x, K.baseWith(4), {}));
  add('sampleInto(x, baseWith(4), "abcdefgh")', () => U.sampleInto(x, K.baseWith(4), 'abcdefgh'));
  add('sampleInto(x, baseWith(4), new Float64Array(2))', () => U.sampleInto(x, K.baseWith(4), new Float64Array(2)));
  add('sampleInto(x, baseWith(4), new Float64Array(5), NaN)', () => U.sampleInto(x, K.baseWith(4), new Float64Array(5), NaN));
  add('sampleInto(x, baseWith(4), new Float64Array(5), 1, -1)', () => U.sampleInto(x, K.baseWith(4), new Float64Array(5), 1, -1));
  add('sampleInto(x, [NaN], new Float64Array(5))', () => U.sampleInto(x, [NaN], new Float64Array(5)));
  add('sampleInto(x, [1e308], new Float64Array(5))', () => U.sampleInto(K.bezier(K.numberInterp, 0, 10, 0, 10), [1e308], new Float64Array(5)));
  add('sampleInto(map(x, () => "a"), baseWith(4), new Float64Array(5))', () => U.sampleInto(K.map(x, () => 'a'), K.baseWith(4), new Float64Array(5)));
  add('sampleInto(map(x, () => undefined), baseWith(4), new Float64Array(5))', () => U.sampleInto(K.map(x, () => undefined), K.baseWith(4), new Float64Array(5)));
  add('sampleInto(map(x, () => null), baseWith(4), new Float64Array(5))', () => U.sampleInto(K.map(x, () => null), K.baseWith(4), new Float64Array(5)));
  add('sampleInto(constant(1), baseWith(4), new Float64Array(5))', () => U.sampleInto(K.constant(1), K.baseWith(4), new Float64Array(5)));
  add('sampleInto(x, baseWith(4), new DataView(new ArrayBuffer(64)))', () => U.sampleInto(x, K.baseWith(4), new DataView(new ArrayBuffer(64))));
  add('typedBase(null)', () => U.typedBase(null));
  add('typedBase([NaN])', () => U.typedBase([NaN]));
  add('typedBase([1e308])', () => U.sampleInto(K.bezier(K.numberInterp, 0, 10, 0, 10), U.typedBase([1e308]), new Float64Array(1)));
  add('typedBase(new Float64Array(2 ** 25))', () => U.typedBase(new Float64Array(2 ** 25)));

  // Time.
  const nums = K.map(x, (v) => v);
  add('run(withTime(map(x, v => v), instantaneous), baseWith(4))', () => U.run(K.withTime(nums as never, K.instantaneous), K.baseWith(4)));
  add('run(withTime(x, instantaneous), baseWith(4))', () => U.run(U.withTime(x, K.instantaneous), K.baseWith(4)));
  add('run(withTime(map(x, () => null), timerTime(...)), baseWith(4))', () =>
    U.run(K.withTime(K.map(x, () => null) as never, K.timerTime({ scheduler: { setTimeout: () => 0, clearTimeout: () => {} } })), K.baseWith(4)),
  );
  add('run(null, baseWith(4))', () => U.run(null, K.baseWith(4)));
  add('run({ actions: 1, time: 2 }, baseWith(4))', () => U.run({ actions: 1, time: 2 }, K.baseWith(4)));
  add('run(withTime(actions, instantaneous), null)', () => U.run(K.withTime(K.map(x, () => () => {}), K.instantaneous), null));
  add('withTime(x, null)', () => U.withTime(K.map(x, () => () => {}), null));
  add('withTime(x, 5)', () => U.withTime(K.map(x, () => () => {}), 5));
  add('withTime(x, constant(3))', () => U.withTime(K.map(x, () => () => {}), K.constant(3)));
  add('run(withTime(actions, map(x, () => 3)), baseWith(4))', () => U.run(K.withTime(K.map(x, () => () => {}), K.map(x, () => 3) as never), K.baseWith(4)));
  add('run(withTime(constant(() => {}), instantaneous), baseWith(4))', () => U.run(K.withTime(K.constant(() => {}), K.instantaneous), K.baseWith(4)));
  add('parSequences(null, null)', () => U.parSequences(null, null));
  add('parSequences(undefined, withTime(...))', () => U.parSequences(undefined, K.withTime(K.map(x, () => () => {}), K.instantaneous)));
  add('timerTime({ scheduler: {} })', () => U.run(K.withTime(K.map(x, () => () => {}), U.timerTime({ scheduler: {} })), K.baseWith(4)));
  add('timerTime({ scheduler: null })', () => U.timerTime({ scheduler: null }));
  add('timerTime(null)', () => U.timerTime(null));
  add('timerTime(5)', () => U.timerTime(5));
  add('timerTime({ period: NaN })', () => U.timerTime({ period: NaN }));
  add('timerTime({ period: -1 })', () => U.timerTime({ period: -1 }));
  add('timerTime({ period: 1e10 })', () => U.timerTime({ period: 1e10 }));
  add('timerTime({ period: "5" })', () => U.timerTime({ period: '5' }));
  add('timerTime({ onFrame: 3 })', () => U.timerTime({ onFrame: 3 }));
  add('timerTime({ onFlush: "x" })', () => U.timerTime({ onFlush: 'x' }));
  add('callbackTime().dispatch("go")', () => U.callbackTime().dispatch('go'));

  // Timelines.
  const tlCase = (label: string, opts: unknown, t = 0) =>
    add(label, () => {
      const o = { x: 0 };
      const tl = U.createTimeline();
      tl.add(K.linear(K.numberInterp, 0, 1), o, 'x', opts);
      tl.seek(t);
      return o.x;
    });
  tlCase('Timeline.add(…, { duration: 1e-310 })', { duration: 1e-310 });
  tlCase('Timeline.add(…, { duration: 0 })', { duration: 0 });
  tlCase('Timeline.add(…, { duration: NaN })', { duration: NaN });
  tlCase('Timeline.add(…, { duration: Infinity })', { duration: Infinity });
  tlCase('Timeline.add(…, { duration: 1e308, start: 1e308 })', { duration: 1e308, start: 1e308 });
  tlCase('Timeline.add(…, { start: "1" })', { start: '1' });
  tlCase('Timeline.add(…, { ease: 5 })', { ease: 5 });
  tlCase('Timeline.add(…, null)', null);
  tlCase('Timeline.add(…, 5)', 5);
  tlCase('Timeline.add(…, { duration: 2 }) seek(1e308)', { duration: 2 }, 1e308);
  add('Timeline.add(…, "__proto__")', () => {
    const o = {};
    const tl = K.createTimeline();
    tl.add(K.linear(K.numberInterp, 0, 1), o, '__proto__');
    tl.seek(0.5);
    return Object.getPrototypeOf(o) === Object.prototype ? (o as { __proto__?: unknown }).__proto__ : 'prototype changed';
  });
  add('Timeline.add(x, {}, ["x", 3])', () => U.createTimeline().add(K.linear(K.vec2Interp, [0, 0], [1, 1]), {}, ['x', 3]));
  add('Timeline.add(x, null, "x")', () => U.createTimeline().add(x, null, 'x'));
  add('Timeline.add(seq(x, x), {}, "x")', () => U.createTimeline().add(K.seq(x, x), {}, 'x'));
  add('Timeline.seek(NaN)', () => U.createTimeline().seek(NaN));
  add('Timeline.remove(null)', () => U.createTimeline().remove(null));

  // Easing enters streams through ease(); the easings themselves are checked elsewhere.
  add('ease(x, null)', () => U.ease(x, null));
  add('ease(null, t => t)', () => U.ease(null, (t: number) => t));
  add('steps(NaN)', () => U.steps(NaN));
  add('steps(0)', () => U.steps(0));

  // Quaternion helpers.
  add('qnormalize([0, 0, 0, 0])', () => U.qnormalize([0, 0, 0, 0]));
  add('quatFromAxisAngle([0, 0, 0], 1)', () => U.quatFromAxisAngle([0, 0, 0], 1));
  return list;
}

/** The whole catalogue. */
export const hostileCalls: readonly HostileCall[] = calls();
