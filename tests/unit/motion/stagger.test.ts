/**
 * `stagger` against GSAP 3's own `gsap.utils.distribute` (what a stagger object compiles to):
 * `each` and `amount`, every `from` Kinema accepts, grids with and without an axis, eases, base.
 * GSAP rounds to 1e-7, so values agree to 1e-6.
 */
import { afterAll, describe, expect, it, test } from 'vitest';
import fc from 'fast-check';
import { gsap } from 'gsap';
import { clip, easings, linear, numberInterp, offset, stagger, type Easing, type StaggerOptions } from '@kinema/core';

afterAll(() => {
  gsap.ticker.sleep();
});

/** GSAP ease names and the Kinema easings that are the same functions. */
const EASES: readonly [string, Easing][] = [
  ['power1.in', easings.quadIn],
  ['power2.out', easings.cubicOut],
  ['sine.inOut', easings.sineInOut],
  ['circ.in', easings.circIn],
];

function gsapDelays(count: number, vars: Record<string, unknown>): number[] {
  const f = gsap.utils.distribute(vars as gsap.utils.DistributeConfig) as (i: number, target: unknown, list: unknown[]) => number;
  const list = Array.from({ length: count }, () => ({}));
  return list.map((t, i) => f(i, t, list));
}

const spec = fc
  .record({
    count: fc.integer({ min: 1, max: 30 }),
    spread: fc.oneof(fc.record({ each: fc.double({ min: 0.01, max: 2, noNaN: true }) }), fc.record({ amount: fc.double({ min: 0.01, max: 5, noNaN: true }) })),
    grid: fc.option(fc.tuple(fc.integer({ min: 1, max: 6 }), fc.integer({ min: 1, max: 6 })), { nil: undefined }),
    fromKind: fc.constantFrom('start', 'center', 'end', 'edges', 'index', 'cell'),
    fromPick: fc.nat(),
    axis: fc.option(fc.constantFrom('x' as const, 'y' as const), { nil: undefined }),
    ease: fc.option(fc.integer({ min: 0, max: EASES.length - 1 }), { nil: undefined }),
    base: fc.option(fc.double({ min: -1, max: 1, noNaN: true }), { nil: undefined }),
  })
  .map((r) => {
    // On a grid, the items fill it (as in a real grid of elements).
    const count = r.grid ? r.grid[0] * r.grid[1] : r.count;
    return { ...r, count };
  });

describe('stagger equals gsap.utils.distribute', () => {
  test('random stagger objects (1e-6)', () => {
    fc.assert(
      fc.property(spec, (r) => {
        const opts: { -readonly [K in keyof StaggerOptions]: StaggerOptions[K] } = { ...r.spread };
        const vars: Record<string, unknown> = { ...r.spread };
        if (r.grid) {
          opts.grid = r.grid;
          vars.grid = r.grid;
          if (r.axis) {
            opts.axis = r.axis;
            vars.axis = r.axis;
          }
        }
        if (r.fromKind === 'index' || (r.fromKind === 'cell' && !r.grid)) {
          const i = r.fromPick % r.count;
          opts.from = i;
          vars.from = i;
        } else if (r.fromKind === 'cell' && r.grid) {
          const row = r.fromPick % r.grid[0], col = Math.floor(r.fromPick / r.grid[0]) % r.grid[1];
          opts.from = { row, col };
          vars.from = row * r.grid[1] + col; // GSAP's index of that cell
        } else {
          opts.from = r.fromKind as 'start';
          vars.from = r.fromKind;
        }
        if (r.ease !== undefined) {
          opts.ease = EASES[r.ease]![1];
          vars.ease = EASES[r.ease]![0];
        }
        if (r.base !== undefined) {
          opts.base = r.base;
          vars.base = r.base;
        }
        const ours = stagger(r.count, opts);
        const theirs = gsapDelays(r.count, vars);
        expect(ours.length).toBe(r.count);
        ours.forEach((v, i) => expect(Math.abs(v - theirs[i]!)).toBeLessThanOrEqual(1e-6));
      }),
      { numRuns: 400 },
    );
  });
});

describe('laws', () => {
  test("from 'start' with each is i * each; 'end' mirrors 'start'; the nearest gets base, the farthest base + spread", () => {
    fc.assert(
      fc.property(fc.integer({ min: 3, max: 40 }), fc.double({ min: 0.01, max: 2, noNaN: true }), (n, each) => {
        const s = stagger(n, { each });
        const e = stagger(n, { each, from: 'end' });
        s.forEach((v, i) => {
          expect(v).toBeCloseTo(i * each, 9);
          expect(e[n - 1 - i]).toBeCloseTo(v, 9);
        });
        const c = stagger(n, { amount: 1, from: 'center', base: 0.5 });
        expect(Math.min(...c)).toBeCloseTo(0.5, 12);
        expect(Math.max(...c)).toBeCloseTo(1.5, 12);
      }),
    );
  });

  it('items equally far from the origin share a delay (grid, from a cell)', () => {
    const d = stagger(25, { each: 0.1, grid: [5, 5], from: { row: 2, col: 2 } });
    expect(d[12]).toBe(0);
    expect(d[7]).toBe(d[11]);
    expect(d[11]).toBe(d[13]);
    expect(d[13]).toBe(d[17]);
    expect(d[0]).toBe(d[24]);
  });

  it('delays place clips (offset) for a staggered group', () => {
    const delays = stagger(4, { each: 0.25 });
    const group = delays.map((s) => offset(clip(linear(numberInterp, 0, 1), 1), s));
    expect(group.map((c) => c.duration)).toEqual([1, 1.25, 1.5, 1.75]);
    expect(group.map((c) => c.point(0.5))).toEqual([0.5, 0.25, 0, 0]);
  });

  it('bad input', () => {
    expect(() => stagger(3, {})).toThrow(/^stagger: give options.each \(per step\) or options.amount/);
    expect(() => stagger(3, { each: 1, amount: 2 })).toThrow(/^stagger: give options.each or options.amount, not both/);
    expect(() => stagger(3, { each: 1, from: 3 })).toThrow(/^stagger: options.from must be an index below 3, got 3/);
    expect(() => stagger(3, { each: 1, from: { row: 0, col: 0 } })).toThrow(/a cell needs options.grid/);
    expect(() => stagger(4, { each: 1, grid: [2, 2], from: { row: 2, col: 0 } })).toThrow(/^stagger: options.from must be a cell of the 2 x 2 grid/);
    expect(() => stagger(-1, { each: 1 })).toThrow(/^stagger: count must be an integer >= 0, got -1/);
    expect(() => stagger(3, { each: Number.NaN })).toThrow(/^stagger: options.each must be a finite number, got NaN/);
    expect(() => stagger(3, { each: 1, from: 'random' as 'start' })).toThrow(/^stagger: options.from must be 'start'/);
  });
});
