// Section 4 of the teaching page: the DP of Algorithm 1 stepped through by hand. The numbers are
// the core's own recursion recorded node by node (Lieshape.traceDp, cpp/align/dp_trace.hpp):
// for each node (i, j) in row-major order, its candidates (k, l) from N(i, j) (3.30) with the edge
// cost E² (3.26) and the total A(k, l) + E², the running minimum (3.29); then the backtrack from
// (N, N). Nothing is recomputed here.
import type { Curve, DpTrace } from 'lieshape';
import { el } from '../common/dom';
import { viridisTable } from '../common/colors';
import type { ComputeClient } from '../compute/client';
import { hiDpiContext, LABEL_FONT } from './canvas';
import { readInt } from './inputs';
import { TEACHING_DP } from './synthetic';
import { readState, urlInt, writeState, type UrlState } from './url-state';

const fmt = (v: number) => (Number.isFinite(v) ? v.toPrecision(4) : '∞ (unreachable)');

/** Where the walk-through stands: nodes [0, node) of `order` are done, `shown` candidates of node `node`. */
interface Walk {
  trace: DpTrace;
  order: number[];  // nodes (i, j) with i, j >= 1 in the recursion's order (row by row)
  node: number;
  shown: number;
  back: number;     // path nodes revealed by the backtrack (from (N, N))
  m: number;        // the depth the trace was recorded at (the input may already hold another)
}

export async function mountDpSteps(root: HTMLElement, client: ComputeClient): Promise<void> {
  const initial = readState();
  const segments = el('input', { type: 'number', min: 2, max: 12, step: 1, value: urlInt(initial, 'steps-n', 2, 12, 6), id: 'steps-n' });
  const depth = el('input', { type: 'number', min: 1, max: 6, step: 1, value: urlInt(initial, 'steps-m', 1, 6, 2), id: 'steps-m' });
  const reset = el('button', { type: 'button', id: 'steps-reset', text: 'Reset' });
  const prev = el('button', { type: 'button', id: 'steps-prev', text: '◀ Back' });
  const next = el('button', { type: 'button', id: 'steps-next', text: 'Next candidate ▶' });
  const nextNode = el('button', { type: 'button', id: 'steps-node', text: 'Finish node »' });
  const fill = el('button', { type: 'button', id: 'steps-fill', text: 'Fill the table' });
  const backtrack = el('button', { type: 'button', id: 'steps-back', text: 'Backtrack one step' });
  const canvas = el('canvas', { id: 'steps-grid', role: 'img', 'aria-label': 'DP table being filled' });
  const status = el('p', { class: 'summary', 'aria-live': 'polite', id: 'steps-status' });
  const body = el('tbody');
  const table = el(
    'table',
    { class: 'matrix', id: 'steps-table' },
    el('caption', { text: 'Candidates of the current node, in the order the recursion tries them' }),
    el('thead', {}, el('tr', {}, ...['step (k, l) → (i, j)', 'slope φ′ (3.25)', 'A(k, l)', 'edge E² (3.26)', 'A(k, l) + E²', 'running minimum (3.29)'].map((t) => el('th', { scope: 'col', text: t })))),
    body,
  );
  root.append(
    el(
      'article',
      { class: 'teach', id: 'steps-section' },
      el('h2', { text: '4. Step through the DP (3.25–3.30)' }),
      el('p', {
        text:
          'The same recursion as section 2, on a grid small enough to follow by hand: c₁ = c₁^eq ∘ φ (seed 2) and c₂ = c₁^eq in SO(3), each with N segments. The nodes (i, j) are filled row by row, i = 1 … N, and in each row j = 1 … N. For a node, every predecessor (k, l) of N(i, j) (3.30, with ≤) is tried in turn: the step’s slope φ′ (3.25), its edge cost E² = ∫ ‖q₁(s) − √φ′ q₂(φ(s))‖² ds over [s_k, s_i] (3.26, squared, λ = 0), and the candidate A(k, l) + E². The smallest candidate is A(i, j) (3.29); ties keep the first. Nodes that no path can reach stay at ∞: row 0 and column 0 beyond (0, 0), and nodes that the slopes allowed at depth m (between 1/m and m) cannot connect to (0, 0). When the table is full, the path is read back from (N, N) through each node’s minimising predecessor. Every number below is the core’s own recursion recorded as it runs.',
      }),
      el(
        'div',
        { class: 'controls' },
        el('label', {}, 'segments N (2–12)', segments),
        el('label', {}, 'search depth m (1–6)', depth),
        reset,
        prev,
        next,
        nextNode,
        fill,
        backtrack,
      ),
      status,
      el('figure', {}, el('figcaption', { text: 'A(i, j) so far (colour bar on the right: A from its smallest to its largest finite value; grey: not yet filled, white: unreachable), the current node (orange square), its candidates (orange: the running minimum)' }), canvas),
      table,
    ),
  );

  let walk: Walk | null = null;
  const lut = viridisTable();

  const current = (): { i: number; j: number; n: number } | null => {
    if (!walk || walk.node >= walk.order.length) return null;
    const n = walk.order[walk.node]!;
    const w = walk.trace.n2 + 1;
    return { i: Math.floor(n / w), j: n % w, n };
  };
  // A(i, j) as far as the walk has got: done nodes, and (0, 0).
  const known = (n: number): boolean => {
    if (!walk) return false;
    const w = walk.trace.n2 + 1, i = Math.floor(n / w), j = n % w;
    // Row 0 and column 0 are known from the start ((0, 0) = 0, the rest unreachable); node (i, j)
    // is number (i - 1) n2 + (j - 1) of the row-by-row order.
    return i === 0 || j === 0 || (i - 1) * walk.trace.n2 + (j - 1) < walk.node;
  };

  const draw = () => {
    if (!walk) return;
    const t = walk.trace;
    const W = 520, pad = 48, barSpace = 70;  // the grid is W x W; the colour bar sits to its right
    const ctx = hiDpiContext(canvas, W + barSpace, W);
    const cell = (W - 2 * pad) / Math.max(t.n1, t.n2);
    const X = (i: number) => pad + i * cell, Y = (j: number) => W - pad - j * cell;
    ctx.fillStyle = '#fff';
    ctx.fillRect(0, 0, W + barSpace, W);
    let lo = Infinity, hi = -Infinity;
    for (let n = 0; n < t.value.length; ++n) if (Number.isFinite(t.value[n]!)) { lo = Math.min(lo, t.value[n]!); hi = Math.max(hi, t.value[n]!); }
    const w = t.n2 + 1;
    // Candidates of the current node: lines from (k, l).
    const cur = current();
    if (cur) {
      const off = t.offsets[cur.n]!;
      let best = -1;
      for (let c = 0; c < walk.shown; ++c) if (best < 0 || t.total[off + c]! < t.total[off + best]!) best = c;
      for (let c = 0; c < t.offsets[cur.n + 1]! - off; ++c) {
        const shown = c < walk.shown;
        ctx.strokeStyle = shown ? (c === best ? '#e07b00' : '#9a9aa8') : '#e3e3ea';
        ctx.lineWidth = c === best ? 3 : 1.5;
        ctx.setLineDash(shown ? [] : [3, 3]);
        ctx.beginPath();
        ctx.moveTo(X(t.k[off + c]!), Y(t.l[off + c]!));
        ctx.lineTo(X(cur.i), Y(cur.j));
        ctx.stroke();
      }
      ctx.setLineDash([]);
    }
    // Backtracked path.
    if (walk.back > 1) {
      ctx.strokeStyle = '#2a5bd7';
      ctx.lineWidth = 4;
      ctx.beginPath();
      const p = t.path, last = p.length / 2 - 1;
      for (let q = 0; q < walk.back; ++q) {
        const x = X(p[2 * (last - q)]!), y = Y(p[2 * (last - q) + 1]!);
        if (q) ctx.lineTo(x, y);
        else ctx.moveTo(x, y);
      }
      ctx.stroke();
    }
    // Nodes.
    ctx.font = LABEL_FONT;  // values on the nodes only where 16 px labels fit; the table has them all
    ctx.textAlign = 'center';
    for (let i = 0; i <= t.n1; ++i)
      for (let j = 0; j <= t.n2; ++j) {
        const n = i * w + j, v = t.value[n]!;
        const done = known(n);
        if (done && Number.isFinite(v)) {
          const c = 3 * Math.round((255 * (v - lo)) / (hi - lo || 1));
          ctx.fillStyle = `rgb(${lut[c]},${lut[c + 1]},${lut[c + 2]})`;
        } else ctx.fillStyle = done ? '#ffffff' : '#d8d8e0';
        ctx.strokeStyle = '#5a5a66';
        ctx.lineWidth = 1;
        ctx.beginPath();
        ctx.arc(X(i), Y(j), Math.min(9, cell / 4), 0, 2 * Math.PI);
        ctx.fill();
        ctx.stroke();
        if (done && cell >= 64) {
          ctx.fillStyle = '#1d1d1f';
          ctx.fillText(Number.isFinite(v) ? v.toPrecision(3) : '∞', X(i), Y(j) - 12);
        }
      }
    if (cur) {
      ctx.strokeStyle = '#e07b00';
      ctx.lineWidth = 2.5;
      ctx.strokeRect(X(cur.i) - 12, Y(cur.j) - 12, 24, 24);
    }
    ctx.fillStyle = '#1d1d1f';
    ctx.font = LABEL_FONT;
    ctx.fillText('i (c₁) →', W / 2, W - 8);
    for (let i = 0; i <= t.n1; ++i) ctx.fillText(String(i), X(i), W - pad + 26);
    ctx.textAlign = 'right';
    for (let j = 0; j <= t.n2; ++j) ctx.fillText(String(j), pad - 16, Y(j) + 5);
    ctx.save(); ctx.translate(14, W / 2); ctx.rotate(-Math.PI / 2); ctx.textAlign = 'center'; ctx.fillText('j (c₂) →', 0, 0); ctx.restore();
    // Colour bar of A over the whole table (right edge), with its range.
    const bx = W + 4, top = Y(t.n2), bottom = Y(0);
    for (let y = top; y < bottom; ++y) {
      const c = 3 * Math.round((255 * (bottom - y)) / (bottom - top));
      ctx.fillStyle = `rgb(${lut[c]},${lut[c + 1]},${lut[c + 2]})`;
      ctx.fillRect(bx, y, 10, 1.5);
    }
    ctx.fillStyle = '#1d1d1f';
    ctx.textAlign = 'left';
    ctx.fillText(Number.isFinite(hi) ? hi.toPrecision(2) : '', bx + 14, top + 12);
    ctx.fillText(Number.isFinite(lo) ? lo.toPrecision(2) : '', bx + 14, bottom);
    canvas.dataset['colourbar'] = `${lo}..${hi}`;
  };

  const render = () => {
    if (!walk) return;
    const t = walk.trace;
    const cur = current();
    body.replaceChildren();
    let best = Infinity;
    if (cur) {
      const off = t.offsets[cur.n]!;
      for (let c = 0; c < walk.shown; ++c) {
        const k = t.k[off + c]!, l = t.l[off + c]!, total = t.total[off + c]!;
        const better = total < best;
        if (better) best = total;
        body.append(
          el(
            'tr',
            { class: better ? 'improves' : '' },
            el('td', { text: `(${k}, ${l}) → (${cur.i}, ${cur.j})` }),
            el('td', { text: `${cur.j - l}/${cur.i - k}` }),
            el('td', { text: fmt(t.value[k * (t.n2 + 1) + l]!) }),
            el('td', { text: fmt(t.edge[off + c]!), 'data-value': String(t.edge[off + c]) }),
            el('td', { text: fmt(total), 'data-value': String(total) }),
            el('td', { text: better ? `${fmt(best)} (new minimum)` : fmt(best), 'data-value': String(best) }),
          ),
        );
      }
      const count = t.offsets[cur.n + 1]! - off;
      status.textContent =
        walk.shown === 0
          ? `Node (${cur.i}, ${cur.j}), ${walk.node + 1} of ${walk.order.length}: |N(i, j)| = ${count} ${count === 1 ? 'candidate' : 'candidates'} at depth m = ${walk.m}. Press “Next candidate”.`
          : walk.shown < count
            ? `Node (${cur.i}, ${cur.j}): candidate ${walk.shown} of ${count}; running minimum ${fmt(best)}.`
            : `Node (${cur.i}, ${cur.j}): ${count === 1 ? 'its one candidate' : `all ${count} candidates`} tried; A(${cur.i}, ${cur.j}) = ${fmt(t.value[cur.n]!)}.`;
    } else {
      const steps = t.path.length / 2 - 1;
      status.textContent =
        walk.back === 0
          ? `Table full: A(${t.n1}, ${t.n2}) = ${fmt(t.energy)}, the DP energy. Press “Backtrack one step” to read the path back from (${t.n1}, ${t.n2}).`
          : walk.back < steps + 1
            ? `Backtrack: ${walk.back - 1} of ${steps} steps read back from (${t.n1}, ${t.n2}) through each node’s minimising predecessor.`
            : `Backtrack done: the optimal path has ${steps} steps from (0, 0) to (${t.n1}, ${t.n2}); its energy A(${t.n1}, ${t.n2}) = ${fmt(t.energy)}.`;
    }
    root.dataset['stepsNode'] = cur ? `${cur.i},${cur.j}` : 'done';
    root.dataset['stepsShown'] = String(walk.shown);
    root.dataset['stepsRunningMin'] = String(best);
    root.dataset['stepsFilled'] = String(walk.node);
    root.dataset['stepsBack'] = String(walk.back);
    root.dataset['stepsEnergy'] = String(t.energy);
    // Where the walk stands is part of the address: a shared link opens at this step.
    writeState({ 'steps-filled': walk.node, 'steps-shown': walk.shown, 'steps-back': walk.back });
    canvas.setAttribute('aria-label', `DP table ${t.n1} by ${t.n2}: ${status.textContent}`);
    prev.disabled = walk.node === 0 && walk.shown === 0;
    next.disabled = nextNode.disabled = fill.disabled = cur === null;
    backtrack.disabled = cur !== null || walk.back >= t.path.length / 2;
    draw();
  };

  const count = () => {
    const cur = current()!;
    return walk!.trace.offsets[cur.n + 1]! - walk!.trace.offsets[cur.n]!;
  };
  const advance = () => {
    if (!walk || !current()) return;
    if (walk.shown < count()) ++walk.shown;
    else {
      ++walk.node;
      walk.shown = current() ? 1 : 0;
    }
    render();
  };
  next.addEventListener('click', advance);
  nextNode.addEventListener('click', () => {
    if (!walk || !current()) return;
    if (walk.shown === count()) ++walk.node;
    walk.shown = current() ? count() : 0;
    render();
  });
  fill.addEventListener('click', () => {
    if (!walk) return;
    walk.node = walk.order.length;
    walk.shown = 0;
    render();
  });
  prev.addEventListener('click', () => {
    if (!walk) return;
    if (walk.back > 0) --walk.back;
    else if (walk.shown > 0) --walk.shown;
    else if (walk.node > 0) {
      --walk.node;
      walk.shown = count();
    }
    render();
  });
  backtrack.addEventListener('click', () => {
    if (!walk || current()) return;
    walk.back = walk.back === 0 ? 2 : Math.min(walk.back + 1, walk.trace.path.length / 2);
    render();
  });
  reset.addEventListener('click', () => {
    if (!walk) return;
    walk.node = walk.shown = walk.back = 0;
    render();
  });

  /**
   * The walk a shared address names (steps-filled, steps-shown, steps-back), each checked against
   * this trace: filled nodes in [0, N²], candidates shown in [0, |N(i, j)|] of the current node (0
   * once the table is full), path nodes read back in [0, path length] (0 before the table is
   * full). A value out of its range is noted and that part of the walk starts from 0.
   */
  const restoreWalk = (w: Walk, state: UrlState) => {
    w.node = urlInt(state, 'steps-filled', 0, w.order.length, 0);
    const full = w.node === w.order.length;
    const candidates = full ? 0 : w.trace.offsets[w.order[w.node]! + 1]! - w.trace.offsets[w.order[w.node]!]!;
    w.shown = urlInt(state, 'steps-shown', 0, candidates, 0);
    w.back = urlInt(state, 'steps-back', 0, full ? w.trace.path.length / 2 : 0, 0);
  };

  let token = 0;
  let restore = true;  // the first load opens at the address's step; a new N or m starts from 0
  const load = async () => {
    const my = ++token;
    let N: number, m: number;
    try {
      N = readInt(segments, 'segments N', 2, 12);
      m = readInt(depth, 'search depth m', 1, 6);
    } catch (e) {
      status.textContent = (e as Error).message;
      status.setAttribute('role', 'alert');
      // The table shown is of the last valid values: stepping it would answer another question.
      walk = null;
      for (const b of [prev, next, nextNode, fill, backtrack, reset]) b.disabled = true;
      return;
    }
    status.removeAttribute('role');
    status.textContent = 'Recording the DP…';
    // Until the new trace is in, the old table is not steppable (it is of other N, m).
    walk = null;
    for (const b of [prev, next, nextNode, fill, backtrack, reset]) b.disabled = true;
    writeState({ 'steps-n': N, 'steps-m': m });
    const [eq, warped] = await Promise.all([
      client.call<Curve>('syntheticCurve', ['SO3', 1, 1, N + 1, null]),
      client.call<Curve>('syntheticCurve', ['SO3', 1, 1, N + 1, 2]),
    ]);
    const trace = await client.call<DpTrace>('traceDp', [warped, eq, { depth: m, ...TEACHING_DP }]);
    if (my !== token) return;
    const order: number[] = [];
    for (let i = 1; i <= trace.n1; ++i) for (let j = 1; j <= trace.n2; ++j) order.push(i * (trace.n2 + 1) + j);
    walk = { trace, order, node: 0, shown: 0, back: 0, m };
    reset.disabled = false;
    if (restore) restoreWalk(walk, initial);
    restore = false;
    render();
    root.dataset['stepsReady'] = 'true';
  };
  const run = () => void load().catch((e: unknown) => {
    status.textContent = `Error: ${e instanceof Error ? e.message : String(e)}`;
    status.setAttribute('role', 'alert');
  });
  segments.addEventListener('change', run);
  depth.addEventListener('change', run);
  await load();
}
