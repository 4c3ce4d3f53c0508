/**
 * The editor's language features over TypeScript's language service, run in the TypeScript
 * worker: completion with auto-imports of Kinema's exports, completion details (type,
 * documentation, the import to add), signature help, quick fixes and go to definition. Every
 * answer is plain data (structured-clonable), in document offsets of the program.
 *
 * Laws kept (tested in `language.test.ts`):
 * - an auto-import completion comes from `@kinema/core` or `@kinema/webgl` (never a file path),
 *   and its details carry the text changes that add the import, merged into an existing
 *   `import { … } from '<module>'` when there is one;
 * - quick fixes of an unresolved name Kinema exports include "Add import from '<module>'",
 *   whose changes make the diagnostic go away;
 * - a definition in a library file carries that file's text and the span inside it;
 * - a reference key (`"@kinema/core:linear"`, `"@kinema/core:Timeline.add"`) names the package
 *   whose file declares the symbol, and, for a member of a class or interface, its owner.
 *
 * The main thread imports only the types of this module.
 * @module
 */
import ts from 'typescript';
import type { VirtualTypeScriptEnvironment } from '@typescript/vfs';

/** Modules whose exports completion offers to import. */
export const AUTO_IMPORT_MODULES: readonly string[] = ['@kinema/core', '@kinema/webgl'];

/** One text change, in offsets of the document it was computed on. */
export interface TextChange {
  readonly from: number;
  readonly to: number;
  readonly insert: string;
}

/** One completion option. */
export interface CompletionOption {
  readonly label: string;
  /** TypeScript's element kind (`function`, `const`, `class`, `method`, …). */
  readonly kind: string;
  readonly sortText: string;
  /** The module an auto-import completion imports from (`@kinema/core`), else absent. */
  readonly module?: string;
  /** The type shown next to the label (the declaration after its name), when known. */
  readonly detail?: string;
  /** What {@link completionDetails} needs to find the entry again. */
  readonly source?: string;
  readonly data?: ts.CompletionEntryData;
  /** The docs' reference key of the symbol when a Kinema package declares it (see {@link referenceKey}). */
  readonly reference?: string;
}

/** The completion options at a position. */
export interface CompletionList {
  /** Start of the word the options replace. */
  readonly from: number;
  readonly options: readonly CompletionOption[];
  /** `true` when the list depends on more typing (re-query on each keystroke). */
  readonly incomplete: boolean;
}

/** Type, documentation and the import an option adds. */
export interface CompletionDetails {
  /** The declaration, e.g. `function linear<A>(interp: Interp<A>, …): Stream<A>`. */
  readonly signature: string;
  readonly documentation: string;
  readonly tags: readonly { readonly name: string; readonly text: string }[];
  /** The changes of the code actions (the added import), in program offsets. */
  readonly changes: readonly TextChange[];
  /** What the code actions say, e.g. `Add import from "@kinema/core"`. */
  readonly actions: readonly string[];
  /** The docs' reference key of the symbol when a Kinema package declares it. */
  readonly reference?: string;
}

/** One signature of a signature-help answer, split so the active parameter can be marked. */
export interface SignatureInfo {
  readonly prefix: string;
  readonly parameters: readonly { readonly label: string; readonly documentation: string }[];
  readonly separator: string;
  readonly suffix: string;
  readonly documentation: string;
}

/** Signature help at a position. */
export interface SignatureHelp {
  readonly signatures: readonly SignatureInfo[];
  readonly active: number;
  readonly argument: number;
  /** The span of the arguments the help applies to. */
  readonly from: number;
  readonly to: number;
}

/** One quick fix. */
export interface QuickFix {
  readonly fixName: string;
  readonly description: string;
  readonly changes: readonly TextChange[];
}

/** A diagnostic of the program with the quick fixes TypeScript offers for it. */
export interface FixableDiagnostic {
  readonly from: number;
  readonly to: number;
  readonly severity: 'error' | 'warning' | 'info';
  readonly message: string;
  readonly code: number;
  readonly fixes: readonly { readonly fixName: string; readonly description: string }[];
}

/** Where a name is defined. */
export interface Definition {
  /** Virtual path of the file, e.g. `/node_modules/@kinema/core/src/stream/generators.ts`. */
  readonly file: string;
  /** Display path (`@kinema/core/src/stream/generators.ts`) or the program's own path. */
  readonly title: string;
  readonly from: number;
  readonly to: number;
  /** The file's text (absent when the definition is in the program itself). */
  readonly text?: string;
  readonly name: string;
}

/** Formatting of inserted code: two spaces, semicolons, as the gallery is written. */
const formatOptions: ts.FormatCodeSettings = {
  ...ts.getDefaultFormatCodeSettings('\n'),
  indentSize: 2,
  tabSize: 2,
  convertTabsToSpaces: true,
  semicolons: ts.SemicolonPreference.Insert,
  insertSpaceAfterOpeningAndBeforeClosingNonemptyBraces: true,
};

/** Preferences: auto-imports by package name, single quotes as the gallery. */
const preferences: ts.UserPreferences = {
  includeCompletionsForModuleExports: true,
  includeCompletionsWithInsertText: true,
  allowIncompleteCompletions: true,
  importModuleSpecifierPreference: 'non-relative',
  importModuleSpecifierEnding: 'minimal',
  quotePreference: 'single',
  includePackageJsonAutoImports: 'off',
};

/** At most this many options get their type computed (the best-sorted ones matching the word). */
const DETAIL_LIMIT = 24;

function text(parts: readonly ts.SymbolDisplayPart[] | undefined): string {
  return (parts ?? []).map((p) => p.text).join('');
}

function tagText(tag: ts.JSDocTagInfo): string {
  return text(tag.text);
}

/** The declaration after its name: `(interp: Interp<A>, a: A, b: A): Stream<A>` or `: number`. */
function shortType(name: string, signature: string): string {
  const at = signature.indexOf(name);
  const rest = at >= 0 ? signature.slice(at + name.length) : signature;
  const flat = rest.replace(/\s+/g, ' ').trim();
  return flat.length > 90 ? `${flat.slice(0, 89)}…` : flat;
}

function changesIn(path: string, fileChanges: readonly ts.FileTextChanges[]): TextChange[] {
  const out: TextChange[] = [];
  for (const f of fileChanges) {
    if (f.fileName !== path) continue;
    for (const c of f.textChanges) out.push({ from: c.span.start, to: c.span.start + c.span.length, insert: c.newText });
  }
  return out;
}

/** Start of the identifier that ends at `pos`. */
function wordStart(source: string, pos: number): number {
  let from = pos;
  while (from > 0 && /[\w$]/.test(source.charAt(from - 1))) from--;
  return from;
}

/** Whether an auto-import entry comes from one of {@link AUTO_IMPORT_MODULES}. */
function kinemaModule(entry: ts.CompletionEntry): string | undefined {
  const spec = entry.data?.moduleSpecifier ?? entry.source;
  return spec !== undefined && AUTO_IMPORT_MODULES.includes(spec) ? spec : undefined;
}

/**
 * The completion options at `pos` of `path`: what is in scope (locals, members, keywords and
 * globals) and the exports of {@link AUTO_IMPORT_MODULES} not imported yet. `null` where TypeScript
 * has nothing (inside a comment or string, after a space without `explicit`).
 */
export function completions(env: VirtualTypeScriptEnvironment, path: string, pos: number, explicit: boolean): CompletionList | null {
  const source = env.getSourceFile(path)?.getFullText();
  if (source === undefined) return null;
  const from = wordStart(source, pos);
  const word = source.slice(from, pos);
  const before = source.charAt(pos - 1);
  if (!word && before !== '.' && !explicit) return null;
  const info = env.languageService.getCompletionsAtPosition(path, pos, { ...preferences, triggerKind: explicit ? ts.CompletionTriggerKind.Invoked : ts.CompletionTriggerKind.TriggerCharacter }, formatOptions);
  if (!info) return null;
  const lower = word.toLowerCase();
  const options: CompletionOption[] = [];
  for (const entry of info.entries) {
    if (entry.kind === ts.ScriptElementKind.warning) continue;
    if (entry.hasAction && entry.data) {
      // Auto-imports: Kinema's own exports only (three.js is used as a namespace, `THREE.…`).
      const module = kinemaModule(entry);
      if (module === undefined) continue;
      options.push({ label: entry.name, kind: entry.kind, sortText: entry.sortText, module, source: entry.source ?? module, data: entry.data });
      continue;
    }
    options.push({ label: entry.name, kind: entry.kind, sortText: entry.sortText, ...(entry.source === undefined ? {} : { source: entry.source }) });
  }
  // Types of the best options that match what was typed (the ones the list shows first).
  const ranked = options
    .map((o, i) => ({ o, i, starts: o.label.toLowerCase().startsWith(lower) }))
    .filter((x) => !lower || x.o.label.toLowerCase().includes(lower))
    .sort((a, b) => Number(b.starts) - Number(a.starts) || a.o.sortText.localeCompare(b.o.sortText) || a.o.label.localeCompare(b.o.label))
    .slice(0, DETAIL_LIMIT);
  for (const { o, i } of ranked) {
    const details = env.languageService.getCompletionEntryDetails(path, pos, o.label, formatOptions, o.source, preferences, o.data);
    if (!details) continue;
    const reference = o.module !== undefined ? `${o.module}:${o.label}` : entryReference(env, path, pos, o);
    options[i] = { ...o, detail: shortType(o.label, text(details.displayParts)), ...(reference === null ? {} : { reference }) };
  }
  return { from, options, incomplete: info.isIncomplete === true || options.some((o) => o.module !== undefined) };
}

/** Type, TSDoc and the import changes of one option of {@link completions} (asked at `pos`). */
export function completionDetails(
  env: VirtualTypeScriptEnvironment,
  path: string,
  pos: number,
  option: Pick<CompletionOption, 'label' | 'source' | 'data'>,
): CompletionDetails | null {
  const d = env.languageService.getCompletionEntryDetails(path, pos, option.label, formatOptions, option.source, preferences, option.data);
  if (!d) return null;
  const actions = d.codeActions ?? [];
  const module = option.data?.moduleSpecifier;
  const reference = module !== undefined && AUTO_IMPORT_MODULES.includes(module) ? `${module}:${option.label}` : entryReference(env, path, pos, option);
  return {
    signature: text(d.displayParts),
    documentation: text(d.documentation),
    tags: (d.tags ?? []).map((t) => ({ name: t.name, text: tagText(t) })),
    changes: actions.flatMap((a) => changesIn(path, a.changes)),
    actions: actions.map((a) => a.description),
    ...(reference === null ? {} : { reference }),
  };
}

/** Signature help at `pos`; `trigger` is the character just typed (`(` or `,`), if any. */
export function signatureHelp(env: VirtualTypeScriptEnvironment, path: string, pos: number, trigger: '(' | ',' | null): SignatureHelp | null {
  const reason: ts.SignatureHelpTriggerReason = trigger ? { kind: 'characterTyped', triggerCharacter: trigger } : { kind: 'invoked' };
  const help = env.languageService.getSignatureHelpItems(path, pos, { triggerReason: reason });
  if (!help || help.items.length === 0) return null;
  return {
    signatures: help.items.map((item) => ({
      prefix: text(item.prefixDisplayParts),
      parameters: item.parameters.map((p) => ({ label: text(p.displayParts), documentation: text(p.documentation) })),
      separator: text(item.separatorDisplayParts),
      suffix: text(item.suffixDisplayParts),
      documentation: text(item.documentation),
    })),
    active: help.selectedItemIndex,
    argument: help.argumentIndex,
    from: help.applicableSpan.start,
    to: help.applicableSpan.start + help.applicableSpan.length,
  };
}

function severity(d: ts.Diagnostic): FixableDiagnostic['severity'] {
  if (d.code === 7027) return 'warning';
  if (d.category === ts.DiagnosticCategory.Error) return 'error';
  if (d.category === ts.DiagnosticCategory.Warning) return 'warning';
  return 'info';
}

/** The quick fixes TypeScript offers for the diagnostic `code` on `from..to`. */
export function quickFixes(env: VirtualTypeScriptEnvironment, path: string, from: number, to: number, code: number): QuickFix[] {
  let fixes: readonly ts.CodeFixAction[];
  try {
    fixes = env.languageService.getCodeFixesAtPosition(path, from, to, [code], formatOptions, preferences);
  } catch {
    // A diagnostic TypeScript has no fixer for (or a stale range) has no fixes.
    return [];
  }
  return fixes.map((f) => ({ fixName: f.fixName, description: f.description, changes: changesIn(path, f.changes) }));
}

/** The syntactic and semantic diagnostics of `path`, each with the names of its quick fixes. */
export function diagnostics(env: VirtualTypeScriptEnvironment, path: string): FixableDiagnostic[] {
  if (!env.getSourceFile(path)) return [];
  const all = [...env.languageService.getSyntacticDiagnostics(path), ...env.languageService.getSemanticDiagnostics(path)];
  const out: FixableDiagnostic[] = [];
  for (const d of all) {
    if (d.start === undefined || d.length === undefined) continue;
    const fixes = quickFixes(env, path, d.start, d.start + d.length, d.code).map((f) => ({ fixName: f.fixName, description: f.description }));
    out.push({ from: d.start, to: d.start + d.length, severity: severity(d), message: ts.flattenDiagnosticMessageText(d.messageText, '\n'), code: d.code, fixes });
  }
  return out;
}

/** The display path of a virtual file: `@kinema/core/src/…` for a package file. */
function titleOf(file: string): string {
  return file.replace(/^\/node_modules\//, '');
}

/** Where the name at `pos` is defined (the first definition), with the file's text when it is a library file. */
export function definition(env: VirtualTypeScriptEnvironment, path: string, pos: number): Definition | null {
  const defs = env.languageService.getDefinitionAtPosition(path, pos);
  const def = defs?.find((d) => d.fileName.startsWith('/node_modules/@kinema/')) ?? defs?.[0];
  if (!def) return null;
  const from = def.textSpan.start;
  const to = from + def.textSpan.length;
  if (def.fileName === path) return { file: def.fileName, title: titleOf(def.fileName), from, to, name: def.name };
  const file = env.getSourceFile(def.fileName) ?? env.languageService.getProgram()?.getSourceFile(def.fileName);
  const body = file?.getFullText() ?? env.sys.readFile(def.fileName);
  if (body === undefined) return null;
  return { file: def.fileName, title: titleOf(def.fileName), from, to, text: body, name: def.name };
}

/** The Kinema package a virtual file belongs to (`/node_modules/@kinema/core/src/…` → `@kinema/core`). */
function packageOf(fileName: string): string | null {
  const m = /\/@kinema\/(core|webgl)\//.exec(fileName);
  return m ? `@kinema/${m[1]}` : null;
}

/** The name of a declaration's owner when it is a member of a named class or interface. */
function ownerName(decl: ts.Declaration): string | null {
  const parent = decl.parent as ts.Node | undefined;
  if (parent && (ts.isClassDeclaration(parent) || ts.isInterfaceDeclaration(parent)) && parent.name) return parent.name.text;
  return null;
}

/**
 * The docs' reference key of a symbol: `"<package>:<name>"` for a top-level declaration of a
 * Kinema package, `"<package>:<Owner>.<member>"` for a member of one of its classes or
 * interfaces, `null` for anything else (the program's own names, three.js, the DOM). Aliases
 * (imports) are followed to what they name.
 */
export function referenceKey(checker: ts.TypeChecker, symbol: ts.Symbol): string | null {
  const target = symbol.flags & ts.SymbolFlags.Alias ? checker.getAliasedSymbol(symbol) : symbol;
  const decl = target.valueDeclaration ?? target.declarations?.[0];
  if (!decl) return null;
  const pkg = packageOf(decl.getSourceFile().fileName);
  if (!pkg) return null;
  const owner = ownerName(decl);
  const name = target.getName();
  return owner ? `${pkg}:${owner}.${name}` : `${pkg}:${name}`;
}

function entryReference(env: VirtualTypeScriptEnvironment, path: string, pos: number, option: Pick<CompletionOption, 'label' | 'source' | 'data'>): string | null {
  const checker = env.languageService.getProgram()?.getTypeChecker();
  const symbol = env.languageService.getCompletionEntrySymbol(path, pos, option.label, option.source);
  return checker && symbol ? referenceKey(checker, symbol) : null;
}

/** The innermost identifier (or private name) of `file` that contains `pos`, if any. */
function identifierAt(file: ts.SourceFile, pos: number): ts.Node | null {
  let found: ts.Node | null = null;
  const visit = (node: ts.Node): void => {
    if (pos < node.getStart(file) || pos >= node.getEnd()) return;
    if (ts.isIdentifier(node) || ts.isPrivateIdentifier(node)) found = node;
    node.forEachChild(visit);
  };
  file.forEachChild(visit);
  return found;
}

/** The reference key (see {@link referenceKey}) of the name at `pos` of `path`, or `null`. */
export function referenceAt(env: VirtualTypeScriptEnvironment, path: string, pos: number): string | null {
  const program = env.languageService.getProgram();
  const file = program?.getSourceFile(path);
  if (!program || !file) return null;
  const node = identifierAt(file, pos);
  if (!node) return null;
  const checker = program.getTypeChecker();
  // An object literal's shorthand property names the local, not the property.
  const symbol = ts.isShorthandPropertyAssignment(node.parent) ? checker.getShorthandAssignmentValueSymbol(node.parent) : checker.getSymbolAtLocation(node);
  return symbol ? referenceKey(checker, symbol) : null;
}
