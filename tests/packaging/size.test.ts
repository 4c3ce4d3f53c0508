/**
 * Bundle-size guard: every Kinema case of `npm run size` (scripts/size.ts) is measured the way
 * the script measures it and held to a ceiling. The ceilings are the sizes of the current code
 * plus a small margin, so a change that makes users download more must raise them on purpose.
 * The targets (`BUDGETS`) are printed beside the figures by `npm run size`; the closing
 * note of the packaging work says which are met.
 */
import { describe, expect, it } from 'vitest';
import { BUDGETS, CASES, measure, readmeFirstExample } from '../../scripts/size.js';

/** Ceilings in gzipped bytes, per case. */
const CEILINGS: Record<keyof typeof CASES, number> = {
  'README first example': 6_400,
  'a tween': 4_900,
  everything: 49_300,
  'everything of @kinema/webgl (three external)': 24_600,
  'everything of @kinema/webgl (three and @kinema/core external)': 13_300,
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
});
