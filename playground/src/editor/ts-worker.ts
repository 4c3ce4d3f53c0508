/**
 * The TypeScript worker: a virtual TypeScript environment (`@typescript/vfs`, TypeScript 5.9 JS
 * API) holding the ES2022 + DOM libs, `@kinema/*` sources, the three.js declarations and the
 * `plot` global, served to CodeMirror through `@valtown/codemirror-ts`'s worker API (Comlink).
 * Everything is bundled: nothing is fetched from a CDN.
 * @module
 */
import { createSystem, createVirtualTypeScriptEnvironment } from '@typescript/vfs';
import ts from 'typescript';
import * as Comlink from 'comlink';
import { createWorker } from '@valtown/codemirror-ts/worker';
import { kinemaTypes } from './kinema-types.js';
import globalsDts from './program-globals.d.ts?raw';

const libs = import.meta.glob<string>(
  ['../../../node_modules/typescript/lib/lib.es5.d.ts', '../../../node_modules/typescript/lib/lib.es20{15,16,17,18,19,20,21,22}*.d.ts', '../../../node_modules/typescript/lib/lib.dom*.d.ts', '../../../node_modules/typescript/lib/lib.decorators*.d.ts'],
  { query: '?raw', import: 'default', eager: true },
);

/** Compiler options of programs (what the runner's sucrase accepts, checked strictly). */
export const compilerOptions: ts.CompilerOptions = {
  target: ts.ScriptTarget.ES2022,
  module: ts.ModuleKind.ESNext,
  moduleResolution: ts.ModuleResolutionKind.Bundler,
  customConditions: ['kinema-source'],
  lib: ['lib.es2022.d.ts', 'lib.dom.d.ts', 'lib.dom.iterable.d.ts'],
  strict: true,
  skipLibCheck: true,
  noEmit: true,
  allowImportingTsExtensions: true,
  isolatedModules: true,
  types: [],
};

/** The path of the edited program in the virtual file system. */
export const PROGRAM_PATH = '/program.ts';

async function initialize() {
  const fsMap = new Map<string, string>();
  for (const [path, text] of Object.entries(libs)) fsMap.set(`/${path.split('/').pop() as string}`, text);
  for (const [path, text] of kinemaTypes) fsMap.set(path, text);
  // The three.js declarations are large: a separate chunk, loaded now (after the editor painted).
  const { threeTypes } = await import('./three-types.js');
  for (const [path, text] of threeTypes) fsMap.set(path, text);
  fsMap.set('/program-globals.d.ts', globalsDts);
  const system = createSystem(fsMap);
  return createVirtualTypeScriptEnvironment(system, ['/program-globals.d.ts'], ts, compilerOptions);
}

Comlink.expose(createWorker(initialize));
