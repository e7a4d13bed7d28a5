/**
 * Options objects and their defaults.
 * @module
 */
import { describeValue, invalid } from './errors.js';

/** How the SRVT is normalised (thesis 2.12, 3.8). */
export type Normalization = 'product' | 'per-factor';
/** DP energy: the squared L2 discretisation of 2.18, or the thesis code's sum of norms (3.29). */
export type Energy = 'squared' | 'sum-of-norms';

/**
 * A study preset: a named, versioned pipeline configuration defined once in the C++ core
 * (the same as the CLI's `--preset`). 'default' is the measured best method, 'thesis' reproduces
 * the thesis's code. See {@link Lieshape.preset} for what each one sets.
 */
export type PresetName = 'default' | 'thesis';

/** Options of the square-root velocity transform. */
export interface SrvtOptions {
  /**
   * Start from a study preset's DP options (as `lieshape distances --preset NAME` does); the other
   * fields given override it. Without a preset the defaults below apply.
   */
  preset?: PresetName;
  /** 'product' (default, 2.12): q = eta / sqrt(|eta|) over all of G^n; 'per-factor': each factor's block on its own. */
  normalization?: Normalization;
  /** Weight w of |omega|^2 in the algebra norm: 1 Euclidean (default), 2 Frobenius (the thesis's code). */
  rotationWeight?: number;
  /** A block whose sqrt(norm) is <= this is left unscaled (the thesis's code uses 1e-6). Default 0. */
  zeroTolerance?: number;
  /**
   * Rotation weight of the norm in the division q = eta / sqrt(|eta|) when it differs from
   * `rotationWeight` (the thesis's code: 2 here, with rotationWeight 1). Default null (= rotationWeight).
   */
  normalizationRotationWeight?: number | null;
}

/** Options of the elastic DP alignment (thesis Algorithm 1); includes the SRVT options. */
export interface AlignOptions extends SrvtOptions {
  /** DP search depth m (3.30), default 10. */
  depth?: number;
  /** Default 'squared'. */
  energy?: Energy;
  /** Regulariser weight lambda (3.28), default 0. */
  lambda?: number;
  /** Emulate the two DP quirks of the thesis's code. Default false. */
  thesisQuirks?: boolean;
  /** Also return c2 o phi (the aligned second curve). Default false. */
  aligned?: boolean;
  /**
   * The exact DP over all N x N nodes instead of the multi-resolution banded DP (default false;
   * the multi-resolution DP is exact for pairs up to 257 samples, a full-band single-precision
   * search up to 2,049 (within 2.9e-3 relative of the exact distance on 595 whole-clip pairs),
   * and above that O(N w), an approximation without a guaranteed bound; docs/benchmarks.md).
   */
  exact?: boolean;
  /**
   * Resolution policy: samples per second of a curve whose duration (`seconds`) is known
   * (default 120, CMU's frame rate; the `default` preset's is 30: `preset('default').dp.align`).
   * Both curves are compared at the finer of their counts.
   */
  samplesPerSecond?: number;
  /** Resolution policy: cap of a pair's common sample count (default 20000). */
  maxSamples?: number;
  /**
   * Memory limit of one pair's DP tables in MiB (default 512); a pair that needs more fails
   * with a ResourceLimit error before anything is allocated.
   */
  maxTableMiB?: number;
  /**
   * The distance reported: 'warped' (default, the thesis's d_S* on the DP's warp) or 'objective'
   * (the square root of the DP objective; squared energy only). d_S* is not continuous in the
   * curves: where two warps nearly tie, a change in the last bits of the input (a BVH copy of an
   * AMC clip, this wasm build against the native one) can move it by 1e-2; 'objective' does not
   * jump so, but has a floor of about 1e-7 (a curve from itself; d_S*: 0; cpp/align/dp_alignment.hpp).
   */
  distance?: 'warped' | 'objective';
}

/**
 * The defaults of the C++ core for options left out when no preset is named (the core applies
 * them; these values are documentation, checked against the core by the tests).
 */
export const DEFAULT_ALIGN_OPTIONS: Readonly<Required<Omit<AlignOptions, 'preset'>>> = Object.freeze({
  depth: 10,
  energy: 'squared',
  lambda: 0,
  thesisQuirks: false,
  aligned: false,
  exact: false,
  samplesPerSecond: 120,
  maxSamples: 20000,
  maxTableMiB: 512,
  distance: 'warped',
  normalization: 'product',
  rotationWeight: 1,
  zeroTolerance: 0,
  normalizationRotationWeight: null,
});

/** The defaults of SRVT options (see {@link DEFAULT_ALIGN_OPTIONS}). */
export const DEFAULT_SRVT_OPTIONS: Readonly<Required<Omit<SrvtOptions, 'preset'>>> = Object.freeze({
  normalization: 'product',
  rotationWeight: 1,
  zeroTolerance: 0,
  normalizationRotationWeight: null,
});

/**
 * The options the caller gave (fields set to undefined dropped), after rejecting names that are
 * not options: the core fills in the defaults, or a preset's values. @internal
 */
export function checkOptions(options: object | undefined | null, known: readonly string[], what: string): Record<string, unknown> {
  if (options === undefined || options === null) return {};
  if (typeof options !== 'object' || Array.isArray(options) || ArrayBuffer.isView(options))
    invalid(`${what}s must be an object, got ${describeValue(options)}`);
  const out: Record<string, unknown> = {};
  for (const [k, v] of Object.entries(options)) {
    if (!known.includes(k)) {
      const near = known.find((n) => n.toLowerCase() === k.toLowerCase() || n.startsWith(k) || k.startsWith(n));
      invalid(`unknown ${what} '${k}'${near ? ` (did you mean '${near}'?)` : ''} (known: ${known.join(', ')})`);
    }
    if (v !== undefined) out[k] = v;
  }
  return out;
}

/** Names of the alignment options. @internal */
export const ALIGN_OPTION_NAMES: readonly string[] = Object.freeze([...Object.keys(DEFAULT_ALIGN_OPTIONS), 'preset']);
/** Names of the SRVT options. @internal */
export const SRVT_OPTION_NAMES: readonly string[] = Object.freeze([...Object.keys(DEFAULT_SRVT_OPTIONS), 'preset']);

/**
 * Merges `options` over `defaults`, rejecting names that are not options (typos would otherwise be
 * ignored silently). @internal
 */
export function withDefaults<T extends object>(options: Partial<T> | undefined, defaults: Readonly<T>, what: string): T {
  if (options === undefined || options === null) return { ...defaults };
  if (typeof options !== 'object' || Array.isArray(options) || ArrayBuffer.isView(options)) invalid(`${what}s must be an object, got ${describeValue(options)}`);
  for (const key of Object.keys(options)) {
    if (!(key in defaults)) invalid(`unknown ${what} '${key}' (known: ${Object.keys(defaults).join(', ')})`);
  }
  const out: Record<string, unknown> = { ...defaults };
  for (const [k, v] of Object.entries(options)) if (v !== undefined) out[k] = v;
  return out as T;
}

/** Options of the geodesic-interpolation alignment (thesis 3.4). */
export interface GeodesicAlignOptions {
  /** K linear pieces of phi (default 20). */
  pieces?: number;
  /** Number of starts: phi = id, then random ones (default 4). */
  restarts?: number;
  /** Seed of the random starts (default 0). */
  seed?: number;
  /** Standard deviation of the random start parameters (default 0.5). */
  initialSpread?: number;
  /** Weight of |omega|^2; default 2 (the Frobenius norm of 3.44). */
  rotationWeight?: number;
  /** Residual evaluations per start (default 400). */
  maxEvaluations?: number;
  /** LM tolerance (default 1e-10). */
  tolerance?: number;
  /** 'chain-rule' (default) or 'numerical'. */
  jacobian?: 'chain-rule' | 'numerical';
}

/** The defaults of geodesic alignment. */
export const DEFAULT_GEODESIC_OPTIONS: Readonly<Required<GeodesicAlignOptions>> = Object.freeze({
  pieces: 20,
  restarts: 4,
  seed: 0,
  initialSpread: 0.5,
  rotationWeight: 2,
  maxEvaluations: 400,
  tolerance: 1e-10,
  jacobian: 'chain-rule',
});
