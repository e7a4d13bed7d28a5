// Teaching page start-up: opening the page blocked its main thread for about a second — the
// WebGL renderer of the 3-D view (section 1b) was created at load (740-860 ms with software GL),
// its scene built (about 220 ms) and Three.js parsed with the page script, although the section
// is far below the first screen. The renderer, its scene and Three.js itself now wait until the
// section is about to be seen; a placeholder stands in until then, and a shared link's 3-D
// settings (f3-group, f3-time) are restored when it is drawn. Timing on a shared machine is too
// noisy to assert, so the structure is: no WebGL context and no Three.js until the section is
// near, then exactly one, which draws the linked moment.
import assert from 'node:assert/strict';
import { after, before, test } from 'node:test';
import { canvasInk, describeTasks, openPage, startApp, traceMainThread } from './support.mjs';

let app;
before(async () => {
  app = await startApp();
});
after(async () => app?.close());

test('teaching page: no WebGL context or Three.js at start-up; section 1b is drawn when scrolled to, at the linked time', async () => {
  const { page, context, errors } = await openPage(app, 'about:blank');
  // Every WebGL context the page creates, counted.
  await page.addInitScript(() => {
    window.__webgl = 0;
    const get = HTMLCanvasElement.prototype.getContext;
    HTMLCanvasElement.prototype.getContext = function (kind, ...rest) {
      const ctx = get.call(this, kind, ...rest);
      if (/webgl/.test(kind) && ctx && !this.__counted) {
        this.__counted = true;
        window.__webgl += 1;
      }
      return ctx;
    };
  });
  const ds = () => page.evaluate(() => ({ ...document.querySelector('#frames-section').parentElement.dataset }));
  const { tasks } = await traceMainThread(page, async () => {
    await page.goto(new URL('teaching.html#f3-group=SE3&f3-time=37', app.url).href);
    await page.waitForFunction(() => {
      const d = (id) => document.querySelector(id)?.parentElement?.dataset ?? {};
      return d('#synthetic-section').ready === 'true' && d('#steps-section').stepsReady === 'true' && d('#signature-section').sigReady === 'true' && d('#exercises-section').exReady === 'true';
    }, null, { timeout: 120_000 });
    await page.waitForTimeout(500);
  });
  console.log(`start-up main-thread tasks over 50 ms: ${describeTasks(tasks)}`);
  // Every other section is ready; section 1b is below the window and has not been drawn.
  const top = await page.$eval('#frames-section', (s) => s.getBoundingClientRect().top);
  assert.ok(top > 1000 + 600, `section 1b starts at ${top} px, within reach of the first screen: the test needs it below`);
  assert.equal(await page.evaluate(() => window.__webgl), 0, 'a WebGL context was created at start-up');
  const scripts = await page.evaluate(() => performance.getEntriesByType('resource').map((r) => r.name).filter((n) => /OrbitControls|frames3d-view/.test(n)));
  assert.deepEqual(scripts, [], 'Three.js was loaded at start-up');
  assert.equal((await ds()).f3View, 'waiting');
  assert.match(await page.getAttribute('#f3-canvas', 'aria-label'), /drawn when this section is scrolled into view/);
  assert.match(await page.textContent('#f3-status'), /when this section is scrolled into view/);
  // The link's 3-D settings are kept for it (and already shown in the controls).
  assert.match(page.url(), /f3-time=37/);
  assert.match(page.url(), /f3-group=SE3(&|$)/);
  assert.equal(await page.inputValue('#f3-group'), 'SE3');
  assert.equal(await page.inputValue('#f3-time'), '37');

  // Scrolled to: one WebGL context, the linked moment drawn.
  await page.locator('#frames-section').scrollIntoViewIfNeeded();
  await page.waitForFunction(() => document.querySelector('#frames-section').parentElement.dataset.f3Ready === 'true', null, { timeout: 120_000 });
  const d = await ds();
  assert.equal(d.f3View, 'ready');
  assert.equal(d.f3Group, 'SE3');
  assert.equal(d.f3Sample, '37');
  assert.match(await page.textContent('#f3-status'), /^t = 0\.37 \(sample 37/);
  assert.equal(await page.evaluate(() => window.__webgl), 1);
  const ink = await canvasInk(page, '#f3-canvas');
  assert.ok(ink > 2000, `only ${ink} drawn pixels`);
  assert.equal(await page.$eval('#f3-canvas', (c) => c.getContext('webgl2') !== null || c.getContext('webgl') !== null), true);
  assert.deepEqual(errors, []);
  await context.close();
});

test('teaching page: section 1b is drawn when first used from the keyboard, before it is scrolled to', async () => {
  const { page, context, errors } = await openPage(app, 'teaching.html');
  await page.waitForSelector('#f3-group');
  assert.equal((await page.evaluate(() => document.querySelector('#frames-section').parentElement.dataset.f3View)), 'waiting');
  // Focus without scrolling (a screen reader's or a script's focus): the first use starts the view.
  await page.$eval('#f3-group', (s) => s.focus({ preventScroll: true }));
  await page.waitForFunction(() => document.querySelector('#frames-section').parentElement.dataset.f3Ready === 'true', null, { timeout: 120_000 });
  assert.equal(await page.evaluate(() => window.scrollY), 0);
  assert.deepEqual(errors, []);
  await context.close();
});
