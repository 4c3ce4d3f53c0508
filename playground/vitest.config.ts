import { defineConfig } from 'vitest/config';

/** Unit tests of the playground's pure parts (node): `npx vitest run --config playground/vitest.config.ts`. */
export default defineConfig({
  root: import.meta.dirname,
  resolve: { conditions: ['kinema-source'] },
  ssr: { resolve: { conditions: ['kinema-source'] } },
  test: { environment: 'node', include: ['src/**/*.test.ts'] },
});
