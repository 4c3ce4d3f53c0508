/**
 * Starts the TypeScript worker as soon as the page starts, before the editor's own modules (and
 * their dependencies) have loaded: `index.html` loads this module first, on its own, and
 * `editor.ts` takes the same worker from {@link typesWorker}. With `?types=defer` (tests of the
 * loading state) it does not start until the editor asks for it. It also starts loading the summary
 * of Kinema's exports (`reference-fallback.ts`) that answers while the types load.
 * @module
 */

let worker: Worker | null = null;

/** The TypeScript worker (started on first call). */
export function typesWorker(): Worker {
  worker ??= new Worker(new URL('./ts-worker.ts', import.meta.url), { type: 'module', name: 'kinema-types' });
  return worker;
}

if (typeof location !== 'undefined' && new URLSearchParams(location.search).get('types') !== 'defer') typesWorker();
// The summary that answers while the types load: asked for now too, not once the editor is up.
// (The same module `reference-fallback.ts` imports; the browser loads it once.)
import('virtual:kinema-api-summary').catch(() => undefined);
