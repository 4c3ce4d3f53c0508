/**
 * The playground: two pages (the editor `index.html` and the sandboxed `runner.html`) and the
 * TypeScript worker. `@kinema/*` resolve to their sources through the `kinema-source` condition.
 *
 * The runner lives in `<iframe sandbox="allow-scripts">` (an opaque origin), so the browser fetches
 * its module scripts with CORS. The dev server allows the `null` origin for that; the production
 * build instead ships the runner as one classic (IIFE) script, which needs no CORS, so `dist/`
 * works from any folder of any static server.
 */
import { readFileSync, writeFileSync, readdirSync, unlinkSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { resolve } from 'node:path';
import { build, defaultClientConditions, defineConfig, type Connect, type Plugin } from 'vite';
import { editorCsp, runnerCsp } from './csp.ts';
import { docsSite } from './docs-plugin.ts';
import { editorTypes } from './editor-types.ts';
import { apiSummaryModule } from './api-summary.ts';
import { devStatic } from './dev-static.ts';
import { exampleModules } from './examples-modules.ts';

const root = fileURLToPath(new URL('.', import.meta.url));
const conditions = ['kinema-source', ...defaultClientConditions];
const localOrigin = /^https?:\/\/(?:localhost|127\.0\.0\.1|\[::1\])(?::\d+)?$/;

/**
 * The pages' Content-Security-Policies (`csp.ts`): a `<meta>` first in each page's `<head>`, so the
 * built site carries them on any static host, and the same policy as a header from the dev and
 * preview servers.
 */
function contentSecurityPolicy(): Plugin {
  const runnerUrl = process.env['VITE_RUNNER_URL'];
  // Only the dev server (configureServer) relaxes the runner's connect-src for its hot reload.
  let dev = false;
  const forPath = (path: string): string | null => {
    const page = path.split('?')[0] ?? '';
    if (page.endsWith('/runner.html')) return runnerCsp({ dev, runnerUrl });
    if (page === '/' || page.endsWith('/index.html')) return editorCsp({ dev, runnerUrl });
    return null;
  };
  const headers: Connect.NextHandleFunction = (req, res, next) => {
    const csp = forPath(req.url ?? '/');
    if (csp) res.setHeader('Content-Security-Policy', csp);
    next();
  };
  return {
    name: 'kinema-csp',
    configureServer(server) {
      dev = true;
      server.middlewares.use(headers);
    },
    configurePreviewServer(server) {
      server.middlewares.use(headers);
    },
    transformIndexHtml: {
      order: 'post',
      handler(_html, ctx) {
        const csp = forPath(ctx.path);
        return csp ? [{ tag: 'meta', attrs: { 'http-equiv': 'Content-Security-Policy', content: csp }, injectTo: 'head-prepend' }] : [];
      },
    },
  };
}

/** After the main build: rebuild the runner as a classic IIFE script and point runner.html at it. */
function classicRunner(): Plugin {
  let outDir = resolve(root, 'dist');
  return {
    name: 'kinema-classic-runner',
    apply: 'build',
    configResolved(config) {
      outDir = resolve(config.root, config.build.outDir);
    },
    async closeBundle() {
      if (process.env['KINEMA_RUNNER_BUILD'] === '1') return;
      process.env['KINEMA_RUNNER_BUILD'] = '1';
      try {
        await build({
          configFile: false,
          root,
          logLevel: 'warn',
          resolve: { conditions },
          define: { 'process.env.NODE_ENV': JSON.stringify('production') },
          build: {
            outDir: resolve(outDir, 'assets'),
            emptyOutDir: false,
            copyPublicDir: false,
            sourcemap: false,
            chunkSizeWarningLimit: 4000,
            lib: {
              entry: resolve(root, 'src/runner/main.ts'),
              formats: ['iife'],
              name: 'KinemaRunner',
              fileName: () => 'runner.iife.js',
            },
          },
        });
      } finally {
        delete process.env['KINEMA_RUNNER_BUILD'];
      }
      const htmlPath = resolve(outDir, 'runner.html');
      let html = readFileSync(htmlPath, 'utf8');
      const moduleScript = /<script type="module" crossorigin src="\.\/assets\/(runner-[^"]+\.js)"><\/script>/;
      const m = moduleScript.exec(html);
      html = html.replace(moduleScript, '<script defer src="./assets/runner.iife.js"></script>');
      html = html.replace(/<link rel="modulepreload"[^>]*>\s*/g, '');
      writeFileSync(htmlPath, html);
      // The module build of the runner is unused now; drop it (shared chunks stay for the editor).
      if (m?.[1]) {
        for (const f of readdirSync(resolve(outDir, 'assets'))) {
          if (f === m[1] || f === `${m[1]}.map`) unlinkSync(resolve(outDir, 'assets', f));
        }
      }
    },
  };
}

export default defineConfig({
  root,
  base: './',
  resolve: { conditions },
  server: {
    // The sandboxed runner has the opaque origin `null`; its module scripts are CORS requests.
    cors: { origin: [localOrigin, 'null'] },
  },
  preview: {
    cors: { origin: [localOrigin, 'null'] },
  },
  // The worker bundle has its own plugins: the TypeScript worker imports the editor's type files.
  worker: { format: 'es', plugins: () => [editorTypes(resolve(root, '..'))] },
  optimizeDeps: {
    include: ['typescript', '@typescript/vfs', 'sucrase', 'three', 'lz-string', 'comlink', '@valtown/codemirror-ts', '@valtown/codemirror-ts/worker', 'codemirror'],
  },
  build: {
    target: 'es2022',
    chunkSizeWarningLimit: 12000,
    rolldownOptions: {
      input: {
        index: resolve(root, 'index.html'),
        runner: resolve(root, 'runner.html'),
      },
    },
  },
  // KINEMA_DEV_STATIC=0 serves TypeScript through the dependency optimiser instead (to compare).
  plugins: [...(process.env['KINEMA_DEV_STATIC'] === '0' ? [] : [devStatic(resolve(root, '..'))]), contentSecurityPolicy(), classicRunner(), docsSite(), editorTypes(resolve(root, '..')), exampleModules(root), apiSummaryModule(resolve(root, '..'))],
});
