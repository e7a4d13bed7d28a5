// The JS API's behaviour: curves, Lie helpers, SRVT, alignment results, handles and memory.
import { readFileSync } from 'node:fs';
import { beforeAll, describe, expect, it } from 'vitest';

import {
  createLieshape,
  type Curve,
  DEFAULT_ALIGN_OPTIONS,
  defaultWasmUrl,
  init,
  type Lieshape,
  LieshapeError,
  normalizeGrid,
  uniformGrid,
} from '../../dist/index.js';
import { rodrigues, smoothCurveData, smoothSe3Curve, smoothSo3Curve } from './helpers.js';

let ls: Lieshape;
beforeAll(async () => {
  ls = await createLieshape();
});

const warp = (t: number) => t + 0.8 * Math.sin(2 * Math.PI * t) / (2 * Math.PI);

describe('loading', () => {
  it('init() returns one shared instance; createLieshape() separate ones with separate heaps', async () => {
    const s1 = await init();
    const s2 = await init();
    expect(s1).toBe(s2);
    const other = await createLieshape();
    expect(other).not.toBe(ls);
    const before = ls.heapStats();
    const held = other.curveSet([smoothSo3Curve(other, 50, 5, 1)]);
    expect(other.heapStats().allocated).toBeGreaterThan(before.allocated);
    expect(ls.heapStats()).toEqual(before);
    held.dispose();
    expect(ls.version).toMatch(/^\d+\.\d+\.\d+$/);
  });

  it('init() after the shared instance was disposed gives a new, working one', async () => {
    const s1 = await init();
    expect(s1.disposed).toBe(false);
    s1.dispose();
    expect(s1.disposed).toBe(true);
    expect(() => s1.version).toThrow(/has been disposed/);
    const s2 = await init();
    expect(s2).not.toBe(s1);
    expect(s2.disposed).toBe(false);
    expect(s2.version).toMatch(/^\d+\.\d+\.\d+$/);
    expect(await init()).toBe(s2);
  });

  it('init() with other options than the shared instance was made with rejects instead of ignoring them', async () => {
    const s1 = await init();
    await expect(init({ wasmUrl: '/nope/lieshape.wasm' })).rejects.toThrow(
      /init\(\): the shared instance was already made with the default \.wasm, and these options would be ignored: .*createLieshape\(options\)/,
    );
    await expect(init({ wasmUrl: 1 } as never)).rejects.toThrow(LieshapeError);
    expect(await init({})).toBe(s1);
    s1.dispose();
    const bytes = new Uint8Array(readFileSync(defaultWasmUrl()));
    const s2 = await init({ wasmBinary: bytes });
    expect(await init()).toBe(s2);
    expect(await init({ wasmBinary: bytes })).toBe(s2);
    await expect(init({ wasmBinary: bytes.slice() })).rejects.toThrow(/already made with options wasmBinary/);
    expect(s2.version).toMatch(/^\d+\.\d+\.\d+$/);
  });
});

describe('Lie group helpers', () => {
  it('so3Exp matches Rodrigues and so3Log inverts it', () => {
    const w: [number, number, number] = [0.3, -1.2, 0.7];
    const R = ls.so3Exp(w);
    expect(R).toBeInstanceOf(Float64Array);
    const expected = rodrigues(w);
    for (let i = 0; i < 9; ++i) expect(R[i]).toBeCloseTo(expected[i]!, 14);
    const back = ls.so3Log(R);
    for (let i = 0; i < 3; ++i) expect(back[i]).toBeCloseTo(w[i]!, 13);
  });

  it('se3Log inverts se3Exp', () => {
    const xi = [0.2, 0.4, -0.1, 1, 2, 3];
    const g = ls.se3Exp(xi);
    expect(g.length).toBe(12);
    const back = ls.se3Log(g);
    for (let i = 0; i < 6; ++i) expect(back[i]).toBeCloseTo(xi[i]!, 13);
  });

  it('projectToSO3 returns a rotation', () => {
    const R = ls.projectToSO3([1.1, 0.1, 0, -0.05, 0.9, 0, 0, 0.02, 1]);
    const RtR = [0, 1, 2].map((i) => [0, 1, 2].map((j) => R[i]! * R[j]! + R[3 + i]! * R[3 + j]! + R[6 + i]! * R[6 + j]!));
    for (let i = 0; i < 3; ++i) for (let j = 0; j < 3; ++j) expect(RtR[i]![j]).toBeCloseTo(i === j ? 1 : 0, 14);
  });
});

describe('curves', () => {
  it('builders produce plain validated objects with a uniform default grid', () => {
    const d = smoothCurveData(11, 2, 5);
    const c = ls.so3Curve(d.rotations, { factors: 2 });
    expect(c).toEqual({ group: 'SO3', factors: 2, samples: 11, grid: uniformGrid(11), rotations: d.rotations, translations: null });
    expect(structuredClone(c)).toEqual(c);
    const s = ls.se3Curve(Array.from(d.rotations), Array.from(d.translations), { factors: 2, grid: Array.from({ length: 11 }, (_, k) => 10 + 2 * k) });
    expect(s.group).toBe('SE3');
    expect(s.translations).toEqual(d.translations);
    expect(s.grid).toEqual(normalizeGrid(Array.from({ length: 11 }, (_, k) => k)));
  });

  it('CSV round-trips exactly', () => {
    const c = smoothSe3Curve(ls, 20, 3, 7);
    const back = ls.parseCurveCsv(ls.curveToCsv(c), { group: 'SE3' });
    expect(back.rotations).toEqual(c.rotations);
    expect(back.translations).toEqual(c.translations);
    expect(back.grid).toEqual(c.grid);
    // Without a group, the group the text's first line names (it said "25 columns ... is --group right?").
    const own = ls.parseCurveCsv(ls.curveToCsv(c));
    expect(own.group).toBe('SE3');
    expect(own.translations).toEqual(c.translations);
    expect(() => ls.parseCurveCsv(ls.curveToCsv(c), { group: 'SO3' })).toThrow(/its first line says it is a curve in SE\(3\)/);
  });

  it('evaluate interpolates along geodesics and hits the samples', () => {
    const c = smoothSo3Curve(ls, 10, 2, 9);
    const at = ls.evaluate(c, c.grid[3]!);
    for (let i = 0; i < 18; ++i) expect(at.rotations[i]).toBeCloseTo(c.rotations[3 * 18 + i]!, 14);
    expect(at.translations).toBeNull();
    expect(() => ls.evaluate(c, 1.5)).toThrow(LieshapeError);
  });

  it('resample and reparameterize keep the group and change the samples', () => {
    const c = smoothSo3Curve(ls, 15, 2, 10);
    const r = ls.resample(c, uniformGrid(29));
    expect(r.samples).toBe(29);
    for (let i = 0; i < 18; ++i) expect(r.rotations[2 * 18 + i]).toBeCloseTo(c.rotations[18 + i]!, 14);
    const identity = ls.reparameterize(c, c.grid);
    for (let i = 0; i < c.rotations.length; ++i) expect(identity.rotations[i]).toBeCloseTo(c.rotations[i]!, 14);
    const moved = ls.rightTranslateToIdentity(c);
    const I = [1, 0, 0, 0, 1, 0, 0, 0, 1];
    for (let i = 0; i < 18; ++i) expect(moved.rotations[i]).toBeCloseTo(I[i % 9]!, 15);
  });

  it('SRVT has one row per segment in the algebra dimension; dP is the unaligned distance', () => {
    const a = smoothSe3Curve(ls, 25, 3, 12);
    const b = smoothSe3Curve(ls, 25, 3, 13);
    const q = ls.srvt(a);
    expect(q.q.rows).toBe(24);
    expect(q.q.cols).toBe(18);
    expect(q.q.data.length).toBe(24 * 18);
    const eta = ls.rightLogDerivative(a);
    expect([eta.rows, eta.cols]).toEqual([24, 18]);
    expect(ls.dP(a, b)).toBeCloseTo(ls.align(a, b).unalignedDistance, 13);
    expect(ls.dP(a, b, { rotationWeight: 2 })).not.toBe(ls.dP(a, b));
  });
});

describe('alignment', () => {
  it('recovers a known warp and returns typed arrays', () => {
    const a = smoothSo3Curve(ls, 101, 3, 14, warp);
    const b = smoothSo3Curve(ls, 101, 3, 14);
    const r = ls.align(a, b, { depth: 10 });
    expect(r.phi).toBeInstanceOf(Float64Array);
    expect(r.path).toBeInstanceOf(Int32Array);
    expect(r.grid).toEqual(a.grid);
    expect(r.phi[0]).toBe(0);
    expect(r.phi[100]).toBe(1);
    for (let k = 1; k <= 100; ++k) expect(r.phi[k]!).toBeGreaterThanOrEqual(r.phi[k - 1]!);
    let err = 0;
    for (let k = 0; k <= 100; ++k) err = Math.max(err, Math.abs(r.phi[k]! - warp(r.grid[k]!)));
    expect(err).toBeLessThan(0.03);
    expect(r.distance).toBeLessThan(0.1 * r.unalignedDistance);
    expect(r.aligned).toBeUndefined();
    expect(Array.from(r.path.subarray(0, 2))).toEqual([0, 0]);
    expect(Array.from(r.path.subarray(-2))).toEqual([100, 100]);
  });

  it('options default as documented and `aligned` returns b o phi', () => {
    const a = smoothSo3Curve(ls, 40, 2, 15);
    const b = smoothSo3Curve(ls, 40, 2, 16, warp);
    expect(ls.align(a, b)).toEqual(ls.align(a, b, { ...DEFAULT_ALIGN_OPTIONS }));
    expect(ls.align(a, b, { depth: 3 }).distance).not.toBe(ls.align(a, b).distance);
    const r = ls.align(a, b, { aligned: true });
    const aligned = r.aligned as Curve;
    expect(aligned.samples).toBe(40);
    expect(ls.dP(a, aligned)).toBeCloseTo(r.distance, 12);
    expect(ls.distance(a, b)).toBe(r.distance);
  });
});

describe('DP trace (teaching)', () => {
  it('records the exact DP: A(n1, n2) and the path equal align(exact), candidates are N(i, j) of (3.30)', () => {
    const a = smoothSo3Curve(ls, 13, 2, 21, warp);
    const b = smoothSo3Curve(ls, 13, 2, 22);
    for (const depth of [2, 4]) {
      const t = ls.traceDp(a, b, { depth });
      const r = ls.align(a, b, { depth, exact: true });
      expect(t.energy).toBe(r.energy);
      expect(Array.from(t.path)).toEqual(Array.from(r.path));
      expect([t.n1, t.n2]).toEqual([12, 12]);
      const gcd = (x: number, y: number): number => (y === 0 ? x : gcd(y, x % y));
      for (let i = 0; i <= 12; ++i)
        for (let j = 0; j <= 12; ++j) {
          const n = i * 13 + j;
          let expected = 0;
          for (let k = Math.max(0, i - depth); k < i; ++k) for (let l = Math.max(0, j - depth); l < j; ++l) if (gcd(i - k, j - l) === 1) ++expected;
          expect(t.offsets[n + 1]! - t.offsets[n]!).toBe(expected);
          let best = Infinity;
          for (let c = t.offsets[n]!; c < t.offsets[n + 1]!; ++c) {
            expect(t.total[c]).toBe(t.value[t.k[c]! * 13 + t.l[c]!]! + t.edge[c]!);
            best = Math.min(best, t.total[c]!);
          }
          if (i > 0 && j > 0) {
            expect(t.value[n]).toBe(best);
            expect(t.total[t.offsets[n]! + t.chosen[n]!]).toBe(best);
          }
        }
    }
  });

  it('refuses pairs that are too large and unknown options, and the module stays usable', () => {
    const big = smoothSo3Curve(ls, 80, 1, 23);
    expect(() => ls.traceDp(big, big)).toThrow(/at most 64 segments per curve, got 79 and 79/);
    expect(() => ls.traceDp(big, big, { dept: 3 } as never)).toThrow(/unknown alignment option 'dept'/);
    const a = smoothSo3Curve(ls, 9, 1, 24);
    expect(ls.traceDp(a, a, { depth: 3 }).energy).toBeCloseTo(0, 12);
  });
});

describe('handles and memory', () => {
  it('1000 alignments leave the wasm heap flat', () => {
    const a = smoothSo3Curve(ls, 30, 4, 17);
    const b = smoothSo3Curve(ls, 30, 4, 18, warp);
    const first = ls.align(a, b, { aligned: true });
    const before = ls.heapStats();
    for (let i = 0; i < 1000; ++i) ls.align(a, b, { aligned: i % 2 === 0 });
    const after = ls.heapStats();
    expect(after).toEqual(before);
    expect(ls.align(a, b).distance).toBe(first.distance);
  });

  it('CurveSet handles free their memory on dispose and refuse use afterwards', () => {
    const curves = [1, 2, 3].map((s) => smoothSo3Curve(ls, 20, 2, s));
    ls.curveSet(curves).dispose();
    const before = ls.heapStats();
    for (let i = 0; i < 100; ++i) {
      const set = ls.curveSet(curves);
      expect(set.size).toBe(3);
      set.alignPairs(new Int32Array([0, 1, 2, 0]));
      set.dispose();
      set.dispose(); // idempotent
    }
    const viaSymbol = ls.curveSet(curves);
    expect(viaSymbol.distanceMatrix().length).toBe(9);
    viaSymbol[Symbol.dispose]();
    expect(ls.heapStats()).toEqual(before);
    const set = ls.curveSet(curves);
    set.dispose();
    expect(() => set.alignPairs(new Int32Array([0, 1]))).toThrow(/disposed/);
    expect(() => ls.curveSet([curves[0]!, { ...curves[1]!, factors: 3 }])).toThrow(/curve 1\.rotations/);
    expect(ls.heapStats()).toEqual(before);
  });

  it('distanceMatrix is symmetric with a zero diagonal and matches pairwise alignment', () => {
    const curves = [1, 2, 3, 4].map((s) => smoothSo3Curve(ls, 25, 2, s));
    const m = ls.distanceMatrix(curves, { depth: 5 });
    for (let i = 0; i < 4; ++i) {
      expect(m[i * 4 + i]).toBe(0);
      for (let j = i + 1; j < 4; ++j) {
        expect(m[i * 4 + j]).toBe(ls.align(curves[i]!, curves[j]!, { depth: 5 }).distance);
        expect(m[j * 4 + i]).toBe(m[i * 4 + j]);
      }
    }
    const set = ls.curveSet(curves);
    try {
      expect(() => set.alignPairs(new Int32Array([0, 9]))).toThrow(/pair 0 = \(0, 9\) is out of range for 4 curves/);
    } finally {
      set.dispose();
    }
  });
});
