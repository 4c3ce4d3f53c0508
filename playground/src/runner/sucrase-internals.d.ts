// Sucrase ships no declarations at its ESM deep paths; these are the two internals the loop guard uses.
declare module 'sucrase/dist/esm/parser/index.js' {
  export function parse(
    input: string,
    isJSXEnabled: boolean,
    isTypeScriptEnabled: boolean,
    isFlowEnabled: boolean,
  ): { tokens: readonly { type: number; start: number; end: number }[] };
}
declare module 'sucrase/dist/esm/parser/tokenizer/types.js' {
  export const TokenType: {
    readonly parenL: number;
    readonly parenR: number;
    readonly bracketL: number;
    readonly bracketR: number;
    readonly braceL: number;
    readonly braceR: number;
    readonly dollarBraceL: number;
    readonly semi: number;
    readonly _while: number;
    readonly _for: number;
  };
}
