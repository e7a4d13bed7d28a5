#!/usr/bin/env node
// W4-browser (issue 10): the 35 shared CMU clips of the thesis's manifest at FULL length (whole
// files, 135 to 5,423 frames, 595 pairs) dropped into the web demo WITHOUT a manifest, default
// settings (the page's default preset and resolution), in headless Chromium on this machine; time
// from "Compute" to the rendered heatmaps and cMDS plot (the page's own performance.now()).
// Goal: <= 20 s on 2 cores. Prints the figure and the CPU time Chromium used; not a test threshold.
//   npm run web:build && node bench/browser_w4.mjs [--runs 1] [--resolution 120]
// --resolution picks that entry of the page's Resolution control (a same-run peer of the default).
import { existsSync, readFileSync } from 'node:fs';
import { cpus, loadavg } from 'node:os';
import { join } from 'node:path';
import { longTasksBetween, openPage, sharedDir, startApp, waitForMotions } from '../tests/e2e/support.mjs';
import { treeCpuSeconds } from './process_cpu.mjs';

const runs = Number(process.argv[process.argv.indexOf('--runs') + 1] || 1) || 1;
const resolution = process.argv.includes('--resolution') ? process.argv[process.argv.indexOf('--resolution') + 1] : null;
const cmu = join(sharedDir, 'data/cmu');
const manifest = join(cmu, 'thesis_motions.tsv');
if (!existsSync(manifest)) {
  console.error(`W4-browser: ${manifest} not found (needs ../shared beside the checkout)`);
  process.exit(2);
}
const rows = readFileSync(manifest, 'utf8').trim().split(/\r?\n/).slice(1).map((l) => l.split('\t'));
const files = [...new Set(rows.flatMap((r) => [join(cmu, r[1]), join(cmu, r[2])]))];

const app = await startApp();
try {
  const { page, errors } = await openPage(app, 'index.html?empty');
  await page.waitForFunction(() => document.body.dataset.ready === 'true');
  const tLoad = Date.now();
  await page.setInputFiles('#file-input', files); // no manifest: whole files
  await waitForMotions(page, rows.length, 300_000);
  const loadMs = Date.now() - tLoad;
  const frames = await page.$$eval('#motion-table tbody tr', (trs) => trs.length);
  if (resolution !== null) await page.selectOption('#resolution', resolution);
  const setting = await page.evaluate(() => ({
    preset: document.querySelector('#preset').value,
    resolution: document.querySelector('#resolution')?.value ?? '(none)',
    depth: document.querySelector('#depth').value,
    energy: document.querySelector('#energy').value,
    sigLevel: document.querySelector('#sig-level').value,
  }));
  const cores = await page.evaluate(() => navigator.hardwareConcurrency);
  const figures = [];
  const cpuFigures = [];
  for (let r = 0; r < runs; ++r) {
    const t0 = await page.evaluate(() => performance.now());
    const cpu0 = treeCpuSeconds(process.pid);
    await page.click('#compute');
    await page.waitForFunction(() => document.body.dataset.renderedMs !== undefined || /Failed/.test(document.querySelector('#progress-text').textContent), null, { timeout: 1_800_000 });
    const t1 = await page.evaluate(() => performance.now());
    const cpu = treeCpuSeconds(process.pid) - cpu0;
    const ms = Number(await page.evaluate(() => document.body.dataset.renderedMs));
    const text = await page.textContent('#progress-text');
    if (!Number.isFinite(ms)) throw new Error(`run failed: ${text}`);
    const long = await longTasksBetween(page, t0, t1);
    const worst = Math.max(0, ...long.map((x) => x.duration));
    const failed = await page.evaluate(() => document.querySelector('#heatmap-figure canvas').dataset.failed);
    figures.push(ms);
    cpuFigures.push(cpu);
    console.log(
      `run ${r + 1}: ${(ms / 1000).toFixed(2)} s from Compute to rendered heatmaps; ${text}; failed pairs ${failed}; longest main-thread task ${worst.toFixed(0)} ms; ` +
        `Chromium used ${cpu.toFixed(1)} CPU-s (>= ${(cpu / cores).toFixed(1)} s wall on ${cores} idle cores); load average ${loadavg()[0].toFixed(1)}`,
    );
  }
  figures.sort((a, b) => a - b);
  console.log(
    `W4-browser: ${frames} whole clips, settings ${JSON.stringify(setting)}, headless Chromium, ${cores} cores ` +
      `(host ${cpus().length} CPUs, load ${loadavg()[0].toFixed(1)}): median ${(figures[Math.floor(figures.length / 2)] / 1000).toFixed(2)} s, ` +
      `best ${(figures[0] / 1000).toFixed(2)} s over ${runs} run(s) (goal <= 20 s); parsing the uploads took ${(loadMs / 1000).toFixed(1)} s; ` +
      `CPU time per run ${Math.min(...cpuFigures).toFixed(1)} CPU-s, i.e. >= ${(Math.min(...cpuFigures) / cores).toFixed(1)} s on ${cores} otherwise idle cores`,
  );
  if (errors.length) console.log(`console errors: ${errors.join('; ')}`);
} finally {
  await app.close();
}
