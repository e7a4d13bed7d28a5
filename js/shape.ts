/**
 * Elastic statistics of a set of curves (cpp/shape/): the Karcher mean or the Weiszfeld median in
 * SRVT space, every curve's alignment to it (its warp phi_i and distance), and elastic (tangent)
 * PCA with the curves at mean + t sigma along each component. Reached through
 * {@link Lieshape.elasticMean}, {@link Lieshape.elasticModes} and {@link Lieshape.skeletonFromRotationCurve}.
 *
 * The iteration starts at the medoid, and stops when the Frechet function F = (1/n) sum d_i^2
 * (median: (1/n) sum d_i) decreases by less than `tolerance` of its value, or increases (that
 * candidate is discarded); `history` reports every iteration.
 * @module
 */
import { checked, describeValue, invalid, LieshapeError } from './errors.js';
import { attached, type Curve } from './curve.js';
import { ALIGN_OPTION_NAMES, checkOptions, type AlignOptions } from './options.js';
import type { RawModule } from './raw.js';
import type { Matrix } from './results.js';

export interface ElasticMeanOptions {
  /** DP alignment options, a `preset` included (default: those of `ls.align`). */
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

/** The curves of a mean, each refused when detached (the core checks the rest). */
function attachedCurves(curves: readonly Curve[]): readonly Curve[] {
  if (Array.isArray(curves)) curves.forEach((c, i) => attached(c, `curve ${i}`));
  return curves;
}

function shapeRaw(raw: RawModule): ShapeRaw {
  if (typeof raw['elasticMean'] !== 'function') throw new LieshapeError('InvalidArgument', 'this lieshape build has no shape statistics');
  return raw as ShapeRaw;
}

function rawOptions(options: ElasticMeanOptions | undefined): object {
  const o = checkOptions(options, ['alignment', 'statistic', 'maxIterations', 'tolerance', 'centre', 'initial', 'progress'], 'elastic mean option');
  const { progress: _progress, ...rest } = o;
  return { ...rest, alignment: checkOptions(o['alignment'] as AlignOptions | undefined, ALIGN_OPTION_NAMES, 'alignment option') };
}

/** {@link Lieshape.elasticMean}. @internal */
export function elasticMean(r: RawModule, curves: readonly Curve[], options: ElasticMeanOptions = {}): ElasticMean {
  const raw = shapeRaw(r);
  const out = checked(raw, raw.elasticMean(attachedCurves(curves), rawOptions(options), null, options.progress));
  delete out.pca;
  return out;
}

/** {@link Lieshape.elasticModes}. @internal */
export function elasticModes(
  r: RawModule,
  curves: readonly Curve[],
  options: ElasticMeanOptions = {},
  pcaOptions: ElasticPcaOptions = {},
): { mean: ElasticMean; pca: ElasticPca } {
  const pca = checkOptions(pcaOptions, ['components', 'steps', 'modeComponents'], 'elastic PCA option') as ElasticPcaOptions;
  const raw = shapeRaw(r);
  const rawPca = { ...pca, ...(pca.steps ? { steps: Float64Array.from(pca.steps) } : {}) };
  const out = checked(raw, raw.elasticMean(attachedCurves(curves), rawOptions(options), rawPca, options.progress));
  const { pca: modes, ...mean } = out;
  if (!modes) throw new LieshapeError('unknown', 'internal error: elastic PCA returned no result');
  return { mean, pca: modes };
}

/** The skeleton a curve is played on: an ASF text and its file name (for messages). */
export interface PoseSkeleton {
  asf: string;
  /** Default 'skeleton.asf'. */
  asfFile?: string;
}

export interface PoseOptions {
  /** The curve's joints: 'thesis' (its 21) or ASF bone names, one per factor. */
  joints: 'thesis' | readonly string[];
  /** Curve parameters in [0, 1] at which to pose the skeleton. */
  times: ArrayLike<number>;
  /** Multiplies positions (default: metres under the CMU reading). */
  lengthScale?: number;
}

/** {@link Lieshape.skeletonFromRotationCurve}. @internal */
export function skeletonFromRotationCurve(r: RawModule, skeleton: PoseSkeleton, curve: Curve, options: PoseOptions): Float32Array {
  const raw = shapeRaw(r) as ShapeRaw & {
    skeletonFromRotationCurve(a: string, n: string, c: Curve, j: unknown, t: Float64Array, o: object): Float32Array | undefined;
  };
  const s = checkOptions(skeleton, ['asf', 'asfFile'], 'skeleton field');
  const o = checkOptions(options, ['joints', 'times', 'lengthScale'], 'pose option');
  if (typeof s['asf'] !== 'string') invalid(`skeleton.asf (the ASF text) must be a string, got ${describeValue(s['asf'])}`);
  const asfFile = s['asfFile'] === undefined ? 'skeleton.asf' : s['asfFile'];
  if (typeof asfFile !== 'string') invalid(`skeleton.asfFile must be a string, got ${describeValue(asfFile)}`);
  const times = o['times'] as ArrayLike<number> | undefined;
  if (times === undefined || times === null || typeof times.length !== 'number') invalid(`options.times must be an array of curve parameters, got ${describeValue(times)}`);
  const extra = o['lengthScale'] === undefined ? {} : { lengthScale: o['lengthScale'] };
  return checked(raw, raw.skeletonFromRotationCurve(s['asf'], asfFile, attached(curve, 'curve'), o['joints'], Float64Array.from(times), extra));
}
