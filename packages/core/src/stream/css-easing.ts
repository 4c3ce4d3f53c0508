/**
 * CSS `<easing-function>` text as an {@link Easing}: `cssEasing('ease-in-out')`,
 * `cssEasing('cubic-bezier(.2, 1.4, .6, 1)')`, `cssEasing('steps(4, jump-both)')`,
 * `cssEasing('linear(0, 0.25 75%, 1)')`, with the values browsers compute (css-easing-1 and the
 * Level 2 `linear()`), inside and outside [0, 1]. {@link linearEasing} is `linear()` with typed
 * stops.
 *
 * Laws (property-tested):
 * - the keywords are their definitions: `ease` = `cubic-bezier(0.25, 0.1, 0.25, 1)`, `ease-in` =
 *   `(0.42, 0, 1, 1)`, `ease-out` = `(0, 0, 0.58, 1)`, `ease-in-out` = `(0.42, 0, 0.58, 1)`,
 *   `step-start` = `steps(1, jump-start)`, `step-end` = `steps(1, jump-end)`, `linear` = `t => t`;
 * - `cubic-bezier()` and `steps()` are {@link cubicBezierEasing} and {@link steps} of their
 *   arguments (so they extend outside [0, 1] as those do);
 * - `linear()` is piecewise linear through its points, right-continuous at a jump (two points at
 *   one input give the later one's output from that input on), extended outside its first and last
 *   input along its first and last two points (a flat value where those two share an input);
 * - every result is finite for finite input (saturating at ±`Number.MAX_VALUE`) and throws a
 *   `RangeError` for NaN.
 *
 * Parsing follows CSS syntax: ASCII case-insensitive names, whitespace and comments anywhere
 * between tokens (none between a function name and its `(`), numbers such as `.5`, `+0.5`, `1e-1`,
 * escapes in names (`\65 ase`), and a missing `)` at the very end (CSS closes open functions at
 * the end of input). `steps()` needs an integer token (`steps(2.0)` is invalid, as in CSS).
 * Invalid text throws a `RangeError` (the project's error for a value outside what a function
 * accepts) that names the text, the character position and the token.
 *
 * Differences from browsers: math functions (`calc()`, `min()`, `clamp()`, `abs()`, …) and `var()`
 * inside the arguments are refused (a browser computes them); numbers beyond ±`Number.MAX_VALUE`
 * (`1e400`) are refused where Chromium saturates them at the float limit. As plain functions of
 * the input, `steps()` results are those with the before flag unset (Web Animations sets it in
 * an effect's before phase, where `step-start` at progress 0 gives 0, not 1).
 * @module
 */
import { show } from '../errors.js';
import { cubicBezierEasing, easingInputError, easings, steps, type Easing, type StepPosition } from './ease.js';
import { describeAs } from './described.js';
import { withInPlace } from './easing-in-place.js';

// ---------------------------------------------------------------------------------------------
// Tokens (css-syntax-3, the subset an <easing-function> can contain).

type Token =
  | { readonly kind: 'ident'; readonly value: string; readonly at: number; readonly text: string }
  | { readonly kind: 'function'; readonly value: string; readonly at: number; readonly text: string }
  | { readonly kind: 'number'; readonly value: number; readonly integer: boolean; readonly at: number; readonly text: string }
  | { readonly kind: 'percentage'; readonly value: number; readonly at: number; readonly text: string }
  | { readonly kind: 'dimension'; readonly value: number; readonly at: number; readonly text: string }
  | { readonly kind: 'comma' | 'close' | 'ws' | 'eof' | 'delim'; readonly at: number; readonly text: string };

const isDigit = (c: string | undefined): boolean => c !== undefined && c >= '0' && c <= '9';
const isHex = (c: string | undefined): boolean => c !== undefined && /^[0-9a-fA-F]$/.test(c);
const isWs = (c: string | undefined): boolean => c === ' ' || c === '\t' || c === '\n' || c === '\r' || c === '\f';
const isNameStart = (c: string | undefined): boolean =>
  c !== undefined && (/^[a-zA-Z_]$/.test(c) || c.charCodeAt(0) >= 0x80);
const isName = (c: string | undefined): boolean => isNameStart(c) || isDigit(c) || c === '-';
const validEscape = (s: string, i: number): boolean => s[i] === '\\' && s[i + 1] !== undefined && s[i + 1] !== '\n';

/** The error for `text`, at character `at` (token `token`). */
function syntaxError(text: string, at: number, token: string, message: string): RangeError {
  const near = token === '' ? 'the end' : show(token);
  return new RangeError(`cssEasing: ${show(text)} is not a CSS easing function: at character ${at} (${near}): ${message}`);
}

function tokenize(text: string): Token[] {
  const tokens: Token[] = [];
  let i = 0;
  const n = text.length;
  // An escape (after the backslash at `i`): the code point and the index after it.
  const escape = (j: number): [string, number] => {
    let k = j + 1;
    if (isHex(text[k])) {
      let hex = '';
      while (hex.length < 6 && isHex(text[k])) hex += text[k++];
      if (isWs(text[k])) k += text[k] === '\r' && text[k + 1] === '\n' ? 2 : 1;
      const cp = parseInt(hex, 16);
      return [cp === 0 || cp > 0x10ffff || (cp >= 0xd800 && cp <= 0xdfff) ? '\ufffd' : String.fromCodePoint(cp), k];
    }
    const ch = text.codePointAt(k) ?? 0xfffd;
    return [String.fromCodePoint(ch), k + (ch > 0xffff ? 2 : 1)];
  };
  const startsIdent = (j: number): boolean => {
    const c = text[j];
    if (c === '-') return isNameStart(text[j + 1]) || text[j + 1] === '-' || validEscape(text, j + 1);
    return isNameStart(c) || validEscape(text, j);
  };
  const consumeName = (j: number): [string, number] => {
    let name = '';
    let k = j;
    for (;;) {
      if (isName(text[k])) name += text[k++];
      else if (validEscape(text, k)) {
        const [ch, next] = escape(k);
        name += ch;
        k = next;
      } else return [name, k];
    }
  };
  while (i < n) {
    const c = text[i];
    const at = i;
    if (c === '/' && text[i + 1] === '*') {
      const end = text.indexOf('*/', i + 2);
      i = end < 0 ? n : end + 2;
      tokens.push({ kind: 'ws', at, text: text.slice(at, i) });
      continue;
    }
    if (isWs(c)) {
      while (isWs(text[i])) i++;
      tokens.push({ kind: 'ws', at, text: text.slice(at, i) });
      continue;
    }
    const signed = (c === '+' || c === '-') && (isDigit(text[i + 1]) || (text[i + 1] === '.' && isDigit(text[i + 2])));
    if (isDigit(c) || signed || (c === '.' && isDigit(text[i + 1]))) {
      let j = i;
      let integer = true;
      if (text[j] === '+' || text[j] === '-') j++;
      while (isDigit(text[j])) j++;
      if (text[j] === '.' && isDigit(text[j + 1])) {
        integer = false;
        j++;
        while (isDigit(text[j])) j++;
      }
      if ((text[j] === 'e' || text[j] === 'E') && (isDigit(text[j + 1]) || ((text[j + 1] === '+' || text[j + 1] === '-') && isDigit(text[j + 2])))) {
        integer = false;
        j += isDigit(text[j + 1]) ? 1 : 2;
        while (isDigit(text[j])) j++;
      }
      const value = Number(text.slice(i, j));
      if (text[j] === '%') {
        j++;
        tokens.push({ kind: 'percentage', value, at, text: text.slice(at, j) });
      } else if (startsIdent(j)) {
        const [, k] = consumeName(j);
        tokens.push({ kind: 'dimension', value, at, text: text.slice(at, k) });
        j = k;
      } else {
        tokens.push({ kind: 'number', value, integer, at, text: text.slice(at, j) });
      }
      i = j;
      continue;
    }
    if (startsIdent(i)) {
      const [name, j] = consumeName(i);
      if (text[j] === '(') {
        tokens.push({ kind: 'function', value: name.toLowerCase(), at, text: text.slice(at, j + 1) });
        i = j + 1;
      } else {
        tokens.push({ kind: 'ident', value: name.toLowerCase(), at, text: text.slice(at, j) });
        i = j;
      }
      continue;
    }
    const ch = String.fromCodePoint(text.codePointAt(i) ?? 0xfffd);
    tokens.push({ kind: c === ',' ? 'comma' : c === ')' ? 'close' : 'delim', at, text: ch });
    i += ch.length;
  }
  tokens.push({ kind: 'eof', at: n, text: '' });
  return tokens;
}

// ---------------------------------------------------------------------------------------------
// linear(): the typed form and its canonical points.

/**
 * One stop of {@link linearEasing}: an output value alone (its input spread evenly between its
 * neighbours'), or `{ value, at }` with one input or two (a flat run from the first to the second).
 * Inputs are progress values (`0.75` is CSS `75%`).
 */
export type LinearStop = number | { readonly value: number; readonly at?: number | readonly [number, number] };

/** Canonical `linear()` points: nondecreasing inputs, with their outputs. */
interface LinearPoints {
  readonly inputs: Float64Array;
  readonly outputs: Float64Array;
}

/**
 * css-easing-2's canonicalisation: an input below an earlier one is raised to it; a first stop
 * without input is at 0, a last one at max(1, largest input so far); runs without inputs are
 * spread evenly between their neighbours.
 */
function linearPoints(stops: readonly { value: number; at: readonly number[] }[]): LinearPoints {
  const inputs: (number | null)[] = [];
  const outputs: number[] = [];
  let largest = -Infinity;
  stops.forEach((stop, k) => {
    if (stop.at.length > 0) {
      for (const x of stop.at) {
        const input = Math.max(x, largest);
        largest = input;
        inputs.push(input);
        outputs.push(stop.value);
      }
    } else if (k === 0) {
      largest = 0;
      inputs.push(0);
      outputs.push(stop.value);
    } else if (k === stops.length - 1) {
      const input = Math.max(1, largest);
      largest = input;
      inputs.push(input);
      outputs.push(stop.value);
    } else {
      inputs.push(null);
      outputs.push(stop.value);
    }
  });
  const ins = new Float64Array(inputs.length);
  let prev = 0;
  for (let i = 0; i < inputs.length; i++) {
    const x = inputs[i];
    if (x !== null && x !== undefined) {
      ins[i] = x;
      prev = i;
      continue;
    }
    // A run of nulls from i to the next known input (the last point always has one).
    let next = i;
    while (inputs[next] === null) next++;
    const a = ins[prev] ?? 0;
    const b = inputs[next] ?? a;
    for (let j = i; j < next; j++) ins[j] = a + ((b - a) * (j - prev)) / (next - prev);
    i = next - 1;
  }
  return { inputs: ins, outputs: Float64Array.from(outputs) };
}

/** The easing of canonical points (css-easing-2 "linear easing function output"). */
function linearFromPoints(name: string, { inputs, outputs }: LinearPoints): Easing {
  const last = inputs.length - 1;
  const e = (t: number): number => {
    if (!(t === t)) throw easingInputError(name, t);
    // The last point with input <= t (binary search), else 0; never the last point itself.
    let lo = 0, hi = last;
    if ((inputs[0] ?? 0) <= t) {
      while (hi - lo > 1) {
        const mid = (lo + hi) >> 1;
        if ((inputs[mid] ?? 0) <= t) lo = mid;
        else hi = mid;
      }
      if ((inputs[last] ?? 0) <= t) lo = last - 1;
    }
    const xa = inputs[lo] ?? 0, xb = inputs[lo + 1] ?? 0;
    const ya = outputs[lo] ?? 0, yb = outputs[lo + 1] ?? 0;
    if (xa === xb) return yb;
    const dx = xb - xa, dy = yb - ya;
    if (dy === 0) return ya;
    // NaN-free for finite t: u may be ±Infinity only where dy is a finite nonzero; differences of
    // points beyond ±MAX_VALUE / 2 are taken in halves.
    const u = Number.isFinite(dx) ? (t - xa) / dx : (t / 2 - xa / 2) / (xb / 2 - xa / 2);
    const v = Number.isFinite(dy) ? ya + u * dy : ya + 2 * (u * (yb / 2 - ya / 2));
    return v > Number.MAX_VALUE ? Number.MAX_VALUE : v < -Number.MAX_VALUE ? -Number.MAX_VALUE : v;
  };
  // The in-place form: the same search and interpolation (`linearAt`), NaN checked first.
  return withInPlace(e, (U, n) => {
    for (let i = 0; i < n; i++) {
      if (!((U[i] as number) === (U[i] as number))) throw easingInputError(name, U[i]);
      linearAt(inputs, outputs, U, i);
    }
  });
}

/**
 * `U[i]` (a number, not NaN) through the canonical points, in place: the operations of
 * `linearFromPoints`'s easing in the same order, in one body that passes no double across a call
 * (tested `Object.is`-equal to it).
 */
function linearAt(inputs: Float64Array, outputs: Float64Array, U: Float64Array, i: number): void {
  const t = U[i] as number;
  const last = inputs.length - 1;
  // The last point with input <= t (binary search), else 0; never the last point itself.
  let lo = 0, hi = last;
  if ((inputs[0] ?? 0) <= t) {
    while (hi - lo > 1) {
      const mid = (lo + hi) >> 1;
      if ((inputs[mid] ?? 0) <= t) lo = mid;
      else hi = mid;
    }
    if ((inputs[last] ?? 0) <= t) lo = last - 1;
  }
  const xa = inputs[lo] ?? 0, xb = inputs[lo + 1] ?? 0;
  const ya = outputs[lo] ?? 0, yb = outputs[lo + 1] ?? 0;
  if (xa === xb) {
    U[i] = yb;
    return;
  }
  const dx = xb - xa, dy = yb - ya;
  if (dy === 0) {
    U[i] = ya;
    return;
  }
  // NaN-free for finite t: u may be ±Infinity only where dy is a finite nonzero; differences of
  // points beyond ±MAX_VALUE / 2 are taken in halves.
  const u = Number.isFinite(dx) ? (t - xa) / dx : (t / 2 - xa / 2) / (xb / 2 - xa / 2);
  const v = Number.isFinite(dy) ? ya + u * dy : ya + 2 * (u * (yb / 2 - ya / 2));
  U[i] = v > Number.MAX_VALUE ? Number.MAX_VALUE : v < -Number.MAX_VALUE ? -Number.MAX_VALUE : v;
}

/**
 * CSS Easing Level 2 `linear()` with typed stops: piecewise linear through the points, as
 * browsers compute it. A stop is a number (its input spread evenly between its neighbours'; the
 * first defaults to 0, the last to 1) or `{ value, at }` with one input or two. An input below an
 * earlier one is raised to it (so `[0.5, 0.2]` is a flat run at 0.5). Outside the first and last
 * input the easing continues along the first and last two points.
 *
 * Needs at least two stops, finite values and inputs; throws a `RangeError` naming the stop
 * otherwise. NaN input to the easing throws a `RangeError`.
 * @example
 * // CSS linear(0, 0.25 75%, 1)
 * const e = linearEasing([0, { value: 0.25, at: 0.75 }, 1]);
 * e(0.375); // 0.125
 * e(0.875); // 0.625
 * e(2); // 4
 * linearEasing([0, { value: 1, at: [0.5, 0.5] }, 1])(0.5); // 1
 */
export function linearEasing(stops: readonly LinearStop[]): Easing {
  if (!Array.isArray(stops)) throw new TypeError(`linearEasing: stops must be an array, got ${show(stops)}`);
  if (stops.length < 2) throw new RangeError(`linearEasing: needs at least 2 stops, got ${show(stops)}`);
  const canonical = stops.map((stop: unknown, k) => {
    const bad = (what: string): never => {
      throw new RangeError(`linearEasing: stop ${k} ${what}, got ${show(stop)}`);
    };
    if (typeof stop === 'number') {
      if (!Number.isFinite(stop)) bad('must be a finite number');
      return { value: stop, at: [] as number[] };
    }
    if (typeof stop !== 'object' || stop === null) bad('must be a number or { value, at }');
    const { value, at } = stop as { value?: unknown; at?: unknown };
    if (typeof value !== 'number' || !Number.isFinite(value)) bad('needs a finite value');
    const inputs = at === undefined ? [] : typeof at === 'number' ? [at] : Array.isArray(at) ? (at as unknown[]) : bad('has an at that is not a number or a pair');
    if (inputs.length > 2 || (Array.isArray(at) && inputs.length !== 2)) bad('needs at to be one input or a pair');
    for (const x of inputs) if (typeof x !== 'number' || !Number.isFinite(x)) bad(`needs finite inputs (not ${show(x)})`);
    return { value: value as number, at: inputs as number[] };
  });
  return linearFromPoints('linearEasing', linearPoints(canonical));
}

// ---------------------------------------------------------------------------------------------
// The parser.

const KEYWORDS: Record<string, () => Easing> = {
  linear: () => easings.linear,
  ease: () => cubicBezierEasing(0.25, 0.1, 0.25, 1),
  'ease-in': () => cubicBezierEasing(0.42, 0, 1, 1),
  'ease-out': () => cubicBezierEasing(0, 0, 0.58, 1),
  'ease-in-out': () => cubicBezierEasing(0.42, 0, 0.58, 1),
  'step-start': () => steps(1, 'jump-start'),
  'step-end': () => steps(1, 'jump-end'),
};
const POSITIONS: readonly StepPosition[] = ['jump-start', 'jump-end', 'jump-none', 'jump-both', 'start', 'end'];

/** A cursor over the tokens of `text`, skipping whitespace between them. */
class Cursor {
  private i = 0;
  constructor(
    private readonly text: string,
    private readonly tokens: readonly Token[],
  ) {}
  /** The next token that is not whitespace, not consumed. */
  peek(): Token {
    let j = this.i;
    while (this.tokens[j]?.kind === 'ws') j++;
    return this.tokens[j] ?? { kind: 'eof', at: this.text.length, text: '' };
  }
  /** Whether whitespace comes next (before {@link peek}'s token). */
  spaceNext(): boolean {
    return this.tokens[this.i]?.kind === 'ws';
  }
  next(): Token {
    const t = this.peek();
    while (this.tokens[this.i]?.kind === 'ws') this.i++;
    if (t.kind !== 'eof') this.i++;
    return t;
  }
  fail(t: Token, message: string): never {
    throw syntaxError(this.text, t.at, t.text, message);
  }
  /** A `<number>` argument. */
  number(what: string): Token & { kind: 'number' } {
    const t = this.next();
    if (t.kind === 'function') this.fail(t, `${what}: ${t.value}() is not supported here, write the number`);
    if (t.kind !== 'number') this.fail(t, `expected ${what} (a number)`);
    if (!Number.isFinite(t.value)) this.fail(t, `${what} must be a finite number`);
    return t;
  }
  comma(what: string): void {
    const t = this.next();
    if (t.kind !== 'comma') this.fail(t, `expected "," before ${what}`);
  }
  /** The closing `)`, or the end of the text (CSS closes open functions at the end of input). */
  close(fn: string): void {
    const t = this.next();
    if (t.kind !== 'close' && t.kind !== 'eof') this.fail(t, `expected ")" to close ${fn}(`);
  }
}

function parseCubicBezier(c: Cursor): Easing {
  const names = ['x1', 'y1', 'x2', 'y2'];
  const args: number[] = [];
  for (let k = 0; k < 4; k++) {
    if (k > 0) c.comma(names[k] ?? '');
    const t = c.number(names[k] ?? '');
    if ((k === 0 || k === 2) && !(t.value >= 0 && t.value <= 1)) c.fail(t, `${names[k] ?? ''} must be in [0, 1], got ${show(t.value)}`);
    args.push(t.value);
  }
  c.close('cubic-bezier');
  return cubicBezierEasing(args[0] ?? 0, args[1] ?? 0, args[2] ?? 0, args[3] ?? 0);
}

function parseSteps(c: Cursor): Easing {
  const t = c.number('the number of steps');
  if (!t.integer) c.fail(t, `the number of steps must be an integer, got ${t.text}`);
  if (t.value < 1) c.fail(t, `the number of steps must be at least 1, got ${show(t.value)}`);
  let position: StepPosition = 'end';
  if (c.peek().kind === 'comma') {
    c.next();
    const p = c.next();
    if (p.kind !== 'ident' || !(POSITIONS as readonly string[]).includes(p.value)) {
      c.fail(p, `expected a step position (${POSITIONS.join(', ')})`);
    }
    position = p.value as StepPosition;
    if (position === 'jump-none' && t.value < 2) c.fail(t, `steps(n, jump-none) needs n >= 2, got ${show(t.value)}`);
  }
  c.close('steps');
  return steps(t.value, position);
}

function parseLinear(c: Cursor, text: string): Easing {
  const stops: { value: number; at: number[] }[] = [];
  for (;;) {
    // One stop: its numbers and percentages up to "," or ")", then <number> && <percentage>{0,2},
    // so N, N P, N P P, P N or P P N.
    const parts: Token[] = [];
    for (let t = c.peek(); t.kind === 'number' || t.kind === 'percentage' || t.kind === 'function' || t.kind === 'dimension'; t = c.peek()) {
      if (t.kind === 'function') c.fail(t, `${t.value}() is not supported here, write the number`);
      if (t.kind === 'dimension') c.fail(t, 'a stop is a number with up to two percentages, not a dimension');
      if (!Number.isFinite(t.value)) c.fail(t, 'stop values and inputs must be finite');
      parts.push(c.next());
    }
    const end = c.peek();
    if (parts.length === 0) {
      if (stops.length === 0 && (end.kind === 'close' || end.kind === 'eof')) c.fail(end, 'linear() needs at least two stops');
      c.fail(end, 'expected a stop: a number with up to two percentages');
    }
    const numbers = parts.filter((t) => t.kind === 'number');
    const kinds = parts.map((t) => (t.kind === 'number' ? 'N' : 'P')).join('');
    if (!['N', 'NP', 'NPP', 'PN', 'PPN'].includes(kinds)) {
      const percentages = parts.filter((t) => t.kind === 'percentage');
      // The first part that breaks the pattern: a second number, a third percentage, or a
      // percentage after the number when some came before it.
      const offender = numbers.length === 0 ? end : numbers.length > 1 ? numbers[1] : percentages.length > 2 ? percentages[2] : parts[parts.length - 1];
      c.fail(offender ?? end, 'a stop is one number with up to two percentages, the percentages together');
    }
    const value = numbers[0]?.kind === 'number' ? numbers[0].value : 0;
    stops.push({ value, at: parts.flatMap((t) => (t.kind === 'percentage' ? [t.value / 100] : [])) });
    if (end.kind === 'comma') {
      c.next();
      continue;
    }
    if (end.kind === 'close' || end.kind === 'eof') {
      if (stops.length < 2) c.fail(end, 'linear() needs at least two stops');
      c.close('linear');
      break;
    }
    c.fail(end, 'expected "," or ")" after a stop');
  }
  return linearFromPoints(`cssEasing(${show(text)})`, linearPoints(stops));
}

/**
 * Parses a CSS `<easing-function>` into an {@link Easing} that computes what browsers compute:
 * the keywords `linear`, `ease`, `ease-in`, `ease-out`, `ease-in-out`, `step-start`, `step-end`;
 * `cubic-bezier(x1, y1, x2, y2)` (x1, x2 in [0, 1]); `steps(n[, position])` with `jump-start`,
 * `jump-end`, `jump-none` (n >= 2), `jump-both`, `start` or `end`; and CSS Easing Level 2
 * `linear()` with stops of a number and zero, one or two percentages.
 *
 * Outside [0, 1] (fed by an overshooting easing) the results are those of browsers:
 * `cubic-bezier()` along Blink's end tangents ({@link cubicBezierEasing}), `steps()` per the
 * step algorithm with the before flag unset ({@link steps}), `linear()` along its first and last
 * two points. Invalid text throws a `RangeError` that names the text, the character position
 * and the token where it went wrong; `calc()` and `var()` are refused (see the module header).
 * @example
 * cssEasing('ease-in-out')(0.5); // 0.5
 * cssEasing('steps(4, jump-both)')(0.5); // 0.6
 * cssEasing('linear(0, 0.25 75%, 1)')(0.875); // 0.625
 * cssEasing('cubic-bezier(0.25, 0.1, 0.25, 1)')(-1); // -0.4
 * cssEasing('STEP-END')(0.99); // 0
 */
export function cssEasing(text: string): Easing {
  if (typeof text !== 'string') throw new TypeError(`cssEasing: text must be a string, got ${show(text)}`);
  const c: Cursor = new Cursor(text, tokenize(text));
  const t = c.next();
  let easing: Easing;
  if (t.kind === 'ident') {
    const make = KEYWORDS[t.value];
    const after = c.peek();
    if (after.kind === 'delim' && after.text === '(') c.fail(after, `no space may come between ${t.text} and "("`);
    if (make === undefined) c.fail(t, `unknown easing keyword (expected ${Object.keys(KEYWORDS).join(', ')})`);
    easing = make();
  } else if (t.kind === 'function') {
    if (t.value === 'cubic-bezier') easing = parseCubicBezier(c);
    else if (t.value === 'steps') easing = parseSteps(c);
    else if (t.value === 'linear') easing = parseLinear(c, text);
    else c.fail(t, 'unknown easing function (expected cubic-bezier(), steps() or linear())');
  } else if (t.kind === 'eof') {
    c.fail(t, 'empty text: expected an easing function');
  } else {
    c.fail(t, 'expected an easing keyword or function');
  }
  const rest = c.next();
  if (rest.kind !== 'eof') c.fail(rest, 'unexpected text after the easing function');
  return easing === easings.linear ? easing : describeAs(easing, () => ({ kind: `cssEasing(${JSON.stringify(text.trim())})` }));
}
