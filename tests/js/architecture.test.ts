// The layout rules of docs/ARCHITECTURE.md that a reader checks by hand, checked here: no import
// circle among the TypeScript modules (js/, web/src/; type-only imports count, as a reader
// following them would), none among the C++ units (a .hpp and its .cpp are one unit: a circle
// through a .cpp is still a circle of concepts), and none among the C++ folders of the data path.
import { readdirSync, readFileSync, statSync } from 'node:fs';
import { dirname, join, relative } from 'node:path';
import { describe, expect, it } from 'vitest';

import { repoRoot } from './helpers.js';

function filesUnder(dir: string, pattern: RegExp): string[] {
  const out: string[] = [];
  for (const name of readdirSync(dir)) {
    const path = join(dir, name);
    if (statSync(path).isDirectory()) out.push(...filesUnder(path, pattern));
    else if (pattern.test(name)) out.push(path);
  }
  return out;
}

/** Every circle found by a depth-first search, as the nodes along it (first = last). */
function circles(graph: Map<string, Set<string>>): string[][] {
  const state = new Map<string, 'open' | 'done'>();
  const stack: string[] = [];
  const found: string[][] = [];
  const visit = (u: string) => {
    state.set(u, 'open');
    stack.push(u);
    for (const v of [...(graph.get(u) ?? [])].sort()) {
      if (state.get(v) === 'open') found.push([...stack.slice(stack.indexOf(v)), v]);
      else if (!state.has(v)) visit(v);
    }
    stack.pop();
    state.set(u, 'done');
  };
  for (const u of [...graph.keys()].sort()) if (!state.has(u)) visit(u);
  return found;
}

function addEdge(graph: Map<string, Set<string>>, from: string, to: string) {
  if (from === to) return;
  if (!graph.has(from)) graph.set(from, new Set());
  graph.get(from)!.add(to);
}

function tsGraph(): Map<string, Set<string>> {
  const graph = new Map<string, Set<string>>();
  const files = ['js', 'web/src'].flatMap((d) => filesUnder(join(repoRoot, d), /\.ts$/));
  const known = new Set(files);
  for (const file of files) {
    const text = readFileSync(file, 'utf8');
    for (const m of text.matchAll(/(?:^|\n)\s*(?:import|export)\b[^;]*?\bfrom\s+['"](\.{1,2}\/[^'"]+)['"]/g)) {
      const base = join(dirname(file), m[1]!).replace(/\.js$/, '');
      const target = [`${base}.ts`, join(base, 'index.ts')].find((t) => known.has(t));
      if (target) addEdge(graph, relative(repoRoot, file), relative(repoRoot, target));
    }
  }
  return graph;
}

function cppGraphs(): { units: Map<string, Set<string>>; folders: Map<string, Set<string>> } {
  const cpp = join(repoRoot, 'cpp');
  const units = new Map<string, Set<string>>();
  const folders = new Map<string, Set<string>>();
  for (const file of filesUnder(cpp, /\.(hpp|cpp)$/)) {
    const unit = relative(cpp, file).replace(/\.(hpp|cpp)$/, '');
    for (const m of readFileSync(file, 'utf8').matchAll(/^#include\s+"([^"]+)\.hpp"/gm)) {
      const target = m[1]!;
      addEdge(units, unit, target);
      addEdge(folders, unit.split('/')[0]!, target.split('/')[0]!);
    }
  }
  return { units, folders };
}

describe('architecture', () => {
  it('has no import circle among the TypeScript modules', () => {
    const graph = tsGraph();
    // The scan sees the imports (type-only ones too): a parser that found none would pass vacuously.
    expect(graph.get('js/raw.ts')).toContain('js/curve.ts');
    expect(graph.get('js/results.ts')).toContain('js/errors.ts');
    expect(circles(graph)).toEqual([]);
  });

  it('has no include circle among the C++ units or folders', () => {
    const { units, folders } = cppGraphs();
    expect(units.get('align/elastic_dp')).toContain('align/banded_dp');
    expect(folders.get('cli')).toContain('mocap');
    expect(circles(units)).toEqual([]);
    expect(circles(folders)).toEqual([]);
  });

  it('finds a circle when there is one', () => {
    const g = new Map<string, Set<string>>();
    addEdge(g, 'a', 'b');
    addEdge(g, 'b', 'c');
    addEdge(g, 'c', 'a');
    addEdge(g, 'c', 'd');
    expect(circles(g)).toEqual([['a', 'b', 'c', 'a']]);
  });
});
