/**
 * `npm run size`: what Kinema and its peers cost in a user's bundle, min+gzip.
 *
 * Every case is a small entry module bundled by esbuild exactly as an app bundler would:
 * `bundle`, `minify`, tree shaking on, ES module output, `three` external (it is the app's own
 * dependency), then gzip at level 9. Kinema is bundled from its sources through the package's
 * `kinema-source` export condition (the same code tsc emits into `dist`, so the figures do not
 * depend on a build having run); the peers from their published ES builds in `node_modules`.
 *
 * The tween case is each library's documented smallest way to tween one property of a plain
 * object over one second and read it at 0.5 s; "everything" is the package's whole main entry.
 */
import { gzipSync } from 'node:zlib';
import { readFileSync } from 'node:fs';
import { join, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';
import { build } from 'esbuild';

const root = resolve(fileURLToPath(new URL('..', import.meta.url)));

/** One measured entry. */
export interface SizeRow {
  /** What the entry does. */
  readonly name: string;
  /** Minified bytes. */
  readonly min: number;
  /** Minified and gzipped (level 9) bytes. */
  readonly gzip: number;
}

/** Bundles `contents` (an ES module importing packages) and returns its minified and gzipped size. */
export async function measure(name: string, contents: string, external: readonly string[] = ['three']): Promise<SizeRow> {
  const code = await bundle(name, contents, external);
  return { name, min: code.length, gzip: gzipSync(code, { level: 9 }).length };
}

/** The minified bundle of `contents`, as {@link measure} builds it. */
export async function bundle(name: string, contents: string, external: readonly string[] = ['three']): Promise<Uint8Array> {
  const result = await build({
    stdin: { contents, resolveDir: root, loader: 'js', sourcefile: `${name}.js` },
    bundle: true,
    minify: true,
    treeShaking: true,
    write: false,
    format: 'esm',
    platform: 'browser',
    target: 'es2022',
    conditions: ['kinema-source'],
    external: [...external],
    logLevel: 'silent',
  });
  return result.outputFiles[0]!.contents;
}

/**
 * The README's first example: the first import from `@kinema/core` in the first ```ts block of
 * the root README, with every imported name used (read from the README, so it cannot drift).
 */
export function readmeFirstExample(): string {
  const readme = readFileSync(join(root, 'README.md'), 'utf8');
  const block = /```ts\n([\s\S]*?)```/.exec(readme)?.[1] ?? '';
  const m = /import\s*\{([^}]*)\}\s*from\s*'@kinema\/core';/.exec(block);
  if (!m) throw new Error(`size: the README's first ts block has no import from '@kinema/core'`);
  const names = m[1]!.split(',').map((n) => n.trim()).filter((n) => n !== '' && !n.startsWith('type '));
  return `${m[0]}\nexport const used = [${names.join(', ')}];`;
}

/** The entries measured for each library, by case. */
export const CASES = {
  'README first example': { Kinema: readmeFirstExample() },
  'a tween': {
    Kinema: `import { createTimeline, linear, numberInterp } from '@kinema/core';
      const o = { x: 0 }; const tl = createTimeline(); tl.add(linear(numberInterp, 0, 100), o, 'x', { duration: 1 }); tl.seek(0.5); console.log(o.x);`,
    'tween.js': `import { Tween, Group } from '@tweenjs/tween.js';
      const o = { x: 0 }; const g = new Group(); const t = new Tween(o, g).to({ x: 100 }, 1000).start(0); g.update(500); console.log(o.x, t);`,
    popmotion: `import { animate } from 'popmotion';
      const o = { x: 0 }; animate({ from: 0, to: 100, duration: 1000, autoplay: false, onUpdate: (v) => { o.x = v; } }).stop(); console.log(o.x);`,
    Motion: `import { animate } from 'motion';
      const o = { x: 0 }; const c = animate(o, { x: 100 }, { duration: 1 }); c.pause(); c.time = 0.5; console.log(o.x);`,
    GSAP: `import { gsap } from 'gsap';
      const o = { x: 0 }; const t = gsap.to(o, { x: 100, duration: 1, paused: true }); t.seek(0.5); console.log(o.x);`,
  },
  everything: {
    Kinema: `export * from '@kinema/core';`,
    'tween.js': `export * from '@tweenjs/tween.js';`,
    popmotion: `export * from 'popmotion';`,
    Motion: `export * from 'motion';`,
    GSAP: `export * from 'gsap';`,
  },
  'everything of @kinema/webgl (three external)': { Kinema: `export * from '@kinema/webgl';` },
  'everything of @kinema/webgl (three and @kinema/core external)': { Kinema: `export * from '@kinema/webgl';` },
} as const satisfies Record<string, Record<string, string>>;

/** The libraries of the table, in column order. */
export const LIBRARIES = ['Kinema', 'tween.js', 'popmotion', 'Motion', 'GSAP'] as const;

/** Kinema's budgets in gzipped bytes (the figures: 1 KB = 1024 bytes). */
export const BUDGETS: Record<string, number> = {
  'README first example': 2 * 1024,
  'a tween': 4 * 1024,
  everything: 12 * 1024,
  'everything of @kinema/webgl (three external)': 9 * 1024,
};

/** Measures every case of every library. */
export async function measureAll(): Promise<Record<string, Record<string, SizeRow>>> {
  const out: Record<string, Record<string, SizeRow>> = {};
  for (const [c, libs] of Object.entries(CASES)) {
    out[c] = {};
    const external = c.includes('@kinema/core external') ? ['three', '@kinema/core'] : ['three'];
    for (const [lib, contents] of Object.entries(libs)) out[c][lib] = await measure(`${c} / ${lib}`, contents, external);
  }
  return out;
}

const kb = (n: number): string => `${(n / 1024).toFixed(2)} KB`;

/** The table `npm run size` prints. */
export function formatTable(rows: Record<string, Record<string, SizeRow>>): string {
  const head = ['case', ...LIBRARIES, 'Kinema budget'];
  const lines = [head, head.map(() => '---')];
  for (const [c, libs] of Object.entries(rows)) {
    const budget = BUDGETS[c];
    const k = libs['Kinema'];
    const mark = budget !== undefined && k !== undefined ? `${kb(budget)} ${k.gzip <= budget ? 'met' : 'MISSED'}` : '';
    lines.push([c, ...LIBRARIES.map((l) => (libs[l] ? kb(libs[l].gzip) : '')), mark]);
  }
  return lines.map((l) => `| ${l.join(' | ')} |`).join('\n');
}

if (process.argv[1] && resolve(process.argv[1]) === fileURLToPath(import.meta.url)) {
  const rows = await measureAll();
  process.stdout.write(`Bundle sizes, min+gzip (esbuild minify + gzip -9; three external):\n\n${formatTable(rows)}\n`);
}
