/**
 * Discrete curves in SO(3)^n and SE(3)^n (thesis 3.1): samples c_0..c_N on a grid
 * 0 = s_0 < ... < s_N = 1, continued between samples by geodesic interpolation.
 * @module
 */
import { describeValue, invalid } from './errors.js';
import { checkOptions } from './options.js';

/** The factor group: rotations SO(3) or rigid motions SE(3). */
export type GroupKind = 'SO3' | 'SE3';

/**
 * A curve in G^n as plain data. Build one with {@link Lieshape.so3Curve} / {@link Lieshape.se3Curve}
 * (which validate it in the C++ core) or get one from a parser; it is a plain object and can be
 * structured-cloned, stored or sent to a worker.
 */
export interface Curve {
  group: GroupKind;
  /** n, the number of factors (joints, bodies). */
  factors: number;
  /** N + 1, the number of samples. */
  samples: number;
  /** The grid s_0 = 0 < ... < s_N = 1, one value per sample. */
  grid: Float64Array;
  /** samples * factors row-major 3x3 rotation matrices: sample-major, then factor. */
  rotations: Float64Array;
  /** samples * factors translations (x, y, z) for SE3; null for SO3. */
  translations: Float64Array | null;
  /**
   * Optional duration in seconds (e.g. (frames - 1) / frame rate). With it the resolution policy
   * compares the curve at `seconds * samplesPerSecond + 1` samples (see {@link AlignOptions}).
   */
  seconds?: number;
  /**
   * True on a curve rescaled to unit SRVT length as a whole ({@link MocapClip.curve} with a preset
   * that does it, or `unitLength: true`). A subsequence search must rescale each window on its own,
   * so it refuses such curves; build them with {@link MocapClip.searchCurve}.
   */
  unitLength?: boolean;
  /**
   * The factor that holds the root joint's orientation, on motion curves from
   * {@link MocapClip.curve} / {@link MocapClip.searchCurve} whose joints include the root. A
   * subsequence search removes the heading through it (the search option `heading`).
   */
  rootFactor?: number;
}

/** The shape of a curve the wasm module reads and writes. @internal */
export type RawCurve = Curve;

/** Where a curve's samples sit and how many factors it has. */
export interface CurveLayout {
  /** Number of factors n. */
  factors: number;
  /**
   * The grid (strictly increasing, from 0 to 1). Default: uniform, s_k = k / N. Any strictly
   * increasing values (frame numbers, seconds) are accepted and mapped affinely onto [0, 1]
   * like the CLI's CSV reader does.
   */
  grid?: ArrayLike<number>;
}

/**
 * The `mirrored` option of a curve set or pool run: undefined, or one curve per curve (each
 * curve's mirror, in the same order). @internal
 */
export function checkMirrored(mirrored: unknown, n: number): readonly Curve[] | undefined {
  if (mirrored === undefined) return undefined;
  if (!Array.isArray(mirrored)) invalid(`mirrored must be an array of curves (one per curve), got ${describeValue(mirrored)}`);
  if (mirrored.length !== n) invalid(`mirrored has ${mirrored.length} curves for ${n} curves (one per curve)`);
  return mirrored as readonly Curve[];
}

/** The uniform grid 0, 1/N, ..., 1 with `samples` = N + 1 points. */
export function uniformGrid(samples: number): Float64Array {
  if (!Number.isInteger(samples) || samples < 2) invalid(`uniformGrid: samples must be an integer >= 2, got ${describeValue(samples)}`);
  const g = new Float64Array(samples);
  const n = samples - 1;
  for (let k = 0; k <= n; ++k) g[k] = k / n;
  return g;
}

/** Maps strictly increasing values affinely onto [0, 1] (as the CLI's CSV reader does). */
export function normalizeGrid(values: ArrayLike<number>): Float64Array {
  refuseDetached(values, 'grid');
  const n = values.length;
  if (n < 2) invalid(`grid must have at least 2 values, got ${n}`);
  const s0 = values[0]!;
  const s1 = values[n - 1]!;
  const g = new Float64Array(n);
  for (let k = 0; k < n; ++k) {
    const v = values[k]!;
    if (!Number.isFinite(v)) invalid(`grid[${k}] is not a finite number`);
    if (k > 0 && !(v > values[k - 1]!)) invalid(`grid is not strictly increasing at index ${k}`);
    g[k] = (v - s0) / (s1 - s0);
  }
  g[0] = 0;
  g[n - 1] = 1;
  return g;
}

/**
 * `a` as a Float64Array (itself when it is one). A plain array must hold numbers only: strings,
 * booleans and nested arrays are refused rather than coerced (`' 1 '` would become 1). @internal
 */
export function toFloat64(a: ArrayLike<number>, what: string): Float64Array {
  refuseDetached(a, what);
  if (a instanceof Float64Array) return a;
  if (a === null || typeof a !== 'object' || typeof a.length !== 'number') invalid(`${what} must be a Float64Array or an array of numbers, got ${describeValue(a)}`);
  if (ArrayBuffer.isView(a)) {
    if (a instanceof BigInt64Array || a instanceof BigUint64Array) invalid(`${what} must hold numbers, not BigInts`);
    return Float64Array.from(a);
  }
  const n = a.length;
  for (let k = 0; k < n; ++k) {
    const v: unknown = a[k];
    if (typeof v !== 'number') invalid(`${what}[${k}] must be a number, got ${describeValue(v)}`);
  }
  return Float64Array.from(a);
}

/**
 * Whether `view`'s ArrayBuffer was transferred away (which empties it). ArrayBuffer.prototype.detached
 * (ES2024) says so; older runtimes (Node 20) refuse to build a view on a detached buffer.
 */
function isDetached(view: ArrayBufferView): boolean {
  if (view.byteLength !== 0) return false;
  const detached = (view.buffer as { detached?: boolean }).detached;
  if (detached !== undefined) return detached;
  try {
    new Uint8Array(view.buffer, 0, 0);
    return false;
  } catch {
    return true;
  }
}

/** Refuses a typed-array argument whose buffer was transferred away (it reads as empty). */
function refuseDetached(values: unknown, what: string): void {
  if (ArrayBuffer.isView(values) && isDetached(values))
    invalid(`${what} is detached: its ArrayBuffer was transferred to a worker (postMessage with a transfer list), which leaves it empty here; pass the values again, or transfer a copy`);
}

/**
 * `c` itself, after refusing it when its arrays were transferred to another thread (postMessage
 * with a transfer list, or a pool run with `transferCurves: true`): a detached array reads as
 * empty, which the core would report as an empty grid or a size mismatch. Every entry point that
 * takes a curve passes it through here; `what` names it as the core does ('curve b', 'query').
 * Anything that is not a curve object is left for the core to describe. @internal
 */
export function attached<T>(c: T, what: string): T {
  if (c === null || typeof c !== 'object') return c;
  const curve = c as Partial<Curve>;
  const fields = (['grid', 'rotations', 'translations'] as const).filter((f) => {
    const a: unknown = curve[f];
    return a instanceof Float64Array && isDetached(a);
  });
  if (fields.length > 0)
    invalid(
      `${what}'s arrays are detached (${fields.join(', ')}): they were transferred to a worker (postMessage with a transfer list, ` +
        'or a DistancePool run with transferCurves: true) and are empty here; make the curve again, or transfer a copy (structuredClone(curve))',
    );
  return c;
}

/** Builds the plain curve object and checks array lengths (the core checks the rest). @internal */
export function makeCurve(
  group: GroupKind,
  rotations: ArrayLike<number>,
  translations: ArrayLike<number> | null,
  layout: CurveLayout,
): Curve {
  if (layout === null || typeof layout !== 'object')
    invalid(`the curve's layout must be an object such as { factors: 23 } (factors per sample; optional grid), got ${describeValue(layout)}`);
  checkOptions(layout, ['factors', 'grid'] satisfies (keyof CurveLayout)[], 'curve layout field');
  const { factors } = layout;
  if (!Number.isInteger(factors) || factors < 1) invalid(`factors must be an integer >= 1, got ${describeValue(factors)}`);
  const R = toFloat64(rotations, 'rotations');
  const perSample = factors * 9;
  if (R.length === 0 || R.length % perSample !== 0)
    invalid(`rotations has ${R.length} numbers, not a whole number of samples of ${factors} factors x 9`);
  const samples = R.length / perSample;
  if (samples < 2) invalid(`a curve needs at least 2 samples; the rotations hold ${samples} (${R.length} numbers = ${samples} x ${factors} factors x 9)`);
  let t: Float64Array | null = null;
  if (group === 'SE3') {
    if (translations == null) invalid('an SE3 curve needs translations');
    t = toFloat64(translations, 'translations');
    if (t.length !== samples * factors * 3)
      invalid(`translations has ${t.length} numbers, expected ${samples * factors * 3} (${samples} samples x ${factors} factors x 3)`);
  }
  const grid = layout.grid === undefined ? uniformGrid(samples) : normalizeGrid(layout.grid);
  if (grid.length !== samples) invalid(`grid has ${grid.length} values but rotations hold ${samples} samples`);
  return { group, factors, samples, grid, rotations: R, translations: t };
}
