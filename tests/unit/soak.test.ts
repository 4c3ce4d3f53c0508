/**
 * The shortened soak: `bench/soak.ts` (what `npm run soak` runs for 10^6 frames per path) for
 * 2 × 10^5 frames per path, in a child `node --expose-gc` (vitest's workers have no `global.gc`).
 * The retained heap, sampled after forced full collections, must be flat: a slope (the median of
 * the slopes between successive samples, so a one-off step such as late optimised code is not a
 * trend) of
 * at most `SLOPE_BOUND` (10^5 bytes per 10^5 frames, 1 byte per frame) on the generic path, the
 * fast paths (`sampleInto`, `createTimeline`, struct and combinator kernels, one-value applications) and the webgl `Player` on a fake clock. A leak of one
 * small object per frame retains at least 16 bytes per frame; the `leak` control path does exactly
 * that and must exceed the bound, so the measurement is shown to be able to fail.
 */
import { spawnSync } from 'node:child_process';
import { fileURLToPath } from 'node:url';
import { expect, test } from 'vitest';

interface Report {
  bound: number;
  results: { path: string; frames: number; slope: number; samples: [number, number][]; checksum: number }[];
}

const root = fileURLToPath(new URL('../../', import.meta.url));

test('heap slope per 10^5 frames is flat on every path; a one-object-per-frame leak exceeds the bound', () => {
  const r = spawnSync(
    process.execPath,
    ['--expose-gc', '--conditions=kinema-source', '--import', 'tsx', 'bench/soak.ts', '--frames', '200000', '--samples', '10', '--json'],
    { cwd: root, encoding: 'utf8', timeout: 300_000 },
  );
  expect(r.stderr).toBe('');
  expect(r.status).toBe(0);
  const report = JSON.parse(r.stdout) as Report;
  expect(report.bound).toBe(100_000);
  const slopes = Object.fromEntries(report.results.map((x) => [x.path, Math.round(x.slope)]));
  expect(Object.keys(slopes)).toEqual(['generic', 'sampleInto', 'timeline', 'player', 'structs', 'oneValue', 'scene', 'leak']);
  for (const x of report.results) {
    expect(x.frames).toBe(200_000);
    expect(x.samples.length).toBe(10);
    expect(Number.isFinite(x.checksum)).toBe(true);
    if (x.path === 'leak') expect(x.slope, `control slope ${x.slope}`).toBeGreaterThan(report.bound * 8);
    else expect(x.slope, `${x.path}: ${JSON.stringify(slopes)}`).toBeLessThanOrEqual(report.bound);
  }
}, 300_000);
