// Issue 16 item 5: the demo's elastic mean of a class (built-in samples, default settings):
// pick a label, compute, see progress, the iteration history, every member's warp and the PCA
// modes, play the mean beside all members in sync (the default), beside one member and beside a
// mode curve; the mean of a free selection (every included motion); Cancel stops a running mean.
import assert from 'node:assert/strict';
import { existsSync, mkdtempSync, readdirSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { after, before, test } from 'node:test';
import { describeTasks, longTaskLimitMs, openPage, requireData, screenshot, sharedDir, startApp, traceMainThread, waitForMotions } from './support.mjs';

let app;
before(async () => {
  app = await startApp();
});
after(async () => {
  await app?.close();
});

test('the mean of a label: progress, history with F decreasing from the medoid, members, modes, playback', async () => {
  const { page, context, errors } = await openPage(app, 'index.html');
  await page.waitForFunction(() => document.body.dataset.ready === 'true');
  await page.waitForFunction(() => document.querySelector('#mean-label').options.length >= 2, null, { timeout: 60_000 });
  const labels = await page.$$eval('#mean-label option', (os) => os.map((o) => o.value));
  await page.selectOption('#mean-label', labels[0]);
  // Cancel a first run, then compute.
  await page.click('#mean-run');
  await page.click('#mean-cancel');
  assert.equal(await page.textContent('#mean-status'), 'cancelled');
  assert.equal(await page.isDisabled('#mean-run'), false);
  // Every status line the page shows, recorded in the page as it is written (polling from here
  // missed them all when the mean took less than the polling interval on a quiet machine).
  await page.evaluate(() => {
    window.meanStatusSeen = [];
    new MutationObserver((records) => {
      for (const r of records) for (const n of r.addedNodes) window.meanStatusSeen.push(n.textContent);
    }).observe(document.querySelector('#mean-status'), { childList: true });
  });
  await page.click('#mean-run');
  await page.waitForFunction(() => /^mean of \d+/.test(document.querySelector('#mean-status').textContent), null, { timeout: 300_000 });
  const seen = new Set(await page.evaluate(() => window.meanStatusSeen));
  const status = await page.textContent('#mean-status');
  console.log(`# ${labels[0]}: ${status}; progress lines seen ${seen.size}`);
  const [, n, F, medoid] = /^mean of (\d+): F = (\S+) \(medoid (\S+)\)/.exec(status).map(Number);
  assert.ok(n >= 2);
  assert.ok(F <= medoid, `F ${F} above the medoid's ${medoid}`);
  assert.ok([...seen].some((s) => /medoid search: \d+\/\d+ alignments|iteration \d+: \d+\/\d+ aligned/.test(s)), [...seen].join(' | '));
  // History: F at every accepted iteration decreases.
  const history = (await page.textContent('#mean-history')).trim().split('\n');
  const fs = history.filter((l) => !/rejected/.test(l)).map((l) => Number(/F=(\S+)/.exec(l)[1]));
  for (let k = 1; k < fs.length; ++k) assert.ok(fs[k] < fs[k - 1], history.join('\n'));
  // "all members in sync" first (the default view), then each member.
  assert.equal(await page.$$eval('#mean-member option', (os) => os.length), n + 1);
  assert.equal(await page.inputValue('#mean-member'), 'all');
  const skeletons = () => page.$eval('#mean-panel canvas[data-skeletons]', (c) => Number(c.dataset.skeletons));
  await page.waitForFunction((want) => Number(document.querySelector('#mean-panel canvas[data-skeletons]')?.dataset.skeletons) === want, n + 1, { timeout: 60_000 });
  await screenshot(page, 'mean-all-members');
  const one = await page.$$eval('#mean-member option', (os) => os[1].value);
  await page.selectOption('#mean-member', one);
  await page.waitForFunction(() => Number(document.querySelector('#mean-panel canvas[data-skeletons]').dataset.skeletons) === 2, null, { timeout: 60_000 });
  const modes = await page.$$eval('#mean-mode option', (os) => os.map((o) => o.value).filter(Boolean));
  assert.ok(modes.length >= 2, `modes ${modes}`);
  await page.waitForFunction(() => /bone lengths of/.test(document.querySelector('#mean-note').textContent), null, { timeout: 60_000 });
  await screenshot(page, 'mean-member');
  await page.selectOption('#mean-mode', modes[0]);
  await page.waitForTimeout(500);
  assert.equal(await skeletons(), 2);
  await screenshot(page, 'mean-mode');

  // A free selection: every included motion, whatever its label.
  const included = await page.locator('#motion-table tbody td.status-ok').count();
  const selection = await page.$$eval('#mean-label option', (os) => os.map((o) => o.value).find((v) => v.includes('selection')));
  await page.selectOption('#mean-label', selection);
  await page.click('#mean-run');
  await page.waitForFunction(() => /^mean of \d+/.test(document.querySelector('#mean-status').textContent), null, { timeout: 300_000 });
  const all = await page.textContent('#mean-status');
  assert.match(all, new RegExp(`^mean of ${included}: `), all);
  await page.waitForFunction((want) => Number(document.querySelector('#mean-panel canvas[data-skeletons]').dataset.skeletons) === want, included + 1, { timeout: 60_000 });
  assert.deepEqual(errors, []);
  await context.close();
});

// The mean worker's result was copied to the page: with a member of 20,000 frames (its aligned
// curve alone ~30 MB) deserializing it held the main thread for 115 ms of CPU in one task.
test('the mean of a class with a 20,000-frame recording reaches the page without holding its main thread', async (t) => {
  const dir16 = join(sharedDir, 'data/cmu/subjects/16');
  if (!existsSync(join(dir16, '16.asf'))) {
    assert.ok(!requireData, `LIESHAPE_REQUIRE_DATA=1 but ${dir16} is missing`);
    t.skip(`CMU data not found at ${dir16}`);
    return;
  }
  // Subject 16's clips joined, frames renumbered, up to 20,000 frames (bench/joined_recordings.sh).
  const tmp = mkdtempSync(join(tmpdir(), 'lieshape-mean-e2e-'));
  try {
    const clips = readdirSync(dir16).filter((f) => f.endsWith('.amc')).sort();
    const header = [];
    const frames = [];
    for (let pass = 0; frames.length < 20_000; ++pass)
      for (const c of clips) {
        let frame = null;
        for (const line of readFileSync(join(dir16, c), 'utf8').split(/\r?\n/)) {
          if (/^[#:]/.test(line)) {
            if (pass === 0 && c === clips[0]) header.push(line);
          } else if (/^\d+$/.test(line.trim())) frames.push((frame = []));
          else if (frame && line.trim()) frame.push(line);
        }
      }
    const long = join(tmp, '16_long.amc');
    writeFileSync(long, `${header.join('\n')}\n${frames.slice(0, 20_000).map((f, k) => `${k + 1}\n${f.join('\n')}`).join('\n')}\n`);
    const { page, context, errors } = await openPage(app, 'index.html?empty');
    await page.waitForFunction(() => document.body.dataset.ready === 'true');
    await page.setInputFiles('#file-input', [join(dir16, '16.asf'), join(dir16, '16_05.amc'), long]);
    await waitForMotions(page, 2, 300_000);
    assert.equal(await page.textContent('#motion-table tr[data-motion="16_long.amc"] td:nth-child(7)'), '20000');
    await page.selectOption('#mean-label', '16');
    const { tasks } = await traceMainThread(page, async () => {
      await page.click('#mean-run');
      await page.waitForFunction(() => /^mean of 2:/.test(document.querySelector('#mean-status').textContent), null, { timeout: 600_000 });
      // The page then poses the mean and loads the members' skeletons.
      await page.waitForFunction(() => Number(document.querySelector('#mean-panel canvas[data-skeletons]')?.dataset.skeletons) === 3, null, { timeout: 120_000 });
    });
    const worstCpu = Math.max(0, ...tasks.map((x) => x.cpuMs));
    console.log(`# mean with a 20,000-frame member: longest main-thread task: main-thread CPU ${worstCpu} ms (limit ${longTaskLimitMs} ms); tasks > 50 ms: ${describeTasks(tasks)}`);
    assert.ok(worstCpu <= longTaskLimitMs, `main thread busy for ${worstCpu} ms in one task (limit ${longTaskLimitMs} ms); tasks > 50 ms: ${describeTasks(tasks)}`);
    assert.deepEqual(errors, []);
    await context.close();
  } finally {
    rmSync(tmp, { recursive: true, force: true });
  }
});
