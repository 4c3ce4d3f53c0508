/**
 * Chromium as an oracle: reusable pieces for browser tests that hold Kinema's numbers against the
 * browser's own engine (CSS easing, Web Animations keyframes, CSS Color 4 `color-mix`).
 *
 * - {@link launchOracle} launches one headless Chromium ({@link launchBrowser}) and opens an
 *   {@link oraclePage}: a blank page (no server needed, so `E2E_PLAYGROUND=0` is enough) with the
 *   registered custom properties `--v`, `--w` (`<number>`) and `--c` (`<color>`) and one target
 *   element `#t`.
 * - {@link animatedValues} / {@link animatedValuesBatch}: `el.animate(keyframes, { duration: 1000,
 *   fill: 'both', ...options })`, paused, `currentTime` set to each time (ms), the property read
 *   back with `getComputedStyle(el).getPropertyValue(property)`; many values per page evaluation.
 * - {@link cssSupports}: `CSS.supports(property, value)` for many values (a parser oracle).
 * - {@link colorMix} / {@link colorMixes}: `getComputedStyle(el).color` of a CSS colour (e.g. a
 *   `color-mix()`), with {@link parseCssColor} to split the serialisation into numbers.
 *
 * Precision: Chromium serialises computed numbers with 6 significant digits, so a read-back value
 * `v` of an exact `x` satisfies `|v - x| <= 5e-6 * 10^floor(log10 |x|)`. {@link SERIAL_TOLERANCE}
 * and {@link agrees} compare with `|v - x| <= 1e-5 * max(1, |x|)`: 1e-5 absolute on [-1, 1] (where
 * rounding costs at most 5e-6), relative beyond.
 *
 * The page-side code is passed as strings (not serialised functions), so the test transpiler's
 * helpers cannot leak into the page.
 */
import type { Browser, Page } from 'puppeteer';
import { launchBrowser } from './helpers.js';

/** Registered `<number>` properties on the {@link oraclePage} (initial value 0, not inherited). */
export const NUMBER_PROPERTIES = ['--v', '--w'] as const;
/** Registered `<color>` property on the {@link oraclePage} (initial value transparent). */
export const COLOR_PROPERTY = '--c';
/** Default effect timing of {@link animatedValues}: merged under the caller's options. */
export const DEFAULT_TIMING = { duration: 1000, fill: 'both' } as const satisfies KeyframeEffectOptions;
/** Relative tolerance matching Chromium's 6-significant-digit serialisation (see {@link agrees}). */
export const SERIAL_TOLERANCE = 1e-5;

/** `|actual - expected| <= SERIAL_TOLERANCE * max(1, |expected|)` (see the module header). */
export function agrees(actual: number, expected: number, tolerance = SERIAL_TOLERANCE): boolean {
  return Math.abs(actual - expected) <= tolerance * Math.max(1, Math.abs(expected));
}

/** The error of `actual` against `expected` in the units of {@link agrees} (`|a - e| / max(1, |e|)`). */
export function serialError(actual: number, expected: number): number {
  return Math.abs(actual - expected) / Math.max(1, Math.abs(expected));
}

const PAGE_HTML = `<!doctype html>
<html><head><meta charset="utf-8"><style>
@property --v { syntax: '<number>'; inherits: false; initial-value: 0; }
@property --w { syntax: '<number>'; inherits: false; initial-value: 0; }
@property --c { syntax: '<color>'; inherits: false; initial-value: transparent; }
#t { position: absolute; width: 10px; height: 10px; }
</style></head><body><div id="t"></div></body></html>`;

/** A blank page with the oracle's properties registered and the target element `#t`. */
export async function oraclePage(browser: Browser): Promise<Page> {
  const page = await browser.newPage();
  await page.setContent(PAGE_HTML, { waitUntil: 'load' });
  const registered = await page.evaluate(
    `(() => { const s = getComputedStyle(document.getElementById('t')); return [s.getPropertyValue('--v'), s.getPropertyValue('--c')]; })()`,
  );
  // A registered <number> computes to "0"; an unregistered one would be "".
  if (!Array.isArray(registered) || String(registered[0]).trim() !== '0') {
    throw new Error(`oraclePage: @property --v is not registered (computed ${JSON.stringify(registered)})`);
  }
  return page;
}

/** A launched browser and its {@link oraclePage}; `close()` closes the browser. */
export interface Oracle {
  readonly browser: Browser;
  readonly page: Page;
  close(): Promise<void>;
}

/** Launches Chromium and opens an {@link oraclePage} (close it in `afterAll`). */
export async function launchOracle(): Promise<Oracle> {
  const browser = await launchBrowser();
  try {
    const page = await oraclePage(browser);
    return { browser, page, close: () => browser.close() };
  } catch (error) {
    await browser.close();
    throw error;
  }
}

/** One animation to sample: keyframes, effect options (over {@link DEFAULT_TIMING}), times in ms. */
export interface AnimationCase {
  readonly keyframes: Keyframe[] | PropertyIndexedKeyframes;
  readonly options?: KeyframeEffectOptions;
  /** `currentTime` values (ms) to read the property at. */
  readonly times: readonly number[];
  /** The property read back (default `'--v'`). */
  readonly property?: string;
}

// Page side: for each case, animate #t, pause, set currentTime, read the computed value as text.
const ANIMATE_SRC = `(cases) => {
  const el = document.getElementById('t');
  const out = [];
  for (const c of cases) {
    const animation = el.animate(c.keyframes, c.options);
    animation.pause();
    const values = [];
    for (const time of c.times) {
      animation.currentTime = time;
      values.push(getComputedStyle(el).getPropertyValue(c.property));
    }
    animation.cancel();
    out.push(values);
  }
  return out;
}`;

/**
 * Reads `property` under each case's animation at each of its times, in one page evaluation.
 * Throws when a read-back value is not a number (an invalid keyframe or easing is dropped by the
 * browser and the property keeps its initial value, so check such cases separately).
 */
export async function animatedValuesBatch(page: Page, cases: readonly AnimationCase[]): Promise<number[][]> {
  const payload = cases.map((c) => ({
    keyframes: c.keyframes,
    options: { ...DEFAULT_TIMING, ...(c.options ?? {}) },
    times: c.times,
    property: c.property ?? '--v',
  }));
  const raw = (await page.evaluate(`(${ANIMATE_SRC})(${JSON.stringify(payload)})`)) as string[][];
  return raw.map((values, i) =>
    values.map((text, j) => {
      const value = Number(text.trim());
      if (text.trim() === '' || !Number.isFinite(value)) {
        throw new Error(`animatedValues: case ${i} at time ${String(payload[i]?.times[j])} read ${JSON.stringify(text)}, not a number`);
      }
      return value;
    }),
  );
}

/**
 * `el.animate(keyframes, { duration: 1000, fill: 'both', ...options })`, paused, read at each
 * time (ms) with `getComputedStyle(el).getPropertyValue(property)`.
 */
export async function animatedValues(
  page: Page,
  keyframes: Keyframe[] | PropertyIndexedKeyframes,
  options: KeyframeEffectOptions,
  times: readonly number[],
  property = '--v',
): Promise<number[]> {
  const [values] = await animatedValuesBatch(page, [{ keyframes, options, times, property }]);
  return values ?? [];
}

/** `CSS.supports(property, value)` for each value, in one page evaluation (a parser oracle). */
export async function cssSupports(page: Page, property: string, values: readonly string[]): Promise<boolean[]> {
  const src = `((property, values) => values.map((v) => CSS.supports(property, v)))(${JSON.stringify(property)}, ${JSON.stringify(values)})`;
  return (await page.evaluate(src)) as boolean[];
}

// Page side: the computed `color` of each CSS colour text, or null when the text is not a colour.
const COLOR_SRC = `(texts) => {
  const el = document.getElementById('t');
  return texts.map((text) => {
    if (!CSS.supports('color', text)) return null;
    el.style.color = text;
    const value = getComputedStyle(el).color;
    el.style.color = '';
    return value;
  });
}`;

/** `getComputedStyle(el).color` for each CSS colour text, in one page evaluation; throws for a non-colour. */
export async function colorMixes(page: Page, texts: readonly string[]): Promise<string[]> {
  const raw = (await page.evaluate(`(${COLOR_SRC})(${JSON.stringify(texts)})`)) as (string | null)[];
  return raw.map((value, i) => {
    if (value === null) throw new Error(`colorMix: ${JSON.stringify(texts[i])} is not a CSS colour in this browser`);
    return value;
  });
}

/** `getComputedStyle(el).color` of one CSS colour text (e.g. `color-mix(in oklch, red, blue 30%)`). */
export async function colorMix(page: Page, css: string): Promise<string> {
  const [value] = await colorMixes(page, [css]);
  if (value === undefined) throw new Error(`colorMix: no value for ${JSON.stringify(css)}`);
  return value;
}

/** A serialised CSS colour split into its function (or space) name, coordinates and alpha. */
export interface ParsedColor {
  /** `'rgb'` for `rgb()`/`rgba()`, the function name (`'oklch'`, `'lab'`, …), or the space of `color(<space> …)`. */
  readonly space: string;
  /** The coordinates as numbers: percentages as their number (50% → 50), `none` as NaN. */
  readonly coords: number[];
  /** Alpha in [0, 1] (1 when absent; a percentage is divided by 100). */
  readonly alpha: number;
}

/**
 * Parses a computed colour as Chromium serialises it: `rgb(r, g, b)`, `rgba(r, g, b, a)`,
 * `color(srgb r g b / a)`, `oklch(L C H / a)`, `lab(…)` and the like.
 */
export function parseCssColor(text: string): ParsedColor {
  const match = /^\s*([a-z-]+)\(\s*(.*?)\s*\)\s*$/i.exec(text);
  if (match === null) throw new Error(`parseCssColor: cannot parse ${JSON.stringify(text)}`);
  let name = (match[1] ?? '').toLowerCase();
  let body = match[2] ?? '';
  if (name === 'color') {
    const space = /^([a-z0-9-]+)\s+/i.exec(body);
    if (space === null) throw new Error(`parseCssColor: no colour space in ${JSON.stringify(text)}`);
    name = (space[1] ?? '').toLowerCase();
    body = body.slice(space[0].length);
  }
  if (name === 'rgba') name = 'rgb';
  const num = (token: string): number => {
    const t = token.trim();
    if (t.toLowerCase() === 'none') return NaN;
    const value = Number(t.endsWith('%') ? t.slice(0, -1) : t);
    if (!Number.isFinite(value)) throw new Error(`parseCssColor: ${JSON.stringify(t)} in ${JSON.stringify(text)} is not a number`);
    return value;
  };
  let parts: string[];
  let alphaText: string | undefined;
  if (body.includes(',')) {
    parts = body.split(',');
    if (parts.length === 4) alphaText = parts.pop();
  } else {
    const [main, alpha] = body.split('/');
    parts = (main ?? '').trim().split(/\s+/);
    alphaText = alpha;
  }
  let alpha = 1;
  if (alphaText !== undefined) {
    alpha = num(alphaText);
    if (alphaText.trim().endsWith('%')) alpha /= 100;
  }
  return { space: name, coords: parts.map(num), alpha };
}
