// Globals the runner gives every program (besides its imports).

/**
 * Registers a value plot: the playground samples `stream` on `base` (default: the base of the
 * program's latest `run`) and draws one line per numeric component, with the playhead.
 * The same as `stage.plot(name, stream, base)`.
 * @example
 * plot('angle', rotation);
 */
declare function plot<A>(name: string, stream: import('@kinema/core').Stream<A>, base?: import('@kinema/core').Base): void;
