/*
 * Easings side by side (beyond the paper). `ease(x, e)` feeds the stream `x` the eased base
 * `b.map(e)`, so any stream (a line, a curve, a slerp, a whole sequence) can be eased. Here
 * every easing of `easings` moves one dot from left to right and back:
 *
 *   for each easing e:  bindPosition (loop (rock (ease (linear (-4) 4) e)) >>> onRow) dot
 *   baseWith 120 =>>>= (all dots in parallel) &&& stage.time
 *
 * `rock` plays the eased motion forward on the base values at even positions, then backward on
 * those at odd positions, so the return trip is the same easing in reverse and `loop` is seamless.
 * Each row is labelled with its easing's name, left of its track.
 */
import { baseWith, ease, easings, linear, loop, map, numberInterp, par, rock, run, withTime, type EasingName, type Stream } from '@kinema/core';
import { bindPosition, type Player, type Stage } from '@kinema/webgl';
import * as THREE from 'three';

/** Gallery entry. */
export const meta = {
  title: 'Easings',
  description:
    'Every easing of the library, one dot per row, moving left to right and back: `ease` remaps the base of any stream, `rock` returns along the same curve and `loop` repeats it.',
};

/** The easing names, in the library's order (31 rows). */
export const names = Object.keys(easings) as EasingName[];

/** 120 steps: 61 frames out, 60 back. */
export const base = baseWith(120);

/** Where the dots start and end. */
export const left = -4;
export const right = 4;

/** One pass of the motion for an easing: from `left` to `right`. */
export function eased(name: EasingName): Stream<number> {
  return ease(linear(numberInterp, left, right), easings[name]);
}

/** The dot's x per frame, there and back, forever. */
export function motion(name: EasingName): Stream<number> {
  return loop(rock(eased(name)));
}

/**
 * The row labels: every name right-aligned on one canvas texture, row `i` at height `i * rowPx`,
 * on a plane left of the tracks. `null` where there is no DOM to draw text with (node tests).
 */
function labels(rowH: number, width: number): THREE.Mesh | null {
  if (typeof document === 'undefined') return null;
  const rowPx = 24;
  const canvas = document.createElement('canvas');
  canvas.width = Math.round((width / rowH) * rowPx);
  canvas.height = names.length * rowPx;
  const ctx = canvas.getContext('2d');
  if (!ctx) return null;
  ctx.font = `${Math.round(rowPx * 0.72)}px ui-monospace, Menlo, Consolas, monospace`;
  ctx.fillStyle = '#aab2c0';
  ctx.textAlign = 'right';
  ctx.textBaseline = 'middle';
  names.forEach((name, i) => ctx.fillText(name, canvas.width - 4, (i + 0.5) * rowPx));
  const texture = new THREE.CanvasTexture(canvas);
  texture.colorSpace = THREE.SRGBColorSpace;
  const plane = new THREE.Mesh(new THREE.PlaneGeometry(width, names.length * rowH), new THREE.MeshBasicMaterial({ map: texture, transparent: true }));
  plane.name = 'labels';
  return plane;
}

/** Runs the demo; returns the player. */
export default function easingsDemo(stage: Stage): Player {
  const scene = new THREE.Scene();
  scene.background = new THREE.Color(0x111318);
  const rowH = 0.3;
  const aspect = stage.width / stage.height;
  const halfH = Math.max((names.length * rowH) / 2 + 0.3, 5.2 / aspect);
  const camera = new THREE.OrthographicCamera(-halfH * aspect, halfH * aspect, halfH, -halfH, 0.1, 10);
  camera.position.set(0, 0, 5);

  const dotGeometry = new THREE.CircleGeometry(0.11, 20);
  const trackMaterial = new THREE.LineBasicMaterial({ color: 0x3a3f4b });
  const rowY = (i: number) => ((names.length - 1) / 2 - i) * rowH;
  const dots = names.map((name, i) => {
    const y = rowY(i);
    const track = new THREE.BufferGeometry().setFromPoints([new THREE.Vector3(left, y, 0), new THREE.Vector3(right, y, 0)]);
    scene.add(new THREE.Line(track, trackMaterial));
    // Rows of one family (quad, cubic, …) share a hue; in / out / inOut vary the lightness.
    const family = Math.floor((i + 2) / 3);
    const dot = new THREE.Mesh(dotGeometry, new THREE.MeshBasicMaterial({ color: new THREE.Color().setHSL(family / 11, 0.7, 0.45 + ((i + 2) % 3) * 0.1) }));
    dot.name = name;
    dot.position.set(left, y, 0.1);
    scene.add(dot);
    return dot;
  });
  // The labels fill the space from the left edge to just before the tracks.
  const labelWidth = halfH * aspect + left - 0.3;
  const rowLabels = labels(rowH, labelWidth);
  if (rowLabels) {
    rowLabels.position.set(left - 0.3 - labelWidth / 2, 0, 0);
    scene.add(rowLabels);
  }
  stage.show(scene, camera);

  // Each dot's position, written in place every frame by a binding.
  const moves = names.map((name, i) => bindPosition(map(motion(name), (x) => [x, rowY(i), 0.1] as const), dots[i] as THREE.Mesh));
  for (const name of ['cubicInOut', 'backOut', 'elasticOut', 'bounceOut'] as const) stage.plot(name, eased(name), base);
  return run(withTime(moves.reduce((a, b) => par(a, b)), stage.time), base);
}
