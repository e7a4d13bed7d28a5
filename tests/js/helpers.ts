// Shared test helpers: deterministic smooth curves, temp dirs, and the native CLI.
import { execFileSync } from 'node:child_process';
import { existsSync, mkdtempSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';

import { expect } from 'vitest';

import { LieshapeError } from '../../dist/index.js';
import type { Curve, Lieshape } from '../../dist/index.js';

export const repoRoot = resolve(fileURLToPath(new URL('../..', import.meta.url)));

/** The native CLI built by scripts/build-native.sh (override with LIESHAPE_CLI). */
export const cliPath = process.env.LIESHAPE_CLI ? resolve(process.env.LIESHAPE_CLI) : join(repoRoot, 'build/bin/lieshape');

export function requireCli(): string {
  if (!existsSync(cliPath))
    throw new Error(`native CLI not found at ${cliPath}: build it with scripts/build-native.sh (or set LIESHAPE_CLI)`);
  return cliPath;
}

export function tempDir(prefix = 'lieshape-test-'): { dir: string; cleanup: () => void } {
  const dir = mkdtempSync(join(tmpdir(), prefix));
  return { dir, cleanup: () => rmSync(dir, { recursive: true, force: true }) };
}

/** A seeded pseudo-random generator (mulberry32), so test inputs are reproducible. */
export function rng(seed: number): () => number {
  let a = seed >>> 0;
  return () => {
    a = (a + 0x6d2b79f5) >>> 0;
    let t = a;
    t = Math.imul(t ^ (t >>> 15), t | 1);
    t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
}

/** exp of omega by Rodrigues, in plain JS (independent of the module), row-major. */
export function rodrigues(w: [number, number, number]): number[] {
  const th = Math.hypot(...w);
  const [x, y, z] = w;
  const K = [0, -z, y, z, 0, -x, -y, x, 0];
  const K2 = [
    -(y * y + z * z), x * y, x * z,
    x * y, -(x * x + z * z), y * z,
    x * z, y * z, -(x * x + y * y),
  ];
  const a = th < 1e-12 ? 1 : Math.sin(th) / th;
  const b = th < 1e-12 ? 0.5 : (1 - Math.cos(th)) / (th * th);
  return [0, 1, 2, 3, 4, 5, 6, 7, 8].map((i) => (i % 4 === 0 ? 1 : 0) + a * K[i]! + b * K2[i]!);
}

export interface CurveData {
  rotations: Float64Array;
  translations: Float64Array;
  grid: Float64Array;
}

/**
 * Samples of a smooth random curve: per factor f, R(t) = exp(sum_h a_fh sin(h pi t + p_fh)),
 * t(t) = sum_h b_fh sin(...), with the time warp `warp` applied; grid uniform unless `grid` given.
 */
export function smoothCurveData(
  samples: number,
  factors: number,
  seed: number,
  options: { warp?: (t: number) => number; grid?: Float64Array } = {},
): CurveData {
  const r = rng(seed);
  const coef = Array.from({ length: factors }, () => Array.from({ length: 3 }, () => Array.from({ length: 6 }, () => 2 * r() - 1)));
  const phase = Array.from({ length: factors }, () => Array.from({ length: 3 }, () => 6.28 * r()));
  const grid = options.grid ?? Float64Array.from({ length: samples }, (_, k) => k / (samples - 1));
  const warp = options.warp ?? ((t: number) => t);
  const rotations = new Float64Array(samples * factors * 9);
  const translations = new Float64Array(samples * factors * 3);
  for (let k = 0; k < samples; ++k) {
    const t = warp(grid[k]!);
    for (let f = 0; f < factors; ++f) {
      const w = [0, 1, 2].map((c) => coef[f]![c]![0]! * Math.sin(Math.PI * t + phase[f]![c]!) + coef[f]![c]![1]! * t) as [number, number, number];
      rotations.set(rodrigues(w), (k * factors + f) * 9);
      for (let c = 0; c < 3; ++c) translations[(k * factors + f) * 3 + c] = coef[f]![c]![2]! * Math.cos(2 * t + phase[f]![c]!) + coef[f]![c]![3]! * t;
    }
  }
  return { rotations, translations, grid };
}

export function smoothSo3Curve(ls: Lieshape, samples: number, factors: number, seed: number, warp?: (t: number) => number): Curve {
  const d = smoothCurveData(samples, factors, seed, warp ? { warp } : {});
  return ls.so3Curve(d.rotations, { factors, grid: d.grid });
}

export function smoothSe3Curve(ls: Lieshape, samples: number, factors: number, seed: number, warp?: (t: number) => number): Curve {
  const d = smoothCurveData(samples, factors, seed, warp ? { warp } : {});
  return ls.se3Curve(d.rotations, d.translations, { factors, grid: d.grid });
}

export interface CliAlignment {
  distance: number;
  unaligned_distance: number;
  energy: number;
  grid: number[];
  phi: number[];
  path: [number, number][];
}

/** Writes both curves as CSV and runs `lieshape align A B --format json` with the given flags. */
export function runCliAlign(ls: Lieshape, dir: string, a: Curve, b: Curve, flags: string[]): CliAlignment {
  const fa = join(dir, `a-${Math.random().toString(36).slice(2)}.csv`);
  const fb = join(dir, `b-${Math.random().toString(36).slice(2)}.csv`);
  writeFileSync(fa, ls.curveToCsv(a));
  writeFileSync(fb, ls.curveToCsv(b));
  const group = a.group === 'SE3' ? 'se3' : 'so3';
  // `align` starts from the default preset's DP options; spell out the library defaults (those of
  // ls.align) for every flag not given, so both sides compute the same thing.
  const libraryDefaults: [string, string][] = [
    ['--depth', '10'], ['--energy', 'squared'], ['--normalization', 'product'], ['--rotation-weight', '1'], ['--lambda', '0'],
  ];
  const full = [...flags];
  for (const [flag, value] of libraryDefaults) if (!flags.includes(flag)) full.push(flag, value);
  const out = execFileSync(requireCli(), ['align', fa, fb, '--group', group, '--format', 'json', ...full], {
    encoding: 'utf8',
    maxBuffer: 64 << 20,
  });
  return JSON.parse(out) as CliAlignment;
}

/** max |a_i - b_i| / max(1, |b_i|). */
export function maxRelDiff(a: ArrayLike<number>, b: ArrayLike<number>): number {
  if (a.length !== b.length) return Infinity;
  let m = 0;
  for (let i = 0; i < a.length; ++i) m = Math.max(m, Math.abs(a[i]! - b[i]!) / Math.max(1, Math.abs(b[i]!)));
  return m;
}

/** Runs f and returns the LieshapeError it throws, after checking its kind and message. */
export function expectLieshapeError(f: () => unknown, kind: string, message: RegExp): LieshapeError {
  let caught: unknown;
  try {
    f();
  } catch (e) {
    caught = e;
  }
  expect(caught).toBeInstanceOf(LieshapeError);
  const e = caught as LieshapeError;
  expect(e.name).toBe('LieshapeError');
  expect(e.kind).toBe(kind);
  expect(e.message).toMatch(message);
  return e;
}
