/**
 * Display-frame sources and page state: `rafLoop`, `rendererLoop`, `documentVisibility`,
 * `prefersReducedMotion`. Nothing here touches a DOM global at import time: globals are looked up
 * when a function is called, so the module is safe to import in Node and during SSR.
 * @module
 */
import type { FrameLoop, VisibilitySource } from './types.js';
import { show } from './errors.js';

/** The part of `window` that {@link rafLoop} uses. */
export interface AnimationFrameHost {
  requestAnimationFrame(callback: (timeMs: number) => void): number;
  cancelAnimationFrame(handle: number): void;
}

/** The part of `WebGLRenderer` that {@link rendererLoop} uses. */
export interface AnimationLoopHost {
  setAnimationLoop(callback: ((timeMs: number) => void) | null): void;
}

type FrameCallback = (timeMs: number) => void;

/**
 * The subscribers of one loop: an array replaced on (un)subscribe and iterated by index, so a
 * display frame allocates nothing. A callback removed during a dispatch is not called later in
 * that dispatch; one that throws does not keep the others from running (the first error is
 * rethrown after them, so the host still reports it).
 */
class Subscribers {
  list: readonly FrameCallback[] = [];
  private removed = false;
  add(cb: FrameCallback): void {
    if (!this.list.includes(cb)) this.list = [...this.list, cb];
  }
  remove(cb: FrameCallback | undefined): void {
    if (this.list.length === 0) return;
    this.list = cb === undefined ? [] : this.list.filter((f) => f !== cb);
    this.removed = true;
  }
  dispatch(timeMs: number): void {
    const cbs = this.list;
    this.removed = false;
    let failed = false;
    let error: unknown;
    for (let j = 0; j < cbs.length; j++) {
      const cb = cbs[j] as FrameCallback;
      if (this.removed && !this.list.includes(cb)) continue;
      try {
        cb(timeMs);
      } catch (e) {
        if (!failed) {
          failed = true;
          error = e;
        }
      }
    }
    if (failed) throw error;
  }
}

/**
 * A frame loop on `requestAnimationFrame` (of `win`, default the global one, looked up now).
 * Several callbacks share it (one animation-frame request per display frame for all of them), so
 * several `frameTime`s can run on one `rafLoop`. The next frame is requested before the callbacks
 * run, so a throwing callback does not stop the loop, and removing the last callback (`stop`, also
 * inside a callback) cancels the pending request: a stopped loop holds no animation-frame callback.
 * @example
 * const loop = rafLoop(); const log = (t: number) => console.log(t); loop.start(log); loop.stop(log);
 */
export function rafLoop(win?: AnimationFrameHost): FrameLoop {
  const host = (win ?? (globalThis as Partial<AnimationFrameHost>)) as Partial<AnimationFrameHost>;
  if (typeof host.requestAnimationFrame !== 'function' || typeof host.cancelAnimationFrame !== 'function') {
    throw new TypeError(`rafLoop: no requestAnimationFrame/cancelAnimationFrame on ${win === undefined ? 'the global object' : show(win)}`);
  }
  const w = host as AnimationFrameHost;
  let handle: number | null = null;
  const subs = new Subscribers();
  const frame = (timeMs: number): void => {
    handle = w.requestAnimationFrame(frame);
    subs.dispatch(timeMs);
  };
  return {
    start(cb) {
      if (typeof cb !== 'function') throw new TypeError(`rafLoop.start: callback must be a function, got ${show(cb)}`);
      subs.add(cb);
      if (handle === null) handle = w.requestAnimationFrame(frame);
    },
    stop(cb) {
      if (cb !== undefined && typeof cb !== 'function') throw new TypeError(`rafLoop.stop: callback must be a function or omitted, got ${show(cb)}`);
      subs.remove(cb);
      if (subs.list.length === 0 && handle !== null) {
        w.cancelAnimationFrame(handle);
        handle = null;
      }
    },
  };
}

/**
 * A frame loop on `renderer.setAnimationLoop` (three.js's own loop, which also drives WebXR).
 * Several callbacks share it, as with {@link rafLoop}; the renderer's loop is cleared
 * (`setAnimationLoop(null)`) when the last one stops.
 * @example
 * const renderer = stage.renderer;
 * const loop = rendererLoop(renderer); loop.start((t) => renderer.render(scene, camera));
 */
export function rendererLoop(renderer: AnimationLoopHost): FrameLoop {
  if (typeof renderer !== 'object' || renderer === null || typeof renderer.setAnimationLoop !== 'function') {
    throw new TypeError(`rendererLoop: renderer must have setAnimationLoop, got ${show(renderer)}`);
  }
  let running = false;
  const subs = new Subscribers();
  const dispatch = (timeMs: number): void => subs.dispatch(timeMs);
  return {
    start(cb) {
      if (typeof cb !== 'function') throw new TypeError(`rendererLoop.start: callback must be a function, got ${show(cb)}`);
      subs.add(cb);
      if (!running) {
        running = true;
        renderer.setAnimationLoop(dispatch);
      }
    },
    stop(cb) {
      if (cb !== undefined && typeof cb !== 'function') throw new TypeError(`rendererLoop.stop: callback must be a function or omitted, got ${show(cb)}`);
      subs.remove(cb);
      if (running && subs.list.length === 0) {
        running = false;
        renderer.setAnimationLoop(null);
      }
    },
  };
}

/** The part of `document` that {@link documentVisibility} uses. */
export interface VisibilityDocument {
  readonly visibilityState: string;
  addEventListener(type: 'visibilitychange', listener: () => void): void;
  removeEventListener(type: 'visibilitychange', listener: () => void): void;
}

/**
 * The page's visibility (`document.visibilityState`, `visibilitychange`), looked up when called.
 * Without a document (Node, SSR) the page is never hidden and `onChange` never fires.
 * @example
 * const v = documentVisibility(); const off = v.onChange(() => console.log(v.hidden)); off();
 */
export function documentVisibility(doc?: VisibilityDocument): VisibilitySource {
  const d = doc ?? (globalThis as { document?: VisibilityDocument }).document;
  if (!d || typeof d.addEventListener !== 'function') {
    return { hidden: false, onChange: () => () => {} };
  }
  return {
    get hidden() {
      return d.visibilityState === 'hidden';
    },
    onChange(fn) {
      if (typeof fn !== 'function') throw new TypeError(`documentVisibility.onChange: fn must be a function, got ${show(fn)}`);
      const listener = (): void => fn();
      d.addEventListener('visibilitychange', listener);
      return () => d.removeEventListener('visibilitychange', listener);
    },
  };
}

/** The part of `window` that {@link prefersReducedMotion} uses. */
export interface MediaQueryHost {
  matchMedia(query: string): { readonly matches: boolean };
}

/**
 * A reduced-motion query for `FrameTimeOptions.reducedMotion`: the returned function reads
 * `matchMedia('(prefers-reduced-motion: reduce)')` of `win` (default the global window) each time
 * it is called, and is `false` where there is no `matchMedia`.
 * @example
 * frameTime({ loop: rafLoop(), reducedMotion: prefersReducedMotion() });
 */
export function prefersReducedMotion(win?: MediaQueryHost): () => boolean {
  return () => {
    const w = (win ?? (globalThis as Partial<MediaQueryHost>)) as Partial<MediaQueryHost>;
    if (typeof w.matchMedia !== 'function') return false;
    return w.matchMedia('(prefers-reduced-motion: reduce)').matches === true;
  };
}
