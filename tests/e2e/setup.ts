/**
 * Global setup of the `e2e` project: builds the packages (`tsc`, for the import-map embedding
 * page) and the playground (Vite's JS API, reusing `playground/vite.config.ts`), serves the
 * playground with `vite preview` and the embedding pages with a small static server, both on
 * 127.0.0.1 with a free port, and hands both URLs to the tests through `provide`/`inject`.
 * The returned teardown closes both servers, so nothing is left running.
 */
import { execFileSync } from 'node:child_process';
import { existsSync } from 'node:fs';
import { createServer, type Server } from 'node:http';
import { readFile, stat } from 'node:fs/promises';
import { extname, join, normalize, resolve, sep } from 'node:path';
import { fileURLToPath } from 'node:url';
import { build, preview, type PreviewServer } from 'vite';
import type { TestProject } from 'vitest/node';

const root = resolve(fileURLToPath(new URL('../..', import.meta.url)));

declare module 'vitest' {
  export interface ProvidedContext {
    /** Base URL of the built playground served by `vite preview`, ending in `/`. */
    playgroundUrl: string;
    /** Base URL of the static server for the embedding pages (repo root, restricted), ending in `/`. */
    staticUrl: string;
    /** Why `tsc` failed to build the packages' `dist` folders, or `''` when it succeeded. */
    packagesError: string;
  }
}

/** Folders (relative to the repo root) the static server may serve; everything else is a 404. */
const STATIC_ALLOWED = ['tests/e2e/embed/', 'packages/core/dist/', 'packages/webgl/dist/', 'node_modules/three/', 'node_modules/mediabunny/dist/'];

const MIME: Record<string, string> = {
  '.html': 'text/html; charset=utf-8',
  '.js': 'text/javascript; charset=utf-8',
  '.mjs': 'text/javascript; charset=utf-8',
  '.map': 'application/json; charset=utf-8',
  '.json': 'application/json; charset=utf-8',
  '.css': 'text/css; charset=utf-8',
  '.png': 'image/png',
};

/**
 * Compiles `@kinema/core` then `@kinema/webgl` to their `dist` folders, like `npm run
 * build:packages`. Returns the compiler's complaint, or `''`: only the embedding test needs the
 * builds, so a failure fails that test instead of every browser test.
 */
function buildPackages(): string {
  const tsc = join(root, 'node_modules', 'typescript', 'bin', 'tsc');
  for (const pkg of ['core', 'webgl']) {
    try {
      execFileSync(process.execPath, [tsc, '-p', join(root, 'packages', pkg, 'tsconfig.build.json')], { cwd: root, encoding: 'utf8', stdio: 'pipe' });
    } catch (error) {
      const out = (error as { stdout?: string; stderr?: string }).stdout ?? '';
      return `tsc -p packages/${pkg}/tsconfig.build.json failed:\n${out}${(error as { stderr?: string }).stderr ?? ''}`;
    }
  }
  return '';
}

/** Starts a static file server for {@link STATIC_ALLOWED} on 127.0.0.1 with a free port. */
async function startStatic(): Promise<{ server: Server; url: string }> {
  const server = createServer((req, res) => {
    void (async () => {
      const pathname = decodeURIComponent(new URL(req.url ?? '/', 'http://x').pathname);
      const rel = normalize(pathname).replace(/^[/\\]+/, '');
      const file = join(root, rel);
      const allowed =
        file.startsWith(root + sep) && STATIC_ALLOWED.some((dir) => (rel.split(sep).join('/') + '/').startsWith(dir));
      try {
        if (!allowed || !(await stat(file)).isFile()) throw new Error('not served');
        const body = await readFile(file);
        res.writeHead(200, { 'content-type': MIME[extname(file)] ?? 'application/octet-stream', 'cache-control': 'no-store' });
        res.end(body);
      } catch {
        res.writeHead(404, { 'content-type': 'text/plain' });
        res.end(`not found: ${pathname}`);
      }
    })();
  });
  await new Promise<void>((ok, fail) => {
    server.once('error', fail);
    server.listen(0, '127.0.0.1', () => ok());
  });
  const address = server.address();
  if (address === null || typeof address === 'string') throw new Error('e2e setup: static server has no port');
  return { server, url: `http://127.0.0.1:${address.port}/` };
}

export default async function setup(project: TestProject): Promise<() => Promise<void>> {
  project.provide('packagesError', buildPackages());

  // `E2E_PLAYGROUND=0` skips the playground (e.g. to run only the embedding test quickly).
  let server: PreviewServer | null = null;
  if (process.env.E2E_PLAYGROUND !== '0') {
    const playground = join(root, 'playground');
    const configFile = join(playground, 'vite.config.ts');
    // A private output folder (gitignored): `npm run build` elsewhere must not swap files under the tests.
    const outDir = join(root, 'tests', 'e2e', '__output__', 'playground-dist');
    const common = {
      root: playground,
      configFile: existsSync(configFile) ? configFile : false,
      logLevel: 'warn',
      // bundlerTimings: the build is slow on a loaded machine by nature; its timing report is noise here.
      build: { outDir, emptyOutDir: true, rolldownOptions: { checks: { bundlerTimings: false } } },
    } as const;
    await build({ ...common, base: './' });
    server = await preview({ ...common, preview: { host: '127.0.0.1', port: 0, strictPort: false, open: false } });
    const address = server.httpServer.address();
    if (address === null || typeof address === 'string') throw new Error('e2e setup: vite preview has no port');
    project.provide('playgroundUrl', `http://127.0.0.1:${address.port}/`);
  } else {
    project.provide('playgroundUrl', '');
  }

  const files = await startStatic();
  project.provide('staticUrl', files.url);

  return async () => {
    await server?.close();
    await new Promise<void>((ok) => files.server.close(() => ok()));
  };
}
