/**
 * Development only (`npm start`): the TypeScript worker's two big modules are served as static,
 * untransformed files instead of through Vite's dependency optimiser and transform pipeline.
 *
 * - `typescript` (9 MB) is `typescript/lib/typescript.js` with one line appended
 *   (`export default ts;`: the file assigns its API to a top-level `var ts` when there is no
 *   CommonJS `module`), so it needs no pre-bundling: it is left out of `optimizeDeps` (which also
 *   makes the optimiser's first run much shorter) and resolved, for the browser only, to
 *   {@link TYPESCRIPT_URL}.
 * - `virtual:kinema-editor-types` (the worker's virtual files, `editor-types.ts`) is generated
 *   once and kept until a package source changes, instead of being regenerated and transformed
 *   per dev-server start and per request.
 *
 * Both URLs carry a version (TypeScript's; a hash of the files), and are sent with
 * `Cache-Control: immutable`, so a reload takes them from the browser's cache, and V8 can reuse
 * its compiled code of TypeScript. The production build is unchanged (both are bundled into the
 * worker).
 * @module
 */
import { createHash } from 'node:crypto';
import { readFileSync } from 'node:fs';
import { join, resolve, sep } from 'node:path';
import ts from 'typescript';
import type { Connect, Plugin } from 'vite';
import { EDITOR_TYPES_ID, editorTypeFiles } from './editor-types.ts';

/** Where the dev server serves TypeScript as an ES module. */
export const TYPESCRIPT_URL = `/@kinema-static/typescript-${ts.version}.mjs`;
const TYPES_PREFIX = '/@kinema-static/editor-types-';

/** TypeScript's `lib/typescript.js` as an ES module (its API as the default export). */
export function typescriptModule(repo: string): string {
  const source = readFileSync(join(repo, 'node_modules', 'typescript', 'lib', 'typescript.js'), 'utf8');
  // The sourceMappingURL comment stays last; its map sits next to the file, not here.
  return `${source.replace(/\n\/\/# sourceMappingURL=\S+\s*$/, '\n')}\nexport default ts;\n`;
}

/** The dev-only plugin; `repo` is the repository root. */
export function devStatic(repo: string): Plugin {
  const packages = resolve(repo, 'packages') + sep;
  let typescript: Buffer | null = null;
  let types: { url: string; body: Buffer } | null = null;
  const editorTypes = (): { url: string; body: Buffer } => {
    if (!types) {
      const files = editorTypeFiles(repo);
      const body = Buffer.from(`export default JSON.parse(${JSON.stringify(JSON.stringify(files))});\n`);
      types = { url: `${TYPES_PREFIX}${createHash('sha256').update(body).digest('hex').slice(0, 16)}.mjs`, body };
    }
    return types;
  };
  const send = (res: Parameters<Connect.NextHandleFunction>[1], body: Buffer): void => {
    res.statusCode = 200;
    res.setHeader('content-type', 'text/javascript; charset=utf-8');
    res.setHeader('cache-control', 'public, max-age=31536000, immutable');
    res.setHeader('content-length', String(body.length));
    res.end(body);
  };
  return {
    name: 'kinema-dev-static',
    apply: 'serve',
    enforce: 'pre',
    config(config) {
      // In place: a returned `include` would be concatenated with the configured one.
      const deps = (config.optimizeDeps ??= {});
      deps.include = (deps.include ?? []).filter((d) => d !== 'typescript');
      deps.exclude = [...(deps.exclude ?? []), 'typescript'];
    },
    resolveId(id) {
      // The browser's modules only (the dev server's own Node code keeps the real package).
      if (this.environment.config.consumer !== 'client') return null;
      if (id === 'typescript') return TYPESCRIPT_URL;
      if (id === EDITOR_TYPES_ID) return editorTypes().url;
      return null;
    },
    load(id) {
      // Vite's pre-transform of imported URLs asks for these modules too; the browser's requests
      // never reach the transform pipeline (the middleware below answers them first), so the
      // module graph only needs a placeholder, not 9 MB to parse.
      return id === TYPESCRIPT_URL || id.startsWith(TYPES_PREFIX) ? 'export default undefined;' : null;
    },
    configureServer(server) {
      server.middlewares.use((req, res, next) => {
        const path = (req.url ?? '').split('?')[0] ?? '';
        if (path === TYPESCRIPT_URL) send(res, (typescript ??= Buffer.from(typescriptModule(repo))));
        else if (types && path === types.url) send(res, types.body);
        else if (path.startsWith(TYPES_PREFIX)) send(res, editorTypes().body);
        else next();
      });
      server.watcher.on('change', (file) => {
        if (!file.startsWith(packages) || !/[\\/]src[\\/]/.test(file)) return;
        // New files, new URL: the modules importing it are transformed again.
        types = null;
        for (const mod of server.moduleGraph.idToModuleMap.values()) if (mod.file?.endsWith('ts-worker.ts')) server.moduleGraph.invalidateModule(mod);
      });
    },
  };
}
