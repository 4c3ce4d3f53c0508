/**
 * The export dialog: a range of frames (default the whole finite sequence; an infinite stream
 * needs an explicit range), the output fps (default the program's), the size (default the
 * canvas's, bounded by the protocol's `LIMITS`) and the format (a zip of PNGs, WebM or MP4 where
 * WebCodecs can encode it; otherwise the option is disabled with the reason). A progress bar and
 * Cancel; a clear message when an export fails; the file is downloaded from a `blob:` URL made here.
 *
 * Hooks for tests and tools: `data-state` on `[data-testid="export-status"]` (`idle`, `running`,
 * `done`, `cancelled`, `failed`) with `data-name`, `data-bytes` and `data-frames` once done, and
 * an `export-progress` event (`detail: { done, total }`) on the dialog after every frame.
 * @module
 */
import './export-dialog.css';
import type { TransportState } from '../shared/protocol.js';
import {
  ExportError,
  exportFileName,
  MAX_EXPORT_FPS,
  outputFrameCount,
  runExport,
  settingsProblem,
  slugOf,
  videoSink,
  videoSupport,
  zipSink,
  type ExportFormat,
  type ExportHost,
  type ExportSettings,
  type FrameSink,
  type VideoSupport,
} from './export.js';

/** What the dialog needs of the page. */
export interface ExportDialogOptions {
  /** The runner host. */
  readonly host: ExportHost;
  /** The program's title (for the file name). */
  readonly title: () => string;
  /** The canvas size in pixels (the default export size). */
  readonly canvas: { readonly width: number; readonly height: number };
}

/** The dialog and the button that opens it. */
export interface ExportDialog {
  readonly button: HTMLButtonElement;
  readonly dialog: HTMLDialogElement;
  open(): void;
}

function el<K extends keyof HTMLElementTagNameMap>(tag: K, attrs: Record<string, string> = {}, ...children: (Node | string)[]): HTMLElementTagNameMap[K] {
  const e = document.createElement(tag);
  for (const [k, v] of Object.entries(attrs)) e.setAttribute(k, v);
  e.append(...children);
  return e;
}

function numberField(testid: string, label: string, attrs: Record<string, string> = {}): { input: HTMLInputElement; label: HTMLLabelElement } {
  const input = el('input', { type: 'number', 'data-testid': testid, step: '1', min: '0', ...attrs });
  return { input, label: el('label', { class: 'export-field' }, el('span', {}, label), input) };
}

const FORMAT_LABELS: Record<ExportFormat, string> = { 'png-zip': 'PNG sequence (zip)', webm: 'WebM video (VP9/VP8)', mp4: 'MP4 video (H.264)' };

/** Builds the dialog (appended to `document.body`) and its opening button. */
export function createExportDialog(options: ExportDialogOptions): ExportDialog {
  const { host } = options;
  let transport: TransportState | null = null;
  host.listen({
    message(msg) {
      if (msg.type === 'state') transport = msg.state;
    },
  });

  const button = el('button', { 'data-testid': 'export-open', title: 'Export a range of frames as PNGs or a video' }, 'Export…');
  const from = numberField('export-from', 'From frame');
  const to = numberField('export-to', 'To frame');
  const fps = numberField('export-fps', 'fps', { min: '0.001', max: String(MAX_EXPORT_FPS), step: 'any' });
  const width = numberField('export-width', 'Width', { min: '1' });
  const height = numberField('export-height', 'Height', { min: '1' });
  const format = el('select', { 'data-testid': 'export-format', 'aria-label': 'Format' });
  for (const f of ['png-zip', 'webm', 'mp4'] as const) format.append(el('option', { value: f }, FORMAT_LABELS[f]));
  const formatNote = el('div', { class: 'export-note muted', 'data-testid': 'export-format-note' });
  const summary = el('div', { class: 'export-summary', 'data-testid': 'export-summary' });
  const problem = el('div', { class: 'export-problem', 'data-testid': 'export-problem', role: 'alert' });
  const progress = el('progress', { 'data-testid': 'export-progress', max: '1', value: '0' });
  const progressText = el('span', { class: 'readout' }, '');
  const status = el('div', { class: 'export-status', 'data-testid': 'export-status', 'data-state': 'idle', role: 'status', 'aria-live': 'polite' });
  const start = el('button', { class: 'primary', 'data-testid': 'export-start' }, 'Export');
  const cancel = el('button', { 'data-testid': 'export-cancel' }, 'Close');

  const dialog = el(
    'dialog',
    { class: 'export-dialog', 'data-testid': 'export-dialog', 'aria-label': 'Export frames' },
    el('h2', {}, 'Export frames'),
    el('div', { class: 'export-row' }, from.label, to.label, fps.label),
    el('div', { class: 'export-row' }, width.label, el('span', { class: 'muted' }, '×'), height.label),
    el('div', { class: 'export-row' }, el('label', { class: 'export-field' }, el('span', {}, 'Format'), format)),
    formatNote,
    summary,
    problem,
    el('div', { class: 'export-row' }, progress, progressText),
    status,
    el('div', { class: 'export-buttons' }, start, cancel),
  );
  document.body.append(dialog);

  /** The program's length and fps when the range was last defaulted. */
  let defaultsFor: { length: number; fps: number } | null = null;
  let running: AbortController | null = null;
  let support: Record<'webm' | 'mp4', VideoSupport | null> = { webm: null, mp4: null };
  let supportKey = '';

  const readSettings = (): ExportSettings => ({
    from: from.input.value === '' ? NaN : Number(from.input.value),
    to: to.input.value === '' ? NaN : Number(to.input.value),
    fps: Number(fps.input.value),
    width: Number(width.input.value),
    height: Number(height.input.value),
    format: format.value as ExportFormat,
  });

  const setStatus = (state: 'idle' | 'running' | 'done' | 'cancelled' | 'failed', text: string): void => {
    status.dataset['state'] = state;
    status.textContent = text;
  };

  /** Re-checks the settings, the codecs and the summary; returns the settings when they can be exported. */
  const update = (): ExportSettings | null => {
    const t = transport;
    const s = readSettings();
    const length = t?.length ?? 0;
    const programFps = t?.fps ?? 30;
    to.input.placeholder = length === Infinity ? 'required' : '';
    let why = t ? settingsProblem(s, length, programFps) : 'The runner has not reported a program yet.';
    for (const f of ['webm', 'mp4'] as const) {
      const option = format.querySelector(`option[value="${f}"]`) as HTMLOptionElement;
      const sup = support[f];
      option.disabled = !sup?.ok;
      option.textContent = sup === null ? `${FORMAT_LABELS[f]}: checking…` : sup.ok ? FORMAT_LABELS[f] : `${FORMAT_LABELS[f]}: unavailable`;
      option.title = sup && !sup.ok ? sup.reason : '';
    }
    const chosen = s.format === 'png-zip' ? null : support[s.format];
    const notes = (['webm', 'mp4'] as const).map((f) => support[f]).filter((x): x is Extract<VideoSupport, { ok: false }> => x !== null && !x.ok);
    formatNote.textContent = notes.length ? `Video: ${[...new Set(notes.map((n) => n.reason))].join('; ')}.` : '';
    if (!why && s.format !== 'png-zip') {
      if (chosen === null) why = 'Checking whether this browser can encode the video…';
      else if (!chosen.ok) why = `${FORMAT_LABELS[s.format]} is unavailable: ${chosen.reason}.`;
    }
    if (!why && t) {
      const n = outputFrameCount(s, programFps);
      summary.textContent = `${n} frame${n === 1 ? '' : 's'} at ${s.fps} fps (${(n / s.fps).toFixed(2)} s), ${s.width} × ${s.height}; program at ${programFps} fps`;
    } else summary.textContent = '';
    problem.textContent = why ?? '';
    start.disabled = why !== null || running !== null;
    return why === null ? s : null;
  };

  /** Asks WebCodecs again when the size or fps changed. */
  const checkCodecs = (): void => {
    const s = readSettings();
    const key = `${s.width}x${s.height}@${s.fps}`;
    if (key === supportKey) return;
    supportKey = key;
    support = { webm: null, mp4: null };
    update();
    for (const f of ['webm', 'mp4'] as const) {
      void videoSupport(f, s.width, s.height, s.fps).then(
        (r) => {
          if (supportKey !== key) return;
          support[f] = r;
          update();
        },
        (e: unknown) => {
          if (supportKey !== key) return;
          support[f] = { ok: false, reason: `WebCodecs could not be asked (${e instanceof Error ? e.message : String(e)})` };
          update();
        },
      );
    }
  };

  const open = (): void => {
    const t = transport;
    if (t && (defaultsFor?.length !== t.length || defaultsFor.fps !== t.fps)) {
      defaultsFor = { length: t.length, fps: t.fps };
      from.input.value = '0';
      to.input.value = t.length === Infinity ? '' : String(Math.max(0, t.length - 1));
      fps.input.value = String(t.fps);
    }
    if (width.input.value === '') width.input.value = String(options.canvas.width);
    if (height.input.value === '') height.input.value = String(options.canvas.height);
    if (!running) {
      setStatus('idle', '');
      progress.value = 0;
      progressText.textContent = '';
    }
    // Not modal: a modal dialog makes the page behind it inert, and Chromium then lets the
    // runner's frame wait for the compositor, which stalls its read-back of each frame.
    if (!dialog.open) dialog.show();
    checkCodecs();
    update();
  };

  const download = (blob: Blob, name: string): void => {
    // The file is the editor's own bytes: a blob: URL made here, never a string from the runner.
    const url = URL.createObjectURL(blob);
    const a = el('a', { href: url, download: name });
    document.body.append(a);
    a.click();
    a.remove();
    window.setTimeout(() => URL.revokeObjectURL(url), 60_000);
  };

  const exportNow = async (): Promise<void> => {
    const s = update();
    const t = transport;
    if (!s || !t || running) return;
    const controller = new AbortController();
    running = controller;
    cancel.textContent = 'Cancel';
    start.disabled = true;
    for (const i of [from.input, to.input, fps.input, width.input, height.input, format]) i.disabled = true;
    const total = outputFrameCount(s, t.fps);
    progress.max = total;
    progress.value = 0;
    setStatus('running', `Exporting 0 / ${total}…`);
    delete status.dataset['name'];
    delete status.dataset['bytes'];
    delete status.dataset['frames'];
    const name = exportFileName(options.title(), s);
    let sink: FrameSink | null = null;
    try {
      if (s.format === 'png-zip') sink = zipSink(`${slugOf(options.title())}-frame`, total, s.width, s.height);
      else {
        const sup = support[s.format];
        if (!sup?.ok) throw new ExportError(`${FORMAT_LABELS[s.format]} is unavailable${sup ? `: ${sup.reason}` : ''}.`);
        sink = await videoSink(s.format, sup.codec, s.width, s.height, s.fps);
      }
      const blob = await runExport(
        host,
        s,
        t.fps,
        sink,
        (done, all) => {
          progress.value = done;
          progressText.textContent = `${done} / ${all}`;
          if (done < all) setStatus('running', `Exporting ${done} / ${all}…`);
          else setStatus('running', 'Finishing the file…');
          dialog.dispatchEvent(new CustomEvent('export-progress', { detail: { done, total: all } }));
        },
        controller.signal,
      );
      status.dataset['name'] = name;
      status.dataset['bytes'] = String(blob.size);
      status.dataset['frames'] = String(total);
      download(blob, name);
      setStatus('done', `Saved ${name} (${total} frames, ${(blob.size / 1024).toFixed(0)} KiB).`);
    } catch (e) {
      if (e instanceof ExportError && e.kind === 'cancelled') setStatus('cancelled', e.message);
      else setStatus('failed', e instanceof Error ? e.message : String(e));
    } finally {
      running = null;
      cancel.textContent = 'Close';
      for (const i of [from.input, to.input, fps.input, width.input, height.input, format]) i.disabled = false;
      update();
    }
  };

  button.addEventListener('click', open);
  start.addEventListener('click', () => void exportNow());
  cancel.addEventListener('click', () => {
    if (running) running.abort();
    else dialog.close();
  });
  // Escape cancels a running export instead of hiding it.
  dialog.addEventListener('cancel', (e) => {
    if (running) {
      e.preventDefault();
      running.abort();
    }
  });
  // Escape cancels a running export, or closes the dialog; the page's transport keys (Space,
  // arrows) do not act behind it.
  dialog.addEventListener('keydown', (e) => {
    e.stopPropagation();
    if (e.key !== 'Escape') return;
    e.preventDefault();
    if (running) running.abort();
    else dialog.close();
  });
  for (const i of [from.input, to.input]) i.addEventListener('input', () => update());
  // The codecs are asked again for a new size or rate (a cheap, cached check).
  for (const i of [width.input, height.input, fps.input]) i.addEventListener('input', checkCodecs);
  format.addEventListener('change', () => update());
  host.listen({
    message(msg) {
      if (msg.type === 'state' && dialog.open && !running) update();
    },
  });

  return { button, dialog, open };
}
