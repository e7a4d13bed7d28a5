// Motion capture and log-signatures through the package, on real CMU files from ../shared
// (skipped with a message when absent; LIESHAPE_REQUIRE_DATA=1 turns the skip into a failure),
// compared with the native CLI on the same curves.
import { execFileSync } from 'node:child_process';
import { existsSync, readFileSync, writeFileSync } from 'node:fs';
import { join } from 'node:path';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';

import { createLieshape, type Lieshape, LieshapeError, type MocapClip } from '../../dist/index.js';
import { maxRelDiff, repoRoot, requireCli, runCliAlign, smoothSo3Curve, tempDir } from './helpers.js';

const cmu = join(repoRoot, '../shared/data/cmu');
const haveData = existsSync(join(cmu, 'thesis_motions.tsv'));
if (!haveData && process.env.LIESHAPE_REQUIRE_DATA === '1') throw new Error(`LIESHAPE_REQUIRE_DATA=1 but ${cmu} is missing`);
if (!haveData) console.warn(`mocap tests skipped: ${cmu} not found`);

let ls: Lieshape;
let tmp: ReturnType<typeof tempDir>;
beforeAll(async () => {
  ls = await createLieshape();
  tmp = tempDir();
});
afterAll(() => tmp?.cleanup());

function load(entry: { amc: string; asf: string }): MocapClip {
  return ls.loadMocapClip({ asf: readFileSync(join(cmu, entry.asf), 'utf8'), asfFile: entry.asf, amc: readFileSync(join(cmu, entry.amc), 'utf8'), amcFile: entry.amc });
}

/** The AMC's root turned about the vertical (+Y) by `yaw` radians: R -> Y R, t -> Y t (CMU root: R = Rz Ry Rx of its degrees). */
function turnAmcRoot(amc: string, yaw: number): string {
  const d = Math.PI / 180;
  const mul = (A: number[], B: number[]) => [0, 1, 2].flatMap((i) => [0, 1, 2].map((j) => A[3 * i]! * B[j]! + A[3 * i + 1]! * B[3 + j]! + A[3 * i + 2]! * B[6 + j]!));
  const rx = (a: number) => [1, 0, 0, 0, Math.cos(a), -Math.sin(a), 0, Math.sin(a), Math.cos(a)];
  const ry = (a: number) => [Math.cos(a), 0, Math.sin(a), 0, 1, 0, -Math.sin(a), 0, Math.cos(a)];
  const rz = (a: number) => [Math.cos(a), -Math.sin(a), 0, Math.sin(a), Math.cos(a), 0, 0, 0, 1];
  const Y = ry(yaw);
  return amc
    .split('\n')
    .map((line) => {
      if (!line.startsWith('root ')) return line;
      const v = line.trim().split(/\s+/).slice(1).map(Number);
      const t = [0, 1, 2].map((i) => Y[3 * i]! * v[0]! + Y[3 * i + 1]! * v[1]! + Y[3 * i + 2]! * v[2]!);
      const R = mul(Y, mul(rz(v[5]! * d), mul(ry(v[4]! * d), rx(v[3]! * d))));
      const b = Math.asin(-R[6]!), a = Math.atan2(R[7]!, R[8]!), c = Math.atan2(R[3]!, R[0]!);
      return ['root', ...t, a / d, b / d, c / d].map((x) => (typeof x === 'number' ? x.toPrecision(17) : x)).join(' ');
    })
    .join('\n');
}

describe.skipIf(!haveData)('motion capture (CMU data)', () => {
  it('thesis-preset curves align in wasm exactly as the native CLI aligns them', () => {
    const manifest = ls.parseManifest(readFileSync(join(cmu, 'thesis_motions.tsv'), 'utf8'), { file: 'thesis_motions.tsv' });
    expect(manifest.length).toBeGreaterThan(10);
    const [e1, e2] = [manifest[0]!, manifest[5]!];
    const c1 = load(e1);
    const c2 = load(e2);
    try {
      const a = c1.curve({ preset: 'thesis', start: e1.start, end: e1.end });
      const b = c2.curve({ preset: 'thesis', start: e2.start, end: e2.end });
      expect([a.factors, a.samples]).toEqual([23, e1.end! - e1.start]);
      const positions = c1.jointPositions({ start: 0, end: 10 });
      // end: null (a whole-file manifest row's end) is the clip's end, as an absent end is.
      const frames = c1.info.frames;
      expect(c1.curve({ preset: 'thesis', start: 5, end: null })).toEqual(c1.curve({ preset: 'thesis', start: 5, end: frames }));
      expect(c1.jointPositions({ start: frames - 3, end: null }).length).toBe(3 * c1.info.skeleton.bones.length * 6);
      // One frame is a pose; none is an error.
      expect(c1.jointPositions({ start: 7, end: 8 })).toEqual(c1.jointPositions({ start: 0, end: 10 }).slice(7 * c1.info.skeleton.bones.length * 6, 8 * c1.info.skeleton.bones.length * 6));
      expect(() => c1.jointPositions({ start: 8, end: 8 })).toThrow(/frame range \[8, 8\) is not a range of >= 1 frame/);
      expect(positions.length).toBe(10 * c1.info.skeleton.bones.length * 6);
      // An empty joint list is an error, not "every joint" (leaving the option out is).
      expect(() => c1.curve({ kind: 'rotations', joints: [] })).toThrow(/options\.joints is empty/);
      expect(() => c1.curve({ kind: 'rotations', joints: [3] as never })).toThrow(/options\.joints\[0\] must be a bone name/);
      expect(c1.curve({ kind: 'rotations', joints: ['lfemur'] }).factors).toBe(1);
      expect(() => c1.curve({ kind: 'rotations', lengthScale: 2 })).toThrow(/lengthScale scales positions: it applies to kind 'poses' only, not to 'rotations'/);
      // A preset's curve over some of its joints (what --joints available keeps for rigs that lack
      // others): its factors are the preset curve's, in the preset's order (the log-signature's
      // curve: the DP's is rescaled to unit length as a whole); other joints are refused.
      const sigJoints = ls.preset('default').logsig.joints;
      const full = c1.curve({ preset: 'default', method: 'logsig', start: 0, end: 40 });
      const some = c1.curve({ preset: 'default', method: 'logsig', joints: [sigJoints[3]!, sigJoints[1]!], start: 0, end: 40 });
      expect(some.factors).toBe(2);
      const factor = (c: typeof full, k: number) => Array.from({ length: c.samples }, (_, s) => Array.from(c.rotations.subarray((s * c.factors + k) * 9, (s * c.factors + k + 1) * 9))).flat();
      expect(factor(some, 0)).toEqual(factor(full, 1));
      expect(factor(some, 1)).toEqual(factor(full, 3));
      expect(() => c1.curve({ preset: 'default', joints: ['lfemur', 'nose'] })).toThrow(/'nose' is not one of its joints/);
      expect(() => c1.curve({ preset: 'thesis', joints: ['lfemur'] })).toThrow(/its curve has no joints to choose from/);
      expect(() => c1.curve({ preset: 'default', kind: 'rotations' })).toThrow(/options\.preset fixes the curve: kind, unitLength and lengthScale/);
      const thesis = { depth: 4, energy: 'sum-of-norms', normalization: 'per-factor', rotationWeight: 2, lambda: 1e-9, thesisQuirks: true } as const;
      const wasm = ls.align(a, b, thesis);
      const native = runCliAlign(ls, tmp.dir, a, b, ['--depth', '4', '--energy', 'sum-of-norms', '--normalization', 'per-factor', '--rotation-weight', '2', '--lambda', '1e-9', '--thesis-quirks']);
      expect(Math.abs(wasm.distance - native.distance)).toBeLessThan(1e-12 * Math.max(1, native.distance));
      expect(maxRelDiff(wasm.phi, native.phi)).toBeLessThan(1e-12);
    } finally {
      c1.dispose();
      c2.dispose();
    }
  });

  it('searchCurve: the preset\'s search finds an exact piece of a whole recording at distance ~0', () => {
    const clip = load({ asf: 'subjects/16/16.asf', amc: 'subjects/16/16_16.amc' });
    try {
      const recording = clip.searchCurve({ preset: 'default' });
      const query = clip.searchCurve({ preset: 'default', start: 200, end: 260 });
      expect(recording.unitLength).toBeUndefined();
      // unitLength comes from the preset: each window is rescaled on its own, as the query is.
      const [best] = ls.searchSubsequence(query, recording, { preset: 'default', top: 1 });
      expect([best!.start, best!.end]).toEqual([200, 260]);
      expect(best!.distance).toBeLessThan(1e-9);
      // Curves rescaled as a whole (a window of them is not the window rescaled: 0.62 here) are refused.
      const whole = clip.curve({ preset: 'default' });
      expect(whole.unitLength).toBe(true);
      expect(() => ls.searchSubsequence(query, whole, { preset: 'default' })).toThrow(/recording curve was rescaled to unit length as a whole.*MocapClip\.searchCurve/);
      expect(() => clip.searchCurve({ kind: 'poses' } as never)).toThrow(/unknown search curve option 'kind'/);
    } finally {
      clip.dispose();
    }
    // A disposed clip throws on every use, its info and frame count too.
    expect(() => clip.frames).toThrow(/this MocapClip has been disposed/);
    expect(() => clip.info).toThrow(/this MocapClip has been disposed/);
    expect(() => clip.curve()).toThrow(/this MocapClip has been disposed/);
  });

  it('search with the default preset removes each window\'s heading: a turned copy is found at ~0, as the CLI finds it', () => {
    const amc = readFileSync(join(cmu, 'subjects/16/16_16.amc'), 'utf8');
    const turned = turnAmcRoot(amc, 2.1);
    const turnedFile = join(tmp.dir, '16_16_turned.amc');
    writeFileSync(turnedFile, turned);
    const clip = load({ asf: 'subjects/16/16.asf', amc: 'subjects/16/16_16.amc' });
    const copy = ls.loadMocapClip({ asf: readFileSync(join(cmu, 'subjects/16/16.asf'), 'utf8'), asfFile: '16.asf', amc: turned, amcFile: '16_16_turned.amc' });
    try {
      const query = clip.searchCurve({ preset: 'default', start: 200, end: 260 });
      const recording = copy.searchCurve({ preset: 'default' });
      expect(query.rootFactor).toBe(ls.preset('default').dp.joints.indexOf('root'));
      expect(ls.preset('default').dp.heading).toBe('initial');
      const [best] = ls.searchSubsequence(query, recording, { preset: 'default', top: 1 });
      expect([best!.start, best!.end]).toEqual([200, 260]);
      expect(best!.distance).toBeLessThan(1e-9);
      // Keeping the heading, the turned copy is far (the test can fail).
      const [kept] = ls.searchSubsequence(query, recording, { preset: 'default', heading: 'keep', top: 1 });
      expect(kept!.distance).toBeGreaterThan(1e-2);
      // The CLI's search of the same files: the same window and distance.
      const manifest = join(tmp.dir, 'turned.tsv');
      writeFileSync(manifest, `label\tamc\tasf\tstart\tend\njump\t${join(cmu, 'subjects/16/16_16.amc')}\t${join(cmu, 'subjects/16/16.asf')}\t200\t260\n` +
        `jump\t${turnedFile}\t${join(cmu, 'subjects/16/16.asf')}\t-\t-\n`);
      const out = execFileSync(requireCli(), ['search', '--manifest', manifest, '--query', '0', '--quiet'], { encoding: 'utf8' });
      const [, row] = out.trim().split('\n');
      const [, start, end, distance] = row!.split('\t');
      expect([Number(start), Number(end)]).toEqual([200, 260]);
      expect(Math.abs(Number(distance) - best!.distance)).toBeLessThan(1e-9);
      // A hand-built curve without a root factor: the preset's heading does not apply; asked for, it is an error.
      const bare = ls.so3Curve(query.rotations, { factors: query.factors });
      expect(() => ls.searchSubsequence(bare, bare, { heading: 'initial' })).toThrow(/heading 'initial' needs curves whose joints include the root/);
      expect(() => ls.searchSubsequence(query, recording, { heading: 'sideways' as never })).toThrow(/unknown heading option 'sideways'/);
      // One curve with a root and one without: an error, not a silent 'keep' (the copy would be 0.2 off).
      expect(() => ls.searchSubsequence(bare, recording, { preset: 'default' })).toThrow(/query curve has no rootFactor but the recording has one/);
      // NaN root factors were compared as different factors ("the query's root is factor NaN").
      expect(() => ls.searchSubsequence({ ...query, rootFactor: NaN }, { ...recording, rootFactor: NaN }, { preset: 'default' })).toThrow(
        /rootFactor must be a factor index \(an integer >= 0\), got NaN on the query and NaN on the recording/,
      );
      // Curves of different groups: the core names the groups, not the root factors.
      const poses = copy.curve({ kind: 'poses', joints: ['lfemur', 'root'] });
      expect(poses.rootFactor).toBe(1);
      expect(() => ls.searchSubsequence(query, poses, { preset: 'default' })).toThrow(/SO\(3\)\^\d+ and a recording in SE\(3\)/);
    } finally {
      clip.dispose();
      copy.dispose();
    }
  });

  it('AMC errors name file, line and field; loading and disposing leaves the heap flat', () => {
    const entry = { asf: 'subjects/16/16.asf', amc: 'subjects/16/16_05.amc' };
    const asf = readFileSync(join(cmu, entry.asf), 'utf8');
    const amc = readFileSync(join(cmu, entry.amc), 'utf8');
    const lines = amc.split('\n');
    const bad = lines.findIndex((l) => l.startsWith('lfemur'));
    lines[bad] = 'lfemur 1.0 nonsense 2.0';
    let caught: unknown;
    try {
      ls.loadMocapClip({ asf, asfFile: entry.asf, amc: lines.join('\n'), amcFile: 'broken.amc' });
    } catch (e) {
      caught = e;
    }
    expect(caught).toBeInstanceOf(LieshapeError);
    expect((caught as LieshapeError).kind).toBe('ParseError');
    expect((caught as LieshapeError).file).toBe('broken.amc');
    expect((caught as LieshapeError).line).toBe(bad + 1);
    // Warm-up: the first preset curve builds the joint mapping's static name tables once.
    const warm = load(entry);
    warm.curve({ preset: 'default' });
    warm.dispose();
    const before = ls.heapStats();
    for (let i = 0; i < 5; ++i) {
      const clip = ls.loadMocapClip({ asf, asfFile: entry.asf, amc, amcFile: entry.amc });
      clip.curve({ preset: 'default' });
      clip.dispose();
    }
    expect(ls.heapStats().allocated).toBe(before.allocated);
  });
});

describe('log-signatures', () => {
  it('equal the native CLI logsig of the same path (thesis input: the eta_k as points, d = 69, level 3)', () => {
    const c = smoothSo3Curve(ls, 40, 23, 5);
    const wasm = ls.logSignature(c, { level: 3, input: 'thesis' });
    const eta = ls.rightLogDerivative(c);
    let csv = '';
    for (let r = 0; r < eta.rows; ++r) csv += Array.from(eta.data.subarray(r * eta.cols, (r + 1) * eta.cols), (v) => v.toPrecision(17)).join(',') + '\n';
    const path = join(tmp.dir, 'eta.csv');
    writeFileSync(path, csv);
    const native = execFileSync(requireCli(), ['logsig', '--level', '3', '--in', path], { encoding: 'utf8', maxBuffer: 64 << 20 })
      .trim()
      .split('\n')
      .map(Number);
    expect(wasm.length).toBe(native.length);
    expect(wasm.length).toBe(69 + (69 * 68) / 2 + (69 * 69 * 69 - 69) / 3);
    expect(maxRelDiff(wasm, native)).toBeLessThan(1e-12);
  });

  it('time augmentation adds one path dimension, as the default preset does; leadLag doubles it', () => {
    const c = smoothSo3Curve(ls, 30, 2, 3);  // SO(3)^2: a path in R^6
    const size = (d: number) => d + (d * (d - 1)) / 2 + (d * d * d - d) / 3;  // Lyndon words of levels 1-3
    expect(ls.logSignature(c, { level: 3 }).length).toBe(size(6));
    const timed = ls.logSignature(c, { level: 3, timeAugmented: true });
    expect(timed.length).toBe(size(7));
    // The preset's log-signature is the time-augmented one; timeAugmented: false overrides it.
    expect(ls.logSignature(c, { preset: 'default' })).toEqual(timed);
    expect(ls.logSignature(c, { preset: 'default', timeAugmented: false })).toEqual(ls.logSignature(c, { level: 3 }));
    expect(ls.logSignature(c, { level: 2, timeAugmented: true, leadLag: true }).length).toBe(14 + (14 * 13) / 2);
    // Level 1 of the time-augmented path: the total increment, and the time's is 1 (s from 0 to 1).
    const l1 = ls.logSignature(c, { level: 1, timeAugmented: true });
    expect(l1[6]).toBeCloseTo(1, 14);
    expect(() => ls.logSignature(c, { timeAugmented: 'yes' as unknown as boolean })).toThrow(/timeAugmented.*boolean/);
  });
});

describe('signature step by step (teaching)', () => {
  it('ends at pathLogSignature; Chen products and the Lévy area as the formulas say', () => {
    const pts = [0, 0, 1, 0, 1, 1, 0.5, 1.5];
    const s = ls.signatureSteps(pts, { dim: 2, level: 3 });
    expect(s.partial.length).toBe(3);
    expect(s.segments[0]!.length).toBe(1 + 2 + 4 + 8);
    expect(Array.from(s.lyndon)).toEqual(Array.from(ls.pathLogSignature(pts, { dim: 2, level: 3 })));
    // Level 2 of one segment's exp: Δ_a Δ_b / 2 (4.6); of the log: antisymmetric, [1,2] = Lévy area.
    expect(s.segments[1]![3 + 3]).toBeCloseTo(0.5, 15);  // Δ = (0, 1): word 22
    expect(s.log[3]).toBeCloseTo(0, 15);
    expect(s.log[4]).toBeCloseTo(-s.log[5]!, 15);
    expect(s.lyndon[2]).toBeCloseTo(s.log[4]!, 15);
    expect(() => ls.signatureSteps([0, 0], { dim: 2, level: 2 })).toThrow(/at least 2 points/);
    expect(() => ls.signatureSteps(pts, { dim: 2, level: 2, depth: 1 } as never)).toThrow(/unknown path log-signature option 'depth'/);
    expect(ls.signatureSteps(pts, { dim: 2, level: 2 }).lyndon.length).toBe(3);
  });
});
