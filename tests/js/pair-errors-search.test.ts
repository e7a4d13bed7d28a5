// Issue 10: a pair that cannot be computed marks its own cell (NaN + reason) instead of failing
// the matrix; progress as a cost-weighted fraction; subsequence search through the package,
// checked against the pairwise alignment of the cut-out window.
import { afterAll, beforeAll, describe, expect, it } from 'vitest';

import {
  createDistancePool,
  createLieshape,
  type Curve,
  type DistancePool,
  type Lieshape,
  LieshapeError,
  type PairError,
  type Progress,
} from '../../dist/index.js';
import { smoothSo3Curve } from './helpers.js';

let ls: Lieshape;
let pool: DistancePool;
beforeAll(async () => {
  ls = await createLieshape();
  pool = await createDistancePool({ size: 2 });
});
afterAll(async () => {
  await pool.dispose();
});

/** Samples [start, end) of a curve as its own curve on the uniform grid. */
function cut(c: Curve, start: number, end: number): Curve {
  return ls.so3Curve(c.rotations.slice(start * c.factors * 9, end * c.factors * 9), { factors: c.factors });
}

describe('cost model', () => {
  type Raw = { estimatedPairCosts(samples: Int32Array, seconds: Float64Array, pairs: Int32Array, options: object): Float64Array };
  const raw = () => (ls as unknown as { raw: Raw }).raw;

  it('is the core\'s batch model at each curve\'s effective count', () => {
    // batch/pair_cost.hpp: S^2 exact up to 257 samples, S^2 / 2 one full band up to 2049.
    const costs = raw().estimatedPairCosts(
      Int32Array.of(131, 201, 401, 2049),
      Float64Array.of(0, 0, 400 / 120, 0), // the third: 3.33 s, 101 samples at the default 30 per second
      Int32Array.of(0, 1, 0, 2, 0, 3),
      { preset: 'default' },
    );
    expect(Array.from(costs)).toEqual([0, 200 * 200, 200 * 200 + 130 * 130, 200 * 200 + 130 * 130 + (2048 * 2048) / 2]);
  });

  it('weighs the pool\'s progress', async () => {
    const curves = [smoothSo3Curve(ls, 30, 3, 1), { ...smoothSo3Curve(ls, 121, 3, 2), seconds: 4 }, smoothSo3Curve(ls, 60, 3, 3)];
    const single = await createDistancePool({ size: 1 });
    try {
      const seen: Progress[] = [];
      await single.distanceMatrix(curves, { depth: 4 }, { blockSize: 1, onProgress: (p) => seen.push(p) });
      const cost = raw().estimatedPairCosts(
        Int32Array.of(30, 121, 60),
        Float64Array.of(0, 4, 0),
        Int32Array.of(0, 1, 0, 2, 1, 2),
        { depth: 4 },
      );
      // One worker, one pair a block: the blocks finish in order.
      expect(seen.map((p) => p.fraction)).toEqual([cost[1]! / cost[3]!, cost[2]! / cost[3]!, 1]);
    } finally {
      await single.dispose();
    }
  });
});

describe('per-pair errors', () => {
  // Curves 0, 1, 3 in SO(3)^3, curve 2 in SO(3)^2: pairs with curve 2 cannot be aligned.
  const make = () => [smoothSo3Curve(ls, 30, 3, 1), smoothSo3Curve(ls, 40, 3, 2), smoothSo3Curve(ls, 35, 2, 3), smoothSo3Curve(ls, 25, 3, 4)];
  const options = { depth: 4 } as const;

  it('without onPairError the matrix fails with the reason', async () => {
    await expect(pool.distanceMatrix(make(), options)).rejects.toThrow(LieshapeError);
  });

  it('with onPairError failing cells are NaN, reported once each, and the rest is the usual matrix', async () => {
    const curves = make();
    const errors: PairError[] = [];
    const seen: Progress[] = [];
    const m = await pool.distanceMatrix(curves, options, { onPairError: (e) => errors.push(e), onProgress: (p) => seen.push(p), blockSize: 1 });
    const n = 4;
    expect(errors.map((e) => [e.i, e.j]).sort()).toEqual([[0, 2], [1, 2], [2, 3]]);
    for (const e of errors) {
      expect(e.kind).toBe('DimensionMismatch');
      expect(e.message).toMatch(/curves \d and \d: /);
      expect(Number.isNaN(m[e.i * n + e.j]!)).toBe(true);
      expect(Number.isNaN(m[e.j * n + e.i]!)).toBe(true);
    }
    for (const [i, j] of [[0, 1], [0, 3], [1, 3]] as const) {
      expect(Object.is(m[i * n + j], ls.distance(curves[i]!, curves[j]!, options))).toBe(true);
      expect(m[j * n + i]).toBe(m[i * n + j]);
    }
    // The fraction is cost-weighted, increasing, and ends at 1.
    for (let k = 1; k < seen.length; ++k) expect(seen[k]!.fraction).toBeGreaterThan(seen[k - 1]!.fraction);
    expect(seen.at(-1)!.fraction).toBeCloseTo(1, 12);
    expect(seen.at(-1)!.done).toBe(6);
  });

  it('transferCurves: the same matrix, the caller\'s arrays handed to the last worker', async () => {
    const curves = [make()[0]!, make()[1]!, make()[3]!];
    const want = await pool.distanceMatrix(curves, options);
    // A one-worker pool: its worker is the last, so the transfer always happens (with more
    // workers, the first may finish these 3 pairs before the last is sent anything).
    const single = await createDistancePool({ size: 1 });
    try {
      const got = await single.distanceMatrix(curves, options, { transferCurves: true });
      expect(Array.from(got)).toEqual(Array.from(want));
      expect(curves[0]!.rotations.byteLength).toBe(0); // detached: transferred, not copied
      // Using them again is a clear error everywhere, not a TypeError or a "worker replaced" loop.
      await expect(pool.distanceMatrix(curves, options)).rejects.toThrow(/curve 0's arrays are detached \(grid, rotations(, translations)?\): they were transferred to a worker/);
      expect(() => ls.align(curves[0]!, curves[1]!, options)).toThrow(/curve a's arrays are detached .*transferCurves: true/);
      expect(() => ls.curveSet(curves)).toThrow(/curve 0's arrays are detached .*transferCurves: true/);
      expect(Array.from(await pool.distanceMatrix([make()[0]!, make()[1]!, make()[3]!], options))).toEqual(Array.from(want));
    } finally {
      await single.dispose();
    }
  });

  it('transferCurves with a curve given twice, or curves that are views of one buffer: the same matrix, no crash', async () => {
    // The transfer list named the shared buffer twice: postMessage threw a DataCloneError in a
    // timer (Node: the process died; browsers: the promise never settled).
    const [a, b, c] = [make()[0]!, make()[1]!, make()[3]!];
    const want = await pool.distanceMatrix([a, b, a, c], options);
    const buffer = new Float64Array(b.grid.length + b.rotations.length);
    buffer.set(b.grid);
    buffer.set(b.rotations, b.grid.length);
    const views = { ...b, grid: buffer.subarray(0, b.grid.length), rotations: buffer.subarray(b.grid.length) };
    const single = await createDistancePool({ size: 1 });
    try {
      const got = await single.distanceMatrix([a, views, a, c], options, { transferCurves: true });
      expect(Array.from(got)).toEqual(Array.from(want));
      expect(a.rotations.byteLength).toBe(0);
      expect(buffer.byteLength).toBe(0);
    } finally {
      await single.dispose();
    }
  });

  it('CurveSet.alignPairsReport gives the same NaN cells and reasons', () => {
    const set = ls.curveSet(make());
    try {
      const r = set.alignPairsReport(Int32Array.from([0, 1, 0, 2]), options);
      expect(r.distances[0]).toBeGreaterThan(0);
      expect(Number.isNaN(r.distances[1]!)).toBe(true);
      expect(r.errors).toHaveLength(1);
      expect(r.errors[0]).toMatchObject({ i: 0, j: 2, kind: 'DimensionMismatch' });
      expect(() => set.alignPairsReport(Int32Array.from([0, 9]), options)).toThrow(/out of range/);
      // Options no pair can be aligned with throw once, naming the option, instead of a NaN per pair.
      for (const [bad, reason] of [
        [{ depth: 0 }, /DP depth must be >= 1, got 0/],
        [{ lambda: -1 }, /DP lambda must be finite and >= 0/],
        [{ distance: 'objective', energy: 'sum-of-norms' }, /objective distance .* needs the squared energy/],
      ] as const) {
        expect(() => set.alignPairsReport(Int32Array.from([0, 1, 0, 3]), bad)).toThrow(reason);
        expect(() => set.alignPairsReport(Int32Array.from([0, 1, 0, 3]), bad)).not.toThrow(/curves 0 and 1/);
      }
      expect(set.alignPairsReport(Int32Array.from([0, 1]), options).distances[0]).toBeGreaterThan(0);  // still usable
    } finally {
      set.dispose();
    }
  });

  it('a pool given options no pair can be aligned with rejects, even with onPairError', async () => {
    const errors: PairError[] = [];
    await expect(pool.distanceMatrix(make(), { depth: 0 }, { onPairError: (e) => errors.push(e) })).rejects.toThrow(/DP depth must be >= 1/);
    expect(errors).toEqual([]);
    expect((await pool.distanceMatrix([make()[0]!, make()[1]!], options))[1]).toBeGreaterThan(0);
  });
});

describe('searchSubsequence', () => {
  it('finds a planted copy, and its distance is that of aligning the cut window', () => {
    const query = smoothSo3Curve(ls, 20, 2, 7);
    // A recording: another curve's samples, the query's samples (moved to continue it), more.
    const a = smoothSo3Curve(ls, 40, 2, 8), b = smoothSo3Curve(ls, 40, 2, 9);
    const rec = ls.so3Curve(Float64Array.from([...a.rotations, ...query.rotations, ...b.rotations]), { factors: 2 });
    for (const unitLength of [false, true]) {
      const found = ls.searchSubsequence(query, rec, { depth: 5, energy: 'sum-of-norms', normalization: 'per-factor', unitLength, top: 2 });
      expect(found).toHaveLength(2);
      const best = found[0]!;
      expect(Math.abs(best.start - 40)).toBeLessThanOrEqual(1);
      expect(Math.abs(best.end - 60)).toBeLessThanOrEqual(1);
      expect(found[1]!.end <= best.start || best.end <= found[1]!.start).toBe(true);
      expect(found[1]!.distance).toBeGreaterThanOrEqual(best.distance);
      if (!unitLength) {
        const al = ls.align(query, cut(rec, best.start, best.end), { depth: 5, energy: 'sum-of-norms', normalization: 'per-factor' });
        expect(best.distance).toBe(al.distance);
        // (the window's grid is rescaled in C++, the cut's built uniform here: equal to rounding)
        expect(best.phi.length).toBe(al.phi.length);
        best.phi.forEach((v, k) => expect(Math.abs(v - al.phi[k]!)).toBeLessThan(1e-12));
      }
    }
  });

  it('rejects bad options with clear errors', () => {
    const q = smoothSo3Curve(ls, 20, 2, 1);
    const r = smoothSo3Curve(ls, 60, 2, 2);
    expect(() => ls.searchSubsequence(q, r, { top: 0 })).toThrow(/top/);
    expect(() => ls.searchSubsequence(q, r, { tpo: 1 } as never)).toThrow(/unknown search option 'tpo'/);
    expect(() => ls.searchSubsequence(q, smoothSo3Curve(ls, 60, 3, 2))).toThrow(LieshapeError);
    expect(() => ls.searchSubsequence(smoothSo3Curve(ls, 200, 2, 1), smoothSo3Curve(ls, 12, 2, 2))).toThrow(/too short/);
  });
});
