/**
 * The thesis's synthetic curves (chapter 3.3.3): solutions of g' = g u^ (3.31) driven by
 * omega_i / v_i (3.32, 3.33, 3.41), reparameterised by seeded random diffeomorphisms
 * phi(x) = x + F(x) (3.34-3.40, 3.42); the 12-curve sets; perturbed grids (3.3.4).
 * Reached through the methods of {@link Lieshape}.
 * @module
 */
import { checked, invalid, LieshapeError } from './errors.js';
import { toFloat64, type Curve, type GroupKind } from './curve.js';
import { withDefaults } from './options.js';
import type { RawModule } from './raw.js';

/** Options of the random warps phi (3.34-3.40). */
export interface WarpOptions {
  /** M, the number of sine basis functions (default 4). */
  basisSize?: number;
  /** epsilon of (3.40): phi' >= epsilon (default 1e-8). */
  epsilon?: number;
  /** Standard deviation of the raw weights w_n (default 2). */
  weightStddev?: number;
}

/** Options of synthetic curves. */
export interface SyntheticCurveOptions extends WarpOptions {
  /** Samples on the uniform grid (default 100). */
  samples?: number;
  /** Seed of phi: the curve is c^eq o phi (3.42); default none (c^eq). */
  warpSeed?: number | null;
  /** ODE solver: 'rkmk4' (default, stays on the group) or 'rk4-matrix' (the thesis's). */
  odeMethod?: 'rkmk4' | 'rk4-matrix';
  /** Largest ODE step (default 1e-3). */
  maxStep?: number;
  /** How v_1 of (3.33) is read (default 'first-three'). */
  v1Reading?: 'first-three' | 'drop-first' | 'merge-t-cos';
  /** For sets: the seeds of phi_1..phi_3 (default [1, 2, 3]). */
  warpSeeds?: [number, number, number] | number[];
}

/** A warp phi evaluated at points. */
export interface Warp {
  values: Float64Array;
  derivatives: Float64Array;
  /** Scaled weights a_n (3.40). */
  weights: Float64Array;
  /** Raw weights w_n. */
  rawWeights: Float64Array;
}

export interface LabeledCurve {
  /** Shape index i (3.41). */
  shape: number;
  /** 0, 1, 2 for phi_1..phi_3; -1 for c^eq. */
  warp: number;
  /** e.g. "c_1^2", "c_(4,5,6)^eq". */
  label: string;
  curve: Curve;
}

export interface SyntheticCurveSet {
  shapes: Int32Array;
  warps: { weights: Float64Array; rawWeights: Float64Array }[];
  /** 12 curves, shape-major (phi_1, phi_2, phi_3, eq per shape). */
  curves: LabeledCurve[];
  /** Largest ||R^T R - I||_F over all samples. */
  maxOrthogonalityError: number;
}

/** Options of {@link Lieshape.truncationStudy}. */
export interface TruncationStudyOptions {
  /** 'increments' (default, 4.13) or the thesis code's velocity points. */
  input?: 'increments' | 'thesis';
  /** Levels 1..maxLevel (default 5, at most 6). */
  maxLevel?: number;
  /** Samples per curve (default 100). */
  samples?: number;
}

/** One level of the truncation study (4.31) on the 12 synthetic curves. */
export interface TruncationRow {
  level: number;
  /** Log-signature length W(d, level) (4.29). */
  length: number;
  /** Mean raw |LS_L(x) - LS_L(y)| over same-shape and different-shape pairs. */
  meanRawIntra: number;
  meanRawInter: number;
  /** d_sig* (4.28): largest same-shape, smallest different-shape distance, and their ratio (< 1: separated). */
  maxIntra: number;
  minInter: number;
  ratio: number;
  /** Every pair's raw distance is at least its value at the previous level. */
  rawNonDecreasing: boolean;
}

const DEFAULT_CURVE_OPTIONS: Readonly<Required<SyntheticCurveOptions>> = Object.freeze({
  samples: 100,
  warpSeed: null,
  odeMethod: 'rkmk4',
  maxStep: 1e-3,
  v1Reading: 'first-three',
  warpSeeds: [1, 2, 3],
  basisSize: 4,
  epsilon: 1e-8,
  weightStddev: 2,
});
const DEFAULT_WARP_OPTIONS: Readonly<Required<WarpOptions>> = Object.freeze({ basisSize: 4, epsilon: 1e-8, weightStddev: 2 });

type SyntheticRaw = RawModule & {
  syntheticCurve(group: string, factors: number, first: number, o: object): Curve | undefined;
  syntheticCurveAt(group: string, factors: number, first: number, times: Float64Array, o: object): Curve | undefined;
  syntheticCurveSet(group: string, factors: number, o: object): SyntheticCurveSet | undefined;
  sineDiffeomorphism(seed: number, x: Float64Array, o: object): Warp | undefined;
  perturbedTimes(grid: Float64Array, epsilon: number, seed: number): Float64Array | undefined;
  truncationStudy?(group: string, factors: number, o: object): TruncationRow[] | undefined;
};

function synRaw(raw: RawModule): SyntheticRaw {
  if (typeof raw['syntheticCurve'] !== 'function') throw new LieshapeError('InvalidArgument', 'this lieshape build has no synthetic-curve bindings');
  return raw as SyntheticRaw;
}

function curveOptions(o: SyntheticCurveOptions | undefined): Record<string, unknown> {
  const r = withDefaults<SyntheticCurveOptions>(o, DEFAULT_CURVE_OPTIONS, 'synthetic curve option') as Record<string, unknown>;
  if (r['warpSeed'] === null) delete r['warpSeed'];
  return r;
}


/** c_first^eq in G^factors, or c_first^eq o phi_{warpSeed} (3.42). @internal */
export function syntheticCurve(ls: RawModule, group: GroupKind, factors: number, first: number, options?: SyntheticCurveOptions): Curve {
  const raw = synRaw(ls);
  return checked(raw, raw.syntheticCurve(group, factors, first, curveOptions(options)));
}

/** The curve whose sample k is the ODE solution at times[k] (e.g. a perturbed grid). @internal */
export function syntheticCurveAt(
  ls: RawModule,
  group: GroupKind,
  factors: number,
  first: number,
  times: ArrayLike<number>,
  options?: SyntheticCurveOptions,
): Curve {
  const raw = synRaw(ls);
  return checked(raw, raw.syntheticCurveAt(group, factors, first, toFloat64(times, 'times'), curveOptions(options)));
}

/** The thesis's 12 curves for SO(3), SE(3), SO(3)^3 or SE(3)^3 (shape-major). @internal */
export function syntheticCurveSet(ls: RawModule, group: GroupKind, factors: number, options?: SyntheticCurveOptions): SyntheticCurveSet {
  const raw = synRaw(ls);
  return checked(raw, raw.syntheticCurveSet(group, factors, curveOptions(options)));
}

/** phi_seed and phi'_seed at the points x (3.34-3.40). @internal */
export function sineDiffeomorphism(ls: RawModule, seed: number, x: ArrayLike<number>, options?: WarpOptions): Warp {
  const raw = synRaw(ls);
  const o = withDefaults<WarpOptions>(options, DEFAULT_WARP_OPTIONS, 'warp option');
  return checked(raw, raw.sineDiffeomorphism(seed, toFloat64(x, 'x'), o));
}

/** t_k = s_k + epsilon z_k on the interior points (3.3.4), z_k ~ N(0, 1) from `seed`. @internal */
export function perturbedTimes(ls: RawModule, grid: ArrayLike<number>, epsilon: number, seed: number): Float64Array {
  const raw = synRaw(ls);
  return checked(raw, raw.perturbedTimes(toFloat64(grid, 'grid'), epsilon, seed));
}

/** Chapter 4's truncation study (4.31) on the 12 synthetic curves of a group. @internal */
export function truncationStudy(ls: RawModule, group: GroupKind, factors: number, options?: TruncationStudyOptions): TruncationRow[] {
  const raw = synRaw(ls);
  if (typeof raw.truncationStudy !== 'function') throw new LieshapeError('InvalidArgument', 'this lieshape build has no truncationStudy binding');
  const o = withDefaults<TruncationStudyOptions>(options, { input: 'increments', maxLevel: 5, samples: 100 }, 'truncation study option');
  return checked(raw, raw.truncationStudy(group, factors, o));
}
