/**
 * GSAP's position vocabulary as sugar over the typed clip combinators: `score()` builds named
 * tracks of clips, placing each with a GSAP position (`'<'`, `'>'`, `'+=0.5'`, `'-=0.2'`,
 * `'label'`, `'label+=0.3'`, `'<0.5'`, `'>-=25%'`, a number of seconds), and compiles every
 * track to {@link track} with the resolved start times. A {@link Score} is a clip whose value is an
 * object with one value per track.
 *
 * Positions, exactly as GSAP 3's `timeline.add(child, position)` resolves them (held against a
 * real `gsap.timeline()` in `tests/unit/motion/score.test.ts`); "the end" is the score's duration
 * so far (the latest end of any clip), "the previous clip" the one added last (any track):
 *
 * | position | start |
 * | --- | --- |
 * | omitted | the end |
 * | `2`, `'2'` | 2 s |
 * | `'+=0.5'`, `'-=0.2'` | the end + 0.5, the end - 0.2 |
 * | `'<'`, `'>'` | the previous clip's start, its end |
 * | `'<0.5'`, `'<+=0.5'`, `'>-0.2'`, `'>-=0.2'` | that, plus the offset |
 * | `'<25%'`, `'>-25%'` | that, plus a percentage of the previous clip's duration |
 * | `'<+=25%'`, `'+=50%'`, `'label-=25%'` | that, plus a percentage of the clip being added |
 * | `'label'` | the label's time (a missing label is first added at the end, as GSAP does) |
 * | `'label+=0.3'`, `'label-=0.3'` | the label's time + 0.3, - 0.3 |
 *
 * Labels: `label(name, position?)` (default: the end). Labels are times and never change the
 * duration. A clip's own labels (from `label`, nested compositions) join the score's, shifted by
 * its start (GSAP keeps a nested timeline's labels to itself). A label whose name parses as a number is not allowed (GSAP would let it shadow that
 * absolute time).
 *
 * Differences from GSAP: a label position with a percentage of "the clip being added"
 * (`'+=25%'`, `'<+=25%'`) is a `RangeError` (GSAP reads it as 25 seconds); a start that resolves below 0 is a `RangeError` (GSAP shifts the
 * earlier children instead); GSAP rounds start times to 1e-7 s, Kinema keeps the exact sum.
 * On one track the placement rule of `clips.ts` applies (latest start wins, as GSAP renders).
 *
 * Laws: `score()…build().track(k)` equals `track(entries of k with their resolved starts)`;
 * `build().point(t)[k] = build().track(k).point(t)`; the duration is the latest end of any clip.
 * @module
 */
import { show } from '../errors.js';
import { describeAs, setAnnotation } from '../stream/described.js';
import { isClip, rawClip, track, type Clip, type Placed } from './clips.js';

/** A GSAP position: seconds, or one of the strings of the module notes. */
export type Position = number | string;

/** One placed clip of a score: its track, start and end (seconds). */
export interface ScoreEntry {
  readonly track: string;
  readonly start: number;
  readonly end: number;
}

/** The built score: a clip of `{ track: value }` objects, with each track as a clip of its own. */
export interface Score<T extends object> extends Clip<T> {
  /** The clip of one track (its clips on {@link track} at their resolved starts). */
  track<K extends keyof T & string>(name: K): Clip<T[K]>;
  /** Track names in the order they first appeared. */
  readonly tracks: readonly (keyof T & string)[];
  /** Every placed clip, in the order added. */
  readonly entries: readonly ScoreEntry[];
}

/** A score under construction (see {@link score}); every call returns a new builder. */
export interface ScoreBuilder<T extends object> {
  /** Places `clip` on track `name` at `position` (GSAP's vocabulary; default: the end). */
  add<K extends string, A>(name: K, clip: Clip<A>, position?: Position): ScoreBuilder<T & { readonly [P in K]: A }>;
  /** Adds a label at `position` (default: the end). */
  label(name: string, position?: Position): ScoreBuilder<T>;
  /** The start time `position` resolves to now, for a clip of `duration` seconds (default 0). */
  resolve(position?: Position, duration?: number): number;
  /** The latest end of any clip so far (seconds). */
  readonly duration: number;
  /** Labels so far (frozen copy). */
  readonly labels: Readonly<Record<string, number>>;
  /** Compiles every track to {@link track}. A `RangeError` when no clip was added. */
  build(): Score<T>;
}

interface State {
  readonly entries: readonly { readonly track: string; readonly clip: Clip<unknown>; readonly start: number }[];
  readonly labels: Readonly<Record<string, number>>;
  readonly duration: number;
  /** The clip added last: its start and end (GSAP's `recent`); zero before any. */
  readonly recentStart: number;
  readonly recentEnd: number;
  readonly recentDuration: number;
}

const NUMBER = /^[+-]?(\d+\.?\d*|\.\d+)(e[+-]?\d+)?$/i;

/** GSAP's `parseFloat` on the offset text, with the clear error GSAP never gives. */
function offsetOf(fn: string, position: string, text: string): { value: number; percent: boolean } {
  const percent = text.endsWith('%');
  const body = percent ? text.slice(0, -1) : text;
  if (!NUMBER.test(body)) throw new RangeError(`${fn}: cannot read the offset ${show(text)} in position ${show(position)}`);
  return { value: Number(body), percent };
}

/** Resolves a position against the state; returns the start and any label GSAP would create. */
function resolvePosition(fn: string, s: State, position: Position | undefined, duration: number | null): { start: number; created?: string } {
  const own = (): number => {
    if (duration === null) throw new RangeError(`${fn}: position ${show(position)} is a percentage of the clip being added, and a label has none`);
    return duration;
  };
  if (position === undefined) return { start: s.duration };
  if (typeof position === 'number') {
    if (!Number.isFinite(position)) throw new RangeError(`${fn}: position must be a finite number or a string, got ${show(position)}`);
    return { start: position };
  }
  if (typeof position !== 'string') throw new TypeError(`${fn}: position must be a number or a string, got ${show(position)}`);
  const p = position.trim();
  if (p.length === 0) throw new RangeError(`${fn}: position must not be empty, got ${show(position)}`);
  if (NUMBER.test(p)) return { start: Number(p) };
  const c = p.charAt(0);
  if (c === '<' || c === '>') {
    const anchor = c === '<' ? s.recentStart : s.recentEnd;
    const rest = p.slice(1);
    if (rest.length === 0) return { start: anchor };
    const hasEq = rest.includes('=');
    const o = offsetOf(fn, position, rest.replace('=', ''));
    // '<25%' is a percentage of the previous clip, '<+=25%' of the clip being added (GSAP).
    const scale = o.percent ? (hasEq ? own() : s.recentDuration) / 100 : 1;
    return { start: anchor + o.value * scale };
  }
  const i = p.indexOf('=');
  if (i < 0) {
    if (p in s.labels) return { start: s.labels[p] as number };
    return { start: s.duration, created: p };
  }
  const sign = p.charAt(i - 1);
  if (i < 1 || (sign !== '+' && sign !== '-')) throw new RangeError(`${fn}: cannot read position ${show(position)} (expected '+=' or '-=')`);
  const o = offsetOf(fn, position, sign + p.slice(i + 1));
  const delta = o.percent ? (o.value / 100) * own() : o.value;
  if (i === 1) return { start: s.duration + delta };
  const name = p.slice(0, i - 1);
  if (name in s.labels) return { start: (s.labels[name] as number) + delta };
  return { start: s.duration + delta, created: name };
}

function withLabel(labels: Readonly<Record<string, number>>, name: string, time: number): Readonly<Record<string, number>> {
  return Object.freeze({ ...labels, [name]: time });
}

/** The clip's own labels, shifted by its start, over `labels` (a Kinema extension: GSAP keeps a nested timeline's labels to itself). */
function nestedLabels(labels: Readonly<Record<string, number>>, inner: Readonly<Record<string, number>>, start: number): Readonly<Record<string, number>> {
  const keys = Object.keys(inner);
  if (keys.length === 0) return labels;
  const out: Record<string, number> = { ...labels };
  for (const k of keys) out[k] = (inner[k] as number) + start;
  return Object.freeze(out);
}

function builder<T extends object>(s: State): ScoreBuilder<T> {
  return {
    add(name, c, position) {
      const fn = 'score.add';
      if (typeof name !== 'string' || name.length === 0) throw new TypeError(`${fn}: the track name must be a non-empty string, got ${show(name)}`);
      if (!isClip(c)) throw new TypeError(`${fn}: the clip must be a clip (made by clip, sequence, track, …), got ${show(c)}`);
      const { start, created } = resolvePosition(fn, s, position, c.duration);
      if (start < 0) throw new RangeError(`${fn}: position ${show(position)} resolves to ${show(start)} s; starts must be >= 0`);
      const end = start + c.duration;
      return builder({
        entries: [...s.entries, { track: name, clip: c as Clip<unknown>, start }],
        labels: nestedLabels(created !== undefined ? withLabel(s.labels, created, s.duration) : s.labels, c.labels, start),
        duration: Math.max(s.duration, end),
        recentStart: start,
        recentEnd: end,
        recentDuration: c.duration,
      });
    },
    label(name, position) {
      const fn = 'score.label';
      if (typeof name !== 'string' || name.trim().length === 0) throw new TypeError(`${fn}: name must be a non-empty string, got ${show(name)}`);
      if (NUMBER.test(name.trim()) || /[<>=]/.test(name)) throw new RangeError(`${fn}: name must not be a number or contain <, > or =, got ${show(name)}`);
      const { start, created } = resolvePosition(fn, s, position, null);
      const labels = created !== undefined ? withLabel(s.labels, created, s.duration) : s.labels;
      return builder({ ...s, labels: withLabel(labels, name, start) });
    },
    resolve(position, duration = 0) {
      return resolvePosition('score.resolve', s, position, duration).start;
    },
    get duration() {
      return s.duration;
    },
    get labels() {
      return s.labels;
    },
    build() {
      if (s.entries.length === 0) throw new RangeError('score.build: add at least one clip first');
      const names: string[] = [];
      const byTrack = new Map<string, Placed<unknown>[]>();
      for (const e of s.entries) {
        let list = byTrack.get(e.track);
        if (!list) {
          list = [];
          byTrack.set(e.track, list);
          names.push(e.track);
        }
        list.push({ clip: e.clip, start: e.start });
      }
      const clipsOf = new Map<string, Clip<unknown>>();
      for (const [name, list] of byTrack) {
        const c = track(list);
        setAnnotation(c, { label: name });
        clipsOf.set(name, c);
      }
      const points = names.map((n) => (clipsOf.get(n) as Clip<unknown>).point);
      const value = (t: number): T => {
        const out: Record<string, unknown> = {};
        for (let k = 0; k < names.length; k++) out[names[k] as string] = (points[k] as (t: number) => unknown)(t);
        return out as T;
      };
      const sc = rawClip(value, s.duration, s.labels, {}) as Clip<T> & { track: Score<T>['track']; tracks: Score<T>['tracks']; entries: Score<T>['entries'] };
      sc.track = <K extends keyof T & string>(name: K): Clip<T[K]> => {
        const c = clipsOf.get(name);
        if (!c) throw new RangeError(`score.track: no track named ${show(name)}; tracks are ${show(names)}`);
        return c as Clip<T[K]>;
      };
      sc.tracks = Object.freeze(names.slice()) as readonly (keyof T & string)[];
      sc.entries = Object.freeze(s.entries.map((e) => Object.freeze({ track: e.track, start: e.start, end: e.start + e.clip.duration })));
      // Described as its tracks, in the order they first appeared, each labelled with its name.
      describeAs(sc, () => ({ kind: 'score', duration: sc.duration, children: names.map((n) => ({ of: clipsOf.get(n) })) }));
      return sc as Score<T>;
    },
  };
}

/**
 * Starts an empty score: named tracks of clips placed with GSAP's position vocabulary (see the
 * module notes), compiled to typed {@link track}s by `build()`.
 * @example
 * const move = clip(linear(numberInterp, 0, 100), 1);
 * const fade = clip(linear(numberInterp, 1, 0), 0.5);
 * const s = score().add('x', move).label('out').add('opacity', fade, 'out-=0.25').add('x', clip(linear(numberInterp, 100, 0), 1), '<').build();
 * s.entries.map((e) => e.start); // [0, 0.75, 0.75]
 * s.duration; // 1.75
 * s.point(1); // { x: 75, opacity: 0.5 }
 */
export function score(): ScoreBuilder<Record<never, never>> {
  return builder({ entries: [], labels: Object.freeze({}), duration: 0, recentStart: 0, recentEnd: 0, recentDuration: 0 });
}
