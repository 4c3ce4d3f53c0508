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
 * - What the user sees does not change during a session: `begin` covers the canvas with a still
 *   copy of the frame on screen (a 2-D canvas of the same CSS box, `data-export-still`), so the
 *   frames sought and drawn at the export size into the drawing buffer are never shown stretched
 *   into the canvas's box; `end` (or a new load) removes it. The canvas's CSS box never changes.
 *   `<html data-exporting="true">` while a session is open.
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
  /** The still over the canvas while the session runs, or `null`. */
  still: HTMLCanvasElement | null;
}

let session: Session | null = null;

function frameOf(p: Player): number {
  const f: unknown = p.frame;
  return typeof f === 'number' && Number.isSafeInteger(f) && f >= 0 ? f : 0;
}

/**
 * The drawing buffer of `stage`'s renderer as straight-alpha RGBA rows, top to bottom, in the
 * array `make(length)` returns (a `Uint8Array` for PNG files, an `ImageData`'s array for a still).
 * Call it right after a render, in the same task, so the buffer still holds that frame.
 */
export function drawingBufferPixels<A extends Uint8Array | Uint8ClampedArray>(stage: Stage, make: (length: number) => A): { width: number; height: number; data: A } {
  const gl = stage.renderer.getContext();
  const width = gl.drawingBufferWidth;
  const height = gl.drawingBufferHeight;
  const raw = new Uint8Array(width * height * 4);
  gl.readPixels(0, 0, width, height, gl.RGBA, gl.UNSIGNED_BYTE, raw);
  const out = make(raw.length);
  const row = width * 4;
  for (let y = 0; y < height; y++) {
    const from = (height - 1 - y) * row;
    const to = y * row;
    for (let i = 0; i < row; i += 4) {
      const a = raw[from + i + 3] as number;
      // The drawing buffer is premultiplied; PNG and ImageData pixels are not.
      const k = a === 0 || a === 255 ? 1 : 255 / a;
      out[to + i] = Math.min(255, Math.round((raw[from + i] as number) * k));
      out[to + i + 1] = Math.min(255, Math.round((raw[from + i + 1] as number) * k));
      out[to + i + 2] = Math.min(255, Math.round((raw[from + i + 2] as number) * k));
      out[to + i + 3] = a;
    }
  }
  return { width, height, data: out };
}

/**
 * A 2-D canvas showing the stage's frame as it is on screen, placed exactly over the stage's
 * canvas (same offsets and CSS size); `null` when the canvas is not in a document.
 */
function coverWithStill(stage: Stage): HTMLCanvasElement | null {
  const canvas = stage.renderer.domElement;
  const parent = canvas.parentElement;
  if (!parent) return null;
  // Drawn and read in one task: the drawing buffer holds this frame (no preserveDrawingBuffer needed).
  stage.renderer.setRenderTarget(null);
  stage.render();
  const gl = stage.renderer.getContext();
  const width = gl.drawingBufferWidth;
  const height = gl.drawingBufferHeight;
  if (width < 1 || height < 1) return null;
  const still = document.createElement('canvas');
  still.width = width;
  still.height = height;
  const ctx = still.getContext('2d');
  if (!ctx) return null;
  const image = ctx.createImageData(width, height);
  drawingBufferPixels(stage, () => image.data);
  ctx.putImageData(image, 0, 0);
  still.dataset['exportStill'] = 'true';
  still.setAttribute('aria-hidden', 'true');
  still.style.cssText = `position: absolute; display: block; left: ${canvas.offsetLeft}px; top: ${canvas.offsetTop}px; width: ${canvas.clientWidth}px; height: ${canvas.clientHeight}px; pointer-events: none;`;
  canvas.after(still);
  return still;
}

/**
 * Starts an export of `target` (ending any earlier session first). With `cover` (the editor's
 * range export) the canvas is covered by a still of what it shows until the session ends.
 */
export function beginExport(target: ExportTarget, cover = true): void {
  if (session) endExport();
  const p = target.player;
  const playing = p?.playing === true;
  p?.pause();
  const still = cover ? coverWithStill(target.stage) : null;
  session = { target, frame: p ? frameOf(p) : 0, playing, projection: null, width: target.stage.width, height: target.stage.height, still };
  document.documentElement.dataset['exporting'] = 'true';
}

/** Removes the still of `s` and the exporting flag. */
function uncover(s: Session): void {
  s.still?.remove();
  s.still = null;
  delete document.documentElement.dataset['exporting'];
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
  if (!session || session.target !== target) beginExport(target, false);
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
  // The canvas shows the frame again: the still goes.
  uncover(s);
  if (s.playing) p?.play();
}

/** Forgets the session without touching the program (it is being replaced by a new load). */
export function dropExport(target: ExportTarget): void {
  if (session?.target === target) {
    uncover(session);
    session = null;
  }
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
  if (session) uncover(session);
  session = null;
}
