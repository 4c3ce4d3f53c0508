/**
 * `@kinema/core`: generic interpolation, lazy random-access streams and time, a TypeScript port of
 * the Haskell library *Motion*. No DOM, no three.js, no run-time imports.
 * @packageDocumentation
 */
export type { VectorSpace, Metric, AnyVectorSpace, AnyMetric } from './interp/structure.js';
export { MAX_SIZE, MAX_BASE_VALUE, MAX_MAGNITUDE } from './errors.js';
export type { Interp, FlatLayout, AnyInterp, InterpValue, Vec2, Vec3, Vec4, Color4, VecInterp, ProductInterp } from './interp/interp.js';
export {
  interpF,
  lerp,
  roundHalfEven,
  numberInterp,
  integerInterp,
  byteInterp,
  bytePaperInterp,
  vec2Interp,
  vec3Interp,
  vec4Interp,
  color4Interp,
  tupleInterp,
  structInterp,
  arrayInterp,
  mapInterp,
  smoothInterp,
} from './interp/interp.js';
export { type Rgba, oklabInterp, srgbToOklab, oklabToSrgb, srgbToOklabInto, oklabToSrgbInto, srgbToLinear, linearToSrgb } from './interp/oklab.js';
export {
  type HueInterpolation,
  type GamutMapping,
  type ColorInterpOptions,
  type OklchInterpOptions,
  OKLCH_ACHROMATIC_EPSILON,
  oklchInterp,
  oklabInterpWith,
  srgbInterp,
  gamutMapSrgb,
  inSrgbGamut,
  fixHues,
  srgbToOklch,
  srgbToOklchInto,
  oklchToSrgb,
} from './interp/oklch.js';
export {
  type Quat,
  qscale,
  qadd,
  qdot,
  qnormalize,
  qmul,
  qconjugate,
  qinverse,
  qlog,
  qexp,
  quatAngle,
  quatFromAxisAngle,
  quatSlerp,
  quatSlerpShortest,
} from './quat/quat.js';
export { type QuatSplineOptions, quatAlign, squad, squadControlPoint, quatSpline } from './quat/spline.js';
export { baseWith, baseBy, baseTranslate, baseScale, baseRotate, baseDownSample } from './base/base.js';
export type { Base, Frames, Stream, InfiniteStream, FiniteStream, StreamValue, StreamExtras, Fill, NumericArray } from './stream/stream.js';
export { makeStream, pointwise, frames, sample, take } from './stream/stream.js';
export {
  type WindowSegment,
  constant,
  constantValue,
  linear,
  bezier,
  bezier as bézier,
  catmullRom,
  bSpline,
  slidingWindow,
  bezierAt,
  catmullRomAt,
  bSplineAt,
} from './stream/generators.js';
export { type CatmullRomOptions, type SlidingWindowOptions, catmullRomKnotsAt } from './stream/splines.js';
export { DERIVATIVE_STEP, derivative } from './stream/derivative.js';
export { type PathRotationOptions, pathRotation } from './stream/orient.js';
export { type ArcLengthOptions, type ArcLengthTable, arcLength, arcLengthTable, constantSpeed, isPeriodic } from './stream/arc-length.js';
export {
  zip,
  map,
  withBase,
  repeat,
  repeatDropped,
  loop,
  loopDropped,
  seq,
  reverse,
  rock,
  par,
  unriffle,
} from './stream/combinators.js';
export { type Easing, type EasingName, type StepPosition, ease, easings, steps, cubicBezierEasing } from './stream/ease.js';
export { type LinearStop, cssEasing, linearEasing } from './stream/css-easing.js';
export { type EasingInPlace, easingInPlace } from './stream/easing-in-place.js';
export { type NumericStream, sampleInto } from './stream/sample-into.js';
export {
  type FramePolicy,
  type AmplitudePolicy,
  type ReduceMotionPolicy,
  reduceMotion,
  reduceFrames,
  onReducedMotion,
  reducedMotionFrames,
} from './stream/reduce-motion.js';
export { type Timeline, type Binding, type BindingOptions, createTimeline } from './timeline/timeline.js';
export { type TimelineGroup } from './timeline/timeline.js';
export { slerpFill } from './quat/slerp.js';
export { type SlerpRegime } from './quat/slerp.js';
export { type LinearForm, linearForm } from './fast/linear-form.js';
export { byteColorFill } from './interp/bytes.js';
export { type TypedBase, typedBase } from './fast/typed-base.js';
export type { Action, ActionStream, RunHandle, Time, Sequence } from './time/types.js';
export {
  type Scheduler,
  type TimerTimeOptions,
  type TimerHandle,
  type Directive,
  type CallbackHandle,
  type CallbackTime,
  withTime,
  run,
  parSequences,
  instantaneous,
  systemScheduler,
  timerTime,
  callbackTime,
} from './time/time.js';
export { type Keyframe, keyframes } from './motion/keyframes.js';
export {
  type SpringOptions,
  type SpringParameters,
  type SpringRegime,
  type SpringEasing,
  type SpringStreamOptions,
  type RetargetOptions,
  type Spring,
  springEasing,
  springParameters,
  spring,
  retarget,
} from './motion/spring.js';
export { type NoiseOptions, NOISE_SLOPE, noise, noiseVec, noiseLipschitz } from './stream/noise.js';
export {
  type Clip,
  type Placed,
  type RepeatOptions,
  isClip,
  clip,
  track,
  sequence,
  overlap,
  offset,
  label,
  reverseClip,
  repeatClip,
  normalized,
  clipTimes,
} from './motion/clips.js';
export { type Position, type Score, type ScoreBuilder, type ScoreEntry, score } from './motion/score.js';
export { type StaggerOptions, stagger } from './motion/stagger.js';
export { type Description, type DescribeOptions, type Describable, type SourceLocation, describe, annotate, descriptionLabel, formatDescription } from './stream/describe.js';
