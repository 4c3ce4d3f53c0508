/**
 * Starts the TypeScript worker as soon as the page starts, before the editor's own modules (and
 * their dependencies) have loaded: `index.html` loads this module first, on its own, and
 * `editor.ts` takes the same worker from {@link typesWorker}. With `?types=defer` (tests of the
 * loading state) it does not start until the editor asks for it.
 * @module
 */

let worker: Worker | null = null;

/** The TypeScript worker (started on first call). */
export function typesWorker(): Worker {
  worker ??= new Worker(new URL('./ts-worker.ts', import.meta.url), { type: 'module', name: 'kinema-types' });
  return worker;
}

if (typeof location !== 'undefined' && new URLSearchParams(location.search).get('types') !== 'defer') typesWorker();
