/**
 * The raw embind module. Internal: the public API is {@link Lieshape}.
 * Every function returns `undefined` on a C++ exception and leaves the error for `takeError()`
 * (recorded by the binding layer); `checked()` (errors.ts) turns that into a thrown LieshapeError.
 * @internal
 * @module
 */
import type { RawCurve } from './curve.js';
import type { RawError } from './errors.js';
import type { Alignment, DpTrace, GeodesicAlignment, Matrix } from './results.js';

/** @internal */
export type { RawError } from './errors.js';

/** @internal */
export interface RawCurveSet {
  add(curve: RawCurve): number | undefined;
  addMirrored(curve: RawCurve): number | undefined;
  size(): number | undefined;
  alignPairs(pairs: Int32Array, options: object): Float64Array | undefined;
  alignPairsReport(pairs: Int32Array, options: object): { distances: Float64Array; errors: { pair: number; kind: string; message: string }[] } | undefined;
  delete(): void;
  isDeleted(): boolean;
}

/** @internal */
export interface RawModule {
  takeError(): RawError | null;
  heapStats(): { heapSize: number; allocated: number } | undefined;
  throwForTest(kind: string): undefined;
  version(): string | undefined;

  so3Exp(omega: Float64Array): Float64Array | undefined;
  so3Log(R: Float64Array): Float64Array | undefined;
  se3Exp(xi: Float64Array): Float64Array | undefined;
  se3Log(g: Float64Array): Float64Array | undefined;
  projectToSO3(M: Float64Array): Float64Array | undefined;

  validateCurve(curve: RawCurve): number | undefined;
  parseCurveCsv(text: string, file: string, group: string): RawCurve | undefined;
  writeCurveCsv(curve: RawCurve): string | undefined;
  resampleCurve(curve: RawCurve, grid: Float64Array): RawCurve | undefined;
  reparameterizeCurve(curve: RawCurve, phi: Float64Array): RawCurve | undefined;
  rightTranslateToIdentity(curve: RawCurve): RawCurve | undefined;
  evaluateCurve(curve: RawCurve, t: number): { rotations: Float64Array; translations: Float64Array | null } | undefined;
  rightLogDerivative(curve: RawCurve): Matrix | undefined;
  srvt(curve: RawCurve, options: object): { grid: Float64Array; q: Matrix } | undefined;
  dP(a: RawCurve, b: RawCurve, options: object): number | undefined;

  alignDp(a: RawCurve, b: RawCurve, options: object): RawAlignment | undefined;
  traceDp(a: RawCurve, b: RawCurve, options: object): DpTrace | undefined;
  alignGeodesic(g: RawCurve, h: RawCurve, options: object): GeodesicAlignment | undefined;
  geodesicCost(g: RawCurve, h: RawCurve, phi: Float64Array, rotationWeight: number): number | undefined;

  CurveSet: new () => RawCurveSet;
  /** Cumulative estimated pair costs (batch/pair_cost.hpp at the effective counts), n pairs + 1. */
  estimatedPairCosts(samples: Int32Array, seconds: Float64Array, pairs: Int32Array, options: object): Float64Array | undefined;

  /** Feature bindings that land later are looked up by name (see Lieshape.features). */
  [name: string]: unknown;
}

/** The raw alignment is the public one. @internal */
export type RawAlignment = Alignment;
