// The "Elastic mean" section (#mean-panel): pick a label or the selection (every included
// motion), compute its Karcher mean in a dedicated worker (progress, cancel = terminate), show the
// iteration history and all warps phi_i, play the mean skeleton beside all members in sync (each
// warped by its phi_i), beside one member, or beside the mean + t sigma mode curves; scatter PC
// scores by label.
// Skeletons of curves use the bone lengths of a representative member's ASF (stated on the page).
import type { Curve, ElasticMean, ElasticPca } from 'lieshape';
import { labelColor } from '../common/colors';
import { clear, el } from '../common/dom';
import { pageAdvice } from '../common/page_advice';
import { clipCurves, type ComputeClient, describeError, overPresetJoints } from '../compute/client';
import type { Motion, MotionStore } from '../load/motions';
import { LazySkeletonView } from '../viewer/lazy_view';
import type { Clip } from '../viewer/skeleton';
import type { MeanRequest } from './mean.worker';

type Reply =
  | { type: 'progress'; iteration: number; done: number; total: number }
  | { type: 'result'; mean: ElasticMean; pca: ElasticPca | null }
  | { type: 'pose'; key: string; positions: Float32Array }
  | { type: 'error'; message: string };

export function mountMeanPanel(root: HTMLElement, store: MotionStore, client: ComputeClient): void {
  const label = el('select', { id: 'mean-label', 'aria-label': 'label whose mean is computed' });
  const run = el('button', { id: 'mean-run', class: 'primary', type: 'button', text: 'Compute mean' });
  const cancel = el('button', { id: 'mean-cancel', type: 'button', text: 'Cancel', disabled: true });
  const status = el('p', { id: 'mean-status', class: 'summary', 'aria-live': 'polite' });
  const history = el('pre', { id: 'mean-history' });
  const warps = el('canvas', { width: 360, height: 260, 'aria-label': 'warps phi_i of every member' });
  const member = el('select', { id: 'mean-member', 'aria-label': 'member played beside the mean' });
  const mode = el('select', { id: 'mean-mode', 'aria-label': 'or a mode curve' });
  const scores = el('canvas', { width: 360, height: 300, 'aria-label': 'PC1-PC2 scores by label' });
  const note = el('p', { id: 'mean-note', class: 'summary' });
  const canvas = el('div', { class: 'viewer' });
  root.append(el('div', {}, label, run, cancel), status, canvas, el('div', {}, member, mode), note, history, warps, scores);
  const view = new LazySkeletonView(canvas, (e) => canvas.append(el('p', { text: `3D view unavailable (WebGL): ${describeError(e)}` })));

  let worker: Worker | null = null;
  let members: Motion[] = [];
  let result: { mean: ElasticMean; pca: ElasticPca | null } | null = null;
  let meanClip: Clip | null = null;
  // Skeletons played beside the mean, and the warp phi_i each follows (null: plain time).
  let others: Clip[] = [];
  let otherPhis: (Float64Array | null)[] = [];
  let t = 0;
  /** The joints of the shown result's curves (members of other rigs lack some thesis joints). */
  let curveJoints: 'thesis' | string[] = 'thesis';

  const SELECTION = '\u0000selection';
  const refreshLabels = () => {
    const labels = [...new Set(store.ready.map((m) => m.label))].sort();
    const keep = label.value;
    clear(label);
    for (const l of labels) label.append(el('option', { value: l, text: l }));
    label.append(el('option', { value: SELECTION, text: `selection: every included motion (${store.ready.length})` }));
    if ([...label.options].some((o) => o.value === keep)) label.value = keep;
  };
  store.addEventListener('change', refreshLabels);
  refreshLabels();

  const stop = () => {
    worker?.terminate();
    worker = null;
    cancel.disabled = true;
    run.disabled = false;
  };
  cancel.addEventListener('click', () => {
    stop();
    status.textContent = 'cancelled';
  });

  const drawWarps = (m: ElasticMean) => {
    const g = warps.getContext('2d')!;
    g.clearRect(0, 0, warps.width, warps.height);
    const W = warps.width - 20, H = warps.height - 20;
    g.strokeStyle = '#aaa';
    g.setLineDash([4, 3]);
    g.beginPath(); g.moveTo(10, 10 + H); g.lineTo(10 + W, 10); g.stroke();
    g.setLineDash([]);
    m.members.forEach((mm, i) => {
      g.strokeStyle = labelColor(i);
      g.beginPath();
      m.grid.forEach((s, k) => (k ? g.lineTo(10 + W * s, 10 + H * (1 - mm.phi[k]!)) : g.moveTo(10, 10 + H)));
      g.stroke();
    });
  };

  const drawScores = (p: ElasticPca) => {
    const g = scores.getContext('2d')!;
    g.clearRect(0, 0, scores.width, scores.height);
    if (p.scores.cols < 2) return;
    const xs = members.map((_, i) => p.scores.data[i * p.scores.cols]!), ys = members.map((_, i) => p.scores.data[i * p.scores.cols + 1]!);
    const r = Math.max(...xs.map(Math.abs), ...ys.map(Math.abs), 1e-12);
    const codes = [...new Set(members.map((m) => m.label))];
    members.forEach((m, i) => {
      g.fillStyle = labelColor(codes.indexOf(m.label));
      g.beginPath();
      g.arc(scores.width / 2 + (xs[i]! / r) * 160, scores.height / 2 - (ys[i]! / r) * 130, 4, 0, 2 * Math.PI);
      g.fill();
    });
  };

  const pose = (curve: Curve, key: string, frames: number, asf: Motion) =>
    new Promise<Clip>((resolve, reject) => {
      const w = new Worker(new URL('./mean.worker.ts', import.meta.url), { type: 'module' });
      w.onmessage = (ev: MessageEvent<Reply>) => {
        w.terminate();
        if (ev.data.type === 'pose') resolve({ positions: ev.data.positions, bones: asf.bones.length, frames });
        else reject(new Error(ev.data.type === 'error' ? ev.data.message : 'unexpected reply'));
      };
      const req: MeanRequest = { type: 'pose', key, asf: store.asfFiles.get(asf.asf) ?? new Blob(), asfName: asf.asf, curve, joints: curveJoints, frames };
      w.postMessage(req);
    });

  const show = async () => {
    if (!result) return;
    const rep = members[result.mean.initial]!;
    if (!store.asfFiles.get(rep.asf)?.size) {
      note.textContent = `The mean is played on the skeleton of its medoid ${rep.name}, which has no ASF skeleton (a BVH file): not shown.`;
      return;
    }
    note.textContent = `Skeletons of the mean and mode curves use the bone lengths of ${rep.name} (the medoid's skeleton); the root stays in place (the curves hold joint rotations only).`;
    const frames = result.mean.curve.samples;
    meanClip = await pose(result.mean.curve, 'mean', frames, rep);
    const v = mode.value;
    const positions = (m: Motion) =>
      client.call<Float32Array>('positions', [m.id, m.start, m.end], { worker: m.worker }).then((p) => ({ positions: p, bones: m.bones.length, frames: m.end - m.start }));
    if (v && result.pca) {
      const [c, s] = v.split(':').map(Number);
      const mc = result.pca.modes.find((m) => m.component === c && m.step === s)!;
      others = [await pose(mc.curve, v, frames, rep)];
      otherPhis = [null];
    } else if (member.value === 'all') {
      others = await Promise.all(members.map(positions));
      otherPhis = result.mean.members.map((mm) => mm.phi);
    } else {
      const i = Number(member.value);
      others = [await positions(members[i]!)];
      otherPhis = [result.mean.members[i]!.phi];
    }
    view.setClips(meanClip, ...others);
  };
  member.addEventListener('change', () => { mode.value = ''; void show(); });
  mode.addEventListener('change', () => void show());

  const tick = () => {
    if (meanClip && others.length > 0 && result) {
      t = (t + 1 / 240) % 1;
      const grid = result.mean.grid;
      let k = 0;
      while (k + 1 < grid.length && grid[k + 1]! < t) ++k;
      const u = grid[k + 1]! > grid[k]! ? (t - grid[k]!) / (grid[k + 1]! - grid[k]!) : 0;
      const fa = k + u;
      // Member i at phi_i(t): its frames follow the mean's time through its warp (multiple alignment).
      const at = (phi: Float64Array | null) => (phi ? phi[k]! + u * (phi[Math.min(k + 1, phi.length - 1)]! - phi[k]!) : t);
      view.pose(fa, ...others.map((o, i) => at(otherPhis[i] ?? null) * (o.frames - 1)));
    }
    requestAnimationFrame(tick);
  };
  requestAnimationFrame(tick);

  run.addEventListener('click', async () => {
    stop();
    members = label.value === SELECTION ? store.ready.slice() : store.ready.filter((m) => m.label === label.value);
    if (members.length < 2) {
      status.textContent = 'A mean needs at least two motions: pick a label with two or more, or include more motions in the selection.';
      return;
    }
    run.disabled = true;
    cancel.disabled = false;
    status.textContent = `building ${members.length} curves...`;
    try {
      // The thesis joints that every member has: rigs of other tools lack some, and a curve over
      // all of them is refused.
      const { curve, note } = await overPresetJoints(client, members, { kind: 'rotations' as const, joints: 'thesis' as 'thesis' | string[] }, 'dp');
      const jointsNote = note ? ` Over the ${note.kept} of the thesis's ${note.wanted} joints that every member has; left out: ${note.leftOut}.` : '';
      const curves = await clipCurves<Curve>(client, members, curve);
      worker = new Worker(new URL('./mean.worker.ts', import.meta.url), { type: 'module' });
      worker.onmessage = (ev: MessageEvent<Reply>) => {
        const r = ev.data;
        if (r.type === 'progress') status.textContent = r.iteration < 0 ? `medoid search: ${r.done}/${r.total} alignments` : `iteration ${r.iteration}: ${r.done}/${r.total} aligned`;
        else if (r.type === 'error') { status.textContent = pageAdvice(r.message); stop(); }
        else if (r.type === 'result') {
          stop();
          result = { mean: r.mean, pca: r.pca };
          curveJoints = curve.joints;
          status.textContent =
            `mean of ${members.length}: F = ${r.mean.frechet.toPrecision(4)} (medoid ${r.mean.history[0]!.frechet.toPrecision(4)}), ${r.mean.history.length - 1} updates, ${r.mean.converged ? 'converged' : 'not converged'}. ` +
            // The curves are the recorded rotations, so that the mean can be played as a skeleton.
            "Its curves are the thesis joints' rotations as recorded, without the preset's heading removal and unit-length rescaling: F and each member's d are on their scale, not the distance matrix's." +
            jointsNote;
          history.textContent = r.mean.history.map((h, k) => `${k}\tF=${h.frechet.toPrecision(5)}\tstep=${h.step.toPrecision(3)}\t${h.accepted ? '' : 'rejected'}`).join('\n');
          clear(member);
          member.append(el('option', { value: 'all', text: `all ${members.length} members in sync (each warped by its phi_i)` }));
          members.forEach((m, i) => member.append(el('option', { value: String(i), text: `${m.name} (d = ${r.mean.members[i]!.distance.toPrecision(3)})` })));
          clear(mode);
          mode.append(el('option', { value: '', text: 'beside a member (warped by its phi)' }));
          for (const m of r.pca?.modes ?? []) if (m.step !== 0) mode.append(el('option', { value: `${m.component}:${m.step}`, text: `PC${m.component + 1} ${m.step > 0 ? '+' : ''}${m.step} sigma (${(100 * r.pca!.explained[m.component]!).toFixed(0)}%)` }));
          drawWarps(r.mean);
          if (r.pca) drawScores(r.pca);
          void show();
        }
      };
      const req: MeanRequest = { type: 'run', curves, options: { alignment: { preset: 'default' } } };
      worker.postMessage(req);
    } catch (e) {
      status.textContent = describeError(e);
      stop();
    }
  });
}
