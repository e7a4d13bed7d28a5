/**
 * Study presets: named, versioned pipeline configurations (curve, SRVT, DP energy, log-signature
 * input), defined once in the C++ core and shared by the CLI (`--preset`), this package and the
 * demo. Pass `preset: 'default'` to {@link Lieshape.align}, {@link DistancePool.distanceMatrix},
 * {@link Lieshape.logSignature} or {@link MocapClip.curve}; {@link loadStudy} does all of it.
 * @module
 */
import { checked, describeValue, invalid, LieshapeError } from './errors.js';
import type { AlignOptions, PresetName } from './options.js';
import type { LogSignatureOptions } from './signature.js';
import type { RawModule } from './raw.js';

/** What a preset does for one method (DP or log-signature). */
export interface PresetMethodInfo {
  /** The curve kind ('rotations', 'thesis' or 'poses'; the CLI's `--curves`). */
  curves: 'rotations' | 'thesis' | 'poses';
  /** Joints of 'rotations' / 'poses' curves (empty: every rotating bone). */
  joints: string[];
  /** Curves rescaled to unit SRVT length. */
  unitLength: boolean;
  /** Each DP pair aligned with the clip whose AMC name sorts first as the first curve (the thesis's code). */
  firstCurveByName: boolean;
  /**
   * Mirror invariance: a pair's distance is the smaller of d(a, b) and d(a, mirrored b), as
   * `lieshape distances --mirror` ({@link loadStudy} follows it unless told `mirror`).
   */
  mirror: boolean;
  /**
   * The root's heading (rotation about the vertical): 'initial' removes each clip's heading at its
   * first frame, as `lieshape distances --heading initial` (a {@link Lieshape.searchSubsequence}
   * with this preset removes each window's), 'per-frame' at every frame, 'keep' keeps it.
   */
  heading: 'keep' | 'initial' | 'per-frame';
  /** The DP's options. */
  align: Required<Omit<AlignOptions, 'preset' | 'aligned'>>;
  /** The log-signature's options. */
  logSignature: Required<Omit<LogSignatureOptions, 'preset'>>;
}

/** A preset as the core defines it. */
export interface PresetInfo {
  name: PresetName;
  /** Bumped whenever the preset's values change. */
  version: number;
  dp: PresetMethodInfo;
  logsig: PresetMethodInfo;
}

type PresetRaw = RawModule & {
  studyPreset(name: string): PresetInfo | undefined;
  presetNames(): PresetName[] | undefined;
};

/** @internal */
export function presetRaw(raw: RawModule): PresetRaw {
  if (typeof raw['studyPreset'] !== 'function') throw new LieshapeError('InvalidArgument', 'this lieshape build has no study bindings');
  return raw as PresetRaw;
}

/** @internal */
export function presetNames(raw: RawModule): PresetName[] {
  const r = presetRaw(raw);
  return checked(r, r.presetNames());
}

/** @internal */
export function presetInfo(raw: RawModule, name: PresetName): PresetInfo {
  if (typeof name !== 'string') invalid(`the preset name must be a string, got ${describeValue(name)}`);
  const r = presetRaw(raw);
  return checked(r, r.studyPreset(name));
}
