/**
 * The runner's side of a frame-exact export: every frame is sought, drawn at the export size and
 * read back, with no timing anywhere, so the pixels of frame k are the same on any machine.
 *
 * Laws:
 * - `exportFrame(k, w, h)` draws exactly what `seek(k)` draws, at `w × h`: the drawing buffer is
 *   resized (the CSS size is kept) and the shown camera is refitted to the new aspect: a
 *   perspective camera keeps its vertical field of view, an orthographic one its vertical extent
 *   and centre (its horizontal extent scales with the aspect). At the stage's own size nothing is
 *   refitted.
 * - `begin` pauses the program and remembers its frame and play state; `end` puts back the
 *   stage's size, the camera's projection, that frame and that play state. A session belongs to
 *   one live program: a new load ends it (the new program starts at the stage's size).
 * @module
 */
import type { Player, Stage } from '@kinema/webgl';
import * as THREE from 'three';

/** The parts of the live program an export touches. */
export interface ExportTarget {
  readonly stage: Stage;
  readonly player: Player | null;
  /** The camera the program shows, if it showed one. */
  readonly camera: THREE.Camera | undefined;
}

/** A camera's projection parameters, as they were before the export refitted them. */
type SavedProjection =
  | { readonly kind: 'perspective'; readonly camera: THREE.PerspectiveCamera; readonly aspect: number }
  | { readonly kind: 'orthographic'; readonly camera: THREE.OrthographicCamera; readonly left: number; readonly right: number }
  | null;

/** What the export changed, to be put back. */
interface Session {
  readonly target: ExportTarget;
  readonly frame: number;
  readonly playing: boolean;
  projection: SavedProjection;
  /** The drawing buffer's size now. */
  width: number;
  height: number;
}

let session: Session | null = null;

function frameOf(p: Player): number {
  const f: unknown = p.frame;
  return typeof f === 'number' && Number.isSafeInteger(f) && f >= 0 ? f : 0;
}

/** Starts an export of `target` (ending any earlier session first). */
export function beginExport(target: ExportTarget): void {
  if (session) endExport();
  const p = target.player;
  const playing = p?.playing === true;
  p?.pause();
  session = { target, frame: p ? frameOf(p) : 0, playing, projection: null, width: target.stage.width, height: target.stage.height };
}

/** Puts the projection of `s`'s camera back as it was. */
function restoreProjection(s: Session): void {
  const saved = s.projection;
  if (!saved) return;
  if (saved.kind === 'perspective') saved.camera.aspect = saved.aspect;
  else {
    saved.camera.left = saved.left;
    saved.camera.right = saved.right;
  }
  saved.camera.updateProjectionMatrix();
  s.projection = null;
}

/** Resizes the drawing buffer to `width × height` and refits the camera to that aspect. */
function resize(s: Session, width: number, height: number): void {
  if (s.width === width && s.height === height) return;
  const stage = s.target.stage;
  restoreProjection(s);
  stage.renderer.setSize(width, height, false);
  s.width = width;
  s.height = height;
  if (width === stage.width && height === stage.height) return;
  const camera = s.target.camera;
  const ratio = width / height / (stage.width / stage.height);
  if (camera instanceof THREE.PerspectiveCamera) {
    s.projection = { kind: 'perspective', camera, aspect: camera.aspect };
    camera.aspect *= ratio;
    camera.updateProjectionMatrix();
  } else if (camera instanceof THREE.OrthographicCamera) {
    s.projection = { kind: 'orthographic', camera, left: camera.left, right: camera.right };
    const centre = (camera.left + camera.right) / 2;
    const half = ((camera.right - camera.left) / 2) * ratio;
    camera.left = centre - half;
    camera.right = centre + half;
    camera.updateProjectionMatrix();
  }
}

/**
 * Seeks frame `frame` of the session's program (clamped to its length, as `seek` is), drawn at
 * `width × height`; `read` then reads the drawing buffer. Starts a session if none is open.
 */
export function exportFrame<T>(target: ExportTarget, frame: number, width: number, height: number, read: (stage: Stage) => T): T {
  if (!session || session.target !== target) beginExport(target);
  const s = session as Session;
  resize(s, width, height);
  const p = target.player;
  if (p && p.length > 0) p.seek(Math.max(0, Math.min(Math.floor(frame), p.length === Infinity ? Math.floor(frame) : p.length - 1)));
  return read(target.stage);
}

/** Ends the session: the stage's size, the camera, the frame and the play state come back. */
export function endExport(): void {
  const s = session;
  if (!s) return;
  session = null;
  resize(s, s.target.stage.width, s.target.stage.height);
  restoreProjection(s);
  const p = s.target.player;
  if (p && p.length > 0) p.seek(s.frame);
  else s.target.stage.render();
  if (s.playing) p?.play();
}

/** Forgets the session without touching the program (it is being replaced by a new load). */
export function dropExport(target: ExportTarget): void {
  if (session?.target === target) session = null;
}

/** Whether an export session is open (for the runner's state checks and tests). */
export function exporting(): boolean {
  return session !== null;
}

/**
 * The standalone page's `width`/`height` parameters: frame `frame` drawn at that size exactly as an
 * export draws it (the same resize and refit), for comparisons with exported frames.
 */
export function showAtSize(target: ExportTarget, frame: number, width: number, height: number): void {
  exportFrame(target, frame, width, height, (stage) => stage.render());
  // The page now shows the export size: it stays so (no session to end).
  session = null;
}
