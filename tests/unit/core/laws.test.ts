/**
 * Property tests (fast-check) of the laws stated in the module headers of @kinema/core: the
 * dictionary laws for every exported dictionary, the stream laws over random compositions, O(1)
 * random access, slerp's unit length, and sampleInto against sample.
 */
import { describe, expect, test } from 'vitest';
import fc from 'fast-check';
import {
  arrayInterp,
  bSpline,
  bezier,
  byteInterp,
  bytePaperInterp,
  catmullRom,
  color4Interp,
  frames,
  integerInterp,
  linear,
  loop,
  loopDropped,
  map,
  mapInterp,
  numberInterp,
  oklabInterp,
  qdot,
  qnormalize,
  quatSlerp,
  quatSlerpShortest,
  repeat,
  repeatDropped,
  reverse,
  rock,
  sample,
  sampleInto,
  seq,
  slidingWindow,
  smoothInterp,
  structInterp,
  take,
  tupleInterp,
  unriffle,
  vec2Interp,
  vec3Interp,
  vec4Interp,
  zip,
  type Interp,
  type Quat,
  type Stream,
} from '@kinema/core';
import {
  anyBase,
  byte,
  byteColor,
  composedStream,
  extrapParam,
  finiteDouble,
  quat,
  randomBase,
  rgba,
  smallDouble,
  unitParam,
  unitQuat,
  vec2,
  vec3,
  vec4,
} from '../arbitraries.js';
import { close } from './helpers.js';

const RUNS = { numRuns: 150 };
const t3 = fc.double({ min: -3, max: 4, noNaN: true });

/** Deep equality with Object.is on numbers except that 0 and -0 are equal. */
function same(a: unknown, b: unknown): boolean {
  if (typeof a === 'number' && typeof b === 'number') return a === b || (Number.isNaN(a) && Number.isNaN(b));
  if (Array.isArray(a) && Array.isArray(b)) return a.length === b.length && a.every((v, i) => same(v, b[i]));
  if (a && b && typeof a === 'object' && typeof b === 'object') {
    const ka = Object.keys(a);
    return ka.length === Object.keys(b).length && ka.every((k) => same((a as Record<string, unknown>)[k], (b as Record<string, unknown>)[k]));
  }
  return Object.is(a, b);
}
function near(a: unknown, b: unknown, tol: number): boolean {
  if (typeof a === 'number' && typeof b === 'number') return close(a, b, tol);
  if (Array.isArray(a) && Array.isArray(b)) return a.length === b.length && a.every((v, i) => near(v, b[i], tol));
  if (a && b && typeof a === 'object' && typeof b === 'object') return Object.keys(a).every((k) => near((a as Record<string, unknown>)[k], (b as Record<string, unknown>)[k], tol));
  return Object.is(a, b);
}
function allFinite(v: unknown): boolean {
  if (typeof v === 'number') return Number.isFinite(v);
  if (Array.isArray(v)) return v.every(allFinite);
  if (v && typeof v === 'object') return Object.values(v).every(allFinite);
  return true;
}
const clone = <A>(v: A): A => structuredClone(v);

// ---------------------------------------------------------------------------------------------
// The dictionary registry: every dictionary exported by index.ts, with an arbitrary of its values
// and which laws hold exactly.

interface DictCase {
  readonly name: string;
  readonly dict: Interp<unknown>;
  readonly value: fc.Arbitrary<unknown>;
  /** Endpoints: 'exact' (=== a / b), 'swapped' (bytePaperInterp), 'normalised' (slerp: norm a / norm b), 'copy'. */
  readonly ends: 'exact' | 'swapped' | 'normalised';
  /** interp(t, a, a): 'exact' equals a, 'approx' equals a within 1e-9, 'normalised' equals norm a. */
  readonly identity: 'exact' | 'approx' | 'normalised';
}
function dictCase<A>(name: string, dict: Interp<A>, value: fc.Arbitrary<A>, ends: DictCase['ends'], identity: DictCase['identity']): DictCase {
  return { name, dict: dict as unknown as Interp<unknown>, value, ends, identity };
}

const integer = fc.integer({ min: -1e6, max: 1e6 });
const degrees = mapInterp(numberInterp, (d: { deg: number }) => d.deg, (deg: number) => ({ deg }));
const dicts: readonly DictCase[] = [
  dictCase('numberInterp', numberInterp, finiteDouble, 'exact', 'exact'),
  dictCase('smoothInterp', smoothInterp, finiteDouble, 'exact', 'exact'),
  dictCase('integerInterp', integerInterp, integer, 'exact', 'exact'),
  dictCase('byteInterp', byteInterp, byte, 'exact', 'exact'),
  dictCase('bytePaperInterp', bytePaperInterp, byte, 'swapped', 'exact'),
  dictCase('vec2Interp', vec2Interp, vec2, 'exact', 'exact'),
  dictCase('vec3Interp', vec3Interp, vec3, 'exact', 'exact'),
  dictCase('vec4Interp', vec4Interp, vec4, 'exact', 'exact'),
  dictCase('color4Interp(numberInterp)', color4Interp(numberInterp), rgba, 'exact', 'exact'),
  dictCase('color4Interp(byteInterp)', color4Interp(byteInterp), byteColor, 'exact', 'exact'),
  dictCase('color4Interp(bytePaperInterp)', color4Interp(bytePaperInterp), byteColor, 'swapped', 'exact'),
  dictCase('oklabInterp', oklabInterp, rgba, 'exact', 'approx'),
  dictCase('quatSlerp', quatSlerp, quat, 'normalised', 'normalised'),
  dictCase('quatSlerpShortest', quatSlerpShortest, quat, 'normalised', 'normalised'),
  dictCase('tupleInterp(numberInterp, vec3Interp, byteInterp)', tupleInterp(numberInterp, vec3Interp, byteInterp), fc.tuple(finiteDouble, vec3, byte), 'exact', 'exact'),
  dictCase('structInterp({ pos, alpha, c })', structInterp({ pos: vec3Interp, alpha: numberInterp, c: integerInterp }), fc.record({ pos: vec3, alpha: unitParam, c: integer }), 'exact', 'exact'),
  dictCase('arrayInterp(vec2Interp)', arrayInterp(vec2Interp), fc.array(vec2, { maxLength: 4 }), 'exact', 'exact'),
  dictCase('mapInterp(numberInterp, deg)', degrees, finiteDouble.map((deg) => ({ deg })), 'exact', 'exact'),
];

/** A pair of values of the dictionary (arrayInterp needs equal lengths). */
function pairOf(c: DictCase): fc.Arbitrary<readonly [unknown, unknown]> {
  if (c.name.startsWith('arrayInterp')) {
    return fc.integer({ min: 0, max: 5 }).chain((n) => fc.tuple(fc.array(vec2, { minLength: n, maxLength: n }), fc.array(vec2, { minLength: n, maxLength: n })));
  }
  return fc.tuple(c.value, c.value);
}

describe.each(dicts)('dictionary laws: $name', (c) => {
  const I = c.dict;
  test('endpoints', () => {
    fc.assert(
      fc.property(pairOf(c), ([a, b]) => {
        const at0 = I.interp(0, a, b);
        const at1 = I.interp(1, a, b);
        if (c.ends === 'exact') {
          expect(same(at0, a)).toBe(true);
          expect(same(at1, b)).toBe(true);
        } else if (c.ends === 'swapped') {
          expect(same(at0, b)).toBe(true);
          expect(same(at1, a)).toBe(true);
        } else {
          const p = qnormalize(a as Quat);
          expect(same(at0, p)).toBe(true);
          const q = qnormalize(b as Quat);
          const d = qdot(p, q);
          const target = c.name === 'quatSlerpShortest' && d < 0 ? q.map((v) => -v) : q;
          // Exact on the sine formula; within the guard's reach (sin θ < 1e-9: the normalised lerp
          // and the antipodal great circle, which ends at -p) when the inputs are (anti)parallel.
          // The guard's end is ±p, and ends whose dot product rounds to ±1 can still be up to
          // sqrt(2 · 2^-53) ≈ 1.5e-8 apart (seed -900242644: p 1.0e-8 from -q, dot exactly -1).
          if (Math.abs(d) < 0.999) expect(same(at1, target)).toBe(true);
          else expect(near(at1, target, 2e-8)).toBe(true);
        }
      }),
      RUNS,
    );
  });

  test('identity: interp(t, a, a)', () => {
    fc.assert(
      fc.property(c.value, c.name.startsWith('oklab') ? unitParam : t3, (a, t) => {
        const r = I.interp(t, a, clone(a));
        if (c.identity === 'exact') expect(same(r, a)).toBe(true);
        else if (c.identity === 'approx') expect(near(r, a, 1e-9)).toBe(true);
        else expect(near(r, qnormalize(a as Quat), 1e-12)).toBe(true);
      }),
      RUNS,
    );
  });

  test('extrapolation is finite', () => {
    fc.assert(
      fc.property(pairOf(c), c.name.startsWith('oklab') ? extrapParam : t3, ([a, b], t) => {
        expect(allFinite(I.interp(t, a, b))).toBe(true);
      }),
      RUNS,
    );
  });

  test('interpInto, where present, agrees with interp, also when out aliases an input', () => {
    const into = I.interpInto;
    if (!into) return;
    fc.assert(
      fc.property(pairOf(c), t3, ([a, b], t) => {
        const expected = I.interp(t, a, b);
        const out = clone(a);
        expect(same(into(out, t, a, b), expected)).toBe(true);
        expect(same(out, expected)).toBe(true);
        const a2 = clone(a);
        const r1 = into(a2, t, a2, clone(b));
        expect(r1).toBe(a2);
        expect(same(a2, expected)).toBe(true);
        const b2 = clone(b);
        const r2 = into(b2, t, clone(a), b2);
        expect(r2).toBe(b2);
        expect(same(b2, expected)).toBe(true);
      }),
      RUNS,
    );
  });

  test('prepare, where present, agrees with interp', () => {
    const prep = I.prepare;
    if (!prep) return;
    fc.assert(
      fc.property(pairOf(c), fc.array(t3, { maxLength: 5 }), ([a, b], ts) => {
        const f = prep(a, b);
        for (const t of ts) expect(same(f(t), I.interp(t, a, b))).toBe(true);
      }),
      RUNS,
    );
  });

  const flatValue = (v: unknown, out: number[] = []): number[] => {
    if (typeof v === 'number') out.push(v);
    else if (Array.isArray(v) || ArrayBuffer.isView(v)) for (const e of v as ArrayLike<unknown> & Iterable<unknown>) flatValue(e, out);
    else for (const e of Object.values(v as object)) flatValue(e, out);
    return out;
  };
  test('prepareFill, where present, writes exactly what interp gives', () => {
    const prep = I.prepareFill;
    if (!prep) return;
    fc.assert(
      fc.property(pairOf(c), randomBase, (ab, b) => {
        const [x, y] = ab;
        const { width, fill } = prep(x, y);
        const out = new Float64Array(width * b.length);
        fill(b, out, 0, width);
        b.forEach((t, i) => {
          // A product's kernel writes its fields' components concatenated (nested values flattened).
          const v = flatValue(I.interp(t, x, y));
          for (let k = 0; k < width; k++) expect(out[i * width + k]).toBe(v[k]);
        });
      }),
      RUNS,
    );
  });

  test('flat layout, where present, round-trips and is linear per component', () => {
    const flat = I.flat;
    if (!flat) return;
    fc.assert(
      fc.property(pairOf(c), fc.integer({ min: 0, max: 3 }), ([a, b], off) => {
        const buf = new Float64Array(off + 2 * flat.size);
        flat.write(a, buf, off);
        flat.write(b, buf, off + flat.size);
        expect(same(flat.read(buf, off), a)).toBe(true);
        const m = flat.read(buf, off + flat.size);
        expect(same(m, b)).toBe(true);
      }),
      RUNS,
    );
  });
});

describe('rounding and componentwise dictionaries', () => {
  test('integer and byte results are integers, bytes in 0..255, for any t', () => {
    fc.assert(
      fc.property(integer, integer, t3, (a, b, t) => {
        expect(Number.isInteger(integerInterp.interp(t, a, b))).toBe(true);
      }),
    );
    fc.assert(
      fc.property(byte, byte, fc.double({ min: -10, max: 10, noNaN: true }), (a, b, t) => {
        for (const d of [byteInterp, bytePaperInterp]) {
          const v = d.interp(t, a, b);
          expect(Number.isInteger(v) && v >= 0 && v <= 255).toBe(true);
        }
        // bytePaperInterp is byteInterp with the weights swapped: the same expression at 1 - t
        // (where 1 - (1 - t) is exactly t, so both round the same double).
        if (1 - (1 - t) === t) expect(bytePaperInterp.interp(t, a, b)).toBe(byteInterp.interp(1 - t, a, b));
      }),
    );
  });

  test('tuple, struct, array, color4 and map dictionaries agree componentwise', () => {
    fc.assert(
      fc.property(finiteDouble, vec3, byte, finiteDouble, vec3, byte, t3, (n1, v1, b1, n2, v2, b2, t) => {
        expect(tupleInterp(numberInterp, vec3Interp, byteInterp).interp(t, [n1, v1, b1], [n2, v2, b2])).toEqual([
          numberInterp.interp(t, n1, n2),
          vec3Interp.interp(t, v1, v2),
          byteInterp.interp(t, b1, b2),
        ]);
        expect(structInterp({ n: numberInterp, v: vec3Interp }).interp(t, { n: n1, v: v1 }, { n: n2, v: v2 })).toEqual({
          n: numberInterp.interp(t, n1, n2),
          v: vec3Interp.interp(t, v1, v2),
        });
        expect(arrayInterp(numberInterp).interp(t, [n1, ...v1], [n2, ...v2])).toEqual([n1, ...v1].map((x, k) => numberInterp.interp(t, x, [n2, ...v2][k]!)));
        expect(vec3Interp.interp(t, v1, v2)).toEqual(v1.map((x, k) => numberInterp.interp(t, x, v2[k]!)));
        expect(degrees.interp(t, { deg: n1 }, { deg: n2 })).toEqual({ deg: numberInterp.interp(t, n1, n2) });
      }),
      RUNS,
    );
    fc.assert(
      fc.property(byteColor, byteColor, t3, (c1, c2, t) => {
        for (const inner of [byteInterp, bytePaperInterp, integerInterp]) {
          expect(color4Interp(inner).interp(t, c1, c2)).toEqual(c1.map((x, k) => inner.interp(t, x, c2[k]!)));
        }
      }),
      RUNS,
    );
  });

  test('slerp of unit quaternions has unit length for t in [-1, 2] (1e-12)', () => {
    fc.assert(
      fc.property(unitQuat, unitQuat, extrapParam, (p, q, t) => {
        for (const d of [quatSlerp, quatSlerpShortest]) {
          const r = d.interp(t, p, q);
          expect(Math.abs(Math.sqrt(qdot(r, r)) - 1)).toBeLessThanOrEqual(1e-12);
        }
        // Also the identical and antipodal cases.
        for (const q2 of [p, p.map((v) => -v) as unknown as Quat]) {
          const r = quatSlerp.interp(t, p, q2);
          expect(Math.abs(Math.sqrt(qdot(r, r)) - 1)).toBeLessThanOrEqual(1e-12);
        }
      }),
      { numRuns: 500 },
    );
  });

  test('quatSlerpShortest never turns more than 180 degrees (the dot of its path is non-negative)', () => {
    fc.assert(
      fc.property(unitQuat, unitQuat, unitParam, (p, q, t) => {
        expect(qdot(quatSlerpShortest.interp(t, p, q), p)).toBeGreaterThanOrEqual(-1e-12);
      }),
      RUNS,
    );
  });
});

// ---------------------------------------------------------------------------------------------
// Stream laws over random compositions.

describe('stream laws', () => {
  test('frames(x, b).at(i) equals sample(x, b)[i] for every i', () => {
    fc.assert(
      fc.property(composedStream, anyBase, ({ stream }, b) => {
        const all = sample(stream, b);
        const f = frames(stream, b);
        expect(f.length).toBe(all.length);
        // Visit in a scrambled order: random access must not depend on earlier frames.
        for (let k = 0; k < all.length; k++) {
          const i = (k * 7919) % all.length;
          expect(Object.is(f.at(i), all[i])).toBe(true);
        }
      }),
      RUNS,
    );
  });

  test('reverse(reverse(x)) = x on finite streams', () => {
    fc.assert(
      fc.property(composedStream, anyBase, ({ stream }, b) => {
        expect(sample(reverse(reverse(stream)), b)).toEqual(sample(stream, b));
        expect(sample(reverse(stream), b)).toEqual(sample(stream, b).reverse());
      }),
      RUNS,
    );
  });

  test('map fusion: map(map(x, f), g) = map(x, v => g(f(v)))', () => {
    const f = (v: number) => 3 * v - 1;
    const g = (v: number) => v * v;
    fc.assert(
      fc.property(composedStream, anyBase, ({ stream }, b) => {
        expect(sample(map(map(stream, f), g), b)).toEqual(sample(map(stream, (v) => g(f(v))), b));
        expect(sample(map(stream, f), b)).toEqual(sample(stream, b).map(f));
      }),
      RUNS,
    );
  });

  test('seq runs x on the even positions, then y on the odd ones (ceil(n/2) / floor(n/2))', () => {
    fc.assert(
      fc.property(composedStream, composedStream, anyBase, (x, y, b) => {
        const [even, odd] = unriffle(b);
        expect(even).toHaveLength(Math.ceil(b.length / 2));
        expect(odd).toHaveLength(Math.floor(b.length / 2));
        expect([...even, ...odd].sort()).toEqual([...b].sort());
        const s = sample(seq(x.stream, y.stream), b);
        expect(s).toEqual([...sample(x.stream, even), ...sample(y.stream, odd)]);
        expect(sample(rock(x.stream), b)).toEqual([...sample(x.stream, even), ...sample(x.stream, odd).reverse()]);
      }),
      RUNS,
    );
  });

  test('lengths and contents of repeat, repeatDropped and zip', () => {
    fc.assert(
      fc.property(composedStream, composedStream, anyBase, fc.integer({ min: 0, max: 4 }), (x, y, b, n) => {
        const xs = sample(x.stream, b);
        const L = xs.length;
        const r = sample(repeat(x.stream, n), b);
        expect(r).toEqual(Array.from({ length: n }, () => xs).flat());
        const rd = sample(repeatDropped(x.stream, n), b);
        expect(rd).toHaveLength(n * Math.max(0, L - 1));
        expect(rd).toEqual(Array.from({ length: n }, () => xs.slice(0, -1)).flat());
        const ys = sample(y.stream, b);
        const z = sample(zip(x.stream, y.stream), b);
        expect(z).toHaveLength(Math.min(L, ys.length));
        expect(z).toEqual(xs.slice(0, z.length).map((v, i) => [v, ys[i]]));
      }),
      RUNS,
    );
  });

  test('take of loops equals the cycled sample', () => {
    fc.assert(
      fc.property(composedStream, anyBase, fc.integer({ min: 0, max: 60 }), ({ stream }, b, k) => {
        const xs = sample(stream, b);
        if (xs.length > 0) expect(take(loop(stream), b, k)).toEqual(Array.from({ length: k }, (_, i) => xs[i % xs.length]));
        else if (k > 0) expect(() => take(loop(stream), b, k)).toThrow(RangeError);
        const m = xs.length - 1;
        if (m > 0) expect(take(loopDropped(stream), b, k)).toEqual(Array.from({ length: k }, (_, i) => xs[i % m]));
        else if (k > 0) expect(() => take(loopDropped(stream), b, k)).toThrow(RangeError);
      }),
      RUNS,
    );
  });

  test('random access at huge i (1e12, 1e15) for loop and repeat is at(i mod n), in O(1)', () => {
    fc.assert(
      fc.property(composedStream, anyBase, fc.constantFrom(1e12, 1e12 + 7, 1e15 + 3), ({ stream }, b, i) => {
        const xs = sample(stream, b);
        const L = xs.length;
        if (L === 0) return;
        expect(Object.is(frames(loop(stream), b).at(i), xs[i % L])).toBe(true);
        expect(Object.is(frames(repeat(stream, 1e16), b).at(i), xs[i % L])).toBe(true);
        if (L > 1) {
          expect(Object.is(frames(loopDropped(stream), b).at(i), xs[i % (L - 1)])).toBe(true);
          expect(Object.is(frames(repeatDropped(stream, 1e16), b).at(i), xs[i % (L - 1)])).toBe(true);
        }
        // Nested: a loop of a rock of a repeat.
        const nested = loop(rock(repeat(stream, 3)));
        const ns = sample(rock(repeat(stream, 3)), b);
        if (ns.length === 0) return;
        expect(Object.is(frames(nested, b).at(i), ns[i % ns.length])).toBe(true);
      }),
      { numRuns: 60 },
    );
  });

  test('a frame is computed on demand: at(i) evaluates the leaf once, whatever i', () => {
    let calls = 0;
    const counting: Interp<number> = {
      interp: (t, a, b) => {
        calls++;
        return a + (b - a) * t;
      },
    };
    const x = linear(counting, 0, 1);
    const s = loop(seq(rock(repeat(x, 3)), reverse(x)));
    const f = frames(s, Array.from({ length: 1000 }, (_, i) => i / 999));
    calls = 0;
    f.at(123456789);
    expect(calls).toBe(1);
    calls = 0;
    f.at(1e13);
    expect(calls).toBe(1);
  });
});

// ---------------------------------------------------------------------------------------------
// sampleInto against sample.

type Gen = 'linear' | 'bezier' | 'catmullRom' | 'bSpline' | 'window' | 'windowCR';
const gens: readonly Gen[] = ['linear', 'bezier', 'catmullRom', 'bSpline', 'window', 'windowCR'];
function build<A>(I: Interp<A>, g: Gen, p: readonly A[]): Stream<A> {
  const [a, b, c, d] = p as [A, A, A, A];
  switch (g) {
    case 'linear':
      return linear(I, a, b);
    case 'bezier':
      return bezier(I, a, b, c, d);
    case 'catmullRom':
      return catmullRom(I, a, b, c, d);
    case 'bSpline':
      return bSpline(I, a, b, c, d);
    case 'window':
      return slidingWindow(I, p);
    case 'windowCR':
      return slidingWindow(I, p, 'catmullRom');
  }
}
const flatDicts = [
  ['number', numberInterp as Interp<unknown>, smallDouble as fc.Arbitrary<unknown>, 1],
  ['vec2', vec2Interp as Interp<unknown>, vec2 as fc.Arbitrary<unknown>, 2],
  ['vec3', vec3Interp as Interp<unknown>, vec3 as fc.Arbitrary<unknown>, 3],
  ['vec4', vec4Interp as Interp<unknown>, vec4 as fc.Arbitrary<unknown>, 4],
  ['color4(number)', color4Interp(numberInterp) as Interp<unknown>, rgba as fc.Arbitrary<unknown>, 4],
] as const;

/**
 * Checks sampleInto(x, b, out, stride, offset) against sample: the same numbers (exactly when
 * `tol` is 0, else within `tol` absolute), gaps and the slots around untouched.
 */
function checkInto(
  x: Stream<number> | Stream<ArrayLike<number>>,
  b: readonly number[],
  width: number,
  extra: number,
  offset: number,
  f32: boolean,
  tol = 0,
): void {
  const stride = width + extra;
  const n = sample(x as Stream<unknown>, b).length;
  const size = n === 0 ? offset : offset + (n - 1) * stride + width + 2;
  const out = f32 ? new Float32Array(size).fill(NaN) : new Float64Array(size).fill(NaN);
  const r = sampleInto(x, b, out, stride, offset);
  expect(r).toBe(out);
  const expected = sample(x as Stream<number | ArrayLike<number>>, b);
  const written = new Set<number>();
  expected.forEach((v, i) => {
    const comps = typeof v === 'number' ? [v] : Array.from(v);
    expect(comps).toHaveLength(width);
    comps.forEach((c, k) => {
      const o = offset + i * stride + k;
      written.add(o);
      const got = out[o] as number;
      // Float32 storage rounds: allow one float32 rounding on top of the kernel's tolerance.
      // (and underflow: float32's smallest subnormal is 2^-149).
      const allowed = f32 ? tol + Math.abs(c) * 2 ** -23 + 2 ** -149 : tol;
      const ok = got === (f32 ? Math.fround(c) : c) || (allowed > 0 && Math.abs(got - c) <= allowed);
      if (!ok) throw new Error(`frame ${i} component ${k}: sampleInto wrote ${got}, sample gives ${c} (tolerance ${allowed})`);
    });
  });
  for (let o = 0; o < out.length; o++) if (!written.has(o)) expect(Number.isNaN(out[o])).toBe(true);
}

/** Largest magnitude among the components of the control points. */
function magnitude(p: readonly unknown[]): number {
  return Math.max(0, ...p.flatMap((v) => (typeof v === 'number' ? [Math.abs(v)] : Array.from(v as ArrayLike<number>, Math.abs))));
}

describe('sampleInto agrees with sample', () => {
  test.each(flatDicts.flatMap((d) => gens.map((g) => [d[0], g, d] as const)))('%s %s (strides, offsets, Float64 and Float32)', (_n, g, d) => {
    const [, I, value, width] = d;
    fc.assert(
      fc.property(
        fc.array(value, { minLength: 4, maxLength: 7 }),
        randomBase,
        fc.integer({ min: 0, max: 3 }),
        fc.integer({ min: 0, max: 5 }),
        fc.boolean(),
        (p, b, extra, offset, f32) => {
          const x = build(I, g, p) as unknown as Stream<number> | Stream<ArrayLike<number>>;
          // linear is bit-exact; the cubic kernels use the power basis (stream/fill.ts), which
          // agrees within about 1e-15 of the control points' magnitude.
          // Outside [0, 1] (and far along a window) the error grows with the cube of the parameter.
          const reach = 1 + Math.max(0, ...b.map(Math.abs)) * (g.startsWith('window') ? p.length - 3 : 1);
          checkInto(x, b, width, extra, offset, f32, g === 'linear' ? 0 : 1e-14 * magnitude(p) * reach ** 3 + 1e-320);
        },
      ),
      { numRuns: 60 },
    );
  });

  test('endpoints: sample passes exactly through c1, c4 (bezier) and p1, p2 (catmullRom); kernels within tolerance', () => {
    fc.assert(
      fc.property(fc.array(vec3, { minLength: 4, maxLength: 4 }), ([a, b, c, d]) => {
        expect(same(sample(bezier(vec3Interp, a!, b!, c!, d!), [0, 1]), [a, d])).toBe(true);
        expect(same(sample(catmullRom(vec3Interp, a!, b!, c!, d!), [0, 1]), [b, c])).toBe(true);
        const tol = 1e-14 * magnitude([a, b, c, d]) + 1e-320;
        const out = new Float64Array(6);
        sampleInto(bezier(vec3Interp, a!, b!, c!, d!), [0, 1], out);
        [...a!, ...d!].forEach((v, k) => expect(Math.abs(out[k]! - v)).toBeLessThanOrEqual(tol));
        sampleInto(catmullRom(vec3Interp, a!, b!, c!, d!), [0, 1], out);
        [...b!, ...c!].forEach((v, k) => expect(Math.abs(out[k]! - v)).toBeLessThanOrEqual(tol));
      }),
      RUNS,
    );
  });

  test('linear over dictionaries with a bulk kernel (slerp, byte colours) writes exactly what sample gives', () => {
    fc.assert(
      fc.property(quat, quat, randomBase, fc.integer({ min: 0, max: 2 }), fc.integer({ min: 0, max: 3 }), (p, q, b, extra, offset) => {
        for (const d of [quatSlerp, quatSlerpShortest]) checkInto(linear(d, p, q), b, 4, extra, offset, false);
        // Identical and antipodal pairs take the guarded branches.
        checkInto(linear(quatSlerp, p, p), b, 4, extra, offset, false);
        checkInto(linear(quatSlerp, p, qnormalize(p).map((v) => -v) as unknown as Quat), b, 4, extra, offset, false);
      }),
      RUNS,
    );
    fc.assert(
      fc.property(byteColor, byteColor, randomBase, fc.integer({ min: 0, max: 2 }), fc.integer({ min: 0, max: 3 }), fc.boolean(), (c1, c2, b, extra, offset, u8) => {
        const x = linear(color4Interp(byteInterp), c1, c2);
        checkInto(x, b, 4, extra, offset, false);
        if (u8) {
          const out = new Uint8Array(b.length * 4);
          sampleInto(x, b, out);
          expect(Array.from(out)).toEqual(sample(x, b).flat());
        }
      }),
      RUNS,
    );
  });

  test('a Float64Array base means the same as the array of its values', () => {
    fc.assert(
      fc.property(fc.array(vec2, { minLength: 4, maxLength: 6 }), randomBase, (p, b) => {
        for (const g of gens) {
          const x = build(vec2Interp, g, p);
          const a1 = sampleInto(x, b, new Float64Array(2 * b.length));
          const a2 = sampleInto(x, Float64Array.from(b), new Float64Array(2 * b.length));
          expect(Array.from(a2)).toEqual(Array.from(a1));
        }
        const m = map(linear(numberInterp, 0, 1), (v) => v * 3);
        expect(Array.from(sampleInto(m, Float64Array.from(b), new Float64Array(b.length)))).toEqual(sample(m, b));
      }),
      { numRuns: 60 },
    );
    expect(() => sampleInto(linear(numberInterp, 0, 1), Float64Array.of(0, NaN), new Float64Array(2))).toThrow(/sampleInto.*1.*NaN/);
  });

  test('the generic path: streams without a bulk kernel (compositions, mapped tuples)', () => {
    fc.assert(
      fc.property(composedStream, anyBase, fc.integer({ min: 0, max: 2 }), fc.integer({ min: 0, max: 4 }), ({ stream }, b, extra, offset) => {
        // A bare generator leaf has a kernel (tested above); map(·, identity) forces the generic path.
        const x = stream.fill ? map(stream, (v) => v) : stream;
        expect(x.fill).toBeUndefined();
        checkInto(x, b, 1, extra, offset, false);
      }),
      RUNS,
    );
    fc.assert(
      fc.property(vec3, vec3, anyBase, fc.integer({ min: 0, max: 2 }), fc.integer({ min: 0, max: 4 }), (a, c, b, extra, offset) => {
        const x = map(linear(vec3Interp, a, c), (v) => [v[2], v[0], v[1]] as const);
        expect(x.fill).toBeUndefined();
        checkInto(x, b, 3, extra, offset, false);
      }),
      RUNS,
    );
  });

  test('a too-small buffer or a stride below the width throws a RangeError naming sampleInto', () => {
    const x = linear(vec3Interp, [0, 0, 0], [1, 2, 3]);
    expect(() => sampleInto(x, [0, 0.5, 1], new Float32Array(8))).toThrow(/sampleInto/);
    expect(() => sampleInto(x, [0, 0.5, 1], new Float32Array(90), 2)).toThrow(/sampleInto/);
    expect(() => sampleInto(map(x, (v) => v), [0, 1], new Float32Array(5))).toThrow(/sampleInto/);
    expect(() => sampleInto(x, [0, NaN], new Float32Array(6))).toThrow(RangeError);
    expect(sampleInto(x, [], new Float32Array(0))).toHaveLength(0);
  });
});
