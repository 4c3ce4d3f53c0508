import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { LIMITS, TAG } from './protocol.js';
import { parseRunnerMessage, whyInvalid } from './validate.js';

const state = { frame: 3, length: 30, fps: 30, time: 0.1, playing: true, speed: 1, repeat: true, hasPlayer: true };
const plot = { name: 'x', length: 3, index: [0, 1, 2], series: [{ label: 'value', values: [0, 0.5, 1] }], sameBase: true, note: null };
const error = { message: 'boom', phase: 'build', line: 3, column: 1 };

/** One valid message of every type. */
const valid: Record<string, unknown>[] = [
  { kinema: TAG, type: 'hello' },
  { kinema: TAG, type: 'heartbeat' },
  { kinema: TAG, type: 'ack', seq: 4, ms: 1.5 },
  { kinema: TAG, type: 'progress', id: 1, step: 'compile' },
  { kinema: TAG, type: 'state', state },
  { kinema: TAG, type: 'state', state: { ...state, length: Infinity } },
  { kinema: TAG, type: 'loaded', id: 1, ok: true },
  { kinema: TAG, type: 'loaded', id: 1, ok: false, error, output: ['a', 'b'] },
  { kinema: TAG, type: 'error', error: { ...error, line: null, column: null } },
  { kinema: TAG, type: 'print', lines: ['hello'], reset: false },
  { kinema: TAG, type: 'plots', plots: [plot, { ...plot, note: 'infinite', length: 600 }] },
  { kinema: TAG, type: 'drawn', id: 2, frame: 0 },
  { kinema: TAG, type: 'export', seq: 9, width: 2, height: 1, pixels: new ArrayBuffer(8) },
  { kinema: TAG, type: 'export-frame', seq: 10, frame: 7, width: 3, height: 2, pixels: new ArrayBuffer(24) },
  { kinema: TAG, type: 'probe', localStorage: 'blocked: SecurityError' },
];

describe('parseRunnerMessage', () => {
  it('accepts every message of the protocol and returns an equal, fresh object', () => {
    for (const m of valid) {
      const parsed = parseRunnerMessage(m);
      expect(parsed, JSON.stringify(m)).toEqual(m);
      expect(parsed).not.toBe(m);
    }
  });

  /** Forged messages a hostile program could send: each must be dropped. */
  const forged: [string, unknown][] = [
    ['the old export with a javascript: URL', { kinema: TAG, type: 'export', seq: 1, dataUrl: 'javascript:alert(document.cookie)', width: 640, height: 400 }],
    ['an export with a data:text/html string for pixels', { kinema: TAG, type: 'export', seq: 1, width: 1, height: 1, pixels: 'data:text/html,<script>alert(1)</script>' }],
    ['an export whose pixels do not fit its size', { kinema: TAG, type: 'export', seq: 1, width: 640, height: 400, pixels: new ArrayBuffer(16) }],
    ['an oversized export', { kinema: TAG, type: 'export', seq: 1, width: 100_000, height: 100_000, pixels: new ArrayBuffer(4) }],
    ['an export frame whose pixels do not fit its size', { kinema: TAG, type: 'export-frame', seq: 1, frame: 0, width: 3, height: 2, pixels: new ArrayBuffer(20) }],
    ['an export frame without its frame', { kinema: TAG, type: 'export-frame', seq: 1, width: 1, height: 1, pixels: new ArrayBuffer(4) }],
    ['an export frame with a fractional frame', { kinema: TAG, type: 'export-frame', seq: 1, frame: 1.5, width: 1, height: 1, pixels: new ArrayBuffer(4) }],
    ['an export frame with pixels as a typed array', { kinema: TAG, type: 'export-frame', seq: 1, frame: 0, width: 1, height: 1, pixels: new Uint8Array(4) }],
    ['an oversized export frame', { kinema: TAG, type: 'export-frame', seq: 1, frame: 0, width: LIMITS.exportSide + 1, height: 1, pixels: new ArrayBuffer((LIMITS.exportSide + 1) * 4) }],
    ['drawn with a string id', { kinema: TAG, type: 'drawn', id: '1', frame: 0 }],
    ['drawn with a negative frame', { kinema: TAG, type: 'drawn', id: 1, frame: -1 }],
    ['loaded without ok', { kinema: TAG, type: 'loaded', id: 1 }],
    ['loaded with an unknown phase', { kinema: TAG, type: 'loaded', id: 1, ok: false, error: { ...error, phase: '<img onerror>' }, output: [] }],
    ['loaded with a non-string output line', { kinema: TAG, type: 'loaded', id: 1, ok: false, error, output: [{ toString: 1 }] }],
    ['state with NaN frame', { kinema: TAG, type: 'state', state: { ...state, frame: NaN } }],
    ['state with a string playing', { kinema: TAG, type: 'state', state: { ...state, playing: 'yes' } }],
    ['state missing a field', { kinema: TAG, type: 'state', state: { frame: 1 } }],
    ['state as an array', { kinema: TAG, type: 'state', state: [] }],
    ['print with huge arrays', { kinema: TAG, type: 'print', lines: new Array<string>(LIMITS.printLines + 1).fill('x'), reset: false }],
    ['print with a huge line', { kinema: TAG, type: 'print', lines: ['x'.repeat(LIMITS.line + 1)], reset: false }],
    ['print with a non-string line', { kinema: TAG, type: 'print', lines: [42], reset: false }],
    ['plots with too many series', { kinema: TAG, type: 'plots', plots: [{ ...plot, series: new Array(LIMITS.series + 1).fill(plot.series[0]) }] }],
    ['plots with huge values', { kinema: TAG, type: 'plots', plots: [{ ...plot, index: new Array<number>(LIMITS.samples + 1).fill(0) }] }],
    ['plots with a string value', { kinema: TAG, type: 'plots', plots: [{ ...plot, series: [{ label: 'v', values: ['1'] }] }] }],
    ['an unknown type', { kinema: TAG, type: 'eval', code: 'alert(1)' }],
    ['a message without the tag', { type: 'hello' }],
    ['not an object', 'hello'],
    ['null', null],
    ['a progress with an unknown step', { kinema: TAG, type: 'progress', id: 1, step: 'anything' }],
  ];
  for (const [what, message] of forged) {
    it(`drops ${what}`, () => {
      expect(parseRunnerMessage(message)).toBeNull();
      expect(whyInvalid(message)).toEqual(expect.any(String));
    });
  }

  it('never carries prototype keys or extra fields further', () => {
    const hostile = JSON.parse(
      '{"kinema":1,"type":"state","__proto__":{"polluted":true},"constructor":{"prototype":{"polluted":true}},"state":{"__proto__":{"polluted":true},"frame":1,"length":2,"fps":30,"time":0,"playing":false,"speed":1,"repeat":true,"hasPlayer":true,"extra":"x"}}',
    ) as unknown;
    const parsed = parseRunnerMessage(hostile);
    expect(parsed).toEqual({ kinema: 1, type: 'state', state: { frame: 1, length: 2, fps: 30, time: 0, playing: false, speed: 1, repeat: true, hasPlayer: true } });
    expect(Object.getPrototypeOf(parsed)).toBe(Object.prototype);
    expect(Object.keys((parsed as { state: object }).state)).not.toContain('extra');
    expect(({} as { polluted?: boolean }).polluted).toBeUndefined();
  });

  it('does not take a field from the prototype chain', () => {
    const inherited = Object.create({ type: 'hello', kinema: TAG }) as object;
    expect(parseRunnerMessage(inherited)).toBeNull();
  });

  it('returns null or a valid message for any JSON-like value, never throws', () => {
    const types = ['hello', 'heartbeat', 'ack', 'progress', 'state', 'loaded', 'error', 'print', 'plots', 'drawn', 'export', 'export-frame', 'probe'];
    fc.assert(
      fc.property(fc.record({ kinema: fc.oneof(fc.constant(TAG), fc.anything()), type: fc.constantFrom(...types) }), fc.dictionary(fc.string(), fc.anything()), (head, rest) => {
        const m = { ...rest, ...head };
        const parsed = parseRunnerMessage(m);
        if (parsed !== null) expect(parseRunnerMessage(parsed)).toEqual(parsed);
      }),
      { numRuns: 3000 },
    );
  });
});
