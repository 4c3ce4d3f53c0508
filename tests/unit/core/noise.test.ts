import fc from 'fast-check';
import { NOISE_SLOPE, baseWith, noise, noiseLipschitz, noiseVec, sample, sampleInto, type NoiseOptions } from '@kinema/core';
import { describe, expect, it } from 'vitest';

const options: fc.Arbitrary<NoiseOptions> = fc.record({
  seed: fc.oneof(fc.integer(), fc.constantFrom(0, -1, 2 ** 40 + 3, Number.MAX_SAFE_INTEGER, Number.MIN_SAFE_INTEGER)),
  frequency: fc.double({ min: 0.01, max: 1000, noNaN: true }),
  octaves: fc.integer({ min: 1, max: 8 }),
  lacunarity: fc.double({ min: 0.5, max: 4, noNaN: true }),
  gain: fc.double({ min: 0.05, max: 1.5, noNaN: true }),
});
const t = fc.double({ min: -1e4, max: 1e4, noNaN: true });
const at = (o: NoiseOptions, x: number) => (noise(o).point as (t: number) => number)(x);

function corr(a: readonly number[], b: readonly number[]): number {
  const n = a.length;
  const ma = a.reduce((s, x) => s + x, 0) / n, mb = b.reduce((s, x) => s + x, 0) / n;
  let sab = 0, saa = 0, sbb = 0;
  for (let i = 0; i < n; i++) {
    sab += (a[i]! - ma) * (b[i]! - mb);
    saa += (a[i]! - ma) ** 2;
    sbb += (b[i]! - mb) ** 2;
  }
  return sab / Math.sqrt(saa * sbb);
}

describe('noise', () => {
  it('is deterministic and seekable in any order', () => {
    fc.assert(
      fc.property(options, fc.array(t, { minLength: 1, maxLength: 20 }), (o, ts) => {
        const a = ts.map((x) => at(o, x));
        const n = noise(o);
        const backwards = [...ts].reverse().map((x) => (n.point as (t: number) => number)(x)).reverse();
        expect(backwards).toEqual(a);
        expect(sample(noise({ ...o }), ts)).toEqual(a);
      }),
    );
  });

  it('changes with the seed', () => {
    fc.assert(
      fc.property(options, fc.integer(), (o, other) => {
        fc.pre(other !== o.seed);
        const ts = Array.from({ length: 16 }, (_, i) => 0.37 + i * 1.13);
        const a = sample(noise(o), ts), b = sample(noise({ ...o, seed: other }), ts);
        expect(a.some((x, i) => x !== b[i])).toBe(true);
      }),
    );
  });

  it('stays in [-1, 1]', () => {
    fc.assert(fc.property(options, t, (o, x) => Math.abs(at(o, x)) <= 1), { numRuns: 2000 });
    // Many cells of one octave come close to the bound (it is tight: gradients near -1 and 1).
    const xs = sample(noise({ seed: 3, frequency: 1 }), Array.from({ length: 400_000 }, (_, i) => i / 16));
    const max = xs.reduce((m, x) => Math.max(m, Math.abs(x)), 0);
    expect(max).toBeLessThanOrEqual(1);
    expect(max).toBeGreaterThan(0.95);
  });

  it('is Lipschitz with noiseLipschitz(options), and the one-octave constant is nearly reached', () => {
    fc.assert(
      fc.property(options, t, fc.double({ min: -1, max: 1, noNaN: true }), (o, x, dx) => {
        const h = dx / (o.frequency ?? 1);
        const L = noiseLipschitz(o);
        expect(Math.abs(at(o, x + h) - at(o, x))).toBeLessThanOrEqual(L * Math.abs(h) * (1 + 1e-9) + 1e-12);
      }),
      { numRuns: 2000 },
    );
    // Slopes over many cells come close to NOISE_SLOPE (it is not overstated).
    const p = noise({ seed: 11 }).point as (t: number) => number;
    const h = 1e-6;
    let best = 0;
    for (let i = 0; i < 100_000 * 32; i++) {
      const x = i / 32;
      best = Math.max(best, Math.abs(p(x + h) - p(x - h)) / (2 * h));
    }
    expect(best).toBeLessThanOrEqual(NOISE_SLOPE * (1 + 1e-6));
    expect(best).toBeGreaterThan(0.95 * NOISE_SLOPE);
    expect(NOISE_SLOPE).toBeCloseTo(2.6943012562182536, 12);
  });

  it('NOISE_SLOPE is the maximum of the one-octave slope bound', () => {
    const F = (s: number) => {
      const f = s * s * s * (s * (s * 6 - 15) + 10), df = 30 * s * s * (1 - s) * (1 - s);
      return 2 * (Math.abs(1 - f - s * df) + Math.abs(f + (s - 1) * df));
    };
    let max = 0;
    for (let i = 0; i <= 1_000_000; i++) max = Math.max(max, F(i / 1_000_000));
    expect(max).toBeLessThanOrEqual(NOISE_SLOPE + 1e-12);
    expect(max).toBeGreaterThan(NOISE_SLOPE - 1e-9);
  });

  it('scales with frequency exactly: noise(f) at t is noise(1) at f t', () => {
    fc.assert(
      fc.property(options, t, (o, x) => {
        const f = o.frequency ?? 1;
        expect(at(o, x)).toBe(at({ ...o, frequency: 1 }, f * x));
      }),
      { numRuns: 1000 },
    );
  });

  it('is smooth: C1 through the lattice points, zero-mean-ish, and not trivial', () => {
    const n = noise({ seed: 5, frequency: 1 });
    const p = n.point as (t: number) => number;
    const h = 1e-5;
    for (let i = -50; i < 50; i++) {
      const left = (p(i) - p(i - h)) / h, right = (p(i + h) - p(i)) / h;
      expect(Math.abs(left - right)).toBeLessThan(1e-3);
    }
    const xs = sample(noise({ seed: 9, frequency: 1, octaves: 4 }), Array.from({ length: 20_000 }, (_, i) => i * 0.37));
    const mean = xs.reduce((s, x) => s + x, 0) / xs.length;
    const sd = Math.sqrt(xs.reduce((s, x) => s + (x - mean) ** 2, 0) / xs.length);
    expect(Math.abs(mean)).toBeLessThan(0.02);
    expect(sd).toBeGreaterThan(0.15);
    // Lattice points are not zeros: each octave has a hashed offset.
    expect(sample(noise({ seed: 2 }), [0, 1, 2]).every((x) => x !== 0)).toBe(true);
  });

  it('octaves add detail: with a tiny gain the sum is the first octave', () => {
    fc.assert(
      fc.property(options, t, (o, x) => {
        const one = at({ ...o, octaves: 1 }, x);
        const many = at({ ...o, octaves: 6, gain: 1e-12 }, x);
        expect(Math.abs(many - one)).toBeLessThan(1e-10);
      }),
    );
  });

  it('sampleInto writes exactly what sample gives', () => {
    fc.assert(
      fc.property(options, fc.array(t, { maxLength: 30 }), (o, ts) => {
        const out = new Float64Array(ts.length);
        expect(Array.from(sampleInto(noise(o), ts, out))).toEqual(sample(noise(o), ts));
        const out3 = new Float64Array(ts.length * 3);
        expect(Array.from(sampleInto(noiseVec(3, o), ts, out3))).toEqual(sample(noiseVec(3, o), ts).flat());
      }),
    );
  });
});

describe('noiseVec', () => {
  it('component 0 is noise; components are decorrelated from each other and across seeds', () => {
    const base = Array.from({ length: 4000 }, (_, i) => i * 0.0123);
    const o = { seed: 42, frequency: 10, octaves: 3 };
    const v = sample(noiseVec(4, o), base);
    expect(v.map((x) => x[0])).toEqual(sample(noise(o), base));
    for (let a = 0; a < 4; a++) {
      for (let b = a + 1; b < 4; b++) expect(Math.abs(corr(v.map((x) => x[a]!), v.map((x) => x[b]!)))).toBeLessThan(0.08);
    }
    const other = sample(noise({ ...o, seed: 43 }), base);
    expect(Math.abs(corr(v.map((x) => x[0]!), other))).toBeLessThan(0.08);
    // Each component is itself smooth and in range.
    expect(v.every((x) => x.every((c) => Math.abs(c) <= 1))).toBe(true);
  });

  it('has typed sizes and checks them', () => {
    const v2 = noiseVec(2, { seed: 1 });
    expect(sample(v2, baseWith(2)).every((x) => x.length === 2)).toBe(true);
    expect(() => noiseVec(0)).toThrow(/^noiseVec: size must be an integer >= 1, got 0$/);
    expect(() => noiseVec(2.5)).toThrow(/^noiseVec: size must be an integer/);
  });
});

describe('noise options', () => {
  it('rejects bad options at construction, naming the function and the value', () => {
    expect(() => noise({ seed: 0.5 })).toThrow(/^noise: seed must be a safe integer, got 0.5$/);
    expect(() => noise({ frequency: 0 })).toThrow(/^noise: frequency must be > 0, got 0$/);
    expect(() => noise({ frequency: Infinity })).toThrow(/^noise: frequency must be a finite number, got Infinity$/);
    expect(() => noise({ octaves: 0 })).toThrow(/^noise: octaves must be an integer >= 1, got 0$/);
    expect(() => noise({ octaves: 33 })).toThrow(/^noise: octaves must be at most 32, got 33$/);
    expect(() => noise({ lacunarity: -2 })).toThrow(/^noise: lacunarity must be > 0, got -2$/);
    expect(() => noise({ gain: NaN })).toThrow(/^noise: gain must be a finite number, got NaN$/);
    expect(() => noise(null as never)).toThrow(TypeError);
    expect(() => noiseLipschitz({ octaves: 1.5 })).toThrow(/^noiseLipschitz: octaves must be an integer/);
  });

  it('noiseLipschitz is NOISE_SLOPE * frequency * sum (gain lacunarity)^o / sum gain^o', () => {
    expect(noiseLipschitz({ frequency: 3 })).toBeCloseTo(3 * NOISE_SLOPE, 12);
    expect(noiseLipschitz({ octaves: 2, gain: 0.5, lacunarity: 2 })).toBeCloseTo((NOISE_SLOPE * (1 + 1)) / 1.5, 12);
  });
});
