/**
 * Turns a program's TypeScript source into a module value: sucrase strips the types and turns
 * imports into `require` calls (keeping every line where it was), a loop guard is put into every
 * `while`, `do … while` and `for (;;)` condition, and the result is evaluated with a `require`
 * that knows exactly the modules the contract allows.
 * @module
 */
import { transform } from 'sucrase';
import { parse } from 'sucrase/dist/esm/parser/index.js';
import { TokenType as tt } from 'sucrase/dist/esm/parser/tokenizer/types.js';
import type { ErrorPhase, ProgramError } from '../shared/protocol.js';

/** The file name evaluated code reports in stack traces. */
export const PROGRAM_URL = 'kinema-program.ts';

/** How long one task may spend inside guarded loops before the guard stops it. */
export const LOOP_LIMIT_MS = 1000;

let loopLimit = LOOP_LIMIT_MS;
/** Sets the loop guard's limit (`null`: back to {@link LOOP_LIMIT_MS}), e.g. for a build allowed to be slow. */
export function setLoopLimit(ms: number | null): void {
  loopLimit = ms ?? LOOP_LIMIT_MS;
}

/** Thrown by the loop guard. */
export class EndlessLoopError extends Error {
  constructor(readonly line: number) {
    super(`The loop at line ${line} ran for more than ${loopLimit / 1000} s without finishing (an endless loop?), so it was stopped`);
    this.name = 'EndlessLoopError';
  }
}

/** A program failure carrying its phase and source position. */
export class ProgramFailure extends Error {
  constructor(readonly info: ProgramError) {
    super(info.message);
    this.name = 'ProgramFailure';
  }
}

let armedAt = -1;
/**
 * The loop guard: the first guarded iteration of a task notes the time and queues a microtask that
 * disarms it when the task ends; an iteration more than the limit ({@link LOOP_LIMIT_MS} unless
 * {@link setLoopLimit} says otherwise) after that throws.
 * A synchronous endless loop never reaches the microtask, so it is stopped.
 */
export function loopGuard(line: number): true {
  const now = performance.now();
  if (armedAt < 0) {
    armedAt = now;
    queueMicrotask(() => {
      armedAt = -1;
    });
  } else if (now - armedAt > loopLimit) {
    throw new EndlessLoopError(line);
  }
  return true;
}

const GUARD = '__kinemaLoop';

interface Token {
  readonly type: number;
  readonly start: number;
  readonly end: number;
}

function lineAt(code: string, pos: number): number {
  let line = 1;
  for (let i = 0; i < pos; i++) if (code.charCodeAt(i) === 10) line++;
  return line;
}

/** Inserts the loop guard into the conditions of `while`, `do … while` and `for (init; cond; step)` loops. */
export function instrumentLoops(code: string): string {
  const tokens = parse(code, false, false, false).tokens as unknown as Token[];
  const inserts: { pos: number; text: string }[] = [];
  const open = new Set<number>([tt.parenL, tt.bracketL, tt.braceL, tt.dollarBraceL]);
  const close = new Set<number>([tt.parenR, tt.bracketR, tt.braceR]);
  /** Index of the token closing the paren opened at `i`. */
  const matching = (i: number): number => {
    let depth = 0;
    for (let j = i; j < tokens.length; j++) {
      const t = (tokens[j] as Token).type;
      if (open.has(t)) depth++;
      else if (close.has(t) && --depth === 0) return j;
    }
    return -1;
  };
  for (let i = 0; i < tokens.length; i++) {
    const tok = tokens[i] as Token;
    if (tok.type === tt._while) {
      const p = tokens[i + 1];
      if (!p || p.type !== tt.parenL) continue;
      const q = matching(i + 1);
      if (q < 0) continue;
      const line = lineAt(code, tok.start);
      inserts.push({ pos: p.end, text: `${GUARD}(${line}) && (` }, { pos: (tokens[q] as Token).start, text: ')' });
    } else if (tok.type === tt._for) {
      const p = tokens[i + 1];
      if (!p || p.type !== tt.parenL) continue; // `for await (…)` and for-of/in loops end on their own
      const q = matching(i + 1);
      if (q < 0) continue;
      const semis: number[] = [];
      let depth = 0;
      for (let j = i + 1; j <= q; j++) {
        const t = (tokens[j] as Token).type;
        if (open.has(t)) depth++;
        else if (close.has(t)) depth--;
        else if (t === tt.semi && depth === 1) semis.push(j);
      }
      if (semis.length !== 2) continue;
      const a = tokens[semis[0] as number] as Token;
      const b = tokens[semis[1] as number] as Token;
      const line = lineAt(code, tok.start);
      if ((semis[1] as number) === (semis[0] as number) + 1) inserts.push({ pos: a.end, text: ` ${GUARD}(${line})` });
      else inserts.push({ pos: a.end, text: ` ${GUARD}(${line}) && (` }, { pos: b.start, text: ')' });
    }
  }
  inserts.sort((x, y) => x.pos - y.pos);
  let out = '';
  let last = 0;
  for (const ins of inserts) {
    out += code.slice(last, ins.pos) + ins.text;
    last = ins.pos;
  }
  return out + code.slice(last);
}

/**
 * The 1-based source line of the first stack frame in the program, if any. Sucrase keeps lines but
 * not columns (imported calls become `(0, _core.map)(…)`), so no column is reported.
 */
export function programPosition(err: unknown): { line: number | null; column: number | null } {
  if (err instanceof EndlessLoopError) return { line: err.line, column: null };
  const stack = err instanceof Error && typeof err.stack === 'string' ? err.stack : '';
  const m = new RegExp(`${PROGRAM_URL.replace('.', '\\.')}:(\\d+):(\\d+)`).exec(stack);
  if (!m) return { line: null, column: null };
  return { line: Number(m[1]), column: null };
}

/** A readable message of any thrown value. */
export function messageOf(err: unknown): string {
  if (err instanceof EndlessLoopError) return err.message;
  if (err instanceof Error) return `${err.name && err.name !== 'Error' ? `${err.name}: ` : ''}${err.message}`;
  try {
    return `Uncaught ${typeof err === 'string' ? err : JSON.stringify(err)}`;
  } catch {
    return `Uncaught ${String(err)}`;
  }
}

/** Describes a thrown value as a {@link ProgramError} of `phase`. */
export function toProgramError(err: unknown, phase: ErrorPhase): ProgramError {
  if (err instanceof ProgramFailure) return err.info;
  const pos = programPosition(err);
  return { message: messageOf(err), phase: err instanceof EndlessLoopError ? 'loop' : phase, line: pos.line, column: pos.column };
}

const WRAP_PREFIX = '(function (require, exports, module, plot) {';

/** Transpiles TypeScript to guarded CommonJS, keeping line numbers. Throws {@link ProgramFailure} on a syntax error. */
export function transpile(source: string): string {
  let js: string;
  try {
    js = transform(source, { transforms: ['typescript', 'imports'], filePath: PROGRAM_URL, production: true }).code;
  } catch (err) {
    const loc = (err as { loc?: { line?: number; column?: number } }).loc;
    // Sucrase says "Error transforming <file>: Unexpected token (3:7)"; the position is shown apart.
    const message = messageOf(err)
      .replace(/^SyntaxError: /, '')
      .replace(/Error transforming [^:]*: /, '')
      .replace(/ \(\d+:\d+\)$/, '');
    throw new ProgramFailure({
      message: `SyntaxError: ${message}`,
      phase: 'syntax',
      line: typeof loc?.line === 'number' ? loc.line : null,
      column: typeof loc?.column === 'number' ? loc.column + 1 : null,
    });
  }
  return instrumentLoops(js);
}

/** The exports of an evaluated program module. */
export interface ProgramModule {
  readonly [name: string]: unknown;
}

/**
 * Evaluates transpiled code as a CommonJS module. `modules` maps each allowed specifier to its
 * value; any other `require` throws an error naming the specifier.
 */
export function evaluate(code: string, modules: ReadonlyMap<string, unknown>, plot: unknown): ProgramModule {
  const exportsObj: Record<string, unknown> = {};
  const module = { exports: exportsObj };
  const require = (specifier: string): unknown => {
    if (modules.has(specifier)) return modules.get(specifier);
    throw new Error(
      `Cannot import '${specifier}': programs may import only ${[...modules.keys()].map((k) => `'${k}'`).join(', ')}`,
    );
  };
  (globalThis as Record<string, unknown>)[GUARD] = loopGuard;
  // Indirect eval: global scope, and the wrapper sits on line 1 so program lines stay exact.
  const wrapped = `${WRAP_PREFIX}${code}\n})\n//# sourceURL=${PROGRAM_URL}`;
  let fn: unknown;
  try {
    fn = (0, eval)(wrapped);
  } catch (err) {
    throw new ProgramFailure({ ...toProgramError(err, 'syntax'), phase: 'syntax' });
  }
  try {
    (fn as (r: unknown, e: unknown, m: unknown, p: unknown) => void)(require, exportsObj, module, plot);
  } catch (err) {
    throw new ProgramFailure(toProgramError(err, 'module'));
  }
  return module.exports as ProgramModule;
}
