/**
 * `keyframes`: the Web Animations keyframe model for one property. Properties hold it against a
 * direct transcription of the spec's "effect value of a keyframe effect" (a linear scan, no
 * segment table), the kernel against `sample`, and the laws of the module header.
 * The browser oracle is `tests/e2e/keyframes-oracle.test.ts`.
 */
import { describe, expect, it, test } from 'vitest';
import fc from 'fast-check';
import {
  createTimeline,
  cubicBezierEasing,
  easings,
  frames,
  keyframes,
  linear,
  numberInterp,
  oklabInterp,
  quatFromAxisAngle,
  quatSlerp,
  sample,
  sampleInto,
  steps,
  structInterp,
  typedBase,
  vec3Interp,
  type Easing,
  type Interp,
  type Keyframe,
  type Rgba,
  type Vec3,
} from '@kinema/core';
import { smallDouble, vec3 } from '../arbitraries.ts';

/** Web Animations' computed offsets (§ "compute missing keyframe offsets"), written from the spec. */
function specOffsets(given: readonly (number | undefined)[]): number[] {
  const o = given.map((x) => (x === undefined ? null : x));
  if (o.length > 1 && o[0] === null) o[0] = 0;
  if (o.length > 1 && o[o.length - 1] === null) o[o.length - 1] = 1;
  for (let a = 0; a < o.length; a++) {
    if (o[a] === null) continue;
    let b = a + 1;
    while (b < o.length && o[b] === null) b++;
    if (b >= o.length) break;
    for (let i = a + 1; i < b; i++) o[i] = (o[a] as number) + (((o[b] as number) - (o[a] as number)) * (i - a)) / (b - a);
  }
  return o as number[];
}

/** The spec's "effect value of a keyframe effect" for one property, step by step (a linear scan). */
function specValue<A>(I: Interp<A>, kf: readonly Keyframe<A>[], p: number): A {
  const offs = specOffsets(kf.map((k) => k.at));
  const n = kf.length;
  const at0 = offs.filter((o) => o === 0).length;
  const at1 = offs.filter((o) => o === 1).length;
  let ends: number[];
  if (p < 0 && at0 > 1) ends = [0];
  else if (p >= 1 && at1 > 1) ends = [n - 1];
  else {
    let start = -1;
    for (let i = 0; i < n; i++) if ((offs[i] as number) <= p && (offs[i] as number) < 1) start = i;
    if (start < 0) for (let i = 0; i < n; i++) if (offs[i] === 0) start = i;
    ends = [start, start + 1];
  }
  if (ends.length === 1) return (kf[ends[0] as number] as Keyframe<A>).value;
  const [s, e] = ends as [number, number];
  const dist = (p - (offs[s] as number)) / ((offs[e] as number) - (offs[s] as number));
  const ease = (kf[s] as Keyframe<A>).ease ?? ((t: number) => t);
  return I.interp(ease(dist), (kf[s] as Keyframe<A>).value, (kf[e] as Keyframe<A>).value);
}

const EASES: readonly [string, Easing][] = [
  ['quadIn', easings.quadIn],
  ['backOut', easings.backOut],
  ['cubic-bezier(0.3,-0.8,0.7,1.8)', cubicBezierEasing(0.3, -0.8, 0.7, 1.8)],
  ['steps(3)', steps(3)],
  ['steps(2, jump-start)', steps(2, 'jump-start')],
];

/** Random valid keyframe lists: offsets non-decreasing, some missing, duplicates allowed, first 0, last 1. */
function keyframeList<A>(value: fc.Arbitrary<A>): fc.Arbitrary<Keyframe<A>[]> {
  const offset = fc.oneof(fc.constant(undefined), fc.constantFrom(0, 0.25, 0.5, 1), fc.double({ min: 0, max: 1, noNaN: true }));
  return fc
    .array(fc.record({ value, at: offset, ease: fc.option(fc.integer({ min: 0, max: EASES.length - 1 }), { nil: undefined }) }), { minLength: 2, maxLength: 9 })
    .map((raw) => {
      // Make the given offsets non-decreasing and the ends 0 and 1 (when given).
      let prev = 0;
      return raw.map((r, i) => {
        let at = r.at;
        if (i === 0 && at !== undefined) at = 0;
        if (i === raw.length - 1 && at !== undefined) at = 1;
        if (at !== undefined) {
          at = Math.max(at, prev);
          prev = at;
        }
        const k: { value: A; at?: number; ease?: Easing } = { value: r.value };
        if (at !== undefined) k.at = at;
        if (r.ease !== undefined) k.ease = (EASES[r.ease] as [string, Easing])[1];
        return k;
      });
    });
}

const progress = fc.oneof(fc.double({ min: 0, max: 1, noNaN: true }), fc.double({ min: -1.5, max: 2.5, noNaN: true }), fc.constantFrom(0, 0.25, 0.5, 1, -0, 1 - 2 ** -53));

describe('keyframes follow the Web Animations keyframe model', () => {
  test('at every progress, the value is the spec algorithm’s (numbers, inside and outside [0, 1])', () => {
    fc.assert(
      fc.property(keyframeList(smallDouble), fc.array(progress, { minLength: 1, maxLength: 20 }), (kf, ps) => {
        const x = keyframes(numberInterp, kf);
        return ps.every((p) => Object.is(frames(x, [p]).at(0), specValue(numberInterp, kf, p)));
      }),
    );
  });

  test('missing offsets are spaced as Web Animations computes them', () => {
    // 0, [0.1, 0.2], 0.3, [0.65], 1: the value at each computed offset is that keyframe's.
    const x = keyframes(numberInterp, [{ value: 0 }, { value: 1 }, { value: 2 }, { at: 0.3, value: 3 }, { value: 4 }, { value: 5 }]);
    const got = sample(x, [0, 0.1, 0.2, 0.3, 0.65, 1]);
    got.forEach((v, i) => expect(v).toBeCloseTo(i, 12));
    sample(x, [0.05, 0.475, 0.825]).forEach((v, i) => expect(v).toBeCloseTo([0.5, 3.5, 4.5][i] as number, 12));
  });

  test('each keyframe’s ease shapes the segment from it to the next; the last one’s is unused', () => {
    const x = keyframes(numberInterp, [
      { value: 0, ease: easings.quadIn },
      { at: 0.5, value: 10, ease: easings.cubicOut },
      { value: 20, ease: () => NaN },
    ]);
    expect(frames(x, [0.25]).at(0)).toBe(10 * easings.quadIn(0.5));
    expect(frames(x, [0.75]).at(0)).toBe(numberInterp.interp(easings.cubicOut(0.5), 10, 20));
    expect(sample(x, [0, 0.5, 1])).toEqual([0, 10, 20]);
    expect(frames(x, [2]).at(0)).toBe(numberInterp.interp(easings.cubicOut(3), 10, 20));
  });

  test('a jump: at exactly the shared offset the later keyframe wins', () => {
    const x = keyframes(numberInterp, [{ value: 0 }, { at: 0.5, value: 1 }, { at: 0.5, value: 5 }, { at: 0.5, value: 7 }, { value: 8 }]);
    expect(frames(x, [0.5 - 2 ** -40]).at(0)).toBeCloseTo(1, 9);
    expect(frames(x, [0.5]).at(0)).toBe(7);
    expect(frames(x, [0.75]).at(0)).toBe(7.5);
  });

  test('outside [0, 1]: the first and last segments extrapolate through their easings', () => {
    const e = cubicBezierEasing(0.25, 0.1, 0.25, 1);
    const x = keyframes(numberInterp, [{ value: 0, ease: e }, { at: 0.5, value: 1 }, { value: 3, ease: easings.quadIn }]);
    expect(frames(x, [-0.5]).at(0)).toBe(numberInterp.interp(e(-1), 0, 1));
    expect(frames(x, [1.5]).at(0)).toBe(numberInterp.interp(2, 1, 3)); // linear last segment: 5
    expect(frames(x, [1.5]).at(0)).toBe(5);
  });

  test('several keyframes at 0 (or 1) hold the first (or last) value outside [0, 1]', () => {
    const x = keyframes(numberInterp, [{ at: 0, value: -3 }, { at: 0, value: 1 }, { at: 1, value: 2 }, { at: 1, value: 9 }]);
    expect(sample(x, [-0.5, 0, 0.5, 1 - 2 ** -20, 1, 1.5])).toEqual([-3, 1, 1.5, numberInterp.interp(1 - 2 ** -20, 1, 2), 9, 9]);
  });

  test('two keyframes without easing are linear', () => {
    fc.assert(
      fc.property(smallDouble, smallDouble, fc.array(progress, { maxLength: 20 }), (a, b, ps) => {
        const x = keyframes(numberInterp, [{ value: a }, { value: b }]);
        const y = linear(numberInterp, a, b);
        return ps.every((p) => Object.is(frames(x, [p]).at(0), frames(y, [p]).at(0)));
      }),
    );
  });

  test('the last keyframe at an offset o < 1 is the value at o; the last keyframe is the value at 1', () => {
    fc.assert(
      fc.property(keyframeList(smallDouble), (kf) => {
        const kfNoJumpStart = kf.map((k) => ({ ...k, ease: easings.quadIn }));
        const x = keyframes(numberInterp, kfNoJumpStart);
        const offs = specOffsets(kf.map((k) => k.at));
        return offs.every((o, i) => {
          const lastAtO = i === offs.length - 1 || (offs[i + 1] as number) > o;
          if (!lastAtO) return true;
          return frames(x, [o]).at(0) === (kf[i] as Keyframe<number>).value; // (-0 comes back as 0)
        });
      }),
    );
  });
});

describe('generic over the dictionary', () => {
  test('vectors follow the spec algorithm componentwise', () => {
    fc.assert(
      fc.property(keyframeList(vec3), fc.array(progress, { maxLength: 10 }), (kf, ps) => {
        const x = keyframes(vec3Interp, kf);
        return ps.every((p) => {
          const want = specValue(vec3Interp, kf, p);
          const got = frames(x, [p]).at(0);
          return got.every((v, k) => Object.is(v, want[k]));
        });
      }),
    );
  });

  it('quaternion keyframes slerp per segment (prepared once per segment)', () => {
    const q0 = quatFromAxisAngle([0, 0, 1], 0);
    const q1 = quatFromAxisAngle([0, 0, 1], Math.PI / 2);
    const q2 = quatFromAxisAngle([0, 1, 0], Math.PI / 2);
    const x = keyframes(quatSlerp, [{ value: q0 }, { at: 0.25, value: q1 }, { value: q2, ease: easings.linear }]);
    const got = frames(x, [0.125]).at(0);
    const want = quatSlerp.interp(0.5, q0, q1);
    got.forEach((v, k) => expect(v).toBeCloseTo(want[k] as number, 14));
    const end = frames(x, [1]).at(0);
    end.forEach((v, k) => expect(v).toBeCloseTo(q2[k] as number, 14));
  });

  it('colour keyframes blend in OKLab', () => {
    const red: Rgba = [1, 0, 0, 1];
    const blue: Rgba = [0, 0, 1, 1];
    const white: Rgba = [1, 1, 1, 1];
    const x = keyframes(oklabInterp, [{ value: red }, { value: blue }, { value: white }]);
    expect(frames(x, [0.25]).at(0)).toEqual(oklabInterp.interp(0.5, red, blue));
    expect(frames(x, [0.75]).at(0)).toEqual(oklabInterp.interp(0.5, blue, white));
  });

  it('struct keyframes', () => {
    const I = structInterp({ pos: vec3Interp, alpha: numberInterp });
    const x = keyframes(I, [
      { value: { pos: [0, 0, 0], alpha: 0 } },
      { at: 0.5, value: { pos: [2, 4, 6], alpha: 1 }, ease: easings.quadIn },
      { value: { pos: [2, 4, 6], alpha: 0 } },
    ]);
    expect(frames(x, [0.25]).at(0)).toEqual({ pos: [1, 2, 3], alpha: 0.5 });
    expect(frames(x, [0.75]).at(0)).toEqual({ pos: [2, 4, 6], alpha: 0.75 });
    // A struct of flat fields has a flat layout ([x, y, z, alpha]), so the keyframes get a kernel.
    expect(x.width).toBe(4);
    expect(Array.from(sampleInto(x, [0.25, 0.75], new Float64Array(8)))).toEqual([1, 2, 3, 0.5, 2, 4, 6, 0.75]);
  });
});

describe('the kernel over a flat dictionary', () => {
  test('sampleInto writes exactly what sample gives (scalars; any base, ascending or not)', () => {
    fc.assert(
      fc.property(keyframeList(smallDouble), fc.array(progress, { maxLength: 40 }), fc.boolean(), (kf, ps, sorted) => {
        const x = keyframes(numberInterp, kf);
        expect(x.width).toBe(1);
        const b = sorted ? [...ps].sort((a, c) => a - c) : ps;
        const want = sample(x, b);
        const got = Array.from(sampleInto(x, b, new Float64Array(b.length)));
        const typed = Array.from(sampleInto(x, typedBase(b), new Float64Array(b.length)));
        return got.every((v, i) => Object.is(v, want[i])) && typed.every((v, i) => Object.is(v, want[i]));
      }),
    );
  });

  test('sampleInto writes exactly what sample gives (vectors, with a stride)', () => {
    fc.assert(
      fc.property(keyframeList(vec3), fc.array(progress, { maxLength: 30 }), (kf, ps) => {
        const x = keyframes(vec3Interp, kf);
        expect(x.width).toBe(3);
        const want = sample(x, ps).flat();
        const out = sampleInto(x, ps, new Float64Array(4 * ps.length), 4);
        return want.every((v, j) => Object.is(out[4 * Math.floor(j / 3) + (j % 3)], v));
      }),
    );
  });

  test('createTimeline writes the keyframe values through the kernel', () => {
    const x = keyframes(vec3Interp, [{ value: [0, 0, 0] as Vec3 }, { at: 0.25, value: [4, 0, 0] as Vec3, ease: easings.quadOut }, { value: [4, 8, 2] as Vec3 }]);
    const s = keyframes(numberInterp, [{ value: 1 }, { value: 3, ease: easings.backOut }, { value: 2 }]);
    const tl = createTimeline();
    const o = { x: NaN, y: NaN, z: NaN, s: NaN };
    tl.add(x, o, ['x', 'y', 'z'], { start: 1, duration: 2 });
    tl.add(s, o, 's', { start: 1, duration: 2 });
    for (const t of [0, 1.2, 1.5, 2, 2.9, 3, 4]) {
      tl.seek(t);
      const u = Math.min(1, Math.max(0, (t - 1) / 2));
      expect([o.x, o.y, o.z]).toEqual(frames(x, [u]).at(0));
      expect(o.s).toBe(frames(s, [u]).at(0));
    }
  });
});

describe('bad input throws at construction, naming the function and the value', () => {
  it.each([
    [[{ value: 0 }], /^keyframes: needs at least 2 keyframes/],
    [[{ value: 0 }, { at: 0.5, value: 1 }, { at: 0.4, value: 2 }, { value: 3 }], /^keyframes: offsets must not decrease, but keyframe 2 has 0\.4 after 0\.5/],
    [[{ value: 0 }, { at: 1.5, value: 1 }], /^keyframes: keyframe 1's offset must be a number in \[0, 1\], got 1\.5/],
    [[{ value: 0 }, { at: NaN, value: 1 }], /got NaN/],
    [[{ at: 0.2, value: 0 }, { value: 1 }], /^keyframes: the first keyframe's offset must be 0, got 0\.2/],
    [[{ value: 0 }, { at: 0.8, value: 1 }], /^keyframes: the last keyframe's offset must be 1, got 0\.8/],
    [[{ value: 0 }, 3], /^keyframes: keyframe 1 must be an object/],
    [[{ value: 0, ease: 'ease-in' }, { value: 1 }], /^keyframes: keyframe 0's ease must be a function, got "ease-in"/],
  ])('%j', (kf, message) => {
    expect(() => keyframes(numberInterp, kf as Keyframe<number>[])).toThrow(message);
  });

  it('a missing dictionary or a non-array', () => {
    expect(() => keyframes(null as unknown as Interp<number>, [{ value: 0 }, { value: 1 }])).toThrow(TypeError);
    expect(() => keyframes(numberInterp, 'abc' as unknown as Keyframe<number>[])).toThrow(/^keyframes: frames must be an array/);
  });
});
