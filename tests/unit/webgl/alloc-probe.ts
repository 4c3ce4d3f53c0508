/**
 * Allocation probe, run by `zero-alloc.test.ts` in a child `node --expose-gc` (vitest's workers
 * have no `global.gc`): for each per-frame path, warm up, force two full collections, then run
 * `--frames` frames while a `PerformanceObserver` counts garbage collections and `heapUsed` is
 * read before and after (no collection in between, so the difference is what the frames
 * allocated). Prints one JSON report: per path the frames, the GC count and the bytes per frame.
 *
 * Paths: a composed kernel (`sampleInto` of `rock(ease(bezier))`); the buffer bindings (`bindInstanceMatrices`, `bindAttribute` for positions, colours and sizes)
 * through `createTimeline().seek`; a timeline of scalar runs, tuple runs, kernel and eased
 * bindings (the buffer bindings and the timeline eased by several different library easings in
 * one process: `EASES`); `seekActions` frames; `bindColor(linear(oklabInterp, …))`, `bindPosition`,
 * `bindQuaternion` and `bindUniform` (a `Vector3` and a `Color` uniform) frame actions played in a
 * loop; and the `leak` control, which allocates one small object per frame and must be caught.
 *
 * Usage: `node --expose-gc --conditions=kinema-source --import tsx tests/unit/webgl/alloc-probe.ts
 * [--frames N] [--paths a,b]`.
 */
import { PerformanceObserver } from 'node:perf_hooks';
import {
  baseWith,
  bezier,
  createTimeline,
  cssEasing,
  cubicBezierEasing,
  ease,
  easings,
  frames,
  linear,
  numberInterp,
  oklabInterp,
  quatSlerp,
  quatSlerpShortest,
  rock,
  sampleInto,
  springEasing,
  steps,
  typedBase,
  vec3Interp,
  type Action,
  type Easing,
  type Frames,
  type Quat,
} from '@kinema/core';
import { bindAttribute, bindColor, bindInstanceMatrices, bindPosition, bindQuaternion, bindUniform, colorInterp, seekActions, vector3Interp } from '@kinema/webgl';
import { BoxGeometry, BufferAttribute, Color, InstancedMesh, MeshBasicMaterial, Object3D, Vector3 } from 'three';

const gc = (globalThis as { gc?: () => void }).gc;
if (!gc) throw new Error('alloc-probe: run with node --expose-gc');

interface Path {
  readonly name: string;
  /** Runs frame `i` and adds a number read from what it wrote to `sink[0]` (so nothing is optimised away). */
  readonly frame: (i: number) => void;
}

/**
 * Where frames add what they read: a typed array, because a double kept in a variable of an async
 * function or returned from a call that is not inlined is boxed (a heap number: an allocation of
 * the probe, not of the path).
 */
const sink = new Float64Array(1);

function axis(i: number): Quat {
  const a = (i * 0.7) % Math.PI;
  return [Math.cos(a / 2), Math.sin(a / 2) * 0.6, Math.sin(a / 2) * 0.8, 0];
}

const N = 1000;
const LOOP = 600;
/**
 * Several different library easings in one process, so the eased loops' call sites see many
 * easings (and V8 may leave the call out of line): each must still allocate nothing.
 */
const EASES: readonly Easing[] = [easings.sineInOut, cubicBezierEasing(0.3, 0.1, 0.2, 1.4), cssEasing('ease-in-out'), steps(7), springEasing({ bounce: 0.4 }), easings.cubicInOut, cssEasing('linear(0, 0.3 40%, 1)'), easings.bounceOut];
const easeOf = (i: number): Easing => EASES[i % EASES.length] as Easing;
/**
 * Seek times, made before measuring and kept boxed (the array holds a non-number, so its elements
 * are tagged): a caller that computes a fresh non-integer time and passes it to `seek` boxes it,
 * one heap number per call, an allocation of the caller.
 */
const TIMES: unknown[] = [null, ...Array.from({ length: LOOP }, (_, i) => (i / LOOP) * 3)];
const timeOf = (i: number): number => TIMES[1 + (i % LOOP)] as number;

function instancesPath(): Path {
  const tl = createTimeline();
  const mesh = new InstancedMesh(new BoxGeometry(), new MeshBasicMaterial(), N);
  bindInstanceMatrices(tl, mesh, (i) => ({
    position: linear(vec3Interp, [i, 0, 0], [0, i, 1]),
    quaternion: linear(i % 2 === 0 ? quatSlerpShortest : quatSlerp, axis(i), axis(i + 3)),
    scale: linear(vec3Interp, [1, 1, 1], [2, 1 + (i % 3), 1]),
    start: (i % 50) * 0.01,
    duration: 2,
    ...(i % 3 === 0 ? { ease: easeOf(i / 3) } : {}),
  }));
  // A second group with streams that have no closed form (a curve, the webgl slerp dictionary).
  const curves = new InstancedMesh(new BoxGeometry(), new MeshBasicMaterial(), 50);
  bindInstanceMatrices(tl, curves, (i) => ({ position: bezier(vec3Interp, [0, 0, 0], [i, 1, 0], [1, i, 0], [1, 1, 1]), duration: 2, ease: easeOf(i) }));
  const a = mesh.instanceMatrix.array;
  return { name: 'instanceMatrices', frame: (i) => { tl.seek(timeOf(i)); sink[0] += (a[12] as number) + (curves.instanceMatrix.array[13] as number); } };
}

function attributePath(): Path {
  const tl = createTimeline();
  const points = new BufferAttribute(new Float32Array(3 * N), 3);
  bindAttribute(tl, points, (i) => ({ stream: linear(vec3Interp, [i, 0, 0], [0, 1, i]), start: (i % 40) * 0.01, duration: 2, ...(i % 2 ? { ease: easeOf(i) } : {}) }));
  const half = new BufferAttribute(new Float32Array(3 * N), 3);
  bindAttribute(tl, half, (i) => ({ stream: bezier(vec3Interp, [0, 0, 0], [i, 1, 0], [1, i, 0], [1, 1, 1]) }), { first: 0, count: N / 2 });
  return { name: 'attribute', frame: (i) => { tl.seek(timeOf(i)); sink[0] += (points.array[4] as number) + (half.array[4] as number); } };
}

function colorAttributePath(): Path {
  const tl = createTimeline();
  const colors = new BufferAttribute(new Float32Array(3 * N), 3);
  bindAttribute(tl, colors, (i) => ({ stream: linear(colorInterp, new Color(i / N, 0, 1), new Color(0, 1, i / N)), start: (i % 40) * 0.01, ease: i % 2 ? easings.quadOut : easeOf(i) }));
  const sizes = new BufferAttribute(new Float32Array(N), 1);
  bindAttribute(tl, sizes, (i) => ({ stream: linear(numberInterp, 1, 1 + i), start: (i % 40) * 0.01, ease: easeOf(i) }));
  return { name: 'colorAttribute', frame: (i) => { tl.seek(timeOf(i)); sink[0] += (colors.array[7] as number) + (sizes.array[3] as number); } };
}

function timelinePath(): Path {
  const tl = createTimeline();
  const dots = Array.from({ length: N }, () => ({ x: 0, y: 0, z: 0, v: 0, w: 0 }));
  // A scalar run and a tuple run with every other binding eased (the library easings of EASES in
  // turn), then eased and plain tuple kernels (curves, slerps: written one by one).
  dots.forEach((d, i) => tl.add(linear(numberInterp, 0, i), d, 'v', { start: i * 0.001, ...(i % 3 === 0 ? { ease: easeOf(i) } : {}) }));
  dots.forEach((d, i) => tl.add(linear(vec3Interp, [0, 0, 0], [i, 1, 2]), d, ['x', 'y', 'z'], { start: i * 0.001, duration: 2, ...(i % 2 ? { ease: easeOf(i >> 1) } : {}) }));
  for (let i = 0; i < 50; i++) tl.add(bezier(vec3Interp, [0, 0, 0], [i, 1, 0], [1, i, 0], [1, 1, 1]), dots[i] as object, ['x', 'y', 'z'], i % 2 ? { ease: easeOf(i) } : {});
  for (let i = 0; i < 50; i++) tl.add(linear(quatSlerp, [1, 0, 0, 0], axis(i)), dots[i] as object, ['w', 'x', 'y', 'z'], { ease: easeOf(i + 3) });
  return { name: 'timeline', frame: (i) => { tl.seek(timeOf(i)); sink[0] += (dots[10] as { x: number }).x; } };
}

function seekActionsPath(): Path {
  const tl = createTimeline();
  const o = new Object3D();
  tl.add(linear(vec3Interp, [0, 0, 0], [1, 2, 3]), o.position, ['x', 'y', 'z']);
  return actionsPath('seekActions', frames(seekActions(tl), Array.from({ length: LOOP }, (_, i) => timeOf(i))), (into) => void (into[0] += o.position.y));
}

function actionsPath(name: string, fx: Frames<Action>, read: (into: Float64Array) => void): Path {
  const n = fx.length;
  return {
    name,
    frame: (i) => {
      fx.at(i % n)();
      read(sink);
    },
  };
}

function bindColorPath(): Path {
  const color = new Color();
  return actionsPath('bindColor(oklab)', frames(bindColor(linear(oklabInterp, [1, 0, 0, 1], [0, 0, 1, 1]), color), baseWith(LOOP - 1)), (into) => void (into[0] += color.g));
}

function bindPositionPath(): Path {
  const o = new Object3D();
  return actionsPath('bindPosition', frames(bindPosition(linear(vec3Interp, [0, 0, 0], [1, 2, 3]), o), baseWith(LOOP - 1)), (into) => void (into[0] += o.position.z));
}

function bindQuaternionPath(): Path {
  const o = new Object3D();
  return actionsPath('bindQuaternion', frames(bindQuaternion(linear(quatSlerp, [1, 0, 0, 0], [0, 0, 1, 0]), o), baseWith(LOOP - 1)), (into) => void (into[0] += o.quaternion.y));
}

function bindUniformPath(): Path {
  const v = { value: new Vector3() };
  const c = { value: new Color() };
  const fv = frames(bindUniform(linear(vector3Interp, new Vector3(0, 0, 0), new Vector3(1, 2, 3)), v), baseWith(LOOP - 1));
  const fc = frames(bindUniform(linear(colorInterp, new Color(1, 0, 0), new Color(0, 0, 1)), c), baseWith(LOOP - 1));
  return {
    name: 'bindUniform',
    frame: (i) => {
      fv.at(i % LOOP)();
      fc.at(i % LOOP)();
      sink[0] += v.value.y + c.value.b;
    },
  };
}

/** The control: one small short-lived object per frame (what a careless per-frame path does). */
function leakPath(): Path {
  const box: { last: { i: number } | null } = { last: null };
  return {
    name: 'leak',
    frame: (i) => {
      box.last = { i };
      sink[0] += box.last.i;
    },
  };
}

/** A composed kernel: `sampleInto(rock(ease(bezier(…), e)), base, out)`, 256 values per frame. */
function composedKernelPath(): Path {
  const x = rock(ease(bezier(vec3Interp, [0, 0, 0], [1, 2, 0], [2, -1, 1], [3, 0, 0]), easings.cubicInOut));
  const b = typedBase(baseWith(255));
  const out = new Float32Array(3 * b.length);
  return {
    name: 'composedKernel',
    frame: (i) => {
      sampleInto(x, b, out);
      sink[0] += out[i % out.length] as number;
    },
  };
}

const all: Record<string, () => Path> = {
  composedKernel: composedKernelPath,
  instanceMatrices: instancesPath,
  attribute: attributePath,
  colorAttribute: colorAttributePath,
  timeline: timelinePath,
  seekActions: seekActionsPath,
  'bindColor(oklab)': bindColorPath,
  bindPosition: bindPositionPath,
  bindQuaternion: bindQuaternionPath,
  bindUniform: bindUniformPath,
  leak: leakPath,
};

function arg(name: string): string | undefined {
  const k = process.argv.indexOf(name);
  return k >= 0 ? process.argv[k + 1] : undefined;
}

const framesToRun = Number(arg('--frames') ?? 100_000);
const names = arg('--paths')?.split(',') ?? Object.keys(all);

/**
 * One measured window of `framesToRun` frames: GC count and bytes per frame. On a loaded machine
 * the optimising compiler may finish after the warm-up, and code that is not optimised yet boxes
 * numbers (and a finished compilation adds its code to the heap), so a window that shows
 * collections or a byte per frame is followed by more, up to `MAX_WINDOWS` in all (steady state is
 * what is claimed); a path that allocates per frame shows it in every window. With concurrent
 * compilation on a loaded machine, the timeline path's first window often shows about 1.5 bytes
 * per frame and no collection (its run loops' optimised code arriving), the next ones 0.02–0.1.
 */
async function window(p: Path): Promise<{ gcs: number; bytesPerFrame: number }> {
  (gc as () => void)();
  (gc as () => void)();
  let gcs = 0;
  const observer = new PerformanceObserver((list) => {
    gcs += list.getEntries().length;
  });
  observer.observe({ entryTypes: ['gc'] });
  const before = process.memoryUsage().heapUsed;
  runFrames(p, 0, framesToRun);
  const after = process.memoryUsage().heapUsed;
  // GC entries are delivered asynchronously: let them arrive before reading the count.
  await new Promise((resolve) => setTimeout(resolve, 50));
  observer.disconnect();
  return { gcs, bytesPerFrame: (after - before) / framesToRun };
}

/** Windows measured at most (see {@link window}; `--windows N`). */
const MAX_WINDOWS = Number(arg('--windows') ?? 5);

async function measure(make: () => Path): Promise<{ path: string; frames: number; gcs: number; bytesPerFrame: number; windows: number; trail: string; checksum: number }> {
  const p = make();
  sink[0] = 0;
  // Warm-up: every frame's cached action made, every loop optimised.
  runFrames(p, 0, Math.max(3 * LOOP, 60_000));
  let w = await window(p);
  let windows = 1;
  // Every window's collections and bytes per frame, for the report.
  const trail = [`${w.gcs}/${w.bytesPerFrame.toFixed(2)}`];
  while ((w.gcs > 0 || w.bytesPerFrame >= 1) && windows < MAX_WINDOWS) {
    w = await window(p);
    windows++;
    trail.push(`${w.gcs}/${w.bytesPerFrame.toFixed(2)}`);
  }
  return { path: p.name, frames: framesToRun, gcs: w.gcs, bytesPerFrame: w.bytesPerFrame, windows, trail: trail.join(' '), checksum: sink[0] as number };
}

/** The measured loop: a plain function (no boxed locals), nothing but the frames. */
function runFrames(p: Path, from: number, to: number): void {
  const frame = p.frame;
  for (let i = from; i < to; i++) frame(i);
}

const results = [];
for (const name of names) {
  const make = all[name];
  if (!make) throw new Error(`alloc-probe: unknown path ${name}`);
  results.push(await measure(make));
}
process.stdout.write(`${JSON.stringify({ results })}\n`);
