/**
 * Test doubles and arbitraries for the webgl tests: a frame loop driven by hand on a fake clock,
 * a visibility source, a renderer stand-in, and fast-check arbitraries for three.js values.
 */
import fc from 'fast-check';
import { Color, Euler, Quaternion, Vector2, Vector3, Vector4 } from 'three';
import type { Action, Frames } from '@kinema/core';
import type { FrameLoop, VisibilitySource } from '@kinema/webgl';

/** A frame loop on a fake clock: `tick(ms)` advances the clock and calls the callback once. */
export class FakeLoop implements FrameLoop {
  now = 0;
  callback: ((timeMs: number) => void) | null = null;
  starts = 0;
  stops = 0;
  get running(): boolean {
    return this.callback !== null;
  }
  start(callback: (timeMs: number) => void): void {
    this.starts += 1;
    this.callback = callback;
  }
  stop(callback?: (timeMs: number) => void): void {
    if (callback !== undefined && callback !== this.callback) return; // another subscriber's
    if (this.callback) this.stops += 1;
    this.callback = null;
  }
  /** Advances the clock by `ms` and delivers one display frame (if the loop is running). */
  tick(ms: number): void {
    this.now += ms;
    this.callback?.(this.now);
  }
  /** Sets the clock to `timeMs` and delivers one display frame. */
  at(timeMs: number): void {
    this.now = timeMs;
    this.callback?.(this.now);
  }
  /** Advances the clock without a display frame (a hidden tab gets none). */
  skip(ms: number): void {
    this.now += ms;
  }
}

/**
 * A window on a fake clock that counts what is registered on it: animation-frame requests,
 * `matchMedia` change listeners, timers. `frame(ms)` advances the clock and runs the pending
 * animation-frame callbacks (those requested during it wait for the next frame).
 */
export class FakeWindow {
  now = 0;
  private nextId = 1;
  readonly frames = new Map<number, (timeMs: number) => void>();
  readonly mediaListeners = new Set<() => void>();
  readonly timers = new Set<number>();
  reduce = false;
  requestAnimationFrame(cb: (timeMs: number) => void): number {
    const id = this.nextId++;
    this.frames.set(id, cb);
    return id;
  }
  cancelAnimationFrame(id: number): void {
    this.frames.delete(id);
  }
  matchMedia(query: string): { readonly matches: boolean; addEventListener(type: 'change', fn: () => void): void; removeEventListener(type: 'change', fn: () => void): void } {
    const win = this;
    return {
      get matches() {
        return query === '(prefers-reduced-motion: reduce)' && win.reduce;
      },
      addEventListener: (_type, fn) => void win.mediaListeners.add(fn),
      removeEventListener: (_type, fn) => void win.mediaListeners.delete(fn),
    };
  }
  setTimeout(_fn: () => void, _ms: number): number {
    const id = this.nextId++;
    this.timers.add(id);
    return id;
  }
  clearTimeout(id: number): void {
    this.timers.delete(id);
  }
  /** Advances the clock by `ms` and runs one display frame. */
  frame(ms: number): void {
    this.now += ms;
    const due = [...this.frames];
    this.frames.clear();
    for (const [, cb] of due) cb(this.now);
  }
  /** Everything still registered: animation-frame callbacks, media listeners, timers. */
  get registrations(): number {
    return this.frames.size + this.mediaListeners.size + this.timers.size;
  }
}

/** A visibility source driven by hand; counts its subscribers. */
export class FakeVisibility implements VisibilitySource {
  hidden = false;
  readonly listeners = new Set<() => void>();
  onChange(fn: () => void): () => void {
    this.listeners.add(fn);
    return () => {
      this.listeners.delete(fn);
    };
  }
  set(hidden: boolean): void {
    this.hidden = hidden;
    for (const fn of [...this.listeners]) fn();
  }
}

/** `n` frames whose actions log their index (a random-access action list). */
export function loggingFrames(n: number, log: number[]): Frames<Action> {
  return { length: n, at: (i) => () => void log.push(i) };
}

/** Finite doubles without -0 (so exact comparisons need no sign-of-zero care). */
export const num = fc.double({ min: -1e6, max: 1e6, noNaN: true, noDefaultInfinity: true }).map((x) => (x === 0 ? 0 : x));
/** Parameters inside [0, 1] and a little outside (extrapolation). */
export const param = fc.oneof(fc.double({ min: 0, max: 1, noNaN: true }), fc.double({ min: -1, max: 2, noNaN: true }));
/** Parameters inside [0, 1]. */
export const unitParam = fc.double({ min: 0, max: 1, noNaN: true });

export const vector2 = fc.tuple(num, num).map(([x, y]) => new Vector2(x, y));
export const vector3 = fc.tuple(num, num, num).map(([x, y, z]) => new Vector3(x, y, z));
export const vector4 = fc.tuple(num, num, num, num).map(([x, y, z, w]) => new Vector4(x, y, z, w));

const comp = fc.double({ min: -1, max: 1, noNaN: true });
/** Unit quaternions (normalised from a box, away from zero). */
export const unitQuaternion = fc
  .tuple(comp, comp, comp, comp)
  .filter(([x, y, z, w]) => Math.hypot(x, y, z, w) > 0.1)
  .map(([x, y, z, w]) => new Quaternion(x, y, z, w).normalize());

/** Colours with working-space components in 0..1. */
export const color = fc
  .tuple(fc.double({ min: 0, max: 1, noNaN: true }), fc.double({ min: 0, max: 1, noNaN: true }), fc.double({ min: 0, max: 1, noNaN: true }))
  .map(([r, g, b]) => {
    const c = new Color();
    c.r = r;
    c.g = g;
    c.b = b;
    return c;
  });

const angle = fc.double({ min: -Math.PI, max: Math.PI, noNaN: true });
/** Euler angles in three.js's ranges, random order. */
export const euler = fc
  .tuple(angle, fc.double({ min: -Math.PI / 2 + 0.01, max: Math.PI / 2 - 0.01, noNaN: true }), angle, fc.constantFrom('XYZ', 'YXZ', 'ZXY', 'ZYX', 'YZX', 'XZY') as fc.Arbitrary<Euler['order']>)
  .map(([x, y, z, order]) => new Euler(x, y, z, order));

/** Whether two quaternions are the same rotation (q or -q), to `tol`. */
export function sameRotation(p: Quaternion, q: Quaternion, tol = 1e-9): boolean {
  return Math.abs(Math.abs(p.dot(q)) - 1) <= tol;
}

/** Components of a three.js value, for comparisons. */
export function parts(v: Vector2 | Vector3 | Vector4 | Quaternion | Color | Euler): number[] {
  if (v instanceof Color) return [v.r, v.g, v.b];
  if (v instanceof Euler) return [v.x, v.y, v.z];
  if (v instanceof Quaternion) return [v.x, v.y, v.z, v.w];
  return v.toArray() as number[];
}
