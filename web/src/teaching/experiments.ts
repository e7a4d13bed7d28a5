// Section 5 of the teaching page: chapter 3's key experiments, reproduced live with the page's DP
// options (TEACHING_DP): d_S* between c_i^eq and its reparameterisations c_i^j against the search
// depth (thesis Fig. 3.14 for SO(3)/SE(3), 3.15 for the products, time per alignment Fig. 3.16),
// d_P* / d_S* between c^eq and c^eps at perturbed times against eps (Fig. 3.17-3.18), and the DP
// against geodesic-interpolation alignment (3.4, Fig. 3.19-3.22): phi-hat of both against phi_j.
// Runs call by call in the compute worker: progress is shown, Cancel stops after the current call.
import type { Curve } from 'lieshape';
import { el } from '../common/dom';
import type { ComputeClient } from '../compute/client';
import { warpPlot } from './canvas';
import { readState, urlChoice, writeState } from './url-state';
import { TEACHING_DP } from './synthetic';

export const DEPTHS = [1, 2, 4, 6, 8, 10];
/**
 * The perturbation sizes for N time points: the five largest of 3e-3, 1e-3, ..., 1e-5 up to a
 * tenth of the grid spacing, so the perturbed times s_k + eps z_k stay increasing (a gap of ten
 * standard deviations; 3e-3 at 100 points failed, the core's own study starts at 1e-3).
 */
export function epsilons(samples: number): number[] {
  const all = [3e-3, 1e-3, 3e-4, 1e-4, 3e-5, 1e-5];
  return all.filter((e) => e <= 0.1 / (samples - 1)).slice(0, 5);
}

interface Setting {
  group: 'SO3' | 'SE3';
  factors: number;
  label: string;
}

const SETTINGS: Record<string, Setting> = {
  SO3: { group: 'SO3', factors: 1, label: 'SO(3)' },
  SE3: { group: 'SE3', factors: 1, label: 'SE(3)' },
  SO3x3: { group: 'SO3', factors: 3, label: 'SO(3)³' },
  SE3x3: { group: 'SE3', factors: 3, label: 'SE(3)³' },
};
const SAMPLES = ['25', '50', '100'];

export async function mountExperiments(root: HTMLElement, client: ComputeClient): Promise<void> {
  const group = el(
    'select',
    { id: 'exp-group' },
    el('option', { value: 'SO3', text: 'SO(3) (Fig. 3.14a)' }),
    el('option', { value: 'SE3', text: 'SE(3) (Fig. 3.14b)' }),
    el('option', { value: 'SO3x3', text: 'SO(3)³ (Fig. 3.15a)' }),
    el('option', { value: 'SE3x3', text: 'SE(3)³ (Fig. 3.15b)' }),
  );
  const samples = el('select', { id: 'exp-samples' }, ...SAMPLES.map((n) => el('option', { value: n, text: `${n} time points` })));
  const initial = readState();
  group.value = urlChoice(initial, 'exp-group', Object.keys(SETTINGS), 'SO3');
  samples.value = urlChoice(initial, 'exp-samples', SAMPLES, '100');
  for (const s of [group, samples]) s.addEventListener('change', () => writeState({ 'exp-group': group.value, 'exp-samples': samples.value }));
  const runDepth = el('button', { type: 'button', id: 'exp-run-depth', text: 'Run d_S* against depth' });
  const runPerturb = el('button', { type: 'button', id: 'exp-run-perturb', text: 'Run perturbation' });
  const runGeodesic = el('button', { type: 'button', id: 'exp-run-geodesic', text: 'Run DP vs geodesic interpolation (3.4)' });
  const geodesicTable = el('table', { class: 'teach-table', id: 'exp-geodesic-table' });
  const geodesicPlot = el('canvas', { id: 'exp-geodesic-plot', role: 'img', 'aria-label': 'phi_j and its estimates by the DP and by geodesic interpolation' });
  const cancel = el('button', { type: 'button', id: 'exp-cancel', text: 'Cancel', disabled: true });
  const progress = el('p', { class: 'summary', 'aria-live': 'polite', id: 'exp-progress' });
  const depthTable = el('table', { class: 'teach-table', id: 'exp-depth-table' });
  const perturbTable = el('table', { class: 'teach-table', id: 'exp-perturb-table' });
  root.append(
    el(
      'article',
      { class: 'teach', id: 'experiments-section' },
      el('h2', { text: '7. Chapter 3’s experiments, live (Fig. 3.14–3.22)' }),
      el('p', {
        text:
          'Depth (thesis Fig. 3.14, 3.15, 3.16): d_S* between c_i^eq and its reparameterisations c_i^j = c_i^eq ∘ φ_j (warp seeds j = 1, 2, 3), for i = 1, 2, 3 (products: the factors i, i+1, i+2 for i = 1, 4, 7), against the search depth m, and the mean wall time per alignment call in this browser (worker round trip included). That row is not Fig. 3.16’s growth: each call carries a fixed cost of several milliseconds in the wasm build and the worker, which hides the O(N² m²) term at these sizes (the native CLI measured 0.07 ms at m = 1 and 1.1 ms at m = 10 on 100 points, in one run). Perturbation (Fig. 3.17, 3.18): c^ε is the curve solved at the perturbed times s_k + ε z_k (z_k ~ N(0, 1), seed 1, 3.3.4; ε from the largest of 3·10⁻³, 10⁻³, … up to a tenth of the grid spacing (3·10⁻³ at 25 points, 10⁻³ at 100) down by a factor of 100, so the times stay increasing); the table gives d_P* (unaligned) and d_S* at depth 10 and the observed order log(d(ε₁)/d(ε₂))/log(ε₁/ε₂) between neighbouring ε (the thesis finds order about 1 for d_P*). Same DP options as above: squared energy, λ = 0, Euclidean product SRVT.',
      }),
      el('p', {
        text:
          'DP against geodesic interpolation (thesis section 3.4, Fig. 3.19–3.22): the second method needs no SRVT; it minimises C(φ) = Σ_k ‖log(g(φ(s_k))⁻¹ h(s_k))‖²_F (3.44–3.45) over increasing piecewise-linear φ with 20 pieces. The thesis uses SLSQP from several random starts; this page uses Levenberg–Marquardt on an increasing parameterisation of φ with 4 seeded starts (a deviation in the optimiser, not in the objective). For g = c_i^eq and h = c_i^j both methods estimate φ_j; the table gives max |φ̂ − φ_j| on the grid and the wall time of each, and the plot shows φ_j (solid), the DP’s φ̂ (dashed) and geodesic interpolation’s (dotted) for the three warps of the first shape.',
      }),
      el('div', { class: 'controls' }, el('label', {}, 'group', group), el('label', {}, 'samples', samples), runDepth, runPerturb, runGeodesic, cancel),
      progress,
      el('div', { class: 'figures' }, el('figure', {}, el('figcaption', { text: 'd_S*(c_i^eq, c_i^j) against depth m; last row: mean ms per align call, dominated by a fixed per-call cost (see text)' }), depthTable), el('figure', {}, el('figcaption', { text: 'perturbation: d_P*, d_S* (depth 10) and observed orders' }), perturbTable)),
      el('div', { class: 'figures' }, el('figure', {}, el('figcaption', { text: 'φ̂ of the DP (depth 10) and of geodesic interpolation against φ_j' }), geodesicTable), el('figure', {}, el('figcaption', { text: 'φ_j (solid), DP (dashed), geodesic interpolation (dotted); colour: warp j; identity: grey dashed' }), geodesicPlot)),
    ),
  );

  let cancelled = false;
  const busy = (on: boolean) => {
    for (const b of [runDepth, runPerturb, runGeodesic, group, samples]) b.disabled = on;
    cancel.disabled = !on;
    root.dataset['running'] = String(on);
  };
  cancel.addEventListener('click', () => (cancelled = true));
  const setting = () => SETTINGS[group.value]!;
  // A table states the group and time points it was computed for (the controls may have moved on
  // since); its CSV's file name too (export.ts).
  const label = (table: HTMLTableElement, N: number) => {
    table.prepend(el('caption', { text: `${setting().label}, ${N} time points` }));
    table.dataset['group'] = group.value;
    table.dataset['samples'] = String(N);
    table.dataset['exportSuffix'] = `${group.value}-${N}`;
  };
  const firsts = () => (setting().factors === 3 ? [1, 4, 7] : [1, 2, 3]);

  const depthRun = async () => {
    const { group: g, factors } = setting();
    const N = Number(samples.value);
    const is = firsts();
    const rows: { label: string; values: number[] }[] = [];
    const times = DEPTHS.map(() => 0);
    const total = is.length * 3 * DEPTHS.length;
    let done = 0;
    for (const i of is) {
      const eq = await client.call<Curve>('syntheticCurve', [g, factors, i, N, null]);
      for (const j of [1, 2, 3]) {
        const warped = await client.call<Curve>('syntheticCurve', [g, factors, i, N, j]);
        const values: number[] = [];
        for (const [d, m] of DEPTHS.entries()) {
          if (cancelled) return false;
          const t0 = performance.now();
          const r = await client.call<{ distance: number }>('align', [warped, eq, { depth: m, ...TEACHING_DP }]);
          times[d] = times[d]! + performance.now() - t0;
          values.push(r.distance);
          progress.textContent = `d_S* against depth: ${++done} of ${total} alignments…`;
        }
        rows.push({ label: `i = ${i}, j = ${j}`, values });
      }
    }
    depthTable.replaceChildren(
      el('thead', {}, el('tr', {}, el('th', { text: 'curves \\ m' }), ...DEPTHS.map((m) => el('th', { text: String(m) })))),
      el(
        'tbody',
        {},
        ...rows.map((r) => el('tr', {}, el('th', { scope: 'row', text: r.label }), ...r.values.map((v) => el('td', { text: v.toExponential(3), 'data-value': v })))),
        el('tr', {}, el('th', { scope: 'row', text: 'ms per align call (incl. fixed per-call cost)' }), ...times.map((t) => el('td', { text: (t / rows.length).toFixed(1) }))),
      ),
    );
    label(depthTable, N);
    progress.textContent = `d_S* against depth: done (${total} alignments, ${setting().label}, ${N} time points).`;
    return true;
  };

  const perturbRun = async () => {
    const { group: g, factors } = setting();
    const N = Number(samples.value);
    const is = firsts();
    const EPSILONS = epsilons(N);
    const out: { i: number; dP: number[]; dS: number[] }[] = [];
    let done = 0;
    for (const i of is) {
      const eq = await client.call<Curve>('syntheticCurve', [g, factors, i, N, null]);
      const dP: number[] = [], dS: number[] = [];
      for (const eps of EPSILONS) {
        if (cancelled) return false;
        const pert = await client.call<Curve>('perturbedCurve', [g, factors, i, N, eps, 1]);
        const r = await client.call<{ distance: number; unalignedDistance: number }>('align', [pert, eq, { depth: 10, ...TEACHING_DP }]);
        dP.push(r.unalignedDistance);
        dS.push(r.distance);
        progress.textContent = `perturbation: ${++done} of ${is.length * EPSILONS.length} alignments…`;
      }
      out.push({ i, dP, dS });
    }
    const order = (v: number[], k: number) => Math.log(v[k]! / v[k + 1]!) / Math.log(EPSILONS[k]! / EPSILONS[k + 1]!);
    perturbTable.replaceChildren(
      el('thead', {}, el('tr', {}, el('th', { text: 'i' }), el('th', { text: 'ε' }), el('th', { text: 'd_P*' }), el('th', { text: 'd_S*' }), el('th', { text: 'order of d_P*' }))),
      el(
        'tbody',
        {},
        ...out.flatMap((r) =>
          EPSILONS.map((eps, k) =>
            el(
              'tr',
              {},
              el('th', { scope: 'row', text: k === 0 ? String(r.i) : '' }),
              el('td', { text: eps.toExponential(0) }),
              el('td', { text: r.dP[k]!.toExponential(3), 'data-value': r.dP[k]! }),
              el('td', { text: r.dS[k]!.toExponential(3), 'data-value': r.dS[k]! }),
              el('td', { text: k + 1 < EPSILONS.length ? order(r.dP, k).toFixed(2) : '' }),
            ),
          ),
        ),
      ),
    );
    label(perturbTable, N);
    progress.textContent = `perturbation: done (${is.length * EPSILONS.length} alignments).`;
    return true;
  };

  const geodesicRun = async () => {
    const { group: g, factors } = setting();
    const N = Number(samples.value);
    const is = firsts();
    const rows: { i: number; j: number; dp: number; geo: number; msDp: number; msGeo: number; cost: number }[] = [];
    const curves: { j: number; grid: Float64Array; truth: Float64Array; dp: Float64Array; geo: Float64Array }[] = [];
    let done = 0;
    for (const i of is) {
      const eq = await client.call<Curve>('syntheticCurve', [g, factors, i, N, null]);
      for (const j of [1, 2, 3]) {
        if (cancelled) return false;
        const warped = await client.call<Curve>('syntheticCurve', [g, factors, i, N, j]);
        const truth = (await client.call<{ values: Float64Array }>('sineDiffeomorphism', [j, warped.grid])).values;
        let t0 = performance.now();
        const dp = await client.call<{ grid: Float64Array; phi: Float64Array }>('align', [warped, eq, { depth: 10, ...TEACHING_DP }]);
        const msDp = performance.now() - t0;
        progress.textContent = `DP vs geodesic interpolation: ${++done} of ${2 * is.length * 3} alignments…`;
        if (cancelled) return false;
        t0 = performance.now();
        const geo = await client.call<{ grid: Float64Array; phi: Float64Array; cost: number }>('alignGeodesic', [eq, warped, {}]);
        const msGeo = performance.now() - t0;
        progress.textContent = `DP vs geodesic interpolation: ${++done} of ${2 * is.length * 3} alignments…`;
        const err = (phi: Float64Array) => phi.reduce((m, v, k) => Math.max(m, Math.abs(v - truth[k]!)), 0);
        rows.push({ i, j, dp: err(dp.phi), geo: err(geo.phi), msDp, msGeo, cost: geo.cost });
        if (i === is[0]) curves.push({ j, grid: warped.grid, truth, dp: dp.phi, geo: geo.phi });
      }
    }
    geodesicTable.replaceChildren(
      el('thead', {}, el('tr', {}, ...['i', 'j', 'max |φ̂ − φ_j|, DP', 'max |φ̂ − φ_j|, geodesic', 'C(φ̂) (3.44)', 'ms DP', 'ms geodesic'].map((t) => el('th', { text: t })))),
      el(
        'tbody',
        {},
        ...rows.map((r) =>
          el(
            'tr',
            {},
            el('th', { scope: 'row', text: String(r.i) }),
            el('td', { text: String(r.j) }),
            el('td', { text: r.dp.toExponential(2), 'data-value': r.dp }),
            el('td', { text: r.geo.toExponential(2), 'data-value': r.geo }),
            el('td', { text: r.cost.toExponential(2), 'data-value': r.cost }),
            el('td', { text: r.msDp.toFixed(0) }),
            el('td', { text: r.msGeo.toFixed(0) }),
          ),
        ),
      ),
    );
    // Fig. 3.19-3.22 for the first shape.
    const { ctx, X, Y, line } = warpPlot(geodesicPlot, 420, 360, 44);
    const colours = ['#2a5bd7', '#e07b00', '#2ca02c'];
    for (const c of curves) {
      line(c.grid, c.truth, colours[c.j - 1]!, 3);
      line(c.grid, c.dp, colours[c.j - 1]!, 1.8, [7, 4]);
      line(c.grid, c.geo, colours[c.j - 1]!, 1.8, [2, 3]);
    }
    ctx.fillStyle = '#1d1d1f';
    ctx.fillText(`shape i = ${is[0]}`, X(0) + 8, Y(1) + 20);
    const worst = (k: 'dp' | 'geo') => Math.max(...rows.map((r) => r[k]));
    geodesicPlot.setAttribute('aria-label', `φ_j and its estimates for shape ${is[0]}: worst max |φ̂ − φ_j| over the ${rows.length} pairs ${worst('dp').toExponential(2)} (DP) and ${worst('geo').toExponential(2)} (geodesic interpolation).`);
    label(geodesicTable, N);
    progress.textContent = `DP vs geodesic interpolation: done (${rows.length} pairs; worst max |φ̂ − φ_j|: DP ${worst('dp').toExponential(2)}, geodesic interpolation ${worst('geo').toExponential(2)}).`;
    return true;
  };

  const start = (job: () => Promise<boolean>) => async () => {
    cancelled = false;
    busy(true);
    try {
      if (!(await job())) progress.textContent = 'Cancelled.';
    } catch (e) {
      progress.textContent = `Error: ${e instanceof Error ? e.message : String(e)}`;
    } finally {
      busy(false);
    }
  };
  runDepth.addEventListener('click', start(depthRun));
  runPerturb.addEventListener('click', start(perturbRun));
  runGeodesic.addEventListener('click', start(geodesicRun));
}
