import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import {
  CORRUPT_KEY,
  EDIT_PREFIX,
  MAX_PROGRAM_CHARS,
  PROGRAM_PREFIX,
  PROGRAMS_KEY,
  ProgramStore,
  cleanTitle,
  sourceTitle,
  type StorageLike,
} from './programs-store.js';

/** A Storage in memory; `failWrites()` decides per write whether it throws a quota error. */
class MemoryStorage implements StorageLike {
  readonly map = new Map<string, string>();
  failWrites: () => boolean = () => false;
  get length(): number {
    return this.map.size;
  }
  key(i: number): string | null {
    return [...this.map.keys()][i] ?? null;
  }
  getItem(k: string): string | null {
    return this.map.get(k) ?? null;
  }
  setItem(k: string, v: string): void {
    if (this.failWrites()) {
      const e = new Error('The quota has been exceeded.');
      e.name = 'QuotaExceededError';
      throw e;
    }
    this.map.set(k, v);
  }
  removeItem(k: string): void {
    if (this.failWrites()) throw new Error('removeItem failed');
    this.map.delete(k);
  }
}

let counter = 0;
const ids = (): string => `t${(counter++).toString(36)}`;
const open = (s: StorageLike | null): ProgramStore => new ProgramStore(s, { newId: ids, now: () => 1000 });

describe('ProgramStore', () => {
  it('creates, renames, duplicates and deletes, and a reload sees the same list', () => {
    const s = new MemoryStorage();
    const a = open(s);
    const one = a.create('Spin', 'one').program;
    const two = a.create('Spin', 'two').program;
    expect(two.title).toBe('Spin (2)');
    expect(a.rename(one.id, '  Fast   spin ').title).toBe('Fast spin');
    const copy = a.duplicate(one.id)?.program;
    expect(copy?.title).toBe('Fast spin (copy)');
    expect(a.update(two.id, 'two!')).toEqual({ ok: true });
    const b = open(s);
    expect(b.list().map((p) => [p.title, p.source])).toEqual([
      ['Fast spin', 'one'],
      ['Spin (2)', 'two!'],
      ['Fast spin (copy)', 'one'],
    ]);
    expect(JSON.parse(s.getItem(PROGRAMS_KEY) as string).version).toBe(1);
    const gone = b.remove(two.id);
    expect(gone?.result).toEqual({ ok: true });
    expect(open(s).list().map((p) => p.title)).toEqual(['Fast spin', 'Fast spin (copy)']);
    expect(s.getItem(PROGRAM_PREFIX + two.id)).toBeNull();
    // Undo puts it back at its place.
    b.restore(gone!.program, gone!.index);
    expect(open(s).list().map((p) => p.title)).toEqual(['Fast spin', 'Spin (2)', 'Fast spin (copy)']);
  });

  it('keeps unsaved drafts apart: stored and reloaded as drafts, titles not made unique until kept', () => {
    const s = new MemoryStorage();
    const a = open(s);
    const saved = a.create('Orbit', 'one').program;
    const d1 = a.createDraft('Orbit', 'two').program;
    const d2 = a.createDraft('  Orbit ', 'three').program;
    expect([d1.title, d2.title, d1.draft, saved.draft]).toEqual(['Orbit', 'Orbit', true, false]);
    expect(a.update(d1.id, 'two!')).toEqual({ ok: true });
    expect(a.rename(d2.id, 'Orbit').title).toBe('Orbit');
    const b = open(s);
    expect(b.list().map((p) => [p.title, p.source, p.draft])).toEqual([
      ['Orbit', 'one', false],
      ['Orbit', 'two!', true],
      ['Orbit', 'three', true],
    ]);
    expect(JSON.parse(s.getItem(PROGRAMS_KEY) as string).programs.map((p: { draft?: boolean }) => p.draft)).toEqual([undefined, true, true]);
    // Keep: a saved program with a unique title, at the end; keeping it again does nothing.
    const kept = b.keep(d1.id);
    expect(kept?.program).toMatchObject({ id: d1.id, title: 'Orbit (2)', source: 'two!', draft: false });
    expect(b.keep(d1.id)).toBeUndefined();
    expect(b.keep(saved.id)).toBeUndefined();
    expect(open(s).list().map((p) => [p.title, p.draft])).toEqual([
      ['Orbit', false],
      ['Orbit', true],
      ['Orbit (2)', false],
    ]);
    // Discarding a draft is a remove (restore undoes it, still a draft).
    const gone = b.remove(d2.id);
    b.restore(gone!.program, gone!.index);
    expect(open(s).get(d2.id)?.draft).toBe(true);
  });

  it('keeps an edited example only while it differs from the original', () => {
    const s = new MemoryStorage();
    const a = open(s);
    a.setEdited('simple', 'changed', 'original');
    expect(s.getItem(`${EDIT_PREFIX}simple`)).toBe('changed');
    expect(open(s).edited('simple')).toBe('changed');
    a.setEdited('simple', 'original', 'original');
    expect(s.getItem(`${EDIT_PREFIX}simple`)).toBeNull();
    expect(open(s).edited('simple')).toBeNull();
    a.setEdited('scene', 'x', 'y');
    a.revert('scene');
    expect(open(s).editedSlugs()).toEqual([]);
  });

  it('rebuilds an unreadable index from the programs found, keeping the old text', () => {
    const s = new MemoryStorage();
    s.setItem(PROGRAM_PREFIX + 'abc', "export const meta = { title: 'Orbit' };\nexport default () => {};");
    s.setItem(PROGRAM_PREFIX + 'def', 'no meta');
    s.setItem(PROGRAMS_KEY, '{"version": 1, "programs": [');
    const a = open(s);
    expect(a.list().map((p) => [p.id, p.title])).toEqual([
      ['abc', 'Orbit'],
      ['def', 'Recovered program'],
    ]);
    expect(s.getItem(CORRUPT_KEY)).toBe('{"version": 1, "programs": [');
    expect(a.notices.join(' ')).toContain('rebuilt');
    // The rebuilt index is written, so a second load is quiet.
    const b = open(s);
    expect(b.notices).toEqual([]);
    expect(b.list().map((p) => p.id)).toEqual(['abc', 'def']);
  });

  it('drops index entries without a source and bad entries, and reads wrong field types safely', () => {
    const s = new MemoryStorage();
    s.setItem(PROGRAM_PREFIX + 'ok1', 'a');
    s.setItem(
      PROGRAMS_KEY,
      JSON.stringify({ version: 1, programs: [{ id: 'gone', title: 'G' }, null, 7, { id: '../x', title: 'bad' }, { id: 'ok1', title: 42 }, { id: 'ok1', title: 'A', created: 'x', updated: null }] }),
    );
    const a = open(s);
    expect(a.list().map((p) => [p.id, p.title, p.created, p.updated])).toEqual([['ok1', 'A', 1000, 1000]]);
  });

  it('treats another version as unreadable and recovers its programs', () => {
    const s = new MemoryStorage();
    s.setItem(PROGRAM_PREFIX + 'p1', 'x');
    s.setItem(PROGRAMS_KEY, JSON.stringify({ version: 2, programs: [] }));
    expect(open(s).list().map((p) => p.id)).toEqual(['p1']);
    expect(s.getItem(CORRUPT_KEY)).toContain('"version":2');
  });

  it('reports a full storage and keeps the program in memory', () => {
    const s = new MemoryStorage();
    const a = open(s);
    const p = a.create('Big', 'small').program;
    s.failWrites = () => true;
    const r = a.update(p.id, 'bigger');
    expect(r.ok).toBe(false);
    expect(r.ok ? '' : r.reason).toMatch(/full/);
    expect(a.get(p.id)?.source).toBe('bigger');
    // What was stored before stays.
    s.failWrites = () => false;
    expect(open(s).get(p.id)?.source).toBe('small');
  });

  it('refuses to store a program longer than MAX_PROGRAM_CHARS, without losing the stored one', () => {
    const s = new MemoryStorage();
    const a = open(s);
    const p = a.create('Huge', 'v1').program;
    const r = a.update(p.id, 'x'.repeat(MAX_PROGRAM_CHARS + 1));
    expect(r.ok).toBe(false);
    expect(open(s).get(p.id)?.source).toBe('v1');
  });

  it('works in memory without storage, or with storage that throws on reading', () => {
    const a = open(null);
    expect(a.persistent).toBe(false);
    expect(a.create('A', 'a').result.ok).toBe(false);
    expect(a.list()).toHaveLength(1);
    const throwing: StorageLike = {
      get length(): number {
        throw new Error('SecurityError');
      },
      key: () => null,
      getItem: () => {
        throw new Error('SecurityError');
      },
      setItem: () => {},
      removeItem: () => {},
    };
    const b = open(throwing);
    expect(b.persistent).toBe(false);
    expect(b.notices.join(' ')).toContain('SecurityError');
  });

  it('reads meta.title and cleans titles', () => {
    expect(sourceTitle("export const meta = { title: 'Spin', description: 'x' };")).toBe('Spin');
    expect(sourceTitle('export const meta = {\n  description: "d",\n  title: "Two \\"q\\"",\n};')).toBe('Two "q"');
    expect(sourceTitle('const meta = { title: 1 }')).toBeNull();
    expect(cleanTitle(' a\n\tb ')).toBe('a b');
    expect(cleanTitle('x'.repeat(500))).toHaveLength(120);
  });

  type Op =
    | { kind: 'create'; title: string; source: string }
    | { kind: 'update'; at: number; source: string }
    | { kind: 'rename'; at: number; title: string }
    | { kind: 'duplicate'; at: number }
    | { kind: 'remove'; at: number }
    | { kind: 'draft'; title: string; source: string }
    | { kind: 'keep'; at: number }
    | { kind: 'edit'; slug: string; source: string };
  const op: fc.Arbitrary<Op> = fc.oneof(
    fc.record({ kind: fc.constant('create' as const), title: fc.string({ maxLength: 8 }), source: fc.string({ maxLength: 20 }) }),
    fc.record({ kind: fc.constant('update' as const), at: fc.nat(9), source: fc.string({ maxLength: 20 }) }),
    fc.record({ kind: fc.constant('rename' as const), at: fc.nat(9), title: fc.constantFrom('A', 'a', 'A (2)', ' b ', 'Untitled', '') }),
    fc.record({ kind: fc.constant('duplicate' as const), at: fc.nat(9) }),
    fc.record({ kind: fc.constant('remove' as const), at: fc.nat(9) }),
    fc.record({ kind: fc.constant('draft' as const), title: fc.constantFrom('A', 'a', 'Shared', ''), source: fc.string({ maxLength: 20 }) }),
    fc.record({ kind: fc.constant('keep' as const), at: fc.nat(9) }),
    fc.record({ kind: fc.constant('edit' as const), slug: fc.constantFrom('simple', 'scene'), source: fc.constantFrom('orig', 'x', 'y') }),
  );

  it('law: with working storage, a reload sees exactly the list in memory; titles stay unique', () => {
    fc.assert(
      fc.property(fc.array(op, { maxLength: 30 }), (ops) => {
        const s = new MemoryStorage();
        const a = open(s);
        for (const o of ops) {
          const list = a.list();
          const target = list.length ? list[('at' in o ? o.at : 0) % list.length] : undefined;
          if (o.kind === 'create') expect(a.create(o.title, o.source).result.ok).toBe(true);
          else if (o.kind === 'draft') expect(a.createDraft(o.title, o.source).result.ok).toBe(true);
          else if (target && o.kind === 'keep') a.keep(target.id);
          else if (o.kind === 'edit') a.setEdited(o.slug, o.source, 'orig');
          else if (target && o.kind === 'update') a.update(target.id, o.source);
          else if (target && o.kind === 'rename') a.rename(target.id, o.title);
          else if (target && o.kind === 'duplicate') a.duplicate(target.id);
          else if (target && o.kind === 'remove') a.remove(target.id);
          const titles = a.list().filter((p) => !p.draft).map((p) => p.title.toLowerCase());
          expect(new Set(titles).size).toBe(titles.length);
        }
        const b = open(s);
        expect(b.notices).toEqual([]);
        expect(b.list().map((p) => [p.id, p.title, p.source, p.draft])).toEqual(a.list().map((p) => [p.id, p.title, p.source, p.draft]));
        for (const slug of ['simple', 'scene']) expect(b.edited(slug)).toBe(a.edited(slug));
      }),
      { numRuns: 200 },
    );
  });

  it('law: writes that fail at random never lose a program whose save succeeded, and a reload never throws', () => {
    fc.assert(
      fc.property(fc.array(op, { maxLength: 30 }), fc.array(fc.boolean(), { minLength: 1, maxLength: 64 }), (ops, failures) => {
        const s = new MemoryStorage();
        let i = 0;
        s.failWrites = () => failures[i++ % failures.length] === true;
        const a = open(s);
        /** The source each program was last saved with successfully. */
        const saved = new Map<string, string>();
        for (const o of ops) {
          const list = a.list();
          const target = list.length ? list[('at' in o ? o.at : 0) % list.length] : undefined;
          if (o.kind === 'create' || o.kind === 'draft') {
            const { program, result } = o.kind === 'create' ? a.create(o.title, o.source) : a.createDraft(o.title, o.source);
            if (result.ok) saved.set(program.id, o.source);
          } else if (target && o.kind === 'keep') {
            const k = a.keep(target.id);
            if (k?.result.ok) saved.set(target.id, k.program.source);
          } else if (target && o.kind === 'update') {
            if (a.update(target.id, o.source).ok) saved.set(target.id, o.source);
          } else if (target && o.kind === 'duplicate') {
            const d = a.duplicate(target.id);
            if (d?.result.ok) saved.set(d.program.id, d.program.source);
          } else if (target && o.kind === 'remove') {
            a.remove(target.id);
            // Deleted (or, when the delete failed half way, possibly recovered): no expectation.
            saved.delete(target.id);
          } else if (target && o.kind === 'rename') a.rename(target.id, o.title);
          else if (o.kind === 'edit') a.setEdited(o.slug, o.source, 'orig');
        }
        s.failWrites = () => false;
        const b = open(s);
        for (const [id, source] of saved) expect(b.get(id)?.source, id).toBe(source);
        const titles = b.list().filter((p) => !p.draft).map((p) => p.title.toLowerCase());
        expect(new Set(titles).size).toBe(titles.length);
      }),
      { numRuns: 200 },
    );
  });
});
