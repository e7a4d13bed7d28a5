// Mirror invariance through the package (issue 11): a clip's mirrored curve (MocapClip.curve
// `mirrored`), CurveSet / distanceMatrix / the pool with `mirrored`, and featureDistanceMatrix
// with mirrored features, on real CMU clips from ../shared (skipped with a message when absent;
// LIESHAPE_REQUIRE_DATA=1 turns the skip into a failure). The CLI parity of the whole study is in
// study.test.ts.
import { existsSync, readFileSync } from 'node:fs';
import { join } from 'node:path';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';

import { createDistancePool, createLieshape, type Curve, type DistancePool, type Lieshape, LieshapeError, type MocapClip } from '../../dist/index.js';
import { repoRoot } from './helpers.js';

const cmu = join(repoRoot, '../shared/data/cmu');
const haveData = existsSync(join(cmu, 'thesis_motions.tsv'));
if (!haveData && process.env.LIESHAPE_REQUIRE_DATA === '1') throw new Error(`LIESHAPE_REQUIRE_DATA=1 but ${cmu} is missing`);
if (!haveData) console.warn(`mirror tests skipped: ${cmu} not found`);

let ls: Lieshape;
let pool: DistancePool;
let clips: MocapClip[] = [];
const window = { start: 0, end: 130 };

beforeAll(async () => {
  ls = await createLieshape();
  pool = await createDistancePool({ size: 2 });
  if (!haveData) return;
  // Two walks of two subjects and a run.
  for (const [asf, amc] of [
    ['subjects/16/16.asf', 'subjects/16/16_15.amc'],
    ['subjects/35/35.asf', 'subjects/35/35_12.amc'],
    ['subjects/16/16.asf', 'subjects/16/16_35.amc'],
  ] as const)
    clips.push(ls.loadMocapClip({ asf: readFileSync(join(cmu, asf), 'utf8'), asfFile: asf, amc: readFileSync(join(cmu, amc), 'utf8'), amcFile: amc }));
});
afterAll(async () => {
  for (const c of clips) c.dispose();
  clips = [];
  await pool?.dispose();
});

const curveOf = (c: MocapClip, mirrored: boolean): Curve => c.curve({ preset: 'default', ...window, mirrored });

describe.skipIf(!haveData)('mirror invariance', () => {
  it('a clip and its mirrored copy are at distance 0 with mirrored curves, and not without', () => {
    const a = curveOf(clips[0]!, false);
    const m = curveOf(clips[0]!, true);
    expect([m.factors, m.samples]).toEqual([a.factors, a.samples]);
    // The mirror of the mirror is the clip itself.
    const plain = ls.distanceMatrix([a, m], {});
    expect(plain[1]!).toBeGreaterThan(0.05);
    const inv = ls.distanceMatrix([a, m], {}, { mirrored: [m, a] });
    expect(inv[1]!).toBeLessThan(1e-9 * plain[1]!);
    // Mirroring both curves of a pair changes nothing (the mirror is an isometry).
    const b = curveOf(clips[1]!, false);
    const mb = curveOf(clips[1]!, true);
    const d = ls.distance(a, b);
    expect(Math.abs(ls.distance(m, mb) - d)).toBeLessThan(1e-9 * d);
  });

  it('the mirror-invariant matrix is the smaller of d(a, b) and d(a, mirrored b), the same in the pool', async () => {
    const cs = clips.map((c) => curveOf(c, false));
    const ms = clips.map((c) => curveOf(c, true));
    const D = ls.distanceMatrix(cs, {}, { mirrored: ms });
    const n = cs.length;
    for (let i = 0; i < n; ++i)
      for (let j = i + 1; j < n; ++j) {
        const want = Math.min(ls.distance(cs[i]!, cs[j]!), ls.distance(cs[i]!, ms[j]!));
        expect(D[i * n + j]).toBe(want);
        expect(D[j * n + i]).toBe(want);
      }
    const P = await pool.distanceMatrix(cs, {}, { mirrored: ms });
    expect(Array.from(P)).toEqual(Array.from(D));
  });

  it('log-signature features: (4.28) to the nearer of each clip and its mirror', () => {
    const f = clips.map((c) => ls.logSignature(c.curve({ preset: 'default', method: 'logsig', ...window }), { preset: 'default' }));
    const g = clips.map((c) => ls.logSignature(c.curve({ preset: 'default', method: 'logsig', ...window, mirrored: true }), { preset: 'default' }));
    const plain = ls.featureDistanceMatrix(f);
    const D = ls.featureDistanceMatrix(f, { mirrored: g });
    const cross = ls.featureDistanceMatrix([...f, ...g]);
    const n = f.length;
    // Entry (i, j) and (j, i), i < j, compare clip i with clip j and with j's mirror, as the CLI
    // does. (4.28) in Lyndon coordinates is not exactly mirror symmetric (the mirror's signed
    // permutation of the letters is not orthogonal on the Lyndon basis): d(f_j, g_i) differs.
    for (let i = 0; i < n; ++i)
      for (let j = 0; j < n; ++j) {
        const [a, b] = [Math.min(i, j), Math.max(i, j)];
        const want = i === j ? 0 : Math.min(plain[a * n + b]!, cross[a * 2 * n + n + b]!);
        expect(D[i * n + j]).toBeCloseTo(want, 14);
      }
    // A clip's mirror is not the clip: its own mirrored pair is at distance > 0 without the option.
    expect(cross[n]!).toBeGreaterThan(1e-3);
  });

  it('errors: counts that do not match, curves without joint names, bad types; the instance stays usable', async () => {
    const cs = clips.map((c) => curveOf(c, false));
    const ms = clips.map((c) => curveOf(c, true));
    expect(() => ls.curveSet(cs, { mirrored: ms.slice(1) })).toThrow(/mirrored has 2 curves for 3 curves/);
    expect(() => ls.curveSet(cs, { mirrored: 'no' as unknown as Curve[] })).toThrow(LieshapeError);
    expect(() => ls.curveSet(cs, { mirror: true } as unknown as { mirrored: Curve[] })).toThrow(/unknown curve set option 'mirror'.*mirrored/);
    await expect(pool.distanceMatrix(cs, {}, { mirrored: ms.slice(0, 1) })).rejects.toThrow(/mirrored has 1 curves for 3 curves/);
    expect(() => ls.featureDistanceMatrix([new Float64Array([1, 2])], { mirrored: [] })).toThrow(/0 mirrored feature vectors for 1/);
    // Mirroring needs the left/right joint names.
    expect(() => clips[0]!.curve({ kind: 'rotations', ...window, mirrored: true })).toThrow(/mirrored needs the joints by name/);
    const thesis = clips[0]!.curve({ kind: 'thesis', ...window, mirrored: true });
    expect(thesis.factors).toBe(23);
    // A mirrored curve of another group is refused by the DP, naming the pair.
    const other = clips[0]!.curve({ kind: 'poses', joints: 'thesis', ...window, mirrored: true });
    expect(() => ls.distanceMatrix(cs.slice(0, 2), {}, { mirrored: [other, other] })).toThrow(LieshapeError);
    expect(ls.distanceMatrix(cs.slice(0, 2), {})[1]).toBeGreaterThan(0);
  });
});

describe('mirrorJointName', () => {
  it("pairs each lateral joint with the other side's and keeps the midline; a mirrored curve needs both sides", () => {
    expect(['lfemur', 'rhumerus', 'lhipjoint', 'rthumb', 'root', 'thorax', 'head', 'lhead', 'LeftArm', ''].map((j) => ls.mirrorJointName(j))).toEqual([
      'rfemur', 'lhumerus', 'rhipjoint', 'lthumb', 'root', 'thorax', 'head', 'lhead', 'LeftArm', '',
    ]);
    // Every preset's joints are closed under it, and it is an involution.
    for (const p of ls.presets())
      for (const joints of [ls.preset(p).dp.joints, ls.preset(p).logsig.joints])
        for (const j of joints) {
          expect(joints).toContain(ls.mirrorJointName(j));
          expect(ls.mirrorJointName(ls.mirrorJointName(j))).toBe(j);
        }
    expect(() => ls.mirrorJointName(7 as unknown as string)).toThrow(/name must be a string/);
  });

  it.skipIf(!haveData)('a mirrored curve over a joint without its partner is refused, naming both', () => {
    expect(() => clips[0]!.curve({ preset: 'default', ...window, joints: ['root', 'lfemur'], mirrored: true })).toThrow(/'lfemur'.*'rfemur'/);
    expect(clips[0]!.curve({ preset: 'default', ...window, joints: ['root', 'lfemur', 'rfemur'], mirrored: true }).factors).toBe(3);
  });
});
