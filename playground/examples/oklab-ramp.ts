/*
 * OKLab vs sRGB ramps (beyond the paper). The paper's Texture demo interpolates colours "by
 * numerically interpreting their components"; that is `color4Interp(numberInterp)` here, and it
 * gives muddy, dark middles (blue → yellow passes through grey). `oklabInterp` is another
 * dictionary for the same values (the paper's `newtype` trick): it blends in the OKLab
 * perceptual space, where lightness changes evenly.
 *
 *   for each pair (a, b):
 *     baseWith 15 =>>>= ((linear srgb a b +++ index >>> paint topRow)
 *                        +=+ (linear oklab a b +++ index >>> paint bottomRow)) &&& instantaneous
 */
import {
  baseWith,
  color4Interp,
  instantaneous,
  integerInterp,
  linear,
  map,
  numberInterp,
  oklabInterp,
  par,
  run,
  srgbToOklab,
  withTime,
  zip,
  type Interp,
  type Rgba,
  type RunHandle,
  type Stream,
} from '@kinema/core';
import type { Stage } from '@kinema/webgl';
import * as THREE from 'three';

/** Gallery entry. */
export const meta = {
  title: 'OKLab vs sRGB ramps',
  description:
    'Five colour pairs, each as two rows of 16 swatches: the top row blends the sRGB numbers, the bottom row blends in OKLab, where lightness changes evenly. Two dictionaries for the same values, drawn at once.',
};

/** The colour pairs (sRGB, 0..1). */
export const pairs: readonly (readonly [Rgba, Rgba])[] = [
  [[0.05, 0.2, 0.95, 1], [1, 0.9, 0.1, 1]],
  [[0.9, 0.1, 0.1, 1], [0.1, 0.8, 0.9, 1]],
  [[0, 0, 0, 1], [1, 1, 1, 1]],
  [[0.9, 0.15, 0.15, 1], [0.15, 0.75, 0.2, 1]],
  [[0.45, 0.1, 0.65, 1], [1, 0.6, 0.1, 1]],
];

/** Blending the sRGB numbers, as the paper's `Color4` instance does. */
export const srgbInterp: Interp<Rgba> = color4Interp(numberInterp);

/** 15 steps: 16 swatches per row. */
export const steps = 15;
export const base = baseWith(steps);

/** The swatch index 0..15. */
export const swatch = linear(integerInterp, 0, steps);

/** The two ramps of pair `i`. */
export function ramps(i: number): { srgb: Stream<Rgba>; oklab: Stream<Rgba> } {
  const [a, b] = pairs[i] as readonly [Rgba, Rgba];
  return { srgb: linear(srgbInterp, a, b), oklab: linear(oklabInterp, a, b) };
}

/** OKLab lightness of a colour (0 black … 1 white). */
export const lightness = (c: Rgba): number => srgbToOklab(c)[0];

const clamp01 = (v: number) => Math.min(1, Math.max(0, v));

/** Runs the demo: 160 swatches, painted at once. */
export default function oklabRamp(stage: Stage): RunHandle {
  const scene = new THREE.Scene();
  scene.background = new THREE.Color(0x202124);
  const rowH = 0.8;
  const gap = 0.45;
  const totalH = pairs.length * (2 * rowH + gap) - gap;
  const totalW = 16;
  const aspect = stage.width / stage.height;
  const halfH = Math.max(totalH / 2 + 0.5, (totalW / 2 + 0.5) / aspect);
  const camera = new THREE.OrthographicCamera(-halfH * aspect, halfH * aspect, halfH, -halfH, 0.1, 10);
  camera.position.z = 5;

  const geometry = new THREE.PlaneGeometry(0.96, rowH * 0.96);
  const row = (y: number) =>
    Array.from({ length: steps + 1 }, (_, i) => {
      const quad = new THREE.Mesh(geometry, new THREE.MeshBasicMaterial());
      quad.position.set(i - steps / 2, y, 0);
      scene.add(quad);
      return quad;
    });
  // Paints swatch i of a row: sets its colour (idempotent), clamped to the sRGB gamut for display.
  const paint = (quads: THREE.Mesh[]) => ([i, c]: readonly [number, Rgba]) => () => {
    (quads[i]?.material as THREE.MeshBasicMaterial).color.setRGB(clamp01(c[0]), clamp01(c[1]), clamp01(c[2]), THREE.SRGBColorSpace);
  };

  const perPair = pairs.map((_, p) => {
    const top = totalH / 2 - p * (2 * rowH + gap) - rowH / 2;
    const srgbRow = row(top);
    const oklabRow = row(top - rowH);
    srgbRow.forEach((q, i) => (q.name = `srgb ${p} ${i}`));
    oklabRow.forEach((q, i) => (q.name = `oklab ${p} ${i}`));
    const { srgb, oklab } = ramps(p);
    return par(map(zip(swatch, srgb), paint(srgbRow)), map(zip(swatch, oklab), paint(oklabRow)));
  });
  // All pairs side by side: `par` folds the action streams into one.
  const actions = perPair.reduce((a, b) => par(a, b));
  stage.show(scene, camera);

  const first = ramps(0);
  stage.plot('lightness, sRGB blend', map(first.srgb, lightness), base);
  stage.plot('lightness, OKLab blend', map(first.oklab, lightness), base);
  const handle = run(withTime(actions, instantaneous), base);
  stage.render();
  return handle;
}
