/**
 * `@kinema/webgl/element`: importing this module defines `<kinema-player>` (when there is a
 * `customElements` registry: in Node it defines nothing and only re-exports). It also exports
 * {@link defineKinemaPlayer}, {@link mountPlayer} and their types. A separate entry point of the
 * package (its `exports` map's `./element`), so the main entry `@kinema/webgl` stays as small as
 * it was for apps that do not use the element.
 * @example
 * import '@kinema/webgl/element'; // <kinema-player src="./spin.js" autoplay loop controls></kinema-player>
 * @module
 */
import { defineKinemaPlayer } from './player-element.js';

export {
  defineKinemaPlayer,
  mountPlayer,
  type KinemaProgram,
  type KinemaProgramModule,
  type MountPlayerOptions,
  type KinemaPlayerElement,
  type KinemaPlayerConstructor,
} from './player-element.js';

if (typeof customElements !== 'undefined' && typeof HTMLElement !== 'undefined') defineKinemaPlayer();
