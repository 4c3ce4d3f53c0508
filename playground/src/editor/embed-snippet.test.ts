import fc from 'fast-check';
import LZString from 'lz-string';
import { describe, expect, it } from 'vitest';
import { decodeSharedProgram } from '../shared/share-code.js';
import { embedSnippet, embedUrl } from './embed-snippet.js';

/** The src attribute of a snippet, un-escaped. */
function srcOf(snippet: string): string {
  const m = /<iframe src="([^"]*)"/.exec(snippet);
  if (!m?.[1]) throw new Error(`no src in ${snippet}`);
  return m[1].replace(/&quot;/g, '"').replace(/&lt;/g, '<').replace(/&gt;/g, '>').replace(/&amp;/g, '&');
}

describe('embedSnippet', () => {
  it('is a sandboxed iframe of runner.html next to the editor, with the share code in its hash', () => {
    const code = LZString.compressToEncodedURIComponent('export default function () {}');
    expect(embedSnippet('https://example.org/kinema/index.html?example=scene#code=x', code, { width: 480, height: 300, title: 'A "cube"' })).toBe(
      `<iframe src="https://example.org/kinema/runner.html#code=${code}" width="480" height="300" sandbox="allow-scripts" style="border: 0" title="A &quot;cube&quot;"></iframe>`,
    );
    expect(embedUrl('http://127.0.0.1:5173/', 'abc')).toBe('http://127.0.0.1:5173/runner.html#code=abc');
  });

  it('law: the snippet\'s src decodes back to the program (any program text)', () => {
    fc.assert(
      fc.property(fc.string({ unit: 'binary', minLength: 1, maxLength: 400 }), (source) => {
        const code = LZString.compressToEncodedURIComponent(source);
        const src = new URL(srcOf(embedSnippet('https://example.org/a/index.html', code)));
        expect(src.pathname).toBe('/a/runner.html');
        const hash = new URLSearchParams(src.hash.slice(1)).get('code') ?? '';
        const decoded = decodeSharedProgram(hash);
        expect(decoded).toEqual({ ok: true, source });
      }),
      { numRuns: 300 },
    );
  });
});
