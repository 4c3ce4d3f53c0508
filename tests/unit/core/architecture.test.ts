/**
 * The import graph of `packages/core/src` has no cycle: the arrows point one way (a dictionary
 * imports its kernel, never the reverse; kernels share helpers through `stream/kernel.ts`, which
 * imports no dictionary). Every import counts, `import type` included: value imports fix the load
 * order, type imports the layering, and both must be acyclic.
 *
 * The imports are read with the TypeScript parser (static `import`/`export … from`, `import x =
 * require()`, dynamic `import()` and `import('…').T` types), relative specifiers resolved to files.
 */
import { readdirSync, readFileSync, existsSync } from 'node:fs';
import { dirname, join, relative, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';
import ts from 'typescript';
import fc from 'fast-check';
import { describe, expect, test } from 'vitest';

const root = resolve(dirname(fileURLToPath(import.meta.url)), '../../../packages/core/src');

interface Edge {
  readonly to: string;
  readonly typeOnly: boolean;
}

function sourceFiles(dir: string): string[] {
  return readdirSync(dir, { withFileTypes: true }).flatMap((e) => {
    const p = join(dir, e.name);
    return e.isDirectory() ? sourceFiles(p) : e.name.endsWith('.ts') ? [p] : [];
  });
}

/** The module specifiers a file imports, each with whether only types cross it. */
function importsOf(file: string): { spec: string; typeOnly: boolean }[] {
  const sf = ts.createSourceFile(file, readFileSync(file, 'utf8'), ts.ScriptTarget.ES2022, true);
  const out: { spec: string; typeOnly: boolean }[] = [];
  const visit = (node: ts.Node): void => {
    if (ts.isImportDeclaration(node) && ts.isStringLiteral(node.moduleSpecifier)) {
      const c = node.importClause;
      const named = c?.namedBindings && ts.isNamedImports(c.namedBindings) ? c.namedBindings.elements : undefined;
      const typeOnly = c !== undefined && (c.isTypeOnly || (!c.name && named !== undefined && named.length > 0 && named.every((e) => e.isTypeOnly)));
      out.push({ spec: node.moduleSpecifier.text, typeOnly });
    } else if (ts.isExportDeclaration(node) && node.moduleSpecifier && ts.isStringLiteral(node.moduleSpecifier)) {
      const named = node.exportClause && ts.isNamedExports(node.exportClause) ? node.exportClause.elements : undefined;
      const typeOnly = node.isTypeOnly || (named !== undefined && named.length > 0 && named.every((e) => e.isTypeOnly));
      out.push({ spec: node.moduleSpecifier.text, typeOnly });
    } else if (ts.isImportEqualsDeclaration(node) && ts.isExternalModuleReference(node.moduleReference) && ts.isStringLiteral(node.moduleReference.expression)) {
      out.push({ spec: node.moduleReference.expression.text, typeOnly: node.isTypeOnly });
    } else if (ts.isCallExpression(node) && node.expression.kind === ts.SyntaxKind.ImportKeyword && node.arguments[0] && ts.isStringLiteral(node.arguments[0])) {
      out.push({ spec: node.arguments[0].text, typeOnly: false });
    } else if (ts.isImportTypeNode(node) && ts.isLiteralTypeNode(node.argument) && ts.isStringLiteral(node.argument.literal)) {
      out.push({ spec: node.argument.literal.text, typeOnly: true });
    }
    ts.forEachChild(node, visit);
  };
  visit(sf);
  return out;
}

/** The core's import graph: file (relative to `src`) to the core files it imports. */
function coreGraph(): Map<string, Edge[]> {
  const graph = new Map<string, Edge[]>();
  for (const file of sourceFiles(root)) {
    const edges: Edge[] = [];
    for (const { spec, typeOnly } of importsOf(file)) {
      // Core has no run-time imports: every specifier is relative (checked below).
      if (!spec.startsWith('.')) {
        edges.push({ to: `<package ${spec}>`, typeOnly });
        continue;
      }
      const target = resolve(dirname(file), spec).replace(/\.js$/, '.ts');
      edges.push({ to: relative(root, target.endsWith('.ts') ? target : `${target}.ts`).split('\\').join('/'), typeOnly });
    }
    graph.set(relative(root, file).split('\\').join('/'), edges);
  }
  return graph;
}

/**
 * A cycle of `graph` as a closed path `[a, b, …, a]` (each step an edge), or `null` when the
 * graph is acyclic. Depth-first search with colours; the first back edge closes the cycle.
 */
function findCycle(graph: ReadonlyMap<string, readonly string[]>): string[] | null {
  const state = new Map<string, 'open' | 'done'>();
  const path: string[] = [];
  const visit = (n: string): string[] | null => {
    state.set(n, 'open');
    path.push(n);
    for (const m of graph.get(n) ?? []) {
      const s = state.get(m);
      if (s === 'open') return [...path.slice(path.indexOf(m)), m];
      if (s === undefined) {
        const c = visit(m);
        if (c) return c;
      }
    }
    path.pop();
    state.set(n, 'done');
    return null;
  };
  for (const n of [...graph.keys()].sort()) {
    if (state.get(n) === undefined) {
      const c = visit(n);
      if (c) return c;
    }
  }
  return null;
}

const targets = (g: Map<string, Edge[]>, keep: (e: Edge) => boolean): Map<string, string[]> =>
  new Map([...g].map(([k, es]) => [k, es.filter(keep).map((e) => e.to)]));

describe('the import graph of packages/core/src', () => {
  const graph = coreGraph();

  test('the parser sees the imports (a known value edge, type edge and re-export are found)', () => {
    expect(graph.size).toBeGreaterThan(20);
    expect(graph.get('interp/interp.ts')).toContainEqual({ to: 'interp/bytes.ts', typeOnly: false });
    expect(graph.get('quat/quat.ts')).toContainEqual({ to: 'quat/slerp.ts', typeOnly: false });
    expect(graph.get('quat/quat.ts')).toContainEqual({ to: 'interp/interp.ts', typeOnly: true });
    expect(graph.get('index.ts')).toContainEqual({ to: 'timeline/timeline.ts', typeOnly: false });
  });

  test('every import is relative and names an existing core file', () => {
    const bad = [...graph].flatMap(([from, es]) => es.filter((e) => !existsSync(join(root, e.to))).map((e) => `${from} -> ${e.to}`));
    expect(bad).toEqual([]);
  });

  test('has no cycle, counting type imports', () => {
    const cycle = findCycle(targets(graph, () => true));
    expect(cycle, cycle ? `import cycle: ${cycle.join(' -> ')}` : '').toBeNull();
  });

  test('has no cycle of value imports (the load order is well defined)', () => {
    const cycle = findCycle(targets(graph, (e) => !e.typeOnly));
    expect(cycle, cycle ? `value import cycle: ${cycle.join(' -> ')}` : '').toBeNull();
  });

  test('the shared kernel helpers and the dictionaries\u2019 kernels import no dictionary', () => {
    const dictionaries = /^(interp\/(interp|oklab|oklch|product)|quat\/(quat|spline))\.ts$/;
    for (const file of ['stream/kernel.ts', 'quat/slerp.ts', 'interp/bytes.ts']) {
      expect(graph.get(file)?.map((e) => e.to).filter((t) => dictionaries.test(t)), file).toEqual([]);
    }
  });
});

describe('findCycle', () => {
  test('reports the cycles the core used to have', () => {
    const g = new Map([
      ['interp/interp.ts', ['fast/bytes.ts']],
      ['fast/bytes.ts', ['stream/fill.ts']],
      ['stream/fill.ts', ['interp/interp.ts']],
    ]);
    expect(findCycle(g)).toEqual(['fast/bytes.ts', 'stream/fill.ts', 'interp/interp.ts', 'fast/bytes.ts']);
    expect(findCycle(new Map([['quat/quat.ts', ['fast/slerp.ts']], ['fast/slerp.ts', ['quat/quat.ts']]]))).toEqual([
      'fast/slerp.ts',
      'quat/quat.ts',
      'fast/slerp.ts',
    ]);
    expect(findCycle(new Map([['a', ['a']]]))).toEqual(['a', 'a']);
  });

  test('property: null exactly when a topological order exists; otherwise a closed path of edges', () => {
    const arbGraph = fc
      .integer({ min: 1, max: 8 })
      .chain((n) => fc.tuple(fc.constant(n), fc.array(fc.tuple(fc.nat(n - 1), fc.nat(n - 1)), { maxLength: 20 })));
    fc.assert(
      fc.property(arbGraph, ([n, pairs]) => {
        const g = new Map<string, string[]>();
        for (let i = 0; i < n; i++) g.set(`m${i}`, []);
        for (const [a, b] of pairs) g.get(`m${a}`)!.push(`m${b}`);
        // Kahn's algorithm: acyclic iff every node can be removed in topological order.
        const indeg = new Map([...g.keys()].map((k) => [k, 0]));
        for (const es of g.values()) for (const t of es) indeg.set(t, indeg.get(t)! + 1);
        const queue = [...g.keys()].filter((k) => indeg.get(k) === 0);
        let removed = 0;
        while (queue.length > 0) {
          const k = queue.pop()!;
          removed++;
          for (const t of g.get(k)!) {
            indeg.set(t, indeg.get(t)! - 1);
            if (indeg.get(t) === 0) queue.push(t);
          }
        }
        const cycle = findCycle(g);
        if (removed === n) return cycle === null;
        if (cycle === null || cycle.length < 2 || cycle[0] !== cycle[cycle.length - 1]) return false;
        return cycle.slice(1).every((t, i) => g.get(cycle[i]!)!.includes(t));
      }),
    );
  });
});
