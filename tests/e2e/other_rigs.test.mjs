// BVH rigs of other tools that lack some of the preset's joints (no upperneck/lowerback, no
// wrists), made here as small synthetic files (no CMU data needed), at the page's defaults:
//  - a heatmap cell opens its pair time-aligned in the viewer, with the cell's d_S* (the viewer
//    used to ask for every preset joint: "the skeleton has no joint for upperneck ...");
//  - "Play side by side" of a search match plays (same failure before);
//  - the elastic mean of such a label computes and says which joints it left out (it asked for
//    every thesis joint and failed);
//  - Cancel of a search leaves no row "searching…" for good, and a new search runs to the end;
//  - a search that fails as a whole says so once per row (it read "not searched: not searched: ...").
import assert from 'node:assert/strict';
import { mkdtempSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { after, before, test } from 'node:test';
import { computeAndWait, heatmapCells, longTaskLimitMs, longTasksBetween, openPage, screenshot, startApp, waitForMotions } from './support.mjs';

let app;
let dir;
before(async () => {
  app = await startApp();
  dir = mkdtempSync(join(tmpdir(), 'lieshape-rigs-e2e-'));
});
after(async () => {
  await app?.close();
  if (dir) rmSync(dir, { recursive: true, force: true });
});

// Rigs as [name, offset, children]. MIXAMO_LIKE has no upperneck or lowerback for the mapping;
// UNREAL_LIKE has no hands (no wrists) and one spine joint less, with another channel order.
const leaf = (name, offset) => [name, offset, []];
const arm = (s, x) => [`${s}Shoulder`, [x * 5, 8, 0], [[`${s}Arm`, [x * 10, 0, 0], [[`${s}ForeArm`, [x * 25, 0, 0], [[`${s}Hand`, [x * 25, 0, 0], [leaf(`${s}HandIndex1`, [x * 5, 0, 0])]]]]]]]];
const leg = (s, x) => [`${s}UpLeg`, [x * 9, 0, 0], [[`${s}Leg`, [0, -40, 0], [[`${s}Foot`, [0, -40, 0], [leaf(`${s}ToeBase`, [0, 0, 10])]]]]]];
const MIXAMO_LIKE = ['Hips', [0, 0, 0], [['Spine', [0, 10, 0], [['Spine1', [0, 10, 0], [['Neck', [0, 10, 0], [leaf('Head', [0, 8, 0])]], arm('Left', 1), arm('Right', -1)]]]], leg('Left', 1), leg('Right', -1)]];
const ueArm = (s, x) => [`clavicle_${s}`, [x * 5, 8, 0], [[`upperarm_${s}`, [x * 10, 0, 0], [leaf(`lowerarm_${s}`, [x * 25, 0, 0])]]]];
const ueLeg = (s, x) => [`thigh_${s}`, [x * 9, 0, 0], [[`calf_${s}`, [0, -40, 0], [leaf(`foot_${s}`, [0, -40, 0])]]]];
const UNREAL_LIKE = ['pelvis', [0, 0, 0], [['spine_01', [0, 10, 0], [['spine_02', [0, 10, 0], [['neck_01', [0, 10, 0], [leaf('head', [0, 8, 0])]], ueArm('l', 1), ueArm('r', -1)]]]], ueLeg('l', 1), ueLeg('r', -1)]];

// A BVH file of `rig` walking forward, every joint swinging at its own phase.
function bvh(rig, { frames, frameTime = 1 / 60, phase = 0, amplitude = 30, order = 'Zrotation Xrotation Yrotation' }) {
  const lines = ['HIERARCHY'];
  let joints = 0;
  const emit = ([name, offset, children], depth) => {
    const pad = '  '.repeat(depth);
    const channels = depth === 0 ? `6 Xposition Yposition Zposition ${order}` : `3 ${order}`;
    lines.push(`${pad}${depth === 0 ? 'ROOT' : 'JOINT'} ${name}`, `${pad}{`, `${pad}  OFFSET ${offset.join(' ')}`, `${pad}  CHANNELS ${channels}`);
    joints++;
    for (const c of children) emit(c, depth + 1);
    if (children.length === 0) lines.push(`${pad}  End Site`, `${pad}  {`, `${pad}    OFFSET 0 1 0`, `${pad}  }`);
    lines.push(`${pad}}`);
  };
  emit(rig, 0);
  lines.push('MOTION', `Frames: ${frames}`, `Frame Time: ${frameTime}`);
  for (let f = 0; f < frames; f++) {
    const t = f * frameTime;
    const v = [(50 * t).toFixed(3), '90', '0'];
    for (let j = 0; j < joints; j++) for (let c = 0; c < 3; c++) v.push((amplitude * Math.sin(2 * Math.PI * (1.2 * t + phase) + 0.7 * j + c)).toFixed(4));
    lines.push(v.join(' '));
  }
  return `${lines.join('\n')}\n`;
}

function write(name, text) {
  const path = join(dir, name);
  writeFileSync(path, text);
  return path;
}

async function dropped(files) {
  const { page, context, errors } = await openPage(app, 'index.html?empty');
  await page.waitForFunction(() => document.body.dataset.ready === 'true');
  await page.setInputFiles('#file-input', files);
  await waitForMotions(page, files.length);
  assert.equal(await page.textContent('#problems'), '');
  return { page, context, errors };
}

const viewerDistance = async (page) => {
  await page
    .waitForFunction(() => /d_S\* =|^Viewer:/.test(document.querySelector('#viewer-status').textContent), null, { timeout: 60_000 })
    .catch(async (e) => {
      throw new Error(`${e.message}; the viewer reads: ${await page.textContent('#viewer-status')}`);
    });
  const text = await page.textContent('#viewer-status');
  const m = /d_S\* = (\S+)/.exec(text);
  assert.ok(m, `the viewer did not align the pair: ${text}`);
  return Number(m[1]);
};

test('rigs without some preset joints: a heatmap cell and a search match play aligned, the mean computes', async () => {
  const files = [
    write('walk_01.bvh', bvh(MIXAMO_LIKE, { frames: 200 })),
    write('walk_02.bvh', bvh(MIXAMO_LIKE, { frames: 190, phase: 0.2, amplitude: 25 })),
    write('ue_01.bvh', bvh(UNREAL_LIKE, { frames: 180, order: 'Xrotation Yrotation Zrotation' })),
  ];
  const { page, context, errors } = await dropped(files);
  const run = await computeAndWait(page, 300_000);
  assert.match(run.text, /^Done: 3 motions/, run.text);
  assert.deepEqual(await heatmapCells(page), { n: 3, failed: 0 });
  // The matrix compares the joints all three have; the pair (walk_01, walk_02) alone has more in
  // common, so the viewer must align it over the matrix's joints to show the cell's number.
  assert.match(await page.textContent('#pair-problems'), /DP curves over the 16 of the preset's 21 joints/);
  await page.locator('#heatmap-figure canvas').focus();
  let tip = '';
  for (const key of ['ArrowRight', 'ArrowRight', 'ArrowDown', 'ArrowLeft', 'ArrowLeft']) {
    await page.keyboard.press(key);
    tip = await page.textContent('#tooltip');
    if (/walk_01/.test(tip) && /walk_02/.test(tip)) break;
  }
  assert.match(tip, /walk_0[12].*\n.*walk_0[12]/, tip);
  const cell = Number(/distance (\S+)/.exec(tip)[1]);
  await page.evaluate(() => (document.querySelector('#viewer-status').textContent = ''));
  await page.keyboard.press('Enter');
  const shown = await viewerDistance(page);
  assert.ok(Math.abs(shown - cell) <= 5e-4 * cell, `viewer d_S* ${shown} against the cell's ${cell}`);

  // Search walk_01 in the others; play the first match beside the query.
  await page.selectOption('#search-query', { index: 0 });
  await page.click('#search-run');
  await page.waitForFunction(() => document.querySelector('#search-results').dataset.done === 'true', null, { timeout: 120_000 });
  const status = await page.textContent('#search-status');
  assert.match(status, /^Done: walk_01\.bvh \[0, 200\) searched in 2 of 2 whole files/, status);
  assert.equal(await page.locator('#search-results li .match:not([hidden])').count(), 2);
  await page.evaluate(() => (document.querySelector('#viewer-status').textContent = ''));
  await page.click('#search-results li:first-child button');
  await viewerDistance(page);
  assert.match(await page.textContent('#viewer-status'), /^A walk_01\.bvh frame \d+ · B walk_02\.bvh frame \d+/);

  // The elastic mean of the label "walk" (both lack upperneck and lowerback).
  await page.selectOption('#mean-label', 'walk');
  await page.click('#mean-run');
  await page.waitForFunction(() => !document.querySelector('#mean-run').disabled, null, { timeout: 120_000 });
  const mean = await page.textContent('#mean-status');
  assert.match(mean, /^mean of 2: F = /, mean);
  assert.match(mean, /Over the 19 of the thesis's 21 joints that every member has; left out: (?=.*upperneck \(missing from walk_01\.bvh, walk_02\.bvh\))(?=.*lowerback)/, mean);
  await screenshot(page, 'other-rigs');
  assert.deepEqual(errors, []);
  await context.close();
});

test('a cancelled search marks the files it did not search, and the next search runs to the end', async () => {
  const files = [write('query_01.bvh', bvh(MIXAMO_LIKE, { frames: 200 }))];
  for (let k = 0; k < 7; k++) files.push(write(`long_${k}.bvh`, bvh(k % 2 ? UNREAL_LIKE : MIXAMO_LIKE, { frames: 3000, phase: 0.1 * k })));
  const { page, context, errors } = await dropped(files);
  await page.waitForFunction(() => document.querySelector('#search-query').options.length === 8 && !document.querySelector('#search-run').disabled);
  await page.selectOption('#search-query', { index: 0 });
  await page.click('#search-run');
  await page.click('#search-cancel');
  await page.waitForFunction(() => /^Cancelled|^Done/.test(document.querySelector('#search-status').textContent), null, { timeout: 120_000 });
  const status = await page.textContent('#search-status');
  const m = /^Cancelled after (\d+)\/7 files\./.exec(status);
  assert.ok(m, `Cancel right after Search did not cancel: ${status}`);
  const rows = await page.$$eval('#search-results li', (lis) => lis.map((li) => li.querySelector('.search-text').textContent));
  assert.equal(rows.length, 7);
  assert.equal(rows.filter((r) => r === 'not searched: cancelled').length, 7 - Number(m[1]), rows.join('\n'));
  assert.ok(rows.every((r) => r !== 'searching…'), rows.join('\n'));
  assert.equal(await page.isDisabled('#search-cancel'), true);
  // The page stays usable: the same search again, to the end.
  await page.click('#search-run');
  await page.waitForFunction(() => document.querySelector('#search-results').dataset.done === 'true', null, { timeout: 300_000 });
  assert.match(await page.textContent('#search-status'), /^Done: query_01\.bvh \[0, 200\) searched in 7 of 7 whole files/);
  assert.deepEqual(errors, []);
  await context.close();
});

test('a search whose compute workers die names the failure once, and each row says it was not searched', async () => {
  const files = [write('q_01.bvh', bvh(MIXAMO_LIKE, { frames: 200 }))];
  for (let k = 0; k < 3; k++) files.push(write(`far_${k}.bvh`, bvh(MIXAMO_LIKE, { frames: 3000, phase: 0.1 * k })));
  const { page, context, errors } = await openPage(app, 'index.html?empty&test-hooks');
  await page.waitForFunction(() => document.body.dataset.ready === 'true');
  await page.setInputFiles('#file-input', files);
  await waitForMotions(page, files.length);
  await page.waitForFunction(() => document.querySelector('#search-query').options.length === 4 && !document.querySelector('#search-run').disabled);
  await page.selectOption('#search-query', { index: 0 });
  await page.click('#search-run');
  await page.evaluate(() => Promise.all([0, 1].map((k) => window.lieshapeTest.crashComputeWorker(k).catch(() => {}))));
  await page.waitForFunction(() => /^Search failed|^Done/.test(document.querySelector('#search-status').textContent), null, { timeout: 120_000 });
  assert.match(await page.textContent('#search-status'), /^Search failed: compute worker \d stopped .* run it again/);
  const rows = await page.$$eval('#search-results li .search-text', (t) => t.map((x) => x.textContent));
  assert.deepEqual(rows, Array(3).fill('not searched: the search failed (see above)'));
  // The workers were replaced: the same search again runs to the end.
  await waitForMotions(page, files.length);
  await page.click('#search-run');
  await page.waitForFunction(() => document.querySelector('#search-results').dataset.done === 'true', null, { timeout: 300_000 });
  assert.deepEqual(errors.filter((e) => !/test hook/.test(e)), []);
  await context.close();
});

test('the SE(3) preset on rigs without some thesis joints compares the joints every file has', async () => {
  const files = [
    write('se3_walk_01.bvh', bvh(MIXAMO_LIKE, { frames: 150 })),
    write('se3_walk_02.bvh', bvh(MIXAMO_LIKE, { frames: 140, phase: 0.3 })),
    write('se3_ue_01.bvh', bvh(UNREAL_LIKE, { frames: 130, order: 'Xrotation Yrotation Zrotation' })),
  ];
  const { page, context, errors } = await dropped(files);
  await page.selectOption('#preset', 'se3');
  const run = await computeAndWait(page, 300_000);
  assert.match(run.text, /^Done: 3 motions/, run.text);
  assert.deepEqual(await heatmapCells(page), { n: 3, failed: 0 });
  assert.match(await page.textContent('#pair-problems'), /DP curves over the 16 of the preset's 21 joints that every motion has; left out: .*upperneck/);
  await page.locator('#heatmap-figure canvas').focus();
  await page.keyboard.press('ArrowRight');
  const cell = Number(/distance (\S+)/.exec(await page.textContent('#tooltip'))[1]);
  await page.keyboard.press('Enter');
  const shown = await viewerDistance(page);
  assert.ok(Math.abs(shown - cell) <= 5e-4 * cell, `viewer d_S* ${shown} against the cell's ${cell}`);
  assert.deepEqual(errors, []);
  await context.close();
});

test('a manifest row naming a BVH file that was not dropped says so, naming the manifest line', async () => {
  const walk = write('mf_walk_01.bvh', bvh(MIXAMO_LIKE, { frames: 120 }));
  const manifest = write('rigs.tsv', 'label\tamc\tasf\tstart\tend\nwalk\tmf_walk_01.bvh\t-\t10\t100\nrun\tmf_run_01.bvh\t-\t0\t50\n');
  const { page, context, errors } = await openPage(app, 'index.html?empty');
  await page.waitForFunction(() => document.body.dataset.ready === 'true');
  await page.setInputFiles('#file-input', [manifest, walk]);
  await waitForMotions(page, 1);
  await page.waitForFunction(() => /rigs\.tsv:3/.test(document.querySelector('#problems').textContent));
  assert.match(await page.textContent('#problems'), /rigs\.tsv:3: mf_run_01\.bvh is not among the loaded BVH files/);
  assert.deepEqual(errors, []);
  await context.close();
});

// A long query (30,000 frames at 120 Hz: a 4-minute recording, its curve 35 MB) was copied from
// the page to a worker with every file searched: each copy held the main thread for over 100 ms,
// even when the file then turned out too short to hold a match (as here, which keeps the test quick).
test('searching with a 30,000-frame query keeps the main thread free', async () => {
  const files = [write('long_query.bvh', bvh(MIXAMO_LIKE, { frames: 30_000, frameTime: 1 / 120 }))];
  for (let k = 0; k < 4; k++) files.push(write(`rec_${k}.bvh`, bvh(MIXAMO_LIKE, { frames: 200, phase: 0.1 * k })));
  const { page, context, errors } = await dropped(files);
  await page.waitForFunction(() => document.querySelector('#search-query').options.length === 5 && !document.querySelector('#search-run').disabled);
  await page.selectOption('#search-query', { label: 'long_query.bvh — long [0, 30000)' });
  await page.waitForTimeout(1000);  // the load's own tasks (reading a 17 MB file) are not the search's
  const t0 = await page.evaluate(() => performance.now());
  await page.click('#search-run');
  await page.waitForFunction(() => document.querySelector('#search-results').dataset.done === 'true', null, { timeout: 300_000 });
  const t1 = await page.evaluate(() => performance.now());
  assert.match(await page.textContent('#search-status'), /^Done: long_query\.bvh \[0, 30000\) searched in 0 of 4 whole files .*\(4 could not be searched: see their rows\)/);
  const rows = await page.$$eval('#search-results li .search-text', (t) => t.map((x) => x.textContent));
  assert.ok(rows.every((r) => /^not searched: search: a recording of \d+ samples is too short for a query of \d+ samples/.test(r)), rows.join('\n'));
  const long = (await longTasksBetween(page, t0, t1)).filter((t) => t.duration > longTaskLimitMs);
  assert.deepEqual(long, [], `main-thread tasks over ${longTaskLimitMs} ms during the search`);
  assert.deepEqual(errors, []);
  await context.close();
});
