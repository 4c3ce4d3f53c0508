/**
 * The editor's language features (`language.ts`) over the worker's real environment (the same
 * virtual files the playground bundles, read from disk): auto-import completions name the
 * package, their details add (or merge) the import, quick fixes add a missing import,
 * signature help marks the argument, and definitions open library sources.
 */
import { fileURLToPath } from 'node:url';
import { beforeAll, describe, expect, it } from 'vitest';
import fc from 'fast-check';
import type { VirtualTypeScriptEnvironment } from '@typescript/vfs';
import { editorTypeFiles } from '../../editor-types.js';
import { environment, PROGRAM_PATH } from './ts-env.js';
import { completionDetails, completions, definition, diagnostics, quickFixes, referenceAt, signatureHelp, type TextChange } from './language.js';

const repo = fileURLToPath(new URL('../../..', import.meta.url));
let env: VirtualTypeScriptEnvironment;

beforeAll(() => {
  env = environment(editorTypeFiles(repo));
}, 120_000);

function setProgram(code: string): void {
  if (env.getSourceFile(PROGRAM_PATH)) env.updateFile(PROGRAM_PATH, code);
  else env.createFile(PROGRAM_PATH, code);
}

/** Applies changes given in offsets of `code` (any order, non-overlapping). */
function apply(code: string, changes: readonly TextChange[]): string {
  let out = code;
  for (const c of [...changes].sort((a, b) => b.from - a.from)) out = out.slice(0, c.from) + c.insert + out.slice(c.to);
  return out;
}

/** Completes `word` at the end of `code` and applies the option named `label` with its import. */
function complete(code: string, label: string): string {
  setProgram(code);
  const list = completions(env, PROGRAM_PATH, code.length, false);
  const option = list?.options.find((o) => o.label === label);
  expect(option, `${label} is offered`).toBeDefined();
  if (!option || !list) return code;
  const details = completionDetails(env, PROGRAM_PATH, code.length, option);
  return apply(code, [...(details?.changes ?? []), { from: list.from, to: code.length, insert: label }]);
}

describe('completion', () => {
  it('offers a Kinema export that is not imported, from @kinema/core, with its type', () => {
    const code = 'const x = line';
    setProgram(code);
    const list = completions(env, PROGRAM_PATH, code.length, false);
    const linear = list?.options.find((o) => o.label === 'linear');
    expect(linear?.module).toBe('@kinema/core');
    expect(linear?.detail).toMatch(/^<A>\(.*\): Stream<A>/);
    expect(list?.from).toBe(code.length - 'line'.length);
    // three.js names are reached through the namespace, not auto-imported.
    expect(list?.options.every((o) => o.module === undefined || o.module.startsWith('@kinema/'))).toBe(true);
  });

  it('adds the import when the program has none', () => {
    expect(complete('const x = line', 'linear')).toBe("import { linear } from '@kinema/core';\n\nconst x = linear");
  });

  it('merges into an existing import of the same module', () => {
    const code = "import { baseWith } from '@kinema/core';\n\nconst s = line";
    expect(complete(code, 'linear')).toBe("import { baseWith, linear } from '@kinema/core';\n\nconst s = linear");
  });

  it('imports from @kinema/webgl for its exports', () => {
    const out = complete("import { linear } from '@kinema/core';\nconst c = createSta", 'createStage');
    expect(out).toContain("import { createStage } from '@kinema/webgl';");
  });

  it('property: every auto-import option of a prefix names a Kinema package and adds an import of it', () => {
    const names = ['linear', 'baseWith', 'seq', 'repeat', 'numberInterp', 'createStage', 'bindPosition', 'spring', 'keyframes'];
    fc.assert(
      fc.property(fc.constantFrom(...names), fc.integer({ min: 2, max: 4 }), (name, k) => {
        const code = `const v = ${name.slice(0, k)}`;
        setProgram(code);
        const list = completions(env, PROGRAM_PATH, code.length, false);
        const option = list?.options.find((o) => o.label === name);
        if (!option?.module) return false;
        const details = completionDetails(env, PROGRAM_PATH, code.length, option);
        return (details?.changes ?? []).some((c) => c.insert.includes(`from '${option.module}'`) && c.insert.includes(name));
      }),
      { numRuns: 20 },
    );
  });

  it('gives documentation in the details', () => {
    const code = "import { linear } from '@kinema/core';\nlinear";
    setProgram(code);
    const d = completionDetails(env, PROGRAM_PATH, code.length, { label: 'linear' });
    expect(d?.signature).toContain('function linear');
    expect(d?.documentation.length).toBeGreaterThan(20);
  });
});

describe('signature help', () => {
  it('marks the argument after a comma', () => {
    const code = "import { linear, numberInterp } from '@kinema/core';\nlinear(numberInterp, ";
    setProgram(code);
    const help = signatureHelp(env, PROGRAM_PATH, code.length, ',');
    expect(help?.argument).toBe(1);
    const sig = help?.signatures[help.active];
    expect(sig?.prefix).toMatch(/^linear/);
    expect(sig?.parameters.length).toBeGreaterThanOrEqual(3);
  });
});

describe('quick fixes', () => {
  it('adds an import when there is none', () => {
    const code = 'const s = createStage;\n';
    setProgram(code);
    const d = diagnostics(env, PROGRAM_PATH).find((x) => code.slice(x.from, x.to) === 'createStage');
    expect(d?.fixes.map((f) => f.description)).toContain('Add import from "@kinema/webgl"');
    const fix = quickFixes(env, PROGRAM_PATH, d?.from ?? 0, d?.to ?? 0, d?.code ?? 0).find((f) => f.fixName === 'import');
    expect(apply(code, fix?.changes ?? [])).toBe("import { createStage } from '@kinema/webgl';\n\nconst s = createStage;\n");
  });

  it('adds a missing import of a Kinema export to an existing import', () => {
    const code = "import { baseWith } from '@kinema/core';\nconst s = linear(numberInterp, 0, 1);\n";
    setProgram(code);
    const d = diagnostics(env, PROGRAM_PATH).find((x) => code.slice(x.from, x.to) === 'linear');
    // TypeScript says "Update import" when it merges into an existing import, "Add import" otherwise.
    expect(d?.fixes.map((f) => f.description)).toContain('Update import from "@kinema/core"');
    const fix = quickFixes(env, PROGRAM_PATH, d?.from ?? 0, d?.to ?? 0, d?.code ?? 0).find((f) => f.fixName === 'import');
    const fixed = apply(code, fix?.changes ?? []);
    expect(fixed).toContain("import { baseWith, linear } from '@kinema/core';");
    setProgram(fixed);
    expect(diagnostics(env, PROGRAM_PATH).some((x) => fixed.slice(x.from, x.to) === 'linear')).toBe(false);
  });
});

describe('go to definition', () => {
  it('opens the library source at the definition', () => {
    const code = "import { linear } from '@kinema/core';\nlinear;\n";
    setProgram(code);
    const def = definition(env, PROGRAM_PATH, code.lastIndexOf('linear') + 2);
    expect(def?.file).toMatch(/^\/node_modules\/@kinema\/core\/src\/.+\.ts$/);
    expect(def?.text?.slice(def.from, def.to)).toBe('linear');
  });
  it('stays in the program for a local name', () => {
    const code = 'const local = 1;\nlocal;\n';
    setProgram(code);
    const def = definition(env, PROGRAM_PATH, code.lastIndexOf('local'));
    expect(def).toMatchObject({ file: PROGRAM_PATH, from: code.indexOf('local'), to: code.indexOf('local') + 5 });
    expect(def?.text).toBeUndefined();
  });
});

describe('reference keys', () => {
  it('names the package, and the owner of a member', () => {
    const code = "import { createTimeline, linear } from '@kinema/core';\nimport type { Player } from '@kinema/webgl';\nconst tl = createTimeline();\ntl.add;\nlinear;\ndeclare const p: Player;\np.seek;\nconst local = 1;\nlocal;\n";
    setProgram(code);
    const at = (word: string, from = 0) => code.indexOf(word, from) + 1;
    expect(referenceAt(env, PROGRAM_PATH, at('add'))).toBe('@kinema/core:Timeline.add');
    expect(referenceAt(env, PROGRAM_PATH, at('linear;'))).toBe('@kinema/core:linear');
    expect(referenceAt(env, PROGRAM_PATH, at('createTimeline()'))).toBe('@kinema/core:createTimeline');
    expect(referenceAt(env, PROGRAM_PATH, at('seek'))).toBe('@kinema/webgl:Player.seek');
    expect(referenceAt(env, PROGRAM_PATH, at('local;'))).toBeNull();
  });

  it('completion items carry it: members, auto-imports, and their details', () => {
    const code = "import { createTimeline } from '@kinema/core';\nconst tl = createTimeline();\ntl.se";
    setProgram(code);
    const list = completions(env, PROGRAM_PATH, code.length, false);
    expect(list?.options.find((o) => o.label === 'seek')?.reference).toBe('@kinema/core:Timeline.seek');
    expect(completionDetails(env, PROGRAM_PATH, code.length, { label: 'seek' })?.reference).toBe('@kinema/core:Timeline.seek');
    const code2 = 'const c = createSta';
    setProgram(code2);
    const option = completions(env, PROGRAM_PATH, code2.length, false)?.options.find((o) => o.label === 'createStage');
    expect(option?.reference).toBe('@kinema/webgl:createStage');
    expect(option && completionDetails(env, PROGRAM_PATH, code2.length, option)?.reference).toBe('@kinema/webgl:createStage');
  });

  it('property: every auto-import option of a prefix links to its own module and name', () => {
    fc.assert(
      fc.property(fc.constantFrom('lin', 'bas', 'seq', 'spr', 'key', 'creat', 'bind'), (prefix) => {
        const code = `const v = ${prefix}`;
        setProgram(code);
        const options = completions(env, PROGRAM_PATH, code.length, false)?.options ?? [];
        return options.filter((o) => o.module !== undefined && o.detail !== undefined).every((o) => o.reference === `${o.module}:${o.label}`);
      }),
      { numRuns: 7 },
    );
  });
});
