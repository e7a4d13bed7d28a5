#!/usr/bin/env node
// wasm A/B: the multi-resolution DP of one pair of smooth SO(3)^23 curves (N and 0.8 N samples,
// the default options) in two or more builds of the npm package, runs alternated so that a shared,
// noisy machine affects every build alike. Prints each build's min and median thread CPU time per
// N, and the ratios to the first build. Not a test threshold.
//   node bench/wasm_ab.mjs BASE_CHECKOUT NEW_CHECKOUT [--runs 5] [--sizes 600,1500,3000]
// Each checkout needs `npm run build` (its dist/).
import { join, resolve } from 'node:path';
import { pathToFileURL } from 'node:url';
import { parseArgs } from 'node:util';
import { smoothCurve } from './smooth_curve.mjs';

const { values, positionals } = parseArgs({
  allowPositionals: true,
  options: { runs: { type: 'string', default: '5' }, sizes: { type: 'string', default: '600,1500,3000' } },
});
if (positionals.length < 2) {
  console.error('usage: node bench/wasm_ab.mjs BASE_CHECKOUT NEW_CHECKOUT [...] [--runs R] [--sizes N,N]');
  process.exit(2);
}
const runs = Math.max(1, Number(values.runs) || 5);
const sizes = values.sizes.split(',').map(Number).filter((n) => n >= 3);
const builds = [];
for (const dir of positionals) {
  const { createLieshape } = await import(pathToFileURL(join(resolve(dir), 'dist/index.js')).href);
  builds.push({ dir, ls: await createLieshape() });
}

// Smooth SO(3)^23 curves (bench/smooth_curve.mjs).
const curve = (ls, n, seed) => smoothCurve(ls, n, seed, 23);

const median = (xs) => [...xs].sort((a, b) => a - b)[Math.floor(xs.length / 2)];
for (const n of sizes) {
  const inputs = builds.map(({ ls }) => [curve(ls, n, 1), curve(ls, Math.round(n * 0.8), 7)]);
  const times = builds.map(() => []);
  const distances = builds.map(() => NaN);
  for (let r = 0; r < runs; ++r) {
    builds.forEach(({ ls }, b) => {
      const t0 = process.cpuUsage();
      distances[b] = ls.align(inputs[b][0], inputs[b][1]).distance;
      const t = process.cpuUsage(t0);
      times[b].push((t.user + t.system) / 1e6);
    });
  }
  const base = Math.min(...times[0]);
  builds.forEach(({ dir }, b) => {
    const min = Math.min(...times[b]);
    console.log(`N ${n}  ${dir}: min ${min.toFixed(3)} s, median ${median(times[b]).toFixed(3)} s, ` +
      `ratio to the first ${(base / min).toFixed(2)}, distance ${distances[b].toPrecision(10)}`);
  });
}
