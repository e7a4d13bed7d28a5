// Issue 14 item 5: the page survives what kills a worker or a tab.
//  - A compute worker that dies (an uncaught error, as a trap would raise) is reported under
//    "Problems", replaced, and the clips it held are parsed again: Compute then works.
//  - A pool worker that dies during the DP fails that run with a message naming it; it is
//    replaced, and pressing Compute again gives the full heatmap.
//  - A 300 MB file dropped by mistake is not read: a clear message, and the page stays usable.
// The crashes use the page's test hooks (index.html?test-hooks), which post a real uncaught
// error into the worker; the replacement code paths are the ones a trap or an out-of-memory
// error takes.
import assert from 'node:assert/strict';
import { existsSync } from 'node:fs';
import { join } from 'node:path';
import { after, before, test } from 'node:test';
import { computeAndWait, heatmapCells, openPage, requireData, screenshot, sharedDir, startApp, waitForMotions } from './support.mjs';

let app;
before(async () => {
  app = await startApp();
});
after(async () => {
  await app?.close();
});

// The worker's deliberate uncaught error is logged by Chromium; nothing else may be.
const unexpected = (errors) => errors.filter((e) => !/test hook/.test(e));

test('a dead compute worker is reported and replaced, its clips reloaded; a 300 MB file is refused unread', async () => {
  const { page, context, errors } = await openPage(app, 'index.html?test-hooks');
  await page.waitForFunction(() => document.body.dataset.ready === 'true');
  const n = await page.locator('#motion-table tbody tr').count();
  assert.ok(n >= 4, `built-in samples: ${n} rows`);
  await waitForMotions(page, n);

  await page.evaluate(() => window.lieshapeTest.crashComputeWorker(0));
  await page.waitForFunction(() => /compute worker 1 stopped \(.*\) and was restarted/.test(document.querySelector('#problems').textContent));
  await waitForMotions(page, n);
  assert.equal(await page.locator('#motion-table tbody td.status-ok').count(), n);
  const restarts = await page.evaluate(() => window.lieshapeTest.restarts());
  assert.equal(restarts.compute, 1);

  // 300 MB "recording" dropped on the drop zone: reported from its size, never read.
  await page.evaluate(() => {
    const dt = new DataTransfer();
    dt.items.add(new File([new Uint8Array(300 * 2 ** 20)], 'huge_recording.amc'));
    document.querySelector('#drop-zone').dispatchEvent(new DragEvent('drop', { dataTransfer: dt, bubbles: true, cancelable: true }));
  });
  await page.waitForFunction(() => /huge_recording\.amc: 300 MiB is too large for a motion file \(at most 128 MiB here\); not read/.test(document.querySelector('#problems').textContent));
  assert.equal(await page.locator('#motion-table tbody tr').count(), n, 'no row for the refused file');

  const run = await computeAndWait(page);
  assert.match(run.text, new RegExp(`^Done: ${n} motions`), run.text);
  assert.deepEqual(await heatmapCells(page), { n, failed: 0 });
  await screenshot(page, 'robustness-compute-worker');
  assert.deepEqual(unexpected(errors), []);
  await context.close();
});

test('a pool worker that dies during the DP fails the run with its name; it is replaced and Compute works again', async (t) => {
  const cmu = join(sharedDir, 'data/cmu/subjects');
  const CLIPS = ['16/16_35', '16/16_36', '35/35_22', '35/35_26', '16/16_05', '16/16_06', '13/13_11', '02/02_03', '16/16_21', '16/16_22'];
  const amcs = CLIPS.map((c) => join(cmu, `${c}.amc`));
  if (!amcs.every(existsSync)) {
    assert.ok(!requireData, `LIESHAPE_REQUIRE_DATA=1 but CMU clips are missing under ${cmu}`);
    t.skip('CMU data not found');
    return;
  }
  const asfs = [...new Set(CLIPS.map((c) => join(cmu, `${c.split('/')[0]}/${c.split('/')[0]}.asf`)))];
  const { page, context, errors } = await openPage(app, 'index.html?empty&test-hooks');
  await page.waitForFunction(() => document.body.dataset.ready === 'true');
  await page.setInputFiles('#file-input', [...asfs, ...amcs]);
  await waitForMotions(page, CLIPS.length, 180_000);

  await page.click('#compute');
  // As soon as the DP runs (whole clips: seconds of work), one pool worker dies.
  await page.waitForFunction(() => /^DP \d+\//.test(document.querySelector('#progress-text').textContent), null, { timeout: 120_000, polling: 'raf' });
  await page.evaluate(() => window.lieshapeTest.crashPoolWorker(0));
  await page.waitForFunction(() => document.body.dataset.computing !== 'true' && /Done|Failed|Cancelled/.test(document.querySelector('#progress-text').textContent), null, { timeout: 300_000 });
  const failed = await page.textContent('#progress-text');
  assert.match(failed, /^Failed: pool worker 1 of \d+ stopped \(.*test hook.*\); it has been replaced and the pool is usable: run the computation again/, failed);
  assert.equal((await page.evaluate(() => window.lieshapeTest.restarts())).pool, 1);

  const run = await computeAndWait(page, 600_000);
  assert.match(run.text, new RegExp(`^Done: ${CLIPS.length} motions`), run.text);
  assert.deepEqual(await heatmapCells(page), { n: CLIPS.length, failed: 0 });
  await screenshot(page, 'robustness-pool-worker');
  assert.deepEqual(unexpected(errors), []);
  await context.close();
});

// A site serving the demo (or an app on the package) under a strict Content-Security-Policy: no
// 'unsafe-eval' (the wasm glue is built without new Function, -sDYNAMIC_EXECUTION=0), only
// 'wasm-unsafe-eval' for compiling the module. The built-in samples load and compute.
test("under a strict Content-Security-Policy (script-src 'self' 'wasm-unsafe-eval') the demo computes", async () => {
  const context = await app.browser.newContext({ viewport: { width: 1300, height: 1000 } });
  const csp = "default-src 'self'; script-src 'self' 'wasm-unsafe-eval'; worker-src 'self'; style-src 'self' 'unsafe-inline'; img-src 'self' data: blob:";
  await context.route('**/*', async (route) => {
    const response = await route.fetch();
    const headers = response.headers();
    if ((headers['content-type'] ?? '').startsWith('text/html') || /\.m?js(\?|$)/.test(route.request().url()))
      headers['content-security-policy'] = csp;
    await route.fulfill({ response, headers });
  });
  const page = await context.newPage();
  const errors = [];
  page.on('console', (m) => {
    if (m.type() === 'error') errors.push(`console.error: ${m.text()}`);
  });
  page.on('pageerror', (e) => errors.push(`page error: ${e.message}`));
  await page.goto(new URL('index.html', app.url).href);
  await page.waitForFunction(() => document.body.dataset.ready === 'true');
  const n = await page.locator('#motion-table tbody tr').count();
  await waitForMotions(page, n);
  const run = await computeAndWait(page, 300_000);
  assert.match(run.text, new RegExp(`^Done: ${n} motions`), run.text);
  assert.deepEqual(await heatmapCells(page), { n, failed: 0 });
  assert.deepEqual(errors, []);
  await context.close();
});
