/**
 * Importing @kinema/webgl touches no DOM global (safe in Node and during SSR): every read of
 * `window`, `document`, `requestAnimationFrame` or `matchMedia` during a fresh import is recorded
 * with its stack, and none may come from the package's own source. The same for both packages in a
 * `worker_threads` Worker and in a fresh Node process, with a trapped `globalThis` (see
 * `import-probe.mjs`): no lookup of a DOM global or a timer from packages/*\/src at import or while
 * computing frames as server-side rendering does, and no timer or handle started.
 */
import { spawnSync } from 'node:child_process';
import { fileURLToPath } from 'node:url';
import { Worker } from 'node:worker_threads';
import { expect, test, vi } from 'vitest';

const names = ['window', 'document', 'requestAnimationFrame', 'cancelAnimationFrame', 'matchMedia', 'navigator'] as const;

test('a fresh import reads no DOM global from packages/webgl/src', async () => {
  const reads: { name: string; stack: string }[] = [];
  const saved = names.map((name) => [name, Object.getOwnPropertyDescriptor(globalThis, name)] as const);
  for (const name of names) {
    Object.defineProperty(globalThis, name, {
      configurable: true,
      get() {
        // The frame that read the global (line 0 is the message, line 1 this getter).
        reads.push({ name, stack: (new Error().stack ?? '').split('\n')[2] ?? '' });
        return undefined;
      },
    });
  }
  try {
    vi.resetModules();
    const webgl = await import('@kinema/webgl');
    expect(typeof webgl.createStage).toBe('function');
    const ours = reads.filter((r) => r.stack.includes('packages/webgl/src'));
    expect(ours.map((r) => `${r.name} read at ${r.stack}`)).toEqual([]);
    expect(reads.length).toBeGreaterThan(0); // the probe works: three.js itself checks `window`
    // The lookups happen when asked for, not at import.
    webgl.documentVisibility();
    webgl.prefersReducedMotion()();
    expect(reads.filter((r) => r.stack.includes('packages/webgl/src')).map((r) => r.name)).toEqual(expect.arrayContaining(['document', 'matchMedia']));
  } finally {
    for (const [name, d] of saved) {
      if (d) Object.defineProperty(globalThis, name, d);
      else delete (globalThis as Record<string, unknown>)[name];
    }
  }
});

interface ProbeReport {
  thread: 'main' | 'worker';
  touches: { name: string; how: string; phase: string; ours: boolean; at: string }[];
  resourcesBefore: string[];
  resourcesAfterImport: string[];
  exported: { core: number; webgl: number; sampled: number; filled: number; sought: number };
}

const probe = fileURLToPath(new URL('./import-probe.mjs', import.meta.url));

function checkReport(r: ProbeReport): void {
  // The probe ran: both packages loaded, frames computed, and its traps saw three.js look for `window`.
  expect(r.exported).toEqual({ core: expect.any(Number), webgl: expect.any(Number), sampled: 9, filled: 8, sought: 2 });
  expect(r.exported.core).toBeGreaterThan(50);
  expect(r.touches.some((t) => t.name === 'window' && t.phase === 'import')).toBe(true);
  expect(r.touches.filter((t) => t.ours).map((t) => `${t.phase}: ${t.name} (${t.how}) at ${t.at}`)).toEqual([]);
  // Nothing started: no timer or immediate is alive after the import.
  expect(r.resourcesAfterImport.filter((k) => k === 'Timeout' || k === 'Immediate')).toEqual([]);
}

test('in a worker_threads Worker, importing both packages and computing frames touches no DOM global or timer, and starts nothing', async () => {
  const report = await new Promise<ProbeReport>((resolve, reject) => {
    const w = new Worker(probe, { execArgv: ['--conditions=kinema-source'] });
    w.once('message', (m: ProbeReport) => {
      resolve(m);
      void w.terminate();
    });
    w.once('error', reject);
    w.once('exit', (code) => reject(new Error(`probe worker exited with ${code} before reporting`)));
  });
  expect(report.thread).toBe('worker');
  checkReport(report);
}, 60_000);

test('in a fresh Node process (the main thread, as in SSR), the same', () => {
  const r = spawnSync(process.execPath, ['--conditions=kinema-source', probe], { encoding: 'utf8', timeout: 60_000 });
  expect(r.stderr).toBe('');
  const report = JSON.parse(r.stdout) as ProbeReport;
  expect(report.thread).toBe('main');
  checkReport(report);
}, 60_000);
