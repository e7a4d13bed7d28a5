// Teaching page: the step of a walk-through is part of the address. A lecturer who stepped to a
// candidate of a DP node (section 4), into the backtrack, to a step of the signature (section 6) or a
// time of the 3-D view (section 1b) and shared the link sent the students to the start: only the
// settings were in the URL.
import assert from 'node:assert/strict';
import { after, before, test } from 'node:test';
import { openPage, startApp } from './support.mjs';

let app;
before(async () => {
  app = await startApp();
});
after(async () => {
  await app?.close();
});

const ready = (page) => page.waitForFunction(() => document.querySelector('#steps-section')?.parentElement?.dataset.stepsReady === 'true', null, { timeout: 120_000 });
const walk = (page) => page.evaluate(async () => {
  const d = document.querySelector('#steps-section').parentElement.dataset;
  return { node: d.stepsNode, shown: d.stepsShown, back: d.stepsBack, status: document.querySelector('#steps-status').textContent, rows: document.querySelectorAll('#steps-table tbody tr').length };
});

test('teaching page: a shared link opens the DP walk-through at the step it was taken at', async () => {
  const { page, context, errors } = await openPage(app, 'teaching.html#steps-n=4&steps-m=2');
  await ready(page);
  for (let k = 0; k < 4; ++k) await page.click('#steps-next');  // (1, 1) done, (1, 2) candidates, ...
  const mid = await walk(page);
  assert.notEqual(mid.node, '1,1');
  const link = page.url();
  const { page: other, context: c2, errors: e2 } = await openPage(app, link.slice(link.indexOf('teaching.html')));
  await ready(other);
  assert.deepEqual(await walk(other), mid);
  // The backtrack too.
  await page.click('#steps-fill');
  await page.click('#steps-back');
  await page.click('#steps-back');
  const back = await walk(page);
  assert.equal(back.back, '3');
  const link2 = page.url();
  await other.goto(link2);
  await ready(other);
  assert.deepEqual(await walk(other), back);
  assert.deepEqual([...errors, ...e2], []);
  await c2.close();
  await context.close();
});

test('teaching page: a DP step in the address that this table does not have is named and starts from 0', async () => {
  const { page, context, errors } = await openPage(app, 'teaching.html#steps-n=4&steps-m=2&steps-filled=3&steps-shown=99&steps-back=2');
  await ready(page);
  const w = await walk(page);
  assert.equal(w.shown, '0');
  assert.equal(w.back, '0');  // no backtrack before the table is full
  assert.equal(w.node, '1,4');  // nodes (1, 1) .. (1, 3) filled
  const noted = await page.$$eval('#url-notes li', (li) => li.map((l) => l.dataset.key));
  assert.deepEqual(noted.sort(), ['steps-back', 'steps-shown']);
  assert.deepEqual(errors, []);
  await context.close();
});

test('teaching page: a shared link opens the signature walk-through (section 6) at its step', async () => {
  const { page, context, errors } = await openPage(app, 'teaching.html#sig-level=2');
  const sigReady = (p) => p.waitForFunction(() => document.querySelector('#signature-section')?.parentElement?.dataset.sigReady === 'true', null, { timeout: 120_000 });
  await sigReady(page);
  for (let k = 0; k < 3; ++k) await page.click('#sig-next');
  const shown = () => page.evaluate(() => [...document.querySelectorAll('.sig-stage')].map((s) => !s.hidden));
  const before = await shown();
  assert.deepEqual(before, [true, true, true, false, false]);
  const link = page.url();
  await page.goto('about:blank');
  await page.goto(link);
  await sigReady(page);
  assert.deepEqual(await shown(), before);
  assert.match(await page.textContent('#sig-status'), /^Step 3 of 5/);
  // A new path starts again at step 0.
  await page.click('#sig-apply');
  await page.waitForFunction(() => document.querySelector('#signature-section').parentElement.dataset.sigShown === '0');
  assert.match(page.url(), /sig-step=0/);
  assert.deepEqual(errors, []);
  await context.close();
});

test('teaching page: a shared link opens the 3-D view (section 1b) at its time sample', async () => {
  const { page, context, errors } = await openPage(app, 'teaching.html#f3-time=37');
  const sample = () => page.evaluate(() => document.querySelector('#frames-section').parentElement.dataset.f3Sample);
  // The view is drawn when its section comes into view; the fragment's sample waits for it.
  await page.locator('#frames-section').scrollIntoViewIfNeeded();
  await page.waitForFunction(() => document.querySelector('#frames-section')?.parentElement?.dataset.f3Ready === 'true', null, { timeout: 120_000 });
  assert.equal(await sample(), '37');
  assert.match(await page.textContent('#f3-status'), /^t = 0\.37 \(sample 37/);
  // Moved from the keyboard, the new sample is written back.
  await page.focus('#f3-time');
  await page.keyboard.press('ArrowRight');
  await page.waitForFunction(() => /f3-time=38/.test(location.hash));
  assert.equal(await sample(), '38');
  assert.deepEqual(errors, []);
  await context.close();
});
