// Import probe for tests/unit/webgl/import.test.ts, run in a worker_threads Worker or as a plain
// Node process (node --conditions=kinema-source tests/unit/webgl/import-probe.mjs).
//
// It traps globalThis before anything is imported: names absent from it (window, document,
// requestAnimationFrame, matchMedia, …) through a Proxy put on its prototype chain, so that a
// lookup of any such name (`window`, `typeof document`, `'matchMedia' in globalThis`) reaches a
// trap; present ones (setTimeout, setInterval, …) through accessors whose functions count calls.
// Every touch is recorded with the stack frame that made it. Then it imports @kinema/core and
// @kinema/webgl from source (through tsx), runs core's pure paths as server-side rendering would,
// and reports the touches that came from packages/*/src, and the resources (timers, handles)
// started meanwhile.
import { isMainThread, parentPort } from 'node:worker_threads';

const watched = new Set([
  'window',
  'self',
  'document',
  'navigator',
  'location',
  'requestAnimationFrame',
  'cancelAnimationFrame',
  'matchMedia',
  'setTimeout',
  'setInterval',
  'setImmediate',
  'queueMicrotask',
  'addEventListener',
  'MessageChannel',
]);
const touches = [];
let phase = 'setup';
const ours = /packages[\\/](core|webgl)[\\/]src[\\/]/;

function record(name, how) {
  if (phase === 'setup') return;
  // The stack below this probe's own frames (the trap or the wrapper).
  const frames = (new Error().stack ?? '').split('\n').slice(1).filter((f) => !f.includes('import-probe.mjs'));
  const from = frames.find((f) => ours.test(f));
  touches.push({ name, how, phase, ours: from !== undefined, at: from ?? frames[0] ?? '' });
}

// Absent names: a Proxy at the end of globalThis's prototype chain.
let last = globalThis;
while (Object.getPrototypeOf(last) !== null && Object.getPrototypeOf(last) !== Object.prototype) last = Object.getPrototypeOf(last);
const tail = Object.getPrototypeOf(last);
Object.setPrototypeOf(
  last,
  new Proxy(tail ?? Object.create(null), {
    has(target, key) {
      if (typeof key === 'string' && watched.has(key)) record(key, 'has');
      return Reflect.has(target, key);
    },
    get(target, key, receiver) {
      if (typeof key === 'string' && watched.has(key)) record(key, 'get');
      return Reflect.get(target, key, receiver);
    },
  }),
);
// Present names: accessors handing out counting wrappers.
for (const name of watched) {
  const d = Object.getOwnPropertyDescriptor(globalThis, name);
  if (!d || typeof d.value !== 'function') continue;
  const original = d.value;
  const counted = function (...args) {
    record(name, 'call');
    return original.apply(this, args);
  };
  Object.defineProperty(globalThis, name, {
    configurable: true,
    get() {
      record(name, 'get');
      return counted;
    },
  });
}

const { register } = await import('tsx/esm/api');
register();
const resourcesBefore = process.getActiveResourcesInfo();

phase = 'import';
const core = await import('@kinema/core');
const webgl = await import('@kinema/webgl');
// Let anything an import scheduled surface.
await new Promise((r) => Promise.resolve().then(r));
const resourcesAfterImport = process.getActiveResourcesInfo();

// Server-side rendering: compute frames and fill buffers, as a page render would, no DOM.
phase = 'ssr';
const x = core.seq(core.linear(core.numberInterp, 0, 1), core.ease(core.linear(core.numberInterp, 1, 0), core.easings.quadInOut));
const values = core.sample(x, core.baseWith(8));
const out = new Float64Array(9);
core.sampleInto(core.linear(core.numberInterp, 0, 8), core.baseWith(8), out);
const timeline = core.createTimeline();
const target = { v: 0 };
timeline.add(core.linear(core.numberInterp, 0, 4), target, 'v', { duration: 2 });
timeline.seek(1);
const exported = { core: Object.keys(core).length, webgl: Object.keys(webgl).length, sampled: values.length, filled: out[8], sought: target.v };
phase = 'done';

const report = {
  thread: isMainThread ? 'main' : 'worker',
  touches,
  resourcesBefore,
  resourcesAfterImport,
  exported,
};
if (parentPort) parentPort.postMessage(report);
else process.stdout.write(`${JSON.stringify(report)}\n`);
