/**
 * Smooth rotations (quat/spline.ts): hemisphere alignment, squad and its control points, and the
 * C1 quaternion spline: unit length, keys met, angular velocity continuous at every key,
 * constant speed on a great circle.
 *
 * Continuity of angular velocity is measured with second-order one-sided differences of the
 * world rotation vector (2·log(q(t ± s) q(t)⁻¹)) at h = 1e-5 from each side of a key: they agree
 * within 1e-5·(1 + |ω|), and their disagreement falls as h² (the differences' own truncation),
 * while piecewise slerp through the same keys jumps by more than 0.1 at any h.
 */
import fc from 'fast-check';
import {
  baseWith,
  qdot,
  qexp,
  qlog,
  qmul,
  qnormalize,
  quatAlign,
  quatFromAxisAngle,
  quatSlerp,
  quatSpline,
  sample,
  sampleInto,
  squad,
  squadControlPoint,
  type Quat,
  type Stream,
} from '@kinema/core';
import { describe, expect, it } from 'vitest';
import { unitQuat } from '../arbitraries.ts';

const conj = (q: Quat): Quat => [q[0], -q[1], -q[2], -q[3]];
const neg = (q: Quat): Quat => [-q[0], -q[1], -q[2], -q[3]];
const len = (q: Quat) => Math.hypot(q[0], q[1], q[2], q[3]);
const maxDiff = (p: readonly number[], q: readonly number[]) => Math.max(...p.map((v, i) => Math.abs(v - (q[i] as number))));
/** Distance up to sign: q and −q are the same rotation. */
const rotDiff = (p: Quat, q: Quat) => Math.min(maxDiff(p, q), maxDiff(p, neg(q)));

/** 2·log(q(t + s) q(t)⁻¹): the rotation from t to t + s as a world-frame rotation vector. */
function rotationVector(f: (t: number) => Quat, t: number, s: number): [number, number, number] {
  const r = qmul(f(t + s), conj(f(t)));
  const l = qlog(r[0] < 0 ? neg(r) : r);
  return [2 * l[1], 2 * l[2], 2 * l[3]];
}

/** World angular velocity just right and just left of t (second-order one-sided differences). */
function angularVelocities(f: (t: number) => Quat, t: number, h: number): { right: number[]; left: number[] } {
  const r1 = rotationVector(f, t, h);
  const r2 = rotationVector(f, t, 2 * h);
  const l1 = rotationVector(f, t, -h);
  const l2 = rotationVector(f, t, -2 * h);
  return {
    right: [0, 1, 2].map((k) => (4 * r1[k]! - r2[k]!) / (2 * h)),
    left: [0, 1, 2].map((k) => (l2[k]! - 4 * l1[k]!) / (2 * h)),
  };
}

/** Largest jump of angular velocity at the given key parameters, relative to 1 + |ω|. */
function worstJump(f: (t: number) => Quat, at: readonly number[], h = 1e-5): number {
  let worst = 0;
  for (const t of at) {
    const { right, left } = angularVelocities(f, t, h);
    const scale = 1 + Math.hypot(...right);
    worst = Math.max(worst, maxDiff(right, left) / scale);
  }
  return worst;
}

/**
 * Keys as a random walk: each a rotation of up to about 150° from the one before (a log of length
 * up to 1.3), then given a random sign (the glTF situation quatAlign fixes).
 */
const step = fc.tuple(fc.double({ min: -0.75, max: 0.75, noNaN: true }), fc.double({ min: -0.75, max: 0.75, noNaN: true }), fc.double({ min: -0.75, max: 0.75, noNaN: true }));
const keysArb = (min: number, max: number) =>
  fc
    .tuple(unitQuat, fc.array(fc.tuple(step, fc.boolean()), { minLength: min - 1, maxLength: max - 1 }))
    .map(([q0, steps]) => {
      const keys: Quat[] = [q0];
      let q = q0;
      for (const [v] of steps) {
        q = qmul(q, qexp([0, v[0], v[1], v[2]]));
        keys.push(q);
      }
      return keys.map((k, i) => (i > 0 && steps[i - 1]![1] ? neg(k) : k));
    });

const point = (s: Stream<Quat>) => s.point as (t: number) => Quat;
const JUMP_TOLERANCE = 1e-5;

describe('quatAlign', () => {
  it('only flips signs, keeps the first key, leaves no negative dot, and is idempotent', () => {
    fc.assert(
      fc.property(fc.array(unitQuat, { minLength: 1, maxLength: 10 }), (ks) => {
        const a = quatAlign(ks);
        expect(a).toHaveLength(ks.length);
        expect(a[0]).toEqual(ks[0]);
        a.forEach((q, i) => {
          expect(q === ks[i]).toBe(false); // fresh arrays
          expect(maxDiff(q, ks[i]!) === 0 || maxDiff(q, neg(ks[i]!)) === 0).toBe(true);
          if (i > 0) expect(qdot(a[i - 1]!, q)).toBeGreaterThanOrEqual(0);
        });
        expect(quatAlign(a)).toEqual(a);
      }),
    );
  });

  it('fixes a glTF-style sequence and rejects bad keys', () => {
    expect(quatAlign([[1, 0, 0, 0], [-0.8, -0.6, 0, 0], [0.6, 0.8, 0, 0]])).toEqual([[1, 0, 0, 0], [0.8, 0.6, 0, 0], [0.6, 0.8, 0, 0]]);
    expect(quatAlign([])).toEqual([]);
    expect(() => quatAlign([[1, 0, 0, 0], [0, 0, 0, 0]])).toThrow(/^quatAlign: key 1 must be non-zero/);
    expect(() => quatAlign([[1, 0, NaN, 0]] as Quat[])).toThrow(/^quatAlign: key 0 must be a quaternion/);
    expect(() => quatAlign('q' as unknown as Quat[])).toThrow(TypeError);
  });
});

describe('squad', () => {
  it('passes through its ends, has unit length, and is slerp when the controls are the ends', () => {
    fc.assert(
      fc.property(unitQuat, unitQuat, unitQuat, unitQuat, fc.double({ min: 0, max: 1, noNaN: true }), (q0, a, b, q1, u) => {
        fc.pre(qdot(q0, q1) > -0.9 && qdot(a, b) > -0.9);
        expect(maxDiff(squad(0, q0, a, b, q1), q0)).toBe(0);
        expect(maxDiff(squad(1, q0, a, b, q1), q1)).toBe(0);
        for (const t of [0.1, 0.37, 0.5, 0.9, u]) {
          expect(Math.abs(len(squad(t, q0, a, b, q1)) - 1)).toBeLessThan(1e-12);
          expect(maxDiff(squad(t, q0, q0, q1, q1), quatSlerp.interp(t, q0, q1))).toBeLessThan(1e-12);
        }
      }),
    );
  });

  it('squadControlPoint is Shoemake\u2019s q exp(−(log(q⁻¹n) + log(q⁻¹p)) / 4), the key itself when evenly spaced', () => {
    const axis: [number, number, number] = [1, 2, 2];
    const [p, q, n] = [0.2, 0.9, 1.6].map((a) => quatFromAxisAngle(axis, a)) as [Quat, Quat, Quat];
    expect(maxDiff(squadControlPoint(p, q, n), q)).toBeLessThan(1e-15);
    fc.assert(
      fc.property(unitQuat, unitQuat, unitQuat, (p, q, n) => {
        // A neighbour exactly 180° of rotation away (q·p = 0) has two equally short paths: its
        // hemisphere, and so the control point, is not defined there; everywhere else it is.
        fc.pre(Math.abs(qdot(q, p)) > 1e-9 && Math.abs(qdot(q, n)) > 1e-9);
        const pp = qdot(q, p) < 0 ? neg(p) : p;
        const nn = qdot(q, n) < 0 ? neg(n) : n;
        const lp = qlog(qmul(conj(q), pp));
        const ln = qlog(qmul(conj(q), nn));
        const want = qmul(q, qexp([0, -(lp[1] + ln[1]) / 4, -(lp[2] + ln[2]) / 4, -(lp[3] + ln[3]) / 4]));
        expect(maxDiff(squadControlPoint(p, q, n), want)).toBeLessThan(1e-12);
        expect(maxDiff(squadControlPoint(neg(p), q, n), want)).toBeLessThan(1e-12); // hemisphere-free
      }),
    );
  });
});

describe('quatSpline', () => {
  it('has unit length everywhere and meets every key (aligned) at its parameter', () => {
    fc.assert(
      fc.property(keysArb(2, 7), fc.boolean(), fc.array(fc.double({ min: -0.5, max: 1.5, noNaN: true }), { maxLength: 20 }), (ks, closed, ts) => {
        fc.pre(!closed || ks.length >= 3);
        const s = quatSpline(ks, { closed });
        const f = point(s);
        const aligned = quatAlign(ks);
        const segs = closed ? ks.length : ks.length - 1;
        aligned.forEach((k, i) => expect(maxDiff(f(i / segs), k), `key ${i}`).toBeLessThan(1e-15));
        for (const t of ts) expect(Math.abs(len(f(t)) - 1)).toBeLessThan(1e-12);
        expect(sample(s, baseWith(10))).toHaveLength(11);
      }),
    );
  });

  it('is C1: angular velocity continuous at every key (uniform, open)', () => {
    let worst = 0;
    fc.assert(
      fc.property(keysArb(3, 7), (ks) => {
        const f = point(quatSpline(ks));
        const segs = ks.length - 1;
        const interior = Array.from({ length: segs - 1 }, (_, i) => (i + 1) / segs);
        const j = worstJump(f, interior);
        worst = Math.max(worst, j);
        expect(j).toBeLessThan(JUMP_TOLERANCE);
      }),
      { numRuns: 100 },
    );
    // The measurement can fail: piecewise slerp through the same kind of keys jumps at its keys.
    const ks: Quat[] = [[1, 0, 0, 0], quatFromAxisAngle([0, 0, 1], 1), quatFromAxisAngle([1, 0, 0], 1.2), quatFromAxisAngle([0, 1, 1], 0.4)];
    const piecewise = (t: number): Quat => {
      const s = Math.min(2, Math.max(0, Math.floor(t * 3)));
      return quatSlerp.interp(t * 3 - s, ks[s]!, ks[s + 1]!);
    };
    expect(worstJump(piecewise, [1 / 3, 2 / 3])).toBeGreaterThan(0.1);
    expect(worstJump(piecewise, [1 / 3, 2 / 3], 1e-6)).toBeGreaterThan(0.1);
    // The spline's disagreement is the differences' truncation: it shrinks as h², to 0.
    const f = point(quatSpline(ks));
    const j3 = worstJump(f, [1 / 3, 2 / 3], 1e-3);
    const j4 = worstJump(f, [1 / 3, 2 / 3], 1e-4);
    expect(j4).toBeLessThan(j3 / 50);
    expect(worstJump(f, [1 / 3, 2 / 3])).toBeLessThan(JUMP_TOLERANCE);
    expect(worst).toBeLessThan(JUMP_TOLERANCE);
  });

  it('is C1 with uneven key times, and closed loops are C1 at every key including the seam', () => {
    fc.assert(
      fc.property(keysArb(3, 6), fc.array(fc.double({ min: 0.2, max: 2, noNaN: true }), { minLength: 7, maxLength: 7 }), (ks, gaps) => {
        const times = [0];
        for (let i = 0; i < ks.length - 1; i++) times.push(times[i]! + gaps[i]!);
        const f = point(quatSpline(ks, { times }));
        const aligned = quatAlign(ks);
        times.forEach((t, i) => expect(maxDiff(f(t), aligned[i]!)).toBeLessThan(1e-15));
        expect(worstJump(f, times.slice(1, -1))).toBeLessThan(JUMP_TOLERANCE);
        // Held outside the key times.
        expect(maxDiff(f(-1), aligned[0]!)).toBeLessThan(1e-15);
        expect(maxDiff(f(times.at(-1)! + 1), aligned.at(-1)!)).toBeLessThan(1e-15);

        const loopTimes = [...times, times.at(-1)! + gaps[6]!];
        const g = point(quatSpline(ks, { closed: true, times: loopTimes }));
        expect(worstJump(g, loopTimes.slice(0, -1))).toBeLessThan(JUMP_TOLERANCE);
        // One period later, the same rotation.
        const period = loopTimes.at(-1)! - loopTimes[0]!;
        for (const t of [0.3, 1.1]) expect(rotDiff(g(t + period), g(t))).toBeLessThan(1e-12);
      }),
      { numRuns: 60 },
    );
  });

  it('stays C1 where uneven times around a large turn would push a control point past 90°', () => {
    // A 79° turn over 0.2, then holding still over 2: the parabola's velocity at the third key
    // would put its outgoing control point near the antipode; it is scaled down instead.
    const ks: Quat[] = [[0, 1, 0, 0], [0, 1, 0, 0], [0, 0.7705132429160222, 0, 0.6374239895791771], [0, 0.7705132429160222, 0, 0.6374239895791771]];
    const times = [0, 0.2, 0.4, 2.4];
    const f = point(quatSpline(ks, { times }));
    expect(worstJump(f, times.slice(1, -1))).toBeLessThan(JUMP_TOLERANCE);
    const g = point(quatSpline(ks, { closed: true, times: [...times, 2.6] }));
    expect(worstJump(g, times)).toBeLessThan(JUMP_TOLERANCE);
    for (let i = 0; i <= 240; i++) expect(Math.abs(len(f(i / 100)) - 1)).toBeLessThan(1e-12);
  });

  it('a loop whose keys come back as −q0 (the double cover) stays C1 at the seam', () => {
    // Four quarter turns about z: aligned, the fifth key would be −q0.
    const ks = [0, 1, 2, 3].map((k) => quatFromAxisAngle([0, 0, 1], (k * Math.PI) / 2 + 0.3 * Math.sin(k)));
    const aligned = quatAlign(ks);
    expect(qdot(aligned[3]!, ks[0]!)).toBeLessThan(0);
    const f = point(quatSpline(ks, { closed: true }));
    expect(worstJump(f, [0, 0.25, 0.5, 0.75])).toBeLessThan(JUMP_TOLERANCE);
    expect(rotDiff(f(1 - 1e-9), ks[0]!)).toBeLessThan(1e-8);
  });

  it('keys evenly spaced along one great circle give that constant-speed slerp', () => {
    fc.assert(
      fc.property(
        fc.tuple(fc.double({ min: -0.4, max: 0.4, noNaN: true }), fc.double({ min: -0.4, max: 0.4, noNaN: true }), fc.double({ min: -0.4, max: 0.4, noNaN: true })),
        unitQuat,
        fc.integer({ min: 2, max: 6 }),
        (v, q0, n) => {
          // Each gap of the uneven times below is at most 3: keep its rotation under 180°.
          fc.pre(Math.hypot(...v) > 1e-3 && Math.hypot(...v) < 0.45);
          const keys = Array.from({ length: n }, (_, k) => qmul(q0, qexp([0, k * v[0], k * v[1], k * v[2]])));
          const f = point(quatSpline(keys));
          // The default times are the evenly spaced ones.
          const g = point(quatSpline(keys, { times: keys.map((_, k) => k / (n - 1)) }));
          for (const t of [0.05, 0.3, 0.61, 0.99]) {
            const want = qmul(q0, qexp([0, t * (n - 1) * v[0], t * (n - 1) * v[1], t * (n - 1) * v[2]]));
            expect(maxDiff(f(t), want)).toBeLessThan(1e-12);
            expect(maxDiff(g(t), want)).toBeLessThan(1e-12);
          }
          // Uneven times, keys spaced in proportion: still the constant-speed slerp, in time.
          const times = [0, 0.5, 2, 2.25, 4, 7].slice(0, n);
          const total = times.at(-1)!;
          const proportional = times.map((t) => qmul(q0, qexp([0, t * v[0], t * v[1], t * v[2]])));
          const h = point(quatSpline(proportional, { times }));
          for (const t of [0.1, 0.5, 0.9].map((x) => x * total)) {
            expect(maxDiff(h(t), qmul(q0, qexp([0, t * v[0], t * v[1], t * v[2]])))).toBeLessThan(1e-12);
          }
        },
      ),
    );
  });

  it('uniform interior segments are squad with squadControlPoint', () => {
    fc.assert(
      fc.property(keysArb(4, 4), fc.double({ min: 0, max: 1, noNaN: true }), (ks, u) => {
        const k = quatAlign(ks).map((q) => qnormalize(q));
        const f = point(quatSpline(ks));
        const want = squad(u, k[1]!, squadControlPoint(k[0]!, k[1]!, k[2]!), squadControlPoint(k[1]!, k[2]!, k[3]!), k[2]!);
        expect(maxDiff(f((1 + u) / 3), want)).toBeLessThan(1e-12);
      }),
    );
  });

  it('signs of the keys do not matter: flipped keys give the same rotations, never the long way', () => {
    fc.assert(
      fc.property(keysArb(2, 6), fc.array(fc.boolean(), { minLength: 6, maxLength: 6 }), (ks, flips) => {
        const flipped = ks.map((q, i) => (flips[i] ? neg(q) : q));
        const f = point(quatSpline(ks));
        const g = point(quatSpline(flipped));
        for (let i = 0; i <= 50; i++) expect(rotDiff(g(i / 50), f(i / 50))).toBeLessThan(1e-12);
        // Consecutive samples stay close: no detour through the other hemisphere.
        for (let i = 1; i <= 200; i++) expect(qdot(g(i / 200), g((i - 1) / 200))).toBeGreaterThan(0.9);
      }),
      { numRuns: 50 },
    );
  });

  it('its bulk kernel writes exactly what its points are (sampleInto, open and closed)', () => {
    fc.assert(
      fc.property(keysArb(3, 6), fc.boolean(), fc.array(fc.double({ min: -0.5, max: 1.5, noNaN: true }), { maxLength: 30 }), (ks, closed, base) => {
        const s = quatSpline(ks, { closed });
        expect(s.width).toBe(4);
        const out = new Float64Array(4 * base.length + 2);
        sampleInto(s, base, out, 4);
        expect(Array.from(out.subarray(0, 4 * base.length))).toEqual(sample(s, base).flat());
        const typed = new Float64Array(8 * base.length);
        s.fill!(base, typed, 1, 8);
        base.forEach((t, i) => expect(Array.from(typed.subarray(1 + 8 * i, 5 + 8 * i))).toEqual([...point(s)(t)]));
      }),
      { numRuns: 50 },
    );
  });

  it('rejects bad input at construction', () => {
    const q: Quat = [1, 0, 0, 0];
    expect(() => quatSpline([q])).toThrow(/^quatSpline: needs at least 2 keys, got 1/);
    expect(() => quatSpline([q, q], { closed: true })).toThrow(/^quatSpline: needs at least 3 keys when closed, got 2/);
    expect(() => quatSpline([q, [0, 0, 0, 0]])).toThrow(/^quatAlign: key 1 must be non-zero/);
    expect(() => quatSpline([q, q], { times: [0] })).toThrow(/^quatSpline: times must be an array of 2 numbers/);
    expect(() => quatSpline([q, q, q], { times: [0, 1, 1] })).toThrow(/^quatSpline: times must increase strictly/);
    expect(() => quatSpline([q, q], { times: [0, Infinity] })).toThrow(/^quatSpline: times\[1\] must be a finite number, got Infinity/);
    expect(() => quatSpline([q, q], { closed: 'yes' as unknown as boolean })).toThrow(/^quatSpline: closed must be a boolean/);
    expect(() => quatSpline('keys' as unknown as Quat[])).toThrow(TypeError);
  });
});
