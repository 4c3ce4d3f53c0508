/*
 * Choreography (beyond the paper): the motion vocabulary of GSAP, Motion and the Web Animations
 * API on Kinema's streams. A 5 × 8 grid of blocks drops in with a bounce, turns, changes colour
 * and lifts off again, each block on its own score:
 *
 *   drop   = clip (keyframes [4 ease-in, 0 @ 60% ease-out, 0.5 @ 80% ease-in, 0]) 1.2 s
 *   turn   = clip (keyframes quatSlerp [0°, 90° overshooting, 180°]) 1.4 s
 *   colour = clip (keyframes oklabInterp [blue, orange linear(…), blue]) 1.4 s
 *   score: label 'drop' 0, 'turn' 2.4, 'lift' 4.4; drop at 'drop+=<stagger from the centre>',
 *          turn at 'turn+=<stagger from the end>', colour at '<', lift at 'lift+=<stagger from the edges>'
 *   clipTimes score 30 =>>>= loopDropped (all blocks' bindings in parallel) &&& stage.time
 *
 * Every value is a pure function of time (`score.point(t)`), so frame k shows time k / 30 exactly.
 */
import {
  clip,
  clipTimes,
  cssEasing,
  keyframes,
  loopDropped,
  map,
  numberInterp,
  oklabInterp,
  par,
  quatFromAxisAngle,
  quatSlerp,
  run,
  score,
  stagger,
  withTime,
  type Quat,
  type Rgba,
  type Score,
} from '@kinema/core';
import { bindColor, bindPosition, bindQuaternion, type Player, type Stage } from '@kinema/webgl';
import * as THREE from 'three';

/** Gallery entry. */
export const meta = {
  title: 'Choreography',
  description:
    'Keyframes with CSS easings (`keyframes`, `cssEasing`), clips placed on a score with labels and GSAP positions (`score`, `clip`), and grid staggers from the centre, the end and the edges (`stagger`): a grid of blocks drops, turns and lifts off.',
};

/** The grid: `rows` × `cols` blocks. */
export const rows = 5;
export const cols = 8;
export const count = rows * cols;
/** Frames per second the example is meant to play at. */
export const fps = 30;

/** Label times (seconds). */
export const labels = { drop: 0, turn: 2.4, lift: 4.4 } as const;

/** Heights: hovering at `high`, resting at 0. */
export const high = 4;

/** The drop: falls (ease-in), lands at 60 %, bounces to 0.5 at 80 % and settles. */
export const drop = clip(
  keyframes(numberInterp, [
    { value: high, ease: cssEasing('ease-in') },
    { at: 0.6, value: 0, ease: cssEasing('ease-out') },
    { at: 0.8, value: 0.5, ease: cssEasing('ease-in') },
    { value: 0 },
  ]),
  1.2,
);

/** The lift: back up to `high`, overshooting a little (a cubic-bezier above 1). */
export const lift = clip(keyframes(numberInterp, [{ value: 0, ease: cssEasing('cubic-bezier(0.3, 0, 0.4, 1.4)') }, { value: high }]), 1);

const identity: Quat = [1, 0, 0, 0];
/** A half turn about y in two quarter turns, the first overshooting (a back-out curve). */
export const turn = clip(
  keyframes(quatSlerp, [
    { value: identity, ease: cssEasing('cubic-bezier(0.34, 1.56, 0.64, 1)') },
    { at: 0.45, value: quatFromAxisAngle([0, 1, 0], Math.PI / 2), ease: cssEasing('ease-in-out') },
    { value: quatFromAxisAngle([0, 1, 0], Math.PI) },
  ]),
  1.4,
);

export const blue: Rgba = [0.22, 0.4, 0.85, 1];
export const orange: Rgba = [1, 0.6, 0.2, 1];
/** Blue to orange and back, in OKLab, the way out shaped by a CSS `linear()` easing. */
export const colour = clip(
  keyframes(oklabInterp, [{ value: blue, ease: cssEasing('linear(0, 0.7 30%, 0.9 60%, 1)') }, { at: 0.4, value: orange, ease: cssEasing('ease-in') }, { value: blue }]),
  1.4,
);

/** Stagger delays: the drop from the centre, the turn from the end, the lift from the edges. */
export const dropDelays = stagger(count, { amount: 0.9, grid: [rows, cols], from: 'center' });
export const turnDelays = stagger(count, { each: 0.08, grid: [rows, cols], from: 'end', axis: 'x' });
export const liftDelays = stagger(count, { amount: 0.8, grid: [rows, cols], from: 'edges', ease: cssEasing('ease-in') });

/** The value of one block at a time: its height, rotation and colour. */
export type BlockState = { readonly y: number; readonly turn: Quat; readonly colour: Rgba };

/** Block i's score: labels, then each clip at a GSAP position relative to a label. */
export function blockScore(i: number): Score<BlockState> {
  return score()
    .label('drop', labels.drop)
    .label('turn', labels.turn)
    .label('lift', labels.lift)
    .add('y', drop, `drop+=${dropDelays[i] as number}`)
    .add('turn', turn, `turn+=${turnDelays[i] as number}`)
    .add('colour', colour, '<')
    .add('y', lift, `lift+=${liftDelays[i] as number}`)
    .build();
}

/** Every block's score lasts until the last lift has landed. */
export const duration = Math.max(...Array.from({ length: count }, (_, i) => blockScore(i).duration));
/** Frame times: k / 30 s, the last one the end. */
export const times = clipTimes(duration, fps);

/** Where block i sits on the floor (x, z). */
export function cell(i: number): readonly [number, number] {
  return [(i % cols) - (cols - 1) / 2, Math.floor(i / cols) - (rows - 1) / 2];
}

/** Runs the demo; returns the player. */
export default function choreography(stage: Stage): Player {
  const scene = new THREE.Scene();
  scene.background = new THREE.Color(0x101319);
  scene.add(new THREE.HemisphereLight(0xffffff, 0x1c2028, 1.3));
  const sun = new THREE.DirectionalLight(0xffffff, 1.9);
  sun.position.set(5, 9, 7);
  scene.add(sun);
  const floor = new THREE.Mesh(new THREE.PlaneGeometry(cols + 2, rows + 2), new THREE.MeshStandardMaterial({ color: 0x262b35, roughness: 0.9 }));
  floor.rotation.x = -Math.PI / 2;
  scene.add(floor);
  const camera = new THREE.PerspectiveCamera(40, stage.width / stage.height, 0.1, 100);
  camera.position.set(6, 9, 11);
  camera.lookAt(0, 1, 0);

  const geometry = new THREE.BoxGeometry(0.7, 0.7, 0.7).translate(0, 0.35, 0);
  const actions = Array.from({ length: count }, (_, i) => {
    const block = new THREE.Mesh(geometry, new THREE.MeshStandardMaterial({ roughness: 0.45 }));
    block.name = `block${i}`;
    scene.add(block);
    const s = blockScore(i);
    const [x, z] = cell(i);
    return par(
      par(bindPosition(map(s.track('y'), (y) => [x, y, z] as const), block), bindQuaternion(s.track('turn'), block)),
      bindColor(s.track('colour'), (block.material as THREE.MeshStandardMaterial).color),
    );
  }).reduce((a, b) => par(a, b));
  stage.show(scene, camera);

  stage.plot('centre block height', map(blockScore(19).track('y'), (y) => y), times);
  stage.plot('corner block height', map(blockScore(0).track('y'), (y) => y), times);
  // The first and last frames are equal (hovering, blue, a half turn looks like none), so the loop drops one.
  return run(withTime(loopDropped(actions), stage.time), times);
}
