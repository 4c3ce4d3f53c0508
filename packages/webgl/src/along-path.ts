/**
 * `bindAlongPath(path, object, options)`: moves an object along a path and turns it to face the
 * path's tangent, with core's rotation-minimising `pathRotation` (no flip where the tangent is
 * vertical; periodic on closed paths). Each frame sets `object.position` and `object.quaternion`
 * for that frame only, so seeking renders any frame exactly.
 *
 * Laws (tested in `tests/unit/webgl/along-path.test.ts`): the object's position is the path's
 * value; its `+Z` (or `−Z` with `forward: '-z'`) axis is the unit tangent.
 * @module
 */
import { constantSpeed, map, pathRotation, vec3Interp, zip, type ActionStream, type PathRotationOptions, type Stream, type Vec3 } from '@kinema/core';
import type { Object3D } from 'three';
import { checkStream, show } from './errors.js';

/** Options of {@link bindAlongPath}: those of core's `pathRotation`, and constant speed. */
export interface AlongPathOptions extends PathRotationOptions {
  /**
   * Reparameterise the path by arc length first (core's `constantSpeed`), so equal frames cover
   * equal distances; a number is the tolerance. Default `false`.
   */
  readonly constantSpeed?: boolean | number;
}

/**
 * An action stream that puts `object` on `path` and turns it along the tangent (see the module
 * notes). Returns the stream; run it with a time, as any binding.
 * @example
 * const mesh = new Object3D();
 * const path = linear(vec3Interp, [0, 0, 0], [2, 0, 0]);
 * frames(bindAlongPath(path, mesh), [0.5]).at(0)();
 * mesh.position.x; // 1
 */
export function bindAlongPath(path: Stream<Vec3>, object: Object3D, options: AlongPathOptions = {}): ActionStream {
  checkStream('bindAlongPath', 'path', path);
  if (typeof object !== 'object' || object === null || !(object as { isObject3D?: unknown }).isObject3D) {
    throw new TypeError(`bindAlongPath: object must be a THREE.Object3D, got ${show(object)}`);
  }
  const cs = options.constantSpeed ?? false;
  if (typeof cs !== 'boolean' && !(typeof cs === 'number' && cs > 0)) {
    throw new RangeError(`bindAlongPath: constantSpeed must be a boolean or a positive tolerance, got ${show(cs)}`);
  }
  const p = cs === false ? path : constantSpeed(path, vec3Interp, typeof cs === 'number' ? { tolerance: cs } : {});
  const { constantSpeed: _cs, ...rotationOptions } = options;
  const rot = pathRotation(p, rotationOptions);
  const { position, quaternion } = object;
  return map(zip(p, rot), ([v, q]) => () => {
    position.set(v[0], v[1], v[2]);
    quaternion.set(q[1], q[2], q[3], q[0]);
  });
}
