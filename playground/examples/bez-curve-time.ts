/*
 * BezCurveTime.hs (§3.3): the BezCurve curves, one triple of points per frame, 200 ms apart.
 *
 *   baseWith 20
 *     =>>>=
 *       ((((bezier c1 c2 c3 c4) +++ (bSpline c1 c2 c3 c4)) +++ (catmullRom c1 c2 c3 c4))
 *        >>> (tie . pair (tie . pair rpRed rpYel) rpBlu))
 *       &&& (constant FakeTime)
 *     where rpc c v = do color c; rp v
 *           rpRed = rpc (Color3 1 0 0); rpYel = rpc (Color3 1 1 0); rpBlu = rpc (Color3 0 0 1)
 *
 * The paper's FakeTime waits 200 ms between frames. Here the stage's frame-loop time plays the
 * frames; the host reads the optional `fps` export of an example module and passes it as
 * `StageOptions.time.fps` (default 30), so `fps = 5` gives the paper's 200 ms per frame.
 *
 * The paper never clears, so points accumulate. To keep every frame exact under seeking, each
 * curve's points are written into its geometry up front and frame k shows points 0..k with a
 * draw range: frame k's action sets the same state whatever frame ran before.
 */
import {
  baseWith,
  bezier,
  bSpline,
  catmullRom,
  integerInterp,
  linear,
  map,
  run,
  vec3Interp,
  withTime,
  zip,
  type Action,
  type ActionStream,
  type Stream,
  type Vec3,
} from '@kinema/core';
import { curveGeometry, type Player, type Stage } from '@kinema/webgl';
import * as THREE from 'three';

/** Gallery entry. */
export const meta = {
  title: 'BezCurveTime',
  description:
    'The three BezCurve curves drawn one triple of points per frame, 200 ms apart (red Bézier, yellow B-spline, blue Catmull-Rom): the same streams tied to a frame-loop time instead of `instantaneous`.',
  paper: 'BezCurveTime.hs',
};

/** Frames per second: 5, the paper's 200 ms FakeTime delay (read by the host). */
export const fps = 5;

/** Twenty steps: 21 frames. */
export const steps = 20;
/** `baseWith 20`. */
export const base = baseWith(steps);

export const c1: Vec3 = [-4, -4, 0];
export const c2: Vec3 = [-2, 4, 0];
export const c3: Vec3 = [2, -4, 0];
export const c4: Vec3 = [4, 4, 0];

/** The three curves. */
export const bez = bezier(vec3Interp, c1, c2, c3, c4);
export const bsp = bSpline(vec3Interp, c1, c2, c3, c4);
export const cr = catmullRom(vec3Interp, c1, c2, c3, c4);

/** `(bezier +++ bSpline) +++ catmullRom`, as in BezCurve. */
export const triples = zip(zip(bez, bsp), cr);

/** The frame number 0..20 as a stream, so each point knows its slot in the geometry. */
export const slot = linear(integerInterp, 0, steps);

/** The paper's colours. */
export const red = 0xff0000;
export const yellow = 0xffff00;
export const blue = 0x0000ff;

/** What `rpc c` draws into: one points object per colour. */
export interface PointsTarget {
  /** Writes vertex `v` in slot `i` and shows slots 0..i. */
  vertex(i: number, v: Vec3): void;
}

/** The frame actions: frame k draws the k-th triple (`tie . pair (tie . pair rpRed rpYel) rpBlu`). */
export function frameActions(rpRed: PointsTarget, rpYel: PointsTarget, rpBlu: PointsTarget): ActionStream {
  return map(zip(slot, triples), ([i, [[vBez, vBsp], vCr]]): Action => () => {
    rpRed.vertex(i, vBez);
    rpYel.vertex(i, vBsp);
    rpBlu.vertex(i, vCr);
  });
}

/** A points object of one colour, pre-filled with its whole curve and revealed with a draw range. */
function colouredPoints(color: number, curve: Stream<Vec3>): PointsTarget & { points: THREE.Points } {
  const geometry = curveGeometry(curve, base);
  const positions = (geometry.getAttribute('position') as THREE.BufferAttribute).array as Float32Array;
  geometry.setDrawRange(0, 0);
  const points = new THREE.Points(geometry, new THREE.PointsMaterial({ color, size: 5, sizeAttenuation: false }));
  return {
    points,
    vertex(i, v) {
      positions.set(v, i * 3); // the paper's `vertex v` (the same value the pre-fill wrote)
      (geometry.getAttribute('position') as THREE.BufferAttribute).needsUpdate = true;
      geometry.setDrawRange(0, i + 1);
    },
  };
}

/** Runs the demo on the stage's frame-loop time; returns the player. */
export default function bezCurveTime(stage: Stage): Player {
  const scene = new THREE.Scene();
  scene.background = new THREE.Color(0x000000);
  const aspect = stage.width / stage.height;
  const halfH = Math.max(5, 5 / aspect);
  const camera = new THREE.OrthographicCamera(-halfH * aspect, halfH * aspect, halfH, -halfH, 0.1, 100);
  camera.position.set(0, 0, 10);

  const rpRed = colouredPoints(red, bez);
  const rpYel = colouredPoints(yellow, bsp);
  const rpBlu = colouredPoints(blue, cr);
  rpRed.points.name = 'bezier';
  rpYel.points.name = 'bSpline';
  rpBlu.points.name = 'catmullRom';
  scene.add(rpRed.points, rpYel.points, rpBlu.points);
  stage.show(scene, camera);

  stage.plot('bezier y', map(triples, (p) => p[0][0][1]), base);
  return run(withTime(frameActions(rpRed, rpYel, rpBlu), stage.time), base);
}
