/**
 * Log-signatures (thesis 4.2-4.3) in the Lyndon basis: of curves in G^n and of paths in R^d, the
 * distance d_sig* (4.28) via {@link Lieshape.featureDistanceMatrix}, and Lyndon words / Witt
 * dimensions (Tables 4.1-4.2, 4.29). Reached through the methods of {@link Lieshape}.
 * @module
 */
import { checked, describeValue, invalid, LieshapeError } from './errors.js';
import { attached, type Curve } from './curve.js';
import { checkOptions, type PresetName } from './options.js';
import type { RawModule } from './raw.js';

export interface LogSignatureOptions {
  /**
   * Start from a study preset's log-signature options (the other fields override them), as
   * `lieshape distances --method logsig --preset NAME` does.
   */
  preset?: PresetName;
  /** Truncation level L (default 3). */
  level?: number;
  /**
   * 'increments' (default; the text, 4.10-4.13): the path with increments (s_{k+1} - s_k) eta_k;
   * 'thesis': the thesis code's path through the points eta_k (depends on the parameterisation).
   */
  input?: 'increments' | 'thesis';
  /** Weight w of |omega|^2 (rotational coordinates scaled by sqrt(w)); default 1. */
  rotationWeight?: number;
  /**
   * Time as one more path coordinate (its increments s_{k+1} - s_k), as `lieshape distances
   * --time`: the path never retraces itself. Default: the preset's (the default preset has it), else false.
   */
  timeAugmented?: boolean;
  /** The lead-lag path (each step x_k as (x_k, 0) then (0, x_k)); default: the preset's, else false. */
  leadLag?: boolean;
}

/** Options of {@link Lieshape.pathLogSignature}. */
export interface PathLogSignatureOptions {
  /** d, the path's dimension: `points` holds points x d numbers, row-major. */
  dim: number;
  /** Truncation level L (default 3). */
  level?: number;
}

/**
 * {@link Lieshape.signatureSteps}: the log-signature of a short path step by step. A tensor is a
 * Float64Array of all levels 0..level (1, d, d², ... coefficients), words in lexicographic order
 * within a level (letters 1..d; e.g. for d = 2, level 2: 1, 2, 11, 12, 21, 22 after the scalar).
 */
export interface SignatureSteps {
  dim: number;
  level: number;
  /** Δ_k = x_k − x_{k−1}, row-major (segments × dim). */
  increments: Float64Array;
  /** exp(Δ_k) per segment (4.7). */
  segments: Float64Array[];
  /** S_k = exp(Δ_1) ⊗ … ⊗ exp(Δ_k) (Chen's identity, 4.8); the last is the signature. */
  partial: Float64Array[];
  /** log S (4.19), a Lie element. */
  log: Float64Array;
  /** Its Lyndon coordinates, as {@link Lieshape.pathLogSignature}. */
  lyndon: Float64Array;
}

export interface LyndonWords {
  /** Each word's letters, 1-based. */
  words: Int32Array[];
  /** Standard bracketing, e.g. "[1,[1,2]]". */
  labels: string[];
  /** Word lengths. */
  levels: Int32Array;
}

/** Witt's formula (4.29). */
export interface WittDimension {
  /** The log-signature length. */
  total: number;
  /** Lyndon words of each level 1..L. */
  perLevel: number[];
}

type SignatureRaw = RawModule & {
  logSignature(c: Curve, o: object): Float64Array | undefined;
  pathLogSignature(points: Float64Array, dim: number, level: number): Float64Array | undefined;
  signatureSteps(points: Float64Array, dim: number, level: number): SignatureSteps | undefined;
  lyndonWords(dim: number, level: number): LyndonWords | undefined;
  wittDimension(dim: number, level: number): WittDimension | undefined;
};

function sigRaw(raw: RawModule): SignatureRaw {
  if (typeof raw['logSignature'] !== 'function') throw new LieshapeError('InvalidArgument', 'this lieshape build has no signature bindings');
  return raw as SignatureRaw;
}

function integer(v: unknown, what: string): number {
  if (typeof v !== 'number' || !Number.isInteger(v)) invalid(`${what} must be an integer, got ${describeValue(v)}`);
  return v;
}

/** @internal */
export function logSignature(raw: RawModule, curve: Curve, options?: LogSignatureOptions): Float64Array {
  const r = sigRaw(raw);
  return checked(r, r.logSignature(attached(curve, 'curve'), checkOptions(options, ['preset', 'level', 'input', 'rotationWeight', 'timeAugmented', 'leadLag'], 'log-signature option')));
}

/** @internal */
export function pathLogSignature(raw: RawModule, points: Float64Array, options: PathLogSignatureOptions): Float64Array {
  const r = sigRaw(raw);
  const o = checkOptions(options, ['dim', 'level'], 'path log-signature option');
  return checked(r, r.pathLogSignature(points, integer(o['dim'], 'dim'), integer(o['level'] ?? 3, 'level')));
}

/** @internal */
export function signatureSteps(raw: RawModule, points: Float64Array, options: PathLogSignatureOptions): SignatureSteps {
  const r = sigRaw(raw);
  if (typeof r.signatureSteps !== 'function') throw new LieshapeError('InvalidArgument', 'this lieshape build has no signatureSteps binding');
  const o = checkOptions(options, ['dim', 'level'], 'path log-signature option');
  return checked(r, r.signatureSteps(points, integer(o['dim'], 'dim'), integer(o['level'] ?? 3, 'level')));
}

/** @internal */
export function lyndonWords(raw: RawModule, dim: number, level: number): LyndonWords {
  const r = sigRaw(raw);
  return checked(r, r.lyndonWords(integer(dim, 'dim'), integer(level, 'level')));
}

/** @internal */
export function wittDimension(raw: RawModule, dim: number, level: number): WittDimension {
  const r = sigRaw(raw);
  return checked(r, r.wittDimension(integer(dim, 'dim'), integer(level, 'level')));
}
