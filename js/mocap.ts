/**
 * Motion capture (cpp/mocap/): Acclaim ASF/AMC parsing, forward kinematics for skeleton playback,
 * and the curves of a motion (default SO(3)^n, the thesis preset SO(3)^23, SE(3)^n poses).
 * Bindings: wasm/bind_mocap.cpp.
 *
 * @example
 * ```ts
 * const ls = await createLieshape();
 * using clip = loadMocapClip(ls, asfText, '16.asf', amcText, '16_05.amc');
 * const curve = clip.curve({ preset: 'thesis', start: 90, end: 220 });
 * using bvh = loadBvhClip(ls, bvhText, 'walk.bvh');       // any skeleton (Mixamo, LAFAN1, CMU BVH, ...)
 * const same = bvh.curve({ joints: 'thesis', start: 0, end: 130 });  // joints found by the mapping
 * ```
 * @module
 */
import { checked, invalid, LieshapeError } from './errors.js';
import { checkOptions } from './options.js';
import type { Curve } from './curve.js';
import type { Lieshape } from './lieshape.js';
import type { RawModule } from './raw.js';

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

/** What {@link MocapClip.load} reports. */
export interface ClipInfo {
  skeleton: SkeletonInfo;
  /** Number of frames (frame indices are zero-based). */
  frames: number;
  /** The file's number of its first frame (CMU: 1). */
  firstFrameNumber: number;
  fullySpecified: boolean;
  /** Frames per second when the file states it (BVH `Frame Time`); 0 for AMC (CMU records at 120). */
  frameRate: number;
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

/** One manifest row (`label amc asf start end`, zero-based end-exclusive frame range). */
export interface ManifestEntry {
  label: string;
  amc: string;
  asf: string;
  start: number;
  end: number;
  /** 1-based line in the manifest. */
  line: number;
  /** The AMC file name without folders. */
  name: string;
}

/** Zero-based, end-exclusive frame range; default: the whole clip. */
export interface FrameRangeOptions {
  start?: number;
  end?: number;
}

/** Which curve a motion becomes (see cpp/mocap/motion_curve.hpp). */
export type CurvePreset = 'default' | 'thesis' | 'se3';

export interface MotionCurveOptions extends FrameRangeOptions {
  /** 'default': local joint rotations in SO(3)^n; 'thesis': the thesis's SO(3)^23; 'se3': joint poses. */
  preset?: CurvePreset;
  /** For 'se3': metres per file unit (default: the CMU reading). */
  lengthScale?: number;
  /**
   * For 'default' and 'se3': the joints, 'thesis' (its 21) or canonical (CMU ASF) names, found in
   * any skeleton through its joint mapping (default: every rotating joint of this skeleton).
   */
  joints?: 'thesis' | string[];
  /** Text of a mapping file (lines `canonical<TAB>joint name`) overriding the automatic mapping. */
  jointMap?: string;
  /** Rescale the curve to unit SRVT length (srvt/unit_length.hpp), as the CLI's default DP preset does. */
  unitLength?: boolean;
}

export interface JointPositionOptions extends FrameRangeOptions {
  /** Every stride-th frame (default 1). */
  stride?: number;
  /** Multiplies positions (default: metres under the CMU reading). */
  lengthScale?: number;
}

const MOTION_CURVE_OPTION_NAMES: readonly (keyof MotionCurveOptions)[] = ['start', 'end', 'preset', 'lengthScale', 'joints', 'unitLength'];
const JOINT_POSITION_OPTION_NAMES: readonly (keyof JointPositionOptions)[] = ['start', 'end', 'stride', 'lengthScale'];

interface RawMocapClip {
  load(asf: string, asfFile: string, amc: string, amcFile: string): ClipInfo | undefined;
  jointPositions(options: object): Float32Array | undefined;
  curve(options: object): Curve | undefined;
  delete(): void;
}

function mocapRaw(ls: Lieshape): RawModule & {
  MocapClip: new () => RawMocapClip;
  mocapClipLoadBvh(clip: RawMocapClip, text: string, file: string): ClipInfo | undefined;
  mocapClipJointMapping(clip: RawMocapClip, mapText: string): JointMapping | undefined;
  parseAsf(text: string, file: string): SkeletonInfo | undefined;
  parseManifest(text: string, file: string): ManifestEntry[] | undefined;
} {
  const raw = ls.raw;
  if (typeof raw['parseAsf'] !== 'function')
    throw new LieshapeError('InvalidArgument', 'this lieshape build has no motion-capture bindings (wasm/bind_mocap.cpp)');
  return raw as never;
}

function text(v: unknown, what: string): string {
  if (typeof v !== 'string') invalid(`${what} must be a string`);
  return v;
}

/** A skeleton and one motion parsed in wasm. Holds wasm memory until {@link MocapClip.dispose}. */
export class MocapClip {
  #raw: RawModule;
  #clip: RawMocapClip | null;
  /** Skeleton, frame count, ... */
  readonly info: ClipInfo;

  /** @internal */
  constructor(raw: RawModule, clip: RawMocapClip, info: ClipInfo) {
    this.#raw = raw;
    this.#clip = clip;
    this.info = info;
  }

  #live(): RawMocapClip {
    if (this.#clip === null) throw new LieshapeError('InvalidArgument', 'this MocapClip has been disposed');
    return this.#clip;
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
    checkOptions(options, JOINT_POSITION_OPTION_NAMES, 'joint position option');
    return checked(this.#raw, this.#live().jointPositions(options));
  }

  /** The motion's curve on a frame range (one sample per frame, uniform grid). */
  curve(options: MotionCurveOptions = {}): Curve {
    checkOptions(options, MOTION_CURVE_OPTION_NAMES, 'curve option');
    return checked(this.#raw, this.#live().curve(options));
  }

  /**
   * Which joint of this clip's skeleton plays which canonical (CMU ASF) joint, as the curves with
   * `joints` use it; `jointMap` is the text of a mapping file that overrides it.
   */
  jointMapping(jointMap = ''): JointMapping {
    const raw = this.#raw as ReturnType<typeof mocapRaw>;
    if (typeof raw.mocapClipJointMapping !== 'function')
      throw new LieshapeError('InvalidArgument', 'this lieshape build has no BVH bindings (wasm/bind_bvh.cpp)');
    return checked(this.#raw, raw.mocapClipJointMapping(this.#live(), text(jointMap, 'jointMap')));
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

/**
 * Parses an ASF skeleton and an AMC motion (file names appear in error messages, which name the
 * line and field: a LieshapeError of kind 'ParseError' with `file`, `line`, `field`).
 */
export function loadMocapClip(ls: Lieshape, asfText: string, asfFile: string, amcText: string, amcFile: string): MocapClip {
  const raw = mocapRaw(ls);
  const clip = new raw.MocapClip();
  try {
    const info = checked(raw, clip.load(text(asfText, 'asfText'), text(asfFile, 'asfFile'), text(amcText, 'amcText'), text(amcFile, 'amcFile')));
    return new MocapClip(raw, clip, info);
  } catch (e) {
    clip.delete();
    throw e;
  }
}

/**
 * Parses a BVH file (Biovision Hierarchy: any skeleton, channel order, frame rate; see
 * cpp/mocap/bvh_parser.hpp). The clip plays and gives curves like an ASF/AMC clip; canonical
 * joints (`joints: 'thesis'`) are found through the joint mapping, so BVH and AMC clips of one
 * motion give the same curves. Errors are LieshapeErrors of kind 'ParseError' naming file, line and field.
 */
export function loadBvhClip(ls: Lieshape, bvhText: string, bvhFile: string): MocapClip {
  const raw = mocapRaw(ls);
  if (typeof raw.mocapClipLoadBvh !== 'function')
    throw new LieshapeError('InvalidArgument', 'this lieshape build has no BVH bindings (wasm/bind_bvh.cpp)');
  const clip = new raw.MocapClip();
  try {
    const info = checked(raw, raw.mocapClipLoadBvh(clip, text(bvhText, 'bvhText'), text(bvhFile, 'bvhFile')));
    return new MocapClip(raw, clip, info);
  } catch (e) {
    clip.delete();
    throw e;
  }
}

/** Parses an ASF skeleton alone (to validate it early). */
export function parseAsf(ls: Lieshape, asfText: string, asfFile: string): SkeletonInfo {
  const raw = mocapRaw(ls);
  return checked(raw, raw.parseAsf(text(asfText, 'asfText'), text(asfFile, 'asfFile')));
}

/** Parses a motion manifest TSV (`label amc asf start end`; e.g. thesis_motions.tsv). */
export function parseManifest(ls: Lieshape, manifestText: string, file: string): ManifestEntry[] {
  const raw = mocapRaw(ls);
  return checked(raw, raw.parseManifest(text(manifestText, 'manifestText'), text(file, 'file')));
}
