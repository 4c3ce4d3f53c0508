/*
 * Stagger (beyond the paper). A hundred columns rise in a ripple from the centre, then fall
 * back. Each column's motion is the same eased stream fed a shifted, stretched base: with
 * `withBase(x, b => baseScale(baseTranslate(b, -delay), 1 / duration))` column i sees
 * (t - delay_i) / duration, so it starts late and runs faster. Clamping the base to [0, 1] holds
 * it still before and after its turn.
 *
 *   column i = withBase (ease (linear 0 1) (backOut . clamp)) (baseScale (1/d) . baseTranslate (-delay i))
 *   baseWith 180 =>>>= loop (rise >>>> fall) &&& stage.time   -- rise on the even base values, then fall on the odd
 */
import {
  baseScale,
  baseTranslate,
  baseWith,
  ease,
  easings,
  linear,
  loop,
  map,
  numberInterp,
  oklabInterp,
  par,
  run,
  seq,
  withBase,
  withTime,
  type Easing,
  type Rgba,
  type Stream,
} from '@kinema/core';
import { bindColor, bindScale, type Player, type Stage } from '@kinema/webgl';
import * as THREE from 'three';

/** Gallery entry. */
export const meta = {
  title: 'Stagger',
  description:
    'A hundred columns rising in a ripple from the centre and falling back: one eased stream per column, staggered by translating and scaling its base (`withBase`, `baseTranslate`, `baseScale`), rise and fall joined by `seq`.',
};

/** The grid is `side` × `side` columns. */
export const side = 10;
export const count = side * side;
/** How long each column takes, as a fraction of the half. */
export const duration = 0.5;

/** Column i's delay: proportional to its distance from the centre, 0 … 0.5. */
export function delay(i: number): number {
  const x = (i % side) - (side - 1) / 2;
  const z = Math.floor(i / side) - (side - 1) / 2;
  const maxR = Math.hypot((side - 1) / 2, (side - 1) / 2);
  return (0.5 * Math.hypot(x, z)) / maxR;
}

const clamp01: Easing = (t) => Math.min(1, Math.max(0, t));

/** A column's height 0 → 1 with `easing`, starting at its delay and lasting `duration`. */
export function staggered(i: number, easing: Easing): Stream<number> {
  const shaped = ease(ease(linear(numberInterp, 0, 1), easing), clamp01);
  return withBase(shaped, (b) => baseScale(baseTranslate(b, -delay(i)), 1 / duration));
}

/** Rising overshoots a little (backOut); falling accelerates (quadIn, from 1 down to 0). */
export function height(i: number): Stream<number> {
  const rise = staggered(i, easings.backOut);
  const fall = map(staggered(i, easings.quadIn), (h) => 1 - h);
  return loop(seq(rise, fall));
}

/** 180 steps: 91 frames rising, 90 falling. */
export const base = baseWith(180);

const low: Rgba = [0.15, 0.25, 0.6, 1];
const high: Rgba = [1, 0.7, 0.25, 1];

/** Runs the demo; returns the player. */
export default function stagger(stage: Stage): Player {
  const scene = new THREE.Scene();
  scene.background = new THREE.Color(0x0e1116);
  scene.add(new THREE.HemisphereLight(0xffffff, 0x20242c, 1.4));
  const sun = new THREE.DirectionalLight(0xffffff, 1.8);
  sun.position.set(4, 8, 6);
  scene.add(sun);
  const camera = new THREE.PerspectiveCamera(40, stage.width / stage.height, 0.1, 100);
  camera.position.set(9, 9, 12);
  camera.lookAt(0, 0.8, 0);

  const geometry = new THREE.BoxGeometry(0.8, 1, 0.8).translate(0, 0.5, 0);
  const columns = Array.from({ length: count }, (_, i) => {
    const column = new THREE.Mesh(geometry, new THREE.MeshStandardMaterial({ roughness: 0.5 }));
    column.name = `column${i}`;
    column.position.set((i % side) - (side - 1) / 2, 0, Math.floor(i / side) - (side - 1) / 2);
    scene.add(column);
    return column;
  });
  stage.show(scene, camera);

  // Each column's height drives its scale and its colour (an OKLab blend), through two bindings.
  const actions = columns
    .map((column, i) => {
      const h = height(i);
      const scale = bindScale(map(h, (v) => [1, 0.1 + 2.5 * Math.max(0, v), 1] as const), column);
      const colour = bindColor(map(h, (v) => oklabInterp.interp(Math.min(1, Math.max(0, v)), low, high)), (column.material as THREE.MeshStandardMaterial).color);
      return par(scale, colour);
    })
    .reduce((a, b) => par(a, b));

  stage.plot('centre column', staggered(44, easings.backOut), base);
  stage.plot('corner column', staggered(0, easings.backOut), base);
  return run(withTime(actions, stage.time), base);
}
