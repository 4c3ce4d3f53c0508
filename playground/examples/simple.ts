/*
 * Simple.hs, the paper's first demo (§3.1):
 *
 *   (baseWith 10)                  -- do 10 steps
 *     =>>>=
 *       (((linear (0 :: Integer) 10)  -- between 0 and 10
 *         >>> (^ 2)                   -- square each number
 *         >>> print)                  -- and print it
 *       &&& instantaneous)            -- do it all NOW!
 *
 * In Kinema the operators are words: `>>>` is `map`, `&&&` is `withTime`, `=>>>=` is `run`.
 * Besides printing, this port draws each square as a bar, in a second action stream run in
 * parallel (`par`, the paper's `+=+`).
 */
import { baseWith, instantaneous, integerInterp, linear, map, par, run, withTime, zip, type RunHandle } from '@kinema/core';
import type { Stage } from '@kinema/webgl';
import * as THREE from 'three';

/** Gallery entry. */
export const meta = {
  title: 'Simple',
  description:
    'Prints the squares 0, 1, 4, …, 100 and draws them as eleven bars, all at once: a linear interpolation over integers, `map`, and the `instantaneous` time.',
  paper: 'Simple.hs',
};

/** Ten steps: the 11 parameters 0, 0.1, …, 1. */
export const base = baseWith(10);

/** `linear (0 :: Integer) 10`: 0, 1, …, 10 (integers, rounded half to even). */
export const counts = linear(integerInterp, 0, 10);

/** `>>> (^ 2)`: 0, 1, 4, …, 100. */
export const squares = map(counts, (v) => v * v);

/** Where bar `i` of height `v` stands, and how tall it is (world units: 1 per count, 0.1 per square). */
export function barLayout(i: number, v: number): { x: number; height: number } {
  return { x: (i - 5) * 1.2, height: Math.max(v * 0.1, 0.02) };
}

/** An orthographic camera showing at least `w` × `h` world units around its position. */
function fitOrtho(aspect: number, w: number, h: number): THREE.OrthographicCamera {
  const halfH = Math.max(h / 2, w / 2 / aspect);
  const halfW = halfH * aspect;
  return new THREE.OrthographicCamera(-halfW, halfW, halfH, -halfH, 0.1, 100);
}

/** Runs the demo: prints the squares with `stage.print` and shows them as bars. */
export default function simple(stage: Stage): RunHandle {
  const scene = new THREE.Scene();
  scene.background = new THREE.Color(0x101418);

  // An orthographic camera that fits x in -7.2..7.2 and y in -1..11 at any aspect.
  const camera = fitOrtho(stage.width / stage.height, 14.4, 12);
  camera.position.set(0, 5, 10);

  const bars = Array.from({ length: 11 }, (_, i) => {
    const hue = i / 11;
    const bar = new THREE.Mesh(
      new THREE.PlaneGeometry(1, 1).translate(0, 0.5, 0),
      new THREE.MeshBasicMaterial({ color: new THREE.Color().setHSL(0.55 + hue * 0.35, 0.65, 0.55) }),
    );
    bar.name = `bar${i}`;
    bar.visible = false;
    scene.add(bar);
    return bar;
  });
  const axis = new THREE.Mesh(new THREE.PlaneGeometry(14, 0.04), new THREE.MeshBasicMaterial({ color: 0x5a6470 }));
  axis.position.set(0, -0.02, 0);
  scene.add(axis);
  stage.show(scene, camera);

  // Bar i shows the i-th square: setting it is idempotent, whatever ran before.
  const drawBar = map(zip(counts, squares), ([i, v]) => () => {
    const bar = bars[i] as THREE.Mesh;
    const { x, height } = barLayout(i, v);
    bar.position.set(x, 0, 0);
    bar.scale.set(1, height, 1);
    bar.visible = true;
  });

  stage.plot('square', squares, base);

  // The paper's program, word for word, in parallel with the bars.
  const printSquares = map(squares, (v) => () => stage.print(String(v)));
  const handle = run(withTime(par(printSquares, drawBar), instantaneous), base);
  stage.render();
  return handle;
}
