/**
 * Curves as geometry (the paper's BezCurve draws points with OpenGL evaluators; here a stream
 * sampled on a base fills a `position` attribute, one vertex per frame).
 *
 * Law: vertex `i` of `curveGeometry(x, b)` is `sample(x, b)[i]` as 32-bit floats (core's cubic
 * kernels agree with `sample` to about 1e-15, so a vertex may differ by one float32 rounding step).
 * @module
 */
import { sampleInto, type Base, type NumericStream, type Stream, type Vec3 } from '@kinema/core';
import { BufferAttribute, BufferGeometry, Line, LineBasicMaterial, Points, PointsMaterial, type Material, type Vector3 } from 'three';
import { checkBase, checkStream, show } from './errors.js';

function isVector3(v: unknown): v is Vector3 {
  return typeof v === 'object' && v !== null && (v as { isVector3?: unknown }).isVector3 === true;
}

/** Writes the frames of `stream` on `base` into `out` (3 floats per frame); returns the frame count. */
function writeCurve(fn: string, stream: Stream<Vec3 | Vector3>, base: Base, count: number, out: Float32Array): void {
  if (stream.fill && stream.width === 3) {
    // A flat kernel: core's bulk sampler, allocation-free.
    sampleInto(stream as NumericStream, base, out, 3);
    return;
  }
  const f = stream.frames(base);
  for (let i = 0, o = 0; i < count; i++, o += 3) {
    const v: unknown = f.at(i);
    if (isVector3(v)) {
      out[o] = v.x;
      out[o + 1] = v.y;
      out[o + 2] = v.z;
    } else if (Array.isArray(v) && v.length === 3) {
      out[o] = v[0] as number;
      out[o + 1] = v[1] as number;
      out[o + 2] = v[2] as number;
    } else throw new TypeError(`${fn}: frame ${i} must be a Vec3 [x, y, z] or a THREE.Vector3, got ${show(v)}`);
  }
}

function frameCount(fn: string, stream: Stream<unknown>, base: Base): number {
  checkStream(fn, 'stream', stream);
  checkBase(fn, base);
  const n = stream.frames(base).length;
  if (n === Infinity) throw new RangeError(`${fn}: the stream is infinite on this base, so it has no finite curve`);
  return n;
}

/**
 * A `BufferGeometry` whose `position` attribute (a `Float32Array`, 3 floats per vertex) holds one
 * vertex per frame of `stream` on `base`, filled with core's `sampleInto` when the stream has a flat
 * kernel. The draw range covers every vertex.
 * @example
 * curveGeometry(bezier(vec3Interp, [-4, -4, 0], [-2, 4, 0], [2, -4, 0], [4, 4, 0]), baseBy(0.01)).getAttribute('position').count; // 101
 */
export function curveGeometry(stream: Stream<Vec3 | Vector3>, base: Base): BufferGeometry {
  const n = frameCount('curveGeometry', stream, base);
  const array = new Float32Array(n * 3);
  writeCurve('curveGeometry', stream, base, n, array);
  const geometry = new BufferGeometry();
  geometry.setAttribute('position', new BufferAttribute(array, 3));
  geometry.setDrawRange(0, n);
  return geometry;
}

/**
 * Refills `geometry`'s `position` attribute from `stream` on `base`, in place; a new array is made
 * only when the frame count grows beyond the attribute's. Sets the draw range to the frame count and
 * marks the attribute for upload. Returns `geometry`.
 * @example
 * const points = curvePoints(linear(vec3Interp, [0, 0, 0], [1, 1, 0]), baseWith(10));
 * updateCurveGeometry(points.geometry, bezier(vec3Interp, [0, 0, 0], [1, 2, 0], [2, -1, 0], [3, 0, 0]), baseWith(50));
 * points.geometry.drawRange.count; // 51
 */
export function updateCurveGeometry(geometry: BufferGeometry, stream: Stream<Vec3 | Vector3>, base: Base): BufferGeometry {
  const fn = 'updateCurveGeometry';
  if (typeof geometry !== 'object' || geometry === null || (geometry as { isBufferGeometry?: unknown }).isBufferGeometry !== true) {
    throw new TypeError(`${fn}: geometry must be a THREE.BufferGeometry, got ${show(geometry)}`);
  }
  const n = frameCount(fn, stream, base);
  const attr = geometry.getAttribute('position') as BufferAttribute | undefined;
  const reuse = attr !== undefined && attr.itemSize === 3 && attr.array instanceof Float32Array && attr.count >= n;
  if (reuse) {
    writeCurve(fn, stream, base, n, attr.array as Float32Array);
    attr.needsUpdate = true;
  } else {
    const array = new Float32Array(n * 3);
    writeCurve(fn, stream, base, n, array);
    geometry.setAttribute('position', new BufferAttribute(array, 3));
  }
  geometry.setDrawRange(0, n);
  // Bounds are recomputed lazily by three.js (culling, raycasting) from the new vertices.
  geometry.boundingBox = null;
  geometry.boundingSphere = null;
  return geometry;
}

/**
 * `THREE.Points`, one point per frame of `stream` on `base` (BezCurve's dotted curves). The default
 * material is white, 2 px, without size attenuation.
 * @example
 * scene.add(curvePoints(bSpline(vec3Interp, [0, 0, 0], [1, 2, 0], [2, -1, 0], [3, 0, 0]), baseBy(0.01)));
 */
export function curvePoints(stream: Stream<Vec3 | Vector3>, base: Base, material?: Material): Points {
  const geometry = curveGeometry(stream, base);
  return new Points(geometry, material ?? new PointsMaterial({ color: 0xffffff, size: 2, sizeAttenuation: false }));
}

/**
 * `THREE.Line` through the frames of `stream` on `base`, in order. Default material: white.
 * @example
 * scene.add(curveLine(catmullRom(vec3Interp, [0, 0, 0], [1, 2, 0], [2, -1, 0], [3, 0, 0]), baseWith(100)));
 */
export function curveLine(stream: Stream<Vec3 | Vector3>, base: Base, material?: Material): Line {
  const geometry = curveGeometry(stream, base);
  return new Line(geometry, material ?? new LineBasicMaterial({ color: 0xffffff }));
}
