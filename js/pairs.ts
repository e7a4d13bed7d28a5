/**
 * The pairs a distance matrix needs and how their distances fill it; shared by the
 * single-threaded path and the worker pool, so both fill identical matrices.
 * @module
 */

/**
 * The n(n-1)/2 pairs (i, j), i < j, row by row, as an Int32Array (i0, j0, i1, j1, ...).
 * Entry (i, j) of the matrix is the distance of aligning curve j to curve i.
 */
export function upperTrianglePairs(n: number): Int32Array {
  const pairs = new Int32Array(n * (n - 1));
  let k = 0;
  for (let i = 0; i < n; ++i)
    for (let j = i + 1; j < n; ++j) {
      pairs[k++] = i;
      pairs[k++] = j;
    }
  return pairs;
}

/** The symmetric n x n matrix (row-major, zero diagonal) from distances of `pairs`. */
export function symmetricMatrix(n: number, pairs: Int32Array, distances: Float64Array): Float64Array {
  const m = new Float64Array(n * n);
  for (let k = 0; k < distances.length; ++k) {
    const i = pairs[2 * k]!;
    const j = pairs[2 * k + 1]!;
    m[i * n + j] = distances[k]!;
    m[j * n + i] = distances[k]!;
  }
  return m;
}
