/**
 * The editor's handle on the TypeScript worker: whether the types are loaded, and the worker once
 * they are. Every language feature (completion, hover, signature help, lints, definitions) asks
 * through this, so each can say "loading types…" instead of answering nothing while the worker
 * is still starting.
 * @module
 */
import type * as Comlink from 'comlink';
import type { KinemaWorkerApi } from './ts-worker.js';

/** The worker's API as seen from the page. */
export type LanguageWorker = Comlink.Remote<KinemaWorkerApi>;

/** The worker, and whether the types are loaded. */
export interface LanguageClient {
  /** The path of the edited program in the worker's file system. */
  readonly path: string;
  /** `true` once the types are loaded (the worker answers). */
  isReady(): boolean;
  /** Resolves to the worker once the types are loaded. */
  readonly ready: Promise<LanguageWorker>;
}

/** What hover and completion show while the types load. */
export const LOADING_TYPES = 'loading types…';

/** The identifier around `pos` of `text` (from, to), or `null` when `pos` is not on one. */
export function identifierAt(text: string, pos: number): { from: number; to: number } | null {
  let from = pos;
  let to = pos;
  while (from > 0 && /[\w$]/.test(text.charAt(from - 1))) from--;
  while (to < text.length && /[\w$]/.test(text.charAt(to))) to++;
  return from < to ? { from, to } : null;
}
