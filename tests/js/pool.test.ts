// The worker pool: identical to the single-threaded matrix, progress, cancel, errors, reuse.
import { afterAll, beforeAll, describe, expect, it } from 'vitest';

import {
  createDistancePool,
  createLieshape,
  type Curve,
  type DistancePool,
  distanceMatrixParallel,
  type Lieshape,
  LieshapeError,
  type Progress,
} from '../../dist/index.js';
import { spawnSync } from 'node:child_process';
import { writeFileSync } from 'node:fs';
import { join } from 'node:path';

import { repoRoot, smoothSe3Curve, smoothSo3Curve, tempDir } from './helpers.js';

let ls: Lieshape;
let curves: Curve[];
let reference: Float64Array;
let pool: DistancePool;
const OPTIONS = { depth: 6 } as const;
const warp = (t: number) => t + 0.5 * Math.sin(2 * Math.PI * t) / (2 * Math.PI);

beforeAll(async () => {
  ls = await createLieshape();
  curves = Array.from({ length: 9 }, (_, i) => smoothSo3Curve(ls, 30 + 3 * i, 3, 1 + (i % 4), i % 2 ? warp : undefined));
  reference = ls.distanceMatrix(curves, OPTIONS);
  pool = await createDistancePool({ size: 2 });
});
afterAll(async () => {
  await pool.dispose();
});

function expectIdentical(m: Float64Array, ref: Float64Array) {
  expect(m).toBeInstanceOf(Float64Array);
  expect(m.length).toBe(ref.length);
  for (let i = 0; i < ref.length; ++i) expect(Object.is(m[i], ref[i])).toBe(true);
}

describe('DistancePool', () => {
  it('returns the single-threaded matrix bit for bit, for any pool and block size', async () => {
    expect(pool.size).toBe(2);
    expectIdentical(await pool.distanceMatrix(curves, OPTIONS), reference);
    expectIdentical(await pool.distanceMatrix(curves, OPTIONS, { blockSize: 1 }), reference);
    expectIdentical(await pool.distanceMatrix(curves, OPTIONS, { blockSize: 7 }), reference);
    expectIdentical(await distanceMatrixParallel(curves, OPTIONS, { size: 3, blockSize: 2 }), reference);
    expectIdentical(await distanceMatrixParallel(curves, OPTIONS, { size: 1 }), reference);
    // distances are real: off-diagonal entries positive
    expect(reference[1]).toBeGreaterThan(0);
  });

  it('leaves the caller\'s curves intact (it sends copies as transferables)', async () => {
    const before = curves.map((c) => c.rotations.slice());
    await pool.distanceMatrix(curves, OPTIONS);
    curves.forEach((c, i) => {
      expect(c.rotations.byteLength).toBeGreaterThan(0);
      expect(c.rotations).toEqual(before[i]);
    });
  });

  it('works for SE(3) curves and trivial sizes', async () => {
    const se3 = [1, 2, 3].map((s) => smoothSe3Curve(ls, 20, 2, s));
    expectIdentical(await pool.distanceMatrix(se3, { depth: 4 }), ls.distanceMatrix(se3, { depth: 4 }));
    expectIdentical(await pool.distanceMatrix([curves[0]!]), new Float64Array(1));
    expectIdentical(await pool.distanceMatrix([]), new Float64Array(0));
  });

  it('reports progress: monotone counts up to the total, elapsed time and an ETA', async () => {
    const seen: Progress[] = [];
    await pool.distanceMatrix(curves, OPTIONS, { blockSize: 3, onProgress: (p) => seen.push(p) });
    const total = (9 * 8) / 2;
    expect(seen.length).toBe(Math.ceil(total / 3));
    for (let k = 0; k < seen.length; ++k) {
      expect(seen[k]!.total).toBe(total);
      if (k > 0) {
        expect(seen[k]!.done).toBeGreaterThan(seen[k - 1]!.done);
        expect(seen[k]!.elapsedMs).toBeGreaterThanOrEqual(seen[k - 1]!.elapsedMs);
      }
      expect(seen[k]!.etaMs).toBeGreaterThanOrEqual(0);
    }
    expect(seen.at(-1)!.done).toBe(total);
    expect(seen.at(-1)!.etaMs).toBe(0);
  });

  it('cancels via AbortSignal, and stays usable afterwards', async () => {
    const controller = new AbortController();
    let calls = 0;
    const run = pool.distanceMatrix(curves, OPTIONS, {
      blockSize: 1,
      signal: controller.signal,
      onProgress: () => {
        if (++calls === 2) controller.abort();
      },
    });
    await expect(run).rejects.toMatchObject({ name: 'AbortError' });
    expect(calls).toBe(2);
    // already aborted: rejects at once with the signal's reason
    const reason = new Error('stop');
    await expect(pool.distanceMatrix(curves, OPTIONS, { signal: AbortSignal.abort(reason) })).rejects.toBe(reason);
    expectIdentical(await pool.distanceMatrix(curves, OPTIONS), reference);
  });

  it('an aborted run frees its workers at once: the next run does not wait for its blocks', async () => {
    // Whole-clip curves under the exact DP: one pair (one block) takes seconds. Its duration is
    // measured here, on a pool like the one aborted, so the check is a ratio, not a time.
    const long = Array.from({ length: 4 }, (_, i) => smoothSo3Curve(ls, 6000 + 10 * i, 3, 1 + i, i % 2 ? warp : undefined));
    const opts = { ...OPTIONS, exact: true, maxTableMiB: 4096 };
    const tiny = curves.slice(0, 3);
    const tinyReference = ls.distanceMatrix(tiny, OPTIONS);
    const p = await createDistancePool({ size: 2 });
    try {
      let t = performance.now();
      await p.distanceMatrix(long.slice(0, 2), opts);
      const blockMs = performance.now() - t;
      // 6 pairs of one block each on 2 workers: both workers are inside a long block when aborted.
      const controller = new AbortController();
      const run = p.distanceMatrix(long, opts, { blockSize: 1, signal: controller.signal });
      await new Promise((r) => setTimeout(r, blockMs / 10));
      controller.abort();
      await expect(run).rejects.toMatchObject({ name: 'AbortError' });
      t = performance.now();
      const m = await p.distanceMatrix(tiny, OPTIONS);
      const tinyMs = performance.now() - t;
      expectIdentical(m, tinyReference);
      // Before, the tiny run waited for the two aborted blocks: about 0.9 blockMs.
      expect(tinyMs).toBeLessThan(blockMs / 3);
      expect(p.restarts).toBe(0); // retiring busy workers is not a restart
      expect(p.size).toBe(2);
      expectIdentical(await p.distanceMatrix(curves, OPTIONS, { blockSize: 1 }), reference);
    } finally {
      await p.dispose();
    }
  }, 120_000);

  it('rejects with the C++ message for bad input, and stays usable', async () => {
    const bad = { ...curves[4]!, rotations: curves[4]!.rotations.slice() };
    bad.rotations[9 * 3 * 5] = 2; // sample 5, factor 0 is no rotation
    const err = await pool.distanceMatrix([...curves.slice(0, 4), bad], OPTIONS).catch((e: unknown) => e);
    expect(err).toBeInstanceOf(LieshapeError);
    expect((err as LieshapeError).kind).toBe('InvalidArgument');
    expect((err as LieshapeError).message).toMatch(/^curve 4: .*sample 5, factor 0: rotation is not orthogonal/);
    const mixed = await pool.distanceMatrix([curves[0]!, smoothSe3Curve(ls, 30, 3, 1)]).catch((e: unknown) => e);
    expect((mixed as LieshapeError).kind).toBe('DimensionMismatch');
    expect((mixed as LieshapeError).message).toMatch(/curves 0 and 1/);
    await expect(pool.distanceMatrix(curves, { depth: 0 })).rejects.toThrow(/depth/);
    await expect(pool.distanceMatrix(curves, { bogus: 1 } as never)).rejects.toThrow(/unknown alignment option 'bogus'/);
    // Not a curve: say what was given (the labelled curves of syntheticCurveSet hold theirs in .curve)
    const labelled = ls.syntheticCurveSet('SO3', 1).curves.slice(0, 2);
    await expect(pool.distanceMatrix(labelled as never)).rejects.toThrow(/^curve 0 must be a curve object with Float64Array grid and rotations, got an object holding one in \.curve \(a labelled curve of syntheticCurveSet\? pass its \.curve\)$/);
    await expect(pool.distanceMatrix([curves[0]!, { grid: [0, 1] }] as never)).rejects.toThrow(/^curve 1 must be .*, got an object with fields grid$/);
    await expect(pool.distanceMatrix([curves[0]!, 'c.csv'] as never)).rejects.toThrow(/^curve 1 must be .*, got the string 'c\.csv'$/);
    expectIdentical(await pool.distanceMatrix(curves, OPTIONS), reference);
  });

  it('checks its options by name and type, and its size against a cap', async () => {
    await expect(createDistancePool({ size: 1e6 })).rejects.toThrow(/pool size must be an integer from 1 to 256 .*got 1000000/);
    await expect(createDistancePool({ size: '2' as never })).rejects.toThrow(/pool size must be an integer .*got the string '2'/);
    await expect(createDistancePool({ sise: 1 } as never)).rejects.toThrow(/unknown pool option 'sise'/);
    await expect(pool.distanceMatrix(curves, OPTIONS, { onPairErrors: () => {} } as never)).rejects.toThrow(
      /unknown pool run option 'onPairErrors' \(did you mean 'onPairError'\?\)/,
    );
    await expect(pool.distanceMatrix(curves, OPTIONS, 'fast' as never)).rejects.toThrow(/pool run options must be an object, got the string 'fast'$/);
    await expect(pool.distanceMatrix(curves, OPTIONS, { onProgress: 5 } as never)).rejects.toThrow(/onProgress must be a function, got 5$/);
    await expect(pool.distanceMatrix(curves, OPTIONS, { onPairError: 'x' } as never)).rejects.toThrow(/onPairError must be a function/);
    await expect(pool.distanceMatrix(curves, OPTIONS, { signal: 'x' } as never)).rejects.toThrow(/signal must be an AbortSignal/);
    await expect(pool.distanceMatrix(curves, OPTIONS, { transferCurves: 'yes' } as never)).rejects.toThrow(/transferCurves must be true or false/);
    await expect(distanceMatrixParallel(curves, OPTIONS, { size: 1, sise: 2 } as never)).rejects.toThrow(/unknown pool run option 'sise'/);
    expectIdentical(await distanceMatrixParallel(curves, OPTIONS, { size: 1, blockSize: 2 }), reference);
    expectIdentical(await pool.distanceMatrix(curves, OPTIONS), reference);
  });

  it('runs concurrent requests one after another, each correct', async () => {
    const [m1, m2] = await Promise.all([pool.distanceMatrix(curves, OPTIONS), pool.distanceMatrix(curves.slice(0, 4), OPTIONS)]);
    expectIdentical(m1, reference);
    expectIdentical(m2, ls.distanceMatrix(curves.slice(0, 4), OPTIONS));
  });

  it('dispose rejects a running computation and later calls', async () => {
    const p = await createDistancePool({ size: 1 });
    const run = p.distanceMatrix(curves, OPTIONS, { blockSize: 1 });
    await p.dispose();
    await expect(run).rejects.toThrow(/disposed/);
    await expect(p.distanceMatrix(curves)).rejects.toThrow(/disposed/);
  });

  it('takes its default size from the machine', async () => {
    const os = await import('node:os');
    const p = await createDistancePool();
    try {
      expect(p.size).toBe(os.availableParallelism());
    } finally {
      await p.dispose();
    }
  });

  it('sends large curve sets in chunks (one task each) and still returns the exact matrix', async () => {
    // 3 curves of 8,000 samples x 3 factors (1.7 MB each) plus small ones: more than one 4 MiB chunk.
    const set = [...[1, 2, 3].map((s) => smoothSo3Curve(ls, 8000, 3, s)), ...curves.slice(0, 2)];
    const p = await createDistancePool({ size: 2 });
    try {
      expectIdentical(await p.distanceMatrix(set, OPTIONS, { blockSize: 1 }), ls.distanceMatrix(set, OPTIONS));
    } finally {
      await p.dispose();
    }
  }, 120_000);

  it('replaces a worker that dies mid-computation: the run rejects naming it, the pool computes again', async () => {
    // Pairs slow enough (about 1,500 samples each) that worker 2 still has work when the crash,
    // requested at the first progress report, reaches it after the blocks already queued to it.
    // (With ~400 samples and the crash on a timer, 1 run in 4 finished before the crash.)
    const heavy = Array.from({ length: 9 }, (_, i) => smoothSo3Curve(ls, 1500 + 10 * i, 3, 1 + (i % 4), i % 2 ? warp : undefined));
    const heavyReference = ls.distanceMatrix(heavy, OPTIONS);
    const p = await createDistancePool({ size: 2 });
    try {
      expect(p.restarts).toBe(0);
      let crashed = false;
      const run = p.distanceMatrix(heavy, OPTIONS, {
        blockSize: 1,
        onProgress: () => {
          // An @internal test hook: stripped from the published typings, present at run time.
          if (!crashed) (p as unknown as { crashWorkerForTesting(index: number): void }).crashWorkerForTesting(1);
          crashed = true;
        },
      });
      const e = await run.then(
        () => null,
        (x: unknown) => x,
      );
      expect(e).toBeInstanceOf(LieshapeError);
      expect((e as LieshapeError).kind).toBe('WorkerError');
      expect((e as LieshapeError).message).toMatch(/^pool worker 2 of 2 stopped \(.*crash requested.*\); it has been replaced/);
      expect(p.restarts).toBe(1);
      expect(p.size).toBe(2);
      // Both workers take part afterwards (blocks of one pair, two workers) and the matrix is exact.
      expectIdentical(await p.distanceMatrix(heavy, OPTIONS, { blockSize: 1 }), heavyReference);
      expectIdentical(await p.distanceMatrix(curves, OPTIONS), reference);
    } finally {
      await p.dispose();
    }
  }, 60_000);

  it('replaces a worker whose wasm heap ran out of memory, and the computation goes on', async () => {
    // Two curves of 40,000 samples under the exact DP: tables of 3.2 GB cannot fit a 32-bit wasm
    // heap (a genuine std::bad_alloc in the worker, allowed through by maxTableMiB).
    const big = [smoothSo3Curve(ls, 40000, 3, 1), smoothSo3Curve(ls, 40000, 3, 2)];
    const small = curves.slice(0, 4);
    const all = [...big, ...small];
    const opts = { ...OPTIONS, exact: true, maxSamples: 40000, maxTableMiB: 1e6 };
    const p = await createDistancePool({ size: 2 });
    try {
      const errors: { i: number; j: number; kind: string }[] = [];
      const m = await p.distanceMatrix(all, opts, { blockSize: 1, onPairError: (e) => errors.push(e) });
      const n = all.length;
      const bigPairs = errors.filter((e) => e.i < 2).length;
      expect(bigPairs).toBe(errors.length);
      expect(errors.length).toBe(1 + 2 * small.length); // every pair with a 40,000-sample curve
      for (const e of errors) expect(e.kind).toBe('OutOfMemory');
      expect(p.restarts).toBeGreaterThanOrEqual(1);
      // The small pairs are exact, computed on fresh and old workers alike.
      const ref = ls.distanceMatrix(small, opts);
      for (let i = 0; i < small.length; ++i)
        for (let j = 0; j < small.length; ++j) expect(Object.is(m[(i + 2) * n + j + 2], ref[i * small.length + j])).toBe(true);
      expect(Number.isNaN(m[1])).toBe(true);
      // Without onPairError the first such pair rejects the run; the pool stays usable.
      await expect(p.distanceMatrix(big, opts)).rejects.toMatchObject({ kind: 'OutOfMemory' });
      expectIdentical(await p.distanceMatrix(curves, OPTIONS), reference);
    } finally {
      await p.dispose();
    }
  }, 120_000);

  it('a Node script that never disposes its pool still exits, after its matrix is done', () => {
    const tmp = tempDir('lieshape-exit-');
    try {
      const script = join(tmp.dir, 'forget.mjs');
      writeFileSync(
        script,
        `import { createLieshape, createDistancePool } from ${JSON.stringify(join(repoRoot, 'dist/index.js'))};
const ls = await createLieshape();
const rot = (k, s) => ls.so3Exp([Math.sin(s + k / 5), 0.3, Math.cos(k / 7)]);
const curve = (s) => { const R = new Float64Array(20 * 9); for (let k = 0; k < 20; ++k) R.set(rot(k, s), 9 * k); return ls.so3Curve(R, { factors: 1 }); };
const pool = await createDistancePool({ size: 2 });
// The workers must keep the process alive while a matrix is computed ...
pool.distanceMatrix([curve(1), curve(2), curve(3), curve(4)], { depth: 4 }).then((m) => console.log('matrix', m.length, m[1] > 0));
// ... and not afterwards (no dispose()).
`,
      );
      // The timeout only catches a hang (the old behaviour: the process never exited).
      const r = spawnSync(process.execPath, [script], { encoding: 'utf8', timeout: 120_000 });
      expect(r.error).toBeUndefined();
      expect(r.status).toBe(0);
      expect(r.stdout.trim()).toBe('matrix 16 true');
    } finally {
      tmp.cleanup();
    }
  });
});
