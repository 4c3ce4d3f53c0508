/**
 * Screenshot tests of every gallery example through the deterministic runner URL
 * `runner.html?example=<slug>&frame=<k>` (640×400, pixel ratio 1, paused on frame k), compared
 * with the committed references `__reference__/<slug>-<k>.png`. Animated examples must also
 * look different at two of their frames, and no page may log an error.
 */
import { afterAll, beforeAll, describe, expect, inject, it } from 'vitest';
import type { Browser, Page } from 'puppeteer';
import { checkReference, differingPixels, gotoReady, launchBrowser, openPage, PIXEL_BUDGET, pngSize, screenshotCanvas } from './helpers.js';
import { exampleSlugs, framesFor } from './examples.js';

const base = inject('playgroundUrl');
const slugs = exampleSlugs();
let browser: Browser;
let page: Page;
let errors: string[];

beforeAll(async () => {
  browser = await launchBrowser();
  ({ page, errors } = await openPage(browser, 800, 600));
});
afterAll(async () => {
  await browser?.close();
});

/** Length of the player of the program mounted in the runner, `null` without one. */
function playerLength(target: Page): Promise<number | null> {
  return target.evaluate(() => {
    const hook = (window as unknown as { __kinemaRunner?: { stage: { player: { length: number } | null } } }).__kinemaRunner;
    const length = hook?.stage.player?.length ?? null;
    // Infinity does not survive serialisation.
    return length === Infinity ? -1 : length;
  }).then((n) => (n === -1 ? Infinity : n));
}

describe('gallery screenshots (runner.html)', () => {
  it('has examples', () => {
    expect(slugs.length).toBeGreaterThanOrEqual(5);
  });

  it.each(slugs)('%s matches its references', async (slug) => {
    errors.length = 0;
    await gotoReady(page, `${base}runner.html?example=${slug}&frame=0`);
    const frames = framesFor(slug, await playerLength(page));
    const failures: string[] = [];
    const shots: Buffer[] = [];
    for (const k of frames) {
      if (k !== 0) await gotoReady(page, `${base}runner.html?example=${slug}&frame=${k}`);
      const png = await screenshotCanvas(page);
      expect(pngSize(png), `${slug} frame ${k}: canvas size`).toEqual({ width: 640, height: 400 });
      const check = checkReference(png, `${slug}-${k}`);
      if (!check.ok) failures.push(check.message);
      shots.push(png);
    }
    expect(failures, failures.join('\n')).toEqual([]);
    if (frames.length > 1) {
      // The animation really moves: frame 0 and the middle frame are not the same image.
      const moved = differingPixels(shots[0] as Buffer, shots[1] as Buffer);
      expect(moved, `${slug}: frames ${frames[0]} and ${frames[1]} should differ`).toBeGreaterThan(PIXEL_BUDGET * 640 * 400);
    }
    expect(errors, `${slug}: console errors`).toEqual([]);
  });
});
