/**
 * Hover from the TypeScript worker: the type and TSDoc of the name under the pointer, drawn by the
 * editor's renderer. Before the types are loaded a hover over a name shows "loading types…" and
 * fills in the type in place as soon as they are ready (no second hover needed).
 * @module
 */
import type { Extension } from '@codemirror/state';
import { hoverTooltip, type EditorView } from '@codemirror/view';
import type { HoverInfo } from '@valtown/codemirror-ts';
import { identifierAt, LOADING_TYPES, type LanguageClient } from './language-client.js';

/** Draws a hover's content. */
export type HoverRenderer = (info: HoverInfo, view: EditorView) => { dom: HTMLElement };

/** The hover extension. */
export function kinemaHover(client: LanguageClient, render: HoverRenderer): Extension {
  return hoverTooltip(async (view, pos) => {
    if (!client.isReady()) {
      const word = identifierAt(view.state.doc.toString(), pos);
      if (!word) return null;
      return {
        pos: word.from,
        end: word.to,
        above: true,
        create: () => {
          const dom = document.createElement('div');
          dom.className = 'kinema-hover kinema-hover-loading';
          dom.dataset['testid'] = 'hover-loading';
          dom.textContent = LOADING_TYPES;
          void client.ready
            .then((worker) => worker.getHover({ path: client.path, pos }))
            .then((info) => {
              if (!info) {
                dom.textContent = 'no type information here';
                return;
              }
              const drawn = render(info as HoverInfo, view).dom;
              dom.className = drawn.className;
              delete dom.dataset['testid'];
              dom.replaceChildren(...Array.from(drawn.childNodes));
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
