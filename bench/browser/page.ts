/**
 * The page of `npm run bench:browser` (bundled by `bench/browser/run.ts` with esbuild, loaded in
 * headless Chromium). It builds one workload at a time — a case, a library, N objects — and
 * exposes `window.kinemaBench` for the driver: `setup`, `snapshot` (the values at a time, for the
 * equality check), `time` (rounds of frames, script time per frame) and `soak`.
 *
 * What a frame's update is, per library (timed with `performance.now()` around the update
 * calls only; nothing is rendered, so the numbers are script time, excluding WebGL):
 * - Kinema: `player.seek(k)` on a `Player` (`run(withTime(seekActions(tl), frameTime(…)), times)`),
 *   whose frame `k` seeks a `createTimeline` of the case's bindings: `tl.add(linear(vec3Interp, …),
 *   object.position, ['x', 'y', 'z'])` for positions, `bindInstanceMatrices` for instance matrices
 *   (position, `quatSlerpShortest` rotation, scale), `bindAttribute` for point positions,
 *   `tl.add(linear(vec3Interp, …), color, ['r', 'g', 'b'])` for colours.
 * - GSAP 3: one paused `gsap.timeline()` of `fromTo` tweens (`ease: 'none'`, the object's own
 *   properties), `timeline.seek(t)` per frame.
 * - anime.js 4: one `animate(target, { x: [from, to], …, ease: 'linear', autoplay: false })` per
 *   target (default `engine.precision` of 4 decimals), `animation.seek(ms)` on each per frame at
 *   its local time (the frame's time minus its start)
 *   (a `createTimeline` of 10^4 children took minutes to build here).
 * - Motion 15: one `animate(object, { x: [from, to], … }, { duration, delay, ease: 'linear' })`
 *   per object (Motion animates plain JS objects this way), paused, and per frame `controls.time = t`
 *   on each, then `processFrame()` (Motion's way to run its frame loop now, from a loop of one's
 *   own: setting `time` only schedules the update).
 *
 * Peers write what they animate into three.js the way three.js users do: positions and colours are
 * animated in place (`object.position`, `color`); for instance matrices each instance has a dummy
 * `Object3D` whose `position`, `rotation` (Euler, about y) and `scale` are animated, then
 * `dummy.updateMatrix()` and `mesh.setMatrixAt(i, dummy.matrix)` per instance and
 * `instanceMatrix.needsUpdate = true`; for point positions each point has a `{ x, y, z }` proxy that
 * is animated, then copied into the attribute's array, and `needsUpdate = true`. These writes are
 * part of the timed update. Kinema's rotations are slerps between rotations about y, which equal
 * the peers' Euler angle tweens to rounding.
 *
 * Colours: every library animates the same three numbers per colour, a `THREE.Color`'s `r`, `g`,
 * `b` in three.js's working space (linear sRGB, the default `ColorManagement` setting), linearly
 * from the same start to the same end; no library converts a colour space per frame (neither
 * Kinema's `vec3Interp` timeline run nor the peers' property tweens), so the check compares the
 * same linear-sRGB values and the times compare the same work.
 * @module
 */
import { createTimeline, linear, quatSlerpShortest, run, vec3Interp, withTime, type Quat, type Timeline, type Vec3 } from '@kinema/core';
import { bindAttribute, bindInstanceMatrices, frameTime, seekActions, type FrameLoop, type Player } from '@kinema/webgl';
import { animate } from 'animejs';
import gsap from 'gsap';
import { animate as motionAnimate, processFrame } from 'motion';
import { BoxGeometry, BufferAttribute, Color, InstancedMesh, MeshBasicMaterial, Object3D } from 'three';

export type CaseName = 'object3d' | 'instanced' | 'points' | 'colors';
export type Lib = 'kinema' | 'gsap' | 'anime' | 'motion';

/** Frames per second of the animated time, and the loop length in frames (2 s). */
const FPS = 60;
const LOOP = 120;
const timeOf = (k: number): number => (k % LOOP) / FPS;

/** The deterministic data of object i: ends, rotation angles about y, scales, colours, start. */
function data(i: number) {
  const a: Vec3 = [Math.sin(i) * 10, Math.cos(i * 1.3) * 10, (i % 7) - 3];
  const b: Vec3 = [Math.cos(i * 0.7) * 10, Math.sin(i * 0.9) * 10, (i % 5) - 2];
  const angle0 = (i % 13) * 0.2;
  const angle1 = angle0 + 1.5;
  const s0: Vec3 = [1, 1, 1];
  const s1: Vec3 = [1 + (i % 5) * 0.1, 1 + (i % 3) * 0.2, 0.5 + (i % 4) * 0.25];
  const c0: Vec3 = [(i % 10) / 10, 0.2, 0.8];
  const c1: Vec3 = [0.9, (i % 7) / 7, 0.1];
  const start = (i % 100) * 0.01;
  return { a, b, angle0, angle1, s0, s1, c0, c1, start, duration: 1 };
}

/** A rotation about y, as a core `Quat` `[w, x, y, z]`. */
const aboutY = (angle: number): Quat => [Math.cos(angle / 2), 0, Math.sin(angle / 2), 0];

/** What a workload exposes: its per-frame update and its current values. */
interface Workload {
  update(k: number): void;
  /** Sets the state for time `t` (seconds) directly, for the check. */
  at(t: number): void;
  values(): Float64Array;
  dispose(): void;
}

/** The three.js objects of a case (shared shape across libraries). */
interface Scene {
  readonly objects: Object3D[];
  readonly mesh: InstancedMesh | null;
  readonly points: BufferAttribute | null;
  readonly colors: Color[];
}

function sceneOf(kind: CaseName, n: number): Scene {
  return {
    objects: kind === 'object3d' ? Array.from({ length: n }, () => new Object3D()) : [],
    mesh: kind === 'instanced' ? new InstancedMesh(new BoxGeometry(), new MeshBasicMaterial(), n) : null,
    points: kind === 'points' ? new BufferAttribute(new Float32Array(3 * n), 3) : null,
    colors: kind === 'colors' ? Array.from({ length: n }, () => new Color()) : [],
  };
}

function valuesOf(kind: CaseName, s: Scene): Float64Array {
  if (kind === 'object3d') return Float64Array.from(s.objects.flatMap((o) => [o.position.x, o.position.y, o.position.z]));
  if (kind === 'instanced') return Float64Array.from((s.mesh as InstancedMesh).instanceMatrix.array);
  if (kind === 'points') return Float64Array.from((s.points as BufferAttribute).array);
  return Float64Array.from(s.colors.flatMap((c) => [c.r, c.g, c.b]));
}

/** A frame loop that never calls back: the bench drives the player by `seek`. */
const stillLoop: FrameLoop = { start: () => {}, stop: () => {} };

function kinema(kind: CaseName, n: number): Workload {
  const s = sceneOf(kind, n);
  const tl: Timeline = createTimeline();
  if (kind === 'object3d') {
    s.objects.forEach((o, i) => {
      const d = data(i);
      tl.add(linear(vec3Interp, d.a, d.b), o.position, ['x', 'y', 'z'], { start: d.start, duration: d.duration });
    });
  } else if (kind === 'instanced') {
    bindInstanceMatrices(tl, s.mesh as InstancedMesh, (i) => {
      const d = data(i);
      return {
        position: linear(vec3Interp, d.a, d.b),
        quaternion: linear(quatSlerpShortest, aboutY(d.angle0), aboutY(d.angle1)),
        scale: linear(vec3Interp, d.s0, d.s1),
        start: d.start,
        duration: d.duration,
      };
    });
  } else if (kind === 'points') {
    bindAttribute(tl, s.points as BufferAttribute, (i) => {
      const d = data(i);
      return { stream: linear(vec3Interp, d.a, d.b), start: d.start, duration: d.duration };
    });
  } else {
    s.colors.forEach((c, i) => {
      const d = data(i);
      tl.add(linear(vec3Interp, d.c0, d.c1), c, ['r', 'g', 'b'], { start: d.start, duration: d.duration });
    });
  }
  const times = Array.from({ length: LOOP }, (_, k) => timeOf(k));
  const player = run(withTime(seekActions(tl), frameTime({ loop: stillLoop, fps: FPS, autoplay: false, repeat: true, reducedMotion: false })), times) as Player;
  return {
    update: (k) => player.seek(k % LOOP),
    at: (t) => tl.seek(t),
    values: () => valuesOf(kind, s),
    dispose: () => player.dispose(),
  };
}

/** Per-instance dummies / per-point proxies the peers animate, and how they are written out. */
interface PeerTargets {
  /** `[target, from, to, start, duration]` for every tween. */
  readonly tweens: [object, Record<string, number>, Record<string, number>, number, number][];
  /** Writes the animated targets into three.js (the per-frame copy of the user's code). */
  readonly write: () => void;
  readonly scene: Scene;
}

function peerTargets(kind: CaseName, n: number): PeerTargets {
  const s = sceneOf(kind, n);
  const tweens: PeerTargets['tweens'] = [];
  const xyz = (v: Vec3) => ({ x: v[0], y: v[1], z: v[2] });
  const rgb = (v: Vec3) => ({ r: v[0], g: v[1], b: v[2] });
  if (kind === 'object3d') {
    s.objects.forEach((o, i) => {
      const d = data(i);
      tweens.push([o.position, xyz(d.a), xyz(d.b), d.start, d.duration]);
    });
    return { tweens, scene: s, write: () => {} };
  }
  if (kind === 'instanced') {
    const mesh = s.mesh as InstancedMesh;
    const dummies = Array.from({ length: n }, () => new Object3D());
    dummies.forEach((o, i) => {
      const d = data(i);
      tweens.push([o.position, xyz(d.a), xyz(d.b), d.start, d.duration]);
      tweens.push([o.rotation, { y: d.angle0 }, { y: d.angle1 }, d.start, d.duration]);
      tweens.push([o.scale, xyz(d.s0), xyz(d.s1), d.start, d.duration]);
    });
    return {
      tweens,
      scene: s,
      write: () => {
        for (let i = 0; i < n; i++) {
          const o = dummies[i] as Object3D;
          o.updateMatrix();
          mesh.setMatrixAt(i, o.matrix);
        }
        mesh.instanceMatrix.needsUpdate = true;
      },
    };
  }
  if (kind === 'points') {
    const attr = s.points as BufferAttribute;
    const array = attr.array as Float32Array;
    const proxies = Array.from({ length: n }, () => ({ x: 0, y: 0, z: 0 }));
    proxies.forEach((p, i) => {
      const d = data(i);
      tweens.push([p, xyz(d.a), xyz(d.b), d.start, d.duration]);
    });
    return {
      tweens,
      scene: s,
      write: () => {
        for (let i = 0; i < n; i++) {
          const p = proxies[i] as { x: number; y: number; z: number };
          array[3 * i] = p.x;
          array[3 * i + 1] = p.y;
          array[3 * i + 2] = p.z;
        }
        attr.needsUpdate = true;
      },
    };
  }
  s.colors.forEach((c, i) => {
    const d = data(i);
    tweens.push([c, rgb(d.c0), rgb(d.c1), d.start, d.duration]);
  });
  return { tweens, scene: s, write: () => {} };
}

/** Puts every peer target in its initial state (objects start where their animation starts). */
function initial(p: PeerTargets): PeerTargets {
  for (const [target, from] of p.tweens) Object.assign(target, from);
  p.write();
  return p;
}

function gsapWorkload(kind: CaseName, n: number): Workload {
  const p = initial(peerTargets(kind, n));
  const tl = gsap.timeline({ paused: true });
  // Added in order of start time (a stable sort: equal starts keep their order): a GSAP timeline
  // keeps its children in a list sorted by start and inserts each from the end, so the data's
  // starts, which cycle every 100 objects, made building 3·10^5 tweens quadratic (over ten
  // minutes). Each tween animates its own target, so the order changes no value.
  for (const [target, from, to, start, duration] of [...p.tweens].sort((a, b) => a[3] - b[3])) tl.fromTo(target, { ...from }, { ...to, duration, ease: 'none' }, start);
  const seek = (t: number): void => {
    tl.seek(t);
    p.write();
  };
  return { update: (k) => seek(timeOf(k)), at: seek, values: () => valuesOf(kind, p.scene), dispose: () => void tl.kill() };
}

function animeWorkload(kind: CaseName, n: number): Workload {
  const p = initial(peerTargets(kind, n));
  // One paused animation per target, sought each frame (a timeline of 10^4+ children takes minutes
  // to build: its \`add\` is not linear in the children).
  const anims = p.tweens.map(([target, from, to, start, duration]) => {
    const props: Record<string, [number, number]> = {};
    for (const key of Object.keys(to)) props[key] = [from[key] as number, to[key] as number];
    return animate(target, { ...props, duration: duration * 1000, ease: 'linear', autoplay: false });
  });
  // Each animation is sought to its own local time (its start subtracted, as a stagger's delay).
  const starts = Float64Array.from(p.tweens, ([, , , start]) => start);
  const seek = (t: number): void => {
    for (let i = 0; i < anims.length; i++) {
      const local = t - (starts[i] as number);
      (anims[i] as { seek(ms: number): unknown }).seek(local > 0 ? local * 1000 : 0);
    }
    p.write();
  };
  return { update: (k) => seek(timeOf(k)), at: seek, values: () => valuesOf(kind, p.scene), dispose: () => anims.forEach((a) => void a.pause()) };
}

function motionWorkload(kind: CaseName, n: number): Workload {
  const p = initial(peerTargets(kind, n));
  const controls = p.tweens.map(([target, from, to, start, duration]) => {
    const props: Record<string, [number, number]> = {};
    for (const key of Object.keys(to)) props[key] = [from[key] as number, to[key] as number];
    const c = motionAnimate(target, props, { duration, delay: start, ease: 'linear' });
    c.pause();
    return c;
  });
  // Setting `time` on a paused animation schedules its update on Motion's frame loop;
  // `processFrame()` (Motion's documented way to drive it from a loop of one's own) runs it now.
  const seek = (t: number): void => {
    for (let i = 0; i < controls.length; i++) (controls[i] as { time: number }).time = t;
    processFrame();
    p.write();
  };
  return {
    update: (k) => seek(timeOf(k)),
    at: seek,
    values: () => valuesOf(kind, p.scene),
    dispose: () => controls.forEach((c) => c.stop()),
  };
}

const makers: Record<Lib, (kind: CaseName, n: number) => Workload> = { kinema, gsap: gsapWorkload, anime: animeWorkload, motion: motionWorkload };

let current: Workload | null = null;
let reference: Float64Array[] = [];
/**
 * Times at which values are compared across libraries: inside and after the staggers, then back
 * to 0 (before most starts), after the playhead has passed every tween once.
 */
const CHECK_TIMES = [0.37, 0.9, 1.13, 1.5, 2.5, 0.2, 0];

const api = {
  /** Builds a workload; returns the setup time in ms. */
  setup(kind: CaseName, lib: Lib, n: number): number {
    current?.dispose();
    current = null;
    const t0 = performance.now();
    current = makers[lib](kind, n);
    return performance.now() - t0;
  },
  /** Keeps the current workload's values at the check times as the reference (Kinema's). */
  keepReference(): void {
    const w = current as Workload;
    reference = CHECK_TIMES.map((t) => (w.at(t), w.values()));
  },
  /** The largest absolute difference from the reference at the check times, and where. */
  compare(): { maxDiff: number; at: number; index: number; got: number; want: number } {
    const w = current as Workload;
    let worst = { maxDiff: 0, at: 0, index: -1, got: 0, want: 0 };
    CHECK_TIMES.forEach((t, j) => {
      w.at(t);
      const v = w.values();
      const r = reference[j] as Float64Array;
      if (v.length !== r.length) throw new Error(`compare: ${v.length} values, reference has ${r.length}`);
      for (let i = 0; i < v.length; i++) {
        const d = Math.abs((v[i] as number) - (r[i] as number));
        if (!(d <= worst.maxDiff)) worst = { maxDiff: Number.isNaN(d) ? Infinity : d, at: t, index: i, got: v[i] as number, want: r[i] as number };
      }
    });
    return worst;
  },
  /**
   * Runs `warm` frames (or fewer, once `budgetMs` has passed; but frames for `warmMs` at least), then `rounds` rounds of `frames`
   * frames, each from the start of a loop (a round ends early once it has lasted `budgetMs`); returns the script time per frame of
   * each round in ms (one `performance.now()` pair around each round's update calls, divided by the
   * frames the round ran). The budget keeps the slow peers at N = 10^5 to seconds, not minutes.
   */
  time(warm: number, rounds: number, frames: number, budgetMs: number, warmMs = 0, minRoundMs = 0): number[] {
    const w = current as Workload;
    let k = 0;
    const w0 = performance.now();
    // At least `warm` frames (unless they outlast the budget), and at least `warmMs` of them:
    // the optimising compiler runs concurrently, and at N = 10^5 the first rounds were still
    // getting faster after 30 frames.
    for (let now = w0; (k < warm && now - w0 < budgetMs) || now - w0 < warmMs; k++, now = performance.now()) w.update(k);
    const out: number[] = [];
    for (let r = 0; r < rounds; r++) {
      // Each round starts at the start of a loop (its frames are whole loops when it is not cut
      // short by the budget), so rounds compare the same frames. A round lasts at least
      // `minRoundMs` (more whole loops), so every library's rounds span the same stretch of time,
      // and the median of a fast library is not taken inside one slow spell of the machine.
      k = Math.ceil(k / LOOP) * LOOP;
      const t0 = performance.now();
      let f = 0;
      let t1 = t0;
      for (;;) {
        w.update(k++);
        f++;
        t1 = performance.now();
        if (t1 - t0 >= budgetMs) break;
        if (f >= frames && k % LOOP === 0 && t1 - t0 >= minRoundMs) break;
      }
      out.push((t1 - t0) / f);
    }
    return out;
  },
  /** Runs frames `from` to `to - 1` (the soak: the driver forces a GC and reads the heap between chunks). */
  frames(from: number, to: number): void {
    const w = current as Workload;
    for (let k = from; k < to; k++) w.update(k);
  },
  dispose(): void {
    current?.dispose();
    current = null;
    reference = [];
  },
};

(globalThis as unknown as { kinemaBench: typeof api }).kinemaBench = api;
export type BenchApi = typeof api;
