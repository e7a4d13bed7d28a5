// End-to-end tests of the web demo in headless Chromium (playwright-core + /usr/bin/chromium).
// Run: npm run web:build && npm run test:e2e   (scripts/test.sh does both).
import assert from 'node:assert/strict';
import { existsSync, mkdtempSync, readFileSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { after, before, test } from 'node:test';
import { computeAndWait, describeTasks, longTaskLimitMs, longTasksBetween, openPage, repo, requireData, screenshot, sharedDir, startApp, waitForMotions } from './support.mjs';

/**
 * The page must never run a main-thread task of more than longTaskLimitMs (issue 7: 100 ms). The
 * limit is checked on the task's main-thread CPU time from the Chromium trace: on a 2-core
 * machine whose two cores also run the worker pool, the wall-clock length of a task (also
 * measured, by a PerformanceObserver, and printed) includes time the OS gave the workers.
 */
function assertMainThreadWork(tasks, worstWallMs) {
  const worstCpu = Math.max(0, ...tasks.map((t) => t.cpuMs));
  console.log(`# longest main-thread task: wall ${worstWallMs.toFixed(0)} ms, main-thread CPU ${worstCpu} ms (limit ${longTaskLimitMs} ms)`);
  assert.ok(worstCpu <= longTaskLimitMs, `main thread busy for ${worstCpu} ms in one task (limit ${longTaskLimitMs} ms); tasks > 50 ms: ${describeTasks(tasks)}`);
}

let app;
before(async () => {
  if (longTaskLimitMs !== 100) console.log(`# long-task limit raised to ${longTaskLimitMs} ms (LIESHAPE_E2E_LONGTASK_MS)`);
  app = await startApp();
});
after(async () => {
  await app?.close();
});

const SAMPLES = 12; // web/public/synthetic/synthetic_motions.tsv

async function heatmapInfo(page) {
  return page.evaluate(() => {
    const wrap = document.querySelector('#heatmap-figure .heatmap-wrap');
    const items = [...wrap.querySelectorAll('.heatmap-labels li')];
    const canvas = wrap.querySelector('canvas');
    return {
      n: Number(wrap.dataset.n),
      labels: items.map((li) => li.dataset.label),
      names: items.map((li) => li.textContent),
      width: canvas.width,
      height: canvas.height,
      min: Number(canvas.dataset.min),
      max: Number(canvas.dataset.max),
    };
  });
}

test('built-in synthetic samples compute a distance matrix without blocking the main thread', async () => {
  const { page, context, errors } = await openPage(app);
  await waitForMotions(page, SAMPLES);
  assert.match(await page.textContent('#data-note'), /synthetic/i);
  assert.match(await page.textContent('#data-note'), /mocap\.cs\.cmu\.edu/);
  const { t0, t1, text, tasks } = await computeAndWait(page);
  assert.match(text, /^Done: 12 motions/, text);
  const hm = await heatmapInfo(page);
  assert.equal(hm.n, SAMPLES);
  assert.deepEqual(new Set(hm.labels), new Set(['Walk (synthetic)', 'Run (synthetic)', 'Forward jump (synthetic)', 'Wave (synthetic)']));
  assert.ok(hm.max > hm.min && hm.min >= 0, `heatmap range ${hm.min}..${hm.max}`);
  // Four matrices analysed; silhouettes are numbers in [-1, 1].
  const rows = await page.$$eval('#scores tbody tr', (trs) => trs.map((tr) => [...tr.querySelectorAll('td')].map((td) => td.textContent)));
  assert.equal(rows.length, 4);
  for (const r of rows) for (const v of r) assert.ok(Math.abs(Number(v)) <= 1, `score ${v}`);
  // The thesis's Table 5.2 stands beside (k-medoids silhouettes: DP 0.115, reduced 0.791; log-signature 0.072, reduced 0.751).
  assert.deepEqual(rows.map((r) => r[2]), ['0.115', '0.791', '0.072', '0.751']);
  // The synthetic classes are well separated: positive silhouette of the DP matrix.
  assert.ok(Number(rows[0][0]) > 0, `DP silhouette ${rows[0][0]}`);
  const long = await longTasksBetween(page, t0, t1);
  const worst = Math.max(0, ...long.map((t) => t.duration));
  console.log(`# samples: ${text}; longest main-thread task during the computation: ${worst.toFixed(0)} ms; tasks > 50 ms: ${describeTasks(tasks)}`);
  assertMainThreadWork(tasks, worst);
  await screenshot(page, 'samples-analysis');

  // Exports: the matrix as CSV (header motion,<names>; symmetric, zero diagonal) and the heatmap as PNG.
  const [csvDownload] = await Promise.all([page.waitForEvent('download'), page.click('#export-csv')]);
  const csv = readFileSync(await csvDownload.path(), 'utf8').trim().split('\n').map((l) => l.split(','));
  assert.equal(csv.length, SAMPLES + 1);
  assert.equal(csv[0][0], 'motion');
  assert.equal(csv[0][1], 'synthetic_walk_01.amc');
  for (let i = 1; i <= SAMPLES; ++i) {
    assert.equal(Number(csv[i][i]), 0);
    for (let j = 1; j <= SAMPLES; ++j) assert.equal(Number(csv[i][j]), Number(csv[j][i]));
  }
  const [png] = await Promise.all([page.waitForEvent('download'), page.click('#export-heatmap')]);
  const bytes = readFileSync(await png.path());
  assert.equal(bytes.subarray(1, 4).toString(), 'PNG');

  // Click-through: a heatmap cell opens the pair, time-aligned, in the viewer.
  const box = await page.locator('#heatmap-figure canvas').boundingBox();
  const geom = await page.evaluate(() => {
    const c = document.querySelector('#heatmap-figure canvas');
    return { w: c.width };
  });
  assert.ok(box && geom.w > 0);
  // Hover shows both names and the distance.
  await page.locator('#heatmap-figure canvas').focus();
  await page.keyboard.press('ArrowRight');
  const tip = await page.textContent('#tooltip');
  assert.match(tip, /synthetic_walk_01 \(Walk \(synthetic\)\)\nsynthetic_walk_\d\d .*\ndistance \d/);
  await page.keyboard.press('Enter');
  await page.waitForFunction(() => /d_S\* =/.test(document.querySelector('#viewer-status').textContent), null, { timeout: 60_000 });
  assert.equal(await page.inputValue('#viewer-a'), await page.$eval('#viewer-a option:nth-child(2)', (o) => o.value));
  // The viewer aligns the pair as the matrix did: its d_S* is the cell's, from either of the two cells.
  const cell = Number(/distance (\S+)/.exec(tip)[1]);
  const shown = async () => Number(/d_S\* = (\S+)/.exec(await page.textContent('#viewer-status'))[1]);
  assert.ok(Math.abs((await shown()) - cell) <= 5e-4 * cell, `viewer ${await shown()} against the cell's ${cell}`);
  await page.locator('#heatmap-figure canvas').focus();
  for (const key of ['ArrowLeft', 'ArrowLeft', 'ArrowDown', 'ArrowDown']) await page.keyboard.press(key);  // (0, 2) -> (2, 0)
  assert.equal(Number(/distance (\S+)/.exec(await page.textContent('#tooltip'))[1]), cell);
  await page.evaluate(() => (document.querySelector('#viewer-status').textContent = ''));
  await page.keyboard.press('Enter');
  await page.waitForFunction(() => /d_S\* =/.test(document.querySelector('#viewer-status').textContent), null, { timeout: 60_000 });
  assert.ok(Math.abs((await shown()) - cell) <= 5e-4 * cell, `the mirror cell opens ${await shown()}, not the cell's ${cell}`);
  assert.equal(await page.inputValue('#viewer-a'), await page.$eval('#viewer-a option:nth-child(2)', (o) => o.value));
  assert.equal(await page.isChecked('input[name=viewer-mode][value=aligned]'), true);
  await page.fill('#timeline', '500');
  await page.dispatchEvent('#timeline', 'input');
  assert.match(await page.textContent('#viewer-status'), /A synthetic_walk_01\.amc frame \d+ · B synthetic_walk_\d\d\.amc frame \d+/);
  await page.waitForTimeout(200);
  await screenshot(page, 'viewer-aligned');
  assert.deepEqual(errors, []);
  await context.close();
});

test('the Mirror box gives mirror-invariant distances: none above the plain matrix, some below', async () => {
  const { page, context, errors } = await openPage(app);
  await waitForMotions(page, SAMPLES);
  await page.selectOption('#sig-level', '0'); // the DP matrix only
  const matrix = async () => {
    const [d] = await Promise.all([page.waitForEvent('download'), page.click('#export-csv')]);
    return readFileSync(await d.path(), 'utf8').trim().split('\n').slice(1).map((l) => l.split(',').slice(1).map(Number));
  };
  let { text } = await computeAndWait(page);
  assert.match(text, /^Done: 12 motions/, text);
  const plain = await matrix();
  await page.check('#mirror');
  ({ text } = await computeAndWait(page));
  assert.match(text, /^Done: 12 motions/, text);
  const mirrored = await matrix();
  let smaller = 0;
  for (let i = 0; i < SAMPLES; ++i)
    for (let j = 0; j < SAMPLES; ++j) {
      assert.ok(mirrored[i][j] <= plain[i][j] * (1 + 1e-12), `(${i}, ${j}): ${mirrored[i][j]} > ${plain[i][j]}`);
      if (mirrored[i][j] < plain[i][j] * (1 - 1e-9)) ++smaller;
    }
  console.log(`# mirror: ${smaller / 2} of ${(SAMPLES * (SAMPLES - 1)) / 2} pairs closer to the other's mirror`);
  assert.ok(smaller > 0);
  assert.deepEqual(errors, []);
  await context.close();
});

test('a malformed AMC shows its error naming file and line, and the app keeps working', async () => {
  const { page, context, errors } = await openPage(app);
  await waitForMotions(page, SAMPLES);
  const dir = mkdtempSync(join(tmpdir(), 'lieshape-e2e-'));
  const good = readFileSync(join(repo, 'web/public/synthetic/synthetic_walk_01.amc'), 'utf8').split('\n');
  // Line 12 holds a bone line of frame 1; break one of its numbers.
  const lineNo = 12;
  good[lineNo - 1] = good[lineNo - 1].replace(/-?\d+\.\d+$/, '12.3abc');
  writeFileSync(join(dir, 'broken_01.amc'), good.join('\n'));
  writeFileSync(join(dir, 'broken.asf'), readFileSync(join(repo, 'web/public/synthetic/synthetic.asf')));
  writeFileSync(join(dir, 'notes.pdf'), 'not a motion');
  await page.setInputFiles('#file-input', [join(dir, 'broken.asf'), join(dir, 'broken_01.amc'), join(dir, 'notes.pdf')]);
  await page.waitForSelector('#motion-table tr[data-motion="broken_01.amc"] td.status-error');
  // The user's first motion set the built-in samples aside, saying so.
  assert.equal(await page.locator('#motion-table tbody tr').count(), 1);
  const problems = await page.textContent('#problems');
  assert.match(problems, /built-in synthetic samples were set aside/, problems);
  assert.match(problems, new RegExp(`broken_01\\.amc:${lineNo}:`), problems);
  assert.match(problems, /notes\.pdf: not an \.asf, \.amc, \.bvh or manifest/);
  // File names are rendered as text, never as HTML.
  const html = '<img src=x onerror=window.__xss=1>_01.amc';
  writeFileSync(join(dir, 'x.amc'), 'garbage');
  await page.setInputFiles('#file-input', [{ name: html, mimeType: 'text/plain', buffer: Buffer.from('1\nroot 1 2 3\n') }]);
  await page.waitForFunction((n) => [...document.querySelectorAll('#motion-table tr')].some((tr) => tr.dataset.motion === n && tr.querySelector('td.status-error')), html);
  assert.equal(await page.evaluate(() => window.__xss), undefined);
  assert.equal(await page.$$eval('#motion-table img, #problems img', (x) => x.length), 0);
  // An empty file and a binary one say so even without their skeleton (no ASF named e.g. 77.asf).
  await page.setInputFiles('#file-input', [
    { name: '77_01.amc', mimeType: 'text/plain', buffer: Buffer.from('') },
    { name: '77_02.amc', mimeType: 'application/octet-stream', buffer: Buffer.from([0x89, 0x50, 0x4e, 0x47, 0, 0, 0, 13]) },
  ]);
  await page.waitForFunction(() => /77_02\.amc: it holds NUL bytes/.test(document.querySelector('#problems').textContent));
  assert.match(await page.textContent('#problems'), /77_01\.amc: the file is empty/);
  // The samples come back on request, beside the broken files, and the rest still computes.
  await page.click('#load-samples');
  await waitForMotions(page, SAMPLES);
  const { text } = await computeAndWait(page);
  assert.match(text, /^Done: 12 motions/, text);
  await screenshot(page, 'malformed-amc');
  assert.deepEqual(errors, []);
  await context.close();
});

test("an AMC of one CMU subject is not paired with another subject's only ASF", async () => {
  const { page, context, errors } = await openPage(app, 'index.html?empty');
  await page.waitForFunction(() => document.body.dataset.ready === 'true');
  const asf = readFileSync(join(repo, 'web/public/synthetic/synthetic.asf'));
  const amc = readFileSync(join(repo, 'web/public/synthetic/synthetic_walk_01.amc'));
  await page.setInputFiles('#file-input', [
    { name: '16.asf', mimeType: 'text/plain', buffer: asf },
    { name: '16_01.amc', mimeType: 'text/plain', buffer: amc },
    { name: '35_11.amc', mimeType: 'text/plain', buffer: amc },
  ]);
  await page.waitForSelector('#motion-table tr[data-motion="35_11.amc"] td.status-error');
  await waitForMotions(page, 1);
  const status = await page.textContent('#motion-table tr[data-motion="35_11.amc"] td.status-error');
  assert.match(status, /35_11\.amc: no skeleton; load 35\.asf or choose one \(16\.asf is another subject's/);
  // Also listed with the problems, until its skeleton comes.
  assert.match(await page.textContent('#waiting-for-skeleton'), /^35_11\.amc: no skeleton; load 35\.asf/);
  await page.setInputFiles('#file-input', [{ name: '35.asf', mimeType: 'text/plain', buffer: asf }]);
  await waitForMotions(page, 2);
  assert.equal(await page.locator('#waiting-for-skeleton').count(), 0);
  assert.deepEqual(errors, []);
  await context.close();
});

test('a DP depth or k outside its range is refused by name, not clamped', async () => {
  const { page, context, errors } = await openPage(app);
  await waitForMotions(page, SAMPLES);
  for (const [id, value, message] of [
    ['#depth', '0', /DP depth m must be a whole number from 1 to 20, got '0'/],
    ['#depth', '2.5', /DP depth m must be a whole number from 1 to 20, got '2.5'/],
    ['#k', '1', /k-medoids k must be a whole number from 2 to 20, got '1'/],
  ]) {
    await page.fill(id, value);
    await page.click('#compute');
    await page.waitForFunction((re) => new RegExp(re).test(document.querySelector('#progress-text').textContent), message.source);
    await page.fill(id, id === '#depth' ? '10' : '5');
  }
  assert.equal(await page.evaluate(() => document.body.dataset.computing), undefined);
  assert.deepEqual(errors, []);
  await context.close();
});

test('a running computation can be cancelled, and the next one completes', async () => {
  const { page, context, errors } = await openPage(app);
  await waitForMotions(page, SAMPLES);
  await page.fill('#depth', '20');
  await page.click('#compute');
  await page.waitForFunction(() => Number(document.querySelector('#progress').value) > 0.05, null, { timeout: 120_000 });
  assert.equal(await page.isEnabled('#cancel'), true);
  await page.click('#cancel');
  await page.waitForFunction(() => document.querySelector('#progress-text').textContent === 'Cancelled.', null, { timeout: 30_000 });
  assert.equal(await page.isEnabled('#compute'), true);
  assert.equal(await page.isEnabled('#cancel'), false);
  await screenshot(page, 'cancelled');
  await page.fill('#depth', '4');
  const { text } = await computeAndWait(page);
  assert.match(text, /^Done: 12 motions/, text);
  // "Clear all" takes the results of the motions it removed with it.
  assert.equal(await page.isVisible('#results'), true);
  await page.click('#clear-motions');
  await page.waitForFunction(() => document.querySelector('#results').hidden);
  assert.equal(await page.textContent('#progress-text'), '');
  assert.deepEqual(errors, []);
  await context.close();
});

test('real CMU files uploaded with the thesis manifest give a heatmap of the right size and labels', async (t) => {
  const cmu = join(sharedDir, 'data/cmu');
  const manifestPath = join(cmu, 'thesis_motions.tsv');
  if (!existsSync(manifestPath)) {
    assert.ok(!requireData, `LIESHAPE_REQUIRE_DATA=1 but ${manifestPath} is missing`);
    t.skip(`CMU data not found at ${cmu}`);
    return;
  }
  const rows = readFileSync(manifestPath, 'utf8').trim().split(/\r?\n/).slice(1).map((l) => l.split('\t'));
  const files = [...new Set(rows.flatMap((r) => [join(cmu, r[1]), join(cmu, r[2])]))];
  const { page, context, errors } = await openPage(app, 'index.html?empty');
  await page.waitForFunction(() => document.body.dataset.ready === 'true');
  await page.setInputFiles('#file-input', [manifestPath, ...files]);
  await waitForMotions(page, rows.length, 180_000);
  assert.equal(await page.textContent('#problems'), '');
  // The page opens on the project's best preset; the thesis's numbers need the thesis preset.
  assert.equal(await page.inputValue('#preset'), 'default');
  await page.selectOption('#preset', 'thesis');
  const { t0, t1, text, tasks } = await computeAndWait(page, 600_000);
  assert.match(text, new RegExp(`^Done: ${rows.length} motions`), text);
  const hm = await heatmapInfo(page);
  assert.equal(hm.n, rows.length);
  assert.deepEqual(hm.labels, rows.map((r) => r[0]));
  assert.deepEqual(hm.names, rows.map((r) => `${r[1].split('/').pop().replace(/\.amc$/, '')} (${r[0]})`));
  const long = await longTasksBetween(page, t0, t1);
  const worst = Math.max(0, ...long.map((x) => x.duration));
  console.log(`# CMU ${rows.length} motions: ${text}; longest main-thread task: ${worst.toFixed(0)} ms; tasks > 50 ms: ${describeTasks(tasks)}`);
  assertMainThreadWork(tasks, worst);
  await screenshot(page, 'cmu-thesis-heatmap');
  // The browser pipeline (upload -> parse -> thesis curves -> worker-pool DP) gives the thesis's own
  // numbers: two pairs checked against its dp_depth10 matrix (../shared/reference/thesis).
  const refPath = join(sharedDir, 'reference/thesis/dp_depth10.csv');
  if (existsSync(refPath)) {
    const ref = readFileSync(refPath, 'utf8').trim().split(/\r?\n/).map((l) => l.split(','));
    const [csvDownload] = await Promise.all([page.waitForEvent('download'), page.click('#export-csv')]);
    const csv = readFileSync(await csvDownload.path(), 'utf8').trim().split('\n').map((l) => l.split(','));
    const at = (m, a, b) => Number(m[m[0].indexOf(a) === -1 ? 0 : m.findIndex((r) => r[0] === a)][m[0].indexOf(b)]);
    for (const [a, b] of [['16_05.amc', '16_06.amc'], ['16_05.amc', '35_22.amc']]) {
      const got = at(csv, a, b);
      const want = at(ref, a, b);
      assert.ok(Math.abs(got - want) <= 1e-6 * want, `${a}-${b}: browser ${got}, thesis ${want}`);
    }
  }
  assert.deepEqual(errors, []);
  await context.close();
});

test('teaching page: synthetic curves, DP grid with neighbourhood, phi-hat, Lyndon words and Witt dimensions', async () => {
  const { page, context, errors } = await openPage(app, 'teaching.html');
  await page.waitForFunction(() => document.querySelector('#synthetic-section')?.parentElement?.dataset.ready === 'true', null, { timeout: 120_000 });
  await page.waitForSelector('#lyndon-table tbody tr');
  await page.waitForSelector('#witt-table tbody tr');  // filled after the Lyndon table, cell by cell
  // Table 4.1 / 4.2: 14 Lyndon words over 3 letters up to level 3; W(3, n) = 3, 6, 14, 32, 80, 196, 508.
  assert.equal(await page.$$eval('#lyndon-table tbody tr', (r) => r.length), 14);
  const brackets = await page.$$eval('#lyndon-table tbody tr td:nth-child(3)', (t) => t.map((x) => x.textContent));
  assert.ok(brackets.includes('[[1,2],2]') && brackets.includes('[1,[1,2]]'), brackets.join(' '));
  const witt3 = await page.$$eval('#witt-table tbody tr', (rows) => rows.map((r) => [...r.children].map((c) => c.textContent)).find((r) => r[0] === '3'));
  assert.deepEqual(witt3.slice(1), ['3', '6', '14', '32', '80', '196', '508']);
  // DP grid: the corner node (N, N) at depth 4 has the coprime predecessors of (3.30).
  const nb = Number(await page.getAttribute('#dp-grid', 'data-neighbours'));
  let expected = 0;
  const g = (a, b) => (b ? g(b, a % b) : a);
  for (let di = 1; di <= 4; ++di) for (let dj = 1; dj <= 4; ++dj) if (g(di, dj) === 1) ++expected;
  assert.equal(nb, expected);
  assert.ok(Number(await page.getAttribute('#dp-grid', 'data-path-nodes')) > 10);
  // phi-hat recovers phi (c1 = c2 o phi).
  const err = Number(await page.getAttribute('#phi-hat', 'data-max-error'));
  assert.ok(err >= 0 && err < 0.1, `max |phi-hat - phi| = ${err}`);
  // Keyboard: moving the selected node changes the neighbourhood.
  await page.locator('#dp-grid').focus();
  await page.keyboard.press('ArrowLeft');
  await page.keyboard.press('ArrowLeft');
  assert.match(await page.textContent('#dp-note'), /^Node \(\d+, \d+\): \|N\(i, j\)\| = \d+ predecessors at depth m = 4/);
  // SE(3) and another warp still work.
  await page.selectOption('#syn-group', 'SE3');
  await page.waitForFunction(() => /in SE\(3\)/.test(document.querySelector('#syn-status').textContent), null, { timeout: 60_000 });
  await screenshot(page, 'teaching');
  assert.deepEqual(errors, []);
  await context.close();
});

test('the log-signature follows the preset (mirror invariant); "off" gives the plain matrix, none below it', async () => {
  const { page, context, errors } = await openPage(app);
  await waitForMotions(page, SAMPLES);
  const sigMatrix = async () => {
    await page.click('.tabs [data-matrix=sig]');
    const [d] = await Promise.all([page.waitForEvent('download'), page.click('#export-csv')]);
    return readFileSync(await d.path(), 'utf8').trim().split('\n').slice(1).map((l) => l.split(',').slice(1).map(Number));
  };
  let { text } = await computeAndWait(page);
  assert.match(text, /^Done: 12 motions/, text);
  assert.match(await page.textContent('#heatmap-caption'), /log-signature level 3, mirror invariant/);
  const byPreset = await sigMatrix();
  await page.selectOption('#sig-mirror', 'off');
  ({ text } = await computeAndWait(page));
  assert.match(text, /^Done: 12 motions/, text);
  const plain = await sigMatrix();
  assert.doesNotMatch(await page.textContent('#heatmap-caption'), /mirror invariant/);
  let smaller = 0;
  for (let i = 0; i < SAMPLES; ++i)
    for (let j = 0; j < SAMPLES; ++j) {
      assert.ok(byPreset[i][j] <= plain[i][j] * (1 + 1e-12), `(${i}, ${j}): ${byPreset[i][j]} > ${plain[i][j]}`);
      if (byPreset[i][j] < plain[i][j] * (1 - 1e-9)) ++smaller;
    }
  console.log(`# log-signature mirror: ${smaller / 2} of ${(SAMPLES * (SAMPLES - 1)) / 2} pairs closer to the other's mirror`);
  assert.ok(smaller > 0);
  assert.deepEqual(errors, []);
  await context.close();
});
