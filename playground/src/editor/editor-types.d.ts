/** The TypeScript worker's virtual files (`playground/editor-types.ts`): virtual path → text. */
declare module 'virtual:kinema-editor-types' {
  const files: Readonly<Record<string, string>>;
  export default files;
}
