/**
 * The gallery as the tests see it: the example slugs (one file per example in
 * `playground/examples/`) and the frames each is screenshotted at.
 */
import { readdirSync, readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';

/** The examples folder. */
export const EXAMPLES_DIR = fileURLToPath(new URL('../../playground/examples/', import.meta.url));

/** Slugs of every gallery example: each `playground/examples/<slug>.ts` with a default export. */
export function exampleSlugs(): string[] {
  return readdirSync(EXAMPLES_DIR)
    .filter((file) => file.endsWith('.ts') && !file.endsWith('.d.ts'))
    .filter((file) => /^export default\b/m.test(readFileSync(EXAMPLES_DIR + file, 'utf8')))
    .map((file) => file.slice(0, -3))
    .sort();
}

/**
 * Frames chosen for the paper demos (start, middle, late; static demos: one frame). Other
 * examples get frames from their player's length (see `framesFor`).
 */
export const CHOSEN_FRAMES: Readonly<Record<string, readonly number[]>> = {
  simple: [0],
  'bez-curve': [0],
  // 21 frames, 200 ms apart; the points accumulate.
  'bez-curve-time': [0, 10, 20],
  // A 180-frame cycle (infD on baseWith 180): rotation 0°, 84°, 252°.
  scene: [0, 42, 126],
  'scene-interaction': [0, 42, 126],
  // 101 frames played once.
  'scene-q': [0, 50, 100],
  // Z (46 frames), then Y (45), then X (45): one frame in each phase.
  texture: [0, 60, 110],
  // The further examples (infinite loops): frames spread over one cycle.
  'camera-flight': [0, 120, 400], // a 480-frame lap
  easings: [0, 60, 180], // 120 frames there, 120 back
  pendulum: [0, 15, 45], // one swing is 60 frames
  'procedural-texture': [0, 20, 50], // a 64-frame cycle
  stagger: [0, 60, 150], // rise then fall, 181 frames
  'spring-retarget': [0, 25, 50], // heading out, swung round by a retarget, the third leg
  choreography: [0, 60, 110], // a 186-frame cycle: hovering, landed (2 s), turning orange (3.7 s)
  'constant-speed-flight': [0, 120, 250], // a 360-frame lap: a long leg, the far side, the climb
};

/** Frames to screenshot for an example whose player has `length` frames (`null`: no player, a static demo). */
export function framesFor(slug: string, length: number | null): readonly number[] {
  const chosen = CHOSEN_FRAMES[slug];
  if (chosen !== undefined) return chosen;
  if (length === null || length <= 1) return [0];
  if (!Number.isFinite(length)) return [0, 15, 45];
  return [0, Math.floor(length / 2), length - 1];
}

