/**
 * `npm run soak`: long runs. Drives 10^6 frames of a looping scene through each path and
 * measures the heap after forced full collections at regular intervals; the slope of those samples
 * (bytes per 10^5 frames, the median of successive slopes: {@link trend}) must be flat.
 *
 * Paths:
 * - `generic`: `frames(scene, base).at(i)` of a looping composed scene (`loopDropped`, `rock`,
 *   `seq`, `zip`, `map`, `ease`), the core's reference path, one fresh value per frame;
 * - `sampleInto`: each frame writes a 64-point Bézier curve (a translated typed base) into a
 *   Float32Array, the allocation-free kernel path;
 * - `timeline`: each frame seeks a `createTimeline` of 100 bindings (scalar runs and tuple
 *   kernels, staggered) to the looping time;
 * - `player`: the webgl `Player` of a `frameTime` on a fake loop and clock, `repeat: true`, frame
 *   actions from `bindPosition`/`bindUniform`, with a seek, a pause/play and a speed change every
 *   997 display frames and a fresh run (disposing the previous player) every 10^5;
 * - `structs`: each frame samples a `{ pos, scale, q }` struct kernel (flat fields and a slerp
 *   field) into a buffer and seeks a timeline of 50 struct bindings (`bezier` over a flat struct);
 * - `oneValue`: each frame applies `rock(seq(ease(…), bezier(…)))` and `ease(zip(…, reverse(…)))`
 *   to a fresh one-value base and reads the frame (the generic path, lazily applied);
 * - `scene`: each frame samples W13's `rock(ease(bezier))` through the combinator kernels;
 * - `leak` (control, not a Kinema path): the generic path that also keeps one empty object per
 *   frame. Its slope shows what the bound detects; it must exceed the bound.
 *
 * Usage: `npm run soak` (10^6 frames per path, a table), or, compiled or through tsx,
 * `node --expose-gc soak.js [--frames N] [--samples S] [--paths generic,player] [--json]`.
 * Needs `--expose-gc`.
 * `tests/unit/soak.test.ts` runs a shortened variant and asserts {@link SLOPE_BOUND}.
 */
import { PerspectiveCamera, Object3D } from 'three';
import {
  baseWith,
  bezier,
  createTimeline,
  ease,
  easings,
  frames,
  linear,
  loopDropped,
  map,
  numberInterp,
  quatSlerp,
  reverse,
  rock,
  run,
  sampleInto,
  seq,
  structInterp,
  typedBase,
  vec3Interp,
  withTime,
  zip,
  type Action,
  type Stream,
  type Vec3,
} from '@kinema/core';
import { bindPosition, bindUniform, frameTime, type FrameLoop, type Player } from '@kinema/webgl';

/**
 * The flatness bound, in bytes of retained heap per 10^5 frames (1 byte per frame). A leak of one
 * small object per frame retains at least 16 bytes per frame (an empty object plus the slot that
 * keeps it), 1.6 MB per 10^5 frames: 16 times the bound.
 */
export const SLOPE_BOUND = 100_000;

/** The result of one path. */
export interface SoakResult {
  readonly path: string;
  readonly frames: number;
  /**
   * Retained-heap slope: bytes per 10^5 frames, the median of the successive slopes over the
   * samples after the first ({@link trend}: a one-off step is not a trend).
   */
  readonly slope: number;
  /** The least-squares slope over the same samples, bytes per 10^5 frames (reported beside it). */
  readonly leastSquares: number;
  /** `[frame, heapUsed]` after forced GCs. */
  readonly samples: readonly (readonly [number, number])[];
  /** A value computed from the frames, so no path is optimised away. */
  readonly checksum: number;
  readonly seconds: number;
}

interface Path {
  readonly name: string;
  /** Runs frames `from` to `to - 1`; returns a checksum contribution. */
  step(from: number, to: number): number;
}

/** The looping scene: a vec3 rocking path zipped with an eased scalar, looped seamlessly. */
function scene(): Stream<number> {
  const path = rock(seq(linear(vec3Interp, [0, 0, 0], [1, 2, 3]), bezier(vec3Interp, [1, 2, 3], [4, -1, 0], [2, 2, 2], [0, 0, 0])));
  const glow = ease(linear(numberInterp, 0, 1), easings.cubicInOut);
  return loopDropped(map(zip(path, rock(glow)), ([p, g]) => p[0] + p[1] * 0.5 + p[2] * 0.25 + g));
}

function genericPath(): Path {
  const f = frames(scene(), baseWith(240));
  return {
    name: 'generic',
    step(from, to) {
      let s = 0;
      for (let i = from; i < to; i++) s += f.at(i);
      return s;
    },
  };
}

function leakPath(): Path {
  const f = frames(scene(), baseWith(240));
  const kept: object[] = [];
  return {
    name: 'leak',
    step(from, to) {
      let s = 0;
      for (let i = from; i < to; i++) {
        s += f.at(i);
        kept.push({});
      }
      return s + kept.length * 0;
    },
  };
}

function sampleIntoPath(): Path {
  const curve = bezier(vec3Interp, [0, 0, 0], [1, 3, 0], [2, -1, 1], [3, 0, 0]);
  const values = new Float64Array(64);
  const out = new Float32Array(64 * 3);
  return {
    name: 'sampleInto',
    step(from, to) {
      let s = 0;
      for (let i = from; i < to; i++) {
        // A looping window sliding along the curve: a new base each frame, no allocation.
        const shift = (i % 600) / 600;
        for (let k = 0; k < 64; k++) values[k] = shift + (k / 63) * (1 - shift);
        sampleInto(curve, values, out);
        s += out[3 * 63] as number;
      }
      return s;
    },
  };
}

function timelinePath(): Path {
  const tl = createTimeline();
  const targets: { v: number }[] = [];
  const movers: { x: number; y: number; z: number }[] = [];
  for (let i = 0; i < 75; i++) {
    const t = { v: 0 };
    targets.push(t);
    tl.add(linear(numberInterp, i, i + 10), t, 'v', { start: i * 0.01, duration: 1.5 });
  }
  for (let i = 0; i < 25; i++) {
    const m = { x: 0, y: 0, z: 0 };
    movers.push(m);
    tl.add(bezier(vec3Interp, [0, 0, 0], [i, 1, 0], [0, i, 1], [1, 1, 1]), m, ['x', 'y', 'z'], { start: i * 0.02, duration: 2, ease: easings.quadInOut });
  }
  return {
    name: 'timeline',
    step(from, to) {
      let s = 0;
      for (let i = from; i < to; i++) {
        tl.seek(((i % 180) / 180) * 3);
        s += (targets[7] as { v: number }).v + (movers[3] as { x: number }).x;
      }
      return s;
    },
  };
}

/** Structs: a `{ pos, scale, q }` kernel (flat fields and a slerp field) sampled into a buffer, and struct bindings on a timeline. */
function structsPath(): Path {
  const I = structInterp({ pos: vec3Interp, scale: numberInterp, q: quatSlerp });
  const x = linear(I, { pos: [0, 0, 0], scale: 1, q: [1, 0, 0, 0] }, { pos: [1, 2, 3], scale: 2, q: [0, 0, 1, 0] });
  const F = structInterp({ pos: vec3Interp, scale: numberInterp });
  const tl = createTimeline();
  const targets = Array.from({ length: 50 }, () => ({ x: 0, y: 0, z: 0, s: 0 }));
  targets.forEach((t, i) => tl.add(bezier(F, { pos: [0, 0, 0], scale: 0 }, { pos: [i, 1, 0], scale: 1 }, { pos: [0, i, 1], scale: 2 }, { pos: [1, 1, 1], scale: 3 }), t, ['x', 'y', 'z', 's'], { start: i * 0.01, duration: 1 }));
  const values = new Float64Array(32);
  const out = new Float32Array(32 * 8);
  return {
    name: 'structs',
    step(from, to) {
      let s = 0;
      for (let i = from; i < to; i++) {
        const shift = (i % 600) / 600;
        for (let k = 0; k < 32; k++) values[k] = shift + (k / 31) * (1 - shift);
        sampleInto(x, values, out);
        tl.seek(((i % 120) / 120) * 1.5);
        s += (out[8 * 31 + 3] as number) + (targets[9] as { s: number }).s;
      }
      return s;
    },
  };
}

/** Per-frame application of `seq`/`rock`/`ease` expressions to a fresh one-value base (the generic path). */
function oneValuePath(): Path {
  const x = rock(seq(ease(linear(vec3Interp, [0, 0, 0], [1, 2, 3]), easings.cubicInOut), bezier(vec3Interp, [1, 2, 3], [4, -1, 0], [2, 2, 2], [0, 0, 0])));
  const y = ease(zip(linear(numberInterp, 0, 1), reverse(linear(numberInterp, 1, 0))), easings.quadIn);
  return {
    name: 'oneValue',
    step(from, to) {
      let s = 0;
      for (let i = from; i < to; i++) {
        const u = (i % 240) / 240;
        const p = x.frames([u]).at(0);
        const q = y.frames([u]);
        s += p[0] + p[2] + (q.length > 0 ? q.at(0)[0] : 0);
      }
      return s;
    },
  };
}

/** W13's scene: `rock(ease(bezier))` sampled through the combinator kernels into a buffer every frame. */
function scenePath(): Path {
  const x = rock(ease(bezier(vec3Interp, [0, 0, 0], [1, 3, 0], [2, -1, 1], [3, 0, 0]), easings.cubicInOut));
  const values = new Float64Array(240);
  const out = new Float32Array(240 * 3);
  return {
    name: 'scene',
    step(from, to) {
      let s = 0;
      for (let i = from; i < to; i++) {
        const shift = (i % 600) / 600;
        for (let k = 0; k < 240; k++) values[k] = shift + (k / 239) * (1 - shift);
        sampleInto(x, values, out);
        s += out[3 * 120] as number;
      }
      return s;
    },
  };
}

/** A frame loop on a fake clock, driven by hand: one subscriber, as a renderer's loop. */
class ManualLoop implements FrameLoop {
  now = 0;
  private cb: ((t: number) => void) | null = null;
  start(cb: (t: number) => void): void {
    this.cb = cb;
  }
  stop(cb?: (t: number) => void): void {
    if (cb === undefined || cb === this.cb) this.cb = null;
  }
  tick(ms: number): void {
    this.now += ms;
    this.cb?.(this.now);
  }
}

function playerPath(): Path {
  const loop = new ManualLoop();
  const time = frameTime({ loop, fps: 30, repeat: true, hidden: 'clamp', reducedMotion: false });
  const object = new Object3D();
  const uniform = { value: 0 };
  const camera = new PerspectiveCamera();
  const position: Stream<Vec3> = rock(linear(vec3Interp, [0, 0, 0], [2, 1, -1]));
  const actions = zip(bindPosition(position, object), bindUniform(rock(ease(linear(numberInterp, 0, 1), easings.sineInOut)), uniform));
  const both: Stream<Action> = map(actions, ([a, b]) => () => {
    a();
    b();
    camera.position.x = object.position.x;
  });
  let player: Player = run(withTime(both, time), baseWith(90));
  return {
    name: 'player',
    step(from, to) {
      let s = 0;
      for (let i = from; i < to; i++) {
        if (i > 0 && i % 100_000 === 0) player = run(withTime(both, time), baseWith(90)); // replaces (disposes) the previous run
        if (i % 997 === 500) {
          player.seek(i % player.length);
          player.pause();
          player.play();
          player.speed = i % 2 === 0 ? 1 : 1.5;
        }
        loop.tick(1000 / 60);
        s += object.position.x + uniform.value;
      }
      return s + player.frame;
    },
  };
}

/** Least-squares slope of y over x. */
export function slope(points: readonly (readonly [number, number])[]): number {
  const n = points.length;
  if (n < 2) return 0;
  let sx = 0;
  let sy = 0;
  for (const [x, y] of points) {
    sx += x;
    sy += y;
  }
  const mx = sx / n;
  const my = sy / n;
  let num = 0;
  let den = 0;
  for (const [x, y] of points) {
    num += (x - mx) * (y - my);
    den += (x - mx) * (x - mx);
  }
  return den === 0 ? 0 : num / den;
}

/**
 * The trend of y over x that one-off steps do not move: the median of the slopes between
 * successive points. A leak grows the heap in every interval, so every successive slope shows it;
 * a step that happens once (optimised code or a lazily built cache arriving late, as on a loaded
 * machine) changes one slope of the run, not the median.
 */
export function trend(points: readonly (readonly [number, number])[]): number {
  const slopes: number[] = [];
  for (let i = 1; i < points.length; i++) {
    const [x0, y0] = points[i - 1] as readonly [number, number];
    const [x1, y1] = points[i] as readonly [number, number];
    if (x1 !== x0) slopes.push((y1 - y0) / (x1 - x0));
  }
  if (slopes.length === 0) return 0;
  slopes.sort((a, b) => a - b);
  const m = slopes.length >> 1;
  return slopes.length % 2 === 1 ? (slopes[m] as number) : ((slopes[m - 1] as number) + (slopes[m] as number)) / 2;
}

function heapAfterGc(gc: () => void): number {
  gc();
  gc();
  return process.memoryUsage().heapUsed;
}

/** Runs `path` for `total` frames, sampling the heap `samples` times after the warm-up interval. */
export function soakPath(make: () => Path, total: number, samples: number, gc: () => void): SoakResult {
  const t0 = process.hrtime.bigint();
  const path = make();
  const interval = Math.max(1, Math.floor(total / samples));
  let checksum = 0;
  // Preallocated, so sampling itself retains nothing as the run goes on.
  const count = Math.ceil(total / interval);
  const xs = new Float64Array(count);
  const ys = new Float64Array(count);
  let done = 0;
  for (let j = 0; j < count; j++) {
    const next = Math.min(total, done + interval);
    checksum += path.step(done, next);
    done = next;
    xs[j] = done;
    ys[j] = heapAfterGc(gc);
  }
  const points = Array.from(xs, (x, j): [number, number] => [x, ys[j] as number]);
  // The first interval warms up (compiled code, lazily built kernels and caches): not a leak.
  const steady = points.slice(1);
  return {
    path: path.name,
    frames: total,
    slope: trend(steady) * 1e5,
    leastSquares: slope(steady) * 1e5,
    samples: points,
    checksum,
    seconds: Number(process.hrtime.bigint() - t0) / 1e9,
  };
}

/** Every path, in order; `leak` last. */
export const paths: Readonly<Record<string, () => Path>> = {
  generic: genericPath,
  sampleInto: sampleIntoPath,
  timeline: timelinePath,
  player: playerPath,
  structs: structsPath,
  oneValue: oneValuePath,
  scene: scenePath,
  leak: leakPath,
};

function main(): void {
  const gc = (globalThis as { gc?: () => void }).gc;
  if (typeof gc !== 'function') {
    process.stderr.write('soak: run node with --expose-gc (npm run soak does)\n');
    process.exit(2);
  }
  const arg = (name: string, fallback: number): number => {
    const i = process.argv.indexOf(name);
    return i >= 0 ? Number(process.argv[i + 1]) : fallback;
  };
  const total = arg('--frames', 1e6);
  const samples = arg('--samples', 20);
  const json = process.argv.includes('--json');
  const results: SoakResult[] = [];
  const only = process.argv.indexOf('--paths');
  const picked = only >= 0 ? (process.argv[only + 1] ?? '').split(',') : Object.keys(paths);
  for (const name of picked) if (!(name in paths)) throw new Error(`soak: unknown path ${name}; known: ${Object.keys(paths).join(', ')}`);
  for (const name of picked) {
    const make = paths[name] as () => Path;
    if (!json) process.stdout.write(`${name}: ${total} frames… `);
    const r = soakPath(make, total, samples, gc);
    results.push(r);
    if (!json) process.stdout.write(`slope ${(r.slope / 1024).toFixed(2)} KiB per 1e5 frames (${r.seconds.toFixed(1)} s)\n`);
  }
  if (json) {
    process.stdout.write(`${JSON.stringify({ bound: SLOPE_BOUND, results })}\n`);
    return;
  }
  process.stdout.write(`\nbound: ${(SLOPE_BOUND / 1024).toFixed(1)} KiB per 1e5 frames (the leak control must exceed it)\n`);
  process.stdout.write('path        frames    heap slope (bytes / 1e5 frames)   heap first → last sample (MiB)\n');
  let failed = false;
  for (const r of results) {
    const control = r.path === 'leak';
    const ok = control ? r.slope > SLOPE_BOUND : r.slope <= SLOPE_BOUND;
    failed ||= !ok;
    const first = (r.samples[0]?.[1] ?? 0) / 2 ** 20;
    const last = (r.samples.at(-1)?.[1] ?? 0) / 2 ** 20;
    process.stdout.write(
      `${r.path.padEnd(11)} ${String(r.frames).padEnd(9)} ${r.slope.toFixed(0).padStart(12)}  ${ok ? 'ok' : 'FAIL'}${control ? ' (control)' : ''}`.padEnd(56) +
        `${first.toFixed(2)} → ${last.toFixed(2)}\n`,
    );
  }
  if (failed) process.exitCode = 1;
}

// Run when executed, not when imported.
if (process.argv[1] !== undefined && /soak\.[jt]s$/.test(process.argv[1])) main();
