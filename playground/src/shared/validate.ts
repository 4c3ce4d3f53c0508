/**
 * The editor's check of everything the runner sends. The runner runs programs from strangers
 * (share links), and a program can reach the runner's end of the channel, so each message is
 * untrusted: {@link parseRunnerMessage} accepts exactly the shapes of `protocol.ts` within
 * {@link LIMITS} and returns a fresh object built from the fields it knows (never the received
 * object, so no prototype key or extra field travels further), or `null`.
 * @module
 */
import { LIMITS, TAG, type ErrorPhase, type FromRunner, type LoadStep, type PlotData, type ProgramError, type SourceRange, type TimelineBlock, type TimelineData, type TransportState } from './protocol.js';

const PHASES: readonly ErrorPhase[] = ['syntax', 'module', 'build', 'first-frame', 'frame', 'loop', 'timeout'];
const STEPS: readonly LoadStep[] = ['transpile', 'module', 'stage', 'build', 'compile', 'first-frame'];

/** Thrown inside the parser; {@link parseRunnerMessage} turns it into `null`. */
class Invalid extends Error {}

function fail(why: string): never {
  throw new Invalid(why);
}

function record(v: unknown, what: string): Record<string, unknown> {
  if (typeof v !== 'object' || v === null || Array.isArray(v) || ArrayBuffer.isView(v) || v instanceof ArrayBuffer) fail(`${what}: not an object`);
  return v as Record<string, unknown>;
}

/** Reads an own data property (never an inherited one such as `__proto__` or `constructor`). */
function field(o: Record<string, unknown>, key: string): unknown {
  return Object.prototype.hasOwnProperty.call(o, key) ? o[key] : undefined;
}

function bool(v: unknown, what: string): boolean {
  if (typeof v !== 'boolean') fail(`${what}: not a boolean`);
  return v;
}

function str(v: unknown, max: number, what: string): string {
  if (typeof v !== 'string') fail(`${what}: not a string`);
  if (v.length > max) fail(`${what}: longer than ${max}`);
  return v;
}

function int(v: unknown, min: number, max: number, what: string): number {
  if (typeof v !== 'number' || !Number.isInteger(v) || v < min || v > max) fail(`${what}: not an integer in [${min}, ${max}]`);
  return v;
}

function num(v: unknown, what: string, { finite = true, min = -Infinity }: { finite?: boolean; min?: number } = {}): number {
  if (typeof v !== 'number' || Number.isNaN(v)) fail(`${what}: not a number`);
  if (finite && !Number.isFinite(v)) fail(`${what}: not finite`);
  if (v < min) fail(`${what}: below ${min}`);
  return v;
}

function nullable<T>(v: unknown, read: (v: unknown) => T): T | null {
  return v === null ? null : read(v);
}

function list<T>(v: unknown, max: number, what: string, read: (item: unknown, i: number) => T): T[] {
  if (!Array.isArray(v)) fail(`${what}: not an array`);
  if (v.length > max) fail(`${what}: more than ${max} items`);
  const out: T[] = new Array<T>(v.length);
  for (let i = 0; i < v.length; i++) out[i] = read(v[i], i);
  return out;
}

function numbers(v: unknown, max: number, what: string): number[] {
  if (!Array.isArray(v)) fail(`${what}: not an array`);
  if (v.length > max) fail(`${what}: more than ${max} items`);
  const out = new Array<number>(v.length);
  for (let i = 0; i < v.length; i++) {
    const x: unknown = v[i];
    if (typeof x !== 'number') fail(`${what}[${i}]: not a number`);
    out[i] = x;
  }
  return out;
}

function lines(v: unknown, what: string): string[] {
  return list(v, LIMITS.printLines, what, (l, i) => str(l, LIMITS.line, `${what}[${i}]`));
}

/** Checks a {@link ProgramError}. */
export function parseProgramError(v: unknown): ProgramError {
  const o = record(v, 'error');
  const phase = field(o, 'phase');
  if (typeof phase !== 'string' || !(PHASES as readonly string[]).includes(phase)) fail('error.phase: not a phase');
  return {
    message: str(field(o, 'message'), LIMITS.line, 'error.message'),
    phase: phase as ErrorPhase,
    line: nullable(field(o, 'line'), (x) => int(x, 1, 1e7, 'error.line')),
    column: nullable(field(o, 'column'), (x) => int(x, 0, 1e7, 'error.column')),
  };
}

function parseState(v: unknown): TransportState {
  const o = record(v, 'state');
  return {
    frame: int(field(o, 'frame'), 0, Number.MAX_SAFE_INTEGER, 'state.frame'),
    length: num(field(o, 'length'), 'state.length', { finite: false, min: 0 }),
    fps: num(field(o, 'fps'), 'state.fps', { min: Number.MIN_VALUE }),
    time: num(field(o, 'time'), 'state.time'),
    playing: bool(field(o, 'playing'), 'state.playing'),
    speed: num(field(o, 'speed'), 'state.speed'),
    repeat: bool(field(o, 'repeat'), 'state.repeat'),
    hasPlayer: bool(field(o, 'hasPlayer'), 'state.hasPlayer'),
  };
}

function parsePlot(v: unknown, i: number): PlotData {
  const o = record(v, `plots[${i}]`);
  const index = numbers(field(o, 'index'), LIMITS.samples, `plots[${i}].index`);
  return {
    name: str(field(o, 'name'), LIMITS.line, `plots[${i}].name`),
    length: num(field(o, 'length'), `plots[${i}].length`, { finite: false, min: 0 }),
    index,
    series: list(field(o, 'series'), LIMITS.series, `plots[${i}].series`, (s, k) => {
      const so = record(s, `plots[${i}].series[${k}]`);
      return {
        label: str(field(so, 'label'), LIMITS.line, `plots[${i}].series[${k}].label`),
        values: numbers(field(so, 'values'), LIMITS.samples, `plots[${i}].series[${k}].values`),
      };
    }),
    sameBase: bool(field(o, 'sameBase'), `plots[${i}].sameBase`),
    note: nullable(field(o, 'note'), (x) => str(x, LIMITS.line, `plots[${i}].note`)),
  };
}

const KIND = /^[\w$.…() "-]{1,40}$/u;

function parseSource(v: unknown, what: string): SourceRange {
  const o = record(v, what);
  return {
    line: int(field(o, 'line'), 1, 1e7, `${what}.line`),
    column: int(field(o, 'column'), 1, 1e7, `${what}.column`),
    endLine: int(field(o, 'endLine'), 1, 1e7, `${what}.endLine`),
    endColumn: int(field(o, 'endColumn'), 1, 1e7, `${what}.endColumn`),
  };
}

/** Checks a timeline: bounded blocks, rows, frames and labels; parents and subtrees pointing inside the list. */
export function parseTimeline(v: unknown): TimelineData {
  const o = record(v, 'timeline');
  const length = num(field(o, 'length'), 'timeline.length', { finite: false, min: 0 });
  const rows = int(field(o, 'rows'), 0, LIMITS.timelineRows, 'timeline.rows');
  const raw = field(o, 'blocks');
  const n = Array.isArray(raw) ? raw.length : 0;
  const blocks = list(raw, LIMITS.timelineBlocks, 'timeline.blocks', (b, i): TimelineBlock => {
    const what = `timeline.blocks[${i}]`;
    const bo = record(b, what);
    const start = num(field(bo, 'start'), `${what}.start`, { min: 0 });
    const end = num(field(bo, 'end'), `${what}.end`, { finite: false, min: start });
    const kind = str(field(bo, 'kind'), 40, `${what}.kind`);
    if (!KIND.test(kind)) fail(`${what}.kind: not a kind`);
    const parent = int(field(bo, 'parent'), -1, i - 1, `${what}.parent`);
    const period = nullable(field(bo, 'period'), (x) => num(x, `${what}.period`, { min: 1 }));
    return {
      row: int(field(bo, 'row'), 0, rows - 1, `${what}.row`),
      start,
      end,
      kind,
      label: str(field(bo, 'label'), LIMITS.timelineLabel, `${what}.label`),
      parent,
      last: int(field(bo, 'last'), i, n - 1, `${what}.last`),
      period,
      source: nullable(field(bo, 'source'), (x) => parseSource(x, `${what}.source`)),
    };
  });
  return { length, rows, blocks, note: nullable(field(o, 'note'), (x) => str(x, LIMITS.line, 'timeline.note')) };
}

function parse(data: unknown): FromRunner {
  const o = record(data, 'message');
  if (field(o, 'kinema') !== TAG) fail('not a protocol message');
  const type = field(o, 'type');
  const id = (): number => int(field(o, 'id'), 0, Number.MAX_SAFE_INTEGER, 'id');
  const seq = (): number => int(field(o, 'seq'), 0, Number.MAX_SAFE_INTEGER, 'seq');
  switch (type) {
    case 'hello':
    case 'heartbeat':
      return { type, kinema: TAG };
    case 'ack':
      return { type, seq: seq(), ms: num(field(o, 'ms'), 'ms', { min: 0 }), kinema: TAG };
    case 'progress': {
      const step = field(o, 'step');
      if (typeof step !== 'string' || !(STEPS as readonly string[]).includes(step)) fail('progress.step: not a step');
      return { type, id: id(), step: step as LoadStep, kinema: TAG };
    }
    case 'state':
      return { type, state: parseState(field(o, 'state')), kinema: TAG };
    case 'loaded':
      if (field(o, 'ok') === true) return { type, id: id(), ok: true, kinema: TAG };
      if (field(o, 'ok') === false) return { type, id: id(), ok: false, error: parseProgramError(field(o, 'error')), output: lines(field(o, 'output'), 'output'), kinema: TAG };
      return fail('loaded.ok: not a boolean');
    case 'error':
      return { type, error: parseProgramError(field(o, 'error')), kinema: TAG };
    case 'print':
      return { type, lines: lines(field(o, 'lines'), 'lines'), reset: bool(field(o, 'reset'), 'reset'), kinema: TAG };
    case 'plots':
      return { type, plots: list(field(o, 'plots'), LIMITS.plots, 'plots', parsePlot), kinema: TAG };
    case 'timeline':
      return { type, id: id(), timeline: nullable(field(o, 'timeline'), parseTimeline), kinema: TAG };
    case 'drawn':
      return { type, id: id(), frame: int(field(o, 'frame'), 0, Number.MAX_SAFE_INTEGER, 'frame'), kinema: TAG };
    case 'export': {
      const width = int(field(o, 'width'), 1, LIMITS.exportSide, 'width');
      const height = int(field(o, 'height'), 1, LIMITS.exportSide, 'height');
      const pixels = field(o, 'pixels');
      if (!(pixels instanceof ArrayBuffer)) fail('pixels: not an ArrayBuffer');
      if (pixels.byteLength !== width * height * 4 || pixels.byteLength > LIMITS.exportBytes) fail('pixels: wrong size');
      return { type, seq: seq(), width, height, pixels, kinema: TAG };
    }
    case 'export-frame': {
      const width = int(field(o, 'width'), 1, LIMITS.exportSide, 'width');
      const height = int(field(o, 'height'), 1, LIMITS.exportSide, 'height');
      const frame = int(field(o, 'frame'), 0, Number.MAX_SAFE_INTEGER, 'frame');
      const pixels = field(o, 'pixels');
      if (!(pixels instanceof ArrayBuffer)) fail('pixels: not an ArrayBuffer');
      if (pixels.byteLength !== width * height * 4 || pixels.byteLength > LIMITS.exportBytes) fail('pixels: wrong size');
      return { type, seq: seq(), frame, width, height, pixels, kinema: TAG };
    }
    case 'probe':
      return { type, localStorage: str(field(o, 'localStorage'), 200, 'localStorage'), kinema: TAG };
    default:
      return fail('unknown type');
  }
}

/** The runner message in `data`, rebuilt from its known fields, or `null` when it breaks the schema. */
export function parseRunnerMessage(data: unknown): FromRunner | null {
  try {
    return parse(data);
  } catch (e) {
    if (e instanceof Invalid) return null;
    // A getter or proxy cannot arrive through structured clone; anything else is a bug here.
    throw e;
  }
}

/** Why `data` is not a valid runner message, or `null` when it is (for tests and the console). */
export function whyInvalid(data: unknown): string | null {
  try {
    parse(data);
    return null;
  } catch (e) {
    if (e instanceof Invalid) return e.message;
    throw e;
  }
}
