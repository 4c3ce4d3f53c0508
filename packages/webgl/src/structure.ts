/**
 * Vector-space and metric structure (core's `VectorSpace` and `Metric`) for the three.js value
 * types, spread into the dictionaries of `interp.ts`:
 * - `Vector2`, `Vector3`, `Vector4`: componentwise ℝⁿ, Euclidean distance;
 * - `Color` (`colorInterp`): componentwise in the linear working space (how `Color` stores r, g,
 *   b), Euclidean distance there; `colorOklabInterp`: OKLab of the colour (core's sRGB transfer
 *   and matrices on the working-space components), ΔE_OK distance. `colorOklabInterp.interp`
 *   goes through three.js's `getRGB`/`setRGB`, whose sRGB transfer differs from core's by about
 *   1e-5, so its values and this structure's agree to that;
 * - `Quaternion`: core's logarithm chart at the identity (`add(p, q) = exp(log p + log q)`,
 *   `scale(s, q) = exp(s·log q)`), distance the rotation angle (`quatAngle`).
 *
 * Laws (property-tested in `tests/unit/webgl/structure.test.ts`): the vector-space axioms within
 * 1e-9·(1 + magnitude) (quaternions while the logarithms stay below π), the metric axioms; `*Into(out, …)` write what the fresh forms return, `out` may be
 * an argument. `zero` values are frozen.
 * @module
 */
import { linearToSrgb, oklabToSrgbInto, qexp, qlog, quatAngle, srgbToLinear, srgbToOklabInto, type Metric, type Quat, type VectorSpace } from '@kinema/core';
import { Color, Quaternion, Vector2, Vector3, Vector4 } from 'three';

type Structure<A> = VectorSpace<A> & Metric<A> & Required<Pick<VectorSpace<A>, 'addInto' | 'subInto' | 'scaleInto'>>;

/** `Vector2` as ℝ² with the Euclidean metric. */
export const vector2Structure: Structure<Vector2> = {
  zero: /* @__PURE__ */ Object.freeze(/* @__PURE__ */ new Vector2(0, 0)),
  add: (a, b) => new Vector2(a.x + b.x, a.y + b.y),
  sub: (a, b) => new Vector2(a.x - b.x, a.y - b.y),
  scale: (s, a) => new Vector2(s * a.x, s * a.y),
  addInto: (o, a, b) => o.set(a.x + b.x, a.y + b.y),
  subInto: (o, a, b) => o.set(a.x - b.x, a.y - b.y),
  scaleInto: (o, s, a) => o.set(s * a.x, s * a.y),
  distance: (a, b) => Math.hypot(a.x - b.x, a.y - b.y),
};

/** `Vector3` as ℝ³ with the Euclidean metric. */
export const vector3Structure: Structure<Vector3> = {
  zero: /* @__PURE__ */ Object.freeze(/* @__PURE__ */ new Vector3(0, 0, 0)),
  add: (a, b) => new Vector3(a.x + b.x, a.y + b.y, a.z + b.z),
  sub: (a, b) => new Vector3(a.x - b.x, a.y - b.y, a.z - b.z),
  scale: (s, a) => new Vector3(s * a.x, s * a.y, s * a.z),
  addInto: (o, a, b) => o.set(a.x + b.x, a.y + b.y, a.z + b.z),
  subInto: (o, a, b) => o.set(a.x - b.x, a.y - b.y, a.z - b.z),
  scaleInto: (o, s, a) => o.set(s * a.x, s * a.y, s * a.z),
  distance: (a, b) => Math.hypot(a.x - b.x, a.y - b.y, a.z - b.z),
};

/** `Vector4` as ℝ⁴ with the Euclidean metric. */
export const vector4Structure: Structure<Vector4> = {
  zero: /* @__PURE__ */ Object.freeze(/* @__PURE__ */ new Vector4(0, 0, 0, 0)),
  add: (a, b) => new Vector4(a.x + b.x, a.y + b.y, a.z + b.z, a.w + b.w),
  sub: (a, b) => new Vector4(a.x - b.x, a.y - b.y, a.z - b.z, a.w - b.w),
  scale: (s, a) => new Vector4(s * a.x, s * a.y, s * a.z, s * a.w),
  addInto: (o, a, b) => o.set(a.x + b.x, a.y + b.y, a.z + b.z, a.w + b.w),
  subInto: (o, a, b) => o.set(a.x - b.x, a.y - b.y, a.z - b.z, a.w - b.w),
  scaleInto: (o, s, a) => o.set(s * a.x, s * a.y, s * a.z, s * a.w),
  distance: (a, b) => Math.hypot(a.x - b.x, a.y - b.y, a.z - b.z, a.w - b.w),
};

function linearColor(r: number, g: number, b: number, out: Color = new Color()): Color {
  out.r = r;
  out.g = g;
  out.b = b;
  return out;
}

/** `Color` componentwise in the linear working space, Euclidean distance of r, g, b. */
export const colorStructure: Structure<Color> = {
  zero: /* @__PURE__ */ Object.freeze(/* @__PURE__ */ linearColor(0, 0, 0)),
  add: (a, b) => linearColor(a.r + b.r, a.g + b.g, a.b + b.b),
  sub: (a, b) => linearColor(a.r - b.r, a.g - b.g, a.b - b.b),
  scale: (s, a) => linearColor(s * a.r, s * a.g, s * a.b),
  addInto: (o, a, b) => linearColor(a.r + b.r, a.g + b.g, a.b + b.b, o),
  subInto: (o, a, b) => linearColor(a.r - b.r, a.g - b.g, a.b - b.b, o),
  scaleInto: (o, s, a) => linearColor(s * a.r, s * a.g, s * a.b, o),
  distance: (a, b) => Math.hypot(a.r - b.r, a.g - b.g, a.b - b.b),
};

// Core's sRGB transfer functions (srgbToLinear/linearToSrgb: odd-symmetric, exact inverses to
// rounding), so the chart is a bijection of ℝ³: three.js's own (Color.getRGB/setRGB) are linear
// below zero and round-trip to only about 1e-5, which would break the axioms for out-of-gamut sums.

const la = /* @__PURE__ */ new Float64Array(3);
const lb = /* @__PURE__ */ new Float64Array(3);
const rgb = /* @__PURE__ */ new Float64Array(3);

function lab(out: Float64Array, c: Color): void {
  srgbToOklabInto(out, linearToSrgb(c.r), linearToSrgb(c.g), linearToSrgb(c.b));
}

/** `out` = the colour of `s·OKLab(a) + r·OKLab(b)`; `out` may be `a` or `b`. */
function labCombine(out: Color, a: Color, b: Color, s: number, r: number): Color {
  lab(la, a);
  lab(lb, b);
  oklabToSrgbInto(rgb, s * (la[0] as number) + r * (lb[0] as number), s * (la[1] as number) + r * (lb[1] as number), s * (la[2] as number) + r * (lb[2] as number));
  return linearColor(srgbToLinear(rgb[0] as number), srgbToLinear(rgb[1] as number), srgbToLinear(rgb[2] as number), out);
}

/** `Color` as a vector space in OKLab (of its sRGB values), ΔE_OK distance. */
export const colorOklabStructure: Structure<Color> = {
  zero: /* @__PURE__ */ Object.freeze(/* @__PURE__ */ linearColor(0, 0, 0)),
  add: (a, b) => labCombine(new Color(), a, b, 1, 1),
  sub: (a, b) => labCombine(new Color(), a, b, 1, -1),
  scale: (s, a) => labCombine(new Color(), a, a, s, 0),
  addInto: (o, a, b) => labCombine(o, a, b, 1, 1),
  subInto: (o, a, b) => labCombine(o, a, b, 1, -1),
  scaleInto: (o, s, a) => labCombine(o, a, a, s, 0),
  distance: (a, b) => {
    lab(la, a);
    lab(lb, b);
    return Math.hypot((la[0] as number) - (lb[0] as number), (la[1] as number) - (lb[1] as number), (la[2] as number) - (lb[2] as number));
  },
};

const core = (q: Quaternion): Quat => [q.w, q.x, q.y, q.z];

function quatCombine(out: Quaternion, a: Quaternion, b: Quaternion, s: number, r: number): Quaternion {
  const p = qlog(core(a));
  const q = r === 0 ? p : qlog(core(b));
  const e = qexp([s * p[0] + r * q[0], s * p[1] + r * q[1], s * p[2] + r * q[2], s * p[3] + r * q[3]]);
  return out.set(e[1], e[2], e[3], e[0]);
}

/** `Quaternion` through core's logarithm chart; distance the rotation angle. */
export const quaternionStructure: Structure<Quaternion> = {
  zero: /* @__PURE__ */ Object.freeze(/* @__PURE__ */ new Quaternion(0, 0, 0, 1)),
  add: (a, b) => quatCombine(new Quaternion(), a, b, 1, 1),
  sub: (a, b) => quatCombine(new Quaternion(), a, b, 1, -1),
  scale: (s, a) => quatCombine(new Quaternion(), a, a, s, 0),
  addInto: (o, a, b) => quatCombine(o, a, b, 1, 1),
  subInto: (o, a, b) => quatCombine(o, a, b, 1, -1),
  scaleInto: (o, s, a) => quatCombine(o, a, a, s, 0),
  distance: (a, b) => quatAngle(core(a), core(b)),
};
