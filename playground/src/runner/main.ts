/**
 * The runner: owns the canvas and runs programs. Inside the editor it is a sandboxed iframe
 * (`sandbox="allow-scripts"`, an opaque origin: no access to the editor's DOM or storage) driven by
 * postMessage; opened directly (`runner.html?example=<slug>&frame=<k>`) it renders that frame.
 *
 * A new program is built on a fresh canvas and stage; only when its module ran, its default
 * function returned and its first frame drew does it replace the live one, so a broken edit
 * leaves the last good program playing.
 * @module
 */
import * as core from '@kinema/core';
import * as webgl from '@kinema/webgl';
import type { Action, Base, Frames, RunHandle, Stream } from '@kinema/core';
import type { FrameTime, Player, Stage } from '@kinema/webgl';
import * as THREE from 'three';
import * as teapot from 'three/addons/geometries/TeapotGeometry.js';
import { exampleBySlug } from '../shared/examples.js';
import { decodeSharedProgram } from '../shared/share-code.js';
import { LIMITS, TAG, isProtocolMessage, type FromRunnerBody, type LoadCommand, type LoadStep, type PlotData, type ProgramError, type ToRunner, type TransportState } from '../shared/protocol.js';
import { ProgramFailure, evaluate, messageOf, setLoopLimit, toProgramError, transpile } from './evaluate.js';
import { beginExport, drawingBufferPixels, dropExport, endExport, exportFrame, exporting, showAtSize } from './export-frames.js';
import { recordingCore, timelineOf } from './describe.js';
import { Overlays } from './overlays.js';
import { samplePlot } from './plots.js';
import { Scope, currentScope, installScopes, native, setCurrentScope } from './scope.js';

installScopes();

/** Canvas size in CSS pixels (pixel ratio 1: deterministic screenshots). */
export const WIDTH = 640;
export const HEIGHT = 400;

const embedded = window.parent !== window;
const urlParams = new URLSearchParams(location.search);
const urlHash = new URLSearchParams(location.hash.slice(1));
/**
 * A runner given its program in its URL (`?example=<slug>` or a share link's `#code=…`) plays it
 * on its own, framed or not (embedding); only a framed runner without one waits for the editor.
 */
const standalone = !embedded || urlParams.has('example') || urlHash.has('code');
/**
 * A standalone runner fits its canvas to the window (drawing buffer included): framed (an embed),
 * or top-level without `frame=` (a page to watch), or with `fit=1`. Top-level with `frame=<k>` it
 * keeps the deterministic 640 × 400 of screenshots; `fit=0` keeps that size anywhere, and
 * `width=`/`height=` (a frame drawn at an export's size) turn fitting off.
 */
const fitParam = urlParams.get('fit');
const fitBuffer =
  standalone && fitParam !== '0' && !urlParams.has('width') && !urlParams.has('height') && (fitParam === '1' || embedded || !(urlParams.has('frame') || urlHash.has('frame')));
let stageWidth = fitBuffer ? Math.max(1, window.innerWidth) : WIDTH;
let stageHeight = fitBuffer ? Math.max(1, window.innerHeight) : HEIGHT;
if (fitBuffer) document.documentElement.classList.add('fit');
const stageEl = document.getElementById('stage') as HTMLDivElement;
/**
 * Reduced motion (as `<kinema-player>` honours it): a standalone runner (an embed, or a page to
 * watch) under `prefers-reduced-motion: reduce` does not autoplay, and its stage time plays the
 * program's own reduced form (core's `onReducedMotion`) if it has one, else a still frame (the
 * `frame=` given, else the end of a finite run, frame 0 of an infinite one); a Play button over
 * the canvas starts it. The editor's runner opts out: its transport is motion the user asked for.
 */
const reducedMotion = standalone && typeof window.matchMedia === 'function' && window.matchMedia('(prefers-reduced-motion: reduce)').matches;
/** A standalone runner's `frame=<k>` (the still frame under reduced motion), or `null`. */
const standaloneFrame = ((): number | null => {
  const text = urlHash.get('frame') ?? urlParams.get('frame');
  const k = Number(text ?? 'NaN');
  return standalone && text !== null && Number.isFinite(k) && k >= 0 ? Math.min(Math.floor(k), Number.MAX_SAFE_INTEGER) : null;
})();
/** Where core's `onReducedMotion` keeps a stream's reduced form on its frames (`Symbol.for`, so shared). */
const REDUCED_KEY = Symbol.for('kinema.reducedMotion');

/** The channel to the editor, handed over once by its `connect` message. */
let port: MessagePort | null = null;
// Captured before any program runs: a program that patches MessagePort cannot see our reports.
const nativePost = MessagePort.prototype.postMessage as (this: MessagePort, message: unknown, transfer: Transferable[]) => void;

function post(body: FromRunnerBody, transfer: Transferable[] = []): void {
  if (port) nativePost.call(port, { ...body, kinema: TAG }, transfer);
}

/** `text` cut to `max` characters. */
function clip(text: string, max: number = LIMITS.line): string {
  return text.length > max ? `${text.slice(0, max - 1)}…` : text;
}

/** The last {@link LIMITS.printLines} of `lines`, each clipped, with a note of what was left out. */
function clipLines(lines: readonly string[]): string[] {
  const keep = LIMITS.printLines - 1;
  const start = Math.max(0, lines.length - keep);
  const out: string[] = start > 0 ? [`… ${start} earlier lines not shown`] : [];
  for (let i = start; i < lines.length; i++) out.push(clip(lines[i] as string));
  return out;
}

/** A program error with its message within the protocol's limit. */
function clipError(e: ProgramError): ProgramError {
  return { ...e, message: clip(e.message) };
}

interface PlotRequest {
  readonly name: string;
  readonly stream: Stream<unknown>;
  readonly base: Base | undefined;
}

interface Live {
  readonly id: number;
  readonly token: object;
  readonly stage: Stage;
  readonly canvas: HTMLCanvasElement;
  readonly player: Player | null;
  readonly handle: RunHandle | null;
  readonly plots: PlotRequest[];
  readonly runBase: () => Base | null;
  readonly unsubscribe: (() => void)[];
  /** Timers and listeners the program registered. */
  readonly scope: Scope;
  /** The camera the program shows (an export refits it to the export size). */
  readonly camera: THREE.Camera | undefined;
  /** Motion trail and onion skin of the objects the program moves (when it shows a scene and plays a run). */
  readonly overlays: Overlays | null;
}

/** The overlays asked for by the editor; kept across loads. */
let overlayState = { trail: false, onion: false, window: 600 };

let live: Live | null = null;

/**
 * Print lines are batched and throttled: at most one `print` report every
 * {@link PRINT_INTERVAL_MS}, with the latest {@link LIMITS.printLines} lines; lines printed in
 * between beyond that are counted, not kept (a program printing 10^4 lines a frame costs the
 * editor one small message per interval).
 */
const PRINT_INTERVAL_MS = 100;
let printQueue: string[] = [];
let printDropped = 0;
let printReset = false;
let printScheduled = false;
let lastPrint = -Infinity;
function queuePrint(lines: readonly string[], reset: boolean): void {
  if (reset) {
    printQueue = [];
    printDropped = 0;
    printReset = true;
  }
  const keep = LIMITS.printLines - 1;
  const start = Math.max(0, lines.length - keep);
  printDropped += start;
  for (let i = start; i < lines.length; i++) printQueue.push(lines[i] as string);
  // Trimmed when twice the limit: amortised O(1) per line.
  if (printQueue.length > 2 * keep) {
    printDropped += printQueue.length - keep;
    printQueue = printQueue.slice(printQueue.length - keep);
  }
  if (printScheduled) return;
  printScheduled = true;
  native.setTimeout(flushPrint, Math.max(0, lastPrint + PRINT_INTERVAL_MS - performance.now()));
}
function flushPrint(): void {
  printScheduled = false;
  lastPrint = performance.now();
  const start = Math.max(0, printQueue.length - (LIMITS.printLines - 1));
  const dropped = printDropped + start;
  const lines: string[] = dropped > 0 ? [`… ${dropped} lines not shown (output is limited to ${LIMITS.printLines} lines every ${PRINT_INTERVAL_MS} ms)`] : [];
  for (let i = start; i < printQueue.length; i++) lines.push(clip(printQueue[i] as string));
  const r = printReset;
  printQueue = [];
  printDropped = 0;
  printReset = false;
  post({ type: 'print', lines, reset: r });
}

/** While a program builds: reports that it is still working (see `load`). */
let signOfLife: (() => void) | null = null;

/** While a program builds, its console output is kept with its print lines. */
let buildSink: ((line: string) => void) | null = null;

// Console output of programs goes to the output panel too.
for (const level of ['log', 'info', 'warn', 'error'] as const) {
  const original = console[level].bind(console);
  console[level] = (...args: unknown[]) => {
    original(...args);
    const text = args.map((a) => (typeof a === 'string' ? a : a instanceof Error ? messageOf(a) : safeString(a))).join(' ');
    const line = level === 'log' || level === 'info' ? text : `${level}: ${text}`;
    signOfLife?.();
    if (buildSink) buildSink(line);
    else queuePrint([line], false);
  };
}

function safeString(v: unknown): string {
  try {
    const s = JSON.stringify(v);
    return s === undefined ? String(v) : s;
  } catch {
    return String(v);
  }
}

function isPlayer(x: unknown): x is Player {
  return (
    typeof x === 'object' &&
    x !== null &&
    typeof (x as Player).seek === 'function' &&
    typeof (x as Player).play === 'function' &&
    typeof (x as Player).length === 'number'
  );
}

function isRunHandle(x: unknown): x is RunHandle {
  return typeof x === 'object' && x !== null && typeof (x as RunHandle).stop === 'function';
}

/** A frame index as the protocol has it: a non-negative safe integer (a program's player may say anything). */
function frameOf(x: unknown): number {
  return typeof x === 'number' && Number.isSafeInteger(x) && x >= 0 ? x : 0;
}
function finiteOr(x: unknown, fallback: number): number {
  return typeof x === 'number' && Number.isFinite(x) ? x : fallback;
}

function transportState(): TransportState {
  const p = live?.player ?? null;
  if (!p) return { frame: 0, length: 1, fps: 30, time: 0, playing: false, speed: 1, repeat: false, hasPlayer: false };
  const length: unknown = p.length;
  const fps: unknown = p.fps;
  return {
    frame: frameOf(p.frame),
    length: typeof length === 'number' && length >= 0 ? length : 0,
    fps: typeof fps === 'number' && Number.isFinite(fps) && fps > 0 ? fps : 30,
    time: finiteOr(p.time, 0),
    playing: p.playing === true,
    speed: finiteOr(p.speed, 1),
    repeat: p.repeat === true,
    hasPlayer: true,
  };
}

let stateScheduled = false;
function reportState(): void {
  // An export seeks frame after frame: the editor keeps the state it had (its transport, and the
  // frame a restart would bring back) until export-end puts the program back and reports.
  if (stateScheduled || exporting()) return;
  stateScheduled = true;
  queueMicrotask(() => {
    stateScheduled = false;
    post({ type: 'state', state: transportState() });
  });
}

function samplePlots(l: Live): void {
  const runBase = l.runBase();
  const out: PlotData[] = [];
  for (const p of l.plots) {
    const base = p.base ?? runBase;
    if (!base) {
      out.push({ name: p.name, length: 0, index: [], series: [], sameBase: false, note: 'not plotted: no base given and the program made no run' });
      continue;
    }
    try {
      out.push(clipPlot(samplePlot(p.name, p.stream, base, p.base === undefined || p.base === runBase)));
    } catch (err) {
      out.push({ name: clip(p.name), length: 0, index: [], series: [], sameBase: false, note: clip(`not plotted: ${messageOf(err)}`) });
    }
  }
  post({ type: 'plots', plots: out.slice(0, LIMITS.plots) });
}

/** A plot within the protocol's limits (names and notes clipped, at most {@link LIMITS.series} series). */
function clipPlot(p: PlotData): PlotData {
  const extra = p.series.length - LIMITS.series;
  const note = extra > 0 ? `${p.note ? `${p.note}; ` : ''}the first ${LIMITS.series} of ${p.series.length} components` : p.note;
  return {
    ...p,
    name: clip(p.name),
    series: p.series.slice(0, LIMITS.series).map((s) => ({ label: clip(s.label), values: s.values })),
    note: note === null ? null : clip(note),
  };
}

function disposeLive(l: Live): void {
  for (const u of l.unsubscribe) u();
  l.overlays?.dispose();
  l.scope.dispose();
  try {
    if (l.handle && l.handle !== l.player) l.handle.stop();
  } catch {
    // A program's own handle failing to stop must not keep the new program from running.
  }
  try {
    l.stage.dispose();
    l.stage.renderer.forceContextLoss();
  } catch {
    // Same: disposal errors of the old program are not the new program's problem.
  }
}

function afterTwoFrames(fn: () => void): void {
  native.requestAnimationFrame(() => native.requestAnimationFrame(fn));
}

function fail(id: number, error: ProgramError, output: readonly string[]): void {
  post({ type: 'loaded', id, ok: false, error: clipError(error), output: clipLines(output) });
  if (standalone) showFatal(`${error.line !== null ? `line ${error.line}: ` : ''}${error.message}`);
}

function showFatal(text: string): void {
  const el = document.createElement('div');
  el.id = 'fatal';
  el.textContent = text;
  stageEl.append(el);
  document.documentElement.dataset['error'] = 'true';
}

/** Builds the program of `cmd` on a fresh stage; swaps it in only if it builds and draws its first frame. */
function load(cmd: LoadCommand): boolean {
  const token = {};
  const output: string[] = [];
  const plots: PlotRequest[] = [];
  let runBase: Base | null = null;
  let candidate: Live | null = null;
  const isLive = (): boolean => live?.token === token;

  // Lines printed while building are kept until the program goes live (or fails).
  const print = (line: string): void => {
    signOfLife?.();
    if (isLive()) queuePrint([line], false);
    else if (!candidate) output.push(line);
  };
  const registerPlot = (name: string, stream: Stream<unknown>, base: Base | undefined): void => {
    signOfLife?.();
    if (typeof name !== 'string') throw new TypeError(`plot: name must be a string, got ${safeString(name)}`);
    if (typeof stream !== 'object' || stream === null || typeof stream.frames !== 'function') {
      throw new TypeError(`plot: stream must be a stream, got ${safeString(stream)}`);
    }
    if (base !== undefined && !Array.isArray(base)) throw new TypeError(`plot: base must be an array of numbers, got ${safeString(base)}`);
    const existing = plots.findIndex((p) => p.name === name);
    const prev = plots[existing];
    // The same registration again (e.g. from a frame action) changes nothing.
    if (prev && prev.stream === stream && prev.base === base) return;
    const req = { name, stream, base };
    if (existing >= 0) plots[existing] = req;
    else plots.push(req);
    if (isLive() && live) samplePlots(live);
  };
  // The timeline: the sequence of the latest run, and each Kinema call's place while building.
  let building = true;
  let evaluatedCode = '';
  let lastRun: { sequence: unknown; base: Base } | null = null;
  let runActions: Frames<Action> | null = null;
  const programCore = recordingCore({
    ...core,
    run: <H extends RunHandle>(sequence: core.Sequence<H>, base: Base): H => {
      const h = core.run(sequence, base);
      runBase = base;
      lastRun = { sequence, base };
      return h;
    },
  }, cmd.source, () => evaluatedCode, () => building);
  const modules = new Map<string, unknown>([
    ['@kinema/core', programCore],
    ['@kinema/webgl', webgl],
    ['three', THREE],
    ['three/addons/geometries/TeapotGeometry.js', teapot],
  ]);
  const plotGlobal = <A>(name: string, stream: Stream<A>, base?: Base): void => registerPlot(name, stream as Stream<unknown>, base);

  let stage: Stage | null = null;
  const shownForTests: { scene?: THREE.Scene; camera?: THREE.Camera } = {};
  let result: unknown;
  buildSink = (line) => output.push(line);
  // What the program registers while it builds belongs to it (and goes if it fails).
  const scope = new Scope();
  const outerScope = currentScope();
  setCurrentScope(scope);
  setLoopLimit(cmd.loopLimitMs > 0 ? cmd.loopLimitMs : null);
  // Each step is reported as it begins (delivered at once, though this task runs on), so the
  // editor's watchdog can tell the runner's own slow work from a program that hangs.
  let current: LoadStep = 'transpile';
  let lastSign = performance.now();
  const step = (s: LoadStep): void => {
    current = s;
    lastSign = performance.now();
    post({ type: 'progress', id: cmd.id, step: s });
  };
  // A program that prints or plots while it builds shows it is working, not hung: the step is
  // reported again (at most every 250 ms), which the watchdog counts as a sign of life.
  signOfLife = () => {
    const now = performance.now();
    if (now - lastSign < 250) return;
    lastSign = now;
    post({ type: 'progress', id: cmd.id, step: current });
  };
  try {
    step('transpile');
    const code = (evaluatedCode = transpile(cmd.source));
    step('module');
    const mod = evaluate(code, modules, plotGlobal);
    const fps = mod['fps'] ?? 30;
    if (typeof fps !== 'number' || !Number.isFinite(fps) || fps <= 0) {
      throw new ProgramFailure({ message: `export const fps must be a positive number, got ${safeString(fps)}`, phase: 'module', line: null, column: null });
    }
    const main = mod['default'];
    if (typeof main !== 'function') {
      throw new ProgramFailure({
        message: 'The program must export a default function: export default function (stage: Stage) { … }',
        phase: 'module',
        line: null,
        column: null,
      });
    }
    step('stage');
    const canvas = document.createElement('canvas');
    canvas.width = stageWidth;
    canvas.height = stageHeight;
    stage = webgl.createStage(canvas, {
      width: stageWidth,
      height: stageHeight,
      pixelRatio: 1,
      // reducedMotion: the editor's transport is user-initiated motion, and `frame=k` must show
      // frame k there (the stage's default would honour prefers-reduced-motion by showing the end);
      // a standalone runner honours it (see `reducedMotion`), holding `frame=k` when given.
      time: {
        fps,
        autoplay: false,
        repeat: cmd.repeat,
        speed: cmd.speed,
        hidden: 'pause',
        reducedMotion,
        ...(reducedMotion && standaloneFrame !== null ? { reducedMotionFrame: standaloneFrame } : {}),
      },
      print,
      plot: registerPlot,
    });
    // Test hook (tests/e2e): remember what the program shows; published on `window` once live.
    const showOnStage = stage.show.bind(stage);
    stage.show = (scene, camera) => {
      showOnStage(scene, camera);
      shownForTests.scene = scene;
      shownForTests.camera = camera;
    };
    // The program sees the stage through a view whose time wraps every frame action: an action
    // that throws after the program went live is reported with its line and pauses the player
    // (window.onerror would only see "Script error." for frames run by the bundled player).
    const realStage = stage;
    const guarded = (actions: Frames<Action>): Frames<Action> => ({
      length: actions.length,
      at(i) {
        const action = actions.at(i);
        return () => {
          try {
            action();
          } catch (err) {
            if (!isLive()) throw err;
            reportRuntimeError(err);
          }
        };
      },
    });
    const time: FrameTime = {
      start(actions) {
        runActions = actions;
        const frames = guarded(actions);
        // The stream's own reduced form (core's onReducedMotion) travels on its frames under core's
        // registry key: the guarded frames carry it on, guarded too.
        const own = core.reducedMotionFrames(actions);
        if (own) Object.defineProperty(frames, REDUCED_KEY, { value: () => guarded(own) });
        return realStage.time.start(frames);
      },
    };
    const programStage = new Proxy(realStage, {
      get: (target, key) => (key === 'time' ? time : Reflect.get(target, key)),
    });
    step('build');
    try {
      result = (main as (s: Stage) => unknown)(programStage);
    } catch (err) {
      throw new ProgramFailure(toProgramError(err, 'build'));
    }
    if (result instanceof Promise) {
      result.catch(() => {});
      throw new ProgramFailure({ message: 'The default function must return a Player, a RunHandle or nothing, not a Promise', phase: 'build', line: null, column: null });
    }
    if (shownForTests.scene && shownForTests.camera) {
      // Shaders of what the program shows compile now, in a step of the runner's own.
      step('compile');
      try {
        stage.renderer.compile(shownForTests.scene, shownForTests.camera);
      } catch (err) {
        throw new ProgramFailure(toProgramError(err, 'first-frame'));
      }
    }
    step('first-frame');
    const player = isPlayer(result) ? result : stage.player;
    try {
      if (player && player.length > 0) {
        const k = Math.max(0, Math.min(Math.floor(cmd.frame), player.length === Infinity ? Math.floor(cmd.frame) : player.length - 1));
        player.seek(k);
      } else {
        stage.render();
      }
    } catch (err) {
      throw new ProgramFailure(toProgramError(err, 'first-frame'));
    }
    const acts = runActions as Frames<Action> | null;
    const shownScene = shownForTests.scene;
    const liveStage = stage;
    const overlays = player && acts && shownScene ? new Overlays({ scene: shownScene, actions: acts, player, render: () => liveStage.render() }, overlayState.window) : null;
    candidate = {
      id: cmd.id,
      token,
      stage,
      canvas,
      player,
      handle: isRunHandle(result) ? result : null,
      plots,
      runBase: () => runBase,
      unsubscribe: [],
      scope,
      get camera() {
        return shownForTests.camera;
      },
      overlays,
    };
  } catch (err) {
    if (stage) {
      try {
        if (isRunHandle(result)) result.stop();
        stage.dispose();
        stage.renderer.forceContextLoss();
      } catch {
        // The failed program's cleanup cannot fail the report of its error.
      }
    }
    scope.dispose();
    fail(cmd.id, toProgramError(err, 'build'), output);
    return false;
  } finally {
    building = false;
    buildSink = null;
    signOfLife = null;
    setLoopLimit(null);
    setCurrentScope(outerScope);
  }

  // Swap: the new canvas replaces the old one; the old program is disposed.
  const old = live;
  live = candidate;
  // From now on, callbacks outside any program callback (runner commands) register for this one.
  setCurrentScope(scope);
  // Test hook (tests/e2e): the live program's stage and the scene and camera it shows.
  (window as { __kinemaRunner?: unknown }).__kinemaRunner = { stage: candidate.stage, ...shownForTests };
  stageEl.replaceChildren(candidate.canvas);
  if (old) {
    // An export of the old program ends with it (the editor sees the load and stops asking).
    dropExport(old);
    disposeLive(old);
  }
  const p = candidate.player;
  if (p) {
    candidate.unsubscribe.push(p.on('frame', reportState), p.on('end', reportState));
    if (cmd.playing) p.play();
  }
  if (overlayState.trail || overlayState.onion) candidate.overlays?.set(overlayState.trail, overlayState.onion, overlayState.window);
  queuePrint(output, true);
  post({ type: 'loaded', id: cmd.id, ok: true });
  const ran = lastRun as { sequence: unknown; base: Base } | null;
  post({ type: 'timeline', id: cmd.id, timeline: ran ? timelineOf(ran.sequence, ran.base, candidate.player?.length ?? ran.base.length) : null });
  samplePlots(candidate);
  reportState();
  const drawn = candidate;
  afterTwoFrames(() => {
    if (live !== drawn) return;
    document.documentElement.dataset['ready'] = 'true';
    post({ type: 'drawn', id: drawn.id, frame: frameOf(drawn.player?.frame) });
  });
  return true;
}

function reportRuntimeError(err: unknown): void {
  if (!live) return;
  const error: ProgramError =
    err === undefined
      ? { message: 'An error was thrown in a callback of the program (the browser hides its details here)', phase: 'frame', line: null, column: null }
      : toProgramError(err, 'frame');
  // A frame that throws would throw again on every display frame: stop there.
  live.player?.pause();
  post({ type: 'error', error: clipError(error) });
  reportState();
}

window.addEventListener('error', (e) => {
  e.preventDefault();
  reportRuntimeError(e.error ?? undefined);
});
window.addEventListener('unhandledrejection', (e) => {
  e.preventDefault();
  reportRuntimeError(e.reason);
});

function handle(msg: ToRunner): void {
  const p = live?.player ?? null;
  switch (msg.type) {
    case 'load':
      load(msg);
      break;
    case 'play':
      p?.play();
      break;
    case 'pause':
      p?.pause();
      break;
    case 'toggle':
      if (p) {
        if (p.playing) p.pause();
        else p.play();
      }
      break;
    case 'seek':
      if (p && p.length > 0) p.seek(Math.max(0, Math.min(Math.floor(msg.frame), p.length === Infinity ? Math.floor(msg.frame) : p.length - 1)));
      break;
    case 'step':
      p?.step(Math.trunc(msg.n));
      break;
    case 'speed':
      if (p) p.speed = msg.value;
      break;
    case 'repeat':
      if (p) p.repeat = msg.value;
      break;
    case 'export': {
      // Pixels, not a file: the editor encodes the PNG itself.
      const l = live;
      if (l) {
        const pixels = readPixels(l.stage);
        post({ type: 'export', seq: msg.seq, ...pixels }, [pixels.pixels]);
      }
      break;
    }
    case 'export-begin':
      if (live) beginExport(live);
      break;
    case 'export-frame': {
      // Sought, drawn at the asked size and read back: pixels, never a file.
      const l = live;
      if (l) {
        const frame = frameOf(msg.frame);
        const width = Math.max(1, Math.min(LIMITS.exportSide, Math.floor(msg.width)));
        const height = Math.max(1, Math.min(LIMITS.exportSide, Math.floor(msg.height)));
        const pixels = exportFrame(l, frame, width, height, readPixels);
        post({ type: 'export-frame', seq: msg.seq, frame, ...pixels }, [pixels.pixels]);
      }
      break;
    }
    case 'export-end':
      endExport();
      break;
    case 'overlay':
      // Commands are checked like reports: booleans, and a window of whole frames.
      if (typeof msg.trail !== 'boolean' || typeof msg.onion !== 'boolean' || !Number.isSafeInteger(msg.window) || msg.window < 2) break;
      overlayState = { trail: msg.trail, onion: msg.onion, window: Math.min(msg.window, 100_000) };
      live?.overlays?.set(overlayState.trail, overlayState.onion, overlayState.window);
      // Test hook (tests/e2e): which overlays are drawn, over how many moved objects.
      document.documentElement.dataset['overlay'] = `${overlayState.trail ? 'trail' : ''}${overlayState.onion ? '+onion' : ''}:${live?.overlays?.objects.length ?? 0}`;
      break;
    case 'ping':
      break;
  }
}

/**
 * The stage's frame as straight-alpha RGBA rows, top to bottom, read from its drawing buffer right
 * after a render (reading through a 2-D canvas can stall an out-of-process frame on SwiftShader).
 */
function readPixels(stage: Stage): { width: number; height: number; pixels: ArrayBuffer } {
  const renderer = stage.renderer;
  renderer.setRenderTarget(null);
  stage.render();
  const { width, height, data } = drawingBufferPixels(stage, (n) => new Uint8Array(n));
  return { width, height, pixels: data.buffer as ArrayBuffer };
}

function probeStorage(): string {
  try {
    const v = window.localStorage.getItem('kinema:probe');
    return `readable (${v === null ? 'empty' : 'has data'})`;
  } catch (err) {
    return `blocked: ${err instanceof Error ? err.name : String(err)}`;
  }
}

function onCommand(e: MessageEvent<unknown>): void {
  if (!isProtocolMessage(e.data)) return;
  const msg = e.data as ToRunner;
  const t0 = performance.now();
  try {
    handle(msg);
  } catch (err) {
    // Transport calls on a program's player can run its actions, which may throw.
    reportRuntimeError(err);
  } finally {
    post({ type: 'ack', seq: msg.seq, ms: performance.now() - t0 });
    if (msg.type !== 'load' && msg.type !== 'export' && msg.type !== 'export-frame' && msg.type !== 'ping') reportState();
  }
}

if (!standalone) {
  // The editor hands over the channel once, after this page loaded and before any program ran.
  const connect = (e: MessageEvent<unknown>): void => {
    const p = e.ports[0];
    if (port || e.source !== window.parent || !p || !isProtocolMessage(e.data) || e.data.type !== 'connect') return;
    window.removeEventListener('message', connect);
    port = p;
    port.onmessage = onCommand;
    native.setInterval(() => post({ type: 'heartbeat' }), 500);
    post({ type: 'probe', localStorage: probeStorage() });
    post({ type: 'hello' });
  };
  window.addEventListener('message', connect);
} else {
  // Standalone: runner.html?example=<slug>[&frame=<k>][&play=0|1], or a share link's program,
  // runner.html#code=<lz-string>[&frame=<k>]. Plays unless a frame is given (then paused there).
  const frameText = urlHash.get('frame') ?? urlParams.get('frame');
  const frame = Number(frameText ?? '0');
  const play = urlParams.get('play');
  // Under reduced motion nothing starts by itself (the Play button starts it).
  const playing = !reducedMotion && (play === null ? frameText === null : play === '1');
  const start = (source: string): void => {
    if (load({ type: 'load', id: 1, source, frame: Number.isFinite(frame) ? frame : 0, playing, speed: 1, repeat: true, loopLimitMs: 0 }) && live) {
      // &width=<w>&height=<h>: the frame drawn at that size exactly as an export draws it.
      const w = Math.floor(Number(urlParams.get('width') ?? WIDTH));
      const h = Math.floor(Number(urlParams.get('height') ?? HEIGHT));
      if (w >= 1 && h >= 1 && w <= LIMITS.exportSide && h <= LIMITS.exportSide && (w !== WIDTH || h !== HEIGHT)) showAtSize(live, Number.isFinite(frame) ? Math.max(0, Math.floor(frame)) : 0, w, h);
    }
  };
  const code = urlHash.get('code');
  if (code !== null) {
    // Bounded like the editor's: a link of a few kilobytes must not expand to megabytes.
    const decoded = decodeSharedProgram(code);
    if (decoded.ok) start(decoded.source);
    else showFatal(decoded.reason);
  } else {
    const slug = urlParams.get('example') ?? 'simple';
    const example = exampleBySlug(slug);
    if (!example) showFatal(`No example '${slug}'.`);
    else start(example.source);
  }
  if (fitBuffer) window.addEventListener('resize', fitToWindow);
  if (reducedMotion && live) addPlayButton(live);
}

/** The Play / Pause button over a standalone runner's canvas under reduced motion. */
function addPlayButton(l: Live): void {
  const p = l.player;
  if (!p) return;
  const button = document.createElement('button');
  button.type = 'button';
  button.setAttribute('data-testid', 'runner-play');
  button.className = 'runner-play';
  const sync = (): void => {
    button.textContent = p.playing ? '❚❚ Pause' : '▶ Play';
    button.setAttribute('aria-pressed', String(p.playing));
    button.setAttribute('aria-label', p.playing ? 'Pause' : 'Play (reduced motion: the program does not start by itself)');
  };
  button.addEventListener('click', () => {
    if (p.playing) p.pause();
    else p.play();
    sync();
  });
  p.on('end', sync);
  sync();
  document.body.append(button);
}

/** Resizes the live stage's drawing buffer (and a perspective camera's aspect) to the window. */
function fitToWindow(): void {
  stageWidth = Math.max(1, window.innerWidth);
  stageHeight = Math.max(1, window.innerHeight);
  const l = live;
  if (!l) return;
  l.stage.renderer.setSize(stageWidth, stageHeight, false);
  const camera = (window as { __kinemaRunner?: { camera?: THREE.Camera } }).__kinemaRunner?.camera;
  if (camera instanceof THREE.PerspectiveCamera) {
    camera.aspect = stageWidth / stageHeight;
    camera.updateProjectionMatrix();
  }
  l.stage.render();
}
