/**
 * Hostile calls from untyped JavaScript (catalogue in `hostile-calls.ts`): each one throws a
 * `TypeError`/`RangeError` whose message starts with a public function's name, or returns a
 * sensible value (finite numbers where numbers are due). Never garbage, never an internal error.
 * The calls listed in `valueCalls` return a value; every other call must throw.
 */
import { describe, expect, test } from 'vitest';
import {
  MAX_BASE_VALUE,
  MAX_MAGNITUDE,
  MAX_SIZE,
  baseBy,
  baseTranslate,
  baseWith,
  bezier,
  constant,
  createTimeline,
  instantaneous,
  linear,
  map,
  numberInterp,
  run,
  sample,
  sampleInto,
  slidingWindow,
  take,
  timerTime,
  typedBase,
  vec3Interp,
  withTime,
} from '@kinema/core';
import { classify, hostileCalls } from './hostile-calls.js';

/** Calls whose inputs are odd but valid, and which return a sensible value. */
const valueCalls = new Set([
  'linear(numberInterp, 9007199254740994, 1)',
  'bezier(numberInterp, 0, 9007199254740994, 1, 2)',
  'catmullRom(numberInterp, 0, 1, 2, 9007199254740994)',
  'bSpline(numberInterp, 9007199254740994, 1, 2, 3)',
  'slidingWindow(numberInterp, [0, 1, 9007199254740994, 3, 4])',
  'linear(numberInterp, 1e+21, 1)',
  'bezier(numberInterp, 0, 1e+21, 1, 2)',
  'catmullRom(numberInterp, 0, 1, 2, 1e+21)',
  'bSpline(numberInterp, 1e+21, 1, 2, 3)',
  'slidingWindow(numberInterp, [0, 1, 1e+21, 3, 4])',
  'linear(structInterp({ a: numberInterp }), { a: 0 }, Object.create({ a: 1 }))',
  'baseRotate(baseWith(4), 1152921504606847000)',
  'baseDownSample(baseWith(4), 1152921504606847000)',
  'repeat(x, 2147483648)',
  'repeatDropped(x, 2147483648)',
  'repeat(x, 4294967296)',
  'repeatDropped(x, 4294967296)',
  'repeat(x, 1e+308)',
  'repeatDropped(x, 1e+308)',
  'take(x, baseWith(4), 2147483648)',
  'take(x, baseWith(4), 4294967296)',
  'take(x, baseWith(4), 1e+308)',
  'timerTime({ scheduler: null })',
  'Timeline.add(…, { duration: 2 }) seek(1e308)',
  'Timeline.remove(null)',
]);

describe('hostile calls', () => {
  test(`each of the ${hostileCalls.length} calls is a clear error, or a sensible value where one is due`, () => {
    const wrong: string[] = [];
    for (const call of hostileCalls) {
      const { outcome, detail } = classify(call);
      const want = valueCalls.has(call.label) ? 'sensible' : 'error';
      if (outcome !== want) wrong.push(`${call.label}: expected ${want}, got ${outcome} (${detail})`);
    }
    expect(wrong).toEqual([]);
  }, 60_000);

  test('every value call is in the catalogue', () => {
    const labels = new Set(hostileCalls.map((c) => c.label));
    expect([...valueCalls].filter((l) => !labels.has(l))).toEqual([]);
  });
});

describe('the caps', () => {
  test('MAX_SIZE is 2^24, MAX_BASE_VALUE 2^53, MAX_MAGNITUDE 1e100', () => {
    expect([MAX_SIZE, MAX_BASE_VALUE, MAX_MAGNITUDE]).toEqual([2 ** 24, 2 ** 53, 1e100]);
  });

  test('a base of MAX_SIZE values is accepted, one more value is refused', () => {
    expect(baseWith(MAX_SIZE - 1).length).toBe(MAX_SIZE);
    expect(() => baseWith(MAX_SIZE)).toThrow(/^baseWith: n must be at most MAX_SIZE - 1 \(16777215\).*got 16777216$/);
    const big = new Array<number>(MAX_SIZE + 1).fill(0);
    expect(() => sample(linear(numberInterp, 0, 1), big)).toThrow(/^sample: the number of base values 16777217 is more than MAX_SIZE/);
    expect(() => typedBase(big)).toThrow(/^typedBase: the number of base values 16777217/);
    expect(() => sampleInto(linear(numberInterp, 0, 1), big, new Float64Array(1))).toThrow(/^sampleInto: the number of base values 16777217/);
  }, 60_000);

  test('take and sample refuse more than MAX_SIZE frames before allocating', () => {
    expect(() => take(constant(1), baseWith(4), 2 ** 32)).toThrow(/^take: the number of frames 4294967296 is more than MAX_SIZE \(16777216\)$/);
    expect(take(constant(1), baseWith(4), 3)).toEqual([1, 1, 1]);
  });

  test('baseBy counts its values against MAX_SIZE', () => {
    expect(baseBy(1 / 2 ** 20).length).toBe(2 ** 20 + 1);
    expect(() => baseBy(1e-9)).toThrow(/^baseBy: the step 1e-9 gives more than MAX_SIZE \(16777216\) values$/);
  });

  test('base operations whose result leaves ±2^53 throw, naming the value', () => {
    expect(() => baseTranslate(baseWith(4), 1e308)).toThrow(/^baseTranslate: x = 1e\+308 makes base value 0 1e\+308, outside/);
    expect(baseTranslate(baseWith(4), 2 ** 52)).toHaveLength(5);
  });
});

describe('construction-time checks', () => {
  test('dictionary values: shape and finite components, naming the generator and the argument', () => {
    expect(() => linear(numberInterp, NaN, 1)).toThrow(/^linear: a must be a finite number of magnitude at most 1e100, got NaN$/);
    expect(() => linear(vec3Interp, [0, 0] as never, [1, 1, 1])).toThrow(/^linear: a must be an array of 3 finite numbers, got \[0,0\]$/);
    expect(() => (bezier as (...a: unknown[]) => unknown)(numberInterp, 0, 1)).toThrow(/^bezier: needs 4 control points \(c1, c2, c3, c4\) after the dictionary, got 2$/);
    expect(() => slidingWindow(numberInterp, [0, 1, NaN, 3])).toThrow(/^slidingWindow: points\[2\] must be a finite number/);
  });

  test('run names itself and the value when a frame is not an action', () => {
    const values = map(linear(numberInterp, 0, 1), (v) => v) as never;
    expect(() => run(withTime(values, instantaneous), baseWith(2))).toThrow(/^run: frame 0 of the action stream is 0, not an action/);
  });

  test('timerTime checks its scheduler and period when it is made', () => {
    expect(() => timerTime({ scheduler: {} as never })).toThrow(/^timerTime: scheduler must be an object with setTimeout and clearTimeout functions, got \{\}$/);
    expect(() => timerTime({ period: 2 ** 31 })).toThrow(/^timerTime: period must be at most 2147483647 ms/);
  });

  test('sampleInto refuses an out that is not an array', () => {
    expect(() => sampleInto(linear(numberInterp, 0, 1), baseWith(2), null as never)).toThrow(/^sampleInto: out must be an array or a typed array of numbers, got null$/);
  });

  test('a timeline binding needs a duration whose inverse and end are finite', () => {
    const tl = createTimeline();
    expect(() => tl.add(linear(numberInterp, 0, 1), { x: 0 }, 'x', { duration: 1e-310 })).toThrow(/^Timeline\.add: options\.duration 1e-310 is too small/);
    const o = { x: 0 };
    tl.add(linear(numberInterp, 0, 1), o, 'x', { duration: 1e-300 });
    tl.seek(0);
    expect(o.x).toBe(0);
    tl.seek(1);
    expect(o.x).toBe(1);
  });
});
