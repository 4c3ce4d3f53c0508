/**
 * `run` with a time given as a (non-constant) stream of Times reads the pair stream
 * `zip(actions, time)` directly instead of building it with the combinators (so `run` does not
 * bring them into a bundle). Law, property-tested: it runs exactly what running
 * `map(zip(actions, time), (p) => p[0])` on the time of frame 0 runs (the same actions in the
 * same order, the same number of frames, the same errors).
 */
import fc from 'fast-check';
import { describe, expect, test } from 'vitest';
import { baseWith, instantaneous, linear, makeStream, map, numberInterp, run, withTime, zip, type Action, type Base, type Frames, type RunHandle, type Stream, type Time } from '@kinema/core';

/** A time that runs every frame at once, recording the frame count and which time ran. */
function recordingTime(log: string[], name: string): Time<RunHandle> {
  return {
    start(actions: Frames<Action>) {
      log.push(`${name}:${actions.length}`);
      for (let i = 0; i < actions.length; i++) actions.at(i)();
      return { done: Promise.resolve(), stop() {}, running: false };
    },
  };
}

/** A user stream of times (not `constant`): `m` frames whatever the base, frame i the time `times[i % times.length]`. */
function timeStream(times: Time<RunHandle>[], m: number): Stream<Time<RunHandle>> {
  return makeStream((_b: Base) => ({ length: m, at: (i: number) => times[i % times.length] as Time<RunHandle> }));
}

/** What `run` did before: the combinators' pair stream, run on the time of its frame 0. */
function reference(actions: Stream<Action>, t: Stream<Time<RunHandle>>, base: Base): RunHandle {
  const zipped = zip(actions, t).frames(base);
  if (zipped.length === 0) throw new RangeError('run: the time stream has no frames on this base, so there is no time to run on');
  return (zipped.at(0)[1] as Time<RunHandle>).start(map(zip(actions, t), (p) => p[0]).frames(base));
}

const outcome = (f: () => void): string => {
  try {
    f();
    return 'ok';
  } catch (e) {
    return `${(e as Error).name}: ${(e as Error).message}`;
  }
};

describe('run with a stream of Times', () => {
  test('runs what the zip of the actions and the times runs (property)', () => {
    fc.assert(
      fc.property(fc.integer({ min: 1, max: 12 }), fc.integer({ min: 0, max: 16 }), fc.integer({ min: 1, max: 3 }), (n, m, k) => {
        const got: string[] = [];
        const want: string[] = [];
        const mk = (log: string[]) => {
          const times = Array.from({ length: k }, (_, j) => recordingTime(log, `t${j}`));
          const actions = map(linear(numberInterp, 0, n), (v) => () => void log.push(`a${v}`));
          return { actions, t: timeStream(times, m) };
        };
        const a = mk(got);
        const b = mk(want);
        const r1 = outcome(() => run(withTime(a.actions, a.t), baseWith(n)));
        const r2 = outcome(() => reference(b.actions, b.t, baseWith(n)));
        expect(r1).toBe(r2);
        expect(got).toEqual(want);
        expect(got.length).toBe(m === 0 ? 0 : Math.min(n + 1, m) + 1);
      }),
    );
  });

  test('a stream whose frames are not Times is refused, naming run and the value', () => {
    const t = makeStream(() => ({ length: 3, at: () => 42 })) as unknown as Stream<Time<RunHandle>>;
    const actions = map(linear(numberInterp, 0, 1), () => () => {});
    expect(() => run(withTime(actions, t), baseWith(2))).toThrow(new TypeError('run: the time stream must yield Times, got 42'));
  });

  test('an empty time stream is a RangeError before any action runs', () => {
    const log: number[] = [];
    const actions = map(linear(numberInterp, 0, 1), (v) => () => void log.push(v));
    expect(() => run(withTime(actions, timeStream([instantaneous], 0)), baseWith(2))).toThrow(RangeError);
    expect(log).toEqual([]);
  });

  test('a frame that is not an action is a TypeError naming run when it is read', () => {
    const t = timeStream([instantaneous], 5);
    const notActions = map(linear(numberInterp, 0, 1), (v) => v) as unknown as Stream<Action>;
    expect(() => run(withTime(notActions, t), baseWith(2))).toThrow(/^run: frame 0 of the action stream is 0, not an action/);
  });
});
