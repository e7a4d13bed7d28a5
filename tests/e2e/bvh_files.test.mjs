// Issue 12 item 4: BVH files dropped into the demo (no manifest, default settings) are loaded,
// their joints mapped onto the CMU ones and compared. The files are made here from whole CMU
// clips by `lieshape convert` in three conventions (CMU-BVH names, Mixamo names at 30 Hz, LAFAN1
// names), so the demo sees skeletons it was not written for, plus one ASF/AMC clip in the same
// study. The demo's matrix must equal the native CLI's on the same files, and the viewer plays
// the BVH clips.
import assert from 'node:assert/strict';
import { execFileSync } from 'node:child_process';
import { existsSync, mkdtempSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { after, before, test } from 'node:test';
import { withoutJoint } from './bvh-edit.mjs';
import { computeAndWait, heatmapCells, openPage, repo, requireData, screenshot, sharedDir, startApp, waitForMotions } from './support.mjs';

const CLIPS = ['16/16_05', '16/16_06', '16/16_35', '16/16_36', '35/35_22', '35/35_26'];
const STYLES = [
  ['cmu-bvh', []],
  ['mixamo', ['--frame-step', '4']],
  ['lafan1', []],
];

let app;
let dir;
before(async () => {
  app = await startApp();
  dir = mkdtempSync(join(tmpdir(), 'lieshape-bvh-e2e-'));
});
after(async () => {
  await app?.close();
  if (dir) rmSync(dir, { recursive: true, force: true });
});

// The page opened empty, `files` dropped into it (each one motion) and computed at its defaults.
async function dropAndCompute(files) {
  const { page, context, errors } = await openPage(app, 'index.html?empty');
  await page.waitForFunction(() => document.body.dataset.ready === 'true');
  await page.setInputFiles('#file-input', files);
  await waitForMotions(page, files.length, 120_000);
  return { page, context, errors, run: await computeAndWait(page, 600_000) };
}

// The DP matrix as the page exports it (Export CSV), split into rows of cells.
async function exportedMatrix(page) {
  const [download] = await Promise.all([page.waitForEvent('download'), page.click('#export-csv')]);
  return readFileSync(await download.path(), 'utf8').trim().split('\n').map((l) => l.split(','));
}

test('whole CMU clips as BVH files of three skeleton conventions: dropped and compared as the CLI compares them', async (t) => {
  const cmu = join(sharedDir, 'data/cmu/subjects');
  const cli = join(repo, 'build/bin/lieshape');
  const amcs = CLIPS.map((c) => join(cmu, `${c}.amc`));
  if (!amcs.every(existsSync) || !existsSync(cli)) {
    assert.ok(!requireData, `LIESHAPE_REQUIRE_DATA=1 but CMU clips or ${cli} are missing`);
    t.skip('CMU data or the CLI not found');
    return;
  }
  const files = CLIPS.map((c, k) => {
    const [subject] = c.split('/');
    const [names, flags] = STYLES[k % STYLES.length];
    const out = join(dir, `${c.replace('/', '_').replace(/^\d\d_/, '')}_${names}.bvh`);
    execFileSync(cli, ['convert', join(cmu, `${subject}/${subject}.asf`), join(cmu, `${c}.amc`), '--names', names, ...flags, '--out', out]);
    return out;
  });
  // One more clip as ASF/AMC: BVH and AMC rows mix in one study.
  const amcExtra = join(cmu, '16/16_07.amc');
  const { page, context, errors } = await openPage(app, 'index.html?empty');
  await page.waitForFunction(() => document.body.dataset.ready === 'true');
  await page.setInputFiles('#file-input', [...files, join(cmu, '16/16.asf'), amcExtra]);
  const total = files.length + 1;
  await waitForMotions(page, total, 120_000);
  assert.equal(await page.textContent('#problems'), '');
  assert.equal(await page.inputValue('#preset'), 'default');
  const run = await computeAndWait(page, 600_000);
  console.log(`# ${files.length} BVH files: ${run.text}`);
  assert.match(run.text, new RegExp(`^Done: ${total} motions`), run.text);
  assert.deepEqual(await heatmapCells(page), { n: total, failed: 0 });
  const csv = await exportedMatrix(page);
  // The same files through the native CLI (a manifest of BVH rows, whole files).
  const rows = files.map((f) => {
    const frames = Number(/^Frames:\s*(\d+)/m.exec(readFileSync(f, 'utf8'))[1]);
    return `clip\t${f}\t-\t0\t${frames}`;
  });
  const amcFrames = readFileSync(amcExtra, 'utf8').split('\n').filter((l) => /^\d+\s*$/.test(l)).length;
  rows.push(`clip\t${amcExtra}\t${join(cmu, '16/16.asf')}\t0\t${amcFrames}`);
  writeFileSync(join(dir, 'bvh.tsv'), ['label\tamc\tasf\tstart\tend', ...rows].join('\n') + '\n');
  const native = execFileSync(cli, ['distances', '--manifest', join(dir, 'bvh.tsv'), '--quiet'], { encoding: 'utf8' })
    .trim().split('\n').map((l) => l.split(','));
  assert.deepEqual(csv[0], native[0]);
  let worst = 0;
  for (let i = 1; i < csv.length; ++i)
    for (let j = 1; j < csv.length; ++j) {
      const a = Number(csv[i][j]), b = Number(native[i][j]);
      worst = Math.max(worst, Math.abs(a - b) / Math.max(1, Math.abs(b)));
    }
  console.log(`# demo vs CLI on ${files.length} BVH files and one AMC: max relative difference ${worst.toExponential(2)}`);
  // Measured 3.8e-10 on the BVH pairs, but up to 4.0e-4 on the pairs of the 30 Hz Mixamo clip and the
  // AMC clip: the inputs differ by ulps between wasm and native (libm), and the multi-resolution
  // DP's band decisions are discrete, so it can take another path (its exact DP agrees to 1e-10).
  assert.ok(worst <= 1e-3, `demo and CLI differ by ${worst}`);
  // A heatmap cell opens the pair of BVH clips in the viewer, time-aligned.
  await page.locator('#heatmap-figure canvas').focus();
  await page.keyboard.press('ArrowRight');
  await page.keyboard.press('Enter');
  await page.waitForFunction(() => /d_S\* =/.test(document.querySelector('#viewer-status').textContent), null, { timeout: 60_000 });
  assert.match(await page.textContent('#viewer-status'), /A \S+\.bvh frame \d+ · B \S+\.bvh frame \d+/);
  // Raw mode plays each clip in real time at its own frame rate: a 120 Hz clip against the 30 Hz
  // Mixamo one (Frame Time 1/30), the shorter one holding its last frame.
  const rates = [['cmu-bvh', 120], ['mixamo', 30]];
  const picked = await page.evaluate((styles) => styles.map((st) => {
    const o = [...document.querySelectorAll('#viewer-a option')].find((x) => x.textContent.includes(`_${st}.bvh`));
    return o.value;
  }), rates.map(([st]) => st));
  const framesOf = rates.map(([st]) => Number(/^Frames:\s*(\d+)/m.exec(readFileSync(files.find((f) => f.endsWith(`_${st}.bvh`)), 'utf8'))[1]));
  await page.selectOption('#viewer-a', picked[0]);
  await page.selectOption('#viewer-b', picked[1]);
  await page.check('input[name=viewer-mode][value=raw]');
  for (const at of ['250', '700', '1000']) {
    await page.fill('#timeline', at);
    await page.dispatchEvent('#timeline', 'input');
    const text = await page.textContent('#viewer-status');
    const m = /A \S+_cmu-bvh\.bvh frame (\d+) · B \S+_mixamo\.bvh frame (\d+) \(t = \S+\) · (\S+) s/.exec(text);
    assert.ok(m, text);
    const seconds = Number(m[3]);
    const span = Math.max(...rates.map(([, hz], k) => (framesOf[k] - 1) / hz));
    assert.ok(Math.abs(seconds - (Number(at) / 1000) * span) < 0.01, `${text}: ${seconds} s, span ${span} s`);
    rates.forEach(([, hz], k) => {
      const want = Math.min(framesOf[k] - 1, seconds * hz);
      assert.ok(Math.abs(Number(m[k + 1]) - want) <= 1.5, `${text}: clip ${k} at frame ${m[k + 1]}, want ${want} (${hz} Hz)`);
    });
  }
  await screenshot(page, 'bvh-files-viewer');
  await screenshot(page, 'bvh-files-heatmap');
  assert.deepEqual(errors, []);
  await context.close();
});

test('a BVH skeleton whose sides are not apart along X or Z: default settings still compute, the log-signatures without the mirror, with a note', async (t) => {
  const cmu = join(sharedDir, 'data/cmu/subjects');
  const cli = join(repo, 'build/bin/lieshape');
  const clips = ['16/16_05', '16/16_35', '35/35_22'];
  if (!clips.every((c) => existsSync(join(cmu, `${c}.amc`))) || !existsSync(cli)) {
    assert.ok(!requireData, `LIESHAPE_REQUIRE_DATA=1 but CMU clips or ${cli} are missing`);
    t.skip('CMU data or the CLI not found');
    return;
  }
  const files = clips.map((c) => {
    const [subject] = c.split('/');
    const out = join(dir, `turned_${c.replace('/', '_')}.bvh`);
    execFileSync(cli, ['convert', join(cmu, `${subject}/${subject}.asf`), join(cmu, `${c}.amc`), '--names', 'cmu-bvh', '--out', out]);
    return out;
  });
  // The first file's skeleton turned by 45 degrees about the vertical: its hips lie apart diagonally.
  const c = Math.SQRT1_2;
  const turned = readFileSync(files[0], 'utf8').replace(/^(\s*OFFSET)\s+(\S+)\s+(\S+)\s+(\S+)/gm, (_, head, x, y, z) =>
    `${head} ${(c * Number(x) + c * Number(z)).toFixed(6)} ${y} ${(-c * Number(x) + c * Number(z)).toFixed(6)}`);
  writeFileSync(files[0], turned);
  const { page, context, errors, run } = await dropAndCompute(files);
  assert.match(run.text, /^Done: 3 motions \(settings changed, see below\)/, run.text);
  const notes = await page.textContent('#pair-problems');
  assert.match(notes, /Log-signatures computed without mirror invariance \(the preset's setting\): .*mirror: in .*turned_16_16_05\.bvh.* along X or Z/, notes);
  assert.doesNotMatch(notes, /--no-mirror/, 'the page names its own control, not the CLI switch');
  assert.deepEqual(await heatmapCells(page), { n: 3, failed: 0 });
  await page.click('.tabs [data-matrix=sig]');
  assert.doesNotMatch(await page.textContent('#heatmap-caption'), /mirror invariant/);
  // Asked for explicitly, it is an error that names the file.
  await page.selectOption('#sig-mirror', 'on');
  const explicit = await computeAndWait(page, 600_000);
  assert.match(explicit.text, /turned_16_16_05\.bvh/, explicit.text);
  assert.deepEqual(errors, []);
  await context.close();
});

// A rig without some of the preset's joints (LAFAN1, Mixamo and Bandai rigs have no upperneck):
// with the page's defaults every such file failed the run ("the skeleton has no joint for
// upperneck"), CMU clips included. The page now compares the joints every file has and says which
// it left out (under mirror invariance both sides of a joint one file lacks).
test('BVH rigs that lack some of the preset\'s joints are compared over the joints every file has', async (t) => {
  const cmu = join(sharedDir, 'data/cmu/subjects');
  const cli = join(repo, 'build/bin/lieshape');
  const clips = ['16/16_05', '16/16_06', '16/16_35'];
  if (!clips.every((c) => existsSync(join(cmu, `${c}.amc`))) || !existsSync(cli)) {
    assert.ok(!requireData, 'LIESHAPE_REQUIRE_DATA=1 but CMU clips or the CLI are missing');
    t.skip('CMU data or the CLI not found');
    return;
  }
  const files = clips.map((c, k) => {
    const [subject] = c.split('/');
    const out = join(dir, `rig_${c.replace('/', '_')}.bvh`);
    execFileSync(cli, ['convert', join(cmu, `${subject}/${subject}.asf`), join(cmu, `${c}.amc`), '--names', 'mixamo', '--out', out]);
    if (k === 0) writeFileSync(out, withoutJoint(readFileSync(out, 'utf8'), 'mixamorig:upperneck'));
    // One side's joint alone: the mirror-invariant log-signature drops its partner too.
    if (k === 1) writeFileSync(out, withoutJoint(readFileSync(out, 'utf8'), 'mixamorig:LeftShoulder'));
    return out;
  });
  const { page, context, errors, run } = await dropAndCompute(files);
  assert.match(run.text, /^Done: 3 motions \(settings changed, see below\)/, run.text);
  const notes = await page.textContent('#pair-problems');
  assert.match(notes, /DP curves over the 19 of the preset's 21 joints that every motion has; left out: (?=.*upperneck \(missing from rig_16_16_05\.bvh\))(?=.*lclavicle \(missing from rig_16_16_06\.bvh\))/, notes);
  assert.match(notes, /Log-signature curves over the 18 of the preset's 21 joints that every motion has on both sides; left out: .*rclavicle \(its mirror partner lclavicle is left out\)/, notes);
  assert.doesNotMatch(notes, /without mirror invariance/, notes);
  assert.deepEqual(await heatmapCells(page), { n: 3, failed: 0 });
  // The same as the CLI's --joints available, DP and (mirror-invariant) log-signature.
  writeFileSync(join(dir, 'rig.tsv'), ['label\tamc\tasf', ...files.map((f) => `clip\t${f}\t-`)].join('\n') + '\n');
  for (const method of ['dp', 'logsig']) {
    if (method === 'logsig') await page.click('.tabs [data-matrix=sig]');
    const csv = await exportedMatrix(page);
    const native = execFileSync(cli, ['distances', '--manifest', join(dir, 'rig.tsv'), '--method', method, '--joints', 'available', '--quiet'], { encoding: 'utf8' })
      .trim().split('\n').map((l) => l.split(','));
    let worst = 0;
    for (let i = 1; i < csv.length; ++i)
      for (let j = 1; j < csv.length; ++j) worst = Math.max(worst, Math.abs(Number(csv[i][j]) - Number(native[i][j])));
    assert.ok(worst <= 1e-6, `demo and CLI --method ${method} --joints available differ by ${worst}`);
  }
  assert.deepEqual(errors, []);
  await context.close();
});
