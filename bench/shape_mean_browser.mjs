#!/usr/bin/env node
// The elastic mean in the browser (issue 16 item 6): the demo's "Elastic mean" panel in headless
// Chromium, on (a) the thesis manifest's 10 walks (its 130-frame windows: the manifest and the
// walk files are dropped, label "Walk") and (b) the 9 forward jumps as WHOLE files (dropped
// without a manifest; the panel's "selection" = every included motion). Time from "Compute mean"
// to its result (the page's own clock), the updates to convergence, F(mean) / F(medoid), and the
// CPU time Chromium used. The same workloads natively: build/bench/bench_shape_mean; in wasm under
// Node: bench/shape_mean_wasm.mjs. Not a test: no thresholds.
//   npm run web:build && node bench/shape_mean_browser.mjs
import { existsSync, readFileSync } from 'node:fs';
import { loadavg } from 'node:os';
import { join } from 'node:path';
import { openPage, sharedDir, startApp, waitForMotions } from '../tests/e2e/support.mjs';
import { treeCpuSeconds } from './process_cpu.mjs';

const cmu = join(sharedDir, 'data/cmu');
const manifest = join(cmu, 'thesis_motions.tsv');
if (!existsSync(manifest)) {
  console.error(`${manifest} not found (needs ../shared beside the checkout)`);
  process.exit(2);
}
const rows = readFileSync(manifest, 'utf8').trim().split(/\r?\n/).slice(1).map((l) => l.split('\t'));
const filesOf = (label) => {
  const rs = rows.filter((r) => r[0] === label);
  return { n: rs.length, files: [...new Set(rs.flatMap((r) => [join(cmu, r[1]), join(cmu, r[2])]))] };
};

async function meanOf(app, name, files, n, choose) {
  const { page, errors } = await openPage(app, 'index.html?empty');
  await page.waitForFunction(() => document.body.dataset.ready === 'true');
  await page.setInputFiles('#file-input', files);
  await waitForMotions(page, n, 300_000);
  const frames = await page.$$eval('#motion-table tbody tr', (trs) =>
    trs.reduce((s, tr) => s + Number(tr.querySelectorAll('td')[6]?.textContent || 0), 0));
  const option = await page.$$eval('#mean-label option', (os, want) => os.map((o) => o.value).find((v) => (want === 'selection' ? v.includes('selection') : v === want)), choose);
  await page.selectOption('#mean-label', option);
  const t0 = await page.evaluate(() => performance.now());
  const cpu0 = treeCpuSeconds(process.pid);
  await page.click('#mean-run');
  await page.waitForFunction(() => /^mean of \d+|rror|cannot/.test(document.querySelector('#mean-status').textContent), null, { timeout: 1_800_000 });
  const t1 = await page.evaluate(() => performance.now());
  const cpu = treeCpuSeconds(process.pid) - cpu0;
  const status = await page.textContent('#mean-status');
  const m = /^mean of (\d+): F = (\S+) \(medoid (\S+)\), (\d+) updates, (\S+ ?\S*)$/.exec(status);
  if (!m) throw new Error(`${name}: ${status}`);
  console.log(
    `${name}: ${m[1]} clips (${frames} frames in the files): mean in ${((t1 - t0) / 1000).toFixed(2)} s wall, ` +
      `${m[4]} updates, ${m[5]}, F(mean)/F(medoid) ${(Number(m[2]) / Number(m[3])).toFixed(3)}; Chromium used ${cpu.toFixed(1)} CPU-s; load average ${loadavg()[0].toFixed(1)}`,
  );
  if (errors.length) console.log(`console errors: ${errors.join('; ')}`);
  await page.context().close();
}

const app = await startApp();
try {
  const walks = filesOf('Walk');
  await meanOf(app, 'walks', [...walks.files, manifest], walks.n, 'Walk');
  const jumps = filesOf('Forward Jump');
  await meanOf(app, 'jumps (whole files)', jumps.files, jumps.n, 'selection');
} finally {
  await app.close();
}
