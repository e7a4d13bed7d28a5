// The "Distances and analysis" section: method controls, Compute / Cancel with progress and
// ETA, heatmaps (DP, PCA-cosine, log-signature), cMDS scatter, silhouette table, exports.
import type { DistancePool, PresetInfo } from 'lieshape';
import type { MatrixAnalysis } from 'lieshape/analysis.js';
import { byId, clear, el, formatMs } from '../common/dom';
import { type ComputeClient, describeError } from '../compute/client';
import type { MotionStore } from '../load/motions';
import { downloadCanvas, downloadText, matrixCsv, plain } from './export';
import { Heatmap } from './heatmap';
import { alignOptions, type CurveOptions, describeMethod, type Method, pairOrder, type Preset } from './method';
import { type RunResult, runAnalysis } from './run';
import { Scatter } from './scatter';

type MatrixKey = 'dp' | 'dpPca' | 'sig' | 'sigPca';

const titles: Record<MatrixKey, string> = {
  dp: 'Elastic distance d_S* (SRVT + DP, Algorithm 1)',
  dpPca: 'DP distances → StandardScaler → PCA(4) → cosine (5.1)',
  sig: 'Log-signature distance d_sig* (4.28)',
  sigPca: 'Log-signature distances → PCA(4) → cosine (5.1)',
};

export interface AnalysisPanel {
  readonly result: RunResult | null;
  readonly method: () => Method;
  /** Called with motion ids when a heatmap cell is picked, and the DP curves the run compared them with. */
  onPick: (a: number, b: number, curve: CurveOptions) => void;
  compute: () => Promise<void>;
}

export function mountAnalysisPanel(store: MotionStore, client: ComputeClient, poolReady: () => Promise<DistancePool>): AnalysisPanel {
  // Enter in a field does not submit the settings (no inline handler: a strict CSP refuses those).
  byId<HTMLFormElement>('method-form').addEventListener('submit', (e) => e.preventDefault());
  const preset = byId<HTMLSelectElement>('preset');
  const depth = byId<HTMLInputElement>('depth');
  const resolution = byId<HTMLSelectElement>('resolution');
  const energy = byId<HTMLSelectElement>('energy');
  const mirror = byId<HTMLInputElement>('mirror');
  const sigMirror = byId<HTMLSelectElement>('sig-mirror');
  const sigLevel = byId<HTMLSelectElement>('sig-level');
  const kInput = byId<HTMLInputElement>('k');
  const computeBtn = byId<HTMLButtonElement>('compute');
  const cancelBtn = byId<HTMLButtonElement>('cancel');
  const progress = byId<HTMLProgressElement>('progress');
  const progressText = byId('progress-text');
  const results = byId('results');
  const heatmap = new Heatmap(byId('heatmap-figure').querySelector('.heatmap-wrap')!);
  const scatter = new Scatter(byId('scatter-figure').querySelector('.scatter-wrap')!);
  const caption = byId('heatmap-caption');
  const scores = byId('scores').querySelector('tbody')!;
  const tabs = [...document.querySelectorAll<HTMLButtonElement>('.tabs [role=tab]')];

  let result: RunResult | null = null;
  let current: MatrixKey = 'dp';
  let controller: AbortController | null = null;

  const method = (): Method => ({
    preset: preset.value as Preset,
    depth: Math.max(1, Math.min(20, Math.round(Number(depth.value)) || 10)),
    resolution: Number(resolution.value) || null,
    energy: (energy.value || null) as Method['energy'],
    mirror: mirror.checked,
    sigMirror: (sigMirror.value || 'preset') as Method['sigMirror'],
    sigLevel: Number(sigLevel.value),
    k: Math.max(2, Math.round(Number(kInput.value)) || 5),
  });

  // The resolution control's first entry is the preset's rate (cpp/study/motion_study.hpp); its
  // label shows the number once the worker has the module.
  const presetRate = resolution.options[0]!;
  const showPresetRate = (): void => {
    const name = alignOptions(method()).preset;
    client
      .call<PresetInfo>('presetInfo', [name])
      .then((info) => {
        if (alignOptions(method()).preset === name)
          presetRate.textContent = `the preset's (${info.dp.align.samplesPerSecond} samples/s)`;
      })
      .catch(() => {
        presetRate.textContent = "the preset's";  // the run reports a module that failed to load
      });
  };
  showPresetRate();
  preset.addEventListener('change', () => {
    energy.value = '';  // each preset's own energy (cpp/study/motion_study.hpp)
    showPresetRate();
  });

  /**
   * A matrix with the motions of its rows (indices into result.motions) and its analysis with the
   * motions that analysis used (the DP analysis leaves out clips with failed pairs).
   */
  interface Shown {
    matrix: Float64Array;
    rows: number[];
    analysis: MatrixAnalysis;
    analysed: number[];
  }
  const analysisOf = (key: MatrixKey): Shown | null => {
    if (!result) return null;
    const all = result.motions.map((_, i) => i);
    const sub = result.dpAnalysed;
    if (key === 'dp') return { matrix: result.dp, rows: all, analysis: result.dpAnalysis.raw, analysed: sub };
    if (key === 'dpPca') return { matrix: result.dpAnalysis.pcaCosine.distances, rows: sub, analysis: result.dpAnalysis.pcaCosine, analysed: sub };
    if (!result.sig || !result.sigAnalysis) return null;
    if (key === 'sig') return { matrix: result.sig, rows: all, analysis: result.sigAnalysis.raw, analysed: all };
    return { matrix: result.sigAnalysis.pcaCosine.distances, rows: all, analysis: result.sigAnalysis.pcaCosine, analysed: all };
  };
  let shownRows: number[] = [];

  const show = (key: MatrixKey) => {
    const a = analysisOf(key);
    if (!result || !a) return;
    current = key;
    for (const t of tabs) t.setAttribute('aria-selected', String(t.dataset['matrix'] === key));
    const r = result;
    const nameOf = (i: number) => r.motions[i]!.name.replace(/\.amc$/i, '');
    const names = a.rows.map(nameOf);
    const labels = a.rows.map((i) => r.motions[i]!.label);
    const left = r.motions.length - a.analysed.length;
    caption.textContent = `${titles[key]} — ${a.rows.length} motions, ${describeMethod(r.method)}${left > 0 && key.startsWith('dp') ? ` (analysis without ${left} clip(s) with failed pairs)` : ''}`;
    const notes = new Map<number, string>();
    if (key === 'dp') {
      const n = r.motions.length;
      for (const e of r.pairErrors) {
        notes.set(e.i * n + e.j, e.message);
        notes.set(e.j * n + e.i, e.message);
      }
    }
    shownRows = a.rows;
    heatmap.set({ names, labels, labelCodes: Int32Array.from(a.rows, (i) => r.labels[i]!), matrix: a.matrix, title: titles[key], notes });
    // The scatter in its own task, so no single task draws everything.
    setTimeout(() => {
      if (result === r && current === key)
        scatter.set({
          names: a.analysed.map(nameOf),
          labels: a.analysed.map((i) => r.motions[i]!.label),
          labelCodes: Int32Array.from(a.analysed, (i) => r.labels[i]!),
          coordinates: a.analysis.mds.coordinates,
          clusters: a.analysis.kMedoids.labels,
          medoids: a.analysis.kMedoids.medoids,
        });
    }, 0);
  };
  for (const t of tabs) t.addEventListener('click', () => show(t.dataset['matrix'] as MatrixKey));

  // null: a silhouette that is not defined (fewer motions than k + 1, or one cluster).
  const fmt = (v: number | null) => (v === null ? 'n/a' : v.toFixed(3));
  // The thesis's Table 5.2: k-medoids silhouettes on its 44 CMU motions (not the 35 available here) (raw and reduced matrices).
  const THESIS_TABLE_5_2: Record<MatrixKey, number> = { dp: 0.115, dpPca: 0.791, sig: 0.072, sigPca: 0.751 };
  const renderScores = () => {
    clear(scores);
    for (const key of ['dp', 'dpPca', 'sig', 'sigPca'] as MatrixKey[]) {
      const a = analysisOf(key);
      for (const t of tabs) if (t.dataset['matrix'] === key) t.disabled = !a;
      if (!a) continue;
      scores.append(
        el('tr', { 'data-matrix': key }, el('th', { scope: 'row', text: titles[key] }), el('td', { text: fmt(a.analysis.silhouetteTrueLabels) }), el('td', { text: fmt(a.analysis.kMedoids.silhouette) }), el('td', { class: 'thesis', text: THESIS_TABLE_5_2[key].toFixed(3) }), el('td', { text: a.analysis.kMedoids.adjustedRandIndex.toFixed(3) })),
      );
    }
  };

  const pairProblems = byId('pair-problems');
  const renderPairProblems = (r: RunResult | null) => {
    clear(pairProblems);
    if (!r) return;
    for (const note of r.notes) pairProblems.append(el('li', { text: note }));
    for (const e of r.pairErrors)
      pairProblems.append(el('li', { text: `${r.motions[e.i]!.name} × ${r.motions[e.j]!.name}: ${e.message}` }));
  };

  const setRunning = (running: boolean) => {
    computeBtn.disabled = running;
    cancelBtn.disabled = !running;
    for (const c of [preset, resolution, depth, energy, mirror, sigMirror, sigLevel, kInput]) c.disabled = running;
  };

  // "Clear all" (or removing every motion) also clears the results of motions no longer loaded.
  store.addEventListener('change', () => {
    if (result === null || store.motions.length > 0 || controller !== null) return;
    result = null;
    results.hidden = true;
    renderPairProblems(null);
    progress.value = 0;
    progressText.textContent = '';
  });

  // A value outside its input's range is refused by name, not clamped without a word.
  const badInput = (): string | null => {
    for (const [input, what] of [[depth, 'DP depth m'], [kInput, 'k-medoids k']] as const) {
      const v = Number(input.value), lo = Number(input.min), hi = Number(input.max);
      if (input.value.trim() === '' || !Number.isInteger(v) || v < lo || v > hi)
        return `${what} must be a whole number from ${lo} to ${hi}, got '${input.value}'.`;
    }
    return null;
  };

  const compute = async () => {
    const motions = store.ready;
    if (motions.length < 2) {
      progressText.textContent = 'Load at least two motions (the synthetic samples, or your own files) first.';
      return;
    }
    const bad = badInput();
    if (bad) {
      progressText.textContent = bad;
      return;
    }
    const m = method();
    const startedAt = performance.now();
    controller = new AbortController();
    const { signal } = controller;
    setRunning(true);
    progress.value = 0;
    progressText.textContent = 'Starting…';
    renderPairProblems(null);
    document.body.dataset['computing'] = 'true';
    delete document.body.dataset['renderedMs'];
    let live = true;
    try {
      const pool = await poolReady();
      const r = await runAnalysis(client, pool, motions, m, signal, (p) => {
        if (!live) return;
        progress.value = p.fraction;
        progressText.textContent = `${p.text} · ${Math.round(100 * p.fraction)} % · elapsed ${formatMs(p.elapsedMs)}${p.etaMs !== null ? ` · ETA ${formatMs(p.etaMs)}` : ''}`;
      });
      live = false;
      result = r;
      results.hidden = false;
      renderScores();
      await new Promise((res) => setTimeout(res, 0));
      show(analysisOf(current) ? current : 'dp');
      await new Promise((res) => setTimeout(res, 0));
      // For benchmarks (bench/browser_w3.mjs): "Compute" to rendered heatmaps and plots.
      document.body.dataset['renderedMs'] = String(performance.now() - startedAt);
      progress.value = 1;
      renderPairProblems(r);
      progressText.textContent = `Done: ${r.motions.length} motions${r.pairErrors.length ? ` (${r.pairErrors.length} pair(s) could not be computed, see below)` : ''}${r.notes.length ? ' (settings changed, see below)' : ''} in ${formatMs(r.timings['total']!)} (curves ${formatMs(r.timings['curves']!)}, DP ${formatMs(r.timings['dp']!)}${r.timings['logsig'] !== undefined ? `, log-signatures ${formatMs(r.timings['logsig'])}` : ''}, analysis ${formatMs(r.timings['analysis']!)}).`;
      document.body.dataset['lastRunMs'] = String(r.timings['total']);
    } catch (e) {
      live = false;
      if (signal.aborted) {
        progressText.textContent = 'Cancelled.';
        progress.value = 0;
      } else progressText.textContent = `Failed: ${describeError(e)}`;
    } finally {
      setRunning(false);
      controller = null;
      delete document.body.dataset['computing'];
    }
  };
  computeBtn.addEventListener('click', () => void compute());
  cancelBtn.addEventListener('click', () => controller?.abort(new DOMException('cancelled by the user', 'AbortError')));

  const panel: AnalysisPanel = {
    get result() {
      return result;
    },
    method,
    onPick: () => {},
    compute,
  };
  heatmap.onPick = (i, j) => {
    if (!result) return;
    // The DP is not symmetric: the matrix holds each pair as the pool aligned it, the later clip
    // (page order, or name order under the thesis preset: pairOrder) to the earlier one. The
    // viewer opens it the same way, so its d_S* is the cell's.
    let a = shownRows[i]!, b = shownRows[j]!;
    const order = pairOrder(result.method, result.motions.map((m) => m.name));
    const rank = (k: number) => (order ? order.indexOf(k) : k);
    if (rank(b) < rank(a)) [a, b] = [b, a];
    panel.onPick(result.motions[a]!.id, result.motions[b]!.id, result.dpCurve);
  };

  const base = () => `lieshape-${current}-${result?.motions.length ?? 0}`;
  byId('export-csv').addEventListener('click', () => {
    const a = analysisOf(current);
    if (result && a) downloadText(`${base()}.csv`, matrixCsv(a.rows.map((i) => result!.motions[i]!.name), a.matrix), 'text/csv');
  });
  byId('export-json').addEventListener('click', () => {
    if (!result) return;
    const json = {
      method: result.method,
      motions: result.motions,
      dp: { matrix: result.dp, failedPairs: result.pairErrors, analysedMotions: result.dpAnalysed, analysis: result.dpAnalysis },
      logSignature: result.sig ? { matrix: result.sig, analysis: result.sigAnalysis } : null,
      timingsMs: result.timings,
    };
    downloadText(`lieshape-analysis-${result.motions.length}.json`, JSON.stringify(plain(json), null, 1), 'application/json');
  });
  byId('export-heatmap').addEventListener('click', () => downloadCanvas(`${base()}-heatmap.png`, heatmap.canvas));
  byId('export-scatter').addEventListener('click', () => downloadCanvas(`${base()}-cmds.png`, scatter.canvas));
  return panel;
}
