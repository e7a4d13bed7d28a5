// Bad input gives a LieshapeError (an Error) carrying the C++ message, and the module keeps
// working afterwards, without leaking memory.
import { beforeAll, describe, expect, it } from 'vitest';

import { createDistancePool, createLieshape, type Curve, type Lieshape, LieshapeError, loadStudy, uniformGrid } from '../../dist/index.js';
import { expectLieshapeError, smoothSe3Curve, smoothSo3Curve } from './helpers.js';

/** The raw embind module (internal; not in the public types). */
const rawOf = (ls: Lieshape) => (ls as unknown as { raw: { throwForTest(kind: string): undefined; takeError(): { kind: string; message: string } | null } }).raw;

let ls: Lieshape;
let a: Curve;
let b: Curve;
let reference: number;

beforeAll(async () => {
  ls = await createLieshape();
  a = smoothSo3Curve(ls, 40, 3, 1);
  b = smoothSo3Curve(ls, 40, 3, 2);
  reference = ls.align(a, b).distance;
});

/** Runs f, expects a LieshapeError of `kind` whose message matches, then checks the module still works. */
function expectError(f: () => unknown, kind: string, message: RegExp): LieshapeError {
  const e = expectLieshapeError(f, kind, message);
  expect(ls.align(a, b).distance).toBe(reference);
  return e;
}

function withRotation(c: Curve, sample: number, factor: number, values: number[]): Curve {
  const rotations = c.rotations.slice();
  rotations.set(values, (sample * c.factors + factor) * 9);
  return { ...c, rotations };
}

describe('errors from the C++ core', () => {
  it('a non-orthogonal rotation names the sample and the factor', () => {
    const bad = withRotation(a, 7, 2, [1, 0, 0, 0, 2, 0, 0, 0, 1]);
    const e = expectError(() => ls.align(bad, b), 'InvalidArgument', /curve a.*sample 7/);
    expect(e.message).toMatch(/factor 2/);
    expectError(() => ls.validateCurve(bad), 'InvalidArgument', /sample 7/);
  });

  it('NaN in a rotation is rejected', () => {
    expectError(() => ls.align(a, withRotation(b, 3, 0, [NaN, 0, 0, 0, 1, 0, 0, 0, 1])), 'InvalidArgument', /curve b.*sample 3/);
  });

  it('a grid that does not increase is rejected', () => {
    const grid = a.grid.slice();
    grid[5] = grid[4]!;
    expectError(() => ls.align({ ...a, grid }, b), 'InvalidArgument', /grid/);
  });

  it('curves in different groups or factor counts do not align', () => {
    const se3 = smoothSe3Curve(ls, 40, 3, 3);
    expectError(() => ls.align(a, se3), 'DimensionMismatch', /SO\(3\)\^3|SE\(3\)\^3/);
    const other = smoothSo3Curve(ls, 40, 2, 3);
    expectError(() => ls.align(a, other), 'DimensionMismatch', /./);
  });

  it('array lengths that do not fit the layout are named', () => {
    expectError(() => ls.align(a, { ...b, factors: 2 }), 'DimensionMismatch', /curve b\.rotations has 1080 numbers, expected 720/);
    expectError(() => ls.so3Curve(new Float64Array(20), { factors: 1 }), 'InvalidArgument', /not a whole number of samples/);
    // A forgotten layout (plain JS) is an InvalidArgument that says what to pass, not a TypeError.
    expectError(() => (ls.so3Curve as (r: Float64Array) => unknown)(new Float64Array(18)), 'InvalidArgument', /layout must be an object such as \{ factors: 23 \}/);
    expectError(() => ls.se3Curve(new Float64Array(18), new Float64Array(6), null as never), 'InvalidArgument', /layout must be an object/);
  });

  it('bad options are named', () => {
    expectError(() => ls.align(a, b, { depth: 0 }), 'InvalidArgument', /depth/);
    expectError(() => ls.align(a, b, { depth: 2.5 }), 'InvalidArgument', /'depth' must be an integer/);
    expectError(() => ls.align(a, b, { energy: 'cubic' as never }), 'InvalidArgument', /unknown energy 'cubic'/);
    expectError(() => ls.align(a, b, { rotationWeight: -1 }), 'InvalidArgument', /rotation_weight|rotationWeight/);
    expectError(() => ls.align(a, b, { Depth: 3 } as never), 'InvalidArgument', /unknown alignment option 'Depth'/);
    expectError(() => ls.align(a, b, { depth: '3' as never }), 'InvalidArgument', /'depth' must be a number/);
  });

  it('any length ratio aligns (resolution policy); bad policy options and table limits are clear errors', () => {
    const long = smoothSo3Curve(ls, 200, 3, 5);
    const r = ls.align(a, long, { depth: 2 });
    expect(Number.isFinite(r.distance)).toBe(true);
    expect(r.phi.length).toBe(200); // both at the finer count
    expectError(() => ls.align(a, long, { maxSamples: 1 }), 'InvalidArgument', /max_samples must be in \[2, 100000\], got 1/);
    expectError(() => ls.align(a, long, { samplesPerSecond: 0 }), 'InvalidArgument', /samples_per_second/);
    expectError(() => ls.align(a, long, { exact: true, maxTableMiB: 0.01 }), 'ResourceLimit', /needs .* of tables .* above the limit of 10\.2 KiB/);
    // Its advice names the package's options beside the CLI's.
    expectError(() => ls.align(a, long, { exact: true, maxTableMiB: 0.01 }), 'ResourceLimit', /npm samplesPerSecond.*npm maxTableMiB.*npm exact: true/);
    expectError(() => ls.align(a, long, { maxTableMiB: -1 }), 'InvalidArgument', /maxTableMiB/);
    // The multi-resolution DP coarsens to fit a low limit, and stops with the same error when no level fits.
    expectError(() => ls.align(a, long, { maxTableMiB: 1e-6 }), 'ResourceLimit', /above the limit of 1 B/);
    expect(ls.align(a, long, { depth: 2 }).distance).toBe(r.distance); // still usable
  });

  it('a curve over 100,000 samples is refused unless it is a recording of known duration', () => {
    const huge = smoothSo3Curve(ls, 100001, 1, 6);
    const short = smoothSo3Curve(ls, 50, 1, 7);
    expectError(() => ls.align(huge, short), 'ResourceLimit', /100001 samples; at most 100000 are supported for a curve of unknown duration/);
    // 1,000 s at 2 samples per second: compared at 2,001 samples.
    const r = ls.align({ ...huge, seconds: 1000 }, { ...short, seconds: 10 }, { samplesPerSecond: 2 });
    expect(r.phi.length).toBe(2001);
    expect(Number.isFinite(r.distance)).toBe(true);
  });

  it('CSV parse errors carry file, line and field', () => {
    const text = '# header comment\n0,1,0,0,0,1,0,0,0,1\n1,1,0,0,0,1,0,0,x,1\n';
    const e = expectError(() => ls.parseCurveCsv(text, { file: 'walk.csv' }), 'ParseError', /^walk\.csv:3: column 9: 'x' is not a number \(expected a decimal number such as -1\.25e-3\)$/);
    expect(e.file).toBe('walk.csv');
    expect(e.line).toBe(3);
    expect(e.field).toBe('column 9');
  });

  it('typed-array arguments are checked', () => {
    expectError(() => ls.so3Exp([1, 2]), 'DimensionMismatch', /omega must have 3 numbers, got 2/);
    // Plain arrays hold numbers: strings, booleans and arrays are refused, not coerced.
    expectError(() => ls.so3Exp([' 1 ', 0, 0] as never), 'InvalidArgument', /so3Exp: omega\[0\] must be a number, got the string ' 1 '$/);
    expectError(() => ls.so3Curve([true, 0, 0, 0, 1, 0, 0, 0, 1] as never, { factors: 1 }), 'InvalidArgument', /rotations\[0\] must be a number, got true$/);
    expectError(() => ls.align({ ...a, grid: [0, 1] as never }, b), 'InvalidArgument', /curve a\.grid must be a Float64Array, got a plain Array/);
    expectError(() => ls.align(a, { ...b, rotations: new Float32Array(b.rotations) as never }), 'InvalidArgument', /curve b\.rotations must be a Float64Array, got a Float32Array \(new Float64Array\(values\) makes one\)/);
    expectError(() => ls.align(a, { ...b, factors: '3' as never }), 'InvalidArgument', /curve b\.factors must be an integer >= 1, got the string '3'/);
    expectError(() => ls.align(null as never, b), 'InvalidArgument', /curve a must be a curve object/);
  });

  it('a number given as a string is named as a string, not printed as the number it looks like', async () => {
    // These said "must be an integer, got 3" for '3', which reads as if 3 were refused.
    expectError(() => ls.lyndonWords('3' as never, 2), 'InvalidArgument', /dim must be an integer, got the string '3'/);
    expectError(() => ls.wittDimension(2, '4' as never), 'InvalidArgument', /level must be an integer, got the string '4'/);
    expect(() => uniformGrid('5' as never)).toThrow(/uniformGrid: samples must be an integer >= 2, got the string '5'/);
    expectError(() => ls.lyndonWords([3] as never, 2), 'InvalidArgument', /dim must be an integer, got an array/);
    expectError(() => ls.lyndonWords(null as never, 2), 'InvalidArgument', /dim must be an integer, got null/);
    const pool = await createDistancePool({ size: 1 });
    try {
      await expect(pool.distanceMatrix([a, b], {}, { blockSize: '4' as never })).rejects.toThrow(/blockSize must be an integer >= 1, got the string '4'/);
    } finally {
      await pool.dispose();
    }
  });

  it('every argument check names what was passed: an array, NaN, a string, a typed array', async () => {
    // These said "got object" (an array, a Float32Array, null alike), "got number" (NaN, 42),
    // "got string" (which string?) or, for mirror, "got null" for NaN (JSON.stringify).
    expectError(() => ls.so3Exp([[1], 0, 0] as never), 'InvalidArgument', /so3Exp: omega\[0\] must be a number, got an array$/);
    expectError(() => ls.so3Curve(a.rotations, 'x' as never), 'InvalidArgument', /layout must be an object .*, got the string 'x'$/);
    expectError(() => ls.so3Curve(a.rotations, [3] as never), 'InvalidArgument', /curve layout fields must be an object, got an array$/);
    expectError(() => ls.align(a, b, new Float32Array(2) as never), 'InvalidArgument', /alignment options must be an object, got a Float32Array$/);
    expectError(() => ls.alignGeodesic(a, b, [] as never), 'InvalidArgument', /geodesic alignment options must be an object, got an array$/);
    expectError(() => ls.preset(NaN as never), 'InvalidArgument', /preset name must be a string, got NaN$/);
    expectError(() => ls.commonJoints([], ['root'], { mirror: NaN as never }), 'InvalidArgument', /mirror must be true or false, got NaN$/);
    expectError(() => ls.loadBvhClip({ bvh: ['HIERARCHY'] as never }), 'InvalidArgument', /bvh \(the BVH text\) must be a string, got an array$/);
    expectError(() => ls.loadBvhClip({ bvh: 'x', jointMap: new Float32Array(1) as never }), 'InvalidArgument', /jointMap must be the text .*, got a Float32Array$/);
    expectError(() => ls.evaluate(a, '0.5' as never), 'InvalidArgument', /evaluate: t must be a number, got the string '0\.5'$/);
    expectError(() => ls.curveSet(new Float32Array(3) as never), 'InvalidArgument', /curves must be an array of curves, got a Float32Array$/);
    expectError(() => ls.analyze(new Float64Array(4), [0, '1'] as never), 'InvalidArgument', /labels\[1\] must be an integer, got the string '1'$/);
    await expect(createLieshape({ wasmBinary: [0, 97, 115, 109] as never })).rejects.toThrow(/\(an ArrayBuffer or a Uint8Array\), got an array$/);
    await expect(createLieshape({ wasmModule: new Uint8Array(8) as never })).rejects.toThrow(/WebAssembly\.Module \(from compileWasm\(\)\), got a Uint8Array$/);
    await expect(createLieshape({ wasmUrl: NaN as never })).rejects.toThrow(/\(a string or a URL\), got NaN$/);
    await expect(loadStudy({ manifest: ['M.tsv'] as never })).rejects.toThrow(/manifest must be a path .*, got an array$/);
    await expect(loadStudy({ manifest: { text: '', name: 'M.tsv' }, lieshape: [] as never })).rejects.toThrow(/or init\(\), got an array$/);
    await expect(loadStudy({ manifest: { text: '', name: 'M.tsv' }, files: NaN as never })).rejects.toThrow(/texts; got NaN$/);
    await expect(loadStudy({ manifest: { text: '', name: 'M.tsv' }, methods: 'dp' as never })).rejects.toThrow(/'logsig', got the string 'dp'$/);
    const pool = await createDistancePool({ size: 1 });
    try {
      await expect(pool.distanceMatrix([a, b], {}, { signal: new Float32Array(1) as never })).rejects.toThrow(/signal must be an AbortSignal .*, got a Float32Array$/);
      await expect(pool.distanceMatrix([a, b], {}, { onProgress: NaN as never })).rejects.toThrow(/onProgress must be a function, got NaN$/);
      await expect(pool.distanceMatrix([a, b], {}, { transferCurves: 'yes' as never })).rejects.toThrow(/transferCurves must be true or false, got the string 'yes'$/);
      await expect(pool.distanceMatrix(new Float32Array(2) as never)).rejects.toThrow(/curves must be an array of curves, got a Float32Array$/);
    } finally {
      await pool.dispose();
    }
  });

  it('a curve whose arrays were transferred to a worker is named as detached by every entry point that takes a curve', async () => {
    // These said "curve b.rotations has 0 numbers, expected 360" (DimensionMismatch) or "grid is
    // empty: a curve needs at least 2 samples" of a curve of 40 samples; only the pool said why.
    const detach = (c: Curve, fields: ('grid' | 'rotations' | 'translations')[] = ['grid', 'rotations']): Curve => {
      const copy = { ...c, grid: c.grid.slice(), rotations: c.rotations.slice(), translations: c.translations?.slice() ?? null };
      structuredClone(fields.map((f) => copy[f]), { transfer: fields.map((f) => copy[f]!.buffer) });
      return copy;
    };
    const d = detach(a);
    const message = (what: string, fields = 'grid, rotations') =>
      new RegExp(`^${what}'s arrays are detached \\(${fields}\\): they were transferred to a worker .*make the curve again, or transfer a copy`);
    const calls: [string, () => unknown][] = [
      ['curve', () => ls.validateCurve(d)],
      ['curve', () => ls.curveToCsv(d)],
      ['curve', () => ls.resample(d, [0, 0.5, 1])],
      ['curve', () => ls.reparameterize(d, a.grid)],
      ['curve', () => ls.rightTranslateToIdentity(d)],
      ['curve', () => ls.evaluate(d, 0.5)],
      ['curve', () => ls.rightLogDerivative(d)],
      ['curve', () => ls.srvt(d)],
      ['curve', () => ls.logSignature(d)],
      ['curve', () => ls.skeletonFromRotationCurve({ asf: 'x', asfFile: 'x.asf' }, d, { joints: 'thesis', times: [0] })],
      ['curve a', () => ls.dP(d, b)],
      ['curve b', () => ls.align(a, d)],
      ['curve b', () => ls.distance(a, d)],
      ['curve a', () => ls.traceDp(d, b)],
      ['curve g', () => ls.alignGeodesic(d, b)],
      ['curve h', () => ls.geodesicCost(a, d, a.grid)],
      ['query', () => ls.searchSubsequence(d, b)],
      ['recording', () => ls.searchSubsequence(a, d)],
      ['curve 1', () => ls.curveSet([a, d])],
      ['mirrored curve 0', () => ls.curveSet([a, b], { mirrored: [d, b] })],
      ['curve 1', () => ls.distanceMatrix([a, d])],
      ['curve 1', () => ls.elasticMean([a, d])],
      ['curve 1', () => ls.elasticModes([a, d])],
    ];
    for (const [what, call] of calls) expectError(call, 'InvalidArgument', message(what));
    // An empty array that was never transferred is not called detached.
    expectError(() => ls.validateCurve({ ...a, grid: new Float64Array(0) }), 'InvalidArgument', /^curve\.grid is empty/);
    // Array arguments too: they said "rotations has 0 numbers" or "omega must have 3 numbers, got 0".
    const gone = (v: Float64Array | Float32Array) => (structuredClone(v, { transfer: [v.buffer] }), v);
    const arrayMessage = (what: string) => new RegExp(`^${what} is detached: its ArrayBuffer was transferred to a worker .*pass the values again`);
    expectError(() => ls.so3Curve(gone(a.rotations.slice()), { factors: 3 }), 'InvalidArgument', arrayMessage('rotations'));
    expectError(() => ls.so3Curve(a.rotations, { factors: 3, grid: gone(new Float32Array(a.grid)) }), 'InvalidArgument', arrayMessage('grid'));
    expectError(() => ls.so3Exp(gone(new Float64Array(3))), 'InvalidArgument', arrayMessage('so3Exp: omega'));
    expectError(() => ls.resample(a, gone(new Float64Array([0, 1]))), 'InvalidArgument', arrayMessage('resample: grid'));
    // One array is enough, and the message says which.
    expectError(() => ls.align(a, detach(b, ['rotations'])), 'InvalidArgument', message('curve b', 'rotations'));
    const se3 = smoothSe3Curve(ls, 40, 2, 1);
    expectError(() => ls.align(se3, detach(se3, ['translations'])), 'InvalidArgument', message('curve b', 'translations'));
    const pool = await createDistancePool({ size: 1 });
    try {
      await expect(pool.distanceMatrix([a, d])).rejects.toThrow(message('curve 1'));
      await expect(pool.distanceMatrix([a, b], {}, { mirrored: [a, d] })).rejects.toThrow(message('mirrored curve 1'));
    } finally {
      await pool.dispose();
    }
  });

  it('curve fields and creation options are checked, not coerced or ignored', async () => {
    expectError(() => ls.validateCurve({ ...a, samples: 7 }), 'DimensionMismatch', /curve\.samples says 7 but its grid has 40 values/);
    expectError(() => ls.so3Curve(a.rotations, { factors: '3' as never }), 'InvalidArgument', /factors must be an integer >= 1, got the string '3'/);
    // One sample is not a curve (it said "grid has 2 values", of a grid nobody gave).
    expectError(() => ls.so3Curve([1, 0, 0, 0, 1, 0, 0, 0, 1], { factors: 1 }), 'InvalidArgument', /a curve needs at least 2 samples; the rotations hold 1/);
    // A misspelt layout field is an error, not the uniform grid in silence.
    expectError(() => ls.so3Curve(a.rotations, { factors: 3, gird: a.grid } as never), 'InvalidArgument', /unknown curve layout field 'gird'.*known: factors, grid/);
    expectError(() => ls.align(a, b, { maxSamples: 1e12 }), 'InvalidArgument', /option 'maxSamples' is 1000000000000, beyond any sensible value/);
    await expect(createLieshape(null as never)).resolves.toBeDefined();
    // Translations of a curve in SO(3) were dropped in silence; a labelled curve said only '.group must be'.
    expectError(() => ls.validateCurve({ ...a, translations: new Float64Array(40 * 3 * 3) }), 'InvalidArgument', /curve is a curve in SO\(3\) but has translations, which it would ignore: give group "SE3"/);
    expect(ls.validateCurve({ ...a, translations: null }).samples).toBe(40);
    expectError(() => ls.align({ label: 'x', curve: a } as never, b), 'InvalidArgument', /got an object holding one in \.curve \(a labelled curve of syntheticCurveSet\? pass its \.curve\)/);
  });

  it('options inherited from Object.prototype are not options given', () => {
    const proto = Object.prototype as Record<string, unknown>;
    const shallow = ls.align(a, b, { depth: 3 }).distance;
    expect(shallow).not.toBe(reference);
    try {
      proto['depth'] = 3;  // other code on the page polluting the prototype
      proto['gird'] = 1;
      expect(ls.align(a, b).distance).toBe(reference);
      expect(ls.align(a, b, {}).distance).toBe(reference);
    } finally {
      delete proto['depth'];
      delete proto['gird'];
    }
  });

  it('a LieshapeError not tied to a file has no file, line or field', () => {
    const e = expectError(() => ls.align(a, b, { depth: 0 }), 'InvalidArgument', /depth/);
    expect(Object.keys(e)).not.toContain('file');
    expect('line' in e).toBe(false);
  });

  it('Lie group helpers refuse non-finite entries, huge angles and non-rotations', () => {
    expectError(() => ls.projectToSO3([NaN, 0, 0, 0, 1, 0, 0, 0, 1]), 'InvalidArgument', /projectToSO3: M\[0\] is NaN; every entry must be a finite number/);
    expectError(() => ls.projectToSO3(new Float64Array(9)), 'InvalidArgument', /the matrix has rank 0 .* no rotation is the nearest one/);
    expectError(() => ls.projectToSO3([1, 0, 0, 0, Infinity, 0, 0, 0, 1]), 'InvalidArgument', /M\[4\] is inf/);
    expectError(() => ls.so3Exp([1e300, 0, 0]), 'InvalidArgument', /so3Exp: omega has angle \|omega\| = 1e\+?300, too large/);
    expectError(() => ls.se3Exp([0, 0, 1e7, 0, 0, 0]), 'InvalidArgument', /rotation part has angle/);
    expectError(() => ls.so3Log([0, 0, 0, 0, 0, 0, 0, 0, 0]), 'InvalidArgument', /so3Log: R is not a rotation \(rotation is not orthogonal/);
    expectError(() => ls.so3Log([-1, 0, 0, 0, 1, 0, 0, 0, 1]), 'InvalidArgument', /not a rotation \(rotation has determinant <= 0/);
    expectError(() => ls.se3Log([2, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0]), 'InvalidArgument', /se3Log: R is not a rotation/);
    // Valid input still works, within the tolerance curves accept.
    const R = ls.so3Exp([0.3, 0.2, 0.1]);
    const w = ls.so3Log(R.map((v, k) => v + (k === 0 ? 1e-9 : 0)));
    expect(Math.abs(w[0]! - 0.3)).toBeLessThan(1e-8);
    expect(Array.from(ls.projectToSO3([2, 0, 0, 0, 2, 0, 0, 0, 2]))).toEqual([1, 0, 0, 0, 1, 0, 0, 0, 1]);
  });

  it('every exception class reaches JS with its kind', () => {
    for (const [kind, expected, message] of [
      ['InvalidArgument', 'InvalidArgument', /test: invalid argument/],
      ['ParseError', 'ParseError', /^test\.csv:3: column 2: test: not a number$/],
      ['bad_alloc', 'OutOfMemory', /out of memory/],
      ['std', 'std::exception', /test: std::runtime_error/],
      ['int', 'unknown', /unknown C\+\+ exception/],
    ] as const) {
      expect(rawOf(ls).throwForTest(kind)).toBeUndefined();
      const err = rawOf(ls).takeError();
      expect(err?.kind).toBe(expected);
      expect(err?.message).toMatch(message);
      expect(rawOf(ls).takeError()).toBeNull();
    }
    expect(ls.align(a, b).distance).toBe(reference);
  });

  it('1000 errors leave the heap flat', () => {
    const bad = withRotation(a, 7, 2, [1, 0, 0, 0, 2, 0, 0, 0, 1]);
    const tryAll = () => {
      for (const f of [() => ls.align(bad, b), () => ls.align(a, b, { energy: 'x' as never }), () => ls.parseCurveCsv('0,1\nx\n')]) {
        try {
          f();
        } catch {
          // expected
        }
      }
    };
    tryAll();
    const before = ls.heapStats();
    for (let i = 0; i < 1000; ++i) tryAll();
    const after = ls.heapStats();
    expect(after.allocated).toBe(before.allocated);
    expect(after.heapSize).toBe(before.heapSize);
    expect(ls.align(a, b).distance).toBe(reference);
  });
});
