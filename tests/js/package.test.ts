// The package as published works: pack it (scripts/pack-npm.mjs), install the tarball into a fresh
// directory, import it from Node by its name and run an alignment and a pooled distance matrix;
// then follow only the shipped README: its first example (synthetic curves) prints what the README
// shows, its study example runs as written on real CMU clips, and
// its types check in a strict Node project and a strict DOM project (no skipLibCheck).
import { execFileSync } from 'node:child_process';
import { existsSync, readFileSync, writeFileSync } from 'node:fs';
import { join, resolve } from 'node:path';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';

import { repoRoot, tempDir } from './helpers.js';

let tmp: ReturnType<typeof tempDir>;
let tarball: string;
let files: string[];

beforeAll(() => {
  tmp = tempDir('lieshape-pack-');
  const out = execFileSync('node', [join(repoRoot, 'scripts/pack-npm.mjs'), '--pack-destination', tmp.dir], {
    cwd: repoRoot,
    encoding: 'utf8',
  });
  const info = JSON.parse(out) as { filename: string; files: { path: string }[] }[];
  tarball = join(tmp.dir, info[0]!.filename);
  files = info[0]!.files.map((f) => f.path);
});
afterAll(() => tmp.cleanup());

let app: string | null = null;
/** The temp project with the tarball installed (once). */
function appDir(): string {
  if (app) return app;
  app = join(tmp.dir, 'app');
  execFileSync('mkdir', ['-p', app]);
  writeFileSync(join(app, 'package.json'), JSON.stringify({ name: 'app', version: '1.0.0', type: 'module', private: true }));
  execFileSync('npm', ['install', '--no-audit', '--no-fund', '--offline', tarball], { cwd: app, encoding: 'utf8' });
  return app;
}

/** The first ```js block after `heading` in the shipped README. */
function readmeBlock(readme: string, heading: string, lang = 'js'): string {
  const at = readme.indexOf(heading);
  expect(at).toBeGreaterThanOrEqual(0);
  const fence = '```' + lang + '\n';
  const start = readme.indexOf(fence, at);
  expect(start).toBeGreaterThanOrEqual(0);
  return readme.slice(start + fence.length, readme.indexOf('```', start + fence.length));
}

const cmu = resolve(repoRoot, '../shared/data/cmu');
const haveData = existsSync(join(cmu, 'thesis_motions.tsv'));

describe('npm package', () => {
  it('ships the built JS, its .d.ts and the wasm, and no sources or tests', () => {
    for (const f of ['package.json', 'dist/index.js', 'dist/index.d.ts', 'dist/pool/worker.js', 'dist/wasm/lieshape.mjs', 'dist/wasm/lieshape.wasm', 'dist/wasm/lieshape.d.mts'])
      expect(files).toContain(f);
    expect(files.some((f) => f.startsWith('js/') || f.startsWith('tests/') || f.startsWith('cpp/') || f.startsWith('wasm/'))).toBe(false);
    for (const f of ['README.md', 'LICENSE', 'docs/api/index.html']) expect(files).toContain(f);
  });

  it('installs from the tarball and works when imported by name', () => {
    const app = appDir();
    writeFileSync(
      join(app, 'main.mjs'),
      `import { createLieshape, createDistancePool, LieshapeError } from 'lieshape';
const ls = await createLieshape();
const rot = (k, n, s) => ls.so3Exp([Math.sin(s + 3 * k / n), 0.5 * k / n, Math.cos(s * k / n)]);
const curve = (s) => { const n = 40, R = new Float64Array(n * 2 * 9);
  for (let k = 0; k < n; ++k) { R.set(rot(k, n, s), 18 * k); R.set(rot(k, n, s + 1), 18 * k + 9); }
  return ls.so3Curve(R, { factors: 2 }); };
const curves = [curve(1), curve(2), curve(3)];
const r = ls.align(curves[0], curves[1], { depth: 5 });
const pool = await createDistancePool({ size: 2 });
const m = await pool.distanceMatrix(curves, { depth: 5 });
await pool.dispose();
let error = null;
try { ls.align(curves[0], { ...curves[1], factors: 3 }); } catch (e) { error = e instanceof LieshapeError && e instanceof Error ? e.message : 'wrong type'; }
console.log(JSON.stringify({ distance: r.distance, phi: r.phi.length, m01: m[1], single: ls.distanceMatrix(curves, { depth: 5 })[1], error }));
`,
    );
    const out = JSON.parse(execFileSync('node', ['main.mjs'], { cwd: app, encoding: 'utf8' })) as Record<string, unknown>;
    expect(out.distance).toBeGreaterThan(0);
    expect(out.phi).toBe(40);
    expect(out.m01).toBe(out.single);
    expect(out.error).toMatch(/curve b\.rotations has/);
    // the installed package exposes its types
    const pkg = JSON.parse(readFileSync(join(app, 'node_modules/lieshape/package.json'), 'utf8')) as { exports: Record<string, unknown> };
    expect(pkg.exports['.']).toEqual({ types: './dist/index.d.ts', default: './dist/index.js' });
  });

  it('ships a JS-first README whose 15-line study example runs as written', () => {
    const app = appDir();
    const readme = readFileSync(join(app, 'node_modules/lieshape/README.md'), 'utf8');
    expect(readme).toMatch(/npm install lieshape/);
    expect(readme).not.toMatch(/scripts\/demo\.sh|\.\.\/shared/);
    const example = readmeBlock(readme, '## A motion study in 15 lines');
    expect(example.trimEnd().split('\n').length).toBeLessThanOrEqual(15);
    if (!haveData) {
      if (process.env.LIESHAPE_REQUIRE_DATA === '1') throw new Error(`LIESHAPE_REQUIRE_DATA=1 but ${cmu} is missing`);
      console.warn('README study example not run: CMU data missing');
      return;
    }
    // The example's motions.tsv: three labels, two clips each (absolute paths).
    const rows = readFileSync(join(cmu, 'thesis_motions.tsv'), 'utf8').trim().split('\n').slice(1).map((l) => l.split('\t'));
    const pick = ['Walk', 'Boxing', 'Forward Jump'].flatMap((label) => rows.filter((r) => r[0] === label).slice(0, 2));
    writeFileSync(join(app, 'motions.tsv'), ['label\tamc\tasf\tstart\tend', ...pick.map((r) => [r[0], join(cmu, r[1]!), join(cmu, r[2]!), r[3], r[4]].join('\t'))].join('\n') + '\n');
    writeFileSync(join(app, 'study.mjs'), example);
    const out = execFileSync('node', ['study.mjs'], { cwd: app, encoding: 'utf8', timeout: 300_000 });
    expect(out).toMatch(/^load 6\/6$/m);
    expect(out).toMatch(/^dp 15\/15$/m);
    for (const method of ['dp', 'logsig']) expect(out).toMatch(new RegExp(`^${method} 6 clips, 3 classes: silhouette -?[01]\\.\\d{3}, k-medoids ARI -?[01]\\.\\d{3}$`, 'm'));
  });

  it('ships a first example that needs no data, runs as written and prints what the README says', () => {
    // A developer without motion files had only fragments with undefined inputs (rotationsA, ...).
    const app = appDir();
    const readme = readFileSync(join(app, 'node_modules/lieshape/README.md'), 'utf8');
    const example = readmeBlock(readme, '## First steps (no data needed)');
    const printed = readmeBlock(readme, '## First steps (no data needed)', 'text');
    writeFileSync(join(app, 'first.mjs'), example);
    const out = execFileSync('node', ['first.mjs'], { cwd: app, encoding: 'utf8', timeout: 300_000 });
    expect(out).toBe(printed);
  });

  it('ships a pool search example that needs no data, runs as written and prints what the README says', () => {
    const app = appDir();
    const readme = readFileSync(join(app, 'node_modules/lieshape/README.md'), 'utf8');
    writeFileSync(join(app, 'search.mjs'), readmeBlock(readme, '### Searching many recordings'));
    const out = execFileSync('node', ['search.mjs'], { cwd: app, encoding: 'utf8', timeout: 300_000 });
    expect(out).toBe(readmeBlock(readme, '### Searching many recordings', 'text'));
  });

  it('its types check under strict with plain ES2022 + @types/node, and with DOM', () => {
    const app = appDir();
    writeFileSync(
      join(app, 'main.ts'),
      `import { createLieshape, createDistancePool, loadStudy, LieshapeError, type Curve, type Study, type PresetInfo, type SubsequenceMatch, type RecordingError } from 'lieshape';
const ls = await createLieshape();
const c: Curve = ls.so3Curve(new Float64Array(18), { factors: 1 });
const d: number = ls.align(c, c, { preset: 'default', depth: 4 }).distance;
const p: PresetInfo = ls.preset('thesis');
const pool = await createDistancePool({ size: 1 });
const s: Study = await loadStudy({ manifest: { text: '', name: 'm.tsv' }, files: {}, pool });
const e = new LieshapeError('ParseError', 'x', { file: 'a', line: 1 });
// @ts-expect-error unknown options are type errors too
ls.align(c, c, { dept: 4 });
console.log(d, p.version, s.dp?.analysis.pcaCosine.silhouetteTrueLabels, e.line);
// a progress report always has an estimate (it comes after a block); it was typed number | null
await pool.distanceMatrix([c, c], {}, { onProgress: ({ etaMs }) => { const eta: number = etaMs; console.log(eta); } });
// a search resolves with one match list per recording; with onRecordingError an entry may be null
const found: SubsequenceMatch[][] = await pool.search(c, [c], { top: 1 }, { onProgress: ({ done }) => console.log(done) });
const kept: (SubsequenceMatch[] | null)[] = await pool.search(c, [c], {}, { onRecordingError: (r: RecordingError) => console.log(r.index) });
// @ts-expect-error entries may be null with onRecordingError
const notNull: SubsequenceMatch[][] = await pool.search(c, [c], {}, { onRecordingError: () => {} });
console.log(found[0]?.[0]?.start, kept.length, notNull.length);
await pool.dispose();
ls.dispose();
`,
    );
    const base = { target: 'ES2022', strict: true, noEmit: true, skipLibCheck: false, noUncheckedIndexedAccess: true };
    const configs = {
      'tsconfig.node.json': { ...base, module: 'NodeNext', moduleResolution: 'NodeNext', lib: ['ES2022'], types: ['node'] },
      'tsconfig.dom.json': { ...base, module: 'ESNext', moduleResolution: 'Bundler', lib: ['ES2022', 'DOM', 'DOM.Iterable'], types: [] },
    };
    execFileSync('mkdir', ['-p', join(app, 'node_modules/@types')]);
    execFileSync('ln', ['-sfn', join(repoRoot, 'node_modules/@types/node'), join(app, 'node_modules/@types/node')]);
    for (const [name, compilerOptions] of Object.entries(configs)) {
      writeFileSync(join(app, name), JSON.stringify({ compilerOptions, files: ['main.ts'] }));
      const r = (() => {
        try {
          return execFileSync(join(repoRoot, 'node_modules/.bin/tsc'), ['-p', name], { cwd: app, encoding: 'utf8' });
        } catch (err) {
          return String((err as { stdout?: string }).stdout ?? err);
        }
      })();
      expect(r, name).toBe('');
    }
    // No internal members in the public types.
    const dts = readFileSync(join(app, 'node_modules/lieshape/dist/lieshape.d.ts'), 'utf8');
    expect(dts).not.toMatch(/\braw\b|RawModule|@internal/);
  });
});
