// The analysis method the user chose, and what it means for curves, DP and log-signatures.
import type { AlignOptions, LogSignatureOptions, MotionCurveOptions } from 'lieshape';

export type Preset = 'thesis' | 'default' | 'se3';

export interface Method {
  preset: Preset;
  depth: number;
  /** Samples per second of motion at which pairs are compared (the resolution policy); null: the preset's. */
  resolution: number | null;
  /** null: the preset's own energy. */
  energy: 'squared' | 'sum-of-norms' | null;
  /** DP mirror invariance: min(d(a, b), d(a, mirrored b)) (`lieshape distances --mirror`); two DPs a pair. */
  mirror: boolean;
  /** Log-signature mirror invariance: the preset's (the core's `mirror` of its log-signature), on or off. */
  sigMirror: 'preset' | 'on' | 'off';
  /** 0 = no log-signatures. */
  sigLevel: number;
  k: number;
}

/**
 * DP options of a method: the study preset's (defined once in the C++ core,
 * cpp/study/motion_study.cpp, the same as `lieshape distances --preset`), with the page's depth
 * and energy over it. 'se3' compares SE(3) poses with the default preset's DP options.
 */
export function alignOptions(m: Method): AlignOptions {
  // m.resolution: the resolution policy's samples per second (else the preset's), with the
  // curves' durations (MocapClip.curve: frames over the file's frame rate, 120 Hz for AMC).
  return {
    preset: m.preset === 'thesis' ? 'thesis' : 'default',
    depth: m.depth,
    ...(m.energy ? { energy: m.energy } : {}),
    ...(m.resolution ? { samplesPerSecond: m.resolution } : {}),
  };
}

/** Options of the mocap binding's curve for a method: the DP's or the log-signature's curves. */
export type CurveOptions = MotionCurveOptions;

/**
 * Curves of a method: the study preset's curve for the DP or for log-signatures (the default
 * preset rescales the DP's curves to unit SRVT length, not the log-signature's); 'se3' the thesis
 * joints' world poses.
 */
export function curveOptions(m: Method, purpose: 'dp' | 'logsig' = 'dp'): CurveOptions {
  if (m.preset === 'se3') return { kind: 'poses', joints: 'thesis' };
  return { preset: m.preset, method: purpose };
}

/**
 * The thesis's code aligned each pair with the clip whose AMC name sorts first as the first
 * curve; the pool aligns j to i for i < j, so under the thesis preset the curves go to the pool in
 * name order. Returns that order (indices into `names`), or null when the order does not matter.
 */
export function pairOrder(m: Method, names: readonly string[]): number[] | null {
  if (m.preset !== 'thesis') return null;
  return names.map((_, i) => i).sort((a, b) => (names[a]! < names[b]! ? -1 : names[a]! > names[b]! ? 1 : a - b));
}

/** Log-signature options: the preset's (the thesis's code used the path through the points eta_k), at the page's level. */
export function signatureOptions(m: Method): LogSignatureOptions {
  return { preset: m.preset === 'thesis' ? 'thesis' : 'default', level: m.sigLevel };
}

export function describeMethod(m: Method): string {
  const sigMirror = m.sigMirror === 'preset' ? " (the preset's mirror setting)" : m.sigMirror === 'on' ? ', mirror invariant' : '';
  const sig = m.sigLevel > 0 ? `, log-signature level ${m.sigLevel}${sigMirror}` : '';
  const rate = m.resolution ? `${m.resolution} samples/s` : "the preset's resolution";
  return `${m.preset} preset, ${rate}, DP depth ${m.depth}, ${m.energy ?? "the preset's"} energy${m.mirror ? ', DP mirror invariant' : ''}${sig}`;
}
