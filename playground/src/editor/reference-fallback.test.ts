/**
 * The answers of the editor while the types load (`reference-fallback.ts`) and the API summary
 * they come from (`playground/api-summary.ts`): the summary lists every export of both packages
 * with TypeScript's declaration text and TSDoc; the added import lands where TypeScript's own
 * auto-import puts it, keeps the program, and is not added twice.
 */
import { fileURLToPath } from 'node:url';
import { beforeAll, describe, expect, it } from 'vitest';
import fc from 'fast-check';
import * as core from '@kinema/core';
import * as webgl from '@kinema/webgl';
import { computeApiSummary, type ApiEntry } from '../../api-summary.js';
import { kinemaImports } from './doc-links.js';
import { entryAt, entryDetail, importChanges, indexSummary } from './reference-fallback.js';
import type { TextChange } from './language.js';

const repo = fileURLToPath(new URL('../../..', import.meta.url));
let entries: ApiEntry[];

beforeAll(() => {
  entries = computeApiSummary(repo);
}, 120_000);

function apply(code: string, changes: readonly TextChange[]): string {
  let out = code;
  for (const c of [...changes].sort((a, b) => b.from - a.from)) out = out.slice(0, c.from) + c.insert + out.slice(c.to);
  return out;
}

describe('API summary', () => {
  it('lists every run-time export of both packages once, with its declaration', () => {
    for (const [module, exports] of [['@kinema/core', core], ['@kinema/webgl', webgl]] as const) {
      const names = entries.filter((e) => e.module === module).map((e) => e.name);
      expect(new Set(names).size).toBe(names.length);
      for (const name of Object.keys(exports)) expect(names, `${module} ${name}`).toContain(name);
    }
    const linear = entries.find((e) => e.module === '@kinema/core' && e.name === 'linear');
    expect(linear?.kind).toBe('function');
    expect(linear?.signature).toBe('function linear<A>(I: Interp<A>, a: NoInfer<A>, b: NoInfer<A>): Stream<A>');
    expect(linear?.doc).toMatch(/^Interpolates from `a` to `b`/);
    expect(linear?.tags.some((t) => t.name === 'example')).toBe(true);
    // Types are listed too (completion offers them, hover shows them).
    expect(entries.find((e) => e.module === '@kinema/webgl' && e.name === 'Player')?.signature).toBe('interface Player');
    expect(entryDetail(linear as ApiEntry)).toBe('<A>(I: Interp<A>, a: NoInfer<A>, b: NoInfer<A>): Stream<A>');
  });

  it('finds the entry a name of the program imports, by its local name or through a namespace', () => {
    const summary = indexSummary(entries);
    const code = "import { linear as lin } from '@kinema/core';\nimport * as W from '@kinema/webgl';\nlin; W.createStage; linear;\n";
    const span = (word: string, from = 0) => [code.indexOf(word, from), code.indexOf(word, from) + word.length] as const;
    expect(entryAt(summary, code, ...span('lin;'.slice(0, 3), code.indexOf('\nlin') ))?.name).toBe('linear');
    expect(entryAt(summary, code, ...span('createStage'))?.module).toBe('@kinema/webgl');
    // Not imported: no claim about what it is.
    expect(entryAt(summary, code, ...span('linear;'))).toBeNull();
  });
});

describe('the import a chosen export adds', () => {
  it('as TypeScript adds it', () => {
    expect(apply('const x = linear', importChanges('const x = linear', 'linear', '@kinema/core'))).toBe("import { linear } from '@kinema/core';\n\nconst x = linear");
    const merged = "import { baseWith } from '@kinema/core';\n\nconst s = linear";
    expect(apply(merged, importChanges(merged, 'linear', '@kinema/core'))).toBe("import { baseWith, linear } from '@kinema/core';\n\nconst s = linear");
    const sorted = "import { linear, numberInterp } from '@kinema/core';\nbaseWith";
    expect(apply(sorted, importChanges(sorted, 'baseWith', '@kinema/core'))).toBe("import { baseWith, linear, numberInterp } from '@kinema/core';\nbaseWith");
    const other = "import { baseWith } from '@kinema/core';\n\nexport const c = createStage";
    expect(apply(other, importChanges(other, 'createStage', '@kinema/webgl'))).toBe("import { baseWith } from '@kinema/core';\nimport { createStage } from '@kinema/webgl';\n\nexport const c = createStage");
    expect(importChanges(sorted, 'linear', '@kinema/core')).toEqual([]);
  });

  it('property: the name becomes imported from its module, every other import and the body stay, and a second time adds nothing', () => {
    const ident = fc.constantFrom('linear', 'baseWith', 'seq', 'numberInterp', 'createStage', 'spring', 'repeat', 'Stream', 'bindPosition');
    const module = fc.constantFrom('@kinema/core', '@kinema/webgl');
    const importLine = fc.record({ names: fc.uniqueArray(ident, { minLength: 1, maxLength: 4 }), module, type: fc.boolean() });
    fc.assert(
      fc.property(fc.uniqueArray(importLine, { maxLength: 2, selector: (l) => l.module }), ident, module, fc.constantFrom('', '\n', '\nconst a = 1;\n'), (lines, name, mod, body) => {
        // A valid program imports each name once.
        const all = lines.flatMap((l) => l.names);
        fc.pre(new Set(all).size === all.length);
        const head = lines.map((l) => `import ${l.type ? 'type ' : ''}{ ${l.names.join(', ')} } from '${l.module}';\n`).join('');
        const code = `${head}${body}export const v = ${name}`;
        const before = kinemaImports(code).names;
        // A name the program imports from the other package is not imported again (it would clash).
        fc.pre(before.get(name) === undefined || before.get(name)?.pkg === mod);
        const out = apply(code, importChanges(code, name, mod));
        const after = kinemaImports(out).names;
        const already = before.get(name)?.pkg === mod;
        const ok =
          (already || after.get(name)?.pkg === mod) &&
          [...before].every(([local, v]) => local === name || after.get(local)?.pkg === v.pkg) &&
          out.endsWith(`${body}export const v = ${name}`) &&
          importChanges(out, name, mod).length === 0;
        return ok;
      }),
      { numRuns: 300 },
    );
  });
});
