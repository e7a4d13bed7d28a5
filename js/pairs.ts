/**
 * The pairs a distance matrix needs and how their distances fill it; shared by the
 * single-threaded path and the worker pool, so both fill identical matrices.
 * @module
 */

import { describeValue, invalid, LieshapeError } from './errors.js';

function checkCount(n: unknown, what: string): number {
  if (typeof n !== 'number' || !Number.isInteger(n) || n < 0) invalid(`${what}: n (the number of curves) must be an integer >= 0, got ${describeValue(n)}`);
  return n;
}

/** Most pair indices (2 per pair) one matrix may have: an Int32Array index, also in wasm (n <= 46341). */
const MAX_PAIR_INDICES = 2 ** 31 - 1;

function tooBig(n: number, why: string): LieshapeError {
  const gib = (n * n * 8) / 2 ** 30;
  return new LieshapeError(
    'ResourceLimit',
    `a distance matrix of ${n} curves (${(n * (n - 1)) / 2} pairs; ${gib.toFixed(1)} GiB as an n x n Float64Array) is too big: ${why}; ` +
      'compute it in parts (curveSet.alignPairs on blocks of pairs) or with fewer curves',
  );
}

/** A typed array of `length`, or a ResourceLimit error saying why a matrix of `n` curves does not fit. */
function allocate<T>(make: (length: number) => T, length: number, n: number): T {
  if (n * (n - 1) > MAX_PAIR_INDICES) throw tooBig(n, `its pair list would have more than 2^31 - 1 indices (at most 46341 curves)`);
  try {
    return make(length);
  } catch (e) {
    if (!(e instanceof RangeError)) throw e;
    throw tooBig(n, `this JavaScript engine cannot allocate it (${e.message})`);
  }
}

/**
 * The n(n-1)/2 pairs (i, j), i < j, row by row, as an Int32Array (i0, j0, i1, j1, ...).
 * Entry (i, j) of the matrix is the distance of aligning curve j to curve i.
 */
export function upperTrianglePairs(n: number): Int32Array {
  checkCount(n, 'upperTrianglePairs');
  const pairs = allocate((l) => new Int32Array(l), n * (n - 1), n);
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
  checkCount(n, 'symmetricMatrix');
  if (!(pairs instanceof Int32Array)) invalid(`symmetricMatrix: pairs must be an Int32Array, got ${describeValue(pairs)}`);
  if (!(distances instanceof Float64Array)) invalid(`symmetricMatrix: distances must be a Float64Array, got ${describeValue(distances)}`);
  if (pairs.length !== 2 * distances.length)
    invalid(`symmetricMatrix: ${distances.length} distances for ${pairs.length} pair indices (${pairs.length / 2} pairs); there must be one distance per pair`);
  const m = allocate((l) => new Float64Array(l), n * n, n);
  for (let k = 0; k < distances.length; ++k) {
    const i = pairs[2 * k]!;
    const j = pairs[2 * k + 1]!;
    if (i < 0 || i >= n || j < 0 || j >= n) invalid(`symmetricMatrix: pair ${k} = (${i}, ${j}) is out of range for ${n} curves`);
    m[i * n + j] = distances[k]!;
    m[j * n + i] = distances[k]!;
  }
  return m;
}
