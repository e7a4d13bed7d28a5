/**
 * Post-processing of a distance matrix (thesis chapter 5): PCA-cosine (5.1), k-medoids by
 * FasterPAM (5.2), classical MDS (5.3-5.6), silhouettes (5.7), adjusted Rand index; and the
 * normalised feature distance (4.28). Bindings: wasm/bind_analysis.cpp.
 * @module
 */
import { checked, invalid, LieshapeError } from './errors.js';
import { checkOptions } from './options.js';
import type { Lieshape } from './lieshape.js';
import type { RawModule } from './raw.js';

export interface Clustering {
  /** Medoid point indices. */
  medoids: Int32Array;
  /** Per point: index into `medoids`. */
  labels: Int32Array;
  /** Sum of distances to the medoids. */
  loss: number;
  /** Silhouette of these labels (null when undefined). */
  silhouette: number | null;
  adjustedRandIndex: number;
}

export interface MatrixAnalysis {
  /** The matrix analysed (row-major n x n). */
  distances: Float64Array;
  /** Mean silhouette with the true labels (null when undefined: fewer than 2 or more than n-1 classes). */
  silhouetteTrueLabels: number | null;
  /** Per-point silhouettes with the true labels. */
  silhouetteSamples: Float64Array | null;
  kMedoids: Clustering;
  exhaustivePam: Clustering | null;
  mds: {
    dimensions: number;
    /** n x dimensions, row-major. */
    coordinates: Float64Array;
    eigenvalues: Float64Array;
    mostNegativeEigenvalue: number;
    negativeMass: number;
  };
}

export interface AnalysisReport {
  raw: MatrixAnalysis;
  pcaCosine: MatrixAnalysis;
}

export interface AnalysisOptions {
  /** PCA components of the PCA-cosine matrix (default 4). */
  pcaComponents?: number;
  /** Clusters (default 5). */
  k?: number;
  seed?: number;
  /** cMDS dimensions (default 2). */
  mdsDimensions?: number;
  /** Also run exhaustive PAM when C(n, k) is at most this (default 0: off). */
  exhaustivePamLimit?: number;
}

type AnalysisRaw = RawModule & {
  analyzeDistanceMatrix(D: Float64Array, n: number, labels: Int32Array, o: object): AnalysisReport | undefined;
  featureDistanceMatrix(features: Float64Array[]): Float64Array | undefined;
};

function anaRaw(ls: Lieshape): AnalysisRaw {
  if (typeof ls.raw['analyzeDistanceMatrix'] !== 'function')
    throw new LieshapeError('InvalidArgument', 'this lieshape build has no analysis bindings (wasm/bind_analysis.cpp)');
  return ls.raw as AnalysisRaw;
}

/** Maps label names to 0, 1, ... in order of first appearance. */
export function encodeLabels(names: readonly string[]): Int32Array {
  const code = new Map<string, number>();
  return Int32Array.from(names, (s) => {
    let c = code.get(s);
    if (c === undefined) code.set(s, (c = code.size));
    return c;
  });
}

/** Chapter 5.3's pipeline on the raw matrix and on its PCA-cosine matrix. */
export function analyzeDistanceMatrix(
  ls: Lieshape,
  distances: Float64Array,
  labels: Int32Array,
  options: AnalysisOptions = {},
): AnalysisReport {
  if (!(distances instanceof Float64Array)) invalid('distances must be a Float64Array');
  if (!(labels instanceof Int32Array)) invalid('labels must be an Int32Array');
  const raw = anaRaw(ls);
  checkOptions(options, ['pcaComponents', 'k', 'seed', 'mdsDimensions', 'exhaustivePamLimit'] satisfies (keyof AnalysisOptions)[], 'analysis option');
  return checked(raw, raw.analyzeDistanceMatrix(distances, labels.length, labels, options));
}

/** d(a, b) = || a/|a| - b/|b| || (4.28) between all feature vectors (e.g. log-signatures); row-major n x n. */
export function featureDistanceMatrix(ls: Lieshape, features: readonly Float64Array[]): Float64Array {
  const raw = anaRaw(ls);
  return checked(raw, raw.featureDistanceMatrix([...features]));
}
