import { describe, expect, it } from 'vitest';
import { exampleBySlug, examples } from './examples.js';

describe('gallery', () => {
  it('lists the paper demos first, in the paper order', () => {
    const slugs = examples.map((e) => e.slug);
    expect(slugs.slice(0, 7)).toEqual(['simple', 'bez-curve', 'bez-curve-time', 'scene', 'scene-q', 'scene-interaction', 'texture']);
  });

  it('reads every title and description from the source', () => {
    for (const e of examples) {
      expect(e.title.length, e.slug).toBeGreaterThan(0);
      expect(e.description.length, e.slug).toBeGreaterThan(0);
      expect(e.source).toContain('export default');
    }
    expect(exampleBySlug('simple')?.title).toBe('Simple');
  });
});
