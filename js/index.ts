/**
 * lieshape: elastic shape analysis of curves in Lie groups (SO(3)^n, SE(3)^n), from a C++ core
 * compiled to WebAssembly. Start with {@link createLieshape} (or {@link init} for a shared
 * instance); use {@link createDistancePool} for parallel distance matrices.
 *
 * @example
 * ```ts
 * import { createLieshape } from 'lieshape';
 * const ls = await createLieshape();
 * const a = ls.so3Curve(rotationsA, { factors: 23 });
 * const b = ls.so3Curve(rotationsB, { factors: 23 });
 * const { distance, phi } = ls.align(a, b, { depth: 10 });
 * ```
 * @module
 */
export { createLieshape, init, Lieshape, CurveSet } from './lieshape.js';
export type { Alignment, GeodesicAlignment, Srvt, GroupElement, HeapStats, CreateOptions, PairError } from './lieshape.js';
export type { Curve, CurveLayout, GroupKind } from './curve.js';
export { uniformGrid, normalizeGrid } from './curve.js';
export type { AlignOptions, GeodesicAlignOptions, SrvtOptions, Energy, Normalization } from './options.js';
export { DEFAULT_ALIGN_OPTIONS, DEFAULT_GEODESIC_OPTIONS, DEFAULT_SRVT_OPTIONS } from './options.js';
export { syntheticCurve, syntheticCurveAt, syntheticCurveSet, sineDiffeomorphism, perturbedTimes } from './synthetic.js';
export type { SyntheticCurveOptions, WarpOptions, Warp, LabeledCurve, SyntheticCurveSet } from './synthetic.js';
export { MocapClip, loadMocapClip, loadBvhClip, parseAsf, parseManifest } from './mocap.js';
export type {
  SkeletonInfo,
  ClipInfo,
  ManifestEntry,
  FrameRangeOptions,
  CurvePreset,
  MotionCurveOptions,
  JointPositionOptions,
  JointMapping,
  JointMappingEntry,
} from './mocap.js';
export { logSignature, lyndonWords, wittDimension } from './signature.js';
export type { LogSignatureOptions, LyndonWords } from './signature.js';
export { analyzeDistanceMatrix, encodeLabels, featureDistanceMatrix } from './analysis.js';
export type { Clustering, MatrixAnalysis, AnalysisReport, AnalysisOptions } from './analysis.js';
export { elasticMean, elasticModes, skeletonFromRotationCurve } from './shape.js';
export type { ElasticMean, ElasticMeanOptions, ElasticPca, ElasticPcaOptions, MeanIteration } from './shape.js';
export { LieshapeError } from './errors.js';
export type { LieshapeErrorKind } from './errors.js';
export type { Matrix } from './raw.js';
export { compileWasm, defaultWasmUrl } from './loader.js';
export type { WasmSource } from './loader.js';
export { upperTrianglePairs, symmetricMatrix } from './pairs.js';
export { createDistancePool, distanceMatrixParallel, DistancePool } from './pool/pool.js';
export type { PoolOptions, RunOptions, Progress } from './pool/pool.js';
export { searchSubsequence } from './search.js';
export type { SearchOptions, SubsequenceMatch } from './search.js';
