/**
 * Kernels of products (`interp/product-fill.ts`): `structInterp`, `tupleInterp` and `arrayInterp`
 * over flat fields have a flat layout (the fields' components concatenated in field order), over
 * flat or kernel fields (quaternion slerp, OKLab) a bulk `linear` kernel; `sampleInto` and
 * `createTimeline` take them. Reference: the generic path, `frames(x, b).at(i)`, flattened.
 */
import { describe, expect, test } from 'vitest';
import fc from 'fast-check';
import {
  arrayInterp,
  bSpline,
  bezier,
  catmullRom,
  color4Interp,
  createTimeline,
  frames,
  linear,
  numberInterp,
  byteInterp,
  oklabInterp,
  oklabInterpWith,
  oklchInterp,
  quatSlerp,
  sampleInto,
  structInterp,
  tupleInterp,
  typedBase,
  vec2Interp,
  vec3Interp,
  vec4Interp,
  type Interp,
  type Stream,
} from '@kinema/core';
import { anyBase, byteColor, rgba, smallDouble, unitQuat, vec2, vec3, vec4 } from '../arbitraries.js';

/** A dictionary with a generator of its values and a flattening of them (the reference layout). */
interface Spec {
  readonly dict: Interp<unknown>;
  readonly value: fc.Arbitrary<unknown>;
  readonly flatten: (v: unknown, out: number[]) => void;
  /** Every leaf is linear componentwise (so every generator has a kernel). */
  readonly flat: boolean;
  readonly label: string;
}

const pushAll = (v: unknown, out: number[]): void => {
  for (const x of v as readonly number[]) out.push(x);
};

const leaf = (label: string, dict: Interp<unknown>, value: fc.Arbitrary<unknown>, flat: boolean): Spec => ({
  dict,
  value,
  flat,
  label,
  flatten: label === 'number' ? (v, out) => void out.push(v as number) : pushAll,
});

const flatLeaves: Spec[] = [
  leaf('number', numberInterp as Interp<unknown>, smallDouble, true),
  leaf('vec2', vec2Interp as unknown as Interp<unknown>, vec2, true),
  leaf('vec3', vec3Interp as unknown as Interp<unknown>, vec3, true),
  leaf('vec4', vec4Interp as unknown as Interp<unknown>, vec4, true),
  leaf('color4', color4Interp(numberInterp) as unknown as Interp<unknown>, fc.tuple(smallDouble, smallDouble, smallDouble, smallDouble), true),
];
const kernelLeaves: Spec[] = [
  leaf('quatSlerp', quatSlerp as unknown as Interp<unknown>, unitQuat, false),
  leaf('oklab', oklabInterp as unknown as Interp<unknown>, rgba, false),
  leaf('oklabWith', oklabInterpWith() as unknown as Interp<unknown>, rgba, false),
  leaf('oklch', oklchInterp() as unknown as Interp<unknown>, rgba, false),
  leaf('byteColor', color4Interp(byteInterp) as unknown as Interp<unknown>, byteColor, false),
];

const keyArb = fc.constantFrom('pos', 'scale', 'q', 'c', 'a', 'b', 'z1', 'k');

function struct(fields: readonly (readonly [string, Spec])[]): Spec {
  const uniq = [...new Map(fields).entries()];
  const dicts = Object.fromEntries(uniq.map(([k, s]) => [k, s.dict]));
  const dict = structInterp(dicts) as unknown as Interp<unknown>;
  const keys = Object.keys(dicts); // the dictionary's field order
  const byKey = new Map(uniq);
  return {
    dict,
    value: fc.record(Object.fromEntries(uniq.map(([k, s]) => [k, s.value]))),
    flatten: (v, out) => {
      for (const k of keys) (byKey.get(k) as Spec).flatten((v as Record<string, unknown>)[k], out);
    },
    flat: uniq.every(([, s]) => s.flat),
    label: `{${uniq.map(([k, s]) => `${k}: ${s.label}`).join(', ')}}`,
  };
}

function tuple(specs: readonly Spec[]): Spec {
  return {
    dict: tupleInterp(...(specs.map((s) => s.dict) as unknown as Interp<never>[])) as unknown as Interp<unknown>,
    value: fc.tuple(...specs.map((s) => s.value)),
    flatten: (v, out) => specs.forEach((s, k) => s.flatten((v as readonly unknown[])[k], out)),
    flat: specs.every((s) => s.flat),
    label: `[${specs.map((s) => s.label).join(', ')}]`,
  };
}

function array(s: Spec, length: number): Spec {
  return {
    dict: arrayInterp(s.dict) as unknown as Interp<unknown>,
    value: fc.array(s.value, { minLength: length, maxLength: length }),
    flatten: (v, out) => (v as readonly unknown[]).forEach((e) => s.flatten(e, out)),
    // arrayInterp has no static flat layout (its length is per value), only a linear kernel.
    flat: false,
    label: `${s.label}[${length}]`,
  };
}

/** Random product dictionaries, nested up to depth 2, over the leaves given. */
function products(leaves: readonly Spec[]): fc.Arbitrary<Spec> {
  const leafArb = fc.constantFrom(...leaves);
  const level1 = fc.oneof(
    fc.array(fc.tuple(keyArb, leafArb), { minLength: 1, maxLength: 4 }).map(struct),
    fc.array(leafArb, { minLength: 1, maxLength: 4 }).map(tuple),
    fc.tuple(leafArb, fc.integer({ min: 0, max: 5 })).map(([s, n]) => array(s, n)),
  );
  const inner = fc.oneof(leafArb, level1);
  return fc.oneof(
    level1,
    fc.array(fc.tuple(keyArb, inner), { minLength: 1, maxLength: 3 }).map(struct),
    fc.array(inner, { minLength: 1, maxLength: 3 }).map(tuple),
  );
}

/** Flat-only products that keep a static flat layout (no arrayInterp). */
function flatProducts(): fc.Arbitrary<Spec> {
  const leafArb = fc.constantFrom(...flatLeaves);
  const level1 = fc.oneof(fc.array(fc.tuple(keyArb, leafArb), { minLength: 1, maxLength: 4 }).map(struct), fc.array(leafArb, { minLength: 1, maxLength: 4 }).map(tuple));
  const inner = fc.oneof(leafArb, level1);
  return fc.oneof(level1, fc.array(fc.tuple(keyArb, inner), { minLength: 1, maxLength: 3 }).map(struct), fc.array(inner, { minLength: 1, maxLength: 3 }).map(tuple));
}

/** The generic path flattened: frame `i` of `x` on `b` as the spec's layout. */
function reference(spec: Spec, x: Stream<unknown>, b: readonly number[]): number[] {
  const f = frames(x, b);
  const out: number[] = [];
  for (let i = 0; i < f.length; i++) spec.flatten(f.at(i), out);
  return out;
}

function expectClose(actual: ArrayLike<number>, expected: readonly number[], tol: number): void {
  expect(actual.length).toBe(expected.length);
  for (let i = 0; i < expected.length; i++) {
    const e = expected[i] as number;
    const a = actual[i] as number;
    if (tol === 0) expect(Object.is(a, e) || a === e).toBe(true);
    else expect(Math.abs(a - e)).toBeLessThanOrEqual(tol * Math.max(1, Math.abs(e)));
  }
}

describe('product kernels equal the generic path', () => {
  test('linear over random structs, tuples and arrays of flat and kernel fields: sampleInto writes frames(x, b).at(i) flattened', () => {
    fc.assert(
      fc.property(
        products([...flatLeaves, ...kernelLeaves]).chain((spec) => fc.tuple(fc.constant(spec), spec.value, spec.value, anyBase)),
        ([spec, a, b, base]) => {
          const x = linear(spec.dict, a as never, b as never) as Stream<object>;
          expect(typeof x.fill).toBe('function');
          const ref = reference(spec, x, base);
          const w = ref.length / Math.max(1, base.length);
          if (base.length > 0) expect(x.width).toBe(w);
          const out = new Float64Array(ref.length);
          sampleInto(x, base, out);
          // Flat blocks are lerp exactly; slerp and OKLab kernels agree with interp to rounding.
          expectClose(out, ref, spec.flat ? 0 : 1e-12);
          // The same through a typedBase and with a stride and an offset.
          const tb = typedBase(base);
          const wide = new Float64Array(2 + base.length * (x.width as number) + base.length);
          sampleInto(x, tb, wide, (x.width as number) + 1, 2);
          const picked: number[] = [];
          for (let i = 0; i < base.length; i++) for (let k = 0; k < (x.width as number); k++) picked.push(wide[2 + i * ((x.width as number) + 1) + k] as number);
          expectClose(picked, ref, spec.flat ? 0 : 1e-12);
        },
      ),
      { numRuns: 300 },
    );
  });

  test('bezier, catmullRom and bSpline over random flat products take a kernel that agrees with the generic path to 1e-12', () => {
    fc.assert(
      fc.property(
        flatProducts().chain((spec) => fc.tuple(fc.constant(spec), fc.array(spec.value, { minLength: 4, maxLength: 4 }), anyBase, fc.constantFrom(bezier, catmullRom, bSpline))),
        ([spec, ps, base, gen]) => {
          const I = spec.dict as Interp<unknown>;
          expect(I.flat).toBeDefined();
          const x = gen(I, ps[0], ps[1], ps[2], ps[3]) as Stream<object>;
          expect(typeof x.fill).toBe('function');
          const ref = reference(spec, x, base);
          const out = new Float64Array(ref.length);
          sampleInto(x, base, out);
          expectClose(out, ref, 1e-12 * Math.max(1, ...ref.map(Math.abs)));
        },
      ),
      { numRuns: 200 },
    );
  });

  test('flat layout: read(write(v)) is v, and the layout is the fields concatenated in field order', () => {
    fc.assert(
      fc.property(flatProducts().chain((spec) => fc.tuple(fc.constant(spec), spec.value)), ([spec, v]) => {
        const flat = spec.dict.flat;
        expect(flat).toBeDefined();
        const ref: number[] = [];
        spec.flatten(v, ref);
        expect(flat?.size).toBe(ref.length);
        const buf = new Float64Array(ref.length + 3);
        flat?.write(v, buf, 3);
        expect(Array.from(buf.subarray(3))).toEqual(ref);
        expect(flat?.read(buf, 3)).toEqual(v);
      }),
    );
  });

  test('createTimeline binds a struct stream with a kernel to one key per component, equal to the generic path', () => {
    fc.assert(
      fc.property(
        products([...flatLeaves, ...kernelLeaves]).chain((spec) => fc.tuple(fc.constant(spec), spec.value, spec.value, fc.double({ min: -0.5, max: 1.5, noNaN: true }))),
        ([spec, a, b, t]) => {
          const x = linear(spec.dict, a as never, b as never) as Stream<object>;
          const w = x.width as number;
          fc.pre(w > 0);
          const keys = Array.from({ length: w }, (_, k) => `k${k}`);
          const target: Record<string, number> = {};
          const tl = createTimeline();
          tl.add(x, target, keys, { duration: 1 });
          tl.seek(t);
          const u = Math.min(1, Math.max(0, t));
          const ref = reference(spec, x, [u]);
          expectClose(keys.map((k) => target[k] as number), ref, spec.flat ? 0 : 1e-12);
        },
      ),
      { numRuns: 200 },
    );
  });
});

describe('examples', () => {
  test('{ pos: Vec3, scale: number } is 4 components [x, y, z, scale]', () => {
    const I = structInterp({ pos: vec3Interp, scale: numberInterp });
    const x = linear(I, { pos: [0, 0, 0], scale: 1 }, { pos: [2, 4, 6], scale: 3 });
    expect(x.width).toBe(4);
    expect(Array.from(sampleInto(x, [0, 0.5, 1], new Float64Array(12)))).toEqual([0, 0, 0, 1, 1, 2, 3, 2, 2, 4, 6, 3]);
    expect(I.flat?.read([1, 2, 3, 4], 0)).toEqual({ pos: [1, 2, 3], scale: 4 });
  });

  test('a struct with a quaternion field has a linear kernel but no flat layout', () => {
    const I = structInterp({ pos: vec3Interp, q: quatSlerp });
    expect(I.flat).toBeUndefined();
    expect(typeof I.prepareFill).toBe('function');
    const x = linear(I, { pos: [0, 0, 0], q: [1, 0, 0, 0] }, { pos: [1, 1, 1], q: [0, 1, 0, 0] });
    expect(x.width).toBe(7);
    const out = sampleInto(x, [0.5], new Float64Array(7));
    expect(Array.from(out.subarray(0, 3))).toEqual([0.5, 0.5, 0.5]);
    expect(out[4]).toBeCloseTo(Math.SQRT1_2, 15);
  });

  test('a struct with a field that has neither (integerInterp-like) gets no kernel', () => {
    const plain: Interp<number> = { interp: (t, a, b) => a + (b - a) * t };
    const I = structInterp({ pos: vec3Interp, n: plain });
    expect(I.flat).toBeUndefined();
    expect(I.prepareFill).toBeUndefined();
    expect(linear(I, { pos: [0, 0, 0], n: 0 }, { pos: [1, 1, 1], n: 1 }).fill).toBeUndefined();
  });

  test('arrayInterp of different lengths: prepareFill is a RangeError naming arrayInterp', () => {
    const I = arrayInterp(numberInterp);
    expect(() => I.prepareFill?.([1, 2], [1])).toThrow(/^arrayInterp: /);
  });
});
