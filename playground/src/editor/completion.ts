/**
 * Completion from the TypeScript worker: names in scope and members, and Kinema's exports that
 * are not imported yet (choosing one adds the import, merged into an existing
 * `import { … } from '@kinema/core'`, in the same transaction, so one undo takes both back).
 * Each option shows its type; its info panel shows the declaration, TSDoc and the import it adds.
 * While the types load, the list offers Kinema's exports from the API summary
 * (`reference-fallback.ts`, marked "types loading"), or says "loading types…" until that has
 * loaded (Enter still inserts a newline), and is replaced by the real options as soon as they
 * are ready. Each item's info links to its reference entry in the docs (`doc-links.ts`).
 *
 * Enter accepts the item the list shows: also while the list waits for its update after a
 * keystroke (CodeMirror then shows the previous list disabled and would insert a newline), and
 * also in the first moments after it opened.
 * @module
 */
import {
  acceptCompletion,
  autocompletion,
  closeCompletion,
  completionStatus,
  currentCompletions,
  pickedCompletion,
  selectedCompletion,
  startCompletion,
  type Completion,
  type CompletionContext,
  type CompletionResult,
  type CompletionSource,
} from '@codemirror/autocomplete';
import { Prec, StateField, type Extension } from '@codemirror/state';
import { EditorView, keymap, ViewPlugin } from '@codemirror/view';
import type { CompletionDetails, CompletionOption } from './language.js';
import { LOADING_TYPES, type LanguageClient } from './language-client.js';
import { appendReference, kinemaImports, loadApiIndex, referenceLink, resolveReference, selfLinked } from './doc-links.js';
import { apiSummaryNow, entryDetail, importChanges, loadApiSummary, type ApiEntry, type ApiSummary } from './reference-fallback.js';

/** The placeholder option shown while the types load. */
const loadingOption: Completion = {
  label: LOADING_TYPES,
  type: 'text',
  detail: 'completion starts when TypeScript is ready',
  apply: (view) => closeCompletion(view),
};

/** CodeMirror's icon class for a TypeScript element kind. */
function iconType(kind: string): string | undefined {
  switch (kind) {
    case 'function':
    case 'local function':
      return 'function';
    case 'method':
    case 'construct':
    case 'call':
      return 'method';
    case 'class':
    case 'local class':
      return 'class';
    case 'interface':
      return 'interface';
    case 'type':
    case 'type parameter':
    case 'primitive type':
      return 'type';
    case 'enum':
      return 'enum';
    case 'const':
      return 'constant';
    case 'let':
    case 'var':
    case 'local var':
    case 'parameter':
    case 'alias':
      return 'variable';
    case 'property':
    case 'getter':
    case 'setter':
    case 'accessor':
      return 'property';
    case 'keyword':
      return 'keyword';
    case 'module':
    case 'external module name':
      return 'namespace';
    default:
      return undefined;
  }
}

/** The info panel of an option: declaration, TSDoc (paragraphs kept), tags, and the import it adds. */
export function renderCompletionInfo(details: CompletionDetails, option: CompletionOption): HTMLElement {
  const dom = document.createElement('div');
  dom.className = 'kinema-completion-info';
  dom.dataset['testid'] = 'completion-info';
  const sig = dom.appendChild(document.createElement('pre'));
  sig.className = 'hover-signature';
  sig.textContent = details.signature;
  if (option.module !== undefined) {
    const imp = dom.appendChild(document.createElement('div'));
    imp.className = 'completion-import';
    imp.textContent = `Adds import { ${option.label} } from '${option.module}'`;
  }
  if (details.documentation) {
    const doc = dom.appendChild(document.createElement('div'));
    doc.className = 'hover-doc';
    doc.textContent = details.documentation.replace(/([^\n])\n(?!\n)/g, '$1 ');
  }
  for (const tag of details.tags) {
    if (tag.name === 'example') {
      const pre = dom.appendChild(document.createElement('pre'));
      pre.className = 'hover-example';
      pre.textContent = tag.text.trim();
    } else if (tag.name !== 'module') {
      const p = dom.appendChild(document.createElement('div'));
      p.className = 'hover-tag';
      p.textContent = `@${tag.name} ${tag.text}`;
    }
  }
  return dom;
}

/** Inserts an auto-import option: its name and its import, in one transaction. */
async function applyAutoImport(client: LanguageClient, view: EditorView, completion: Completion, option: CompletionOption, from: number, to: number): Promise<void> {
  const worker = await client.ready;
  const ask = { label: option.label, ...(option.source === undefined ? {} : { source: option.source }), ...(option.data === undefined ? {} : { data: option.data }) };
  // The worker has the document as of now (edits are sent in order): the changes it returns are
  // in these offsets. A keystroke in between asks again.
  for (let attempt = 0; attempt < 3; attempt++) {
    const doc = view.state.doc;
    const details = await worker.completionDetails({ path: client.path, pos: to, option: ask });
    if (view.state.doc !== doc) continue;
    const imports = (details?.changes ?? []).filter((c) => c.to <= from || c.from >= to);
    const changes = view.state.changes([...imports, { from, to, insert: option.label }]);
    // The cursor goes after the name, wherever the import above moved it.
    view.dispatch({ changes, selection: { anchor: changes.mapPos(to, 1) }, userEvent: 'input.complete', annotations: pickedCompletion.of(completion), scrollIntoView: true });
    return;
  }
  view.dispatch({ changes: { from, to, insert: option.label }, userEvent: 'input.complete', annotations: pickedCompletion.of(completion) });
}

function toCompletion(client: LanguageClient, option: CompletionOption, pos: number): Completion {
  const type = iconType(option.kind);
  const info = async (): Promise<Node | null> => {
    const worker = await client.ready;
    const ask = { label: option.label, ...(option.source === undefined ? {} : { source: option.source }), ...(option.data === undefined ? {} : { data: option.data }) };
    const details = await worker.completionDetails({ path: client.path, pos, option: ask });
    if (!details) return null;
    const dom = renderCompletionInfo(details, option);
    if (details.reference !== undefined) dom.dataset['reference'] = details.reference;
    return dom;
  };
  // The reference link: to the symbol the details name (else the one the list named).
  const linkedInfo = async (): Promise<Node | null> => {
    const dom = await info();
    const key = dom instanceof HTMLElement ? (dom.dataset['reference'] ?? option.reference) : undefined;
    if (dom instanceof HTMLElement && key !== undefined) await appendReference(dom, key);
    return dom;
  };
  const c: Completion = {
    label: option.label,
    boost: Math.max(-99, -Number(option.sortText) || 0),
    info: linkedInfo,
    ...(type === undefined ? {} : { type }),
    ...(option.detail === undefined ? (option.module === undefined ? {} : { detail: option.module }) : { detail: option.detail }),
  };
  if (option.module !== undefined) {
    c.apply = (view, completion, from, to) => void applyAutoImport(client, view, completion, option, from, to);
  }
  selfLinked.add(c);
  return c;
}

/** The section of the items offered from the API summary while the types load. */
const FALLBACK_SECTION = { name: 'Kinema exports (types loading)', rank: 0 };

/** Items offered from the API summary (replaced by the worker's once it is ready). */
const fallbackItems = new WeakSet<Completion>();

/** The info panel of a summary item: declaration, a "types loading" note, TSDoc, tags, the import, the link. */
export function renderFallbackInfo(entry: ApiEntry, imported: boolean): HTMLElement {
  const dom = renderCompletionInfo(
    { signature: entry.signature, documentation: entry.doc, tags: entry.tags, changes: [], actions: [] },
    { label: entry.name, kind: entry.kind, sortText: '', ...(imported ? {} : { module: entry.module }) },
  );
  const note = document.createElement('div');
  note.className = 'kinema-fallback-note';
  note.dataset['testid'] = 'fallback-note';
  note.textContent = 'types loading — showing the reference';
  dom.insertBefore(note, dom.children[1] ?? null);
  void loadApiIndex().then((index) => {
    const ref = index && resolveReference(`${entry.module}:${entry.name}`, index);
    if (ref) dom.append(referenceLink(ref.key, ref.url));
  });
  return dom;
}

/** The summary's exports as completion items for `source` (an item not imported yet adds its import). */
function fallbackOptions(summary: ApiSummary, source: string): Completion[] {
  const out: Completion[] = [];
  const { names } = kinemaImports(source);
  for (const entries of summary.values()) {
    for (const entry of entries) {
      const local = names.get(entry.name);
      // A name the program imports from the other package: that one is meant (no clashing import).
      if (local && local.pkg !== entry.module) continue;
      const imported = local?.name === entry.name;
      const type = iconType(entry.kind);
      const c: Completion = {
        label: entry.name,
        detail: entryDetail(entry),
        section: FALLBACK_SECTION,
        info: () => renderFallbackInfo(entry, imported),
        ...(type === undefined ? {} : { type }),
        apply: (view, completion, from, to) => {
          const imports = importChanges(view.state.doc.toString(), entry.name, entry.module).filter((ch) => ch.to <= from || ch.from >= to);
          const changes = view.state.changes([...imports, { from, to, insert: entry.name }]);
          view.dispatch({ changes, selection: { anchor: changes.mapPos(to, 1) }, userEvent: 'input.complete', annotations: pickedCompletion.of(completion), scrollIntoView: true });
        },
      };
      fallbackItems.add(c);
      selfLinked.add(c);
      out.push(c);
    }
  }
  return out;
}

/**
 * The option of the list the user sees: the selected one, and while the list waits for its update
 * after a keystroke (CodeMirror shows it disabled, `selectedCompletion` is `null`), the one it
 * showed selected.
 */
const shownOption = StateField.define<Completion | null>({
  create: () => null,
  update(value, tr) {
    const selected = selectedCompletion(tr.state);
    if (selected) return selected;
    return completionStatus(tr.state) === 'pending' ? value : null;
  },
});

/** Whether `word` matches `label` as CodeMirror's filter does (its characters in order, any case). */
function matches(label: string, word: string): boolean {
  const l = label.toLowerCase();
  let i = 0;
  for (const ch of word.toLowerCase()) {
    i = l.indexOf(ch, i);
    if (i < 0) return false;
    i++;
  }
  return true;
}

/** Accepts `completion` over the word before the cursor (as CodeMirror would with its own range). */
function acceptShown(view: EditorView, completion: Completion): boolean {
  const head = view.state.selection.main.head;
  const line = view.state.doc.lineAt(head);
  const before = /[\w$]*$/.exec(line.text.slice(0, head - line.from))?.[0] ?? '';
  if (!matches(completion.label, before)) return false;
  const from = head - before.length;
  closeCompletion(view);
  if (typeof completion.apply === 'function') completion.apply(view, completion, from, head);
  else {
    const insert = completion.apply ?? completion.label;
    view.dispatch({ changes: { from, to: head, insert }, selection: { anchor: from + insert.length }, userEvent: 'input.complete', annotations: pickedCompletion.of(completion), scrollIntoView: true });
  }
  return true;
}

/** Enter: a newline on the placeholder, else the item shown (see the module's doc). */
function enter(view: EditorView): boolean {
  const selected = selectedCompletion(view.state);
  if (selected === loadingOption) {
    closeCompletion(view);
    return false;
  }
  if (selected) return acceptCompletion(view) || acceptShown(view, selected);
  const shown = view.state.field(shownOption, false);
  if (shown && shown !== loadingOption && completionStatus(view.state) === 'pending') return acceptShown(view, shown);
  return false;
}

/**
 * The completion extension (replaces CodeMirror's default sources). `wrap` decorates the source
 * (the docs' reference links in the info panel).
 */
export function kinemaCompletion(client: LanguageClient, wrap: (source: CompletionSource) => CompletionSource = (s) => s): Extension {
  const source = async (ctx: CompletionContext): Promise<CompletionResult | null> => {
    const word = ctx.matchBefore(/[\w$]+/);
    const afterDot = ctx.state.sliceDoc(ctx.pos - 1, ctx.pos) === '.';
    if (!word && !afterDot && !ctx.explicit) return null;
    const from = word?.from ?? ctx.pos;
    if (!client.isReady()) {
      // Kinema's exports from the summary (a member after `.` needs the types).
      const summary = apiSummaryNow();
      if (!summary || afterDot || !word) return { from, options: [loadingOption], filter: false };
      return { from, options: fallbackOptions(summary, ctx.state.doc.toString()), validFor: /^[\w$]*$/ };
    }
    const worker = await client.ready;
    const list = await worker.completions({ path: client.path, pos: ctx.pos, explicit: ctx.explicit });
    if (!list || ctx.aborted) return null;
    return {
      from: list.from,
      options: list.options.map((o) => toCompletion(client, o, ctx.pos)),
      // A complete list is filtered by CodeMirror while the word grows; an incomplete one (auto-imports) is asked again.
      ...(list.incomplete ? {} : { validFor: /^[\w$]*$/ }),
    };
  };
  const whenReady = ViewPlugin.define((view) => {
    let live = true;
    const showing = (): boolean => completionStatus(view.state) !== null && currentCompletions(view.state).some((c) => c === loadingOption || fallbackItems.has(c));
    void loadApiSummary().then(() => {
      // A "loading types…" list still open becomes the summary's.
      if (live && !client.isReady() && completionStatus(view.state) !== null && currentCompletions(view.state).includes(loadingOption)) startCompletion(view);
    });
    void client.ready.then(() => {
      // A "loading types…" or summary list still open becomes the real one.
      if (live && showing()) startCompletion(view);
    });
    return {
      destroy() {
        live = false;
      },
    };
  });
  return [
    // Before autocompletion's own keymap (same precedence, earlier wins), which would accept it.
    Prec.highest(
      keymap.of([
        { key: 'Enter', run: enter },
      ]),
    ),
    autocompletion({ override: [wrap(source)], icons: true }),
    shownOption,
    whenReady,
  ];
}
