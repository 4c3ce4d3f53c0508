/**
 * A reference integrator for the spring tests: classical RK4 on m·x″ + d·x′ + k·(x − target) = 0
 * with a fixed step far below every time scale of the spring (1/ω0 and m/d), so its own error
 * (about (hλ)^4 per unit of λt) is many orders below the 1e-6 the tests allow.
 */

/** Spring constants for the reference integrator. */
export interface Physics {
  readonly stiffness: number;
  readonly damping: number;
  readonly mass: number;
}

/**
 * Integrates from (x0, v0) and calls `visit(t, x, v)` at t = 0 and then every `every` seconds
 * (rounded to whole steps) up to `until`. Returns the number of steps taken.
 */
export function integrate(
  p: Physics,
  target: number,
  x0: number,
  v0: number,
  until: number,
  every: number,
  visit: (t: number, x: number, v: number) => void,
): number {
  const { stiffness: k, damping: d, mass: m } = p;
  const rate = Math.max(Math.sqrt(k / m), d / m);
  const perVisit = Math.max(1, Math.ceil(every / (2e-3 / rate)));
  const h = every / perVisit;
  const acc = (x: number, v: number) => -(d * v + k * (x - target)) / m;
  let x = x0, v = v0, steps = 0;
  visit(0, x, v);
  const visits = Math.floor(until / every + 1e-9);
  for (let j = 1; j <= visits; j++) {
    for (let i = 0; i < perVisit; i++) {
      const k1x = v, k1v = acc(x, v);
      const k2x = v + 0.5 * h * k1v, k2v = acc(x + 0.5 * h * k1x, v + 0.5 * h * k1v);
      const k3x = v + 0.5 * h * k2v, k3v = acc(x + 0.5 * h * k2x, v + 0.5 * h * k2v);
      const k4x = v + h * k3v, k4v = acc(x + h * k3x, v + h * k3v);
      x += (h / 6) * (k1x + 2 * k2x + 2 * k3x + k4x);
      v += (h / 6) * (k1v + 2 * k2v + 2 * k3v + k4v);
      steps++;
    }
    visit(j * every, x, v);
  }
  return steps;
}
