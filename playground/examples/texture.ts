/*
 * Texture.hs (§3.7): a textured teapot spinning in Z, then Y, then X, forever; the texture is
 * itself an interpolation, a Bézier between four colours.
 *
 *   autoMkCallbackT $ \cb ->
 *     (baseWith 180)
 *       =>>>=
 *         (infD ((((linear (ZRot 0) (ZRot 360)) >>> (displayInt m)) . baseDownSample 2)
 *                >>>> (((linear (YRot 0) (YRot 360)) >>> (displayInt m))
 *                      >>>> ((linear (XRot 0) (XRot 360)) >>> (displayInt m))))
 *          &&& (constant cb))
 *
 *   withStripeImage act = withArray (bezier (Color4 255 0 0 255) (Color4 255 255 0 255)
 *                                           (Color4 0 255 0 255) (Color4 0 0 255 255)
 *                                           (baseWith (fromIntegral w))) $ act . PixelData RGBA UnsignedByte
 *
 * `>>>>` (`seq`) deals the base out riffle-wise, so Z gets twice the frames of Y and X; the
 * downsample evens it out: 46/45/45 frames, 8° per frame, a 135-frame cycle. The rotations are
 * tagged by their axis, and interpolating across tags is an error, as the Haskell pattern match
 * would be. The stripe is 32 texels wide; it is mapped by the object's x coordinate, as the
 * RedBook TexGen demo this one is based on does (object-linear texture generation).
 */
import {
  baseDownSample,
  baseWith,
  bezier,
  byteInterp,
  color4Interp,
  linear,
  loopDropped,
  map,
  numberInterp,
  run,
  seq,
  withBase,
  withTime,
  type Color4,
  type Interp,
  type Stream,
} from '@kinema/core';
import { fillDataTexture, fillTextureData, type Player, type Stage } from '@kinema/webgl';
import * as THREE from 'three';
import { TeapotGeometry } from 'three/addons/geometries/TeapotGeometry.js';

/** Gallery entry. */
export const meta = {
  title: 'Texture',
  description:
    'A teapot spinning in Z, then Y, then X, looped, striped with a 32-texel texture computed as a Bézier between red, yellow, green and blue: a tagged-rotation dictionary, `seq` with `withBase(…, baseDownSample)`, and a colour stream written into a DataTexture.',
  paper: 'Texture.hs',
};

/** A rotation tagged by its axis (the paper's `data Rot = XRot GLfloat | YRot GLfloat | ZRot GLfloat`). */
export interface Rot {
  readonly axis: 'x' | 'y' | 'z';
  readonly deg: number;
}

/** Interpolates the angle of two rotations about the same axis; different axes throw. */
export const rotInterp: Interp<Rot> = {
  interp: (t, a, b) => {
    if (a.axis !== b.axis) throw new TypeError(`rotInterp: cannot interpolate a ${a.axis}-rotation into a ${b.axis}-rotation`);
    return { axis: a.axis, deg: numberInterp.interp(t, a.deg, b.deg) };
  },
};

const rot = (axis: Rot['axis'], deg: number): Rot => ({ axis, deg });

/** `baseWith 180`. */
export const base = baseWith(180);

/** One pass of the spin, with `displayInt m` as a parameter: Z (46 frames), then Y (45), then X (45). */
export function spinPass<B>(displayInt: (r: Rot) => B): Stream<B> {
  return seq(
    withBase(map(linear(rotInterp, rot('z', 0), rot('z', 360)), displayInt), (b) => baseDownSample(b, 2)),
    seq(map(linear(rotInterp, rot('y', 0), rot('y', 360)), displayInt), map(linear(rotInterp, rot('x', 0), rot('x', 360)), displayInt)),
  );
}

/** The paper's `infD (…)`: the pass looped, dropping its last frame (135 frames per cycle). */
export function spin<B>(displayInt: (r: Rot) => B): Stream<B> {
  return loopDropped(spinPass(displayInt));
}

/** The rotation of every frame (infinite: 135 frames per cycle). */
export const rotations = spin((r) => r);

/** The stripe's width in texels (`stripeImageWidth = TextureSize1D 32`). */
export const stripeWidth = 32;

/** The four colours (`Color4 Word8`). */
export const stripeColours: readonly Color4<number>[] = [
  [255, 0, 0, 255],
  [255, 255, 0, 255],
  [0, 255, 0, 255],
  [0, 0, 255, 255],
];

/** `baseWith 32`: 33 colours, of which the texture uses the first 32. */
export const stripeBase = baseWith(stripeWidth);

/** The stripe, with bytes interpolated by `byteInterp` (pass `bytePaperInterp` for the paper's reversed one). */
export function stripeOf(bytes: Interp<number> = byteInterp): Stream<Color4<number>> {
  const [c1, c2, c3, c4] = stripeColours as [Color4<number>, Color4<number>, Color4<number>, Color4<number>];
  return bezier(color4Interp(bytes), c1, c2, c3, c4);
}

/** The stripe in the corrected byte orientation: red → blue. */
export const stripe = stripeOf();

/** The texels: the first 32 colours of the stripe, RGBA bytes (32 * 4), as OpenGL reads them. */
export function stripeTexels(bytes: Interp<number> = byteInterp): Uint8Array {
  return fillTextureData(stripeOf(bytes), stripeBase, new Uint8Array(stripeWidth * 4), stripeWidth);
}

const axes = { x: new THREE.Vector3(1, 0, 0), y: new THREE.Vector3(0, 1, 0), z: new THREE.Vector3(0, 0, 1) } as const;

/** Object-linear texture coordinates: u = x / period (the stripe repeats every `period` units). */
function objectLinearUv(geometry: THREE.BufferGeometry, period: number): void {
  const pos = geometry.getAttribute('position');
  const uv = new Float32Array(pos.count * 2);
  for (let i = 0; i < pos.count; i++) {
    uv[i * 2] = pos.getX(i) / period;
    uv[i * 2 + 1] = 0.5;
  }
  geometry.setAttribute('uv', new THREE.BufferAttribute(uv, 2));
}

/** Runs the demo; returns the player. */
export default function texture(stage: Stage): Player {
  const scene = new THREE.Scene();
  scene.background = new THREE.Color(0x000000);
  const camera = new THREE.PerspectiveCamera(40, stage.width / stage.height, 0.1, 100);
  camera.position.set(0, 0, 8);
  scene.add(new THREE.AmbientLight(0xffffff, 0.6));
  const light = new THREE.DirectionalLight(0xffffff, 2.2);
  light.position.set(1, 2, 3);
  scene.add(light);

  // `withStripeImage`: the stripe stream written into a 32 × 1 texture (sRGB bytes).
  const map1d = fillDataTexture(stripe, stripeBase, { width: stripeWidth });
  map1d.wrapS = THREE.RepeatWrapping;
  map1d.magFilter = THREE.LinearFilter;
  map1d.needsUpdate = true;

  const geometry = new TeapotGeometry(1.4, 12);
  objectLinearUv(geometry, 2.8);
  const teapot = new THREE.Mesh(geometry, new THREE.MeshLambertMaterial({ map: map1d }));
  teapot.name = 'teapot';
  scene.add(teapot);
  stage.show(scene, camera);

  // `displayInt m (ZRot a)`: rotate a degrees about z, then draw; each frame replaces the last turn.
  const displayInt = (r: Rot) => () => {
    teapot.quaternion.setFromAxisAngle(axes[r.axis], THREE.MathUtils.degToRad(r.deg));
  };
  stage.plot('stripe red', map(stripe, (c) => c[0]), stripeBase);
  stage.plot('stripe green', map(stripe, (c) => c[1]), stripeBase);
  stage.plot('stripe blue', map(stripe, (c) => c[2]), stripeBase);
  return run(withTime(spin(displayInt), stage.time), base);
}
