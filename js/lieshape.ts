/**
 * The main API object: one instance of the wasm module with its own heap.
 * @module
 */
import { checked, invalid, LieshapeError, type LieshapeErrorKind } from './errors.js';
import { type Curve, type CurveLayout, type GroupKind, makeCurve } from './curve.js';
import {
  type AlignOptions,
  checkOptions,
  DEFAULT_ALIGN_OPTIONS,
  DEFAULT_GEODESIC_OPTIONS,
  DEFAULT_SRVT_OPTIONS,
  type GeodesicAlignOptions,
  type SrvtOptions,
  withDefaults,
} from './options.js';
import { symmetricMatrix, upperTrianglePairs } from './pairs.js';
import type { Matrix, RawCurveSet, RawModule } from './raw.js';
import { instantiateRaw, type WasmSource } from './loader.js';

/** The result of aligning curve b to curve a (thesis Algorithm 1). */
export interface Alignment {
  /** d_S*(a, b) as the thesis's code computes it: ||q_a - R(b o phi)||_L2. */
  distance: number;
  /** d_P*(a, b) before alignment. */
  unalignedDistance: number;
  /** The DP objective at the optimum. */
  energy: number;
  /** a's grid s_i ... */
  grid: Float64Array;
  /** ... and phi(s_i) there. */
  phi: Float64Array;
  /** The DP path as interleaved node indices (i0, j0, i1, j1, ...) into solutionGrid1 / solutionGrid2. */
  path: Int32Array;
  solutionGrid1: Float64Array;
  solutionGrid2: Float64Array;
  /** b o phi on a's grid, moved to start at the identity (only with `aligned: true`). */
  aligned?: Curve;
}

/** The result of {@link Lieshape.alignGeodesic}: h(s_k) ~ g(phi(s_k)). */
export interface GeodesicAlignment {
  /** C(phi) (3.44) at the returned phi. */
  cost: number;
  /** C(id), before alignment. */
  identityCost: number;
  /** h's grid s_k ... */
  grid: Float64Array;
  /** ... and phi(s_k). */
  phi: Float64Array;
  /** The warp's nodes x_m = m / K and phi(x_m). */
  nodes: Float64Array;
  nodeValues: Float64Array;
  /** Which start gave the best cost, and every start's cost. */
  bestStart: number;
  startCosts: Float64Array;
  /** Residual evaluations over all starts. */
  evaluations: number;
}

/** The SRVT of a curve: q_k (row k of `q`, weighted coordinates) on [grid[k], grid[k+1]). */
export interface Srvt {
  grid: Float64Array;
  q: Matrix;
}

/** A group element of G^n as plain data: per-factor rotations (and translations for SE3). */
export interface GroupElement {
  rotations: Float64Array;
  translations: Float64Array | null;
}

/** Memory of the wasm instance, for leak checks. */
export interface HeapStats {
  /** Bytes of linear memory (grows, never shrinks). */
  heapSize: number;
  /** Bytes in live malloc blocks. */
  allocated: number;
}

/** A pair of curves whose distance could not be computed, and why. */
export interface PairError {
  /** Indices of the two curves (i < j in a distance matrix). */
  i: number;
  j: number;
  kind: LieshapeErrorKind;
  /** The reason, naming the curves and the limit or problem. */
  message: string;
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

  /** @internal */
  constructor(raw: RawModule, curves: readonly Curve[]) {
    if (!Array.isArray(curves)) invalid('curves must be an array of curves');
    this.#raw = raw;
    const set = new raw.CurveSet();
    try {
      for (const c of curves) checked(raw, set.add(c));
    } catch (e) {
      set.delete();
      throw e;
    }
    this.#set = set;
    this.size = curves.length;
  }

  #live(): RawCurveSet {
    if (this.#set === null) throw new LieshapeError('InvalidArgument', 'this CurveSet has been disposed');
    return this.#set;
  }

  /** Distances d_S*(c_i, c_j) for pairs (i0, j0, i1, j1, ...): align c_j to c_i. */
  alignPairs(pairs: Int32Array, options?: AlignOptions): Float64Array {
    if (!(pairs instanceof Int32Array)) invalid('pairs must be an Int32Array');
    const o = withDefaults<AlignOptions>(options, DEFAULT_ALIGN_OPTIONS, 'alignment option');
    return checked(this.#raw, this.#live().alignPairs(pairs, o));
  }

  /**
   * Like {@link alignPairs}, but a pair that cannot be computed (e.g. a size limit) does not throw:
   * its distance is NaN and it is listed in `errors` with the reason. Bad `pairs` or options
   * still throw.
   */
  alignPairsReport(pairs: Int32Array, options?: AlignOptions): { distances: Float64Array; errors: PairError[] } {
    if (!(pairs instanceof Int32Array)) invalid('pairs must be an Int32Array');
    const o = withDefaults<AlignOptions>(options, DEFAULT_ALIGN_OPTIONS, 'alignment option');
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

/** One instance of the lieshape wasm module. Create it with {@link createLieshape}. */
export class Lieshape {
  /** @internal */
  readonly raw: RawModule;

  /** @internal */
  constructor(raw: RawModule) {
    this.raw = raw;
  }

  /** Version of the C++ core. */
  get version(): string {
    return checked(this.raw, this.raw.version());
  }

  /** Which optional core features this build binds (they land one by one). */
  get features(): { mocap: boolean; signature: boolean; synthetic: boolean; geodesicAlignment: boolean; analysis: boolean } {
    const has = (name: string) => typeof this.raw[name] === 'function';
    return {
      mocap: has('parseAsf'),
      signature: has('logSignature'),
      synthetic: has('syntheticCurve'),
      geodesicAlignment: has('alignGeodesic'),
      analysis: has('kMedoids'),
    };
  }

  // ---- Lie groups -------------------------------------------------------------------------

  /** exp: so(3) -> SO(3) (Rodrigues, 2.23); omega has 3 numbers, the result is row-major 3x3. */
  so3Exp(omega: ArrayLike<number>): Float64Array {
    return checked(this.raw, this.raw.so3Exp(f64(omega)));
  }
  /** log: SO(3) -> so(3) (2.24); |result| in [0, pi]. */
  so3Log(R: ArrayLike<number>): Float64Array {
    return checked(this.raw, this.raw.so3Log(f64(R)));
  }
  /** exp: se(3) -> SE(3); xi = (omega, v); the result is 12 numbers (R row-major, t). */
  se3Exp(xi: ArrayLike<number>): Float64Array {
    return checked(this.raw, this.raw.se3Exp(f64(xi)));
  }
  /** log: SE(3) -> se(3); g = 12 numbers (R row-major, t); the result is (omega, v). */
  se3Log(g: ArrayLike<number>): Float64Array {
    return checked(this.raw, this.raw.se3Log(f64(g)));
  }
  /** The nearest rotation to a 3x3 matrix (row-major). */
  projectToSO3(M: ArrayLike<number>): Float64Array {
    return checked(this.raw, this.raw.projectToSO3(f64(M)));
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
    checked(this.raw, this.raw.validateCurve(curve));
    return curve;
  }

  /** Parses the CLI's curve CSV (s, then per factor R row-major [, t]); `file` names it in errors. */
  parseCurveCsv(text: string, options: { group?: GroupKind; file?: string } = {}): Curve {
    if (typeof text !== 'string') invalid('parseCurveCsv: text must be a string');
    checkOptions(options, ['group', 'file'], 'CSV option');
    return checked(this.raw, this.raw.parseCurveCsv(text, options.file ?? '<input>', options.group ?? 'SO3'));
  }

  /** The curve in the CLI's CSV format (17 significant digits; round-trips exactly). */
  curveToCsv(curve: Curve): string {
    return checked(this.raw, this.raw.writeCurveCsv(curve));
  }

  /** The piecewise-geodesic curve (3.1) sampled at a new grid. */
  resample(curve: Curve, grid: ArrayLike<number>): Curve {
    return checked(this.raw, this.raw.resampleCurve(curve, f64(grid)));
  }

  /** c o phi on c's grid (3.6-3.7); phi has one value per sample, non-decreasing from 0 to 1. */
  reparameterize(curve: Curve, phi: ArrayLike<number>): Curve {
    return checked(this.raw, this.raw.reparameterizeCurve(curve, f64(phi)));
  }

  /** c(t) c(0)^-1, the curve moved to start at the identity (2.15). */
  rightTranslateToIdentity(curve: Curve): Curve {
    return checked(this.raw, this.raw.rightTranslateToIdentity(curve));
  }

  /** The piecewise-geodesic curve (3.1) at t in [0, 1]. */
  evaluate(curve: Curve, t: number): GroupElement {
    if (typeof t !== 'number') invalid('evaluate: t must be a number');
    return checked(this.raw, this.raw.evaluateCurve(curve, t));
  }

  /** Right logarithmic derivatives eta_k (3.4), one row per segment. */
  rightLogDerivative(curve: Curve): Matrix {
    return checked(this.raw, this.raw.rightLogDerivative(curve));
  }

  /** The SRVT (3.8). */
  srvt(curve: Curve, options?: SrvtOptions): Srvt {
    const o = withDefaults<SrvtOptions>(options, DEFAULT_SRVT_OPTIONS, 'SRVT option');
    return checked(this.raw, this.raw.srvt(curve, o));
  }

  /** d_P(a, b) = ||R(a) - R(b)||_L2 (2.13), no alignment. */
  dP(a: Curve, b: Curve, options?: SrvtOptions): number {
    const o = withDefaults<SrvtOptions>(options, DEFAULT_SRVT_OPTIONS, 'SRVT option');
    return checked(this.raw, this.raw.dP(a, b, o));
  }

  // ---- alignment --------------------------------------------------------------------------

  /** Aligns curve b to curve a by SRVT + dynamic programming (thesis Algorithm 1). */
  align(a: Curve, b: Curve, options?: AlignOptions): Alignment {
    const o = withDefaults<AlignOptions>(options, DEFAULT_ALIGN_OPTIONS, 'alignment option');
    return checked(this.raw, this.raw.alignDp(a, b, o));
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
    return checked(this.raw, this.raw.alignGeodesic(g, h, o));
  }

  /** C(phi) of (3.44) for phi given on h's grid. */
  geodesicCost(g: Curve, h: Curve, phi: ArrayLike<number>, rotationWeight = DEFAULT_GEODESIC_OPTIONS.rotationWeight): number {
    return checked(this.raw, this.raw.geodesicCost(g, h, f64(phi), rotationWeight));
  }

  /** d_S*(a, b): the distance of {@link align}. */
  distance(a: Curve, b: Curve, options?: AlignOptions): number {
    return this.align(a, b, { ...options, aligned: false }).distance;
  }

  /** Curves held in wasm for many alignments; call dispose() when done. */
  curveSet(curves: readonly Curve[]): CurveSet {
    return new CurveSet(this.raw, curves);
  }

  /**
   * The symmetric n x n distance matrix (row-major Float64Array, zero diagonal), entry (i, j) for
   * i < j = d_S* of aligning curve j to curve i; single-threaded. For many curves use
   * {@link createDistancePool}, which returns the identical matrix.
   */
  distanceMatrix(curves: readonly Curve[], options?: AlignOptions): Float64Array {
    const set = this.curveSet(curves);
    try {
      return set.distanceMatrix(options);
    } finally {
      set.dispose();
    }
  }

  /** Memory statistics of this instance. */
  heapStats(): HeapStats {
    return checked(this.raw, this.raw.heapStats());
  }
}

function f64(a: ArrayLike<number>): Float64Array {
  if (a instanceof Float64Array) return a;
  if (a === null || typeof a !== 'object' || typeof (a as ArrayLike<number>).length !== 'number')
    invalid('expected a Float64Array or an array of numbers');
  return Float64Array.from(a);
}

/** Options of {@link createLieshape}. */
export type CreateOptions = WasmSource;

/**
 * Loads and instantiates the wasm module (compiled once per thread and cached; each call gets its
 * own instance and heap). Works in browsers, Web Workers and Node >= 20.
 */
export async function createLieshape(options: CreateOptions = {}): Promise<Lieshape> {
  checkOptions(options, ['wasmModule', 'wasmBinary', 'wasmUrl'] satisfies (keyof CreateOptions)[], 'create option');
  return new Lieshape(await instantiateRaw(options));
}

let shared: Promise<Lieshape> | undefined;

/** The shared default instance (created on first call). */
export function init(options: CreateOptions = {}): Promise<Lieshape> {
  shared ??= createLieshape(options).catch((e: unknown) => {
    shared = undefined;
    throw e;
  });
  return shared;
}
