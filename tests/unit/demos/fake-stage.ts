/**
 * A stage without WebGL for running gallery examples in node: it records what the example shows,
 * prints and plots, and its time returns a player whose `seek(k)` executes frame k, as the real
 * frame-loop player does (without a clock).
 */
import type { Action, Base, Frames, Stream } from '@kinema/core';
import type { FrameTime, Player, PlayerEvents, Stage } from '@kinema/webgl';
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
    this.dispatchEvent(e);
  }
}

/** A player over frames, driven by hand. */
export class FakePlayer implements Player {
  frame = 0;
  speed = 1;
  repeat = false;
  playing = false;
  running = true;
  readonly fps: number;
  readonly done: Promise<void>;
  private resolve!: () => void;
  private readonly listeners = new Set<(f: number) => void>();
  constructor(
    readonly frames: Frames<Action>,
    fps: number,
    private readonly onRender: () => void,
  ) {
    this.fps = fps;
    this.done = new Promise<void>((r) => (this.resolve = r));
    if (frames.length > 0) this.seek(0);
  }
  get length(): number {
    return this.frames.length;
  }
  get time(): number {
    return this.frame / this.fps;
  }
  play(): void {
    this.playing = true;
  }
  pause(): void {
    this.playing = false;
  }
  step(n = 1): void {
    this.playing = false;
    this.seek(Math.min(Math.max(this.frame + n, 0), this.length - 1));
  }
  seek(k: number): void {
    if (!Number.isInteger(k) || k < 0 || k >= this.length) throw new RangeError(`FakePlayer.seek: bad frame ${k}`);
    this.frame = k;
    this.render();
  }
  render(): void {
    this.frames.at(this.frame)();
    this.onRender();
    for (const fn of this.listeners) fn(this.frame);
  }
  on<E extends keyof PlayerEvents>(event: E, fn: PlayerEvents[E]): () => void {
    if (event !== 'frame') return () => {};
    const f = fn as (n: number) => void;
    this.listeners.add(f);
    return () => this.listeners.delete(f);
  }
  stop(): void {
    this.dispose();
  }
  dispose(): void {
    if (!this.running) return;
    this.running = false;
    this.listeners.clear();
    this.resolve();
  }
}

/** The stage: records scene, camera, printed lines, plots and renders. */
export interface FakeStage extends Stage {
  readonly fakeCanvas: FakeCanvas;
  readonly printed: string[];
  readonly plots: Map<string, { stream: Stream<unknown>; base: Base | undefined }>;
  readonly shown: { scene: Scene; camera: Camera } | null;
  readonly renders: number;
  readonly fakePlayer: FakePlayer | null;
}

/** Makes a fake stage of the given size and fps. */
export function fakeStage(width = 640, height = 400, fps = 30): FakeStage {
  const canvas = new FakeCanvas(width, height);
  const printed: string[] = [];
  const plots = new Map<string, { stream: Stream<unknown>; base: Base | undefined }>();
  let shown: { scene: Scene; camera: Camera } | null = null;
  let renders = 0;
  let player: FakePlayer | null = null;
  const onRender = () => {
    renders += 1;
  };
  const time: FrameTime = {
    start(actions) {
      player?.dispose();
      player = new FakePlayer(actions, fps, onRender);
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
    get fakePlayer() {
      return player;
    },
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
