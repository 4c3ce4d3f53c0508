/**
 * TypeScript diagnostics with quick fixes: each diagnostic carries TypeScript's code fixes as lint
 * actions (buttons in its tooltip and in the lint panel, Ctrl/Cmd+Shift+M), among them "Add
 * import from '@kinema/core'" for a name Kinema exports. A fix is asked for again when applied,
 * so it is computed on the document as it is then.
 * @module
 */
import type { Extension } from '@codemirror/state';
import { linter, type Action, type Diagnostic } from '@codemirror/lint';
import type { EditorView } from '@codemirror/view';
import type { FixableDiagnostic } from './language.js';
import type { LanguageClient } from './language-client.js';

async function applyFix(client: LanguageClient, view: EditorView, d: FixableDiagnostic, fix: FixableDiagnostic['fixes'][number], from: number, to: number): Promise<void> {
  const worker = await client.ready;
  for (let attempt = 0; attempt < 3; attempt++) {
    const doc = view.state.doc;
    const fixes = await worker.quickFixes({ path: client.path, from, to, code: d.code });
    if (view.state.doc !== doc) continue;
    const chosen = fixes.find((f) => f.fixName === fix.fixName && f.description === fix.description) ?? fixes.find((f) => f.fixName === fix.fixName);
    if (!chosen || chosen.changes.length === 0) return;
    view.dispatch({ changes: chosen.changes.map((c) => ({ from: c.from, to: c.to, insert: c.insert })), userEvent: 'input.fix', scrollIntoView: true });
    view.focus();
    return;
  }
}

/** The diagnostics of the program now, with their actions (empty until the types are loaded). */
export async function typeDiagnostics(client: LanguageClient): Promise<FixableDiagnostic[]> {
  if (!client.isReady()) return [];
  const worker = await client.ready;
  return worker.diagnostics({ path: client.path });
}

/** The TypeScript linter with quick-fix actions. */
export function typeLinter(client: LanguageClient, delay = 400): Extension {
  return linter(
    async (view): Promise<Diagnostic[]> => {
      const found = await typeDiagnostics(client);
      const length = view.state.doc.length;
      return found
        .filter((d) => d.to <= length)
        .map((d) => ({
          from: d.from,
          to: d.to,
          severity: d.severity,
          message: d.message,
          source: 'ts',
          actions: d.fixes.map(
            (fix): Action => ({
              name: fix.description,
              apply: (v, from, to) => void applyFix(client, v, d, fix, from, to),
            }),
          ),
        }));
    },
    { delay },
  );
}
