/** Small numeric assertions shared by the demo tests. */
import { expect } from 'vitest';

/** `actual` is within `rel * max(1, |expected|)` of `expected`, component by component. */
export function expectClose(actual: readonly number[] | number, expected: readonly number[] | number, rel = 1e-9): void {
  const a = typeof actual === 'number' ? [actual] : actual;
  const e = typeof expected === 'number' ? [expected] : expected;
  expect(a.length).toBe(e.length);
  for (let i = 0; i < e.length; i++) {
    const tol = rel * Math.max(1, Math.abs(e[i] as number));
    if (!(Math.abs((a[i] as number) - (e[i] as number)) <= tol)) {
      throw new Error(`component ${i}: expected ${String(e[i])} ± ${tol}, got ${String(a[i])} (actual ${JSON.stringify(a)})`);
    }
  }
}
