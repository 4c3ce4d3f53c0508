/**
 * The paper demos' content, read from the page rather than from pixels: Simple's printed squares,
 * BezCurve's three curves of 101 points, Texture's 32 stripe texels, and SceneInteraction's
 * background following a mouse drag while its frames stay those of Scene. Expected values come
 * from semantics.md §11 and from `@kinema/core` itself.
 */
import { afterAll, beforeAll, describe, expect, inject, it } from 'vitest';
import type { Browser, Page } from 'puppeteer';
import type * as THREE from 'three';
import {
  baseBy,
  baseWith,
  bezier,
  bSpline,
  byteInterp,
  catmullRom,
  color4Interp,
  frames,
  linear,
  loopDropped,
  numberInterp,
  rock,
  sample,
  vec3Interp,
  zip,
  type Vec3,
} from '@kinema/core';
import { gotoReady, launchBrowser, openPage, screenshotCanvas, EVENT_TIMEOUT } from './helpers.js';
import { PNG } from 'pngjs';

const base = inject('playgroundUrl');
let browser: Browser;
let page: Page;
let errors: string[];

beforeAll(async () => {
  browser = await launchBrowser();
  ({ page, errors } = await openPage(browser, 1280, 900));
});
afterAll(async () => {
  await browser?.close();
});

/** The runner's test hook (see playground/src): the mounted program's stage, scene and camera. */
interface RunnerHook {
  readonly stage: { readonly player: { readonly frame: number } | null };
  readonly scene: THREE.Scene;
  readonly camera: THREE.Camera;
}
type HookWindow = Window & { __kinemaRunner?: RunnerHook };

/** Fails clearly when the runner exposes no test hook. */
async function expectHook(target: Page): Promise<void> {
  const present = await target.evaluate(() => (window as HookWindow).__kinemaRunner !== undefined);
  expect(present, 'runner.html should set window.__kinemaRunner = { stage, scene, camera } after mounting').toBe(true);
}

describe('Simple (§11.1)', () => {
  it('prints the squares 0 1 4 … 100 in the output panel', async () => {
    errors.length = 0;
    await gotoReady(page, `${base}index.html?example=simple&frame=0`);
    const lines = await page.$eval('[data-testid="output"]', (el) =>
      (el as HTMLElement).innerText.split('\n').map((line) => line.trim()).filter((line) => line !== ''),
    );
    expect(lines).toEqual(['0', '1', '4', '9', '16', '25', '36', '49', '64', '81', '100']);
    expect(errors).toEqual([]);
  });
});

describe('BezCurve (§11.2)', () => {
  it('draws three curves of 101 points: Bézier, B-spline and Catmull-Rom', async () => {
    errors.length = 0;
    await gotoReady(page, `${base}runner.html?example=bez-curve&frame=0`);
    await expectHook(page);
    const drawn = await page.evaluate(() => {
      const out: number[][] = [];
      (window as HookWindow).__kinemaRunner?.scene.traverse((object) => {
        if (!(object as THREE.Points).isPoints || !object.visible) return;
        const geometry = (object as THREE.Points).geometry;
        const position = geometry.getAttribute('position');
        const start = geometry.drawRange.start;
        const end = Math.min(position.count, start + geometry.drawRange.count);
        for (let i = start; i < end; i += 1) out.push([position.getX(i), position.getY(i), position.getZ(i)]);
      });
      return out;
    });
    expect(drawn.length).toBe(303);

    const c1: Vec3 = [-4, -4, 0];
    const c2: Vec3 = [-2, 4, 0];
    const c3: Vec3 = [2, -4, 0];
    const c4: Vec3 = [4, 4, 0];
    const params = baseBy(0.01);
    expect(params.length).toBe(101);
    const curves = {
      bezier: sample(bezier(vec3Interp, c1, c2, c3, c4), params),
      bSpline: sample(bSpline(vec3Interp, c1, c2, c3, c4), params),
      catmullRom: sample(catmullRom(vec3Interp, c1, c2, c3, c4), params),
    };
    // Spot values of the spec's table, so the reference curves are the right ones.
    expect(curves.bezier[10]?.[0]).toBeCloseTo(-3.344, 5);
    expect(curves.bSpline[0]?.[0]).toBeCloseTo(-1.666667, 5);
    expect(curves.catmullRom[25]?.[1]).toBeCloseTo(2.75, 5);

    // Every point of every curve is drawn (Float32 positions: 1e-5).
    const near = (p: readonly number[], q: readonly number[]) => p.every((v, i) => Math.abs(v - (q[i] ?? NaN)) < 1e-5);
    const missing: string[] = [];
    for (const [name, points] of Object.entries(curves)) {
      expect(points.length).toBe(101);
      points.forEach((p, i) => {
        if (!drawn.some((q) => near(q, p))) missing.push(`${name}[${i}] = (${p.join(', ')})`);
      });
    }
    expect(missing, `points not drawn:\n${missing.slice(0, 10).join('\n')}`).toEqual([]);
    expect(errors).toEqual([]);
  });
});

describe('Texture (§11.7)', () => {
  it('fills the 32-texel stripe with the Bézier of red, yellow, green, blue', async () => {
    errors.length = 0;
    await gotoReady(page, `${base}runner.html?example=texture&frame=0`);
    await expectHook(page);
    const stripes = await page.evaluate(() => {
      const found: { width: number; height: number; data: number[] }[] = [];
      const seen = new Set<unknown>();
      (window as HookWindow).__kinemaRunner?.scene.traverse((object) => {
        const material = (object as THREE.Mesh).material as THREE.Material | THREE.Material[] | undefined;
        for (const m of material === undefined ? [] : Array.isArray(material) ? material : [material]) {
          for (const value of Object.values(m)) {
            const texture = value as THREE.DataTexture | null;
            if (texture === null || typeof texture !== 'object' || !texture.isDataTexture || seen.has(texture)) continue;
            seen.add(texture);
            const image = texture.image as { width: number; height: number; data: ArrayLike<number> };
            found.push({ width: image.width, height: image.height, data: Array.from(image.data) });
          }
        }
      });
      return found;
    });
    expect(stripes.length, 'one DataTexture on the teapot').toBeGreaterThanOrEqual(1);
    const stripe = stripes[0] as { width: number; height: number; data: number[] };
    expect([stripe.width, stripe.height]).toEqual([32, 1]);
    const texel = (i: number) => stripe.data.slice(4 * i, 4 * i + 4);
    expect(texel(0)).toEqual([255, 0, 0, 255]);
    expect(texel(1)).toEqual([254, 23, 0, 255]);
    // Near blue at the end (index 32, pure blue, is the 33rd colour OpenGL does not read).
    expect(texel(31)[2]).toBeGreaterThan(200);
    expect(texel(31)[0]).toBeLessThan(40);
    // All 32 texels: the de Casteljau procedure with per-level Word8 rounding.
    const colours = sample(
      bezier(color4Interp(byteInterp), [255, 0, 0, 255], [255, 255, 0, 255], [0, 255, 0, 255], [0, 0, 255, 255]),
      baseWith(32),
    );
    expect(colours.length).toBe(33);
    expect(colours[32]).toEqual([0, 0, 255, 255]);
    expect(stripe.data.slice(0, 128)).toEqual(colours.slice(0, 32).flat());
    expect(errors).toEqual([]);
  });
});

describe('SceneInteraction (§11.6)', () => {
  /** Scene's frame values `[degrees, fovy]` (§11.4): computed with core, on the example's `baseWith(180)` (a 180-frame cycle). */
  const sceneValues = frames(loopDropped(zip(linear(numberInterp, 0, 360), rock(linear(numberInterp, 45, 90)))), baseWith(180));

  /** The turntable's rotation (degrees) and the camera's field of view in the mounted program. */
  function readValues(target: Page): Promise<{ degrees: number; fov: number; frame: number | null }> {
    return target.evaluate(() => {
      const hook = (window as HookWindow).__kinemaRunner as RunnerHook;
      const turntable = hook.scene.getObjectByName('turntable');
      return {
        degrees: ((turntable?.rotation.y ?? NaN) * 180) / Math.PI,
        fov: (hook.camera as THREE.PerspectiveCamera).fov,
        frame: hook.stage.player?.frame ?? null,
      };
    });
  }

  /** The colour at the canvas's top-left corner (the background there). */
  async function corner(target: Page): Promise<number[]> {
    const png = PNG.sync.read(await screenshotCanvas(target));
    return Array.from(png.data.subarray(4 * (5 * png.width + 5), 4 * (5 * png.width + 5) + 3));
  }

  it('has the frame values of Scene', async () => {
    expect(sceneValues.at(42)[0]).toBeCloseTo(84, 9);
    // Frame 126 is on the way back: the odd parameter 109/180 of the zoom.
    expect(sceneValues.at(126)).toEqual([expect.closeTo(252, 9), expect.closeTo(72.25, 9)]);
    for (const slug of ['scene', 'scene-interaction']) {
      for (const k of [0, 42, 126, 179]) {
        await gotoReady(page, `${base}runner.html?example=${slug}&frame=${k}`);
        await expectHook(page);
        const v = await readValues(page);
        const [degrees, fov] = sceneValues.at(k);
        expect([v.frame, v.degrees, v.fov], `${slug} frame ${k}`).toEqual([k, expect.closeTo(degrees, 4), expect.closeTo(fov, 4)]);
      }
    }
  });

  it('changes the background with a drag in X without disturbing the frames', async () => {
    errors.length = 0;
    await gotoReady(page, `${base}runner.html?example=scene-interaction&frame=7`);
    const before = await readValues(page);
    const colourBefore = await corner(page);
    const canvas = await page.$('canvas');
    const box = await canvas?.boundingBox();
    expect(box).toBeTruthy();
    if (!box) return;
    const y = box.y + box.height / 2;
    await page.mouse.move(box.x + box.width * 0.1, y);
    await page.mouse.down();
    await page.mouse.move(box.x + box.width * 0.9, y, { steps: 8 });
    await page.mouse.up();
    // The background follows the drag (re-rendered on the next display frame or at once).
    await page.waitForFunction(
      (c: number[]) => {
        const el = document.querySelector('canvas') as HTMLCanvasElement;
        const probe = document.createElement('canvas');
        probe.width = 1;
        probe.height = 1;
        const ctx = probe.getContext('2d') as CanvasRenderingContext2D;
        ctx.drawImage(el, 5, 5, 1, 1, 0, 0, 1, 1);
        const d = ctx.getImageData(0, 0, 1, 1).data;
        return Math.abs((d[0] ?? 0) - (c[0] ?? 0)) + Math.abs((d[1] ?? 0) - (c[1] ?? 0)) + Math.abs((d[2] ?? 0) - (c[2] ?? 0)) > 30;
      },
      { timeout: EVENT_TIMEOUT, polling: 50 },
      colourBefore,
    );
    const colourAfter = await corner(page);
    expect(colourAfter, 'background colour after the drag').not.toEqual(colourBefore);
    // The animation's state is untouched: same frame, same rotation and field of view.
    expect(await readValues(page)).toEqual(before);
    expect(errors).toEqual([]);
  });
});
