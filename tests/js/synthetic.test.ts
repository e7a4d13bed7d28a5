// Synthetic curves (chapter 3.3.3), random diffeomorphisms and the geodesic-interpolation
// alignment (3.4) through the package.
import { beforeAll, describe, expect, it } from 'vitest';

import {
  createLieshape,
  type Lieshape,
  LieshapeError,
} from '../../dist/index.js';


let ls: Lieshape;
beforeAll(async () => {
  ls = await createLieshape();
});

describe('synthetic curves', () => {
  it('the 12-curve set of SO(3) is shape-major, labelled, and its DP distances separate the shapes', () => {
    const set = ls.syntheticCurveSet('SO3', 1, { samples: 60 });
    expect(Array.from(set.shapes)).toEqual([1, 2, 3]);
    expect(set.curves.map((c) => c.label).slice(0, 4)).toEqual(['c_1^1', 'c_1^2', 'c_1^3', 'c_1^eq']);
    expect(set.curves.map((c) => c.warp)).toEqual([0, 1, 2, -1, 0, 1, 2, -1, 0, 1, 2, -1]);
    expect(set.maxOrthogonalityError).toBeLessThan(1e-12);
    const curves = set.curves.map((c) => c.curve);
    expect(curves[0]!.samples).toBe(60);
    const D = ls.distanceMatrix(curves, { depth: 6 });
    let within = 0;
    let between = Infinity;
    for (let i = 0; i < 12; ++i)
      for (let j = i + 1; j < 12; ++j) {
        const d = D[i * 12 + j]!;
        if (Math.floor(i / 4) === Math.floor(j / 4)) within = Math.max(within, d);
        else between = Math.min(between, d);
      }
    expect(within).toBeLessThan(between);
  });

  it('a single curve equals the corresponding member of the set, bit for bit', () => {
    const set = ls.syntheticCurveSet('SE3', 3, { samples: 40, warpSeeds: [5, 6, 7] });
    const c = ls.syntheticCurve('SE3', 3, 4, { samples: 40, warpSeed: 6 });
    const member = set.curves.find((x) => x.shape === 4 && x.warp === 1)!;
    expect(c.rotations).toEqual(member.curve.rotations);
    expect(c.translations).toEqual(member.curve.translations);
    const eq = ls.syntheticCurve('SE3', 3, 4, { samples: 40 });
    expect(eq.rotations).toEqual(set.curves.find((x) => x.shape === 4 && x.warp === -1)!.curve.rotations);
  });

  it('sine diffeomorphisms are increasing bijections of [0, 1] with phi\' >= epsilon', () => {
    const at = Float64Array.from({ length: 201 }, (_, k) => k / 200);
    const phi = ls.sineDiffeomorphism(3, at, { epsilon: 0.05 });
    expect(phi.values[0]).toBe(0);
    expect(phi.values[200]).toBe(1);
    for (let k = 1; k <= 200; ++k) expect(phi.values[k]!).toBeGreaterThan(phi.values[k - 1]!);
    for (const d of phi.derivatives) expect(d).toBeGreaterThanOrEqual(0.05 - 1e-12);
    expect(phi.weights.length).toBe(4);
  });

  it('perturbed grids keep their ends and grow linearly with epsilon', () => {
    const grid = Float64Array.from({ length: 21 }, (_, k) => k / 20);
    const t1 = ls.perturbedTimes(grid, 0.001, 9);
    const t2 = ls.perturbedTimes(grid, 0.002, 9);
    expect([t1[0], t1[20]]).toEqual([0, 1]);
    for (let k = 1; k < 20; ++k) expect(t2[k]! - grid[k]!).toBeCloseTo(2 * (t1[k]! - grid[k]!), 14);
    expect(() => ls.perturbedTimes(grid, 1, 9)).toThrow(LieshapeError);
  });

  it('bad shapes and options are clear errors', () => {
    expect(() => ls.syntheticCurve('SO3', 1, 10)).toThrow(LieshapeError);
    expect(() => ls.syntheticCurve('SO3', 1, 1, { samples: 1 })).toThrow(/samples|2/);
    expect(() => ls.syntheticCurve('SO3', 1, 1, { odeMethod: 'euler' as never })).toThrow(/unknown odeMethod 'euler'/);
    expect(() => ls.syntheticCurve('SO3', 1, 1, { sample: 10 } as never)).toThrow(/unknown synthetic curve option 'sample'/);
  });
});

describe('geodesic-interpolation alignment', () => {
  it('recovers the warp of c^eq o phi and lowers the cost', () => {
    const samples = 50;
    const eq = ls.syntheticCurve('SO3', 1, 1, { samples });
    const warped = ls.syntheticCurve('SO3', 1, 1, { samples, warpSeed: 2 });
    const r = ls.alignGeodesic(eq, warped, { pieces: 10, restarts: 2 });
    expect(r.phi.length).toBe(samples);
    expect(r.cost).toBeLessThan(0.05 * r.identityCost);
    expect(r.startCosts.length).toBe(2);
    const truth = ls.sineDiffeomorphism(2, r.grid);
    let err = 0;
    for (let k = 0; k < samples; ++k) err = Math.max(err, Math.abs(r.phi[k]! - truth.values[k]!));
    expect(err).toBeLessThan(0.02);
    expect(ls.geodesicCost(eq, warped, r.phi)).toBeCloseTo(r.cost, 10);
    expect(() => ls.alignGeodesic(eq, warped, { pieces: 0 })).toThrow(/pieces/);
  });
});

describe('truncation study (4.31)', () => {
  it('raw log-signature distances only grow with the level, lengths follow Witt, shapes separate', () => {
    const rows = ls.truncationStudy('SO3', 1, { maxLevel: 4, samples: 60 });
    expect(rows.map((r) => r.level)).toEqual([1, 2, 3, 4]);
    rows.forEach((r) => expect(r.length).toBe(ls.wittDimension(3, r.level).total));
    for (let k = 1; k < rows.length; ++k) {
      expect(rows[k]!.rawNonDecreasing).toBe(true);
      expect(rows[k]!.meanRawInter).toBeGreaterThanOrEqual(rows[k - 1]!.meanRawInter);
    }
    // Level-3 log-signatures of the increments separate the shapes (Fig. 4.1): ratio < 1.
    expect(rows[2]!.ratio).toBeLessThan(1);
    expect(rows[2]!.ratio).toBeCloseTo(rows[2]!.maxIntra / rows[2]!.minInter, 14);
    expect(() => ls.truncationStudy('SO3', 1, { maxLevel: 9 })).toThrow(/maxLevel' must be from 1 to 6/);
    expect(() => ls.truncationStudy('SO3', 1, { level: 3 } as never)).toThrow(/unknown truncation study option 'level'/);
  });
});
