/**
 * Curve geometry (vertex i = sample(x, b)[i]) and texture filling (spec §11.7: the Texture stripe).
 */
import { describe, expect, test } from 'vitest';
import {
  baseBy,
  baseWith,
  bezier,
  bSpline,
  byteInterp,
  bytePaperInterp,
  catmullRom,
  color4Interp,
  linear,
  loop,
  map,
  numberInterp,
  sample,
  seq,
  vec3Interp,
  type Color4,
  type Stream,
  type Vec3,
} from '@kinema/core';
import { BufferAttribute, DataTexture, Line, LineBasicMaterial, Points, PointsMaterial, RGBAFormat, SRGBColorSpace, UnsignedByteType, Vector3 } from 'three';
import { curveGeometry, curveLine, curvePoints, fillDataTexture, fillTextureData, updateCurveGeometry, vector3Interp } from '@kinema/webgl';

const c1: Vec3 = [-4, -4, 0];
const c2: Vec3 = [-2, 4, 0];
const c3: Vec3 = [2, -4, 0];
const c4: Vec3 = [4, 4, 0];

function flatSample(stream: Stream<Vec3 | Vector3>, base: readonly number[]): Float32Array {
  return Float32Array.from(sample(stream, base).flatMap((v) => (v instanceof Vector3 ? v.toArray() : [...v])));
}

/**
 * Float32 vertices equal `expected` up to one float32 rounding step: core's cubic kernels agree with
 * `sample` to about 1e-15 of the control points' size, which can tip a float32 rounding.
 */
function expectVertices(actual: ArrayLike<number>, expected: Float32Array): void {
  expect(actual.length).toBe(expected.length);
  for (let i = 0; i < expected.length; i++) {
    const e = expected[i]!;
    expect(Math.abs(actual[i]! - e), `component ${i}`).toBeLessThanOrEqual(Math.max(Math.abs(e), 1) * 2 ** -23);
  }
}

describe('curveGeometry', () => {
  const curves: [string, Stream<Vec3 | Vector3>][] = [
    ['bezier (flat kernel)', bezier(vec3Interp, c1, c2, c3, c4)],
    ['bSpline (flat kernel)', bSpline(vec3Interp, c1, c2, c3, c4)],
    ['catmullRom over THREE.Vector3 (flat kernel)', catmullRom(vector3Interp, new Vector3(...c1), new Vector3(...c2), new Vector3(...c3), new Vector3(...c4))],
    ['seq of two lines (generic)', seq(linear(vec3Interp, c1, c2), linear(vec3Interp, c3, c4))],
    ['mapped Vector3 values (generic)', map(linear(numberInterp, 0, 1), (t) => new Vector3(t, -t, t * t))],
  ];
  for (const [name, stream] of curves) {
    test(`one vertex per frame, equal to core's sample: ${name}`, () => {
      const base = baseBy(0.01);
      const g = curveGeometry(stream, base);
      const attr = g.getAttribute('position') as BufferAttribute;
      expect(attr.itemSize).toBe(3);
      expect(attr.array).toBeInstanceOf(Float32Array);
      const expected = flatSample(stream, base);
      expect(attr.count).toBe(expected.length / 3);
      expectVertices(attr.array, expected);
      expect(g.drawRange.count).toBe(attr.count);
    });
  }
  test('BezCurve: 101 vertices from (-4, -4, 0) through (0, 0, 0) to (4, 4, 0)', () => {
    const g = curveGeometry(bezier(vec3Interp, c1, c2, c3, c4), baseBy(0.01));
    const a = g.getAttribute('position').array;
    expect(a.length).toBe(303);
    expect([...a.slice(0, 3)]).toEqual([-4, -4, 0]);
    expect([...a.slice(150, 153)]).toEqual([0, 0, 0]);
    expect([...a.slice(300, 303)]).toEqual([4, 4, 0]);
    expect(a[30]).toBeCloseTo(-3.344, 5); // t = 0.1 (spec §11.2)
    expect(a[31]).toBeCloseTo(-2.048, 5);
  });
  test('infinite streams and bad frames are refused, naming the function', () => {
    expect(() => curveGeometry(loop(linear(vec3Interp, c1, c2)), baseWith(4))).toThrow(/curveGeometry: the stream is infinite/);
    expect(() => curveGeometry(map(linear(numberInterp, 0, 1), () => [1, 2] as unknown as Vec3), baseWith(2))).toThrow(/curveGeometry: frame 0 must be a Vec3/);
    expect(() => curveGeometry(linear(vec3Interp, c1, c2), [0, Number.NaN])).toThrow(/curveGeometry: base value 1/);
  });
});

describe('updateCurveGeometry', () => {
  test('refills in place, and reallocates only when the frame count grows', () => {
    const g = curveGeometry(bezier(vec3Interp, c1, c2, c3, c4), baseWith(20));
    const attr = g.getAttribute('position') as BufferAttribute;
    const array = attr.array;
    const version = attr.version;
    const other = bSpline(vec3Interp, c1, c2, c3, c4);
    expect(updateCurveGeometry(g, other, baseWith(20))).toBe(g);
    expect(g.getAttribute('position')).toBe(attr);
    expect(attr.array).toBe(array);
    expect(attr.version).toBeGreaterThan(version);
    expectVertices(attr.array, flatSample(other, baseWith(20)));
    // Fewer frames: same array, draw range shrinks.
    updateCurveGeometry(g, other, baseWith(10));
    expect(g.getAttribute('position')).toBe(attr);
    expect(g.drawRange.count).toBe(11);
    expectVertices(attr.array.slice(0, 33), flatSample(other, baseWith(10)));
    // More frames: a new, larger attribute.
    updateCurveGeometry(g, other, baseWith(40));
    const grown = g.getAttribute('position') as BufferAttribute;
    expect(grown).not.toBe(attr);
    expect(grown.count).toBe(41);
    expectVertices(grown.array, flatSample(other, baseWith(40)));
    expect(g.drawRange.count).toBe(41);
  });
  test('needs a BufferGeometry', () => {
    expect(() => updateCurveGeometry({} as never, linear(vec3Interp, c1, c2), baseWith(2))).toThrow(/updateCurveGeometry: geometry must be a THREE\.BufferGeometry/);
  });
});

describe('curvePoints / curveLine', () => {
  test('Points and Line over the curve geometry, with white default materials', () => {
    const stream = bezier(vec3Interp, c1, c2, c3, c4);
    const points = curvePoints(stream, baseWith(20));
    expect(points).toBeInstanceOf(Points);
    expect(points.material).toBeInstanceOf(PointsMaterial);
    expect((points.material as PointsMaterial).color.getHex()).toBe(0xffffff);
    expectVertices(points.geometry.getAttribute('position').array, flatSample(stream, baseWith(20)));
    const line = curveLine(stream, baseWith(20));
    expect(line).toBeInstanceOf(Line);
    expect(line.material).toBeInstanceOf(LineBasicMaterial);
    const m = new LineBasicMaterial({ color: 0xff0000 });
    expect(curveLine(stream, baseWith(3), m).material).toBe(m);
  });
});

const red: Color4<number> = [255, 0, 0, 255];
const yellow: Color4<number> = [255, 255, 0, 255];
const green: Color4<number> = [0, 255, 0, 255];
const blue: Color4<number> = [0, 0, 255, 255];
const stripe = bezier(color4Interp(byteInterp), red, yellow, green, blue);

describe('fillTextureData (spec §11.7)', () => {
  test('the corrected stripe on baseWith(32): 33 texels, index 0, 1 and 32 as the spec says', () => {
    const out = fillTextureData(stripe, baseWith(32), new Uint8Array(33 * 4));
    expect([...out.slice(0, 4)]).toEqual([255, 0, 0, 255]);
    expect([...out.slice(4, 8)]).toEqual([254, 23, 0, 255]);
    expect([...out.slice(128, 132)]).toEqual([0, 0, 255, 255]);
    expect([...out]).toEqual(sample(stripe, baseWith(32)).flat());
    expect(out[8 * 4 + 1]).toBe(144); // per-level rounding (spec: 144, not the 143 of rounding once)
  });
  test("the paper's swapped Word8 gives exactly the reversed stripe", () => {
    const paper = bezier(color4Interp(bytePaperInterp), red, yellow, green, blue);
    const a = fillTextureData(stripe, baseWith(32), new Uint8Array(132));
    const b = fillTextureData(paper, baseWith(32), new Uint8Array(132));
    for (let i = 0; i < 33; i++) expect([...b.slice(4 * i, 4 * i + 4)]).toEqual([...a.slice(4 * (32 - i), 4 * (32 - i) + 4)]);
  });
  test('width 32 takes the first 32 frames (what OpenGL reads); clamped arrays work', () => {
    const out = fillTextureData(stripe, baseWith(32), new Uint8ClampedArray(32 * 4), 32);
    expect([...out]).toEqual(sample(stripe, baseWith(32)).slice(0, 32).flat());
  });
  test('non-byte values are clamped to 0..255 and rounded', () => {
    const s = map(linear(numberInterp, 0, 1), (t): Color4<number> => [300 * t, -5, 127.5, 254.6 * t]);
    const out = fillTextureData(s, baseWith(1), new Uint8Array(8));
    expect([...out]).toEqual([0, 0, 128, 0, 255, 0, 128, 255]);
  });
  test('bad sizes and values are refused, naming the function', () => {
    expect(() => fillTextureData(stripe, baseWith(32), new Uint8Array(100))).toThrow(/fillTextureData: out has 100 bytes, 33 texels need 132/);
    expect(() => fillTextureData(stripe, baseWith(32), new Uint8Array(200), 40)).toThrow(/fillTextureData: width 40 needs 40 frames, the stream has 33/);
    expect(() => fillTextureData(stripe, baseWith(32), new Uint8Array(200), 0)).toThrow(/fillTextureData: width must be an integer >= 1, got 0/);
    expect(() => fillTextureData(stripe, baseWith(32), [] as unknown as Uint8Array)).toThrow(/fillTextureData: out must be a Uint8Array/);
    const nan = map(linear(numberInterp, 0, 1), (): Color4<number> => [Number.NaN, 0, 0, 0]);
    expect(() => fillTextureData(nan, baseWith(1), new Uint8Array(8))).toThrow(/fillTextureData: frame 0 has a non-finite component NaN/);
  });
});

describe('fillDataTexture', () => {
  test('a width × 1 RGBA UnsignedByte texture tagged sRGB, marked for upload', () => {
    const tex = fillDataTexture(stripe, baseWith(32), { width: 32 });
    expect(tex).toBeInstanceOf(DataTexture);
    expect(tex.image.width).toBe(32);
    expect(tex.image.height).toBe(1);
    expect(tex.format).toBe(RGBAFormat);
    expect(tex.type).toBe(UnsignedByteType);
    expect(tex.colorSpace).toBe(SRGBColorSpace);
    expect(tex.version).toBeGreaterThan(0); // needsUpdate = true bumps the version
    expect([...(tex.image.data as Uint8Array)]).toEqual(sample(stripe, baseWith(32)).slice(0, 32).flat());
    expect(fillDataTexture(stripe, baseWith(32)).image.width).toBe(33);
  });
  test('refills a given texture in place, reusing its data when the size matches', () => {
    const tex = fillDataTexture(stripe, baseWith(32), { width: 32 });
    const data = tex.image.data;
    const version = tex.version;
    const paper = bezier(color4Interp(bytePaperInterp), red, yellow, green, blue);
    expect(fillDataTexture(paper, baseWith(32), { width: 32, texture: tex })).toBe(tex);
    expect(tex.image.data).toBe(data);
    expect(tex.version).toBeGreaterThan(version);
    expect([...(tex.image.data as Uint8Array).slice(0, 4)]).toEqual([0, 0, 255, 255]);
    fillDataTexture(paper, baseWith(8), { texture: tex });
    expect(tex.image.width).toBe(9);
    expect(tex.image.data).not.toBe(data);
    expect((tex.image.data as Uint8Array).length).toBe(36);
  });
});
