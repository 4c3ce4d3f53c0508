/*
 * BezCurve.hs (§3.2): three curves through the same four control points, drawn as points.
 *
 *   baseBy 0.01
 *     =>>>=
 *       ((((bezier c1 c2 c3 c4) +++ (bSpline c1 c2 c3 c4)) +++ (catmullRom c1 c2 c3 c4))
 *        >>> (tie . pair (tie . both rp) rp))
 *       &&& instantaneous
 *     where rp = renderPrimitive Points . vertex
 *           c1 = Vertex3 (-4) (-4) 0; c2 = Vertex3 (-2) 4 0
 *           c3 = Vertex3 2 (-4) 0;    c4 = Vertex3 4 4 0
 *
 * `+++` (pairing) is `zip`; `rp` becomes "append a vertex to a THREE.Points buffer", the
 * three.js counterpart of OpenGL's immediate-mode `vertex` inside `renderPrimitive Points`.
 */
import {
  baseBy,
  bezier,
  bSpline,
  catmullRom,
  instantaneous,
  map,
  parSequences,
  run,
  vec3Interp,
  withTime,
  zip,
  type Action,
  type ActionStream,
  type RunHandle,
  type Sequence,
  type Stream,
  type Vec3,
} from '@kinema/core';
import type { Stage } from '@kinema/webgl';
import * as THREE from 'three';

/** Gallery entry. */
export const meta = {
  title: 'BezCurve',
  description:
    'A Bézier curve, a B-spline and a Catmull-Rom spline through the same four control points, 101 points each, drawn at once: generators over 3-D vertices combined with `zip`.',
  paper: 'BezCurve.hs',
};

/** The control points (the paper's `Vertex3 Float`s). */
export const c1: Vec3 = [-4, -4, 0];
export const c2: Vec3 = [-2, 4, 0];
export const c3: Vec3 = [2, -4, 0];
export const c4: Vec3 = [4, 4, 0];

/** `baseBy 0.01`: 0, 0.01, …, 1 (101 parameters). */
export const base = baseBy(0.01);

/** The three curves. */
export const bez = bezier(vec3Interp, c1, c2, c3, c4);
export const bsp = bSpline(vec3Interp, c1, c2, c3, c4);
export const cr = catmullRom(vec3Interp, c1, c2, c3, c4);

/** `(bez +++ bsp) +++ cr`: one `((vBez, vBsp), vCr)` per parameter. */
export const curves = zip(zip(bez, bsp), cr);

// The paper's little helpers: `tie (a, b) = a >> b`, `pair f g (x, y) = (f x, g y)`, `both f = pair f f`.
const tie = ([a, b]: readonly [Action, Action]): Action => () => {
  a();
  b();
};
const pair =
  <A, B, C, D>(f: (a: A) => C, g: (b: B) => D) =>
  ([x, y]: readonly [A, B]): readonly [C, D] => [f(x), g(y)];
const both = <A, C>(f: (a: A) => C) => pair(f, f);
// Haskell's `.`: `dot(f, g)` is `f . g`.
const dot =
  <A, B, C>(f: (b: B) => C, g: (a: A) => B) =>
  (a: A): C =>
    f(g(a));

/** The frame actions, as the paper writes them: `(tie . pair (tie . both rp) rp)` on each `((vBez, vBsp), vCr)`. */
export function curveActions(rp: (v: Vec3) => Action): ActionStream {
  return map(curves, dot(tie, pair(dot(tie, both(rp)), rp)));
}

/**
 * The paper's alternative: "we could as well have used `++=++` instead with three copies of
 * `instantaneous`": three sequences in parallel, the same actions in the same order.
 */
export function curveSequences(rp: (v: Vec3) => Action): Sequence {
  const drawn = (curve: Stream<Vec3>) => withTime(map(curve, rp), instantaneous);
  return parSequences(parSequences(drawn(bez), drawn(bsp)), drawn(cr));
}

/** A growable point cloud: `vertex(v)` appends, as OpenGL's `vertex` does inside `renderPrimitive Points`. */
function pointBuffer(capacity: number, material: THREE.PointsMaterial) {
  const positions = new Float32Array(capacity * 3);
  const geometry = new THREE.BufferGeometry();
  geometry.setAttribute('position', new THREE.BufferAttribute(positions, 3));
  geometry.setDrawRange(0, 0);
  let count = 0;
  return {
    points: new THREE.Points(geometry, material),
    vertex(v: Vec3): void {
      positions.set(v, count * 3);
      count += 1;
      geometry.setDrawRange(0, count);
      (geometry.getAttribute('position') as THREE.BufferAttribute).needsUpdate = true;
    },
  };
}

/** Runs the demo: 303 white points, on OpenGL's default black. */
export default function bezCurve(stage: Stage): RunHandle {
  const scene = new THREE.Scene();
  scene.background = new THREE.Color(0x000000);
  const aspect = stage.width / stage.height;
  const halfH = Math.max(5, 5 / aspect);
  const camera = new THREE.OrthographicCamera(-halfH * aspect, halfH * aspect, halfH, -halfH, 0.1, 100);
  camera.position.set(0, 0, 10);

  // OpenGL's default: white, 1 pixel; a little bigger here so the curves read on a modern screen.
  const buffer = pointBuffer(3 * base.length, new THREE.PointsMaterial({ color: 0xffffff, size: 3, sizeAttenuation: false }));
  buffer.points.name = 'curves';
  scene.add(buffer.points);
  stage.show(scene, camera);

  stage.plot('bezier y', map(bez, (v) => v[1]), base);
  stage.plot('bSpline y', map(bsp, (v) => v[1]), base);
  stage.plot('catmullRom y', map(cr, (v) => v[1]), base);

  const rp = (v: Vec3): Action => () => buffer.vertex(v);
  const handle = run(withTime(curveActions(rp), instantaneous), base);
  stage.render();
  return handle;
}
