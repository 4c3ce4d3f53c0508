/**
 * Type tests of @kinema/webgl: dictionary types, the Player from a frame-loop run, the stage and
 * the bindings' accepted streams.
 */
import { describe, expectTypeOf, test } from 'vitest';
import {
  baseWith,
  bezier,
  linear,
  map,
  numberInterp,
  quatSlerp,
  run,
  vec3Interp,
  withTime,
  type ActionStream,
  type Interp,
  type RunHandle,
  type Stream,
} from '@kinema/core';
import { Color, DataTexture, Euler, Line, Mesh, Points, Quaternion, Vector2, Vector3, Vector4, type BufferGeometry, type WebGLRenderer } from 'three';
import {
  bindColor,
  bindPosition,
  bindQuaternion,
  bindRotation,
  bindUniform,
  colorInterp,
  colorOklabInterp,
  createStage,
  curveGeometry,
  documentVisibility,
  prefersReducedMotion,
  rafLoop,
  rendererLoop,
  curveLine,
  curvePoints,
  eulerInterp,
  fillDataTexture,
  frameTime,
  quaternionInterp,
  quaternionShortestInterp,
  vector2Interp,
  vector3Interp,
  vector4Interp,
  type FrameLoop,
  type FrameTime,
  type VisibilitySource,
  type Player,
  type Stage,
} from '@kinema/webgl';
import type { StructuredInterp } from '@kinema/webgl';

declare const loop: FrameLoop;
declare const canvas: HTMLCanvasElement;
declare const doc: Document;
declare const win: Window;
declare const renderer: WebGLRenderer;

describe('dictionaries', () => {
  test('each is an Interp of its three.js type (all but Euler with a vector space and a metric)', () => {
    expectTypeOf(vector2Interp).toEqualTypeOf<StructuredInterp<Vector2>>();
    expectTypeOf(vector3Interp).toEqualTypeOf<StructuredInterp<Vector3>>();
    expectTypeOf(vector4Interp).toEqualTypeOf<StructuredInterp<Vector4>>();
    expectTypeOf(quaternionInterp).toEqualTypeOf<StructuredInterp<Quaternion>>();
    expectTypeOf(quaternionShortestInterp).toEqualTypeOf<StructuredInterp<Quaternion>>();
    expectTypeOf(colorInterp).toEqualTypeOf<StructuredInterp<Color>>();
    expectTypeOf(colorOklabInterp).toEqualTypeOf<StructuredInterp<Color>>();
    expectTypeOf(eulerInterp).toEqualTypeOf<Interp<Euler>>();
  });
  test('generators infer the three.js type from the dictionary', () => {
    expectTypeOf(linear(vector3Interp, new Vector3(), new Vector3(1, 1, 1))).toEqualTypeOf<Stream<Vector3>>();
    // @ts-expect-error a tuple is not a Vector3
    linear(vector3Interp, [0, 0, 0], [1, 1, 1]);
  });
});

describe('time and player', () => {
  test('frameTime is a FrameTime and its runs return a Player', () => {
    const time = frameTime({ loop });
    expectTypeOf(time).toEqualTypeOf<FrameTime>();
    const player = run(withTime(map(linear(numberInterp, 0, 1), () => () => {}), time), baseWith(10));
    expectTypeOf(player).toEqualTypeOf<Player>();
    expectTypeOf(player).toMatchTypeOf<RunHandle>();
    expectTypeOf(player.seek).parameters.toEqualTypeOf<[frame: number]>();
    expectTypeOf(player.on).toBeCallableWith('frame', (k: number) => void k);
    expectTypeOf(player.on).toBeCallableWith('end', () => {});
  });
  test('a stage exposes its time, player and renderer', () => {
    const stage = createStage(canvas);
    expectTypeOf(stage).toEqualTypeOf<Stage>();
    expectTypeOf(stage.player).toEqualTypeOf<Player | null>();
    expectTypeOf(run(withTime(map(linear(numberInterp, 0, 1), () => () => {}), stage.time), baseWith(3))).toEqualTypeOf<Player>();
  });
});

describe('hosts', () => {
  test('the real DOM and three.js objects fit the loop and page-state helpers', () => {
    expectTypeOf(rafLoop(win)).toEqualTypeOf<FrameLoop>();
    expectTypeOf(rendererLoop(renderer)).toEqualTypeOf<FrameLoop>();
    expectTypeOf(documentVisibility(doc)).toEqualTypeOf<VisibilitySource>();
    expectTypeOf(prefersReducedMotion(win)).toEqualTypeOf<() => boolean>();
    expectTypeOf(frameTime({ loop: rendererLoop(renderer), reducedMotion: prefersReducedMotion(), visibility: documentVisibility() })).toEqualTypeOf<FrameTime>();
  });
});

describe('bindings, curves, textures', () => {
  test('bindings take core tuples or three.js values and return action streams', () => {
    const mesh = new Mesh();
    expectTypeOf(bindPosition(linear(vec3Interp, [0, 0, 0], [1, 2, 3]), mesh)).toEqualTypeOf<ActionStream>();
    expectTypeOf(bindPosition(linear(vector3Interp, new Vector3(), new Vector3()), mesh)).toEqualTypeOf<ActionStream>();
    expectTypeOf(bindQuaternion(linear(quatSlerp, [1, 0, 0, 0], [0, 1, 0, 0]), mesh)).toEqualTypeOf<ActionStream>();
    expectTypeOf(bindQuaternion(linear(quaternionInterp, new Quaternion(), new Quaternion()), mesh)).toEqualTypeOf<ActionStream>();
    expectTypeOf(bindRotation(linear(vec3Interp, [0, 0, 0], [1, 2, 3]), mesh)).toEqualTypeOf<ActionStream>();
    expectTypeOf(bindColor(linear(colorInterp, new Color(), new Color()), new Color())).toEqualTypeOf<ActionStream>();
    expectTypeOf(bindUniform(linear(numberInterp, 0, 1), { value: 0 })).toEqualTypeOf<ActionStream>();
    expectTypeOf(bindUniform(linear(vector3Interp, new Vector3(), new Vector3()), { value: new Vector3() })).toEqualTypeOf<ActionStream>();
    // @ts-expect-error a number stream is not a position
    bindPosition(linear(numberInterp, 0, 1), mesh);
    // @ts-expect-error a number stream cannot drive a Vector3 uniform
    bindUniform(linear(numberInterp, 0, 1), { value: new Vector3() });
  });
  test('curves and textures return three.js objects', () => {
    const c = bezier(vec3Interp, [0, 0, 0], [1, 1, 0], [2, -1, 0], [3, 0, 0]);
    expectTypeOf(curveGeometry(c, baseWith(10))).toEqualTypeOf<BufferGeometry>();
    expectTypeOf(curvePoints(c, baseWith(10))).toEqualTypeOf<Points>();
    expectTypeOf(curveLine(c, baseWith(10))).toEqualTypeOf<Line>();
    expectTypeOf(fillDataTexture).returns.toEqualTypeOf<DataTexture>();
  });
});
