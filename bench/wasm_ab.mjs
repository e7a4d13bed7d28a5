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

// A smooth SO(3)^23 curve: exp of a sum of four sines per coordinate (seeded LCG coefficients).
function curve(ls, n, seed, factors = 23) {
  const rotations = new Float64Array(n * factors * 9), grid = new Float64Array(n);
  let s = seed;
  const rnd = () => (s = (s * 1103515245 + 12345) % 2147483648) / 2147483648 - 0.5;
  const c = Array.from({ length: factors * 3 * 4 }, rnd);
  for (let k = 0; k < n; ++k) {
    const t = k / (n - 1);
    grid[k] = t;
    for (let f = 0; f < factors; ++f) {
      const w = [0, 1, 2].map((a) => c.slice((f * 3 + a) * 4, (f * 3 + a) * 4 + 4).reduce((v, x, h) => v + x * Math.sin((h + 1) * 3 * t + a), 0));
      rotations.set(ls.so3Exp(w), (k * factors + f) * 9);
    }
  }
  return { group: 'SO3', factors, grid, rotations };
}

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
