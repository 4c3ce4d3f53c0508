/**
 * The timeline panel: the running sequence's structure (the runner's `describe` of it, laid out in
 * `runner/describe.ts`) drawn as rows of blocks over the frames of the run, a playhead that follows
 * the player, click or drag to seek, and block ↔ code highlighting both ways.
 *
 * - A block's left edge and width are its frames over the frames shown, so widths are proportional
 *   to lengths. A finite run shows all its frames; an infinite one the window `[0, window)`.
 * - A `repeat` or `loop` block draws its first pass, and ghosts of it for every further pass in view.
 * - Pressing on the tracks seeks to the frame under the pointer, dragging keeps seeking; a click
 *   on a block also selects the code that built it (and marks it in the editor).
 * - Moving the cursor in the code highlights the blocks built by the innermost call around it.
 * @module
 */
import { StateEffect, StateField, type Extension } from '@codemirror/state';
import { Decoration, EditorView, type DecorationSet } from '@codemirror/view';
import type { SourceRange, TimelineBlock, TimelineData } from '../shared/protocol.js';
import './timeline.css';

/** Rows' height in CSS pixels. */
const ROW = 18;
/** Most ghost blocks drawn for repeats and loops. */
const MAX_GHOSTS = 1500;

/** What the panel calls back. */
export interface TimelineCallbacks {
  /** Seek the player to `frame` (the player pauses). */
  seek(frame: number): void;
  /** The editor view, once it exists. */
  view(): EditorView | null;
}

const markEffect = StateEffect.define<{ from: number; to: number } | null>();
const markField = StateField.define<DecorationSet>({
  create: () => Decoration.none,
  update(deco, tr) {
    deco = deco.map(tr.changes);
    for (const e of tr.effects) {
      if (e.is(markEffect)) deco = e.value && e.value.to > e.value.from ? Decoration.set([Decoration.mark({ class: 'cm-kinema-block' }).range(e.value.from, e.value.to)]) : Decoration.none;
    }
    return deco;
  },
  provide: (f) => EditorView.decorations.from(f),
});

/** The panel; `root` goes into the page. */
export class TimelinePanel {
  readonly root: HTMLElement;
  private readonly tracks: HTMLElement;
  private readonly head: HTMLElement;
  private readonly note: HTMLElement;
  private readonly windowInput: HTMLInputElement;
  private readonly windowBox: HTMLElement;
  private data: TimelineData | null = null;
  private blockEls: HTMLElement[] = [];
  private frame = 0;
  private windowFrames: number;
  private installed: EditorView | null = null;
  private dragging = false;

  constructor(
    private readonly callbacks: TimelineCallbacks,
    defaultWindow: number,
    /** Called when the window of an infinite run changes (the scrubber follows it). */
    private readonly onWindow: (frames: number) => void = () => {},
  ) {
    this.windowFrames = defaultWindow;
    this.root = document.createElement('section');
    this.root.className = 'timeline';
    this.root.setAttribute('data-testid', 'timeline');
    const bar = document.createElement('div');
    bar.className = 'timeline-bar';
    const title = document.createElement('h2');
    title.textContent = 'Timeline';
    this.note = document.createElement('span');
    this.note.className = 'muted timeline-note';
    this.windowBox = document.createElement('label');
    this.windowBox.className = 'timeline-window';
    this.windowBox.title = 'Frames shown of an infinite run (the scrubber covers the same window)';
    this.windowInput = document.createElement('input');
    this.windowInput.type = 'number';
    this.windowInput.min = '2';
    this.windowInput.max = '100000';
    this.windowInput.step = '1';
    this.windowInput.value = String(defaultWindow);
    this.windowInput.setAttribute('data-testid', 'timeline-window');
    this.windowInput.addEventListener('change', () => {
      const v = Math.floor(Number(this.windowInput.value));
      if (!Number.isFinite(v) || v < 2) {
        this.windowInput.value = String(this.windowFrames);
        return;
      }
      this.windowFrames = Math.min(100_000, v);
      this.windowInput.value = String(this.windowFrames);
      this.onWindow(this.windowFrames);
      this.draw();
    });
    this.windowBox.append('window 0–', this.windowInput, ' frames');
    bar.append(title, this.note, this.windowBox);
    this.tracks = document.createElement('div');
    this.tracks.className = 'timeline-tracks';
    this.tracks.setAttribute('data-testid', 'timeline-tracks');
    this.head = document.createElement('div');
    this.head.className = 'timeline-playhead';
    this.head.setAttribute('data-testid', 'timeline-playhead');
    this.root.append(bar, this.tracks);
    this.tracks.addEventListener('pointerdown', (e) => this.press(e));
    this.tracks.addEventListener('pointermove', (e) => {
      if (this.dragging) this.seekAt(e.clientX);
    });
    const stop = (): void => {
      this.dragging = false;
    };
    this.tracks.addEventListener('pointerup', stop);
    this.tracks.addEventListener('pointercancel', stop);
    this.draw();
  }

  /** Frames shown: the run's, or the window of an infinite one. */
  shown(): number {
    const n = this.data?.length ?? 0;
    return n === Infinity ? this.windowFrames : Math.max(1, n);
  }

  /** The window of infinite runs, in frames. */
  get window(): number {
    return this.windowFrames;
  }

  /** Replaces the timeline (`null`: the program made no run that can be described). */
  set(data: TimelineData | null): void {
    this.data = data;
    this.install();
    this.draw();
    this.highlightCursor();
  }

  /** Moves the playhead to the player's frame (an infinite run wraps around the window). */
  playhead(frame: number): void {
    this.frame = frame;
    this.placeHead();
  }

  private placeHead(): void {
    const n = this.shown();
    const f = this.data?.length === Infinity ? this.frame % n : Math.min(this.frame, n - 1);
    this.head.style.left = `${((f + 0.5) / n) * 100}%`;
    this.head.dataset['frame'] = String(f);
    this.root.dataset['frame'] = String(this.frame);
  }

  private draw(): void {
    this.tracks.replaceChildren();
    this.blockEls = [];
    const d = this.data;
    this.windowBox.hidden = d?.length !== Infinity;
    this.root.dataset['length'] = String(d?.length ?? 0);
    this.root.dataset['shown'] = String(this.shown());
    if (!d || d.blocks.length === 0) {
      this.note.textContent = d ? 'nothing to show' : 'no run to show: the program returned no described run';
      this.tracks.style.height = `${ROW}px`;
      this.root.dataset['blocks'] = '0';
      return;
    }
    this.note.textContent = d.note ?? '';
    const n = this.shown();
    this.tracks.style.height = `${d.rows * ROW}px`;
    let ghosts = 0;
    d.blocks.forEach((b, i) => {
      const el = this.blockEl(b, i, b.start, n, false);
      if (el) this.blockEls[i] = el;
      if (b.period !== null) {
        // Further passes of a repeat/loop: ghosts of the subtree of its first pass.
        const end = Math.min(b.end, n);
        for (let k = 1; b.start + k * b.period < end && ghosts < MAX_GHOSTS; k++) {
          for (let j = i + 1; j <= b.last && ghosts < MAX_GHOSTS; j++) {
            const c = d.blocks[j] as TimelineBlock;
            if (this.blockEl(c, j, c.start + k * b.period, n, true, b.end)) ghosts++;
          }
        }
      }
    });
    this.root.dataset['blocks'] = String(d.blocks.length);
    this.tracks.append(this.head);
    this.placeHead();
  }

  /** Draws block `b` (index `i`) from frame `start`; `null` when it is out of view. */
  private blockEl(b: TimelineBlock, i: number, start: number, n: number, ghost: boolean, clipEnd = Infinity): HTMLElement | null {
    const end = Math.min(start + (b.end - b.start), clipEnd, n);
    if (start >= n || end <= start) return null;
    const el = document.createElement('div');
    el.className = ghost ? 'timeline-block ghost' : 'timeline-block';
    el.dataset['kind'] = b.kind;
    el.dataset['index'] = String(i);
    el.dataset['start'] = String(start);
    el.dataset['end'] = String(b.end === Infinity && !ghost ? 'Infinity' : end);
    if (!ghost) el.setAttribute('data-testid', 'timeline-block');
    if (b.source) el.dataset['line'] = String(b.source.line);
    el.style.left = `${(start / n) * 100}%`;
    el.style.width = `${((end - start) / n) * 100}%`;
    el.style.top = `${b.row * ROW}px`;
    el.title = `${b.label}\nframes ${b.start}–${b.end === Infinity ? '∞' : b.end}${b.source ? `\nline ${b.source.line}` : ''}`;
    el.textContent = b.label;
    this.tracks.append(el);
    return el;
  }

  private press(e: PointerEvent): void {
    if (e.button !== 0) return;
    this.dragging = true;
    this.tracks.setPointerCapture?.(e.pointerId);
    const target = e.target instanceof HTMLElement ? e.target.closest<HTMLElement>('.timeline-block') : null;
    if (target) this.select(Number(target.dataset['index']));
    this.seekAt(e.clientX);
  }

  private seekAt(clientX: number): void {
    const r = this.tracks.getBoundingClientRect();
    if (r.width <= 0) return;
    const n = this.shown();
    const f = Math.max(0, Math.min(n - 1, Math.floor(((clientX - r.left) / r.width) * n)));
    this.callbacks.seek(f);
  }

  /** Selects the code of block `i` in the editor, and marks it. */
  private select(i: number): void {
    const b = this.data?.blocks[i];
    const view = this.callbacks.view();
    if (!b || !view) return;
    for (const el of this.blockEls) el?.classList.toggle('selected', el === this.blockEls[i]);
    this.root.dataset['selected'] = String(i);
    if (!b.source) return;
    const range = toOffsets(view, b.source);
    if (!range) return;
    view.dispatch({ selection: { anchor: range.from, head: range.to }, effects: [markEffect.of(range), EditorView.scrollIntoView(range.from, { y: 'nearest' })] });
  }

  /** Installs the editor side (the mark and the cursor listener) once the view exists. */
  private install(): void {
    const view = this.callbacks.view();
    if (!view || this.installed === view) return;
    this.installed = view;
    const ext: Extension = [
      markField,
      EditorView.updateListener.of((u) => {
        if (u.selectionSet || u.docChanged) this.highlightCursor();
      }),
    ];
    view.dispatch({ effects: StateEffect.appendConfig.of(ext) });
  }

  /** Highlights the blocks built by the innermost call around the cursor. */
  private highlightCursor(): void {
    const view = this.installed;
    const d = this.data;
    if (!view || !d) return;
    const pos = view.state.selection.main.head;
    let best = Infinity;
    const hits: number[] = [];
    d.blocks.forEach((b, i) => {
      if (!b.source) return;
      const r = toOffsets(view, b.source);
      if (!r || pos < r.from || pos > r.to) return;
      const size = r.to - r.from;
      if (size < best) {
        best = size;
        hits.length = 0;
      }
      if (size === best) hits.push(i);
    });
    this.blockEls.forEach((el, i) => el?.classList.toggle('current', hits.includes(i)));
    this.root.dataset['current'] = hits.join(',');
  }
}

/** Document offsets of a source range, or `null` when it is outside the document. */
function toOffsets(view: EditorView, s: SourceRange): { from: number; to: number } | null {
  const doc = view.state.doc;
  if (s.line > doc.lines || s.endLine > doc.lines) return null;
  const from = Math.min(doc.line(s.line).from + s.column - 1, doc.line(s.line).to);
  const to = Math.min(doc.line(s.endLine).from + s.endColumn - 1, doc.line(s.endLine).to);
  return to >= from ? { from, to } : null;
}
