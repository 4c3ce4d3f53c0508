/**
 * The scene fixture of the executed documentation: what a snippet that draws may use without
 * making it, as a page would have it. Node has no WebGL context, so the stage is the real
 * `createStage` over a renderer stand-in (it records renders) and a frame loop driven by hand;
 * everything else is real three.js.
 *
 * Names a snippet may use free: `canvas` (640 × 400), `stage` (a `Stage` on it), `scene`,
 * `camera` (a `PerspectiveCamera` looking at the origin), `mesh` (a box in the scene), `material`
 * (its `MeshStandardMaterial`), `plot` (the playground's global: `stage.plot`) and `console`
 * (collected, not printed). `createStage` (also `@kinema/webgl`'s, for snippets that import it)
 * injects the stand-in renderer and loop unless the snippet passes its own. While a snippet runs,
 * the global object has `requestAnimationFrame` / `cancelAnimationFrame` of a page whose frames
 * never come (`installPage`), so `rafLoop()` works as on a page.
 */
import * as THREE from 'three';
import * as webgl from '@kinema/webgl';
import type { Base, Stream } from '@kinema/core';

/** A renderer stand-in: records what a stage asks of it. */
export class StandInRenderer {
  readonly calls: string[] = [];
  renders = 0;
  readonly domElement = { width: 640, height: 400 };
  setPixelRatio(r: number): void {
    this.calls.push(`setPixelRatio(${r})`);
  }
  setSize(w: number, h: number): void {
    this.calls.push(`setSize(${w}, ${h})`);
  }
  render(): void {
    this.renders += 1;
  }
  setAnimationLoop(): void {}
  dispose(): void {}
}

/** A frame loop driven by hand: `tick(ms)` delivers one display frame. */
export class HandLoop implements webgl.FrameLoop {
  now = 0;
  private readonly callbacks = new Set<(timeMs: number) => void>();
  start(callback: (timeMs: number) => void): void {
    this.callbacks.add(callback);
  }
  stop(callback?: (timeMs: number) => void): void {
    if (callback) this.callbacks.delete(callback);
    else this.callbacks.clear();
  }
  tick(ms: number): void {
    this.now += ms;
    for (const cb of [...this.callbacks]) cb(this.now);
  }
}

/** A fresh fixture (one per snippet, so snippets cannot see each other's state). */
export function sceneFixture(): { scope: Record<string, unknown>; webglModule: Record<string, unknown>; stage: webgl.Stage; loop: HandLoop; printed: string[] } {
  const printed: string[] = [];
  const loop = new HandLoop();
  const createStage = (canvas: HTMLCanvasElement, options: webgl.StageOptions = {}): webgl.Stage =>
    webgl.createStage(canvas, {
      renderer: new StandInRenderer() as unknown as THREE.WebGLRenderer,
      loop,
      print: (line: string) => void printed.push(line),
      ...options,
    });
  const canvas = { clientWidth: 640, clientHeight: 400, width: 640, height: 400 } as unknown as HTMLCanvasElement;
  const stage = createStage(canvas);
  const scene = new THREE.Scene();
  const camera = new THREE.PerspectiveCamera(45, 640 / 400, 0.1, 100);
  camera.position.set(0, 0, 5);
  const material = new THREE.MeshStandardMaterial({ color: 0x3366ff });
  const mesh = new THREE.Mesh(new THREE.BoxGeometry(), material);
  scene.add(mesh);
  stage.show(scene, camera);
  const log = (...args: unknown[]): void => void printed.push(args.map(String).join(' '));
  const console = { log, info: log, warn: log, error: log, debug: log };
  const plot = (name: string, stream: Stream<number>, base?: Base): void => stage.plot(name, stream, base);
  return {
    scope: { canvas, stage, scene, camera, mesh, material, plot, console, createStage },
    webglModule: { ...webgl, createStage },
    stage,
    loop,
    printed,
  };
}

/**
 * Gives the global object a page's `requestAnimationFrame` and `cancelAnimationFrame` (frames
 * are recorded, never delivered); returns a function that restores the global object and the
 * number of requests still pending.
 */
export function installPage(): () => number {
  const g = globalThis as unknown as Record<string, unknown>;
  const saved = { raf: g['requestAnimationFrame'], caf: g['cancelAnimationFrame'] };
  const pending = new Map<number, unknown>();
  let next = 1;
  g['requestAnimationFrame'] = (cb: unknown) => {
    pending.set(next, cb);
    return next++;
  };
  g['cancelAnimationFrame'] = (id: number) => void pending.delete(id);
  return () => {
    if (saved.raf === undefined) delete g['requestAnimationFrame'];
    else g['requestAnimationFrame'] = saved.raf;
    if (saved.caf === undefined) delete g['cancelAnimationFrame'];
    else g['cancelAnimationFrame'] = saved.caf;
    return pending.size;
  };
}
