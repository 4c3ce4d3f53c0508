/**
 * A stage without WebGL for running gallery examples in node: it records what the example shows,
 * prints and plots; its time is @kinema/webgl's real frame-loop time on a loop driven by hand,
 * paused, so `player.seek(k)` executes frame k.
 */
import type { Base, Stream } from '@kinema/core';
import { frameTime, type FrameLoop, type Player, type Stage } from '@kinema/webgl';
import type { Camera, Scene, WebGLRenderer } from 'three';

/** A canvas stand-in: an EventTarget with a size. */
export class FakeCanvas extends EventTarget {
  constructor(
    readonly width: number,
    readonly height: number,
  ) {
    super();
  }
  get clientWidth(): number {
    return this.width;
  }
  get clientHeight(): number {
    return this.height;
  }
  listeners = 0;
  readonly style = { touchAction: '' };
  readonly captured = new Set<number>();
  setPointerCapture(id: number): void {
    this.captured.add(id);
  }
  override addEventListener(...args: Parameters<EventTarget['addEventListener']>): void {
    this.listeners += 1;
    super.addEventListener(...args);
  }
  override removeEventListener(...args: Parameters<EventTarget['removeEventListener']>): void {
    this.listeners -= 1;
    super.removeEventListener(...args);
  }
  getBoundingClientRect(): { left: number; top: number; width: number; height: number } {
    return { left: 0, top: 0, width: this.width, height: this.height };
  }
  /** Dispatches a pointer-like event at canvas x. */
  pointer(type: string, clientX: number): void {
    const e = new Event(type);
    Object.defineProperty(e, 'clientX', { value: clientX });
    Object.defineProperty(e, 'clientY', { value: 0 });
    Object.defineProperty(e, 'pointerId', { value: 1 });
    this.dispatchEvent(e);
  }
}

/** A frame loop that ticks only when a test calls `tick(ms)`. */
export class ManualLoop implements FrameLoop {
  private callback: ((timeMs: number) => void) | null = null;
  start(callback: (timeMs: number) => void): void {
    this.callback = callback;
  }
  stop(): void {
    this.callback = null;
  }
  /** Delivers one display frame at `timeMs`. */
  tick(timeMs: number): void {
    this.callback?.(timeMs);
  }
}

/** The stage: records scene, camera, printed lines, plots and renders. */
export interface FakeStage extends Stage {
  readonly fakeCanvas: FakeCanvas;
  readonly printed: string[];
  readonly plots: Map<string, { stream: Stream<unknown>; base: Base | undefined }>;
  readonly shown: { scene: Scene; camera: Camera } | null;
  readonly renders: number;
  readonly loop: ManualLoop;
}

/** Makes a fake stage of the given size and fps. */
export function fakeStage(width = 640, height = 400, fps = 30): FakeStage {
  const canvas = new FakeCanvas(width, height);
  const printed: string[] = [];
  const plots = new Map<string, { stream: Stream<unknown>; base: Base | undefined }>();
  let shown: { scene: Scene; camera: Camera } | null = null;
  let renders = 0;
  const loop = new ManualLoop();
  const base = frameTime({ loop, fps, autoplay: false, onRender: () => (renders += 1) });
  let player: Player | null = null;
  const time: typeof base = {
    start(actions) {
      player = base.start(actions);
      return player;
    },
  };
  return {
    canvas: canvas as unknown as HTMLCanvasElement,
    fakeCanvas: canvas,
    renderer: null as unknown as WebGLRenderer,
    width,
    height,
    time,
    get player() {
      return player;
    },
    loop,
    printed,
    plots,
    get shown() {
      return shown;
    },
    get renders() {
      return renders;
    },
    show(scene, camera) {
      shown = { scene, camera };
    },
    render() {
      renders += 1;
    },
    print(line) {
      printed.push(line);
    },
    plot(name, stream, base) {
      plots.set(name, { stream: stream as Stream<unknown>, base });
    },
    dispose() {
      player?.dispose();
    },
  };
}
