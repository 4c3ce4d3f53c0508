/*
 * Constant-speed flight (beyond the paper). A paper plane flies a closed centripetal
 * Catmull-Rom loop (three.js's default curve: no cusps, no loops within a segment) at constant
 * speed, always facing forward:
 *
 *   path     = slidingWindow vec3Interp keys 'catmullRom' { alpha: 0.5, closed: true }
 *   even     = constantSpeed path vec3Interp               -- equal frames, equal distances
 *   facing   = pathRotation even                           -- rotation-minimising, no flip
 *   baseWith 360 =>>>= loopDropped (bindAlongPath …) &&& stage.time
 *
 * The keys are spaced unevenly (short hops and long legs), so the path's own parameter would race
 * along the long legs and crawl through the hops; `constantSpeed` evens that out. The loop climbs
 * almost vertically through one key, where a `lookAt` with a fixed up vector would spin the plane
 * round; the rotation-minimising frame goes straight through.
 */
import { baseWith, constantSpeed, loopDropped, map, pathRotation, run, slidingWindow, vec3Interp, withTime, type Vec3 } from '@kinema/core';
import { bindAlongPath, curveLine, type Player, type Stage } from '@kinema/webgl';
import * as THREE from 'three';

/** Gallery entry. */
export const meta = {
  title: 'Constant-speed flight',
  description:
    'A paper plane flies a closed centripetal Catmull-Rom loop at constant speed, facing along the tangent with a rotation-minimising frame (no flip at the vertical climb): `slidingWindow` with `{ alpha: 0.5, closed: true }`, `constantSpeed`, `pathRotation`.',
};

/** The key points: uneven hops and legs, with a near-vertical climb between keys 3 and 4. */
export const keys: readonly Vec3[] = [
  [-5, 1, 2],
  [-2, 1.2, 4],
  [-1.2, 1.3, 4.3],
  [2, 1, 3],
  [2.3, 5.5, 2.6],
  [4.5, 3.5, -1],
  [0, 2, -4.5],
  [-4, 1.5, -2],
];

/** The loop through the keys: closed, centripetal. */
export const path = slidingWindow(vec3Interp, keys, 'catmullRom', { alpha: 0.5, closed: true });

/** The same loop at constant speed (tolerance 1e-6 in world units). */
export const even = constantSpeed(path, vec3Interp, { tolerance: 1e-6 });

/** The plane's orientation along the even loop: +Z forward, rotation-minimising from +Y. */
export const facing = pathRotation(even);

/** 360 steps: 12 s a lap at 30 fps (the last frame of a lap equals the first). */
export const base = baseWith(360);

/** A paper plane pointing along +Z. */
function plane(): THREE.Mesh {
  const g = new THREE.BufferGeometry();
  // nose, left wing tip, tail, right wing tip, and a keel below the tail.
  const v = new Float32Array([0, 0, 0.9, -0.6, 0, -0.5, 0, 0.05, -0.4, 0.6, 0, -0.5, 0, -0.25, -0.45]);
  g.setAttribute('position', new THREE.BufferAttribute(v, 3));
  g.setIndex([0, 1, 2, 0, 2, 3, 0, 4, 2]);
  g.computeVertexNormals();
  return new THREE.Mesh(g, new THREE.MeshStandardMaterial({ color: 0xff7a3d, side: THREE.DoubleSide, flatShading: true }));
}

/** Runs the demo; returns the player. */
export default function constantSpeedFlight(stage: Stage): Player {
  const scene = new THREE.Scene();
  scene.background = new THREE.Color(0x1d2433);
  scene.add(new THREE.HemisphereLight(0xe8f0ff, 0x30283a, 1.6));
  const sun = new THREE.DirectionalLight(0xffffff, 1.8);
  sun.position.set(3, 8, 5);
  scene.add(sun);
  const grid = new THREE.GridHelper(14, 14, 0x56607a, 0x3a4258);
  scene.add(grid);
  // The loop, sampled from the same stream, and a marker every 1/24 of its length: evenly spaced.
  scene.add(curveLine(path, baseWith(400), new THREE.LineBasicMaterial({ color: 0x9fb4ff })));
  const marker = new THREE.SphereGeometry(0.07, 8, 6);
  const markerMaterial = new THREE.MeshBasicMaterial({ color: 0xffe08a });
  for (let i = 0; i < 24; i++) {
    const p = even.point?.(i / 24) as Vec3;
    const m = new THREE.Mesh(marker, markerMaterial);
    m.position.set(p[0], p[1], p[2]);
    scene.add(m);
  }
  for (const k of keys) {
    const m = new THREE.Mesh(new THREE.BoxGeometry(0.18, 0.18, 0.18), new THREE.MeshBasicMaterial({ color: 0xffffff }));
    m.position.set(k[0], k[1], k[2]);
    scene.add(m);
  }
  const flyer = plane();
  flyer.name = 'paper plane';
  scene.add(flyer);
  const camera = new THREE.PerspectiveCamera(50, stage.width / stage.height, 0.1, 100);
  camera.position.set(0, 9, 12);
  camera.lookAt(0, 2, 0);
  stage.show(scene, camera);

  stage.plot('height', map(even, (p) => p[1]), base);
  stage.plot('facing w', map(facing, (q) => q[0]), base);
  return run(withTime(loopDropped(bindAlongPath(path, flyer, { constantSpeed: 1e-6 })), stage.time), base);
}
