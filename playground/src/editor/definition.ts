/**
 * Go to definition (F12, or Ctrl/Cmd+click): a name defined in the program moves the cursor there;
 * a name defined in `@kinema/core` or `@kinema/webgl` opens a read-only view of that source file
 * over the editor, at the definition (selected), with its path. F12 and Ctrl/Cmd+click work inside
 * that view too (one level deeper each time); "← Back" or Escape goes back a level, the last back
 * to the program, where the cursor was.
 * @module
 */
import type { Extension } from '@codemirror/state';
import { EditorState } from '@codemirror/state';
import { EditorView, keymap, lineNumbers, highlightActiveLine } from '@codemirror/view';
import { javascript } from '@codemirror/lang-javascript';
import { syntaxHighlighting, defaultHighlightStyle, foldGutter } from '@codemirror/language';
import type { Definition } from './language.js';
import type { LanguageClient } from './language-client.js';

/** Where definitions open. */
export interface SourceViewer {
  open(def: Definition): void;
  /** Goes back one level; `false` when no source view is open. */
  back(): boolean;
  /** The definition shown now, or `null`. */
  current(): Definition | null;
}

function createViewer(host: HTMLElement, program: () => EditorView, client: LanguageClient): { viewer: SourceViewer; go: (path: string, pos: number) => Promise<boolean> } {
  const stack: { def: Definition; view: EditorView; box: HTMLElement }[] = [];
  const go = async (path: string, pos: number): Promise<boolean> => {
    const worker = await client.ready;
    const def = await worker.definition({ path, pos });
    if (!def) return false;
    if (def.file === client.path) {
      while (stack.length) back();
      const view = program();
      view.dispatch({ selection: { anchor: def.from, head: def.to }, scrollIntoView: true });
      view.focus();
      return true;
    }
    viewer.open(def);
    return true;
  };
  const back = (): boolean => {
    const top = stack.pop();
    if (!top) return false;
    top.view.destroy();
    top.box.remove();
    const below = stack[stack.length - 1];
    if (below) below.view.focus();
    else program().focus();
    return true;
  };
  const viewer: SourceViewer = {
    open(def) {
      const box = document.createElement('div');
      box.className = 'kinema-source';
      box.dataset['testid'] = 'source-view';
      box.dataset['file'] = def.title;
      box.setAttribute('role', 'dialog');
      box.setAttribute('aria-label', `Source of ${def.name}: ${def.title} (read-only)`);
      const bar = box.appendChild(document.createElement('div'));
      bar.className = 'kinema-source-bar';
      const backBtn = bar.appendChild(document.createElement('button'));
      backBtn.textContent = '← Back';
      backBtn.title = 'Back (Escape)';
      backBtn.dataset['testid'] = 'source-back';
      backBtn.addEventListener('click', () => back());
      const title = bar.appendChild(document.createElement('span'));
      title.className = 'kinema-source-title';
      title.textContent = def.title;
      const ro = bar.appendChild(document.createElement('span'));
      ro.className = 'muted';
      ro.textContent = 'read-only';
      const view = new EditorView({
        parent: box,
        state: EditorState.create({
          doc: def.text ?? '',
          selection: { anchor: def.from, head: def.to },
          extensions: [
            lineNumbers(),
            foldGutter(),
            highlightActiveLine(),
            syntaxHighlighting(defaultHighlightStyle, { fallback: true }),
            javascript({ typescript: true }),
            EditorState.readOnly.of(true),
            EditorView.lineWrapping,
            EditorView.contentAttributes.of({ 'aria-label': `${def.title} (read-only)` }),
            keymap.of([
              { key: 'Escape', run: () => back() },
              { key: 'F12', run: (v) => (void go(def.file, v.state.selection.main.head), true) },
            ]),
            definitionClick((pos) => void go(def.file, pos)),
          ],
        }),
      });
      host.append(box);
      stack.push({ def, view, box });
      view.dispatch({ effects: EditorView.scrollIntoView(def.from, { y: 'center' }) });
      view.focus();
    },
    back,
    current: () => stack[stack.length - 1]?.def ?? null,
  };
  return { viewer, go };
}

/** Ctrl/Cmd+click: calls `go` with the document position clicked. */
function definitionClick(go: (pos: number) => void): Extension {
  return EditorView.domEventHandlers({
    mousedown(e, view) {
      if (e.button !== 0 || !(e.ctrlKey || e.metaKey)) return false;
      const pos = view.posAtCoords({ x: e.clientX, y: e.clientY });
      if (pos === null) return false;
      e.preventDefault();
      go(pos);
      return true;
    },
  });
}

/** Go to definition for the program's editor; source views open inside `host`. */
export function goToDefinition(client: LanguageClient, host: HTMLElement, program: () => EditorView): { extension: Extension; viewer: SourceViewer } {
  host.classList.add('kinema-source-host');
  const { viewer, go } = createViewer(host, program, client);
  return {
    viewer,
    extension: [
      keymap.of([{ key: 'F12', run: (view) => (void go(client.path, view.state.selection.main.head), true) }]),
      definitionClick((pos) => void go(client.path, pos)),
    ],
  };
}
