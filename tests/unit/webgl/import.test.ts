/**
 * Importing @kinema/webgl touches no DOM global (safe in Node and during SSR): every read of
 * `window`, `document`, `requestAnimationFrame` or `matchMedia` during a fresh import is recorded
 * with its stack, and none may come from the package's own source.
 */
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
