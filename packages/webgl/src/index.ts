/**
 * `@kinema/webgl`: the three.js adapter of Kinema. Dictionaries for three.js types, the
 * per-instance frame-loop time and its `Player`, `createStage`, bindings that write streams into
 * three.js objects in place, curve geometry and `DataTexture` filling. Nothing touches the DOM at
 * import time.
 * @packageDocumentation
 */
export type {
  FrameLoop,
  VisibilitySource,
  HiddenPolicy,
  FrameTimeOptions,
  PlayerEvents,
  Player,
  FrameTime,
  StageOptions,
  Stage,
} from './types.js';
export {
  vector2Interp,
  vector3Interp,
  vector4Interp,
  quaternionInterp,
  quaternionShortestInterp,
  colorInterp,
  colorOklabInterp,
  eulerInterp,
  type StructuredInterp,
  srgbToOklabInto,
  oklabToSrgbInto,
} from './interp.js';
export { frameTime } from './frame-time.js';
export {
  type AnimationFrameHost,
  type AnimationLoopHost,
  type VisibilityDocument,
  type MediaQueryHost,
  rafLoop,
  rendererLoop,
  documentVisibility,
  prefersReducedMotion,
} from './loops.js';
export { createStage } from './stage.js';
export { type CopyableValue, bindPosition, bindScale, bindQuaternion, bindRotation, bindColor, bindUniform } from './bind.js';
export { curveGeometry, updateCurveGeometry, curvePoints, curveLine } from './curve.js';
export { type DataTextureOptions, fillTextureData, fillDataTexture } from './texture.js';
export { type AlongPathOptions, bindAlongPath } from './along-path.js';
export { type ItemTiming, type InstanceMotion, type ArrayWritable, type ItemMotion, type BufferRange, bindInstanceMatrices, bindAttribute, seekActions } from './buffers.js';
