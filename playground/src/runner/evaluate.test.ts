import { afterEach, describe, expect, it, vi } from 'vitest';
import { EndlessLoopError, LOOP_LIMIT_MS, ProgramFailure, evaluate, instrumentLoops, loopGuard, programPosition, transpile } from './evaluate.js';

const lines = (s: string): number => s.split('\n').length;

describe('instrumentLoops', () => {
  it('guards while, do-while and for conditions with their line, keeping every line', () => {
    const js = 'let x = 0;\nwhile (x < 3) x++;\ndo { x-- } while (x > 0)\nfor (;;) { break; }\nfor (let i = 0; i < 2; i++) {}\n';
    const out = instrumentLoops(js);
    expect(out).toContain('while (__kinemaLoop(2) && (x < 3)) x++;');
    expect(out).toContain('while (__kinemaLoop(3) && (x > 0))');
    expect(out).toContain('for (; __kinemaLoop(4);)');
    expect(out).toContain('for (let i = 0; __kinemaLoop(5) && ( i < 2); i++)');
    expect(lines(out)).toBe(lines(js));
  });

  it('leaves for-of, for-in and loop-like text in strings alone', () => {
    const js = "for (const a of [1]) {}\nfor (const k in {}) {}\nconst s = 'while (true) {}';\n";
    expect(instrumentLoops(js)).toBe(js);
  });

  it('finds the condition of a for loop whose initialiser holds braces and semicolons', () => {
    const js = 'for (let f = () => { let a = 1; return a; }; f() < 0; ) {}';
    expect(instrumentLoops(js)).toContain('; __kinemaLoop(1) && ( f() < 0);');
  });
});

describe('loopGuard', () => {
  afterEach(() => vi.restoreAllMocks());

  it('throws EndlessLoopError naming the line once a task has spent the limit in loops', () => {
    let now = 1000;
    vi.spyOn(performance, 'now').mockImplementation(() => now);
    expect(loopGuard(7)).toBe(true);
    now += LOOP_LIMIT_MS;
    expect(loopGuard(7)).toBe(true);
    now += 1;
    expect(() => loopGuard(7)).toThrow(EndlessLoopError);
    expect(() => loopGuard(7)).toThrow(/line 7/);
  });
});

describe('transpile and evaluate', () => {
  const modules = new Map<string, unknown>([['@kinema/core', { double: (x: number) => 2 * x }]]);

  it('runs a TypeScript module against the allowed modules', () => {
    const mod = evaluate(transpile("import { double } from '@kinema/core';\nexport const n: number = double(21);\nexport default () => 1;\n"), modules, () => {});
    expect(mod['n']).toBe(42);
    expect(typeof mod['default']).toBe('function');
  });

  it('reports a syntax error at its line', () => {
    try {
      transpile('const a = 1;\nconst = ;\n');
      expect.unreachable();
    } catch (err) {
      expect(err).toBeInstanceOf(ProgramFailure);
      expect((err as ProgramFailure).info).toMatchObject({ phase: 'syntax', line: 2 });
    }
  });

  it('names a specifier that is not allowed', () => {
    try {
      evaluate(transpile("import { x } from 'lodash';\nx();\n"), modules, () => {});
      expect.unreachable();
    } catch (err) {
      expect((err as ProgramFailure).info.message).toContain("Cannot import 'lodash'");
      expect((err as ProgramFailure).info.line).toBe(1);
    }
  });

  it('maps a module-level exception to its source line', () => {
    try {
      evaluate(transpile('const a: number = 1;\n\nthrow new RangeError("bad " + a);\n'), modules, () => {});
      expect.unreachable();
    } catch (err) {
      expect((err as ProgramFailure).info).toMatchObject({ phase: 'module', line: 3, message: 'RangeError: bad 1' });
    }
  });

  it('gives the plot global to the program', () => {
    const calls: unknown[] = [];
    evaluate(transpile("plot('p', 1 as never);\n"), modules, (...args: unknown[]) => calls.push(args));
    expect(calls).toEqual([['p', 1]]);
  });

  it('finds no position in an error thrown outside the program', () => {
    expect(programPosition(new Error('elsewhere'))).toEqual({ line: null, column: null });
  });
});
