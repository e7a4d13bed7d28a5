// The analysis method the user chose, and what it means for curves, DP and log-signatures.
import type { AlignOptions } from 'lieshape';

export type Preset = 'thesis' | 'default' | 'se3';

export interface Method {
  preset: Preset;
  depth: number;
  energy: 'squared' | 'sum-of-norms';
  /** 0 = no log-signatures. */
  sigLevel: number;
  k: number;
}

/**
 * DP options of a method. The thesis preset is what the thesis's code computed
 * (../shared/reference/README.md): per-joint SRVT dividing by sqrt of the Frobenius norm
 * (normalizationRotationWeight 2) but distances in plain vee coordinates (rotationWeight 1),
 * zero tolerance 1e-6, lambda 1e-9 and its two DP quirks; with depth 10 and the sum-of-norms
 * energy it reproduces its dp_depth10 matrix.
 */
export function alignOptions(m: Method): AlignOptions {
  if (m.preset === 'thesis')
    return { depth: m.depth, energy: m.energy, normalization: 'per-factor', rotationWeight: 1, normalizationRotationWeight: 2, zeroTolerance: 1e-6, lambda: 1e-9, thesisQuirks: true };
  return { depth: m.depth, energy: m.energy, normalization: 'product', rotationWeight: 1 };
}

/** Curve preset of the mocap binding. */
export function curvePreset(m: Method): 'thesis' | 'default' | 'se3' {
  return m.preset;
}

/** Log-signature options: the thesis's code used the path through the points eta_k. */
export function signatureOptions(m: Method): { level: number; input: 'increments' | 'thesis' } {
  return { level: m.sigLevel, input: m.preset === 'thesis' ? 'thesis' : 'increments' };
}

export function describeMethod(m: Method): string {
  const sig = m.sigLevel > 0 ? `, log-signature level ${m.sigLevel}` : '';
  return `${m.preset} preset, DP depth ${m.depth}, ${m.energy} energy${sig}`;
}
