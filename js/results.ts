/**
 * Plain-data results of the core's computations.
 * @module
 */
import type { Curve } from './curve.js';
import type { LieshapeErrorKind } from './errors.js';

/** A dense row-major matrix. */
export interface Matrix {
  rows: number;
  cols: number;
  /** rows * cols numbers, row-major. */
  data: Float64Array;
}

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

/**
 * The exact DP of a small pair recorded node by node ({@link Lieshape.traceDp}), for teaching.
 * Nodes (i, j), 0 <= i <= n1, 0 <= j <= n2, are numbered n = i (n2 + 1) + j. Node n's candidates
 * (k, l) from the neighbourhood N(i, j) of (3.30) are entries offsets[n] .. offsets[n + 1] - 1
 * of `k`, `l`, `edge` and `total`, in the recursion's step order.
 */
export interface DpTrace {
  n1: number;
  n2: number;
  /** A(n1, n2), equal to {@link Alignment.energy} of the exact DP at the same samples. */
  energy: number;
  /** The optimal path as interleaved (i0, j0, i1, j1, ...), from (0, 0) to (n1, n2). */
  path: Int32Array;
  /** A(i, j) per node (3.29); Infinity where no path reaches the node. */
  value: Float64Array;
  /** Per node, the index (from offsets[n]) of the minimising candidate (ties: the first); -1 without candidates. */
  chosen: Int32Array;
  offsets: Int32Array;
  k: Int32Array;
  l: Int32Array;
  /** The step's local energy (3.26): E² for energy 'squared', E for 'sum-of-norms', plus λ Ψ (3.28). */
  edge: Float64Array;
  /** A(k, l) + edge; Infinity when (k, l) is unreachable. */
  total: Float64Array;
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
