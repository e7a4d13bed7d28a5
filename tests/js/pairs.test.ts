// upperTrianglePairs / symmetricMatrix (exported) check their arguments: a negative, fractional or
// string n gave a garbage pair list, mismatched or out-of-range pairs a silently zero matrix, and a
// matrix too big for any typed array a bare RangeError (also from the pool).
import { describe, expect, it } from 'vitest';

import { createDistancePool, createLieshape, LieshapeError, symmetricMatrix, upperTrianglePairs } from '../../dist/index.js';
import { expectLieshapeError } from './helpers.js';

const expectError = expectLieshapeError;

describe('pairs of a distance matrix', () => {
  it('n must be an integer >= 0', () => {
    expectError(() => upperTrianglePairs(-1), 'InvalidArgument', /upperTrianglePairs: n \(the number of curves\) must be an integer >= 0, got -1/);
    expectError(() => upperTrianglePairs(2.5), 'InvalidArgument', /got 2\.5/);
    expectError(() => upperTrianglePairs('3' as never), 'InvalidArgument', /got the string '3'/);
    expect(Array.from(upperTrianglePairs(3))).toEqual([0, 1, 0, 2, 1, 2]);
    expect(upperTrianglePairs(0).length).toBe(0);
    expect(upperTrianglePairs(1).length).toBe(0);
  });

  it('symmetricMatrix refuses distances that do not match the pairs, and pairs out of range', () => {
    const pairs = upperTrianglePairs(3);
    expectError(() => symmetricMatrix(3, pairs, new Float64Array(5)), 'InvalidArgument', /5 distances for 6 pair indices \(3 pairs\)/);
    expectError(() => symmetricMatrix(2, new Int32Array([0, 5]), new Float64Array([1])), 'InvalidArgument', /pair 0 = \(0, 5\) is out of range for 2 curves/);
    expectError(() => symmetricMatrix(2, [0, 1] as never, new Float64Array([1])), 'InvalidArgument', /pairs must be an Int32Array, got an array/);
    expect(Array.from(symmetricMatrix(3, pairs, new Float64Array([1, 2, 3])))).toEqual([0, 1, 2, 1, 0, 3, 2, 3, 0]);
  });

  it('a matrix too big to allocate is a ResourceLimit naming its size, also from the pool, which stays usable', async () => {
    expectError(() => upperTrianglePairs(70000), 'ResourceLimit', /a distance matrix of 70000 curves \(2449965000 pairs; 36\.5 GiB as an n x n Float64Array\) is too big: its pair list would have more than 2\^31 - 1 indices \(at most 46341 curves\)/);
    const ls = await createLieshape();
    const c = ls.syntheticCurve('SO3', 1, 1);
    const pool = await createDistancePool({ size: 1 });
    try {
      await expect(pool.distanceMatrix(Array<typeof c>(70000).fill(c))).rejects.toThrow(/a distance matrix of 70000 curves/);
      expect(Array.from(await pool.distanceMatrix([c, c]))).toEqual([0, 0, 0, 0]);
    } finally {
      await pool.dispose();
      ls.dispose();
    }
  });
});
