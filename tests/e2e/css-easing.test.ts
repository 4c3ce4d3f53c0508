/**
 * `cssEasing` against Chromium's own engine. Every form (the keywords, `cubic-bezier()` including
 * Blink's special end gradients, `steps()` with every position, `linear()` in all argument forms,
 * and random curves and stop lists) drives a registered `<number>` custom property through
 * `el.animate([{ '--v': 0 }, { '--v': 1 }], { duration: 1000, fill: 'both', easing })`, paused and
 * read back at many times. Input outside [0, 1] arrives as in a page: an overshooting effect
 * easing (`linear(-1, 2)`, exact, or `cubic-bezier(0.3, -1.5, 0.7, 2.5)`) feeds the keyframe
 * easing, so the browser computes `K(E(t))`.
 *
 * Tolerance: Chromium serialises with 6 significant digits, so a value agrees when
 * `|browser - kinema| <= 1e-5 * max(1, |kinema|)` (oracle.ts `agrees`). The parser is held
 * against `CSS.supports('animation-timing-function', text)`.
 *
 * Run: `E2E_PLAYGROUND=0 npx vitest run --project e2e tests/e2e/css-easing.test.ts`.
 */
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { cssEasing } from '@kinema/core';
import { agrees, animatedValuesBatch, cssSupports, launchOracle, serialError, type AnimationCase, type Oracle } from './oracle.js';

let oracle: Oracle;
beforeAll(async () => {
  oracle = await launchOracle();
});
afterAll(async () => {
  await oracle?.close();
  const worst = [...stats.values()].reduce((a, b) => Math.max(a, b.max), 0);
  const count = [...stats.values()].reduce((a, b) => a + b.count, 0);
  console.log(`css-easing oracle: ${count} values held against Chromium, largest error ${worst.toExponential(2)} (units of 1e-5 tolerance: ${(worst / 1e-5).toFixed(3)})`);
  for (const [group, s] of stats) console.log(`  ${group}: ${s.forms} forms, ${s.count} values, max error ${s.max.toExponential(2)}: ${s.worst}`);
});

const stats = new Map<string, { forms: number; count: number; max: number; worst: string }>();

interface Check {
  /** What is checked (for messages). */
  readonly label: string;
  readonly case: AnimationCase;
  /** Kinema's value at each time. */
  readonly expected: readonly number[];
}

/** Runs the cases in one page evaluation and collects every disagreement. */
async function hold(group: string, checks: readonly Check[]): Promise<void> {
  const values = await animatedValuesBatch(oracle.page, checks.map((c) => c.case));
  const bad: string[] = [];
  const s = stats.get(group) ?? { forms: 0, count: 0, max: 0, worst: '' };
  checks.forEach((check, i) => {
    const got = values[i] ?? [];
    expect(got.length).toBe(check.expected.length);
    check.expected.forEach((want, j) => {
      const v = got[j] ?? NaN;
      s.count++;
      const err = serialError(v, want);
      if (err > s.max) {
        s.max = err;
        s.worst = `${check.label} at ${check.case.times[j]} ms (Chromium ${v}, Kinema ${want})`;
      }
      if (!agrees(v, want)) bad.push(`${check.label} at ${check.case.times[j]} ms: Chromium ${v}, Kinema ${want}`);
    });
  });
  s.forms += checks.length;
  stats.set(group, s);
  expect(bad.slice(0, 20), `${bad.length} of ${s.count} values disagree`).toEqual([]);
}

/** 0, 5, …, 1000 ms. */
const grid = Array.from({ length: 201 }, (_, i) => i * 5);
/** 1, 6, …, 996 ms: never on a step of steps(n) for the n used here, nor of linear(-1, 2) fed into one. */
const offGrid = Array.from({ length: 200 }, (_, i) => i * 5 + 1);

const KEYWORDS = ['linear', 'ease', 'ease-in', 'ease-out', 'ease-in-out', 'step-start', 'step-end'];
const BEZIERS = [
  'cubic-bezier(0.25, 0.1, 0.25, 1)',
  'cubic-bezier(0, 0, 0, 0)',
  'cubic-bezier(1, 1, 1, 1)',
  'cubic-bezier(0, 0, 1, 1)',
  'cubic-bezier(0, 1.5, 1, 1.5)',
  'cubic-bezier(0, -0.5, 1, -0.5)',
  'cubic-bezier(0.5, 1, 0.5, 0)',
  'cubic-bezier(0.68, -0.55, 0.265, 1.55)',
  'cubic-bezier(0.3, -1.5, 0.7, 2.5)',
  'cubic-bezier(0.1, 0.7, 1, 0.1)',
  'cubic-bezier(0, 0.5, 0, 1)',
  'cubic-bezier(1, 0, 1, 0.5)',
  'cubic-bezier(0, 0, 0.58, 1)',
  'cubic-bezier(0.42, 0, 1, 1)',
  'cubic-bezier(1, 0, 0, 1)',
  'cubic-bezier(0.2, 2, 0.8, -1)',
  'cubic-bezier(.5, 1e-1, +0.5, -1E+1)',
];
const STEPS = [
  'steps(1)',
  'steps(4)',
  'steps(4, jump-start)',
  'steps(4, jump-end)',
  'steps(4, jump-none)',
  'steps(4, jump-both)',
  'steps(4, start)',
  'steps(4, end)',
  'steps(3, jump-both)',
  'steps(2, jump-none)',
  'steps(10, jump-start)',
  'steps(1, jump-both)',
];
const LINEARS = [
  'linear(0, 1)',
  'linear(0, 0.25 75%, 1)',
  'linear(0, 0.25, 1)',
  'linear(0, 0.1, 0.4, 0.5 50%, 0.6, 1)',
  'linear(0 20% 50%, 1)',
  'linear(20% 30% 0, 1)',
  'linear(0, 0.5 25% 75%, 1)',
  'linear(0, 1 50%, 0 20%, 1)',
  'linear(0 0% 50%, 1 50% 100%)',
  'linear(0.2 10%, 0.4 30%, 0.9 80%, 1 90%)',
  'linear(0 -10%, 1 120%)',
  'linear(0, 0.5 150%, 1)',
  'linear(1, 0)',
  'linear(0, 1.2 60%, 0.9 80%, 1)',
  'LINEAR( 0 ,/**/ 0.3 40% , 1 )',
];
const ALL = [...KEYWORDS, ...BEZIERS, ...STEPS, ...LINEARS];

const direct = (easing: string, times: readonly number[]): Check => {
  const e = cssEasing(easing);
  return { label: easing, case: { keyframes: [{ '--v': 0 }, { '--v': 1 }], options: { easing }, times }, expected: times.map((t) => e(t / 1000)) };
};

/** `effect` as the effect easing, `keyframe` on the first keyframe: the browser computes K(E(t)). */
const chained = (keyframe: string, effect: string, times: readonly number[]): Check => {
  const k = cssEasing(keyframe);
  const e = cssEasing(effect);
  return {
    label: `${keyframe} after ${effect}`,
    case: { keyframes: [{ '--v': 0, easing: keyframe }, { '--v': 1 }], options: { easing: effect }, times },
    expected: times.map((t) => k(e(t / 1000))),
  };
};

describe('cssEasing on [0, 1] equals Chromium', () => {
  it('the keywords', async () => {
    await hold('keywords', KEYWORDS.map((f) => direct(f, grid)));
  });
  it('cubic-bezier(), Blink special cases included', async () => {
    await hold('cubic-bezier', BEZIERS.map((f) => direct(f, grid)));
  });
  it('steps() with every position, on and off the step boundaries', async () => {
    await hold('steps', STEPS.map((f) => direct(f, grid)));
  });
  it('linear() in every argument form', async () => {
    await hold('linear()', LINEARS.map((f) => direct(f, grid)));
  });
});

describe('cssEasing outside [0, 1] equals Chromium (an overshooting effect easing feeds the keyframe easing)', () => {
  it('every form after the exact overshoot linear(-1, 2): inputs -1 to 2', async () => {
    await hold('after linear(-1, 2)', ALL.map((f) => chained(f, 'linear(-1, 2)', offGrid)));
  });
  it('every form after linear(-3 0%, 4 100%): inputs -3 to 4', async () => {
    await hold('after linear(-3, 4)', ALL.map((f) => chained(f, 'linear(-3 0%, 4 100%)', offGrid.filter((_, i) => i % 2 === 0))));
  });
  it('the continuous forms after cubic-bezier(0.3, -1.5, 0.7, 2.5), and the WPT chains', async () => {
    const continuous = [...KEYWORDS.filter((k) => !k.startsWith('step')), ...BEZIERS, ...LINEARS];
    await hold('after cubic-bezier overshoot', [
      ...continuous.map((f) => chained(f, 'cubic-bezier(0.3, -1.5, 0.7, 2.5)', grid)),
      // web-platform-tests css-easing/cubic-bezier-timing-functions-output.html
      chained('cubic-bezier(0.5, 1, 0.5, 0)', 'cubic-bezier(0, 1.5, 1, 1.5)', grid),
      chained('cubic-bezier(0, 1.5, 1, 1.5)', 'cubic-bezier(0, 1.5, 1, 1.5)', grid),
      chained('cubic-bezier(0.5, 1, 0.5, 0)', 'cubic-bezier(0, -0.5, 1, -0.5)', grid),
      chained('cubic-bezier(0, -0.5, 1, -0.5)', 'cubic-bezier(0, -0.5, 1, -0.5)', grid),
    ]);
  });
});

describe('the before flag: the one place a plain function of the input cannot follow', () => {
  it("in the before phase Chromium sets it (step-start at progress 0 gives 0); Kinema's steps are those of the active phase", async () => {
    const [start, both] = await animatedValuesBatch(oracle.page, [
      { keyframes: [{ '--v': 0 }, { '--v': 1 }], options: { easing: 'step-start' }, times: [-500, 0, 1] },
      { keyframes: [{ '--v': 0 }, { '--v': 1 }], options: { easing: 'steps(4, jump-both)' }, times: [-500, 0, 1] },
    ]);
    expect(start).toEqual([0, 1, 1]);
    expect(both).toEqual([0, 0.2, 0.2]);
    expect([0, 0.001].map(cssEasing('step-start'))).toEqual([1, 1]);
    expect([0, 0.001].map(cssEasing('steps(4, jump-both)'))).toEqual([0.2, 0.2]);
  });
});

describe('random curves and stop lists equal Chromium', () => {
  const dec = (k: number) => fc.integer({ min: -k, max: k });
  const bezier = fc
    .tuple(fc.integer({ min: 0, max: 100 }), dec(250), fc.integer({ min: 0, max: 100 }), dec(250))
    .map(([a, b, c, d]) => `cubic-bezier(${a / 100}, ${b / 100}, ${c / 100}, ${d / 100})`);
  const stop = fc.oneof(
    dec(200).map((v) => `${v / 100}`),
    fc.tuple(dec(200), fc.integer({ min: -20, max: 120 })).map(([v, p]) => `${v / 100} ${p}%`),
    fc.tuple(dec(200), fc.integer({ min: -20, max: 120 }), fc.integer({ min: -20, max: 120 })).map(([v, p, q]) => `${v / 100} ${p}% ${q}%`),
  );
  const linear = fc.array(stop, { minLength: 2, maxLength: 7 }).map((s) => `linear(${s.join(', ')})`);
  const stepsArb = fc
    .tuple(fc.integer({ min: 2, max: 12 }), fc.constantFrom('jump-start', 'jump-end', 'jump-none', 'jump-both', 'start', 'end'))
    .map(([n, p]) => `steps(${n}, ${p})`);
  const times = Array.from({ length: 40 }, (_, i) => i * 25 + 3);

  it('200 random cubic-bezier() and linear(), directly and after an overshoot; 60 random steps() after linear(-1, 2)', async () => {
    const forms = [...fc.sample(bezier, { numRuns: 100, seed: 11 }), ...fc.sample(linear, { numRuns: 100, seed: 12 })];
    const stepForms = fc.sample(stepsArb, { numRuns: 60, seed: 13 });
    // Chained, Chromium's own solver tolerance (1e-7 in x, kBezierEpsilon) is multiplied by the
    // keyframe curve's slope where the overshoot lands, beyond its ends: curves with an end
    // gradient steeper than 10 would test Chromium's rounding, not Kinema, so they are held directly only.
    const gentle = (f: string): boolean => {
      const m = /^cubic-bezier\((.*)\)$/.exec(f);
      if (m === null) return true;
      const [x1, y1, x2, y2] = (m[1] ?? '').split(',').map(Number) as [number, number, number, number];
      const g0 = x1 > 0 ? y1 / x1 : y1 === 0 && x2 > 0 ? y2 / x2 : 0;
      const g1 = x2 < 1 ? (y2 - 1) / (x2 - 1) : y2 === 1 && x1 < 1 ? (y1 - 1) / (x1 - 1) : 0;
      return Math.abs(g0) <= 10 && Math.abs(g1) <= 10;
    };
    await hold('random', [
      ...forms.map((f) => direct(f, times)),
      ...forms.filter(gentle).map((f) => chained(f, 'cubic-bezier(0.3, -1.5, 0.7, 2.5)', times)),
      ...stepForms.map((f) => chained(f, 'linear(-1, 2)', times)),
    ]);
  });
});

describe('the parser accepts and rejects what Chromium does', () => {
  const texts = [
    ...ALL,
    'EaSe',
    '\\65 ase',
    'ease /* c */',
    'cubic-bezier(0,0,1,1',
    'steps(+3)',
    'STEPS(3, JUMP-NONE)',
    'linear(20% 0, 1)',
    'linear(0,.5,1',
    'cubic-bezier(2, 0, 0, 1)',
    'cubic-bezier(0, 0, -0.1, 1)',
    'steps(0)',
    'steps(1, jump-none)',
    'linear()',
    'linear(0.5)',
    'linear(0 50%)',
    '',
    'bounce',
    'ease ease',
    'cubic-bezier (0, 0, 1, 1)',
    'cubic-bezier(0, 0, 1)',
    'cubic-bezier(0, 0, 1, 1, 1)',
    'cubic-bezier(0 0 1 1)',
    'cubic-bezier(1., 0, 1, 1)',
    'cubic-bezier(0, 0%, 1, 1)',
    'steps(2.0)',
    'steps(1e1)',
    'steps(-1)',
    'steps(3px)',
    'steps(3, middle)',
    'steps(3, jump-start, )',
    'steps(3,)',
    'linear(0,,1)',
    'linear(0, 1,)',
    'linear(0 20% 30% 40%, 1)',
    'linear(20% 0 30%, 1)',
    'linear(0 1, 1)',
    'linear(0%, 1)',
    'linear(0 1px, 1)',
    'bezier(0, 0, 1, 1)',
  ];
  /** Where Kinema refuses on purpose what Chromium computes (module header of css-easing.ts). */
  const refusedOnPurpose = ['cubic-bezier(0, 0, calc(0.5), 1)', 'linear(1e400, 1)'];

  it('CSS.supports agrees with cssEasing on every text of the tables', async () => {
    const supported = await cssSupports(oracle.page, 'animation-timing-function', [...texts, ...refusedOnPurpose]);
    const accepts = (text: string): boolean => {
      try {
        cssEasing(text);
        return true;
      } catch {
        return false;
      }
    };
    const differ = texts.filter((text, i) => supported[i] !== accepts(text));
    expect(differ).toEqual([]);
    // The deliberate differences are real: Chromium takes them, Kinema refuses them.
    expect(supported.slice(texts.length)).toEqual([true, true]);
    expect(refusedOnPurpose.map(accepts)).toEqual([false, false]);
  });
});
