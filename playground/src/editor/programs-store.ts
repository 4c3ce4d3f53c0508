/**
 * The user's own programs and their edits of gallery examples, kept in the editor origin's
 * localStorage. Schema, version {@link STORE_VERSION}:
 *
 * - `kinema:programs`: the index, JSON
 *   `{ "version": 1, "programs": [{ "id": "p…", "title": "…", "created": ms, "updated": ms, "draft"?: true }] }`
 *   in list order; `draft: true` marks an unsaved draft (a shared program opened from a link and
 *   not saved yet: kept, edits included, until it is saved or discarded; a reader that ignores
 *   the field sees it as a program);
 * - `kinema:program:<id>`: the source text of one program (plain text, not JSON);
 * - `kinema:code:<slug>`: the user's edited copy of the gallery example `<slug>` (plain text;
 *   absent when the example is unedited);
 * - `kinema:programs:corrupt`: the last index text that could not be read, kept for the user.
 *
 * Laws the store keeps:
 *
 * - Never lose a program. A source is written before the index that names it, so a failed index
 *   write leaves a source the next load finds again: on load, every `kinema:program:<id>` key the
 *   index does not name is recovered (its title from its `meta.title`, or "Recovered program").
 *   An index that is not JSON, or not of this shape, is copied to `kinema:programs:corrupt` and
 *   rebuilt from the source keys. A write that fails (storage full, disabled) changes nothing
 *   stored, keeps the program in memory for this session, and is reported as `{ ok: false }`.
 * - Never crash: every storage access is guarded; without storage the store works in memory.
 * - Never overwrite: {@link ProgramStore.create} and {@link ProgramStore.createDraft} always make
 *   a new id, and the titles of saved programs are made unique ({@link ProgramStore.uniqueTitle});
 *   drafts keep the title they came with until {@link ProgramStore.keep} saves them (then it is
 *   made unique among the saved ones).
 * - An edited example is stored only while it differs from the original.
 * @module
 */

/** The index key. */
export const PROGRAMS_KEY = 'kinema:programs';
/** Prefix of a program's source key (`kinema:program:<id>`). */
export const PROGRAM_PREFIX = 'kinema:program:';
/** Prefix of an edited example's key (`kinema:code:<slug>`). */
export const EDIT_PREFIX = 'kinema:code:';
/** Where an unreadable index is kept. */
export const CORRUPT_KEY = 'kinema:programs:corrupt';
/** The schema version this store writes. */
export const STORE_VERSION = 1;
/** The longest program the store saves, in characters. */
export const MAX_PROGRAM_CHARS = 1_000_000;
/** The longest title, in characters (longer ones are cut). */
export const MAX_TITLE = 120;

/** The part of `Storage` the store uses. */
export interface StorageLike {
  readonly length: number;
  key(index: number): string | null;
  getItem(key: string): string | null;
  setItem(key: string, value: string): void;
  removeItem(key: string): void;
}

/** A program of the user's own, without its source. */
export interface ProgramInfo {
  readonly id: string;
  readonly title: string;
  /** Creation time, ms since the epoch. */
  readonly created: number;
  /** Last change of its source or title, ms since the epoch. */
  readonly updated: number;
  /** An unsaved draft (a shared program not saved yet), not a saved program. */
  readonly draft: boolean;
}

/** A program with its source. */
export interface Program extends ProgramInfo {
  readonly source: string;
}

/** Whether a change reached storage. */
export type SaveResult = { readonly ok: true } | { readonly ok: false; readonly reason: string };

const OK: SaveResult = { ok: true };

/** Reads `meta.title` (a plain string literal) from a program's source, or `null`. */
export function sourceTitle(source: string): string | null {
  const m = /export\s+const\s+meta\b[^=]*=\s*\{[^}]*?\btitle\s*:\s*(?:'((?:[^'\\\n]|\\.)*)'|"((?:[^"\\\n]|\\.)*)"|`((?:[^`\\]|\\.)*)`)/.exec(source.slice(0, 20_000));
  const raw = m?.[1] ?? m?.[2] ?? m?.[3];
  if (raw === undefined) return null;
  const title = cleanTitle(raw.replace(/\\(.)/g, '$1'));
  return title === '' ? null : title;
}

/** A title as stored: one line, trimmed, at most {@link MAX_TITLE} characters. */
export function cleanTitle(title: string): string {
  return title.replace(/\s+/g, ' ').trim().slice(0, MAX_TITLE).trim();
}

function isInfo(v: unknown): v is ProgramInfo {
  if (typeof v !== 'object' || v === null) return false;
  const o = v as Record<string, unknown>;
  return typeof o['id'] === 'string' && /^[A-Za-z0-9_-]{1,64}$/.test(o['id']) && typeof o['title'] === 'string';
}

function finiteOr(v: unknown, fallback: number): number {
  return typeof v === 'number' && Number.isFinite(v) ? v : fallback;
}

/** Options of a {@link ProgramStore} (tests inject time and ids). */
export interface StoreOptions {
  readonly now?: () => number;
  readonly newId?: () => string;
}

/** The programs and edited examples, mirrored in memory and written through to storage. */
export class ProgramStore {
  /** What loading found and repaired (shown to the user once). */
  readonly notices: string[] = [];
  private readonly programs: Program[] = [];
  private readonly edits = new Map<string, string>();
  private readonly now: () => number;
  private readonly newId: () => string;
  private storage: StorageLike | null;

  /** Loads from `storage` (`null`, or storage that throws: memory only). */
  constructor(storage: StorageLike | null, options: StoreOptions = {}) {
    this.now = options.now ?? Date.now;
    this.newId = options.newId ?? (() => `p${Date.now().toString(36)}${Math.random().toString(36).slice(2, 8)}`);
    this.storage = storage;
    try {
      this.load();
    } catch (e) {
      // A storage that throws on reading (disabled, a security error): work in memory.
      this.storage = null;
      this.notices.push(`Saved programs could not be read (${e instanceof Error ? e.message : String(e)}); changes are kept for this session only.`);
    }
  }

  /** Whether changes reach storage (false: memory only). */
  get persistent(): boolean {
    return this.storage !== null;
  }

  private load(): void {
    const s = this.storage;
    if (!s) return;
    const sources = new Map<string, string>();
    for (let i = 0; i < s.length; i++) {
      const key = s.key(i);
      if (key === null) continue;
      if (key.startsWith(PROGRAM_PREFIX)) {
        const v = s.getItem(key);
        if (v !== null) sources.set(key.slice(PROGRAM_PREFIX.length), v);
      } else if (key.startsWith(EDIT_PREFIX)) {
        const v = s.getItem(key);
        if (v !== null) this.edits.set(key.slice(EDIT_PREFIX.length), v);
      }
    }
    const text = s.getItem(PROGRAMS_KEY);
    let entries: unknown[] = [];
    let repaired = false;
    if (text !== null) {
      let parsed: unknown = null;
      let readable = false;
      try {
        parsed = JSON.parse(text);
        readable =
          typeof parsed === 'object' && parsed !== null && (parsed as { version?: unknown }).version === STORE_VERSION && Array.isArray((parsed as { programs?: unknown }).programs);
      } catch {
        readable = false;
      }
      if (readable) entries = (parsed as { programs: unknown[] }).programs;
      else {
        repaired = true;
        this.trySet(CORRUPT_KEY, text);
        this.notices.push(`The list of saved programs could not be read; it was rebuilt from the programs found (the old list is kept under ${CORRUPT_KEY}).`);
      }
    }
    const seen = new Set<string>();
    const t = this.now();
    for (const e of entries) {
      if (!isInfo(e) || seen.has(e.id)) {
        repaired = true;
        continue;
      }
      const source = sources.get(e.id);
      if (source === undefined) {
        // Its source is gone: nothing left to show.
        repaired = true;
        continue;
      }
      seen.add(e.id);
      const o = e as unknown as Record<string, unknown>;
      const created = finiteOr(o['created'], t);
      this.programs.push({ id: e.id, title: cleanTitle(e.title) || 'Untitled', created, updated: finiteOr(o['updated'], created), source, draft: o['draft'] === true });
    }
    const recovered = [...sources.keys()].filter((id) => !seen.has(id) && /^[A-Za-z0-9_-]{1,64}$/.test(id)).sort();
    for (const id of recovered) {
      const source = sources.get(id) as string;
      this.programs.push({ id, title: this.uniqueTitle(sourceTitle(source) ?? 'Recovered program'), created: t, updated: t, source, draft: false });
    }
    if (recovered.length > 0) {
      this.notices.push(`${recovered.length} saved program${recovered.length === 1 ? ' was' : 's were'} missing from the list and recovered.`);
    }
    if (repaired || recovered.length > 0) this.writeIndex();
  }

  private trySet(key: string, value: string): SaveResult {
    if (!this.storage) return { ok: false, reason: 'Storage is not available: changes are kept for this session only.' };
    try {
      this.storage.setItem(key, value);
      return OK;
    } catch (e) {
      const name = e instanceof Error ? e.name : '';
      return {
        ok: false,
        reason: /quota/i.test(name) || /quota/i.test(String(e)) ? 'Storage is full: this change is kept for this session only.' : `Could not save (${e instanceof Error ? e.message : String(e)}).`,
      };
    }
  }

  private tryRemove(key: string): SaveResult {
    if (!this.storage) return { ok: false, reason: 'Storage is not available: changes are kept for this session only.' };
    try {
      this.storage.removeItem(key);
      return OK;
    } catch (e) {
      return { ok: false, reason: `Could not save (${e instanceof Error ? e.message : String(e)}).` };
    }
  }

  private writeIndex(): SaveResult {
    const index = { version: STORE_VERSION, programs: this.programs.map(({ id, title, created, updated, draft }) => (draft ? { id, title, created, updated, draft } : { id, title, created, updated })) };
    return this.trySet(PROGRAMS_KEY, JSON.stringify(index));
  }

  /** The programs, in list order (oldest first). */
  list(): readonly Program[] {
    return this.programs.slice();
  }

  /** The program with this id. */
  get(id: string): Program | undefined {
    return this.programs.find((p) => p.id === id);
  }

  /** `title`, or `title (2)`, `title (3)`, … : the first that no saved program has (`except` and drafts aside). */
  uniqueTitle(title: string, except?: string): string {
    const base = cleanTitle(title) || 'Untitled';
    const taken = new Set(this.programs.filter((p) => p.id !== except && !p.draft).map((p) => p.title.toLowerCase()));
    if (!taken.has(base.toLowerCase())) return base;
    const stem = base.replace(/ \(\d+\)$/, '');
    for (let n = 2; ; n++) {
      const t = `${stem.slice(0, MAX_TITLE - 8)} (${n})`;
      if (!taken.has(t.toLowerCase())) return t;
    }
  }

  private check(source: string): SaveResult {
    return source.length > MAX_PROGRAM_CHARS
      ? { ok: false, reason: `The program has ${source.length} characters; at most ${MAX_PROGRAM_CHARS} are saved. It is kept for this session only.` }
      : OK;
  }

  /** Adds a new program (a new id, a unique title) at the end of the list. */
  create(title: string, source: string): { program: Program; result: SaveResult } {
    return this.add(this.uniqueTitle(title), source, false);
  }

  /**
   * Adds an unsaved draft (a shared program opened from a link) at the end of the list: a new id,
   * the title cleaned (not made unique: it is not a saved program yet). Stored like a program.
   */
  createDraft(title: string, source: string): { program: Program; result: SaveResult } {
    return this.add(cleanTitle(title) || 'Shared program', source, true);
  }

  private add(title: string, source: string, draft: boolean): { program: Program; result: SaveResult } {
    let id = this.newId();
    while (this.get(id) || !/^[A-Za-z0-9_-]{1,64}$/.test(id)) id = `p${Math.random().toString(36).slice(2, 12)}`;
    const t = this.now();
    const program: Program = { id, title, created: t, updated: t, source, draft };
    this.programs.push(program);
    let result = this.check(source);
    if (result.ok) result = this.trySet(PROGRAM_PREFIX + id, source);
    if (result.ok) result = this.writeIndex();
    return { program, result };
  }

  private replace(p: Program): void {
    const i = this.programs.findIndex((q) => q.id === p.id);
    if (i >= 0) this.programs[i] = p;
  }

  /** Saves a program's new source. */
  update(id: string, source: string): SaveResult {
    const p = this.get(id);
    if (!p) return { ok: false, reason: `No program ${id}.` };
    this.replace({ ...p, source, updated: this.now() });
    let result = this.check(source);
    if (result.ok) result = this.trySet(PROGRAM_PREFIX + id, source);
    // The index carries `updated`; a failure there loses nothing (the source is written). It is
    // written even for an unchanged source: a program whose create failed half way is in no stored
    // index yet, and a successful update must leave it reloadable.
    if (result.ok) this.writeIndex();
    return result;
  }

  /** Renames a program (the title is cleaned and, for a saved program, made unique); returns the title given. */
  rename(id: string, title: string): { title: string; result: SaveResult } {
    const p = this.get(id);
    if (!p) return { title, result: { ok: false, reason: `No program ${id}.` } };
    const t = p.draft ? cleanTitle(title) || p.title : this.uniqueTitle(title, id);
    this.replace({ ...p, title: t, updated: this.now() });
    return { title: t, result: this.writeIndex() };
  }

  /**
   * Saves a draft as a program of the user's own: same id and source, its title made unique
   * among the saved programs, moved to the end of the list (the newest saved program).
   */
  keep(id: string): { program: Program; result: SaveResult } | undefined {
    const i = this.programs.findIndex((p) => p.id === id);
    const p = this.programs[i];
    if (!p || !p.draft) return undefined;
    this.programs.splice(i, 1);
    const program: Program = { ...p, title: this.uniqueTitle(p.title), draft: false, updated: this.now() };
    this.programs.push(program);
    // Source first (a draft whose create failed half way may not be stored yet), then the index.
    let result = this.check(program.source);
    if (result.ok) result = this.trySet(PROGRAM_PREFIX + id, program.source);
    if (result.ok) result = this.writeIndex();
    return { program, result };
  }

  /** Makes a copy of a program: "<title> (copy)", after the original. */
  duplicate(id: string): { program: Program; result: SaveResult } | undefined {
    const p = this.get(id);
    return p ? this.create(`${p.title} (copy)`, p.source) : undefined;
  }

  /** Deletes a program; returns it (for {@link restore}) or `undefined`. */
  remove(id: string): { program: Program; index: number; result: SaveResult } | undefined {
    const index = this.programs.findIndex((p) => p.id === id);
    if (index < 0) return undefined;
    const [program] = this.programs.splice(index, 1) as [Program];
    // Index first: a failure between the two writes leaves a source that the next load recovers.
    let result = this.writeIndex();
    if (result.ok) result = this.tryRemove(PROGRAM_PREFIX + id);
    return { program, index, result };
  }

  /** Puts a deleted program back at its place (undo of {@link remove}). */
  restore(program: Program, index = this.programs.length): SaveResult {
    if (this.get(program.id)) return OK;
    this.programs.splice(Math.max(0, Math.min(index, this.programs.length)), 0, program);
    let result = this.trySet(PROGRAM_PREFIX + program.id, program.source);
    if (result.ok) result = this.writeIndex();
    return result;
  }

  /** The user's edited copy of an example, or `null`. */
  edited(slug: string): string | null {
    return this.edits.get(slug) ?? null;
  }

  /** The slugs with an edited copy. */
  editedSlugs(): readonly string[] {
    return [...this.edits.keys()];
  }

  /** Keeps `source` as the edited copy of `slug` (`original`: its gallery source; equal ⇒ unedited). */
  setEdited(slug: string, source: string, original: string): SaveResult {
    if (source === original) return this.revert(slug);
    if (this.edits.get(slug) === source) return OK;
    this.edits.set(slug, source);
    const result = this.check(source);
    return result.ok ? this.trySet(EDIT_PREFIX + slug, source) : result;
  }

  /** Drops the edited copy of `slug`. */
  revert(slug: string): SaveResult {
    if (!this.edits.has(slug)) return OK;
    this.edits.delete(slug);
    return this.tryRemove(EDIT_PREFIX + slug);
  }
}

/** `window.localStorage`, or `null` where reading it throws (disabled storage, opaque origins). */
export function browserStorage(): StorageLike | null {
  try {
    const s = globalThis.localStorage;
    return s ?? null;
  } catch {
    return null;
  }
}
