/**
 * Typed-array kernels for numeric generators (used by `sampleInto`). Present only when the
 * dictionary has a flat layout (`numberInterp`, `vec2Interp`, `vec3Interp`, `vec4Interp`,
 * `color4Interp(numberInterp)`): the curve is then evaluated per component with the same
 * arithmetic as the generic path's pyramids, on flat scratch arrays, allocation-free.
 * @module
 */
import type { Interp } from '../interp/interp.js';
import type { Base, Fill, NumericArray } from './stream.js';

/** Fill extras for a stream (spread into `pointwise`). */
export type FillExtras = { fill?: Fill; width?: number };

/** The linear kernel, for dictionaries with a flat layout. */
export function linearFill<A>(I: Interp<A>, a: A, b: A): FillExtras {
  const flat = I.flat;
  if (!flat) return {};
  const w = flat.size;
  const fa = new Float64Array(w);
  const fb = new Float64Array(w);
  flat.write(a, fa, 0);
  flat.write(b, fb, 0);
  const fill: Fill = (base: Base, out: NumericArray, offset: number, stride: number) => {
    const n = base.length;
    for (let k = 0; k < w; k++) {
      const x = fa[k] as number;
      const d = (fb[k] as number) - x;
      const y = fb[k] as number;
      let o = offset + k;
      for (let i = 0; i < n; i++, o += stride) {
        const t = base[i] as number;
        out[o] = t < 0.5 ? x + d * t : y - d * (1 - t);
      }
    }
  };
  return { fill, width: w };
}

type CurveKind = 'bezier' | 'catmullRom' | 'bSpline' | 'windowBSpline' | 'windowCatmullRom';

function l(t: number, a: number, b: number): number {
  return t < 0.5 ? a + (b - a) * t : b - (b - a) * (1 - t);
}

function bez(t: number, c1: number, c2: number, c3: number, c4: number): number {
  const p12 = l(t, c1, c2);
  const p23 = l(t, c2, c3);
  const p34 = l(t, c3, c4);
  return l(t, l(t, p12, p23), l(t, p23, p34));
}

function cr(t: number, p0: number, p1: number, p2: number, p3: number): number {
  const a1 = l(t + 1, p0, p1);
  const a2 = l(t, p1, p2);
  const a3 = l(t - 1, p2, p3);
  return l(t, l((t + 1) / 2, a1, a2), l(t / 2, a2, a3));
}

function bsp(t: number, p0: number, p1: number, p2: number, p3: number): number {
  const d1 = l((t + 2) / 3, p0, p1);
  const d2 = l((t + 1) / 3, p1, p2);
  const d3 = l(t / 3, p2, p3);
  return l(t, l((t + 1) / 2, d1, d2), l(t / 2, d2, d3));
}

/** The curve kernel (four points, or a sliding window over many), for flat dictionaries. */
export function curveFill<A>(kind: CurveKind, I: Interp<A>, points: readonly A[]): FillExtras {
  const flat = I.flat;
  if (!flat) return {};
  const w = flat.size;
  const n = points.length;
  // Component-major control points: P[k * n + j] is component k of point j.
  const P = new Float64Array(w * n);
  const tmp = new Float64Array(w);
  for (let j = 0; j < n; j++) {
    flat.write(points[j] as A, tmp, 0);
    for (let k = 0; k < w; k++) P[k * n + j] = tmp[k] as number;
  }
  const seg = kind === 'bezier' ? bez : kind === 'catmullRom' || kind === 'windowCatmullRom' ? cr : bsp;
  const windowed = kind === 'windowBSpline' || kind === 'windowCatmullRom';
  const segments = n - 3;
  const fill: Fill = (base: Base, out: NumericArray, offset: number, stride: number) => {
    const m = base.length;
    for (let k = 0; k < w; k++) {
      const row = k * n;
      let o = offset + k;
      if (!windowed) {
        const a = P[row] as number, b = P[row + 1] as number, c = P[row + 2] as number, d = P[row + 3] as number;
        for (let i = 0; i < m; i++, o += stride) out[o] = seg(base[i] as number, a, b, c, d);
      } else {
        for (let i = 0; i < m; i++, o += stride) {
          const s = (base[i] as number) * segments;
          const j = Math.min(segments - 1, Math.max(0, Math.floor(s)));
          const r = row + j;
          out[o] = seg(s - j, P[r] as number, P[r + 1] as number, P[r + 2] as number, P[r + 3] as number);
        }
      }
    }
  };
  return { fill, width: w };
}
