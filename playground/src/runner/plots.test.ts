import { describe, expect, it } from 'vitest';
import { baseWith, constant, linear, map, numberInterp, vec3Interp } from '@kinema/core';
import { INFINITE_FRAMES, MAX_SAMPLES, samplePlot } from './plots.js';

describe('samplePlot', () => {
  it('samples a number stream into one series on the base', () => {
    const p = samplePlot('x', linear(numberInterp, 0, 10), baseWith(10), true);
    expect(p.length).toBe(11);
    expect(p.index).toEqual([0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10]);
    expect(p.series).toEqual([{ label: 'value', values: [0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10] }]);
    expect(p.note).toBeNull();
  });

  it('splits vectors into one series per component', () => {
    const p = samplePlot('v', linear(vec3Interp, [0, 0, 0], [2, 4, 6]), baseWith(2), false);
    expect(p.series.map((s) => s.label)).toEqual(['[0]', '[1]', '[2]']);
    expect(p.series[2]?.values).toEqual([0, 3, 6]);
  });

  it('reads x/y/z fields of objects', () => {
    const p = samplePlot('o', map(linear(numberInterp, 0, 1), (t) => ({ x: t, y: 2 * t })), baseWith(1), true);
    expect(p.series).toEqual([
      { label: 'x', values: [0, 1] },
      { label: 'y', values: [0, 2] },
    ]);
  });

  it('down-samples long streams to MAX_SAMPLES frames, first and last included', () => {
    const p = samplePlot('long', linear(numberInterp, 0, 1), baseWith(9999), true);
    expect(p.length).toBe(10000);
    expect(p.index.length).toBe(MAX_SAMPLES);
    expect(p.index[0]).toBe(0);
    expect(p.index[MAX_SAMPLES - 1]).toBe(9999);
  });

  it('shows the first frames of an infinite stream, with a note', () => {
    const p = samplePlot('c', constant(3), baseWith(4), true);
    expect(p.length).toBe(INFINITE_FRAMES);
    expect(p.series[0]?.values.every((v) => v === 3)).toBe(true);
    expect(p.note).toContain('infinite');
  });

  it('skips non-numeric values with a note', () => {
    const p = samplePlot('s', map(linear(numberInterp, 0, 1), (t) => `t=${t}`), baseWith(2), true);
    expect(p.series).toEqual([]);
    expect(p.note).toBe('not plotted: values are string');
  });
});
