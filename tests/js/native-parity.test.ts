// wasm numbers equal the native CLI's on the same inputs. The native outputs are produced during
// the test run (build/bin/lieshape align ... --format json); nothing is stored.
import { execFileSync } from 'node:child_process';
import { readFileSync, writeFileSync } from 'node:fs';
import { join } from 'node:path';

import { afterAll, beforeAll, describe, expect, it } from 'vitest';

import { type AlignOptions, createLieshape, type Curve, type Lieshape } from '../../dist/index.js';
import { cliPath, maxRelDiff, requireCli, rng, runCliAlign, smoothCurveData, smoothSe3Curve, smoothSo3Curve, tempDir } from './helpers.js';

let ls: Lieshape;
let tmp: ReturnType<typeof tempDir>;

beforeAll(async () => {
  requireCli();
  ls = await createLieshape();
  tmp = tempDir();
});
afterAll(() => tmp.cleanup());

const TOL = 1e-12;

function flagsOf(o: AlignOptions): string[] {
  const f: string[] = [];
  if (o.depth !== undefined) f.push('--depth', String(o.depth));
  if (o.energy !== undefined) f.push('--energy', o.energy);
  if (o.normalization !== undefined) f.push('--normalization', o.normalization);
  if (o.rotationWeight !== undefined) f.push('--rotation-weight', String(o.rotationWeight));
  if (o.lambda !== undefined) f.push('--lambda', String(o.lambda));
  if (o.thesisQuirks) f.push('--thesis-quirks');
  if (o.distance !== undefined) f.push('--distance', o.distance);
  return f;
}

function expectSame(a: Curve, b: Curve, options: AlignOptions) {
  const wasm = ls.align(a, b, options);
  const native = runCliAlign(ls, tmp.dir, a, b, flagsOf(options));
  expect(Math.abs(wasm.distance - native.distance)).toBeLessThan(TOL * Math.max(1, native.distance));
  expect(Math.abs(wasm.unalignedDistance - native.unaligned_distance)).toBeLessThan(TOL * Math.max(1, native.unaligned_distance));
  expect(Math.abs(wasm.energy - native.energy)).toBeLessThan(TOL * Math.max(1, native.energy));
  expect(maxRelDiff(wasm.grid, native.grid)).toBeLessThan(TOL);
  expect(wasm.phi.length).toBe(native.phi.length);
  expect(maxRelDiff(wasm.phi, native.phi)).toBeLessThan(TOL);
  expect(Array.from(wasm.path)).toEqual(native.path.flat());
  // The alignment actually did something (so the comparison is not of trivial numbers).
  expect(wasm.distance).toBeGreaterThan(0);
  return { wasm, native };
}

const warp = (t: number) => t + 0.7 * Math.sin(2 * Math.PI * t) / (2 * Math.PI);

describe('wasm vs native CLI', () => {
  it('W1 shape: SO(3)^23, 131 samples, depth 10, defaults', () => {
    const a = smoothSo3Curve(ls, 131, 23, 1);
    const b = smoothSo3Curve(ls, 131, 23, 2, warp);
    const { wasm } = expectSame(a, b, { depth: 10 });
    expect(wasm.distance).toBeLessThan(wasm.unalignedDistance);
  });

  it.each<[string, AlignOptions]>([
    ['depth 1', { depth: 1 }],
    ['depth 4, sum-of-norms', { depth: 4, energy: 'sum-of-norms' }],
    ['per-factor normalisation, Frobenius weight', { depth: 6, normalization: 'per-factor', rotationWeight: 2 }],
    ['lambda', { depth: 5, lambda: 0.01 }],
    ['the objective distance', { depth: 6, distance: 'objective' }],
    ['thesis quirks', { depth: 10, energy: 'sum-of-norms', normalization: 'per-factor', rotationWeight: 2, lambda: 1e-9, thesisQuirks: true }],
  ])('SO(3)^5, %s', (_name, options) => {
    const a = smoothSo3Curve(ls, 60, 5, 11);
    const b = smoothSo3Curve(ls, 60, 5, 11, warp);
    expectSame(a, b, options);
  });

  it("distance: 'objective' is the root of the DP objective, on the warp d_S* is evaluated on", () => {
    const a = smoothSo3Curve(ls, 60, 5, 12);
    const b = smoothSo3Curve(ls, 60, 5, 13, warp);
    const w = ls.align(a, b, { depth: 6 }), o = ls.align(a, b, { depth: 6, distance: 'objective' });
    expect(o.distance).toBe(Math.sqrt(w.energy));
    expect(Array.from(o.phi)).toEqual(Array.from(w.phi));
    expect(o.distance).not.toBe(w.distance);
    expect(() => ls.align(a, b, { distance: 'objective', energy: 'sum-of-norms' })).toThrow(/needs the squared energy/);
    expect(() => ls.align(a, b, { distance: 'nearest' as never })).toThrow(/unknown distance 'nearest' \(warped or objective\)/);
  });

  it('SE(3)^3 with different sample counts', () => {
    const a = smoothSe3Curve(ls, 50, 3, 21);
    const b = smoothSe3Curve(ls, 71, 3, 22, warp);
    expectSame(a, b, { depth: 8 });
  });

  it('SE(3)^2 with thesis quirks and a non-uniform grid', () => {
    const grid = Float64Array.from({ length: 40 }, (_, k) => (k / 39) ** 1.5);
    const d1 = smoothCurveData(40, 2, 31, { grid });
    const d2 = smoothCurveData(40, 2, 32, { grid, warp });
    const a = ls.se3Curve(d1.rotations, d1.translations, { factors: 2, grid });
    const b = ls.se3Curve(d2.rotations, d2.translations, { factors: 2, grid });
    expectSame(a, b, { depth: 7, thesisQuirks: true, lambda: 0.001 });
  });

  it('a curve parsed from CSV in wasm aligns exactly like the built one', () => {
    const a = smoothSo3Curve(ls, 30, 4, 41);
    const b = smoothSo3Curve(ls, 30, 4, 42);
    const a2 = ls.parseCurveCsv(ls.curveToCsv(a), { group: 'SO3', file: 'a.csv' });
    expect(a2.rotations).toEqual(a.rotations);
    expect(a2.grid).toEqual(a.grid);
    expect(ls.align(a2, b).distance).toBe(ls.align(a, b).distance);
  });

  it("k-medoids' start and seed are the CLI's (--init, --seed)", () => {
    // 30 points of 3 overlapping clusters; D.csv and a manifest of labels (analyze opens no clip).
    const n = 30;
    const r = rng(7);
    const pts = Array.from({ length: n }, (_, i) => [(i % 3) * 1.5 + r(), 2 * r(), r()]);
    const D = new Float64Array(n * n);
    for (let i = 0; i < n; i++) for (let j = 0; j < n; j++) D[i * n + j] = Math.hypot(...pts[i]!.map((v, k) => v - pts[j]![k]!));
    const labels = pts.map((_, i) => `c${i % 3}`);
    const names = labels.map((_, i) => `m${i}.amc`);
    const rows = names.map((m, i) => [m, ...Array.from(D.subarray(i * n, (i + 1) * n), String)].join(','));
    writeFileSync(join(tmp.dir, 'D.csv'), ['motion,' + names.join(','), ...rows].join('\n') + '\n');
    writeFileSync(join(tmp.dir, 'M.tsv'), ['label\tamc\tasf', ...names.map((m, i) => `${labels[i]}\t${m}\tx.asf`)].join('\n') + '\n');
    const starts: string[] = [];
    for (const [flags, options] of [
      [[], {}],
      [['--seed', '3'], { seed: 3 }],
      [['--seed', '12345'], { seed: 12345 }],
      [['--init', 'build', '--seed', '3'], { init: 'build', seed: 3 }],
    ] as const) {
      const out = join(tmp.dir, 'report.json');
      execFileSync(cliPath, ['analyze', join(tmp.dir, 'D.csv'), '--manifest', join(tmp.dir, 'M.tsv'), '--k', '3', '--out', out, ...flags]);
      const cli = JSON.parse(readFileSync(out, 'utf8'));
      const js = ls.analyze(D, labels, { k: 3, ...options });
      for (const [c, w] of [[cli.raw.kmedoids, js.raw.kMedoids], [cli.pca_cosine.kmedoids, js.pcaCosine.kMedoids]]) {
        expect(Array.from(w.medoids)).toEqual(c.medoid_indices);
        expect(Math.abs(w.loss - c.loss)).toBeLessThan(1e-12 * c.loss);  // PCA: Eigen natively and in wasm
      }
      const km = ls.kMedoids(D, { k: 3, ...options });
      expect(Array.from(km.medoids)).toEqual(cli.raw.kmedoids.medoid_indices);
      starts.push(JSON.stringify(Array.from(km.medoids)));
    }
    expect(new Set(starts).size).toBeGreaterThan(1);  // the seed is used
    expect(starts[3]).toBe(starts[0]);  // BUILD takes no seed
    expect(() => ls.kMedoids(D, { k: 3, seed: -1 })).toThrow(/option 'seed' must be an integer in \[0, 2\^53\)/);
    expect(() => ls.kMedoids(D, { k: 3, init: 'bogus' as never })).toThrow(/option 'init' must be 'build' or 'random', got 'bogus'/);
  });
});
