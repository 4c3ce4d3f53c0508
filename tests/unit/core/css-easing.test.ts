/**
 * `cssEasing` (CSS `<easing-function>` text) and `linearEasing` (typed CSS `linear()`): the
 * parser's accept/reject table (each rejection names the text, the character and the token), the
 * keywords as their definitions, CSS syntax (case, whitespace, comments, escapes, number forms),
 * the css-easing-2 examples and canonicalisation of `linear()`, and its laws against an
 * independent reference: through its points, piecewise linear, right-continuous at jumps,
 * extended along its first and last two points, finite for finite input.
 * The same forms are held against Chromium in tests/e2e/css-easing.test.ts.
 */
import { describe, expect, test } from 'vitest';
import fc from 'fast-check';
import { cssEasing, cubicBezierEasing, easings, linearEasing, steps, type Easing, type LinearStop } from '@kinema/core';
import { close, expectRangeError } from './helpers.js';

/** Inputs inside and outside [0, 1], step boundaries included. */
const probes = [-2, -0.5, -0.1, 0, 1e-9, 0.1, 0.25, 0.3, 1 / 3, 0.5, 0.6, 2 / 3, 0.75, 0.9, 1 - 1e-9, 1, 1.1, 1.5, 3];

function expectSame(got: Easing, want: Easing, label: string): void {
  for (const t of probes) expect(close(got(t), want(t), 1e-12), `${label} at ${t}: ${got(t)} vs ${want(t)}`).toBe(true);
}

describe('cssEasing: what it accepts', () => {
  const table: readonly (readonly [string, Easing])[] = [
    ['linear', (t) => t],
    ['ease', cubicBezierEasing(0.25, 0.1, 0.25, 1)],
    ['ease-in', cubicBezierEasing(0.42, 0, 1, 1)],
    ['ease-out', cubicBezierEasing(0, 0, 0.58, 1)],
    ['ease-in-out', cubicBezierEasing(0.42, 0, 0.58, 1)],
    ['step-start', steps(1, 'jump-start')],
    ['step-end', steps(1, 'jump-end')],
    ['EASE-In-Out', cubicBezierEasing(0.42, 0, 0.58, 1)],
    ['  ease\n\t', cubicBezierEasing(0.25, 0.1, 0.25, 1)],
    ['/* a */ ease /* b */', cubicBezierEasing(0.25, 0.1, 0.25, 1)],
    ['\\65 ase', cubicBezierEasing(0.25, 0.1, 0.25, 1)],
    ['e\\61 se-in', cubicBezierEasing(0.42, 0, 1, 1)],
    ['cubic-bezier(0.1, 0.7, 1.0, 0.1)', cubicBezierEasing(0.1, 0.7, 1, 0.1)],
    ['cubic-bezier(.5, 1e-1, +0.5, -1E+1)', cubicBezierEasing(0.5, 0.1, 0.5, -10)],
    ['Cubic-Bezier( 0 ,0, 1 ,1 )', cubicBezierEasing(0, 0, 1, 1)],
    ['cubic-bezier(0,1.5,1,1.5)', cubicBezierEasing(0, 1.5, 1, 1.5)],
    ['cubic-bezier(0, 0, 1, 1', cubicBezierEasing(0, 0, 1, 1)],
    ['cubic-bezier(0.3,2.1,0.7,-1.2)/**/', cubicBezierEasing(0.3, 2.1, 0.7, -1.2)],
    ['steps(4)', steps(4)],
    ['steps(+3)', steps(3)],
    ['steps(4, jump-start)', steps(4, 'jump-start')],
    ['steps(4,jump-end)', steps(4, 'jump-end')],
    ['steps(4, jump-none)', steps(4, 'jump-none')],
    ['steps(4, jump-both)', steps(4, 'jump-both')],
    ['steps(4, start)', steps(4, 'start')],
    ['steps(4, end)', steps(4, 'end')],
    ['STEPS(2, JUMP-NONE)', steps(2, 'jump-none')],
    ['steps(1, jump-both)', steps(1, 'jump-both')],
    ['linear(0, 1)', (t) => t],
    ['linear(0, 0.25 75%, 1)', linearEasing([0, { value: 0.25, at: 0.75 }, 1])],
    ['linear(0 20% 50%, 1)', linearEasing([{ value: 0, at: [0.2, 0.5] }, 1])],
    ['linear(20% 30% 0, 1)', linearEasing([{ value: 0, at: [0.2, 0.3] }, 1])],
    ['linear(20% 0, 1)', linearEasing([{ value: 0, at: 0.2 }, 1])],
    ['linear(0 -10%, 1 120%)', linearEasing([{ value: 0, at: -0.1 }, { value: 1, at: 1.2 }])],
    ['linear(0,.5,1', linearEasing([0, 0.5, 1])],
  ];
  test.each(table.map(([text, e]) => [text, e] as const))('%j', (text, want) => {
    expectSame(cssEasing(text), want, text);
  });
});

describe('cssEasing: what it rejects, and where', () => {
  // [text, character position, token shown ('' for the end)]
  const table: readonly (readonly [string, number, string])[] = [
    ['cubic-bezier(2, 0, 0, 1)', 13, '"2"'],
    ['cubic-bezier(0, 0, -0.1, 1)', 19, '"-0.1"'],
    ['steps(0)', 6, '"0"'],
    ['steps(1, jump-none)', 6, '"1"'],
    ['linear()', 7, '")"'],
    ['linear(0.5)', 10, '")"'],
    ['linear(0 50%)', 12, '")"'],
    ['', 0, 'the end'],
    ['   ', 3, 'the end'],
    ['bounce', 0, '"bounce"'],
    ['ease ease', 5, '"ease"'],
    ['ease,', 4, '","'],
    ['cubic-bezier (0, 0, 1, 1)', 13, '"("'],
    ['cubic-bezier(0, 0, 1)', 20, '")"'],
    ['cubic-bezier(0, 0, 1, 1, 1)', 23, '","'],
    ['cubic-bezier(0 0 1 1)', 15, '"0"'],
    ['cubic-bezier(1., 0, 1, 1)', 14, '"."'],
    ['cubic-bezier(0, 0%, 1, 1)', 16, '"0%"'],
    ['cubic-bezier(0, 0, calc(0.5), 1)', 19, '"calc("'],
    ['cubic-bezier(0, 1e400, 1, 1)', 16, '"1e400"'],
    ['steps(2.0)', 6, '"2.0"'],
    ['steps(1e1)', 6, '"1e1"'],
    ['steps(-1)', 6, '"-1"'],
    ['steps(3px)', 6, '"3px"'],
    ['steps(3, middle)', 9, '"middle"'],
    ['steps(3, jump-start, )', 19, '","'],
    ['steps(3,)', 8, '")"'],
    ['linear(0,,1)', 9, '","'],
    ['linear(0, 1,)', 12, '")"'],
    ['linear(0 20% 30% 40%, 1)', 17, '"40%"'],
    ['linear(20% 0 30%, 1)', 13, '"30%"'],
    ['linear(0 1, 1)', 9, '"1"'],
    ['linear(0%, 1)', 9, '","'],
    ['linear(0 1px, 1)', 9, '"1px"'],
    ['linear(0; 1)', 8, '";"'],
    ['bezier(0, 0, 1, 1)', 0, '"bezier("'],
  ];
  test.each(table.map(([text, at, token]) => [text, at, token] as const))('%j at character %i (%s)', (text, at, token) => {
    let caught: unknown;
    try {
      cssEasing(text);
    } catch (e) {
      caught = e;
    }
    expect(caught).toBeInstanceOf(RangeError);
    const message = (caught as Error).message;
    expect(message.startsWith(`cssEasing: ${JSON.stringify(text)} is not a CSS easing function: at character ${at} (${token}):`), message).toBe(true);
  });
  test('a non-string throws a TypeError naming cssEasing', () => {
    expect(() => cssEasing(42 as unknown as string)).toThrow(TypeError);
    expect(() => cssEasing(42 as unknown as string)).toThrow(/^cssEasing: text must be a string, got 42/);
  });
  test('messages say why', () => {
    expect(() => cssEasing('cubic-bezier(2, 0, 0, 1)')).toThrow(/x1 must be in \[0, 1\], got 2/);
    expect(() => cssEasing('steps(0)')).toThrow(/at least 1/);
    expect(() => cssEasing('steps(1, jump-none)')).toThrow(/jump-none\) needs n >= 2/);
    expect(() => cssEasing('linear()')).toThrow(/at least two stops/);
    expect(() => cssEasing('steps(2.0)')).toThrow(/must be an integer/);
  });
});

describe('cssEasing: CSS syntax', () => {
  const spacing = fc.constantFrom('', ' ', '\n', '\t ', '/* x */', ' /**/ ');
  test('whitespace and comments between tokens do not change the function', () => {
    const forms = [
      ['cubic-bezier(', '0.3', ',', '1.4', ',', '.6', ',', '-0.2', ')'],
      ['steps(', '5', ',', 'jump-both', ')'],
      ['linear(', '0', ',', '0.3', '40%', ',', '0.9', '50%', '60%', ',', '70%', '0.95', ',', '1', ')'],
    ];
    for (const tokens of forms) {
      const want = cssEasing(tokens.join(' '));
      fc.assert(
        fc.property(fc.array(spacing, { minLength: tokens.length + 1, maxLength: tokens.length + 1 }), (gaps) => {
          // Numbers and percentages need a separator between them; nothing may split "name(".
          const text = tokens.reduce((acc, tok, k) => {
            const gap = gaps[k] ?? '';
            const needs = k > 0 && /[\d%]$/.test(tokens[k - 1] ?? '') && /^[\d.+-]/.test(tok);
            return acc + (needs && gap === '' ? ' ' : gap) + tok;
          }, '') + (gaps[tokens.length] ?? '');
          const got = cssEasing(text);
          return probes.every((t) => Object.is(got(t), want(t)));
        }),
        { numRuns: 50 },
      );
    }
  });
  test('number forms: .5, +0.5, 5e-1, 50E-2, 0.50 are one number', () => {
    const want = cubicBezierEasing(0.5, 0.5, 0.5, 0.5);
    for (const n of ['.5', '+0.5', '5e-1', '50E-2', '0.50', '+.5', '0.05e+1']) expectSame(cssEasing(`cubic-bezier(${n}, ${n}, ${n}, ${n})`), want, n);
  });
});

describe('linear() per css-easing-2', () => {
  test('linear(0, 0.25 75%, 1): the spec example', () => {
    const e = cssEasing('linear(0, 0.25 75%, 1)');
    expect([0, 0.375, 0.75, 0.875, 1].map(e)).toEqual([0, 0.125, 0.25, 0.625, 1]);
    expect(e(-0.75)).toBe(-0.25);
    expect(e(1.25)).toBe(1.75);
  });
  test('missing inputs are spread evenly between their neighbours', () => {
    const e = cssEasing('linear(0, 0.1, 0.4, 0.5 50%, 0.6, 1)');
    // 0.1 at 1/6, 0.4 at 2/6, 0.5 at 1/2, 0.6 at 3/4, 1 at 1.
    expect(close(e(1 / 6), 0.1)).toBe(true);
    expect(close(e(2 / 6), 0.4)).toBe(true);
    expect(e(0.5)).toBe(0.5);
    expect(e(0.75)).toBe(0.6);
    expect(close(e(0.625), 0.55)).toBe(true);
  });
  test('an input below an earlier one is raised to it (a jump), and the later point wins there', () => {
    const e = cssEasing('linear(0, 1 50%, 0 20%, 1)');
    // Points (0, 0), (0.5, 1), (0.5, 0), (1, 1).
    expect(e(0.25)).toBe(0.5);
    expect(e(0.5 - 1e-12) > 0.99).toBe(true);
    expect(e(0.5)).toBe(0);
    expect(e(0.75)).toBe(0.5);
    const jump = cssEasing('linear(0 0% 50%, 1 50% 100%)');
    expect([0, 0.49, 0.5, 1, 1.5, -1].map(jump)).toEqual([0, 0, 1, 1, 1, 0]);
  });
  test('two percentages make a flat run; the last stop defaults to max(1, largest input)', () => {
    const e = cssEasing('linear(0, 0.5 25% 75%, 1)');
    expect([0.125, 0.25, 0.5, 0.75, 0.875].map(e)).toEqual([0.25, 0.5, 0.5, 0.5, 0.75]);
    const late = cssEasing('linear(0, 0.5 150%, 1)');
    // The last stop sits at 1.5, like the one before it: a jump there.
    expect(late(0.75)).toBe(0.25);
    expect(late(1.5)).toBe(1);
    expect(late(2)).toBe(1);
  });
  test('outside the first and last inputs: along the first and last two points', () => {
    const e = cssEasing('linear(0.2 10%, 0.4 30%, 0.9 80%, 1 90%)');
    expect(close(e(0), 0.1)).toBe(true);
    expect(close(e(-1), -0.9)).toBe(true);
    expect(close(e(1), 1.1)).toBe(true);
    expect(close(e(2), 2.1)).toBe(true);
  });

  /** Independent reference: the canonical points, then a linear scan per input. */
  function reference(stops: readonly LinearStop[]): (t: number) => number {
    const pts: { x: number | null; y: number }[] = [];
    let largest = -Infinity;
    stops.forEach((s, k) => {
      const value = typeof s === 'number' ? s : s.value;
      const at = typeof s === 'number' || s.at === undefined ? [] : typeof s.at === 'number' ? [s.at] : [...s.at];
      if (at.length) for (const x of at) pts.push({ x: (largest = Math.max(largest, x)), y: value });
      else if (k === 0) pts.push({ x: (largest = 0), y: value });
      else if (k === stops.length - 1) pts.push({ x: (largest = Math.max(1, largest)), y: value });
      else pts.push({ x: null, y: value });
    });
    for (let i = 0; i < pts.length; i++) {
      if (pts[i]!.x !== null) continue;
      let j = i;
      while (pts[j]!.x === null) j++;
      const a = pts[i - 1]!.x!, b = pts[j]!.x!;
      for (let k = i; k < j; k++) pts[k]!.x = a + ((b - a) * (k - i + 1)) / (j - i + 1);
    }
    return (t) => {
      let ia = 0;
      for (let i = 0; i < pts.length; i++) if (pts[i]!.x! <= t) ia = i;
      if (ia === pts.length - 1) ia--;
      const A = pts[ia]!, B = pts[ia + 1]!;
      if (A.x === B.x) return B.y;
      // In exact arithmetic a flat segment is flat however short (no Infinity * 0), and the
      // value saturates at ±MAX_VALUE as the easing's contract says.
      if (A.y === B.y) return A.y;
      const v = A.y + ((t - A.x!) / (B.x! - A.x!)) * (B.y - A.y);
      return Math.min(Number.MAX_VALUE, Math.max(-Number.MAX_VALUE, v));
    };
  }
  const value = fc.double({ min: -2, max: 3, noNaN: true });
  const input = fc.double({ min: -0.5, max: 1.5, noNaN: true });
  const stop: fc.Arbitrary<LinearStop> = fc.oneof(
    value,
    fc.record({ value, at: input }),
    fc.record({ value, at: fc.tuple(input, input) }),
  );
  const stopsArb = fc.array(stop, { minLength: 2, maxLength: 8 });
  const t = fc.oneof(fc.double({ min: -3, max: 4, noNaN: true }), fc.constantFrom(0, 0.5, 1));

  test('equals the spec algorithm (an independent scan) everywhere', () => {
    fc.assert(
      fc.property(stopsArb, t, (stops, x) => {
        const got = linearEasing(stops)(x);
        const want = reference(stops)(x);
        return close(got, want, 1e-9);
      }),
      { numRuns: 2000 },
    );
  });
  test('the text form and the typed form agree', () => {
    const css = (s: LinearStop): string =>
      typeof s === 'number' ? String(s) : `${s.value}${s.at === undefined ? '' : typeof s.at === 'number' ? ` ${s.at * 100}%` : ` ${s.at[0] * 100}% ${s.at[1] * 100}%`}`;
    // The text holds each input as a percentage: x * 100, printed exactly (String round-trips),
    // read back and divided by 100, which can move x by an ulp. Near two almost equal inputs the
    // slope between them has a relative error of about 2 ulp / (their gap), unbounded as the gap
    // shrinks (seen: inputs 3.6e-12 apart, 1.2e-9 apart in value at t = 0), so no tolerance
    // against `linearEasing(stops)` is right. The parser's claim is exact instead: the text form
    // is `linearEasing` of the inputs as the text holds them (equal as numbers: "-0" prints "0").
    const asText = (s: LinearStop): LinearStop =>
      typeof s === 'number' || s.at === undefined
        ? s
        : { value: s.value, at: typeof s.at === 'number' ? (s.at * 100) / 100 : [(s.at[0] * 100) / 100, (s.at[1] * 100) / 100] };
    fc.assert(
      fc.property(stopsArb, t, (stops, x) => cssEasing(`linear(${stops.map(css).join(', ')})`)(x) === linearEasing(stops.map(asText))(x)),
      { numRuns: 500 },
    );
    // Away from near-coincident inputs the ulp does not show.
    expect(close(cssEasing('linear(0, 0.3 30%, 1 70%)')(0.5), linearEasing([0, { value: 0.3, at: 0.3 }, { value: 1, at: 0.7 }])(0.5), 1e-15)).toBe(true);
  });
  test('finite for every finite input, saturating at ±MAX_VALUE', () => {
    fc.assert(
      fc.property(stopsArb, fc.double({ noNaN: true, noDefaultInfinity: true }), (stops, x) => Number.isFinite(linearEasing(stops)(x))),
      { numRuns: 1000 },
    );
    expect(linearEasing([0, 1])(Number.MAX_VALUE)).toBe(Number.MAX_VALUE);
    expect(linearEasing([0, { value: 1, at: 1e-300 }])(1e300)).toBe(Number.MAX_VALUE);
  });
  test('passes through every point with a distinct input, and is continuous between jumps', () => {
    fc.assert(
      fc.property(fc.array(fc.tuple(value, fc.double({ min: 0.01, max: 1, noNaN: true })), { minLength: 2, maxLength: 6 }), (raw) => {
        // Strictly increasing inputs.
        let x = -0.5;
        const stops = raw.map(([v, gap]) => ({ value: v, at: (x += gap) }));
        const e = linearEasing(stops);
        return stops.every((s) => close(e(s.at), s.value, 1e-9)) && stops.every((s) => close(e(s.at - 1e-10), s.value, 1e-6));
      }),
    );
  });
});

describe('linearEasing: bad stops, bad input', () => {
  test('throws a RangeError naming linearEasing and the stop', () => {
    expectRangeError(() => linearEasing([]), 'linearEasing', '[]');
    expectRangeError(() => linearEasing([0.5]), 'linearEasing', '[0.5]');
    expectRangeError(() => linearEasing([0, NaN]), 'linearEasing', 'stop 1');
    expectRangeError(() => linearEasing([0, { value: 1, at: Infinity }]), 'linearEasing', 'Infinity');
    expectRangeError(() => linearEasing([0, { value: 1, at: [0.5] as unknown as [number, number] }]), 'linearEasing', 'stop 1');
    expectRangeError(() => linearEasing([0, { value: 'a' as unknown as number }]), 'linearEasing', '"a"');
    expectRangeError(() => linearEasing([0, null as unknown as number]), 'linearEasing', 'null');
    expect(() => linearEasing('0, 1' as unknown as LinearStop[])).toThrow(TypeError);
  });
  test('NaN input throws a RangeError naming the easing', () => {
    expectRangeError(() => linearEasing([0, 1])(NaN), 'linearEasing', 'NaN');
    expectRangeError(() => cssEasing('linear(0, 0.5, 1)')(NaN), 'cssEasing("linear(0, 0.5, 1)")', 'NaN');
    expectRangeError(() => cssEasing('ease')(NaN), 'cubicBezierEasing', 'NaN');
    expectRangeError(() => cssEasing('steps(3)')(NaN), 'steps(3, end)', 'NaN');
  });
});

describe('the examples of the docs', () => {
  test('cssEasing', () => {
    expect(cssEasing('ease-in-out')(0.5)).toBe(0.5);
    expect(cssEasing('steps(4, jump-both)')(0.5)).toBe(0.6);
    expect(cssEasing('linear(0, 0.25 75%, 1)')(0.875)).toBe(0.625);
    expect(cssEasing('cubic-bezier(0.25, 0.1, 0.25, 1)')(-1)).toBe(-0.4);
    expect(cssEasing('STEP-END')(0.99)).toBe(0);
  });
  test('linearEasing', () => {
    const e = linearEasing([0, { value: 0.25, at: 0.75 }, 1]);
    expect(e(0.375)).toBe(0.125);
    expect(e(0.875)).toBe(0.625);
    expect(e(2)).toBe(4);
    expect(linearEasing([0, { value: 1, at: [0.5, 0.5] }, 1])(0.5)).toBe(1);
  });
  test('the named easings are untouched inside [0, 1] by cssEasing', () => {
    expect(cssEasing('linear')(0.3)).toBe(easings.linear(0.3));
  });
});
