/**
 * `Interp` dictionaries for three.js value types, each with a pure `interp` (fresh object) and an
 * allocation-free `interpInto(out, t, a, b)` (module-private scratch, no per-call allocation).
 *
 * Laws (property-tested in `tests/unit/webgl/interp.test.ts`):
 * - endpoints: `interp(0, a, b)` equals `a` and `interp(1, a, b)` equals `b`, exactly for vectors
 *   and colours (core's two-sided `lerp`), exactly for `colorOklabInterp`; quaternions give the
 *   normalised inputs (the shortest variant may give `-b`, the same rotation); Euler angles give
 *   the same rotations;
 * - identity: `interp(t, a, a)` equals `a` (to rounding for quaternions, OKLab and Euler);
 * - `interpInto(out, t, a, b)` writes the value of `interp(t, a, b)` into `out`, also when `out`
 *   is `a` or `b`;
 * - quaternion outputs have unit length.
 *
 * Every dictionary but `eulerInterp` also carries core's `VectorSpace` and `Metric` (from
 * `structure.ts`: componentwise for vectors and `colorInterp`, OKLab for `colorOklabInterp`, the
 * logarithm chart and the rotation angle for quaternions), and a `prepareInto` where the per-pair
 * work is worth doing once.
 * @module
 */
import { lerp, oklabToSrgb, oklabToSrgbInto, srgbToOklab, srgbToOklabInto, type FlatLayout, type Interp } from '@kinema/core';

/** Core's allocation-free OKLab conversions, re-exported for adapter users. */
export { oklabToSrgbInto, srgbToOklabInto };
import { Color, Euler, Quaternion, SRGBColorSpace, Vector2, Vector3, Vector4 } from 'three';
import { show } from './errors.js';
import type { Metric, VectorSpace } from '@kinema/core';
import { colorOklabStructure, colorStructure, quaternionStructure, vector2Structure, vector3Structure, vector4Structure } from './structure.js';

/** A three.js dictionary with the vector-space and metric structure of `structure.ts`. */
export type StructuredInterp<A> = Interp<A> & VectorSpace<A> & Metric<A>;

const vector2Flat: FlatLayout<Vector2> = {
  size: 2,
  write: (v, out, o) => {
    out[o] = v.x;
    out[o + 1] = v.y;
  },
  read: (src, o) => new Vector2(src[o], src[o + 1]),
};

const vector3Flat: FlatLayout<Vector3> = {
  size: 3,
  write: (v, out, o) => {
    out[o] = v.x;
    out[o + 1] = v.y;
    out[o + 2] = v.z;
  },
  read: (src, o) => new Vector3(src[o], src[o + 1], src[o + 2]),
};

const vector4Flat: FlatLayout<Vector4> = {
  size: 4,
  write: (v, out, o) => {
    out[o] = v.x;
    out[o + 1] = v.y;
    out[o + 2] = v.z;
    out[o + 3] = v.w;
  },
  read: (src, o) => new Vector4(src[o], src[o + 1], src[o + 2], src[o + 3]),
};

/**
 * `THREE.Vector2` componentwise (core's `lerp`: exact at both ends). Its flat layout `[x, y]`
 * gives `linear`/`bezier` streams of it an allocation-free `sampleInto` kernel.
 * @example
 * vector2Interp.interp(0.5, new Vector2(0, 0), new Vector2(2, 4)).toArray(); // [1, 2]
 */
export const vector2Interp: StructuredInterp<Vector2> = /* @__PURE__ */ (() => ({
  ...vector2Structure,
  interp: (t, a, b) => new Vector2(lerp(t, a.x, b.x), lerp(t, a.y, b.y)),
  // Arguments are read before `set` writes, so `out` may alias `a` or `b`.
  interpInto: (out, t, a, b) => out.set(lerp(t, a.x, b.x), lerp(t, a.y, b.y)),
  flat: vector2Flat,
}))();

/**
 * `THREE.Vector3` componentwise (the paper's `Vertex3` instance for three.js vectors), flat
 * layout `[x, y, z]`.
 * @example
 * vector3Interp.interp(0.5, new Vector3(0, 0, 0), new Vector3(2, 4, 6)).toArray(); // [1, 2, 3]
 */
export const vector3Interp: StructuredInterp<Vector3> = /* @__PURE__ */ (() => ({
  ...vector3Structure,
  interp: (t, a, b) => new Vector3(lerp(t, a.x, b.x), lerp(t, a.y, b.y), lerp(t, a.z, b.z)),
  interpInto: (out, t, a, b) => out.set(lerp(t, a.x, b.x), lerp(t, a.y, b.y), lerp(t, a.z, b.z)),
  flat: vector3Flat,
}))();

/**
 * `THREE.Vector4` componentwise, flat layout `[x, y, z, w]`.
 * @example
 * vector4Interp.interp(0.5, new Vector4(0, 0, 0, 0), new Vector4(2, 2, 2, 2)).toArray(); // [1, 1, 1, 1]
 */
export const vector4Interp: StructuredInterp<Vector4> = /* @__PURE__ */ (() => ({
  ...vector4Structure,
  interp: (t, a, b) => new Vector4(lerp(t, a.x, b.x), lerp(t, a.y, b.y), lerp(t, a.z, b.z), lerp(t, a.w, b.w)),
  interpInto: (out, t, a, b) => out.set(lerp(t, a.x, b.x), lerp(t, a.y, b.y), lerp(t, a.z, b.z), lerp(t, a.w, b.w)),
  flat: vector4Flat,
}))();

// ---------------------------------------------------------------------------------------------
// Quaternions: the same guarded slerp as core's quatSlerp / quatSlerpShortest (same operations in
// the same order, so the results agree bit for bit), written on components so it can target `out`.

const NLERP = 0;
const ANTIPODAL = 1;
const SLERP = 2;

/** A slerp between two normalised quaternions, precomputed (components in core's w, x, y, z order). */
interface SlerpPair {
  pw: number;
  px: number;
  py: number;
  pz: number;
  qw: number;
  qx: number;
  qy: number;
  qz: number;
  kind: number;
  theta: number;
  st: number;
  /** Obtuse angle: renormalise inner points (the weights share an error of eps / (1 + dot)). */
  renorm: boolean;
}

function newPair(): SlerpPair {
  return { pw: 1, px: 0, py: 0, pz: 0, qw: 1, qx: 0, qy: 0, qz: 0, kind: NLERP, theta: 0, st: 0, renorm: false };
}

function quatShow(q: Quaternion): string {
  return `Quaternion(${show(q.x)}, ${show(q.y)}, ${show(q.z)}, ${show(q.w)})`;
}

function setupPair(s: SlerpPair, fn: string, a: Quaternion, b: Quaternion, shortest: boolean): SlerpPair {
  const aw = a.w, ax = a.x, ay = a.y, az = a.z;
  const bw = b.w, bx = b.x, by = b.y, bz = b.z;
  const na = Math.sqrt(aw * aw + ax * ax + ay * ay + az * az);
  if (!(na > 0) || !Number.isFinite(na)) throw new RangeError(`${fn}: cannot normalise ${quatShow(a)} (length ${na})`);
  const nb = Math.sqrt(bw * bw + bx * bx + by * by + bz * bz);
  if (!(nb > 0) || !Number.isFinite(nb)) throw new RangeError(`${fn}: cannot normalise ${quatShow(b)} (length ${nb})`);
  s.pw = aw / na;
  s.px = ax / na;
  s.py = ay / na;
  s.pz = az / na;
  s.qw = bw / nb;
  s.qx = bx / nb;
  s.qy = by / nb;
  s.qz = bz / nb;
  let d = s.pw * s.qw + s.px * s.qx + s.py * s.qy + s.pz * s.qz;
  if (shortest && d < 0) {
    s.qw = -s.qw;
    s.qx = -s.qx;
    s.qy = -s.qy;
    s.qz = -s.qz;
    d = -d;
  }
  d = Math.min(1, Math.max(-1, d));
  s.theta = Math.acos(d);
  s.st = Math.sin(s.theta);
  s.kind = s.st < 1e-9 ? (d > 0 ? NLERP : ANTIPODAL) : SLERP;
  s.renorm = d < 0;
  return s;
}

function evalPair(out: Quaternion, s: SlerpPair, u: number): Quaternion {
  const { pw, px, py, pz, qw, qx, qy, qz } = s;
  if (s.kind === SLERP) {
    const wa = Math.sin((1 - u) * s.theta) / s.st;
    const wb = Math.sin(u * s.theta) / s.st;
    const w = wa * pw + wb * qw;
    const x = wa * px + wb * qx;
    const y = wa * py + wb * qy;
    const z = wa * pz + wb * qz;
    if (!s.renorm || u === 0 || u === 1) return out.set(x, y, z, w);
    // acos near -1 is ill-conditioned; the weights' ratio is accurate, so renormalise (as core does).
    const n = Math.sqrt(w * w + x * x + y * y + z * z);
    return out.set(x / n, y / n, z / n, w / n);
  }
  if (s.kind === NLERP) {
    // Identical or parallel inputs: normalised lerp.
    if (u === 0) return out.set(px, py, pz, pw);
    const w = pw + (qw - pw) * u;
    const x = px + (qx - px) * u;
    const y = py + (qy - py) * u;
    const z = pz + (qz - pz) * u;
    const n = Math.sqrt(w * w + x * x + y * y + z * z);
    return out.set(x / n, y / n, z / n, w / n);
  }
  // Antipodal: the great circle through p and the perpendicular (-x, w, -z, y), as core does.
  const c = Math.cos(Math.PI * u);
  const sn = Math.sin(Math.PI * u);
  return out.set(c * px + sn * pw, c * py + sn * -pz, c * pz + sn * py, c * pw + sn * -px);
}

const scratchPair = /* @__PURE__ */ newPair();

function quaternionDict(fn: string, shortest: boolean): StructuredInterp<Quaternion> {
  return {
    ...quaternionStructure,
    prepareInto: (a, b) => {
      const pair = setupPair(newPair(), fn, a, b, shortest);
      return (out, t) => evalPair(out, pair, t);
    },
    interp: (t, a, b) => evalPair(new Quaternion(), setupPair(scratchPair, fn, a, b, shortest), t),
    // setupPair reads every component of a and b before evalPair writes out: aliasing is safe.
    interpInto: (out, t, a, b) => evalPair(out, setupPair(scratchPair, fn, a, b, shortest), t),
    prepare: (a, b) => {
      const pair = setupPair(newPair(), fn, a, b, shortest);
      return (t) => evalPair(new Quaternion(), pair, t);
    },
    // The bulk kernel of `linear(I, a, b)`: `[x, y, z, w]` per frame (three.js's `toArray` order).
    prepareFill: (a, b) => {
      const pair = setupPair(newPair(), fn, a, b, shortest);
      const q = new Quaternion();
      const { pw, px, py, pz, qw, qx, qy, qz, theta, st, renorm } = pair;
      return {
        width: 4,
        fill: (base, out, offset, stride) => {
          for (let i = 0, o = offset; i < base.length; i++, o += stride) {
            const u = base[i] as number;
            if (pair.kind === SLERP) {
              // evalPair's main case, inline so no number is boxed per frame.
              const wa = Math.sin((1 - u) * theta) / st;
              const wb = Math.sin(u * theta) / st;
              let w = wa * pw + wb * qw;
              let x = wa * px + wb * qx;
              let y = wa * py + wb * qy;
              let z = wa * pz + wb * qz;
              if (renorm && u !== 0 && u !== 1) {
                const n = Math.sqrt(w * w + x * x + y * y + z * z);
                w /= n;
                x /= n;
                y /= n;
                z /= n;
              }
              out[o] = x;
              out[o + 1] = y;
              out[o + 2] = z;
              out[o + 3] = w;
            } else {
              evalPair(q, pair, u);
              out[o] = q.x;
              out[o + 1] = q.y;
              out[o + 2] = q.z;
              out[o + 3] = q.w;
            }
          }
        },
      };
    },
  };
}

/**
 * `THREE.Quaternion` by slerp, faithful to the paper like core's `quatSlerp`: inputs normalised,
 * dot clamped, normalised lerp for (near-)identical inputs, a perpendicular great circle for
 * antipodal ones, no hemisphere flip (it may turn the long way). A `RangeError` for a zero
 * quaternion. `prepare` computes the angle once per pair.
 * @example
 * quaternionInterp.interp(0.5, new Quaternion(0, 0, 0, 1), new Quaternion(1, 0, 0, 0)).toArray(); // ≈ [0.7071, 0, 0, 0.7071]
 */
export const quaternionInterp: StructuredInterp<Quaternion> = /* @__PURE__ */ quaternionDict('quaternionInterp', false);

/**
 * `THREE.Quaternion` by slerp along the shorter arc (`b` is negated when the dot is negative), like
 * core's `quatSlerpShortest`.
 * @example
 * quaternionShortestInterp.interp(1, new Quaternion(0, 0, 0, 1), new Quaternion(0, 0, 0, -1)).toArray(); // [-0, -0, -0, 1]
 */
export const quaternionShortestInterp: StructuredInterp<Quaternion> = /* @__PURE__ */ quaternionDict('quaternionShortestInterp', true);

// ---------------------------------------------------------------------------------------------
// Colours.

function newColor(r: number, g: number, b: number): Color {
  // Assign the fields directly: they are the working-space components, no conversion wanted.
  const c = new Color();
  c.r = r;
  c.g = g;
  c.b = b;
  return c;
}

const colorFlat: FlatLayout<Color> = {
  size: 3,
  write: (v, out, o) => {
    out[o] = v.r;
    out[o + 1] = v.g;
    out[o + 2] = v.b;
  },
  read: (src, o) => newColor(src[o] as number, src[o + 1] as number, src[o + 2] as number),
};

/**
 * `THREE.Color` componentwise in the linear working space (how `THREE.Color` stores r, g, b),
 * exact at both ends. Flat layout: working-space `[r, g, b]`.
 * @example
 * colorInterp.interp(0.5, new Color(1, 0, 0), new Color(0, 0, 1)).toArray(); // [0.5, 0, 0.5] (linear sRGB)
 */
export const colorInterp: StructuredInterp<Color> = /* @__PURE__ */ (() => ({
  ...colorStructure,
  interp: (t, a, b) => newColor(lerp(t, a.r, b.r), lerp(t, a.g, b.g), lerp(t, a.b, b.b)),
  interpInto: (out, t, a, b) => {
    const r = lerp(t, a.r, b.r);
    const g = lerp(t, a.g, b.g);
    const bl = lerp(t, a.b, b.b);
    out.r = r;
    out.g = g;
    out.b = bl;
    return out;
  },
  flat: colorFlat,
}))();

const rgbA = { r: 0, g: 0, b: 0 };
const rgbB = { r: 0, g: 0, b: 0 };
const labA = /* @__PURE__ */ new Float64Array(3);
const labB = /* @__PURE__ */ new Float64Array(3);
const rgbOut = /* @__PURE__ */ new Float64Array(3);

function oklabColor(la: readonly number[], lb: readonly number[], t: number): Color {
  const rgb = oklabToSrgb([lerp(t, la[0] as number, lb[0] as number), lerp(t, la[1] as number, lb[1] as number), lerp(t, la[2] as number, lb[2] as number)]);
  return new Color().setRGB(rgb[0], rgb[1], rgb[2], SRGBColorSpace);
}

function srgbOf(c: Color): [number, number, number] {
  c.getRGB(rgbA, SRGBColorSpace);
  return [rgbA.r, rgbA.g, rgbA.b];
}

/**
 * `THREE.Color` through OKLab: the sRGB values (`getRGB(target, SRGBColorSpace)`) go through core's
 * `srgbToOklab`, are interpolated there, and come back with `oklabToSrgb` and
 * `setRGB(r, g, b, SRGBColorSpace)`. Even perceived lightness; endpoints are exact copies.
 * `prepare` converts the endpoints once.
 * @example
 * const c = colorOklabInterp.interp(0.5, new Color(1, 0, 0), new Color(0, 0, 1));
 * c.getRGB({ r: 0, g: 0, b: 0 }, SRGBColorSpace); // ≈ { r: 0.5504, g: 0.3256, b: 0.6365 } (core's oklabInterp of the same sRGB colours)
 */
export const colorOklabInterp: StructuredInterp<Color> = /* @__PURE__ */ (() => ({
  ...colorOklabStructure,
  prepareInto: (a, b) => {
    const ca = a.clone();
    const cb = b.clone();
    const pa = new Float64Array(3);
    const pb = new Float64Array(3);
    const ra = ca.getRGB({ r: 0, g: 0, b: 0 }, SRGBColorSpace);
    const rb = cb.getRGB({ r: 0, g: 0, b: 0 }, SRGBColorSpace);
    srgbToOklabInto(pa, ra.r, ra.g, ra.b);
    srgbToOklabInto(pb, rb.r, rb.g, rb.b);
    const rgb = new Float64Array(3);
    return (out, t) => {
      if (t === 0) return out.copy(ca);
      if (t === 1) return out.copy(cb);
      oklabToSrgbInto(rgb, lerp(t, pa[0] as number, pb[0] as number), lerp(t, pa[1] as number, pb[1] as number), lerp(t, pa[2] as number, pb[2] as number));
      return out.setRGB(rgb[0] as number, rgb[1] as number, rgb[2] as number, SRGBColorSpace);
    };
  },
  interp: (t, a, b) => {
    if (t === 0) return a.clone();
    if (t === 1) return b.clone();
    return oklabColor(srgbToOklab(srgbOf(a)), srgbToOklab(srgbOf(b)), t);
  },
  interpInto: (out, t, a, b) => {
    if (t === 0) return out.copy(a);
    if (t === 1) return out.copy(b);
    a.getRGB(rgbA, SRGBColorSpace);
    b.getRGB(rgbB, SRGBColorSpace);
    srgbToOklabInto(labA, rgbA.r, rgbA.g, rgbA.b);
    srgbToOklabInto(labB, rgbB.r, rgbB.g, rgbB.b);
    oklabToSrgbInto(rgbOut, lerp(t, labA[0] as number, labB[0] as number), lerp(t, labA[1] as number, labB[1] as number), lerp(t, labA[2] as number, labB[2] as number));
    return out.setRGB(rgbOut[0] as number, rgbOut[1] as number, rgbOut[2] as number, SRGBColorSpace);
  },
  prepare: (a, b) => {
    const ca = a.clone();
    const cb = b.clone();
    const la = srgbToOklab(srgbOf(ca));
    const lb = srgbToOklab(srgbOf(cb));
    return (t) => (t === 0 ? ca.clone() : t === 1 ? cb.clone() : oklabColor(la, lb, t));
  },
  // The bulk kernel of `linear(I, a, b)`: working-space `[r, g, b]` per frame, as `colorInterp`'s layout.
  prepareFill: (a, b) => {
    const ca = a.clone();
    const cb = b.clone();
    // The endpoints' OKLab values, once per pair (the same numbers interpInto computes per call).
    const la = new Float64Array(3);
    const lb = new Float64Array(3);
    const sa = ca.getRGB({ r: 0, g: 0, b: 0 }, SRGBColorSpace);
    const sb = cb.getRGB({ r: 0, g: 0, b: 0 }, SRGBColorSpace);
    srgbToOklabInto(la, sa.r, sa.g, sa.b);
    srgbToOklabInto(lb, sb.r, sb.g, sb.b);
    const rgb = new Float64Array(3);
    const c = new Color();
    return {
      width: 3,
      fill: (base, out, offset, stride) => {
        for (let i = 0, o = offset; i < base.length; i++, o += stride) {
          const t = base[i] as number;
          if (t === 0) c.copy(ca);
          else if (t === 1) c.copy(cb);
          else {
            oklabToSrgbInto(rgb, lerp(t, la[0] as number, lb[0] as number), lerp(t, la[1] as number, lb[1] as number), lerp(t, la[2] as number, lb[2] as number));
            c.setRGB(rgb[0] as number, rgb[1] as number, rgb[2] as number, SRGBColorSpace);
          }
          out[o] = c.r;
          out[o + 1] = c.g;
          out[o + 2] = c.b;
        }
      },
    };
  },
}))();

// ---------------------------------------------------------------------------------------------
// Euler angles.

const eulerQa = /* @__PURE__ */ new Quaternion();
const eulerQb = /* @__PURE__ */ new Quaternion();
const eulerQ = /* @__PURE__ */ new Quaternion();
const eulerPair = /* @__PURE__ */ newPair();

function eulerInto(out: Euler, t: number, a: Euler, b: Euler): Euler {
  const order = a.order; // read before out (which may be a) is written
  eulerQa.setFromEuler(a);
  eulerQb.setFromEuler(b);
  evalPair(eulerQ, setupPair(eulerPair, 'eulerInterp', eulerQa, eulerQb, true), t);
  return out.setFromQuaternion(eulerQ, order);
}

/**
 * `THREE.Euler` through quaternions: both to quaternions, slerp along the shorter arc, back to
 * Euler angles in the order of `a`. Endpoints and identity hold as rotations (the angles come back
 * in three.js's canonical ranges).
 * @example
 * eulerInterp.interp(0.5, new Euler(0, 0, 0), new Euler(0, Math.PI / 2, 0)).toArray(); // ≈ [0, 0.7854, 0, 'XYZ']
 */
export const eulerInterp: Interp<Euler> = {
  interp: (t, a, b) => eulerInto(new Euler(0, 0, 0, a.order), t, a, b),
  interpInto: eulerInto,
};
