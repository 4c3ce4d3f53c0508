/**
 * Which reference entry a hover or a completion item links to (`doc-links.ts`), on TypeScript's
 * quick-info shapes and program texts.
 */
import { describe, expect, test } from 'vitest';
import type { Completion } from '@codemirror/autocomplete';
import fc from 'fast-check';
import { completionKey, hoverReference, kinemaImports, packageOfFile, quickInfoName, resolveReference, type ApiIndex } from './doc-links.js';

const index: ApiIndex = {
  '@kinema/core:linear': 'functions/_kinema_core.linear.html#linear',
  '@kinema/core:numberInterp': 'variables/_kinema_core.numberInterp.html',
  '@kinema/core:Stream': 'interfaces/_kinema_core.Stream.html',
  '@kinema/webgl:Stage': 'interfaces/_kinema_webgl.Stage.html',
  '@kinema/webgl:Stage.show': 'interfaces/_kinema_webgl.Stage.html#show',
  '@kinema/webgl:createStage': 'functions/_kinema_webgl.createStage.html#createstage',
};

const parts = (...p: [string, string][]) => p.map(([text, kind]) => ({ text, kind }));
const def = (fileName: string, name: string, containerName = '') => ({ fileName, name, containerName, kind: 'function', textSpan: { start: 0, length: 1 }, containerKind: '' }) as never;

describe('hover', () => {
  test('the package comes from the definition file', () => {
    expect(packageOfFile('/node_modules/@kinema/core/src/stream/generators.ts')).toBe('@kinema/core');
    expect(packageOfFile('/node_modules/@kinema/webgl/src/stage.ts')).toBe('@kinema/webgl');
    expect(packageOfFile('/node_modules/@types/three/src/Three.d.ts')).toBeNull();
  });

  test('the quick info name: exports, members, aliases', () => {
    expect(quickInfoName(parts(['(', 'punctuation'], ['alias', 'text'], [')', 'punctuation'], [' ', 'space'], ['function', 'keyword'], [' ', 'space'], ['linear', 'aliasName'], ['<', 'punctuation'], ['A', 'typeParameterName']))).toBe('linear');
    expect(quickInfoName(parts(['(', 'punctuation'], ['method', 'text'], [')', 'punctuation'], [' ', 'space'], ['Stage', 'interfaceName'], ['.', 'punctuation'], ['show', 'methodName'], ['(', 'punctuation'], ['scene', 'parameterName']))).toBe('Stage.show');
    expect(quickInfoName(parts(['const', 'keyword'], [' ', 'space'], ['s', 'localName'], [':', 'punctuation'], [' ', 'space'], ['Stream', 'interfaceName']))).toBe('s');
  });

  test('links an export, a member, and a local by its type; nothing outside @kinema', () => {
    const linear = { quickInfo: { displayParts: parts(['function', 'keyword'], [' ', 'space'], ['linear', 'aliasName'], ['(', 'punctuation']) }, typeDef: [def('/node_modules/@kinema/core/src/stream/generators.ts', 'linear')] };
    expect(hoverReference(linear as never, index)).toEqual({ key: '@kinema/core:linear', url: 'functions/_kinema_core.linear.html#linear' });
    const show = { quickInfo: { displayParts: parts(['Stage', 'interfaceName'], ['.', 'punctuation'], ['show', 'methodName'], ['(', 'punctuation']) }, typeDef: [def('/node_modules/@kinema/webgl/src/types.ts', 'show', 'Stage')] };
    expect(hoverReference(show as never, index)?.key).toBe('@kinema/webgl:Stage.show');
    const local = { quickInfo: { displayParts: parts(['const', 'keyword'], [' ', 'space'], ['s', 'localName'], [':', 'punctuation']) }, typeDef: [def('/node_modules/@kinema/core/src/stream/types.ts', 'Stream')] };
    expect(hoverReference(local as never, index)?.key).toBe('@kinema/core:Stream');
    const three = { quickInfo: { displayParts: parts(['class', 'keyword'], [' ', 'space'], ['Scene', 'className']) }, typeDef: [def('/node_modules/@types/three/src/scenes/Scene.d.ts', 'Scene')] };
    expect(hoverReference(three as never, index)).toBeNull();
    expect(hoverReference({ quickInfo: undefined, typeDef: undefined }, index)).toBeNull();
  });
});

describe('completion', () => {
  const program = "import { linear, numberInterp as N, type Stream } from '@kinema/core';\nimport * as W from '@kinema/webgl';\nimport * as THREE from 'three';\n";
  const option = (label: string, detail?: string): Completion => (detail === undefined ? { label } : { label, detail });

  test('reads named, renamed, type and namespace imports', () => {
    const { names, namespaces } = kinemaImports(program);
    expect([...names]).toEqual([
      ['linear', { pkg: '@kinema/core', name: 'linear' }],
      ['N', { pkg: '@kinema/core', name: 'numberInterp' }],
      ['Stream', { pkg: '@kinema/core', name: 'Stream' }],
    ]);
    expect([...namespaces]).toEqual([['W', '@kinema/webgl']]);
  });

  test('links imported names, namespace members and items from a @kinema package; not others', () => {
    expect(completionKey(option('linear'), program, 'const x = lin')).toBe('@kinema/core:linear');
    expect(completionKey(option('N'), program, 'N')).toBe('@kinema/core:numberInterp');
    expect(completionKey(option('createStage'), program, 'W.cre')).toBe('@kinema/webgl:createStage');
    expect(completionKey(option('Scene'), program, 'THREE.Sc')).toBeNull();
    expect(completionKey(option('linear'), program, 'THREE.')).toBeNull();
    expect(completionKey(option('sample', 'auto-import from @kinema/core'), program, 'sam')).toBe('@kinema/core:sample');
    expect(completionKey(option('console'), program, 'cons')).toBeNull();
  });
});

describe('reference keys from the worker', () => {
  test("a key the index has is its entry; a member it lacks falls back to its owner's page; else nothing", () => {
    expect(resolveReference('@kinema/webgl:Stage.show', index)).toEqual({ key: '@kinema/webgl:Stage.show', url: 'interfaces/_kinema_webgl.Stage.html#show' });
    expect(resolveReference('@kinema/webgl:Stage.dispose', index)).toEqual({ key: '@kinema/webgl:Stage', url: 'interfaces/_kinema_webgl.Stage.html' });
    expect(resolveReference('@kinema/core:nothing', index)).toBeNull();
    expect(resolveReference('@kinema/core:Nothing.at', index)).toBeNull();
  });

  test('property: a resolved key is the key itself or its owner, and its URL is the index entry', () => {
    const keys = Object.keys(index);
    fc.assert(
      fc.property(fc.constantFrom(...keys), fc.option(fc.stringMatching(/^[a-z][A-Za-z]{0,8}$/), { nil: undefined }), (key, member) => {
        const asked = member === undefined ? key : `${key}.${member}`;
        const r = resolveReference(asked, index);
        if (r === null) return asked.split('.').length > 1 && index[asked.slice(0, asked.lastIndexOf('.'))] === undefined;
        return (r.key === asked || asked.startsWith(`${r.key}.`)) && index[r.key] === r.url;
      }),
    );
  });
});
