// A small Kinema program written against the published API (dist builds), as a user would:
// a box turning a full circle and bobbing, 60 frames per cycle, looped.
import { baseWith, linear, loopDropped, map, numberInterp, run, withTime } from '@kinema/core';
import { createStage } from '@kinema/webgl';
import * as THREE from 'three';

/** Mounts the spinner on `canvas` with its own stage and player; returns both. */
export function mountSpinner(canvas, color) {
  const stage = createStage(canvas, { width: 320, height: 200, pixelRatio: 1, time: { fps: 30, repeat: true } });
  const scene = new THREE.Scene();
  scene.background = new THREE.Color(0x101820);
  const camera = new THREE.PerspectiveCamera(45, stage.width / stage.height, 0.1, 100);
  camera.position.set(0, 1.5, 5);
  camera.lookAt(0, 0, 0);
  const box = new THREE.Mesh(new THREE.BoxGeometry(1.4, 1.4, 1.4), new THREE.MeshNormalMaterial());
  const marker = new THREE.Mesh(new THREE.SphereGeometry(0.2, 16, 8), new THREE.MeshBasicMaterial({ color }));
  scene.add(box, marker);
  stage.show(scene, camera);

  // Frame k sets everything from its angle alone, so seeking to k shows frame k exactly.
  const actions = map(linear(numberInterp, 0, 2 * Math.PI), (a) => () => {
    box.rotation.set(0.4, a, 0);
    marker.position.set(1.8, 1.2 * Math.sin(a), 0);
  });
  const player = run(withTime(loopDropped(actions), stage.time), baseWith(60));
  return { stage, player };
}
