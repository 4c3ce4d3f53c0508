/**
 * The spring-retarget gallery example in the browser: its frames are the timeline's values, and a
 * click on the canvas retargets the spring at the current frame (the target ring moves there at
 * once, the ball's current frame stays, and later frames follow the retargeted motion).
 */
import { afterAll, beforeAll, describe, expect, inject, it } from 'vitest';
import type { Browser, Page } from 'puppeteer';
import type * as THREE from 'three';
import { planePoint, timeline } from '../../playground/examples/spring-retarget.ts';
import { gotoReady, launchBrowser, openPage } from './helpers.js';

const base = inject('playgroundUrl');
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

interface RunnerHook {
  readonly stage: { readonly player: { readonly frame: number; seek(k: number): void } | null };
  readonly scene: THREE.Scene;
}
type HookWindow = Window & { __kinemaRunner?: RunnerHook };

/** Ball and target ring positions and the player's frame, read from the mounted scene. */
function read(target: Page): Promise<{ frame: number; ball: number[]; ring: number[] }> {
  return target.evaluate(() => {
    const hook = (window as HookWindow).__kinemaRunner as RunnerHook;
    const ball = hook.scene.getObjectByName('ball') as THREE.Object3D;
    const ring = hook.scene.getObjectByName('target') as THREE.Object3D;
    return { frame: hook.stage.player?.frame ?? -1, ball: [ball.position.x, ball.position.y], ring: [ring.position.x, ring.position.y] };
  });
}

describe('spring-retarget (click)', () => {
  it('shows the timeline; a click retargets at the current frame', async () => {
    errors.length = 0;
    await gotoReady(page, `${base}runner.html?example=spring-retarget&frame=20`);
    const tl = timeline();
    const before = await read(page);
    expect(before.frame).toBe(20);
    expect(before.ball).toEqual([...tl.valueAt(20)]);
    expect(before.ring).toEqual([...tl.targetAt(20)]);

    const canvas = await page.$('canvas');
    const box = await canvas?.boundingBox();
    expect(box).toBeTruthy();
    if (!box) return;
    await page.mouse.click(box.x + box.width * 0.75, box.y + box.height * 0.25);
    const expected = planePoint(box.width * 0.75, box.height * 0.25, box.width, box.height);
    await page.waitForFunction(
      (x: number, y: number) => {
        const hook = (window as HookWindow).__kinemaRunner as RunnerHook;
        const ring = hook.scene.getObjectByName('target') as THREE.Object3D;
        return Math.abs(ring.position.x - x) < 0.05 && Math.abs(ring.position.y - y) < 0.05;
      },
      { timeout: 30_000, polling: 50 },
      expected[0] as number,
      expected[1] as number,
    );
    const after = await read(page);
    expect(after.frame).toBe(20);
    expect(after.ball).toEqual(before.ball); // the current frame is unchanged
    // Later frames follow the retargeted motion, with the target the page used.
    await page.evaluate(() => ((window as HookWindow).__kinemaRunner as RunnerHook).stage.player?.seek(32));
    const later = await read(page);
    const retargeted = timeline([{ frame: 20, target: [after.ring[0] as number, after.ring[1] as number] }]);
    expect(later.ball[0]).toBeCloseTo(retargeted.valueAt(32)[0], 9);
    expect(later.ball[1]).toBeCloseTo(retargeted.valueAt(32)[1], 9);
    expect(Math.hypot(later.ball[0]! - tl.valueAt(32)[0], later.ball[1]! - tl.valueAt(32)[1])).toBeGreaterThan(0.2);
    expect(errors).toEqual([]);
  });
});
