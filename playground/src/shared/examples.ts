/**
 * The gallery: every `playground/examples/*.ts`, as source text (Vite `?raw`), with its `meta`
 * read from the source (the examples are never imported into the editor page).
 * @module
 */

/** One gallery example. */
export interface Example {
  /** File name without `.ts`. */
  readonly slug: string;
  readonly title: string;
  readonly description: string;
  readonly source: string;
}

const sources = import.meta.glob<string>('../../examples/*.ts', { query: '?raw', import: 'default', eager: true });

/** The paper's seven demos first, in the paper's order; the rest alphabetically. */
const paperOrder = ['simple', 'bez-curve', 'bez-curve-time', 'scene', 'scene-q', 'scene-interaction', 'texture'];

/** Finds the text of the object literal after `export const meta … =`, or `null`. */
function metaLiteral(source: string): string | null {
  const m = /export\s+const\s+meta\b[^=]*=\s*\{/.exec(source);
  if (!m) return null;
  const start = m.index + m[0].length - 1;
  let depth = 0;
  let quote: string | null = null;
  for (let i = start; i < source.length; i++) {
    const c = source[i] as string;
    if (quote) {
      if (c === '\\') i++;
      else if (c === quote) quote = null;
      continue;
    }
    if (c === '"' || c === "'" || c === '`') quote = c;
    else if (c === '{') depth++;
    else if (c === '}' && --depth === 0) return source.slice(start, i + 1);
  }
  return null;
}

/** Reads `title` and `description` from a plain object literal (string values only). */
function readMeta(source: string): { title: string | null; description: string | null } {
  const lit = metaLiteral(source);
  const field = (name: string): string | null => {
    if (!lit) return null;
    const re = new RegExp(`\\b${name}\\s*:\\s*((?:'(?:[^'\\\\]|\\\\.)*'\\s*\\+?\\s*|"(?:[^"\\\\]|\\\\.)*"\\s*\\+?\\s*|\`(?:[^\`\\\\]|\\\\.)*\`\\s*\\+?\\s*)+)`);
    const m = re.exec(lit);
    if (!m?.[1]) return null;
    // Concatenated string literals: join their contents.
    const parts = m[1].match(/'(?:[^'\\]|\\.)*'|"(?:[^"\\]|\\.)*"|`(?:[^`\\]|\\.)*`/g) ?? [];
    return parts.map((p) => p.slice(1, -1).replace(/\\(.)/g, '$1')).join('');
  };
  return { title: field('title'), description: field('description') };
}

function titleOf(slug: string): string {
  return slug.replace(/-/g, ' ').replace(/^./, (c) => c.toUpperCase());
}

/** Every example, in gallery order. */
export const examples: readonly Example[] = Object.entries(sources)
  .map(([path, source]) => {
    const slug = (/([^/]+)\.ts$/.exec(path)?.[1] ?? path) as string;
    const meta = readMeta(source);
    return { slug, title: meta.title ?? titleOf(slug), description: meta.description ?? '', source };
  })
  .sort((a, b) => {
    const ia = paperOrder.indexOf(a.slug);
    const ib = paperOrder.indexOf(b.slug);
    if (ia !== -1 || ib !== -1) return (ia === -1 ? 99 : ia) - (ib === -1 ? 99 : ib);
    return a.slug.localeCompare(b.slug);
  });

/** The example with this slug, or `undefined`. */
export function exampleBySlug(slug: string): Example | undefined {
  return examples.find((e) => e.slug === slug);
}
