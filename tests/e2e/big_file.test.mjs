// A large motion file dropped into the demo is read and parsed off the main thread: the page once
// decoded it, scanned its text and copied it to a compute worker in one main-thread task (a 22 MB
// BVH of 40,000 frames: 164 ms wall, 113 ms main-thread CPU). The file is made here, at test time,
// from a small hierarchy and a few frame lines repeated; it is never committed.
import assert from 'node:assert/strict';
import { mkdtempSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { after, before, test } from 'node:test';
import { bigBvh } from './bvh-make.mjs';
import { describeTasks, longTaskLimitMs, longTasksBetween, openPage, startApp, traceMainThread, waitForMotions } from './support.mjs';

let app;
let dir;
before(async () => {
  app = await startApp();
  dir = mkdtempSync(join(tmpdir(), 'lieshape-big-file-e2e-'));
});
after(async () => {
  await app?.close();
  if (dir) rmSync(dir, { recursive: true, force: true });
});

test('dropping a 40,000-frame BVH of over 20 MB keeps the main thread free and loads all its frames', async () => {
  const frames = 40_000;
  const file = join(dir, 'long_take.bvh');
  const bytes = bigBvh(file, { joints: 25, frames });
  assert.ok(bytes >= 20e6, `the test file should be at least 20 MB, is ${bytes} bytes`);

  const { page, context, errors } = await openPage(app, 'index.html?empty');
  await page.waitForFunction(() => document.body.dataset.ready === 'true');
  const { value: bounds, tasks } = await traceMainThread(page, async () => {
    const t0 = await page.evaluate(() => performance.now());
    await page.setInputFiles('#file-input', [file]);
    await waitForMotions(page, 1, 300_000);
    return { t0, t1: await page.evaluate(() => performance.now()) };
  });
  const worstWall = Math.max(0, ...(await longTasksBetween(page, bounds.t0, bounds.t1)).map((t) => t.duration));
  const worstCpu = Math.max(0, ...tasks.map((t) => t.cpuMs));
  console.log(`# ${(bytes / 1e6).toFixed(1)} MB BVH: longest main-thread task: wall ${worstWall.toFixed(0)} ms, main-thread CPU ${worstCpu} ms (limit ${longTaskLimitMs} ms); tasks > 50 ms: ${describeTasks(tasks)}`);
  assert.ok(worstCpu <= longTaskLimitMs, `main thread busy for ${worstCpu} ms in one task while loading (limit ${longTaskLimitMs} ms); tasks > 50 ms: ${describeTasks(tasks)}`);

  const row = page.locator('#motion-table tbody tr[data-motion="long_take.bvh"]');
  assert.equal(await row.locator('td').nth(6).textContent(), String(frames));
  assert.equal(await row.locator('td').nth(7).textContent(), 'ok');
  assert.equal(await page.inputValue('#motion-table tbody tr[data-motion="long_take.bvh"] input[aria-label="end frame (exclusive) of long_take.bvh"]'), String(frames));
  assert.equal(await page.textContent('#problems'), '');
  assert.deepEqual(errors, []);
  await context.close();
});

// The page keeps dropped files as Blobs (not their text): a File can be read only while it is
// unchanged on disk, so the compute worker hands back a copy in memory when it first reads one.
test('a file changed on disk after it was dropped: a manifest dropped later still cuts its windows from the dropped file', async () => {
  const file = join(dir, 'walk_01.bvh');
  bigBvh(file, { joints: 3, frames: 300 });
  const { page, context, errors } = await openPage(app, 'index.html?empty');
  await page.waitForFunction(() => document.body.dataset.ready === 'true');
  await page.setInputFiles('#file-input', [file]);
  await waitForMotions(page, 1);
  bigBvh(file, { joints: 3, frames: 400 });  // saved again, e.g. from an editor
  const manifest = join(dir, 'windows.tsv');
  writeFileSync(manifest, 'label\tamc\tasf\tstart\tend\nA\twalk_01.bvh\t-\t0\t100\nB\twalk_01.bvh\t-\t100\t300\n');
  await page.setInputFiles('#file-input', [manifest]);
  await page.waitForFunction(() => document.querySelectorAll('#motion-table tbody tr').length === 2 && !document.querySelector('#motion-table tbody td.status-pending'));
  const rows = await page.$$eval('#motion-table tbody tr', (trs) => trs.map((tr) => [...tr.querySelectorAll('td')].map((td) => td.querySelector('input')?.value ?? td.textContent)));
  assert.deepEqual(rows.map((r) => [r[1], r[4], r[5], r[6], r[7]]), [
    ['walk_01.bvh:0-100', '0', '100', '300', 'ok'],
    ['walk_01.bvh:100-300', '100', '300', '300', 'ok'],
  ]);
  assert.equal(await page.textContent('#problems'), '');
  assert.deepEqual(errors, []);
  await context.close();
});

// Parsing many large files took minutes with no way out: it can be cancelled like the other long
// jobs, with its progress shown. The motions not parsed yet leave the table, one problem names them.
test('parsing dropped files shows its progress and can be cancelled; the files can be added again', async () => {
  const files = Array.from({ length: 6 }, (_, k) => join(dir, `take_${k + 1}.bvh`));
  for (const f of files) bigBvh(f, { joints: 25, frames: 20_000 });
  const { page, context, errors } = await openPage(app, 'index.html?empty');
  await page.waitForFunction(() => document.body.dataset.ready === 'true');
  await page.setInputFiles('#file-input', files);
  await page.waitForSelector('#parse-row:not([hidden])');
  assert.match(await page.textContent('#parse-text'), /^Reading motions: \d of 6 parsed$/);
  assert.equal(await page.isEnabled('#parse-cancel'), true);
  await page.click('#parse-cancel');
  await page.waitForSelector('#parse-row', { state: 'hidden' });
  // What was parsed before the cancel stays; the rest left the table, and the page says so.
  await page.waitForFunction(() => !document.querySelector('#motion-table tbody td.status-pending'));
  const kept = await page.locator('#motion-table tbody tr').count();
  assert.ok(kept < 6, `${kept} of 6 motions kept after the cancel`);
  const problems = await page.textContent('#problems');
  assert.match(problems, new RegExp(`Loading cancelled: ${6 - kept} motion\\(s\\) not read \\(take_\\d\\.bvh`), problems);
  assert.equal(await page.locator('#motion-table tbody td.status-ok').count(), kept);
  // Added again, they load.
  await page.setInputFiles('#file-input', files.slice(0, 2));
  await waitForMotions(page, Math.max(kept, 2), 300_000);
  await page.waitForSelector('#parse-row', { state: 'hidden' });
  assert.deepEqual(errors, []);
  await context.close();
});

// A manifest window past the end of its file: the page used all frames but kept the window's name
// ("walk_01.bvh:0-999"), which then labelled the heatmap, the search and the viewer.
test('a manifest window past the end of its file is renamed for the frames used; so is a window whose range is edited', async () => {
  const file = join(dir, 'walk_01.bvh');
  bigBvh(file, { joints: 3, frames: 300 });
  const manifest = join(dir, 'past_end.tsv');
  writeFileSync(manifest, 'label\tamc\tasf\tstart\tend\nA\twalk_01.bvh\t-\t0\t999\nB\twalk_01.bvh\t-\t100\t300\n');
  const { page, context, errors } = await openPage(app, 'index.html?empty');
  await page.waitForFunction(() => document.body.dataset.ready === 'true');
  await page.setInputFiles('#file-input', [manifest, file]);
  await waitForMotions(page, 2);
  const names = () => page.$$eval('#motion-table tbody tr', (trs) => trs.map((tr) => tr.dataset.motion));
  assert.deepEqual(await names(), ['walk_01.bvh:0-300', 'walk_01.bvh:100-300']);
  assert.match(await page.textContent('#problems'), /past_end\.tsv:2: frames \[0, 999\) lie outside walk_01\.bvh:0-999 \(300 frames\); using all 300 frames, as walk_01\.bvh:0-300/);
  // The search's query list (filled a moment after the table) names the window by its frames too.
  await page.waitForFunction(() => [...document.querySelector('#search-query').options].some((o) => o.text === 'walk_01.bvh:0-300 — A [0, 300)'));
  await page.fill('input[aria-label="first frame of walk_01.bvh:100-300"]', '150');
  await page.press('input[aria-label="first frame of walk_01.bvh:100-300"]', 'Enter');
  await page.waitForFunction(() => document.querySelector('#motion-table tbody tr[data-motion="walk_01.bvh:150-300"]'));
  assert.deepEqual(await names(), ['walk_01.bvh:0-300', 'walk_01.bvh:150-300']);
  assert.deepEqual(errors, []);
  await context.close();
});
