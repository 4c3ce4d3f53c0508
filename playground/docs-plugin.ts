/**
 * The docs site (`npm run docs`: TypeDoc into `docs/site/`) served by the playground at `docs/`:
 *
 * - **Dev** (`npm start`): `/docs/…` is served from `docs/site/`, built first if it is missing or
 *   older than its sources (the packages' sources, `docs/index.md`, `docs/guide/*.md`, the
 *   TypeDoc config and plugin).
 * - **Build** (`npm run build -w playground`): the site, built the same way when stale, is copied
 *   to `dist/docs/`. If TypeDoc fails (a warning is an error: a broken `{@link}`, an unexported
 *   type in a signature), the app is built without `docs/` and the build warns with TypeDoc's
 *   output; `npm run docs` and `tests/e2e/docs.test.ts` fail on it.
 *
 * The pages carry their own Content-Security-Policy ({@link docsCsp} in `csp.ts`): TypeDoc's pages
 * run one inline script (the colour theme), allowed by its hash, and nothing else inline. In the
 * build each page gets it as a `<meta>` (static hosts send no headers); the dev and preview
 * servers also send it as a header, replacing the editor's policy that `csp.ts`'s plugin set for
 * paths ending in `/index.html`.
 */
import { execFile } from 'node:child_process';
import { createHash } from 'node:crypto';
import { cpSync, existsSync, mkdirSync, readdirSync, readFileSync, renameSync, rmSync, statSync, writeFileSync } from 'node:fs';
import { extname, join, normalize, resolve, sep } from 'node:path';
import { fileURLToPath } from 'node:url';
import type { Connect, Plugin } from 'vite';
import { docsCsp } from './csp.ts';

const repo = resolve(fileURLToPath(new URL('..', import.meta.url)));
/** Where `npm run docs` writes the site. */
export const SITE_DIR = join(repo, 'docs', 'site');

const MIME: Record<string, string> = {
  '.html': 'text/html; charset=utf-8',
  '.js': 'text/javascript; charset=utf-8',
  '.css': 'text/css; charset=utf-8',
  '.json': 'application/json; charset=utf-8',
  '.svg': 'image/svg+xml',
  '.png': 'image/png',
  '.md': 'text/markdown; charset=utf-8',
  '.txt': 'text/plain; charset=utf-8',
};

function newestMtime(path: string): number {
  if (!existsSync(path)) return 0;
  const s = statSync(path);
  if (!s.isDirectory()) return s.mtimeMs;
  let newest = s.mtimeMs;
  for (const name of readdirSync(path)) newest = Math.max(newest, newestMtime(join(path, name)));
  return newest;
}

/** Whether `docs/site` is missing or older than anything it is built from. */
export function siteIsStale(): boolean {
  const index = join(SITE_DIR, 'api-index.json');
  if (!existsSync(index)) return true;
  const built = statSync(index).mtimeMs;
  const sources = ['packages/core/src', 'packages/webgl/src', 'docs/guide', 'docs/index.md', 'docs/typedoc', 'typedoc.json'];
  return sources.some((p) => newestMtime(join(repo, p)) > built);
}

let building: Promise<void> | null = null;

/** Builds the site with TypeDoc (the root `typedoc.json`) unless it is up to date. */
export function ensureSite(log: (line: string) => void = () => {}): Promise<void> {
  if (!siteIsStale()) return Promise.resolve();
  building ??= new Promise<void>((ok, fail) => {
    const started = Date.now();
    const typedoc = join(repo, 'node_modules', 'typedoc', 'bin', 'typedoc');
    // Built aside and swapped in, so a concurrent build (dev server and a test build) never
    // copies a half-written site.
    const aside = join(repo, 'docs', `.site-${process.pid}`);
    execFile(process.execPath, [typedoc, '--out', aside], { cwd: repo, maxBuffer: 16 << 20 }, (error, stdout, stderr) => {
      building = null;
      if (error) {
        rmSync(aside, { recursive: true, force: true });
        fail(new Error(`docs: typedoc failed:\n${stdout}${stderr}`));
      } else {
        rmSync(SITE_DIR, { recursive: true, force: true });
        renameSync(aside, SITE_DIR);
        log(`docs: built docs/site in ${((Date.now() - started) / 1000).toFixed(1)} s`);
        ok();
      }
    });
  });
  return building;
}

/** The sha256 sources of the inline scripts of TypeDoc's pages (one per distinct script). */
export function inlineScriptHashes(html: string): string[] {
  const hashes = new Set<string>();
  for (const m of html.matchAll(/<script>([\s\S]*?)<\/script>/g)) hashes.add(`'sha256-${createHash('sha256').update(m[1] ?? '').digest('base64')}'`);
  return [...hashes];
}

/** The policy of a docs page (by the inline scripts of the site's index page). */
function sitePolicy(dir: string): string {
  const index = join(dir, 'index.html');
  return docsCsp(existsSync(index) ? inlineScriptHashes(readFileSync(index, 'utf8')) : []);
}

function htmlFiles(dir: string, out: string[] = []): string[] {
  for (const name of readdirSync(dir)) {
    const p = join(dir, name);
    if (statSync(p).isDirectory()) htmlFiles(p, out);
    else if (name.endsWith('.html')) out.push(p);
  }
  return out;
}

/** Serves `docs/site` at `/docs/` (dev) and copies it to `<outDir>/docs/` (build). */
export function docsSite(): Plugin {
  let outDir = resolve(repo, 'playground', 'dist');
  const serve =
    (dir: () => string, prepare: () => Promise<void>): Connect.NextHandleFunction =>
    (req, res, next) => {
      const url = new URL(req.url ?? '/', 'http://x');
      if (url.pathname === '/docs') {
        res.statusCode = 301;
        res.setHeader('location', '/docs/');
        res.end();
        return;
      }
      if (!url.pathname.startsWith('/docs/')) {
        next();
        return;
      }
      prepare().then(
        () => {
          const root = dir();
          let rel = normalize(decodeURIComponent(url.pathname.slice('/docs/'.length))).replace(/^[/\\]+/, '');
          if (rel === '' || rel.endsWith(sep) || rel === '.') rel = join(rel, 'index.html');
          const file = join(root, rel);
          if (!file.startsWith(root + sep) || !existsSync(file) || !statSync(file).isFile()) {
            res.statusCode = 404;
            res.setHeader('content-type', 'text/plain; charset=utf-8');
            res.end(`not found: ${url.pathname}`);
            return;
          }
          res.statusCode = 200;
          res.setHeader('content-type', MIME[extname(file)] ?? 'application/octet-stream');
          if (file.endsWith('.html')) res.setHeader('Content-Security-Policy', sitePolicy(root));
          res.end(readFileSync(file));
        },
        (error: unknown) => {
          res.statusCode = 500;
          res.setHeader('content-type', 'text/plain; charset=utf-8');
          res.end(String(error));
        },
      );
    };
  return {
    name: 'kinema-docs',
    configResolved(config) {
      outDir = resolve(config.root, config.build.outDir);
    },
    configureServer(server) {
      server.middlewares.use(serve(() => SITE_DIR, () => ensureSite((l) => server.config.logger.info(l))));
    },
    configurePreviewServer(server) {
      // The built site is in dist/docs: sirv serves it; this only sets the pages' own policy.
      server.middlewares.use((req, res, next) => {
        const path = (req.url ?? '/').split('?')[0] ?? '/';
        if (path.startsWith('/docs/') && (path.endsWith('/') || path.endsWith('.html'))) res.setHeader('Content-Security-Policy', sitePolicy(join(outDir, 'docs')));
        next();
      });
    },
    async closeBundle() {
      if (this.meta?.watchMode || process.env['KINEMA_RUNNER_BUILD'] === '1') return;
      const target = join(outDir, 'docs');
      try {
        await ensureSite((l) => this.info(l));
      } catch (error) {
        // The app builds without its docs (the browser tests of everything else still run);
        // `npm run docs` and tests/e2e/docs.test.ts fail on the same error.
        this.warn(`the docs site is not included: ${String(error)}`);
        rmSync(target, { recursive: true, force: true });
        return;
      }
      rmSync(target, { recursive: true, force: true });
      mkdirSync(target, { recursive: true });
      cpSync(SITE_DIR, target, { recursive: true });
      const meta = `<meta http-equiv="Content-Security-Policy" content="${sitePolicy(target)}"/>`;
      for (const file of htmlFiles(target)) {
        const html = readFileSync(file, 'utf8');
        writeFileSync(file, html.replace(/<head>/, `<head>${meta}`));
      }
    },
  };
}
