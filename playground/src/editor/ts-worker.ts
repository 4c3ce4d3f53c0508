/**
 * The TypeScript worker: a virtual TypeScript environment (`@typescript/vfs`, TypeScript 5.9 JS
 * API) holding the ES2022 + DOM libs, `@kinema/*` sources, the three.js declarations and the
 * `plot` global, served to CodeMirror through `@valtown/codemirror-ts`'s worker API (Comlink),
 * plus the editor's own language features (`language.ts`: completion with auto-imports, details,
 * signature help, quick fixes, definitions). Everything is bundled, as one module of files
 * (`virtual:kinema-editor-types`, see `playground/editor-types.ts`): nothing is fetched from a CDN.
 * @module
 */
import type { VirtualTypeScriptEnvironment } from '@typescript/vfs';
import * as Comlink from 'comlink';
import { createWorker } from '@valtown/codemirror-ts/worker';
import files from 'virtual:kinema-editor-types';
import * as language from './language.js';
import { environment } from './ts-env.js';

/** When this module ran (its imports, TypeScript among them, loaded and evaluated), epoch ms. */
const evaluatedAt = performance.timeOrigin + performance.now();
let environmentMs = 0;
const base = createWorker(async () => {
  const t0 = performance.now();
  const e = environment(files);
  environmentMs = performance.now() - t0;
  return e;
});
const env = (): VirtualTypeScriptEnvironment | undefined => base.getEnv() as VirtualTypeScriptEnvironment | undefined;

/** What the worker answers: `@valtown/codemirror-ts`'s shape plus the features of `language.ts`. */
export const api = {
  ...base,
  /** `@valtown/codemirror-ts`'s hover, with the docs' reference key of the hovered symbol. */
  getHover: (a: { path: string; pos: number }) => {
    const info = base.getHover(a);
    const e = env();
    const reference = info && e ? language.referenceAt(e, a.path, a.pos) : null;
    return info && reference !== null ? { ...info, reference } : info;
  },
  completions: (a: { path: string; pos: number; explicit: boolean }) => {
    const e = env();
    return e ? language.completions(e, a.path, a.pos, a.explicit) : null;
  },
  completionDetails: (a: { path: string; pos: number; option: Pick<language.CompletionOption, 'label' | 'source' | 'data'> }) => {
    const e = env();
    return e ? language.completionDetails(e, a.path, a.pos, a.option) : null;
  },
  signatureHelp: (a: { path: string; pos: number; trigger: '(' | ',' | null }) => {
    const e = env();
    return e ? language.signatureHelp(e, a.path, a.pos, a.trigger) : null;
  },
  diagnostics: (a: { path: string }) => {
    const e = env();
    return e ? language.diagnostics(e, a.path) : [];
  },
  quickFixes: (a: { path: string; from: number; to: number; code: number }) => {
    const e = env();
    return e ? language.quickFixes(e, a.path, a.from, a.to, a.code) : [];
  },
  /** Where the start-up time went: worker start and module evaluation (epoch ms), building the environment (ms). */
  timings: () => ({ workerStart: performance.timeOrigin, evaluated: evaluatedAt, environmentMs }),
  definition: (a: { path: string; pos: number }) => {
    const e = env();
    return e ? language.definition(e, a.path, a.pos) : null;
  },
};

/** The worker's API as the main thread sees it through Comlink. */
export type KinemaWorkerApi = typeof api;

Comlink.expose(api);
