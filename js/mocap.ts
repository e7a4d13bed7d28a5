/**
 * Motion capture: Acclaim ASF/AMC parsing, forward kinematics for skeleton playback, and the
 * curves of a motion (a study preset's curve, or SO(3)^n joint rotations, the thesis's SO(3)^23,
 * SE(3)^n joint poses). Start from {@link Lieshape.loadMocapClip}.
 *
 * @example
 * ```ts
 * const ls = await createLieshape();
 * using clip = ls.loadMocapClip({ asf: asfText, asfFile: '16.asf', amc: amcText, amcFile: '16_05.amc' });
 * const curve = clip.curve({ preset: 'default', start: 90, end: 220 });
 * using bvh = ls.loadBvhClip({ bvh: bvhText, bvhFile: 'walk.bvh' }); // any skeleton (Mixamo, LAFAN1, CMU BVH, ...)
 * const same = bvh.curve({ joints: 'thesis', start: 0, end: 130 });      // joints found by the mapping
 * ```
 * @module
 */
import { checked, describeValue, invalid, LieshapeError } from './errors.js';
import type { Curve } from './curve.js';
import { checkOptions, type PresetName } from './options.js';
import { presetInfo } from './preset.js';
import type { RawModule } from './raw.js';
import { bindMethods, checkConstruct, checkOwnerLive, CONSTRUCT } from './handles.js';

/** A parsed skeleton (ASF), as plain data. */
export interface SkeletonInfo {
  name: string;
  units: { mass: number; length: number; angle: 'deg' | 'rad' };
  /** Bone names; bones[0] is the root. */
  bones: string[];
  /** Parent index of each bone (-1 for the root). */
  parents: Int32Array;
  /** Each bone's dofs in AMC value order ("rx", "ty", "l", ...). */
  dofs: string[][];
  /** Metres per file length unit under the CMU reading of `:units length` (0.0254 / length). */
  metersPerUnit: number;
}

/** What {@link Lieshape.loadMocapClip} reports about a clip ({@link MocapClip.info}). */
export interface ClipInfo {
  skeleton: SkeletonInfo;
  /** Number of frames (frame indices are zero-based). */
  frames: number;
  /** The file's number of its first frame (CMU: 1). */
  firstFrameNumber: number;
  fullySpecified: boolean;
  /** Frames per second when the file states it (BVH `Frame Time`); 0 for AMC (CMU records at 120). */
  frameRate: number;
  /**
   * Loaded with a `jointMap`: whether the map applies to this skeleton (it renames one of its
   * joints), as a study applies maps (`lieshape distances --joint-map`).
   */
  jointMapApplies?: boolean;
}

/** One mapped joint: which joint of the skeleton plays which canonical (CMU ASF) joint. */
export interface JointMappingEntry {
  canonical: string;
  joint: string;
  /** 'CMU ASF', 'CMU BVH', 'Mixamo', 'LAFAN1', 'matched by name', 'structure' or 'file'. */
  how: string;
}

/** The joint mapping of a clip's skeleton (cpp/mocap/joint_mapping.hpp). */
export interface JointMapping {
  /** Printable table `canonical joint how`, plus the unmapped joints; editable as a mapping file. */
  table: string;
  joints: JointMappingEntry[];
}

/** One manifest row (`label amc asf start end`, zero-based end-exclusive frame range; whole files: `-` in start and end, or no such columns). */
export interface ManifestEntry {
  label: string;
  /** The AMC path as written, relative to the manifest's folder. */
  amc: string;
  /** The ASF path as written, relative to the manifest's folder. */
  asf: string;
  /** Zero-based first frame (0 for a whole file). */
  start: number;
  /** End-exclusive frame; `null` for a whole file (`-` in start and end, or a manifest without those columns). */
  end: number | null;
  /** 1-based line in the manifest. */
  line: number;
  /** The AMC file name without folders. */
  name: string;
}

/** Zero-based, end-exclusive frame range; default: the whole clip. */
export interface FrameRangeOptions {
  start?: number;
  /** End-exclusive frame; absent or `null` (a whole-file manifest row's `end`): the clip's last frame + 1. */
  end?: number | null;
}

/** The options with a `null` end left out (the core reads an absent end as the clip's end). */
function rangeOptions(o: Record<string, unknown>): Record<string, unknown> {
  if (o['end'] === null) delete o['end'];
  return o;
}

/**
 * A hand-built curve kind (the CLI's `--curves`): 'rotations' = local joint rotations C M C^-1 in
 * SO(3)^n; 'thesis' = the thesis code's SO(3)^23; 'poses' = SE(3)^n joint poses from forward
 * kinematics.
 */
export type CurveKind = 'rotations' | 'thesis' | 'poses';

/** The method a study preset's curve is for (presets may build different curves for each). */
export type StudyMethod = 'dp' | 'logsig';

/**
 * Which curve of a motion: either a study preset's (`preset` + `method`, exactly the curve
 * `lieshape distances --preset P --method M` compares), or a hand-built one (`kind`, `joints`,
 * `unitLength`, `lengthScale`). Default: `{ kind: 'rotations' }` over every rotating bone.
 */
export interface MotionCurveOptions extends FrameRangeOptions {
  /**
   * A study preset; fixes the curve, so `kind`, `unitLength` and `lengthScale` cannot be given
   * with it. `joints` may: some of the preset's joints (`preset(name).dp.joints`), kept in its order,
   * for skeletons that lack the others (what `lieshape distances --joints available` does).
   */
  preset?: PresetName;
  /** With `preset`: the DP's curve (default) or the log-signature's. */
  method?: StudyMethod;
  /** Default 'rotations'. */
  kind?: CurveKind;
  /** For 'poses': metres per file unit (default: the CMU reading, 0.0254 / `:units length`). */
  lengthScale?: number;
  /**
   * For 'rotations' and 'poses': 'thesis' (the thesis's 21 joints) or canonical (CMU ASF) names,
   * found in any skeleton through its joint mapping (default: every rotating joint of this skeleton).
   */
  joints?: 'thesis' | string[];
  /**
   * Text of a mapping file (lines `canonical<TAB>joint name`) overriding the automatic joint
   * mapping (also with `preset`).
   */
  jointMap?: string;
  /** Rescale the curve to unit SRVT length (per joint, Euclidean), as the default DP preset does. */
  unitLength?: boolean;
  /**
   * The curve of the mirrored clip (left <-> right; the curves `lieshape distances --mirror`
   * compares with). Give the curves of both to {@link Lieshape.curveSet}'s `mirrored` or a pool
   * run's for mirror-invariant distances. Needs the joints by name: a preset, kind 'thesis' or
   * `joints`.
   */
  mirrored?: boolean;
}

/** The texts of a skeleton (ASF) and a motion (AMC) with the file names used in error messages. */
export interface MocapTexts {
  asf: string;
  amc: string;
  /** Default 'skeleton.asf'. */
  asfFile?: string;
  /** Default 'motion.amc'. */
  amcFile?: string;
}

export interface JointPositionOptions extends FrameRangeOptions {
  /** Every stride-th frame (default 1). */
  stride?: number;
  /** Multiplies positions (default: metres under the CMU reading). */
  lengthScale?: number;
}

const CURVE_OPTIONS = ['start', 'end', 'preset', 'method', 'kind', 'lengthScale', 'joints', 'jointMap', 'unitLength', 'mirrored'] as const;
const SEARCH_CURVE_OPTIONS = ['start', 'end', 'preset', 'method', 'jointMap', 'mirrored'] as const satisfies readonly (keyof SearchCurveOptions)[];

/** Options of {@link MocapClip.searchCurve}. */
export interface SearchCurveOptions extends FrameRangeOptions {
  /** Default 'default'. */
  preset?: PresetName;
  /** The DP's curve (default) or the log-signature's. */
  method?: StudyMethod;
  /** As for {@link MotionCurveOptions.jointMap}. */
  jointMap?: string;
  /** As for {@link MotionCurveOptions.mirrored}. */
  mirrored?: boolean;
}
const JOINT_OPTIONS = ['start', 'end', 'stride', 'lengthScale'] as const;

interface RawMocapClip {
  load(asf: string, asfFile: string, amc: string, amcFile: string): ClipInfo | undefined;
  jointPositions(options: object): Float32Array | undefined;
  curve(options: object): Curve | undefined;
  delete(): void;
}

type MocapRaw = RawModule & {
  MocapClip: new () => RawMocapClip;
  mocapClipLoadBvh(clip: RawMocapClip, text: string, file: string, jointMap: string): ClipInfo | undefined;
  mocapClipJointMapping(clip: RawMocapClip, mapText: string): JointMapping | undefined;
  parseAsf(text: string, file: string): SkeletonInfo | undefined;
  parseManifest(text: string, file: string): ManifestEntry[] | undefined;
  mirrorJointName(name: string): string | undefined;
  commonJoints(jointLists: readonly (readonly string[])[], wanted: readonly string[], mirror: boolean): string[] | undefined;
};

function mocapRaw(raw: RawModule): MocapRaw {
  if (typeof raw['parseAsf'] !== 'function') throw new LieshapeError('InvalidArgument', 'this lieshape build has no motion-capture bindings');
  return raw as MocapRaw;
}

/**
 * A `jointMap` option: undefined (no map) or the non-empty text of a mapping file. An empty
 * string is refused rather than read as no map (a file that failed to load, say). @internal
 */
export function jointMapText(v: unknown): string | undefined {
  if (v === undefined) return undefined;
  if (typeof v !== 'string') invalid(`jointMap must be the text of a mapping file (a string), got ${describeValue(v)}`);
  if (v.trim() === '') invalid('jointMap is empty: give the text of a mapping file (lines canonical<TAB>joint name), or leave the option out');
  return v;
}

function text(v: unknown, what: string): string {
  if (typeof v !== 'string') invalid(`${what} must be a string, got ${describeValue(v)}`);
  return v;
}

/** A skeleton and one motion parsed in wasm. Holds wasm memory until {@link MocapClip.dispose}. */
export class MocapClip {
  #raw: RawModule;
  #clip: RawMocapClip | null;
  #info: ClipInfo;

  /** Made by {@link Lieshape.loadMocapClip} / {@link Lieshape.loadBvhClip}; plain JS `new MocapClip()` throws. */
  private constructor(token: typeof CONSTRUCT, raw: RawModule, clip: RawMocapClip, info: ClipInfo) {
    checkConstruct(token, 'MocapClip', 'ls.loadMocapClip({ asf, amc }) or ls.loadBvhClip({ bvh })');
    this.#raw = raw;
    this.#clip = clip;
    this.#info = info;
    bindMethods(this);
  }

  /** @internal */
  static create(raw: RawModule, clip: RawMocapClip, info: ClipInfo): MocapClip {
    return new MocapClip(CONSTRUCT, raw, clip, info);
  }

  #live(): RawMocapClip {
    if (this.#clip === null) throw new LieshapeError('InvalidArgument', 'this MocapClip has been disposed');
    checkOwnerLive(this.#raw, 'MocapClip');
    return this.#clip;
  }

  /** Skeleton, frame count, ... (throws once disposed, like every other use). */
  get info(): ClipInfo {
    this.#live();
    return this.#info;
  }

  /** Number of frames. */
  get frames(): number {
    return this.info.frames;
  }

  /**
   * Bone start and end points (forward kinematics) for frames [start, end): a Float32Array of
   * frames x bones x 6 (start xyz, end xyz), metres by default, CMU global frame (Y up).
   */
  jointPositions(options: JointPositionOptions = {}): Float32Array {
    return checked(this.#raw, this.#live().jointPositions(rangeOptions(checkOptions(options, JOINT_OPTIONS, 'joint position option'))));
  }

  /**
   * The motion's curve on a frame range (one sample per frame, uniform grid), with its duration
   * `seconds` = (frames - 1) / frame rate (120 for AMC), which the resolution policy reads.
   */
  curve(options: MotionCurveOptions = {}): Curve {
    const o = checkOptions(options, CURVE_OPTIONS, 'motion curve option') as MotionCurveOptions;
    jointMapText(o.jointMap);
    const c = checked(this.#raw, this.#live().curve(rangeOptions(o as Record<string, unknown>)));
    const rescaled = o.preset !== undefined ? presetInfo(this.#raw, o.preset)[o.method ?? 'dp']?.unitLength === true : o.unitLength === true;
    return rescaled ? { ...c, unitLength: true } : c;
  }

  /**
   * The curve a subsequence search ({@link Lieshape.searchSubsequence}) takes for a study preset:
   * the preset's curve before its unit-length rescaling, which the search applies to the query and
   * to each window on its own (`searchSubsequence(q, r, { preset })` takes its `unitLength` from
   * the preset). A window of a curve rescaled as a whole is not the window rescaled: an exact copy
   * would be found at a distance of 0.01-0.6 instead of 0.
   */
  searchCurve(options: SearchCurveOptions = {}): Curve {
    const o = checkOptions(options, SEARCH_CURVE_OPTIONS, 'search curve option') as SearchCurveOptions;
    if (o.method !== undefined && o.method !== 'dp' && o.method !== 'logsig') invalid(`unknown method '${String(o.method)}' (dp or logsig)`);
    const p = presetInfo(this.#raw, o.preset ?? 'default')[o.method ?? 'dp'];
    const { preset: _preset, method: _method, ...rest } = o;
    return this.curve({ ...rest, kind: p.curves, ...(p.joints.length > 0 ? { joints: p.joints } : {}) });
  }

  /**
   * Which joint of this clip's skeleton plays which canonical (CMU ASF) joint, as the curves with
   * `joints` use it. `options.jointMap` is the text of a mapping file (lines
   * `canonical<TAB>joint name`) that overrides it, as in {@link MocapClip.curve}.
   */
  jointMapping(options: { jointMap?: string } = {}): JointMapping {
    const o = checkOptions(options, ['jointMap'], 'joint mapping option');
    const raw = this.#raw as ReturnType<typeof mocapRaw>;
    if (typeof raw.mocapClipJointMapping !== 'function')
      throw new LieshapeError('InvalidArgument', 'this lieshape build has no joint mapping support');
    return checked(this.#raw, raw.mocapClipJointMapping(this.#live(), jointMapText(o.jointMap) ?? ''));
  }

  /** Frees the wasm memory. Idempotent. */
  dispose(): void {
    this.#clip?.delete();
    this.#clip = null;
  }

  [Symbol.dispose](): void {
    this.dispose();
  }
}

/** Parses an ASF skeleton and an AMC motion. @internal */
export function loadMocapClip(raw: RawModule, texts: MocapTexts): MocapClip {
  const m = mocapRaw(raw);
  const t = checkOptions(texts, ['asf', 'amc', 'asfFile', 'amcFile'], 'clip field') as Partial<Record<keyof MocapTexts, unknown>>;
  const clip = new m.MocapClip();
  try {
    const asfFile = t.asfFile === undefined ? 'skeleton.asf' : text(t.asfFile, 'asfFile');
    const amcFile = t.amcFile === undefined ? 'motion.amc' : text(t.amcFile, 'amcFile');
    const info = checked(m, clip.load(text(t.asf, 'asf (the ASF text)'), asfFile, text(t.amc, 'amc (the AMC text)'), amcFile));
    return MocapClip.create(m, clip, info);
  } catch (e) {
    clip.delete();
    throw e;
  }
}

/** The text of a BVH file with its file name used in error messages. */
export interface BvhText {
  bvh: string;
  /** Default 'motion.bvh'. */
  bvhFile?: string;
  /**
   * The text of a joint mapping file (as for {@link MotionCurveOptions.jointMap}) for a file whose
   * joint names only the map knows: the file's world axes (Y up or Z up, which way it faces) are
   * found from the mapped joints' rest pose, so the map is needed here, at load. Curves asked
   * for with a map that would read the axes differently are refused.
   */
  jointMap?: string;
}

/** Parses a BVH file. @internal */
export function loadBvhClip(raw: RawModule, texts: BvhText): MocapClip {
  const m = mocapRaw(raw);
  if (typeof m.mocapClipLoadBvh !== 'function') throw new LieshapeError('InvalidArgument', 'this lieshape build has no BVH support');
  const t = checkOptions(texts, ['bvh', 'bvhFile', 'jointMap'], 'BVH clip field') as Partial<Record<keyof BvhText, unknown>>;
  const clip = new m.MocapClip();
  try {
    const bvhFile = t.bvhFile === undefined ? 'motion.bvh' : text(t.bvhFile, 'bvhFile');
    const jointMap = jointMapText(t.jointMap) ?? '';
    const info = checked(m, m.mocapClipLoadBvh(clip, text(t.bvh, 'bvh (the BVH text)'), bvhFile, jointMap));
    return MocapClip.create(m, clip, info);
  } catch (e) {
    clip.delete();
    throw e;
  }
}

/** Parses an ASF skeleton alone. @internal */
export function parseAsf(raw: RawModule, asfText: string, file: string): SkeletonInfo {
  const m = mocapRaw(raw);
  return checked(m, m.parseAsf(text(asfText, 'the ASF text'), text(file, 'file')));
}

/** The mirror partner of a canonical joint name. @internal */
export function mirrorJointName(raw: RawModule, name: string): string {
  const m = mocapRaw(raw);
  return checked(m, m.mirrorJointName(text(name, 'name')));
}

/** The joints of `wanted` every list holds (mocap/common_joints.hpp). @internal */
export function commonJoints(raw: RawModule, jointLists: readonly (readonly string[])[], wanted: readonly string[], mirror: boolean): string[] {
  const m = mocapRaw(raw);
  return checked(m, m.commonJoints(jointLists, wanted, mirror));
}

/** Parses a motion manifest TSV. @internal */
export function parseManifest(raw: RawModule, manifestText: string, file: string): ManifestEntry[] {
  const m = mocapRaw(raw);
  return checked(m, m.parseManifest(text(manifestText, 'the manifest text'), text(file, 'file')));
}
