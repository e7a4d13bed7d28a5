// Teaching page, sections 5 and 7: a shared address restores their settings (the Lyndon section's
// d and n, chapter 3's group and time points were not in the URL: a reload showed the defaults),
// and each of section 7's tables states the group and time points it was computed for, in the
// page and in its CSV's file name (after the controls moved on, nothing told which setting a
// table showed).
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

test('teaching page: the Lyndon and chapter-3 settings live in the URL; section 7 tables name their group and time points', async () => {
  const { page, context, errors } = await openPage(app, 'teaching.html#exp-group=SE3&exp-samples=25&lyndon-d=2&lyndon-level=4');
  await page.waitForSelector('#exp-run-perturb');
  await page.waitForFunction(() => /Lyndon words? over/.test(document.querySelector('#lyndon-section .summary')?.textContent ?? ''), null, { timeout: 120_000 });
  assert.equal(await page.inputValue('#exp-group'), 'SE3');
  assert.equal(await page.inputValue('#exp-samples'), '25');
  assert.equal(await page.inputValue('#lyndon-d'), '2');
  assert.equal(await page.inputValue('#lyndon-level'), '4');
  // W(2, 4) = 2 + 1 + 2 + 3 = 8 (4.29).
  assert.match(await page.textContent('#lyndon-section .summary'), /^8 Lyndon words over 2 letters up to length 4/);

  // Changed settings are written back, so the address shared afterwards restores them.
  await page.selectOption('#exp-group', 'SO3x3');
  assert.match(page.url(), /exp-group=SO3x3/);
  assert.match(page.url(), /exp-samples=25/);
  await page.fill('#lyndon-level', '2');
  await page.dispatchEvent('#lyndon-level', 'change');
  await page.waitForFunction(() => /^3 Lyndon words over 2 letters up to length 2/.test(document.querySelector('#lyndon-section .summary').textContent));
  assert.match(page.url(), /lyndon-level=2/);
  await page.reload();
  await page.waitForSelector('#exp-run-perturb');
  assert.equal(await page.inputValue('#exp-group'), 'SO3x3');
  assert.equal(await page.inputValue('#lyndon-level'), '2');

  // A table keeps naming the setting it was computed for after the controls change.
  await page.click('#exp-run-perturb');
  await page.waitForFunction(() => /perturbation: done/.test(document.querySelector('#exp-progress').textContent), null, { timeout: 300_000 });
  assert.equal(await page.textContent('#exp-perturb-table caption'), 'SO(3)³, 25 time points');
  await page.selectOption('#exp-group', 'SE3');
  await page.selectOption('#exp-samples', '100');
  assert.equal(await page.textContent('#exp-perturb-table caption'), 'SO(3)³, 25 time points');
  const [csv] = await Promise.all([page.waitForEvent('download'), page.click('#exp-perturb-table-csv')]);
  assert.equal(csv.suggestedFilename(), 'lieshape-exp-perturb-table-SO3x3-25.csv');
  assert.deepEqual(errors, []);
  await context.close();
});

test('teaching page: an unusable chapter-3 or Lyndon value in the URL is named and replaced by its default', async () => {
  const { page, context, errors } = await openPage(app, 'teaching.html#exp-samples=33&exp-group=toString&lyndon-d=0');
  await page.waitForSelector('#exp-run-perturb');
  await page.waitForFunction(() => /Lyndon words? over/.test(document.querySelector('#lyndon-section .summary')?.textContent ?? ''), null, { timeout: 120_000 });
  assert.equal(await page.inputValue('#exp-samples'), '100');
  assert.equal(await page.inputValue('#exp-group'), 'SO3');
  assert.equal(await page.inputValue('#lyndon-d'), '3');
  const noted = await page.$$eval('#url-notes li', (li) => li.map((l) => l.dataset.key));
  assert.deepEqual(noted.sort(), ['exp-group', 'exp-samples', 'lyndon-d']);
  assert.match(await page.textContent('#url-notes'), /exp-samples = “33” is not a valid value; the default exp-samples = 100 is used/);
  assert.deepEqual(errors, []);
  await context.close();
});
