/**
 * `createStage`: one canvas, one `WebGLRenderer`, one frame loop and one frame-loop time.
 * @module
 */
import type { Base, Stream } from '@kinema/core';
import { WebGLRenderer, type Camera, type Scene } from 'three';
import type { FrameTime, Player, Stage, StageOptions } from './types.js';
import { checkNumber, show } from './errors.js';
import { frameTime } from './frame-time.js';
import { rendererLoop } from './loops.js';

function positive(fn: string, name: string, v: number | undefined, fallback: number): number {
  if (v === undefined) return fallback;
  checkNumber(fn, name, v, { value: 0, strict: true });
  return v;
}

/**
 * Makes a stage on `canvas`: a `WebGLRenderer({ canvas, antialias, preserveDrawingBuffer })` with
 * pixel ratio `pixelRatio ?? 1` and size `width × height` (CSS size untouched), its own loop
 * (default `renderer.setAnimationLoop`) and its own frame-loop time whose frames render the shown
 * scene. A new run on `stage.time` disposes the previous player. Pass `options.renderer` to draw
 * with an existing renderer (the stage then owns it and disposes it).
 *
 * Reduced motion: the stage's time honours `prefers-reduced-motion` as `frameTime` does (each run
 * under `reduce` plays its reduced form, by default its end state: `{ kind: 'jump' }`). A stage
 * overrides it with `options.time.reducedMotion` (`false` opts out, or a query) and
 * `options.time.reducedMotionPolicy`; a single stream with core's `onReducedMotion`.
 * @example
 * const stage = createStage(canvas);
 * stage.show(scene, camera);
 * const spin = map(linear(numberInterp, 0, 2 * Math.PI), (a) => () => { mesh.rotation.y = a; });
 * const player = run(withTime(spin, stage.time), baseWith(30));
 * stage.player === player; // true
 */
export function createStage(canvas: HTMLCanvasElement, options: StageOptions = {}): Stage {
  const fn = 'createStage';
  if (typeof canvas !== 'object' || canvas === null) throw new TypeError(`${fn}: canvas must be a canvas element, got ${show(canvas)}`);
  if (typeof options !== 'object' || options === null) throw new TypeError(`${fn}: options must be an object, got ${show(options)}`);
  const width = positive(fn, 'width', options.width, canvas.clientWidth || 640);
  const height = positive(fn, 'height', options.height, canvas.clientHeight || 400);
  const pixelRatio = positive(fn, 'pixelRatio', options.pixelRatio, 1);
  const print = options.print ?? ((line: string) => console.log(line));
  if (typeof print !== 'function') throw new TypeError(`${fn}: print must be a function, got ${show(print)}`);
  const plotHost = options.plot;
  if (plotHost !== undefined && typeof plotHost !== 'function') throw new TypeError(`${fn}: plot must be a function, got ${show(plotHost)}`);

  const renderer =
    options.renderer ??
    new WebGLRenderer({ canvas, antialias: options.antialias ?? true, preserveDrawingBuffer: options.preserveDrawingBuffer ?? true });
  renderer.setPixelRatio(pixelRatio);
  renderer.setSize(width, height, false);
  const loop = options.loop ?? rendererLoop(renderer);

  let shown: { scene: Scene; camera: Camera } | null = null;
  let player: Player | null = null;
  let disposed = false;

  const render = (): void => {
    if (!disposed && shown) renderer.render(shown.scene, shown.camera);
  };
  const inner = frameTime({ ...options.time, loop, onRender: render });
  const time: FrameTime = {
    start(actions) {
      if (disposed) throw new Error(`Stage.time: the stage is disposed, so it cannot run frames`);
      player?.dispose();
      const p = inner.start(actions);
      player = p;
      return p;
    },
  };

  return {
    canvas,
    renderer,
    width,
    height,
    time,
    get player() {
      return player;
    },
    show(scene: Scene, camera: Camera) {
      if (typeof scene !== 'object' || scene === null) throw new TypeError(`Stage.show: scene must be a THREE.Scene, got ${show(scene)}`);
      if (typeof camera !== 'object' || camera === null) throw new TypeError(`Stage.show: camera must be a THREE.Camera, got ${show(camera)}`);
      shown = { scene, camera };
    },
    render,
    print(line: string) {
      print(String(line));
    },
    plot<A>(name: string, stream: Stream<A>, base?: Base) {
      if (typeof name !== 'string') throw new TypeError(`Stage.plot: name must be a string, got ${show(name)}`);
      if (typeof stream !== 'object' || stream === null || typeof stream.frames !== 'function') {
        throw new TypeError(`Stage.plot: stream must be a stream, got ${show(stream)}`);
      }
      // The host resolves an undefined base to the base of its latest run (a Time sees only frames).
      plotHost?.(name, stream as Stream<unknown>, base);
    },
    dispose() {
      if (disposed) return;
      disposed = true;
      player?.dispose();
      player = null;
      // The stage's own loop is stopped outright; an injected one may drive other times, and the
      // player has already removed its callback from it.
      if (options.loop === undefined) loop.stop();
      shown = null;
      renderer.dispose();
    },
  };
}
