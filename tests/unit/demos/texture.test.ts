import { byteInterp, bytePaperInterp, frames, sample, take } from '@kinema/core';
import * as THREE from 'three';
import { describe, expect, it } from 'vitest';
import texture, { base, rotInterp, rotations, spinPass, stripe, stripeBase, stripeOf, stripeTexels, stripeWidth, type Rot } from '../../../playground/examples/texture.ts';
import { fakeStage } from './fake-stage.ts';
import { expectClose } from './helpers.ts';

const id = (r: Rot) => r;

describe('Texture.hs', () => {
  it('one pass: Z 46 frames, Y 45, X 45, all at 8° per frame', () => {
    expect(base.length).toBe(181);
    const pass = sample(spinPass(id), base);
    expect(pass).toHaveLength(136);
    const z = pass.slice(0, 46);
    const y = pass.slice(46, 91);
    const x = pass.slice(91);
    expect([z.length, y.length, x.length]).toEqual([46, 45, 45]);
    expect(z.every((r) => r.axis === 'z') && y.every((r) => r.axis === 'y') && x.every((r) => r.axis === 'x')).toBe(true);
    expectClose(z.map((r) => r.deg), Array.from({ length: 46 }, (_, k) => 8 * k));
    expectClose(y.map((r) => r.deg), Array.from({ length: 45 }, (_, k) => 2 + 8 * k));
    expectClose(x.map((r) => r.deg), Array.from({ length: 45 }, (_, k) => 6 + 8 * k));
  });

  it('loops with a 135-frame cycle (the last X frame, 358°, is dropped)', () => {
    const v = take(rotations, base, 300);
    expect(v[134]!.axis).toBe('x');
    expectClose(v[134]!.deg, 350);
    expect(v[135]).toEqual(v[0]);
    expect(v[135 + 46]).toEqual(v[46]);
    expect(v[270]).toEqual(v[0]);
    expect(v.filter((r, k) => k < 135 && r.axis === 'x' && Math.abs(r.deg - 358) < 1e-9)).toHaveLength(0);
  });

  it('rotInterp refuses rotations about different axes', () => {
    expect(rotInterp.interp(0.5, { axis: 'y', deg: 0 }, { axis: 'y', deg: 90 })).toEqual({ axis: 'y', deg: 45 });
    expect(() => rotInterp.interp(0.5, { axis: 'z', deg: 0 }, { axis: 'x', deg: 90 })).toThrow(/rotInterp: cannot interpolate a z-rotation into a x-rotation/);
  });

  it('the stripe: 33 colours red → blue with per-level byte rounding, 32 texels used', () => {
    expect(stripeBase.length).toBe(33);
    const s = sample(stripe, stripeBase);
    expect(s[0]).toEqual([255, 0, 0, 255]);
    expect(s[1]).toEqual([254, 23, 0, 255]);
    expect(s[8]).toEqual([215, 144, 4, 255]);
    expect(s[32]).toEqual([0, 0, 255, 255]);
    const texels = stripeTexels();
    expect(texels).toBeInstanceOf(Uint8Array);
    expect(texels).toHaveLength(stripeWidth * 4);
    expect(Array.from(texels.subarray(0, 8))).toEqual([255, 0, 0, 255, 254, 23, 0, 255]);
    expect(Array.from(texels.subarray(32, 36))).toEqual([215, 144, 4, 255]);
    expect(Array.from(texels.subarray(124, 128))).toEqual([...s[31]!]);
    expect(stripeTexels(byteInterp)).toEqual(texels);
  });

  it('the paper\u2019s swapped Word8 interp gives the reverse list', () => {
    const fixed = sample(stripe, stripeBase);
    const paper = sample(stripeOf(bytePaperInterp), stripeBase);
    expect(paper).toEqual([...fixed].reverse());
    expect(Array.from(stripeTexels(bytePaperInterp).subarray(0, 4))).toEqual([0, 0, 255, 255]);
  });

  it('frame k turns the teapot about its tagged axis; the texture holds the stripe', () => {
    const stage = fakeStage();
    const player = texture(stage);
    expect(player.length).toBe(Infinity);
    const teapot = stage.shown!.scene.getObjectByName('teapot') as THREE.Mesh;
    const axes = { x: new THREE.Vector3(1, 0, 0), y: new THREE.Vector3(0, 1, 0), z: new THREE.Vector3(0, 0, 1) };
    for (const k of [0, 10, 50, 100, 134, 135, 60]) {
      player.seek(k);
      const r = frames(rotations, base).at(k);
      const want = new THREE.Quaternion().setFromAxisAngle(axes[r.axis], THREE.MathUtils.degToRad(r.deg));
      expectClose(teapot.quaternion.toArray(), want.toArray(), 1e-12);
    }
    const map = (teapot.material as THREE.MeshLambertMaterial).map as THREE.DataTexture;
    expect(map.image.width).toBe(32);
    expect(map.image.height).toBe(1);
    expect(map.image.data).toEqual(stripeTexels());
    expect(teapot.geometry.getAttribute('uv').count).toBe(teapot.geometry.getAttribute('position').count);
  });
});
