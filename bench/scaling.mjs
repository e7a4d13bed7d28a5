#!/usr/bin/env node
// Scaling of one pairwise alignment against the sample count N (issue 10, "Scaling"): time and
// peak memory per pair for N = 131, 500, 2000, 5000, 20000, multi-resolution and exact DP, native
// (the CLI's `align`, CPU time and peak RSS of the process) and wasm (the npm package in this
// Node process, thread CPU time and the wasm heap size). Two smooth random SO(3)^2 curves of N
// samples each (the same CSV files for both). Prints a table and writes an SVG plot.
//
//   node bench/scaling.mjs [--sizes 131,500,2000,5000,20000] [--exact-max 5000]
//                          [--cli build/bin/lieshape] [--svg docs/scaling.svg]
// Needs `npm run build` (dist/) and the native build (scripts/build-native.sh). The exact DP
// above --exact-max is not run (20000^2 nodes need 763 MiB of parents: refused by the 512 MiB
// table limit, which the script checks and reports).
import { spawnSync } from 'node:child_process';
import { mkdtempSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join, resolve } from 'node:path';
import { fileURLToPath, pathToFileURL } from 'node:url';
import { parseArgs } from 'node:util';
import { smoothCurve } from './smooth_curve.mjs';

const root = resolve(fileURLToPath(new URL('..', import.meta.url)));
const { values: args } = parseArgs({
  options: {
    sizes: { type: 'string', default: '131,500,2000,5000,20000' },
    'exact-max': { type: 'string', default: '5000' },
    cli: { type: 'string', default: join(root, 'build/bin/lieshape') },
    svg: { type: 'string', default: join(root, 'docs/scaling.svg') },
  },
});
const sizes = args.sizes.split(',').map(Number);
const exactMax = Number(args['exact-max']);
const { createLieshape } = await import(pathToFileURL(join(root, 'dist/index.js')).href);
const ls = await createLieshape();

// Two smooth SO(3)^2 curves (bench/smooth_curve.mjs).
const curve = (n, seed) => smoothCurve(ls, n, seed, 2);
const csv = (c) => {
  const rows = [];
  for (let k = 0; k < c.grid.length; ++k) rows.push([c.grid[k], ...c.rotations.subarray(k * 18, k * 18 + 18)].join(','));
  return rows.join('\n') + '\n';
};

const tmp = mkdtempSync(join(tmpdir(), 'lieshape-scaling-'));
const rows = [];
try {
  for (const n of sizes) {
    const a = curve(n, 1), b = curve(n, 7);
    writeFileSync(join(tmp, 'a.csv'), csv(a));
    writeFileSync(join(tmp, 'b.csv'), csv(b));
    for (const exact of [false, true]) {
      const row = { n, dp: exact ? 'exact' : 'multires' };
      if (exact && n > exactMax) {
        try {
          ls.align(a, b, { exact: true });
          row.note = 'ran';
        } catch (e) {
          row.note = `refused: ${String(e.message).slice(0, 80)}`;
        }
        rows.push(row);
        continue;
      }
      // native: /usr/bin/time -f gives user+sys CPU and peak RSS of the process.
      const r = spawnSync('/usr/bin/time', ['-f', '%U %S %M', args.cli, 'align', join(tmp, 'a.csv'), join(tmp, 'b.csv'), '--format', 'json', ...(exact ? ['--exact'] : [])], { encoding: 'utf8', maxBuffer: 1 << 28 });
      if (r.status !== 0) throw new Error(`native align failed: ${r.stderr}`);
      const [user, sys, rssKb] = r.stderr.trim().split('\n').at(-1).split(' ').map(Number);
      row.nativeS = user + sys;
      row.nativeMiB = rssKb / 1024;
      row.nativeDistance = JSON.parse(r.stdout).distance;
      // wasm: thread CPU time of this process around the call; the heap never shrinks, so the
      // size after the call bounds the pair's peak.
      const c0 = process.cpuUsage();
      const out = ls.align(a, b, { exact });
      const c1 = process.cpuUsage(c0);
      row.wasmS = (c1.user + c1.system) / 1e6;
      row.wasmHeapMiB = ls.heapStats().heapSize / 2 ** 20;
      row.wasmDistance = out.distance;
      rows.push(row);
      console.error(`N=${n} ${row.dp}: native ${row.nativeS.toFixed(3)} s, wasm ${row.wasmS.toFixed(3)} s`);
    }
  }
} finally {
  rmSync(tmp, { recursive: true, force: true });
}

console.log('| N | DP | native CPU s | native peak RSS MiB | wasm CPU s | wasm heap MiB | wasm/native | distance (native) | note |');
console.log('|---|---|---|---|---|---|---|---|---|');
for (const r of rows)
  console.log(`| ${r.n} | ${r.dp} | ${r.nativeS?.toFixed(3) ?? ''} | ${r.nativeMiB?.toFixed(0) ?? ''} | ${r.wasmS?.toFixed(3) ?? ''} | ${r.wasmHeapMiB?.toFixed(0) ?? ''} | ${r.nativeS ? (r.wasmS / r.nativeS).toFixed(2) : ''} | ${r.nativeDistance?.toPrecision(6) ?? ''} | ${r.note ?? ''} |`);

// SVG: log-log time against N, one line per (native|wasm) x (multires|exact).
const W = 560, H = 360, L = 60, B = 40, T = 20, R = 150;
const pts = rows.flatMap((r) => (r.nativeS ? [{ n: r.n, t: r.nativeS, key: `native ${r.dp}` }, { n: r.n, t: r.wasmS, key: `wasm ${r.dp}` }] : []));
const lx = (n) => Math.log10(n), ly = (t) => Math.log10(Math.max(t, 1e-4));
const [x0, x1] = [Math.min(...pts.map((p) => lx(p.n))), Math.max(...pts.map((p) => lx(p.n)))];
const [y0, y1] = [Math.floor(Math.min(...pts.map((p) => ly(p.t)))), Math.ceil(Math.max(...pts.map((p) => ly(p.t))))];
const X = (n) => L + ((lx(n) - x0) / (x1 - x0 || 1)) * (W - L - R), Y = (t) => H - B - ((ly(t) - y0) / (y1 - y0 || 1)) * (H - B - T);
const colors = { 'native multires': '#1f77b4', 'wasm multires': '#6baed6', 'native exact': '#d62728', 'wasm exact': '#fc9272' };
let svg = `<svg xmlns="http://www.w3.org/2000/svg" width="${W}" height="${H}" font-family="sans-serif" font-size="12">\n`;
svg += `<rect width="${W}" height="${H}" fill="white"/>\n<line x1="${L}" y1="${H - B}" x2="${W - R}" y2="${H - B}" stroke="black"/><line x1="${L}" y1="${T}" x2="${L}" y2="${H - B}" stroke="black"/>\n`;
for (const n of sizes) svg += `<text x="${X(n)}" y="${H - B + 16}" text-anchor="middle">${n}</text>\n`;
for (let e = y0; e <= y1; ++e) svg += `<text x="${L - 6}" y="${Y(10 ** e) + 4}" text-anchor="end">1e${e}</text><line x1="${L}" x2="${W - R}" y1="${Y(10 ** e)}" y2="${Y(10 ** e)}" stroke="#eee"/>\n`;
svg += `<text x="${(L + W - R) / 2}" y="${H - 6}" text-anchor="middle">samples per curve N (log)</text>\n<text x="14" y="${(T + H - B) / 2}" transform="rotate(-90 14 ${(T + H - B) / 2})" text-anchor="middle">CPU seconds per pair (log)</text>\n`;
Object.entries(colors).forEach(([key, color], i) => {
  const p = pts.filter((q) => q.key === key);
  if (!p.length) return;
  svg += `<polyline fill="none" stroke="${color}" stroke-width="2" points="${p.map((q) => `${X(q.n).toFixed(1)},${Y(q.t).toFixed(1)}`).join(' ')}"/>\n`;
  svg += `<text x="${W - R + 10}" y="${T + 16 * i + 10}" fill="${color}">${key}</text>\n`;
});
svg += '</svg>\n';
writeFileSync(args.svg, svg);
console.log(`\nplot: ${args.svg}`);
