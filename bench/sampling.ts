/**
 * Sampling workloads W1–W5 and W7: 10^6 samples of one curve into a typed array.
 *
 * Every variant reads the same base values (0, 1/n, …, 1 with n = 999 999, as `baseWith(n)`
 * gives them): the hand loops and the peers from a `Float64Array`, Kinema's fast path from a
 * `typedBase` of them (validated once, like the hand loop's array), a second row from the raw
 * `Float64Array` (validated on every call) and the generic path from the plain `number[]`.
 * `W1n`/`W2n`, run last, add `sampleInto` on the plain `number[]` base (last, because mixing
 * array and typed-array bases makes the kernels' loads polymorphic for everything after).
 *
 * Every loop, hand-written or around a peer, is a function that receives its arrays as
 * arguments, as Kinema's kernels do. A loop that closes over module-level arrays instead lets
 * V8 embed those exact arrays (length and data pointer become constants): about 3× faster for
 * W1, a benchmark artefact rather than reusable code; W1 and W2 show it as an `info` row that
 * is not used as the reference.
 *
 * `sample()` returns a JS array of frames, and building one of 10^6 entries is itself far slower
 * than filling a typed array (a large array of numbers, or 10^6 fresh `[x, y, z]` arrays that
 * survive into the old generation). W1 and W2 show a hand loop that builds that same output as
 * an `info` row: the floor of the generic path, against which its own overhead can be read.
 */
import {
  bezier,
  byteInterp,
  catmullRom,
  color4Interp,
  linear,
  numberInterp,
  quatFromAxisAngle,
  quatSlerp,
  sample,
  sampleInto,
  slidingWindow,
  vec3Interp,
  type Quat,
  type Vec3,
} from '@kinema/core';
import { interpolateBasis, interpolateNumber, interpolateRgb } from 'd3-interpolate';
import { rgb as d3rgb } from 'd3-color';
import { interpolate as culoriInterpolate } from 'culori';
import { mix } from 'popmotion';
import { quat as glquat } from 'gl-matrix';
import { Interpolation } from '@tweenjs/tween.js';
import { CatmullRomCurve3, CubicBezierCurve3, MathUtils, Quaternion, Vector3 } from 'three';
import type { Variant, Workload } from './harness.js';
import { N, base, baseF64, tb } from './bases.js';


type Out = Float32Array | Float64Array | Uint8ClampedArray;

/** Copies frames (numbers or tuples) into a typed array: the generic path's last step. */
function flatten(frames: readonly (number | readonly number[])[], out: Out, w: number): void {
  for (let i = 0, o = 0; i < frames.length; i++, o += w) {
    const v = frames[i] as number | readonly number[];
    if (typeof v === 'number') out[o] = v;
    else for (let k = 0; k < w; k++) out[o + k] = v[k] as number;
  }
}

/** A variant whose run is `loop(baseF64, out)`. */
function looped<O extends Out>(name: string, kind: Variant['kind'], out: O, loop: (b: Float64Array, out: O) => void): Variant {
  return { name, kind, output: () => out, run: () => loop(baseF64, out) };
}

/** A variant whose run is one call (Kinema's). */
function call(name: string, kind: Variant['kind'], out: Out, run: () => void): Variant {
  return { name, kind, output: () => out, run };
}

// ------------------------------------------------------------------------------------- W1

function handLinear(b: Float64Array, out: Float64Array, x: number, y: number): void {
  const d = y - x;
  for (let i = 0; i < b.length; i++) out[i] = x + d * b[i]!;
}

export function w1(): Workload {
  const a = -1.25;
  const b = 3.5;
  const o = (): Float64Array => new Float64Array(N);
  const x = linear(numberInterp, a, b);
  const d3f = interpolateNumber(a, b);
  const hand = o(), handC = o(), kin = o(), kinF = o(), gen = o(), floor = o(), d3o = o(), pop = o(), thr = o();
  return {
    id: 'W1',
    title: 'linear scalar, 10^6 samples → Float64Array',
    samples: N,
    target: 1.2,
    genericBound: 10,
    variants: [
      looped('hand loop (a + (b - a) t)', 'hand', hand, (bs, out) => handLinear(bs, out, a, b)),
      call('hand loop, arrays as closure constants', 'info', handC, () => {
        const d = b - a;
        for (let i = 0; i < N; i++) handC[i] = a + d * baseF64[i]!;
      }),
      call('kinema sampleInto (typedBase)', 'kinema', kin, () => sampleInto(x, tb, kin)),
      call('kinema sampleInto (Float64Array, checked per call)', 'kinema', kinF, () => sampleInto(x, baseF64, kinF)),
      call('kinema generic: sample()', 'generic', gen, () => flatten(sample(x, base), gen, 1)),
      call("hand loop in sample()'s output format (a new number[], then copied)", 'info', floor, () => {
        const d = b - a;
        const frames = new Array<number>(N);
        for (let i = 0; i < N; i++) frames[i] = a + d * (base[i] as number);
        flatten(frames, floor, 1);
      }),
      looped('d3 interpolateNumber', 'peer', d3o, (bs, out) => {
        for (let i = 0; i < bs.length; i++) out[i] = d3f(bs[i]!);
      }),
      looped('popmotion mix', 'peer', pop, (bs, out) => {
        for (let i = 0; i < bs.length; i++) out[i] = mix(a, b, bs[i]!);
      }),
      looped('three MathUtils.lerp', 'peer', thr, (bs, out) => {
        for (let i = 0; i < bs.length; i++) out[i] = MathUtils.lerp(a, b, bs[i]!);
      }),
    ],
  };
}

// ------------------------------------------------------------------------------------- W2, W3

const P0: Vec3 = [0.1, -0.5, 0.3];
const P1: Vec3 = [1.2, 1.9, -0.7];
const P2: Vec3 = [-0.4, 0.8, 1.6];
const P3: Vec3 = [1.5, -1.1, 0.2];
const PS = [P0, P1, P2, P3];
const flatPts = Float64Array.from(PS.flat());
const comp = (k: number): number[] => PS.map((p) => p[k] as number);
const v3 = (p: Vec3): Vector3 => new Vector3(p[0], p[1], p[2]);
const vec3Out = (): Float32Array => new Float32Array(3 * N);

/** Horner over 12 power-basis coefficients (x, y, z; c0..c3 each). */
function handHorner3(b: Float64Array, out: Float32Array, c: Float64Array): void {
  const x0 = c[0]!, x1 = c[1]!, x2 = c[2]!, x3 = c[3]!, y0 = c[4]!, y1 = c[5]!, y2 = c[6]!, y3 = c[7]!, z0 = c[8]!, z1 = c[9]!, z2 = c[10]!, z3 = c[11]!;
  for (let i = 0, o = 0; i < b.length; i++, o += 3) {
    const t = b[i]!;
    out[o] = x0 + t * (x1 + t * (x2 + t * x3));
    out[o + 1] = y0 + t * (y1 + t * (y2 + t * y3));
    out[o + 2] = z0 + t * (z1 + t * (z2 + t * z3));
  }
}

function bezierCoefficients(P: Float64Array): Float64Array {
  const c = new Float64Array(12);
  for (let k = 0; k < 3; k++) {
    const p0 = P[k]!, p1 = P[3 + k]!, p2 = P[6 + k]!, p3 = P[9 + k]!;
    c[4 * k] = p0;
    c[4 * k + 1] = 3 * (p1 - p0);
    c[4 * k + 2] = 3 * (p2 - 2 * p1 + p0);
    c[4 * k + 3] = p3 - p0 + 3 * (p1 - p2);
  }
  return c;
}

function catmullRomCoefficients(P: Float64Array): Float64Array {
  const c = new Float64Array(12);
  for (let k = 0; k < 3; k++) {
    const p0 = P[k]!, p1 = P[3 + k]!, p2 = P[6 + k]!, p3 = P[9 + k]!;
    c[4 * k] = p1;
    c[4 * k + 1] = 0.5 * (p2 - p0);
    c[4 * k + 2] = p0 - 2.5 * p1 + 2 * p2 - 0.5 * p3;
    c[4 * k + 3] = 0.5 * (p3 - p0) + 1.5 * (p1 - p2);
  }
  return c;
}

function handCasteljau3(b: Float64Array, out: Float32Array, P: Float64Array): void {
  const ax = P[0]!, ay = P[1]!, az = P[2]!, bx = P[3]!, by = P[4]!, bz = P[5]!, cx = P[6]!, cy = P[7]!, cz = P[8]!, dx = P[9]!, dy = P[10]!, dz = P[11]!;
  for (let i = 0, o = 0; i < b.length; i++, o += 3) {
    const t = b[i]!;
    const x1 = ax + (bx - ax) * t, x2 = bx + (cx - bx) * t, x3 = cx + (dx - cx) * t, x4 = x1 + (x2 - x1) * t, x5 = x2 + (x3 - x2) * t;
    const y1 = ay + (by - ay) * t, y2 = by + (cy - by) * t, y3 = cy + (dy - cy) * t, y4 = y1 + (y2 - y1) * t, y5 = y2 + (y3 - y2) * t;
    const z1 = az + (bz - az) * t, z2 = bz + (cz - bz) * t, z3 = cz + (dz - cz) * t, z4 = z1 + (z2 - z1) * t, z5 = z2 + (z3 - z2) * t;
    out[o] = x4 + (x5 - x4) * t;
    out[o + 1] = y4 + (y5 - y4) * t;
    out[o + 2] = z4 + (z5 - z4) * t;
  }
}

function handCatmullRomWeights(b: Float64Array, out: Float32Array, P: Float64Array): void {
  const ax = P[0]!, ay = P[1]!, az = P[2]!, bx = P[3]!, by = P[4]!, bz = P[5]!, cx = P[6]!, cy = P[7]!, cz = P[8]!, dx = P[9]!, dy = P[10]!, dz = P[11]!;
  for (let i = 0, o = 0; i < b.length; i++, o += 3) {
    const t = b[i]!;
    const t2 = t * t, t3 = t2 * t;
    const w0 = 0.5 * (-t3 + 2 * t2 - t), w1 = 0.5 * (3 * t3 - 5 * t2 + 2), w2 = 0.5 * (-3 * t3 + 4 * t2 + t), w3 = 0.5 * (t3 - t2);
    out[o] = w0 * ax + w1 * bx + w2 * cx + w3 * dx;
    out[o + 1] = w0 * ay + w1 * by + w2 * cy + w3 * dy;
    out[o + 2] = w0 * az + w1 * bz + w2 * cz + w3 * dz;
  }
}

/** A three.js curve's getPoint(map(t), target), copied out. */
function threePoints(curve: { getPoint(t: number, target: Vector3): Vector3 }, map: (t: number) => number) {
  return (b: Float64Array, out: Float32Array): void => {
    const v = new Vector3();
    for (let i = 0, o = 0; i < b.length; i++, o += 3) {
      curve.getPoint(map(b[i]!), v);
      out[o] = v.x;
      out[o + 1] = v.y;
      out[o + 2] = v.z;
    }
  };
}

/** A tween.js per-component interpolation (values per axis, parameter map). */
function tweenPoints(f: (v: number[], k: number) => number, map: (t: number) => number) {
  const cx = comp(0), cy = comp(1), cz = comp(2);
  return (b: Float64Array, out: Float32Array): void => {
    for (let i = 0, o = 0; i < b.length; i++, o += 3) {
      const u = map(b[i]!);
      out[o] = f(cx, u);
      out[o + 1] = f(cy, u);
      out[o + 2] = f(cz, u);
    }
  };
}

export function w2(): Workload {
  const x = bezier(vec3Interp, P0, P1, P2, P3);
  const curve = new CubicBezierCurve3(v3(P0), v3(P1), v3(P2), v3(P3));
  const horner = vec3Out(), handC = vec3Out(), cast = vec3Out(), kin = vec3Out(), kinF = vec3Out(), gen = vec3Out(), floor = vec3Out(), thr = vec3Out(), tw = vec3Out();
  const coefficients = bezierCoefficients(flatPts);
  const id = (t: number): number => t;
  return {
    id: 'W2',
    title: 'cubic Bézier of vec3 over 4 points, 10^6 samples → Float32Array',
    samples: N,
    target: 1.3,
    genericBound: 10,
    variants: [
      looped('hand loop (Horner, power basis)', 'hand', horner, (b, out) => handHorner3(b, out, bezierCoefficients(flatPts))),
      looped('hand loop (de Casteljau)', 'hand', cast, (b, out) => handCasteljau3(b, out, flatPts)),
      call('hand loop (Horner), arrays as closure constants', 'info', handC, () => {
        const c = bezierCoefficients(flatPts);
        const x0 = c[0]!, x1 = c[1]!, x2 = c[2]!, x3 = c[3]!, y0 = c[4]!, y1 = c[5]!, y2 = c[6]!, y3 = c[7]!, z0 = c[8]!, z1 = c[9]!, z2 = c[10]!, z3 = c[11]!;
        for (let i = 0, o = 0; i < N; i++, o += 3) {
          const t = baseF64[i]!;
          handC[o] = x0 + t * (x1 + t * (x2 + t * x3));
          handC[o + 1] = y0 + t * (y1 + t * (y2 + t * y3));
          handC[o + 2] = z0 + t * (z1 + t * (z2 + t * z3));
        }
      }),
      call('kinema sampleInto (typedBase)', 'kinema', kin, () => sampleInto(x, tb, kin)),
      call('kinema sampleInto (Float64Array, checked per call)', 'kinema', kinF, () => sampleInto(x, baseF64, kinF)),
      call('kinema generic: sample()', 'generic', gen, () => flatten(sample(x, base), gen, 3)),
      call("hand loop in sample()'s output format (a new [x, y, z] per frame in an array, then copied)", 'info', floor, () => {
        const c = coefficients;
        const frames: Vec3[] = [];
        for (let i = 0; i < N; i++) {
          const t = base[i] as number;
          frames.push([
            c[0]! + t * (c[1]! + t * (c[2]! + t * c[3]!)),
            c[4]! + t * (c[5]! + t * (c[6]! + t * c[7]!)),
            c[8]! + t * (c[9]! + t * (c[10]! + t * c[11]!)),
          ]);
        }
        flatten(frames, floor, 3);
      }),
      looped('three CubicBezierCurve3.getPoint', 'peer', thr, threePoints(curve, id)),
      looped('tween.js Interpolation.Bezier', 'peer', tw, tweenPoints(Interpolation.Bezier, id)),
    ],
  };
}

export function w3(): Workload {
  const x = catmullRom(vec3Interp, P0, P1, P2, P3);
  const curve = new CatmullRomCurve3(PS.map(v3), false, 'catmullrom', 0.5);
  const horner = vec3Out(), weights = vec3Out(), kin = vec3Out(), kinF = vec3Out(), gen = vec3Out(), thr = vec3Out(), tw = vec3Out();
  // The middle segment of a 4-point curve is the p1 → p2 segment: u = (t + 1) / 3.
  const middle = (t: number): number => (t + 1) / 3;
  return {
    id: 'W3',
    title: 'uniform Catmull-Rom of vec3 over 4 points (p1 → p2), 10^6 samples → Float32Array',
    samples: N,
    target: 1.5,
    genericBound: 10,
    variants: [
      looped('hand loop (Horner, power basis)', 'hand', horner, (b, out) => handHorner3(b, out, catmullRomCoefficients(flatPts))),
      looped('hand loop (basis weights)', 'hand', weights, (b, out) => handCatmullRomWeights(b, out, flatPts)),
      call('kinema sampleInto (typedBase)', 'kinema', kin, () => sampleInto(x, tb, kin)),
      call('kinema sampleInto (Float64Array, checked per call)', 'kinema', kinF, () => sampleInto(x, baseF64, kinF)),
      call('kinema generic: sample()', 'generic', gen, () => flatten(sample(x, base), gen, 3)),
      looped("three CatmullRomCurve3 ('catmullrom', 0.5)", 'peer', thr, threePoints(curve, middle)),
      looped('tween.js Interpolation.CatmullRom', 'peer', tw, tweenPoints(Interpolation.CatmullRom, middle)),
    ],
  };
}

// ------------------------------------------------------------------------------------- W4

function handSlerp(b: Float64Array, out: Float32Array, qa: Quat, qb: Quat): void {
  const a0 = qa[0], a1 = qa[1], a2 = qa[2], a3 = qa[3], b0 = qb[0], b1 = qb[1], b2 = qb[2], b3 = qb[3];
  const theta = Math.acos(a0 * b0 + a1 * b1 + a2 * b2 + a3 * b3);
  const inv = 1 / Math.sin(theta);
  for (let i = 0, o = 0; i < b.length; i++, o += 4) {
    const t = b[i]!;
    const wa = Math.sin((1 - t) * theta) * inv, wb = Math.sin(t * theta) * inv;
    out[o] = wa * a0 + wb * b0;
    out[o + 1] = wa * a1 + wb * b1;
    out[o + 2] = wa * a2 + wb * b2;
    out[o + 3] = wa * a3 + wb * b3;
  }
}

export function w4(): Workload {
  const qa: Quat = quatFromAxisAngle([1, 2, 3], 0.4);
  const qb: Quat = quatFromAxisAngle([-1, 0.5, 2], 2.1);
  const x = linear(quatSlerp, qa, qb);
  const angle = (2 * Math.acos(qa[0] * qb[0] + qa[1] * qb[1] + qa[2] * qb[2] + qa[3] * qb[3]) * 180) / Math.PI;
  // three.js and gl-matrix store [x, y, z, w]; outputs are compared in Kinema's [w, x, y, z].
  const xyzwA: [number, number, number, number] = [qa[1], qa[2], qa[3], qa[0]];
  const xyzwB: [number, number, number, number] = [qb[1], qb[2], qb[3], qb[0]];
  const q4 = (): Float32Array => new Float32Array(4 * N);
  const hand = q4(), kin = q4(), kinF = q4(), gen = q4(), thrS = q4(), thrF = q4(), gl = q4();
  const wxyz = (name: string, out: Float32Array, loop: (b: Float64Array, out: Float32Array) => void): Variant => ({
    name,
    kind: 'peer',
    run: () => loop(baseF64, out),
    output: () => {
      const r = new Float32Array(out.length);
      for (let o = 0; o < out.length; o += 4) {
        r[o] = out[o + 3]!;
        r[o + 1] = out[o]!;
        r[o + 2] = out[o + 1]!;
        r[o + 3] = out[o + 2]!;
      }
      return r;
    },
  });
  const thA = new Quaternion(...xyzwA);
  const thB = new Quaternion(...xyzwB);
  const fa = Float32Array.from(xyzwA), fb = Float32Array.from(xyzwB);
  return {
    id: 'W4',
    title: `quaternion slerp between two fixed unit quaternions (${angle.toFixed(0)}° apart), 10^6 samples → Float32Array`,
    samples: N,
    target: 1.3,
    genericBound: 10,
    variants: [
      looped('hand loop (angle once)', 'hand', hand, (b, out) => handSlerp(b, out, qa, qb)),
      call('kinema sampleInto (typedBase)', 'kinema', kin, () => sampleInto(x, tb, kin)),
      call('kinema sampleInto (Float64Array, checked per call)', 'kinema', kinF, () => sampleInto(x, baseF64, kinF)),
      call('kinema generic: sample()', 'generic', gen, () => flatten(sample(x, base), gen, 4)),
      wxyz('three Quaternion.slerpQuaternions', thrS, (b, out) => {
        const q = new Quaternion();
        for (let i = 0, o = 0; i < b.length; i++, o += 4) {
          q.slerpQuaternions(thA, thB, b[i]!);
          out[o] = q.x;
          out[o + 1] = q.y;
          out[o + 2] = q.z;
          out[o + 3] = q.w;
        }
      }),
      wxyz('three Quaternion.slerpFlat', thrF, (b, out) => {
        const dst = out as unknown as number[], src0 = fa as unknown as number[], src1 = fb as unknown as number[];
        for (let i = 0, o = 0; i < b.length; i++, o += 4) Quaternion.slerpFlat(dst, o, src0, 0, src1, 0, b[i]!);
      }),
      wxyz('gl-matrix quat.slerp', gl, (b, out) => {
        const q = glquat.create();
        for (let i = 0, o = 0; i < b.length; i++, o += 4) {
          glquat.slerp(q, fa, fb, b[i]!);
          out[o] = q[0]!;
          out[o + 1] = q[1]!;
          out[o + 2] = q[2]!;
          out[o + 3] = q[3]!;
        }
      }),
    ],
  };
}

// ------------------------------------------------------------------------------------- W5

function handBytes(b: Float64Array, out: Uint8ClampedArray, A: readonly number[], B: readonly number[]): void {
  // The clamped store rounds half to even, exactly as byteInterp does.
  const a0 = A[0]!, a1 = A[1]!, a2 = A[2]!, a3 = A[3]!, b0 = B[0]!, b1 = B[1]!, b2 = B[2]!, b3 = B[3]!;
  for (let i = 0, o = 0; i < b.length; i++, o += 4) {
    const t = b[i]!, s = 1 - t;
    out[o] = a0 * s + b0 * t;
    out[o + 1] = a1 * s + b1 * t;
    out[o + 2] = a2 * s + b2 * t;
    out[o + 3] = a3 * s + b3 * t;
  }
}

export function w5(): Workload {
  const A = [255, 0, 64, 255] as const;
  const B = [0, 128, 255, 32] as const;
  const x = linear(color4Interp(byteInterp), A, B);
  const css = (c: readonly number[]) => `rgba(${c[0]}, ${c[1]}, ${c[2]}, ${(c[3] as number) / 255})`;
  const d3f = interpolateRgb(css(A), css(B));
  const culf = culoriInterpolate([
    { mode: 'rgb', r: A[0] / 255, g: A[1] / 255, b: A[2] / 255, alpha: A[3] / 255 },
    { mode: 'rgb', r: B[0] / 255, g: B[1] / 255, b: B[2] / 255, alpha: B[3] / 255 },
  ]);
  const bytes = () => new Uint8ClampedArray(4 * N);
  const hand = bytes(), kin = bytes(), kinF = bytes(), gen = bytes(), d3o = bytes(), cul = bytes();
  return {
    id: 'W5',
    title: 'RGBA byte colours along a line, 10^6 texels → Uint8ClampedArray (exact bytes)',
    samples: N,
    target: 2,
    genericBound: 10,
    tolerance: 0,
    variants: [
      looped('hand loop (clamped store)', 'hand', hand, (b, out) => handBytes(b, out, A, B)),
      call('kinema sampleInto (typedBase)', 'kinema', kin, () => sampleInto(x, tb, kin)),
      call('kinema sampleInto (Float64Array, checked per call)', 'kinema', kinF, () => sampleInto(x, baseF64, kinF)),
      call('kinema generic: sample()', 'generic', gen, () => flatten(sample(x, base), gen, 4)),
      looped('d3 interpolateRgb (+ d3-color parse)', 'peer', d3o, (b, out) => {
        for (let i = 0, o = 0; i < b.length; i++, o += 4) {
          const c = d3rgb(d3f(b[i]!));
          out[o] = c.r;
          out[o + 1] = c.g;
          out[o + 2] = c.b;
          out[o + 3] = c.opacity * 255;
        }
      }),
      looped('culori interpolate (rgb)', 'peer', cul, (b, out) => {
        for (let i = 0, o = 0; i < b.length; i++, o += 4) {
          const c = culf(b[i]!);
          out[o] = c.r * 255;
          out[o + 1] = c.g * 255;
          out[o + 2] = c.b * 255;
          out[o + 3] = (c.alpha ?? 1) * 255;
        }
      }),
    ],
  };
}

// ------------------------------------------------------------------------------------- W7

/**
 * 1,000 vec3 points whose first and last are the reflections `2 P1 - P2` and `2 P998 - P997`:
 * then the open-ended splines of d3 (`interpolateBasis`) and three.js (`CatmullRomCurve3`) over
 * P1..P998 are exactly Kinema's sliding windows over P0..P999 (997 segments each).
 */
function pathPoints(): Vec3[] {
  const inner: Vec3[] = [];
  for (let j = 1; j <= 998; j++) inner.push([2 * Math.sin(0.05 * j), Math.cos(0.031 * j) + 0.3 * Math.sin(0.17 * j), 0.002 * j - 1]);
  const refl = (a: Vec3, b: Vec3): Vec3 => [2 * a[0] - b[0], 2 * a[1] - b[1], 2 * a[2] - b[2]];
  return [refl(inner[0]!, inner[1]!), ...inner, refl(inner[997]!, inner[996]!)];
}

/** Basis weights per sample, points read from an interleaved xyz array. */
function handWindowWeights(b: Float64Array, out: Float32Array, P: Float64Array, K: number, bSpline: boolean): void {
  const last = K - 1;
  for (let i = 0, o = 0; i < b.length; i++, o += 3) {
    const s = b[i]! * K;
    let j = Math.floor(s);
    j = j < 0 ? 0 : j > last ? last : j;
    const u = s - j, u2 = u * u, u3 = u2 * u;
    let w0: number, w1: number, w2: number, w3: number;
    if (bSpline) {
      const m = 1 - u;
      w0 = (m * m * m) / 6;
      w1 = (3 * u3 - 6 * u2 + 4) / 6;
      w2 = (-3 * u3 + 3 * u2 + 3 * u + 1) / 6;
      w3 = u3 / 6;
    } else {
      w0 = 0.5 * (-u3 + 2 * u2 - u);
      w1 = 0.5 * (3 * u3 - 5 * u2 + 2);
      w2 = 0.5 * (-3 * u3 + 4 * u2 + u);
      w3 = 0.5 * (u3 - u2);
    }
    const c = 3 * j;
    out[o] = w0 * P[c]! + w1 * P[c + 3]! + w2 * P[c + 6]! + w3 * P[c + 9]!;
    out[o + 1] = w0 * P[c + 1]! + w1 * P[c + 4]! + w2 * P[c + 7]! + w3 * P[c + 10]!;
    out[o + 2] = w0 * P[c + 2]! + w1 * P[c + 5]! + w2 * P[c + 8]! + w3 * P[c + 11]!;
  }
}

/** A table of 12 power-basis coefficients per segment, built in the run, then Horner. */
function handWindowCoefficients(b: Float64Array, out: Float32Array, P: Float64Array, K: number, bSpline: boolean): void {
  const T = new Float64Array(12 * K);
  for (let j = 0; j < K; j++) {
    for (let k = 0; k < 3; k++) {
      const p0 = P[3 * j + k]!, p1 = P[3 * j + 3 + k]!, p2 = P[3 * j + 6 + k]!, p3 = P[3 * j + 9 + k]!;
      const at = 12 * j + 4 * k;
      if (bSpline) {
        T[at] = (p0 + 4 * p1 + p2) / 6;
        T[at + 1] = 0.5 * (p2 - p0);
        T[at + 2] = 0.5 * (p0 + p2) - p1;
        T[at + 3] = (p3 - p0 + 3 * (p1 - p2)) / 6;
      } else {
        T[at] = p1;
        T[at + 1] = 0.5 * (p2 - p0);
        T[at + 2] = p0 - 2.5 * p1 + 2 * p2 - 0.5 * p3;
        T[at + 3] = 0.5 * (p3 - p0) + 1.5 * (p1 - p2);
      }
    }
  }
  const last = K - 1;
  for (let i = 0, o = 0; i < b.length; i++, o += 3) {
    const s = b[i]! * K;
    let j = Math.floor(s);
    j = j < 0 ? 0 : j > last ? last : j;
    const u = s - j;
    const c = 12 * j;
    out[o] = T[c]! + u * (T[c + 1]! + u * (T[c + 2]! + u * T[c + 3]!));
    out[o + 1] = T[c + 4]! + u * (T[c + 5]! + u * (T[c + 6]! + u * T[c + 7]!));
    out[o + 2] = T[c + 8]! + u * (T[c + 9]! + u * (T[c + 10]! + u * T[c + 11]!));
  }
}

function windowWorkload(kind: 'bSpline' | 'catmullRom'): Workload {
  const pts = pathPoints();
  const P = Float64Array.from(pts.flat());
  const K = pts.length - 3;
  const bs = kind === 'bSpline';
  const x = slidingWindow(vec3Interp, pts, kind);
  const hand = vec3Out(), coef = vec3Out(), kin = vec3Out(), kinF = vec3Out(), gen = vec3Out(), peer = vec3Out();
  const inner = pts.slice(1, -1);
  const variants: Variant[] = [
    looped('hand loop (basis weights)', 'hand', hand, (b, out) => handWindowWeights(b, out, P, K, bs)),
    looped('hand loop (per-segment coefficients)', 'hand', coef, (b, out) => handWindowCoefficients(b, out, P, K, bs)),
    call('kinema sampleInto (typedBase)', 'kinema', kin, () => sampleInto(x, tb, kin)),
    call('kinema sampleInto (Float64Array, checked per call)', 'kinema', kinF, () => sampleInto(x, baseF64, kinF)),
    call('kinema generic: sample()', 'generic', gen, () => flatten(sample(x, base), gen, 3)),
  ];
  if (bs) {
    const fx = interpolateBasis(inner.map((p) => p[0]));
    const fy = interpolateBasis(inner.map((p) => p[1]));
    const fz = interpolateBasis(inner.map((p) => p[2]));
    variants.push(
      looped('d3 interpolateBasis ×3', 'peer', peer, (b, out) => {
        for (let i = 0, o = 0; i < b.length; i++, o += 3) {
          const t = b[i]!;
          out[o] = fx(t);
          out[o + 1] = fy(t);
          out[o + 2] = fz(t);
        }
      }),
    );
  } else {
    const curve = new CatmullRomCurve3(inner.map(v3), false, 'catmullrom', 0.5);
    variants.push(looped('three CatmullRomCurve3 (998 points)', 'peer', peer, threePoints(curve, (t) => t)));
  }
  return bs
    ? { id: 'W7', title: 'sliding-window cubic B-spline over 1,000 vec3 points, 10^6 samples → Float32Array', samples: N, target: 1.5, genericBound: 10, variants }
    : { id: 'W7c', title: 'sliding-window Catmull-Rom over the same 1,000 points (the curve three.js CatmullRomCurve3 computes)', samples: N, target: 1.5, genericBound: 10, variants };
}

export const w7 = (): Workload => windowWorkload('bSpline');
export const w7c = (): Workload => windowWorkload('catmullRom');

// ------------------------------------------------------------------------------------- W1n, W2n

/** `sampleInto` on the plain `number[]` base (validated per call), against the same hand loop. */
function plain(w: Workload, run: (out: Float32Array | Float64Array) => void, out: Float32Array | Float64Array): Workload {
  const hand = w.variants.filter((v) => v.kind === 'hand');
  return {
    id: `${w.id}n`,
    title: `${w.title}, sampleInto on a plain number[] base`,
    samples: w.samples,
    variants: [...hand, call('kinema sampleInto (number[], checked per call)', 'kinema', out, () => run(out))],
  };
}

export function w1n(): Workload {
  const x = linear(numberInterp, -1.25, 3.5);
  return plain(w1(), (out) => sampleInto(x, base, out), new Float64Array(N));
}

export function w2n(): Workload {
  const x = bezier(vec3Interp, P0, P1, P2, P3);
  return plain(w2(), (out) => sampleInto(x, base, out), vec3Out());
}
