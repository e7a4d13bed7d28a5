// The pool's workerUrl option: for bundlers that do not follow new URL('./worker.js',
// import.meta.url) (esbuild, Rollup), the pool worker bundled as its own file and given by URL or
// path works, and a worker script that cannot be started is a LoadError naming it.
import { join, relative } from 'node:path';
import { pathToFileURL } from 'node:url';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { build } from 'rolldown';

import { createDistancePool, createLieshape, type Curve, distanceMatrixParallel, type Lieshape, LieshapeError } from '../../dist/index.js';
import { smoothSo3Curve, tempDir } from './helpers.js';

const distWorker = join(import.meta.dirname, '..', '..', 'dist', 'pool', 'worker.js');
let ls: Lieshape;
let curves: Curve[];
let expected: Float64Array;
const tmp = tempDir();

beforeAll(async () => {
  ls = await createLieshape();
  curves = [1, 2, 3, 4].map((seed) => smoothSo3Curve(ls, 30, 2, seed));
  expected = ls.distanceMatrix(curves);
});
afterAll(() => {
  ls.dispose();
  tmp.cleanup();
});

async function rejection(p: Promise<unknown>): Promise<LieshapeError> {
  const e = await p.then(
    () => null,
    (err: unknown) => err,
  );
  expect(e).toBeInstanceOf(LieshapeError);
  return e as LieshapeError;
}

describe('createDistancePool({ workerUrl })', () => {
  it('runs a worker bundled into one file elsewhere (as an esbuild or Rollup user builds it), also after a worker is replaced', async () => {
    const bundled = join(tmp.dir, 'assets', 'lieshape-pool-worker.js');
    await build({ input: distWorker, platform: 'node', logLevel: 'silent', output: { file: bundled, format: 'esm' } });
    const pool = await createDistancePool({ size: 2, workerUrl: pathToFileURL(bundled) });
    try {
      expect(await pool.distanceMatrix(curves)).toEqual(expected);
      (pool as unknown as { crashWorkerForTesting(index: number): void }).crashWorkerForTesting(0);
      await expect(pool.distanceMatrix(curves)).rejects.toThrow(/stopped/);
      expect(await pool.distanceMatrix(curves)).toEqual(expected);
      expect(pool.restarts).toBe(1);
    } finally {
      await pool.dispose();
    }
  });

  it('takes a path relative to the current directory, and distanceMatrixParallel passes it on', async () => {
    const path = relative(process.cwd(), distWorker);
    expect(await distanceMatrixParallel(curves, {}, { size: 1, workerUrl: path })).toEqual(expected);
  });

  it('a worker script that cannot be started names where it looked and the option', async () => {
    const missing = join(tmp.dir, 'nope', 'worker.js');
    const e = await rejection(createDistancePool({ size: 2, workerUrl: missing }));
    expect(e.kind).toBe('LoadError');
    expect(e.message).toContain(`cannot start the pool worker ${missing}`);
    expect(e.message).toMatch(/Check the workerUrl option/);
    const bad = await rejection(createDistancePool({ size: 1, workerUrl: 42 as never }));
    expect(bad.kind).toBe('InvalidArgument');
    expect(bad.message).toMatch(/workerUrl must be the URL or file path of the pool worker script \(a string or a URL\), got 42$/);
    // the default worker still starts afterwards
    const pool = await createDistancePool({ size: 1 });
    expect(await pool.distanceMatrix(curves)).toEqual(expected);
    await pool.dispose();
  });
});
