/**
 * `<kinema-player>`: a custom element that plays a Kinema program on a canvas of its own, and
 * `mountPlayer(container, options)`, the same as one call. Defining the element is explicit
 * ({@link defineKinemaPlayer}); the `@kinema/webgl/element` entry point defines it on import.
 *
 * A program is a module in the playground's program format: its default export is
 * `(stage: Stage) => Player | RunHandle | void` (or a promise of one), and an optional
 * `export const fps` sets the stage time's frames per second (default 30). The element loads it
 * from, in this order of precedence:
 * - the `program` property (a function or a module object: for programs bundled with the page);
 * - `src="…/program.js"`: a module URL, resolved against the document;
 * - `example="<slug>"`: `<examples><slug>.js`, with `examples` a base URL (the built playground
 *   writes every gallery example there as `examples/<slug>.js`);
 * - inline: a child `<script type="text/kinema">` holding the module's text, else the element's own
 *   text content, run as a `blob:` module (bare imports resolve through the page's import map;
 *   relative imports have no base there).
 *
 * Laws the element keeps:
 * - **Independent:** each element has its own canvas, `Stage` (renderer, frame loop, time) and
 *   player; nothing is shared between two elements but the program modules' own module state.
 * - **Releases on removal:** `disconnectedCallback` disposes the player and any run handle, the
 *   stage (loop and renderer), loses the WebGL context (`forceContextLoss`) and removes every
 *   listener it added (player events, controls); after removal no frame action runs.
 *   Adding the element again loads the program afresh on a new canvas.
 * - **Never throws uncaught:** a program that fails to load, to build, or in a later frame shows
 *   its message inside the element and fires an `error` event (`CustomEvent<{ error: Error }>`);
 *   a frame that throws pauses the player.
 * - **Reduced motion:** under `prefers-reduced-motion: reduce` it never autoplays and the stage's
 *   time plays the program's reduced form: the stream's own (`onReducedMotion` in core) if it has
 *   one, else a still frame: the `frame` attribute's frame when given, else the end state of a
 *   finite run (frame 0 of an infinite one). Play in the controls plays that reduced form.
 *
 * Attributes: `src`, `example`, `examples`, `autoplay`, `loop`, `frame`, `speed`, `controls`,
 * `width`, `height` (CSS pixels, default 640 × 400). Changing `frame`, `speed`, `loop` or
 * `controls` acts on the live player; changing `src`, `example`, `examples`, `width` or `height`
 * loads the program again. Events: `ready` (`CustomEvent<{ player }>`: the first frame is drawn),
 * `error`.
 * @module
 */
import { reducedMotionFrames, type Action, type Frames, type RunHandle } from '@kinema/core';
import type { FrameTime, Player, Stage } from './types.js';
import { show } from './errors.js';
import { createStage } from './stage.js';

/** What a program's default export is: it builds on the stage and returns what it ran. */
export type KinemaProgram = (stage: Stage) => Player | RunHandle | void | Promise<Player | RunHandle | void>;

/** A program module as `import()` gives it: a default program and an optional `fps`. */
export interface KinemaProgramModule {
  readonly default: KinemaProgram;
  readonly fps?: number;
}

/** Options of {@link mountPlayer}: the element's attributes, plus `code` and `program`. */
export interface MountPlayerOptions {
  /** A program module's URL (the `src` attribute). */
  readonly src?: string;
  /** A gallery example's slug (the `example` attribute), resolved against `examples`. */
  readonly example?: string;
  /** The base URL of the gallery's `<slug>.js` modules (the `examples` attribute). */
  readonly examples?: string;
  /** An inline program: the text of a JS module (placed in a `<script type="text/kinema">`). */
  readonly code?: string;
  /** A program function or module object, e.g. one a bundler imported (the `program` property). */
  readonly program?: KinemaProgram | KinemaProgramModule;
  /** Start playing once loaded (not under reduced motion). Default false. */
  readonly autoplay?: boolean;
  /** Wrap at the end of a finite run. Default false (hold the last frame). */
  readonly loop?: boolean;
  /** The frame shown first (and the still frame under reduced motion). Default 0. */
  readonly frame?: number;
  /** Playback speed, negative plays backwards. Default 1. */
  readonly speed?: number;
  /** Show the play/pause button and scrubber. Default false. */
  readonly controls?: boolean;
  /** Width in CSS pixels. Default 640. */
  readonly width?: number;
  /** Height in CSS pixels. Default 400. */
  readonly height?: number;
}

/** The `<kinema-player>` element. */
export interface KinemaPlayerElement extends HTMLElement {
  /** A program given directly (takes precedence over `src`, `example` and inline text); setting it reloads. */
  program: KinemaProgram | KinemaProgramModule | null;
  /** The live program's player, or `null` (loading, failed, nothing returned, or removed). */
  readonly player: Player | null;
  /** The live program's stage, or `null`. */
  readonly stage: Stage | null;
  /** The latest load or run error, or `null`. */
  readonly error: Error | null;
  /** Settles when the current load has drawn its first frame (with its player) or failed (with its error). */
  readonly ready: Promise<Player | null>;
  /** Loads the program again (e.g. after its inline text changed). */
  reload(): void;
}

/** The class {@link defineKinemaPlayer} registers. */
export interface KinemaPlayerConstructor {
  new (): KinemaPlayerElement;
  readonly observedAttributes: readonly string[];
}

/** Where core's `onReducedMotion` keeps a stream's reduced form on its frames (`Symbol.for`, so shared). */
const REDUCED_KEY = Symbol.for('kinema.reducedMotion');
const DEFAULT_WIDTH = 640;
const DEFAULT_HEIGHT = 400;
const SLUG = /^[A-Za-z0-9][A-Za-z0-9_-]*$/;
const REDUCE = '(prefers-reduced-motion: reduce)';
const RELOADING = ['src', 'example', 'examples', 'width', 'height'];
const OBSERVED = [...RELOADING, 'frame', 'speed', 'loop', 'controls', 'autoplay'];

const STYLE = `
:host { display: inline-block; position: relative; vertical-align: top; background: #0d1117; color: #e6edf3; font: 13px/1.4 system-ui, sans-serif; }
:host([hidden]) { display: none; }
canvas { display: block; }
.error { position: absolute; inset: 0; margin: 0; padding: 12px; overflow: auto; color: #ffb4a9; background: rgba(13, 17, 23, 0.92); font: 12px/1.4 ui-monospace, monospace; white-space: pre-wrap; }
.controls { display: flex; align-items: center; gap: 8px; padding: 4px 8px; background: #161b22; }
.controls[hidden], .error[hidden] { display: none; }
button { font: inherit; min-width: 2.2em; color: inherit; background: #21262d; border: 1px solid #30363d; border-radius: 4px; cursor: pointer; }
input[type=range] { flex: 1; min-width: 0; }
output { min-width: 4em; text-align: right; font-variant-numeric: tabular-nums; }
`;

function isPlayer(x: unknown): x is Player {
  return typeof x === 'object' && x !== null && typeof (x as Player).seek === 'function' && typeof (x as Player).play === 'function' && typeof (x as Player).length === 'number';
}

function isRunHandle(x: unknown): x is RunHandle {
  return typeof x === 'object' && x !== null && typeof (x as RunHandle).stop === 'function';
}

function asError(e: unknown): Error {
  return e instanceof Error ? e : new Error(typeof e === 'string' ? e : show(e));
}

/** A finite attribute number, or `fallback` when absent; a bad value is a RangeError naming the attribute. */
function numberAttr(el: HTMLElement, name: string, fallback: number, positive: boolean): number {
  const text = el.getAttribute(name);
  if (text === null || text.trim() === '') return fallback;
  const v = Number(text);
  if (!Number.isFinite(v) || (positive && v <= 0)) {
    throw new RangeError(`<kinema-player>: ${name} must be a ${positive ? 'positive' : 'finite'} number, got ${show(text)}`);
  }
  return v;
}

/** Reads what `import()` of a program gave (or what the `program` property holds) as a module. */
function programModule(value: unknown, from: string): KinemaProgramModule {
  if (typeof value === 'function') return { default: value as KinemaProgram };
  const mod = value as Partial<KinemaProgramModule> | null;
  if (typeof mod !== 'object' || mod === null || typeof mod.default !== 'function') {
    throw new TypeError(`<kinema-player>: ${from} must export a default function (stage) => Player | RunHandle | void, got ${show(mod === null || typeof mod !== 'object' ? mod : mod.default)}`);
  }
  const fps = mod.fps ?? 30;
  if (typeof fps !== 'number' || !Number.isFinite(fps) || fps <= 0) throw new RangeError(`<kinema-player>: ${from}'s fps must be a positive number, got ${show(fps)}`);
  return { default: mod.default, fps };
}

const classes = new Map<string, KinemaPlayerConstructor>();

/**
 * Registers `<kinema-player>` (or the element `name`) with `customElements` and returns its class.
 * Calling it again with the same name returns the registered class. Throws a `TypeError` where
 * there is no `customElements` (Node), or when `name` is taken by another element.
 * @example
 * defineKinemaPlayer(); // then <kinema-player src="./spin.js" autoplay loop></kinema-player> plays
 */
export function defineKinemaPlayer(name = 'kinema-player'): KinemaPlayerConstructor {
  const fn = 'defineKinemaPlayer';
  if (typeof customElements === 'undefined' || typeof HTMLElement === 'undefined') {
    throw new TypeError(`${fn}: custom elements need a browser (there is no customElements here)`);
  }
  if (typeof name !== 'string' || !/^[a-z][a-z0-9._]*-[a-z0-9._-]*$/.test(name)) throw new TypeError(`${fn}: name must be a custom element name with a hyphen, got ${show(name)}`);
  const mine = classes.get(name);
  if (mine) return mine;
  const existing = customElements.get(name);
  if (existing) throw new TypeError(`${fn}: ${show(name)} is already defined by another element`);
  const cls = makeClass();
  customElements.define(name, cls);
  classes.set(name, cls);
  return cls;
}

/**
 * Creates a `<kinema-player>` with `options`, appends it to `container` and returns it; it plays
 * once loaded (`element.ready`). Defines the element first if needed. Remove the element (or
 * call `element.remove()`) to release it.
 * @example
 * const el = mountPlayer(document.body, { src: './spin.js', autoplay: true, loop: true, controls: true });
 * el.ready.then((player) => player?.frame); // 0
 */
export function mountPlayer(container: Element, options: MountPlayerOptions = {}): KinemaPlayerElement {
  const fn = 'mountPlayer';
  if (typeof Element === 'undefined' || !(container instanceof Element)) throw new TypeError(`${fn}: container must be a DOM element, got ${show(container)}`);
  if (typeof options !== 'object' || options === null) throw new TypeError(`${fn}: options must be an object, got ${show(options)}`);
  const checkNum = (key: 'frame' | 'speed' | 'width' | 'height', positive: boolean): void => {
    const v = options[key];
    if (v !== undefined && (typeof v !== 'number' || !Number.isFinite(v) || (positive && v <= 0) || (key === 'frame' && v < 0))) {
      throw new RangeError(`${fn}: ${key} must be a ${positive ? 'positive' : key === 'frame' ? 'non-negative' : 'finite'} number, got ${show(v)}`);
    }
  };
  checkNum('frame', false);
  checkNum('speed', false);
  checkNum('width', true);
  checkNum('height', true);
  for (const key of ['src', 'example', 'examples', 'code'] as const) {
    const v = options[key];
    if (v !== undefined && typeof v !== 'string') throw new TypeError(`${fn}: ${key} must be a string, got ${show(v)}`);
  }
  const p = options.program;
  if (p !== undefined && typeof p !== 'function' && (typeof p !== 'object' || p === null || typeof p.default !== 'function')) {
    throw new TypeError(`${fn}: program must be a function or a module with a default function, got ${show(p)}`);
  }
  defineKinemaPlayer();
  const el = document.createElement('kinema-player') as KinemaPlayerElement;
  for (const key of ['src', 'example', 'examples'] as const) {
    const v = options[key];
    if (v !== undefined) el.setAttribute(key, v);
  }
  for (const key of ['frame', 'speed', 'width', 'height'] as const) {
    const v = options[key];
    if (v !== undefined) el.setAttribute(key, String(v));
  }
  for (const key of ['autoplay', 'loop', 'controls'] as const) {
    if (options[key] === true) el.setAttribute(key, '');
  }
  if (options.code !== undefined) {
    const script = document.createElement('script');
    script.type = 'text/kinema';
    script.textContent = options.code;
    el.append(script);
  }
  if (p !== undefined) el.program = p;
  container.append(el);
  return el;
}

/** What one successful load keeps, all of it released by `release`. */
interface Mounted {
  readonly stage: Stage;
  readonly canvas: HTMLCanvasElement;
  readonly player: Player | null;
  readonly handle: RunHandle | null;
  readonly cleanup: (() => void)[];
}

function makeClass(): KinemaPlayerConstructor {
  return class KinemaPlayer extends HTMLElement implements KinemaPlayerElement {
    static readonly observedAttributes: readonly string[] = OBSERVED;

    #root: ShadowRoot;
    #view: HTMLDivElement;
    #errorEl: HTMLPreElement;
    #controls: HTMLDivElement;
    #playBtn: HTMLButtonElement;
    #scrub: HTMLInputElement;
    #readout: HTMLOutputElement;
    #program: KinemaProgram | KinemaProgramModule | null = null;
    #mounted: Mounted | null = null;
    #error: Error | null = null;
    /** Bumped by every load and every removal: a load whose token is stale gives up. */
    #token = 0;
    #reloadQueued = false;
    #ready: Promise<Player | null> = Promise.resolve(null);

    constructor() {
      super();
      this.#root = this.attachShadow({ mode: 'open' });
      const style = document.createElement('style');
      style.textContent = STYLE;
      this.#view = document.createElement('div');
      this.#view.setAttribute('part', 'view');
      this.#errorEl = document.createElement('pre');
      this.#errorEl.className = 'error';
      this.#errorEl.setAttribute('part', 'error');
      this.#errorEl.setAttribute('role', 'alert');
      this.#errorEl.hidden = true;
      this.#controls = document.createElement('div');
      this.#controls.className = 'controls';
      this.#controls.setAttribute('part', 'controls');
      this.#playBtn = document.createElement('button');
      this.#playBtn.type = 'button';
      this.#playBtn.setAttribute('part', 'play');
      this.#scrub = document.createElement('input');
      this.#scrub.type = 'range';
      this.#scrub.min = '0';
      this.#scrub.step = '1';
      this.#scrub.setAttribute('part', 'scrubber');
      this.#scrub.setAttribute('aria-label', 'Frame');
      this.#readout = document.createElement('output');
      this.#readout.setAttribute('part', 'readout');
      this.#controls.append(this.#playBtn, this.#scrub, this.#readout);
      this.#controls.hidden = true;
      this.#root.append(style, this.#view, this.#errorEl, this.#controls);
      this.#renderControls();
    }

    get program(): KinemaProgram | KinemaProgramModule | null {
      return this.#program;
    }
    set program(p: KinemaProgram | KinemaProgramModule | null) {
      this.#program = p;
      if (this.isConnected) this.#queueReload();
    }
    get player(): Player | null {
      return this.#mounted?.player ?? null;
    }
    get stage(): Stage | null {
      return this.#mounted?.stage ?? null;
    }
    get error(): Error | null {
      return this.#error;
    }
    get ready(): Promise<Player | null> {
      return this.#ready;
    }

    connectedCallback(): void {
      this.#queueReload();
    }

    disconnectedCallback(): void {
      this.#token++;
      this.#reloadQueued = false;
      this.#release();
    }

    attributeChangedCallback(name: string, old: string | null, value: string | null): void {
      if (old === value || !this.isConnected) return;
      if (RELOADING.includes(name)) {
        this.#queueReload();
        return;
      }
      const p = this.#mounted?.player ?? null;
      try {
        if (name === 'controls') this.#renderControls();
        else if (!p) return;
        else if (name === 'frame') {
          const k = numberAttr(this, 'frame', 0, false);
          if (p.length > 0) p.seek(clampFrame(k, p.length));
        } else if (name === 'speed') p.speed = numberAttr(this, 'speed', 1, false);
        else if (name === 'loop') p.repeat = this.hasAttribute('loop');
        else if (name === 'autoplay' && value !== null && !p.reducedMotion) p.play();
      } catch (e) {
        this.#fail(asError(e));
      }
    }

    reload(): void {
      if (this.isConnected) this.#queueReload();
    }

    /** Several attribute changes in one task make one load. */
    #queueReload(): void {
      const token = ++this.#token;
      let settle: (p: Player | null) => void = () => {};
      let reject: (e: Error) => void = () => {};
      this.#ready = new Promise<Player | null>((ok, fail) => {
        settle = ok;
        reject = fail;
      });
      // Unobserved, a failed load must not surface as an unhandled rejection.
      this.#ready.catch(() => {});
      this.#reloadQueued = true;
      queueMicrotask(() => {
        if (token !== this.#token || !this.#reloadQueued) return;
        this.#reloadQueued = false;
        this.#load(token).then(settle, reject);
      });
    }

    /** Where the program comes from, as a module loader and a name for messages. */
    #source(): { readonly from: string; readonly load: () => Promise<unknown>; readonly revoke?: () => void } {
      if (this.#program) {
        const p = this.#program;
        return { from: 'the program property', load: () => Promise.resolve(p) };
      }
      const src = this.getAttribute('src');
      if (src !== null && src.trim() !== '') {
        const url = new URL(src, document.baseURI).href;
        return { from: `src ${show(src)}`, load: () => import(/* @vite-ignore */ url) as Promise<unknown> };
      }
      const slug = this.getAttribute('example');
      if (slug !== null && slug.trim() !== '') {
        if (!SLUG.test(slug)) throw new TypeError(`<kinema-player>: example must be a slug (letters, digits, - and _), got ${show(slug)}`);
        const base = this.getAttribute('examples');
        if (base === null || base.trim() === '') throw new TypeError(`<kinema-player>: example ${show(slug)} needs an examples base URL (the examples attribute), got ${show(base)}`);
        const url = new URL(`${slug}.js`, new URL(base.endsWith('/') ? base : `${base}/`, document.baseURI)).href;
        return { from: `example ${show(slug)}`, load: () => import(/* @vite-ignore */ url) as Promise<unknown> };
      }
      const script = this.querySelector(':scope > script[type="text/kinema"]');
      const code = script ? script.textContent : this.textContent;
      if (code === null || code.trim() === '') throw new TypeError('<kinema-player>: no program: give src, example, the program property or an inline <script type="text/kinema"> module');
      const url = URL.createObjectURL(new Blob([code], { type: 'text/javascript' }));
      return { from: 'the inline program', load: () => import(/* @vite-ignore */ url) as Promise<unknown>, revoke: () => URL.revokeObjectURL(url) };
    }

    async #load(token: number): Promise<Player | null> {
      this.#release();
      this.#error = null;
      this.#errorEl.hidden = true;
      this.#errorEl.textContent = '';
      let stage: Stage | null = null;
      let result: unknown;
      try {
        const width = numberAttr(this, 'width', DEFAULT_WIDTH, true);
        const height = numberAttr(this, 'height', DEFAULT_HEIGHT, true);
        const frame = numberAttr(this, 'frame', 0, false);
        if (frame < 0) throw new RangeError(`<kinema-player>: frame must be >= 0, got ${show(frame)}`);
        const speed = numberAttr(this, 'speed', 1, false);
        const source = this.#source();
        let loaded: unknown;
        try {
          loaded = await source.load();
        } catch (e) {
          throw new Error(`<kinema-player>: ${source.from} failed to load: ${asError(e).message}`, { cause: e });
        } finally {
          source.revoke?.();
        }
        if (token !== this.#token) return null;
        const mod = programModule(loaded, source.from);
        const media = typeof matchMedia === 'function' ? matchMedia(REDUCE) : null;
        const reduced = media?.matches === true;
        const canvas = document.createElement('canvas');
        canvas.width = width;
        canvas.height = height;
        canvas.style.width = `${width}px`;
        canvas.style.height = `${height}px`;
        canvas.setAttribute('part', 'canvas');
        stage = createStage(canvas, {
          width,
          height,
          pixelRatio: Math.min(typeof devicePixelRatio === 'number' && devicePixelRatio > 0 ? devicePixelRatio : 1, 2),
          time: {
            fps: mod.fps ?? 30,
            autoplay: false,
            repeat: this.hasAttribute('loop'),
            speed,
            reducedMotion: reduced,
            ...(reduced && this.hasAttribute('frame') ? { reducedMotionFrame: Math.floor(frame) } : {}),
          },
        });
        const programStage = this.#guardedStage(stage, token);
        try {
          result = await mod.default(programStage);
        } catch (e) {
          throw new Error(`<kinema-player>: ${source.from} failed while building: ${asError(e).message}`, { cause: e });
        }
        if (token !== this.#token) {
          releaseAll(stage, result);
          return null;
        }
        const player = isPlayer(result) ? result : stage.player;
        const mounted: Mounted = { stage, canvas, player, handle: isRunHandle(result) && result !== player ? result : null, cleanup: [] };
        this.#mounted = mounted;
        stage = null; // owned by `mounted` from here
        this.#view.replaceChildren(canvas);
        if (player) {
          if (player.length > 0 && !player.reducedMotion) player.seek(clampFrame(frame, player.length));
          else player.render();
          mounted.cleanup.push(player.on('frame', () => this.#renderControls()), player.on('end', () => this.#renderControls()));
          if (this.hasAttribute('autoplay') && !reduced) player.play();
        } else {
          mounted.stage.render();
        }
        this.#wireControls(mounted);
        this.#renderControls();
        this.dispatchEvent(new CustomEvent('ready', { detail: { player } }));
        return player;
      } catch (e) {
        if (stage) releaseAll(stage, result);
        if (token !== this.#token) return null;
        const error = asError(e);
        this.#fail(error);
        throw error;
      }
    }

    /** The stage as the program sees it: its time runs every frame action inside a guard. */
    #guardedStage(stage: Stage, token: number): Stage {
      const guard = (e: unknown): void => {
        if (token !== this.#token) return;
        this.#mounted?.player?.pause();
        this.#fail(new Error(`<kinema-player>: a frame of the program threw: ${asError(e).message}`, { cause: e }));
      };
      const guarded = (actions: Frames<Action>): Frames<Action> => ({
        length: actions.length,
        at(i) {
          const action = actions.at(i);
          return () => {
            try {
              action();
            } catch (e) {
              guard(e);
            }
          };
        },
      });
      const time: FrameTime = {
        start(actions) {
          const frames = guarded(actions);
          // The stream's own reduced form (core's onReducedMotion) travels on its frames under
          // core's registry key; the guarded frames carry it on, guarded too.
          const own = reducedMotionFrames(actions);
          if (own) Object.defineProperty(frames, REDUCED_KEY, { value: () => guarded(own) });
          return stage.time.start(frames);
        },
      };
      return new Proxy(stage, { get: (target, key) => (key === 'time' ? time : Reflect.get(target, key)) });
    }

    #wireControls(m: Mounted): void {
      const onPlay = (): void => {
        const p = m.player;
        if (!p) return;
        if (p.playing) p.pause();
        else p.play();
        this.#renderControls();
      };
      const onScrub = (): void => {
        const p = m.player;
        if (!p) return;
        p.pause();
        p.seek(Number(this.#scrub.value));
        this.#renderControls();
      };
      this.#playBtn.addEventListener('click', onPlay);
      this.#scrub.addEventListener('input', onScrub);
      m.cleanup.push(
        () => this.#playBtn.removeEventListener('click', onPlay),
        () => this.#scrub.removeEventListener('input', onScrub),
      );
    }

    #renderControls(): void {
      this.#controls.hidden = !this.hasAttribute('controls');
      const p = this.#mounted?.player ?? null;
      this.#playBtn.disabled = p === null;
      this.#playBtn.textContent = p?.playing ? '❚❚' : '▶';
      this.#playBtn.setAttribute('aria-label', p?.playing ? 'Pause' : 'Play');
      const finite = p !== null && p.length !== Infinity && p.length > 0;
      this.#scrub.hidden = !finite;
      this.#scrub.disabled = !finite;
      if (finite) {
        this.#scrub.max = String(p.length - 1);
        this.#scrub.value = String(p.frame);
      }
      this.#readout.textContent = p ? (finite ? `${p.frame} / ${p.length - 1}` : String(p.frame)) : '';
    }

    #fail(error: Error): void {
      this.#error = error;
      this.#errorEl.textContent = error.message;
      this.#errorEl.hidden = false;
      this.#renderControls();
      this.dispatchEvent(new CustomEvent('error', { detail: { error } }));
    }

    /** Disposes everything the live program holds: player, run handle, stage, WebGL context, listeners. */
    #release(): void {
      const m = this.#mounted;
      this.#mounted = null;
      if (m) {
        for (const c of m.cleanup) c();
        releaseAll(m.stage, m.handle);
        m.canvas.remove();
      }
      this.#renderControls();
    }
  };
}

function clampFrame(k: number, length: number): number {
  const f = Math.max(0, Math.floor(k));
  return length === Infinity ? f : Math.min(f, length - 1);
}

/** Stops a program's run handle, disposes its stage and loses its WebGL context; never throws. */
function releaseAll(stage: Stage, handle: unknown): void {
  try {
    if (isRunHandle(handle) && !isPlayer(handle)) handle.stop();
  } catch {
    // A program's handle failing to stop must not keep the rest from being released.
  }
  try {
    stage.dispose();
    stage.renderer.forceContextLoss();
  } catch {
    // Same: the context is released as far as the renderer lets us.
  }
}
