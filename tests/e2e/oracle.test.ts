/**
 * The oracle helpers themselves (oracle.ts): a linear animation reads back its own progress, the
 * effect and keyframe easings chain, colours read back as Chromium serialises them, and
 * `parseCssColor` splits the serialisations the other oracle tests meet.
 */
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { agrees, animatedValues, animatedValuesBatch, colorMix, colorMixes, launchOracle, parseCssColor, type Oracle } from './oracle.js';

let oracle: Oracle;
beforeAll(async () => {
  oracle = await launchOracle();
});
afterAll(async () => {
  await oracle?.close();
});

describe('animatedValues', () => {
  it('reads a linear number animation back as its progress, held by fill both', async () => {
    const times = [-500, 0, 125, 500, 999, 1000, 1500];
    const values = await animatedValues(oracle.page, [{ '--v': 0 }, { '--v': 1 }], { easing: 'linear' }, times);
    expect(values).toEqual([0, 0, 0.125, 0.5, 0.999, 1, 1]);
  });

  it('chains the effect easing into the keyframe easing, and reads other properties', async () => {
    const [ease, chained, w] = await animatedValuesBatch(oracle.page, [
      { keyframes: [{ '--v': 0 }, { '--v': 1 }], options: { easing: 'ease' }, times: [500] },
      // steps(2, jump-start) as the effect easing, then the keyframe easing steps(4) on its output.
      { keyframes: [{ '--v': 0, easing: 'steps(4)' }, { '--v': 1 }], options: { easing: 'steps(2, jump-start)' }, times: [100] },
      { keyframes: [{ '--w': 10 }, { '--w': 20 }], options: { duration: 2000 }, times: [500], property: '--w' },
    ]);
    expect(agrees(ease?.[0] ?? NaN, 0.802403)).toBe(true);
    expect(chained).toEqual([0.5]);
    expect(w).toEqual([12.5]);
  });

  it('refuses a read-back that is not a number', async () => {
    await expect(animatedValues(oracle.page, [{ '--v': 0 }, { '--v': 1 }], {}, [0], '--unregistered')).rejects.toThrow(/not a number/);
  });
});

describe('colorMix', () => {
  it('reads computed colours and refuses non-colours', async () => {
    expect(await colorMix(oracle.page, 'red')).toBe('rgb(255, 0, 0)');
    const [mix, half] = await colorMixes(oracle.page, ['color-mix(in srgb, red, blue)', 'rgb(0 0 0 / 50%)']);
    expect(parseCssColor(mix ?? '')).toEqual({ space: 'srgb', coords: [0.5, 0, 0.5], alpha: 1 });
    expect(parseCssColor(half ?? '')).toEqual({ space: 'rgb', coords: [0, 0, 0], alpha: 0.5 });
    await expect(colorMix(oracle.page, 'not-a-colour')).rejects.toThrow(/not a CSS colour/);
  });

  it('parses the serialisations', () => {
    expect(parseCssColor('oklch(0.5 0.1 none / 0.25)')).toEqual({ space: 'oklch', coords: [0.5, 0.1, NaN], alpha: 0.25 });
    expect(parseCssColor('rgba(1, 2, 3, 0.5)')).toEqual({ space: 'rgb', coords: [1, 2, 3], alpha: 0.5 });
    expect(parseCssColor('color(display-p3 1 0 0)')).toEqual({ space: 'display-p3', coords: [1, 0, 0], alpha: 1 });
    expect(() => parseCssColor('red')).toThrow(/cannot parse/);
  });
});
