/**
 * A compact summary of Kinema's public API, `virtual:kinema-api-summary`: for each export of
 * `@kinema/core` and `@kinema/webgl`, its name, kind, declaration (TypeScript's quick info at the
 * declaration, e.g. `function linear<A>(interp: Interp<A>, a: A, b: A): Stream<A>`), TSDoc and
 * tags. The editor answers completion and hover from it while the TypeScript worker is still
 * loading (`src/editor/reference-fallback.ts`), so the summary is small (no lib files, no three.js
 * declarations) and loads in one request.
 *
 * It is computed in Node by TypeScript's language service over the packages' sources and cached
 * on disk (`node_modules/.cache/kinema-api-summary.json`) under a hash of those sources, so a dev
 * server start after the first reads it instead of type-checking again. The dev server computes
 * it in a child process (`node --import tsx playground/api-summary.ts --write-cache`), started
 * with the server, so its own event loop keeps serving meanwhile; it drops the module when a
 * package source changes.
 *
 * Laws (tested in `src/editor/reference-fallback.test.ts`): every export of both packages' index
 * files is listed once per package, with the quick info TypeScript shows for its declaration.
 * @module
 */
import { execFile } from 'node:child_process';
import { createHash } from 'node:crypto';
import { existsSync, mkdirSync, readdirSync, readFileSync, statSync, writeFileSync } from 'node:fs';
import { dirname, join, resolve, sep } from 'node:path';
import ts from 'typescript';
import type { Plugin } from 'vite';

/** The module id the editor imports. */
export const API_SUMMARY_ID = 'virtual:kinema-api-summary';
const RESOLVED = `\0${API_SUMMARY_ID}`;

/** One export of a Kinema package. */
export interface ApiEntry {
  /** `@kinema/core` or `@kinema/webgl`. */
  readonly module: string;
  /** The exported name. */
  readonly name: string;
  /** TypeScript's element kind (`function`, `const`, `interface`, `type`, `class`, …). */
  readonly kind: string;
  /** The declaration as TypeScript's quick info shows it. */
  readonly signature: string;
  /** The TSDoc text (without tags). */
  readonly doc: string;
  /** The TSDoc tags (`@example`, `@param`, …), each as name and text. */
  readonly tags: readonly { readonly name: string; readonly text: string }[];
}

const PACKAGES = ['core', 'webgl'] as const;

function sourceFiles(dir: string): string[] {
  const out: string[] = [];
  for (const name of readdirSync(dir).sort()) {
    const path = join(dir, name);
    if (statSync(path).isDirectory()) out.push(...sourceFiles(path));
    else if (name.endsWith('.ts')) out.push(path);
  }
  return out;
}

/** A hash of everything the summary is computed from (the packages' sources and the TypeScript version). */
export function summaryHash(repo: string): string {
  const h = createHash('sha256').update(ts.version);
  for (const pkg of PACKAGES) {
    const dir = join(repo, 'packages', pkg);
    h.update(readFileSync(join(dir, 'package.json')));
    for (const file of sourceFiles(join(dir, 'src'))) h.update(file.slice(dir.length)).update(readFileSync(file));
  }
  return h.digest('hex');
}

const text = (parts: readonly ts.SymbolDisplayPart[] | undefined): string => (parts ?? []).map((p) => p.text).join('');

/** Computes the summary with TypeScript's language service over the sources in `repo/packages`. */
export function computeApiSummary(repo: string): ApiEntry[] {
  const roots = PACKAGES.map((pkg) => resolve(repo, 'packages', pkg, 'src', 'index.ts'));
  const options: ts.CompilerOptions = {
    target: ts.ScriptTarget.ES2022,
    module: ts.ModuleKind.ESNext,
    moduleResolution: ts.ModuleResolutionKind.Bundler,
    customConditions: ['kinema-source'],
    lib: ['lib.es2022.d.ts', 'lib.dom.d.ts'],
    strict: true,
    skipLibCheck: true,
    noEmit: true,
    allowImportingTsExtensions: true,
    types: [],
  };
  const host: ts.LanguageServiceHost = {
    getCompilationSettings: () => options,
    getScriptFileNames: () => roots,
    getScriptVersion: () => '1',
    getScriptSnapshot: (file) => (existsSync(file) ? ts.ScriptSnapshot.fromString(readFileSync(file, 'utf8')) : undefined),
    getCurrentDirectory: () => repo,
    getDefaultLibFileName: (o) => ts.getDefaultLibFilePath(o),
    fileExists: ts.sys.fileExists,
    readFile: ts.sys.readFile,
    readDirectory: ts.sys.readDirectory,
    directoryExists: ts.sys.directoryExists,
    getDirectories: ts.sys.getDirectories,
    realpath: ts.sys.realpath ?? ((p: string) => p),
  };
  const service = ts.createLanguageService(host);
  const program = service.getProgram();
  if (!program) throw new Error('api-summary: TypeScript made no program');
  const checker = program.getTypeChecker();
  const entries: ApiEntry[] = [];
  PACKAGES.forEach((pkg, i) => {
    const file = program.getSourceFile(roots[i] as string);
    const moduleSymbol = file && checker.getSymbolAtLocation(file);
    if (!moduleSymbol) throw new Error(`api-summary: no module symbol for @kinema/${pkg}`);
    for (const exported of checker.getExportsOfModule(moduleSymbol)) {
      const target = exported.flags & ts.SymbolFlags.Alias ? checker.getAliasedSymbol(exported) : exported;
      const decl = target.valueDeclaration ?? target.declarations?.[0];
      const nameNode = decl && ts.getNameOfDeclaration(decl);
      if (!decl || !nameNode) continue;
      const info = service.getQuickInfoAtPosition(decl.getSourceFile().fileName, nameNode.getStart());
      if (!info) continue;
      entries.push({
        module: `@kinema/${pkg}`,
        name: exported.getName(),
        kind: info.kind,
        signature: text(info.displayParts),
        doc: text(info.documentation),
        tags: (info.tags ?? []).map((t) => ({ name: t.name, text: text(t.text) })),
      });
    }
  });
  return entries.sort((a, b) => a.module.localeCompare(b.module) || a.name.localeCompare(b.name));
}

const cacheFile = (repo: string): string => join(repo, 'node_modules', '.cache', 'kinema-api-summary.json');

/** The cached summary if it is of the current sources, else `null`. */
function cachedSummary(repo: string, hash: string): ApiEntry[] | null {
  try {
    const cached = JSON.parse(readFileSync(cacheFile(repo), 'utf8')) as { hash: string; entries: ApiEntry[] };
    return cached.hash === hash ? cached.entries : null;
  } catch {
    // No cache yet, or an unreadable one.
    return null;
  }
}

/** The summary, from the disk cache when the sources are unchanged, else computed and cached. */
export function apiSummary(repo: string): ApiEntry[] {
  const hash = summaryHash(repo);
  const cached = cachedSummary(repo, hash);
  if (cached) return cached;
  const cache = cacheFile(repo);
  const entries = computeApiSummary(repo);
  try {
    mkdirSync(dirname(cache), { recursive: true });
    writeFileSync(cache, JSON.stringify({ hash, entries }));
  } catch {
    // A read-only node_modules only loses the cache.
  }
  return entries;
}

/** The Vite plugin serving {@link API_SUMMARY_ID}; `repo` is the repository root. */
export function apiSummaryModule(repo: string): Plugin {
  const packages = resolve(repo, 'packages') + sep;
  let pending: Promise<ApiEntry[]> | null = null;
  let serving = false;
  const inProcess = (): Promise<ApiEntry[]> =>
    new Promise((ok, fail) => {
      try {
        ok(apiSummary(repo));
      } catch (error) {
        fail(error);
      }
    });
  // The dev server: in a child process (TypeScript type-checks the packages for seconds), unless cached.
  const inChild = (): Promise<ApiEntry[]> => {
    const cached = cachedSummary(repo, summaryHash(repo));
    if (cached) return Promise.resolve(cached);
    return new Promise((ok, fail) => {
      execFile(process.execPath, ['--import', 'tsx', resolve(repo, 'playground', 'api-summary.ts'), '--write-cache', repo], { cwd: repo }, (error) => {
        if (error) fail(error);
        else ok(apiSummary(repo));
      });
    });
  };
  const compute = (): Promise<ApiEntry[]> => (pending ??= serving ? inChild().catch(inProcess) : inProcess());
  return {
    name: 'kinema-api-summary',
    resolveId(id) {
      return id === API_SUMMARY_ID ? RESOLVED : null;
    },
    async load(id) {
      if (id !== RESOLVED) return null;
      const entries = await compute();
      for (const pkg of PACKAGES) for (const file of sourceFiles(join(repo, 'packages', pkg, 'src'))) this.addWatchFile(file);
      return `export default JSON.parse(${JSON.stringify(JSON.stringify(entries))});`;
    },
    configureServer(server) {
      serving = true;
      void compute().catch(() => undefined);
      server.watcher.on('change', (file) => {
        if (!file.startsWith(packages) || !/[\\/]src[\\/]/.test(file)) return;
        pending = null;
        const mod = server.moduleGraph.getModuleById(RESOLVED);
        if (mod) server.moduleGraph.invalidateModule(mod);
      });
    },
  };
}

// `node --import tsx playground/api-summary.ts --write-cache <repo>`: computes and caches the summary.
if (process.argv[2] === '--write-cache' && process.argv[3]) apiSummary(process.argv[3]);
