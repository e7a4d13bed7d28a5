// The core's error messages end with advice for its command line and the npm package ("--no-mirror;
// npm mirror: false", "use --preset default"), which a user of the page cannot follow; the page puts
// that advice as what to do in it (web/src/common/page_advice.ts) and keeps the rest of the message.
import assert from 'node:assert/strict';
import { mkdtempSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { after, before, test } from 'node:test';
import { bigBvh } from './bvh-make.mjs';
import { computeAndWait, openPage, startApp, waitForMotions } from './support.mjs';

let app;
let dir;
before(async () => {
  app = await startApp();
  dir = mkdtempSync(join(tmpdir(), 'lieshape-messages-e2e-'));
});
after(async () => {
  await app?.close();
  if (dir) rmSync(dir, { recursive: true, force: true });
});

const cliAdvice = /--[a-z]|\bnpm\b|jointMap/;

test("the core's CLI / npm advice is put as what to do in the page", async () => {
  // Chains of joints under Hips: no left/right pair, so no mirror.
  const files = [join(dir, 'a_01.bvh'), join(dir, 'b_01.bvh')];
  bigBvh(files[0], { joints: 4, frames: 200 });
  bigBvh(files[1], { joints: 4, frames: 300 });
  const { page, context, errors } = await openPage(app, 'index.html?empty');
  await page.waitForFunction(() => document.body.dataset.ready === 'true');
  await page.setInputFiles('#file-input', files);
  await waitForMotions(page, 2);

  await page.check('#mirror');
  let { text } = await computeAndWait(page);
  assert.match(text, /^Failed: ([ab])_01\.bvh: mirror: \1_01\.bvh has no left\/right pair of hips, legs or arms/, text);
  assert.match(text, /leave mirror invariance off \(untick “Mirror DP” and set “Log-signature mirror” to off in “2\. Distances and analysis”\)/, text);
  assert.doesNotMatch(text, cliAdvice, text);

  // Under the preset's log-signature mirror the run goes on and its note says why.
  await page.uncheck('#mirror');
  ({ text } = await computeAndWait(page));
  assert.match(text, /^Done: 2 motions/, text);
  const notes = await page.textContent('#pair-problems');
  assert.match(notes, /Log-signatures computed without mirror invariance \(the preset's setting\): [ab]_01\.bvh: mirror: .*rename its joints to CMU’s names, or leave mirror invariance off/, notes);
  assert.doesNotMatch(notes, cliAdvice, notes);

  // The thesis preset reads raw AMC angles, which a BVH does not have.
  await page.selectOption('#preset', 'thesis');
  ({ text } = await computeAndWait(page));
  assert.match(text, /^Failed: /, text);
  assert.match(text, /choose the “default” Preset in “2\. Distances and analysis”/, text);
  assert.doesNotMatch(text, cliAdvice, text);
  assert.deepEqual(errors, []);
  await context.close();
});
