/**
 * W13: a composed scene (not one generator) written into the caller's own buffer. `rock(ease(
 * bezier(vec3), cubicInOut))` over the shared 10^6-value base: the riffle split, an easing and
 * a reversal around a cubic curve, 10^6 frames of `[x, y, z]` into a `Float32Array`.
 *
 * Kinema: `sampleInto(scene, base, out)`; `seq`, `reverse` and `ease` carry kernels built from
 * their inputs' (`stream/combinator-fill.ts`), so the frames go straight into `out` with no value
 * per frame. The hand loop does the same arithmetic with index arithmetic instead of split bases
 * (even positions eased forward, odd positions eased backward) and Horner in the power basis. The
 * generic row reads `frames(scene, base).at(i)` (a fresh `[x, y, z]` per frame) and copies it.
 * Target: within 3× of the hand loop.
 */
import { bezier, ease, easings, frames, rock, sampleInto, vec3Interp, type Vec3 } from '@kinema/core';
import type { Workload } from './harness.js';
import { N, base, baseF64, tb } from './bases.js';

const P0: Vec3 = [0.1, -0.5, 0.3];
const P1: Vec3 = [1.2, 1.9, -0.7];
const P2: Vec3 = [-0.4, 0.8, 1.6];
const P3: Vec3 = [1.5, -1.1, 0.2];

function coefficients(): Float64Array {
  const P = [P0, P1, P2, P3];
  const c = new Float64Array(12);
  for (let k = 0; k < 3; k++) {
    const p0 = P[0]![k]!, p1 = P[1]![k]!, p2 = P[2]![k]!, p3 = P[3]![k]!;
    c[4 * k] = p0;
    c[4 * k + 1] = 3 * (p1 - p0);
    c[4 * k + 2] = 3 * (p2 - 2 * p1 + p0);
    c[4 * k + 3] = p3 - p0 + 3 * (p1 - p2);
  }
  return c;
}

/** cubicInOut on [0, 1] (the base's range), as `easings.cubicInOut` computes it. */
function cubicInOut(t: number): number {
  if (t <= 0) return 0;
  if (t >= 1) return 1;
  if (t < 0.5) {
    const s = 2 * t;
    return (s * s * s) / 2;
  }
  const s = 2 - 2 * t;
  return 1 - (s * s * s) / 2;
}

/** The scene by hand: frame j < h from base[2j], frame h + j from base[2(m - 1 - j) + 1]. */
function handScene(b: Float64Array, out: Float32Array, c: Float64Array): void {
  const x0 = c[0]!, x1 = c[1]!, x2 = c[2]!, x3 = c[3]!, y0 = c[4]!, y1 = c[5]!, y2 = c[6]!, y3 = c[7]!, z0 = c[8]!, z1 = c[9]!, z2 = c[10]!, z3 = c[11]!;
  const n = b.length;
  const h = (n + 1) >> 1;
  const m = n - h;
  for (let j = 0, o = 0; j < n; j++, o += 3) {
    const t = cubicInOut(j < h ? b[2 * j]! : b[2 * (m - 1 - (j - h)) + 1]!);
    out[o] = x0 + t * (x1 + t * (x2 + t * x3));
    out[o + 1] = y0 + t * (y1 + t * (y2 + t * y3));
    out[o + 2] = z0 + t * (z1 + t * (z2 + t * z3));
  }
}

export function w13(): Workload {
  const scene = rock(ease(bezier(vec3Interp, P0, P1, P2, P3), easings.cubicInOut));
  const o = (): Float32Array => new Float32Array(3 * N);
  const hand = o(), kin = o(), kinA = o(), gen = o();
  const c = coefficients();
  return {
    id: 'W13',
    title: 'composed scene rock(ease(bezier(vec3), cubicInOut)), 10^6 frames → the caller\'s Float32Array',
    samples: N,
    target: 3,
    variants: [
      { name: 'hand loop (index arithmetic, eased Horner)', kind: 'hand', output: () => hand, run: () => handScene(baseF64, hand, c) },
      { name: 'kinema sampleInto (typedBase; seq/reverse/ease kernels)', kind: 'kinema', output: () => kin, run: () => sampleInto(scene, tb, kin) },
      { name: 'kinema sampleInto (number[] base, checked once)', kind: 'kinema', output: () => kinA, run: () => sampleInto(scene, base, kinA) },
      {
        name: 'kinema generic: frames(x, b).at(i), copied',
        kind: 'generic',
        output: () => gen,
        run: () => {
          const f = frames(scene, base);
          for (let i = 0, k = 0; i < f.length; i++, k += 3) {
            const v = f.at(i);
            gen[k] = v[0];
            gen[k + 1] = v[1];
            gen[k + 2] = v[2];
          }
        },
      },
    ],
  };
}
