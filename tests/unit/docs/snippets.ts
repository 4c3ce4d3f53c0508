/**
 * The documentation's code, extracted so a test can run it: every `@example` block of the TSDoc
 * in `packages/core/src/**` and `packages/webgl/src/**`, and every ```ts / ```js fenced block of
 * the READMEs and `docs/guide/*.md`.
 *
 * A snippet *states* a result with a trailing comment on a statement: `expr; // value` (exact,
 * deep equality; `-0` equals `0`, `NaN` equals `NaN`) or `expr; // ≈ value` (numbers to 1e-4,
 * relative beyond 1). `value` is a JavaScript literal (numbers, strings, booleans, `null`,
 * `undefined`, `NaN`, `Infinity`, arrays and objects of those); prose may follow it after `: `, ` (` or ` — `
 * (`// 7: random access`, `// true (no hue)`). For `const x = expr; // value` the value of `x` is checked. Any other
 * comment is prose. A comment starting with `≈` must hold a literal. Typed arrays compare as
 * arrays.
 *
 * Running: the snippet is rewritten (each stated statement wrapped in a check), transpiled with
 * TypeScript's `transpileModule`, its `import` declarations turned into bindings of the repo's
 * modules (`@kinema/core`, `@kinema/webgl`, `three`, `three/addons/…`; anything else fails) and
 * evaluated as the body of an async function. TSDoc examples are written in the scope of their
 * package, so they also see its exports (and, in `@kinema/webgl`, three.js's) without imports.
 * Every snippet also sees the scene fixture (`fixture.ts`), and a default-exported function (a
 * playground program) is called with the fixture's stage.
 */
import { readFileSync, readdirSync, statSync } from 'node:fs';
import { join, relative } from 'node:path';
import ts from 'typescript';

/** One piece of documented code and where it starts. */
export interface Snippet {
  /** Repo-relative file. */
  readonly file: string;
  /** 1-based line of the snippet's first code line in `file`. */
  readonly line: number;
  /** The code (TypeScript or JavaScript). */
  readonly code: string;
  /** `tsdoc` (scope: the package's exports) or `markdown` (imports only). */
  readonly kind: 'tsdoc' | 'markdown';
  /** For TSDoc: the package the file belongs to. */
  readonly pkg?: '@kinema/core' | '@kinema/webgl';
  /**
   * For a Markdown block right after `<!-- file: path -->`: the file it is (a multi-file example);
   * relative imports of the blocks of one Markdown file resolve to these.
   */
  readonly name?: string;
}

/** A stated result found in a snippet. */
export interface Statement {
  /** 1-based line in the snippet's file. */
  readonly line: number;
  readonly source: string;
  readonly expected: unknown;
  readonly expectedText: string;
  readonly approx: boolean;
}

function walk(dir: string, out: string[] = []): string[] {
  for (const name of readdirSync(dir)) {
    const p = join(dir, name);
    if (statSync(p).isDirectory()) walk(p, out);
    else if (name.endsWith('.ts') && !name.endsWith('.d.ts')) out.push(p);
  }
  return out;
}

/** The `@example` blocks of a TypeScript source's doc comments. */
export function tsdocExamples(root: string, file: string, pkg: '@kinema/core' | '@kinema/webgl'): Snippet[] {
  const text = readFileSync(join(root, file), 'utf8');
  const lines = text.split('\n');
  const out: Snippet[] = [];
  let inDoc = false;
  let current: { line: number; code: string[] } | null = null;
  const flush = (): void => {
    if (current) {
      const code = current.code.filter((l) => !/^\s*```/.test(l));
      while (code.length > 0 && code[code.length - 1]?.trim() === '') code.pop();
      if (code.some((l) => l.trim() !== '')) out.push({ file, line: current.line, code: code.join('\n'), kind: 'tsdoc', pkg });
    }
    current = null;
  };
  lines.forEach((raw, i) => {
    if (!inDoc) {
      if (/^\s*\/\*\*/.test(raw) && !/\*\/\s*$/.test(raw)) inDoc = true;
      return;
    }
    const end = /\*\/\s*$/.test(raw);
    const body = raw.replace(/\*\/\s*$/, '').replace(/^\s*\* ?/, '').replace(/^\s*$/, '');
    if (/^@\w+/.test(body.trim())) {
      flush();
      const m = /^@example\b(.*)$/.exec(body.trim());
      if (m) {
        current = { line: i + 2, code: [] };
        // `@example` followed by code on the same line is code too.
        if (m[1] && m[1].trim() !== '') {
          current.line = i + 1;
          current.code.push(m[1].trim());
        }
      }
    } else if (current) {
      current.code.push(body);
    }
    if (end) {
      flush();
      inDoc = false;
    }
  });
  return out;
}

/** The ```ts / ```js / ```typescript / ```javascript blocks of a Markdown file. */
export function markdownSnippets(root: string, file: string): Snippet[] {
  const lines = readFileSync(join(root, file), 'utf8').split('\n');
  const out: Snippet[] = [];
  let current: { line: number; code: string[]; name: string | undefined } | null = null;
  let other = false;
  lines.forEach((raw, i) => {
    const fence = /^\s*```\s*([\w-]*)/.exec(raw);
    if (current) {
      if (fence && fence[1] === '') {
        const { name } = current;
        out.push({ file, line: current.line, code: current.code.join('\n'), kind: 'markdown', ...(name === undefined ? {} : { name }) });
        current = null;
      } else current.code.push(raw);
    } else if (other) {
      if (fence) other = false;
    } else if (fence) {
      const named = /^\s*<!--\s*file:\s*(\S+)\s*-->\s*$/.exec(lines[i - 1] ?? '');
      if (/^(ts|js|typescript|javascript|mjs|mts)$/.test(fence[1] ?? '')) current = { line: i + 2, code: [], name: named?.[1] };
      else other = true;
    }
  });
  return out;
}

/** Every documented snippet of the repo at `root`. */
export function allSnippets(root: string): Snippet[] {
  const out: Snippet[] = [];
  for (const [dir, pkg] of [
    ['packages/core/src', '@kinema/core'],
    ['packages/webgl/src', '@kinema/webgl'],
  ] as const) {
    for (const f of walk(join(root, dir)).sort()) out.push(...tsdocExamples(root, relative(root, f), pkg));
  }
  const md = ['README.md', 'playground/README.md'];
  for (const p of readdirSync(join(root, 'packages')).sort()) {
    try {
      if (statSync(join(root, 'packages', p, 'README.md')).isFile()) md.push(`packages/${p}/README.md`);
    } catch {
      // no README in this package
    }
  }
  for (const f of readdirSync(join(root, 'docs/guide')).sort()) if (f.endsWith('.md')) md.push(`docs/guide/${f}`);
  for (const f of md) out.push(...markdownSnippets(root, f));
  return out;
}

// ---------------------------------------------------------------------------------------------
// Stated values.

function isLiteral(node: ts.Expression): boolean {
  if (ts.isParenthesizedExpression(node)) return isLiteral(node.expression);
  if (ts.isNumericLiteral(node) || ts.isStringLiteral(node) || ts.isNoSubstitutionTemplateLiteral(node)) return true;
  if (node.kind === ts.SyntaxKind.TrueKeyword || node.kind === ts.SyntaxKind.FalseKeyword || node.kind === ts.SyntaxKind.NullKeyword) return true;
  if (ts.isIdentifier(node)) return node.text === 'undefined' || node.text === 'NaN' || node.text === 'Infinity';
  if (ts.isPrefixUnaryExpression(node)) {
    return (node.operator === ts.SyntaxKind.MinusToken || node.operator === ts.SyntaxKind.PlusToken) && (ts.isNumericLiteral(node.operand) || (ts.isIdentifier(node.operand) && node.operand.text === 'Infinity'));
  }
  if (ts.isArrayLiteralExpression(node)) return node.elements.every((e) => isLiteral(e));
  if (ts.isObjectLiteralExpression(node)) {
    return node.properties.every(
      (p) => ts.isPropertyAssignment(p) && (ts.isIdentifier(p.name) || ts.isStringLiteral(p.name) || ts.isNumericLiteral(p.name)) && isLiteral(p.initializer),
    );
  }
  return false;
}

/** `text` as a literal value, or `undefined` with `ok: false` when it is not one. */
export function parseLiteral(text: string): { ok: true; value: unknown } | { ok: false } {
  const t = text.trim();
  if (t === '') return { ok: false };
  const sf = ts.createSourceFile('v.ts', `(${t})`, ts.ScriptTarget.ES2022, true, ts.ScriptKind.TS);
  const diags = (sf as unknown as { parseDiagnostics?: readonly unknown[] }).parseDiagnostics ?? [];
  const stmt = sf.statements[0];
  if (diags.length > 0 || sf.statements.length !== 1 || !stmt || !ts.isExpressionStatement(stmt) || !isLiteral(stmt.expression)) return { ok: false };
  return { ok: true, value: new Function(`return (${t});`)() as unknown };
}

/** The stated value of a trailing comment, if it states one (`null` for prose). */
export function statedValue(comment: string): { value: unknown; text: string; approx: boolean } | { error: string } | null {
  let c = comment.replace(/^\/\/\s?/, '').trim();
  const approx = c.startsWith('≈');
  if (approx) c = c.slice(1).trim();
  const full = parseLiteral(c);
  if (full.ok) return { value: full.value, text: c, approx };
  // A literal followed by prose: `7: random access`, `true (white has no hue)`, `1 — the end`.
  for (const sep of [/: /g, /\s\(/g, /\s[—–]\s/g]) {
    for (const m of c.matchAll(sep)) {
      const head = parseLiteral(c.slice(0, m.index));
      if (head.ok) return { value: head.value, text: c.slice(0, m.index).trim(), approx };
    }
  }
  return approx ? { error: `"≈ ${c}" is not a literal value` } : null;
}

/** The result of preparing a snippet: its statements and the code to evaluate. */
export interface Prepared {
  readonly statements: readonly Statement[];
  /** Statements whose `≈` comment holds no literal (failures of the snippet itself). */
  readonly problems: readonly string[];
  /**
   * JavaScript: the body of an async function of `__check`, `__import` (async: specifier →
   * module) and the scope, returning the snippet's exports.
   */
  readonly body: string;
  /** Whether the snippet default-exports a function (a program: called with the stage). */
  readonly hasDefault: boolean;
}

/** Rewrites a snippet: stated statements call `__check(i, value)`; imports read `__import(spec)`. */
export function prepare(snippet: Snippet): Prepared {
  const src = snippet.code;
  const sf = ts.createSourceFile('snippet.ts', src, ts.ScriptTarget.ES2022, true, ts.ScriptKind.TS);
  const statements: Statement[] = [];
  const problems: string[] = [];
  const edits: { at: number; end: number; text: string }[] = [];
  const lineOf = (pos: number): number => snippet.line + sf.getLineAndCharacterOfPosition(pos).line;
  const visit = (node: ts.Node): void => {
    if (ts.isExpressionStatement(node) || ts.isVariableStatement(node)) {
      const stmtLine = sf.getLineAndCharacterOfPosition(node.end).line;
      const comment = (ts.getTrailingCommentRanges(src, node.end) ?? []).find(
        (r) => r.kind === ts.SyntaxKind.SingleLineCommentTrivia && sf.getLineAndCharacterOfPosition(r.pos).line === stmtLine,
      );
      if (comment) {
        const stated = statedValue(src.slice(comment.pos, comment.end));
        const line = lineOf(node.end);
        if (stated && 'error' in stated) problems.push(`${snippet.file}:${line}: ${stated.error}`);
        else if (stated) {
          const i = statements.length;
          if (ts.isExpressionStatement(node)) {
            statements.push({ line, source: node.expression.getText(sf), expected: stated.value, expectedText: stated.text, approx: stated.approx });
            edits.push({ at: node.expression.getStart(sf), end: node.expression.end, text: `__check(${i}, (${node.expression.getText(sf)}))` });
          } else {
            const decls = node.declarationList.declarations;
            const d = decls[decls.length - 1];
            if (d && ts.isIdentifier(d.name)) {
              statements.push({ line, source: d.name.text, expected: stated.value, expectedText: stated.text, approx: stated.approx });
              edits.push({ at: node.end, end: node.end, text: ` __check(${i}, ${d.name.text});` });
            } else problems.push(`${snippet.file}:${line}: a stated value after a destructuring declaration cannot be checked`);
          }
        }
      }
    }
    ts.forEachChild(node, visit);
  };
  visit(sf);
  let checked = src;
  for (const e of edits.sort((a, b) => b.at - a.at)) checked = checked.slice(0, e.at) + e.text + checked.slice(e.end);

  const js = ts.transpileModule(checked, {
    compilerOptions: { target: ts.ScriptTarget.ES2022, module: ts.ModuleKind.ESNext, verbatimModuleSyntax: false, isolatedModules: true },
    reportDiagnostics: true,
  });
  const syntax = (js.diagnostics ?? []).filter((d) => d.category === ts.DiagnosticCategory.Error);
  if (syntax.length > 0) {
    throw new Error(`${snippet.file}:${snippet.line}: the snippet does not parse: ${ts.flattenDiagnosticMessageText(syntax[0]!.messageText, ' ')}`);
  }
  // Imports and exports → bindings (on the transpiled JavaScript: type-only imports are gone).
  const out = ts.createSourceFile('snippet.js', js.outputText, ts.ScriptTarget.ES2022, true, ts.ScriptKind.JS);
  const jsEdits: { at: number; end: number; text: string }[] = [];
  let hasDefault = false;
  for (const st of out.statements) {
    if (ts.isImportDeclaration(st)) {
      const spec = (st.moduleSpecifier as ts.StringLiteral).text;
      const m = `(await __import(${JSON.stringify(spec)}))`;
      const parts: string[] = [];
      const clause = st.importClause;
      if (clause?.name) parts.push(`const ${clause.name.text} = ${m}.default;`);
      const nb = clause?.namedBindings;
      if (nb && ts.isNamespaceImport(nb)) parts.push(`const ${nb.name.text} = ${m};`);
      if (nb && ts.isNamedImports(nb) && nb.elements.length > 0) {
        parts.push(`const { ${nb.elements.map((e) => (e.propertyName ? `${e.propertyName.getText(out)}: ${e.name.text}` : e.name.text)).join(', ')} } = ${m};`);
      }
      if (!clause) parts.push(`${m};`);
      jsEdits.push({ at: st.getStart(out), end: st.end, text: parts.join(' ') });
    } else if (ts.isExportAssignment(st)) {
      hasDefault = true;
      jsEdits.push({ at: st.getStart(out), end: st.end, text: `__exports.default = (${st.expression.getText(out)});` });
    } else if (ts.isExportDeclaration(st)) {
      jsEdits.push({ at: st.getStart(out), end: st.end, text: '' });
    } else {
      const mods = ts.canHaveModifiers(st) ? (ts.getModifiers(st) ?? []) : [];
      const exp = mods.find((m) => m.kind === ts.SyntaxKind.ExportKeyword);
      const def = mods.find((m) => m.kind === ts.SyntaxKind.DefaultKeyword);
      if (exp) {
        if (def) {
          hasDefault = true;
          const name = ts.isFunctionDeclaration(st) || ts.isClassDeclaration(st) ? st.name?.text : undefined;
          if (name) {
            jsEdits.push({ at: exp.getStart(out), end: def.end, text: '' });
            jsEdits.push({ at: st.end, end: st.end, text: ` __exports.default = ${name};` });
          } else jsEdits.push({ at: exp.getStart(out), end: def.end, text: '__exports.default = ' });
        } else {
          jsEdits.push({ at: exp.getStart(out), end: exp.end, text: '' });
          const names: string[] = [];
          if (ts.isVariableStatement(st)) for (const d of st.declarationList.declarations) if (ts.isIdentifier(d.name)) names.push(d.name.text);
          if ((ts.isFunctionDeclaration(st) || ts.isClassDeclaration(st)) && st.name) names.push(st.name.text);
          if (names.length > 0) jsEdits.push({ at: st.end, end: st.end, text: ` ${names.map((n) => `__exports.${n} = ${n};`).join(' ')}` });
        }
      }
    }
  }
  let body = js.outputText;
  for (const e of jsEdits.sort((a, b) => b.at - a.at)) body = body.slice(0, e.at) + e.text + body.slice(e.end);
  return { statements, problems, body: `const __exports = {};\n${body}\nreturn __exports;`, hasDefault };
}

// ---------------------------------------------------------------------------------------------
// Comparison.

function normalise(v: unknown): unknown {
  if (ArrayBuffer.isView(v) && !(v instanceof DataView)) return Array.from(v as unknown as ArrayLike<number>);
  return v;
}

/** Where `actual` differs from `expected` (`null` when equal), exact or to 1e-4. */
export function difference(actual: unknown, expected: unknown, approx: boolean, path = ''): string | null {
  const a = normalise(actual);
  const e = normalise(expected);
  const at = path === '' ? '' : ` at ${path}`;
  if (typeof e === 'number') {
    if (typeof a !== 'number') return `expected a number${at}, got ${describe(a)}`;
    if (Number.isNaN(e)) return Number.isNaN(a) ? null : `expected NaN${at}, got ${a}`;
    if (approx) {
      if (a === e) return null;
      return Math.abs(a - e) <= 1e-4 * Math.max(1, Math.abs(e)) ? null : `expected ≈ ${e}${at}, got ${a}`;
    }
    return a === e ? null : `expected ${e}${at}, got ${a}`;
  }
  if (Array.isArray(e)) {
    if (!Array.isArray(a)) return `expected an array${at}, got ${describe(a)}`;
    if (a.length !== e.length) return `expected ${e.length} elements${at}, got ${a.length}: ${describe(a)}`;
    for (let i = 0; i < e.length; i++) {
      const d = difference(a[i], e[i], approx, `${path}[${i}]`);
      if (d) return d;
    }
    return null;
  }
  if (typeof e === 'object' && e !== null) {
    if (typeof a !== 'object' || a === null) return `expected an object${at}, got ${describe(a)}`;
    const ek = Object.keys(e).sort();
    const ak = Object.keys(a).sort();
    if (ek.join() !== ak.join()) return `expected keys {${ek.join(', ')}}${at}, got {${ak.join(', ')}}`;
    for (const k of ek) {
      const d = difference((a as Record<string, unknown>)[k], (e as Record<string, unknown>)[k], approx, `${path}.${k}`);
      if (d) return d;
    }
    return null;
  }
  return Object.is(a, e) ? null : `expected ${describe(e)}${at}, got ${describe(a)}`;
}

/** A short display of a value for messages. */
export function describe(v: unknown): string {
  if (typeof v === 'string') return JSON.stringify(v);
  if (typeof v === 'number' || typeof v === 'boolean' || v === null || v === undefined || typeof v === 'bigint') return Object.is(v, -0) ? '-0' : String(v);
  if (typeof v === 'function') return `a function ${v.name || '(anonymous)'}`;
  try {
    const seen = new WeakSet<object>();
    const s = JSON.stringify(normalise(v), (_k, x: unknown) => {
      if (typeof x === 'object' && x !== null) {
        if (seen.has(x)) return '[circular]';
        seen.add(x);
      }
      if (typeof x === 'function') return `[function ${(x as { name?: string }).name ?? ''}]`;
      if (typeof x === 'number' && !Number.isFinite(x)) return String(x);
      return x;
    });
    const name = (v as { constructor?: { name?: string } }).constructor?.name;
    const text = name && name !== 'Object' && name !== 'Array' ? `${name} ${s}` : s;
    return text.length > 300 ? `${text.slice(0, 300)}…` : text;
  } catch {
    return Object.prototype.toString.call(v);
  }
}

/** What running a snippet found: the first error (if it threw) and every stated value that differs. */
export interface Outcome {
  readonly failures: readonly string[];
  readonly checked: number;
}

/** The path a relative import of the block named `from` means (`./spin.js` from `app/main.js` → `app/spin.js`). */
export function resolveSibling(from: string | undefined, spec: string): string {
  const parts = (from ?? '').split('/').slice(0, -1);
  for (const seg of spec.split('/')) {
    if (seg === '..') parts.pop();
    else if (seg !== '.' && seg !== '') parts.push(seg);
  }
  return parts.join('/');
}

/** The named block of the same Markdown file a relative import resolves to, or `undefined`. */
export function siblingOf(snippet: Snippet, spec: string, all: readonly Snippet[]): Snippet | undefined {
  const path = resolveSibling(snippet.name, spec);
  const named = all.filter((s) => s.file === snippet.file && s.name !== undefined);
  const exact = named.find((s) => s.name === path);
  if (exact) return exact;
  // `vite-app/main.js` importing `./spin.js` where the file shows `spin.js` once: that block.
  const base = path.split('/').pop();
  const same = named.filter((s) => s.name?.split('/').pop() === base);
  return same.length === 1 ? same[0] : undefined;
}

/**
 * The markup of the page a named block belongs to: the `<body>` of the ```html block named
 * `index.html` in the block's folder (`vite-app/main.js` → `vite-app/index.html`), scripts
 * removed, or `''`.
 */
export function pageMarkup(root: string, snippet: Snippet): string {
  if (snippet.kind !== 'markdown' || snippet.name === undefined) return '';
  const dir = snippet.name.split('/').slice(0, -1).join('/');
  const want = dir === '' ? 'index.html' : `${dir}/index.html`;
  const lines = readFileSync(join(root, snippet.file), 'utf8').split('\n');
  for (let i = 1; i < lines.length; i++) {
    const named = /^\s*<!--\s*file:\s*(\S+)\s*-->\s*$/.exec(lines[i - 1] ?? '');
    if (named?.[1] !== want || !/^\s*```\s*html\b/.test(lines[i] ?? '')) continue;
    const end = lines.findIndex((l, k) => k > i && /^\s*```\s*$/.test(l));
    const html = lines.slice(i + 1, end < 0 ? undefined : end).join('\n');
    const body = /<body[^>]*>([\s\S]*?)<\/body>/i.exec(html)?.[1] ?? '';
    return body.replace(/<script[\s\S]*?<\/script>/gi, '').trim();
  }
  return '';
}

/** The custom element's API (`@kinema/webgl/element`): it needs `customElements`, so a page. */
const ELEMENT_EXPORTS = new Set(['defineKinemaPlayer', 'mountPlayer', 'KinemaPlayerElement']);

/** Globals of a page that Node does not have. */
const BROWSER_GLOBALS = new Set(['document', 'window', 'customElements', 'HTMLElement', 'HTMLCanvasElement', 'navigator', 'location', 'localStorage', 'matchMedia']);

/**
 * Whether a snippet needs a browser page to run: it uses a page global (`document`,
 * `customElements`, …), uses or imports `@kinema/webgl/element` (the custom element), or imports a
 * sibling block that does. Those run in Chromium (`tests/e2e/docs.test.ts`, same extraction and
 * checks); every other snippet runs in Node.
 */
export function needsBrowser(snippet: Snippet, all: readonly Snippet[], seen = new Set<Snippet>()): boolean {
  if (seen.has(snippet)) return false;
  seen.add(snippet);
  const sf = ts.createSourceFile('s.ts', snippet.code, ts.ScriptTarget.ES2022, true, ts.ScriptKind.TS);
  let found = false;
  const visit = (n: ts.Node): void => {
    if (found) return;
    if (ts.isImportDeclaration(n) && ts.isStringLiteral(n.moduleSpecifier)) {
      const spec = n.moduleSpecifier.text;
      if (spec === '@kinema/webgl/element') found = true;
      else if (spec.startsWith('.')) {
        const sib = siblingOf(snippet, spec, all);
        if (sib && needsBrowser(sib, all, seen)) found = true;
      }
    }
    if (ts.isIdentifier(n) && (BROWSER_GLOBALS.has(n.text) || ELEMENT_EXPORTS.has(n.text))) {
      const p = n.parent;
      const isName = (ts.isPropertyAccessExpression(p) && p.name === n) || (ts.isPropertyAssignment(p) && p.name === n) || ts.isPropertySignature(p) || (ts.isVariableDeclaration(p) && p.name === n) || ts.isParameter(p);
      if (!isName) found = true;
    }
    ts.forEachChild(n, visit);
  };
  visit(sf);
  return found;
}

/** Resolves and awaits thenables: the stated value of a promise is what it resolves to. */
function settle(v: unknown): Promise<unknown> | null {
  return typeof v === 'object' && v !== null && typeof (v as { then?: unknown }).then === 'function' ? Promise.resolve(v) : null;
}

/**
 * Runs a snippet with `modules` (specifier → namespace) and `scope` (free names), and returns its
 * failures, each starting with `file:line`. A relative import runs the named sibling block of
 * `all` (once per run) and reads its exports; a default-exported function (a program) is passed
 * to `callDefault`.
 */
export async function runSnippet(
  snippet: Snippet,
  modules: Readonly<Record<string, unknown>>,
  scope: Readonly<Record<string, unknown>>,
  callDefault?: (fn: unknown) => unknown,
  all: readonly Snippet[] = [],
): Promise<Outcome> {
  const failures: string[] = [];
  const ran = new Map<Snippet, Promise<Record<string, unknown>>>();
  let checked = 0;
  const names = Object.keys(scope).filter((n) => /^[A-Za-z_$][\w$]*$/.test(n) && !n.startsWith('__'));
  const execute = async (s: Snippet): Promise<Record<string, unknown>> => {
    const prepared = prepare(s);
    failures.push(...prepared.problems);
    const seen = new Set<number>();
    const pending: Promise<void>[] = [];
    const check = (i: number, actual: unknown): unknown => {
      const st = prepared.statements[i]!;
      seen.add(i);
      const report = (value: unknown): void => {
        const d = difference(value, st.expected, st.approx);
        if (d) failures.push(`${s.file}:${st.line}: \`${st.source}\` states ${st.approx ? '≈ ' : ''}${st.expectedText}: ${d}`);
      };
      const p = settle(actual);
      if (p) pending.push(p.then(report, (e: unknown) => void failures.push(`${s.file}:${st.line}: \`${st.source}\` rejected: ${String(e)}`)));
      else report(actual);
      return actual;
    };
    const importModule = async (spec: string): Promise<unknown> => {
      if (spec.startsWith('.')) {
        const sib = siblingOf(s, spec, all);
        if (!sib) throw new Error(`import of "${spec}": no block of ${s.file} is that file (mark one with <!-- file: ${resolveSibling(s.name, spec)} -->)`);
        if (!ran.has(sib)) ran.set(sib, execute(sib));
        return ran.get(sib);
      }
      if (!(spec in modules)) throw new Error(`import of "${spec}": not one of the repo's modules (${Object.keys(modules).join(', ')})`);
      return modules[spec];
    };
    const fn = new Function('__scope', '__check', '__import', `const { ${names.join(', ')} } = __scope;\nreturn (async () => {\n${prepared.body}\n})();`) as (
      sc: unknown,
      c: unknown,
      i: unknown,
    ) => Promise<Record<string, unknown>>;
    const exports = await fn(scope, check, importModule);
    await Promise.all(pending);
    checked += seen.size;
    prepared.statements.forEach((st, i) => {
      if (!seen.has(i)) failures.push(`${s.file}:${st.line}: \`${st.source}\` states ${st.expectedText} but never ran`);
    });
    return exports;
  };
  try {
    const exports = await execute(snippet);
    if (prepare(snippet).hasDefault && callDefault) await callDefault(exports['default']);
  } catch (err) {
    const e = err as Error;
    failures.push(`${snippet.file}:${snippet.line}: the snippet threw ${e?.name ?? 'an error'}: ${e?.message ?? String(err)}`);
  }
  return { failures: [...new Set(failures)], checked };
}
