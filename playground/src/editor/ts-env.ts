/**
 * The virtual TypeScript environment of programs (`@typescript/vfs`): the compiler options, the
 * program's path, and the root files (the `plot` global and a file importing both Kinema packages,
 * so their exports are in the program before the program imports them). Shared by the worker
 * and the node tests of `language.ts`.
 * @module
 */
import { createSystem, createVirtualTypeScriptEnvironment, type VirtualTypeScriptEnvironment } from '@typescript/vfs';
import ts from 'typescript';
import globalsDts from './program-globals.d.ts?raw';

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

/**
 * A root file that imports both packages, so their exports are in the program (and offered as
 * auto-imports) before the program imports them.
 */
export const PACKAGES_PATH = '/kinema-packages.d.ts';

/** The environment over the given virtual files (path → text). */
export function environment(vfs: Readonly<Record<string, string>>): VirtualTypeScriptEnvironment {
  const fsMap = new Map<string, string>(Object.entries(vfs));
  fsMap.set('/program-globals.d.ts', globalsDts);
  fsMap.set(PACKAGES_PATH, "import '@kinema/core';\nimport '@kinema/webgl';\nexport {};\n");
  const system = createSystem(fsMap);
  return createVirtualTypeScriptEnvironment(system, ['/program-globals.d.ts', PACKAGES_PATH], ts, compilerOptions);
}

