/*
 * SceneQ.hs (§3.5): smooth rotations of a model along a sliding-window B-spline of quaternions.
 *
 *   (baseWith 100)
 *     =>>>= ((buildSlidingWindow [a, b, c, d, e, f, g] displayInt) &&& (constant cb))
 *     where a = Quat (1, 0, 0, 0)
 *           b = Quat (halfPi, 0, 0, 1); c = Quat (halfPi, 1, 0, 0); d = Quat (halfPi, 0, 1, 0)
 *           e = Quat (halfPi, 1, 1, 0); f = Quat (halfPi, 0, 1, 1); g = Quat (halfPi, 1, 0, 1)
 *           halfPi = 3.14159 / 2
 *
 *   qRotate (Quat (w, x, y, z)) = rotate (degOfRad w) (Vector3 x y z)
 *
 * The demo mixes two conventions, and this port keeps both literally: `a` is the identity
 * quaternion, but `b`..`g` are written as (angle, axis); the slerp (which normalises) blends them
 * as quaternions, and `qRotate` then reads each result as "turn by w radians about (x, y, z)".
 * The model therefore turns by about 45–53°, not 90°. 101 frames. The paper plays them once
 * and holds the last; the playground's loop box is on by default, so there they play again from
 * the start (the jump back to `a` included). Turn loop off to hold the last frame.
 */
import { baseWith, map, quatFromAxisAngle, quatSlerp, run, slidingWindow, withTime, type Quat } from '@kinema/core';
import { bindQuaternion, type Player, type Stage } from '@kinema/webgl';
import * as THREE from 'three';

/** Gallery entry. */
export const meta = {
  title: 'SceneQ',
  description:
    'A model turning smoothly through six orientations along a sliding-window B-spline of quaternions blended by slerp: `slidingWindow` with the `quatSlerp` dictionary, 101 frames, replayed while loop is on (held at the end with loop off).',
  paper: 'SceneQ.hs',
};

/** `3.14159 / 2`, as the paper writes it (not π/2). */
export const halfPi = 3.14159 / 2;

/** The seven control points a..g. */
export const points: readonly Quat[] = [
  [1, 0, 0, 0],
  [halfPi, 0, 0, 1],
  [halfPi, 1, 0, 0],
  [halfPi, 0, 1, 0],
  [halfPi, 1, 1, 0],
  [halfPi, 0, 1, 1],
  [halfPi, 1, 0, 1],
];

/** `baseWith 100`: 101 frames. */
export const base = baseWith(100);

/** `buildSlidingWindow [a..g]` without the action: 4 B-spline windows (25/25/25/26 frames). */
export const orientation = slidingWindow(quatSlerp, points);

/** `qRotate`'s reading of a quaternion: angle `w` in radians about the axis `(x, y, z)` (unit; zero axis → no turn). */
export function qRotateAxisAngle(q: Quat): { axis: [number, number, number]; angle: number } {
  const [w, x, y, z] = q;
  const n = Math.hypot(x, y, z);
  if (n === 0) return { axis: [1, 0, 0], angle: 0 };
  return { axis: [x / n, y / n, z / n], angle: w };
}

/** `qRotate` as a proper rotation quaternion `[w, x, y, z]`, ready for `bindQuaternion`. */
export function qRotate(q: Quat): Quat {
  const { axis, angle } = qRotateAxisAngle(q);
  return quatFromAxisAngle(axis, angle);
}

/** Builds the model: a torus knot with coloured axes, so every turn is visible. */
function buildModel(): THREE.Group {
  const model = new THREE.Group();
  model.name = 'model';
  model.add(new THREE.Mesh(new THREE.TorusKnotGeometry(0.9, 0.28, 160, 20), new THREE.MeshStandardMaterial({ color: 0xf0b429, roughness: 0.4 })));
  const axis = (color: number, dir: THREE.Vector3) => {
    const arrow = new THREE.ArrowHelper(dir, new THREE.Vector3(), 2, color, 0.3, 0.15);
    model.add(arrow);
  };
  axis(0xe63946, new THREE.Vector3(1, 0, 0));
  axis(0x2a9d8f, new THREE.Vector3(0, 1, 0));
  axis(0x457b9d, new THREE.Vector3(0, 0, 1));
  return model;
}

/** Runs the demo; returns the player. */
export default function sceneQ(stage: Stage): Player {
  const scene = new THREE.Scene();
  scene.background = new THREE.Color(0x14181f);
  scene.add(new THREE.HemisphereLight(0xffffff, 0x303040, 1.3));
  const light = new THREE.DirectionalLight(0xffffff, 2);
  light.position.set(2, 4, 3);
  scene.add(light);
  const model = buildModel();
  scene.add(model);
  const camera = new THREE.PerspectiveCamera(45, stage.width / stage.height, 0.1, 100);
  camera.position.set(0, 1.5, 7);
  camera.lookAt(0, 0, 0);
  stage.show(scene, camera);

  // `displayInt` = qRotate, then draw: each frame writes the model's rotation in place.
  const displayInt = bindQuaternion(map(orientation, qRotate), model);

  stage.plot('angle (degrees)', map(orientation, (q) => THREE.MathUtils.radToDeg(qRotateAxisAngle(q).angle)), base);
  return run(withTime(displayInt, stage.time), base);
}
