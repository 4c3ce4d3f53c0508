/**
 * `keyframes` against Chromium's own Web Animations engine: each case animates a registered
 * numeric custom property (`@property --v { syntax: '<number>' }`) with `element.animate`,
 * offsets and per-keyframe easings, with and without an overshooting effect easing, seeks it
 * (`currentTime`) and reads the value back with `getComputedStyle`. Kinema's value is
 * `ease(keyframes(numberInterp, frames), effectEasing)` at the same progress, every easing parsed by
 * `cssEasing` from the same text. Values agree to 1e-5 (`agrees` of `oracle.ts`: the values stay
 * within a few units, so Chromium's six significant digits are enough).
 *
 * Runs on a blank page: `E2E_PLAYGROUND=0 npx vitest run --project e2e tests/e2e/keyframes-oracle.test.ts`.
 */
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { cssEasing, cubicBezierEasing, ease, frames, keyframes, numberInterp, steps, type Easing, type Keyframe } from '@kinema/core';
import { agrees, animatedValuesBatch, launchOracle, type AnimationCase, type Oracle } from './oracle.js';

/**
 * Easings by CSS text: `cssEasing` parses each one; the typed constructors must give the same
 * function (checked below), so the keyframes hold with either.
 */
const TYPED: Record<string, Easing> = {
  'ease-in': cubicBezierEasing(0.42, 0, 1, 1),
  'cubic-bezier(0.3, -0.8, 0.7, 1.8)': cubicBezierEasing(0.3, -0.8, 0.7, 1.8),
  'steps(3, jump-both)': steps(3, 'jump-both'),
};
const easingOf = (text: string): Easing => cssEasing(text);

/** A keyframe as both sides see it: offset, value, CSS easing text. */
interface Frame {
  readonly offset?: number;
  readonly v: number;
  readonly easing?: string;
}

interface Case {
  readonly name: string;
  readonly frames: readonly Frame[];
  readonly effectEasing: string;
}

const CASES: readonly Case[] = [
  {
    name: 'offsets given and computed, one easing per segment',
    frames: [{ v: 0, easing: 'ease-in' }, { offset: 0.3, v: 1, easing: 'cubic-bezier(0.2, 0.8, 0.4, 1)' }, { v: -0.5, easing: 'steps(3, jump-both)' }, { v: 0.75 }],
    effectEasing: 'linear',
  },
  {
    name: 'evenly spread missing offsets between known ones',
    frames: [{ v: 1 }, { v: 2, easing: 'ease-out' }, { v: 0.5 }, { offset: 0.8, v: -1, easing: 'ease-in-out' }, { v: 0 }, { v: 1.5 }],
    effectEasing: 'linear',
  },
  {
    name: 'a jump: two keyframes at one offset',
    frames: [{ v: 0 }, { offset: 0.5, v: 1, easing: 'steps(4, jump-end)' }, { offset: 0.5, v: 2.5, easing: 'ease' }, { v: -1 }],
    effectEasing: 'linear',
  },
  {
    name: 'overshooting effect easing: the first and last segments extrapolate, through their easings',
    frames: [{ v: 0, easing: 'ease-out' }, { offset: 0.3, v: 1, easing: 'cubic-bezier(0.2, 0.8, 0.4, 1)' }, { offset: 0.7, v: -0.5, easing: 'ease-in' }, { v: 0.75 }],
    effectEasing: 'cubic-bezier(0.3, -0.8, 0.7, 1.8)',
  },
  {
    name: 'overshooting effect easing, linear first and last segments',
    frames: [{ v: 0.25 }, { v: 1, easing: 'ease-in-out' }, { v: -0.5 }],
    effectEasing: 'cubic-bezier(0.68, -0.6, 0.32, 1.6)',
  },
  {
    name: 'overshoot with several keyframes at offsets 0 and 1 (held outside)',
    frames: [{ offset: 0, v: -1 }, { offset: 0, v: 0.5, easing: 'ease-in' }, { offset: 0.5, v: 1 }, { offset: 1, v: 0 }, { offset: 1, v: 2 }],
    effectEasing: 'cubic-bezier(0.1, -0.4, 0.9, 1.4)',
  },
  {
    name: 'steps inside keyframes under an overshooting effect easing',
    frames: [{ v: 0, easing: 'steps(2, jump-start)' }, { offset: 0.6, v: 1, easing: 'steps(3, jump-none)' }, { v: 2 }],
    effectEasing: 'cubic-bezier(0.3, -0.8, 0.7, 1.8)',
  },
  {
    name: 'linear() keyframe easings under an overshooting effect easing',
    frames: [{ v: 0, easing: 'linear(0, 0.6 20%, 0.3 50%, 1)' }, { offset: 0.4, v: 1, easing: 'ease-in-out' }, { offset: 0.7, v: -0.5, easing: 'linear(0, 1.2 40% 60%, 1)' }, { v: 0.5 }],
    effectEasing: 'cubic-bezier(0.68, -0.6, 0.32, 1.6)',
  },
];

/** Progress values: a fine grid plus the offsets themselves and their neighbours. */
function progressesFor(c: Case): number[] {
  const ps = new Set<number>();
  for (let i = 0; i <= 200; i++) ps.add(i / 200);
  for (const f of c.frames) if (f.offset !== undefined) for (const d of [-1e-3, 0, 1e-3]) ps.add(Math.min(1, Math.max(0, f.offset + d)));
  return [...ps].sort((a, b) => a - b);
}

/** The Web Animations case of a keyframes case, read at each progress (ms of a 1000 ms effect). */
function animationCase(c: Case, ps: readonly number[]): AnimationCase {
  return {
    keyframes: c.frames.map((f) => ({ '--v': String(f.v), ...(f.offset !== undefined ? { offset: f.offset } : {}), ...(f.easing !== undefined ? { easing: f.easing } : {}) })),
    options: { easing: c.effectEasing },
    times: ps.map((p) => p * 1000),
  };
}

/** Kinema's values: `ease(keyframes(numberInterp, …), effectEasing)` at each progress. */
function kinemaValues(c: Case, ps: readonly number[]): number[] {
  const kf: Keyframe<number>[] = c.frames.map((f) => ({
    value: f.v,
    ...(f.offset !== undefined ? { at: f.offset } : {}),
    ...(f.easing !== undefined ? { ease: easingOf(f.easing) } : {}),
  }));
  const x = ease(keyframes(numberInterp, kf), easingOf(c.effectEasing));
  return ps.map((p) => frames(x, [p]).at(0));
}

let oracle: Oracle;

beforeAll(async () => {
  oracle = await launchOracle();
});

afterAll(async () => {
  await oracle?.close();
});

describe('keyframes agree with element.animate in Chromium (1e-5)', () => {
  it('the typed easings are the CSS texts they stand for', () => {
    for (const [text, e] of Object.entries(TYPED)) for (let i = -20; i <= 40; i++) expect(e(i / 20)).toBe(easingOf(text)(i / 20));
  });

  it('every case, in one page evaluation', async () => {
    const grids = CASES.map(progressesFor);
    const want = await animatedValuesBatch(oracle.page, CASES.map((c, i) => animationCase(c, grids[i] as number[])));
    CASES.forEach((c, k) => {
      const ps = grids[k] as number[];
      const got = kinemaValues(c, ps);
      // The overshooting cases really leave [0, 1] (else they would test nothing new).
      if (c.effectEasing !== 'linear') {
        const e = easingOf(c.effectEasing);
        expect(ps.some((p) => e(p) < 0) && ps.some((p) => e(p) > 1), c.name).toBe(true);
      }
      const bad = ps.map((p, i) => ({ p, want: (want[k] as number[])[i] as number, got: got[i] as number })).filter((r) => !agrees(r.got, r.want));
      expect(bad.slice(0, 5), c.name).toEqual([]);
    });
  });
});
