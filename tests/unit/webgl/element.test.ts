/**
 * `@kinema/webgl/element` in Node: importing it defines nothing and throws nothing (there is no
 * `customElements`), its calls fail with clear errors, and no webgl source imports three.js other
 * than as `three` (a `three/src/…` or `three/webgpu` import would bundle a second copy next to the
 * page's; tests/e2e/element.test.ts counts the copies in a real Vite build).
 */
import { readFileSync, readdirSync } from 'node:fs';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { describe, expect, it } from 'vitest';
import * as element from '@kinema/webgl/element';
import * as webgl from '@kinema/webgl';

const src = fileURLToPath(new URL('../../../packages/webgl/src/', import.meta.url));

describe('@kinema/webgl/element in Node', () => {
  it('imports without defining anything; the main entry does not carry the element', () => {
    expect(typeof (globalThis as { customElements?: unknown }).customElements).toBe('undefined');
    expect(Object.keys(element).sort()).toEqual(['defineKinemaPlayer', 'mountPlayer']);
    expect('mountPlayer' in webgl || 'defineKinemaPlayer' in webgl).toBe(false);
  });

  it('defineKinemaPlayer and mountPlayer fail with their name and the value', () => {
    expect(() => element.defineKinemaPlayer()).toThrow(new TypeError('defineKinemaPlayer: custom elements need a browser (there is no customElements here)'));
    expect(() => element.mountPlayer(null as unknown as Element)).toThrow(new TypeError('mountPlayer: container must be a DOM element, got null'));
  });
});

describe('three.js is imported one way only', () => {
  const files = readdirSync(src).filter((f) => f.endsWith('.ts'));
  it.each(files)('%s imports three only as "three"', (file) => {
    // Code only: TSDoc examples may show a user's imports.
    const text = readFileSync(join(src, file), 'utf8').replace(/\/\*[\s\S]*?\*\//g, '');
    const specifiers = [...text.matchAll(/(?:from|import)\s*\(?\s*['"]([^'"]+)['"]/g)].map((m) => m[1] as string);
    const external = specifiers.filter((s) => !s.startsWith('.'));
    for (const s of external) expect(['three', '@kinema/core']).toContain(s);
  });
  it('scans every source file', () => {
    expect(files).toEqual(expect.arrayContaining(['element.ts', 'player-element.ts', 'stage.ts', 'index.ts']));
  });
});
