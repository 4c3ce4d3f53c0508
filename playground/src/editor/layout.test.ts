import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { readFullTimeline, readSizes } from './layout.js';

describe('readSizes (kinema:layout)', () => {
  it('reads version 1 and falls back to the defaults for anything else', () => {
    expect(readSizes(null)).toEqual({ gallery: 200, side: 664, canvas: 400 });
    expect(readSizes('{"version":1,"gallery":150,"side":500,"canvas":300}')).toEqual({ gallery: 150, side: 500, canvas: 300 });
    expect(readSizes('{"version":2,"gallery":150}')).toEqual({ gallery: 200, side: 664, canvas: 400 });
    expect(readSizes('not json')).toEqual({ gallery: 200, side: 664, canvas: 400 });
    expect(readSizes('null')).toEqual({ gallery: 200, side: 664, canvas: 400 });
    expect(readSizes('{"version":1,"gallery":"wide","side":1e9,"canvas":-5}')).toEqual({ gallery: 200, side: 2400, canvas: 120 });
  });

  it('law: any stored text gives whole sizes within the limits', () => {
    fc.assert(
      fc.property(fc.oneof(fc.string(), fc.json(), fc.record({ version: fc.constant(1), gallery: fc.double(), side: fc.double(), canvas: fc.double() }).map((v) => JSON.stringify(v))), (text) => {
        const s = readSizes(text);
        for (const [v, lo, hi] of [
          [s.gallery, 120, 480],
          [s.side, 280, 2400],
          [s.canvas, 120, 1600],
        ] as const) {
          expect(Number.isInteger(v)).toBe(true);
          expect(v).toBeGreaterThanOrEqual(lo);
          expect(v).toBeLessThanOrEqual(hi);
        }
      }),
    );
  });

  it('reads the full-size view\'s timeline strip choice: shown unless stored as false', () => {
    expect(readFullTimeline(null)).toBe(true);
    expect(readFullTimeline('{"version":1,"fullTimeline":false}')).toBe(false);
    expect(readFullTimeline('{"version":1,"fullTimeline":true}')).toBe(true);
    expect(readFullTimeline('not json')).toBe(true);
    fc.assert(fc.property(fc.oneof(fc.string(), fc.json()), (text) => {
      expect(typeof readFullTimeline(text)).toBe('boolean');
    }));
  });
});
