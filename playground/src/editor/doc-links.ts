/**
 * "Reference" links from the editor's hover tooltips and completion info panels to the docs
 * site's entry of the symbol (`docs/`, served by `docs-plugin.ts`), through the site's
 * `api-index.json` (`"@kinema/core:linear"` → `"functions/_kinema_core.linear.html#linear"`).
 *
 * Which entry: the TypeScript worker names it when it can (`reference` of a hover or of a completion
 * item: the declaring package and, for a member, its class or interface, e.g.
 * `"@kinema/core:Timeline.add"`); an entry the index lacks falls back to its owner's page. Else a
 * hover resolves through TypeScript's definition of the hovered symbol (a file of
 * `@kinema/core` or `@kinema/webgl` in the worker's virtual file system names the package), then
 * the symbol's name as the quick info shows it (`Stage.show` for a member, `linear` for an
 * export), falling back to the name of its type's declaration (a local `Stream` links to
 * `Stream`). A completion item links when its label is imported from a `@kinema/*` package in the
 * program (by name, or as a member of a namespace import), or when the item says it comes from
 * one (`detail`). Symbols of other modules (three.js, the DOM) get no link.
 *
 * The index is fetched once, on first use; until it arrives, or if it cannot be loaded (a build
 * without the docs), items simply have no link.
 * @module
 */
import type { Completion, CompletionContext, CompletionResult, CompletionSource } from '@codemirror/autocomplete';
import type { HoverInfo } from '@valtown/codemirror-ts';

/** `"<package>:<export>"` (members `"<package>:<Export>.<member>"`) → URL relative to the site. */
export type ApiIndex = Readonly<Record<string, string>>;

/** Where the docs site is, relative to the editor page. */
export const DOCS_BASE = './docs/';

const PACKAGES = ['@kinema/core', '@kinema/webgl'] as const;
type PackageName = (typeof PACKAGES)[number];

let loading: Promise<ApiIndex | null> | null = null;

/** The site's API index (fetched once; `null` when the site is not there). */
export function loadApiIndex(): Promise<ApiIndex | null> {
  loading ??= fetch(new URL(`${DOCS_BASE}api-index.json`, document.baseURI))
    .then(async (r) => (r.ok ? ((await r.json()) as ApiIndex) : null))
    .catch(() => null);
  return loading;
}

/** The package a virtual file belongs to (`/node_modules/@kinema/core/src/…` → `@kinema/core`). */
export function packageOfFile(fileName: string): PackageName | null {
  const m = /\/@kinema\/(core|webgl)\//.exec(fileName);
  return m ? (`@kinema/${m[1]}` as PackageName) : null;
}

/** The dotted name a quick info shows for its symbol: `Stage.show`, `linear`. */
export function quickInfoName(parts: readonly { text: string; kind: string }[]): string | null {
  const names: string[] = [];
  for (const p of parts) {
    if (names.length > 0 && (p.text === '(' || p.text === ':' || p.text === '<' || p.text === '=' || p.text === '\n')) break;
    if (p.kind.endsWith('Name') && p.kind !== 'parameterName' && p.kind !== 'typeParameterName') names.push(p.text);
    else if (names.length > 0 && p.text !== '.') break;
  }
  return names.length > 0 ? names.join('.') : null;
}

/** The index key and URL of a hovered symbol, or `null`. */
export function hoverReference(info: Pick<HoverInfo, 'quickInfo' | 'typeDef'>, index: ApiIndex): { key: string; url: string } | null {
  const defs = info.typeDef ?? [];
  const def = defs.find((d) => packageOfFile(d.fileName) !== null);
  if (!def) return null;
  const pkg = packageOfFile(def.fileName) as PackageName;
  const name = quickInfoName(info.quickInfo?.displayParts ?? []);
  const candidates = [name, name?.split('.').pop(), def.containerName ? `${def.containerName}.${def.name}` : null, def.name];
  for (const c of candidates) {
    if (!c) continue;
    for (const p of [pkg, ...PACKAGES.filter((q) => q !== pkg)]) {
      const url = index[`${p}:${c}`];
      if (url) return { key: `${p}:${c}`, url };
    }
  }
  return null;
}

/**
 * The index entry of a reference key: the key itself, else (for a member the site does not list)
 * its owner's page (`"@kinema/webgl:Player.seek"` → `"@kinema/webgl:Player"`), else `null`.
 */
export function resolveReference(key: string, index: ApiIndex): { key: string; url: string } | null {
  const url = index[key];
  if (url) return { key, url };
  const dot = key.lastIndexOf('.');
  const colon = key.indexOf(':');
  if (dot > colon && colon > 0) {
    const owner = key.slice(0, dot);
    const ownerUrl = index[owner];
    if (ownerUrl) return { key: owner, url: ownerUrl };
  }
  return null;
}

/** A "Reference" link to an index entry, opening the docs in a new tab. */
export function referenceLink(key: string, url: string): HTMLAnchorElement {
  const a = document.createElement('a');
  a.className = 'doc-link';
  a.href = new URL(`${DOCS_BASE}${url}`, document.baseURI).href;
  a.target = '_blank';
  a.rel = 'noopener';
  a.dataset['testid'] = 'doc-link';
  a.dataset['key'] = key;
  a.textContent = `Reference: ${key.slice(key.indexOf(':') + 1)} ↗`;
  a.title = `${key} in the docs`;
  return a;
}

/** Appends the hovered symbol's reference link to a tooltip (when the index knows it). */
export function appendHoverReference(dom: HTMLElement, info: HoverInfo & { readonly reference?: string }): void {
  void loadApiIndex().then((index) => {
    const ref = index && ((info.reference === undefined ? null : resolveReference(info.reference, index)) ?? hoverReference(info, index));
    if (ref) dom.append(referenceLink(ref.key, ref.url));
  });
}

/** Local name → package, for the names a program imports from `@kinema/*`; and namespace imports. */
export function kinemaImports(source: string): { names: Map<string, { pkg: PackageName; name: string }>; namespaces: Map<string, PackageName> } {
  const names = new Map<string, { pkg: PackageName; name: string }>();
  const namespaces = new Map<string, PackageName>();
  for (const m of source.matchAll(/import\s+(?:type\s+)?\{([^}]*)\}\s*from\s*['"](@kinema\/(?:core|webgl))['"]/g)) {
    for (const spec of (m[1] ?? '').split(',')) {
      const parts = spec.trim().replace(/^type\s+/, '').split(/\s+as\s+/);
      const imported = parts[0]?.trim();
      const local = (parts[1] ?? parts[0])?.trim();
      if (imported && local) names.set(local, { pkg: m[2] as PackageName, name: imported });
    }
  }
  for (const m of source.matchAll(/import\s+\*\s+as\s+([A-Za-z_$][\w$]*)\s+from\s*['"](@kinema\/(?:core|webgl))['"]/g)) namespaces.set(m[1] as string, m[2] as PackageName);
  return { names, namespaces };
}

/** The index key a completion item would link to (before the index is consulted). */
export function completionKey(option: Completion, source: string, before: string): string | null {
  const { names, namespaces } = kinemaImports(source);
  const member = /([A-Za-z_$][\w$]*)\s*\.\s*[\w$]*$/.exec(before);
  if (member) {
    const ns = namespaces.get(member[1] as string);
    return ns ? `${ns}:${option.label}` : null;
  }
  const imported = names.get(option.label);
  if (imported) return `${imported.pkg}:${imported.name}`;
  const from = PACKAGES.find((p) => typeof option.detail === 'string' && option.detail.includes(p));
  return from ? `${from}:${option.label}` : null;
}

type Info = NonNullable<Completion['info']>;

/** An info panel: the item's own info (if any), then its reference link. */
function linkedInfo(own: Completion['info'], key: string): Info {
  return async (completion: Completion) => {
    const index = await loadApiIndex();
    const ref = index && resolveReference(key, index);
    let base: Node | null = null;
    if (typeof own === 'string') base = document.createTextNode(own);
    else if (typeof own === 'function') {
      const r = await own(completion);
      base = r === null ? null : 'dom' in r ? r.dom : r;
    }
    if (!ref) return base;
    const box = document.createElement('div');
    box.className = 'doc-link-info';
    if (base) box.append(base);
    box.append(referenceLink(ref.key, ref.url));
    return box;
  };
}

/**
 * Completions that draw their own reference link (the worker named their symbol), which
 * {@link withReferenceLinks} leaves alone.
 */
export const selfLinked = new WeakSet<Completion>();

/** Appends the reference link of `key` (see {@link resolveReference}) to `dom` once the index is loaded. */
export async function appendReference(dom: HTMLElement, key: string): Promise<void> {
  const index = await loadApiIndex();
  const ref = index && resolveReference(key, index);
  if (ref) dom.append(referenceLink(ref.key, ref.url));
}

/** Wraps a completion source: items of `@kinema/*` symbols get a "Reference" link in their info. */
export function withReferenceLinks(source: CompletionSource): CompletionSource {
  return async (context: CompletionContext): Promise<CompletionResult | null> => {
    const result = await source(context);
    if (!result) return result;
    void loadApiIndex();
    const text = context.state.doc.toString();
    const before = context.state.sliceDoc(Math.max(0, context.pos - 200), context.pos);
    const options = result.options.map((o) => {
      if (selfLinked.has(o)) return o;
      const key = completionKey(o, text, before);
      return key ? { ...o, info: linkedInfo(o.info, key) } : o;
    });
    return { ...result, options };
  };
}
