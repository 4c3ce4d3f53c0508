/**
 * What a stream knows of how it was built, for `describe` (`stream/describe.ts`): generators and
 * the clip and keyframe builders register a lazy thunk (a closure over their arguments) with
 * {@link describeAs}; the thunk runs only when the stream is described. Combinators need no
 * thunk: their nodes keep their kind and inputs already (`stream/node.ts`); nor do timelines,
 * whose description `describe` asks `timeline.ts` for (so a program that never describes a
 * timeline does not carry that code).
 *
 * Laws: registering costs one closure and one `WeakMap` entry when the stream is built, nothing per
 * frame, and never changes a frame; an unregistered stream describes itself as `{ kind: 'stream' }`.
 * This module imports nothing, so every builder can use it without an import cycle.
 * @module
 */

/** Where the code that built a part of a stream is (1-based line and column, as editors count). */
export interface SourceLocation {
  /** 1-based line of the call. */
  readonly line: number;
  /** 1-based column of the call. */
  readonly column: number;
  /** 1-based line where the call ends, when known. */
  readonly endLine?: number;
  /** 1-based column just past the call's end, when known. */
  readonly endColumn?: number;
}

/**
 * One input of a described part: another stream (or sequence, timeline, clip) or a literal part
 * (`spec`), with how it sees its parent's base and where it shows.
 */
export interface DescribedChild {
  /** The input: a stream, a sequence, a timeline (anything `describe` takes). */
  readonly of?: unknown;
  /** A part with no stream of its own (a keyframe segment). */
  readonly spec?: DescribedSpec;
  /** The base the input sees, from the parent's (default: the parent's base). */
  readonly base?: (base: readonly number[]) => readonly number[];
  /**
   * The parent's base values where this input shows, `[from, to)` (`to` included when it is the
   * last window): a clip on a track, a keyframe segment. Without it, the input shows wherever
   * the parent does.
   */
  readonly window?: readonly [number, number];
}

/** What a registered thunk returns: the part's kind, parameters, duration and inputs. */
export interface DescribedSpec {
  readonly kind: string;
  readonly params?: Readonly<Record<string, unknown>>;
  /** Seconds, for clips and timelines. */
  readonly duration?: number;
  readonly children?: readonly DescribedChild[];
  /** `true` when the part's inputs are those of its combinator node (`rock` is a `seq` node). */
  readonly structural?: boolean;
}

/** Notes added to a stream after it was built (see `annotate`). */
export interface Annotation {
  /** A name for the part, shown on the timeline. */
  readonly label?: string;
  /** Where the code that built it is. */
  readonly source?: SourceLocation;
}

const thunks = new WeakMap<object, () => DescribedSpec>();
const notes = new WeakMap<object, Annotation>();

/** Registers how `x` describes itself (a lazy thunk); returns `x`. For the library's builders. */
export function describeAs<S extends object>(x: S, thunk: () => DescribedSpec): S {
  thunks.set(x, thunk);
  return x;
}

/** The thunk registered for `x`, if any. */
export function describerOf(x: object): (() => DescribedSpec) | undefined {
  return thunks.get(x);
}

/** Adds (merges) an annotation to `x`. */
export function setAnnotation(x: object, a: Annotation): void {
  const old = notes.get(x);
  notes.set(x, old ? { ...old, ...a } : a);
}

/** The annotation of `x`, if any. */
export function annotationOf(x: object): Annotation | undefined {
  return notes.get(x);
}
