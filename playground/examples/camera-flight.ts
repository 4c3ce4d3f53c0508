/*
 * Camera flight (beyond the paper). The paper's introduction promises "moving a camera along a
 * Catmull-Rom interpolated path" and "a quaternion-interpolated rotation around an object"; this
 * example does both at once, for the camera itself:
 *
 *   position    = slidingWindow vec3Interp path 'catmullRom'     -- passes through every key point
 *   orientation = slidingWindow quatSlerpShortest keys 'bSpline' -- a C2-smooth spline of rotations
 *   baseWith 480 =>>>= ((loopDropped position >>> bindPosition camera)
 *                       +=+ (loopDropped orientation >>> bindQuaternion camera)) &&& stage.time
 *
 * A B-spline of quaternions, built from nothing but slerp (de Boor's algorithm with `interp` at
 * every level), gives a turn with no kinks where the keys meet: something a keyframe slerp
 * (C0, kinks at every key) cannot. Both closed loops repeat the first points at the end, so the
 * flight loops seamlessly.
 */
import {
  baseWith,
  loopDropped,
  map,
  par,
  qmul,
  quatFromAxisAngle,
  quatSlerpShortest,
  run,
  slidingWindow,
  vec3Interp,
  withTime,
  zip,
  type Quat,
  type Vec3,
} from '@kinema/core';
import { bindPosition, bindQuaternion, curveLine, type Player, type Stage } from '@kinema/webgl';
import * as THREE from 'three';

/** Gallery entry. */
export const meta = {
  title: 'Camera flight',
  description:
    'The camera flies a closed Catmull-Rom path through eight key points while its orientation follows a smooth B-spline of quaternions (slerp at every level, no kinks at the keys), looped: `slidingWindow` with `vec3Interp` and `quatSlerpShortest`.',
};

/** Number of key points around the ring. */
export const keyCount = 8;
const radius = 6;
const heights = [1.6, 3, 1.1, 2.6, 0.9, 3.3, 1.3, 2.2];

const angleOf = (i: number) => (2 * Math.PI * i) / keyCount;

/** The key positions: a wavy ring around the centre. */
export const keyPoints: readonly Vec3[] = heights.map((h, i) => [radius * Math.cos(angleOf(i)), h, radius * Math.sin(angleOf(i))]);

/** The key orientation at key i: heading along the ring, turned towards the centre, pitched down, banked alternately. */
export function keyOrientation(i: number): Quat {
  const a = angleOf(i);
  // Direction of travel (counter-clockwise seen from above) turned 50° towards the centre.
  const tangent: Vec3 = [-Math.sin(a), 0, Math.cos(a)];
  const inward: Vec3 = [-Math.cos(a), 0, -Math.sin(a)];
  const k = THREE.MathUtils.degToRad(50);
  const d: Vec3 = [tangent[0] * Math.cos(k) + inward[0] * Math.sin(k), 0, tangent[2] * Math.cos(k) + inward[2] * Math.sin(k)];
  // A camera looks down -z: the yaw that turns -z onto d.
  const yaw = Math.atan2(-d[0], -d[2]);
  const pitch = THREE.MathUtils.degToRad(-12);
  const bank = THREE.MathUtils.degToRad(i % 2 === 0 ? 14 : -14);
  return qmul(quatFromAxisAngle([0, 1, 0], yaw), qmul(quatFromAxisAngle([1, 0, 0], pitch), quatFromAxisAngle([0, 0, 1], bank)));
}

/** The key orientations. */
export const keyOrientations: readonly Quat[] = Array.from({ length: keyCount }, (_, i) => keyOrientation(i));

/** Closes a key list for a sliding window: [k(n-1), k0, …, k(n-1), k0, k1], so the curve runs k0 → … → k0. */
export function closed<A>(keys: readonly A[]): A[] {
  return [keys[keys.length - 1] as A, ...keys, keys[0] as A, keys[1] as A];
}

/** The camera path: a closed Catmull-Rom through every key point. */
export const position = slidingWindow(vec3Interp, closed(keyPoints), 'catmullRom');

/** The camera orientation: a closed B-spline of quaternions (the shortest-arc slerp keeps q and -q together). */
export const orientation = slidingWindow(quatSlerpShortest, closed(keyOrientations), 'bSpline');

/** 480 steps: 16 s a lap at 30 fps. */
export const base = baseWith(480);

/** Position and orientation per frame, looped (the last frame of a lap equals its first). */
export const flight = loopDropped(zip(position, orientation));

/** Builds the world the camera flies through: a floor, a ring of pillars and a centrepiece. */
function buildWorld(scene: THREE.Scene): void {
  scene.background = new THREE.Color(0x9fc4e8);
  scene.fog = new THREE.Fog(0x9fc4e8, 8, 30);
  scene.add(new THREE.HemisphereLight(0xffffff, 0x6b7f5a, 1.4));
  const sun = new THREE.DirectionalLight(0xfff2dd, 2);
  sun.position.set(5, 10, 3);
  scene.add(sun);
  const floor = new THREE.Mesh(new THREE.CircleGeometry(30, 64), new THREE.MeshStandardMaterial({ color: 0x7c9a6a }));
  floor.rotation.x = -Math.PI / 2;
  scene.add(floor);
  for (let i = 0; i < 24; i++) {
    const a = (2 * Math.PI * i) / 24;
    const r = i % 2 === 0 ? 9 : 3.6;
    const h = 1.5 + ((i * 7) % 5) * 0.6;
    const pillar = new THREE.Mesh(new THREE.BoxGeometry(0.6, h, 0.6), new THREE.MeshStandardMaterial({ color: new THREE.Color().setHSL(i / 24, 0.5, 0.55) }));
    pillar.position.set(r * Math.cos(a), h / 2, r * Math.sin(a));
    scene.add(pillar);
  }
  const centre = new THREE.Mesh(new THREE.IcosahedronGeometry(1.3, 1), new THREE.MeshStandardMaterial({ color: 0xf4f1de, flatShading: true }));
  centre.position.y = 2;
  scene.add(centre);
  // The path itself, as a thin line sampled from the same stream.
  scene.add(curveLine(position, baseWith(400), new THREE.LineBasicMaterial({ color: 0xffffff })));
}

/** Runs the demo; returns the player. */
export default function cameraFlight(stage: Stage): Player {
  const scene = new THREE.Scene();
  buildWorld(scene);
  const camera = new THREE.PerspectiveCamera(60, stage.width / stage.height, 0.05, 100);
  camera.name = 'flying camera';
  stage.show(scene, camera);

  // The bindings write each frame's position and orientation into the camera, in place.
  const fly = par(bindPosition(loopDropped(position), camera), bindQuaternion(loopDropped(orientation), camera));

  stage.plot('height', map(position, (p) => p[1]), base);
  stage.plot('orientation w', map(orientation, (q) => q[0]), base);
  stage.plot('orientation y', map(orientation, (q) => q[2]), base);
  return run(withTime(fly, stage.time), base);
}
