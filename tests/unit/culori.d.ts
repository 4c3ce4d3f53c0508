/**
 * The parts of culori 4.0.2 (a devDependency without bundled types) that the unit tests use as a
 * second colour oracle.
 */
declare module 'culori' {
  export interface CuloriColor {
    readonly mode: string;
    readonly alpha?: number;
    readonly [channel: string]: number | string | undefined;
  }
  export interface Rgb extends CuloriColor {
    readonly mode: 'rgb';
    readonly r: number;
    readonly g: number;
    readonly b: number;
  }
  export interface Oklab extends CuloriColor {
    readonly mode: 'oklab';
    readonly l: number;
    readonly a: number;
    readonly b: number;
  }
  export interface Oklch extends CuloriColor {
    readonly mode: 'oklch';
    readonly l: number;
    readonly c: number;
    readonly h?: number;
  }
  export type HueFixup = (hues: (number | undefined)[]) => (number | undefined)[];
  export interface InterpolateOverrides {
    readonly h?: { readonly fixup?: HueFixup };
  }
  export function interpolate(colors: readonly CuloriColor[], mode?: string, overrides?: InterpolateOverrides): (t: number) => CuloriColor;
  export function interpolateWithPremultipliedAlpha(colors: readonly CuloriColor[], mode?: string, overrides?: InterpolateOverrides): (t: number) => CuloriColor;
  export function rgb(color: CuloriColor): Rgb;
  export function oklab(color: CuloriColor): Oklab;
  export function oklch(color: CuloriColor): Oklch;
  export const fixupHueShorter: HueFixup;
  export const fixupHueLonger: HueFixup;
  export const fixupHueIncreasing: HueFixup;
  export const fixupHueDecreasing: HueFixup;
}
