/**
 * Stagger: start delays for `count` items, as GSAP's stagger object computes them
 * (`gsap.utils.distribute`): each item's distance from the origin (`from`), normalised to [0, 1]
 * over the items, optionally eased, times the total spread.
 *
 * - Spread: `amount` is the total (the farthest item starts `amount` after the nearest);
 *   `each` is per step, so the total is `each * (count - 1)` in a row and
 *   `each * max(rows, cols)` on a grid (GSAP's rule; `axis` 'x' or 'y' uses cols or rows).
 * - `from`: `'start'` (default), `'center'`, `'end'`, `'edges'` (the ends first, the centre last),
 *   an item index (row-major on a grid), or a grid cell `{ row, col }`.
 * - `grid: [rows, cols]`: distances are Euclidean in cells (or along one `axis`).
 * - `ease`: applied to the normalised distance (inverted for `'edges'`, as GSAP does).
 *
 * Laws (property-tested against `gsap.utils.distribute` in `tests/unit/motion/stagger.test.ts`):
 * the nearest item gets 0 (plus `base`), the farthest the whole spread; delays depend only on
 * distance, so items equally far from the origin share a delay; `from: 'start'` with `each`
 * gives `i * each`; `'end'` mirrors `'start'`.
 *
 * Differences from GSAP: no `'random'` (not a pure function of the index) and no `grid: 'auto'`
 * (it measures the DOM); GSAP rounds to 1e-7, Kinema does not; giving both `each` and `amount`
 * is an error (GSAP silently takes `amount`).
 * @module
 */
import { checkFinite, checkFunction, checkInteger, show } from '../errors.js';
import type { Easing } from '../stream/ease.js';

/** Options of {@link stagger} (GSAP's stagger object). */
export interface StaggerOptions {
  /** Seconds between neighbours (give this or `amount`). */
  readonly each?: number;
  /** Total spread in seconds, shared among the items (give this or `each`). */
  readonly amount?: number;
  /** Where the stagger starts: an end, the centre, the edges, an index or a grid cell (default `'start'`). */
  readonly from?: 'start' | 'center' | 'end' | 'edges' | number | { readonly row: number; readonly col: number };
  /** Lay the items out row-major on `[rows, cols]`. */
  readonly grid?: readonly [number, number];
  /** On a grid, measure distance along one axis only ('x': columns, 'y': rows). */
  readonly axis?: 'x' | 'y';
  /** Eases the normalised distance (0 nearest, 1 farthest). */
  readonly ease?: Easing;
  /** Added to every delay (GSAP's `base`, default 0). */
  readonly base?: number;
}

/**
 * Start delays (seconds) for `count` items, as GSAP's stagger object computes them (see the
 * module notes). Use them as clip offsets, `score` positions or `createTimeline` starts.
 * @example
 * stagger(5, { each: 0.1 }); // [0, 0.1, 0.2, 0.30000000000000004, 0.4]
 * stagger(5, { each: 0.1, from: 'center' }); // [0.4, 0.2, 0, 0.2, 0.4]
 * stagger(4, { amount: 1, from: 'end' }); // [1, 0.6666666666666666, 0.3333333333333333, 0]
 * stagger(9, { each: 1, grid: [3, 3], from: 'center' }).map((d) => Math.round(d * 1000) / 1000); // [3, 2.121, 3, 2.121, 0, 2.121, 3, 2.121, 3]
 */
export function stagger(count: number, options: StaggerOptions): number[] {
  const fn = 'stagger';
  checkInteger(fn, 'count', count, 0);
  if (typeof options !== 'object' || options === null) throw new TypeError(`${fn}: options must be an object ({ each } or { amount }, …), got ${show(options)}`);
  const { each, amount, grid, axis, ease } = options;
  const from = options.from ?? 'start';
  const base = options.base ?? 0;
  checkFinite(fn, 'options.base', base);
  if (each !== undefined && amount !== undefined) throw new RangeError(`${fn}: give options.each or options.amount, not both (got ${show({ each, amount })})`);
  if (each === undefined && amount === undefined) throw new RangeError(`${fn}: give options.each (per step) or options.amount (total)`);
  if (each !== undefined) checkFinite(fn, 'options.each', each);
  if (amount !== undefined) checkFinite(fn, 'options.amount', amount);
  if (ease !== undefined) checkFunction(fn, 'options.ease', ease);
  if (axis !== undefined && axis !== 'x' && axis !== 'y') throw new RangeError(`${fn}: options.axis must be 'x' or 'y', got ${show(axis)}`);
  let rows = 1, cols = Infinity;
  if (grid !== undefined) {
    if (!Array.isArray(grid) || grid.length !== 2) throw new TypeError(`${fn}: options.grid must be [rows, cols], got ${show(grid)}`);
    checkInteger(fn, 'options.grid rows', grid[0], 1);
    checkInteger(fn, 'options.grid cols', grid[1], 1);
    [rows, cols] = grid;
  }
  // GSAP's origin: ratios for the named positions (ratio * extent - 0.5), a cell for an index.
  let ox: number, oy: number;
  const ratio = from === 'start' ? 0 : from === 'center' || from === 'edges' ? 0.5 : from === 'end' ? 1 : NaN;
  if (!Number.isNaN(ratio)) {
    ox = Math.min(cols, count) * ratio - 0.5;
    oy = grid === undefined ? 0 : (count * ratio) / cols - 0.5;
  } else if (typeof from === 'number') {
    checkInteger(fn, 'options.from', from, 0);
    if (from >= Math.max(1, count)) throw new RangeError(`${fn}: options.from must be an index below ${count}, got ${show(from)}`);
    ox = grid === undefined ? from : from % cols;
    oy = grid === undefined ? 0 : Math.floor(from / cols);
  } else if (typeof from === 'object' && from !== null && grid !== undefined) {
    checkInteger(fn, 'options.from.row', from.row, 0);
    checkInteger(fn, 'options.from.col', from.col, 0);
    if (from.row >= rows || from.col >= cols) throw new RangeError(`${fn}: options.from must be a cell of the ${rows} x ${cols} grid, got ${show(from)}`);
    ox = from.col;
    oy = from.row;
  } else {
    throw new RangeError(
      `${fn}: options.from must be 'start', 'center', 'end', 'edges', an index${grid === undefined ? '' : ' or a cell { row, col }'}, got ${show(from)}${typeof from === 'object' && grid === undefined ? ' (a cell needs options.grid)' : ''}`,
    );
  }
  const d = new Array<number>(count);
  let min = Infinity, max = -Infinity;
  for (let j = 0; j < count; j++) {
    const x = (grid === undefined ? j : j % cols) - ox;
    const y = oy - (grid === undefined ? 0 : Math.floor(j / cols));
    const v = axis === undefined ? Math.sqrt(x * x + y * y) : Math.abs(axis === 'y' ? y : x);
    d[j] = v;
    if (v > max) max = v;
    if (v < min) min = v;
  }
  const range = max - min;
  const steps = cols > count ? count - 1 : axis === undefined ? Math.max(cols, count / cols) : axis === 'y' ? count / cols : cols;
  let total = amount ?? (each as number) * steps;
  if (from === 'edges') total = -total;
  const b = total < 0 ? base - total : base;
  const e = ease !== undefined && total < 0 ? (t: number) => 1 - ease(1 - t) : ease;
  return d.map((v) => {
    const u = (v - min) / range || 0;
    return b + (e !== undefined ? e(u) : u) * total;
  });
}
