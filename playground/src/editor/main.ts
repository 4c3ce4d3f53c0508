/**
 * The editor page: gallery, code editor, the sandboxed runner with its transport bar, and the
 * error, output and plot panels. The page never evaluates program code itself.
 * @module
 */
import './style.css';
import LZString from 'lz-string';
import type { Example } from '../shared/examples.js';
import type { FromRunner, PlotData, ProgramError, TransportState } from '../shared/protocol.js';
import { decodeSharedProgram } from '../shared/share-code.js';
import { embedSnippet } from './embed-snippet.js';
import { createEditor } from './editor.js';
import { createExportDialog } from './export-dialog.js';
import { PlotPanel } from './plots.js';
import { TimelinePanel } from './timeline.js';
import { BUILD_MS, RunnerHost, SLOW_BUILD_MS, WATCHDOG_MS, type Restart } from './runner-host.js';
import { Programs } from './programs.js';
import { ProgramStore, browserStorage } from './programs-store.js';
import { installLayout } from './layout.js';

/** Frames the scrubber spans for an infinite stream. */
const INFINITE_SCRUB = 600;
const AUTORUN_DEBOUNCE_MS = 400;
const MAX_OUTPUT_LINES = 2000;

function el<K extends keyof HTMLElementTagNameMap>(tag: K, attrs: Record<string, string> = {}, ...children: (Node | string)[]): HTMLElementTagNameMap[K] {
  const e = document.createElement(tag);
  for (const [k, v] of Object.entries(attrs)) e.setAttribute(k, v);
  e.append(...children);
  return e;
}

function readStorage(key: string): string | null {
  try {
    return localStorage.getItem(key);
  } catch {
    return null;
  }
}
function writeStorage(key: string, value: string | null): void {
  try {
    if (value === null) localStorage.removeItem(key);
    else localStorage.setItem(key, value);
  } catch {
    // Storage can be full or disabled; editing still works.
  }
}

// ---------------------------------------------------------------- the page

const app = document.getElementById('app') as HTMLDivElement;

const runBtn = el('button', { 'data-testid': 'run', title: 'Run (Ctrl/Cmd+Enter)', class: 'primary' }, '▶ Run');
const autorun = el('input', { type: 'checkbox', 'data-testid': 'autorun', id: 'autorun' });
autorun.checked = readStorage('kinema:autorun') !== 'false';
const shareBtn = el('button', { 'data-testid': 'share', title: 'Copy a link with this program and frame' }, 'Share');
const embedBtn = el('button', { 'data-testid': 'embed', title: 'Copy an <iframe> snippet that plays this program on any page' }, 'Embed');
const resetBtn = el('button', { 'data-testid': 'reset', title: 'Discard your edits of this example' }, 'Reset');
const exportBtn = el('button', { 'data-testid': 'export-png', title: 'Save the current frame as PNG' }, 'Export PNG');
const helpBtn = el('button', { 'data-testid': 'help', 'aria-expanded': 'false', title: 'Keyboard shortcuts' }, '?');
const toast = el('span', { class: 'toast', role: 'status', 'aria-live': 'polite' });
const shareField = el('input', { type: 'text', readonly: '', class: 'share-field', 'aria-label': 'Share link', 'data-testid': 'share-link' });
shareField.hidden = true;
const lastExport = el('span', { 'data-testid': 'last-export', hidden: '' });

const helpPanel = el(
  'div',
  { class: 'help-panel', role: 'dialog', 'aria-label': 'Keyboard shortcuts', 'data-testid': 'help-panel' },
  el('h2', {}, 'Keyboard shortcuts'),
  el(
    'table',
    {},
    ...[
      ['Ctrl/Cmd + Enter', 'Run the program'],
      ['Ctrl/Cmd + .', 'Pause'],
      ['Space', 'Play / pause (outside the editor)'],
      ['← / →', 'Step one frame back / forward (outside the editor)'],
      ['Shift + ← / →', 'Step ten frames'],
      ['Home / End', 'First / last frame (outside the editor)'],
      ['Ctrl/Cmd + Space', 'Completions (in the editor)'],
      ['Ctrl/Cmd + Shift + Space', 'Parameter help (in a call)'],
      ['F12 / Ctrl/Cmd + click', 'Go to definition (Escape: back)'],
      ['Ctrl/Cmd + Shift + M', 'Problems and their quick fixes'],
      ['Ctrl/Cmd + S', 'Save a shared program as your own'],
      ['Escape', 'Leave the full-size canvas'],
      ['Arrows on a pane bar', 'Resize the panes (Shift: faster)'],
    ].map(([k, v]) => el('tr', {}, el('td', {}, el('kbd', {}, k as string)), el('td', {}, v as string))),
  ),
  el(
    'p',
    {},
    'Programs export ',
    el('code', {}, 'default function (stage: Stage)'),
    ' returning a Player; ',
    el('code', {}, 'plot(name, stream, base?)'),
    ' adds a value plot, ',
    el('code', {}, 'stage.print(line)'),
    ' writes to Output.',
  ),
);
helpPanel.hidden = true;

const statusEl = el('span', { class: 'status', 'data-testid': 'status', role: 'status' }, 'starting…');
const typesEl = el('span', { class: 'status muted', title: 'TypeScript completion, hover and diagnostics' }, 'types loading…');
const header = el(
  'header',
  {},
  el('h1', {}, 'Kinema ', el('span', { class: 'muted' }, 'playground')),
  runBtn,
  el('label', { class: 'toggle', for: 'autorun', title: 'Run on every edit' }, autorun, ' auto-run'),
  statusEl,
  typesEl,
  el('span', { class: 'spacer' }),
  toast,
  shareField,
  shareBtn,
  embedBtn,
  resetBtn,
  exportBtn,
  el('a', { href: './docs/', target: '_blank', rel: 'noopener', class: 'docs-link', 'data-testid': 'docs-link', title: 'API reference, guide and recipes' }, 'Docs'),
  helpBtn,
  lastExport,
);

const gallery = el('nav', { 'data-testid': 'gallery', 'aria-label': 'Examples', class: 'gallery' });
const editorHost = el('section', { class: 'editor-host' });
const runnerBox = el('div', { class: 'runner-box' });

const playBtn = el('button', { 'data-testid': 'play', 'aria-pressed': 'false', title: 'Play / pause (Space)' }, 'Play');
function icon(path: string): SVGSVGElement {
  const svg = document.createElementNS('http://www.w3.org/2000/svg', 'svg');
  svg.setAttribute('viewBox', '0 0 16 16');
  svg.setAttribute('width', '14');
  svg.setAttribute('height', '14');
  svg.setAttribute('aria-hidden', 'true');
  const p = document.createElementNS('http://www.w3.org/2000/svg', 'path');
  p.setAttribute('d', path);
  p.setAttribute('fill', 'currentColor');
  svg.append(p);
  return svg;
}
const backBtn = el('button', { 'data-testid': 'step-back', title: 'Step back (←)', 'aria-label': 'Step back' }, icon('M3 2h2v12H3zM14 2v12L6 8z'));
const fwdBtn = el('button', { 'data-testid': 'step-forward', title: 'Step forward (→)', 'aria-label': 'Step forward' }, icon('M11 2h2v12h-2zM2 2v12l8-6z'));
const scrubber = el('input', { type: 'range', min: '0', max: '0', value: '0', step: '1', 'data-testid': 'scrubber', 'aria-label': 'Frame' });
const frameReadout = el('span', { 'data-testid': 'frame-readout', class: 'readout', title: 'Frame' }, '0');
const lengthReadout = el('span', { class: 'readout muted' }, '/ 0');
const timeReadout = el('span', { 'data-testid': 'time-readout', class: 'readout', title: 'Time' }, '0.00 s');
const speed = el('select', { 'data-testid': 'speed', 'aria-label': 'Speed', title: 'Speed' });
for (const v of ['-1', '0.25', '0.5', '1', '2']) speed.append(el('option', { value: v }, `${v}×`));
speed.value = '1';
const loop = el('input', { type: 'checkbox', 'data-testid': 'loop', id: 'loop' });
loop.checked = true;

const transportBar = el(
  'div',
  { class: 'transport', role: 'toolbar', 'aria-label': 'Transport' },
  backBtn,
  playBtn,
  fwdBtn,
  scrubber,
  frameReadout,
  lengthReadout,
  timeReadout,
  speed,
  el('label', { class: 'toggle', for: 'loop', title: 'Loop at the end' }, loop, ' loop'),
);

// Overlays of the objects the program moves: the path over the cycle, ghosts at neighbouring frames.
const trailBox = el('input', { type: 'checkbox', id: 'trail', 'data-testid': 'trail' });
const onionBox = el('input', { type: 'checkbox', id: 'onion', 'data-testid': 'onion' });
transportBar.append(
  el('label', { class: 'toggle', for: 'trail', title: 'Motion trail: the path of each moved object over the cycle' }, trailBox, ' trail'),
  el('label', { class: 'toggle', for: 'onion', title: 'Onion skin: ghosts of each moved object at the neighbouring frames' }, onionBox, ' onion'),
);
const sendOverlay = (): void => {
  host.send({ type: 'overlay', trail: trailBox.checked, onion: onionBox.checked, window: timelinePanel.window });
};
trailBox.addEventListener('change', sendOverlay);
onionBox.addEventListener('change', sendOverlay);

const errorPanel = el('div', { 'data-testid': 'error-panel', class: 'error-panel', role: 'alert' });
const output = el('pre', { 'data-testid': 'output', class: 'output', 'aria-label': 'Output' });
const plotsRoot = el('div', { 'data-testid': 'plots', class: 'plots' });
const plotPanel = new PlotPanel(plotsRoot, (frame) => {
  wantPlaying = false;
  host.send({ type: 'pause' });
  host.send({ type: 'seek', frame: Math.min(frame, scrubMax()) });
});

// The timeline of the running sequence; its window (frames shown of an infinite run) is the scrubber's.
const timelinePanel = new TimelinePanel(
  {
    seek: (frame) => {
      wantPlaying = false;
      host.send({ type: 'pause' });
      host.send({ type: 'seek', frame: Math.min(frame, scrubMax()) });
    },
    view: () => {
      try {
        return editor.view;
      } catch {
        return null; // not created yet
      }
    },
  },
  INFINITE_SCRUB,
  () => {
    renderTransport();
    if (trailBox.checked || onionBox.checked) sendOverlay();
  },
);
const infiniteScrub = (): number => timelinePanel.window;

const side = el(
  'section',
  { class: 'side' },
  runnerBox,
  transportBar,
  timelinePanel.root,
  errorPanel,
  el('h2', {}, 'Output'),
  output,
  el('h2', {}, 'Plots'),
  plotsRoot,
);

app.append(header, helpPanel, el('main', {}, gallery, editorHost, side));
// Resizable panes, the full-size canvas and the phone tabs (layout.ts); the sizes are remembered.
const layout = installLayout({ main: app.querySelector('main') as HTMLElement, gallery, editorHost, side, runnerBox, transportBar, below: errorPanel, timeline: timelinePanel.root, readSetting: readStorage, writeSetting: writeStorage });

// ---------------------------------------------------------------- state

const params = new URLSearchParams(location.search);
const hashParams = new URLSearchParams(location.hash.slice(1));

let current: Example | null = null;
let transport: TransportState = { frame: 0, length: 1, fps: 30, time: 0, playing: false, speed: 1, repeat: true, hasPlayer: false };
let error: ProgramError | null = null;
let plots: readonly PlotData[] = [];
let outputLines: string[] = [];
let loads = 0;
let lastLoadOk: boolean | null = null;
let wantPlaying = true;
let scrubbing = false;
/** Set when the watchdog restarted the runner: its notice stays until the next run by the user. */
let keepRestartNotice = false;
/** Whether some program has run, i.e. whether there is a last good program on the canvas. */
let anyGood = false;

function showToast(text: string): void {
  toast.textContent = text;
  window.setTimeout(() => {
    if (toast.textContent === text) toast.textContent = '';
  }, 2500);
}

function setError(e: ProgramError | null, extra: readonly string[] = [], action?: { label: string; run: () => void }): void {
  error = e;
  editor.setProgramError(e);
  errorPanel.replaceChildren();
  if (!e) return;
  const where = e.line !== null ? `line ${e.line}${e.column !== null ? `:${e.column}` : ''}: ` : '';
  const message = el('div', { class: 'error-message' }, `${where}${e.message}`);
  if (e.line !== null) {
    const line = e.line;
    message.classList.add('clickable');
    message.title = `Go to line ${line}`;
    message.addEventListener('click', () => editor.goToLine(line));
  }
  errorPanel.append(message);
  if (action) {
    const b = el('button', { 'data-testid': 'error-action' }, action.label);
    b.addEventListener('click', action.run);
    errorPanel.append(b);
  }
  const note =
    e.phase === 'timeout'
      ? ''
      : e.phase === 'frame'
        ? 'The player paused at this frame.'
        : anyGood
          ? 'The last good program keeps playing.'
          : 'Nothing is running yet: fix the error to see the program.';
  if (note) errorPanel.append(el('div', { class: 'muted' }, note));
  if (extra.length) errorPanel.append(el('pre', { class: 'error-output' }, extra.slice(-50).join('\n')));
}

/**
 * Panel updates are drawn at most once per animation frame, however many reports arrive: the
 * editor's own responsiveness does not depend on how fast the runner talks.
 */
const dirty = { output: false, plots: false };
let renderScheduled = false;
function scheduleRender(part: keyof typeof dirty): void {
  dirty[part] = true;
  if (renderScheduled) return;
  renderScheduled = true;
  requestAnimationFrame(flushRender);
}
/** Draws the panels that changed (at once when the page must be up to date, e.g. before `data-ready`). */
function flushRender(): void {
  renderScheduled = false;
  if (dirty.output) renderOutputNow();
  if (dirty.plots) {
    plotPanel.set(plots);
    plotPanel.playhead(transport.frame, transport.length === Infinity ? infiniteScrub() : transport.length);
  }
  dirty.output = dirty.plots = false;
}

function renderOutputNow(): void {
  output.textContent = outputLines.join('\n');
  output.scrollTop = output.scrollHeight;
}
function renderOutput(): void {
  scheduleRender('output');
}

/** Appends output lines, keeping the last {@link MAX_OUTPUT_LINES} (no spread: any count works). */
function appendOutput(lines: readonly string[]): void {
  for (const line of lines) outputLines.push(line);
  if (outputLines.length > MAX_OUTPUT_LINES) outputLines = outputLines.slice(outputLines.length - MAX_OUTPUT_LINES);
}

function scrubMax(): number {
  return transport.length === Infinity ? infiniteScrub() - 1 : Math.max(0, transport.length - 1);
}

function renderTransport(): void {
  playBtn.textContent = transport.playing ? 'Pause' : 'Play';
  playBtn.setAttribute('aria-pressed', String(transport.playing));
  scrubber.max = String(scrubMax());
  // An infinite stream wraps around the scrubber's span.
  if (!scrubbing) scrubber.value = String(transport.length === Infinity ? transport.frame % infiniteScrub() : Math.min(transport.frame, scrubMax()));
  // An infinite run's readout is the frame within the window, as the scrubber shows it.
  const infinite = transport.length === Infinity;
  frameReadout.textContent = String(infinite ? transport.frame % infiniteScrub() : transport.frame);
  frameReadout.title = infinite ? `Frame ${transport.frame} (pass ${Math.floor(transport.frame / infiniteScrub()) + 1} of the window)` : 'Frame';
  lengthReadout.textContent = `/ ${infinite ? `∞ (window 0–${infiniteScrub()})` : transport.length}`;
  timeReadout.textContent = `${transport.time.toFixed(2)} s`;
  for (const b of [playBtn, backBtn, fwdBtn, scrubber]) (b as HTMLButtonElement | HTMLInputElement).disabled = !transport.hasPlayer;
  plotPanel.playhead(transport.frame, transport.length === Infinity ? infiniteScrub() : transport.length);
  timelinePanel.playhead(transport.frame);
  if (statusEl.dataset['state'] === 'ok') setStatus('ok');
}

// ---------------------------------------------------------------- runner

/**
 * The runner's URL for the `n`-th runner started. Chromium keeps a sandboxed iframe of the same
 * site in the editor's process, so a hang there would freeze the editor too. On a loopback host the
 * runner is therefore loaded from `r<n>.localhost` (Chromium resolves every `*.localhost` to the
 * loopback address, and each is a site of its own): a process of its own, which the watchdog can
 * abandon for a fresh one. `?runner=same` turns this off.
 */
function runnerLocation(n: number, sameSite: boolean): string {
  // A deployment can serve the runner from sites of its own (like a user-content domain):
  // VITE_RUNNER_URL at build time, e.g. https://r{n}.run.example.org/runner.html ({n}: a fresh
  // site per restart, since a new frame of a hung site would join its hung process).
  const configured = import.meta.env['VITE_RUNNER_URL'] as string | undefined;
  if (configured && !sameSite) return configured.replace('{n}', String(n));
  const url = new URL('./runner.html', location.href);
  url.search = '';
  url.hash = '';
  const loopback = url.hostname === '127.0.0.1' || url.hostname === 'localhost' || url.hostname.endsWith('.localhost');
  if (loopback && !sameSite && params.get('runner') !== 'same') url.hostname = `r${n}.localhost`;
  return url.href;
}
/** What the error panel says after the runner was replaced. */
function restartMessage(r: Restart): string {
  const cause = {
    hang: `The program did not respond for ${WATCHDOG_MS / 1000} s (an endless loop?)`,
    'build-timeout': `The program did not finish building within ${(r.pending ? BUILD_MS : SLOW_BUILD_MS) / 1000} s (an endless loop, or a slow build)`,
    navigated: 'The program navigated its frame away (that is not allowed)',
    flood: 'The program sent the editor more messages than it can take',
    invalid: 'The runner sent malformed messages',
  }[r.reason];
  const next = {
    'last-good': r.playing ? 'the last good program plays on' : 'the last good program is back, paused',
    retry: `it is being built again with ${SLOW_BUILD_MS / 1000} s to finish`,
    none: anyGood ? 'the last good program failed too, so nothing is running: fix the program and run it' : 'nothing is running yet: fix the program and run it',
  }[r.restored];
  return `${cause}, so the runner was replaced; ${next}.`;
}

const host = new RunnerHost(runnerBox, runnerLocation, {
  message: onRunnerMessage,
  restarted(r) {
    keepRestartNotice = r.restored !== 'retry';
    setStatus(r.restored === 'retry' ? 'running' : 'restarted');
    const pending = r.pending;
    const slowRetry =
      r.reason === 'build-timeout' && r.restored === 'last-good' && pending
        ? {
            label: `Run with ${SLOW_BUILD_MS / 1000} s to build`,
            run: () => run({ frame: pending.frame, budget: SLOW_BUILD_MS }),
          }
        : undefined;
    setError({ message: restartMessage(r), phase: 'timeout', line: null, column: null }, [], slowRetry);
    delete document.documentElement.dataset['ready'];
    document.documentElement.dataset['restarts'] = String(host.restarts);
    document.documentElement.dataset['restartReason'] = r.reason;
  },
});

// Frame-exact export of a range (export-dialog.ts): its button sits next to Export PNG.
const exportDialog = createExportDialog({ host, title: () => current?.title ?? document.title.split(' · ')[0] ?? 'program', canvas: { width: 640, height: 400 } });
exportBtn.after(exportDialog.button);

/** Export requests sent and not answered yet: an export the editor did not ask for is dropped. */
let exportsRequested = 0;

/** Encodes RGBA pixels as a PNG and downloads it; the file is made here, never by the runner. */
function downloadPng(pixels: ArrayBuffer, width: number, height: number, name: string): void {
  const canvas = document.createElement('canvas');
  canvas.width = width;
  canvas.height = height;
  const ctx = canvas.getContext('2d');
  if (!ctx) return;
  ctx.putImageData(new ImageData(new Uint8ClampedArray(pixels), width, height), 0, 0);
  canvas.toBlob((blob) => {
    if (!blob) return;
    lastExport.dataset['bytes'] = String(blob.size);
    const url = URL.createObjectURL(blob);
    const a = el('a', { href: url, download: name });
    document.body.append(a);
    a.click();
    a.remove();
    window.setTimeout(() => URL.revokeObjectURL(url), 60_000);
    lastExport.dataset['done'] = String(Number(lastExport.dataset['done'] ?? '0') + 1);
  }, 'image/png');
}

function onRunnerMessage(msg: FromRunner): void {
  switch (msg.type) {
    case 'state':
      // Drawn at once (a few text nodes; reports are rate-limited): readouts never lag the state.
      transport = msg.state;
      renderTransport();
      break;
    case 'loaded':
      lastLoadOk = msg.ok;
      if (msg.ok) anyGood = true;
      setStatus(msg.ok ? 'ok' : 'error');
      document.documentElement.dataset['lastLoad'] = msg.ok ? 'ok' : 'error';
      if (msg.ok) {
        if (!keepRestartNotice) setError(null);
      } else setError(msg.error, msg.output);
      break;
    case 'error':
      setStatus('error');
      setError(msg.error);
      break;
    case 'print':
      if (msg.reset) outputLines = [];
      appendOutput(msg.lines);
      renderOutput();
      break;
    case 'plots':
      plots = msg.plots;
      scheduleRender('plots');
      break;
    case 'timeline':
      if (msg.id === host.latestLoadId) timelinePanel.set(msg.timeline);
      break;
    case 'drawn':
      // Ready means: the latest program asked for is on screen (not an earlier one).
      if (msg.id !== host.latestLoadId) break;
      flushRender();
      document.documentElement.dataset['ready'] = 'true';
      document.documentElement.dataset['frame'] = String(msg.frame);
      break;
    case 'export': {
      if (exportsRequested === 0) break;
      exportsRequested--;
      lastExport.dataset['width'] = String(msg.width);
      lastExport.dataset['height'] = String(msg.height);
      lastExport.dataset['frame'] = String(transport.frame);
      lastExport.textContent = `${msg.width}×${msg.height}`;
      downloadPng(msg.pixels, msg.width, msg.height, `kinema-${current?.slug ?? 'program'}-frame-${transport.frame}.png`);
      showToast(`Exported ${msg.width}×${msg.height} PNG`);
      break;
    }
    case 'probe':
      document.documentElement.dataset['runnerStorage'] = msg.localStorage;
      break;
    default:
      break;
  }
}

function setStatus(s: 'running' | 'ok' | 'error' | 'restarted'): void {
  statusEl.dataset['state'] = s;
  // A program that loaded is "running" while it plays and "paused" while it does not.
  statusEl.textContent = { running: 'running…', ok: transport.playing ? '✓ running' : '✓ paused', error: '✗ error', restarted: '⟲ restarted' }[s];
}

function run(options: { frame?: number; budget?: number } = {}): void {
  loads++;
  setStatus('running');
  keepRestartNotice = false;
  delete document.documentElement.dataset['ready'];
  const id = host.load(editor.source(), {
    frame: options.frame ?? transport.frame,
    playing: wantPlaying,
    speed: Number(speed.value),
    repeat: loop.checked,
    ...(options.budget === undefined ? {} : { budget: options.budget }),
  });
  document.documentElement.dataset['loads'] = String(loads);
  document.documentElement.dataset['loadId'] = String(id);
}

// ---------------------------------------------------------------- editor

let autorunTimer: number | undefined;
const editor = createEditor(editorHost, '', {
  changed(source) {
    // Saved at once (a small synchronous write), so switching programs right after an edit keeps it.
    if (!suppressAutorun) programs.changed(source);
    if (suppressAutorun) return;
    window.clearTimeout(autorunTimer);
    if (autorun.checked) autorunTimer = window.setTimeout(() => run(), AUTORUN_DEBOUNCE_MS);
  },
  run: () => {
    window.clearTimeout(autorunTimer);
    run();
  },
  stop: () => pause(),
}, { deferTypes: params.get('types') === 'defer' });

let suppressAutorun = false;
function setSource(source: string): void {
  suppressAutorun = true;
  editor.setSource(source);
  suppressAutorun = false;
}

// ---------------------------------------------------------------- programs and gallery

const programs = new Programs(
  {
    root: gallery,
    resetButton: resetBtn,
    source: () => editor.source(),
    setSource,
    opened({ example, title, frame, playing }) {
      current = example;
      document.title = `${title} · Kinema playground`;
      wantPlaying = playing;
      outputLines = [];
      renderOutput();
      run({ frame });
    },
    rerun: () => run(),
    toast: showToast,
    readSetting: readStorage,
    writeSetting: writeStorage,
  },
  new ProgramStore(browserStorage()),
);

// ---------------------------------------------------------------- transport

function send(c: Parameters<RunnerHost['send']>[0]): void {
  host.send(c);
}
function pause(): void {
  wantPlaying = false;
  send({ type: 'pause' });
}
function togglePlay(): void {
  wantPlaying = !transport.playing;
  send({ type: wantPlaying ? 'play' : 'pause' });
}
function step(n: number): void {
  wantPlaying = false;
  send({ type: 'step', n });
}

playBtn.addEventListener('click', togglePlay);
backBtn.addEventListener('click', () => step(-1));
fwdBtn.addEventListener('click', () => step(1));
scrubber.addEventListener('pointerdown', () => (scrubbing = true));
window.addEventListener('pointerup', () => (scrubbing = false));
scrubber.addEventListener('input', () => {
  const k = Number(scrubber.value);
  frameReadout.textContent = String(k);
  send({ type: 'seek', frame: k });
});
scrubber.addEventListener('change', () => (scrubbing = false));
speed.addEventListener('change', () => send({ type: 'speed', value: Number(speed.value) }));
loop.addEventListener('change', () => send({ type: 'repeat', value: loop.checked }));
autorun.addEventListener('change', () => writeStorage('kinema:autorun', String(autorun.checked)));
runBtn.addEventListener('click', () => {
  window.clearTimeout(autorunTimer);
  run();
});

function inEditor(target: EventTarget | null): boolean {
  return target instanceof Node && editor.view.dom.contains(target);
}
function inFormField(target: EventTarget | null): boolean {
  return target instanceof HTMLElement && (target.isContentEditable || ['INPUT', 'SELECT', 'TEXTAREA'].includes(target.tagName));
}
/** Inputs that take no typing: frame keys stay with the transport when one of them has the focus. */
const NON_TEXT_INPUTS = ['checkbox', 'radio', 'range', 'button', 'submit', 'reset', 'color', 'file'];
/** Whether the target takes typed text (the editor, a text input): arrows and Home/End are its own there. */
function inTextField(target: EventTarget | null): boolean {
  if (!(target instanceof HTMLElement)) return false;
  if (target.isContentEditable || target.tagName === 'TEXTAREA') return true;
  return target instanceof HTMLInputElement && !NON_TEXT_INPUTS.includes(target.type);
}

document.addEventListener('keydown', (e) => {
  const mod = e.ctrlKey || e.metaKey;
  // The editor's own keymap runs and pauses (this listener would do it a second time).
  if (mod && (e.key === 'Enter' || e.key === '.') && inEditor(e.target)) return;
  if (mod && e.key === 'Enter') {
    e.preventDefault();
    window.clearTimeout(autorunTimer);
    run();
    return;
  }
  if (mod && e.key === '.') {
    e.preventDefault();
    pause();
    return;
  }
  if (e.key === 'Escape' && !helpPanel.hidden) {
    toggleHelp(false);
    return;
  }
  if (inEditor(e.target) || mod || e.altKey) return;
  const range = e.target === scrubber;
  if (e.key === ' ' && !(inFormField(e.target) && !range && !(e.target instanceof HTMLInputElement && e.target.type === 'checkbox'))) {
    // Space is play/pause everywhere outside the editor and text fields, also on a focused button
    // (whose own activation is cancelled on keyup below), as in video players.
    e.preventDefault();
    togglePlay();
  } else if ((e.key === 'ArrowLeft' || e.key === 'ArrowRight') && !inTextField(e.target)) {
    e.preventDefault();
    step((e.key === 'ArrowLeft' ? -1 : 1) * (e.shiftKey ? 10 : 1));
  } else if ((e.key === 'Home' || e.key === 'End') && !inTextField(e.target)) {
    e.preventDefault();
    send({ type: 'seek', frame: e.key === 'Home' ? 0 : scrubMax() });
  }
});

document.addEventListener('keyup', (e) => {
  if (e.key === ' ' && !inEditor(e.target) && (e.target instanceof HTMLButtonElement || (e.target instanceof HTMLInputElement && e.target.type === 'checkbox'))) {
    e.preventDefault();
  }
});

function toggleHelp(show = helpPanel.hidden): void {
  helpPanel.hidden = !show;
  helpBtn.setAttribute('aria-expanded', String(show));
}
helpBtn.addEventListener('click', () => toggleHelp());

// ---------------------------------------------------------------- share, reset, export

function shareUrl(): string {
  const url = new URL(location.href);
  url.search = '';
  url.hash = `code=${LZString.compressToEncodedURIComponent(editor.source())}&frame=${transport.frame}`;
  const title = programs.shareTitle();
  if (title !== null) url.hash += `&title=${encodeURIComponent(title)}`;
  return url.href;
}

shareBtn.addEventListener('click', async () => {
  const href = shareUrl();
  history.replaceState(null, '', href);
  shareField.value = href;
  shareField.hidden = false;
  shareField.select();
  try {
    await navigator.clipboard.writeText(href);
    showToast('Link copied');
  } catch {
    showToast('Link in the address bar');
  }
});

embedBtn.addEventListener('click', async () => {
  const snippet = embedSnippet(location.href, LZString.compressToEncodedURIComponent(editor.source()), { title: current ? `Kinema: ${current.title}` : 'Kinema program' });
  shareField.value = snippet;
  shareField.hidden = false;
  shareField.select();
  try {
    await navigator.clipboard.writeText(snippet);
    showToast('Embed snippet copied');
  } catch {
    showToast('Embed snippet in the field');
  }
});

resetBtn.addEventListener('click', () => programs.revert());

exportBtn.addEventListener('click', () => {
  exportsRequested++;
  send({ type: 'export' });
});

// ---------------------------------------------------------------- start

/** The share link's fault, when its program could not be opened (shown over the fallback example). */
let linkError: string | null = null;

function loadFromHash(hp: URLSearchParams): boolean {
  const code = hp.get('code');
  if (!code) return false;
  // Bounded: a link of a few kilobytes must not expand to megabytes in the editor.
  const decoded = decodeSharedProgram(code);
  if (!decoded.ok) {
    linkError = decoded.reason;
    setError({ message: decoded.reason, phase: 'syntax', line: null, column: null });
    return false;
  }
  // A program of its own, not saved until Save: it never replaces a saved program.
  programs.openShared(decoded.source, hp.get('title'), { frame: Math.max(0, Math.floor(Number(hp.get('frame') ?? '0')) || 0), playing: false });
  return true;
}

window.addEventListener('hashchange', () => {
  const hp = new URLSearchParams(location.hash.slice(1));
  if (hp.get('code') && hp.get('code') !== LZString.compressToEncodedURIComponent(editor.source())) loadFromHash(hp);
});

if (!loadFromHash(hashParams)) {
  const frameParam = params.get('frame');
  programs.start({ slug: params.get('example'), program: params.get('program'), frame: frameParam === null ? null : Number(frameParam) });
  if (linkError) {
    // The link's fault stays in view over the example shown instead, until the next run.
    setError({ message: linkError, phase: 'syntax', line: null, column: null });
    keepRestartNotice = true;
  }
}
renderTransport();
void editor.typesReady.then(
  () => {
    typesEl.textContent = 'types ✓';
  },
  (err: unknown) => {
    typesEl.textContent = 'types unavailable';
    typesEl.title = String(err);
  },
);

/** Debugging aid (tests use the DOM). */
(window as unknown as { __kinema: unknown }).__kinema = {
  state: () => ({
    frame: transport.frame,
    length: transport.length,
    fps: transport.fps,
    playing: transport.playing,
    speed: transport.speed,
    repeat: transport.repeat,
    error,
    example: current?.slug ?? null,
    program: programs.current?.kind === 'program' ? programs.current.id : programs.current?.kind === 'draft' ? 'draft' : null,
    layout: layout.state(),
    plots: plots.map((p) => p.name),
    output: outputLines.length,
    lastLoadOk,
    restarts: host.restarts,
    rejected: host.rejected,
    lastRejection: host.lastRejection,
    dropped: host.dropped,
  }),
  typesReady: () => editor.typesReady,
  typeDiagnostics: () => editor.typeDiagnostics(),
  /** Starts loading the types (with `?types=defer`). */
  loadTypes: () => editor.loadTypes(),
  /** The library source shown by go to definition, or `null`. */
  sourceView: () => editor.sources.current()?.title ?? null,
};
