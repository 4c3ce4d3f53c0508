/**
 * The plot panel: each registered plot drawn on a 2-D canvas, one line per numeric component,
 * with the playhead as a vertical line (only on plots over the run's base: a plot on a base of its
 * own, such as a palette or a texture's texels, is not a function of time and has none).
 * @module
 */
import type { PlotData } from '../shared/protocol.js';

const COLORS = ['#4fc3f7', '#ffb74d', '#81c784', '#e57373', '#ba68c8', '#fff176', '#90a4ae', '#f06292'];
const W = 300;
const H = 110;
const PAD = 6;

interface Drawn {
  readonly data: PlotData;
  readonly canvas: HTMLCanvasElement;
  /** Per series: where its value at the playhead is shown. */
  readonly readouts: HTMLElement[];
  readonly min: number;
  readonly max: number;
}

/** The plot panel. */
export class PlotPanel {
  private drawn: Drawn[] = [];
  private frame = 0;
  private playerLength = 1;

  /** `onSeek(frame)` is called when a plot is clicked or dragged on. */
  constructor(
    private readonly root: HTMLElement,
    private readonly onSeek: (frame: number) => void = () => {},
  ) {}

  /** Replaces the plots. */
  set(plots: readonly PlotData[]): void {
    this.root.replaceChildren();
    this.drawn = [];
    if (plots.length === 0) {
      const empty = document.createElement('p');
      empty.className = 'muted';
      empty.textContent = 'No plots. Call plot(name, stream) or stage.plot(name, stream, base) in the program.';
      this.root.append(empty);
      return;
    }
    for (const data of plots) {
      const box = document.createElement('figure');
      box.className = 'plot';
      box.setAttribute('data-testid', 'plot');
      box.dataset['name'] = data.name;
      box.dataset['samples'] = String(data.index.length);
      box.dataset['series'] = String(data.series.length);
      // A plot on a base of its own (a palette, a texture's texels) is not a function of the run's time.
      box.dataset['playhead'] = data.sameBase ? 'moving' : 'none';
      const caption = document.createElement('figcaption');
      const title = document.createElement('strong');
      title.textContent = data.name;
      caption.append(title);
      const readouts: HTMLElement[] = [];
      data.series.forEach((s, k) => {
        const key = document.createElement('span');
        key.className = 'plot-key';
        key.style.color = COLORS[k % COLORS.length] as string;
        const value = document.createElement('b');
        // A scalar's only series needs no label: its value says it all.
        if (s.label !== 'value') key.append(`${s.label} `);
        key.append(value);
        readouts.push(value);
        caption.append(' ', key);
      });
      const canvas = document.createElement('canvas');
      canvas.width = W * 2;
      canvas.height = H * 2;
      canvas.style.width = `${W}px`;
      canvas.style.height = `${H}px`;
      let min = Infinity;
      let max = -Infinity;
      for (const s of data.series) {
        for (const v of s.values) {
          if (Number.isFinite(v)) {
            if (v < min) min = v;
            if (v > max) max = v;
          }
        }
      }
      if (!Number.isFinite(min)) {
        min = 0;
        max = 1;
      } else if (min === max) {
        min -= 1;
        max += 1;
      }
      const range = document.createElement('span');
      range.className = 'plot-range muted';
      range.textContent = ` ${fmt(min)} … ${fmt(max)}, ${data.length} frames`;
      caption.append(range);
      box.append(caption, canvas);
      if (data.note) {
        const note = document.createElement('p');
        note.className = 'plot-note muted';
        note.textContent = data.note;
        box.append(note);
      }
      this.root.append(box);
      this.drawn.push({ data, canvas, readouts, min, max });
      if (!data.sameBase) continue;
      // Clicking or dragging on a plot seeks the player to the frame under the pointer.
      canvas.title = 'Click or drag to seek';
      const seekAt = (e: PointerEvent): void => {
        const r = canvas.getBoundingClientRect();
        const u = Math.min(1, Math.max(0, (e.clientX - r.left - PAD) / (r.width - 2 * PAD)));
        const plotFrame = u * Math.max(0, data.length - 1);
        const frame = data.sameBase || this.playerLength <= 1 ? plotFrame : (plotFrame / Math.max(1, data.length - 1)) * (this.playerLength - 1);
        this.onSeek(Math.round(frame));
      };
      canvas.addEventListener('pointerdown', (e) => {
        canvas.setPointerCapture(e.pointerId);
        seekAt(e);
      });
      canvas.addEventListener('pointermove', (e) => {
        if (canvas.hasPointerCapture(e.pointerId)) seekAt(e);
      });
    }
    this.redraw();
  }

  /** Moves the playhead. */
  playhead(frame: number, playerLength: number): void {
    if (frame === this.frame && playerLength === this.playerLength) return;
    this.frame = frame;
    this.playerLength = playerLength;
    this.redraw();
  }

  private redraw(): void {
    for (const d of this.drawn) draw(d, this.frame, this.playerLength);
  }
}

function fmt(v: number): string {
  return Math.abs(v) >= 1000 || (Math.abs(v) < 0.01 && v !== 0) ? v.toExponential(2) : String(Math.round(v * 1000) / 1000);
}

function draw(d: Drawn, frame: number, playerLength: number): void {
  const ctx = d.canvas.getContext('2d');
  if (!ctx) return;
  const { data, min, max } = d;
  ctx.setTransform(2, 0, 0, 2, 0, 0);
  ctx.clearRect(0, 0, W, H);
  ctx.fillStyle = '#0d1117';
  ctx.fillRect(0, 0, W, H);
  const n = data.length;
  const x = (i: number): number => PAD + (n <= 1 ? 0 : (i / (n - 1)) * (W - 2 * PAD));
  const y = (v: number): number => H - PAD - ((v - min) / (max - min)) * (H - 2 * PAD);
  // Zero line when it is in range.
  if (min < 0 && max > 0) {
    ctx.strokeStyle = '#30363d';
    ctx.lineWidth = 1;
    ctx.beginPath();
    ctx.moveTo(PAD, y(0));
    ctx.lineTo(W - PAD, y(0));
    ctx.stroke();
  }
  data.series.forEach((s, k) => {
    ctx.strokeStyle = COLORS[k % COLORS.length] as string;
    ctx.lineWidth = 1.5;
    ctx.beginPath();
    let pen = false;
    s.values.forEach((v, j) => {
      if (!Number.isFinite(v)) {
        pen = false;
        return;
      }
      const px = x(data.index[j] as number);
      const py = y(v);
      if (pen) ctx.lineTo(px, py);
      else ctx.moveTo(px, py);
      pen = true;
    });
    if (s.values.length === 1) ctx.arc(x(0), y(s.values[0] as number), 2, 0, 2 * Math.PI);
    ctx.stroke();
  });
  // No playhead on a plot whose base is not the run's (its values are not a function of time).
  if (!data.sameBase) {
    for (const r of d.readouts) r.textContent = '';
    return;
  }
  // The playhead: the player's frame on the plot's own frames.
  const f = data.sameBase ? (playerLength > n ? frame % n : Math.min(frame, n - 1)) : playerLength <= 1 ? 0 : (frame / (playerLength - 1)) * (n - 1);
  const count = data.index.length;
  const j = count <= 1 || n <= 1 ? 0 : Math.min(count - 1, Math.max(0, Math.round((f / (n - 1)) * (count - 1))));
  data.series.forEach((s, k) => {
    const r = d.readouts[k];
    const v = s.values[j];
    if (r) r.textContent = v === undefined ? '' : fmt(v);
  });
  ctx.strokeStyle = '#f85149';
  ctx.lineWidth = 1;
  ctx.beginPath();
  ctx.moveTo(x(f), 0);
  ctx.lineTo(x(f), H);
  ctx.stroke();
}
