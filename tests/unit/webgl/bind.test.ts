/**
 * Bindings write stream values into three.js objects in place (same object identity, right
 * values), take the flat-kernel path without evaluating the stream's points, and check arguments.
 */
import fc from 'fast-check';
import { describe, expect, test } from 'vitest';
import {
  baseWith,
  bezier,
  color4Interp,
  constant,
  frames,
  instantaneous,
  linear,
  loop,
  map,
  numberInterp,
  oklabInterp,
  pointwise,
  quatFromAxisAngle,
  quatSlerp,
  run,
  sample,
  vec3Interp,
  withTime,
  type ActionStream,
  type Base,
  type Fill,
  type Quat,
  type Rgba,
  type Stream,
  type Vec3,
} from '@kinema/core';
import { Color, Euler, Mesh, Object3D, Quaternion, SRGBColorSpace, Vector3 } from 'three';
import { bindColor, bindPosition, bindQuaternion, bindRotation, bindScale, bindUniform, colorInterp, colorOklabInterp, quaternionInterp, vector3Interp } from '@kinema/webgl';
import { unitQuat, vec3 } from '../arbitraries.js';

/** Runs frame `i` of an action stream on `base`. */
function runFrame(actions: ActionStream, base: Base, i: number): void {
  frames(actions, base).at(i)();
}

const base = baseWith(8);

describe('bindPosition / bindScale', () => {
  const curves: [string, Stream<Vec3 | Vector3>][] = [
    ['a flat Vec3 kernel (linear vec3Interp)', linear(vec3Interp, [0, 0, 0], [8, 4, 2])],
    ['a flat Vector3 kernel (bezier vector3Interp)', bezier(vector3Interp, new Vector3(-4, -4, 0), new Vector3(-2, 4, 0), new Vector3(2, -4, 0), new Vector3(4, 4, 0))],
    ['a mapped Vec3 stream (generic path)', map(linear(numberInterp, 0, 1), (t) => [t, t * t, -t] as const)],
    ['a mapped Vector3 stream (generic path)', map(linear(numberInterp, 0, 1), (t) => new Vector3(t, 2 * t, 3))],
  ];
  for (const [name, stream] of curves) {
    test(`writes frame i into object.position in place: ${name}`, () => {
      const mesh = new Mesh();
      const position = mesh.position;
      const actions = bindPosition(stream, mesh);
      const expected = sample(stream, base);
      for (const i of [0, 3, 7, 8, 1]) {
        runFrame(actions, base, i);
        expect(mesh.position).toBe(position);
        const e = expected[i]!;
        const want = e instanceof Vector3 ? e.toArray() : [...e];
        // Core's cubic kernels agree with sample() to ~1e-15 of the control points' size.
        mesh.position.toArray().forEach((v, k) => expect(Math.abs(v - want[k]!)).toBeLessThanOrEqual(1e-14));
      }
    });
  }
  test('bindScale writes object.scale in place', () => {
    const o = new Object3D();
    const scale = o.scale;
    run(withTime(bindScale(linear(vec3Interp, [1, 1, 1], [3, 5, 7]), o), instantaneous), baseWith(2));
    expect(o.scale).toBe(scale);
    expect(o.scale.toArray()).toEqual([3, 5, 7]);
  });
  test('a flat kernel is used without evaluating points, and each frame keeps one action', () => {
    // A pointwise stream whose point function must not be called: only its fill kernel.
    const fill: Fill = (b, out, offset, stride) => {
      for (let i = 0; i < b.length; i++) {
        const t = b[i]!;
        out[offset + i * stride] = 10 * t;
        out[offset + i * stride + 1] = 20 * t;
        out[offset + i * stride + 2] = 30 * t;
      }
    };
    const stream = pointwise<Vec3>(
      () => {
        throw new Error('point evaluated');
      },
      { fill, width: 3 },
    );
    const o = new Object3D();
    const f = bindPosition(stream, o).frames(base);
    f.at(4)();
    expect(o.position.toArray()).toEqual([5, 10, 15]);
    expect(f.at(4)).toBe(f.at(4));
  });
  test('infinite streams stay infinite and random-access', () => {
    const o = new Object3D();
    const f = frames(bindPosition(loop(linear(vec3Interp, [0, 0, 0], [4, 0, 0])), o), baseWith(4));
    expect(f.length).toBe(Infinity);
    f.at(13)();
    expect(o.position.x).toBe(3); // 13 mod 5 = 3
    expect(bindPosition(constant<Vec3>([1, 2, 3]), o).infinite).toBe(true);
  });
  test('bad arguments are TypeErrors naming the binding', () => {
    expect(() => bindPosition(linear(vec3Interp, [0, 0, 0], [1, 1, 1]), {} as Object3D)).toThrow(/bindPosition: object must be a THREE\.Object3D/);
    expect(() => bindPosition({} as Stream<Vec3>, new Object3D())).toThrow(/bindPosition: stream must be a stream/);
    expect(() => bindScale(linear(vec3Interp, [0, 0, 0], [1, 1, 1]), null as unknown as Object3D)).toThrow(/bindScale/);
  });
});

describe('bindQuaternion', () => {
  test('a core Quat [w, x, y, z] is written as quaternion.set(x, y, z, w), in place', () => {
    const o = new Object3D();
    const q = o.quaternion;
    const a = quatFromAxisAngle([0, 0, 1], 0);
    const b = quatFromAxisAngle([0, 0, 1], Math.PI / 2);
    const stream = linear(quatSlerp, a, b);
    const actions = bindQuaternion(stream, o);
    runFrame(actions, baseWith(2), 2);
    expect(o.quaternion).toBe(q);
    expect(o.quaternion.x).toBe(b[1]);
    expect(o.quaternion.y).toBe(b[2]);
    expect(o.quaternion.z).toBe(b[3]);
    expect(o.quaternion.w).toBe(b[0]);
    expect(o.rotation.z).toBeCloseTo(Math.PI / 2, 12); // three.js keeps rotation in sync
    runFrame(actions, baseWith(2), 1);
    const mid = sample(stream, baseWith(2))[1]!;
    expect(o.quaternion.toArray()).toEqual([mid[1], mid[2], mid[3], mid[0]]);
  });
  test('a THREE.Quaternion stream is copied', () => {
    const o = new Object3D();
    const q = o.quaternion;
    const stream = linear(quaternionInterp, new Quaternion(), new Quaternion(0, 1, 0, 0));
    runFrame(bindQuaternion(stream, o), base, 5);
    expect(o.quaternion).toBe(q);
    expect(o.quaternion.toArray()).toEqual(sample(stream, base)[5]!.toArray());
  });
  test('bulk kernels of both orders ([w, x, y, z] for Quat, [x, y, z, w] for Quaternion) agree with the generic path', () => {
    const qa = quatFromAxisAngle([1, 2, 0], 0.3);
    const qb = quatFromAxisAngle([0, 1, 1], 2.5);
    const core = linear(quatSlerp, qa, qb);
    const three = linear(quaternionInterp, new Quaternion(qa[1], qa[2], qa[3], qa[0]), new Quaternion(qb[1], qb[2], qb[3], qb[0]));
    expect(core.fill).toBeTypeOf('function');
    expect(three.fill).toBeTypeOf('function');
    for (const stream of [core, three] as Stream<Quat | Quaternion>[]) {
      const fast = new Object3D();
      const slow = new Object3D();
      const generic = map(stream, (v) => v); // same values, no kernel
      for (let i = 0; i <= 8; i++) {
        runFrame(bindQuaternion(stream, fast), base, i);
        runFrame(bindQuaternion(generic, slow), base, i);
        expect(fast.quaternion.toArray()).toEqual(slow.quaternion.toArray());
      }
    }
  });
  test('the kernel path leaves quaternion and rotation exactly as quaternion.set(x, y, z, w) does, change callback included', () => {
    fc.assert(
      fc.property(unitQuat, unitQuat, fc.boolean(), fc.constantFrom('XYZ', 'YXZ', 'ZXY', 'ZYX', 'YZX', 'XZY'), fc.integer({ min: 0, max: 8 }), (qa, qb, asThree, order, i) => {
        const stream: Stream<Quat | Quaternion> = asThree
          ? linear(quaternionInterp, new Quaternion(qa[1], qa[2], qa[3], qa[0]), new Quaternion(qb[1], qb[2], qb[3], qb[0]))
          : linear(quatSlerp, qa, qb);
        const bound = new Object3D();
        const byHand = new Object3D();
        bound.rotation.order = order;
        byHand.rotation.order = order;
        let changes = 0;
        bound.quaternion._onChange(() => {
          changes++;
          bound.rotation.setFromQuaternion(bound.quaternion, undefined, false);
        });
        runFrame(bindQuaternion(stream, bound), base, i);
        const v = sample(stream, base)[i]!;
        if (v instanceof Quaternion) byHand.quaternion.set(v.x, v.y, v.z, v.w);
        else byHand.quaternion.set(v[1], v[2], v[3], v[0]);
        return changes === 1 && bound.quaternion.toArray().every((x, k) => Object.is(x, byHand.quaternion.toArray()[k])) && bound.rotation.toArray().every((x, k) => Object.is(x, byHand.rotation.toArray()[k]));
      }),
    );
  });
  test('an object without a quaternion is refused', () => {
    expect(() => bindQuaternion(linear(quatSlerp, [1, 0, 0, 0], [0, 1, 0, 0]), {} as Object3D)).toThrow(/bindQuaternion: object must be a THREE\.Object3D/);
  });
});

describe('bindRotation', () => {
  test('Euler radians [x, y, z] keep the object order, in place', () => {
    const o = new Object3D();
    o.rotation.order = 'ZYX';
    const r = o.rotation;
    runFrame(bindRotation(linear(vec3Interp, [0, 0, 0], [1, 2, 3]), o), baseWith(4), 2);
    expect(o.rotation).toBe(r);
    expect(o.rotation.toArray()).toEqual([0.5, 1, 1.5, 'ZYX']);
    expect(new Quaternion().setFromEuler(o.rotation).toArray()).toEqual(o.quaternion.toArray());
  });
  test('the kernel path leaves rotation and quaternion exactly as rotation.set(x, y, z) does, in every order', () => {
    fc.assert(
      fc.property(vec3, vec3, fc.constantFrom('XYZ', 'YXZ', 'ZXY', 'ZYX', 'YZX', 'XZY'), fc.integer({ min: 0, max: 8 }), (a, b, order, i) => {
        const stream = linear(vec3Interp, a, b);
        const bound = new Object3D();
        const byHand = new Object3D();
        bound.rotation.order = order;
        byHand.rotation.order = order;
        runFrame(bindRotation(stream, bound), base, i);
        const v = sample(stream, base)[i]!;
        byHand.rotation.set(v[0], v[1], v[2]);
        return bound.rotation.toArray().every((x, k) => Object.is(x, byHand.rotation.toArray()[k])) && bound.quaternion.toArray().every((x, k) => Object.is(x, byHand.quaternion.toArray()[k]));
      }),
    );
  });
  test('a THREE.Euler stream is copied with its order', () => {
    const o = new Object3D();
    const stream = map(linear(numberInterp, 0, 1), (t) => new Euler(t, 0, 0, 'YXZ'));
    runFrame(bindRotation(stream, o), baseWith(4), 4);
    expect(o.rotation.toArray()).toEqual([1, 0, 0, 'YXZ']);
  });
});

describe('bindColor', () => {
  const srgb = (c: Color): number[] => {
    const t = { r: 0, g: 0, b: 0 };
    c.getRGB(t, SRGBColorSpace);
    return [t.r, t.g, t.b];
  };
  test('Rgba values are sRGB, written with setRGB(…, SRGBColorSpace), in place (generic and flat paths agree)', () => {
    const generic = new Color();
    const flat = new Color();
    const oklab = linear(oklabInterp, [1, 0, 0, 1], [0, 0, 1, 1]);
    const lin = linear(color4Interp(numberInterp), [1, 0.5, 0, 1], [0, 0.5, 1, 1]);
    expect(lin.fill).toBeTypeOf('function');
    for (let i = 0; i <= 8; i++) {
      runFrame(bindColor(oklab, generic), base, i);
      const e = sample(oklab, base)[i]!;
      srgb(generic).forEach((v, k) => expect(v).toBeCloseTo(e[k]!, 4));
      runFrame(bindColor(lin, flat), base, i);
      const expected = new Color().setRGB(...(sample(lin, base)[i]!.slice(0, 3) as [number, number, number]), SRGBColorSpace);
      expect([flat.r, flat.g, flat.b]).toEqual([expected.r, expected.g, expected.b]);
    }
  });
  test('the OKLab bulk kernel (working-space [r, g, b]) agrees with the generic path', () => {
    const stream = linear(colorOklabInterp, new Color(1, 0, 0), new Color(0, 0.5, 1));
    expect(stream.fill).toBeTypeOf('function');
    const fast = new Color();
    const slow = new Color();
    for (let i = 0; i <= 8; i++) {
      runFrame(bindColor(stream, fast), base, i);
      runFrame(bindColor(map(stream, (c) => c), slow), base, i);
      expect([fast.r, fast.g, fast.b]).toEqual([slow.r, slow.g, slow.b]);
    }
  });
  test('THREE.Color streams are copied (working-space components)', () => {
    const target = new Color();
    const stream = linear(colorInterp, new Color(1, 0, 0), new Color(0, 0, 1));
    const actions = bindColor(stream, target);
    runFrame(actions, base, 2);
    const e = sample(stream, base)[2]!;
    expect([target.r, target.g, target.b]).toEqual([e.r, e.g, e.b]);
    const mapped = map(linear(numberInterp, 0, 1), (t) => new Color(t, t, t));
    runFrame(bindColor(mapped, target), base, 4);
    expect([target.r, target.g, target.b]).toEqual([0.5, 0.5, 0.5]);
  });
  test('the target must be a THREE.Color', () => {
    expect(() => bindColor(constant<Rgba>([1, 1, 1, 1]), {} as Color)).toThrow(/bindColor: color must be a THREE\.Color/);
  });
});

describe('bindUniform', () => {
  test('numbers are assigned (flat and mapped streams)', () => {
    const u = { value: -1 };
    runFrame(bindUniform(linear(numberInterp, 0, 8), u), base, 3);
    expect(u.value).toBe(3);
    runFrame(bindUniform(map(linear(numberInterp, 0, 8), (v) => v * 2), u), base, 3);
    expect(u.value).toBe(6);
  });
  test('booleans are assigned', () => {
    const u = { value: false };
    runFrame(bindUniform(map(linear(numberInterp, 0, 1), (t) => t > 0.5), u), base, 8);
    expect(u.value).toBe(true);
  });
  test('objects are updated in place: copy for values, fromArray for tuples', () => {
    const v = new Vector3();
    const u = { value: v };
    runFrame(bindUniform(linear(vector3Interp, new Vector3(0, 0, 0), new Vector3(8, 8, 8)), u), base, 2);
    expect(u.value).toBe(v);
    expect(v.toArray()).toEqual([2, 2, 2]);
    runFrame(bindUniform(map(linear(numberInterp, 0, 1), (t) => new Vector3(t, 0, 1)), u), base, 4);
    expect(u.value).toBe(v);
    expect(v.toArray()).toEqual([0.5, 0, 1]);
    runFrame(bindUniform(linear(vec3Interp, [0, 0, 0], [1, 2, 3]), u), base, 8);
    expect(u.value).toBe(v);
    expect(v.toArray()).toEqual([1, 2, 3]);
    const c = new Color();
    const cu = { value: c };
    runFrame(bindUniform(linear(colorInterp, new Color(0, 0, 0), new Color(1, 1, 1)), cu), base, 4);
    expect(cu.value).toBe(c);
    expect([c.r, c.g, c.b]).toEqual([0.5, 0.5, 0.5]);
  });
  test('a uniform must have a value', () => {
    expect(() => bindUniform(linear(numberInterp, 0, 1), {} as { value: number })).toThrow(/bindUniform: uniform must be an object with a value/);
  });
});
