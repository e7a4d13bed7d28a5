// loadStudy (js/study.ts) against `build/bin/lieshape distances` on the same manifest and preset:
// the DP and log-signature matrices, for both presets, run during the test on real CMU clips from
// ../shared (two clips per label of thesis_motions.tsv; skipped with a message when absent,
// LIESHAPE_REQUIRE_DATA=1 turns the skip into a failure). Also: the browser input path (Blobs)
// gives the same numbers, k = number of labels, errors name the manifest line.
import { execFileSync } from 'node:child_process';
import { existsSync, readFileSync, writeFileSync } from 'node:fs';
import { join, resolve } from 'node:path';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';

import { createDistancePool, createLieshape, type DistancePool, type Lieshape, LieshapeError, loadStudy } from '../../dist/index.js';
import { withoutJoint } from '../e2e/bvh-edit.mjs';
import { cliPath, repoRoot, requireCli, tempDir } from './helpers.js';

const cmu = resolve(repoRoot, '../shared/data/cmu');
const haveData = existsSync(join(cmu, 'thesis_motions.tsv'));
if (!haveData && process.env.LIESHAPE_REQUIRE_DATA === '1') throw new Error(`LIESHAPE_REQUIRE_DATA=1 but ${cmu} is missing`);
if (!haveData) console.warn(`study tests skipped: ${cmu} not found`);

let ls: Lieshape;
let pool: DistancePool;
let tmp: ReturnType<typeof tempDir>;
let manifest: string;
let rows: string[][];

beforeAll(async () => {
  requireCli();
  ls = await createLieshape();
  pool = await createDistancePool({ size: 2 });
  tmp = tempDir('lieshape-study-');
  if (!haveData) return;
  // Two clips per label, absolute paths (the CLI and loadStudy both resolve them as given).
  const lines = readFileSync(join(cmu, 'thesis_motions.tsv'), 'utf8').trim().split('\n');
  const seen = new Map<string, number>();
  rows = [];
  for (const l of lines.slice(1)) {
    const [label, amc, asf, start, end] = l.split('\t') as [string, string, string, string, string];
    if ((seen.get(label) ?? 0) >= 2) continue;
    seen.set(label, (seen.get(label) ?? 0) + 1);
    rows.push([label, join(cmu, amc), join(cmu, asf), start, end]);
  }
  manifest = join(tmp.dir, 'subset.tsv');
  writeFileSync(manifest, ['label\tamc\tasf\tstart\tend', ...rows.map((r) => r.join('\t'))].join('\n') + '\n');
});
afterAll(async () => {
  await pool?.dispose();
  tmp?.cleanup();
});

/** The CLI's matrix (CSV `motion,<names>` then one row per motion). */
function cliMatrix(preset: string, method: string, extra: string[] = []): { names: string[]; data: Float64Array } {
  const out = join(tmp.dir, `${preset}-${method}${extra.join('')}.csv`);
  execFileSync(cliPath, ['distances', '--manifest', manifest, '--method', method, '--preset', preset, '--quiet', '--threads', '2', ...extra, '--out', out]);
  const lines = readFileSync(out, 'utf8').trim().split('\n');
  const names = lines[0]!.split(',').slice(1);
  const data = Float64Array.from(lines.slice(1).flatMap((l) => l.split(',').slice(1).map(Number)));
  return { names, data };
}

function maxRel(a: Float64Array, b: Float64Array): number {
  let m = 0;
  for (let i = 0; i < a.length; ++i) m = Math.max(m, Math.abs(a[i]! - b[i]!) / Math.max(1e-300, Math.abs(b[i]!)));
  return m;
}

describe.skipIf(!haveData)('loadStudy', () => {
  it.each(['default', 'thesis'] as const)('equals `lieshape distances --preset %s` (DP and log-signature)', async (preset) => {
    const study = await loadStudy({ manifest, preset, lieshape: ls, pool });
    expect(study.preset.name).toBe(preset);
    expect(study.preset.version).toBeGreaterThanOrEqual(1);
    for (const method of ['dp', 'logsig'] as const) {
      const native = cliMatrix(preset, method);
      const r = study[method]!;
      expect(r.distances.names).toEqual(native.names);
      expect(r.distances.labels).toEqual(rows.map((x) => x[0]));
      expect(r.distances.n).toBe(rows.length);
      // The CSV has 17 significant digits, so equal doubles print equal. wasm (musl's libm) and
      // native (glibc) exp/log/trig differ in the last bits; measured on these 10 clips, max
      // relative difference: thesis DP 3e-16 (48 of 90 entries identical), default DP 1.3e-11
      // (the unit-length rescaling and SO(3) exp amplify it), log-signatures 1.2e-14.
      const rel = maxRel(r.distances.data, native.data);
      expect(rel).toBeLessThan(preset === 'default' && method === 'dp' ? 1e-10 : 1e-13);
      // Not trivial: the matrix separates something.
      expect(Math.max(...r.distances.data)).toBeGreaterThan(0.1);
      // k = number of labels (5 here).
      expect(r.analysis.k).toBe(5);
      expect(r.analysis.classes).toEqual([...new Set(rows.map((x) => x[0]))]);
      expect(r.analysis.pcaCosine.kMedoids.medoids.length).toBe(5);
      expect(r.analysis.pcaCosine.silhouetteTrueLabels).not.toBeNull();
    }
  });

  it('samplesPerSecond equals `lieshape distances --samples-per-second` and changes the DP matrix', async () => {
    const at60 = await loadStudy({ manifest, methods: ['dp'], samplesPerSecond: 60, lieshape: ls, pool });
    const native = cliMatrix('default', 'dp', ['--samples-per-second', '60']);
    expect(maxRel(at60.dp!.distances.data, native.data)).toBeLessThan(1e-10);
    const dflt = cliMatrix('default', 'dp');
    expect(maxRel(at60.dp!.distances.data, dflt.data)).toBeGreaterThan(1e-3);
    await expect(loadStudy({ manifest, methods: ['dp'], samplesPerSecond: '60' as never, lieshape: ls, pool })).rejects.toThrow(/samplesPerSecond must be a finite number/);
    await expect(loadStudy({ manifest, methods: ['dp'], samplesPerSecond: 1e9, lieshape: ls, pool })).rejects.toThrow(/samples_per_second must be from 1\/60/);
  });

  it('refuses a method listed twice, a lieshape that is not an instance, and files of the wrong type', async () => {
    // ['dp', 'dp'] gave a matrix with wrong cells; ['logsig', 'logsig'] a label-count error.
    await expect(loadStudy({ manifest, methods: ['dp', 'dp'], lieshape: ls, pool })).rejects.toThrow(/methods lists 'dp' twice/);
    await expect(loadStudy({ manifest, methods: ['logsig', 'dp', 'logsig'], lieshape: ls, pool })).rejects.toThrow(/methods lists 'logsig' twice/);
    await expect(loadStudy({ manifest, lieshape: {} as never, pool })).rejects.toThrow(/lieshape must be an instance from createLieshape\(\) or init\(\), got an object$/);
    // A pool that is not one was a TypeError (pool.distanceMatrix is not a function), not a LieshapeError.
    await expect(loadStudy({ manifest, lieshape: ls, pool: {} as never })).rejects.toThrow(LieshapeError);
    await expect(loadStudy({ manifest, lieshape: ls, pool: {} as never })).rejects.toThrow(/pool must be a pool from createDistancePool\(\), got an object$/);
    await expect(loadStudy({ manifest, files: 42 as never, lieshape: ls, pool })).rejects.toThrow(/files must be a folder .* got 42$/);
    await expect(loadStudy({ manifest, files: null as never, lieshape: ls, pool })).rejects.toThrow(/files must be a folder/);
  });

  it('mirror follows the preset (its log-signature), true / false equal `lieshape distances --mirror` / `--no-mirror`', async () => {
    expect(ls.preset('default').logsig.mirror).toBe(true);
    expect(ls.preset('default').dp.mirror).toBe(false);
    expect(ls.preset('default').logsig.logSignature.timeAugmented).toBe(true);
    expect(ls.preset('thesis').logsig.mirror).toBe(false);
    const plain = await loadStudy({ manifest, mirror: false, lieshape: ls, pool });
    const study = await loadStudy({ manifest, mirror: true, lieshape: ls, pool });
    const byPreset = await loadStudy({ manifest, methods: ['logsig'], lieshape: ls, pool });
    expect(byPreset.logsig!.distances.data).toEqual(study.logsig!.distances.data);
    expect(maxRel(plain.logsig!.distances.data, cliMatrix('default', 'logsig', ['--no-mirror']).data)).toBeLessThan(1e-13);
    for (const method of ['dp', 'logsig'] as const) {
      const native = cliMatrix('default', method, ['--mirror']);
      const D = study[method]!.distances.data;
      expect(maxRel(D, native.data)).toBeLessThan(method === 'dp' ? 1e-10 : 1e-13);
      const P = plain[method]!.distances.data;
      let smaller = 0;
      for (let k = 0; k < D.length; ++k) {
        expect(D[k]!).toBeLessThanOrEqual(P[k]!);
        if (D[k]! < P[k]! * (1 - 1e-9)) ++smaller;
      }
      // Some pairs are closer to the other's mirror (walks starting on the other foot).
      expect(smaller).toBeGreaterThan(0);
    }
    await expect(loadStudy({ manifest, mirror: 'yes' as unknown as boolean, lieshape: ls, pool })).rejects.toThrow(/mirror must be true or false/);
  });

  it('reads BVH rows (asf -) like the CLI: mapped joints, durations from Frame Time', async () => {
    // Three clips' windows exported as BVH (Mixamo names, 30 Hz), one AMC row kept.
    const bvhRows: string[][] = [];
    for (const [k, r] of rows.slice(0, 3).entries()) {
      const out = join(tmp.dir, `clip${k}.bvh`);
      execFileSync(cliPath, ['convert', r[2]!, r[1]!, '--start', r[3]!, '--end', r[4]!, '--names', 'mixamo', '--frame-step', '4', '--out', out]);
      const frames = Math.floor((Number(r[4]) - Number(r[3]) - 1) / 4) + 1;
      bvhRows.push([r[0]!, out, '-', '0', String(frames)]);
    }
    bvhRows.push(rows[3]!);
    const bvhManifest = join(tmp.dir, 'bvh.tsv');
    writeFileSync(bvhManifest, ['label\tamc\tasf\tstart\tend', ...bvhRows.map((r) => r.join('\t'))].join('\n') + '\n');
    const study = await loadStudy({ manifest: bvhManifest, lieshape: ls, pool, methods: ['dp'] });
    const out = join(tmp.dir, 'bvh.csv');
    execFileSync(cliPath, ['distances', '--manifest', bvhManifest, '--method', 'dp', '--preset', 'default', '--quiet', '--threads', '2', '--out', out]);
    const lines = readFileSync(out, 'utf8').trim().split('\n');
    const native = Float64Array.from(lines.slice(1).flatMap((l) => l.split(',').slice(1).map(Number)));
    expect(study.dp!.distances.names).toEqual(lines[0]!.split(',').slice(1));
    expect(maxRel(study.dp!.distances.data, native)).toBeLessThan(1e-10);
    expect(Math.max(...study.dp!.distances.data)).toBeGreaterThan(0.1);
  });

  it("joints: 'available' compares rigs that lack some of the preset's joints as `distances --joints available` does", async () => {
    // Mixamo-named BVH windows, one without upperneck, one without LeftShoulder (lclavicle), and an AMC row.
    const rigRows: string[][] = [];
    for (const [k, r] of rows.slice(0, 3).entries()) {
      const out = join(tmp.dir, `rig${k}.bvh`);
      execFileSync(cliPath, ['convert', r[2]!, r[1]!, '--start', r[3]!, '--end', r[4]!, '--names', 'mixamo', '--out', out]);
      const drop = ['mixamorig:upperneck', 'mixamorig:LeftShoulder', null][k];
      if (drop) writeFileSync(out, withoutJoint(readFileSync(out, 'utf8'), drop));
      rigRows.push([r[0]!, out, '-', '-', '-']);
    }
    rigRows.push(rows[3]!);
    const rigManifest = join(tmp.dir, 'rigs.tsv');
    writeFileSync(rigManifest, ['label\tamc\tasf\tstart\tend', ...rigRows.map((r) => r.join('\t'))].join('\n') + '\n');
    await expect(loadStudy({ manifest: rigManifest, lieshape: ls, pool })).rejects.toThrow(/upperneck/);
    const progress = new Set<string>();
    const study = await loadStudy({ manifest: rigManifest, lieshape: ls, pool, joints: 'available', onProgress: (p) => progress.add(p.phase) });
    expect(progress.has('joints')).toBe(true);
    // The log-signature is mirror invariant (the preset's): rclavicle goes with lclavicle.
    const all = ls.preset('default');
    expect(study.joints.dp).toEqual(all.dp.joints.filter((j) => j !== 'upperneck' && j !== 'lclavicle'));
    expect(study.joints.logsig).toEqual(all.logsig.joints.filter((j) => !['upperneck', 'lclavicle', 'rclavicle'].includes(j)));
    for (const method of ['dp', 'logsig'] as const) {
      const out = join(tmp.dir, `rigs-${method}.csv`);
      execFileSync(cliPath, ['distances', '--manifest', rigManifest, '--method', method, '--joints', 'available', '--quiet', '--threads', '2', '--out', out]);
      const lines = readFileSync(out, 'utf8').trim().split('\n');
      const native = Float64Array.from(lines.slice(1).flatMap((l) => l.split(',').slice(1).map(Number)));
      expect(maxRel(study[method]!.distances.data, native)).toBeLessThan(1e-9);
    }
    await expect(loadStudy({ manifest: rigManifest, lieshape: ls, pool, joints: 'all' as 'available' })).rejects.toThrow(/joints must be 'available'/);
    // The rule itself: every list's joints, in the order wanted; both sides under mirror.
    expect(ls.commonJoints([['root', 'lfemur', 'rfemur', 'head'], ['head', 'rfemur', 'root']], ['head', 'lfemur', 'rfemur', 'root'])).toEqual(['head', 'rfemur', 'root']);
    expect(ls.commonJoints([['root', 'lfemur', 'rfemur', 'head'], ['head', 'rfemur', 'root']], ['head', 'lfemur', 'rfemur', 'root'], { mirror: true })).toEqual(['head', 'root']);
    expect(() => ls.commonJoints([['root', 7 as unknown as string]], ['root'])).toThrow(/jointLists\[0\]\[1\] must be a joint name/);
    expect(() => ls.commonJoints([], ['root'], { mirror: 1 as unknown as boolean })).toThrow(/mirror must be true or false/);
  });

  it('jointMap: BVH rows whose joint names only a map knows give the CLI --joint-map matrix; the AMC row is left alone', async () => {
    const bvhRows: string[][] = [];
    let map = '';
    for (const [k, r] of rows.slice(0, 3).entries()) {
      const out = join(tmp.dir, `opaque${k}.bvh`);
      execFileSync(cliPath, ['convert', r[2]!, r[1]!, '--start', r[3]!, '--end', r[4]!, '--names', 'asf', '--out', out]);
      const names: string[] = [];
      const text = readFileSync(out, 'utf8').replace(/^(\s*(?:ROOT|JOINT)\s+)(\S+)/gm, (_, head: string, name: string) => {
        names.push(name);
        return `${head}j${names.length - 1}`;
      });
      writeFileSync(out, text);
      map = names.map((n, i) => `${n}\tj${i}`).join('\n') + '\n';
      bvhRows.push([r[0]!, out, '-', '-', '-']);
    }
    bvhRows.push(rows[3]!);
    const manifest = join(tmp.dir, 'opaque.tsv');
    writeFileSync(manifest, ['label\tamc\tasf\tstart\tend', ...bvhRows.map((r) => r.join('\t'))].join('\n') + '\n');
    const mapFile = join(tmp.dir, 'opaque.map');
    writeFileSync(mapFile, map);
    const study = await loadStudy({ manifest, lieshape: ls, pool, methods: ['dp'], jointMap: map });
    const out = join(tmp.dir, 'opaque.csv');
    execFileSync(cliPath, ['distances', '--manifest', manifest, '--method', 'dp', '--joint-map', mapFile, '--quiet', '--threads', '2', '--out', out]);
    const lines = readFileSync(out, 'utf8').trim().split('\n');
    const native = Float64Array.from(lines.slice(1).flatMap((l) => l.split(',').slice(1).map(Number)));
    expect(maxRel(study.dp!.distances.data, native)).toBeLessThan(1e-10);
    expect(Math.max(...study.dp!.distances.data)).toBeGreaterThan(0.1);
    // Without the map the opaque joints are not found; a map for another rig applies to no clip.
    await expect(loadStudy({ manifest, lieshape: ls, pool, methods: ['dp'] })).rejects.toThrow(/opaque0\.bvh.*no joint for/);
    await expect(loadStudy({ manifest, lieshape: ls, pool, methods: ['dp'], jointMap: 'lfemur\tthigh.L\n' })).rejects.toThrow(
      /opaque0\.bvh.*no joint for.*the jointMap renames none of this file's joints, so it was not applied/,
    );
    // A study whose rows all build without it (the AMC row): a map that applies to none of them is a mistake.
    const amcOnly = join(tmp.dir, 'amc-only.tsv');
    writeFileSync(amcOnly, ['label\tamc\tasf\tstart\tend', rows[3]!.join('\t'), rows[0]!.join('\t')].join('\n') + '\n');
    await expect(loadStudy({ manifest: amcOnly, lieshape: ls, pool, methods: ['dp'], jointMap: map })).rejects.toThrow(/jointMap names no joint of any clip/);
    await expect(loadStudy({ manifest, lieshape: ls, pool, methods: ['dp'], jointMap: 3 as never })).rejects.toThrow(/jointMap must be the text of a mapping file/);
  });

  it('a BVH skeleton whose sides lie apart diagonally: the default log-signature says to turn the mirror off, and mirror: false works', async () => {
    const bvhRows: string[][] = [];
    for (const [k, r] of rows.slice(0, 3).entries()) {
      const out = join(tmp.dir, `side${k}.bvh`);
      execFileSync(cliPath, ['convert', r[2]!, r[1]!, '--start', r[3]!, '--end', r[4]!, '--names', 'cmu-bvh', '--out', out]);
      bvhRows.push([r[0]!, out, '-', '-', '-']);
    }
    // The first skeleton turned by 45 degrees about the vertical (its OFFSETs).
    const c = Math.SQRT1_2;
    const first = bvhRows[0]![1]!;
    writeFileSync(first, readFileSync(first, 'utf8').replace(/^(\s*OFFSET)\s+(\S+)\s+(\S+)\s+(\S+)/gm, (_, head: string, x: string, y: string, z: string) =>
      `${head} ${(c * Number(x) + c * Number(z)).toFixed(6)} ${y} ${(-c * Number(x) + c * Number(z)).toFixed(6)}`));
    const manifest = join(tmp.dir, 'side.tsv');
    writeFileSync(manifest, ['label\tamc\tasf\tstart\tend', ...bvhRows.map((r) => r.join('\t'))].join('\n') + '\n');
    await expect(loadStudy({ manifest, lieshape: ls, pool, methods: ['logsig'] })).rejects.toThrow(/side0\.bvh.*along X or Z.*mirror: false/);
    const plain = await loadStudy({ manifest, lieshape: ls, pool, methods: ['logsig'], mirror: false });
    expect(Math.max(...plain.logsig!.distances.data)).toBeGreaterThan(0.01);
    // The DP (no mirror in the preset) does not need it.
    const dp = await loadStudy({ manifest, lieshape: ls, pool, methods: ['dp'] });
    expect(Math.max(...dp.dp!.distances.data)).toBeGreaterThan(0.1);
  });

  it('whole-file rows (`-` in start and end, or a manifest without those columns) equal the explicit full ranges', async () => {
    // The three smallest AMC files of the subset (whole recordings, not the thesis's windows).
    const small = [...rows].sort((a, b) => readFileSync(a[1]!).length - readFileSync(b[1]!).length).slice(0, 3);
    const frames = small.map((r) => {
      const clip = ls.loadMocapClip({ asf: readFileSync(r[2]!, 'utf8'), asfFile: r[2]!, amc: readFileSync(r[1]!, 'utf8'), amcFile: r[1]! });
      try {
        return clip.info.frames;
      } finally {
        clip.dispose();
      }
    });
    const write = (name: string, header: string, cols: (r: string[], k: number) => string[]) => {
      const path = join(tmp.dir, name);
      writeFileSync(path, [header, ...small.map((r, k) => cols(r, k).join('\t'))].join('\n') + '\n');
      return path;
    };
    const explicit = write('explicit.tsv', 'label\tamc\tasf\tstart\tend', (r, k) => [r[0]!, r[1]!, r[2]!, '0', String(frames[k])]);
    const dashes = write('dashes.tsv', 'label\tamc\tasf\tstart\tend', (r) => [r[0]!, r[1]!, r[2]!, '-', '-']);
    const three = write('three.tsv', 'label\tamc\tasf', (r) => [r[0]!, r[1]!, r[2]!]);
    const entries = ls.parseManifest(readFileSync(three, 'utf8'), { file: 'three.tsv' });
    expect(entries.map((e) => [e.start, e.end])).toEqual(small.map(() => [0, null]));
    expect(ls.parseManifest(readFileSync(dashes, 'utf8')).map((e) => e.end)).toEqual([null, null, null]);
    const ref = await loadStudy({ manifest: explicit, lieshape: ls, pool });
    expect(ref.clips.map((c) => [c.start, c.end])).toEqual(frames.map((f) => [0, f]));
    expect(Math.max(...frames)).toBeGreaterThan(130);  // longer than the thesis's windows
    for (const m of [dashes, three]) {
      const s = await loadStudy({ manifest: m, lieshape: ls, pool });
      expect(s.clips.map((c) => [c.start, c.end])).toEqual(frames.map((f) => [0, f]));
      for (const method of ['dp', 'logsig'] as const) expect(Array.from(s[method]!.distances.data)).toEqual(Array.from(ref[method]!.distances.data));
    }
    // A 3-object study is analysed (PCA components default to min(4, n)): as with 3 given.
    const D = ref.dp!.distances;
    expect(ls.analyze(D.data, D.labels)).toEqual(ls.analyze(D.data, D.labels, { pcaComponents: 3 }));
    expect(() => ls.analyze(D.data, D.labels, { pcaComponents: 4 })).toThrow(/PCA component count 4/);
    // One dash alone is an error naming the line and field.
    const half = write('half.tsv', 'label\tamc\tasf\tstart\tend', (r) => [r[0]!, r[1]!, r[2]!, '-', '50']);
    expect(() => ls.parseManifest(readFileSync(half, 'utf8'), { file: 'half.tsv' })).toThrow(/half\.tsv:2/);
  });

  it('takes File/Blob objects (the browser path) and gives the same matrices', async () => {
    const byFolder = await loadStudy({ manifest, lieshape: ls, pool, methods: ['dp'] });
    const files: Record<string, Blob> = {};
    for (const r of rows) {
      files[r[1]!] = new Blob([readFileSync(r[1]!)]);
      files[r[2]!] = new Blob([readFileSync(r[2]!)]);
    }
    const progress: string[] = [];
    const byBlob = await loadStudy({
      manifest: new Blob([readFileSync(manifest)]),
      files,
      lieshape: ls,
      pool,
      methods: ['dp'],
      onProgress: (p) => progress.push(p.phase),
    });
    expect(Array.from(byBlob.dp!.distances.data)).toEqual(Array.from(byFolder.dp!.distances.data));
    expect(byBlob.logsig).toBeUndefined();
    expect(progress).toContain('load');
    expect(progress).toContain('dp');
  });

  it('File/Blob inputs: a file of the same name in another folder is never taken for the one named; ambiguous paths are refused', async () => {
    const clips = rows.slice(0, 2).map((r, k) => {
      const out = join(tmp.dir, `take${k}.bvh`);
      execFileSync(cliPath, ['convert', r[2]!, r[1]!, '--start', r[3]!, '--end', r[4]!, '--out', out]);
      return readFileSync(out, 'utf8');
    });
    const text = (rel: string[]) => new Blob([['label\tamc\tasf', ...rel.map((p, k) => `c${k}\t${p}\t-`)].join('\n') + '\n']);
    const run = (m: Blob, files: Record<string, string>) => loadStudy({ manifest: m, files, lieshape: ls, pool, methods: ['logsig'] });
    // y/take.bvh is missing: x/take.bvh (another file of that name) was read in its place, distance 0.
    await expect(run(text(['x/take.bvh', 'y/take.bvh']), { 'x/take.bvh': clips[0]! })).rejects.toThrow(
      /manifest\.tsv:3: amc: file not found among the files given: y\/take\.bvh \(x\/take\.bvh has its name in another folder\)/,
    );
    // Two given files end in the manifest's path: refused (the last one was taken).
    await expect(run(text(['x/take.bvh', 'other.bvh']), { 'a/x/take.bvh': clips[0]!, 'b/x/take.bvh': clips[1]!, 'other.bvh': clips[1]! })).rejects.toThrow(
      /2 of the files given can be x\/take\.bvh \(a\/x\/take\.bvh, b\/x\/take\.bvh\)/,
    );
    // Given by name alone (an <input type=file multiple>), a file still matches a path with folders.
    const byName = await run(text(['x/take.bvh', 'y/other.bvh']), { 'take.bvh': clips[0]!, 'other.bvh': clips[1]! });
    const byPath = await run(text(['x/take.bvh', 'y/other.bvh']), { 'data/x/take.bvh': clips[0]!, 'data/y/other.bvh': clips[1]! });
    expect(byName.logsig!.distances.data[1]).toBeGreaterThan(0.1);
    expect(Array.from(byName.logsig!.distances.data)).toEqual(Array.from(byPath.logsig!.distances.data));
  });

  it('names the manifest line of a missing file, rejects unknown options and bad methods', async () => {
    const bad = join(tmp.dir, 'bad.tsv');
    writeFileSync(bad, `label\tamc\tasf\tstart\tend\nA\t${rows[0]![1]}\t${rows[0]![2]}\t0\t50\nB\tnowhere/x.amc\t${rows[0]![2]}\t0\t50\n`);
    const e = await loadStudy({ manifest: bad, lieshape: ls, pool }).catch((x: unknown) => x);
    expect(e).toBeInstanceOf(LieshapeError);
    expect((e as LieshapeError).kind).toBe('ParseError');
    expect((e as LieshapeError).line).toBe(3);
    expect((e as LieshapeError).field).toBe('amc');
    expect((e as Error).message).toMatch(/bad\.tsv:3: amc: file not found: .*nowhere\/x\.amc/);
    await expect(loadStudy({ manifest, lieshape: ls, pool, presets: 'thesis' } as never)).rejects.toThrow(/unknown loadStudy option 'presets'/);
    await expect(loadStudy({ manifest, lieshape: ls, pool, methods: ['dtw'] } as never)).rejects.toThrow(/methods must be/);
    await expect(loadStudy({ manifest, lieshape: ls, pool, preset: 'best' as never })).rejects.toThrow(/unknown preset 'best'/);
    // A frame range beyond the clip names the AMC file.
    writeFileSync(bad, `label\tamc\tasf\tstart\tend\nA\t${rows[0]![1]}\t${rows[0]![2]}\t0\t50\nB\t${rows[1]![1]}\t${rows[1]![2]}\t0\t999999\n`);
    const range = await loadStudy({ manifest: bad, lieshape: ls, pool }).catch((x: unknown) => x);
    expect((range as Error).message).toMatch(/bad\.tsv:3: start\/end: .*\.amc: frames: frame range \[0, 999999\) is not a range of >= 2 frames within \[0, \d+\)/);
    // ... and carries the manifest's file, line and field.
    expect(range).toMatchObject({ kind: 'InvalidArgument', file: bad, line: 3, field: 'start/end' });
    await expect(loadStudy({ manifest, lieshape: ls, pool, onProgress: 3 } as never)).rejects.toThrow(/onProgress must be a function, got 3$/);
  });
});

describe.skipIf(!haveData)('clip curves and the resolution policy', () => {
  it('MocapClip.curve carries its duration: ls.align of two whole clips under the default preset is the CLI distances entry', () => {
    const [r0, r1] = [rows[0]!, rows[2]!];
    const clips = [r0, r1].map((r) => ls.loadMocapClip({ asf: readFileSync(r[2]!, 'utf8'), asfFile: r[2]!, amc: readFileSync(r[1]!, 'utf8'), amcFile: r[1]! }));
    try {
      const [a, b] = clips.map((c) => c.curve({ preset: 'default' }));
      clips.forEach((c, k) => expect([a, b][k]!.seconds).toBe((c.info.frames - 1) / 120));
      const rate = ls.preset('default').dp.align.samplesPerSecond;
      const r = ls.align(a!, b!, { preset: 'default' });
      expect(r.solutionGrid1.length).toBe(Math.max(...[a!, b!].map((c) => Math.round(c.seconds! * rate) + 1)));
      const whole = join(tmp.dir, 'whole2.tsv');
      writeFileSync(whole, `label\tamc\tasf\n${r0[0]}\t${r0[1]}\t${r0[2]}\n${r1[0]}\t${r1[1]}\t${r1[2]}\n`);
      const out = join(tmp.dir, 'whole2.csv');
      execFileSync(cliPath, ['distances', '--manifest', whole, '--method', 'dp', '--quiet', '--out', out]);
      const native = Number(readFileSync(out, 'utf8').trim().split('\n')[1]!.split(',')[2]);
      expect(Math.abs(r.distance - native)).toBeLessThan(1e-9 * native);
    } finally {
      clips.forEach((c) => c.dispose());
    }
  });
});

describe('presets through the options', () => {
  it('the preset is the CLI one: align({preset}) = align with its listed values; overrides apply', () => {
    const info = ls.preset('thesis');
    expect(ls.presets()).toEqual(['default', 'thesis']);
    expect(info.dp.align).toMatchObject({ depth: 10, energy: 'sum-of-norms', thesisQuirks: true, normalization: 'per-factor' });
    expect(info.dp.firstCurveByName).toBe(true);
    const rot = (k: number, s: number) => ls.so3Exp([Math.sin(s + k / 9), 0.3 * Math.cos(k / 7), 0.2 * s]);
    const curve = (s: number) => {
      const R = new Float64Array(30 * 2 * 9);
      for (let k = 0; k < 30; ++k) {
        R.set(rot(k, s), 18 * k);
        R.set(rot(k + 3, s), 18 * k + 9);
      }
      return ls.so3Curve(R, { factors: 2 });
    };
    const a = curve(0.1);
    const b = curve(0.7);
    for (const name of ['default', 'thesis'] as const) {
      const p = ls.preset(name).dp.align;
      expect(ls.align(a, b, { preset: name })).toEqual(ls.align(a, b, { ...p }));
      expect(ls.align(a, b, { preset: name, depth: 3 }).distance).toBe(ls.align(a, b, { ...p, depth: 3 }).distance);
    }
    expect(ls.align(a, b, { preset: 'default' }).distance).not.toBe(ls.align(a, b).distance);
    // The resolution policy's rate is part of the preset: with durations (29 frames at 120 Hz)
    // the listed rate is the one applied, and another rate compares the clips at another count.
    const [ta, tb] = [{ ...curve(0.1), seconds: 29 / 120 }, { ...curve(0.7), seconds: 29 / 120 }];
    for (const name of ['default', 'thesis'] as const) {
      const p = ls.preset(name).dp.align;
      const other = p.samplesPerSecond === 120 ? 60 : 120;
      const r = ls.align(ta, tb, { preset: name });
      expect(r).toEqual(ls.align(ta, tb, { ...p }));
      expect(r.distance).not.toBe(ls.align(ta, tb, { preset: name, samplesPerSecond: other }).distance);
      expect(r.solutionGrid1.length).toBe(Math.round((29 / 120) * p.samplesPerSecond) + 1);
    }
    expect(() => ls.align(a, b, { preset: 'best' as never })).toThrow(/unknown preset 'best'/);
  });
});
