/**
 * The gallery as loadable program modules: every `examples/<slug>.ts`, with its types stripped
 * (oxc), is emitted by the build as `examples/<slug>.js` and served by the dev server at the same
 * path. The modules keep their bare imports (`@kinema/core`, `@kinema/webgl`, `three`, `three/addons/…`),
 * so the page that imports one resolves them (an import map, or a bundler's resolution) and three.js
 * is loaded once, by the page. `<kinema-player example="<slug>" examples="<base>/examples/">`
 * loads them.
 * @module
 */
import { readFileSync, readdirSync } from 'node:fs';
import { resolve } from 'node:path';
import { transformWithOxc, type Plugin } from 'vite';

/** `examples/<slug>.ts` → `examples/<slug>.js` (build: emitted files; dev: served). */
export function exampleModules(root: string): Plugin {
  const dir = resolve(root, 'examples');
  const slugs = (): string[] =>
    readdirSync(dir)
      .filter((f) => f.endsWith('.ts') && !f.endsWith('.d.ts'))
      .map((f) => f.slice(0, -3));
  const compile = async (slug: string): Promise<string> => {
    const file = resolve(dir, `${slug}.ts`);
    const out = await transformWithOxc(readFileSync(file, 'utf8'), file, { lang: 'ts', sourcemap: false });
    return out.code;
  };
  return {
    name: 'kinema-example-modules',
    async generateBundle() {
      if (process.env['KINEMA_RUNNER_BUILD'] === '1') return;
      for (const slug of slugs()) {
        this.emitFile({ type: 'asset', fileName: `examples/${slug}.js`, source: await compile(slug) });
      }
    },
    configureServer(server) {
      server.middlewares.use((req, res, next) => {
        const m = /^\/examples\/([A-Za-z0-9_-]+)\.js(?:\?.*)?$/.exec(req.url ?? '');
        if (!m?.[1] || !slugs().includes(m[1])) return next();
        compile(m[1]).then(
          (code) => {
            res.setHeader('content-type', 'text/javascript; charset=utf-8');
            res.end(code);
          },
          (err: unknown) => next(err),
        );
      });
    },
  };
}
