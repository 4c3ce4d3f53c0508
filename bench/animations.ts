/**
 * W6: 10,000 concurrent tweens, staggered, 600 frames at 1/60 s, values written into plain
 * objects; one property (`x`) or three (`x`, `y`, `z`). Linear easing everywhere so all engines
 * compute the same values. Each variant owns its objects (GSAP adds a cache property to targets).
 */
import { createTimeline, frames, linear, numberInterp, vec3Interp, type Stream, type Vec3 } from '@kinema/core';
import { gsap } from 'gsap';
import { Group, Tween } from '@tweenjs/tween.js';
import { createTimeline as animeTimeline, engine as animeEngine, type AnimationParams } from 'animejs';
import type { Variant, Workload } from './harness.js';

// GSAP's ticker would advance the global timeline in real time; the bench drives it instead.
gsap.ticker.remove(gsap.updateRoot);
gsap.ticker.sleep();
// anime.js's engine would tick on setImmediate in Node, spinning between runs and keeping the
// process alive; the bench seeks its timelines itself.
animeEngine.useDefaultMainLoop = false;
animeEngine.pause();

const COUNT = 10_000;
const FRAMES = 600;
const DT = 1 / 60;
const CHECKPOINTS = [0, 61, 150, 333, 599];

const start = (i: number): number => (i % 100) * 0.05;
const duration = (i: number): number => 1 + (i % 7) * 0.25;
const from = (i: number): Vec3 => {
  const a = ((i * 37) % 100) / 100;
  return [a, 0.5 * a, 1 - a];
};
const to = (i: number): Vec3 => {
  const a = ((i * 53) % 100) / 100;
  return [1 - 0.5 * a, a, 0.25 + 0.5 * a];
};

type Obj3 = { x: number; y: number; z: number };

/** Copies the animated values of all objects into `out` at `at` (untimed work is negligible: 5 of 600 frames). */
function snapshot(objs: readonly Obj3[], out: Float64Array, at: number, per: number): void {
  for (let i = 0, o = at; i < objs.length; i++, o += per) {
    const v = objs[i]!;
    out[o] = v.x;
    if (per === 3) {
      out[o + 1] = v.y;
      out[o + 2] = v.z;
    }
  }
}

/** The hand loop, one property: arrays as arguments (see sampling.ts on closure constants). */
function handFrame1(objs: Obj3[], t: number, S: Float64Array, INV: Float64Array, A: Float64Array, DA: Float64Array): void {
  for (let i = 0; i < objs.length; i++) {
    let u = (t - S[i]!) * INV[i]!;
    u = u <= 0 ? 0 : u >= 1 ? 1 : u;
    objs[i]!.x = A[3 * i]! + DA[3 * i]! * u;
  }
}

/** The hand loop, x/y/z. */
function handFrame3(objs: Obj3[], t: number, S: Float64Array, INV: Float64Array, A: Float64Array, DA: Float64Array): void {
  for (let i = 0; i < objs.length; i++) {
    let u = (t - S[i]!) * INV[i]!;
    u = u <= 0 ? 0 : u >= 1 ? 1 : u;
    const o = objs[i]!;
    const c = 3 * i;
    o.x = A[c]! + DA[c]! * u;
    o.y = A[c + 1]! + DA[c + 1]! * u;
    o.z = A[c + 2]! + DA[c + 2]! * u;
  }
}

/** One sub-workload: 1 or 3 properties per object. */
function animations(props: 1 | 3): Workload {
  const keys = props === 1 ? (['x'] as const) : (['x', 'y', 'z'] as const);
  const S = Float64Array.from({ length: COUNT }, (_, i) => start(i));
  const D = Float64Array.from({ length: COUNT }, (_, i) => duration(i));
  const INV = D.map((d) => 1 / d);
  const A = Float64Array.from({ length: 3 * COUNT }, (_, j) => from(Math.floor(j / 3))[j % 3] as number);
  const B = Float64Array.from({ length: 3 * COUNT }, (_, j) => to(Math.floor(j / 3))[j % 3] as number);
  const DA = B.map((b, j) => b - (A[j] as number));

  /**
   * Objects of one variant. Each variant's objects start with their own tag property, so their
   * hidden classes are separate: one engine generalising a field's representation (after which
   * every number stored there is boxed) cannot slow down the others.
   */
  const makeObjs = (tag: string): Obj3[] =>
    Array.from({ length: COUNT }, (_, i) => {
      const o: Record<string, number> = {};
      o[tag] = i;
      o['x'] = A[3 * i]!;
      if (props === 3) {
        o['y'] = A[3 * i + 1]!;
        o['z'] = A[3 * i + 2]!;
      }
      return o as unknown as Obj3;
    });
  const reset = (objs: Obj3[]): void => {
    for (let i = 0; i < COUNT; i++) {
      const o = objs[i]!;
      o.x = A[3 * i]!;
      if (props === 3) {
        o.y = A[3 * i + 1]!;
        o.z = A[3 * i + 2]!;
      }
    }
  };
  const per = props;
  let tags = 0;
  const checkpoints = [...CHECKPOINTS];
  /** A variant from a per-frame step; every run also copies the objects at the checkpoint frames. */
  const variant = (name: string, kind: Variant['kind'], prepare: (objs: Obj3[]) => void, step: (objs: Obj3[], k: number) => void, perRun = false): Variant => {
    const objs = makeObjs(`v${tags++}`);
    const snap = new Float64Array(checkpoints.length * COUNT * per);
    let prepared = false;
    return {
      name,
      kind,
      setup: () => {
        if (perRun || !prepared) {
          reset(objs);
          prepare(objs);
          prepared = true;
        }
      },
      run: () => {
        for (let k = 0, c = 0; k < FRAMES; k++) {
          step(objs, k);
          if (k === checkpoints[c]) snapshot(objs, snap, c++ * COUNT * per, per);
        }
      },
      output: () => snap,
    };
  };

  const handStep1 = (objs: Obj3[], k: number): void => handFrame1(objs, k * DT, S, INV, A, DA);
  const handStep3 = (objs: Obj3[], k: number): void => handFrame3(objs, k * DT, S, INV, A, DA);

  const streams: Stream<number | Vec3>[] = Array.from({ length: COUNT }, (_, i) =>
    props === 1 ? linear(numberInterp, A[3 * i]!, B[3 * i]!) : linear(vec3Interp, from(i), to(i)),
  );

  // Kinema: one timeline of bindings, sought every frame.
  let tl = createTimeline();
  const kinPrepare = (objs: Obj3[]): void => {
    tl = createTimeline();
    for (let i = 0; i < COUNT; i++) {
      const opts = { start: S[i]!, duration: D[i]! };
      if (props === 1) tl.add(streams[i] as Stream<number>, objs[i]!, 'x', opts);
      else tl.add(streams[i] as Stream<Vec3>, objs[i]!, keys, opts);
    }
  };
  const kinStep = (_objs: Obj3[], k: number): void => tl.seek(k * DT);

  // Kinema generic: what a user writes without the driver, frames(x, [u]).at(0) per object.
  const genStep = (objs: Obj3[], k: number): void => {
    const t = k * DT;
    for (let i = 0; i < COUNT; i++) {
      let u = (t - S[i]!) * INV[i]!;
      u = u <= 0 ? 0 : u >= 1 ? 1 : u;
      const v = frames(streams[i]!, [u]).at(0);
      const o = objs[i]!;
      if (typeof v === 'number') o.x = v;
      else {
        o.x = v[0];
        o.y = v[1];
        o.z = v[2];
      }
    }
  };

  // GSAP, paused timeline sought with time(t).
  let gtl: gsap.core.Timeline = gsap.timeline({ paused: true });
  const vars = (i: number): gsap.TweenVars => {
    const v: gsap.TweenVars = { duration: D[i]!, ease: 'none', lazy: false, overwrite: false };
    v['x'] = B[3 * i]!;
    if (props === 3) {
      v['y'] = B[3 * i + 1]!;
      v['z'] = B[3 * i + 2]!;
    }
    return v;
  };
  const gsapTlPrepare = (objs: Obj3[]): void => {
    gtl.kill();
    gtl = gsap.timeline({ paused: true });
    for (let i = 0; i < COUNT; i++) gtl.to(objs[i]!, vars(i), S[i]!);
  };
  const gsapTlStep = (_objs: Obj3[], k: number): void => {
    gtl.time(k * DT);
  };

  // GSAP, tweens on the global timeline driven by gsap.updateRoot(time) (fresh tweens per run).
  let rootTweens: gsap.core.Tween[] = [];
  let t0 = 0;
  const gsapRootPrepare = (objs: Obj3[]): void => {
    for (const tw of rootTweens) tw.kill();
    rootTweens = [];
    t0 = gsap.globalTimeline.time();
    for (let i = 0; i < COUNT; i++) rootTweens.push(gsap.to(objs[i]!, { ...vars(i), delay: S[i]! }));
  };
  const gsapRootStep = (_objs: Obj3[], k: number): void => {
    gsap.updateRoot(t0 + k * DT);
  };

  // tween.js: a Group of started tweens, updated with the time in ms (fresh tweens per run).
  const group = new Group();
  const tweenPrepare = (objs: Obj3[]): void => {
    group.removeAll();
    for (let i = 0; i < COUNT; i++) {
      const target: Record<string, number> = { x: B[3 * i]! };
      if (props === 3) {
        target['y'] = B[3 * i + 1]!;
        target['z'] = B[3 * i + 2]!;
      }
      const tw = new Tween(objs[i]!, group).to(target, D[i]! * 1000).delay(S[i]! * 1000);
      tw.start(0);
    }
  };
  const tweenStep = (_objs: Obj3[], k: number): void => {
    group.update(k * DT * 1000);
  };

  // anime.js v4: a paused timeline sought in ms.
  let atl = animeTimeline({ autoplay: false });
  const animePrepare = (objs: Obj3[]): void => {
    atl.revert();
    atl = animeTimeline({ autoplay: false });
    for (let i = 0; i < COUNT; i++) {
      const params: Record<string, unknown> = { x: [A[3 * i]!, B[3 * i]!], duration: D[i]! * 1000, ease: 'linear' };
      if (props === 3) {
        params['y'] = [A[3 * i + 1]!, B[3 * i + 1]!];
        params['z'] = [A[3 * i + 2]!, B[3 * i + 2]!];
      }
      atl.add(objs[i]!, params as AnimationParams, S[i]! * 1000);
    }
  };
  const animeStep = (_objs: Obj3[], k: number): void => {
    atl.seek(k * DT * 1000);
  };

  const none = (): void => {};
  return {
    id: props === 1 ? 'W6a' : 'W6b',
    title: `10,000 concurrent animations of ${props === 1 ? 'one property (x)' : 'x/y/z'}, 600 frames at 1/60 s, into plain objects (ns per animation per frame)`,
    samples: COUNT * FRAMES,
    target: 3,
    genericBound: 10,
    variants: [
      variant('hand loop', 'hand', none, props === 1 ? handStep1 : handStep3),
      variant('kinema createTimeline().seek', 'kinema', kinPrepare, kinStep),
      variant('kinema generic: frames(x, [u]).at(0)', 'generic', none, genStep),
      variant('GSAP paused timeline .time(t)', 'peer', gsapTlPrepare, gsapTlStep),
      variant('GSAP gsap.updateRoot(t)', 'peer', gsapRootPrepare, gsapRootStep, true),
      variant('tween.js Group.update', 'peer', tweenPrepare, tweenStep, true),
      variant('anime.js v4 timeline .seek', 'peer', animePrepare, animeStep),
    ],
  };
}

/** Puts the peers' own tickers to sleep (GSAP wakes its ticker when tweens are made; it would keep Node alive). */
export function stopPeerTickers(): void {
  gsap.ticker.sleep();
  animeEngine.pause();
}

export const w6a = (): Workload => animations(1);
export const w6b = (): Workload => animations(3);
