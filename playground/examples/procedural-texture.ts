/*
 * Procedural texture (beyond the paper). Texture.hs fills a 1-D stripe from a Bézier of
 * colours; here a whole 2-D texture is filled from streams, every frame:
 *
 *   palette = closed Catmull-Rom sliding window through four colours, blended in OKLab
 *   row y of frame k = palette sampled on (baseRotate ring (k + wave y))
 *   baseWith 64 =>>>= (loopDropped (linear 0 64 >>> paintFrame)) &&& stage.time
 *
 * `baseRotate` (the paper's "rotates the base by s steps in circular-list fashion") scrolls the
 * colours: the palette is closed, so 64 steps bring it back and the loop is seamless. Each row is
 * shifted by a wave, which bends the stripes.
 */
import {
  baseRotate,
  baseWith,
  integerInterp,
  linear,
  loopDropped,
  map,
  oklabToSrgb,
  run,
  slidingWindow,
  srgbToOklab,
  vec3Interp,
  withTime,
  type Base,
  type Color4,
  type Rgba,
  type Stream,
  type Vec3,
} from '@kinema/core';
import { fillTextureData, type Player, type Stage } from '@kinema/webgl';
import * as THREE from 'three';

/** Gallery entry. */
export const meta = {
  title: 'Procedural texture',
  description:
    'A 64 × 64 texture computed from streams every frame: a closed Catmull-Rom palette blended in OKLab, sampled on bases rotated with `baseRotate`, so the wavy stripes scroll and loop seamlessly.',
};

/** Texture size in texels. */
export const size = 64;

/** The four palette colours (sRGB, 0..1). */
export const paletteColours: readonly Rgba[] = [
  [0.98, 0.36, 0.35, 1],
  [1, 0.82, 0.4, 1],
  [0.2, 0.75, 0.65, 1],
  [0.2, 0.25, 0.55, 1],
];

/** The parameter of every texel in a row: 0, 1/64, …, 63/64 (baseWith 64 without its last value, so the ring closes). */
export const ring: Base = baseWith(size).slice(0, size);

// The palette is a closed Catmull-Rom in OKLab: blending OKLab numbers linearly at every level is
// what `oklabInterp` does pairwise, done here once per texel (one conversion instead of six).
const lab = paletteColours.map((c) => srgbToOklab(c) as Vec3);
const closedLab = [lab[3], lab[0], lab[1], lab[2], lab[3], lab[0], lab[1]] as Vec3[];

const toByte = (v: number) => Math.round(255 * Math.min(1, Math.max(0, v)));

/** The palette around the ring, as RGBA bytes: P0 → P1 → P2 → P3 → P0. */
export const palette: Stream<Color4<number>> = map(slidingWindow(vec3Interp, closedLab, 'catmullRom'), (l) => {
  const [r, g, b] = oklabToSrgb(l);
  return [toByte(r), toByte(g), toByte(b), 255] as const;
});

/** How far row y is shifted (in texels): one and a half sine waves down the texture. */
export function wave(y: number): number {
  return Math.round(10 * Math.sin((3 * Math.PI * y) / size));
}

/** Writes frame `k` of the texture into `out` (size * size * 4 bytes). */
export function paintTexture(k: number, out: Uint8Array): Uint8Array {
  for (let y = 0; y < size; y++) {
    fillTextureData(palette, baseRotate(ring, k + wave(y)), out.subarray(y * size * 4, (y + 1) * size * 4));
  }
  return out;
}

/** `baseWith 64`: phases 0..64, the last dropped by the loop (frame 64 would equal frame 0). */
export const base = baseWith(size);

/** The phase per frame: 0, 1, …, 63, 0, 1, … */
export const phase = loopDropped(linear(integerInterp, 0, size));

/** Runs the demo; returns the player. */
export default function proceduralTexture(stage: Stage): Player {
  const scene = new THREE.Scene();
  scene.background = new THREE.Color(0x15171c);
  const data = new Uint8Array(size * size * 4);
  const texture = new THREE.DataTexture(data, size, size, THREE.RGBAFormat);
  texture.colorSpace = THREE.SRGBColorSpace;
  texture.magFilter = THREE.LinearFilter;
  texture.needsUpdate = true;

  const aspect = stage.width / stage.height;
  const camera = new THREE.PerspectiveCamera(40, aspect, 0.1, 100);
  camera.position.set(0, 0, 7);
  const plane = new THREE.Mesh(new THREE.PlaneGeometry(3, 3), new THREE.MeshBasicMaterial({ map: texture }));
  plane.name = 'plane';
  plane.position.x = -1.7;
  const knot = new THREE.Mesh(new THREE.TorusKnotGeometry(0.8, 0.3, 200, 24), new THREE.MeshStandardMaterial({ map: texture, roughness: 0.5 }));
  knot.name = 'knot';
  knot.position.x = 1.8;
  scene.add(plane, knot, new THREE.HemisphereLight(0xffffff, 0x303040, 1.6));
  const light = new THREE.DirectionalLight(0xffffff, 1.6);
  light.position.set(3, 3, 5);
  scene.add(light);
  stage.show(scene, camera);

  // Frame k: repaint the texture for phase k and turn the knot to match; both depend only on k.
  const paintFrame = (k: number) => () => {
    paintTexture(k, data);
    texture.needsUpdate = true;
    knot.rotation.set(0.4, (2 * Math.PI * k) / size, 0);
  };
  stage.plot('palette red', map(palette, (c) => c[0]), ring);
  stage.plot('palette green', map(palette, (c) => c[1]), ring);
  stage.plot('palette blue', map(palette, (c) => c[2]), ring);
  return run(withTime(map(phase, paintFrame), stage.time), base);
}
