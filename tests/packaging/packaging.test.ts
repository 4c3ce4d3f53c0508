/**
 * The packages as users get them: both are packed from a clean copy of their sources (no `dist`,
 * so `prepack` must build it), the tarballs are installed into a fresh temporary project next to
 * `three` and `@types/three`, and then:
 *
 * - Node imports them as ES modules and with `require()` (Node ≥ 20.19 loads ES modules that
 *   way), and the values they compute are checked;
 * - strict TypeScript consumers typecheck with `skipLibCheck: false` under `module: nodenext`
 *   (an ES module file and a CommonJS `.cts` file) and under `moduleResolution: bundler`, and a
 *   misuse must be a type error (so the declarations are not `any`);
 * - Vite builds a page that imports both packages and three.js, with three.js bundled once;
 * - publint and arethetypeswrong check the tarballs, and any error fails the test.
 *
 * Everything runs in a temporary folder removed afterwards; installs come from npm's cache
 * (`--prefer-offline`: `npm ci` of the repository has put `three` and `@types/three` there).
 */
import { execFile } from 'node:child_process';
import { cp, mkdir, mkdtemp, readFile, readdir, rm, symlink, writeFile } from 'node:fs/promises';
import { tmpdir } from 'node:os';
import { join, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';
import { promisify } from 'node:util';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';

const run = promisify(execFile);
const root = resolve(fileURLToPath(new URL('../..', import.meta.url)));
const repoModules = join(root, 'node_modules');
const tscBin = join(repoModules, 'typescript', 'bin', 'tsc');
const viteBin = join(repoModules, 'vite', 'bin', 'vite.js');
const attwBin = join(repoModules, '@arethetypeswrong', 'cli', 'dist', 'index.js');
const THREE_VERSION = JSON.parse(await readFile(join(repoModules, 'three', 'package.json'), 'utf8')).version as string;
const TYPES_THREE_VERSION = JSON.parse(await readFile(join(repoModules, '@types', 'three', 'package.json'), 'utf8')).version as string;

let dir = '';
let consumer = '';
const tarballs: Record<'core' | 'webgl', string> = { core: '', webgl: '' };
const packed: Record<'core' | 'webgl', string[]> = { core: [], webgl: [] };

/** Runs a command; on failure the error carries its stdout and stderr. */
async function sh(file: string, args: readonly string[], cwd: string, env: NodeJS.ProcessEnv = {}): Promise<string> {
  try {
    const { stdout } = await run(file, args, { cwd, env: { ...process.env, ...env }, maxBuffer: 64 * 1024 * 1024 });
    return stdout;
  } catch (e) {
    const err = e as { stdout?: string; stderr?: string; message: string };
    throw new Error(`${file} ${args.join(' ')} (in ${cwd}) failed: ${err.message}\n${err.stdout ?? ''}\n${err.stderr ?? ''}`);
  }
}

const npm = (args: readonly string[], cwd: string): Promise<string> => sh('npm', [...args, '--no-audit', '--no-fund', '--loglevel=error'], cwd);

beforeAll(async () => {
  dir = await mkdtemp(join(tmpdir(), 'kinema-packaging-'));
  // A clean checkout of the two packages: sources, manifests, READMEs, licences, no dist.
  const src = join(dir, 'src');
  for (const pkg of ['core', 'webgl']) {
    await cp(join(root, 'packages', pkg), join(src, 'packages', pkg), {
      recursive: true,
      filter: (p) => !/[\\/](dist|node_modules)([\\/]|$)/.test(p.slice(root.length)),
    });
  }
  await cp(join(root, 'tsconfig.base.json'), join(src, 'tsconfig.base.json'));
  await writeFile(join(src, 'package.json'), JSON.stringify({ name: 'kinema-pack', private: true, workspaces: ['packages/core', 'packages/webgl'] }));
  // What the build needs, linked from the repository instead of installed again.
  const nm = join(src, 'node_modules');
  await mkdir(join(nm, '.bin'), { recursive: true });
  await mkdir(join(nm, '@kinema'), { recursive: true });
  await mkdir(join(nm, '@types'), { recursive: true });
  await symlink(join(repoModules, 'typescript'), join(nm, 'typescript'));
  await symlink(join(repoModules, 'three'), join(nm, 'three'));
  await symlink(join(repoModules, '@types', 'three'), join(nm, '@types', 'three'));
  await symlink(join(src, 'packages', 'core'), join(nm, '@kinema', 'core'));
  await symlink(join(repoModules, 'typescript', 'bin', 'tsc'), join(nm, '.bin', 'tsc'));
  const packs = join(dir, 'packs');
  await mkdir(packs);
  const out = JSON.parse(await npm(['pack', '-w', '@kinema/core', '-w', '@kinema/webgl', '--pack-destination', packs, '--json'], src)) as {
    name: string;
    filename: string;
    files: { path: string }[];
  }[];
  for (const p of out) {
    const key = p.name === '@kinema/core' ? 'core' : 'webgl';
    tarballs[key] = join(packs, p.filename);
    packed[key] = p.files.map((f) => f.path);
  }

  // The consumer: a fresh project with the tarballs, three and @types/three.
  consumer = join(dir, 'consumer');
  await mkdir(consumer);
  await writeFile(
    join(consumer, 'package.json'),
    JSON.stringify({
      name: 'kinema-consumer',
      private: true,
      type: 'module',
      dependencies: { '@kinema/core': `file:${tarballs.core}`, '@kinema/webgl': `file:${tarballs.webgl}`, three: THREE_VERSION },
      devDependencies: { '@types/three': TYPES_THREE_VERSION },
    }),
  );
  await npm(['install', '--prefer-offline', '--ignore-scripts'], consumer);
}, 600_000);

afterAll(async () => {
  if (dir) await rm(dir, { recursive: true, force: true });
});

describe('the tarballs', () => {
  it.each(['core', 'webgl'] as const)('%s ships dist, declarations, README, LICENSE and CHANGELOG', (pkg) => {
    const files = packed[pkg];
    for (const f of ['dist/index.js', 'dist/index.d.ts', 'dist/index.d.ts.map', 'src/index.ts', 'README.md', 'LICENSE', 'CHANGELOG.md', 'package.json']) {
      expect(files, `${pkg} tarball`).toContain(f);
    }
    expect(files.some((f) => f.endsWith('.test.ts') || f.startsWith('node_modules/'))).toBe(false);
  });

  it.each(['core', 'webgl'] as const)('%s declares its requirements', async (pkg) => {
    const manifest = JSON.parse(await readFile(join(consumer, 'node_modules', '@kinema', pkg, 'package.json'), 'utf8')) as Record<string, unknown>;
    for (const key of ['repository', 'homepage', 'bugs', 'keywords', 'engines', 'license']) expect(manifest[key], key).toBeTruthy();
    expect(manifest['exports']).toMatchObject({ '.': { types: './dist/index.d.ts', default: './dist/index.js' }, './package.json': './package.json' });
    const peers = manifest['peerDependencies'] as Record<string, string>;
    expect(peers['typescript']).toBe('>=5.4');
    if (pkg === 'webgl') {
      expect(peers['three']).toBe('>=0.187.0 <0.188.0');
      expect(peers['@types/three']).toBeTruthy();
      expect(manifest['peerDependenciesMeta']).toMatchObject({ '@types/three': { optional: true } });
      expect((manifest['dependencies'] as Record<string, string>)['@kinema/core']).toBe('^0.1.0');
    }
  });
});

describe('Node', () => {
  const script = `
    const linearValues = core.sample(core.linear(core.numberInterp, 0, 10), core.baseWith(4));
    const mesh = new three.Object3D();
    core.run(core.withTime(webgl.bindPosition(core.linear(core.vec3Interp, [0, 0, 0], [1, 2, 3]), mesh), core.instantaneous), core.baseWith(2));
    console.log(JSON.stringify({ linearValues, position: mesh.position.toArray(), stage: typeof webgl.createStage }));
  `;
  const expected = { linearValues: [0, 2.5, 5, 7.5, 10], position: [1, 2, 3], stage: 'function' };

  it('imports both packages as ES modules', async () => {
    const code = `import * as core from '@kinema/core'; import * as webgl from '@kinema/webgl'; import * as three from 'three'; ${script}`;
    const out = await sh(process.execPath, ['--input-type=module', '-e', code], consumer);
    expect(JSON.parse(out)).toEqual(expected);
  });

  it('loads both packages with require()', async () => {
    const code = `const core = require('@kinema/core'); const webgl = require('@kinema/webgl'); const three = require('three'); ${script}
      console.error(require('@kinema/core/package.json').name);`;
    const file = join(consumer, 'require.cjs');
    await writeFile(file, code);
    const out = await sh(process.execPath, ['--no-warnings', file], consumer);
    expect(JSON.parse(out)).toEqual(expected);
  });
});

/** A consumer using both packages' types; the `@ts-expect-error` lines fail if types are `any`. */
const CONSUMER_TS = `
import { baseWith, createTimeline, linear, numberInterp, sample, vec3Interp, type Stream, type Vec3 } from '@kinema/core';
import { bindPosition, createStage, vector3Interp, type Stage } from '@kinema/webgl';
import { Object3D, Vector3 } from 'three';

const xs: number[] = sample(linear(numberInterp, 0, 1), baseWith(2));
const path: Stream<Vec3> = linear(vec3Interp, [0, 0, 0], [1, 1, 1]);
const mesh = new Object3D();
const action = bindPosition(path, mesh);
const v: Vector3 = vector3Interp.interp(0.5, new Vector3(), new Vector3(2, 2, 2));
const tl = createTimeline();
tl.add(linear(numberInterp, 0, 100), { x: 0 }, 'x', { duration: 1 });
export const stageFactory: (canvas: HTMLCanvasElement) => Stage = (canvas) => createStage(canvas);
// @ts-expect-error: a number stream does not bind a position
bindPosition(linear(numberInterp, 0, 1), mesh);
// @ts-expect-error: linear over numbers takes numbers
linear(numberInterp, 'a', 1);
export { xs, action, v };
`;

const CONSUMER_CTS = `
import core = require('@kinema/core');
import webgl = require('@kinema/webgl');
const n: number[] = core.sample(core.linear(core.numberInterp, 0, 1), core.baseWith(2));
// @ts-expect-error: not an export
core.noSuchExport;
export = { n, stage: webgl.createStage };
`;

async function typecheck(name: string, compilerOptions: Record<string, unknown>, files: Record<string, string>, skipLibCheck = false): Promise<void> {
  const at = join(consumer, name);
  await mkdir(at, { recursive: true });
  for (const [file, text] of Object.entries(files)) await writeFile(join(at, file), text);
  await writeFile(
    join(at, 'tsconfig.json'),
    JSON.stringify({
      compilerOptions: { strict: true, skipLibCheck, noEmit: true, target: 'ES2022', lib: ['ES2022', 'DOM'], types: [], exactOptionalPropertyTypes: true, ...compilerOptions },
      include: Object.keys(files),
    }),
  );
  await sh(process.execPath, [tscBin, '-p', at], at);
}

describe('TypeScript consumers (strict, skipLibCheck: false)', () => {
  it('module nodenext: an ES module and a CommonJS file', async () => {
    await typecheck('ts-nodenext', { module: 'nodenext', moduleResolution: 'nodenext' }, { 'index.ts': CONSUMER_TS, 'legacy.cts': CONSUMER_CTS });
  });

  it('moduleResolution bundler', async () => {
    await typecheck('ts-bundler', { module: 'esnext', moduleResolution: 'bundler' }, { 'index.ts': CONSUMER_TS });
  });

  it('reports a type error in a consumer (the check can fail)', async () => {
    await expect(typecheck('ts-broken', { module: 'nodenext', moduleResolution: 'nodenext' }, { 'index.ts': `import { linear, numberInterp } from '@kinema/core';\nlinear(numberInterp, 'a', 1);\n` }, true)).rejects.toThrow(
      /TS2345/,
    );
  });
});

describe('a Vite page', () => {
  it('builds, with three.js bundled once', async () => {
    const app = join(consumer, 'vite-app');
    await mkdir(app, { recursive: true });
    await writeFile(join(app, 'index.html'), '<!doctype html><canvas id="c"></canvas><script type="module" src="./main.js"></script>');
    await writeFile(
      join(app, 'main.js'),
      `import { baseWith, linear, numberInterp, map, withTime, run } from '@kinema/core';
       import { createStage } from '@kinema/webgl';
       import * as THREE from 'three';
       const stage = createStage(document.getElementById('c'));
       const scene = new THREE.Scene();
       const camera = new THREE.PerspectiveCamera();
       stage.show(scene, camera);
       run(withTime(map(linear(numberInterp, 0, 1), (v) => () => { camera.position.z = v; }), stage.time), baseWith(10));
       console.log(THREE.REVISION);`,
    );
    await sh(process.execPath, [viteBin, 'build', '--logLevel', 'error', '--outDir', 'out'], app);
    const assets = join(app, 'out', 'assets');
    const js = (await readdir(assets)).filter((f) => f.endsWith('.js'));
    const code = (await Promise.all(js.map((f) => readFile(join(assets, f), 'utf8')))).join('\n');
    // Every copy of three.js carries this warning (it checks for other copies at load).
    expect(code.match(/Multiple instances of Three\.js being imported/g)?.length, 'copies of three.js').toBe(1);
    expect(code.includes('Stage.show: scene must be a THREE.Scene'), 'the webgl build is in the bundle').toBe(true);
  });
});

describe('linters', () => {
  it.each(['core', 'webgl'] as const)('publint finds no error or warning in %s', async (pkg) => {
    const { publint } = await import('publint');
    const { formatMessage } = await import('publint/utils');
    const tarball = await readFile(tarballs[pkg]);
    const pkgJson = JSON.parse(await readFile(join(consumer, 'node_modules', '@kinema', pkg, 'package.json'), 'utf8'));
    const { messages } = await publint({ pack: { tarball: tarball.buffer.slice(tarball.byteOffset, tarball.byteOffset + tarball.byteLength) as ArrayBuffer }, level: 'warning', strict: true });
    expect(messages.map((m) => formatMessage(m, pkgJson, { color: false }))).toEqual([]);
  });

  it.each(['core', 'webgl'] as const)('arethetypeswrong finds no problem in %s', async (pkg) => {
    // Ignored: cjs-resolves-to-esm. The packages are ES modules only, and `require()` of them is
    // supported where the manifest says (Node ≥ 20.19, TypeScript ≥ 5.8 under nodenext), which the
    // tests above check; attw 0.18 judges with TypeScript 5.6, which predates require(esm).
    let out: string;
    try {
      out = await sh(process.execPath, [attwBin, tarballs[pkg], '--format', 'json', '--no-definitely-typed', '--ignore-rules', 'cjs-resolves-to-esm'], consumer);
    } catch (e) {
      throw new Error(`attw reported problems in ${pkg}: ${(e as Error).message.slice(0, 4000)}`);
    }
    const report = JSON.parse(out) as { analysis: { problems: unknown[] } };
    expect(report.analysis.problems.filter((p) => (p as { kind: string }).kind !== 'CJSResolvesToESM')).toEqual([]);
  });
});
