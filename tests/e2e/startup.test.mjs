// The page's start-up on the main thread: opening the demo (built-in samples parsed) once ran
// tasks of 0.6-2.4 s wall: three.js evaluated with the page's module (101 ms main-thread CPU in
// one task), two WebGL renderers made, sized and their shaders compiled for viewers far below the
// fold, and the distance pool's wasm compiled on the main thread. The viewers are made when they
// come near the viewport (or get clips), three.js is a dynamic import, and the pool is made at the
// first Compute or when the page is idle.
import assert from 'node:assert/strict';
import { after, before, test } from 'node:test';
import { describeTasks, longTaskLimitMs, openPage, startApp, traceMainThread, waitForMotions } from './support.mjs';

/**
 * Start-up works through no data of the user's: half the limit of an interaction. Its longest
 * task was 99-101 ms of main-thread CPU (three.js evaluated with the page's module), now ~30 ms.
 */
const startupLimitMs = longTaskLimitMs / 2;

let app;
before(async () => {
  app = await startApp();
});
after(async () => {
  await app?.close();
});

test('start-up runs no long main-thread task; the 3-D viewer shows the motions chosen meanwhile', async () => {
  const { page, context, errors } = await openPage(app, 'about:blank');
  const { tasks } = await traceMainThread(page, async () => {
    await page.goto(new URL('index.html', app.url).href);
    await page.waitForFunction(() => document.body.dataset.ready === 'true', null, { timeout: 120_000 });
    await waitForMotions(page, 12);
  });
  const worstCpu = Math.max(0, ...tasks.map((t) => t.cpuMs));
  console.log(`# start-up: longest main-thread task: main-thread CPU ${worstCpu} ms (limit ${startupLimitMs} ms); tasks > 50 ms: ${describeTasks(tasks)}`);
  assert.ok(worstCpu <= startupLimitMs, `main thread busy for ${worstCpu} ms in one start-up task (limit ${startupLimitMs} ms); tasks > 50 ms: ${describeTasks(tasks)}`);
  await page.locator('#viewer-section').scrollIntoViewIfNeeded();
  await page.waitForSelector('#viewer-canvas canvas', { timeout: 60_000 });
  // Motions A and B were chosen before the view existed: it shows them once made.
  await page.waitForFunction(() => document.querySelector('#viewer-canvas canvas').dataset.skeletons === '2', null, { timeout: 60_000 });
  assert.deepEqual(errors, []);
  await context.close();
});
