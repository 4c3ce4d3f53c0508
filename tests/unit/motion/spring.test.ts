import fc from 'fast-check';
import {
  baseWith,
  numberInterp,
  qlog,
  quatSlerp,
  retarget,
  sample,
  sampleInto,
  spring,
  springEasing,
  vec2Interp,
  vec3Interp,
  vec4Interp,
  type Metric,
  type Quat,
  type Spring,
  type VectorSpace,
} from '@kinema/core';
import { describe, expect, it } from 'vitest';
import { integrate } from './ode.ts';

type V3 = readonly [number, number, number];
/** A user's 3-vector dictionary: only the vector space and the metric, no flat layout. */
const R3: VectorSpace<V3> & Metric<V3> = {
  zero: [0, 0, 0],
  add: (a, b) => [a[0] + b[0], a[1] + b[1], a[2] + b[2]],
  sub: (a, b) => [a[0] - b[0], a[1] - b[1], a[2] - b[2]],
  scale: (s, a) => [s * a[0], s * a[1], s * a[2]],
  distance: (a, b) => Math.hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]),
};

const num = fc.double({ min: -100, max: 100, noNaN: true });
const v3 = fc.tuple(num, num, num);
const shape = fc
  .record({
    lk: fc.double({ min: 0, max: 3.5, noNaN: true }),
    lm: fc.double({ min: -1, max: 1, noNaN: true }),
    zeta: fc.oneof(fc.double({ min: 0.05, max: 3, noNaN: true }), fc.constantFrom(1, 1 - 1e-10, 1 + 1e-10)),
  })
  .map(({ lk, lm, zeta }) => {
    const stiffness = 10 ** lk, mass = 10 ** lm;
    return { stiffness, mass, damping: 2 * zeta * Math.sqrt(stiffness * mass) };
  });

describe('spring over a vector space', () => {
  it('over numbers is a + (b - a) * springEasing with the velocity in distances per second', () => {
    fc.assert(
      fc.property(shape, num, num, fc.double({ min: -300, max: 300, noNaN: true }), fc.double({ min: 0, max: 1, noNaN: true }), (p, a, b, v, u) => {
        fc.pre(Math.abs(b - a) > 1e-3);
        const s = spring(numberInterp, a, b, { ...p, velocity: v });
        const e = springEasing({ ...p, velocity: v / (b - a) });
        expect(Math.abs(s.duration - e.duration)).toBeLessThanOrEqual(1e-9 * e.duration);
        const t = u * Math.min(s.duration, e.duration);
        expect(Math.abs(s.valueAt(t) - (a + (b - a) * e.valueAt(t)))).toBeLessThanOrEqual(1e-9 * (Math.abs(a) + Math.abs(b) + 1));
      }),
      { numRuns: 200 },
    );
  });

  it('every component of a 3-vector spring matches RK4 to 1e-6 of the motion scale (velocity off the line too)', () => {
    fc.assert(
      fc.property(shape, v3, v3, v3, (p, a, b, v) => {
        const s = spring(R3, a, b, { ...p, velocity: v });
        const w0 = Math.sqrt(p.stiffness / p.mass);
        const scale = Math.max(1, R3.distance(a, b), Math.hypot(...v) / w0);
        const until = Math.min(s.duration, 20 / w0 + 2);
        for (let k = 0; k < 3; k++) {
          integrate(p, b[k], a[k], v[k], until, until / 100, (t, x, vel) => {
            if (t >= s.duration - Math.PI / w0) return; // the landing fade (within restDelta) starts no earlier
            expect(Math.abs((s.valueAt(t)[k] as number) - x)).toBeLessThanOrEqual(1e-6 * scale);
            expect(Math.abs((s.velocityAt(t)[k] as number) - vel)).toBeLessThanOrEqual(1e-6 * scale * w0);
          });
        }
      }),
      { numRuns: 40 },
    );
  });

  it('base 0 is the start and base 1 the target exactly; time duration is base 1', () => {
    fc.assert(
      fc.property(shape, v3, v3, v3, (p, a, b, v) => {
        const s = spring(R3, a, b, { ...p, velocity: v });
        expect(s.point(0)).toBe(a);
        expect(s.point(1)).toBe(b);
        expect(s.point(2)).toBe(b);
        expect(s.valueAt(s.duration)).toBe(b);
        expect(s.velocityAt(s.duration)).toEqual([0, 0, 0]);
        const [x] = sample(s, [0.5]);
        expect(x).toEqual(s.valueAt(0.5 * s.duration));
      }),
    );
  });

  it('a spring at rest on its target does not move and lasts 0 s', () => {
    const s = spring(R3, [1, 2, 3], [1, 2, 3]);
    expect(s.duration).toBe(0);
    expect(sample(s, baseWith(3))).toEqual([[1, 2, 3], [1, 2, 3], [1, 2, 3], [1, 2, 3]]);
    // A kick from rest goes out and comes back.
    const k = spring(R3, [0, 0, 0], [0, 0, 0], { velocity: [1, 0, 0] });
    expect(k.duration).toBeGreaterThan(0);
    expect(k.valueAt(0.05)[0]).toBeGreaterThan(0);
    expect(k.point(1)).toEqual([0, 0, 0]);
  });

  it('sampleInto over numberInterp writes exactly what sample gives (kernel), also for a retargeted chain', () => {
    fc.assert(
      fc.property(shape, num, num, num, fc.double({ min: 0, max: 2, noNaN: true }), num, (p, a, b, v, at, c) => {
        const s = spring(numberInterp, a, b, { ...p, velocity: v });
        const r = retarget(s, at * s.duration, c);
        for (const x of [s, r]) {
          expect(x.fill).toBeTypeOf('function');
          const base = [...baseWith(37), -0.5, 1.5, 0.123];
          const out = new Float64Array(base.length);
          sampleInto(x, base, out);
          expect(Array.from(out)).toEqual(sample(x, base));
        }
      }),
      { numRuns: 100 },
    );
  });

  it('a start whose distance to the target rounds to 0 lasts 0 s and is on the target for u > 0, in sample and sampleInto alike (seed 1416963954)', () => {
    const s = spring(numberInterp, 5e-324, 0, { stiffness: 1, mass: 1, damping: 2 });
    expect(s.duration).toBe(0);
    const base = [0, 0.25, 0.5, 1];
    expect(sample(s, base)).toEqual([5e-324, 0, 0, 0]);
    const out = new Float64Array(base.length);
    sampleInto(s, base, out);
    expect(Array.from(out)).toEqual([5e-324, 0, 0, 0]);
  });
});

describe('spring over the vecN dictionaries', () => {
  it('sampleInto takes the kernel and writes exactly what sample gives (with a retarget, strided)', () => {
    fc.assert(
      fc.property(shape, v3, v3, v3, fc.double({ min: 0, max: 1.5, noNaN: true }), v3, (p, a, b, v, u, c) => {
        const s = spring(vec3Interp, a, b, { ...p, velocity: v });
        const r = retarget(s, u * s.duration, c);
        const base = [...baseWith(29), -1, 2, 0.5];
        for (const x of [s, r]) {
          expect(x.fill).toBeTypeOf('function');
          expect(x.width).toBe(3);
          const out = new Float64Array(4 * base.length);
          sampleInto(x, base, out, 4);
          const want = sample(x, base);
          base.forEach((_, i) => expect(Array.from(out.subarray(4 * i, 4 * i + 3))).toEqual([...(want[i] as readonly number[])]));
        }
        // The same motion as the user dictionary R3, to rounding.
        const t = u * s.duration;
        const mine = spring(R3, a, b, { ...p, velocity: v });
        for (let k = 0; k < 3; k++) expect(Math.abs((s.valueAt(t)[k] as number) - (mine.valueAt(t)[k] as number))).toBeLessThan(1e-9 * (1 + R3.distance(a, b) + Math.hypot(...v)));
      }),
      { numRuns: 100 },
    );
    expect(spring(vec2Interp, [0, 0], [1, 1]).width).toBe(2);
    expect(spring(vec4Interp, [0, 0, 0, 0], [1, 1, 1, 1]).width).toBe(4);
  });
});

describe('spring over rotations (quatSlerp: the logarithm chart at the identity)', () => {
  const unitQuat = fc
    .tuple(fc.double({ min: -1, max: 1, noNaN: true }), fc.double({ min: -1, max: 1, noNaN: true }), fc.double({ min: -1, max: 1, noNaN: true }), fc.double({ min: 0.2, max: 3, noNaN: true }))
    .filter(([x, y, z]) => Math.hypot(x, y, z) > 0.1)
    .map(([x, y, z, angle]): Quat => {
      const n = Math.hypot(x, y, z), s = Math.sin(angle / 2) / n;
      return [Math.cos(angle / 2), x * s, y * s, z * s];
    });

  it('stays on unit quaternions, lands on the target, and is the scalar spring in log coordinates (same duration)', () => {
    fc.assert(
      fc.property(shape, unitQuat, unitQuat, fc.double({ min: 0, max: 1, noNaN: true }), (p, a, b, u) => {
        const s = spring(quatSlerp, a, b, p);
        expect(s.point(1)).toBe(b);
        const t = u * s.duration;
        const q = s.valueAt(t);
        expect(Math.hypot(...q)).toBeCloseTo(1, 12);
        // In the chart, every log component follows a + (b - a) * easing (same thresholds scale).
        const la = qlog(a), lb = qlog(b), lq = qlog(q);
        const e = springEasing(p);
        expect(s.duration).toBeCloseTo(e.duration, 9);
        const f = e.valueAt(t);
        for (let k = 1; k < 4; k++) expect(lq[k]).toBeCloseTo((la[k] as number) + ((lb[k] as number) - (la[k] as number)) * f, 9);
      }),
      { numRuns: 100 },
    );
  });
});

describe('retarget', () => {
  const motion = fc.tuple(shape, v3, v3, v3).map(([p, a, b, v]) => ({ p, s: spring(R3, a, b, { ...p, velocity: v }) }));

  it('equals the motion before the join, and matches its value and velocity exactly at it', () => {
    fc.assert(
      fc.property(motion, fc.double({ min: 0, max: 1.2, noNaN: true }), v3, fc.double({ min: 0, max: 1, noNaN: true }), ({ s }, u, c, w) => {
        const at = u * s.duration;
        const r = retarget(s, at, c);
        expect(r.valueAt(at)).toEqual(s.valueAt(at));
        expect(r.velocityAt(at)).toEqual(s.velocityAt(at));
        const before = w * at;
        if (before < at) {
          expect(r.valueAt(before)).toEqual(s.valueAt(before));
          expect(r.velocityAt(before)).toEqual(s.velocityAt(before));
        }
        expect(r.target).toBe(c);
        expect(r.duration).toBeGreaterThanOrEqual(at);
        expect(r.starts).toEqual(at > 0 ? [0, at] : [at]);
      }),
      { numRuns: 200 },
    );
  });

  it('is C1 across the join: one-sided limits of value and velocity agree', () => {
    fc.assert(
      fc.property(motion, fc.double({ min: 0.05, max: 0.9, noNaN: true }), v3, ({ p, s }, u, c) => {
        const at = u * s.duration;
        const r = retarget(s, at, c);
        const w0 = Math.sqrt(p.stiffness / p.mass);
        const h = 1e-7 / w0;
        const scale = 1 + R3.distance(r.valueAt(at), c) + Math.hypot(...r.velocityAt(at)) / w0;
        for (let k = 0; k < 3; k++) {
          const left = r.valueAt(at - h)[k] as number, right = r.valueAt(at + h)[k] as number;
          expect(Math.abs(right - left)).toBeLessThan(1e-5 * scale);
          const vl = r.velocityAt(at - h)[k] as number, vr = r.velocityAt(at + h)[k] as number;
          expect(Math.abs(vr - vl)).toBeLessThan(1e-5 * scale * w0);
          // Velocity is the derivative of value on both sides.
          expect(Math.abs((right - (r.valueAt(at)[k] as number)) / h - (r.velocityAt(at)[k] as number))).toBeLessThan(1e-4 * scale * w0);
        }
      }),
      { numRuns: 200 },
    );
  });

  it('after the join follows the ODE (RK4) from the joined state to the new target', () => {
    fc.assert(
      fc.property(motion, fc.double({ min: 0.05, max: 0.9, noNaN: true }), v3, ({ p, s }, u, c) => {
        const at = u * s.duration;
        const r = retarget(s, at, c);
        const x0 = r.valueAt(at), v0 = r.velocityAt(at);
        const w0 = Math.sqrt(p.stiffness / p.mass);
        const scale = Math.max(1, R3.distance(x0, c), Math.hypot(...v0) / w0);
        const until = Math.min(r.duration - at - Math.PI / w0, 10 / w0);
        if (!(until > 0)) return;
        for (let k = 0; k < 3; k++) {
          integrate(p, c[k], x0[k] as number, v0[k] as number, until, until / 50, (t, x) => {
            expect(Math.abs((r.valueAt(at + t)[k] as number) - x)).toBeLessThanOrEqual(1e-6 * scale);
          });
        }
      }),
      { numRuns: 40 },
    );
  });

  it('chains: each retarget keeps the earlier pieces; seeking any time is a pure function', () => {
    fc.assert(
      fc.property(
        shape,
        fc.array(fc.tuple(fc.double({ min: 0.01, max: 0.5, noNaN: true }), num), { minLength: 1, maxLength: 8 }),
        fc.array(fc.double({ min: 0, max: 1, noNaN: true }), { minLength: 1, maxLength: 10 }),
        (p, events, probes) => {
          let m: Spring<number> = spring(numberInterp, 0, 1, p);
          const chain: Spring<number>[] = [m];
          let at = 0;
          for (const [dt, target] of events) {
            at += dt;
            m = retarget(m, at, target);
            chain.push(m);
          }
          expect(m.starts.length).toBe(events.length + 1);
          // Before each join, the chain agrees with the motion that join interrupted.
          for (let j = 1; j < chain.length; j++) {
            const join = (chain[j] as Spring<number>).starts[j] as number;
            for (const q of probes) expect(m.valueAt(q * join)).toBe((chain[j - 1] as Spring<number>).valueAt(q * join));
          }
          // Seeking is order-independent.
          const ts = probes.map((q) => q * m.duration);
          const forward = ts.map((t) => m.valueAt(t));
          const backward = [...ts].reverse().map((t) => m.valueAt(t)).reverse();
          expect(backward).toEqual(forward);
        },
      ),
    );
  });

  it('retargeting at or after the landing starts from rest on the old target', () => {
    const s = spring(numberInterp, 0, 1);
    const r = retarget(s, s.duration + 1, 2);
    expect(r.valueAt(s.duration + 1)).toBe(1);
    expect(r.velocityAt(s.duration + 1)).toBe(0);
    expect(r.valueAt(s.duration + 0.5)).toBe(1);
    expect(r.point(1)).toBe(2);
  });

  it('takes a new shape, else keeps the interrupted piece’s', () => {
    const s = spring(numberInterp, 0, 1, { stiffness: 300, damping: 10 });
    const same = retarget(s, 0.125, 0);
    const stiff = retarget(s, 0.125, 0, { stiffness: 50, damping: 30 });
    expect(same.duration).not.toBe(stiff.duration);
    const fresh = spring(numberInterp, s.valueAt(0.125), 0, { stiffness: 300, damping: 10, velocity: s.velocityAt(0.125) });
    expect(same.valueAt(0.375)).toBe(fresh.valueAt(0.25));
    expect(same.duration).toBe(0.125 + fresh.duration);
  });

  it('rejects bad arguments, naming the function and the value', () => {
    const s = spring(numberInterp, 0, 1);
    expect(() => spring({} as never, 0, 1)).toThrow(/^spring: the first argument must be a vector space with a metric/);
    expect(() => spring(numberInterp, 0, 1, { stiffness: 0 })).toThrow(/^spring: stiffness must be a finite number > 0, got 0$/);
    expect(() => spring(numberInterp, 0, Infinity)).toThrow(/^spring: the distance from start to target must be finite, got Infinity$/);
    expect(() => spring(numberInterp, 0, 1, { velocity: NaN })).toThrow(/^spring: the velocity must have a finite norm, got NaN$/);
    expect(() => retarget({} as never, 0, 1)).toThrow(/^retarget: motion must be a spring/);
    expect(() => retarget(s, -1, 1)).toThrow(/^retarget: at must be a finite number of seconds >= 0, got -1$/);
    expect(() => retarget(s, 0.1, 1, { velocity: 3 } as never)).toThrow(/^retarget: the velocity is the interrupted motion's/);
    expect(() => retarget(s, 0.1, 1, { bounce: 2 })).toThrow(/^retarget: bounce must be a number in \(-1, 1\), got 2$/);
  });
});
