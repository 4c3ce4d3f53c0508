/*
 * A spring retargeted on click (beyond the paper). A ball follows a 2-D spring; a scripted
 * choreography retargets it mid-flight every so often, and every click on the canvas retargets it
 * too, at the current time, towards the clicked point:
 *
 *   motion = retarget (retarget (spring plane home p1) 0.7 p2) 1.4 p3 …     -- one cycle
 *   frame k  ↦  the ball at  motion.valueAt (k / fps)
 *
 * `retarget` starts the new spring from the old one's value *and velocity*, so the ball swings
 * round smoothly instead of stopping, and the result is still a pure function of time: seeking to
 * any frame shows exactly that frame, clicks included. The script repeats every `period`
 * seconds; it ends on `home`, at rest, so the cycles join seamlessly. A click takes over for the
 * rest of its cycle; the next cycle starts from wherever the ball is (value and velocity, through
 * the same retarget) and runs the script again, and the quiet cycles after it are the script.
 */
import { makeStream, retarget, run, spring, withTime, type Metric, type Spring, type SpringOptions, type Vec2, type VectorSpace } from '@kinema/core';
import type { Player, Stage } from '@kinema/webgl';
import * as THREE from 'three';

/** Gallery entry. */
export const meta = {
  title: 'Spring retarget',
  description:
    'A ball on a spring, retargeted mid-flight by a script and by every click on the canvas (a click takes over until the script’s next cycle): `retarget` keeps the value and the velocity, so the ball swings round smoothly, and the motion stays a pure function of time (seek anywhere).',
};

/** Frames per second this example is meant to play at. */
export const fps = 30;

/**
 * The plane as a vector space with a metric: any dictionary with `zero`, `add`, `sub`, `scale`
 * and `distance` can carry a spring.
 */
export const plane: VectorSpace<Vec2> & Metric<Vec2> = {
  zero: [0, 0],
  add: (a, b) => [a[0] + b[0], a[1] + b[1]],
  sub: (a, b) => [a[0] - b[0], a[1] - b[1]],
  scale: (s, a) => [s * a[0], s * a[1]],
  distance: (a, b) => Math.hypot(a[0] - b[0], a[1] - b[1]),
};

/** The spring's shape (perceptual, anime.js's mapping): a 0.8 s period, a little bounce. */
export const shape: SpringOptions = { duration: 0.8, bounce: 0.35 };

/** Where the ball rests between cycles. */
export const home: Vec2 = [0, 0];

/** A retarget: at `at` seconds (within a cycle, or absolute for clicks), head for `target`. */
export interface Retarget {
  readonly at: number;
  readonly target: Vec2;
}

/** The scripted retargets of one cycle: three interrupt the ball mid-flight, the last sends it home. */
export const script: readonly Retarget[] = [
  { at: 0, target: [2.6, 1.4] },
  { at: 0.7, target: [-2.4, 1.6] },
  { at: 1.4, target: [-1.4, -1.8] },
  { at: 2.2, target: [2.2, -1.2] },
  { at: 3.2, target: home },
];

/** Seconds per cycle (the scripted motion lands home well before). */
export const period = 6;

/** The state a cycle starts from: at rest at home, or moving. */
export interface State {
  readonly value: Vec2;
  readonly velocity: Vec2;
}

/**
 * The retargets of one cycle with `clicks` (local times): the script until the first click, then
 * the clicks (a click takes over for the rest of its cycle; the script resumes with the next).
 */
export function cycleEvents(clicks: readonly Retarget[] = []): Retarget[] {
  const first = clicks.reduce((m, c) => Math.min(m, c.at), Infinity);
  return [...script.filter((e) => e.at < first), ...[...clicks].sort((a, b) => a.at - b.at)];
}

/** One cycle's motion (local time in [0, period]): from `start` (default: at rest at home), through {@link cycleEvents}. */
export function cycleMotion(start: State | null, clicks: readonly Retarget[] = []): Spring<Vec2> {
  const events = cycleEvents(clicks);
  const first = events[0] as Retarget;
  let m = spring(plane, start?.value ?? home, first.target, { ...shape, velocity: start?.velocity ?? plane.zero });
  for (const e of events.slice(1)) m = retarget(m, e.at, e.target);
  return m;
}

/** The script alone, from rest at home. */
export const scripted = cycleMotion(null);

/** The target a cycle heads for at local time `t`. */
function targetIn(clicks: readonly Retarget[], t: number): Vec2 {
  let target = home;
  for (const e of cycleEvents(clicks)) if (e.at <= t) target = e.target;
  return target;
}

/** Frames per cycle. */
export const cycleFrames = period * fps;

/** A click: at frame `frame` (absolute), retarget towards `target`. */
export interface Click {
  readonly frame: number;
  readonly target: Vec2;
}

/** What the timeline gives for a frame. */
export interface Timeline {
  /** The ball at frame `k` (a whole or fractional frame number). */
  valueAt(k: number): Vec2;
  /** The ball's velocity (per second) at frame `k`. */
  velocityAt(k: number): Vec2;
  /** The target at frame `k`. */
  targetAt(k: number): Vec2;
}

/**
 * The whole motion for a list of clicks: cycle c covers frames [c·cycleFrames, (c+1)·cycleFrames),
 * at local time (k − c·cycleFrames) / fps, so quiet cycles repeat exactly. A cycle without clicks
 * that starts at rest at home is `scripted`; any other is built once, from the end state of the
 * cycle before. Pure: equal click lists give equal values.
 */
export function timeline(clicks: readonly Click[] = []): Timeline {
  const byCycle = new Map<number, Retarget[]>();
  for (const c of clicks) {
    const k = Math.floor(c.frame / cycleFrames);
    const list = byCycle.get(k) ?? [];
    list.push({ at: (c.frame - k * cycleFrames) / fps, target: c.target });
    byCycle.set(k, list);
  }
  // Cycles from the first click on, built once, until one starts at rest with no click of its
  // own after the last click: from there on every cycle is the script again.
  const built = new Map<number, Spring<Vec2>>();
  const cycles = [...byCycle.keys()].sort((a, b) => a - b);
  const restsAtEnd = (m: Spring<Vec2>) => m.duration <= period && plane.distance(m.target, home) === 0;
  if (cycles.length > 0) {
    const lastClick = cycles[cycles.length - 1] as number;
    let prev: Spring<Vec2> = scripted;
    for (let k = cycles[0] as number; k < (cycles[0] as number) + 10_000; k++) {
      const own = byCycle.get(k);
      const atRest = restsAtEnd(prev);
      if (atRest && !own && k > lastClick) break;
      const start = atRest ? null : { value: prev.valueAt(period), velocity: prev.velocityAt(period) };
      prev = atRest && !own ? scripted : cycleMotion(start, own ?? []);
      built.set(k, prev);
    }
  }
  const motionOf = (k: number): Spring<Vec2> => built.get(k) ?? scripted;
  const split = (frame: number) => {
    const k = Math.max(0, Math.floor(frame / cycleFrames));
    return { k, t: (frame - k * cycleFrames) / fps };
  };
  return {
    valueAt(frame) {
      const { k, t } = split(frame);
      return motionOf(k).valueAt(t);
    },
    velocityAt(frame) {
      const { k, t } = split(frame);
      return motionOf(k).velocityAt(t);
    },
    targetAt(frame) {
      const { k, t } = split(frame);
      return targetIn(byCycle.get(k) ?? [], t);
    },
  };
}

/** Half the height of the visible plane, in world units. */
export const halfHeight = 3;

/** The point of the plane under canvas pixel (x, y) of a canvas `width` × `height`. */
export function planePoint(x: number, y: number, width: number, height: number): Vec2 {
  const aspect = width / height;
  return [((2 * x) / width - 1) * halfHeight * aspect, (1 - (2 * y) / height) * halfHeight];
}

/** How many past frames the trail shows. */
export const trailLength = 24;

/** Runs the demo; returns the player. The pointer listener goes away when the player is disposed. */
export default function springRetarget(stage: Stage): Player {
  const scene = new THREE.Scene();
  scene.background = new THREE.Color(0xf3efe6);
  const aspect = stage.width / stage.height;
  const camera = new THREE.OrthographicCamera(-halfHeight * aspect, halfHeight * aspect, halfHeight, -halfHeight, 0.1, 10);
  camera.position.set(0, 0, 5);

  // The scripted targets, faint, and home.
  const dot = new THREE.CircleGeometry(0.07, 20);
  const faint = new THREE.MeshBasicMaterial({ color: 0xc9c0ad });
  for (const e of script) {
    const m = new THREE.Mesh(dot, faint);
    m.position.set(e.target[0], e.target[1], 0);
    scene.add(m);
  }
  const ring = new THREE.Mesh(new THREE.RingGeometry(0.26, 0.34, 40), new THREE.MeshBasicMaterial({ color: 0xd1495b }));
  ring.name = 'target';
  scene.add(ring);
  // The trail: the ball's last positions as shrinking, fading dots (spacing shows the speed).
  const trail = new THREE.Group();
  trail.name = 'trail';
  const trailDot = new THREE.CircleGeometry(1, 24);
  const trailDots = Array.from({ length: trailLength }, (_, j) => {
    const u = j / trailLength;
    const m = new THREE.Mesh(trailDot, new THREE.MeshBasicMaterial({ color: new THREE.Color(0x2b2d42).lerp(new THREE.Color(0xf3efe6), 0.35 + 0.6 * u) }));
    m.scale.setScalar(0.16 * (1 - 0.7 * u));
    m.position.z = 0.15 - 0.001 * j;
    trail.add(m);
    return m;
  });
  scene.add(trail);
  const ball = new THREE.Mesh(new THREE.CircleGeometry(0.22, 40), new THREE.MeshBasicMaterial({ color: 0x2b2d42 }));
  ball.name = 'ball';
  ball.position.z = 0.2;
  scene.add(ball);
  stage.show(scene, camera);

  const clicks: Click[] = [];
  let motion = timeline(clicks);
  let frame = 0;
  // Frame k sets everything from the motion at k / fps: idempotent, so seeking is exact.
  const show = (k: number) => {
    frame = k;
    const [x, y] = motion.valueAt(k);
    ball.position.x = x;
    ball.position.y = y;
    const [tx, ty] = motion.targetAt(k);
    ring.position.set(tx, ty, 0.1);
    // (Array methods rather than a counted loop: the playground guards those against endless
    // loops per task, and a first frame can share its task with a slow shader compile.)
    trailDots.forEach((m, j) => {
      const [px, py] = motion.valueAt(Math.max(0, k - 1 - j));
      m.position.x = px;
      m.position.y = py;
    });
  };
  const actions = makeStream(() => ({ length: Infinity, at: (k: number) => () => show(k) }), { infinite: true });

  const canvas = stage.canvas;
  const click = (e: PointerEvent) => {
    const r = canvas.getBoundingClientRect();
    const target = planePoint(e.clientX - r.left, e.clientY - r.top, r.width || stage.width, r.height || stage.height);
    // Retarget now: clicks at or after this frame (after seeking back) are replaced by it.
    const kept = clicks.filter((c) => c.frame < frame);
    clicks.length = 0;
    clicks.push(...kept, { frame, target });
    motion = timeline(clicks);
    player.render(); // the current frame again: same ball, new target ring
  };
  canvas.addEventListener('pointerdown', click);

  const player = run(withTime(actions, stage.time), [0]);
  void player.done.then(() => canvas.removeEventListener('pointerdown', click));
  return player;
}
