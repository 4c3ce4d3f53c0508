/**
 * Motion trail and onion skin for the objects a program moves.
 *
 * Objects are found by seeking: the run's actions are executed at frames spread over the cycle (the
 * whole run, or the window of an infinite one), and every `Object3D` of the shown scene whose world
 * position changes between those frames is a bound object. Executing an action sets its frame's
 * state (the program contract: actions are idempotent), so the current frame's action, executed
 * last, restores the scene exactly; nothing is rendered while sampling.
 *
 * - Trail: each bound object's world path over the sampled frames, drawn as a line in the scene.
 * - Onion skin: translucent ghosts of each bound mesh at the neighbouring frames (±1, ±2, ±3),
 *   refreshed on every frame the player shows.
 *
 * Overlays live in one group at the scene's root, marked so they are never taken for bound
 * objects, and are removed (geometries and materials disposed) when switched off or replaced.
 * @module
 */
import type { Action, Frames } from '@kinema/core';
import type { Player } from '@kinema/webgl';
import * as THREE from 'three';

/** Most frames sampled for the trail. */
export const TRAIL_SAMPLES = 240;
/** Most bound objects drawn. */
export const MAX_OBJECTS = 16;
/** Offsets of the onion-skin ghosts. */
export const ONION_OFFSETS: readonly number[] = [-3, -2, -1, 1, 2, 3];

const OVERLAY = 'kinema:overlay';
const COLORS = [0xff5252, 0x4fc3f7, 0xffd54f, 0x81c784, 0xba68c8, 0xffb74d];

/** What the overlays need of the live program. */
export interface OverlayTarget {
  readonly scene: THREE.Scene;
  readonly actions: Frames<Action>;
  readonly player: Player;
  /** Draws the shown scene now. */
  render(): void;
}

/** The frames sampled over `[0, n)`: all of them, or {@link TRAIL_SAMPLES} evenly spread. */
export function sampleFrames(n: number): number[] {
  if (n <= 0) return [];
  const m = Math.min(n, TRAIL_SAMPLES);
  const out: number[] = [];
  for (let i = 0; i < m; i++) out.push(m === 1 ? 0 : Math.round((i * (n - 1)) / (m - 1)));
  return out;
}

/** The trail and onion skin of one live program. */
export class Overlays {
  private readonly group = new THREE.Group();
  private trail = false;
  private onion = false;
  private bound: THREE.Object3D[] = [];
  private ghosts: { object: THREE.Mesh; ghost: THREE.Mesh; offset: number }[] = [];
  private busy = false;
  private readonly unsubscribe: () => void;

  constructor(
    private readonly t: OverlayTarget,
    private cycle: number,
  ) {
    this.group.name = OVERLAY;
    this.group.userData[OVERLAY] = true;
    this.unsubscribe = t.player.on('frame', (k) => this.onFrame(k));
  }

  /** The frames of the cycle (the run's length, or the window of an infinite run). */
  private frames(): number {
    const n = this.t.actions.length;
    return n === Infinity ? this.cycle : n;
  }

  /** Switches the overlays; `cycle` is the window of an infinite run. Renders the result. */
  set(trail: boolean, onion: boolean, cycle: number): void {
    this.cycle = cycle;
    this.trail = trail;
    this.onion = onion;
    this.clear();
    if (trail || onion) this.build();
    this.t.render();
  }

  /** Executes frame `k`'s action (its state, idempotently) and updates world matrices. */
  private at(k: number): void {
    this.t.actions.at(k)();
    this.t.scene.updateMatrixWorld(true);
  }

  private current(): number {
    const n = this.t.actions.length;
    const k = this.t.player.frame;
    return Math.max(0, n === Infinity ? k : Math.min(k, n - 1));
  }

  private build(): void {
    const { scene } = this.t;
    const frames = sampleFrames(this.frames());
    if (frames.length < 2) return;
    const candidates: THREE.Object3D[] = [];
    scene.traverse((o) => {
      if (o !== scene && !isOverlay(o)) candidates.push(o);
    });
    const paths = candidates.map(() => [] as THREE.Vector3[]);
    const now = this.current();
    this.busy = true;
    try {
      for (const k of frames) {
        this.at(k);
        candidates.forEach((o, i) => (paths[i] as THREE.Vector3[]).push(o.getWorldPosition(new THREE.Vector3())));
      }
    } finally {
      this.at(now); // the current frame, exactly
      this.busy = false;
    }
    this.bound = [];
    const moved: THREE.Vector3[][] = [];
    candidates.forEach((o, i) => {
      const p = paths[i] as THREE.Vector3[];
      if (this.bound.length < MAX_OBJECTS && p.some((v) => v.distanceToSquared(p[0] as THREE.Vector3) > 1e-12)) {
        this.bound.push(o);
        moved.push(p);
      }
    });
    scene.add(this.group);
    if (this.trail) {
      moved.forEach((p, i) => {
        const line = new THREE.Line(new THREE.BufferGeometry().setFromPoints(p), new THREE.LineBasicMaterial({ color: COLORS[i % COLORS.length] as number, depthTest: false }));
        line.renderOrder = 999;
        line.userData[OVERLAY] = true;
        this.group.add(line);
      });
    }
    if (this.onion) {
      for (const o of this.bound) {
        if (!(o instanceof THREE.Mesh)) continue;
        for (const offset of ONION_OFFSETS) {
          const material = new THREE.MeshBasicMaterial({ color: offset < 0 ? 0x4fc3f7 : 0xff8a65, transparent: true, opacity: 0.5 - 0.12 * Math.abs(offset), depthWrite: false });
          const ghost = new THREE.Mesh(o.geometry, material);
          ghost.matrixAutoUpdate = false;
          ghost.userData[OVERLAY] = true;
          this.group.add(ghost);
          this.ghosts.push({ object: o, ghost, offset });
        }
      }
      this.placeGhosts(now);
    }
    this.t.scene.updateMatrixWorld(true);
  }

  /** Moves the ghosts to the objects' places at the frames around `k`, then restores frame `k`. */
  private placeGhosts(k: number): void {
    if (this.ghosts.length === 0) return;
    const n = this.t.actions.length;
    this.busy = true;
    try {
      for (const offset of ONION_OFFSETS) {
        const f = k + offset;
        const inRange = f >= 0 && f < n;
        if (inRange) this.at(f);
        for (const g of this.ghosts) {
          if (g.offset !== offset) continue;
          g.ghost.visible = inRange;
          if (inRange) g.ghost.matrix.copy(g.object.matrixWorld);
        }
      }
    } finally {
      this.at(k);
      this.busy = false;
    }
  }

  private onFrame(k: number): void {
    if (this.busy || !this.onion || this.ghosts.length === 0) return;
    this.placeGhosts(k);
    this.t.render();
  }

  /** Removes every overlay. */
  private clear(): void {
    this.group.removeFromParent();
    for (const c of [...this.group.children]) {
      this.group.remove(c);
      if (c instanceof THREE.Line) {
        c.geometry.dispose();
        (c.material as THREE.Material).dispose();
      } else if (c instanceof THREE.Mesh) (c.material as THREE.Material).dispose();
    }
    this.ghosts = [];
    this.bound = [];
  }

  /** The bound objects found by the latest sampling (for tests). */
  get objects(): readonly THREE.Object3D[] {
    return this.bound;
  }

  /** Removes the overlays and stops listening. */
  dispose(): void {
    this.unsubscribe();
    this.clear();
  }
}

function isOverlay(o: THREE.Object3D): boolean {
  for (let p: THREE.Object3D | null = o; p; p = p.parent) if (p.userData[OVERLAY] === true) return true;
  return false;
}
