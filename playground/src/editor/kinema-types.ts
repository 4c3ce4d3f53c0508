/**
 * The sources of `@kinema/core` and `@kinema/webgl` with their package.json files, keyed by
 * their virtual path under `/node_modules/@kinema/…`. The package.json `exports` resolve to
 * `src/index.ts` under the `kinema-source` condition, so the editor sees the real types and TSDoc.
 * @module
 */
const sources = import.meta.glob<string>('../../../packages/*/src/**/*.ts', { query: '?raw', import: 'default', eager: true });
const manifests = import.meta.glob<string>('../../../packages/*/package.json', { query: '?raw', import: 'default', eager: true });

/** Virtual path → file text. */
export const kinemaTypes: ReadonlyMap<string, string> = new Map(
  Object.entries({ ...sources, ...manifests }).map(([path, text]) => [path.replace(/^(\.\.\/)+packages\//, '/node_modules/@kinema/'), text]),
);
