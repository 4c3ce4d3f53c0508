/**
 * The damped harmonic oscillator in closed form: the kernel behind `springEasing`, `spring` and
 * `retarget` (`motion/spring.ts`).
 *
 * The displacement from the target, u = x − target, solves m·u″ + d·u′ + k·u = 0. With
 * α = d / (2m) (the decay rate), ω0² = k / m and β² = ω0² − α² = (4km − d²) / (4m²), every
 * solution is u(t) = u0·P(t) + v0·Q(t) with
 *
 *   Q(t) = e^(−αt)·S(t),  P(t) = e^(−αt)·(C(t) + α·S(t)),
 *   Q′(t) = e^(−αt)·(C(t) − α·S(t)),  P′(t) = −ω0²·e^(−αt)·S(t),
 *
 * where C(t) = g(β²t²) and S(t) = t·f(β²t²) for the entire functions
 * g(z) = Σ (−z)^j / (2j)! and f(z) = Σ (−z)^j / (2j + 1)!: C = cos βt and S = sin(βt) / β when
 * under-damped (β² > 0), C = 1 and S = t when critically damped, C = cosh γt and S = sinh(γt) / γ
 * with γ² = −β² when over-damped. All three regimes are one formula in β², so the solution is
 * continuous (indeed analytic) in the damping ratio through ζ = 1. It is evaluated in a form that
 * loses no precision anywhere:
 *
 * - |β²t²| < 1/100: the power series of f and g (seven terms, error below 1e-17 relative), so
 *   nothing divides by a vanishing β or γ near critical damping;
 * - under-damped: `sin(βt) / β` and `cos(βt)`, both accurate to rounding for every βt;
 * - over-damped: with the slow rate r1 = α − γ computed as ω0² / (α + γ) (no cancellation when
 *   ζ ≫ 1), e^(−αt)·C = e^(−r1·t)·(1 + e^(−2γt)) / 2 and
 *   e^(−αt)·S = −e^(−r1·t)·expm1(−2γt) / (2γ): no overflowing cosh or sinh, no cancellation.
 *
 * β² itself is computed as (4km − d²) / (4m²), exact to rounding relative to ω0².
 *
 * Settling (the `settle` function): with ρ = α (under- and critically damped) or ρ = r1
 * (over-damped) and L = 1/β, ∞ or 1/(2γ), |e^(−αt)·C| ≤ e^(−ρt) and
 * |e^(−αt)·S| ≤ e^(−ρt)·min(t, L) for every t ≥ 0. Hence for any norm
 *   ‖u(t)‖ ≤ e^(−ρt)·(‖u0‖ + ‖v0 + α·u0‖·min(t, L)),
 *   ‖u′(t)‖ ≤ e^(−ρt)·(‖v0‖ + ‖ω0²·u0 + α·v0‖·min(t, L)).
 * When critically or over-damped, C and S are positive, so the tighter, exact bounds
 * ‖u(t)‖ ≤ ‖u0‖·e^(−αt)C + ‖v0 + α·u0‖·e^(−αt)S (and the same for u′) are used: they tend to the
 * critical ones as ζ → 1⁺ (smoothly: they are even in γ), and the under-damped ones equal the
 * critical ones while t < 1/β, so settle times are continuous through ζ = 1. Each bound rises at
 * most once and then falls, so the last time it reaches a threshold is found by bisection to
 * rounding (`settle`): no fixed-step scan that could miss a late excursion. After that time the
 * threshold holds forever, guaranteed.
 * @module
 */

/** The regime of an oscillator, from its damping ratio ζ = d / (2√(km)). */
export type SpringRegime = 'under-damped' | 'critically damped' | 'over-damped';

/** Below this |β²t²| the power series of f and g are used. */
const SERIES = 1e-2;

/** f(z) = sin(√z) / √z = Σ (−z)^j / (2j + 1)!, for |z| < SERIES (terms to j = 6). */
function fSeries(z: number): number {
  return 1 - (z / 6) * (1 - (z / 20) * (1 - (z / 42) * (1 - (z / 72) * (1 - (z / 110) * (1 - z / 156)))));
}

/** g(z) = cos(√z) = Σ (−z)^j / (2j)!, for |z| < SERIES (terms to j = 6). */
function gSeries(z: number): number {
  return 1 - (z / 2) * (1 - (z / 12) * (1 - (z / 30) * (1 - (z / 56) * (1 - (z / 90) * (1 - z / 132)))));
}

/**
 * A solved oscillator m·u″ + d·u′ + k·u = 0. `basis(t)` sets `ec` = e^(−αt)·C(t) and
 * `es` = e^(−αt)·S(t) (fields, so evaluating allocates nothing).
 */
export class Oscillator {
  /** The decay rate α = d / (2m). */
  readonly alpha: number;
  /** ω0² = k / m. */
  readonly omega2: number;
  /** β² = ω0² − α²: positive when under-damped, negative when over-damped. */
  readonly beta2: number;
  /** The damping ratio ζ = d / (2√(km)). */
  readonly zeta: number;
  /** The slowest decay rate of the envelope (α, or r1 = α − γ when over-damped). */
  readonly rho: number;
  /** The bound of |S| beyond which it stops growing like t (1/β, ∞, 1/(2γ)). */
  readonly limit: number;
  readonly regime: SpringRegime;
  private readonly beta: number;
  private readonly gamma: number;
  private readonly r1: number;
  /** e^(−αt)·C(t) after `basis(t)`. */
  ec = 1;
  /** e^(−αt)·S(t) after `basis(t)`. */
  es = 0;

  constructor(
    readonly stiffness: number,
    readonly damping: number,
    readonly mass: number,
  ) {
    const k = stiffness, d = damping, m = mass;
    this.alpha = d / (2 * m);
    this.omega2 = k / m;
    this.beta2 = (4 * k * m - d * d) / (4 * m * m);
    this.zeta = d / (2 * Math.sqrt(k * m));
    if (this.beta2 > 0) {
      this.regime = 'under-damped';
      this.beta = Math.sqrt(this.beta2);
      this.gamma = 0;
      this.r1 = this.alpha;
      this.rho = this.alpha;
      this.limit = 1 / this.beta;
    } else if (this.beta2 < 0) {
      this.regime = 'over-damped';
      this.beta = 0;
      this.gamma = Math.sqrt(-this.beta2);
      this.r1 = this.omega2 / (this.alpha + this.gamma);
      this.rho = this.r1;
      this.limit = 1 / (2 * this.gamma);
    } else {
      this.regime = 'critically damped';
      this.beta = 0;
      this.gamma = 0;
      this.r1 = this.alpha;
      this.rho = this.alpha;
      this.limit = Infinity;
    }
  }

  /** `[α, β², β, γ, r1]`: what {@link basis} reads, for an evaluation written out in place (`springEasing`'s). */
  packed(): Float64Array {
    return Float64Array.of(this.alpha, this.beta2, this.beta, this.gamma, this.r1);
  }

  /** Sets `ec` and `es` for time `t >= 0`. */
  basis(t: number): void {
    const z = this.beta2 * t * t;
    if (z < SERIES && z > -SERIES) {
      const e = Math.exp(-this.alpha * t);
      this.ec = e * gSeries(z);
      this.es = e * t * fSeries(z);
    } else if (z > 0) {
      const e = Math.exp(-this.alpha * t);
      const bt = this.beta * t;
      this.ec = e * Math.cos(bt);
      this.es = (e * Math.sin(bt)) / this.beta;
    } else {
      const g = this.gamma;
      const e1 = Math.exp(-this.r1 * t);
      const m = Math.expm1(-2 * g * t);
      this.ec = e1 * (1 + (1 + m)) * 0.5;
      this.es = (-e1 * m) / (2 * g);
    }
  }

  /**
   * The bound of the module comment, B(t) = e^(−αt)·(a·Ĉ(t) + b·Ŝ(t)) for `a, b >= 0`: Ĉ = 1 and
   * Ŝ = min(t, 1/β) when under-damped, Ĉ = C and Ŝ = S (both >= 0) otherwise.
   */
  bound(a: number, b: number, t: number): number {
    if (this.regime === 'under-damped') return Math.exp(-this.alpha * t) * (a + b * Math.min(t, this.limit));
    this.basis(t);
    return a * this.ec + b * this.es;
  }

  /** The sign of B′(t) (B of {@link bound}), computed without dividing by β or γ. */
  private rising(a: number, b: number, t: number): boolean {
    if (this.regime === 'under-damped') return (t < this.limit ? b : 0) > this.alpha * (a + b * Math.min(t, this.limit));
    // B′ = (b − αa)·e^(−αt)C + (−β²a − αb)·e^(−αt)S, since C′ = −β²S and S′ = C.
    this.basis(t);
    return (b - this.alpha * a) * this.ec + (-this.beta2 * a - this.alpha * b) * this.es > 0;
  }

  /**
   * The last time `t >= 0` at which B(t) (see {@link bound}) reaches `eps`, 0 when it never does.
   * B rises at most once and then falls (B′ changes sign at most once in every regime), so its
   * peak and then the crossing after it are found by bisection to rounding: robust, no step
   * that could miss an excursion. After the returned time, B < `eps` for ever.
   */
  settle(a: number, b: number, eps: number): number {
    if (!(a > 0 || b > 0)) return 0;
    const scale = 1 / this.rho;
    // The peak: B′(0) <= 0 means B falls from the start.
    let peak = 0;
    if (this.rising(a, b, 0)) {
      let lo = 0, hi = scale;
      for (let i = 0; i < 2100 && this.rising(a, b, hi); i++) {
        lo = hi;
        hi *= 2;
      }
      for (let i = 0; i < 200 && hi - lo > 1e-15 * hi; i++) {
        const mid = 0.5 * (lo + hi);
        if (this.rising(a, b, mid)) lo = mid;
        else hi = mid;
      }
      peak = lo;
    }
    if (!(this.bound(a, b, peak) >= eps)) return 0;
    let lo = peak, hi = peak + scale;
    for (let i = 0; i < 2100 && this.bound(a, b, hi) >= eps; i++) {
      lo = hi;
      hi = peak + 2 * (hi - peak);
    }
    for (let i = 0; i < 200 && hi - lo > 1e-15 * hi; i++) {
      const mid = 0.5 * (lo + hi);
      if (this.bound(a, b, mid) >= eps) lo = mid;
      else hi = mid;
    }
    return hi;
  }
}
