// The demo's search (issue 10 item 5): four thesis jump windows uploaded with their manifest;
// the first is searched in the other three WHOLE files; every clip's timeline gets a highlighted
// match overlapping that clip's own jump window, and "Play side by side" opens query and match
// time-aligned in the viewer. The windows and distances are the native CLI's `search` (both at the
// default preset's resolution, cpp/align/search_resolution.hpp).
import assert from 'node:assert/strict';
import { execFileSync } from 'node:child_process';
import { existsSync, mkdtempSync, readFileSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { after, before, test } from 'node:test';
import { openPage, repo, requireData, screenshot, sharedDir, startApp, waitForMotions } from './support.mjs';

let app;
before(async () => {
  app = await startApp();
});
after(async () => {
  await app?.close();
});

const ROWS = [
  ['16_05', 90, 220],
  ['16_06', 200, 330],
  ['16_07', 200, 330],
  ['16_10', 260, 390],
];

test('a jump searched in the other jumps\' whole files lands on their jumps; query and match play side by side', async (t) => {
  const dir16 = join(sharedDir, 'data/cmu/subjects/16');
  if (!existsSync(join(dir16, '16.asf'))) {
    assert.ok(!requireData, `LIESHAPE_REQUIRE_DATA=1 but ${dir16} is missing`);
    t.skip(`CMU data not found at ${dir16}`);
    return;
  }
  const tmp = mkdtempSync(join(tmpdir(), 'lieshape-search-e2e-'));
  const manifest = join(tmp, 'jumps.tsv');
  // The query row has its window; the others are whole files ('-' in start and end).
  writeFileSync(manifest, `label\tamc\tasf\tstart\tend\n${ROWS.map(([c, s, e], k) => `Forward Jump\t${c}.amc\t16.asf\t${k === 0 ? s : '-'}\t${k === 0 ? e : '-'}`).join('\n')}\n`);
  const frames = ROWS.map(([c]) => readFileSync(join(dir16, `${c}.amc`), 'utf8').split(/\r?\n/).filter((l) => /^\d+$/.test(l.trim())).length);
  const { page, context, errors } = await openPage(app, 'index.html?empty');
  await page.waitForFunction(() => document.body.dataset.ready === 'true');
  await page.setInputFiles('#file-input', [manifest, join(dir16, '16.asf'), ...ROWS.map(([c]) => join(dir16, `${c}.amc`))]);
  await waitForMotions(page, ROWS.length, 120_000);
  const ranges = await page.$$eval('input[data-key^="start-"]', (inputs) => inputs.map((i) => [i.getAttribute('aria-label').replace('first frame of ', ''), Number(i.value), Number(i.closest('tr').querySelector('input[data-key^="end-"]').value)]));
  assert.deepEqual(ranges.sort(), ROWS.map(([c, s, e], k) => [`${c}.amc`, k === 0 ? s : 0, k === 0 ? e : frames[k]]).sort(), 'the manifest\'s ranges, whole files for the dash rows');
  await page.waitForFunction((n) => document.querySelector('#search-query').options.length === n, ROWS.length);
  await page.selectOption('#search-query', { index: 0 });
  await page.click('#search-run');
  await page.waitForFunction(() => document.querySelector('#search-results').dataset.done === 'true', null, { timeout: 300_000 });
  const status = await page.textContent('#search-status');
  console.log(`# ${status}`);
  assert.match(status, /^Done: 16_05\.amc \[90, 220\) searched in 3 of 3 whole files in [^(]*\. Highlighted/);
  const rows = await page.$$eval('#search-results li', (lis) => lis.map((li) => ({ name: li.querySelector('.search-name').textContent, start: Number(li.dataset.start), end: Number(li.dataset.end), distance: Number(li.dataset.distance), highlighted: !li.querySelector('.match').hidden })));
  assert.equal(rows.length, 3);
  for (const r of rows) {
    const [, s, e] = ROWS.find(([c]) => r.name.startsWith(c));
    assert.ok(r.highlighted, `${r.name}: no highlighted window`);
    assert.ok(r.start < e && s < r.end, `${r.name}: match [${r.start}, ${r.end}) misses its jump [${s}, ${e})`);
    assert.ok(r.distance > 0 && Number.isFinite(r.distance));
  }
  // The same search natively: the same windows, the same distances up to the ulps by which wasm
  // and native inputs differ (libm).
  const cli = join(repo, 'build/bin/lieshape');
  if (existsSync(cli)) {
    writeFileSync(join(tmp, 'abs.tsv'), readFileSync(manifest, 'utf8').replaceAll('16.asf', join(dir16, '16.asf')).replace(/\t(16_\d\d\.amc)/g, (_, f) => `\t${join(dir16, f)}`));
    const native = execFileSync(cli, ['search', '--manifest', join(tmp, 'abs.tsv'), '--query', '0', '--quiet'], { encoding: 'utf8' })
      .trim().split('\n').slice(1).map((l) => l.split('\t'));
    assert.equal(native.length, rows.length);
    for (const [amc, s, e, d] of native) {
      const r = rows.find((x) => amc.endsWith(x.name.split(' ')[0]));
      assert.ok(r, `no demo row for ${amc}`);
      assert.deepEqual([r.start, r.end], [Number(s), Number(e)], `${amc}: demo window [${r.start}, ${r.end}) against the CLI's [${s}, ${e})`);
      assert.ok(Math.abs(r.distance - Number(d)) <= 1e-7 * Number(d), `${amc}: demo distance ${r.distance} against the CLI's ${d}`);
    }
  } else assert.ok(!requireData, `LIESHAPE_REQUIRE_DATA=1 but ${cli} is missing`);
  await page.click('#search-results li:first-child button');
  await page.waitForFunction(() => /d_S\* =/.test(document.querySelector('#viewer-status').textContent), null, { timeout: 60_000 });
  const viewer = await page.textContent('#viewer-status');
  assert.match(viewer, new RegExp(`A 16_05\\.amc frame \\d+ · B ${rows[0].name.split(' ')[0].replace('.', '\\.')} frame (\\d+)`));
  const bFrame = Number(/B \S+ frame (\d+)/.exec(viewer)[1]);
  assert.ok(bFrame >= rows[0].start && bFrame < rows[0].end, `viewer shows B at frame ${bFrame}, outside the match [${rows[0].start}, ${rows[0].end})`);
  await screenshot(page, 'search-jumps');
  assert.doesNotMatch(status, /compared at only/);
  // A query of a few frames: the status says it is compared at too few samples.
  // Both ends in one change (the table is drawn again after each), then wait for the new range.
  await page.evaluate(() => {
    const start = document.querySelector('input[data-key^="start-"]');
    const end = start.closest('tr').querySelector('input[data-key^="end-"]');
    start.value = '100';
    end.value = '106';
    start.dispatchEvent(new Event('change'));
  });
  await page.waitForFunction(() => {
    const start = document.querySelector('input[data-key^="start-"]');
    return start.value === '100' && start.closest('tr').querySelector('input[data-key^="end-"]').value === '106';
  });
  await page.selectOption('#search-query', { index: 0 });
  await page.click('#search-run');
  await page
    .waitForFunction(() => /^Done: 16_05\.amc \[100, 106\)/.test(document.querySelector('#search-status').textContent), null, { timeout: 120_000 })
    .catch(async (e) => {
      throw new Error(`${e.message}; the status reads: ${await page.textContent('#search-status')}`);
    });
  assert.match(await page.textContent('#search-status'), /The query is compared at only 2 samples \(30 per second\): too few to tell windows next to each other apart/);
  assert.deepEqual(errors, []);
  await context.close();
});

// The files were listed in the table's order, so the best match among many had to be looked for.
test('the search lists the files best match first', async () => {
  const { page, context, errors } = await openPage(app);
  await waitForMotions(page, 12);
  await page.selectOption('#search-query', { index: 0 });
  await page.click('#search-run');
  await page.waitForFunction(() => document.querySelector('#search-results').dataset.done === 'true', null, { timeout: 300_000 });
  const distances = await page.$$eval('#search-results li', (lis) => lis.map((li) => Number(li.dataset.distance)));
  assert.equal(distances.length, 11);
  assert.ok(distances.every(Number.isFinite), distances.join(', '));
  assert.deepEqual(distances, [...distances].sort((a, b) => a - b), `not best first: ${distances.join(', ')}`);
  assert.match(await page.textContent('#search-status'), /\. Best match first\./);
  assert.deepEqual(errors, []);
  await context.close();
});
