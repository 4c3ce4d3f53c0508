/**
 * The TypeScript worker's files as one module, `virtual:kinema-editor-types`: the TypeScript lib
 * files programs see (ES2022 + DOM), the `@kinema/*` sources and package.json files (the editor
 * reads the real sources, for types, TSDoc and go to definition), and the `@types/three` /
 * `@types/webxr` declarations, keyed by their path in the worker's virtual file system.
 *
 * One module instead of one `?raw` import per file: the dev server used to transform and serve
 * about 700 small modules before the worker could start (20–40 s on a loaded machine); now it is
 * one request, in development as in the build. The dev server drops the module when a package
 * source changes, so a reload sees the edit.
 * @module
 */
import { readFileSync, readdirSync, statSync } from 'node:fs';
import { join, relative, resolve, sep } from 'node:path';
import type { Plugin } from 'vite';

/** The module id programs of the playground import. */
export const EDITOR_TYPES_ID = 'virtual:kinema-editor-types';
const RESOLVED = `\0${EDITOR_TYPES_ID}`;

/** Files under `dir` (recursively) whose name satisfies `keep`. */
function walk(dir: string, keep: (name: string) => boolean): string[] {
  const out: string[] = [];
  for (const name of readdirSync(dir).sort()) {
    const path = join(dir, name);
    if (statSync(path).isDirectory()) out.push(...walk(path, keep));
    else if (keep(name)) out.push(path);
  }
  return out;
}

/** The TypeScript lib files programs can reach (what `lib: ['es2022', 'dom', 'dom.iterable']` pulls in). */
function isProgramLib(name: string): boolean {
  return /^lib\.(es5|es20(15|16|17|18|19|20|21|22)[.\w]*|dom[.\w]*|decorators[.\w]*)\.d\.ts$/.test(name);
}

/**
 * Reads every file of the worker's virtual file system. `repo` is the repository root (where
 * `node_modules` and `packages` are).
 */
export function editorTypeFiles(repo: string): Record<string, string> {
  const files: Record<string, string> = {};
  const add = (virtual: string, path: string): void => {
    files[virtual] = readFileSync(path, 'utf8');
  };
  const nm = join(repo, 'node_modules');
  for (const path of walk(join(nm, 'typescript', 'lib'), isProgramLib)) add(`/${relative(join(nm, 'typescript', 'lib'), path)}`, path);
  for (const pkg of ['core', 'webgl']) {
    const dir = join(repo, 'packages', pkg);
    add(`/node_modules/@kinema/${pkg}/package.json`, join(dir, 'package.json'));
    for (const path of walk(join(dir, 'src'), (n) => n.endsWith('.ts'))) add(`/node_modules/@kinema/${pkg}/${relative(dir, path).split(sep).join('/')}`, path);
  }
  const three = join(nm, '@types', 'three');
  for (const rel of ['package.json', 'index.d.ts', 'build/three.module.d.ts', 'build/three.core.d.ts', 'examples/jsm/geometries/TeapotGeometry.d.ts']) {
    add(`/node_modules/@types/three/${rel}`, join(three, rel));
  }
  for (const path of walk(join(three, 'src'), (n) => n.endsWith('.d.ts'))) add(`/node_modules/@types/three/${relative(three, path).split(sep).join('/')}`, path);
  for (const rel of ['package.json', 'index.d.ts']) add(`/node_modules/@types/webxr/${rel}`, join(nm, '@types', 'webxr', rel));
  return files;
}

/** The Vite plugin serving {@link EDITOR_TYPES_ID}; `repo` is the repository root. */
export function editorTypes(repo: string): Plugin {
  const packages = resolve(repo, 'packages') + sep;
  return {
    name: 'kinema-editor-types',
    resolveId(id) {
      return id === EDITOR_TYPES_ID ? RESOLVED : null;
    },
    load(id) {
      if (id !== RESOLVED) return null;
      const files = editorTypeFiles(repo);
      // Rebuilds (watch mode) re-read the package sources.
      for (const path of Object.keys(files)) if (path.startsWith('/node_modules/@kinema/')) this.addWatchFile(join(repo, 'packages', path.slice('/node_modules/@kinema/'.length)));
      // A JSON string literal parses much faster than the same object literal.
      return `export default JSON.parse(${JSON.stringify(JSON.stringify(files))});`;
    },
    configureServer(server) {
      server.watcher.on('change', (file) => {
        if (!file.startsWith(packages) || !/[\\/]src[\\/]/.test(file)) return;
        const mod = server.moduleGraph.getModuleById(RESOLVED);
        if (mod) server.moduleGraph.invalidateModule(mod);
      });
    },
  };
}
