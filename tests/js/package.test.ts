// The package as published works: npm pack, install the tarball into a fresh directory, import it
// from Node by its name and run an alignment and a pooled distance matrix.
import { execFileSync } from 'node:child_process';
import { readFileSync, writeFileSync } from 'node:fs';
import { join } from 'node:path';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';

import { repoRoot, tempDir } from './helpers.js';

let tmp: ReturnType<typeof tempDir>;
let tarball: string;
let files: string[];

beforeAll(() => {
  tmp = tempDir('lieshape-pack-');
  const out = execFileSync('npm', ['pack', '--json', '--ignore-scripts', '--pack-destination', tmp.dir], {
    cwd: repoRoot,
    encoding: 'utf8',
  });
  const info = JSON.parse(out) as { filename: string; files: { path: string }[] }[];
  tarball = join(tmp.dir, info[0]!.filename);
  files = info[0]!.files.map((f) => f.path);
});
afterAll(() => tmp.cleanup());

describe('npm package', () => {
  it('ships the built JS, its .d.ts and the wasm, and no sources or tests', () => {
    for (const f of ['package.json', 'dist/index.js', 'dist/index.d.ts', 'dist/pool/worker.js', 'dist/wasm/lieshape.mjs', 'dist/wasm/lieshape.wasm', 'dist/wasm/lieshape.d.mts'])
      expect(files).toContain(f);
    expect(files.some((f) => f.startsWith('js/') || f.startsWith('tests/') || f.startsWith('cpp/') || f.startsWith('wasm/'))).toBe(false);
  });

  it('installs from the tarball and works when imported by name', () => {
    const app = join(tmp.dir, 'app');
    execFileSync('mkdir', ['-p', app]);
    writeFileSync(join(app, 'package.json'), JSON.stringify({ name: 'app', version: '1.0.0', type: 'module', private: true }));
    execFileSync('npm', ['install', '--no-audit', '--no-fund', '--offline', tarball], { cwd: app, encoding: 'utf8' });
    writeFileSync(
      join(app, 'main.mjs'),
      `import { createLieshape, createDistancePool, LieshapeError } from 'lieshape';
const ls = await createLieshape();
const rot = (k, n, s) => ls.so3Exp([Math.sin(s + 3 * k / n), 0.5 * k / n, Math.cos(s * k / n)]);
const curve = (s) => { const n = 40, R = new Float64Array(n * 2 * 9);
  for (let k = 0; k < n; ++k) { R.set(rot(k, n, s), 18 * k); R.set(rot(k, n, s + 1), 18 * k + 9); }
  return ls.so3Curve(R, { factors: 2 }); };
const curves = [curve(1), curve(2), curve(3)];
const r = ls.align(curves[0], curves[1], { depth: 5 });
const pool = await createDistancePool({ size: 2 });
const m = await pool.distanceMatrix(curves, { depth: 5 });
await pool.dispose();
let error = null;
try { ls.align(curves[0], { ...curves[1], factors: 3 }); } catch (e) { error = e instanceof LieshapeError && e instanceof Error ? e.message : 'wrong type'; }
console.log(JSON.stringify({ distance: r.distance, phi: r.phi.length, m01: m[1], single: ls.distanceMatrix(curves, { depth: 5 })[1], error }));
`,
    );
    const out = JSON.parse(execFileSync('node', ['main.mjs'], { cwd: app, encoding: 'utf8' })) as Record<string, unknown>;
    expect(out.distance).toBeGreaterThan(0);
    expect(out.phi).toBe(40);
    expect(out.m01).toBe(out.single);
    expect(out.error).toMatch(/curve b\.rotations has/);
    // the installed package exposes its types
    const pkg = JSON.parse(readFileSync(join(app, 'node_modules/lieshape/package.json'), 'utf8')) as { exports: Record<string, unknown> };
    expect(pkg.exports['.']).toEqual({ types: './dist/index.d.ts', default: './dist/index.js' });
  });
});
