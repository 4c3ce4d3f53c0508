/**
 * `score()`: GSAP's position vocabulary compiled to typed tracks. The start times and labels are
 * held against a real `gsap.timeline()` (GSAP 3.15.1, a devDependency) fed the same adds and
 * labels; the built score against `track` with those starts.
 */
import { afterAll, describe, expect, it, test } from 'vitest';
import fc from 'fast-check';
import { gsap } from 'gsap';
import { clip, constant, keyframes, label, linear, numberInterp, sample, score, sequence, track, type Clip, type ScoreBuilder } from '@kinema/core';

afterAll(() => {
  gsap.ticker.sleep();
});

type Op = { kind: 'add'; track: 'a' | 'b' | 'c'; d: number; pos: string | number | undefined } | { kind: 'label'; name: string; pos: string | number | undefined };

const names = ['intro', 'hit', 'out'];
const amount = fc.integer({ min: 0, max: 12 }).map((k) => k / 4);
const percent = fc.constantFrom(25, 50, 100, 150);
const position: fc.Arbitrary<string | number | undefined> = fc.oneof(
  fc.constant(undefined),
  amount,
  amount.map((a) => String(a)),
  amount.map((a) => `+=${a}`),
  amount.map((a) => `-=${a}`),
  fc.constantFrom('<', '>'),
  amount.map((a) => `<${a}`),
  amount.map((a) => `>-${a}`),
  amount.map((a) => `<+=${a}`),
  amount.map((a) => `>-=${a}`),
  percent.map((p) => `<${p}%`),
  percent.map((p) => `>-${p}%`),
  percent.map((p) => `<+=${p}%`),
  percent.map((p) => `+=${p}%`),
  percent.map((p) => `-=${p}%`),
  fc.constantFrom(...names),
  fc.tuple(fc.constantFrom(...names), fc.constantFrom('+=', '-='), amount).map(([n, op, a]) => `${n}${op}${a}`),
  fc.tuple(fc.constantFrom(...names), fc.constantFrom('+=', '-='), percent).map(([n, op, p]) => `${n}${op}${p}%`),
);
const op: fc.Arbitrary<Op> = fc.oneof(
  { weight: 4, arbitrary: fc.record({ kind: fc.constant('add' as const), track: fc.constantFrom('a' as const, 'b' as const, 'c' as const), d: fc.integer({ min: 1, max: 8 }).map((k) => k / 4), pos: position }) },
  { weight: 1, arbitrary: fc.record({ kind: fc.constant('label' as const), name: fc.constantFrom(...names), pos: position }) },
);

describe('positions resolve as in a real gsap.timeline()', () => {
  test('start times and labels of random adds and labels agree with GSAP 3 (1e-6 s)', () => {
    fc.assert(
      fc.property(fc.array(op, { minLength: 1, maxLength: 14 }), (ops) => {
        const tl = gsap.timeline({ paused: true });
        let sb: ScoreBuilder<object> = score();
        const ours: number[] = [];
        const theirs: gsap.core.Animation[] = [];
        for (const o of ops) {
          if (o.kind === 'label') {
            if (typeof o.pos === 'string' && o.pos.includes('=') && o.pos.endsWith('%')) {
              // A percentage of the clip being added: a label has none (GSAP reads 25% as 25 s).
              expect(() => sb.label(o.name, o.pos)).toThrow(/^score.label: position .* is a percentage of the clip being added/);
              continue;
            }
            tl.addLabel(o.name, o.pos);
            sb = sb.label(o.name, o.pos);
            continue;
          }
          // A start below 0 is a RangeError in Kinema (GSAP shifts the other children): skip those.
          if (sb.resolve(o.pos, o.d) < 0) {
            expect(() => sb.add(o.track, clip(constant(0), o.d), o.pos)).toThrow(/^score.add: position .* resolves to -[\d.e-]+ s; starts must be >= 0/);
            continue;
          }
          sb = sb.add(o.track, clip(constant(0), o.d), o.pos) as ScoreBuilder<object>;
          ours.push(sb.resolve('<'));
          tl.to({ v: 0 }, { v: 1, duration: o.d }, o.pos);
          theirs.push(tl.recent() as gsap.core.Animation);
        }
        theirs.forEach((t, i) => expect(Math.abs(t.startTime() - (ours[i] as number))).toBeLessThanOrEqual(1e-6));
        const gl = tl.labels as Record<string, number>;
        expect(Object.keys(sb.labels).sort()).toEqual(Object.keys(gl).sort());
        for (const k of Object.keys(gl)) expect(Math.abs((sb.labels[k] as number) - (gl[k] as number))).toBeLessThanOrEqual(1e-6);
        expect(Math.abs(sb.duration - tl.duration())).toBeLessThanOrEqual(1e-6);
        tl.kill();
      }),
      { numRuns: 300 },
    );
  });

  it('the documented examples', () => {
    const c1 = clip(constant(0), 1);
    const c2 = clip(constant(0), 2);
    const s = score().add('a', c1).add('a', c2, '+=0.5').label('hit').add('b', c1, 'hit-=0.25').add('b', c1, '<').add('c', c2, '>-0.5').add('c', c1, 'later+=0.3');
    s.build().entries.forEach((e, i) => expect(e.start).toBeCloseTo([0, 1.5, 3.25, 3.25, 3.75, 6.05][i] as number, 12));
    expect(s.labels).toEqual({ hit: 3.5, later: 5.75 });
  });
});

describe('the built score', () => {
  const up = clip(linear(numberInterp, 0, 100), 1);
  const down = clip(linear(numberInterp, 100, 0), 1);
  const fade = clip(keyframes(numberInterp, [{ value: 1 }, { value: 0.2 }, { value: 0 }]), 0.5);
  const s = score().add('x', up).label('turn').add('x', down, 'turn+=0.5').add('opacity', fade, '<').build();

  it('compiles each track to track() with the resolved starts', () => {
    const x = s.track('x');
    const want = track([{ clip: up, start: 0 }, { clip: down, start: 1.5 }]);
    const ts = [-1, 0, 0.5, 1, 1.25, 1.5, 2, 2.5, 3];
    expect(sample(x, ts)).toEqual(sample(want, ts));
    expect(sample(s.track('opacity'), ts)).toEqual(sample(track([{ clip: fade, start: 1.5 }]), ts));
  });

  it('its value is one object per time with every track; its duration the latest end', () => {
    expect(s.duration).toBe(2.5);
    expect(s.tracks).toEqual(['x', 'opacity']);
    expect(s.point(1.75)).toEqual({ x: 75, opacity: 0.2 });
    expect(s.point(0.5)).toEqual({ x: 50, opacity: 1 });
    expect(s.labels).toEqual({ turn: 1 });
    // A score is a clip: it composes further.
    expect(sequence(s, s).duration).toBe(5);
    expect(sequence(s, s).point(2.5 + 1.75)).toEqual({ x: 75, opacity: 0.2 });
  });

  it('labels of nested clips are visible to positions', () => {
    const inner = label(sequence(up, down), 'peak', 1);
    const sc = score().add('x', inner).add('y', up, 'peak');
    expect(sc.resolve('peak')).toBe(1);
    expect(sc.build().entries[1]!.start).toBe(1);
  });

  it('bad input', () => {
    const b = score();
    expect(() => b.build()).toThrow(/^score.build: add at least one clip first/);
    expect(() => b.add('x', linear(numberInterp, 0, 1) as unknown as Clip<number>)).toThrow(/^score.add: the clip must be a clip/);
    expect(() => b.add('x', up, '<abc')).toThrow(/^score.add: cannot read the offset "abc" in position "<abc"/);
    expect(() => b.add('x', up, 'a*=2')).toThrow(/^score.add: cannot read position "a\*=2"/);
    expect(() => b.add('x', up, Number.POSITIVE_INFINITY)).toThrow(/^score.add: position must be a finite number/);
    expect(() => b.add('x', up, '-=1')).toThrow(/^score.add: position "-=1" resolves to -1 s/);
    expect(() => b.label('3')).toThrow(/^score.label: name must not be a number/);
    expect(() => s.track('nope' as 'x')).toThrow(/^score.track: no track named "nope"/);
  });
});
