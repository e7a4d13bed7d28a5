// The npm API of cpp/shape/ (Lieshape.elasticMean / elasticModes / skeletonFromRotationCurve): elastic mean / median, multiple alignment, elastic PCA
// and the skeleton of a rotation curve, against ls.align and the CLI's conventions.
import { existsSync, readFileSync } from 'node:fs';
import { join } from 'node:path';
import { beforeAll, describe, expect, it } from 'vitest';

import { createLieshape, type Lieshape, LieshapeError } from '../../dist/index.js';
import { repoRoot, smoothSo3Curve } from './helpers.js';

let ls: Lieshape;
beforeAll(async () => {
  ls = await createLieshape();
});

const warp = (c: number) => (t: number) => t + (c * Math.sin(2 * Math.PI * t)) / (2 * Math.PI);

describe('elasticMean', () => {
  it('returns each curve\'s warp and distance exactly as ls.align computes them, and F below every input', () => {
    const curves = [0.5, -0.4, 0.3, 0, -0.2].map((c, i) => smoothSo3Curve(ls, 40 + 3 * i, 3, 7 + i, warp(c)));
    const alignment = { depth: 10, energy: 'sum-of-norms', normalization: 'per-factor' } as const;
    const calls: number[][] = [];
    const m = ls.elasticMean(curves, { alignment, progress: (it, done, total) => void calls.push([it, done, total]) });
    expect(m.members).toHaveLength(5);
    let F = 0;
    m.members.forEach((member, i) => {
      const a = ls.align(m.curve, curves[i]!, alignment);
      expect(Math.abs(a.distance - member.distance)).toBeLessThan(1e-12 * Math.max(1, a.distance));
      expect(member.phi[0]).toBe(0);
      expect(member.phi[member.phi.length - 1]).toBe(1);
      F += a.distance ** 2 / curves.length;
    });
    expect(Math.abs(F - m.frechet)).toBeLessThan(1e-12);
    for (const f of m.inputFrechet) expect(m.frechet).toBeLessThanOrEqual(f);
    expect(m.history[0]!.frechet).toBe(Math.min(...m.inputFrechet));
    // Progress: the medoid search (iteration -1, 25 alignments), then each candidate's 5.
    expect(calls[0]).toEqual([-1, 1, 25]);
    expect(calls.filter((c) => c[0] === -1)).toHaveLength(25);
    expect(calls.at(-1)![2]).toBe(5);
  });

  it('cancels when progress returns false, and rejects bad options', () => {
    const curves = [1, 2, 3].map((s) => smoothSo3Curve(ls, 30, 2, s));
    expect(() => ls.elasticMean(curves, { progress: () => false })).toThrow(/cancelled/);
    expect(() => ls.elasticMean(curves, { statistic: 'mode' as never })).toThrow(LieshapeError);
    expect(() => ls.elasticMean(curves, { iterations: 3 } as never)).toThrow(/unknown elastic mean option 'iterations'/);
    expect(() => ls.elasticMean([])).toThrow(/no curves/);
    // The module stays usable.
    expect(ls.elasticMean(curves, { statistic: 'median' }).statistic).toBe('median');
  });
});

describe('elasticModes', () => {
  it('gives variance explained, scores and mode curves about the mean returned', () => {
    const curves = [0.4, -0.3, 0.2, 0, -0.1, 0.3].map((c, i) => smoothSo3Curve(ls, 40, 2, 20 + i, warp(c)));
    const { mean, pca } = ls.elasticModes(curves, {}, { components: 2, steps: [-2, 0, 2] });
    expect(pca.variance).toHaveLength(2);
    expect(pca.variance[0]).toBeGreaterThanOrEqual(pca.variance[1]!);
    expect(pca.explained[0]! + pca.explained[1]!).toBeLessThanOrEqual(1 + 1e-12);
    expect(pca.scores.rows).toBe(6);
    expect(pca.scores.cols).toBe(2);
    // The variance of component 1 is that of its scores (tangent PCA at the mean: v_i = q_i - q_mu).
    let ss = 0;
    for (let i = 0; i < 6; ++i) ss += pca.scores.data[2 * i]! ** 2;
    expect(Math.abs(ss / 5 - pca.variance[0]!)).toBeLessThan(1e-9 * pca.variance[0]!);
    expect(pca.modes.map((m) => [m.component, m.step])).toEqual([[0, -2], [0, 0], [0, 2], [1, -2], [1, 0], [1, 2]]);
    expect(pca.modes[0]!.curve.samples).toBe(mean.curve.samples);
    // The mode at 0 sigma is the mean itself (it was the average of the aligned curves, which is not).
    const centre = pca.modes[1]!.curve.rotations;
    let worst = 0;
    for (let k = 0; k < centre.length; ++k) worst = Math.max(worst, Math.abs(centre[k]! - mean.curve.rotations[k]!));
    expect(worst).toBeLessThan(1e-9);
    expect(() => ls.elasticModes(curves.slice(0, 1))).toThrow(/at least 2 curves/);
  });
});

const cmu = join(repoRoot, '../shared/data/cmu/subjects/16');
describe.skipIf(!existsSync(cmu) && process.env.LIESHAPE_REQUIRE_DATA !== '1')('skeletonFromRotationCurve', () => {
  it('poses the skeleton like the clip itself (positions relative to the root)', () => {
    const asf = readFileSync(join(cmu, '16.asf'), 'utf8');
    const clip = ls.loadMocapClip({ asf, asfFile: '16.asf', amc: readFileSync(join(cmu, '16_15.amc'), 'utf8'), amcFile: '16_15.amc' });
    try {
      const curve = clip.curve({ kind: 'rotations', joints: 'thesis', start: 40, end: 60 });
      const fk = clip.jointPositions({ start: 40, end: 60 });
      const bones = clip.info.skeleton.bones.length;
      const times = [0, curve.grid[7]!, 1];
      const got = ls.skeletonFromRotationCurve({ asf, asfFile: '16.asf' }, curve, { joints: 'thesis', times });
      expect(got.length).toBe(3 * bones * 6);
      // Frames 0, 7, 19; the thesis's 21 joints (fingers, toes keep their rest rotation, ~cm).
      [0, 7, 19].forEach((f, k) => {
        for (let b = 0; b < bones; ++b)
          for (let i = 0; i < 3; ++i) {
            const g = got[(k * bones + b) * 6 + 3 + i]! - got[k * bones * 6 + i]!;
            const e = fk[(f * bones + b) * 6 + 3 + i]! - fk[f * bones * 6 + i]!;
            expect(Math.abs(g - e)).toBeLessThan(0.05);
          }
      });
    } finally {
      clip.dispose();
    }
  });
});
