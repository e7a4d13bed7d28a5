// The teaching page says only what it computes: its numbers (d_S*, d_P, the two log-signature
// distances) equal the library's for the settings in its URL, recomputed here in Node with the
// options the page's text states (squared energy, lambda = 0, Euclidean product SRVT); the depth
// drawn is the depth used (out-of-range input is refused, not clamped); the URL carries the state;
// canvases are drawn at the device pixel ratio; deviations from the thesis are marked; print
// layout hides the controls; the grid and the Lyndon inputs work from the keyboard.
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import { after, before, test } from 'node:test';

import { createLieshape } from '../../dist/index.js';
import { canvasInk, longTaskLimitMs, longTasksBetween, openPage, screenshot, startApp } from './support.mjs';

let app;
let ls;
before(async () => {
  app = await startApp();
  ls = await createLieshape();
});
after(async () => app?.close());

const DP = { energy: 'squared', lambda: 0, rotationWeight: 1, normalization: 'product', exact: true };
const close = (a, b, what) => assert.ok(Math.abs(a - b) <= 1e-12 * Math.max(1, Math.abs(b)), `${what}: page ${a}, library ${b}`);
const coprimeSteps = (m) => {
  const g = (a, b) => (b ? g(b, a % b) : a);
  let n = 0;
  for (let i = 1; i <= m; ++i) for (let j = 1; j <= m; ++j) if (g(i, j) === 1) ++n;
  return n;
};

test('teaching page: its numbers are the library’s, state in the URL, no silent clamping, projector and print ready', async () => {
  const context = await app.browser.newContext({ viewport: { width: 1300, height: 1000 }, deviceScaleFactor: 2 });
  const page = await context.newPage();
  const errors = [];
  page.on('pageerror', (e) => errors.push(e.message));
  page.on('console', (m) => m.type() === 'error' && errors.push(m.text()));
  await page.goto(new URL('teaching.html#group=SE3&shape=3&seed=7&samples=60&depth=5', app.url).href);
  const ready = () => page.waitForFunction(() => document.querySelector('#synthetic-section')?.parentElement?.dataset.ready === 'true', null, { timeout: 120_000 });
  await ready();
  await page.waitForFunction(() => document.querySelector('#dp-grid')?.dataset.depth === '5', null, { timeout: 60_000 });

  // The URL's settings are the page's.
  assert.equal(await page.inputValue('#syn-group'), 'SE3');
  assert.equal(await page.inputValue('#syn-samples'), '60');
  assert.equal(await page.inputValue('#syn-depth'), '5');

  // The page's numbers = the library's for the options its text states.
  const text = await page.textContent('#dp-section');
  assert.match(text, /energy “squared”/);
  assert.match(text, /λ = 0/);
  assert.match(text, /Euclidean inner product/);
  const data = await page.evaluate(() => ({ ...document.querySelector('#synthetic-section').parentElement.dataset }));
  const eq = ls.syntheticCurve('SE3', 1, 3, { samples: 61 });
  const warped = ls.syntheticCurve('SE3', 1, 3, { samples: 61, warpSeed: 7 });
  const r = ls.align(warped, eq, { depth: 5, ...DP });
  close(Number(data.dS), r.distance, 'd_S*');
  close(Number(data.dP), r.unalignedDistance, 'd_P');
  const sig = (input) => ls.featureDistanceMatrix([ls.logSignature(eq, { level: 3, input }), ls.logSignature(warped, { level: 3, input })])[1];
  close(Number(data.sigIncrements), sig('increments'), 'd_sig* (increments)');
  close(Number(data.sigPoints), sig('thesis'), 'd_sig* (points)');
  // The claims in the text hold for these numbers: d_S* << d_P; the increments' log-signature is
  // (nearly) parameterisation-independent, the points' is not.
  assert.ok(r.distance * 3 < r.unalignedDistance, `${r.distance} vs ${r.unalignedDistance}`);
  assert.ok(sig('increments') * 10 < sig('thesis'), `${sig('increments')} vs ${sig('thesis')}`);
  const claims = await page.textContent('#syn-claims');
  assert.ok(claims.includes(`d_S* = ${r.distance.toPrecision(3)}`), claims);
  assert.ok(claims.includes(`${(r.unalignedDistance / r.distance).toPrecision(3)} times smaller`), claims);

  // The corner node's neighbourhood at the depth used (3.30 with <=).
  assert.equal(Number(await page.getAttribute('#dp-grid', 'data-neighbours')), coprimeSteps(5));
  // Out-of-range depth: refused with a message, nothing recomputed, nothing clamped.
  await page.fill('#syn-depth', '13');
  await page.dispatchEvent('#syn-depth', 'change');
  await page.waitForFunction(() => /search depth m must be a whole number from 1 to 12/.test(document.querySelector('#syn-status').textContent));
  assert.equal(await page.getAttribute('#syn-depth', 'aria-invalid'), 'true');
  assert.equal(await page.getAttribute('#dp-grid', 'data-depth'), '5');
  // A valid depth recomputes, and the URL follows.
  await page.fill('#syn-depth', '3');
  await page.dispatchEvent('#syn-depth', 'change');
  await page.waitForFunction(() => document.querySelector('#dp-grid').dataset.depth === '3', null, { timeout: 60_000 });
  assert.match(page.url(), /depth=3/);
  assert.equal(Number(await page.getAttribute('#dp-grid', 'data-neighbours')), coprimeSteps(3));
  close(Number(await page.evaluate(() => document.querySelector('#synthetic-section').parentElement.dataset.dS)), ls.align(warped, eq, { depth: 3, ...DP }).distance, 'd_S* at depth 3');

  // Keyboard on the grid.
  await page.locator('#dp-grid').focus();
  await page.keyboard.press('ArrowLeft');
  assert.match(await page.textContent('#dp-note'), /^Node \(59, 60\): \|N\(i, j\)\| = \d+ predecessors at depth m = 3/);
  assert.match(await page.getAttribute('#dp-grid', 'aria-label'), /Node \(59, 60\)/);

  // Projector: backing store at the device pixel ratio.
  for (const id of ['#dp-grid', '#phi-hat', '#syn-curve']) {
    const { w, css, dpr } = await page.$eval(id, (c) => ({ w: c.width, css: c.clientWidth, dpr: c.dataset.dpr }));
    assert.equal(dpr, '2', id);
    assert.ok(Math.abs(w - 2 * css) <= 2, `${id}: ${w} px backing for ${css} CSS px`);
  }
  // Projector: text, captions and table cells at >= 16 px.
  const smallest = await page.$$eval('article.teach td, article.teach th, article.teach figcaption, article.teach .summary, article.teach p', (els) =>
    Math.min(...els.filter((e) => e.textContent.trim() !== '').map((e) => parseFloat(getComputedStyle(e).fontSize))),
  );
  assert.ok(smallest >= 16, `smallest teaching text ${smallest} px`);
  // Deviations from the thesis are marked.
  const notes = await page.$$eval('.deviation', (n) => n.map((x) => x.textContent));
  assert.ok(notes.some((t) => /\(3\.30\)/.test(t) && /≤/.test(t)), notes.join(' | '));
  assert.ok(notes.some((t) => /sum-of-norms/.test(t) && /Frobenius/.test(t)), notes.join(' | '));

  // Lyndon inputs: out of range is refused with a message.
  await page.fill('#lyndon-d', '9');
  await page.dispatchEvent('#lyndon-d', 'change');
  await page.waitForFunction(() => /letters d must be a whole number from 1 to 6/.test(document.querySelector('#lyndon-section').textContent));

  // Print: no controls.
  await page.emulateMedia({ media: 'print' });
  assert.equal(await page.$eval('#dp-section .controls', (c) => getComputedStyle(c).display), 'none');
  await page.emulateMedia({ media: 'screen' });
  await screenshot(page, 'teaching-truth');
  assert.deepEqual(errors, []);
  await context.close();
});

test('teaching page: chapter 3 experiments (Fig. 3.14-3.18) run live, equal the library, and can be cancelled', async () => {
  const context = await app.browser.newContext({ viewport: { width: 1300, height: 1000 } });
  const page = await context.newPage();
  const errors = [];
  page.on('pageerror', (e) => errors.push(e.message));
  await page.goto(new URL('teaching.html', app.url).href);
  await page.waitForSelector('#exp-run-depth');
  // Waits for the progress line to match; a timeout reports what it said.
  const progress = async (re) => {
    try {
      await page.waitForFunction((src) => new RegExp(src).test(document.querySelector('#exp-progress').textContent), re.source, { timeout: 300_000 });
    } catch (e) {
      throw new Error(`${e.message}; progress: ${await page.textContent('#exp-progress')}`);
    }
  };
  await page.selectOption('#exp-group', 'SO3');
  await page.selectOption('#exp-samples', '25');
  // Cancel stops a run and says so.
  await page.click('#exp-run-depth');
  await page.click('#exp-cancel');
  await progress(/Cancelled|done/);
  // A full depth run: 3 x 3 curve pairs x 6 depths; cells equal the library's d_S*.
  await page.click('#exp-run-depth');
  await progress(/d_S\* against depth: done/);
  const cells = await page.$$eval('#exp-depth-table tbody tr', (rows) => rows.slice(0, 9).map((r) => [...r.querySelectorAll('td')].map((td) => Number(td.dataset.value))));
  assert.equal(cells.length, 9);
  const DEPTHS = [1, 2, 4, 6, 8, 10];
  for (const [row, [i, j]] of [[0, [1, 1]], [5, [2, 3]], [8, [3, 3]]]) {
    const eq = ls.syntheticCurve('SO3', 1, i, { samples: 25 });
    const w = ls.syntheticCurve('SO3', 1, i, { samples: 25, warpSeed: j });
    DEPTHS.forEach((m, k) => close(cells[row][k], ls.align(w, eq, { depth: m, ...DP }).distance, `d_S*(c_${i}^eq, c_${i}^${j}) at depth ${m}`));
  }
  // Perturbation: d_P* and d_S* at depth 10 for c^eps, as the library computes them.
  await page.click('#exp-run-perturb');
  await progress(/perturbation: done/);
  const first = await page.$$eval('#exp-perturb-table tbody tr', (rows) => [...rows[0].querySelectorAll('td[data-value]')].map((td) => Number(td.dataset.value)));
  const grid = Float64Array.from({ length: 25 }, (_, k) => k / 24);
  const pert = ls.syntheticCurveAt('SO3', 1, 1, ls.perturbedTimes(grid, 3e-3, 1));
  const r = ls.align(pert, ls.syntheticCurve('SO3', 1, 1, { samples: 25 }), { depth: 10, ...DP });
  close(first[0], r.unalignedDistance, 'd_P*(c^eq, c^eps), eps = 3e-3');
  close(first[1], r.distance, 'd_S*(c^eq, c^eps), eps = 3e-3');
  // At the page's default 100 points the largest eps is 1e-3 (3e-3 made the times non-increasing).
  await page.selectOption('#exp-samples', '100');
  await page.click('#exp-run-perturb');
  await page.waitForFunction(() => document.querySelector('#exp-perturb-table').dataset.samples === '100', null, { timeout: 120_000 });
  await progress(/perturbation: done/);
  const eps100 = await page.$$eval('#exp-perturb-table tbody tr', (rows) => rows.slice(0, 5).map((r) => r.querySelector('td:nth-child(2)')?.textContent));
  assert.equal(await page.getAttribute('#exp-perturb-table', 'data-samples'), '100');
  assert.equal(eps100[0], '1e-3', `eps column: ${eps100}`);
  await page.selectOption('#exp-samples', '25');
  // DP against geodesic interpolation (3.4): both estimates of phi_j as the library computes them.
  await page.click('#exp-run-geodesic');
  await progress(/DP vs geodesic interpolation: done/);
  const geo = await page.$$eval('#exp-geodesic-table tbody tr', (rows) => rows.map((r) => [...r.querySelectorAll('td[data-value]')].map((td) => Number(td.dataset.value))));
  assert.equal(geo.length, 9);
  for (const [row, [i, j]] of [[0, [1, 1]], [7, [3, 2]]]) {
    const eq = ls.syntheticCurve('SO3', 1, i, { samples: 25 });
    const w = ls.syntheticCurve('SO3', 1, i, { samples: 25, warpSeed: j });
    const truth = ls.sineDiffeomorphism(j, w.grid).values;
    const err = (phi) => phi.reduce((m, v, k) => Math.max(m, Math.abs(v - truth[k])), 0);
    const g = ls.alignGeodesic(eq, w);
    close(geo[row][0], err(ls.align(w, eq, { depth: 10, ...DP }).phi), `DP max |phi - phi_${j}|, shape ${i}`);
    close(geo[row][1], err(g.phi), `geodesic max |phi - phi_${j}|, shape ${i}`);
    close(geo[row][2], g.cost, `C(phi) (3.44), shape ${i}, warp ${j}`);
    // Both methods recover the warp (Fig. 3.19): within a few grid spacings.
    assert.ok(geo[row][0] < 0.1 && geo[row][1] < 0.1, JSON.stringify(geo[row]));
  }
  assert.match(await page.getAttribute('#exp-geodesic-plot', 'aria-label'), /worst max/);
  assert.deepEqual(errors, []);
  await context.close();
});

test('teaching page: the DP stepped through node by node shows the core’s own candidates, minimum and backtrack', async () => {
  const { page, context, errors } = await openPage(app, 'teaching.html#steps-n=4&steps-m=2');
  const steps = () => page.evaluate(() => ({ ...document.querySelector('#steps-section').parentElement.dataset }));
  await page.waitForFunction(() => document.querySelector('#steps-section')?.parentElement?.dataset.stepsReady === 'true', null, { timeout: 120_000 });
  assert.equal(await page.inputValue('#steps-n'), '4');
  assert.equal(await page.inputValue('#steps-m'), '2');
  // The library's trace of the same pair (c_1^eq o phi_2 against c_1^eq, 5 samples, depth 2).
  const eq = ls.syntheticCurve('SO3', 1, 1, { samples: 5 });
  const warped = ls.syntheticCurve('SO3', 1, 1, { samples: 5, warpSeed: 2 });
  const t = ls.traceDp(warped, eq, { depth: 2, ...DP });
  assert.equal(t.energy, ls.align(warped, eq, { depth: 2, ...DP }).energy);
  const node = (i, j) => i * (t.n2 + 1) + j;
  let s = await steps();
  assert.equal(s.stepsNode, '1,1');
  assert.equal(s.stepsShown, '0');
  // Node (1, 1) has one candidate, (0, 0); node (1, 2) has (0, 1) (unreachable) and (0, 0).
  await page.click('#steps-next');
  s = await steps();
  assert.equal(s.stepsShown, '1');
  const edge = Number(await page.getAttribute('#steps-table tbody tr td:nth-child(4)', 'data-value'));
  assert.equal(edge, t.edge[t.offsets[node(1, 1)]]);
  assert.equal(Number(s.stepsRunningMin), t.value[node(1, 1)]);
  await page.click('#steps-next');  // on to (1, 2), its first candidate
  await page.click('#steps-next');
  s = await steps();
  assert.equal(s.stepsNode, '1,2');
  const rows = await page.$$eval('#steps-table tbody tr', (r) => r.map((x) => [...x.querySelectorAll('td')].map((td) => td.textContent)));
  assert.equal(rows.length, t.offsets[node(1, 2) + 1] - t.offsets[node(1, 2)]);
  assert.ok(rows.some((r) => /unreachable/.test(r[2])), JSON.stringify(rows));
  assert.equal(Number(s.stepsRunningMin), t.value[node(1, 2)]);
  // Finish a node, step back, then fill the table: A(N, N) is the DP energy.
  await page.click('#steps-node');
  assert.equal((await steps()).stepsNode, '1,3');
  await page.click('#steps-prev');
  s = await steps();
  assert.equal(s.stepsNode, '1,3');
  assert.equal(Number(s.stepsShown), t.offsets[node(1, 3) + 1] - t.offsets[node(1, 3)] - 1);
  await page.click('#steps-fill');
  s = await steps();
  assert.equal(s.stepsNode, 'done');
  assert.equal(Number(s.stepsEnergy), t.energy);
  assert.match(await page.textContent('#steps-status'), /Table full: A\(4, 4\) = /);
  // Backtrack: one click per path step, then the button is disabled.
  const pathSteps = t.path.length / 2 - 1;
  for (let k = 0; k < pathSteps; ++k) await page.click('#steps-back');
  assert.equal(Number((await steps()).stepsBack), pathSteps + 1);
  assert.ok(await page.isDisabled('#steps-back'));
  assert.match(await page.textContent('#steps-status'), new RegExp(`Backtrack done: the optimal path has ${pathSteps} steps`));
  // Keyboard: the buttons work from the keyboard.
  await page.focus('#steps-reset');
  await page.keyboard.press('Enter');
  s = await steps();
  assert.equal(s.stepsFilled, '0');
  assert.equal(s.stepsBack, '0');
  // Another depth recomputes, the URL follows; out of range is refused, not clamped.
  await page.fill('#steps-m', '3');
  await page.dispatchEvent('#steps-m', 'change');
  await page.waitForFunction((e) => document.querySelector('#steps-section').parentElement.dataset.stepsEnergy === e, String(ls.traceDp(warped, eq, { depth: 3, ...DP }).energy), { timeout: 60_000 });
  assert.match(page.url(), /steps-m=3/);
  // The status names the depth the table was recorded at, not a value typed but not yet applied
  // (it said "at depth m = 5" of the m = 3 table).
  await page.fill('#steps-m', '5');
  await page.evaluate(() => document.querySelector('#steps-reset').click());  // no blur: no change event
  assert.match(await page.textContent('#steps-status'), /^Node \(1, 1\), 1 of 16: \|N\(i, j\)\| = 1 candidate at depth m = 3\./);
  await page.fill('#steps-m', '3');
  await page.fill('#steps-n', '13');
  await page.dispatchEvent('#steps-n', 'change');
  await page.waitForFunction(() => /segments N must be a whole number from 2 to 12/.test(document.querySelector('#steps-status').textContent));
  assert.equal(await page.getAttribute('#steps-n', 'aria-invalid'), 'true');
  // The refused value leaves nothing to step: the old table's buttons are off.
  for (const id of ['#steps-fill', '#steps-next', '#steps-node', '#steps-back', '#steps-prev'])
    assert.ok(await page.isDisabled(id), `${id} is disabled while N is refused`);
  await screenshot(page, 'teaching-dp-steps');
  assert.deepEqual(errors, []);
  await context.close();
});

test('teaching page: a path’s signature to its Lyndon coordinates step by step, with the Lévy area', async () => {
  const { page, context, errors } = await openPage(app, 'teaching.html#sig-level=3&sig-points=0+0%3B2+0%3B2+1%3B0+2');
  const data = () => page.evaluate(() => ({ ...document.querySelector('#signature-section').parentElement.dataset }));
  await page.waitForFunction(() => document.querySelector('#signature-section')?.parentElement?.dataset.sigReady === 'true', null, { timeout: 120_000 });
  const pts = [0, 0, 2, 0, 2, 1, 0, 2];
  const s = ls.signatureSteps(pts, { dim: 2, level: 3 });
  assert.equal(await page.inputValue('#sig-points'), '0 0\n2 0\n2 1\n0 2');
  // Steps appear one at a time; each table holds the library's numbers.
  assert.equal(await page.isVisible('#sig-stage-1'), false);
  await page.click('#sig-next');
  assert.equal(await page.isVisible('#sig-stage-1'), true);
  assert.equal(await page.isVisible('#sig-stage-2'), false);
  const values = (sel) => page.$$eval(`${sel} tbody tr`, (rows) => rows.map((r) => [...r.querySelectorAll('td[data-value]')].map((td) => Number(td.dataset.value))));
  assert.deepEqual((await values('#sig-increments')).flat(), Array.from(s.increments));
  await page.click('#sig-next');
  await page.click('#sig-next');
  assert.deepEqual((await values('#sig-partial')).at(-1), Array.from(s.partial.at(-1)));
  assert.deepEqual(await values('#sig-segments'), s.segments.map((t) => Array.from(t)));
  await page.click('#sig-prev');
  assert.equal(await page.isVisible('#sig-stage-3'), false);
  await page.click('#sig-all');
  assert.equal((await data()).sigShown, '5');
  assert.deepEqual((await values('#sig-log'))[0], Array.from(s.log));
  const lyndon = (await values('#sig-lyndon')).flat();
  assert.deepEqual(lyndon, Array.from(ls.pathLogSignature(pts, { dim: 2, level: 3 })));
  // The Lévy area: the [1,2] coordinate, half the shoelace area of the path closed by its chord.
  let shoelace = 0;
  for (let k = 0; k < 4; ++k) shoelace += pts[2 * k] * pts[2 * ((k + 1) % 4) + 1] - pts[2 * ((k + 1) % 4)] * pts[2 * k + 1];
  assert.ok(Math.abs(Number((await data()).sigArea) - shoelace / 2) < 1e-14, `${(await data()).sigArea} vs ${shoelace / 2}`);
  assert.match(await page.getAttribute('#sig-path', 'aria-label'), /Lévy area 3\.000/);
  // Level 2 from the keyboard; a bad line is refused by number.
  await page.focus('#sig-level');
  await page.selectOption('#sig-level', '2');
  await page.waitForFunction(() => document.querySelector('#signature-section').parentElement.dataset.sigShown === '0');
  assert.match(page.url(), /sig-level=2/);
  await page.fill('#sig-points', '0 0\n1 x\n2 2');
  await page.click('#sig-apply');
  await page.waitForFunction(() => /points, line 2: expected two numbers/.test(document.querySelector('#sig-status').textContent));
  assert.equal(await page.getAttribute('#sig-points', 'aria-invalid'), 'true');
  assert.deepEqual(errors, []);
  await context.close();
});

test('teaching page: exercises are checked against answers the library computes, and the seed in the URL fixes them', async () => {
  const { page, context, errors } = await openPage(app, 'about:blank');
  const open = async (seed) => {
    // A fresh load each time (a goto that changes only the fragment would not reload).
    await page.goto('about:blank');
    await page.goto(new URL(`teaching.html#ex-seed=${seed}`, app.url).href);
    await page.waitForFunction(() => document.querySelector('#exercises-section')?.parentElement?.dataset.exReady === 'true', null, { timeout: 120_000 });
    return page.$$eval('#ex-list > li', (li) => Object.fromEntries(li.map((x) => [x.id, x.dataset.prompt])));
  };
  const prompts = await open(7);
  assert.equal(Object.keys(prompts).length, 6);
  // Answers from the library (and the formulas), from the numbers in each prompt.
  const ints = (t) => [...t.matchAll(/-?\d+/g)].map((m) => Number(m[0]));
  const answers = {};
  {
    const m = Number(/depth m = (\d+)/.exec(prompts['ex-neighbours'])[1]);
    answers['ex-neighbours'] = String(coprimeSteps(m));
    const [, n, L] = [null, Number(/SO\(3\)\^(\d+)/.exec(prompts['ex-witt'])[1]), Number(/level-(\d+)/.exec(prompts['ex-witt'])[1])];
    answers['ex-witt'] = String(ls.wittDimension(3 * n, L).total);
    const [, , ax, ay, px, py] = ints(prompts['ex-levy']);
    answers['ex-levy'] = String(0.5 * (ax * (py - ay) - (px - ax) * ay));
    const [u, v] = ints(/Δ = \((-?\d+), (-?\d+)\)/.exec(prompts['ex-segment'])[0]);
    answers['ex-segment'] = String((u * v) / 2);
    const word = /w = (\d+)/.exec(prompts['ex-bracket'])[1];
    const w = ls.lyndonWords(2, 4);
    answers['ex-bracket'] = w.labels[w.words.findIndex((x) => Array.from(x).join('') === word)].replace(/,/g, ', ');
    answers['ex-self'] = '0';
  }
  // A wrong answer first, then the right one.
  await page.fill('#ex-witt-answer', String(Number(answers['ex-witt']) + 1));
  await page.click('#ex-witt-check');
  await page.waitForFunction(() => document.querySelector('#ex-witt-feedback').dataset.correct === 'false');
  assert.match(await page.textContent('#ex-witt-feedback'), /Not quite/);
  // Every wrong answer gets a hint of its own exercise (it said only "Not quite — try again.").
  const hints = new Set();
  for (const [id, a] of Object.entries(answers)) {
    await page.fill(`#${id}-answer`, id === 'ex-bracket' ? '[2,1]' : String(Number(a) + 1));
    await page.click(`#${id}-check`);
    await page.waitForFunction((i) => document.querySelector(`#${i}-feedback`).dataset.correct === 'false', id);
    const hint = /^Not quite — try again\. (Hint: .+)$/.exec(await page.textContent(`#${id}-feedback`));
    assert.ok(hint, `${id}: ${await page.textContent(`#${id}-feedback`)}`);
    hints.add(hint[1]);
  }
  assert.equal(hints.size, 6);
  for (const [id, a] of Object.entries(answers)) {
    await page.fill(`#${id}-answer`, a);
    await page.press(`#${id}-answer`, 'Enter');
    await page.waitForFunction((i) => document.querySelector(`#${i}-feedback`).dataset.correct !== undefined, id);
    assert.equal(await page.getAttribute(`#${id}-feedback`, 'data-correct'), 'true', `${id}: ${prompts[id]} answered ${a}: ${await page.textContent(`#${id}-feedback`)}`);
  }
  assert.match(await page.textContent('#ex-score'), /6 of 6 answered correctly/);
  // The same seed gives the same questions; the seed is in the address.
  assert.match(page.url(), /ex-seed=7/);
  assert.deepEqual(await open(7), prompts);
  const other = await open(8);
  assert.equal(Object.keys(other).length, 6);
  assert.notDeepEqual(other, prompts);
  // A bad seed is refused with a message, the exercises stay.
  await page.fill('#ex-seed', '-3');
  await page.dispatchEvent('#ex-seed', 'change');
  await page.waitForFunction(() => /seed of the numbers must be a whole number/.test(document.querySelector('#ex-score').textContent));
  assert.deepEqual(await page.$$eval('#ex-list > li', (li) => Object.fromEntries(li.map((x) => [x.id, x.dataset.prompt]))), other);
  assert.deepEqual(errors, []);
  await context.close();
});

test('offline: the demo and the teaching page need nothing beyond their own origin (no CDN, fonts or trackers)', async () => {
  const context = await app.browser.newContext({ viewport: { width: 1300, height: 1000 } });
  const origin = new URL(app.url).origin;
  const blocked = [];
  await context.route('**/*', (route) => {
    const url = route.request().url();
    if (url.startsWith(origin) || url.startsWith('data:') || url.startsWith('blob:')) return route.continue();
    blocked.push(url);
    return route.abort('internetdisconnected');
  });
  const page = await context.newPage();
  const errors = [];
  page.on('pageerror', (e) => errors.push(e.message));
  page.on('requestfailed', (r) => errors.push(`request failed: ${r.url()}`));
  // The demo on its built-in samples, computed to the end.
  await page.goto(new URL('index.html', app.url).href);
  await page.waitForFunction(() => document.querySelectorAll('#motion-table tbody td.status-ok').length >= 12, null, { timeout: 120_000 });
  await page.click('#compute');
  await page.waitForFunction(() => /^Done/.test(document.querySelector('#progress-text').textContent), null, { timeout: 300_000 });
  // The teaching page: every section ready.
  await page.goto(new URL('teaching.html', app.url).href);
  await page.waitForFunction(() => {
    const ds = (id) => document.querySelector(id)?.parentElement?.dataset ?? {};
    return ds('#synthetic-section').ready === 'true' && ds('#steps-section').stepsReady === 'true' && ds('#signature-section').sigReady === 'true' && ds('#exercises-section').exReady === 'true';
  }, null, { timeout: 120_000 });
  assert.deepEqual(blocked, []);
  assert.deepEqual(errors, []);
  await context.close();
});

test('teaching page: curves in 3-D (moving frames, rigid bodies, SRVT arrows) follow the time slider with the library’s numbers', async () => {
  const { page, context, errors } = await openPage(app, 'teaching.html#f3-group=SE3x3');
  const ds = () => page.evaluate(() => ({ ...document.querySelector('#frames-section').parentElement.dataset }));
  // The 3-D view is created when its section comes into view (teaching_startup.test.mjs).
  await page.locator('#frames-section').scrollIntoViewIfNeeded();
  await page.waitForFunction(() => document.querySelector('#frames-section')?.parentElement?.dataset.f3Group === 'SE3x3', null, { timeout: 120_000 });
  const check = async (group, factors, k) => {
    await page.$eval('#f3-time', (r, v) => { r.value = String(v); r.dispatchEvent(new Event('input')); }, k);
    const d = await ds();
    assert.equal(d.f3Sample, String(k));
    const c = ls.syntheticCurve(group, factors, 1, { samples: 101 });
    const q = ls.srvt(c, { normalization: 'product', rotationWeight: 1 }).q;
    const per = group === 'SE3' ? 6 : 3;
    const frames = JSON.parse(d.f3Frames), srvt = JSON.parse(d.f3Srvt);
    assert.equal(frames.length, factors);
    for (let f = 0; f < factors; ++f) {
      assert.deepEqual(frames[f], Array.from(c.rotations.subarray((k * factors + f) * 9, (k * factors + f) * 9 + 9)));
      const seg = Math.min(q.rows - 1, k);
      assert.deepEqual(srvt[f], Array.from(q.data.subarray(seg * q.cols + f * per, seg * q.cols + (f + 1) * per)));
    }
    assert.match(await page.getAttribute('#f3-canvas', 'aria-label'), new RegExp(`sample ${k}`));
    // eta (3.4) of factor 1 at the slider's segment, as the library computes it.
    const eta = ls.rightLogDerivative(c);
    const seg = Math.min(eta.rows - 1, k);
    assert.deepEqual(JSON.parse(d.f3Eta), Array.from(eta.data.subarray(seg * eta.cols, seg * eta.cols + per)));
    // q = eta / sqrt(|eta|) (3.8, product normalisation over all factors).
    let norm = 0;
    for (let c2 = 0; c2 < eta.cols; ++c2) norm += eta.data[seg * eta.cols + c2] ** 2;
    for (let c2 = 0; c2 < per; ++c2) assert.ok(Math.abs(srvt[0][c2] - eta.data[seg * eta.cols + c2] / Math.sqrt(Math.sqrt(norm))) < 1e-12, 'q = eta / sqrt|eta|');
  };
  await check('SE3', 3, 37);
  await check('SE3', 3, 100);
  // The canvas shows something: count non-white pixels of the WebGL drawing.
  const ink = await canvasInk(page, '#f3-canvas');
  assert.ok(ink > 2000, `only ${ink} drawn pixels`);
  // Another group from the keyboard: SO(3) single frame.
  await page.focus('#f3-group');
  await page.selectOption('#f3-group', 'SO3');
  await page.waitForFunction(() => document.querySelector('#frames-section').parentElement.dataset.f3Group === 'SO3', null, { timeout: 60_000 });
  assert.match(page.url(), /f3-group=SO3/);
  await check('SO3', 1, 12);
  // Play advances the time; pause stops it.
  await page.click('#f3-play');
  await page.waitForFunction(() => document.querySelector('#frames-section').parentElement.dataset.f3Sample !== '12', null, { timeout: 10_000 });
  await page.click('#f3-play');
  const paused = (await ds()).f3Sample;
  await page.waitForTimeout(300);
  assert.equal((await ds()).f3Sample, paused);
  // SRVT arrows can be hidden.
  await page.click('#f3-srvt');
  assert.equal(await page.isChecked('#f3-srvt'), false);
  assert.deepEqual(errors, []);
  await context.close();
});

test('teaching page: the truncation study (4.31) runs live and shows the library’s rows', async () => {
  const { page, context, errors } = await openPage(app, 'teaching.html');
  await page.waitForSelector('#trunc-run');
  await page.selectOption('#trunc-group', 'SE3');
  await page.selectOption('#trunc-input', 'increments');
  await page.selectOption('#trunc-levels', '4');
  await page.click('#trunc-run');
  await page.waitForFunction(() => document.querySelector('#truncation-section').parentElement.dataset.truncGroup === 'SE3', null, { timeout: 120_000 });
  const rows = await page.$$eval('#trunc-table tbody tr', (tr) => tr.map((r) => [...r.querySelectorAll('td[data-value]')].map((td) => Number(td.dataset.value))));
  const lib = ls.truncationStudy('SE3', 1, { input: 'increments', maxLevel: 4, samples: 100 });
  assert.equal(rows.length, 4);
  rows.forEach((r, k) => assert.deepEqual(r, [lib[k].length, lib[k].meanRawIntra, lib[k].meanRawInter, lib[k].maxIntra, lib[k].minInter, lib[k].ratio]));
  assert.match(await page.textContent('#trunc-status'), /never decrease/);
  assert.match(page.url(), /trunc-group=SE3/);
  // Products offer at most level 4.
  await page.selectOption('#trunc-group', 'SE3x3');
  assert.deepEqual(await page.$$eval('#trunc-levels option', (o) => o.map((x) => x.value)), ['1', '2', '3', '4']);
  assert.deepEqual(errors, []);
  await context.close();
});

test('teaching page: the remaining controls (shape, random warp, samples, grid click, Lyndon level, new exercises, 3-D drag) each do what they say', async () => {
  const { page, context, errors } = await openPage(app, 'teaching.html#group=SO3&shape=1&seed=2&samples=30&depth=4');
  const ds = () => page.evaluate(() => ({ ...document.querySelector('#synthetic-section').parentElement.dataset }));
  await page.waitForFunction(() => document.querySelector('#synthetic-section')?.parentElement?.dataset.ready === 'true', null, { timeout: 120_000 });
  const dSFor = (shape, seed, samples) =>
    ls.align(ls.syntheticCurve('SO3', 1, shape, { samples: samples + 1, warpSeed: seed }), ls.syntheticCurve('SO3', 1, shape, { samples: samples + 1 }), { depth: 4, ...DP }).distance;
  const waitDs = (v) => page.waitForFunction((x) => document.querySelector('#synthetic-section').parentElement.dataset.dS === x, String(v), { timeout: 60_000 });
  // Shape.
  await page.selectOption('#syn-shape', '4');
  await waitDs(dSFor(4, 2, 30));
  assert.match(page.url(), /shape=4/);
  // Samples.
  await page.fill('#syn-samples', '40');
  await page.dispatchEvent('#syn-samples', 'change');
  await waitDs(dSFor(4, 2, 40));
  // Random warp: a new seed, and the numbers for it.
  await page.click('#syn-random');
  await page.waitForFunction(() => document.querySelector('#syn-seed').value !== '2');
  const seed = Number(await page.inputValue('#syn-seed'));
  await waitDs(dSFor(4, seed, 40));
  assert.match(page.url(), new RegExp(`seed=${seed}`));
  // Two different shapes: the page's numbers are the library's for c_4^eq o phi against c_7^eq, and alignment removes only part of d_P.
  await page.selectOption('#syn-other', '7');
  const w4 = ls.syntheticCurve('SO3', 1, 4, { samples: 41, warpSeed: seed });
  const r47 = ls.align(w4, ls.syntheticCurve('SO3', 1, 7, { samples: 41 }), { depth: 4, ...DP });
  await waitDs(r47.distance);
  assert.match(page.url(), /other=7/);
  assert.ok(r47.distance > 0.3 * r47.unalignedDistance, `different shapes: d_S* ${r47.distance} vs d_P ${r47.unalignedDistance}`);
  assert.match(await page.textContent('#syn-claims'), new RegExp(`^Different shapes, c_4\\^eq ∘ φ against c_7\\^eq: d_S\\* = ${r47.distance.toPrecision(3).replace('.', '\\.')}`));
  await page.selectOption('#syn-other', 'same');
  await waitDs(dSFor(4, seed, 40));
  // A click on the DP grid selects the node under it.
  const box = await page.locator('#dp-grid').boundingBox();
  await page.locator('#dp-grid').click({ position: { x: box.width / 2, y: box.height / 2 } });
  assert.match(await page.textContent('#dp-note'), /^Node \(20, 20\)/);
  // The largest grid (N = 200) redraws per arrow key without a long task (40,000 fillRects took
  // 40-217 ms a key; the mismatch is now one image per solve).
  await page.fill('#syn-samples', '200');
  await page.dispatchEvent('#syn-samples', 'change');
  await page.waitForFunction(() => document.querySelector('#dp-grid').getAttribute('aria-label').includes('200 by 200'), null, { timeout: 60_000 });
  await page.locator('#dp-grid').focus();
  const k0 = await page.evaluate(() => performance.now());
  for (let k = 0; k < 5; ++k) await page.keyboard.press('ArrowLeft');
  await page.waitForFunction(() => /^Node \(195, 200\)/.test(document.querySelector('#dp-note').textContent));
  const k1 = await page.evaluate(() => performance.now());
  const slow = (await longTasksBetween(page, k0, k1)).filter((t) => t.duration > longTaskLimitMs);
  assert.deepEqual(slow, [], `redrawing the 200 x 200 grid: long tasks ${JSON.stringify(slow)}`);
  // Lyndon level.
  await page.fill('#lyndon-d', '3');
  await page.dispatchEvent('#lyndon-d', 'change');
  await page.fill('#lyndon-level', '2');
  await page.dispatchEvent('#lyndon-level', 'change');
  await page.waitForFunction(() => /^6 Lyndon words over 3 letters up to length 2/.test(document.querySelector('#lyndon-section .summary').textContent));
  assert.equal(await page.$$eval('#lyndon-table tbody tr', (r) => r.length), ls.wittDimension(3, 2).total);
  // New exercise numbers: another seed in the address.
  await page.waitForFunction(() => document.querySelector('#exercises-section')?.parentElement?.dataset.exReady === 'true');
  const before = await page.inputValue('#ex-seed');
  await page.click('#ex-new');
  await page.waitForFunction((b) => document.querySelector('#ex-seed').value !== b, before);
  assert.match(page.url(), new RegExp(`ex-seed=${await page.inputValue('#ex-seed')}`));
  // Dragging the 3-D view turns the camera: the drawing changes.
  await page.locator('#f3-canvas').scrollIntoViewIfNeeded();
  await page.waitForFunction(() => document.querySelector('#frames-section')?.parentElement?.dataset.f3Ready === 'true');
  const picture = () => page.$eval('#f3-canvas', (c) => c.toDataURL());
  const still = await picture();
  const v = await page.locator('#f3-canvas').boundingBox();
  await page.mouse.move(v.x + v.width / 2, v.y + v.height / 2);
  await page.mouse.down();
  await page.mouse.move(v.x + v.width / 2 + 120, v.y + v.height / 2 + 30, { steps: 6 });
  await page.mouse.up();
  assert.notEqual(await picture(), still);
  assert.deepEqual(errors, []);
  await context.close();
});

test('teaching page: figures export as PNG (at the device pixel ratio) and tables as CSV with the full values', async () => {
  const context = await app.browser.newContext({ viewport: { width: 1300, height: 1000 }, deviceScaleFactor: 2, acceptDownloads: true });
  const page = await context.newPage();
  await page.goto(new URL('teaching.html#steps-n=4&steps-m=2', app.url).href);
  await page.waitForSelector('#dp-grid-png', { timeout: 120_000 });
  const [png] = await Promise.all([page.waitForEvent('download'), page.click('#dp-grid-png')]);
  assert.equal(png.suggestedFilename(), 'lieshape-dp-grid.png');
  const bytes = readFileSync(await png.path());
  assert.deepEqual([...bytes.subarray(1, 4)].map((c) => String.fromCharCode(c)).join(''), 'PNG');
  assert.equal(bytes.readUInt32BE(16), 1040);  // 520 CSS px at DPR 2
  // The 3-D view exports too, once drawn (it is created when its section comes into view).
  await page.locator('#frames-section').scrollIntoViewIfNeeded();
  await page.waitForFunction(() => document.querySelector('#frames-section')?.parentElement?.dataset.f3Ready === 'true', null, { timeout: 120_000 });
  const [png3] = await Promise.all([page.waitForEvent('download'), page.click('#f3-canvas-png')]);
  assert.ok(readFileSync(await png3.path()).length > 5000);
  // A table: the signature's increments, full values.
  await page.click('#sig-all');
  const [csv] = await Promise.all([page.waitForEvent('download'), page.click('#sig-increments-csv')]);
  assert.equal(csv.suggestedFilename(), 'lieshape-sig-increments.csv');
  const text = readFileSync(await csv.path(), 'utf8').split('\n');
  const s = ls.signatureSteps([0, 0, 1, 0, 1, 1, 0.5, 1.5], { dim: 2, level: 3 });
  assert.equal(text[0], 'k,Δ_k (letter 1),Δ_k (letter 2)');
  assert.equal(text[3], `3,${s.increments[4]},${s.increments[5]}`);
  // The Lyndon table (inside a figure) exports as CSV.
  const [lyn] = await Promise.all([page.waitForEvent('download'), page.click('#lyndon-table-csv')]);
  const rows = readFileSync(await lyn.path(), 'utf8').trim().split('\n');
  assert.equal(rows[0], '#,word,bracketing σ(w),level');
  assert.equal(rows.length, 1 + ls.wittDimension(3, 3).total);
  await context.close();
});

test('teaching page: bad values in the URL fall back to defaults, a hand-edited fragment is read, fast input draws one table, counts are whole numbers', async () => {
  const { page, context, errors } = await openPage(app, 'about:blank');
  const ready = () => page.waitForFunction(() => document.querySelector('#synthetic-section')?.parentElement?.dataset.ready === 'true', null, { timeout: 120_000 });
  // An unknown shape, truncation level and a negative seed: the defaults, not a stuck section.
  await page.goto(new URL('teaching.html#shape=0&trunc-levels=9&ex-seed=-7', app.url).href);
  await ready();
  assert.equal(await page.inputValue('#syn-shape'), '1');
  assert.notEqual(await page.inputValue('#trunc-levels'), '');
  assert.equal(await page.inputValue('#ex-seed'), '1');
  await page.waitForFunction(() => document.querySelector('#exercises-section')?.parentElement?.dataset.exReady === 'true');
  assert.equal(await page.$$eval('#ex-list > li', (li) => li.length), 6);
  // A fragment edited in place is read (the page reloads from it).
  await page.evaluate(() => (location.hash = 'samples=40&ex-seed=9'));
  await page.waitForFunction(() => document.querySelector('#syn-samples')?.value === '40', null, { timeout: 120_000 });
  await ready();
  assert.equal(await page.inputValue('#ex-seed'), '9');
  // Two quick changes of d: one table, for the last d.
  await page.fill('#lyndon-d', '3');
  await page.fill('#lyndon-level', '3');
  await page.dispatchEvent('#lyndon-level', 'change');
  await page.fill('#lyndon-d', '4');
  await page.dispatchEvent('#lyndon-d', 'change');
  await page.waitForFunction(() => /^30 Lyndon words over 4 letters up to length 3/.test(document.querySelector('#lyndon-section .summary').textContent));
  await page.waitForTimeout(500);  // any overtaken render would have drawn by now
  assert.equal(await page.$$eval('#lyndon-table thead', (r) => r.length), 1);
  assert.equal(await page.$$eval('#lyndon-table tbody tr', (r) => r.length), ls.wittDimension(4, 3).total);
  assert.equal(await page.$$eval('#witt-table tbody tr', (r) => r.length), 4);  // d = 2, 3, 4, 69
  // A count answered with a fraction or in hex is not a count.
  await page.waitForFunction(() => document.querySelector('#exercises-section')?.parentElement?.dataset.exReady === 'true');
  const prompt = await page.getAttribute('#ex-witt', 'data-prompt');
  const n = Number(/SO\(3\)\^(\d+)/.exec(prompt)[1]), L = Number(/level-(\d+)/.exec(prompt)[1]);
  const total = ls.wittDimension(3 * n, L).total;
  for (const [answer, ok] of [[`${total}.05`, 'false'], [`0x${total.toString(16)}`, 'false'], [String(total), 'true']]) {
    await page.fill('#ex-witt-answer', answer);
    await page.click('#ex-witt-check');
    await page.waitForFunction((want) => document.querySelector('#ex-witt-feedback').dataset.correct === want, ok);
  }
  // Coordinates whose products overflow are refused, not shown as NaN.
  await page.fill('#sig-points', '0 0\n1e150 0\n1e150 1e150');
  await page.click('#sig-apply');
  await page.waitForFunction(() => /coordinates must be between/.test(document.querySelector('#sig-status').textContent));
  assert.doesNotMatch(await page.textContent('#signature-section'), /NaN/);
  assert.deepEqual(errors, []);
  await context.close();
});

test('teaching page: corrected statements, URL keys read as own values, each bad URL value named and replaced by its default, Lie-element zeros shown as 0, fractions accepted', async () => {
  const { page, context, errors } = await openPage(app, 'about:blank');
  // Inherited member names, out-of-range and unreadable values, and a path at the page's coordinate limit.
  const hash = new URLSearchParams({
    'trunc-group': 'toString', 'f3-group': '__proto__', 'sig-level': 'constructor', depth: '0', samples: 'abc', 'steps-n': '20',
    'sig-points': '0 0;1e6 0;1e6 1e6',
  }).toString();
  await page.goto(new URL(`teaching.html#${hash}`, app.url).href);
  await page.waitForFunction(() => document.querySelector('#synthetic-section')?.parentElement?.dataset.ready === 'true', null, { timeout: 120_000 });
  await page.waitForFunction(() => document.querySelector('#steps-status')?.closest('[data-steps-ready]') && document.querySelector('#signature-section')?.parentElement?.dataset.sigReady === 'true', null, { timeout: 120_000 });
  // Every section is built, on its defaults.
  assert.equal(await page.inputValue('#trunc-group'), 'SO3');
  assert.equal(await page.$$eval('#trunc-levels option', (o) => o.length), 5);
  assert.equal(await page.inputValue('#f3-group'), 'SO3');
  assert.equal(await page.inputValue('#sig-level'), '3');
  assert.equal(await page.inputValue('#syn-depth'), '4');
  assert.equal(await page.inputValue('#syn-samples'), '99');
  assert.equal(await page.inputValue('#steps-n'), '6');
  assert.doesNotMatch(await page.textContent('#syn-status'), /Nothing was recomputed/);
  assert.match(await page.textContent('#syn-status'), /100 samples/);
  assert.doesNotMatch(await page.textContent('#steps-status'), /Nothing was recomputed/);
  // ... and each bad value is named in a visible note.
  assert.ok(await page.isVisible('#url-notes'));
  const noted = await page.$$eval('#url-notes li', (li) => li.map((l) => l.dataset.key));
  assert.deepEqual(noted.sort(), ['depth', 'f3-group', 'samples', 'sig-level', 'steps-n', 'trunc-group']);
  assert.match(await page.textContent('#url-notes'), /depth = “0” is not a valid value; the default depth = 4 is used/);

  // Corrected statements: 3 shapes x 4 parameterisations; Table 5.2 is of 44 motions, the 35-clip
  // baseline is the thesis matrices' 0.147 / 0.796 and 0.091 / 0.510; 100 time points = 99 segments.
  const trunc = await page.textContent('#truncation-section');
  assert.match(trunc, /3 shapes, each as c\^eq and as three reparameterisations/);
  assert.doesNotMatch(trunc, /4 shapes/);
  const ch5 = await page.textContent('#chapter5-section');
  assert.match(ch5, /44 CMU motions/);
  assert.match(ch5, /0\.147 \/ 0\.796 \(DP, depth 10\) and 0\.091 \/ 0\.510 \(log-signature, level 3\)/);
  assert.doesNotMatch(ch5, /its 35 CMU clips/);
  assert.match(await page.textContent('#synthetic-section'), /the thesis uses 100 time points, N = 99/);
  // Section 3.4 of the thesis, not its equation (3.4) (η_k), is where geodesic interpolation is.
  assert.match(await page.textContent('#experiments-section'), /DP against geodesic interpolation \(thesis section 3\.4, Fig\. 3\.19–3\.22\)/);
  // (4.19) is printed with (−1)ⁿ/n, the negative of the logarithm; the page's (−1)ⁿ⁺¹/n is marked as a correction.
  const sigNotes = await page.$$eval('#signature-section .deviation[role=note]', (p) => p.map((x) => x.textContent));
  assert.ok(sigNotes.some((t) => /\(4\.19\) as printed has the factor \(−1\)ⁿ\/n/.test(t) && /\(−1\)ⁿ⁺¹\/n/.test(t)), sigNotes.join(' | '));

  // log S of (0,0) → (1e6,0) → (1e6,1e6): 111 and 222 are 0 for any Lie element (they came out as −32).
  await page.click('#sig-all');
  const logRow = await page.$$eval('#sig-log tbody td', (td) => td.map((c) => c.textContent));
  const words = await page.$$eval('#sig-log thead th', (th) => th.slice(1).map((c) => c.textContent));
  const at = (w) => logRow[words.indexOf(w)];
  for (const w of ['11', '22', '111', '222']) assert.equal(at(w), '0', `${w}: ${at(w)}`);
  assert.notEqual(at('112'), '0');
  const logValues = await page.$$eval('#sig-log tbody td', (td) => td.map((c) => Number(c.dataset.value)));
  close(logValues[words.indexOf('12')], ls.signatureSteps(Float64Array.from([0, 0, 1e6, 0, 1e6, 1e6]), { dim: 2, level: 3 }).log[4], 'log S, 12');

  // Exercises: a right value as a fraction or with trailing zeros is right; a wrong one is not; an
  // unreadable one is said to be unreadable, with the accepted formats.
  await page.waitForFunction(() => document.querySelector('#exercises-section')?.parentElement?.dataset.exReady === 'true');
  assert.match(await page.textContent('#ex-formats'), /fraction of whole numbers \(7\/2/);
  const levy = /\(0, 0\) → \((-?\d+), (-?\d+)\) → \((-?\d+), (-?\d+)\)/.exec(await page.getAttribute('#ex-levy', 'data-prompt'));
  const [ax, ay, cx, cy] = levy.slice(1).map(Number);
  const twice = ax * (cy - ay) - ay * (cx - ax);  // 2 × the Lévy area ½ (a × b)
  const witt = /SO\(3\)\^(\d+)/.exec(await page.getAttribute('#ex-witt', 'data-prompt'));
  const L = Number(/level-(\d+)/.exec(await page.getAttribute('#ex-witt', 'data-prompt'))[1]);
  const total = ls.wittDimension(3 * Number(witt[1]), L).total;
  const answer = async (id, text, want) => {
    await page.fill(`#${id}-answer`, text);
    await page.click(`#${id}-check`);
    await page.waitForFunction(([i, w]) => document.querySelector(`#${i}-feedback`).dataset.correct === w, [id, want]);
    return page.textContent(`#${id}-feedback`);
  };
  await answer('ex-levy', `${twice + 1}/2`, 'false');
  await answer('ex-levy', `${twice}/2`, 'true');
  await answer('ex-witt', `${total + 1}.0`, 'false');
  await answer('ex-witt', `${total}.0`, 'true');
  assert.match(await answer('ex-witt', 'nineteen', 'false'), /not read as a whole number.*Counts: a whole number/);
  assert.deepEqual(errors, []);
  await context.close();
});
