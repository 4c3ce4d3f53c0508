/*
 * Pendulum (beyond the paper). A swing is "from here to there and back": exactly the paper's
 * rock combinator. Easing the base with sineInOut turns the straight line into simple harmonic
 * motion, θ(t) = -A cos(πt), and looping the rock swings forever:
 *
 *   baseWith 60 =>>>= bindRotation (loop (rock (ease (linear (-A) A) sineInOut))) arm &&& stage.time
 *
 * 61 frames per period: at 30 fps about 2 s, the period of a one-metre "seconds pendulum".
 */
import { baseWith, ease, easings, linear, loop, map, numberInterp, rock, run, withTime } from '@kinema/core';
import { bindRotation, type Player, type Stage } from '@kinema/webgl';
import * as THREE from 'three';

/** Gallery entry. */
export const meta = {
  title: 'Pendulum',
  description:
    'A pendulum swinging forever: `rock` goes there and back, `ease` with sineInOut makes the swing harmonic, `loop` repeats it. The plot shows the angle.',
};

/** The amplitude in degrees. */
export const amplitude = 35;

/** 60 steps: 31 frames out, 30 back. */
export const base = baseWith(60);

/** One half swing: -A → A, harmonic. */
export const halfSwing = ease(linear(numberInterp, -amplitude, amplitude), easings.sineInOut);

/** The angle per frame, forever. */
export const angle = loop(rock(halfSwing));

/** The rod length in world units. */
export const rodLength = 3;

/** Where the bob is for an angle in degrees, the pivot at (0, 0). */
export function bobPosition(degrees: number): [number, number] {
  const a = THREE.MathUtils.degToRad(degrees);
  return [rodLength * Math.sin(a), -rodLength * Math.cos(a)];
}

/** Runs the demo; returns the player. */
export default function pendulum(stage: Stage): Player {
  const scene = new THREE.Scene();
  scene.background = new THREE.Color(0xf2efe9);
  scene.add(new THREE.HemisphereLight(0xffffff, 0x8a8070, 1.5));
  const light = new THREE.DirectionalLight(0xffffff, 1.5);
  light.position.set(2, 4, 5);
  scene.add(light);
  const camera = new THREE.PerspectiveCamera(40, stage.width / stage.height, 0.1, 100);
  camera.position.set(0, -1.2, 9);
  camera.lookAt(0, -1.4, 0);

  const beam = new THREE.Mesh(new THREE.BoxGeometry(3, 0.15, 0.4), new THREE.MeshStandardMaterial({ color: 0x5b4636 }));
  beam.position.y = 0.1;
  scene.add(beam);
  // The arc the bob sweeps, for reference.
  const arc = new THREE.BufferGeometry().setFromPoints(
    Array.from({ length: 41 }, (_, i) => {
      const [x, y] = bobPosition(-amplitude + (2 * amplitude * i) / 40);
      return new THREE.Vector3(x, y, -0.2);
    }),
  );
  scene.add(new THREE.Line(arc, new THREE.LineBasicMaterial({ color: 0xb8b0a2 })));

  const arm = new THREE.Group();
  arm.name = 'arm';
  const rod = new THREE.Mesh(new THREE.CylinderGeometry(0.03, 0.03, rodLength, 8), new THREE.MeshStandardMaterial({ color: 0x333333 }));
  rod.position.y = -rodLength / 2;
  const bob = new THREE.Mesh(new THREE.SphereGeometry(0.35, 32, 16), new THREE.MeshStandardMaterial({ color: 0xc0392b, metalness: 0.3, roughness: 0.35 }));
  bob.position.y = -rodLength;
  arm.add(rod, bob);
  scene.add(arm);
  stage.show(scene, camera);

  // Swinging is one rotation about the pivot (Euler angles in radians), written for each frame.
  const swing = bindRotation(map(angle, (degrees) => [0, 0, THREE.MathUtils.degToRad(degrees)] as const), arm);
  stage.plot('angle', rock(halfSwing), base);
  return run(withTime(swing, stage.time), base);
}
