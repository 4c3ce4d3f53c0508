/**
 * W11: constant-speed sampling of a closed centripetal Catmull-Rom loop (10^6 samples → Float64Array);
 * W12: a struct dictionary `{ pos: Vec3, q: Quat, c: Rgba }` over 10^6 frames (every 1000th kept).
 * Each next to a hand-written loop over the same precomputed data.
 */
import {
  arcLengthTable,
  constantSpeed,
  oklabInterp,
  oklabToSrgbInto,
  quatSlerp,
  sample,
  sampleInto,
  slidingWindow,
  srgbToOklabInto,
  structInterp,
  vec3Interp,
  type Quat,
  type Rgba,
  type Vec3,
} from '@kinema/core';
import { CatmullRomCurve3, Vector3 } from 'three';
import type { Variant, Workload } from './harness.js';
import { N, base, baseF64, tb } from './bases.js';


const KEYS: Vec3[] = [
  [-5, 1, 2],
  [-2, 1.2, 4],
  [-1.2, 1.3, 4.3],
  [2, 1, 3],
  [2.3, 5.5, 2.6],
  [4.5, 3.5, -1],
  [0, 2, -4.5],
  [-4, 1.5, -2],
];

/** Power-basis coefficients of the closed centripetal loop, by hand (three.js's Hermite form). */
function handCoefficients(): Float64Array {
  const n = KEYS.length;
  const C = new Float64Array(n * 12);
  for (let j = 0; j < n; j++) {
    const p = [KEYS[(j - 1 + n) % n]!, KEYS[j]!, KEYS[(j + 1) % n]!, KEYS[(j + 2) % n]!];
    const d = (a: Vec3, b: Vec3) => Math.hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]) ** 0.5;
    const dt0 = d(p[0]!, p[1]!), dt1 = d(p[1]!, p[2]!), dt2 = d(p[2]!, p[3]!);
    for (let k = 0; k < 3; k++) {
      const x0 = p[0]![k]!, x1 = p[1]![k]!, x2 = p[2]![k]!, x3 = p[3]![k]!;
      const m1 = ((x1 - x0) / dt0 - (x2 - x0) / (dt0 + dt1) + (x2 - x1) / dt1) * dt1;
      const m2 = ((x2 - x1) / dt1 - (x3 - x1) / (dt1 + dt2) + (x3 - x2) / dt2) * dt1;
      const o = j * 12 + k * 4;
      C[o] = x1;
      C[o + 1] = m1;
      C[o + 2] = -3 * x1 + 3 * x2 - 2 * m1 - m2;
      C[o + 3] = 2 * x1 - 2 * x2 + m1 + m2;
    }
  }
  return C;
}

export function w11(): Workload {
  const path = slidingWindow(vec3Interp, KEYS, 'catmullRom', { alpha: 0.5, closed: true });
  const even = constantSpeed(path, vec3Interp);
  const table = arcLengthTable(path, vec3Interp);
  const C = handCoefficients();
  const segs = KEYS.length;
  const T = table.t, S = table.s, L = table.length, last = T.length - 1;
  const curve = new CatmullRomCurve3(KEYS.map((k) => new Vector3(...k)), true, 'centripetal');
  curve.arcLengthDivisions = 20_000;
  curve.updateArcLengths();
  const o = () => new Float64Array(3 * N);
  const hand = o(), kin = o(), gen = o(), thr = o();
  const v = new Vector3();
  const variants: Variant[] = [
    {
      name: 'hand loop (binary search in the same table, lerp, Horner)',
      kind: 'hand',
      output: () => hand,
      run: () => {
        for (let i = 0, w = 0; i < N; i++, w += 3) {
          const u = baseF64[i]!;
          const s = u * L;
          let lo = 0, hi = last;
          while (hi - lo > 1) {
            const m = (lo + hi) >> 1;
            if (S[m]! <= s) lo = m;
            else hi = m;
          }
          const ds = S[hi]! - S[lo]!;
          const t = ds > 0 ? T[lo]! + (T[hi]! - T[lo]!) * ((s - S[lo]!) / ds) : T[lo]!;
          const x = t * segs;
          const f = Math.floor(x);
          const q = x - f;
          const j = (f % segs) * 12;
          hand[w] = C[j]! + q * (C[j + 1]! + q * (C[j + 2]! + q * C[j + 3]!));
          hand[w + 1] = C[j + 4]! + q * (C[j + 5]! + q * (C[j + 6]! + q * C[j + 7]!));
          hand[w + 2] = C[j + 8]! + q * (C[j + 9]! + q * (C[j + 10]! + q * C[j + 11]!));
        }
      },
    },
    { name: 'kinema sampleInto(constantSpeed(…)) (typedBase)', kind: 'kinema', output: () => kin, run: () => sampleInto(even, tb, kin) },
    {
      name: 'kinema generic: sample(constantSpeed(…))',
      kind: 'generic',
      output: () => gen,
      run: () => {
        const f = sample(even, base);
        for (let i = 0, w = 0; i < N; i++, w += 3) {
          const p = f[i]!;
          gen[w] = p[0];
          gen[w + 1] = p[1];
          gen[w + 2] = p[2];
        }
      },
    },
    {
      name: 'three CatmullRomCurve3.getPointAt (arcLengthDivisions 20 000)',
      kind: 'peer',
      output: () => thr,
      run: () => {
        for (let i = 0, w = 0; i < N; i++, w += 3) {
          curve.getPointAt(baseF64[i]!, v);
          thr[w] = v.x;
          thr[w + 1] = v.y;
          thr[w + 2] = v.z;
        }
      },
    },
  ];
  // three's table is a chord sum over 20 000 divisions, inverted linearly: about 1e-5 from the exact one.
  return { id: 'W11', title: 'constant speed along a closed centripetal loop, 10^6 samples → Float64Array', samples: N, tolerance: 1e-4, variants };
}

export function w12(): Workload {
  type V = { pos: Vec3; q: Quat; c: Rgba };
  const I = structInterp({ pos: vec3Interp, q: quatSlerp, c: oklabInterp });
  const a: V = { pos: [0, 0, 0], q: [1, 0, 0, 0], c: [1, 0.2, 0, 1] };
  const b: V = { pos: [1, 2, 3], q: [0.5, 0.5, 0.5, 0.5], c: [0, 0.4, 1, 0.5] };
  const KEEP = 1000;
  const M = Math.ceil(N / KEEP);
  const o = () => new Float64Array(11 * M);
  const hand = o(), prep = o(), into = o(), gen = o();
  const keep = (out: Float64Array, i: number, v: V) => {
    const w = (i / KEEP) * 11;
    out[w] = v.pos[0]; out[w + 1] = v.pos[1]; out[w + 2] = v.pos[2];
    out[w + 3] = v.q[0]; out[w + 4] = v.q[1]; out[w + 5] = v.q[2]; out[w + 6] = v.q[3];
    out[w + 7] = v.c[0]; out[w + 8] = v.c[1]; out[w + 9] = v.c[2]; out[w + 10] = v.c[3];
  };
  const fresh = (): V => ({ pos: [0, 0, 0], q: [1, 0, 0, 0], c: [0, 0, 0, 0] });
  // The hand loop: the per-pair work once (slerp angle, OKLab endpoints), then arithmetic per frame.
  const theta = Math.acos(a.q[0] * b.q[0] + a.q[1] * b.q[1] + a.q[2] * b.q[2] + a.q[3] * b.q[3]);
  const st = Math.sin(theta);
  const la = new Float64Array(3), lb = new Float64Array(3), rgb = new Float64Array(3);
  srgbToOklabInto(la, a.c[0], a.c[1], a.c[2]);
  srgbToOklabInto(lb, b.c[0], b.c[1], b.c[2]);
  const lerp = (t: number, x: number, y: number) => (t < 0.5 ? x + (y - x) * t : y - (y - x) * (1 - t));
  const hv = fresh();
  const variants: Variant[] = [
    {
      name: 'hand loop (angle and OKLab endpoints precomputed, in place)',
      kind: 'hand',
      output: () => hand,
      run: () => {
        const p = hv.pos as unknown as number[], q = hv.q as unknown as number[], c = hv.c as unknown as number[];
        for (let i = 0; i < N; i++) {
          const t = baseF64[i]!;
          p[0] = lerp(t, a.pos[0], b.pos[0]); p[1] = lerp(t, a.pos[1], b.pos[1]); p[2] = lerp(t, a.pos[2], b.pos[2]);
          const wa = Math.sin((1 - t) * theta) / st, wb = Math.sin(t * theta) / st;
          q[0] = wa * a.q[0] + wb * b.q[0]; q[1] = wa * a.q[1] + wb * b.q[1]; q[2] = wa * a.q[2] + wb * b.q[2]; q[3] = wa * a.q[3] + wb * b.q[3];
          if (t === 0) { c[0] = a.c[0]; c[1] = a.c[1]; c[2] = a.c[2]; c[3] = a.c[3]; }
          else if (t === 1) { c[0] = b.c[0]; c[1] = b.c[1]; c[2] = b.c[2]; c[3] = b.c[3]; }
          else {
            oklabToSrgbInto(rgb, lerp(t, la[0]!, lb[0]!), lerp(t, la[1]!, lb[1]!), lerp(t, la[2]!, lb[2]!));
            c[0] = rgb[0]!; c[1] = rgb[1]!; c[2] = rgb[2]!; c[3] = lerp(t, a.c[3], b.c[3]);
          }
          if (i % KEEP === 0) keep(hand, i, hv);
        }
      },
    },
    {
      name: 'kinema structInterp prepareInto (in place)',
      kind: 'kinema',
      output: () => prep,
      run: () => {
        const step = (I.prepareInto as NonNullable<typeof I.prepareInto>)(a, b);
        const out = fresh();
        for (let i = 0; i < N; i++) {
          step(out, baseF64[i]!);
          if (i % KEEP === 0) keep(prep, i, out);
        }
      },
    },
    {
      name: 'kinema structInterp interpInto (per-pair work per call)',
      kind: 'info',
      output: () => into,
      run: () => {
        const f = I.interpInto as NonNullable<typeof I.interpInto>;
        const out = fresh();
        for (let i = 0; i < N; i++) {
          f(out, baseF64[i]!, a, b);
          if (i % KEEP === 0) keep(into, i, out);
        }
      },
    },
    {
      name: 'kinema generic: structInterp interp (fresh value per frame)',
      kind: 'generic',
      output: () => gen,
      run: () => {
        for (let i = 0; i < N; i++) {
          const v = I.interp(baseF64[i]!, a, b);
          if (i % KEEP === 0) keep(gen, i, v);
        }
      },
    },
  ];
  return { id: 'W12', title: 'struct { pos: Vec3, q: Quat, c: Rgba } (vec3, slerp, OKLab), 10^6 frames', samples: N, tolerance: 1e-9, variants };
}
