// @ts-check
/**
 * The docs site's TypeDoc plugin (loaded by `typedoc.json`):
 *
 * - names the two entry modules by their packages (`@kinema/core`, `@kinema/webgl`) instead of
 *   their folders;
 * - after rendering, writes `api-index.json` into the site: a map from `"<package>:<export>"`
 *   (every export; members of exported interfaces and classes as `"<package>:<Export>.<member>"`)
 *   to the URL of its reference entry relative to the site's root, with the anchor of the entry
 *   on its page. The playground's editor links hover and completion items with it.
 *
 * A dangling URL is an error: every URL in the index must name a page the site has.
 */
import { existsSync, writeFileSync } from 'node:fs';
import { join } from 'node:path';
import { Converter, ReflectionKind, RendererEvent } from 'typedoc';

/** Folder of an entry point → package name. */
const PACKAGES = { 'core/src': '@kinema/core', 'webgl/src': '@kinema/webgl' };

/** @param {import('typedoc').Application} app */
export function load(app) {
  app.converter.on(Converter.EVENT_RESOLVE_BEGIN, (context) => {
    for (const m of context.project.children ?? []) {
      const name = /** @type {Record<string, string>} */ (PACKAGES)[m.name];
      if (name) m.name = name;
    }
  });

  app.renderer.on(RendererEvent.END, (event) => {
    const router = app.renderer.router;
    if (!router) throw new Error('kinema docs plugin: no router');
    /** @type {Record<string, string>} */
    const index = {};
    /** @param {import('typedoc').Reflection} r */
    const urlOf = (r) => {
      if (!router.hasUrl(r)) return undefined;
      let url = router.getFullUrl(r);
      // A function's page: anchor its first signature (the entry a reader wants).
      if (!url.includes('#') && r.isDeclaration() && r.signatures?.[0] && router.hasUrl(r.signatures[0])) {
        const sig = router.getFullUrl(r.signatures[0]);
        if (sig.includes('#')) url = sig;
      }
      return url.replace(/^\.\//, '');
    };
    for (const mod of event.project.children ?? []) {
      if (!mod.name.startsWith('@kinema/')) continue;
      for (const exported of mod.children ?? []) {
        // A re-export (webgl re-exports some of core) links to the entry it re-exports.
        const child = exported.isReference() ? exported.getTargetReflectionDeep() : exported;
        const url = urlOf(child);
        if (!url) continue;
        index[`${mod.name}:${exported.name}`] = url;
        if (child.kindOf(ReflectionKind.Interface | ReflectionKind.Class)) {
          for (const member of child.children ?? []) {
            const murl = urlOf(member);
            if (murl) index[`${mod.name}:${exported.name}.${member.name}`] = murl;
          }
        }
      }
    }
    for (const [key, url] of Object.entries(index)) {
      const page = url.split('#')[0] ?? '';
      if (!existsSync(join(event.outputDirectory, page))) throw new Error(`kinema docs plugin: ${key} → ${url}, a page the site does not have`);
    }
    writeFileSync(join(event.outputDirectory, 'api-index.json'), `${JSON.stringify(index, null, 1)}\n`);
    app.logger.info(`api-index.json: ${Object.keys(index).length} entries`);
  });
}
