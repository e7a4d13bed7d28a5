/**
 * Post-processing of a distance matrix (thesis chapter 5): PCA-cosine (5.1), k-medoids by
 * FasterPAM (5.2), classical MDS (5.3-5.6), silhouettes (5.7), adjusted Rand index; and the
 * normalised feature distance (4.28). Reached through the methods of {@link Lieshape}.
 *
 * Which numbers to report: the thesis (Table 5.2) reports the silhouette with the true labels and
 * the k-medoids agreement (ARI) of the PCA-cosine matrix (`pcaCosine`); `raw` is the same
 * analysis of the distance matrix itself, useful to see what PCA-cosine adds.
 * @module
 */
import { checked, describeValue, invalid, LieshapeError } from './errors.js';
import { checkOptions } from './options.js';
import { toFloat64 } from './curve.js';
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
  /** The analysis of the distance matrix itself. */
  raw: MatrixAnalysis;
  /** The analysis of its PCA-cosine matrix (5.1): what the thesis reports. */
  pcaCosine: MatrixAnalysis;
  /** The class names, in the order of their integer codes (first appearance). */
  classes: string[];
  /** The number of clusters used. */
  k: number;
}

export interface AnalysisOptions {
  /** PCA components of the PCA-cosine matrix (default 4, or n for fewer than 4 objects). */
  pcaComponents?: number;
  /** Clusters of k-medoids (default: the number of distinct labels). */
  k?: number;
  /**
   * k-medoids start: `'build'` (PAM's BUILD, deterministic; the default) or `'random'` (k distinct
   * points drawn with `seed`), like the CLI's `--init`.
   */
  init?: 'build' | 'random';
  /** Seed of the random start, an integer in [0, 2^53); giving it implies `init: 'random'` unless `init` is given. */
  seed?: number;
  /** cMDS dimensions (default 2). */
  mdsDimensions?: number;
  /** Also run exhaustive PAM when C(n, k) is at most this (default 0: off). */
  exhaustivePamLimit?: number;
}

/** Options of {@link Lieshape.kMedoids}. */
export interface KMedoidsOptions {
  /** Clusters (required). */
  k: number;
  /** Start: `'build'` (PAM's BUILD, the default) or `'random'`, as in {@link AnalysisOptions.init}. */
  init?: 'build' | 'random';
  /** Seed of the random start; giving it implies `init: 'random'` unless `init` is given. */
  seed?: number;
  /** FasterPAM iterations (default 100). */
  maxIterations?: number;
}

/** Classical MDS (5.3-5.6). */
export interface MdsResult {
  dimensions: number;
  /** n x dimensions, row-major. */
  coordinates: Float64Array;
  /** All n eigenvalues of the double-centred Gram matrix, descending. */
  eigenvalues: Float64Array;
  mostNegativeEigenvalue: number;
  negativeMass: number;
}

/** Silhouettes (5.7). */
export interface Silhouette {
  mean: number;
  samples: Float64Array;
}

type AnalysisRaw = RawModule & {
  analyzeDistanceMatrix(D: Float64Array, n: number, labels: Int32Array, o: object): Omit<AnalysisReport, 'classes' | 'k'> | undefined;
  kMedoids(D: Float64Array, n: number, o: object): { medoids: Int32Array; labels: Int32Array; loss: number } | undefined;
  pcaCosine(D: Float64Array, n: number, components: number): Float64Array | undefined;
  classicalMds(D: Float64Array, n: number, dimensions: number): MdsResult | undefined;
  silhouette(D: Float64Array, n: number, labels: Int32Array): Silhouette | undefined;
  featureDistanceMatrix(features: Float64Array[], mirrored: Float64Array[] | null): Float64Array | undefined;
};

function anaRaw(raw: RawModule): AnalysisRaw {
  if (typeof raw['analyzeDistanceMatrix'] !== 'function') throw new LieshapeError('InvalidArgument', 'this lieshape build has no analysis bindings');
  return raw as AnalysisRaw;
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

/** A square matrix as a Float64Array and its order n. */
function square(D: ArrayLike<number>): { data: Float64Array; n: number } {
  if (D === null || typeof D !== 'object' || typeof D.length !== 'number') invalid(`the distance matrix must be a Float64Array or an array of n*n numbers, got ${describeValue(D)}`);
  const data = toFloat64(D, 'the distance matrix');
  const n = Math.round(Math.sqrt(data.length));
  if (n < 1 || n * n !== data.length) invalid(`the distance matrix has ${data.length} numbers, which is not n*n for any n >= 1`);
  return { data, n };
}

/** Labels as integer codes, and the class names (for string labels) in code order. */
function codes(labels: readonly string[] | ArrayLike<number>): { codes: Int32Array; classes: string[] } {
  if (labels === null || typeof labels !== 'object' || typeof labels.length !== 'number') invalid(`labels must be an array of strings or integers, got ${describeValue(labels)}`);
  if (labels.length > 0 && typeof labels[0] === 'string') {
    const names = Array.from(labels as ArrayLike<unknown>, (s, i) => {
      if (typeof s !== 'string') invalid(`labels[${i}] must be a string, got ${describeValue(s)} (labels must be all strings or all integers)`);
      return s;
    });
    return { codes: encodeLabels(names), classes: [...new Set(names)] };
  }
  const c = labels instanceof Int32Array ? labels : Int32Array.from(labels as ArrayLike<number>);
  Array.from(labels as ArrayLike<unknown>).forEach((v, i) => {
    if (typeof v !== 'number' || !Number.isInteger(v)) invalid(`labels[${i}] must be an integer, got ${describeValue(v)}`);
  });
  return { codes: c, classes: [...new Set(Array.from(c, String))] };
}

function matching(n: number, labels: { length: number }): void {
  if (labels.length !== n) invalid(`there are ${labels.length} labels for a ${n} x ${n} distance matrix`);
}

/** @internal */
export function analyze(raw: RawModule, D: ArrayLike<number>, labels: readonly string[] | ArrayLike<number>, options?: AnalysisOptions): AnalysisReport {
  const r = anaRaw(raw);
  const { data, n } = square(D);
  const l = codes(labels);
  matching(n, l.codes);
  const o = checkOptions(options, ['pcaComponents', 'k', 'init', 'seed', 'mdsDimensions', 'exhaustivePamLimit'], 'analysis option');
  o['k'] ??= l.classes.length;
  o['pcaComponents'] ??= Math.min(4, n);  // the default 4, at most one per object (small studies)
  const report = checked(r, r.analyzeDistanceMatrix(data, n, l.codes, o));
  return { ...report, classes: l.classes, k: o['k'] as number };
}

/** @internal */
export function kMedoids(raw: RawModule, D: ArrayLike<number>, options: KMedoidsOptions): { medoids: Int32Array; labels: Int32Array; loss: number } {
  const r = anaRaw(raw);
  const { data, n } = square(D);
  const o = checkOptions(options, ['k', 'init', 'seed', 'maxIterations'], 'k-medoids option');
  if (o['k'] === undefined) invalid('kMedoids needs options.k, the number of clusters');
  return checked(r, r.kMedoids(data, n, o));
}

/** @internal */
export function pcaCosine(raw: RawModule, D: ArrayLike<number>, options: { components?: number } = {}): Float64Array {
  const r = anaRaw(raw);
  const { data, n } = square(D);
  const o = checkOptions(options, ['components'], 'PCA-cosine option');
  return checked(r, r.pcaCosine(data, n, (o['components'] as number | undefined) ?? 4));
}

/** @internal */
export function classicalMds(raw: RawModule, D: ArrayLike<number>, options: { dimensions?: number } = {}): MdsResult {
  const r = anaRaw(raw);
  const { data, n } = square(D);
  const o = checkOptions(options, ['dimensions'], 'MDS option');
  return checked(r, r.classicalMds(data, n, (o['dimensions'] as number | undefined) ?? 2));
}

/** @internal */
export function silhouette(raw: RawModule, D: ArrayLike<number>, labels: readonly string[] | ArrayLike<number>): Silhouette {
  const r = anaRaw(raw);
  const { data, n } = square(D);
  const l = codes(labels);
  matching(n, l.codes);
  return checked(r, r.silhouette(data, n, l.codes));
}

/** Options of {@link Lieshape.featureDistanceMatrix}. */
export interface FeatureDistanceOptions {
  /** Mirror invariance: the features of each object's mirror (one per feature vector, same order). */
  mirrored?: readonly ArrayLike<number>[];
}

/** @internal */
export function featureDistanceMatrix(raw: RawModule, features: readonly ArrayLike<number>[], options?: FeatureDistanceOptions): Float64Array {
  const r = anaRaw(raw);
  if (!Array.isArray(features)) invalid(`features must be an array of feature vectors, got ${describeValue(features)}`);
  const { mirrored } = checkOptions(options, ['mirrored'], 'feature distance option') as FeatureDistanceOptions;
  if (mirrored !== undefined && !Array.isArray(mirrored)) invalid(`mirrored must be an array of feature vectors (one per vector), got ${describeValue(mirrored)}`);
  const f64 = (v: readonly ArrayLike<number>[], what: string) => v.map((f, k) => toFloat64(f, `${what}[${k}]`));
  return checked(r, r.featureDistanceMatrix(f64(features, 'features'), mirrored === undefined ? null : f64(mirrored, 'mirrored')));
}
