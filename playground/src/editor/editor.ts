/**
 * The code editor: CodeMirror 6 with TypeScript highlighting, and completion, hover and
 * diagnostics from the TypeScript worker; a second lint source shows the runner's errors at their
 * line.
 * @module
 */
import { basicSetup } from 'codemirror';
import { EditorView, keymap } from '@codemirror/view';
import { EditorState, Prec, StateEffect, StateField } from '@codemirror/state';
import { javascript } from '@codemirror/lang-javascript';
import { autocompletion } from '@codemirror/autocomplete';
import { indentWithTab } from '@codemirror/commands';
import { forceLinting, linter, lintGutter, type Diagnostic } from '@codemirror/lint';
import { tsFacetWorker, tsSyncWorker, tsAutocompleteWorker, tsHoverWorker, type HoverInfo } from '@valtown/codemirror-ts';
import { appendHoverReference, withReferenceLinks } from './doc-links.js';
import type { WorkerShape } from '@valtown/codemirror-ts/worker';
import * as Comlink from 'comlink';
import type { ProgramError } from '../shared/protocol.js';

/** What the editor calls back. */
export interface EditorCallbacks {
  /** The document changed (after each transaction that changed it). */
  changed(source: string): void;
  /** Ctrl/Cmd+Enter. */
  run(): void;
  /** Ctrl/Cmd+. */
  stop(): void;
}

/** The editor and its TypeScript worker. */
export interface CodeEditor {
  readonly view: EditorView;
  /** Resolves when the TypeScript environment is ready (types loaded). */
  readonly typesReady: Promise<void>;
  /** The document text. */
  source(): string;
  /** Replaces the document. */
  setSource(source: string): void;
  /** Shows (or clears, with `null`) the program error at its line. */
  setProgramError(error: ProgramError | null): void;
  /** Moves the cursor to the start of a 1-based line and focuses the editor. */
  goToLine(line: number): void;
  /** The TypeScript diagnostics of the program now (for debugging). */
  typeDiagnostics(): Promise<readonly Diagnostic[]>;
}

const PROGRAM_PATH = '/program.ts';

/** Sets the runner's error shown in the editor. */
const setErrorEffect = StateEffect.define<ProgramError | null>();
/** Asks for a lint run (e.g. when the TypeScript environment became ready). */
const relintEffect = StateEffect.define<null>();
const errorField = StateField.define<ProgramError | null>({
  create: () => null,
  update(value, tr) {
    for (const e of tr.effects) if (e.is(setErrorEffect)) value = e.value;
    return value;
  },
});

function errorDiagnostic(view: EditorView, error: ProgramError): Diagnostic {
  const doc = view.state.doc;
  const lineNo = Math.min(Math.max(error.line ?? 1, 1), doc.lines);
  const line = doc.line(lineNo);
  let from = line.from;
  if (error.line !== null && error.column !== null) from = Math.min(line.to, line.from + Math.max(0, error.column - 1));
  // Mark from the column (or the first non-blank character) to the end of the line.
  if (error.column === null) from = line.from + (line.text.length - line.text.trimStart().length);
  const to = Math.max(from, line.to);
  const where = error.phase === 'syntax' ? 'Syntax error' : error.phase === 'loop' ? 'Stopped' : 'Runtime error';
  return { from, to: to === from ? Math.min(doc.length, from + 1) : to, severity: 'error', source: 'kinema', message: `${where}: ${error.message}` };
}

/** Hover: the signature, then the TSDoc summary and its tags (`@example` as code). */
function renderHover(info: HoverInfo): { dom: HTMLElement } {
  const dom = document.createElement('div');
  dom.className = 'kinema-hover';
  const sig = document.createElement('pre');
  sig.className = 'hover-signature';
  for (const part of info.quickInfo?.displayParts ?? []) {
    const span = sig.appendChild(document.createElement('span'));
    span.className = `quick-info-${part.kind}`;
    span.textContent = part.text;
  }
  dom.append(sig);
  const doc = (info.quickInfo?.documentation ?? []).map((p) => p.text).join('');
  if (doc) {
    const p = document.createElement('div');
    p.className = 'hover-doc';
    // TSDoc is hard-wrapped in the source: keep paragraphs, join their lines.
    p.textContent = doc.replace(/([^\n])\n(?!\n)/g, '$1 ');
    dom.append(p);
  }
  for (const tag of info.quickInfo?.tags ?? []) {
    const text = (tag.text ?? []).map((p) => p.text).join('');
    if (tag.name === 'example') {
      const pre = document.createElement('pre');
      pre.className = 'hover-example';
      pre.textContent = text.trim();
      dom.append(pre);
    } else {
      const p = document.createElement('div');
      p.className = 'hover-tag';
      p.textContent = `@${tag.name} ${text}`;
      dom.append(p);
    }
  }
  appendHoverReference(dom, info);
  return { dom };
}

/** Makes the editor in `parent`. */
export function createEditor(parent: HTMLElement, initial: string, callbacks: EditorCallbacks): CodeEditor {
  let typesOk = false;
  // The worker (TypeScript and all declarations, several MB) starts once the page is idle, so the
  // editor and the runner load first; until it is ready the extensions get empty answers.
  let remote: WorkerShape | null = null;
  const started = new Promise<WorkerShape>((resolve) => {
    const start = (): void => {
      const inner = new Worker(new URL('./ts-worker.ts', import.meta.url), { type: 'module' });
      remote = Comlink.wrap(inner) as unknown as WorkerShape;
      resolve(remote);
    };
    if (typeof requestIdleCallback === 'function') requestIdleCallback(start, { timeout: 1500 });
    else setTimeout(start, 300);
  });
  const ready = (): WorkerShape | null => (typesOk ? remote : null);
  const worker = {
    initialize: async () => (await started).initialize(),
    updateFile: async (a: { path: string; code: string }) => ready()?.updateFile(a),
    getLints: async (a: { path: string; diagnosticCodesToIgnore: number[] }) => (await ready()?.getLints(a)) ?? [],
    getAutocompletion: async (a: Parameters<WorkerShape['getAutocompletion']>[0]) => (await ready()?.getAutocompletion(a)) ?? null,
    getHover: async (a: { path: string; pos: number }) => (await ready()?.getHover(a)) ?? undefined,
  } as unknown as WorkerShape;

  // Re-lints when the error changes (forceLinting alone only hurries a lint already scheduled).
  const runtimeLint = linter(
    (view) => {
      const error = view.state.field(errorField);
      return error ? [errorDiagnostic(view, error)] : [];
    },
    { delay: 0, needsRefresh: (u) => u.transactions.some((t) => t.effects.some((e) => e.is(setErrorEffect) || e.is(relintEffect))) },
  );
  // The TypeScript linter, skipping until the environment is ready (a cold worker answers []).
  const typeLint = linter(
    async (view) => {
      if (!typesOk) return [];
      return worker.getLints({ path: PROGRAM_PATH, diagnosticCodesToIgnore: [] });
    },
    { delay: 400 },
  );

  const view = new EditorView({
    parent,
    state: EditorState.create({
      doc: initial,
      extensions: [
        basicSetup,
        javascript({ typescript: true }),
        keymap.of([indentWithTab]),
        Prec.highest(
          keymap.of([
            { key: 'Mod-Enter', run: () => (callbacks.run(), true), preventDefault: true },
            { key: 'Mod-.', run: () => (callbacks.stop(), true), preventDefault: true },
          ]),
        ),
        tsFacetWorker.of({ worker, path: PROGRAM_PATH }),
        tsSyncWorker(),
        errorField,
        typeLint,
        runtimeLint,
        lintGutter(),
        autocompletion({ override: [withReferenceLinks(tsAutocompleteWorker())] }),
        tsHoverWorker({ renderTooltip: renderHover }),
        EditorView.updateListener.of((u) => {
          if (u.docChanged) callbacks.changed(u.state.doc.toString());
        }),
        EditorView.lineWrapping,
        EditorView.contentAttributes.of({ 'aria-label': 'Program source' }),
      ],
    }),
  });
  view.dom.setAttribute('data-testid', 'editor');

  const typesReady = (async () => {
    const w = await started;
    await w.initialize();
    // The sync extension's edits were dropped until now: from here they go through (in order,
    // after this), and the current text is sent once.
    typesOk = true;
    await w.updateFile({ path: PROGRAM_PATH, code: view.state.doc.toString() });
    view.dispatch({ effects: relintEffect.of(null) });
    forceLinting(view);
    document.documentElement.dataset['types'] = 'ready';
  })();

  return {
    view,
    typesReady,
    source: () => view.state.doc.toString(),
    setSource(source) {
      view.dispatch({ changes: { from: 0, to: view.state.doc.length, insert: source } });
    },
    goToLine(line) {
      const l = view.state.doc.line(Math.min(Math.max(1, line), view.state.doc.lines));
      view.dispatch({ selection: { anchor: l.from }, scrollIntoView: true });
      view.focus();
    },
    typeDiagnostics: () => worker.getLints({ path: PROGRAM_PATH, diagnosticCodesToIgnore: [] }),
    setProgramError(error) {
      view.dispatch({ effects: setErrorEffect.of(error) });
      forceLinting(view);
    },
  };
}
