/**
 * Tangents: `derivative(x, V)` is the stream of `dx/dt`, the velocity with respect to the base
 * value.
 *
 * - Exact hodographs for `bezier`, `catmullRom` (every `alpha`), `bSpline` and `slidingWindow`
 *   (open, through the ends, closed) over a dictionary with a flat layout (numbers, `vecN`,
 *   `color4Interp(numberInterp)`, the three.js vectors): such a curve is a cubic polynomial per
 *   component and window, and its derivative is the quadratic `c1 + 2 c2 u + 3 c3 u²` of its
 *   power-basis coefficients times the windows per unit of `t` (`k` for `k` windows). At a window
 *   boundary the window the value came from is used. Uniform Catmull-Rom and B-spline windows are
 *   C¹ there, so both sides agree; a non-uniform Catmull-Rom window (`alpha > 0`) is only G¹
 *   there: every window gets the same share of `t`, so the tangent keeps its direction but its
 *   length jumps by the ratio of the neighbouring knot intervals.
 *   These streams carry a `sampleInto` kernel.
 * - Any other pointwise stream over a vector space: the central difference
 *   `(x(t + h) − x(t − h)) / 2h` with `h = 2⁻¹⁷` (about 7.6e-6, near the cube root of the double
 *   epsilon, balancing the truncation error `h²/6 · |x‴|` against the rounding error
 *   `ε · |x| / h`: about 1e-10 for curves of unit size and unit parameter scale). `t ± h` are
 *   exact in doubles for `|t| < 2³⁵`. For quaternions the vector space is the logarithm chart, so
 *   this is the derivative of the chart coordinates.
 *
 * Laws (tested): the hodographs agree with central differences of the curve to 1e-6 relative,
 * and with the generic central difference; the derivative of `linear(I, a, b)` is `b − a` to
 * rounding (a central difference of a line).
 * @module
 */
import { show } from '../errors.js';
import type { Interp } from '../interp/interp.js';
import type { VectorSpace } from '../interp/structure.js';
import { segmentTableFill } from './fill.js';
import { splineInfo } from './generators.js';
import { catmullRomCoefficients } from './splines.js';
import { checkStream, pointwise, type Stream } from './stream.js';

/** The central-difference step of {@link derivative} for streams without an exact hodograph. */
export const DERIVATIVE_STEP = 2 ** -17;

function cubicCoefficients(kind: 'bezier' | 'bSpline' | 'catmullRom', p: Float64Array, dt0: number, dt1: number, dt2: number, C: Float64Array): void {
  const p0 = p[0] as number, p1 = p[1] as number, p2 = p[2] as number, p3 = p[3] as number;
  if (kind === 'bezier') {
    C[0] = p0;
    C[1] = 3 * (p1 - p0);
    C[2] = 3 * (p2 - 2 * p1 + p0);
    C[3] = p3 - p0 + 3 * (p1 - p2);
  } else if (kind === 'bSpline') {
    C[0] = (p0 + 4 * p1 + p2) / 6;
    C[1] = 0.5 * (p2 - p0);
    C[2] = 0.5 * (p0 + p2) - p1;
    C[3] = (p3 - p0 + 3 * (p1 - p2)) / 6;
  } else {
    catmullRomCoefficients(p0, p1, p2, p3, dt0, dt1, dt2, C, 0);
  }
}

/**
 * The tangent stream `dx/dt` of `x` (see the module notes): exact for the spline generators over
 * a flat dictionary, a central difference with step {@link DERIVATIVE_STEP} over the vector space
 * `V` for any other pointwise stream. `V` may be omitted for an exact hodograph.
 * @example
 * sample(derivative(bezier(numberInterp, 0, 1, 2, 3)), baseWith(2)); // [3, 3, 3]
 * sample(derivative(pointwise((t) => t * t), numberInterp), [0.5]); // ≈ [1]
 */
export function derivative<A>(x: Stream<A>, V?: VectorSpace<A>): Stream<A> {
  checkStream('derivative', 'x', x);
  const info = splineInfo(x);
  const flat = info?.dict.flat;
  if (info && flat) {
    const I = info.dict as Interp<A>;
    const k = info.quads.length;
    const kind = info.kind;
    const C = new Float64Array(4);
    const coefficientsOf = (j: number, _c: number, p: Float64Array, T: Float64Array, at: number): void => {
      cubicCoefficients(kind, p, info.knots[3 * j] as number, info.knots[3 * j + 1] as number, info.knots[3 * j + 2] as number, C);
      T[at] = k * (C[1] as number);
      T[at + 1] = k * 2 * (C[2] as number);
      T[at + 2] = k * 3 * (C[3] as number);
      T[at + 3] = 0;
    };
    const extras = segmentTableFill(I, info.quads, coefficientsOf, info.periodic);
    const fill = extras.fill;
    const w = flat.size;
    if (fill) {
      const tb = [0];
      return pointwise((t: number): A => {
        const out = new Float64Array(w);
        tb[0] = t;
        fill(tb, out, 0, 1);
        return flat.read(out, 0);
      }, extras);
    }
  }
  const point = x.point;
  if (typeof point !== 'function') throw new TypeError(`derivative: x must be a pointwise stream, got ${show(x)}`);
  if (typeof V !== 'object' || V === null || typeof V.sub !== 'function' || typeof V.scale !== 'function') {
    throw new TypeError(`derivative: a stream without an exact hodograph needs a vector-space dictionary (sub, scale), got ${show(V)}`);
  }
  const h = DERIVATIVE_STEP;
  const { sub, scale } = V;
  return pointwise((t) => scale(1 / (2 * h), sub(point(t + h), point(t - h))));
}
