// Regression test of issue 10 item 6: whole CMU recordings dropped into the demo WITHOUT a
// manifest, default settings, Compute -> the heatmap appears. It used to sit at
// "DP 0/325 pairs" for minutes: the thesis preset was the default (its unequal-length path
// merges the two grids and runs the general DP, ~27x slower), a pool block held 11 pairs of whole
// clips so progress moved only per block, and a single pair longer than depth times the other
// failed the whole matrix at the end. 22 clips of 135 to 2,783 frames (length ratio 20), 231 pairs.
import assert from 'node:assert/strict';
import { existsSync } from 'node:fs';
import { join } from 'node:path';
import { after, before, test } from 'node:test';
import { createLieshape } from '../../dist/index.js';
import { computeAndWait, describeTasks, longTaskLimitMs, openPage, requireData, screenshot, sharedDir, startApp, waitForMotions } from './support.mjs';

const CLIPS = [
  '16/16_45', '16/16_46', '35/35_26', '16/16_35', '35/35_22', '16/16_56', '02/02_03', '35/35_18', '16/16_36', '16/16_05',
  '16/16_22', '16/16_21', '13/13_32', '16/16_58', '35/35_11', '35/35_32', '35/35_12', '16/16_06', '13/13_11', '16/16_47',
  '14/14_21', '17/17_10',
];

let app;
before(async () => {
  app = await startApp();
});
after(async () => {
  await app?.close();
});

test('22 whole CMU clips without a manifest, default settings: Compute gives the full heatmap', async (t) => {
  const cmu = join(sharedDir, 'data/cmu/subjects');
  const amcs = CLIPS.map((c) => join(cmu, `${c}.amc`));
  if (!amcs.every(existsSync)) {
    assert.ok(!requireData, `LIESHAPE_REQUIRE_DATA=1 but CMU clips are missing under ${cmu}`);
    t.skip(`CMU data not found at ${cmu}`);
    return;
  }
  const asfs = [...new Set(CLIPS.map((c) => join(cmu, `${c.split('/')[0]}/${c.split('/')[0]}.asf`)))];
  const { page, context, errors } = await openPage(app, 'index.html?empty');
  await page.waitForFunction(() => document.body.dataset.ready === 'true');
  await page.setInputFiles('#file-input', [...asfs, ...amcs]);
  await waitForMotions(page, CLIPS.length, 180_000);
  assert.equal(await page.textContent('#problems'), '');
  assert.equal(await page.inputValue('#preset'), 'default');
  assert.ok(await page.isVisible('#resolution'), 'the resolution control is visible');
  // It starts on the preset's rate and names it (the core's preset, as the package reports it).
  assert.equal(await page.inputValue('#resolution'), '');
  const ls = await createLieshape();
  const rate = ls.preset('default').dp.align.samplesPerSecond;
  await page.waitForFunction((r) => document.querySelector('#resolution').options[0].textContent === `the preset's (${r} samples/s)`, rate);
  // Whole files: each motion's range is all of its frames.
  const frames = await page.$$eval('#motion-table tbody tr', (rows) => rows.map((r) => [...r.querySelectorAll('td')].map((td) => td.textContent.trim())));
  assert.equal(frames.length, CLIPS.length);

  // Progress must move while the DP runs: sample the bar.
  const samples = [];
  const sampler = setInterval(() => {
    page.evaluate(() => Number(document.querySelector('#progress').value)).then((v) => samples.push(v), () => {});
  }, 1000);
  let run;
  try {
    run = await computeAndWait(page, 900_000);
  } finally {
    clearInterval(sampler);
  }
  const { text, tasks } = run;
  console.log(`# ${CLIPS.length} whole clips: ${text}; progress samples ${samples.map((v) => v.toFixed(2)).join(' ')}; tasks > 50 ms: ${describeTasks(tasks)}`);
  assert.match(text, new RegExp(`^Done: ${CLIPS.length} motions`), text);
  const info = await page.evaluate(() => {
    const wrap = document.querySelector('#heatmap-figure .heatmap-wrap');
    const canvas = wrap.querySelector('canvas');
    const problems = [...document.querySelectorAll('#pair-problems li')].map((li) => li.textContent);
    return { n: Number(wrap.dataset.n), failed: Number(canvas.dataset.failed), problems };
  });
  assert.equal(info.n, CLIPS.length);
  // Every pair is computed: the resolution policy compares any two lengths (ratio 20 here).
  assert.equal(info.failed, 0, `failed cells: ${info.problems.join('; ')}`);
  assert.deepEqual(info.problems, []);
  const distinct = new Set(samples.filter((v) => v > 0 && v < 1).map((v) => v.toFixed(3)));
  assert.ok(samples.length < 3 || distinct.size >= 2, `progress did not move: ${samples.join(' ')}`);
  // Goal: no main-thread task above 100 ms. Measured with the resolution policy and the
  // multi-resolution DP: 49-63 ms on a quiet 2-core machine (90-145 ms before, under load). The
  // machine is shared, so this test allows twice the goal and prints the figure.
  const worstCpu = Math.max(0, ...tasks.map((x) => x.cpuMs));
  console.log(`# longest main-thread task: main-thread CPU ${worstCpu} ms (goal ${longTaskLimitMs} ms, enforced here ${2 * longTaskLimitMs} ms)`);
  assert.ok(worstCpu <= 2 * longTaskLimitMs, `main thread busy for ${worstCpu} ms in one task (limit ${2 * longTaskLimitMs} ms here)`);
  await screenshot(page, 'cmu-whole-files-heatmap');
  assert.deepEqual(errors, []);
  await context.close();
});

// A manifest dropped before its files, cutting two windows of one recording (and a comment line):
// each window is a motion of its own, named as the core names it, and the "not loaded" messages
// of the manifest's first application go once the files arrive.
test('a manifest with two windows of one file, dropped before the files: two motions, no stale messages', async (t) => {
  const cmu = join(sharedDir, 'data/cmu/subjects');
  const files = ['16/16.asf', '16/16_05.amc', '16/16_06.amc'].map((f) => join(cmu, f));
  if (!files.every(existsSync)) {
    assert.ok(!requireData, `LIESHAPE_REQUIRE_DATA=1 but CMU clips are missing under ${cmu}`);
    t.skip(`CMU data not found at ${cmu}`);
    return;
  }
  const { page, context, errors } = await openPage(app, 'index.html?empty');
  await page.waitForFunction(() => document.body.dataset.ready === 'true');
  const manifest = '# two windows of 16_05\nlabel\tamc\tasf\tstart\tend\nJump\t16_05.amc\t16.asf\t90\t220\nWalk\t16_05.amc\t16.asf\t0\t80\nJump\t16_06.amc\t16.asf\t200\t330\n';
  await page.setInputFiles('#file-input', [{ name: 'windows.tsv', mimeType: 'text/plain', buffer: Buffer.from(manifest) }]);
  await page.waitForFunction(() => /windows\.tsv:3: 16_05\.amc is not among the loaded AMC files/.test(document.querySelector('#problems').textContent));
  await page.setInputFiles('#file-input', files);
  await waitForMotions(page, 3, 120_000);
  const rows = await page.$$eval('#motion-table tbody tr', (trs) => trs.map((tr) => tr.dataset.motion));
  assert.deepEqual(rows, ['16_05.amc:90-220', '16_05.amc:0-80', '16_06.amc']);
  assert.doesNotMatch(await page.textContent('#problems'), /not among the loaded/);
  const { text } = await computeAndWait(page, 300_000);
  assert.match(text, /^Done: 3 motions/, text);
  assert.deepEqual(errors, []);
  await context.close();
});
