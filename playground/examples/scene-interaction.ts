/*
 * SceneInteraction.hs (§3.6): Scene's animation, unchanged, plus dragging the pointer in X
 * changes the background colour.
 *
 *   -- the animation is exactly Scene.hs's:
 *   infD (((linear 0 360) >>> displayInt) +=+ ((>><<) ((linear 45 90) >>> setView))) &&& (constant cb)
 *   -- the background lives in an ordinary IORef, written by the mouse callbacks
 *
 * The paper's point: values that follow no predetermined interpolation (what the user does)
 * stay outside Motion, in an ordinary variable, handled "the normal way". Here that is a
 * `let` and two pointer listeners; the frames the stream produces are the same as Scene's.
 */
import { baseWith, linear, loopDropped, map, numberInterp, par, rock, run, vec3Interp, withTime, zip, type Vec3 } from '@kinema/core';
import type { Player, Stage } from '@kinema/webgl';
import * as THREE from 'three';

/** Gallery entry. */
export const meta = {
  title: 'SceneInteraction',
  description:
    'Scene’s turning, zooming blocks; press and drag across the canvas to change the background colour. The colour is an ordinary variable outside the stream, so the animation frames stay exactly those of Scene.',
  paper: 'SceneInteraction.hs',
};

// The animation: the same lines as scene.ts (each example is one self-contained file).
/** `baseWith 180`, as Scene (the paper: `baseWith 30`; see scene.ts). */
export const base = baseWith(180);
/** The turn in degrees. */
export const rotation = linear(numberInterp, 0, 360);
/** The field of view, there and back. */
export const zoom = rock(linear(numberInterp, 45, 90));
/** `[degrees, fovy]` per frame, looped. */
export const values = loopDropped(zip(rotation, zoom));
/** Scene's action stream. */
export function sceneActions(displayInt: (degrees: number) => void, setView: (fovy: number) => void) {
  return loopDropped(
    par(
      map(linear(numberInterp, 0, 360), (a) => () => displayInt(a)),
      rock(map(linear(numberInterp, 45, 90), (f) => () => setView(f))),
    ),
  );
}

/** The background at the left edge and at the right edge (sRGB, 0..1). */
export const leftColour: Vec3 = [0.08, 0.1, 0.16];
export const rightColour: Vec3 = [0.95, 0.78, 0.45];

/** The background for pointer position `x` on a canvas `width` wide: proportional to x / width, clamped to [0, 1]. */
export function backgroundFor(x: number, width: number): [number, number, number] {
  if (!(width > 0)) throw new RangeError(`backgroundFor: width must be > 0, got ${String(width)}`);
  const t = Math.min(1, Math.max(0, x / width));
  const [r, g, b] = vec3Interp.interp(t, leftColour, rightColour);
  return [r, g, b];
}

/** Builds the same scene as Scene. */
function buildScene(): { scene: THREE.Scene; turntable: THREE.Group } {
  const scene = new THREE.Scene();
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

/** Runs the demo; returns the player. The pointer listeners go away when the player is disposed. */
export default function sceneInteraction(stage: Stage): Player {
  const { scene, turntable } = buildScene();
  const camera = new THREE.PerspectiveCamera(45, stage.width / stage.height, 0.1, 100);
  camera.position.set(0, 3, 7);
  camera.lookAt(0, 0.5, 0);
  stage.show(scene, camera);

  // The IORef: an ordinary variable, written by the pointer, read by nothing in the stream.
  const background = new THREE.Color();
  const setBackground = (x: number) => {
    const [r, g, b] = backgroundFor(x, stage.canvas.getBoundingClientRect().width || stage.width);
    background.setRGB(r, g, b, THREE.SRGBColorSpace);
    stage.render(); // redraw now, also while paused; no frame action runs
  };
  background.setRGB(...backgroundFor(0, 1), THREE.SRGBColorSpace);
  scene.background = background;

  let dragging = false;
  const canvas = stage.canvas;
  const touchAction = canvas.style.touchAction;
  canvas.style.touchAction = 'none'; // a touch drag changes the colour instead of scrolling the page
  const xOf = (e: PointerEvent) => e.clientX - canvas.getBoundingClientRect().left;
  const down = (e: PointerEvent) => {
    dragging = true;
    canvas.setPointerCapture(e.pointerId); // keep receiving moves when the pointer leaves the canvas
    setBackground(xOf(e));
  };
  const move = (e: PointerEvent) => {
    if (dragging) setBackground(xOf(e));
  };
  const up = () => {
    dragging = false;
  };
  canvas.addEventListener('pointerdown', down);
  canvas.addEventListener('pointermove', move);
  canvas.addEventListener('pointerup', up);
  canvas.addEventListener('pointercancel', up);

  const displayInt = (degrees: number) => {
    turntable.rotation.y = THREE.MathUtils.degToRad(degrees);
  };
  const setView = (fovy: number) => {
    camera.fov = fovy;
    camera.updateProjectionMatrix();
  };
  stage.plot('rotation', rotation, base);
  stage.plot('fovy', zoom, base);
  const player = run(withTime(sceneActions(displayInt, setView), stage.time), base);
  void player.done.then(() => {
    canvas.removeEventListener('pointerdown', down);
    canvas.removeEventListener('pointermove', move);
    canvas.removeEventListener('pointerup', up);
    canvas.removeEventListener('pointercancel', up);
    canvas.style.touchAction = touchAction;
  });
  return player;
}
