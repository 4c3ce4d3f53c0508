import fc from 'fast-check';
import LZString from 'lz-string';
import { describe, expect, it } from 'vitest';
import { MAX_SHARED_CODE, decodeSharedProgram } from './share-code.js';

/** What lz-string's own decoder makes of `code`, in the shape of {@link decodeSharedProgram}. */
function reference(code: string): string | null {
  let s: string | null;
  try {
    s = LZString.decompressFromEncodedURIComponent(code);
  } catch {
    return null; // lz-string itself throws on some corrupt text
  }
  return s === null || s === '' ? null : s;
}

describe('decodeSharedProgram', () => {
  it('decodes what lz-string encodes, for any text', () => {
    fc.assert(
      fc.property(fc.string({ unit: 'binary', maxLength: 400 }), (text) => {
        fc.pre(text.length > 0);
        const r = decodeSharedProgram(LZString.compressToEncodedURIComponent(text));
        expect(r).toEqual({ ok: true, source: text });
      }),
      { numRuns: 300 },
    );
  });

  it('decodes repetitive programs (long dictionary entries)', () => {
    const text = 'linear(numberInterp, 0, 1);\n'.repeat(2000) + 'é∞🙂';
    expect(decodeSharedProgram(LZString.compressToEncodedURIComponent(text))).toEqual({ ok: true, source: text });
  });

  it('agrees with lz-string on arbitrary (corrupt) link text', () => {
    fc.assert(
      fc.property(fc.string({ unit: fc.constantFrom(...'ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+-$ '), maxLength: 60 }), (code) => {
        const r = decodeSharedProgram(code);
        const want = reference(code);
        // lz-string reads some corrupt headers as garbage text; this decoder refuses them instead.
        if (want === null) expect(r.ok).toBe(false);
        if (r.ok) expect(r.source).toBe(want);
      }),
      { numRuns: 3000 },
    );
  });

  it('stops a decompression bomb at the limit instead of expanding it', { timeout: 120_000 }, () => {
    // 3 M characters of one letter compress to 3 kB of link text (ratio 1000:1).
    const bomb = LZString.compressToEncodedURIComponent('a'.repeat(3_000_000));
    expect(bomb.length).toBeLessThan(5_000);
    const r = decodeSharedProgram(bomb);
    expect(r.ok).toBe(false);
    expect(r.ok ? '' : r.reason).toMatch(/expands to more than 262144 characters/);
    expect(decodeSharedProgram(bomb, 3_000_000)).toEqual({ ok: true, source: 'a'.repeat(3_000_000) });
  });

  it('refuses over-long link text before decoding it', () => {
    const r = decodeSharedProgram('A'.repeat(MAX_SHARED_CODE + 1));
    expect(r).toEqual({ ok: false, reason: expect.stringMatching(/at most 524288/) as unknown as string });
  });

  it('says an empty or unreadable link holds no program', () => {
    expect(decodeSharedProgram('')).toEqual({ ok: false, reason: 'The link does not contain a readable program.' });
    expect(decodeSharedProgram('%%%')).toEqual({ ok: false, reason: 'The link does not contain a readable program.' });
  });
});
