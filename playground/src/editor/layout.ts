/**
 * The editor page's layout: three resizable panes (gallery | editor | canvas and output) with a
 * split between the canvas and the output below it, a full-size canvas view, and on a narrow
 * screen (≤ 700 px) tabs that show one of Code, Canvas and Output.
 *
 * - Handles are `role="separator"` elements: drag them, or focus them (Tab) and use the arrow
 *   keys (Shift: larger steps), Home and End. Sizes are kept in localStorage (`kinema:layout`,
 *   `{ "version": 1, "gallery": px, "side": px, "canvas": px }`); unreadable or out-of-range
 *   values fall back to the defaults.
 * - The runner's canvas keeps its 640 × 400 drawing buffer (screenshots and exports do not depend
 *   on the layout); the iframe is scaled to fit its pane (`--canvas-scale`), keeping the aspect.
 * - Full size: the canvas fills the window with the transport and the timeline strip under it
 *   (the strip, when given, stays usable: seeking, playhead; its toggle in the transport bar hides
 *   it and the canvas takes its room; the choice is kept in `kinema:layout` as `fullTimeline`);
 *   Escape or the button leaves.
 * @module
 */
import './layout.css';

/** The elements the layout arranges (built by main.ts). */
export interface LayoutParts {
  /** The grid holding gallery, editor host and side. */
  readonly main: HTMLElement;
  readonly gallery: HTMLElement;
  readonly editorHost: HTMLElement;
  /** The canvas-and-output column. */
  readonly side: HTMLElement;
  readonly runnerBox: HTMLElement;
  readonly transportBar: HTMLElement;
  /** The first element of the output part of the side column (the split goes before it). */
  readonly below: HTMLElement;
  /** The timeline panel, kept under the transport in the full-size view. */
  readonly timeline?: HTMLElement;
  readSetting(key: string): string | null;
  writeSetting(key: string, value: string | null): void;
}

/** The runner's canvas size in CSS pixels. */
export const CANVAS_WIDTH = 640;
export const CANVAS_HEIGHT = 400;
/** The width below which the page shows tabs. */
export const PHONE_MAX_WIDTH = 700;
const LAYOUT_KEY = 'kinema:layout';

/** The pane sizes, px. */
export interface PaneSizes {
  gallery: number;
  side: number;
  canvas: number;
}

/** The page's tabs on a narrow screen. */
export type Tab = 'code' | 'canvas' | 'output';

/** What {@link installLayout} returns. */
export interface Layout {
  /** Sizes now, the full-size flag, the tab, the canvas scale (tests read this). */
  state(): { sizes: PaneSizes; full: boolean; tab: Tab; phone: boolean; scale: number; fullTimeline: boolean };
  setFull(full: boolean): void;
  /** Shows or hides the timeline strip of the full-size view. */
  setFullTimeline(shown: boolean): void;
  setTab(tab: Tab): void;
}

const DEFAULTS: PaneSizes = { gallery: 200, side: 664, canvas: CANVAS_HEIGHT };
const LIMITS: Record<keyof PaneSizes, [number, number]> = { gallery: [120, 480], side: [280, 2400], canvas: [120, 1600] };

function clamp(v: number, [lo, hi]: [number, number]): number {
  return Math.min(hi, Math.max(lo, v));
}

/** Reads the stored sizes; anything unreadable falls back to the defaults. */
export function readSizes(text: string | null): PaneSizes {
  const sizes = { ...DEFAULTS };
  if (text === null) return sizes;
  try {
    const v = JSON.parse(text) as Record<string, unknown>;
    if (typeof v !== 'object' || v === null || v['version'] !== 1) return sizes;
    for (const k of Object.keys(DEFAULTS) as (keyof PaneSizes)[]) {
      const n = v[k];
      if (typeof n === 'number' && Number.isFinite(n)) sizes[k] = clamp(Math.round(n), LIMITS[k]);
    }
  } catch {
    // Unreadable: the defaults.
  }
  return sizes;
}

/** Whether the full-size view shows the timeline strip (stored `fullTimeline`; shown unless `false`). */
export function readFullTimeline(text: string | null): boolean {
  if (text === null) return true;
  try {
    const v = JSON.parse(text) as Record<string, unknown>;
    return !(typeof v === 'object' && v !== null && v['fullTimeline'] === false);
  } catch {
    return true;
  }
}

function el<K extends keyof HTMLElementTagNameMap>(tag: K, attrs: Record<string, string> = {}, ...children: (Node | string)[]): HTMLElementTagNameMap[K] {
  const e = document.createElement(tag);
  for (const [k, v] of Object.entries(attrs)) e.setAttribute(k, v);
  e.append(...children);
  return e;
}

/** Arranges the page; call once after the elements are in the document. */
export function installLayout(parts: LayoutParts): Layout {
  const { main, gallery, editorHost, side, runnerBox, transportBar, below, timeline } = parts;
  const sizes = readSizes(parts.readSetting(LAYOUT_KEY));
  let fullTimeline = readFullTimeline(parts.readSetting(LAYOUT_KEY));
  let full = false;
  let tab: Tab = 'code';
  let scale = 1;
  const phoneQuery = window.matchMedia(`(max-width: ${PHONE_MAX_WIDTH}px)`);

  main.classList.add('kin-layout');

  const save = (): void => parts.writeSetting(LAYOUT_KEY, JSON.stringify({ version: 1, ...sizes, fullTimeline }));

  /** The largest the side column may be now (the editor keeps at least 240 px). */
  const sideMax = (): number => Math.max(LIMITS.side[0], window.innerWidth - gallery.getBoundingClientRect().width - 12 - 240);

  function apply(): void {
    main.style.setProperty('--gallery-w', `${sizes.gallery}px`);
    main.style.setProperty('--side-w', `${sizes.side}px`);
    fit();
    for (const h of handles) h.sync();
  }

  /** Scales the canvas to its pane (or the window, at full size). */
  function fit(): void {
    let w: number;
    let h: number;
    if (full) {
      w = window.innerWidth - 16;
      // The timeline strip (when shown) keeps its height under the transport; the canvas gets the rest.
      const strip = timeline && fullTimeline ? timeline.getBoundingClientRect().height + 8 : 0;
      h = window.innerHeight - transportBar.getBoundingClientRect().height - strip - 24;
    } else {
      const style = getComputedStyle(side);
      w = side.clientWidth - parseFloat(style.paddingLeft) - parseFloat(style.paddingRight);
      h = phoneQuery.matches ? Infinity : sizes.canvas;
    }
    // A pane not laid out (or hidden, as on a phone's Code tab) keeps the scale it had.
    if (!(w > 0) || !(h > 0)) return;
    scale = Math.max(0.1, Math.min(w / CANVAS_WIDTH, h / CANVAS_HEIGHT));
    // Whole CSS pixels in both directions (a multiple of 8 × 5), so the scaled iframe fills its box exactly.
    const cw = Math.max(8, Math.floor((CANVAS_WIDTH * scale) / 8) * 8);
    const ch = (cw * CANVAS_HEIGHT) / CANVAS_WIDTH;
    runnerBox.style.width = `${cw}px`;
    runnerBox.style.height = `${ch}px`;
    runnerBox.style.setProperty('--canvas-scale', String(cw / CANVAS_WIDTH));
    // At scale 1 the iframe has no transform at all (no extra compositing of the runner's canvas).
    runnerBox.classList.toggle('kin-scaled', cw !== CANVAS_WIDTH);
    side.style.setProperty('--canvas-w', `${cw}px`);
    document.documentElement.dataset['canvasScale'] = (cw / CANVAS_WIDTH).toFixed(4);
  }

  // ---- handles
  interface Handle {
    readonly element: HTMLElement;
    sync(): void;
  }
  const handles: Handle[] = [];

  /**
   * A separator that resizes `key`: `sign` +1 when dragging right/down grows it, -1 when it
   * shrinks it. `vertical`: a vertical bar between columns (drags in x).
   */
  function handle(key: keyof PaneSizes, label: string, vertical: boolean, sign: 1 | -1, max: () => number): Handle {
    const element = el('div', {
      role: 'separator',
      tabindex: '0',
      'aria-orientation': vertical ? 'vertical' : 'horizontal',
      'aria-label': label,
      title: `${label} (drag, or arrow keys)`,
      class: `kin-split ${vertical ? 'kin-split-v' : 'kin-split-h'}`,
      'data-testid': `split-${key}`,
    });
    const set = (v: number): void => {
      sizes[key] = Math.round(clamp(v, [LIMITS[key][0], Math.max(LIMITS[key][0], Math.min(LIMITS[key][1], max()))]));
      apply();
      save();
    };
    /** The size shown now (the grid may give a column less than asked for). */
    const shown = (): number => {
      if (key === 'gallery') return Math.round(gallery.getBoundingClientRect().width);
      if (key === 'side') return Math.round(side.getBoundingClientRect().width);
      return Math.min(sizes.canvas, Math.round(CANVAS_HEIGHT * scale));
    };
    element.addEventListener('pointerdown', (e) => {
      if (e.button !== 0) return;
      e.preventDefault();
      element.setPointerCapture(e.pointerId);
      element.focus();
      const start = vertical ? e.clientX : e.clientY;
      const from = shown();
      main.classList.add('kin-dragging');
      const move = (m: PointerEvent): void => set(from + sign * ((vertical ? m.clientX : m.clientY) - start));
      const up = (): void => {
        main.classList.remove('kin-dragging');
        element.removeEventListener('pointermove', move);
        element.removeEventListener('pointerup', up);
        element.removeEventListener('pointercancel', up);
      };
      element.addEventListener('pointermove', move);
      element.addEventListener('pointerup', up);
      element.addEventListener('pointercancel', up);
    });
    element.addEventListener('keydown', (e) => {
      const grow = vertical ? (sign > 0 ? 'ArrowRight' : 'ArrowLeft') : sign > 0 ? 'ArrowDown' : 'ArrowUp';
      const shrink = vertical ? (sign > 0 ? 'ArrowLeft' : 'ArrowRight') : sign > 0 ? 'ArrowUp' : 'ArrowDown';
      const step = e.shiftKey ? 64 : 16;
      const now = shown();
      let handled = true;
      if (e.key === grow) set(now + step);
      else if (e.key === shrink) set(now - step);
      else if (e.key === 'Home') set(LIMITS[key][0]);
      else if (e.key === 'End') set(max());
      else if (e.key === 'Enter') set(DEFAULTS[key]);
      else handled = false;
      if (handled) {
        // The page's frame-stepping keys do not apply to a focused handle.
        e.preventDefault();
        e.stopPropagation();
      }
    });
    const h: Handle = {
      element,
      sync() {
        element.setAttribute('aria-valuemin', String(LIMITS[key][0]));
        element.setAttribute('aria-valuemax', String(Math.round(Math.max(LIMITS[key][0], Math.min(LIMITS[key][1], max())))));
        element.setAttribute('aria-valuenow', String(shown()));
      },
    };
    handles.push(h);
    return h;
  }

  main.insertBefore(handle('gallery', 'Resize the programs list', true, 1, () => window.innerWidth - 12 - 240 - LIMITS.side[0]).element, editorHost);
  main.insertBefore(handle('side', 'Resize the editor and the canvas', true, -1, sideMax).element, side);
  side.insertBefore(handle('canvas', 'Resize the canvas and the output', false, 1, () => LIMITS.canvas[1]).element, below);

  // ---- full size
  const fullBtn = el('button', { 'data-testid': 'fullsize', 'aria-pressed': 'false', title: 'Full-size canvas (Escape leaves)', class: 'kin-full-btn', 'aria-label': 'Full-size canvas' });
  const fullIcon = (full: boolean): SVGSVGElement => {
    const svg = document.createElementNS('http://www.w3.org/2000/svg', 'svg');
    svg.setAttribute('viewBox', '0 0 16 16');
    svg.setAttribute('width', '14');
    svg.setAttribute('height', '14');
    svg.setAttribute('aria-hidden', 'true');
    const p = document.createElementNS('http://www.w3.org/2000/svg', 'path');
    // Four corners pointing out (enter) or in (leave).
    p.setAttribute('d', full ? 'M4 1h2v5H1V4h3zM10 1h2v3h3v2h-5zM1 10h5v5H4v-3H1zM10 10h5v2h-3v3h-2z' : 'M1 1h5v2H3v3H1zM10 1h5v5h-2V3h-3zM1 10h2v3h3v2H1zM13 10h2v5h-5v-2h3z');
    p.setAttribute('fill', 'currentColor');
    svg.append(p);
    return svg;
  };
  fullBtn.append(fullIcon(false));
  fullBtn.addEventListener('click', () => setFull(!full));
  // In the full-size view: show or hide the timeline strip under the transport.
  const stripBtn = el('button', { 'data-testid': 'fullsize-timeline', class: 'kin-strip-btn', title: 'Show or hide the timeline under the canvas', 'aria-pressed': String(fullTimeline) }, 'Timeline');
  stripBtn.hidden = true;
  stripBtn.addEventListener('click', () => setFullTimeline(!fullTimeline));
  if (timeline) {
    timeline.dataset['fullsize'] = 'strip';
    transportBar.append(stripBtn);
  }
  transportBar.append(fullBtn);
  function setFullTimeline(v: boolean): void {
    fullTimeline = v;
    stripBtn.setAttribute('aria-pressed', String(v));
    side.classList.toggle('kin-full-no-timeline', !v);
    save();
    fit();
  }
  side.classList.toggle('kin-full-no-timeline', !fullTimeline);
  function setFull(v: boolean): void {
    if (full === v) return;
    full = v;
    side.classList.toggle('kin-full', full);
    document.documentElement.classList.toggle('kin-full-page', full);
    fullBtn.setAttribute('aria-pressed', String(full));
    fullBtn.replaceChildren(fullIcon(full));
    fullBtn.title = full ? 'Leave full size (Escape)' : 'Full-size canvas (Escape leaves)';
    stripBtn.hidden = !full || !timeline;
    fit();
  }
  document.addEventListener(
    'keydown',
    (e) => {
      if (e.key === 'Escape' && full) {
        e.preventDefault();
        setFull(false);
      }
    },
    true,
  );

  // ---- tabs (narrow screens)
  const tabs = el('div', { class: 'kin-tabs', role: 'tablist', 'aria-label': 'View' });
  const tabButtons = new Map<Tab, HTMLButtonElement>();
  for (const [t, label] of [
    ['code', 'Code'],
    ['canvas', 'Canvas'],
    ['output', 'Output'],
  ] as const) {
    const b = el('button', { role: 'tab', 'data-testid': `tab-${t}`, 'data-tab': t }, label);
    b.addEventListener('click', () => setTab(t));
    b.addEventListener('keydown', (e) => {
      if (e.key !== 'ArrowLeft' && e.key !== 'ArrowRight') return;
      e.preventDefault();
      e.stopPropagation();
      const order: Tab[] = ['code', 'canvas', 'output'];
      const next = order[(order.indexOf(t) + (e.key === 'ArrowRight' ? 1 : 2)) % 3] as Tab;
      setTab(next);
      tabButtons.get(next)?.focus();
    });
    tabButtons.set(t, b);
    tabs.append(b);
  }
  main.before(tabs);
  function setTab(t: Tab): void {
    tab = t;
    main.dataset['tab'] = t;
    for (const [k, b] of tabButtons) {
      b.setAttribute('aria-selected', String(k === t));
      b.tabIndex = k === t ? 0 : -1;
    }
    fit();
  }
  // A phone opens on the canvas: the program is what one comes to see (the runner draws only while shown).
  setTab('canvas');

  new ResizeObserver(() => fit()).observe(side);
  // A new program's timeline may have more or fewer rows: the full-size canvas refits to the rest.
  if (timeline) new ResizeObserver(() => (full ? fit() : undefined)).observe(timeline);
  window.addEventListener('resize', () => apply());
  phoneQuery.addEventListener('change', () => apply());
  apply();

  return {
    state: () => ({ sizes: { ...sizes }, full, tab, phone: phoneQuery.matches, scale, fullTimeline }),
    setFull,
    setFullTimeline,
    setTab,
  };
}
