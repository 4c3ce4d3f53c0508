/**
 * `keyframes` against Chromium's own Web Animations engine: each case animates a registered
 * numeric custom property (`@property --v { syntax: '<number>' }`) with `element.animate`,
 * offsets and per-keyframe easings, with and without an overshooting effect easing, seeks it
 * (`currentTime`) and reads the value back with `getComputedStyle`. Kinema's value is
 * `ease(keyframes(numberInterp, frames), effectEasing)` at the same progress. Values agree to 1e-5
 * (the values stay within a few units, so Chromium's six significant digits are enough).
 *
 * Runs on a blank page: `E2E_PLAYGROUND=0 npx vitest run --project e2e tests/e2e/keyframes-oracle.test.ts`.
 */
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import type { Browser, Page } from 'puppeteer';
import { cubicBezierEasing, ease, frames, keyframes, numberInterp, steps, type Easing, type Keyframe } from '@kinema/core';
import { launchBrowser } from './helpers.js';

/** CSS easing text and the Kinema easing it denotes (the forms these cases use). */
const EASINGS: Record<string, Easing> = {
  linear: (t) => t,
  ease: cubicBezierEasing(0.25, 0.1, 0.25, 1),
  'ease-in': cubicBezierEasing(0.42, 0, 1, 1),
  'ease-out': cubicBezierEasing(0, 0, 0.58, 1),
  'ease-in-out': cubicBezierEasing(0.42, 0, 0.58, 1),
  'cubic-bezier(0.2, 0.8, 0.4, 1)': cubicBezierEasing(0.2, 0.8, 0.4, 1),
  'cubic-bezier(0.3, -0.8, 0.7, 1.8)': cubicBezierEasing(0.3, -0.8, 0.7, 1.8),
  'cubic-bezier(0.68, -0.6, 0.32, 1.6)': cubicBezierEasing(0.68, -0.6, 0.32, 1.6),
  'cubic-bezier(0.1, -0.4, 0.9, 1.4)': cubicBezierEasing(0.1, -0.4, 0.9, 1.4),
  'steps(3, jump-both)': steps(3, 'jump-both'),
  'steps(4, jump-end)': steps(4, 'jump-end'),
  'steps(2, jump-start)': steps(2, 'jump-start'),
  'steps(3, jump-none)': steps(3, 'jump-none'),
};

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
];

/** Progress values: a fine grid plus the offsets themselves and their neighbours. */
function progressesFor(c: Case): number[] {
  const ps = new Set<number>();
  for (let i = 0; i <= 200; i++) ps.add(i / 200);
  for (const f of c.frames) if (f.offset !== undefined) for (const d of [-1e-3, 0, 1e-3]) ps.add(Math.min(1, Math.max(0, f.offset + d)));
  return [...ps].sort((a, b) => a - b);
}

const DURATION = 1000;

/** Chromium's values of `--v` at each progress of the case. */
async function browserValues(page: Page, c: Case, ps: readonly number[]): Promise<number[]> {
  const frames = c.frames.map((f) => ({ '--v': String(f.v), ...(f.offset !== undefined ? { offset: f.offset } : {}), ...(f.easing !== undefined ? { easing: f.easing } : {}) }));
  return page.evaluate(
    (keyframes, easing, ps, duration) => {
      const el = document.getElementById('target') as HTMLElement;
      const anim = el.animate(keyframes as globalThis.Keyframe[], { duration, easing, fill: 'both' });
      anim.pause();
      const out: number[] = [];
      for (const p of ps) {
        anim.currentTime = p * duration;
        out.push(Number.parseFloat(getComputedStyle(el).getPropertyValue('--v')));
      }
      anim.cancel();
      return out;
    },
    frames,
    c.effectEasing,
    ps,
    DURATION,
  );
}

/** Kinema's values: `ease(keyframes(numberInterp, …), effectEasing)` at each progress. */
function kinemaValues(c: Case, ps: readonly number[]): number[] {
  const kf: Keyframe<number>[] = c.frames.map((f) => ({
    value: f.v,
    ...(f.offset !== undefined ? { at: f.offset } : {}),
    ...(f.easing !== undefined ? { ease: EASINGS[f.easing] as Easing } : {}),
  }));
  const x = ease(keyframes(numberInterp, kf), EASINGS[c.effectEasing] as Easing);
  return ps.map((p) => frames(x, [p]).at(0));
}

let browser: Browser;
let page: Page;

beforeAll(async () => {
  browser = await launchBrowser();
  page = await browser.newPage();
  await page.setContent(`<!doctype html><style>@property --v { syntax: '<number>'; inherits: false; initial-value: 0; }</style><div id="target"></div>`);
});

afterAll(async () => {
  await browser?.close();
});

describe('keyframes agree with element.animate in Chromium (1e-5)', () => {
  for (const c of CASES) {
    it(c.name, async () => {
      const ps = progressesFor(c);
      const want = await browserValues(page, c, ps);
      const got = kinemaValues(c, ps);
      // The overshooting cases really leave [0, 1] (else they would test nothing new).
      if (c.effectEasing !== 'linear') {
        const e = EASINGS[c.effectEasing] as Easing;
        expect(ps.some((p) => e(p) < 0) || ps.some((p) => e(p) > 1)).toBe(true);
      }
      const bad = ps.map((p, i) => ({ p, want: want[i] as number, got: got[i] as number })).filter((r) => !(Math.abs(r.got - r.want) <= 1e-5));
      expect(bad.slice(0, 5)).toEqual([]);
    });
  }
});
