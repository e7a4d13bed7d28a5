/**
 * lieshape: elastic shape analysis of curves in Lie groups (SO(3)^n, SE(3)^n), from a C++ core
 * compiled to WebAssembly.
 *
 * One API style: the factories are free functions ({@link createLieshape} / {@link init},
 * {@link createDistancePool}, {@link loadStudy}); everything else is a method of the object they
 * return. Every options argument is an object whose unknown names are rejected. Handles
 * ({@link Lieshape}, {@link CurveSet}, {@link MocapClip}, {@link DistancePool}) have `dispose()`
 * and `Symbol.dispose` / `Symbol.asyncDispose`.
 *
 * @example
 * ```ts
 * import { createLieshape } from 'lieshape';
 * const ls = await createLieshape();
 * const a = ls.so3Curve(rotationsA, { factors: 23 });
 * const b = ls.so3Curve(rotationsB, { factors: 23 });
 * const { distance, phi } = ls.align(a, b, { preset: 'default' });
 * ```
 * @module
 */
export { createLieshape, init, Lieshape, CurveSet } from './lieshape.js';
export type { CreateOptions, CurveSetOptions } from './lieshape.js';
export type { Alignment, DpTrace, GeodesicAlignment, Srvt, GroupElement, HeapStats, Matrix, PairError } from './results.js';
export type { Curve, CurveLayout, GroupKind } from './curve.js';
export { uniformGrid, normalizeGrid } from './curve.js';
export type { AlignOptions, GeodesicAlignOptions, SrvtOptions, Energy, Normalization, PresetName } from './options.js';
export { DEFAULT_ALIGN_OPTIONS, DEFAULT_GEODESIC_OPTIONS, DEFAULT_SRVT_OPTIONS } from './options.js';
export type { PresetInfo, PresetMethodInfo } from './preset.js';
export type { SyntheticCurveOptions, WarpOptions, Warp, LabeledCurve, SyntheticCurveSet, TruncationStudyOptions, TruncationRow } from './synthetic.js';
export { MocapClip } from './mocap.js';
export type {
  SkeletonInfo,
  ClipInfo,
  ManifestEntry,
  FrameRangeOptions,
  CurveKind,
  StudyMethod,
  MotionCurveOptions,
  SearchCurveOptions,
  MocapTexts,
  BvhText,
  JointPositionOptions,
  JointMapping,
  JointMappingEntry,
} from './mocap.js';
export type { LogSignatureOptions, PathLogSignatureOptions, LyndonWords, SignatureSteps, WittDimension } from './signature.js';
export { encodeLabels } from './analysis.js';
export type { Clustering, MatrixAnalysis, AnalysisReport, AnalysisOptions, KMedoidsOptions, MdsResult, Silhouette, FeatureDistanceOptions } from './analysis.js';
export { loadStudy } from './study.js';
export type { LoadStudyOptions, NamedText, Study, StudyClip, StudyMethodResult, StudyProgress, LabelledMatrix } from './study.js';
export type { ElasticMean, ElasticMeanOptions, ElasticPca, ElasticPcaOptions, MeanIteration, PoseSkeleton, PoseOptions } from './shape.js';
export { LieshapeError } from './errors.js';
export type { LieshapeErrorKind } from './errors.js';
export { compileWasm, defaultWasmUrl } from './loader.js';
export type { WasmSource, CompiledWasm } from './loader.js';
export { upperTrianglePairs, symmetricMatrix } from './pairs.js';
export { createDistancePool, distanceMatrixParallel, DistancePool } from './pool/pool.js';
export type { PoolOptions, RunOptions, SearchRunOptions, RecordingError, Progress } from './pool/pool.js';
export type { SearchOptions, SubsequenceMatch } from './search.js';
