/**
 * What the editor has open, and the list of it: the user's own programs (New, Duplicate, Rename,
 * Delete with undo), shared programs opened from links (unsaved drafts until Save), and the
 * gallery examples, each marked when the user has an edited copy of it (Reset goes back to the
 * original).
 *
 * Laws: an edit changes only the open item (its own program, its example's edited copy, or the
 * open draft); New, Duplicate and Save always make a program with a title no other saved program
 * has; a share link never replaces a saved program nor another draft: every link opened makes a
 * draft of its own (or opens the unedited draft of the same program and title it made before),
 * stored like a program (edits included) until Save keeps it or Discard (with Undo) drops it, so
 * opening a second link, an example or reloading loses nothing. Storage: `programs-store.ts`.
 * @module
 */
import { examples, exampleBySlug, type Example } from '../shared/examples.js';
import { ProgramStore, cleanTitle, sourceTitle, type Program, type SaveResult } from './programs-store.js';

/** What is open in the editor. */
export type Opened =
  | { readonly kind: 'example'; readonly example: Example }
  | { readonly kind: 'program'; readonly id: string }
  | { readonly kind: 'draft'; readonly id: string };

/** How to open something. */
export interface OpenOptions {
  readonly frame: number;
  readonly playing: boolean;
  /** Put it in the address bar (`?example=` / `?program=`). */
  readonly pushUrl: boolean;
}

/** What the page provides. */
export interface ProgramsHost {
  /** The gallery pane, filled by {@link Programs}. */
  readonly root: HTMLElement;
  /** The header's Reset button: enabled for an edited example. */
  readonly resetButton: HTMLButtonElement;
  /** The editor's text. */
  source(): string;
  /** Replaces the editor's text without treating it as an edit. */
  setSource(source: string): void;
  /** Something was opened: run it at `frame`. `example` is the gallery example, or `null`. */
  opened(what: { readonly example: Example | null; readonly title: string; readonly frame: number; readonly playing: boolean }): void;
  /** Runs the editor's text again (after Reset). */
  rerun(): void;
  /** A short message. */
  toast(text: string): void;
  /** Reads and writes small settings (`kinema:last`). */
  readSetting(key: string): string | null;
  writeSetting(key: string, value: string | null): void;
}

/** The source of a new program. */
export const NEW_PROGRAM = `import { baseWith, linear, map, numberInterp, run, withTime } from '@kinema/core';
import type { Player, Stage } from '@kinema/webgl';
import * as THREE from 'three';

/** A dot sliding from left to right. */
export const x = linear(numberInterp, -1.5, 1.5);

export default function program(stage: Stage): Player {
  const scene = new THREE.Scene();
  scene.background = new THREE.Color(0x15181e);
  const camera = new THREE.OrthographicCamera(-2, 2, 1.25, -1.25, 0.1, 10);
  camera.position.z = 5;
  const dot = new THREE.Mesh(new THREE.CircleGeometry(0.15, 32), new THREE.MeshBasicMaterial({ color: 0x4fc3f7 }));
  scene.add(dot);
  stage.show(scene, camera);
  plot('x', x);
  return run(withTime(map(x, (v) => () => { dot.position.x = v; }), stage.time), baseWith(60));
}
`;

const LAST_KEY = 'kinema:last';

function el<K extends keyof HTMLElementTagNameMap>(tag: K, attrs: Record<string, string> = {}, ...children: (Node | string)[]): HTMLElementTagNameMap[K] {
  const e = document.createElement(tag);
  for (const [k, v] of Object.entries(attrs)) e.setAttribute(k, v);
  e.append(...children);
  return e;
}

function plainText(md: string): string {
  return md.replace(/`([^`]*)`/g, '$1');
}

/** The programs pane and what is open. */
export class Programs {
  private opened: Opened | null = null;
  private deleted: { program: Program; index: number } | null = null;
  private renaming = false;
  private problem: string | null = null;
  /** Set while the editor's text is replaced by the page, not typed. */
  private loading = false;

  constructor(
    private readonly host: ProgramsHost,
    readonly store: ProgramStore,
  ) {
    if (store.notices.length > 0) this.problem = store.notices.join(' ');
    else if (!store.persistent) this.problem = 'Storage is not available here: programs are kept for this session only.';
    document.addEventListener('keydown', (e) => {
      if ((e.ctrlKey || e.metaKey) && !e.altKey && !e.shiftKey && e.key.toLowerCase() === 's') {
        // Everything else is saved as it is typed; Ctrl/Cmd+S saves a shared program.
        e.preventDefault();
        if (this.opened?.kind === 'draft') this.saveDraft();
        else host.toast(store.persistent ? 'Saved (edits are saved as you type)' : 'Storage is not available: not saved');
      }
    });
  }

  /** What is open. */
  get current(): Opened | null {
    return this.opened;
  }

  /** The title of what is open. */
  title(): string {
    const o = this.opened;
    if (!o) return 'Kinema';
    if (o.kind === 'example') return o.example.title;
    return this.store.get(o.id)?.title ?? (o.kind === 'draft' ? 'Shared program' : 'Untitled');
  }

  /** The title a share link carries (own and shared programs; an example's comes from its source). */
  shareTitle(): string | null {
    return this.opened && this.opened.kind !== 'example' ? this.title() : null;
  }

  private report(result: SaveResult): void {
    const before = this.problem;
    this.problem = result.ok ? null : result.reason;
    if (before !== this.problem) this.render();
  }

  /** The editor's text changed by typing (not by opening something). */
  changed(source: string): void {
    if (this.loading) return;
    const o = this.opened;
    if (!o) return;
    if (o.kind === 'example') {
      const wasEdited = this.store.edited(o.example.slug) !== null;
      this.report(this.store.setEdited(o.example.slug, source, o.example.source));
      if (wasEdited !== (this.store.edited(o.example.slug) !== null)) this.render();
    } else {
      // An own program or a draft: saved as it is typed.
      this.report(this.store.update(o.id, source));
    }
  }

  private setSource(source: string): void {
    this.loading = true;
    try {
      this.host.setSource(source);
    } finally {
      this.loading = false;
    }
  }

  private url(search: string, keepHash = false): void {
    const url = new URL(location.href);
    url.search = search;
    if (!keepHash) url.hash = '';
    history.replaceState(null, '', url);
  }

  private finishOpen(example: Example | null, opts: OpenOptions): void {
    this.renaming = false;
    document.title = `${this.title()} · Kinema playground`;
    this.render();
    this.host.opened({ example, title: this.title(), frame: opts.frame, playing: opts.playing });
  }

  /** Opens a gallery example: the user's edited copy, or with `original` the example itself. */
  openExample(example: Example, opts: OpenOptions & { readonly original?: boolean }): void {
    this.opened = { kind: 'example', example };
    this.setSource((opts.original ? null : this.store.edited(example.slug)) ?? example.source);
    this.host.writeSetting(LAST_KEY, example.slug);
    if (opts.pushUrl) this.url(`?example=${encodeURIComponent(example.slug)}`);
    this.finishOpen(example, opts);
  }

  /** Opens one of the user's programs or drafts; `false` when there is no such program. */
  openProgram(id: string, opts: OpenOptions): boolean {
    const p = this.store.get(id);
    if (!p) return false;
    this.opened = p.draft ? { kind: 'draft', id } : { kind: 'program', id };
    this.setSource(p.source);
    this.host.writeSetting(LAST_KEY, `program:${id}`);
    if (opts.pushUrl) this.url(`?program=${encodeURIComponent(id)}`);
    this.finishOpen(null, opts);
    return true;
  }

  /**
   * Opens a shared program (from a link) as a draft of its own, not saved yet: its title is the
   * link's `title`, else the program's `meta.title`, else "Shared program". A draft with the same
   * title and the very same source (unedited, e.g. the same link opened again) is reused instead
   * of a copy. The address bar then names the draft (`?program=<id>`), so a reload reopens it.
   */
  openShared(source: string, linkTitle: string | null, opts: Omit<OpenOptions, 'pushUrl'>): void {
    const title = cleanTitle(linkTitle ?? '') || sourceTitle(source) || 'Shared program';
    const same = this.store.list().find((p) => p.draft && p.title === title && p.source === source);
    let id: string;
    if (same) id = same.id;
    else {
      const { program, result } = this.store.createDraft(title, source);
      this.report(result);
      id = program.id;
    }
    this.opened = { kind: 'draft', id };
    this.setSource(source);
    this.host.writeSetting(LAST_KEY, `program:${id}`);
    this.url(`?program=${encodeURIComponent(id)}`);
    this.finishOpen(null, { ...opts, pushUrl: false });
    this.host.toast(same ? `Opened your unsaved “${title}” again` : `Opened “${title}” from a link: Save keeps it (it stays as an unsaved draft until then)`);
  }

  /** Opens what the page was asked for, else what was open last, else the first example. */
  start(request: { readonly slug: string | null; readonly program: string | null; readonly frame: number | null }): void {
    const frame = request.frame === null ? 0 : Math.max(0, Math.floor(request.frame) || 0);
    const deterministic = request.frame !== null;
    if (request.program !== null) {
      if (this.openProgram(request.program, { frame, playing: !deterministic, pushUrl: false })) return;
      this.host.toast(`No saved program '${request.program}'`);
    }
    if (request.slug !== null) {
      const ex = exampleBySlug(request.slug);
      // ?example=<slug>&frame=<k>: the original source at frame k, paused.
      if (ex) return this.openExample(ex, { frame, playing: !deterministic, pushUrl: false, original: deterministic });
      this.host.toast(`No example '${request.slug}'`);
    }
    const last = this.host.readSetting(LAST_KEY) ?? '';
    if (last.startsWith('program:') && this.openProgram(last.slice('program:'.length), { frame: 0, playing: true, pushUrl: false })) return;
    const ex = exampleBySlug(last) ?? examples[0];
    if (ex) this.openExample(ex, { frame: 0, playing: true, pushUrl: false });
  }

  /** Whether Reset applies (an edited example is open). */
  canRevert(): boolean {
    return this.opened?.kind === 'example' && this.store.edited(this.opened.example.slug) !== null;
  }

  /** Reset: the open example's original source (its edited copy is dropped). */
  revert(): void {
    const o = this.opened;
    if (o?.kind !== 'example') return;
    this.report(this.store.revert(o.example.slug));
    this.setSource(o.example.source);
    this.render();
    this.host.rerun();
    this.host.toast(`Reset ${o.example.title}`);
  }

  /** New: a program of its own from the template, opened, its title ready to be typed. */
  newProgram(): void {
    const { program, result } = this.store.create('Untitled', NEW_PROGRAM);
    this.report(result);
    this.deleted = null;
    this.openProgram(program.id, { frame: 0, playing: true, pushUrl: true });
    this.startRename();
  }

  /** Duplicate: a new program with the open item's current text. */
  duplicate(): void {
    const { program, result } = this.store.create(`${this.title()} (copy)`, this.host.source());
    this.report(result);
    this.openProgram(program.id, { frame: 0, playing: true, pushUrl: true });
    this.host.toast(`Duplicated as “${program.title}”`);
  }

  /** Save (a draft): it becomes a program of the user's own with a title no saved program has, never replacing one. */
  saveDraft(): void {
    const o = this.opened;
    if (o?.kind !== 'draft') return;
    this.report(this.store.update(o.id, this.host.source()));
    const kept = this.store.keep(o.id);
    if (!kept) return;
    const { program, result } = kept;
    this.report(result);
    this.opened = { kind: 'program', id: program.id };
    this.host.writeSetting(LAST_KEY, `program:${program.id}`);
    this.url(`?program=${encodeURIComponent(program.id)}`);
    document.title = `${program.title} · Kinema playground`;
    this.render();
    this.host.toast(result.ok ? `Saved “${program.title}”` : result.reason);
  }

  /** Rename: the open program's title becomes a text field (Enter keeps, Escape cancels). */
  startRename(): void {
    if (this.opened?.kind !== 'program' && this.opened?.kind !== 'draft') return;
    this.renaming = true;
    this.render();
    const input = this.host.root.querySelector<HTMLInputElement>('[data-testid="program-title-input"]');
    input?.focus();
    input?.select();
  }

  private finishRename(value: string | null): void {
    if (!this.renaming) return;
    this.renaming = false;
    const o = this.opened;
    if (value !== null && cleanTitle(value) !== '') {
      if (o?.kind === 'program' || o?.kind === 'draft') {
        const { result } = this.store.rename(o.id, value);
        this.report(result);
      }
      document.title = `${this.title()} · Kinema playground`;
    }
    this.render();
  }

  /** Delete (Discard, for a draft): the open program goes (Undo brings it back); the next one, or the first example, opens. */
  deleteCurrent(): void {
    const o = this.opened;
    if (o?.kind !== 'program' && o?.kind !== 'draft') return;
    const at = this.listed().findIndex((p) => p.id === o.id);
    const gone = this.store.remove(o.id);
    if (!gone) return;
    this.report(gone.result);
    this.deleted = { program: gone.program, index: gone.index };
    // The item now in its place in the list (or the last one) opens.
    const list = this.listed();
    const next = list[Math.min(Math.max(0, at), list.length - 1)];
    if (next) this.openProgram(next.id, { frame: 0, playing: true, pushUrl: true });
    else {
      const ex = examples[0];
      if (ex) this.openExample(ex, { frame: 0, playing: true, pushUrl: true });
    }
  }

  /** Undo of the last Delete: the program is back, and open. */
  undoDelete(): void {
    const d = this.deleted;
    if (!d) return;
    this.deleted = null;
    this.report(this.store.restore(d.program, d.index));
    this.openProgram(d.program.id, { frame: 0, playing: true, pushUrl: true });
  }

  /** The list as shown: unsaved drafts first, then the saved programs, each in store order. */
  private listed(): Program[] {
    const all = this.store.list();
    return [...all.filter((p) => p.draft), ...all.filter((p) => !p.draft)];
  }

  /** Draws the programs list and the gallery. */
  render(): void {
    const o = this.opened;
    const root = this.host.root;
    const focused = root.contains(document.activeElement) ? (document.activeElement as HTMLElement).dataset['testid'] : undefined;
    root.replaceChildren();

    // ---- my programs
    const section = el('section', { class: 'programs', 'data-testid': 'programs', 'aria-label': 'My programs' });
    const newBtn = el('button', { 'data-testid': 'program-new', title: 'A new program of your own', class: 'p-new' }, '+ New');
    newBtn.addEventListener('click', () => this.newProgram());
    section.append(el('div', { class: 'p-head' }, el('h2', {}, 'My programs'), newBtn));

    const list = el('ul', { class: 'p-list' });
    const item = (id: string, title: string, active: boolean, mark: string | null): HTMLLIElement => {
      const li = el('li', {});
      if (active && this.renaming) {
        const input = el('input', { type: 'text', 'data-testid': 'program-title-input', 'aria-label': 'Program title', maxlength: '120', class: 'p-rename' });
        input.value = title;
        let done = false;
        const finish = (v: string | null): void => {
          if (done) return;
          done = true;
          this.finishRename(v);
        };
        input.addEventListener('keydown', (e) => {
          if (e.key === 'Enter') {
            e.preventDefault();
            finish(input.value);
          } else if (e.key === 'Escape') {
            e.preventDefault();
            e.stopPropagation();
            finish(null);
          }
        });
        input.addEventListener('blur', () => finish(input.value));
        li.append(input);
        return li;
      }
      const b = el('button', { 'data-testid': 'program-item', class: active ? 'active' : '', title }, el('span', { class: 'g-title' }, title));
      b.dataset['id'] = id;
      if (mark) {
        b.dataset['draft'] = 'true';
        b.append(el('span', { class: 'g-mark', 'data-testid': 'program-mark', title: 'A shared program not saved yet: Save keeps it, Discard drops it' }, mark));
      }
      if (active) b.setAttribute('aria-current', 'true');
      b.addEventListener('click', () => this.openProgram(id, { frame: 0, playing: true, pushUrl: true }));
      b.addEventListener('dblclick', () => {
        if (active) this.startRename();
      });
      li.append(b);
      return li;
    };
    // Unsaved drafts first (oldest first), then the saved programs.
    for (const p of this.listed()) list.append(item(p.id, p.title, o !== null && o.kind !== 'example' && o.id === p.id, p.draft ? 'unsaved' : null));
    if (list.childElementCount === 0) list.append(el('li', { class: 'p-empty muted' }, 'None yet: New starts one, Duplicate copies what is open.'));
    section.append(list);

    const tools = el('div', { class: 'p-tools', role: 'toolbar', 'aria-label': 'Program' });
    const tool = (testid: string, label: string, title: string, enabled: boolean, action: () => void): void => {
      const b = el('button', { 'data-testid': testid, title }, label);
      b.disabled = !enabled;
      b.addEventListener('click', action);
      tools.append(b);
    };
    const own = o?.kind === 'program';
    if (o?.kind === 'draft') tool('program-save', 'Save', 'Keep this shared program as a program of your own (Ctrl/Cmd+S)', true, () => this.saveDraft());
    tool('program-duplicate', 'Duplicate', 'A new program with this text', o !== null, () => this.duplicate());
    tool('program-rename', 'Rename', 'Rename this program', own || o?.kind === 'draft', () => this.startRename());
    if (o?.kind === 'draft') tool('program-delete', 'Discard', 'Discard this unsaved shared program (can be undone)', true, () => this.deleteCurrent());
    else tool('program-delete', 'Delete', 'Delete this program (can be undone)', own, () => this.deleteCurrent());
    section.append(tools);

    if (this.deleted) {
      const undo = el('button', { 'data-testid': 'program-undo' }, 'Undo');
      undo.addEventListener('click', () => this.undoDelete());
      const dismiss = el('button', { 'aria-label': 'Dismiss', class: 'p-dismiss' }, '×');
      dismiss.addEventListener('click', () => {
        this.deleted = null;
        this.render();
      });
      section.append(el('div', { class: 'p-undo', role: 'status', 'data-testid': 'program-deleted' }, `${this.deleted.program.draft ? 'Discarded' : 'Deleted'} “${this.deleted.program.title}”. `, undo, dismiss));
    }
    if (this.problem) section.append(el('div', { class: 'p-problem', role: 'alert', 'data-testid': 'programs-notice' }, this.problem));
    root.append(section);

    // ---- the gallery
    root.append(el('h2', {}, 'Examples'));
    const gallery = el('ul', {});
    for (const ex of examples) {
      const active = o?.kind === 'example' && o.example.slug === ex.slug;
      const edited = this.store.edited(ex.slug) !== null;
      const b = el(
        'button',
        { 'data-testid': 'gallery-item', 'data-slug': ex.slug, class: active ? 'active' : '', title: ex.description },
        el('span', { class: 'g-title' }, ex.title, ...(edited ? [el('span', { class: 'g-edited', 'data-testid': 'edited-mark', title: 'You edited this example: Reset brings the original back' }, 'edited')] : [])),
        el('span', { class: 'g-desc' }, plainText(ex.description)),
      );
      if (edited) b.dataset['edited'] = 'true';
      if (active) b.setAttribute('aria-current', 'true');
      b.addEventListener('click', () => this.openExample(ex, { frame: 0, playing: true, pushUrl: true }));
      gallery.append(el('li', {}, b));
    }
    root.append(gallery);

    const reset = this.host.resetButton;
    // Reset runs an example's original (dropping an edited copy); own programs have no original.
    reset.disabled = o?.kind !== 'example';
    reset.title = this.canRevert() ? 'Discard your edits of this example (back to the original)' : o?.kind === 'example' ? 'Run the original example' : 'Reset applies to gallery examples';
    if (focused && !this.renaming) root.querySelector<HTMLElement>(`[data-testid="${focused}"]:not(:disabled)`)?.focus();
  }
}
