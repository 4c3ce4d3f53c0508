/**
 * The sine of the slerp weights of the instance-matrix loop, inline: `Math.sin` is a call out of
 * the optimised loop in V8 (about 10 ns in Chromium with the spills around it, half of the loop's
 * time at 10^5 instances), this polynomial a dozen multiply-adds.
 *
 * Law (tested): for `x` in `[0, π/2]`, `sinQuarter(x)` is within 8 ulp of `Math.sin(x)` (relative
 * error below 2e-15; the fit's own error is 5.8e-16, evaluation adds a few roundings), and
 * `sinQuarter(0)` is 0. Outside `[0, π/2]` it is not a sine: callers keep `Math.sin` there.
 * @module
 */

// sin x = x · P(x²) on [0, π/2], P of degree 7 in x² with P(0) = 1: a least-squares fit of the
// relative error, iteratively reweighted to near-minimax (max relative error 5.8e-16 there).
const c1 = -0.16666666666665966;
const c2 = 0.00833333333327592;
const c3 = -0.00019841269823222502;
const c4 = 2.7557316421292097e-6;
const c5 = -2.5051870883440584e-8;
const c6 = 1.6047844631562355e-10;
const c7 = -7.370662766224523e-13;

/**
 * `sin x` for `x` in `[0, π/2]` (see the module notes), evaluated by Estrin's scheme so the
 * multiply-adds run in parallel rather than in one chain.
 * @internal
 */
export function sinQuarter(x: number): number {
  const z = x * x;
  const z2 = z * z;
  const z4 = z2 * z2;
  return x * (1 + c1 * z + (c2 + c3 * z) * z2 + (c4 + c5 * z + (c6 + c7 * z) * z2) * z4);
}
