// Minimal typings for the peers that ship none (only what the bench calls).
declare module 'd3-interpolate' {
  export function interpolateNumber(a: number, b: number): (t: number) => number;
  export function interpolateRgb(a: string, b: string): (t: number) => string;
  export function interpolateBasis(values: readonly number[]): (t: number) => number;
}
declare module 'd3-color' {
  export function rgb(specifier: string): { r: number; g: number; b: number; opacity: number };
}
declare module 'culori' {
  export interface Rgb {
    mode: 'rgb';
    r: number;
    g: number;
    b: number;
    alpha?: number;
  }
  export function interpolate(colors: readonly Rgb[], mode?: string): (t: number) => Rgb;
}
