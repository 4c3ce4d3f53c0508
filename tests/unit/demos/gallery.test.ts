/**
 * The gallery contract (docs/architecture.md) for every example module: meta, a default
 * function, allowed imports only, a fixed look, and frames that are exact under seeking.
 */
import { readdirSync, readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import * as THREE from 'three';
import { describe, expect, it } from 'vitest';
import * as bezCurveTime from '../../../playground/examples/bez-curve-time.ts';
import * as bezCurve from '../../../playground/examples/bez-curve.ts';
import * as cameraFlight from '../../../playground/examples/camera-flight.ts';
import * as choreography from '../../../playground/examples/choreography.ts';
import * as constantSpeedFlight from '../../../playground/examples/constant-speed-flight.ts';
import * as easingsEx from '../../../playground/examples/easings.ts';
import * as oklabRamp from '../../../playground/examples/oklab-ramp.ts';
import * as oklchRamp from '../../../playground/examples/oklch-ramp.ts';
import * as pendulum from '../../../playground/examples/pendulum.ts';
import * as proceduralTexture from '../../../playground/examples/procedural-texture.ts';
import * as sceneInteraction from '../../../playground/examples/scene-interaction.ts';
import * as sceneQ from '../../../playground/examples/scene-q.ts';
import * as scene from '../../../playground/examples/scene.ts';
import * as simple from '../../../playground/examples/simple.ts';
import * as springRetarget from '../../../playground/examples/spring-retarget.ts';
import * as stagger from '../../../playground/examples/stagger.ts';
import * as texture from '../../../playground/examples/texture.ts';
import { fakeStage, type FakeStage } from './fake-stage.ts';

interface ExampleModule {
  readonly meta: { readonly title: string; readonly description: string; readonly paper?: string };
  readonly default: (stage: FakeStage) => unknown;
  readonly fps?: number;
}

const examples: Record<string, ExampleModule> = {
  simple,
  'bez-curve': bezCurve,
  'bez-curve-time': bezCurveTime,
  scene,
  'scene-q': sceneQ,
  'scene-interaction': sceneInteraction,
  texture,
  'camera-flight': cameraFlight,
  'constant-speed-flight': constantSpeedFlight,
  'oklab-ramp': oklabRamp,
  'oklch-ramp': oklchRamp,
  easings: easingsEx,
  stagger,
  pendulum,
  'procedural-texture': proceduralTexture,
  'spring-retarget': springRetarget,
  choreography,
};

const paperDemos: Record<string, string> = {
  simple: 'Simple.hs',
  'bez-curve': 'BezCurve.hs',
  'bez-curve-time': 'BezCurveTime.hs',
  scene: 'Scene.hs',
  'scene-q': 'SceneQ.hs',
  'scene-interaction': 'SceneInteraction.hs',
  texture: 'Texture.hs',
};

const dir = fileURLToPath(new URL('../../../playground/examples/', import.meta.url));
const allowedImports = new Set(['@kinema/core', '@kinema/webgl', 'three', 'three/addons/geometries/TeapotGeometry.js']);

/** What a frame looks like: transforms, colours, draw ranges, camera and texture contents. */
function snapshot(stage: FakeStage): unknown[] {
  const out: unknown[] = [];
  const { scene: s, camera } = stage.shown!;
  s.updateMatrixWorld(true);
  out.push((s.background as THREE.Color).getHex(), camera.matrixWorld.toArray());
  if (camera instanceof THREE.PerspectiveCamera) out.push(camera.fov);
  s.traverse((o) => {
    out.push(o.matrixWorld.toArray(), o.visible);
    if (o instanceof THREE.Mesh || o instanceof THREE.Points) {
      out.push({ ...o.geometry.drawRange });
      const m = o.material as THREE.MeshBasicMaterial;
      if (m.color) out.push(m.color.getHex());
      if (m.map && m.map instanceof THREE.DataTexture) out.push(Array.from(m.map.image.data as Uint8Array).join(','));
    }
  });
  return out;
}

describe('gallery', () => {
  it('lists every example file of playground/examples', () => {
    const files = readdirSync(dir).filter((f) => f.endsWith('.ts')).map((f) => f.slice(0, -3));
    expect(files.sort()).toEqual(Object.keys(examples).sort());
    expect(Object.keys(examples).length - Object.keys(paperDemos).length).toBeGreaterThanOrEqual(5);
  });

  for (const [slug, mod] of Object.entries(examples)) {
    describe(slug, () => {
      it('exports meta with a title and a description, and a default function', () => {
        expect(typeof mod.meta.title).toBe('string');
        expect(mod.meta.title.length).toBeGreaterThan(0);
        expect(mod.meta.description.length).toBeGreaterThan(20);
        expect(typeof mod.default).toBe('function');
        expect(mod.meta.paper).toBe(paperDemos[slug]);
        if (mod.fps !== undefined) expect(mod.fps).toBeGreaterThan(0);
      });

      it('imports only what the playground provides, and uses no clock or randomness', () => {
        const src = readFileSync(`${dir}${slug}.ts`, 'utf8');
        const imports = [...src.matchAll(/^import[^;]*?from\s+'([^']+)'/gms)].map((m) => m[1]);
        expect(imports.length).toBeGreaterThan(0);
        for (const i of imports) expect(allowedImports.has(i as string), `${slug} imports ${String(i)}`).toBe(true);
        expect(src).not.toMatch(/Math\.random|Date\.now|performance\.now|new Date\(/);
      });

      it('shows a scene with an explicit background and a camera fitted to the stage', () => {
        const stage = fakeStage(800, 450);
        mod.default(stage);
        expect(stage.shown).not.toBeNull();
        expect(stage.shown!.scene.background).toBeInstanceOf(THREE.Color);
        const camera = stage.shown!.camera;
        if (camera instanceof THREE.PerspectiveCamera) expect(camera.aspect).toBeCloseTo(800 / 450, 12);
        if (camera instanceof THREE.OrthographicCamera) expect((camera.right - camera.left) / (camera.top - camera.bottom)).toBeCloseTo(800 / 450, 12);
      });

      it('frames are exact under seeking and deterministic', () => {
        const a = fakeStage();
        const b = fakeStage();
        const ra = mod.default(a);
        mod.default(b);
        const player = a.player;
        if (!player) {
          // A static example: it ran at once and returned a settled handle.
          expect((ra as { running: boolean }).running).toBe(false);
          expect(snapshot(a)).toEqual(snapshot(b));
          return;
        }
        expect(ra).toBe(player);
        const last = Number.isFinite(player.length) ? player.length - 1 : 150;
        const k = Math.min(17, last);
        b.player!.seek(k);
        const direct = snapshot(b);
        for (const j of [last, 0, Math.floor(last / 2)]) player.seek(j);
        player.seek(k);
        expect(snapshot(a)).toEqual(direct);
      });
    });
  }
});
