/** The TypeScript worker's virtual files (`playground/editor-types.ts`): virtual path → text. */
declare module 'virtual:kinema-editor-types' {
  const files: Readonly<Record<string, string>>;
  export default files;
}

/** Kinema's exports with their declarations and TSDoc (`playground/api-summary.ts`). */
declare module 'virtual:kinema-api-summary' {
  const entries: readonly import('../../api-summary.ts').ApiEntry[];
  export default entries;
}
