/**
 * The code editor: CodeMirror 6 with TypeScript highlighting, and from the TypeScript worker:
 * completion with auto-imports (`completion.ts`), hover (`hover.ts`), parameter help
 * (`signature.ts`), diagnostics with quick fixes (`quick-fix.ts`) and go to definition
 * (`definition.ts`); a second lint source shows the runner's errors at their line (an error
 * without a line is shown in the error panel only). The worker starts with the page
 * (`ts-boot.ts`); until its types are loaded, hover and completion answer from the summary of
 * Kinema's exports (`reference-fallback.ts`), else say "loading types…".
 * @module
 */
import { basicSetup } from 'codemirror';
import { EditorView, keymap } from '@codemirror/view';
import { EditorState, Prec, StateEffect, StateField } from '@codemirror/state';
import { javascript } from '@codemirror/lang-javascript';
import { indentWithTab } from '@codemirror/commands';
import { forceLinting, linter, lintGutter, type Diagnostic } from '@codemirror/lint';
import type { HoverInfo } from '@valtown/codemirror-ts';
import { appendHoverReference, withReferenceLinks } from './doc-links.js';
import * as Comlink from 'comlink';
import type { ProgramError } from '../shared/protocol.js';
import type { KinemaWorkerApi } from './ts-worker.js';
import type { LanguageClient, LanguageWorker } from './language-client.js';
import { typesWorker } from './ts-boot.js';
import { kinemaCompletion } from './completion.js';
import { kinemaHover } from './hover.js';
import { kinemaSignatureHelp } from './signature.js';
import { typeDiagnostics, typeLinter } from './quick-fix.js';
import { goToDefinition, type SourceViewer } from './definition.js';
import type { FixableDiagnostic } from './language.js';
import './language.css';

/** What the editor calls back. */
export interface EditorCallbacks {
  /** The document changed (after each transaction that changed it). */
  changed(source: string): void;
  /** Ctrl/Cmd+Enter. */
  run(): void;
  /** Ctrl/Cmd+. */
  stop(): void;
}

/** Options of {@link createEditor}. */
export interface EditorOptions {
  /** Waits for {@link CodeEditor.loadTypes} before starting the TypeScript worker (tests of the loading state). */
  readonly deferTypes?: boolean;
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
  /** The TypeScript diagnostics of the program now, with their quick fixes (for debugging). */
  typeDiagnostics(): Promise<readonly FixableDiagnostic[]>;
  /** Starts the TypeScript worker now if it has not started (see {@link EditorOptions.deferTypes}). */
  loadTypes(): void;
  /** The read-only source views opened by go to definition. */
  readonly sources: SourceViewer;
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

/** The runner's error at its line; an error without a line gets no marker (the error panel shows it). */
function errorDiagnostic(view: EditorView, error: ProgramError): Diagnostic | null {
  if (error.line === null) return null;
  const doc = view.state.doc;
  const lineNo = Math.min(Math.max(error.line, 1), doc.lines);
  const line = doc.line(lineNo);
  let from = line.from;
  if (error.column !== null) from = Math.min(line.to, line.from + Math.max(0, error.column - 1));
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
export function createEditor(parent: HTMLElement, initial: string, callbacks: EditorCallbacks, options: EditorOptions = {}): CodeEditor {
  let typesOk = false;
  // The worker (TypeScript and all declarations, several MB, one module) starts with the page
  // (`ts-boot.ts`): it loads and parses on its own thread while the page and the runner start.
  // Until its types are loaded, hover and completion answer from the API summary
  // (`reference-fallback.ts`) or say "loading types…".
  let startWorker: () => void = () => undefined;
  const started = new Promise<LanguageWorker>((resolve) => {
    startWorker = () => {
      startWorker = () => undefined;
      resolve(Comlink.wrap<KinemaWorkerApi>(typesWorker()));
    };
  });
  let markReady: (w: LanguageWorker) => void = () => undefined;
  const client: LanguageClient = {
    path: PROGRAM_PATH,
    isReady: () => typesOk,
    ready: new Promise<LanguageWorker>((resolve) => (markReady = resolve)),
  };
  const definitions = goToDefinition(client, parent, () => view);

  // Re-lints when the error changes (forceLinting alone only hurries a lint already scheduled).
  const runtimeLint = linter(
    (view) => {
      const error = view.state.field(errorField);
      const d = error ? errorDiagnostic(view, error) : null;
      // For tests: where the runner's error is marked ('none' when it has no line).
      document.documentElement.dataset['errorMarker'] = error ? (d ? String(view.state.doc.lineAt(d.from).number) : 'none') : '';
      return d ? [d] : [];
    },
    { delay: 0, needsRefresh: (u) => u.transactions.some((t) => t.effects.some((e) => e.is(setErrorEffect) || e.is(relintEffect))) },
  );
  // The TypeScript linter with quick fixes, skipping until the environment is ready.
  const typeLint = typeLinter(client);
  // Edits go to the worker once it is ready (it gets the whole text then).
  const sync = EditorView.updateListener.of((u) => {
    if (u.docChanged && typesOk) void client.ready.then((w) => w.updateFile({ path: PROGRAM_PATH, code: u.state.doc.toString() }));
  });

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
        sync,
        errorField,
        typeLint,
        runtimeLint,
        lintGutter(),
        kinemaCompletion(client, withReferenceLinks),
        kinemaHover(client, renderHover),
        kinemaSignatureHelp(client),
        definitions.extension,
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
    // Edits were not sent until now: from here they go through (in order, after this), and the
    // current text is sent once.
    const sent = w.updateFile({ path: PROGRAM_PATH, code: view.state.doc.toString() });
    typesOk = true;
    markReady(w);
    await sent;
    view.dispatch({ effects: relintEffect.of(null) });
    forceLinting(view);
    // For playground/scripts/types-ready.mjs: where the time went, in ms since navigation.
    void w.timings().then((t) => {
      const at = (epoch: number): number => Math.round(epoch - performance.timeOrigin);
      document.documentElement.dataset['typesTiming'] = JSON.stringify({ workerStart: at(t.workerStart), evaluated: at(t.evaluated), environment: Math.round(t.environmentMs), ready: Math.round(performance.now()) });
    });
    document.documentElement.dataset['types'] = 'ready';
  })();

  if (!options.deferTypes) startWorker();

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
    typeDiagnostics: () => typeDiagnostics(client),
    loadTypes: () => startWorker(),
    sources: definitions.viewer,
    setProgramError(error) {
      view.dispatch({ effects: setErrorEffect.of(error) });
      forceLinting(view);
    },
  };
}
