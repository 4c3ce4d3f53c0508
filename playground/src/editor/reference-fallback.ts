/**
 * Completion and hover while the TypeScript worker is still loading, from the summary of
 * Kinema's exports (`virtual:kinema-api-summary`, `playground/api-summary.ts`: each export's name,
 * kind, declaration and TSDoc, about 130 kB, loaded in one request as soon as the editor starts).
 *
 * - Completion offers the exports whose name matches the word before the cursor, with the
 *   declaration as detail and the TSDoc (and its reference link) as info, under the section
 *   "Kinema exports (types loading)". Choosing one that the program does not import yet adds the
 *   import, as the worker's auto-import would: merged into an existing
 *   `import { … } from '<module>'`, else a new import line after the last import (or at the top,
 *   followed by a blank line).
 * - Hover over a name the program imports from `@kinema/*` (or `ns.name` of a namespace import)
 *   shows that export's declaration and TSDoc, marked "types loading — showing the reference".
 *
 * Once the worker is ready the real language service answers (`completion.ts` and `hover.ts`
 * switch over and refresh what is open).
 *
 * Laws (tested in `reference-fallback.test.ts`): {@link importChanges} applied to a program makes
 * the name imported from the module, keeps every other import and the rest of the text, and adds
 * nothing when the name is already imported from that module.
 * @module
 */
import type { ApiEntry } from '../../api-summary.ts';
import { kinemaImports } from './doc-links.js';
import type { TextChange } from './language.js';

export type { ApiEntry };

/** Summary entries by exported name (a name both packages export has two). */
export type ApiSummary = ReadonlyMap<string, readonly ApiEntry[]>;

let loading: Promise<ApiSummary | null> | null = null;
let loaded: ApiSummary | null = null;

/** Indexes a summary by name. */
export function indexSummary(entries: readonly ApiEntry[]): ApiSummary {
  const map = new Map<string, ApiEntry[]>();
  for (const e of entries) {
    const list = map.get(e.name);
    if (list) list.push(e);
    else map.set(e.name, [e]);
  }
  return map;
}

/** Starts loading the summary (once); resolves to it, or `null` if it cannot be loaded. */
export function loadApiSummary(): Promise<ApiSummary | null> {
  loading ??= import('virtual:kinema-api-summary').then(
    (m) => (loaded = indexSummary(m.default)),
    () => null,
  );
  return loading;
}

/** The summary if it has loaded, else `null`. */
export function apiSummaryNow(): ApiSummary | null {
  return loaded;
}

/** The text changes that import `name` from `module` into `source` (none when it is imported already). */
export function importChanges(source: string, name: string, module: string): TextChange[] {
  const { names } = kinemaImports(source);
  const known = names.get(name);
  if (known && known.pkg === module && known.name === name) return [];
  const escaped = module.replace(/[.*+?^${}()|[\]\\/]/g, '\\$&');
  const existing = new RegExp(`import\\s*\\{([^}]*)\\}\\s*from\\s*['"]${escaped}['"]`).exec(source);
  if (existing) {
    const open = existing.index + existing[0].indexOf('{') + 1;
    const inner = existing[1] ?? '';
    // The specifiers with their offsets; sorted lists stay sorted (as TypeScript's fix does).
    const specs: { text: string; from: number; to: number }[] = [];
    for (const m of inner.matchAll(/[^,]+/g)) {
      const lead = (m[0].length - m[0].trimStart().length);
      const body = m[0].trim();
      if (body) specs.push({ text: body, from: open + m.index + lead, to: open + m.index + lead + body.length });
    }
    if (specs.length === 0) return [{ from: open, to: open + inner.length, insert: ` ${name} ` }];
    const key = (t: string): string => t.replace(/^type\s+/, '').toLowerCase();
    const sorted = specs.every((x, i) => i === 0 || key((specs[i - 1] as { text: string }).text) <= key(x.text));
    const before = sorted ? specs.find((x) => key(x.text) > name.toLowerCase()) : undefined;
    if (before) return [{ from: before.from, to: before.from, insert: `${name}, ` }];
    const last = specs[specs.length - 1] as { to: number };
    return [{ from: last.to, to: last.to, insert: `, ${name}` }];
  }
  // After the last import declaration (a line starting with `import`), else at the top.
  let end = -1;
  for (const m of source.matchAll(/^import\b[^;]*;[^\n]*(\n|$)/gm)) end = m.index + m[0].length;
  if (end >= 0) {
    const newline = source.charAt(end - 1) === '\n' ? '' : '\n';
    return [{ from: end, to: end, insert: `${newline}import { ${name} } from '${module}';\n` }];
  }
  return [{ from: 0, to: 0, insert: `import { ${name} } from '${module}';\n\n` }];
}

/**
 * The summary entry the identifier `from..to` of `source` names: an import from `@kinema/*` (by
 * its local name), or `ns.name` of a namespace import. `null` for anything else.
 */
export function entryAt(summary: ApiSummary, source: string, from: number, to: number): ApiEntry | null {
  const word = source.slice(from, to);
  const { names, namespaces } = kinemaImports(source);
  const member = /([A-Za-z_$][\w$]*)\s*\.\s*$/.exec(source.slice(Math.max(0, from - 100), from));
  if (member) {
    const ns = namespaces.get(member[1] as string);
    return ns ? (summary.get(word)?.find((e) => e.module === ns) ?? null) : null;
  }
  const imported = names.get(word);
  if (!imported) return null;
  return summary.get(imported.name)?.find((e) => e.module === imported.pkg) ?? null;
}

/** The part of a declaration after the name, shortened, as completion's detail. */
export function entryDetail(entry: ApiEntry): string {
  const at = entry.signature.indexOf(entry.name);
  const rest = (at >= 0 ? entry.signature.slice(at + entry.name.length) : entry.signature).replace(/\s+/g, ' ').trim();
  const short = rest.length > 90 ? `${rest.slice(0, 89)}…` : rest;
  return short || entry.kind;
}
