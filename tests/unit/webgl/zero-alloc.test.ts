/**
 * The zero-allocation claim, measured: `alloc-probe.ts` runs 10^5 frames of each per-frame path in
 * a child `node --expose-gc --max-semi-space-size=1` (vitest's workers have no `global.gc`; a 1 MB
 * young generation makes 16 bytes per frame, one boxed number, collect at least once in 10^5
 * frames), one child per path so no path's compilation or garbage lands in another's window. After
 * forced full collections it counts the garbage collections during the frames (a
 * `PerformanceObserver` on `gc` entries) and the growth of `heapUsed`. A window with collections
 * is followed by up to four more (code not yet optimised boxes numbers, compiled code lands in the
 * heap; every window's tally is in the result's `trail`); a path that allocates per
 * frame shows collections in every window, as the control does.
 *
 * The child runs with V8's default (concurrent) compilation, so what the optimising compiler
 * inlines depends on the machine's load, as in a browser. The eased paths call several different
 * library easings in one process (`EASES` in the probe: `sineInOut`, a `cubicBezierEasing`,
 * `cssEasing('ease-in-out')`, `steps`, `springEasing`, a CSS `linear()`, …), so their easing call
 * sites see many targets and may be left out of line; a double passed to or returned from such a
 * call would be boxed. The library's easings are called through their in-place forms
 * (`easingInPlace`: a `Float64Array` in, nothing returned), so the measured paths must stay
 * allocation-free whatever is inlined. (A user's own `(t) => number` easing is called directly and
 * may box its number when it is not inlined: the probe does not use one.)
 *
 * Kinema's paths must show no collection and less than one byte per frame (what remains is the
 * compiler's own code and feedback, not garbage of the frames): the buffer bindings
 * (`bindInstanceMatrices`, `bindAttribute` for positions, colours, and a partial range of curves),
 * `createTimeline().seek` (scalar and tuple runs with eased bindings, eased curve and slerp kernels),
 * `seekActions`, `bindColor(linear(oklabInterp, …))`, `bindPosition`, `bindQuaternion` and
 * `bindUniform` with `Vector3` and `Color` uniforms. The `leak` control allocates one small object
 * per frame and must be caught, so the measurement is shown to be able to fail.
 */
import { spawnSync } from 'node:child_process';
import { fileURLToPath } from 'node:url';
import { describe, expect, test } from 'vitest';

const root = fileURLToPath(new URL('../../../', import.meta.url));

interface Result {
  path: string;
  frames: number;
  gcs: number;
  bytesPerFrame: number;
  /** Each window's `collections/bytes per frame`. */
  trail: string;
  checksum: number;
}

function probe(path: string): Result {
  const r = spawnSync(
    process.execPath,
    ['--expose-gc', '--max-semi-space-size=1', '--conditions=kinema-source', '--import', 'tsx', 'tests/unit/webgl/alloc-probe.ts', '--paths', path, '--frames', '100000'],
    { cwd: root, encoding: 'utf8', timeout: 240_000 },
  );
  expect(r.stderr).toBe('');
  expect(r.status).toBe(0);
  const { results } = JSON.parse(r.stdout) as { results: Result[] };
  expect(results.length).toBe(1);
  return results[0] as Result;
}

const PATHS = ['composedKernel', 'instanceMatrices', 'attribute', 'colorAttribute', 'timeline', 'seekActions', 'bindColor(oklab)', 'bindPosition', 'bindQuaternion', 'bindUniform'];

describe('per-frame paths allocate nothing over 10^5 frames', () => {
  for (const path of PATHS) {
    test(path, () => {
      const r = probe(path);
      expect(r.frames).toBe(100_000);
      expect(Number.isFinite(r.checksum)).toBe(true);
      expect(r.gcs, `${path}: ${JSON.stringify(r)}`).toBe(0);
      expect(r.bytesPerFrame, `${path}: ${JSON.stringify(r)}`).toBeLessThan(1);
    }, 240_000);
  }

  test('the control that allocates one small object per frame is caught', () => {
    const r = probe('leak');
    expect(r.gcs).toBeGreaterThan(0);
  }, 240_000);
});
