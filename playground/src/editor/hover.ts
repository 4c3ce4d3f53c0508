/**
 * Hover from the TypeScript worker: the type and TSDoc of the name under the pointer, drawn by the
 * editor's renderer. Before the types are loaded a hover over a name the program imports from
 * `@kinema/*` shows that export's declaration and TSDoc from the API summary
 * (`reference-fallback.ts`), marked "types loading — showing the reference"; over any other name
 * it shows "loading types…". Either fills in the real type in place as soon as the types are
 * ready (no second hover needed).
 * @module
 */
import type { Extension } from '@codemirror/state';
import { hoverTooltip, type EditorView } from '@codemirror/view';
import type { HoverInfo } from '@valtown/codemirror-ts';
import { identifierAt, LOADING_TYPES, type LanguageClient } from './language-client.js';
import { apiSummaryNow, entryAt, type ApiEntry } from './reference-fallback.js';

/** A hover of a summary entry, in the shape of the worker's (the reference key included). */
export function entryHover(entry: ApiEntry, from: number, to: number): HoverInfo & { readonly reference: string } {
  const part = (text: string) => ({ text, kind: 'text' });
  return {
    start: from,
    end: to,
    typeDef: undefined,
    quickInfo: {
      kind: entry.kind as never,
      kindModifiers: '',
      textSpan: { start: from, length: to - from },
      displayParts: [part(entry.signature)],
      documentation: entry.doc ? [part(entry.doc)] : [],
      tags: entry.tags.map((t) => ({ name: t.name, text: [part(t.text)] })),
    },
    reference: `${entry.module}:${entry.name}`,
  };
}

/** Draws a hover's content. */
export type HoverRenderer = (info: HoverInfo, view: EditorView) => { dom: HTMLElement };

/** The hover extension. */
export function kinemaHover(client: LanguageClient, render: HoverRenderer): Extension {
  return hoverTooltip(async (view, pos) => {
    if (!client.isReady()) {
      const source = view.state.doc.toString();
      const word = identifierAt(source, pos);
      if (!word) return null;
      const summary = apiSummaryNow();
      const entry = summary && entryAt(summary, source, word.from, word.to);
      return {
        pos: word.from,
        end: word.to,
        above: true,
        create: () => {
          // A host whose content is replaced when the types are ready (the renderer may still
          // append to what it drew, e.g. the reference link once the docs index has loaded).
          const dom = document.createElement('div');
          dom.className = 'kinema-hover-host';
          if (entry) {
            const drawn = render(entryHover(entry, word.from, word.to), view).dom;
            drawn.dataset['testid'] = 'hover-fallback';
            const note = document.createElement('div');
            note.className = 'kinema-fallback-note';
            note.textContent = 'types loading — showing the reference';
            drawn.insertBefore(note, drawn.children[1] ?? null);
            dom.append(drawn);
          } else {
            const loading = dom.appendChild(document.createElement('div'));
            loading.className = 'kinema-hover kinema-hover-loading';
            loading.dataset['testid'] = 'hover-loading';
            loading.textContent = LOADING_TYPES;
          }
          void client.ready
            .then((worker) => worker.getHover({ path: client.path, pos }))
            .then((info) => {
              if (!info) {
                if (!entry) dom.replaceChildren(Object.assign(document.createElement('div'), { className: 'kinema-hover', textContent: 'no type information here' }));
                return;
              }
              dom.replaceChildren(render(info as HoverInfo, view).dom);
            });
          return { dom };
        },
      };
    }
    const worker = await client.ready;
    const info = (await worker.getHover({ path: client.path, pos })) as HoverInfo | null | undefined;
    if (!info) return null;
    return { pos: info.start, end: info.end, create: () => render(info, view) };
  });
}
