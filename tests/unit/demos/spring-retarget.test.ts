import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import springRetarget, {
  cycleEvents,
  cycleFrames,
  cycleMotion,
  fps,
  halfHeight,
  home,
  period,
  planePoint,
  scripted,
  script,
  timeline,
  trailLength,
} from '../../../playground/examples/spring-retarget.ts';
import { fakeStage, type FakeStage } from './fake-stage.ts';
import { expectClose } from './helpers.ts';

/** A pointerdown at canvas pixel (x, y). */
function press(stage: FakeStage, x: number, y: number): void {
  const e = new Event('pointerdown');
  Object.defineProperty(e, 'clientX', { value: x });
  Object.defineProperty(e, 'clientY', { value: y });
  Object.defineProperty(e, 'pointerId', { value: 1 });
  stage.fakeCanvas.dispatchEvent(e);
}

const norm = (v: readonly number[]) => Math.hypot(...v);

describe('Spring retarget', () => {
  it('the script lands home, at rest, within one period, so cycles repeat exactly', () => {
    expect(scripted.duration).toBeLessThanOrEqual(period);
    expect(scripted.target).toBe(home);
    expect(scripted.starts).toEqual(script.map((e) => e.at));
    expect(scripted.valueAt(period)).toEqual(home);
    const tl = timeline();
    expect(cycleFrames).toBe(180);
    for (const k of [0, 7, 25, 50, 99, 140]) expect(tl.valueAt(k + 3 * cycleFrames)).toEqual(tl.valueAt(k));
    for (const k of [0, 7, 25, 50, 99, 140]) expectClose(tl.valueAt(k), scripted.valueAt(k / fps), 1e-12);
  });

  it('every scripted retarget interrupts the ball mid-flight and keeps its velocity (C1)', () => {
    for (const e of script.slice(1, 4)) {
      const before = script.filter((s) => s.at < e.at);
      const old = cycleMotion(null, []).valueAt(e.at);
      // Mid-flight: moving, and not yet at the previous target.
      expect(norm(scripted.velocityAt(e.at))).toBeGreaterThan(0.1);
      expect(norm([old[0] - before.at(-1)!.target[0], old[1] - before.at(-1)!.target[1]])).toBeGreaterThan(0.01);
      const h = 1e-6;
      const vl = scripted.velocityAt(e.at - h), vr = scripted.velocityAt(e.at + h);
      expectClose(vr, vl, 1e-3);
    }
  });

  it('a click retargets at its frame: same past, same value and velocity there, then towards the click', () => {
    fc.assert(
      fc.property(
        fc.integer({ min: 0, max: 3 * cycleFrames }),
        fc.tuple(fc.double({ min: -4, max: 4, noNaN: true }), fc.double({ min: -3, max: 3, noNaN: true })),
        (frame, target) => {
          const a = timeline();
          const b = timeline([{ frame, target }]);
          for (const q of [0, 0.3, 0.77, 0.999]) expect(b.valueAt(q * frame)).toEqual(a.valueAt(q * frame));
          expect(b.valueAt(frame)).toEqual(a.valueAt(frame));
          expect(b.velocityAt(frame)).toEqual(a.velocityAt(frame));
          expect(b.targetAt(frame)).toEqual(target);
          // Continuous through the next cycle seam too (a late click carries over).
          const seam = (Math.floor(frame / cycleFrames) + 1) * cycleFrames;
          const h = 1e-6;
          expectClose(b.valueAt(seam - h), b.valueAt(seam), 1e-5);
          expectClose(b.velocityAt(seam - h), b.velocityAt(seam), 1e-3);
          // Two quiet cycles later the script is back, exactly.
          const later = seam + 2 * cycleFrames;
          for (const k of [0, 20, 60]) expect(b.valueAt(later + k)).toEqual(a.valueAt(k));
        },
      ),
      { numRuns: 60 },
    );
  });

  it('a click before the next scripted retarget pulls the ball towards it', () => {
    const frame = 9; // 0.3 s: heading for script[0] until 0.7 s
    const target = [-3, -2] as const;
    const a = timeline(), b = timeline([{ frame, target }]);
    const d = (tl: ReturnType<typeof timeline>, k: number) => norm([tl.valueAt(k)[0] - target[0], tl.valueAt(k)[1] - target[1]]);
    expect(d(b, 20)).toBeLessThan(d(a, 20) - 1);
  });

  it('a click takes over for the rest of its cycle; the next cycle starts from there with the script', () => {
    const target = [3, 2] as const;
    const b = timeline([{ frame: 30, target }]); // 1 s: the script would retarget at 1.4, 2.2, 3.2 s
    for (const k of [45, 70, 100, 179]) expect(b.targetAt(k)).toEqual(target);
    expectClose(b.valueAt(179), target, 1e-3);
    expect(b.targetAt(180)).toEqual(script[0]!.target);
    expect(norm(b.valueAt(180))).toBeGreaterThan(3); // not home: the next cycle starts at the click
    expect(cycleEvents([{ at: 1, target }]).map((e) => e.at)).toEqual([0, 0.7, 1]);
    expect(cycleEvents([{ at: 0, target }]).map((e) => e.target)).toEqual([target]);
  });

  it('canvas pixels map onto the visible plane', () => {
    expectClose(planePoint(0, 0, 640, 400), [-halfHeight * 1.6, halfHeight], 1e-12);
    expectClose(planePoint(640, 400, 640, 400), [halfHeight * 1.6, -halfHeight], 1e-12);
    expectClose(planePoint(320, 200, 640, 400), [0, 0], 1e-12);
  });

  it('the stage shows the timeline frame by frame; a click moves the target and keeps the frame', async () => {
    const stage = fakeStage(640, 400, fps);
    const player = springRetarget(stage);
    const scene = stage.shown!.scene;
    const ball = scene.getObjectByName('ball')!;
    const ring = scene.getObjectByName('target')!;
    const tl = timeline();
    for (const k of [0, 25, 50, 13, 181]) {
      player.seek(k);
      expect([ball.position.x, ball.position.y]).toEqual([...tl.valueAt(k)]);
      expect([ring.position.x, ring.position.y]).toEqual([...tl.targetAt(k)]);
    }
    expect(player.length).toBe(Infinity);
    const trail = scene.getObjectByName('trail')!.children;
    expect(trail.length).toBe(trailLength);
    player.seek(40);
    trail.forEach((d, j) => expect([d.position.x, d.position.y]).toEqual([...tl.valueAt(Math.max(0, 39 - j))]));

    player.seek(20);
    const before = [ball.position.x, ball.position.y];
    press(stage, 480, 100);
    const target = planePoint(480, 100, 640, 400);
    expectClose([ring.position.x, ring.position.y], target, 1e-6);
    expect([ball.position.x, ball.position.y]).toEqual(before);
    const clicked = timeline([{ frame: 20, target }]);
    player.seek(32);
    expect([ball.position.x, ball.position.y]).toEqual([...clicked.valueAt(32)]);
    expect([ball.position.x, ball.position.y]).not.toEqual([...tl.valueAt(32)]);
    // Seeking back before the click shows the old past.
    player.seek(10);
    expect([ball.position.x, ball.position.y]).toEqual([...tl.valueAt(10)]);
    // A second click after seeking back replaces the later one.
    press(stage, 100, 300);
    const second = planePoint(100, 300, 640, 400);
    player.seek(32);
    expect([ball.position.x, ball.position.y]).toEqual([...timeline([{ frame: 10, target: second }]).valueAt(32)]);

    player.dispose();
    await player.done;
    expect(stage.fakeCanvas.listeners).toBe(0);
  });
});
