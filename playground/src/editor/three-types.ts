/**
 * The `@types/three` declarations a program can reach (`three`, its `src/**`, and the TeapotGeometry
 * add-on), as strings keyed by their virtual path. Loaded by the TypeScript worker on demand (about
 * 1.5 MB), so the editor's first paint does not wait for it.
 * @module
 */
const files = {
  ...import.meta.glob<string>(
    [
      '../../../node_modules/@types/three/index.d.ts',
      '../../../node_modules/@types/three/build/three.module.d.ts',
      '../../../node_modules/@types/three/build/three.core.d.ts',
      '../../../node_modules/@types/three/src/**/*.d.ts',
      '../../../node_modules/@types/three/examples/jsm/geometries/TeapotGeometry.d.ts',
      '../../../node_modules/@types/webxr/index.d.ts',
    ],
    { query: '?raw', import: 'default', eager: true },
  ),
  ...import.meta.glob<string>(['../../../node_modules/@types/three/package.json', '../../../node_modules/@types/webxr/package.json'], {
    query: '?raw',
    import: 'default',
    eager: true,
  }),
};

/** Virtual path (`/node_modules/@types/three/…`) → file text. */
export const threeTypes: ReadonlyMap<string, string> = new Map(
  Object.entries(files).map(([path, text]) => [path.replace(/^(\.\.\/)+/, '/'), text]),
);
