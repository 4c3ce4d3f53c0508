/**
 * Motion-vocabulary workloads:
 *
 * - W9: `keyframes` over 10^6 ascending base values: six keyframes at uneven offsets (one jump),
 *   one segment eased by `easings.quadIn`, into a `Float64Array`. The hand loop walks the same
 *   segment table (starts, widths, endpoints in typed arrays) with the same `lerp`, calling the
 *   same easing function.
 * - W10: seeking a sequence of 10^4 clips (linear clips of uneven durations): 10^5 seeks at
 *   random times. The hand loop is a binary search over a `Float64Array` of starts and an inline
 *   `lerp`; Kinema seeks with `point(t)` (a binary search in the track, then the clip),
 *   `sampleInto` over the random times (the track's kernel), and a `createTimeline` binding of
 *   the whole sequence (one `seek(t)` per time).
 */
import { clip, createTimeline, easings, keyframes, linear, numberInterp, sample, sampleInto, sequence, typedBase, type Keyframe } from '@kinema/core';
import type { Variant, Workload } from './harness.js';
import { N, base, baseF64, tb } from './bases.js';

// ------------------------------------------------------------------------------------- W9


const FRAMES: readonly Keyframe<number>[] = [
  { value: 0 },
  { at: 0.15, value: 2.5, ease: easings.quadIn },
  { at: 0.4, value: -1 },
  { at: 0.4, value: 1.5 },
  { at: 0.7, value: 0.25 },
  { value: 3 },
];

/** The hand loop's table: segment starts, widths, endpoints, an eased flag (what keyframes compute). */
function handTable(): { S: Float64Array; W: Float64Array; A: Float64Array; B: Float64Array; E: Uint8Array } {
  const o = [0, 0.15, 0.4, 0.4, 0.7, 1];
  const v = FRAMES.map((f) => f.value);
  const S: number[] = [], W: number[] = [], A: number[] = [], B: number[] = [], E: number[] = [];
  for (let i = 0; i + 1 < o.length; i++) {
    if (o[i + 1]! > o[i]!) {
      S.push(o[i]!);
      W.push(o[i + 1]! - o[i]!);
      A.push(v[i]!);
      B.push(v[i + 1]!);
      E.push(FRAMES[i]!.ease ? 1 : 0);
    }
  }
  return { S: Float64Array.from(S), W: Float64Array.from(W), A: Float64Array.from(A), B: Float64Array.from(B), E: Uint8Array.from(E) };
}

function handKeyframes(b: Float64Array, out: Float64Array, S: Float64Array, W: Float64Array, A: Float64Array, B: Float64Array, E: Uint8Array, ease: (t: number) => number): void {
  const M = S.length;
  let m = 0;
  for (let i = 0; i < b.length; i++) {
    const t = b[i]!;
    while (m + 1 < M && t >= S[m + 1]!) m++;
    let u = (t - S[m]!) / W[m]!;
    if (E[m] === 1) u = ease(u);
    const a = A[m]!, d = B[m]! - a;
    out[i] = u < 0.5 ? a + d * u : B[m]! - d * (1 - u);
  }
}

export function w9(): Workload {
  const x = keyframes(numberInterp, FRAMES);
  const T = handTable();
  const hand = new Float64Array(N), kin = new Float64Array(N), gen = new Float64Array(N);
  const call = (name: string, kind: Variant['kind'], out: Float64Array, run: () => void): Variant => ({ name, kind, output: () => out, run });
  return {
    id: 'W9',
    title: 'keyframes scalar (6 keyframes, a jump, one eased segment), 10^6 samples → Float64Array',
    samples: N,
    target: 1.5,
    variants: [
      call('hand loop (segment walk + lerp)', 'hand', hand, () => handKeyframes(baseF64, hand, T.S, T.W, T.A, T.B, T.E, easings.quadIn)),
      call('kinema sampleInto (typedBase)', 'kinema', kin, () => sampleInto(x, tb, kin)),
      call('kinema generic: sample()', 'generic', gen, () => {
        const f = sample(x, base);
        for (let i = 0; i < N; i++) gen[i] = f[i]!;
      }),
    ],
  };
}

// ------------------------------------------------------------------------------------- W10

const CLIPS = 10_000;
const SEEKS = 100_000;

export function w10(): Workload {
  // Clip i runs from value i to i + 1 over 0.5, 0.75 or 1 s.
  const durations = Array.from({ length: CLIPS }, (_, i) => 0.5 + (i % 3) * 0.25);
  const seqClip = sequence(...durations.map((d, i) => clip(linear(numberInterp, i, i + 1), d)));
  const starts = new Float64Array(CLIPS);
  for (let i = 1; i < CLIPS; i++) starts[i] = starts[i - 1]! + durations[i - 1]!;
  const dur = Float64Array.from(durations);
  // Random times over the whole sequence (a fixed LCG, so every run seeks the same times).
  const times = new Float64Array(SEEKS);
  let seed = 12345;
  for (let i = 0; i < SEEKS; i++) {
    seed = (Math.imul(seed, 1103515245) + 12345) >>> 0;
    times[i] = (seed / 2 ** 32) * seqClip.duration;
  }
  const timesArr = Array.from(times);
  const timesTb = typedBase(times);
  const hand = new Float64Array(SEEKS), pt = new Float64Array(SEEKS), into = new Float64Array(SEEKS), tlo = new Float64Array(SEEKS);
  const tl = createTimeline();
  const target = { x: 0 };
  tl.add(seqClip, target, 'x');
  const point = seqClip.point;
  return {
    id: 'W10',
    title: `seek a sequence of 10^4 clips: 10^5 seeks at random times (ns per seek)`,
    samples: SEEKS,
    target: 3,
    variants: [
      {
        name: 'hand loop (binary search over starts + lerp)',
        kind: 'hand',
        output: () => hand,
        run: () => {
          for (let i = 0; i < SEEKS; i++) {
            const t = times[i]!;
            let lo = 0, hi = CLIPS - 1;
            while (lo < hi) {
              const mid = (lo + hi + 1) >> 1;
              if (starts[mid]! <= t) lo = mid;
              else hi = mid - 1;
            }
            let u = (t - starts[lo]!) / dur[lo]!;
            u = u <= 0 ? 0 : u >= 1 ? 1 : u;
            hand[i] = u < 0.5 ? lo + u : lo + 1 - (1 - u);
          }
        },
      },
      {
        name: 'kinema clip.point(t)',
        kind: 'kinema',
        output: () => pt,
        run: () => {
          for (let i = 0; i < SEEKS; i++) pt[i] = point(timesArr[i]!);
        },
      },
      { name: 'kinema sampleInto (random times, typedBase)', kind: 'kinema', output: () => into, run: () => sampleInto(seqClip, timesTb, into) },
      {
        name: 'kinema createTimeline seek(t)',
        kind: 'kinema',
        output: () => tlo,
        run: () => {
          for (let i = 0; i < SEEKS; i++) {
            tl.seek(times[i]!);
            tlo[i] = target.x;
          }
        },
      },
    ],
  };
}
