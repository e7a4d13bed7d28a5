// Teaching page at phone width (375 CSS px): the canvases were drawn at fixed widths of up to
// 900 px and the Witt table was 830 px wide, so the whole page scrolled sideways (2.5 times its
// width) and every paragraph had to be panned. Figures now fit the column, wide tables scroll in
// their own box, and a click on the shrunken DP grid still picks the node under the pointer.
import assert from 'node:assert/strict';
import { after, before, test } from 'node:test';
import { startApp } from './support.mjs';

let app;
before(async () => {
  app = await startApp();
});
after(async () => {
  await app?.close();
});

test('teaching page: at 375 px nothing widens the page, and the DP grid still picks the node clicked', async () => {
  const context = await app.browser.newContext({ viewport: { width: 375, height: 800 }, deviceScaleFactor: 2 });
  const page = await context.newPage();
  const errors = [];
  page.on('pageerror', (e) => errors.push(e.message));
  await page.goto(new URL('teaching.html#samples=20', app.url).href);
  await page.waitForFunction(() => document.querySelector('#synthetic-section')?.parentElement?.dataset.ready === 'true', null, { timeout: 120_000 });
  await page.waitForFunction(() => /Lyndon words? over/.test(document.querySelector('#lyndon-section .summary')?.textContent ?? ''), null, { timeout: 120_000 });
  await page.waitForSelector('#f3-eta');
  const widths = await page.evaluate(() => ({ page: document.documentElement.scrollWidth, window: document.documentElement.clientWidth }));
  assert.ok(widths.page <= widths.window, `page ${widths.page} px wide in a ${widths.window} px window`);
  // The grid is drawn in a 520 px box with 44 px padding; node (5, 12) of N = 20, clicked where it is drawn.
  await page.locator('#dp-grid').scrollIntoViewIfNeeded();
  const box = await page.locator('#dp-grid').boundingBox();
  assert.ok(box.width < 375, `grid ${box.width} px wide`);
  const s = box.width / 520, cell = (520 - 2 * 44) / 20;
  await page.mouse.click(box.x + (44 + 5 * cell) * s, box.y + (520 - 44 - 12 * cell) * s);
  assert.match(await page.textContent('#dp-note'), /^Node \(5, 12\)/);
  assert.deepEqual(errors, []);
  await context.close();
});
