/**
 * Depth and sharing figures of stream application (not part of `npm run bench`):
 *
 *   node --conditions=kinema-source --import tsx bench/depth.ts <shape> <depth> [n]
 *
 * builds `<shape>` nested `<depth>` times over a counting `linear(numberInterp, 0, 1)` leaf,
 * applies it to `baseWith(n)` (default 4, so 5 values) and reads frame 0. Prints one JSON line:
 * milliseconds to build, apply and read, the number of frames, and how many times the leaf's
 * `frames` ran. Shapes: `rock` (x = rock(x)), `seqself` (x = seq(x, x)), `seq` (x = seq(x, leaf),
 * a left fold), `seqr` (x = seq(leaf, x)), `map`, `repeat` (n = 1), `withBase` (identity),
 * `reverse`, `zip` (x = zip(x, leaf)), `zipl` (x = zip(leaf, x)), `ease` (identity easing).
 */
import { baseWith, ease, frames, linear, map, numberInterp, repeat, reverse, rock, seq, withBase, zip, type Stream } from '@kinema/core';

const shape = process.argv[2] ?? 'rock';
const depth = Number(process.argv[3] ?? 20);
const base = baseWith(Number(process.argv[4] ?? 4));
let leafCalls = 0;
const lin = linear(numberInterp, 0, 1);
const leaf: Stream<number> = { infinite: false, frames: (b) => (leafCalls++, lin.frames(b)) };
const num = (x: Stream<unknown>): Stream<number> => x as Stream<number>;

const t0 = performance.now();
let x: Stream<unknown> = leaf;
for (let k = 0; k < depth; k++) {
  if (shape === 'rock') x = rock(x);
  else if (shape === 'seqself') x = seq(x, x);
  else if (shape === 'seq') x = seq(num(x), leaf);
  else if (shape === 'seqr') x = seq(leaf, num(x));
  else if (shape === 'map') x = map(num(x), (v) => v + 1);
  else if (shape === 'repeat') x = repeat(x, 1);
  else if (shape === 'withBase') x = withBase(x, (b) => b);
  else if (shape === 'reverse') x = reverse(x);
  else if (shape === 'zip') x = zip(x, leaf);
  else if (shape === 'zipl') x = zip(leaf, x);
  else if (shape === 'ease') x = ease(x, (t) => t);
  else throw new RangeError(`depth: unknown shape ${shape}`);
}
const t1 = performance.now();
const f = frames(x, base);
const t2 = performance.now();
const v = f.length > 0 ? f.at(0) : undefined;
const t3 = performance.now();
const ms = (a: number, b: number): number => Number((b - a).toFixed(1));
console.log(
  JSON.stringify({ shape, depth, n: base.length, buildMs: ms(t0, t1), applyMs: ms(t1, t2), readMs: ms(t2, t3), length: f.length, leafCalls, frame0: typeof v === 'number' ? v : Array.isArray(v) ? 'tuple' : v }),
);
