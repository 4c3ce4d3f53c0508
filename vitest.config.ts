import { defineConfig } from 'vitest/config';

/**
 * Four projects: `unit` (node: unit, property and type tests of core and webgl, demo values),
 * `playground` (node: the playground's pure parts: transpile/evaluate, plots, gallery metadata)
 * and `e2e` (node-side puppeteer against the built playground in Debian Chromium).
 */
export default defineConfig({
  resolve: { conditions: ['kinema-source'] },
  ssr: { resolve: { conditions: ['kinema-source'] } },
  test: {
    projects: [
      {
        extends: true,
        test: {
          name: 'unit',
          environment: 'node',
          include: ['tests/unit/**/*.test.ts'],
          typecheck: { enabled: true, include: ['tests/unit/**/*.test-d.ts'], tsconfig: 'tests/tsconfig.json' },
          // Property tests are CPU-bound: on a saturated machine they are slow, not wrong. The
          // limit only catches a test that never ends.
          testTimeout: 120_000,
        },
      },
      {
        extends: true,
        test: {
          name: 'playground',
          environment: 'node',
          include: ['playground/src/**/*.test.ts'],
          testTimeout: 120_000,
        },
      },
      {
        extends: true,
        test: {
          name: 'packaging',
          environment: 'node',
          include: ['tests/packaging/**/*.test.ts'],
          testTimeout: 300_000,
          hookTimeout: 600_000,
        },
      },
      {
        extends: true,
        test: {
          name: 'e2e',
          environment: 'node',
          include: ['tests/e2e/**/*.test.ts'],
          globalSetup: ['tests/e2e/setup.ts'],
          // One browser per file; files run one at a time (2 cores, software WebGL).
          fileParallelism: false,
          testTimeout: 240_000,
          hookTimeout: 300_000,
        },
      },
    ],
  },
});
