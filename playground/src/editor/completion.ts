/**
 * Completion from the TypeScript worker: names in scope and members, and Kinema's exports that
 * are not imported yet (choosing one adds the import, merged into an existing
 * `import { … } from '@kinema/core'`, in the same transaction, so one undo takes both back).
 * Each option shows its type; its info panel shows the declaration, TSDoc and the import it adds.
 * While the types load, the list says "loading types…" (Enter still inserts a newline) and is
 * replaced by the real options as soon as they are ready.
 * @module
 */
import {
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
import { Prec, type Extension } from '@codemirror/state';
import { EditorView, keymap, ViewPlugin } from '@codemirror/view';
import type { CompletionDetails, CompletionOption } from './language.js';
import { LOADING_TYPES, type LanguageClient } from './language-client.js';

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
    return details ? renderCompletionInfo(details, option) : null;
  };
  const c: Completion = {
    label: option.label,
    boost: Math.max(-99, -Number(option.sortText) || 0),
    info,
    ...(type === undefined ? {} : { type }),
    ...(option.detail === undefined ? (option.module === undefined ? {} : { detail: option.module }) : { detail: option.detail }),
  };
  if (option.module !== undefined) {
    c.apply = (view, completion, from, to) => void applyAutoImport(client, view, completion, option, from, to);
  }
  return c;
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
    if (!client.isReady()) return { from, options: [loadingOption], filter: false };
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
    void client.ready.then(() => {
      // A "loading types…" list still open becomes the real one.
      if (live && completionStatus(view.state) !== null && currentCompletions(view.state).includes(loadingOption)) startCompletion(view);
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
        {
          // Enter on the placeholder is a newline, not a completion.
          key: 'Enter',
          run: (view) => {
            if (selectedCompletion(view.state) === loadingOption) closeCompletion(view);
            return false;
          },
        },
      ]),
    ),
    autocompletion({ override: [wrap(source)], icons: true }),
    whenReady,
  ];
}
