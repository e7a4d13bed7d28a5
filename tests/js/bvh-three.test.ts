// BVH through the package (ls.loadBvhClip) against an independent, well-kept parser: three.js's
// BVHLoader. Both read the same files -- the hand-written and exported seeds of
// fuzz/synthetic_corpus/bvh and, when ../shared is there, CMU clips exported by the native CLI in
// several variants -- and must give the same world joint positions and rotations to 1e-9 relative.
// three.js keeps keyframes in Float32Array by default; the test switches its KeyframeTrack value
// buffers to Float64Array so that the comparison is not limited by float32.
import { execFileSync } from 'node:child_process';
import { existsSync, readdirSync, readFileSync } from 'node:fs';
import { join } from 'node:path';
import { KeyframeTrack, Matrix3, Vector3 } from 'three';
import { BVHLoader } from 'three/examples/jsm/loaders/BVHLoader.js';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';

import { createLieshape, type Lieshape, LieshapeError } from '../../dist/index.js';
import { repoRoot, requireCli, tempDir } from './helpers.js';

const shared = process.env.LIESHAPE_SHARED_DIR ?? join(repoRoot, '../shared');
const cmu = join(shared, 'data/cmu');
const haveData = existsSync(join(cmu, 'subjects/16/16.asf'));
if (!haveData && process.env.LIESHAPE_REQUIRE_DATA === '1') throw new Error(`LIESHAPE_REQUIRE_DATA=1 but ${cmu} is missing`);

let ls: Lieshape;
let tmp: ReturnType<typeof tempDir>;
beforeAll(async () => {
  ls = await createLieshape();
  tmp = tempDir();
});
afterAll(() => tmp?.cleanup());

interface Poses {
  frames: number;
  joints: number;
  positions: Float64Array; // frames x joints x 3
  rotations: Float64Array; // frames x joints x 9 (row-major)
}

function threePoses(text: string): Poses {
  const proto = KeyframeTrack.prototype as unknown as { ValueBufferType: unknown };
  const saved = proto.ValueBufferType;
  proto.ValueBufferType = Float64Array;
  try {
    const { skeleton, clip } = new BVHLoader().parse(text);
    const joints = skeleton.bones.filter((b) => b.name !== 'ENDSITE');
    expect(clip.tracks.length).toBe(2 * joints.length);
    const frames = clip.tracks[0]!.times.length;
    const positions = new Float64Array(frames * joints.length * 3);
    const rotations = new Float64Array(frames * joints.length * 9);
    const p = new Vector3();
    const m = new Matrix3();
    for (let f = 0; f < frames; ++f) {
      joints.forEach((b, k) => {
        b.position.fromArray(clip.tracks[2 * k]!.values, 3 * f);
        b.quaternion.fromArray(clip.tracks[2 * k + 1]!.values, 4 * f);
      });
      skeleton.bones[0]!.updateMatrixWorld(true);
      joints.forEach((b, k) => {
        p.setFromMatrixPosition(b.matrixWorld);
        p.toArray(positions, (f * joints.length + k) * 3);
        m.setFromMatrix4(b.matrixWorld).transpose(); // three's elements are column-major
        rotations.set(m.elements, (f * joints.length + k) * 9);
      });
    }
    return { frames, joints: joints.length, positions, rotations };
  } finally {
    proto.ValueBufferType = saved;
  }
}

function lieshapePoses(text: string, file: string): Poses {
  using clip = ls.loadBvhClip({ bvh: text, bvhFile: file });
  const names = clip.info.skeleton.bones;
  const c = clip.curve({ kind: 'poses', joints: names, lengthScale: 1 });
  return { frames: clip.frames, joints: names.length, positions: c.translations!, rotations: c.rotations };
}

function expectSamePoses(text: string, file: string): void {
  const a = threePoses(text);
  const b = lieshapePoses(text, file);
  expect(b.frames).toBe(a.frames);
  expect(b.joints).toBe(a.joints);
  let scale = 0;
  for (const v of a.positions) scale = Math.max(scale, Math.abs(v));
  let pos = 0;
  let rot = 0;
  for (let i = 0; i < a.positions.length; ++i) pos = Math.max(pos, Math.abs(a.positions[i]! - b.positions[i]!));
  for (let i = 0; i < a.rotations.length; ++i) rot = Math.max(rot, Math.abs(a.rotations[i]! - b.rotations[i]!));
  expect(pos / Math.max(scale, 1e-300), `${file}: positions`).toBeLessThan(1e-9);
  expect(rot, `${file}: rotations`).toBeLessThan(1e-9);
}

const seeds = join(repoRoot, 'fuzz/synthetic_corpus/bvh');

describe('BVH: lieshape vs three.js BVHLoader', () => {
  it.each(readdirSync(seeds).filter((f) => f.endsWith('.bvh')))('seed %s gives the same poses', (f) => {
    expectSamePoses(readFileSync(join(seeds, f), 'utf8'), f);
  });

  it('a malformed BVH is a ParseError naming file, line and field, and the module stays usable', () => {
    const good = readFileSync(join(seeds, 'two_joints.bvh'), 'utf8');
    const bad = good.replace('CHANNELS 3 Xrotation', 'CHANNELS 2 Xrotation');
    try {
      ls.loadBvhClip({ bvh: bad, bvhFile: 'bad.bvh' });
      expect.unreachable();
    } catch (e) {
      expect(e).toBeInstanceOf(LieshapeError);
      expect((e as Error).message).toMatch(/^bad\.bvh:9: mixamorig:Left Leg CHANNELS: says 2 channels but lists 3/);
    }
    using clip = ls.loadBvhClip({ bvh: good, bvhFile: 'two_joints.bvh' });
    expect(clip.info.frameRate).toBeCloseTo(25, 12);
    expect(clip.jointPositions().length).toBe(2 * 2 * 6);
  });

  // A Z-up file whose joint names only a mapping file knows: its world axes are read from the
  // mapped joints (cpp/mocap/bvh_axes.hpp), so the map is given at load. The Z-up file is the
  // Y-up one turned by Rx(90): offsets (x, y, z) -> (x, -z, y); a Y rotation becomes a Z rotation,
  // a Z rotation a Y rotation of the opposite angle.
  it('loadBvhClip({ jointMap }) reads a Z-up file of unknown joint names upright; a curve map that disagrees is refused', () => {
    const bvh = (up: 'y' | 'z') => {
      const o = (x: number, y: number, z: number) => (up === 'y' ? `${x} ${y} ${z}` : `${x} ${-z} ${y}`);
      const rot = up === 'y' ? 'Zrotation Xrotation Yrotation' : 'Yrotation Xrotation Zrotation';
      const pos = up === 'y' ? 'Xposition Yposition Zposition' : 'Xposition Zposition Yposition';
      const joint = (name: string, x: number, y: number, z: number, end: [number, number, number]) =>
        `JOINT ${name}\n{\nOFFSET ${o(x, y, z)}\nCHANNELS 3 ${rot}\nEnd Site\n{\nOFFSET ${o(...end)}\n}\n}\n`;
      let text = `HIERARCHY\nROOT pelvis\n{\nOFFSET ${o(0, 90, 0)}\nCHANNELS 6 ${pos} ${rot}\n` +
        joint('spine', 0, 10, 0, [0, 50, 0]) + joint('legL', 10, 0, 0, [0, -45, 0]) + joint('legR', -10, 0, 0, [0, -45, 0]) +
        '}\nMOTION\nFrames: 5\nFrame Time: 0.0333333\n';
      for (let f = 0; f < 5; ++f) {
        // (position x y z, then z x y angles) per joint, in Y-up terms
        const p = [f, 90 + f / 2, 2 * f];
        const angles = [0, 1, 2, 3].map((j) => [5 * f + j, 3 * f - j, 7 * j - 2 * f]);
        const line = [...(up === 'y' ? p : [p[0]!, p[1]!, -p[2]!])]; // X, Z = y, Y = -z
        for (const [z, x, y] of angles) line.push(...(up === 'y' ? [z!, x!, y!] : [-z!, x!, y!]));
        text += line.join(' ') + '\n';
      }
      return text;
    };
    const map = 'root\tpelvis\nhead\tspine\nlfemur\tlegL\nrfemur\tlegR\n';
    using yUp = ls.loadBvhClip({ bvh: bvh('y'), bvhFile: 'y.bvh', jointMap: map });
    using zUp = ls.loadBvhClip({ bvh: bvh('z'), bvhFile: 'z.bvh', jointMap: map });
    using zAsIs = ls.loadBvhClip({ bvh: bvh('z'), bvhFile: 'z.bvh' });
    const maxDiff = (a: ArrayLike<number>, b: ArrayLike<number>) => {
      let m = 0;
      for (let i = 0; i < a.length; ++i) m = Math.max(m, Math.abs(a[i]! - b[i]!));
      return m;
    };
    const a = yUp.curve({ joints: ['lfemur', 'rfemur'], jointMap: map });
    expect(maxDiff(a.rotations, zUp.curve({ joints: ['lfemur', 'rfemur'], jointMap: map }).rotations)).toBeLessThan(1e-12);
    expect(maxDiff(yUp.jointPositions(), zUp.jointPositions())).toBeLessThan(1e-9);
    // Loaded without the map, nothing told its axes: it stays Z up, and a curve asked for with the
    // map (which would read them otherwise) is refused rather than computed in the wrong axes.
    expect(maxDiff(a.rotations, zAsIs.curve({ kind: 'rotations' }).rotations.subarray(9, 9 + a.rotations.length))).toBeGreaterThan(0.01);
    expect(() => zAsIs.curve({ joints: ['lfemur', 'rfemur'], jointMap: map })).toThrow(
      /z\.bvh: with this joint map the file's world axes read differently .* loadBvhClip\(\{ bvh, bvhFile, jointMap \}\)/,
    );
    expect(zAsIs.curve({ kind: 'rotations' }).factors).toBe(4); // the clip stays usable
    expect(() => ls.loadBvhClip({ bvh: bvh('z'), jointMap: 3 } as never)).toThrow(/jointMap must be the text of a mapping file \(a string\), got 3$/);
    // An empty map is refused rather than read as no map (a file that failed to load).
    expect(() => ls.loadBvhClip({ bvh: bvh('z'), jointMap: '' })).toThrow(/jointMap is empty/);
  });
});

describe.skipIf(!haveData)('BVH: CMU clips exported by lieshape convert (../shared)', () => {
  const asf = join(cmu, 'subjects/16/16.asf');
  const amc = join(cmu, 'subjects/16/16_15.amc');
  const variants: [string, string[]][] = [
    ['asf names ZYX', []],
    ['mixamo ZXY', ['--names', 'mixamo', '--order', 'ZXY']],
    ['cmu-bvh YXZ, 6 channels, extra root, CRLF', ['--names', 'cmu-bvh', '--order', 'YXZ', '--six-channels', '--extra-root', 'Reference', '--crlf']],
    ['30 Hz', ['--frame-step', '4']],
  ];
  it.each(variants)('%s: same poses as three.js, and the same curves as the AMC', (name, flags) => {
    const out = join(tmp.dir, `${name.replace(/\W+/g, '_')}.bvh`);
    execFileSync(requireCli(), ['convert', asf, amc, '--end', '400', ...flags, '--out', out]);
    const text = readFileSync(out, 'utf8');
    expectSamePoses(text, out);
    // The rotation curve of the thesis's 21 joints equals the AMC's (mapping by name).
    using bvh = ls.loadBvhClip({ bvh: text, bvhFile: out });
    using ref = ls.loadMocapClip({ asf: readFileSync(asf, 'utf8'), asfFile: asf, amc: readFileSync(amc, 'utf8'), amcFile: amc });
    const step = flags.includes('--frame-step') ? 4 : 1;
    const a = ref.curve({ joints: 'thesis', start: 0, end: 400 });
    const b = bvh.curve({ joints: 'thesis' });
    expect(b.factors).toBe(21);
    let d = 0;
    for (let s = 0; s < bvh.frames; ++s)
      for (let i = 0; i < 21 * 9; ++i) d = Math.max(d, Math.abs(a.rotations[s * step * 21 * 9 + i]! - b.rotations[s * 21 * 9 + i]!));
    expect(d).toBeLessThan(1e-9);
    if (step === 1) {
      // The default preset's study curve (joints through the mapping, unit length) too.
      const pa = ref.curve({ preset: 'default', start: 0, end: 400 });
      const pb = bvh.curve({ preset: 'default' });
      expect(pb.factors).toBe(pa.factors);
      let e = 0;
      for (let i = 0; i < pa.rotations.length; ++i) e = Math.max(e, Math.abs(pa.rotations[i]! - pb.rotations[i]!));
      for (let i = 0; i < pa.grid.length; ++i) e = Math.max(e, Math.abs(pa.grid[i]! - pb.grid[i]!));
      expect(e).toBeLessThan(1e-9);
    }
    const auto = bvh.jointMapping().joints.find((j) => j.canonical === 'ltibia')?.joint;
    expect(auto).toMatch(/ltibia|LeftLeg/);
    // A mapping file overrides it (options object, as MocapClip.curve takes jointMap); a typo or a
    // bare string is refused with a message naming the option.
    // ("-": not in this skeleton.)
    const without = bvh.jointMapping({ jointMap: 'ltibia\t-\n' }).joints.find((j) => j.canonical === 'ltibia');
    expect(without?.joint ?? '').not.toBe(auto);
    expect(() => bvh.jointMapping({ jointmap: '' } as never)).toThrow(/unknown joint mapping option 'jointmap' \(did you mean 'jointMap'\?\)/);
    expect(() => bvh.jointMapping('ltibia\tx' as never)).toThrow(/joint mapping options must be an object, got the string 'ltibia\tx'$/);
  });
});
