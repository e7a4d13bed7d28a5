// The malformed-input table (tests/malformed/table.json; see its README) through the npm package:
// each case edits one clean file; must-fail cases must throw a LieshapeError whose message holds
// the table's text, must-accept cases must give the clean input's result (curves to the case's
// tolerance). The CLI runs the same table in tests/cpp/test_malformed_table.cpp.
import { readFileSync, readdirSync } from 'node:fs';
import { join } from 'node:path';
import { beforeAll, describe, expect, it } from 'vitest';

import { createLieshape, type Curve, type Lieshape, LieshapeError } from '../../dist/index.js';
import { repoRoot } from './helpers.js';

interface Edit { op: string; [k: string]: unknown }
interface Case { id: string; format: string; edits: Edit[]; expect: string; message?: string; npm?: boolean; tolerance?: number }
const dir = join(repoRoot, 'tests/malformed');
const table = JSON.parse(readFileSync(join(dir, 'table.json'), 'utf8')) as { files: Record<string, string>; cases: Case[] };
const clean: Record<string, string> = {};
for (const f of readdirSync(join(dir, 'synthetic_clean'))) clean[f] = readFileSync(join(dir, 'synthetic_clean', f), 'latin1');

const utf8 = new TextDecoder('utf-8', { ignoreBOM: true });

/** "\xHH" stands for the character HH (as in the C++ runner). */
const decode = (s: unknown): string => String(s).replace(/\\x([0-9A-Fa-f]{2})/g, (_, h: string) => String.fromCharCode(parseInt(h, 16)));
const g = (v: number, digits = 17): string => {
  // C's %.*g: shortest of fixed/exponent at `digits` significant digits, trailing zeros removed.
  const e = v === 0 ? 0 : Math.floor(Math.log10(Math.abs(v)));
  const s = e < -4 || e >= digits ? v.toExponential(digits - 1) : v.toFixed(Math.max(0, digits - 1 - e));
  return s.includes('e') ? s.replace(/\.?0+e/, 'e') : s.includes('.') ? s.replace(/\.?0+$/, '') : s;
};

function apply(text: string, e: Edit): string {
  const n = (k: string): number => Number(e[k]);
  switch (e.op) {
    case 'prepend': return decode(e.text) + text;
    case 'append': return text + decode(e.text);
    case 'set': return decode(e.text);
    case 'strip-final-newline': return text.replace(/\n+$/, '');
    case 'eol': return text.split('\n').join(decode(e.text));
    case 'utf16le': return '\xFF\xFE' + [...text].map((c) => c + '\0').join('');
    case 'replace': {
      const from = decode(e.from), to = decode(e.to);
      if (!text.includes(from)) throw new Error('table: replace did not find its text');
      return e.all ? text.split(from).join(to) : text.replace(from, () => to);
    }
    default: break;
  }
  const lines = text.split('\n');
  if (lines[lines.length - 1] === '') lines.pop();
  const at = (line: number): number => {
    if (line < 1 || line > lines.length) throw new Error('table: no such line');
    return line - 1;
  };
  const fields = (i: number, f: (x: string[]) => void): void => {
    const x = lines[i]!.split(',');
    f(x);
    lines[i] = x.join(',');
  };
  switch (e.op) {
    case 'suffix-lines': for (let i = 0; i < lines.length; i++) lines[i] += decode(e.text); break;
    case 'suffix-line': lines[at(n('line'))] += decode(e.text); break;
    case 'insert-at-line': { const i = at(n('line')); const l = lines[i]!; lines[i] = l.slice(0, n('column') - 1) + decode(e.text) + l.slice(n('column') - 1); break; }
    case 'line': lines[at(n('line'))] = decode(e.text); break;
    case 'truncate-lines': {
      let keep = lines.length;
      if (e.keep !== undefined) keep = Math.floor(lines.length * Number(e.keep));
      if (e['drop-last'] !== undefined) keep = lines.length - n('drop-last');
      if (e['keep-lines'] !== undefined) keep = n('keep-lines');
      lines.length = keep;
      break;
    }
    case 'round': case 'map-s': case 'drop-last-field-all':
      for (let i = 0; i < lines.length; i++) {
        if (lines[i] === '' || lines[i]!.startsWith('#')) continue;
        fields(i, (x) => {
          if (e.op === 'round') for (let k = 1; k < x.length; k++) x[k] = g(Number(x[k]), n('digits'));
          if (e.op === 'map-s') x[0] = g(Number(x[0]) * n('scale') + n('shift'));
          if (e.op === 'drop-last-field-all') x.pop();
        });
      }
      break;
    case 'map-s-line': fields(at(n('line')), (x) => { x[0] = decode(e.value); }); break;
    case 'field': fields(at(n('line')), (x) => { x[n('field') - 1] = decode(e.text); }); break;
    case 'drop-last-field': fields(at(n('line')), (x) => { x.pop(); }); break;
    case 'negate-row-rotation': fields(at(n('line')), (x) => { for (let k = 1; k <= 9; k++) x[k] = g(-Number(x[k])); }); break;
    case 'group': break;
    default: throw new Error(`table: unknown edit '${e.op}'`);
  }
  return lines.map((l) => l + '\n').join('');
}

let ls: Lieshape;
beforeAll(async () => {
  ls = await createLieshape();
});

/** What the package computes from a set of files: the clips' curves (mocap) or one alignment (curve). */
function compute(files: Record<string, string>, format: string, group: string): { curves?: Curve[]; distance?: number; entries?: unknown } {
  if (format === 'curve') {
    const a = ls.parseCurveCsv(files['a.csv']!, { file: 'a.csv', group: group.toUpperCase() as 'SO3' });
    const b = ls.parseCurveCsv(files['b.csv']!, { file: 'b.csv', group: group.toUpperCase() as 'SO3' });
    return { curves: [a], distance: ls.align(a, b).distance };
  }
  const entries = ls.parseManifest(files['motions.tsv']!, { file: 'motions.tsv' });
  const curves = entries.map((e) => {
    const clip = ls.loadMocapClip({ asf: files[e.asf]!, asfFile: e.asf, amc: files[e.amc]!, amcFile: e.amc });
    try {
      return clip.curve({ preset: 'default', start: e.start, end: e.end });
    } finally {
      clip.dispose();
    }
  });
  return { curves, entries: entries.map((e) => [e.amc, e.asf, e.start, e.end]) };
}

function closeCurves(a: Curve[], b: Curve[], tol: number): void {
  expect(a.length).toBe(b.length);
  a.forEach((c, i) => {
    const d = b[i]!;
    expect(c.factors).toBe(d.factors);
    expect(c.grid.length).toBe(d.grid.length);
    for (let k = 0; k < c.grid.length; k++) expect(Math.abs(c.grid[k]! - d.grid[k]!)).toBeLessThanOrEqual(tol);
    for (let k = 0; k < c.rotations.length; k++) expect(Math.abs(c.rotations[k]! - d.rotations[k]!)).toBeLessThanOrEqual(tol);
  });
}

describe('malformed-input table through the npm package', () => {
  it('has at least 100 cases', () => expect(table.cases.length).toBeGreaterThanOrEqual(100));

  it('every case gives the error it names or the clean result', () => {
    const cleanMocap = compute(clean, 'asf', 'so3');
    const cleanCurve = compute(clean, 'curve', 'so3');
    let checked = 0;
    for (const c of table.cases) {
      if (c.npm === false) continue;
      const file = table.files[c.format]!;
      let text = clean[file]!;
      let group = 'so3';
      for (const e of c.edits) {
        text = apply(text, e);
        if (e.op === 'group') group = String(e.group);
      }
      // A user's file reaches the package as text decoded from UTF-8 (fs.readFileSync(f, 'utf8'),
      // File.text()); the BOM is kept (ignoreBOM), as readFileSync does.
      const files = { ...clean, [file]: utf8.decode(Buffer.from(text, 'latin1')) };
      let result: ReturnType<typeof compute> | undefined;
      let error: unknown;
      try {
        result = compute(files, c.format, group);
      } catch (e) {
        error = e;
      }
      if (c.expect === 'fail') {
        expect(error, `case ${c.id} must fail`).toBeInstanceOf(LieshapeError);
        expect((error as Error).message, `case ${c.id}`).toContain(c.message!);
      } else {
        expect(error, `case ${c.id} must be accepted`).toBeUndefined();
        if (c.expect === 'accept') {
          const ref = c.format === 'curve' ? cleanCurve : cleanMocap;
          const tol = c.tolerance ?? 1e-12;
          closeCurves(result!.curves!, ref.curves!, Math.max(tol, 1e-12));
          if (ref.distance !== undefined) expect(Math.abs(result!.distance! - ref.distance)).toBeLessThanOrEqual(tol * Math.max(1, ref.distance));
        }
      }
      checked++;
    }
    expect(checked).toBeGreaterThanOrEqual(100);
    // The module is still usable after every error.
    expect(compute(clean, 'curve', 'so3').distance).toBe(cleanCurve.distance);
  });
});
