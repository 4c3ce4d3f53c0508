/**
 * Value plots: a registered stream sampled on a base (random access, so at most
 * {@link MAX_SAMPLES} frames are computed however long the stream is), split into one series per
 * numeric component.
 * @module
 */
import { frames, type Base, type Stream } from '@kinema/core';
import type { PlotData } from '../shared/protocol.js';

/** Most samples sent per plot. */
export const MAX_SAMPLES = 2000;
/** Frames shown of a stream that is infinite on its base. */
export const INFINITE_FRAMES = 600;

type Components = { labels: string[]; values: number[] } | { reason: string };

const AXES = ['x', 'y', 'z', 'w'] as const;
const RGB = ['r', 'g', 'b', 'a'] as const;

/** The numeric components of one value, or why it has none. */
function components(v: unknown): Components {
  if (typeof v === 'number') return { labels: ['value'], values: [v] };
  if (typeof v === 'boolean') return { labels: ['value'], values: [v ? 1 : 0] };
  if (Array.isArray(v) || ArrayBuffer.isView(v)) {
    const arr = v as ArrayLike<unknown>;
    const labels: string[] = [];
    const values: number[] = [];
    for (let i = 0; i < arr.length && i < 16; i++) {
      const c = arr[i];
      if (typeof c !== 'number') return { reason: `component ${i} is ${typeof c}` };
      labels.push(`[${i}]`);
      values.push(c);
    }
    return { labels, values };
  }
  if (typeof v === 'object' && v !== null) {
    const o = v as Record<string, unknown>;
    for (const keys of [AXES, RGB]) {
      const present = keys.filter((k) => typeof o[k] === 'number');
      if (present.length >= 2 || (present.length === 1 && keys === AXES && present[0] === 'x')) {
        return { labels: [...present], values: present.map((k) => o[k] as number) };
      }
    }
    return { reason: `values are objects without numeric x/y/z/w or r/g/b fields` };
  }
  return { reason: `values are ${v === null ? 'null' : typeof v}` };
}

/** Samples `stream` on `base` into a {@link PlotData}. */
export function samplePlot(name: string, stream: Stream<unknown>, base: Base, sameBase: boolean): PlotData {
  const f = frames(stream, base);
  const length = f.length === Infinity ? INFINITE_FRAMES : f.length;
  const count = Math.min(length, MAX_SAMPLES);
  const index: number[] = [];
  for (let i = 0; i < count; i++) index.push(count === 1 ? 0 : Math.round((i * (length - 1)) / (count - 1)));
  let labels: string[] | null = null;
  let series: number[][] = [];
  let note: string | null = f.length === Infinity ? `infinite on this base: the first ${INFINITE_FRAMES} frames` : null;
  for (let s = 0; s < index.length; s++) {
    const c = components(f.at(index[s] as number));
    if ('reason' in c) {
      note = `not plotted: ${c.reason}`;
      labels = null;
      series = [];
      break;
    }
    if (labels === null) {
      labels = c.labels;
      series = labels.map(() => []);
    } else if (c.labels.length !== labels.length) {
      note = `not plotted: frame ${index[s]} has ${c.labels.length} components, frame 0 has ${labels.length}`;
      labels = null;
      series = [];
      break;
    }
    for (let k = 0; k < series.length; k++) (series[k] as number[]).push(c.values[k] as number);
  }
  return {
    name,
    length,
    index: labels ? index : [],
    series: labels ? labels.map((label, k) => ({ label, values: series[k] as number[] })) : [],
    sameBase,
    note,
  };
}
