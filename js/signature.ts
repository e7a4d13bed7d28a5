/**
 * Log-signatures of curves in G^n (thesis 4.2-4.3) in the Lyndon basis, the distance d_sig* (4.28)
 * via {@link featureDistanceMatrix}, and Lyndon words / Witt dimensions (Tables 4.1-4.2, 4.29).
 * Bindings: wasm/bind_signature.cpp.
 * @module
 */
import { checked, LieshapeError } from './errors.js';
import { checkOptions } from './options.js';
import type { Curve } from './curve.js';
import type { Lieshape } from './lieshape.js';
import type { RawModule } from './raw.js';

export interface LogSignatureOptions {
  /** Truncation level L (default 3). */
  level?: number;
  /**
   * 'increments' (default; the text, 4.10-4.13): the path with increments (s_{k+1} - s_k) eta_k;
   * 'thesis': the thesis code's path through the points eta_k.
   */
  input?: 'increments' | 'thesis';
  /** Weight w of |omega|^2 (rotational coordinates scaled by sqrt(w)); default 1. */
  rotationWeight?: number;
}

export interface LyndonWords {
  /** Each word's letters, 1-based. */
  words: Int32Array[];
  /** Standard bracketing, e.g. "[1,[1,2]]". */
  labels: string[];
  /** Word lengths. */
  levels: Int32Array;
}

type SignatureRaw = RawModule & {
  logSignature(c: Curve, o: object): Float64Array | undefined;
  lyndonWords(dim: number, level: number): LyndonWords | undefined;
  wittDimension(dim: number, level: number): { total: number; perLevel: number[] } | undefined;
};

function sigRaw(ls: Lieshape): SignatureRaw {
  if (typeof ls.raw['logSignature'] !== 'function')
    throw new LieshapeError('InvalidArgument', 'this lieshape build has no signature bindings (wasm/bind_signature.cpp)');
  return ls.raw as SignatureRaw;
}

/** The Lyndon-basis log-signature of a curve (moved to start at the identity first, 4.28). */
export function logSignature(ls: Lieshape, curve: Curve, options: LogSignatureOptions = {}): Float64Array {
  const raw = sigRaw(ls);
  checkOptions(options, ['level', 'input', 'rotationWeight'] satisfies (keyof LogSignatureOptions)[], 'log-signature option');
  return checked(raw, raw.logSignature(curve, options));
}

/** The Lyndon words over `dim` letters of length 1..level, by length then lexicographically (Table 4.1). */
export function lyndonWords(ls: Lieshape, dim: number, level: number): LyndonWords {
  const raw = sigRaw(ls);
  return checked(raw, raw.lyndonWords(dim, level));
}

/** Witt's formula (4.29): the log-signature length, and the number of Lyndon words per level (Table 4.2). */
export function wittDimension(ls: Lieshape, dim: number, level: number): { total: number; perLevel: number[] } {
  const raw = sigRaw(ls);
  return checked(raw, raw.wittDimension(dim, level));
}
