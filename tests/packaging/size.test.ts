/**
 * Bundle-size guard: every Kinema case of `npm run size` (scripts/size.ts) is measured the way
 * the script measures it and held to a ceiling. The ceilings are the sizes of the current code
 * plus a small margin, so a change that makes users download more must raise them on purpose.
 * The targets (`BUDGETS`) are printed beside the figures by `npm run size`; none is met
 * (the tween's was, at 3.92 KB, until the timeline skipped settled bindings: 4.68 KB; see the
 * report in docs/architecture.md, "Bundle size"). The probes at the end check the
 * layout that keeps small programs small: code a program does not use is absent from its bundle.
 */
import { describe, expect, it } from 'vitest';
import { BUDGETS, CASES, bundle, measure, readmeFirstExample } from '../../scripts/size.js';

/** Ceilings in gzipped bytes, per case: the size of the current code plus about 2–4 %, and never above a budget that is met. */
const CEILINGS: Record<keyof typeof CASES, number> = {
  'README first example': 5_700,
  'a tween': 4_950,
  everything: 51_500,
  'everything of @kinema/webgl (three external)': 24_300,
  'everything of @kinema/webgl (three and @kinema/core external)': 14_450,
};

describe('bundle sizes (min+gzip)', () => {
  it('measures the README\u2019s first example as the README writes it', () => {
    const entry = readmeFirstExample();
    expect(entry).toMatch(/^import \{[^}]*\blinear\b[^}]*\} from '@kinema\/core';\nexport const used = \[/);
  });

  it.each(Object.keys(CASES) as (keyof typeof CASES)[])('%s stays under its ceiling', async (name) => {
    const external = name.includes('@kinema/core external') ? ['three', '@kinema/core'] : ['three'];
    const row = await measure(name, CASES[name].Kinema, external);
    expect(row.gzip).toBeGreaterThan(200); // something was bundled
    expect(row.gzip, `${name}: ${row.gzip} B gzipped (issue target ${BUDGETS[name] ?? 'none'} B)`).toBeLessThanOrEqual(CEILINGS[name]);
  });

  it('tree-shakes: one export costs far less than everything', async () => {
    const one = await measure('one', `import { numberInterp } from '@kinema/core'; console.log(numberInterp);`);
    const all = await measure('all', CASES.everything.Kinema);
    expect(one.gzip * 5).toBeLessThan(all.gzip);
  });

  /** The text of the bundle of `entry`, minified as `npm run size` builds it. */
  const text = async (entry: string): Promise<string> => new TextDecoder().decode(await bundle('probe', entry));

  // What a program does not use falls away: each probe bundles a program and checks that code
  // only another part of the library needs (found by a message or source text of its own) is absent.
  it('seq, map and rock bring neither repeat, loop, zip nor par', async () => {
    const code = await text(`import { linear, map, numberInterp, rock, sample, seq, baseWith } from '@kinema/core';
      console.log(sample(map(seq(rock(linear(numberInterp, 0, 1)), linear(numberInterp, 1, 2)), (v) => v * 2), baseWith(8)));`);
    expect(code).toContain('seq: the first argument is infinite');
    for (const absent of ['nothing to cycle', 'par: a frame of s1', 'the stream has no frames, got index', 'withBase']) expect(code).not.toContain(absent);
  });

  it('a tween brings neither the clip vocabulary, describe, nor other dictionaries', async () => {
    const code = await text(CASES['a tween'].Kinema);
    expect(code).toContain('Timeline.add: target must be an object');
    for (const absent of ['must be a clip', 'kind:"timeline"', 'finite numbers, got', 'oklab']) expect(code).not.toContain(absent);
  });

  it('a tween brings none of linear\u2019s per-width loops: they come with sampleInto, the split loops with typedBase', async () => {
    const tween = await text(CASES['a tween'].Kinema);
    const bulk = await text(`import { baseWith, linear, sampleInto, typedBase, vec4Interp } from '@kinema/core';
      console.log(sampleInto(linear(vec4Interp, [0, 0, 0, 0], [1, 2, 3, 4]), typedBase(baseWith(8)), new Float64Array(36)));`);
    // The width-4 loop reads coefficient 11 (`C[11]`); the split loops are unrolled by eight (`base[i + 7]`).
    for (const loop of [/\[11\]/, /\+7\]/]) {
      expect(bulk).toMatch(loop);
      expect(tween).not.toMatch(loop);
    }
    expect(bulk).toContain('sampleInto: out has');
    expect(tween).not.toContain('sampleInto:');
  });

  it('an un-eased tween brings no easing: only the registry of in-place forms the timeline asks', async () => {
    const code = await text(CASES['a tween'].Kinema);
    for (const absent of ['easings.', 'cubicBezierEasing', 'springEasing', 'input must be a number', 'steps(']) expect(code).not.toContain(absent);
  });

  it('run on instantaneous brings no combinator', async () => {
    const code = await text(`import { baseWith, instantaneous, pointwise, run, withTime } from '@kinema/core';
      run(withTime(pointwise(() => () => {}), instantaneous), baseWith(4));`);
    expect(code).toContain('instantaneous: the stream is infinite');
    for (const absent of ['par: a frame of s1', '"zip"', '"map"']) expect(code).not.toContain(absent);
  });

  it('one three.js dictionary brings neither the quaternion nor the colour dictionaries', async () => {
    const code = await text(`import { vector3Interp } from '@kinema/webgl'; console.log(vector3Interp);`);
    expect(code).toContain('.z');
    for (const absent of ['quaternionInterp', 'quatSlerp', 'eulerInterp', 'colorOklabInterp']) expect(code).not.toContain(absent);
    expect((await measure('vector3Interp', `import { vector3Interp } from '@kinema/webgl'; console.log(vector3Interp);`)).gzip).toBeLessThan(1024);
  });
});
