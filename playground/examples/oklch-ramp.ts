/*
 * OKLCH vs OKLab ramps (beyond the paper). Both dictionaries blend the same sRGB values; OKLab
 * goes in a straight line through the colour solid, so complementary colours meet in a grey
 * middle, while OKLCH (`oklchInterp`, CSS Color 4's `in oklch`) turns the hue at a steadily
 * changing chroma and keeps the middle saturated. Where that middle leaves the screen's gamut,
 * the CSS Color 4 gamut mapping brings it back by reducing chroma only. The last pair goes the
 * long way round (`hue: 'longer'`), through every hue between.
 *
 *   for each pair (a, b):
 *     baseWith 15 =>>>= ((linear oklab a b +++ index >>> paint topRow)
 *                        +=+ (linear oklch a b +++ index >>> paint bottomRow)) &&& instantaneous
 */
import {
  baseWith,
  instantaneous,
  integerInterp,
  linear,
  map,
  oklabInterp,
  oklchInterp,
  par,
  run,
  srgbToOklch,
  withTime,
  zip,
  type HueInterpolation,
  type Rgba,
  type RunHandle,
  type Stream,
} from '@kinema/core';
import type { Stage } from '@kinema/webgl';
import * as THREE from 'three';

/** Gallery entry. */
export const meta = {
  title: 'OKLCH vs OKLab ramps',
  description:
    'Five colour pairs, each as two rows of 16 swatches: the top row blends in OKLab, the bottom in OKLCH, which turns the hue and keeps chroma, gamut-mapped back into sRGB as CSS Color 4 does. White has no hue, so it takes blue\u2019s; the last pair takes the longer hue arc.',
};

/** The colour pairs (sRGB, 0..1) and the hue method of their OKLCH row. */
export const pairs: readonly { readonly a: Rgba; readonly b: Rgba; readonly hue: HueInterpolation }[] = [
  { a: [0.05, 0.2, 0.95, 1], b: [1, 0.9, 0.1, 1], hue: 'shorter' },
  { a: [0.9, 0.1, 0.1, 1], b: [0.1, 0.8, 0.9, 1], hue: 'shorter' },
  { a: [0.55, 0.1, 0.75, 1], b: [0.2, 0.75, 0.3, 1], hue: 'shorter' },
  { a: [1, 1, 1, 1], b: [0.1, 0.35, 0.9, 1], hue: 'shorter' },
  { a: [0.9, 0.15, 0.15, 1], b: [0.85, 0.2, 0.55, 1], hue: 'longer' },
];

/** 15 steps: 16 swatches per row. */
export const steps = 15;
export const base = baseWith(steps);

/** The swatch index 0..15. */
export const swatch = linear(integerInterp, 0, steps);

/** The two ramps of pair `i`: OKLab (unmapped, as `oklabInterp` is) and OKLCH (gamut-mapped). */
export function ramps(i: number): { oklab: Stream<Rgba>; oklch: Stream<Rgba> } {
  const { a, b, hue } = pairs[i] as (typeof pairs)[number];
  return { oklab: linear(oklabInterp, a, b), oklch: linear(oklchInterp({ hue }), a, b) };
}

/** OKLCH chroma of a colour (0 for greys). */
export const chroma = (c: Rgba): number => srgbToOklch(c)[1];

const clamp01 = (v: number) => Math.min(1, Math.max(0, v));

/** Runs the demo: 160 swatches, painted at once. */
export default function oklchRamp(stage: Stage): RunHandle {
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
  // Paints swatch i of a row (idempotent). OKLCH values are in gamut already; OKLab ones are
  // in gamut for these pairs too, clamped only against rounding.
  const paint = (quads: THREE.Mesh[]) => ([i, c]: readonly [number, Rgba]) => () => {
    (quads[i]?.material as THREE.MeshBasicMaterial).color.setRGB(clamp01(c[0]), clamp01(c[1]), clamp01(c[2]), THREE.SRGBColorSpace);
  };

  const perPair = pairs.map((_, p) => {
    const top = totalH / 2 - p * (2 * rowH + gap) - rowH / 2;
    const oklabRow = row(top);
    const oklchRow = row(top - rowH);
    oklabRow.forEach((q, i) => (q.name = `oklab ${p} ${i}`));
    oklchRow.forEach((q, i) => (q.name = `oklch ${p} ${i}`));
    const { oklab, oklch } = ramps(p);
    return par(map(zip(swatch, oklab), paint(oklabRow)), map(zip(swatch, oklch), paint(oklchRow)));
  });
  const actions = perPair.reduce((a, b) => par(a, b));
  stage.show(scene, camera);

  const first = ramps(0);
  stage.plot('chroma, OKLab blend', map(first.oklab, chroma), base);
  stage.plot('chroma, OKLCH blend', map(first.oklch, chroma), base);
  const handle = run(withTime(actions, instantaneous), base);
  stage.render();
  return handle;
}
