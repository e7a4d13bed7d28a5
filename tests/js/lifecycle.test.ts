// The handle classes are made only by the package's factories, and a handle whose Lieshape
// instance was disposed refuses to run, with a LieshapeError that says what to do.
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';

import { createDistancePool, createLieshape, CurveSet, DistancePool, Lieshape, LieshapeError, MocapClip } from '../../dist/index.js';
import { expectLieshapeError, smoothSo3Curve } from './helpers.js';

const clean = join(import.meta.dirname, '..', 'malformed', 'synthetic_clean');

const expectInvalid = (f: () => unknown, message: RegExp) => expectLieshapeError(f, 'InvalidArgument', message);

describe('constructing the handle classes directly', () => {
  // The constructors are private in the types (the @ts-expect-error lines fail the typecheck if
  // they become constructible again); plain JS calls them anyway, and gets a clear error.
  const construct = (C: unknown) => () => new (C as new (...args: unknown[]) => unknown)();
  it('new Lieshape() throws, naming createLieshape', () => {
    // @ts-expect-error: the constructor is private
    expect(() => new Lieshape()).toThrow(LieshapeError);
    expectInvalid(construct(Lieshape), /new Lieshape\(\) is not supported: create a Lieshape with await createLieshape\(\)/);
  });
  it('new CurveSet(), new MocapClip(), new DistancePool() throw, naming their factories', () => {
    // @ts-expect-error: the constructor is private
    expect(() => new CurveSet()).toThrow(LieshapeError);
    // @ts-expect-error: the constructor is private
    expect(() => new MocapClip()).toThrow(LieshapeError);
    // @ts-expect-error: the constructor is private
    expect(() => new DistancePool()).toThrow(LieshapeError);
    expectInvalid(construct(CurveSet), /ls\.curveSet\(curves\)/);
    expectInvalid(construct(MocapClip), /ls\.loadMocapClip/);
    expectInvalid(construct(DistancePool), /createDistancePool\(\)/);
  });
  it('the factories still make working instances', async () => {
    const ls = await createLieshape();
    expect(ls).toBeInstanceOf(Lieshape);
    const set = ls.curveSet([smoothSo3Curve(ls, 20, 1, 1), smoothSo3Curve(ls, 20, 1, 2)]);
    expect(set).toBeInstanceOf(CurveSet);
    expect(set.distanceMatrix()[1]).toBeGreaterThan(0);
    set.dispose();
    ls.dispose();
  });
});

describe('handles that outlive their Lieshape instance', () => {
  it('a CurveSet and a MocapClip throw once their instance is disposed; dispose() stays harmless; other instances are unaffected', async () => {
    const ls = await createLieshape();
    const other = await createLieshape();
    const curves = [smoothSo3Curve(ls, 20, 1, 1), smoothSo3Curve(ls, 20, 1, 2), smoothSo3Curve(ls, 20, 1, 3)];
    const set = ls.curveSet(curves);
    const expected = set.distanceMatrix();
    const clip = ls.loadMocapClip({
      asf: readFileSync(join(clean, 'skeleton.asf'), 'utf8'),
      asfFile: 'skeleton.asf',
      amc: readFileSync(join(clean, 'a.amc'), 'utf8'),
      amcFile: 'a.amc',
    });
    const otherSet = other.curveSet(curves);
    ls.dispose();
    const belongs = /this (CurveSet|MocapClip) belongs to a Lieshape instance that has been disposed: dispose its handles before the instance/;
    expectInvalid(() => set.distanceMatrix(), belongs);
    expectInvalid(() => set.alignPairs(new Int32Array([0, 1])), belongs);
    expectInvalid(() => clip.curve(), belongs);
    expectInvalid(() => clip.info, belongs);
    expectInvalid(() => clip.jointPositions(), belongs);
    set.dispose();
    clip.dispose();
    set.dispose();
    expect(otherSet.distanceMatrix()).toEqual(expected);
    otherSet.dispose();
    other.dispose();
  });
});

describe('methods called detached from their handle', () => {
  it('curves.map(ls.validateCurve), const { align } = ls, set.distanceMatrix and pool.distanceMatrix as callbacks work', async () => {
    const ls = await createLieshape();
    const curves = [1, 2, 3].map((seed) => smoothSo3Curve(ls, 20, 1, seed));
    // These failed with "Cannot read properties of undefined (reading 'raw')" / "(reading 'size')".
    expect(curves.map(ls.validateCurve)).toEqual(curves);
    const { align, distanceMatrix } = ls;
    expect(align(curves[0]!, curves[1]!).distance).toBe(ls.align(curves[0]!, curves[1]!).distance);
    const set = ls.curveSet(curves);
    const matrix = set.distanceMatrix;
    expect(matrix()).toEqual(distanceMatrix(curves));
    // extra arguments of map reach the options parameter and are refused by name, not misread
    expectInvalid(() => curves.map(ls.logSignature as never), /options must be an object, got 0$/);
    const pool = await createDistancePool({ size: 1 });
    const run = pool.distanceMatrix;
    expect(await run(curves)).toEqual(set.distanceMatrix());
    const { dispose } = pool;
    await dispose();
    expect(pool.size).toBe(1);
    // still a plain object to look at: the bound methods are not enumerable own fields
    expect(Object.keys(ls)).toEqual([]);
    set.dispose();
    ls.dispose();
  });
});
