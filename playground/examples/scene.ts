/*
 * Scene.hs (§3.4): a small 3-D scene turning while the camera zooms in and out, forever.
 *
 *   autoMkCallbackT $ \cb ->
 *     (baseWith 30)
 *       =>>>=
 *         (infD (((linear (0 :: GLfloat) 360) >>> displayInt)
 *                +=+
 *                ((>><<) ((linear (45 :: GLdouble) 90) >>> setView)))
 *          &&& (constant cb))
 *
 * `infD` is `loopDropped`, `+=+` is `par`, `(>><<)` is `rock`. `displayInt angle` turns the
 * scene, `setView fovy` sets the perspective camera: neither keeps any state of its own, the
 * stream hands each frame its values.
 *
 * The base is the one change: the paper's `baseWith 30` turns the scene a full circle in 30
 * frames, one second at the stage's 30 fps (the paper's timer rate is unknown), too fast to
 * follow the blocks. The same streams on `baseWith 180` make the same turn and zoom in 6 s, 2° a
 * frame. One cycle is 180 frames (frame 180 is frame 0 again).
 */
import { baseWith, linear, loopDropped, map, numberInterp, par, rock, run, withTime, zip } from '@kinema/core';
import type { Player, Stage } from '@kinema/webgl';
import * as THREE from 'three';

/** Gallery entry. */
export const meta = {
  title: 'Scene',
  description:
    'A few coloured blocks turning a full circle while the camera’s field of view goes 45° → 90° → 45°, looped: `par` runs the turn and the zoom together, `rock` goes there and back, `loopDropped` cycles every 180 frames (6 s).',
  paper: 'Scene.hs',
};

/** `baseWith 180` (the paper: `baseWith 30`): 181 parameters, 180 frames per cycle once `loopDropped` drops the last. */
export const base = baseWith(180);

/** The turn in degrees: 0, 2, …, 360. */
export const rotation = linear(numberInterp, 0, 360);

/** The field of view in degrees: 45 → 90 on even frames, back down on odd ones (`rock`). */
export const zoom = rock(linear(numberInterp, 45, 90));

/** Both values per frame, looped exactly as the actions below: `[degrees, fovy]`. */
export const values = loopDropped(zip(rotation, zoom));

/** The paper's stream: `infD ((linear 0 360 >>> displayInt) +=+ rock (linear 45 90 >>> setView))`. */
export function sceneActions(displayInt: (degrees: number) => void, setView: (fovy: number) => void) {
  return loopDropped(
    par(
      map(linear(numberInterp, 0, 360), (a) => () => displayInt(a)),
      rock(map(linear(numberInterp, 45, 90), (f) => () => setView(f))),
    ),
  );
}

/** Builds the little scene: a turntable of coloured blocks and two lights. */
export function buildScene(): { scene: THREE.Scene; turntable: THREE.Group } {
  const scene = new THREE.Scene();
  scene.background = new THREE.Color(0x1b1f2a);
  const turntable = new THREE.Group();
  turntable.name = 'turntable';
  const colours = [0xe4572e, 0x29335c, 0xf3a712, 0x669bbc, 0xa8c686];
  colours.forEach((color, i) => {
    const angle = (i / colours.length) * Math.PI * 2;
    const block = new THREE.Mesh(new THREE.BoxGeometry(0.8, 0.5 + 0.3 * i, 0.8), new THREE.MeshStandardMaterial({ color, roughness: 0.6 }));
    block.position.set(Math.cos(angle) * 1.6, (0.5 + 0.3 * i) / 2, Math.sin(angle) * 1.6);
    turntable.add(block);
  });
  const floor = new THREE.Mesh(new THREE.CylinderGeometry(2.6, 2.6, 0.1, 48), new THREE.MeshStandardMaterial({ color: 0xd8dbe2 }));
  floor.position.y = -0.05;
  turntable.add(floor);
  const knot = new THREE.Mesh(new THREE.TorusKnotGeometry(0.45, 0.15, 96, 12), new THREE.MeshStandardMaterial({ color: 0xffffff, metalness: 0.2, roughness: 0.3 }));
  knot.position.y = 0.9;
  turntable.add(knot);
  scene.add(turntable);
  scene.add(new THREE.HemisphereLight(0xffffff, 0x404050, 1.2));
  const sun = new THREE.DirectionalLight(0xffffff, 2);
  sun.position.set(3, 5, 2);
  scene.add(sun);
  return { scene, turntable };
}

/** Runs the demo; returns the player. */
export default function sceneDemo(stage: Stage): Player {
  const { scene, turntable } = buildScene();
  const camera = new THREE.PerspectiveCamera(45, stage.width / stage.height, 0.1, 100);
  camera.position.set(0, 3, 7);
  camera.lookAt(0, 0.5, 0);
  stage.show(scene, camera);

  const displayInt = (degrees: number) => {
    turntable.rotation.y = THREE.MathUtils.degToRad(degrees);
  };
  const setView = (fovy: number) => {
    camera.fov = fovy;
    camera.updateProjectionMatrix();
  };

  stage.plot('rotation', rotation, base);
  stage.plot('fovy', zoom, base);
  return run(withTime(sceneActions(displayInt, setView), stage.time), base);
}
