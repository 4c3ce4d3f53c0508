/**
 * The executed documentation: every `@example` of the packages' TSDoc and every ```ts / ```js
 * block of the READMEs and guide pages runs, and every result it states (`expr; // value`,
 * `expr; // ≈ value`, rules in `snippets.ts`) must hold. A snippet that states nothing must still
 * run without throwing. Snippets that draw get the scene fixture (`fixture.ts`), never an
 * exemption. A failure names the snippet's `file:line` and what differed.
 */
import { fileURLToPath } from 'node:url';
import { describe, expect, test } from 'vitest';
import * as THREE from 'three';
import * as core from '@kinema/core';
import * as TeapotGeometry from 'three/addons/geometries/TeapotGeometry.js';
import { allSnippets, difference, needsBrowser, prepare, runSnippet, statedValue, type Snippet } from './snippets.js';
import { installPage, sceneFixture } from './fixture.js';

const root = fileURLToPath(new URL('../../../', import.meta.url));
const snippets = allSnippets(root);

/** Runs one snippet with the repo's modules, its package scope and a fresh scene fixture. */
async function execute(snippet: Snippet) {
  const fx = sceneFixture();
  const modules = { '@kinema/core': core, '@kinema/webgl': fx.webglModule, three: THREE, 'three/addons/geometries/TeapotGeometry.js': TeapotGeometry };
  const packageScope = snippet.kind === 'tsdoc' ? (snippet.pkg === '@kinema/webgl' ? { ...THREE, THREE, ...core, ...fx.webglModule } : { ...core }) : {};
  const callDefault = async (program: unknown) => {
    if (typeof program !== 'function') throw new TypeError(`the default export is not a function: ${String(program)}`);
    await (program as (stage: unknown) => unknown)(fx.stage);
    fx.loop.tick(1000 / 30); // one display frame: the program's first frame runs and renders
  };
  const siblings = snippets.filter((s) => s.file === snippet.file);
  const restore = installPage();
  try {
    return await runSnippet(snippet, modules, { ...packageScope, ...fx.scope }, callDefault, siblings);
  } finally {
    fx.stage.dispose();
    restore();
  }
}

describe('executed documentation', () => {
  test('finds the TSDoc examples and the Markdown snippets', () => {
    const tsdoc = snippets.filter((s) => s.kind === 'tsdoc');
    const md = snippets.filter((s) => s.kind === 'markdown');
    expect(tsdoc.length).toBeGreaterThan(100);
    expect(md.length).toBeGreaterThan(5);
    expect(new Set(md.map((s) => s.file))).toContain('README.md');
  });

  for (const snippet of snippets) {
    if (needsBrowser(snippet, snippets)) {
      // A page's snippet (document, customElements, <kinema-player>) runs in Chromium, in
      // tests/e2e/docs.test.ts, with the same extraction and checks. Here: it must parse.
      test(`${snippet.file}:${snippet.line} (runs in the browser test)`, () => {
        expect(() => prepare(snippet)).not.toThrow();
      });
      continue;
    }
    test(`${snippet.file}:${snippet.line}`, async () => {
      const { failures } = await execute(snippet);
      if (failures.length > 0) throw new Error(`${failures.length} failure(s) in the snippet at ${snippet.file}:${snippet.line}:\n${failures.join('\n')}\n--- snippet ---\n${snippet.code}`);
    });
  }
});

describe('the checker itself', () => {
  const fake = (code: string, kind: Snippet['kind'] = 'markdown'): Snippet => ({ file: 'fake.md', line: 10, code, kind });

  test('reads stated values: exact, approximate, with prose after a colon, and prose alone', () => {
    expect(statedValue('// [0, 5, 10]')).toEqual({ value: [0, 5, 10], text: '[0, 5, 10]', approx: false });
    expect(statedValue('// ≈ 0.7071')).toEqual({ value: 0.7071, text: '0.7071', approx: true });
    expect(statedValue('// 7: random access')).toEqual({ value: 7, text: '7', approx: false });
    expect(statedValue('// { a: -1, b: "x" }')).toEqual({ value: { a: -1, b: 'x' }, text: '{ a: -1, b: "x" }', approx: false });
    expect(statedValue('// validated once')).toBeNull();
    expect(statedValue('// ≈ about half')).toEqual({ error: '"≈ about half" is not a literal value' });
  });

  test('compares exactly, or to 1e-4', () => {
    expect(difference([1, 2], [1, 2], false)).toBeNull();
    expect(difference(new Float32Array([1, 2]), [1, 2], false)).toBeNull();
    expect(difference(-0, 0, false)).toBeNull();
    expect(difference(0.70710678, 0.7071, true)).toBeNull();
    expect(difference(0.70710678, 0.7071, false)).toBe('expected 0.7071, got 0.70710678');
    expect(difference({ a: [1, 2.00001] }, { a: [1, 2] }, true)).toBeNull();
    expect(difference({ a: [1, 2.001] }, { a: [1, 2] }, true)).toBe('expected ≈ 2 at .a[1], got 2.001');
    expect(difference({ a: 1, b: 2 }, { a: 1 }, false)).toBe('expected keys {a}, got {a, b}');
  });

  test('a wrong stated value fails with its file:line, a right one passes', async () => {
    const code = "import { baseWith, linear, numberInterp, sample } from '@kinema/core';\nsample(linear(numberInterp, 0, 10), baseWith(2)); // [0, 5, 10]\nconst x = 1 + 1; // 3";
    const { failures, checked } = await execute(fake(code));
    expect(checked).toBe(2);
    expect(failures).toEqual(['fake.md:12: `x` states 3: expected 3, got 2']);
  });

  test('a snippet that throws fails, and so does an import from outside the repo', async () => {
    expect((await execute(fake('null.x;'))).failures[0]).toMatch(/^fake\.md:10: the snippet threw TypeError/);
    expect((await execute(fake("import { x } from 'lodash';\nx;"))).failures[0]).toMatch(/^fake\.md:10: the snippet threw Error: import of "lodash"/);
  });

  test('TSDoc snippets see their package; Markdown snippets only what they import', async () => {
    expect((await execute({ ...fake('numberInterp.interp(0.5, 0, 2); // 1', 'tsdoc'), pkg: '@kinema/core' })).failures).toEqual([]);
    expect((await execute(fake('numberInterp.interp(0.5, 0, 2); // 1'))).failures[0]).toMatch(/numberInterp is not defined/);
  });

  test('multi-file examples: a relative import runs the named sibling block and reads its exports', async () => {
    const spin: Snippet = { file: 'multi.md', line: 3, code: 'export const fps = 24;\nexport default function (stage) { return stage.width; }', kind: 'markdown', name: 'app/spin.js' };
    const main: Snippet = { file: 'multi.md', line: 9, code: "import spin, { fps } from './spin.js';\nfps; // 24\nspin({ width: 5 }); // 5", kind: 'markdown', name: 'app/main.js' };
    const fx = sceneFixture();
    const outcome = await runSnippet(main, {}, fx.scope, undefined, [spin, main]);
    expect(outcome).toEqual({ failures: [], checked: 2 });
    const lost: Snippet = { ...main, code: "import x from './missing.js';\nx;" };
    expect((await runSnippet(lost, {}, {}, undefined, [spin, lost])).failures[0]).toMatch(/no block of multi\.md is that file/);
  });

  test('page snippets go to the browser test: page globals, the custom element, or a sibling that needs them', () => {
    const md = (code: string, name?: string): Snippet => ({ file: 'p.md', line: 1, code, kind: 'markdown', ...(name ? { name } : {}) });
    expect(needsBrowser(md("document.querySelector('canvas');"), [])).toBe(true);
    expect(needsBrowser(md("import '@kinema/webgl/element';"), [])).toBe(true);
    expect(needsBrowser(md('const o = { document: 1 }; o.document;'), [])).toBe(false);
    expect(needsBrowser(md("import { linear } from '@kinema/core';\nlinear;"), [])).toBe(false);
    const dom = md('export const c = document.body;', 'a.js');
    const user = md("import { c } from './a.js';\nc;", 'b.js');
    expect(needsBrowser(user, [dom, user])).toBe(true);
  });

  test('a stated value of a promise is what it resolves to', async () => {
    const outcome = await execute(fake('Promise.resolve(3); // 3\nPromise.resolve(4); // 5'));
    expect(outcome.failures).toEqual(['fake.md:11: `Promise.resolve(4)` states 5: expected 5, got 4']);
  });

  test('a program (a default-exported function) runs on the fixture stage and draws', async () => {
    const program = [
      "import { baseWith, linear, map, numberInterp, run, withTime } from '@kinema/core';",
      "import type { Stage } from '@kinema/webgl';",
      'export default function (stage: Stage) {',
      '  return run(withTime(map(linear(numberInterp, 0, 1), (v) => () => { throw new Error(`frame ${v}`); }), stage.time), baseWith(2));',
      '}',
    ].join('\n');
    expect((await execute(fake(program))).failures[0]).toMatch(/frame 0/);
    expect(prepare(fake(program)).hasDefault).toBe(true);
  });
});
