#!/usr/bin/env node
// The elastic mean of a class in wasm (issue 16 item 6), the same workload as
// build/bench/bench_shape_mean natively: the thesis manifest's 10 walks (130-frame windows) and
// its 9 forward jumps on their WHOLE files, default preset's curves (21 joints' local rotations,
// unit SRVT length; its DP). Prints CPU seconds, updates to convergence and
// F(mean) / F(medoid), with a peer in the same run: the distance matrix of the same curves
// (n(n-1)/2 ls.align calls), so that the ratio mean / matrix can be compared with the native one.
//
//   node bench/shape_mean_wasm.mjs [--shared ../shared] [--labels "Walk,Forward Jump"]
// Needs `npm run build` (dist/) and ../shared/data/cmu.
import { readFileSync } from 'node:fs';
import { join, resolve } from 'node:path';
import { fileURLToPath, pathToFileURL } from 'node:url';
import { parseArgs } from 'node:util';

const root = resolve(fileURLToPath(new URL('..', import.meta.url)));
const { values: args } = parseArgs({
  options: {
    shared: { type: 'string', default: join(root, '../shared') },
    labels: { type: 'string', default: 'Walk,Forward Jump' },
  },
});
const dist = (f) => pathToFileURL(join(root, 'dist', f)).href;
const { createLieshape } = await import(dist('index.js'));
const ls = await createLieshape();

const cmu = join(args.shared, 'data/cmu');
const manifest = ls.parseManifest(readFileSync(join(cmu, 'thesis_motions.tsv'), 'utf8'), { file: 'thesis_motions.tsv' });
const alignment = { preset: 'default' }; // the default preset's DP, as bench_shape_mean natively
const cpu = () => {
  const u = process.cpuUsage();
  return (u.user + u.system) / 1e6;
};

for (const [label, whole] of args.labels.split(',').map((l) => [l, l !== 'Walk'])) {
  const rows = manifest.filter((e) => e.label === label);
  const curves = rows.map((e) => {
    const clip = ls.loadMocapClip({ asf: readFileSync(join(cmu, e.asf), 'utf8'), asfFile: e.asf, amc: readFileSync(join(cmu, e.amc), 'utf8'), amcFile: e.amc });
    try {
      const range = whole ? { start: 0, end: clip.info.frames } : { start: e.start, end: e.end };
      return clip.curve({ preset: 'default', ...range });
    } finally {
      clip.dispose();
    }
  });
  let t = cpu();
  const m = ls.elasticMean(curves, { alignment });
  const meanS = cpu() - t;
  t = cpu();
  for (let i = 0; i < curves.length; ++i) for (let j = i + 1; j < curves.length; ++j) ls.align(curves[i], curves[j], alignment);
  const matrixS = cpu() - t;
  const frames = curves.reduce((s, c) => s + c.grid.length, 0);
  const updates = m.history.length - 1;
  console.log(`${label} (${curves.length} clips, ${whole ? 'whole files' : 'manifest windows'}, ${frames} frames): mean ${meanS.toFixed(2)} s CPU, ` +
    `${updates} updates (${m.history.filter((h) => !h.accepted).length} rejected), converged ${m.converged}, ` +
    `F(mean)/F(medoid) ${(m.frechet / m.history[0].frechet).toFixed(3)}; peer matrix ${matrixS.toFixed(2)} s (ratio ${(meanS / matrixS).toFixed(1)})`);
}
