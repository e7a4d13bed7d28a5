/**
 * The main API object: one instance of the wasm module with its own heap.
 * @module
 */
import { checked, describeValue, invalid, LieshapeError, type LieshapeErrorKind } from './errors.js';
import { attached, checkMirrored, type Curve, type CurveLayout, type GroupKind, makeCurve, toFloat64 } from './curve.js';
import {
  ALIGN_OPTION_NAMES,
  type AlignOptions,
  checkOptions,
  DEFAULT_GEODESIC_OPTIONS,
  type GeodesicAlignOptions,
  type PresetName,
  SRVT_OPTION_NAMES,
  type SrvtOptions,
  withDefaults,
} from './options.js';
import { symmetricMatrix, upperTrianglePairs } from './pairs.js';
import type { RawCurveSet, RawModule } from './raw.js';
import type { Alignment, DpTrace, GeodesicAlignment, GroupElement, HeapStats, Matrix, PairError, Srvt } from './results.js';
import { instantiateRaw, type WasmSource } from './loader.js';
import * as mocap from './mocap.js';
import * as signature from './signature.js';
import * as analysis from './analysis.js';
import * as synthetic from './synthetic.js';
import * as search from './search.js';
import * as shape from './shape.js';
import { presetInfo, presetNames, type PresetInfo } from './preset.js';
import { bindMethods, checkConstruct, checkOwnerLive, CONSTRUCT, retire } from './handles.js';

declare global {
  // Symbol.dispose / Symbol.asyncDispose (TC39 explicit resource management; Node >= 20 and
  // current browsers have them) for projects whose lib has no ESNext.Disposable, as @types/node does.
  interface SymbolConstructor {
    readonly dispose: unique symbol;
    readonly asyncDispose: unique symbol;
  }
}

/** Options of {@link Lieshape.curveSet} and {@link Lieshape.distanceMatrix}. */
export interface CurveSetOptions {
  /**
   * Mirror invariance: the mirrored curve of every curve (same order; a clip's
   * `curve({ ..., mirrored: true })`). A pair's distance is then the smaller of d_S*(c_i, c_j) and
   * d_S*(c_i, mirror c_j), as `lieshape distances --mirror` computes it; each pair costs two DPs.
   */
  mirrored?: readonly Curve[];
}

/**
 * Curves converted and validated once inside wasm, for many alignments among them. Holds wasm
 * memory until {@link CurveSet.dispose} (also available as `using` / Symbol.dispose).
 */
export class CurveSet {
  #raw: RawModule;
  #set: RawCurveSet | null;
  /** Number of curves. */
  readonly size: number;

  /** Made by {@link Lieshape.curveSet}; plain JS `new CurveSet()` throws. */
  private constructor(token: typeof CONSTRUCT, raw: RawModule, curves: readonly Curve[], options?: CurveSetOptions) {
    checkConstruct(token, 'CurveSet', 'ls.curveSet(curves)');
    if (!Array.isArray(curves)) invalid(`curves must be an array of curves, got ${describeValue(curves)}`);
    const mirrored = checkMirrored(checkOptions(options, ['mirrored'], 'curve set option').mirrored, curves.length);
    this.#raw = raw;
    const set = new raw.CurveSet();
    try {
      curves.forEach((c, i) => checked(raw, set.add(attached(c, `curve ${i}`))));
      mirrored?.forEach((c, i) => checked(raw, set.addMirrored(attached(c, `mirrored curve ${i}`))));
    } catch (e) {
      set.delete();
      throw e;
    }
    this.#set = set;
    this.size = curves.length;
    bindMethods(this);
  }

  /** @internal */
  static create(raw: RawModule, curves: readonly Curve[], options?: CurveSetOptions): CurveSet {
    return new CurveSet(CONSTRUCT, raw, curves, options);
  }

  #live(): RawCurveSet {
    if (this.#set === null) throw new LieshapeError('InvalidArgument', 'this CurveSet has been disposed');
    checkOwnerLive(this.#raw, 'CurveSet');
    return this.#set;
  }

  /** Distances d_S*(c_i, c_j) for pairs (i0, j0, i1, j1, ...): align c_j to c_i. */
  alignPairs(pairs: Int32Array, options?: AlignOptions): Float64Array {
    if (!(pairs instanceof Int32Array)) invalid(`pairs must be an Int32Array, got ${describeValue(pairs)}`);
    const o = checkOptions(options, ALIGN_OPTION_NAMES, 'alignment option');
    return checked(this.#raw, this.#live().alignPairs(pairs, o));
  }

  /**
   * Like {@link alignPairs}, but a pair that cannot be computed (e.g. a size limit) does not throw:
   * its distance is NaN and it is listed in `errors` with the reason. Bad `pairs` or options
   * still throw.
   */
  alignPairsReport(pairs: Int32Array, options?: AlignOptions): { distances: Float64Array; errors: PairError[] } {
    if (!(pairs instanceof Int32Array)) invalid(`pairs must be an Int32Array, got ${describeValue(pairs)}`);
    const o = checkOptions(options, ALIGN_OPTION_NAMES, 'alignment option');
    const r = checked(this.#raw, this.#live().alignPairsReport(pairs, o));
    return {
      distances: r.distances,
      errors: r.errors.map((e) => ({ i: pairs[2 * e.pair]!, j: pairs[2 * e.pair + 1]!, kind: e.kind as LieshapeErrorKind, message: e.message })),
    };
  }

  /** The symmetric distance matrix (row-major, zero diagonal), entry (i, j), i < j, = align c_j to c_i. */
  distanceMatrix(options?: AlignOptions): Float64Array {
    const pairs = upperTrianglePairs(this.size);
    return symmetricMatrix(this.size, pairs, this.alignPairs(pairs, options));
  }

  /** Frees the wasm memory. Idempotent. */
  dispose(): void {
    this.#set?.delete();
    this.#set = null;
  }

  [Symbol.dispose](): void {
    this.dispose();
  }
}

/**
 * One instance of the lieshape wasm module (its own heap). Create it with {@link createLieshape}.
 * Every operation is a method of the instance; the handles it returns ({@link CurveSet},
 * {@link MocapClip}) and the instance itself have `dispose()` and `Symbol.dispose`.
 */
export class Lieshape {
  #raw: RawModule | null;

  /** Made by {@link createLieshape} / {@link init}; plain JS `new Lieshape()` throws. */
  private constructor(token: typeof CONSTRUCT, raw: RawModule) {
    checkConstruct(token, 'Lieshape', 'await createLieshape() (or await init() for the shared instance)');
    this.#raw = raw;
    bindMethods(this);
  }

  /** @internal */
  static create(raw: RawModule): Lieshape {
    return new Lieshape(CONSTRUCT, raw);
  }

  /** The raw embind module. @internal */
  get raw(): RawModule {
    if (this.#raw === null) throw new LieshapeError('InvalidArgument', 'this Lieshape instance has been disposed');
    return this.#raw;
  }

  /**
   * Drops this instance's wasm module so that its memory can be reclaimed; later calls throw, and
   * so do the handles created from it ({@link CurveSet}, {@link MocapClip}): dispose them first.
   * Idempotent.
   */
  dispose(): void {
    if (this.#raw !== null) retire(this.#raw);
    this.#raw = null;
  }

  /** True once {@link Lieshape.dispose} was called. */
  get disposed(): boolean {
    return this.#raw === null;
  }

  [Symbol.dispose](): void {
    this.dispose();
  }

  /** Version of the C++ core. */
  get version(): string {
    return checked(this.raw, this.raw.version());
  }

  /** Which optional core features this build binds. */
  get features(): { mocap: boolean; signature: boolean; synthetic: boolean; geodesicAlignment: boolean; analysis: boolean; study: boolean } {
    const has = (name: string) => typeof this.raw[name] === 'function';
    return {
      mocap: has('parseAsf'),
      signature: has('logSignature'),
      synthetic: has('syntheticCurve'),
      geodesicAlignment: has('alignGeodesic'),
      analysis: has('kMedoids'),
      study: has('studyPreset'),
    };
  }

  // ---- presets ----------------------------------------------------------------------------

  /** The names of the study presets. */
  presets(): PresetName[] {
    return presetNames(this.raw);
  }

  /** What a study preset sets, for each method (as the core defines it; display only). */
  preset(name: PresetName): PresetInfo {
    return presetInfo(this.raw, name);
  }

  // ---- Lie groups -------------------------------------------------------------------------

  /** exp: so(3) -> SO(3) (Rodrigues, 2.23); omega has 3 numbers, the result is row-major 3x3. */
  so3Exp(omega: ArrayLike<number>): Float64Array {
    return checked(this.raw, this.raw.so3Exp(toFloat64(omega, 'so3Exp: omega')));
  }
  /** log: SO(3) -> so(3) (2.24); |result| in [0, pi]. */
  so3Log(R: ArrayLike<number>): Float64Array {
    return checked(this.raw, this.raw.so3Log(toFloat64(R, 'so3Log: R')));
  }
  /** exp: se(3) -> SE(3); xi = (omega, v); the result is 12 numbers (R row-major, t). */
  se3Exp(xi: ArrayLike<number>): Float64Array {
    return checked(this.raw, this.raw.se3Exp(toFloat64(xi, 'se3Exp: xi')));
  }
  /** log: SE(3) -> se(3); g = 12 numbers (R row-major, t); the result is (omega, v). */
  se3Log(g: ArrayLike<number>): Float64Array {
    return checked(this.raw, this.raw.se3Log(toFloat64(g, 'se3Log: g')));
  }
  /** The nearest rotation to a 3x3 matrix (row-major). */
  projectToSO3(M: ArrayLike<number>): Float64Array {
    return checked(this.raw, this.raw.projectToSO3(toFloat64(M, 'projectToSO3: M')));
  }

  // ---- curves -----------------------------------------------------------------------------

  /**
   * A curve in SO(3)^n from row-major 3x3 rotations, sample-major then factor
   * (`rotations.length = samples * factors * 9`). Validated by the core (orthogonality, grid).
   */
  so3Curve(rotations: ArrayLike<number>, layout: CurveLayout): Curve {
    return this.validateCurve(makeCurve('SO3', rotations, null, layout));
  }

  /**
   * A curve in SE(3)^n from rotations (as in {@link so3Curve}) and translations
   * (`samples * factors * 3`, sample-major then factor).
   */
  se3Curve(rotations: ArrayLike<number>, translations: ArrayLike<number>, layout: CurveLayout): Curve {
    return this.validateCurve(makeCurve('SE3', rotations, translations, layout));
  }

  /** Checks a curve object in the core; returns it unchanged or throws a LieshapeError. */
  validateCurve(curve: Curve): Curve {
    checked(this.raw, this.raw.validateCurve(attached(curve, 'curve')));
    return curve;
  }

  /**
   * Parses the CLI's curve CSV (s, then per factor R row-major [, t]); `file` names it in errors.
   * `group`: default what the text's first line says (as {@link curveToCsv} writes it), else 'SO3'.
   */
  parseCurveCsv(text: string, options: { group?: GroupKind; file?: string } = {}): Curve {
    if (typeof text !== 'string') invalid(`parseCurveCsv: text must be a string, got ${describeValue(text)}`);
    checkOptions(options, ['group', 'file'], 'CSV option');
    return checked(this.raw, this.raw.parseCurveCsv(text, options.file ?? '<input>', options.group ?? ''));
  }

  /** The curve in the CLI's CSV format (17 significant digits; round-trips exactly). */
  curveToCsv(curve: Curve): string {
    return checked(this.raw, this.raw.writeCurveCsv(attached(curve, 'curve')));
  }

  /** The piecewise-geodesic curve (3.1) sampled at a new grid. */
  resample(curve: Curve, grid: ArrayLike<number>): Curve {
    return checked(this.raw, this.raw.resampleCurve(attached(curve, 'curve'), toFloat64(grid, 'resample: grid')));
  }

  /** c o phi on c's grid (3.6-3.7); phi has one value per sample, non-decreasing from 0 to 1. */
  reparameterize(curve: Curve, phi: ArrayLike<number>): Curve {
    return checked(this.raw, this.raw.reparameterizeCurve(attached(curve, 'curve'), toFloat64(phi, 'reparameterize: phi')));
  }

  /** c(t) c(0)^-1, the curve moved to start at the identity (2.15). */
  rightTranslateToIdentity(curve: Curve): Curve {
    return checked(this.raw, this.raw.rightTranslateToIdentity(attached(curve, 'curve')));
  }

  /** The piecewise-geodesic curve (3.1) at t in [0, 1]. */
  evaluate(curve: Curve, t: number): GroupElement {
    if (typeof t !== 'number') invalid(`evaluate: t must be a number, got ${describeValue(t)}`);
    return checked(this.raw, this.raw.evaluateCurve(attached(curve, 'curve'), t));
  }

  /** Right logarithmic derivatives eta_k (3.4), one row per segment. */
  rightLogDerivative(curve: Curve): Matrix {
    return checked(this.raw, this.raw.rightLogDerivative(attached(curve, 'curve')));
  }

  /** The SRVT (3.8). */
  srvt(curve: Curve, options?: SrvtOptions): Srvt {
    const o = checkOptions(options, SRVT_OPTION_NAMES, 'SRVT option');
    return checked(this.raw, this.raw.srvt(attached(curve, 'curve'), o));
  }

  /** d_P(a, b) = ||R(a) - R(b)||_L2 (2.13), no alignment. */
  dP(a: Curve, b: Curve, options?: SrvtOptions): number {
    const o = checkOptions(options, SRVT_OPTION_NAMES, 'SRVT option');
    return checked(this.raw, this.raw.dP(attached(a, 'curve a'), attached(b, 'curve b'), o));
  }

  // ---- alignment --------------------------------------------------------------------------

  /**
   * Aligns curve b to curve a by SRVT + dynamic programming (thesis Algorithm 1), at the
   * resolution policy's common sample count (the curves' `seconds` count, as in a distance matrix).
   */
  align(a: Curve, b: Curve, options?: AlignOptions): Alignment {
    const o = checkOptions(options, ALIGN_OPTION_NAMES, 'alignment option');
    return checked(this.raw, this.raw.alignDp(attached(a, 'curve a'), attached(b, 'curve b'), o));
  }

  /**
   * The exact DP between a and b (each at its own samples, at most 65) recorded node by node:
   * every node's candidates from (3.30) with their edge energies (3.26) and totals, the minimum
   * (3.29) and the optimal path. For teaching; the numbers are the recursion's own. Takes the
   * alignment options (`exact` and the resolution policy do not apply: no resampling is done).
   */
  traceDp(a: Curve, b: Curve, options?: AlignOptions): DpTrace {
    const o = checkOptions(options, ALIGN_OPTION_NAMES, 'alignment option');
    return checked(this.raw, this.raw.traceDp(attached(a, 'curve a'), attached(b, 'curve b'), o));
  }

  /**
   * Aligns g to h by geodesic interpolation (thesis 3.4): minimises (3.44)
   * C(phi) = sum_k ||log(g(phi(s_k))^-1 h(s_k))||^2 over monotone piecewise-linear phi with
   * Levenberg-Marquardt and seeded restarts. With g = c^eq and h = c^eq o phi_j, phi estimates phi_j.
   */
  alignGeodesic(g: Curve, h: Curve, options?: GeodesicAlignOptions): GeodesicAlignment {
    const o = withDefaults<GeodesicAlignOptions>(options, DEFAULT_GEODESIC_OPTIONS, 'geodesic alignment option');
    if (typeof this.raw['alignGeodesic'] !== 'function')
      throw new LieshapeError('InvalidArgument', 'this lieshape build has no geodesic alignment binding');
    return checked(this.raw, this.raw.alignGeodesic(attached(g, 'curve g'), attached(h, 'curve h'), o));
  }

  /** C(phi) of (3.44) for phi given on h's grid. */
  geodesicCost(g: Curve, h: Curve, phi: ArrayLike<number>, rotationWeight = DEFAULT_GEODESIC_OPTIONS.rotationWeight): number {
    return checked(this.raw, this.raw.geodesicCost(attached(g, 'curve g'), attached(h, 'curve h'), toFloat64(phi, 'geodesicCost: phi'), rotationWeight));
  }

  /**
   * The best `top` non-overlapping windows [start, end) of `recording` matching the whole of
   * `query` (open-begin / open-end DP), best (smallest distance)
   * first; fewer when fewer fit. Both curves must lie in the same group and be sampled uniformly,
   * except a curve with a duration (`seconds`) that the resolution policy searches at fewer
   * samples: it is resampled onto a uniform grid first (cpp/align/search_resolution.hpp, rule 1).
   * Throws LieshapeError for bad options, different groups, or a recording too short for the
   * query at the DP depth (a window may be at most depth times shorter than the query).
   */
  searchSubsequence(query: Curve, recording: Curve, options?: search.SearchOptions): search.SubsequenceMatch[] {
    return search.searchSubsequence(this.raw, query, recording, options);
  }

  /** d_S*(a, b): the distance of {@link align}. */
  distance(a: Curve, b: Curve, options?: AlignOptions): number {
    return this.align(a, b, { ...options, aligned: false }).distance;
  }

  /** Curves held in wasm for many alignments; call dispose() when done. */
  curveSet(curves: readonly Curve[], options?: CurveSetOptions): CurveSet {
    return CurveSet.create(this.raw, curves, options);
  }

  /**
   * The symmetric n x n distance matrix (row-major Float64Array, zero diagonal), entry (i, j) for
   * i < j = d_S* of aligning curve j to curve i; single-threaded. For many curves use
   * {@link createDistancePool}, which returns the identical matrix.
   */
  distanceMatrix(curves: readonly Curve[], options?: AlignOptions, setOptions?: CurveSetOptions): Float64Array {
    const set = this.curveSet(curves, setOptions);
    try {
      return set.distanceMatrix(options);
    } finally {
      set.dispose();
    }
  }

  // ---- motion capture ----------------------------------------------------------------------

  /**
   * Parses an ASF skeleton and an AMC motion into a {@link MocapClip} (holds wasm memory until
   * its dispose()). Errors are a LieshapeError of kind 'ParseError' with `file`, `line`, `field`.
   */
  loadMocapClip(texts: mocap.MocapTexts): mocap.MocapClip {
    return mocap.loadMocapClip(this.raw, texts);
  }

  /**
   * Parses a BVH file (Biovision Hierarchy: any skeleton, channel order, frame rate) into a
   * {@link MocapClip} that plays and gives curves like an ASF/AMC clip; canonical joints
   * (`joints: 'thesis'`) are found through the joint mapping, so BVH and AMC clips of one motion
   * give the same curves. Errors are a LieshapeError of kind 'ParseError' naming file, line, field.
   */
  loadBvhClip(texts: mocap.BvhText): mocap.MocapClip {
    return mocap.loadBvhClip(this.raw, texts);
  }

  /** Parses an ASF skeleton alone (to validate it early). */
  parseAsf(asfText: string, options: { file?: string } = {}): mocap.SkeletonInfo {
    const o = checkOptions(options, ['file'], 'parseAsf option');
    return mocap.parseAsf(this.raw, asfText, (o['file'] as string | undefined) ?? 'skeleton.asf');
  }

  /**
   * The mirror partner of a canonical (CMU ASF) joint name: `lfemur` -> `rfemur`, `rhumerus` ->
   * `lhumerus`; a joint on the body's midline (`root`, `thorax`, `head`, ...) and a name that is
   * not a canonical joint are their own (cpp/mocap/mirror.hpp). A mirrored curve
   * (`clip.curve({ mirrored: true })`) needs each of its joints' partners among its joints.
   */
  mirrorJointName(name: string): string {
    return mocap.mirrorJointName(this.raw, name);
  }

  /**
   * The joints of `wanted` (canonical names, e.g. `ls.preset('default').dp.joints`) that every
   * clip has, in `wanted`'s order, as `lieshape distances --joints available` keeps them:
   * `jointLists` holds one list per clip, its canonical joints
   * (`clip.jointMapping().joints.map((j) => j.canonical)`). BVH rigs of other tools lack some
   * (LAFAN1, Mixamo and Bandai rigs have no upperneck). With `mirror` (for mirror-invariant
   * curves) a joint whose mirror partner ({@link mirrorJointName}) is left out goes too. Pass the
   * result as `clip.curve({ preset, joints })`.
   */
  commonJoints(jointLists: readonly (readonly string[])[], wanted: readonly string[], options: { mirror?: boolean } = {}): string[] {
    const o = checkOptions(options, ['mirror'], 'commonJoints option');
    if (o['mirror'] !== undefined && typeof o['mirror'] !== 'boolean') invalid(`mirror must be true or false, got ${describeValue(o['mirror'])}`);
    return mocap.commonJoints(this.raw, jointLists, wanted, o['mirror'] === true);
  }

  /**
   * Parses a motion manifest TSV (header `label amc asf start end`, or `label amc asf` for whole
   * files; paths relative to the manifest's folder; zero-based end-exclusive frame ranges, `-` in
   * start and end for a whole file, whose `end` is then null). See also {@link loadStudy}.
   */
  parseManifest(manifestText: string, options: { file?: string } = {}): mocap.ManifestEntry[] {
    const o = checkOptions(options, ['file'], 'parseManifest option');
    return mocap.parseManifest(this.raw, manifestText, (o['file'] as string | undefined) ?? 'manifest.tsv');
  }

  // ---- signatures -------------------------------------------------------------------------

  /** The Lyndon-basis log-signature of a curve (moved to start at the identity first, 4.28). */
  logSignature(curve: Curve, options?: signature.LogSignatureOptions): Float64Array {
    return signature.logSignature(this.raw, curve, options);
  }

  /**
   * The Lyndon-basis log-signature of the piecewise-linear path through points in R^dim
   * (`points`: points x dim numbers, row-major), as iisignature's `logsig`.
   */
  pathLogSignature(points: ArrayLike<number>, options: signature.PathLogSignatureOptions): Float64Array {
    return signature.pathLogSignature(this.raw, toFloat64(points, 'pathLogSignature: points'), options);
  }

  /**
   * The log-signature of a short path (at most 64 points) step by step, for teaching: increments,
   * each segment's exp (4.7), the running Chen product (4.8), log S (4.19) and its Lyndon
   * coordinates (equal to {@link pathLogSignature}).
   */
  signatureSteps(points: ArrayLike<number>, options: signature.PathLogSignatureOptions): signature.SignatureSteps {
    return signature.signatureSteps(this.raw, toFloat64(points, 'signatureSteps: points'), options);
  }

  /** The Lyndon words over `dim` letters of length 1..level, by length then lexicographically (Table 4.1). */
  lyndonWords(dim: number, level: number): signature.LyndonWords {
    return signature.lyndonWords(this.raw, dim, level);
  }

  /** Witt's formula (4.29): the log-signature length, and the Lyndon words per level (Table 4.2). */
  wittDimension(dim: number, level: number): signature.WittDimension {
    return signature.wittDimension(this.raw, dim, level);
  }

  // ---- analysis (chapter 5) -----------------------------------------------------------------

  /**
   * Chapter 5.3's pipeline on a distance matrix (row-major n x n) and on its PCA-cosine matrix:
   * silhouettes with the true labels, k-medoids (k = number of distinct labels by default) with
   * its ARI, classical MDS. Labels are names or integers, one per row.
   */
  analyze(distances: ArrayLike<number>, labels: readonly string[] | ArrayLike<number>, options?: analysis.AnalysisOptions): analysis.AnalysisReport {
    return analysis.analyze(this.raw, distances, labels, options);
  }

  /** k-medoids by FasterPAM (5.2) from the PAM BUILD start. */
  kMedoids(distances: ArrayLike<number>, options: analysis.KMedoidsOptions): { medoids: Int32Array; labels: Int32Array; loss: number } {
    return analysis.kMedoids(this.raw, distances, options);
  }

  /** The PCA-cosine distance matrix (5.1) with `components` principal components (default 4). */
  pcaCosine(distances: ArrayLike<number>, options?: { components?: number }): Float64Array {
    return analysis.pcaCosine(this.raw, distances, options);
  }

  /** Classical multidimensional scaling (5.3-5.6) into `dimensions` (default 2). */
  classicalMds(distances: ArrayLike<number>, options?: { dimensions?: number }): analysis.MdsResult {
    return analysis.classicalMds(this.raw, distances, options);
  }

  /** Silhouettes (5.7) of a labelling (sklearn's silhouette_samples on a precomputed matrix). */
  silhouette(distances: ArrayLike<number>, labels: readonly string[] | ArrayLike<number>): analysis.Silhouette {
    return analysis.silhouette(this.raw, distances, labels);
  }

  /**
   * d(a, b) = || a/|a| - b/|b| || (4.28) between all feature vectors (e.g. log-signatures); row-major
   * n x n. With `mirrored` (the features of each object's mirror, e.g. the log-signature of its
   * mirrored curve) entry (i, j) is the smaller of d(f_i, f_j) and d(f_i, mirrored_j).
   */
  featureDistanceMatrix(features: readonly ArrayLike<number>[], options?: analysis.FeatureDistanceOptions): Float64Array {
    return analysis.featureDistanceMatrix(this.raw, features, options);
  }

  // ---- synthetic curves (chapter 3.3) -------------------------------------------------------

  /** c_first^eq in G^factors, or c_first^eq o phi_{warpSeed} (3.42). */
  syntheticCurve(group: GroupKind, factors: number, first: number, options?: synthetic.SyntheticCurveOptions): Curve {
    return synthetic.syntheticCurve(this.raw, group, factors, first, options);
  }

  /** The synthetic curve whose sample k is the ODE solution at times[k] (e.g. a perturbed grid). */
  syntheticCurveAt(group: GroupKind, factors: number, first: number, times: ArrayLike<number>, options?: synthetic.SyntheticCurveOptions): Curve {
    return synthetic.syntheticCurveAt(this.raw, group, factors, first, times, options);
  }

  /** The thesis's 12 curves for SO(3), SE(3), SO(3)^3 or SE(3)^3 (shape-major). */
  syntheticCurveSet(group: GroupKind, factors: number, options?: synthetic.SyntheticCurveOptions): synthetic.SyntheticCurveSet {
    return synthetic.syntheticCurveSet(this.raw, group, factors, options);
  }

  /** phi_seed and phi'_seed at the points x (3.34-3.40). */
  sineDiffeomorphism(seed: number, x: ArrayLike<number>, options?: synthetic.WarpOptions): synthetic.Warp {
    return synthetic.sineDiffeomorphism(this.raw, seed, x, options);
  }

  /**
   * Chapter 4's truncation study (4.31) on the thesis's 12 synthetic curves of a group: per level,
   * the mean unnormalised log-signature distances within and between shapes, and d_sig*'s separation.
   */
  truncationStudy(group: GroupKind, factors: number, options?: synthetic.TruncationStudyOptions): synthetic.TruncationRow[] {
    return synthetic.truncationStudy(this.raw, group, factors, options);
  }

  /** t_k = s_k + epsilon z_k on the interior points (3.3.4), z_k ~ N(0, 1) from `seed`. */
  perturbedTimes(grid: ArrayLike<number>, epsilon: number, seed: number): Float64Array {
    return synthetic.perturbedTimes(this.raw, grid, epsilon, seed);
  }

  // ---- shape statistics ----------------------------------------------------------------------

  /**
   * The elastic mean (or median) of >= 1 curves of one group, with every curve's alignment to it.
   * The iteration starts at the medoid and stops when the Frechet function F = (1/n) sum d_i^2
   * (median: (1/n) sum d_i) decreases by less than `tolerance` of its value, or increases.
   * Every curve is first resampled to the set's common sample count (the resolution policy,
   * with the curves' `seconds`).
   */
  elasticMean(curves: readonly Curve[], options?: shape.ElasticMeanOptions): shape.ElasticMean {
    return shape.elasticMean(this.raw, curves, options);
  }

  /** The elastic mean of >= 2 curves and the elastic PCA of their aligned SRVTs at it. */
  elasticModes(curves: readonly Curve[], options?: shape.ElasticMeanOptions, pca?: shape.ElasticPcaOptions): { mean: shape.ElasticMean; pca: shape.ElasticPca } {
    return shape.elasticModes(this.raw, curves, options, pca);
  }

  /**
   * Joint positions of an ASF skeleton posed by a curve of joint-local rotations (e.g. a mean or
   * mode curve) at curve parameters `options.times`: Float32Array(times x bones x 6), per bone
   * start xyz then end xyz like {@link MocapClip.jointPositions}. Bone lengths come from the
   * skeleton; bones not among `joints` keep their rest rotation and the root stays in place.
   */
  skeletonFromRotationCurve(skeleton: shape.PoseSkeleton, curve: Curve, options: shape.PoseOptions): Float32Array {
    return shape.skeletonFromRotationCurve(this.raw, skeleton, curve, options);
  }

  /** Memory statistics of this instance. */
  heapStats(): HeapStats {
    return checked(this.raw, this.raw.heapStats());
  }
}


/** Options of {@link createLieshape}. */
export type CreateOptions = WasmSource;

/**
 * Loads and instantiates the wasm module (compiled once per thread and cached; each call gets its
 * own instance and heap). Works in browsers, Web Workers and Node >= 20.
 */
export async function createLieshape(options: CreateOptions = {}): Promise<Lieshape> {
  const o = checkOptions(options, ['wasmModule', 'wasmBinary', 'wasmUrl'] satisfies (keyof CreateOptions)[], 'create option') as CreateOptions;
  return Lieshape.create(await instantiateRaw(o));
}

let shared: Promise<Lieshape> | undefined;
let sharedInstance: Lieshape | undefined;
/** The options the shared instance was made with. */
let sharedOptions: CreateOptions = {};

/** Whether `o` asks for the same source as `made` (no options ask for none in particular). */
function sameSource(o: CreateOptions, made: CreateOptions): boolean {
  const url = (u: CreateOptions['wasmUrl']) => (u === undefined ? undefined : String(u));
  return Object.keys(o).length === 0 || (o.wasmModule === made.wasmModule && o.wasmBinary === made.wasmBinary && url(o.wasmUrl) === url(made.wasmUrl));
}

/**
 * The shared default instance (created on first call, and again after it was disposed). Options
 * apply to the call that creates it; a later call with other options throws (they would be
 * ignored): use {@link createLieshape} for an instance of your own.
 */
export async function init(options: CreateOptions = {}): Promise<Lieshape> {
  if (sharedInstance?.disposed) {
    shared = undefined;
    sharedInstance = undefined;
  }
  const o = checkOptions(options, ['wasmModule', 'wasmBinary', 'wasmUrl'] satisfies (keyof CreateOptions)[], 'create option') as CreateOptions;
  if (shared !== undefined && !sameSource(o, sharedOptions))
    throw new LieshapeError(
      'InvalidArgument',
      `init(): the shared instance was already made with ${Object.keys(sharedOptions).length === 0 ? 'the default .wasm' : `options ${Object.keys(sharedOptions).join(', ')}`}, and these options would be ignored: pass them to the first init() call, or call createLieshape(options) for an instance of your own`,
    );
  if (shared === undefined) sharedOptions = o;
  shared ??= createLieshape(o).then(
    (ls) => (sharedInstance = ls),
    (e: unknown) => {
      shared = undefined;
      throw e;
    },
  );
  return shared;
}
