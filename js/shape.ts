/**
 * Elastic statistics of a set of curves (cpp/shape/): the Karcher mean or the Weiszfeld median in
 * SRVT space, every curve's alignment to it (its warp phi_i and distance), and elastic (tangent)
 * PCA with the curves at mean + t sigma along each component. Bindings: wasm/bind_shape.cpp.
 *
 * The iteration starts at the medoid, and stops when the Frechet function F = (1/n) sum d_i^2
 * (median: (1/n) sum d_i) decreases by less than `tolerance` of its value, or increases (that
 * candidate is discarded); `history` reports every iteration.
 * @module
 */
import { checked, LieshapeError } from './errors.js';
import type { Curve } from './curve.js';
import type { Lieshape } from './lieshape.js';
import { DEFAULT_ALIGN_OPTIONS, withDefaults, type AlignOptions } from './options.js';
import type { Matrix, RawModule } from './raw.js';

export interface ElasticMeanOptions {
  /** DP alignment options (default: those of `ls.align`). */
  alignment?: AlignOptions;
  /** 'mean' (default, Karcher) or 'median' (Weiszfeld). */
  statistic?: 'mean' | 'median';
  /** At most this many updates (default 20). */
  maxIterations?: number;
  /** Stop when F decreases by less than this fraction of its value (default 1e-3). */
  tolerance?: number;
  /** Centre the mean's parameterisation so that the warps average to the identity (default true). */
  centre?: boolean;
  /** Index of the starting curve (default: the medoid, which costs n^2 alignments). */
  initial?: number;
  /**
   * Called after each alignment: iteration -1 is the medoid search (total n^2), k >= 0 the
   * alignment to the k-th candidate (total n). Return false to cancel (the call throws).
   */
  progress?: (iteration: number, done: number, total: number) => boolean | void;
}

export interface MeanIteration {
  /** F at this iteration's candidate (iteration 0: the start). */
  frechet: number;
  /** L2 distance of the candidate's SRVT from the previous mean's. */
  step: number;
  /** max |mean warp - identity| that the centring removed. */
  warpDeviation: number;
  /** False for a candidate discarded because F did not decrease. */
  accepted: boolean;
}

export interface ElasticMean {
  statistic: 'mean' | 'median';
  /** The mean curve (its grid is the centred parameterisation, generally non-uniform). */
  curve: Curve;
  frechet: number;
  converged: boolean;
  /** The starting curve, and F at every input (when started at the medoid; else empty). */
  initial: number;
  inputFrechet: Float64Array;
  history: MeanIteration[];
  /** The mean's grid, where every phi_i is sampled. */
  grid: Float64Array;
  /** Per input: d(mean, c_i) and phi_i (c_i o phi_i is aligned to the mean). */
  members: { distance: number; phi: Float64Array }[];
}

export interface ElasticPcaOptions {
  /** Components to keep (default 3; at most n - 1). */
  components?: number;
  /** Multiples of sigma for the mode curves (default [-2, -1, 0, 1, 2]). */
  steps?: number[];
  /** Mode curves for the first this many components (default: components). */
  modeComponents?: number;
}

export interface ElasticPca {
  /** Per component: variance lambda_k, and lambda_k / total variance. */
  variance: Float64Array;
  explained: Float64Array;
  totalVariance: number;
  /** n x K scores. */
  scores: Matrix;
  /** The curve at mean + step * sigma along `component` (zero-based). */
  modes: { component: number; step: number; curve: Curve }[];
}

type ShapeRaw = RawModule & {
  elasticMean(
    curves: readonly Curve[],
    o: object,
    pca: object | null,
    progress: ((i: number, d: number, t: number) => boolean | void) | undefined,
  ): (ElasticMean & { pca?: ElasticPca }) | undefined;
};

function shapeRaw(ls: Lieshape): ShapeRaw {
  if (typeof ls.raw['elasticMean'] !== 'function')
    throw new LieshapeError('InvalidArgument', 'this lieshape build has no shape bindings (wasm/bind_shape.cpp)');
  return ls.raw as ShapeRaw;
}

function rawOptions(o: ElasticMeanOptions): object {
  const known = ['alignment', 'statistic', 'maxIterations', 'tolerance', 'centre', 'initial', 'progress'];
  for (const key of Object.keys(o))
    if (!known.includes(key))
      throw new LieshapeError('InvalidArgument', `unknown elastic mean option '${key}' (known: ${known.join(', ')})`);
  const { progress: _progress, ...rest } = o;
  return { ...rest, alignment: withDefaults<AlignOptions>(o.alignment, DEFAULT_ALIGN_OPTIONS, 'alignment option') };
}

/** The elastic mean (or median) of >= 1 curves of one group, with every curve's alignment to it. */
export function elasticMean(ls: Lieshape, curves: readonly Curve[], options: ElasticMeanOptions = {}): ElasticMean {
  const raw = shapeRaw(ls);
  const out = checked(raw, raw.elasticMean(curves, rawOptions(options), null, options.progress));
  delete out.pca;
  return out;
}

/** The elastic mean of >= 2 curves and the elastic PCA of their aligned SRVTs at it. */
export function elasticModes(
  ls: Lieshape,
  curves: readonly Curve[],
  options: ElasticMeanOptions = {},
  pca: ElasticPcaOptions = {},
): { mean: ElasticMean; pca: ElasticPca } {
  const known = ['components', 'steps', 'modeComponents'];
  for (const key of Object.keys(pca))
    if (!known.includes(key))
      throw new LieshapeError('InvalidArgument', `unknown elastic PCA option '${key}' (known: ${known.join(', ')})`);
  const raw = shapeRaw(ls);
  const rawPca = { ...pca, ...(pca.steps ? { steps: Float64Array.from(pca.steps) } : {}) };
  const out = checked(raw, raw.elasticMean(curves, rawOptions(options), rawPca, options.progress));
  const { pca: modes, ...mean } = out;
  if (!modes) throw new LieshapeError('unknown', 'internal error: elastic PCA returned no result');
  return { mean, pca: modes };
}

/**
 * Joint positions of the skeleton of an ASF file posed by a curve of joint-local rotations (a
 * mean or mode curve of `joint_rotation_curve`-style curves) at curve parameters `times`:
 * Float32Array(times x bones x 6), per bone start xyz then end xyz like MocapClip.jointPositions.
 * Bone lengths come from this skeleton; bones not among `joints` keep their rest rotation and
 * the root stays in place (the curve holds no root translation).
 */
export function skeletonFromRotationCurve(
  ls: Lieshape,
  asfText: string,
  asfName: string,
  curve: Curve,
  joints: 'thesis' | readonly string[],
  times: ArrayLike<number>,
  options: { lengthScale?: number } = {},
): Float32Array {
  const raw = shapeRaw(ls) as ShapeRaw & {
    skeletonFromRotationCurve(a: string, n: string, c: Curve, j: unknown, t: Float64Array, o: object): Float32Array | undefined;
  };
  return checked(raw, raw.skeletonFromRotationCurve(asfText, asfName, curve, joints, Float64Array.from(times), options));
}
