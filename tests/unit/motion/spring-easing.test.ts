import { spring as animeSpring } from 'animejs';
import fc from 'fast-check';
import { baseWith, ease, linear, numberInterp, sample, springEasing, springParameters } from '@kinema/core';
import { describe, expect, it } from 'vitest';
import { integrate } from './ode.ts';

/** Physical spring parameters: stiffness and mass log-uniform, damping ratio in [0.05, 4]. */
const physics = fc
  .record({
    lk: fc.double({ min: 0, max: 4, noNaN: true }),
    lm: fc.double({ min: -1, max: 1, noNaN: true }),
    zeta: fc.oneof(fc.double({ min: 0.05, max: 4, noNaN: true }), fc.constantFrom(1, 1 - 1e-9, 1 + 1e-9, 0.999, 1.001)),
    velocity: fc.oneof(fc.constant(0), fc.double({ min: -20, max: 20, noNaN: true })),
  })
  .map(({ lk, lm, zeta, velocity }) => {
    const stiffness = 10 ** lk, mass = 10 ** lm;
    return { stiffness, mass, damping: 2 * zeta * Math.sqrt(stiffness * mass), velocity };
  });

describe('springEasing', () => {
  it('matches an RK4 integration of the ODE to 1e-6 (values and velocities), within restDelta while landing', () => {
    fc.assert(
      fc.property(physics, (p) => {
        const e = springEasing(p);
        const w0 = Math.sqrt(p.stiffness / p.mass);
        const scale = Math.max(1, Math.abs(p.velocity) / w0);
        const Ts = e.settleTime, T = e.duration;
        let worstX = 0, worstV = 0, worstLand = 0;
        integrate(p, 1, 0, p.velocity, T, T / 400, (t, x, v) => {
          if (t <= Ts) {
            worstX = Math.max(worstX, Math.abs(e.valueAt(t) - x));
            worstV = Math.max(worstV, Math.abs(e.velocityAt(t) - v));
          } else if (t < T) worstLand = Math.max(worstLand, Math.abs(e.valueAt(t) - x));
        });
        expect(worstX).toBeLessThanOrEqual(1e-6 * scale);
        expect(worstV).toBeLessThanOrEqual(1e-6 * scale * w0);
        expect(worstLand).toBeLessThanOrEqual(5e-4 + 1e-6 * scale);
      }),
      { numRuns: 60 },
    );
  });

  it('is settled after settleTime: |x - 1| <= restDelta and |v| <= restSpeed, checked densely against RK4', () => {
    fc.assert(
      fc.property(physics, (p) => {
        const e = springEasing(p);
        const Ts = e.settleTime;
        let bad = 0;
        integrate(p, 1, 0, p.velocity, Ts * 3 + 1, (Ts * 3 + 1) / 3000, (t, x, v) => {
          if (t > Ts && (Math.abs(x - 1) > 5e-4 * (1 + 1e-9) || Math.abs(v) > 5e-3 * (1 + 1e-9))) bad++;
        });
        expect(bad).toBe(0);
      }),
      { numRuns: 40 },
    );
  });

  it('settleTime is the last time the envelope reaches a threshold (a tight bound for monotone springs)', () => {
    // Over-damped from rest: the motion is monotone and the bound is exact, so |x(Ts) - 1| = restDelta.
    const e = springEasing({ stiffness: 100, damping: 40 });
    expect(1 - e.valueAt(e.settleTime)).toBeCloseTo(5e-4, 12);
    // Critically damped: 1 - (1 + w t) e^{-w t} = restDelta at Ts (the speed threshold is met earlier).
    const c = springEasing({ stiffness: 100, damping: 20 });
    const Ts = c.settleTime;
    expect((1 + 10 * Ts) * Math.exp(-10 * Ts)).toBeCloseTo(5e-4, 12);
  });

  it('lands exactly on 1 at base 1 and is held outside [0, 1]; C1 and C2 at the landing', () => {
    fc.assert(
      fc.property(physics, (p) => {
        const e = springEasing(p);
        expect(e(0)).toBe(0);
        expect(e(1)).toBe(1);
        expect(e(-0.5)).toBe(0);
        expect(e(1.5)).toBe(1);
        const T = e.duration;
        expect(e.valueAt(T)).toBe(1);
        expect(e.velocityAt(T)).toBe(0);
        // Approaching the landing from the left, value -> 1 and velocity -> 0.
        const h = 1e-7 * T;
        expect(Math.abs(e.valueAt(T - h) - 1)).toBeLessThan(1e-9);
        expect(Math.abs(e.velocityAt(T - h))).toBeLessThan(1e-6);
        // Velocity continuous at the start of the fade.
        const Ts = e.settleTime;
        if (Ts > 0) expect(Math.abs(e.velocityAt(Ts + h) - e.velocityAt(Ts - h))).toBeLessThan(1e-5 * Math.max(1, Math.abs(e.velocityAt(Ts))) + 1e-9);
      }),
      { numRuns: 100 },
    );
  });

  it('velocityAt is the derivative of valueAt (central differences, fade included)', () => {
    fc.assert(
      fc.property(physics, fc.double({ min: 0.01, max: 0.99, noNaN: true }), (p, u) => {
        const e = springEasing(p);
        const t = u * e.duration, h = 1e-6 * e.duration;
        const fd = (e.valueAt(t + h) - e.valueAt(t - h)) / (2 * h);
        const w0 = Math.sqrt(p.stiffness / p.mass);
        expect(Math.abs(fd - e.velocityAt(t))).toBeLessThan(1e-5 * Math.max(1, Math.abs(p.velocity), w0));
      }),
      { numRuns: 200 },
    );
  });

  it('is continuous in the damping ratio through critical damping (values, velocities, duration)', () => {
    const w0 = 10;
    const at = (zeta: number) => springEasing({ stiffness: w0 * w0, damping: 2 * zeta * w0, velocity: 3 });
    const crit = at(1);
    expect(crit.parameters.regime).toBe('critically damped');
    for (const dz of [1e-15, 1e-13, 1e-11, 1e-9, 1e-7]) {
      for (const z of [1 - dz, 1 + dz]) {
        const e = at(z);
        expect(e.parameters.regime).toBe(z < 1 ? 'under-damped' : 'over-damped');
        expect(Math.abs(e.duration - crit.duration)).toBeLessThan(10 * dz + 1e-14);
        for (const t of [0.01, 0.1, 0.3, 0.7, 1.2]) {
          // d x / d zeta is O(1) here, so a change dz moves values by O(dz), nothing more.
          expect(Math.abs(e.valueAt(t) - crit.valueAt(t))).toBeLessThan(10 * dz + 1e-15);
          expect(Math.abs(e.velocityAt(t) - crit.velocityAt(t))).toBeLessThan(100 * dz + 1e-14);
        }
      }
    }
    // Against the exact critically damped solution x = 1 - (1 + (w0 - v) t) e^{-w0 t}... with v0 = 3:
    for (const t of [0.05, 0.2, 0.9]) expect(crit.valueAt(t)).toBeCloseTo(1 - (1 + (w0 - 3) * t) * Math.exp(-w0 * t), 14);
  });

  it('is seamless where the evaluation switches from the power series to sin/sinh (|beta^2 t^2| = 1/100)', () => {
    // beta^2 = 0.04, so the switch is at t = 0.5, on both sides of critical damping.
    for (const sign of [1, -1]) {
      const damping = Math.sqrt(400 - sign * 0.16);
      const e = springEasing({ stiffness: 100, damping, velocity: 50 });
      const t = 0.5, h = 1e-12;
      const jump = e.valueAt(t + h) - e.valueAt(t - h) - 2 * h * e.velocityAt(t);
      expect(Math.abs(jump)).toBeLessThan(1e-15);
      const acc = -(damping * e.velocityAt(t) + 100 * (e.valueAt(t) - 1));
      const jumpV = e.velocityAt(t + h) - e.velocityAt(t - h) - 2 * h * acc;
      expect(Math.abs(jumpV)).toBeLessThan(1e-13);
    }
  });

  it('heavily over-damped springs neither overflow nor cancel', () => {
    const e = springEasing({ stiffness: 1, damping: 2000, mass: 1 }); // zeta = 1000, slow mode rate ~ 5e-4
    expect(e.parameters.regime).toBe('over-damped');
    expect(Number.isFinite(e.duration)).toBe(true);
    // Slow mode: x ~ 1 - A e^{-r1 t}, r1 = w0^2 / (alpha + gamma).
    const alpha = 1000, gamma = Math.sqrt(alpha * alpha - 1), r1 = 1 / (alpha + gamma);
    const r2 = alpha + gamma;
    // Exact: u = (u0 (r2 e^{-r1 t} - r1 e^{-r2 t})) / (r2 - r1) for v0 = 0, u0 = -1.
    for (const t of [1, 100, 1000, 5000]) {
      const u = -(r2 * Math.exp(-r1 * t) - r1 * Math.exp(-r2 * t)) / (r2 - r1);
      expect(e.valueAt(t)).toBeCloseTo(1 + u, 12);
    }
  });

  it('maps perceptual options as anime.js 4 does (stiffness, damping) and follows its curve', () => {
    for (const [duration, bounce] of [[628, 0.5], [300, 0], [1000, 0.8], [500, -0.5], [800, 0.25], [1500, -0.2]] as const) {
      const a = animeSpring({ duration, bounce });
      const p = springParameters({ duration: duration / 1000, bounce });
      // anime.js rounds both to three decimals.
      expect(Math.abs(p.stiffness - a.stiffness)).toBeLessThanOrEqual(5e-4 + 1e-12);
      expect(Math.abs(p.damping - a.damping)).toBeLessThanOrEqual(5e-4 + 1e-12);
      expect(p.mass).toBe(1);
    }
  });

  it('equals anime.js 4 solve(t) for the same physics (anime.js eases over its own solver duration)', () => {
    const cases = [
      { stiffness: 100, damping: 10, mass: 1, velocity: 0 },
      { stiffness: 100.101, damping: 10.005, mass: 1, velocity: 0 },
      { stiffness: 200, damping: 8, mass: 2, velocity: 4 },
      { stiffness: 100, damping: 20, mass: 1, velocity: -2 }, // critical
      { stiffness: 50, damping: 30, mass: 1, velocity: 1 }, // over-damped
      { stiffness: 400, damping: 5, mass: 1, velocity: 10 },
    ];
    for (const c of cases) {
      const a = animeSpring(c);
      const e = springEasing(c);
      const D = a.solverDuration;
      for (let i = 1; i < 50; i++) {
        const t = i / 50;
        const tau = t * D;
        if (tau >= e.settleTime) continue; // Kinema fades its tail out from there
        expect(e.valueAt(tau)).toBeCloseTo(a.ease(t), 10);
      }
    }
  });

  it('maps visualDuration as Motion does: stiffness (2pi / (1.2 vd))^2, damping 2 (1 - bounce) sqrt(stiffness)', () => {
    for (const [vd, bounce] of [[0.3, 0.3], [0.5, 0], [0.8, 0.6]] as const) {
      const p = springParameters({ visualDuration: vd, bounce });
      const root = (2 * Math.PI) / (vd * 1.2);
      expect(p.stiffness).toBeCloseTo(root * root, 9);
      expect(p.damping).toBeCloseTo(2 * (1 - bounce) * root, 9);
    }
    expect(springParameters({ visualDuration: 0.3 }).bounce).toBeCloseTo(0.3, 12);
    expect(springParameters({ duration: 0.5 }).bounce).toBeCloseTo(0.5, 12);
    expect(springParameters({}).stiffness).toBe(100);
  });

  it('the mapping goes both ways (bounce and duration round-trip through stiffness and damping)', () => {
    fc.assert(
      fc.property(fc.double({ min: 0.05, max: 5, noNaN: true }), fc.double({ min: -0.95, max: 0.95, noNaN: true }), (duration, bounce) => {
        const p = springParameters({ duration, bounce });
        const q = springParameters({ stiffness: p.stiffness, damping: p.damping, mass: p.mass });
        expect(q.duration).toBeCloseTo(duration, 9);
        expect(q.bounce).toBeCloseTo(bounce, 9);
      }),
    );
  });

  it('is an Easing for ease(): base t is time t * duration', () => {
    const e = springEasing({ stiffness: 170, damping: 26 });
    const xs = sample(ease(linear(numberInterp, 0, 10), e), baseWith(4));
    expect(xs[0]).toBe(0);
    expect(xs[4]).toBe(10);
    expect(xs[2]).toBeCloseTo(10 * e.valueAt(e.duration / 2), 12);
  });

  it('rejects bad options at construction, naming the function and the value', () => {
    expect(() => springEasing({ stiffness: -1 })).toThrow(/^springEasing: stiffness must be a finite number > 0, got -1$/);
    expect(() => springEasing({ damping: 0 })).toThrow(/^springEasing: damping must be a finite number > 0, got 0$/);
    expect(() => springEasing({ mass: NaN })).toThrow(/springEasing: mass .* got NaN/);
    expect(() => springEasing({ bounce: 1 })).toThrow(/^springEasing: bounce must be a number in \(-1, 1\), got 1$/);
    expect(() => springEasing({ duration: 0 })).toThrow(/springEasing: duration .* got 0/);
    expect(() => springEasing({ stiffness: 100, bounce: 0.2 })).toThrow(/springEasing: give physical options .* not both/);
    expect(() => springEasing({ duration: 1, visualDuration: 1 })).toThrow(/springEasing: give duration .* not both/);
    expect(() => springEasing({ velocity: Infinity })).toThrow(/springEasing: velocity must be a finite number, got Infinity/);
    expect(() => springEasing({ restDelta: 0 })).toThrow(/springEasing: restDelta .* got 0/);
    expect(() => springEasing(null as never)).toThrow(TypeError);
  });
});
