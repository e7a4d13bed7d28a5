// Subsequence search on the worker pool: identical to Lieshape.searchSubsequence for each
// recording, progress, cancel, per-recording errors, argument checks, reuse.
import { afterAll, beforeAll, describe, expect, it } from 'vitest';

import {
  createDistancePool,
  createLieshape,
  type Curve,
  type DistancePool,
  type Lieshape,
  LieshapeError,
  type Progress,
  type RecordingError,
  type SubsequenceMatch,
} from '../../dist/index.js';

import { smoothSe3Curve, smoothSo3Curve } from './helpers.js';

let ls: Lieshape;
let pool: DistancePool;
let query: Curve;
let recordings: Curve[];
let reference: SubsequenceMatch[][];
const OPTIONS = { depth: 6, top: 2 } as const;
const warp = (t: number) => t + 0.5 * Math.sin(2 * Math.PI * t) / (2 * Math.PI);

/** Samples [start, end) of a curve as its own curve on the uniform grid. */
function cut(c: Curve, start: number, end: number): Curve {
  return ls.so3Curve(c.rotations.slice(start * c.factors * 9, end * c.factors * 9), { factors: c.factors });
}

beforeAll(async () => {
  ls = await createLieshape();
  // Recordings of different lengths; the query is cut out of the second, so one search finds a copy.
  recordings = [0, 1, 2, 3].map((i) => smoothSo3Curve(ls, 120 + 40 * i, 3, 1 + i, i % 2 ? warp : undefined));
  query = cut(recordings[1]!, 40, 70);
  reference = recordings.map((r) => ls.searchSubsequence(query, r, OPTIONS));
  pool = await createDistancePool({ size: 2 });
});
afterAll(async () => {
  await pool.dispose();
});

function expectSameMatches(got: SubsequenceMatch[] | null, want: SubsequenceMatch[]) {
  expect(got).not.toBeNull();
  expect(got!.length).toBe(want.length);
  got!.forEach((m, k) => {
    const w = want[k]!;
    expect([m.start, m.end]).toEqual([w.start, w.end]);
    expect(Object.is(m.distance, w.distance)).toBe(true);
    expect(Object.is(m.score, w.score)).toBe(true);
    for (const f of ['grid', 'phi'] as const) {
      expect(m[f]).toBeInstanceOf(Float64Array);
      expect(m[f].length).toBe(w[f].length);
      for (let i = 0; i < w[f].length; ++i) expect(Object.is(m[f][i], w[f][i])).toBe(true);
    }
  });
}

function expectSameResults(got: (SubsequenceMatch[] | null)[], want: SubsequenceMatch[][]) {
  expect(got.length).toBe(want.length);
  got.forEach((g, k) => expectSameMatches(g, want[k]!));
}

describe('DistancePool.search', () => {
  it('returns what searchSubsequence returns for each recording, bit for bit, in order', async () => {
    expect(pool.size).toBe(2);
    // The searches are real: the copy is found where it was cut, the others are farther.
    expect(reference[1]![0]).toMatchObject({ start: 40, end: 70 });
    expect(reference[1]![0]!.distance).toBeLessThan(1e-6);
    expect(reference[0]![0]!.distance).toBeGreaterThan(0.01);
    const before = recordings.map((c) => c.rotations.slice());
    expectSameResults(await pool.search(query, recordings, OPTIONS), reference);
    // The caller's curves are intact (copies were sent).
    recordings.forEach((c, k) => expect(c.rotations).toEqual(before[k]));
    expect(query.rotations.byteLength).toBeGreaterThan(0);
    // Default options, one recording, a pool of one worker, SE(3) curves.
    const one = await createDistancePool({ size: 1 });
    try {
      expectSameResults(await one.search(query, [recordings[2]!]), [ls.searchSubsequence(query, recordings[2]!)]);
    } finally {
      await one.dispose();
    }
    // Curves with a duration, searched at the resolution policy's rate (the worker gets `seconds`).
    const timed = recordings.map((r, k) => ({ ...r, seconds: 2 + k }));
    const timedQuery = { ...query, seconds: 0.5 };
    const rate = { ...OPTIONS, samplesPerSecond: 40 };
    const timedReference = timed.map((r) => ls.searchSubsequence(timedQuery, r, rate));
    expect(timedReference[0]).not.toEqual(reference[0]); // the policy resampled them
    expectSameResults(await pool.search(timedQuery, timed, rate), timedReference);
    // Curves with a root factor, searched with its heading removed (the worker gets `rootFactor`).
    const rooted = recordings.map((r) => ({ ...r, rootFactor: 0 }));
    const rootedQuery = { ...query, rootFactor: 0 };
    const heading = { ...OPTIONS, heading: 'initial' } as const;
    const rootedReference = rooted.map((r) => ls.searchSubsequence(rootedQuery, r, heading));
    expect(rootedReference[0]![0]!.distance).not.toBe(reference[0]![0]!.distance);
    expectSameResults(await pool.search(rootedQuery, rooted, heading), rootedReference);
    const se3 = [1, 2, 3].map((s) => smoothSe3Curve(ls, 60 + 10 * s, 2, s));
    const se3Query = smoothSe3Curve(ls, 20, 2, 7);
    expectSameResults(await pool.search(se3Query, se3, { depth: 4 }), se3.map((r) => ls.searchSubsequence(se3Query, r, { depth: 4 })));
  });

  it('with transferCurves, sends each recording\'s own arrays (detached afterwards), even one given twice', async () => {
    const copies = recordings.map((c) => ({ ...c, grid: c.grid.slice(), rotations: c.rotations.slice() }));
    const got = await pool.search(query, [...copies, copies[0]!], OPTIONS, { transferCurves: true });
    expectSameResults(got, [...reference, reference[0]!]);
    for (const c of copies) expect(c.rotations.byteLength).toBe(0);
    expect(query.rotations.byteLength).toBeGreaterThan(0); // the query is copied
    await expect(pool.search(query, copies, OPTIONS)).rejects.toThrow(/^recording 0's arrays are detached \(grid, rotations\): they were transferred/);
    // A recording whose grid and rotations are views of one buffer.
    const r = recordings[2]!;
    const buffer = new Float64Array(r.grid.length + r.rotations.length);
    buffer.set(r.grid);
    buffer.set(r.rotations, r.grid.length);
    const views = { ...r, grid: buffer.subarray(0, r.grid.length), rotations: buffer.subarray(r.grid.length) };
    expectSameResults(await pool.search(query, [views], OPTIONS, { transferCurves: true }), [reference[2]!]);
    expect(buffer.byteLength).toBe(0);
  });

  it('reports progress: monotone counts of recordings up to the total, elapsed time and an ETA', async () => {
    const seen: Progress[] = [];
    await pool.search(query, recordings, OPTIONS, { onProgress: (p) => seen.push({ ...p }) });
    expect(seen.length).toBe(recordings.length);
    seen.forEach((p, k) => {
      expect(p.total).toBe(recordings.length);
      expect(p.done).toBe(k + 1);
      expect(p.etaMs).toBeGreaterThanOrEqual(0);
      if (k > 0) {
        expect(p.elapsedMs).toBeGreaterThanOrEqual(seen[k - 1]!.elapsedMs);
        expect(p.fraction).toBeGreaterThan(seen[k - 1]!.fraction);
      }
    });
    expect(seen.at(-1)!.fraction).toBe(1);
    expect(seen.at(-1)!.etaMs).toBe(0);
  });

  it('cancels via AbortSignal with the signal\'s reason, and stays usable afterwards', async () => {
    const controller = new AbortController();
    let calls = 0;
    const many = [...recordings, ...recordings];
    const run = pool.search(query, many, OPTIONS, {
      signal: controller.signal,
      onProgress: () => {
        if (++calls === 1) controller.abort();
      },
    });
    await expect(run).rejects.toMatchObject({ name: 'AbortError' });
    expect(calls).toBe(1);
    const reason = new Error('stop');
    await expect(pool.search(query, recordings, OPTIONS, { signal: AbortSignal.abort(reason) })).rejects.toBe(reason);
    expectSameResults(await pool.search(query, recordings, OPTIONS), reference);
  });

  it('an aborted search frees its workers at once: the next run does not wait for the recordings being searched', async () => {
    // A 400-sample query in 8,000-sample recordings: about a second per search. Its duration is
    // measured here, on a pool like the one aborted, so the check is a ratio, not a time.
    const long = [1, 2, 3, 4].map((s) => smoothSo3Curve(ls, 8000 + 10 * s, 3, s));
    const longQuery = smoothSo3Curve(ls, 400, 3, 9, warp);
    const p = await createDistancePool({ size: 2 });
    try {
      let t = performance.now();
      await p.search(longQuery, long.slice(0, 1));
      const searchMs = performance.now() - t;
      const controller = new AbortController();
      const run = p.search(longQuery, long, {}, { signal: controller.signal });
      await new Promise((r) => setTimeout(r, searchMs / 10));
      controller.abort();
      await expect(run).rejects.toMatchObject({ name: 'AbortError' });
      t = performance.now();
      const got = await p.search(query, recordings, OPTIONS);
      const tinyMs = performance.now() - t;
      expectSameResults(got, reference);
      expect(tinyMs).toBeLessThan(searchMs / 3);
      expect(p.restarts).toBe(0); // retiring busy workers is not a restart
      expect(p.size).toBe(2);
    } finally {
      await p.dispose();
    }
  }, 60_000);

  it('a recording that cannot be searched rejects naming it; with onRecordingError only its entry is null', async () => {
    const bad = { ...recordings[2]!, rotations: recordings[2]!.rotations.slice() };
    bad.rotations[9 * 3 * 5] = 2; // sample 5, factor 0 is no rotation
    const list = [recordings[0]!, recordings[1]!, bad, recordings[3]!];
    const err = await pool.search(query, list, OPTIONS).catch((e: unknown) => e);
    expect(err).toBeInstanceOf(LieshapeError);
    expect((err as LieshapeError).kind).toBe('InvalidArgument');
    expect((err as LieshapeError).message).toMatch(/^recording 2: sample 5, factor 0: rotation is not orthogonal/);
    const errors: RecordingError[] = [];
    const got = await pool.search(query, list, OPTIONS, { onRecordingError: (e) => errors.push(e) });
    expect(errors).toEqual([{ index: 2, kind: 'InvalidArgument', message: expect.stringMatching(/^recording 2: sample 5, factor 0: rotation is not orthogonal/) }]);
    expect(got[2]).toBeNull();
    for (const k of [0, 1, 3]) expectSameMatches(got[k]!, reference[k]!);
    // A recording of another group than the query's.
    const mixed = await pool.search(query, [recordings[0]!, smoothSe3Curve(ls, 60, 3, 1)], OPTIONS).catch((e: unknown) => e);
    expect((mixed as LieshapeError).message).toMatch(/^recording 1: search: a query in SO\(3\).* and a recording in SE\(3\)/);
    // A recording rescaled to unit length as a whole (its flag goes to the worker with it).
    await expect(pool.search(query, [recordings[0]!, { ...recordings[1]!, unitLength: true }], OPTIONS)).rejects.toThrow(
      /^recording 1: the recording curve was rescaled to unit length as a whole/,
    );
    // A bad query is the whole run's error, even with onRecordingError (it would fail every recording).
    const badQuery = { ...query, rotations: query.rotations.slice() };
    badQuery.rotations[9 * 3 * 5] = 2;
    const noCall = (e: RecordingError) => expect.fail(`onRecordingError called for ${e.message}`);
    await expect(pool.search(badQuery, recordings, OPTIONS, { onRecordingError: noCall })).rejects.toThrow(/^query: sample 5, factor 0: rotation is not orthogonal/);
    await expect(pool.search({ ...query, unitLength: true }, recordings, OPTIONS, { onRecordingError: noCall })).rejects.toThrow(
      /^the query curve was rescaled to unit length as a whole/,
    );
    expectSameResults(await pool.search(query, recordings, OPTIONS), reference);
  });

  it('checks its arguments and options, naming them', async () => {
    const s = (...args: unknown[]) => (pool.search as (...a: unknown[]) => Promise<unknown>)(...args);
    const labelled = ls.syntheticCurveSet('SO3', 1).curves[0];
    await expect(s(labelled, recordings)).rejects.toThrow(/^query must be a curve object with Float64Array grid and rotations, got an object holding one in \.curve/);
    await expect(s('q.csv', recordings)).rejects.toThrow(/^query must be a curve object .*, got the string 'q\.csv'$/);
    await expect(s(query, recordings[0])).rejects.toThrow(/^recordings must be an array of curves .*, got an object|^recordings must be an array of curves/);
    await expect(s(query, [])).rejects.toThrow(/^recordings must hold at least one curve .*got an empty array$/);
    await expect(s(query, [recordings[0], { grid: [0, 1] }])).rejects.toThrow(/^recording 1 must be a curve object .*, got an object with fields grid$/);
    const detached = { ...recordings[0]!, rotations: recordings[0]!.rotations.slice() };
    structuredClone(detached.rotations, { transfer: [detached.rotations.buffer] });
    await expect(s(query, [recordings[1], detached])).rejects.toThrow(/^recording 1's arrays are detached \(rotations\)/);
    await expect(s(detached, recordings)).rejects.toThrow(/^query's arrays are detached \(rotations\)/);
    await expect(s(query, recordings, { tops: 2 })).rejects.toThrow(/unknown search option 'tops' \(did you mean 'top'\?\)/);
    await expect(s(query, recordings, { top: 0 })).rejects.toThrow(/search option 'top' must be an integer >= 1, got 0/);
    await expect(s(query, recordings, { heading: 'sideways' })).rejects.toThrow(/unknown heading option 'sideways': search option 'heading' is 'keep', 'initial' or 'per-frame'/);
    await expect(s(query, recordings, { unitLength: 'yes' })).rejects.toThrow(/search option 'unitLength' must be true or false, got the string 'yes'/);
    await expect(s(query, recordings, { depth: 0 })).rejects.toThrow(/depth must be >= 1, got 0/);
    await expect(s(query, recordings, 'fast')).rejects.toThrow(/search options must be an object, got the string 'fast'$/);
    await expect(s(query, recordings, {}, { blockSize: 2 })).rejects.toThrow(/unknown pool run option 'blockSize'/);
    await expect(s(query, recordings, {}, { onRecordingError: 1 })).rejects.toThrow(/onRecordingError must be a function, got 1$/);
    await expect(s(query, recordings, {}, { onProgress: 'x' })).rejects.toThrow(/onProgress must be a function/);
    await expect(s(query, recordings, {}, { signal: {} })).rejects.toThrow(/signal must be an AbortSignal/);
    await expect(s(query, recordings, {}, { transferCurves: 1 })).rejects.toThrow(/transferCurves must be true or false/);
    // The single-pair search checks the same options the same way.
    expect(() => ls.searchSubsequence(query, recordings[0]!, { unitLength: 'yes' } as never)).toThrow(/search option 'unitLength' must be true or false/);
    expectSameResults(await pool.search(query, recordings, OPTIONS), reference);
  });

  it('waits its turn with distance matrices, and a disposed pool refuses', async () => {
    const [m, r] = await Promise.all([pool.distanceMatrix(recordings, { depth: 6 }), pool.search(query, recordings, OPTIONS)]);
    expect(Array.from(m)).toEqual(Array.from(ls.distanceMatrix(recordings, { depth: 6 })));
    expectSameResults(r, reference);
    const p = await createDistancePool({ size: 1 });
    let disposing: Promise<void> | undefined;
    const running = p.search(query, [...recordings, ...recordings], OPTIONS, { onProgress: () => void (disposing ??= p.dispose()) });
    await expect(running).rejects.toThrow(/^the DistancePool was disposed$/);
    await disposing;
    await expect(p.search(query, recordings)).rejects.toThrow(/^this DistancePool has been disposed$/);
  });
});
