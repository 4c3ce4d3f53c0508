/**
 * Parameter help: inside a call, a tooltip above the cursor shows the callee's signature with the
 * argument being typed highlighted, that parameter's TSDoc, and the overload count. It opens when
 * `(` or `,` is typed (or on Ctrl/Cmd+Shift+Space), follows the cursor and edits while it stays in
 * the call, and closes outside the call or on Escape.
 * @module
 */
import { StateEffect, StateField, type Extension } from '@codemirror/state';
import { EditorView, keymap, showTooltip, ViewPlugin, type Tooltip, type ViewUpdate } from '@codemirror/view';
import type { SignatureHelp } from './language.js';
import type { LanguageClient } from './language-client.js';

interface Shown {
  readonly pos: number;
  readonly help: SignatureHelp;
}

const setHelp = StateEffect.define<Shown | null>();

const helpField = StateField.define<Shown | null>({
  create: () => null,
  update(value, tr) {
    for (const e of tr.effects) if (e.is(setHelp)) return e.value;
    if (value && tr.docChanged) return { pos: tr.changes.mapPos(value.pos), help: value.help };
    return value;
  },
  provide: (f) => showTooltip.from(f, (s): Tooltip | null => (s ? { pos: s.pos, above: true, strictSide: false, create: () => ({ dom: renderHelp(s.help) }) } : null)),
});

/** The tooltip's content: `prefix param, **active**, param suffix`, then the docs. */
export function renderHelp(help: SignatureHelp): HTMLElement {
  const dom = document.createElement('div');
  dom.className = 'kinema-signature';
  dom.dataset['testid'] = 'signature-help';
  const sig = help.signatures[help.active] ?? help.signatures[0];
  if (!sig) return dom;
  const line = dom.appendChild(document.createElement('pre'));
  line.className = 'kinema-signature-line';
  if (help.signatures.length > 1) {
    const count = line.appendChild(document.createElement('span'));
    count.className = 'kinema-signature-count';
    count.textContent = `${help.active + 1}/${help.signatures.length} `;
  }
  line.append(sig.prefix);
  sig.parameters.forEach((p, i) => {
    if (i > 0) line.append(sig.separator);
    const span = line.appendChild(document.createElement('span'));
    span.className = 'kinema-signature-param';
    span.textContent = p.label;
    if (i === Math.min(help.argument, sig.parameters.length - 1)) {
      span.classList.add('kinema-signature-active');
      span.dataset['testid'] = 'signature-active';
    }
  });
  line.append(sig.suffix);
  const param = sig.parameters[Math.min(help.argument, sig.parameters.length - 1)];
  if (param?.documentation) {
    const p = dom.appendChild(document.createElement('div'));
    p.className = 'kinema-signature-param-doc';
    p.textContent = `${param.label.split(/[?:]/)[0] ?? ''}: ${param.documentation.replace(/\s+/g, ' ')}`;
  }
  if (sig.documentation) {
    const d = dom.appendChild(document.createElement('div'));
    d.className = 'kinema-signature-doc';
    // The summary only: the first paragraph.
    d.textContent = (sig.documentation.split(/\n\s*\n/)[0] ?? '').replace(/\s+/g, ' ');
  }
  return dom;
}

/** The character that should open help, when the update typed `(` or `,`. */
function typedTrigger(u: ViewUpdate): '(' | ',' | null {
  let trigger: '(' | ',' | null = null;
  for (const tr of u.transactions) {
    if (!tr.isUserEvent('input.type')) continue;
    tr.changes.iterChanges((_fa, _ta, _fb, _tb, inserted) => {
      const t = inserted.toString();
      if (t.includes('(')) trigger = '(';
      else if (t.includes(',') && trigger === null) trigger = ',';
    });
  }
  return trigger;
}

/** The signature-help extension. */
export function kinemaSignatureHelp(client: LanguageClient): Extension {
  const plugin = ViewPlugin.fromClass(
    class {
      seq = 0;
      constructor(readonly view: EditorView) {}
      update(u: ViewUpdate): void {
        const trigger = typedTrigger(u);
        const open = u.state.field(helpField) !== null;
        if (trigger !== null || (open && (u.docChanged || u.selectionSet))) this.ask(trigger);
      }
      ask(trigger: '(' | ',' | null): void {
        if (!client.isReady()) return;
        const seq = ++this.seq;
        // Asked after the current update: the worker has seen this edit by then.
        queueMicrotask(() => {
          void client.ready.then(async (worker) => {
            const pos = this.view.state.selection.main.head;
            const help = await worker.signatureHelp({ path: client.path, pos, trigger });
            if (seq !== this.seq) return;
            const shown = this.view.state.field(helpField);
            if (!help && !shown) return;
            this.view.dispatch({ effects: setHelp.of(help ? { pos: this.view.state.selection.main.head, help } : null) });
          });
        });
      }
    },
  );
  const invoke = (view: EditorView): boolean => {
    view.plugin(plugin)?.ask(null);
    return true;
  };
  return [
    helpField,
    plugin,
    keymap.of([
      { key: 'Mod-Shift-Space', run: invoke },
      {
        key: 'Escape',
        run: (view) => {
          // An answer still on its way must not open the help again after Escape.
          const p = view.plugin(plugin);
          if (p) p.seq++;
          if (!view.state.field(helpField)) return false;
          view.dispatch({ effects: setHelp.of(null) });
          return true;
        },
      },
    ]),
  ];
}
