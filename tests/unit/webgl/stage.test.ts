/**
 * createStage with an injected renderer-like object (Node has no WebGL), and the frame loops and
 * page-state helpers with fake windows and documents.
 */
import { describe, expect, test } from 'vitest';
import { baseWith, linear, map, numberInterp, run, withTime } from '@kinema/core';
import { PerspectiveCamera, Scene, type Camera, type WebGLRenderer } from 'three';
import { createStage, documentVisibility, frameTime, rafLoop, rendererLoop, type StageOptions } from '@kinema/webgl';
import { FakeLoop } from './helpers.js';

/** Records what a stage asks of its renderer. */
class FakeRenderer {
  calls: string[] = [];
  renders: { scene: Scene; camera: Camera }[] = [];
  loop: ((timeMs: number) => void) | null = null;
  disposed = 0;
  setPixelRatio(r: number): void {
    this.calls.push(`setPixelRatio(${r})`);
  }
  setSize(w: number, h: number, updateStyle?: boolean): void {
    this.calls.push(`setSize(${w}, ${h}, ${String(updateStyle)})`);
  }
  render(scene: Scene, camera: Camera): void {
    this.renders.push({ scene, camera });
  }
  setAnimationLoop(cb: ((timeMs: number) => void) | null): void {
    this.calls.push(cb ? 'setAnimationLoop(fn)' : 'setAnimationLoop(null)');
    this.loop = cb;
  }
  dispose(): void {
    this.disposed += 1;
  }
}

function makeStage(options: Omit<StageOptions, 'renderer'> = {}, size = { clientWidth: 320, clientHeight: 200 }) {
  const renderer = new FakeRenderer();
  const canvas = size as unknown as HTMLCanvasElement;
  const printed: string[] = [];
  const stage = createStage(canvas, { renderer: renderer as unknown as WebGLRenderer, print: (l) => void printed.push(l), ...options });
  return { stage, renderer, canvas, printed };
}

describe('createStage', () => {
  test('configures the renderer: pixel ratio 1, drawing-buffer size from the canvas, CSS untouched', () => {
    const { stage, renderer, canvas } = makeStage();
    expect(renderer.calls).toEqual(['setPixelRatio(1)', 'setSize(320, 200, false)']);
    expect(stage.width).toBe(320);
    expect(stage.height).toBe(200);
    expect(stage.canvas).toBe(canvas);
    expect(stage.renderer).toBe(renderer);
    expect(stage.player).toBeNull();
  });
  test('explicit size and pixel ratio; 640 × 400 when the canvas has no layout size', () => {
    expect(makeStage({ width: 100, height: 50, pixelRatio: 2 }).renderer.calls).toEqual(['setPixelRatio(2)', 'setSize(100, 50, false)']);
    const s = makeStage({}, { clientWidth: 0, clientHeight: 0 }).stage;
    expect([s.width, s.height]).toEqual([640, 400]);
    expect(() => makeStage({ width: 0 })).toThrow(/createStage: width must be > 0, got 0/);
    expect(() => createStage(null as unknown as HTMLCanvasElement)).toThrow(/createStage: canvas must be a canvas element/);
  });
  test("runs on the renderer's animation loop and renders the shown scene after each frame's action", () => {
    const { stage, renderer } = makeStage({ time: { fps: 10 } });
    const scene = new Scene();
    const camera = new PerspectiveCamera();
    stage.show(scene, camera);
    const values: number[] = [];
    const renderedAt: number[] = [];
    const player = run(
      withTime(
        map(linear(numberInterp, 0, 10), (v) => () => {
          values.push(v);
          scene.userData.v = v;
        }),
        stage.time,
      ),
      baseWith(10),
    );
    expect(stage.player).toBe(player);
    expect(renderer.calls.at(-1)).toBe('setAnimationLoop(fn)');
    expect(values).toEqual([0]);
    expect(renderer.renders.length).toBe(1);
    expect(renderer.renders[0]).toEqual({ scene, camera });
    player.on('frame', () => void renderedAt.push(scene.userData.v as number));
    renderer.loop!(1000);
    renderer.loop!(1100);
    renderer.loop!(1300);
    expect(values).toEqual([0, 1, 3]);
    expect(renderer.renders.length).toBe(3);
    expect(renderedAt).toEqual([1, 3]);
    player.seek(7);
    expect(values.at(-1)).toBe(7);
    expect(renderer.renders.length).toBe(4);
  });
  test('render() draws the shown scene, and nothing before show()', () => {
    const { stage, renderer } = makeStage();
    stage.render();
    expect(renderer.renders.length).toBe(0);
    stage.show(new Scene(), new PerspectiveCamera());
    stage.render();
    expect(renderer.renders.length).toBe(1);
  });
  test('a new run disposes the previous player; stage.player is the latest', () => {
    const { stage } = makeStage({ time: { autoplay: false } });
    const a = run(withTime(map(linear(numberInterp, 0, 1), () => () => {}), stage.time), baseWith(4));
    const b = run(withTime(map(linear(numberInterp, 0, 1), () => () => {}), stage.time), baseWith(4));
    expect(a.running).toBe(false);
    expect(b.running).toBe(true);
    expect(stage.player).toBe(b);
  });
  test('an injected loop replaces the animation loop', () => {
    const loop = new FakeLoop();
    const { stage, renderer } = makeStage({ loop, time: { fps: 10 } });
    const log: number[] = [];
    run(withTime(map(linear(numberInterp, 0, 4), (v) => () => void log.push(v)), stage.time), baseWith(4));
    expect(renderer.loop).toBeNull();
    loop.at(0);
    loop.at(200);
    expect(log).toEqual([0, 2]);
  });
  test('print and plot go to the host; plot passes an undefined base through', () => {
    const plots: unknown[][] = [];
    const { stage, printed } = makeStage({ plot: (name, stream, base) => void plots.push([name, stream, base]) });
    stage.print('0');
    stage.print('1');
    expect(printed).toEqual(['0', '1']);
    const s = linear(numberInterp, 0, 1);
    stage.plot('x', s);
    stage.plot('y', s, baseWith(2));
    expect(plots).toEqual([
      ['x', s, undefined],
      ['y', s, [0, 0.5, 1]],
    ]);
    expect(() => stage.plot('z', {} as never)).toThrow(/Stage\.plot: stream must be a stream/);
    expect(() => makeStage().stage.plot('nothing registered', s)).not.toThrow();
  });
  test('dispose releases the player, the loop and the renderer, once', () => {
    const { stage, renderer } = makeStage();
    const player = run(withTime(map(linear(numberInterp, 0, 1), () => () => {}), stage.time), baseWith(4));
    stage.dispose();
    expect(player.running).toBe(false);
    expect(renderer.loop).toBeNull();
    expect(renderer.disposed).toBe(1);
    expect(stage.player).toBeNull();
    stage.dispose();
    expect(renderer.disposed).toBe(1);
    expect(() => run(withTime(map(linear(numberInterp, 0, 1), () => () => {}), stage.time), baseWith(4))).toThrow(/Stage\.time: the stage is disposed/);
  });
});

describe('frame loops', () => {
  test('rafLoop requests one frame at a time, passes the timestamp, and cancels on stop', () => {
    let next = 1;
    const pending = new Map<number, (t: number) => void>();
    const win = {
      requestAnimationFrame: (cb: (t: number) => void) => {
        pending.set(next, cb);
        return next++;
      },
      cancelAnimationFrame: (id: number) => void pending.delete(id),
    };
    const loop = rafLoop(win);
    const times: number[] = [];
    const cb = (t: number) => void times.push(t);
    loop.start(cb);
    loop.start(cb); // already subscribed and running: no second request, no second call
    expect(pending.size).toBe(1);
    const fire = (t: number) => {
      const [id, cb] = [...pending][0]!;
      pending.delete(id);
      cb(t);
    };
    fire(16);
    fire(33);
    expect(times).toEqual([16, 33]);
    expect(pending.size).toBe(1);
    loop.stop();
    expect(pending.size).toBe(0);
    loop.stop();
    // stop() inside the callback leaves nothing pending.
    loop.start(() => loop.stop());
    fire(50);
    expect(pending.size).toBe(0);
  });
  test('rafLoop needs requestAnimationFrame (none in Node)', () => {
    expect(() => rafLoop()).toThrow(/rafLoop: no requestAnimationFrame\/cancelAnimationFrame on the global object/);
  });
  test('rendererLoop uses setAnimationLoop and clears it on stop', () => {
    const r = new FakeRenderer();
    const loop = rendererLoop(r);
    const times: number[] = [];
    loop.start((t) => void times.push(t));
    r.loop!(5);
    loop.stop();
    loop.stop();
    expect(times).toEqual([5]);
    expect(r.calls).toEqual(['setAnimationLoop(fn)', 'setAnimationLoop(null)']);
    expect(() => rendererLoop({} as never)).toThrow(/rendererLoop: renderer must have setAnimationLoop/);
  });
  test('a frameTime on a rafLoop leaves no pending frame after dispose', () => {
    const pending = new Set<number>();
    let next = 1;
    const loop = rafLoop({
      requestAnimationFrame: () => {
        pending.add(next);
        return next++;
      },
      cancelAnimationFrame: (id) => void pending.delete(id),
    });
    const player = frameTime({ loop }).start({ length: 3, at: () => () => {} });
    expect(pending.size).toBe(1);
    player.dispose();
    expect(pending.size).toBe(0);
  });
});

describe('documentVisibility', () => {
  test('reads visibilityState and subscribes to visibilitychange', () => {
    const doc = Object.assign(new EventTarget(), { visibilityState: 'visible' });
    const v = documentVisibility(doc);
    let changes = 0;
    const off = v.onChange(() => void (changes += 1));
    expect(v.hidden).toBe(false);
    doc.visibilityState = 'hidden';
    doc.dispatchEvent(new Event('visibilitychange'));
    expect(v.hidden).toBe(true);
    expect(changes).toBe(1);
    off();
    doc.dispatchEvent(new Event('visibilitychange'));
    expect(changes).toBe(1);
  });
  test('without a document (Node, SSR) the page is never hidden', () => {
    expect('document' in globalThis).toBe(false);
    const v = documentVisibility();
    expect(v.hidden).toBe(false);
    expect(v.onChange(() => {})).toBeTypeOf('function');
  });
});
