/**
 * Embedding without a bundler: plain HTML pages load `@kinema/core` and `@kinema/webgl` from
 * their `dist` builds and three.js from `node_modules` through an import map, and play a
 * sequence on their own canvas. Two stages on one page have independent players.
 */
import { afterAll, beforeAll, describe, expect, inject, it } from 'vitest';
import type { Browser, Page } from 'puppeteer';
import { canvasPixels, differingPixels, gotoReady, launchBrowser, openPage, compareImages, EVENT_TIMEOUT } from './helpers.js';

/** What the embedding pages expose to the test (see embed/spinner.js). */
interface EmbedPlayer {
  readonly frame: number;
  readonly playing: boolean;
  readonly length: number;
  play(): void;
  pause(): void;
  seek(frame: number): void;
}
interface Mounted {
  readonly player: EmbedPlayer;
}
interface EmbedWindow {
  readonly embed: Mounted & { readonly a: Mounted; readonly b: Mounted };
}

const base = inject('staticUrl');
let browser: Browser;

beforeAll(async () => {
  browser = await launchBrowser();
});

it('has the packages built (tsc)', () => {
  expect(inject('packagesError')).toBe('');
});
afterAll(async () => {
  await browser?.close();
});

/** Runs `fn` on the page's `window.embed`. */
function onEmbed<T>(page: Page, fn: (embed: EmbedWindow['embed']) => T): Promise<Awaited<T>> {
  return page.evaluate(`(${fn.toString()})(window.embed)`) as Promise<Awaited<T>>;
}

describe('embedding with an import map', () => {
  it('plays a sequence on its own canvas from the dist builds', async () => {
    const { page, errors } = await openPage(browser, 800, 400);
    await gotoReady(page, `${base}tests/e2e/embed/index.html`);
    // Infinity does not survive serialisation: compare its string.
    expect(await onEmbed(page, (e) => [e.player.playing, String(e.player.length)])).toEqual([true, 'Infinity']);
    // The frame loop really advances the player.
    await page.waitForFunction('window.embed.player.frame >= 5', { timeout: EVENT_TIMEOUT, polling: 50 });

    await onEmbed(page, (e) => {
      e.player.pause();
      e.player.seek(0);
    });
    const frame0 = await canvasPixels(page, '#stage');
    await onEmbed(page, (e) => e.player.seek(15));
    const frame15 = await canvasPixels(page, '#stage');
    expect(await onEmbed(page, (e) => [e.player.frame, e.player.playing])).toEqual([15, false]);
    expect(differingPixels(frame0, frame15)).toBeGreaterThan(500);
    // Seeking back renders frame 0 exactly again (frame actions are idempotent).
    await onEmbed(page, (e) => e.player.seek(0));
    expect(compareImages(await canvasPixels(page, '#stage'), frame0).differing).toBe(0);
    expect(errors).toEqual([]);
    await page.close();
  });

  it('runs two players on one page independently', async () => {
    const { page, errors } = await openPage(browser, 800, 400);
    await gotoReady(page, `${base}tests/e2e/embed/two-players.html`);
    await onEmbed(page, (e) => {
      e.a.player.pause();
      e.b.player.pause();
      e.a.player.seek(20);
      e.b.player.seek(0);
    });
    expect(await onEmbed(page, (e) => [e.a.player.frame, e.b.player.frame])).toEqual([20, 0]);
    const a20 = await canvasPixels(page, '#a');
    const b0 = await canvasPixels(page, '#b');
    expect(differingPixels(a20, b0)).toBeGreaterThan(500);

    // Playing b leaves a paused on frame 20, pixels unchanged.
    await onEmbed(page, (e) => e.b.player.play());
    await page.waitForFunction('window.embed.b.player.frame >= 5', { timeout: EVENT_TIMEOUT, polling: 50 });
    expect(await onEmbed(page, (e) => [e.a.player.frame, e.a.player.playing, e.b.player.playing])).toEqual([20, false, true]);
    expect(compareImages(await canvasPixels(page, '#a'), a20).differing).toBe(0);

    // Pausing b does not pause a once a plays, and b stays where it was paused.
    await onEmbed(page, (e) => {
      e.b.player.pause();
      e.b.player.seek(20);
      e.a.player.play();
    });
    await page.waitForFunction('window.embed.a.player.frame !== 20', { timeout: EVENT_TIMEOUT, polling: 50 });
    expect(await onEmbed(page, (e) => [e.a.player.playing, e.b.player.playing, e.b.player.frame])).toEqual([true, false, 20]);
    // Same program, same frame: b at 20 looks like a did at 20.
    expect(compareImages(await canvasPixels(page, '#b'), a20).differing).toBe(0);
    expect(errors).toEqual([]);
    await page.close();
  });
});
