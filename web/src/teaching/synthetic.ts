// Sections 1-3 of the teaching page: a synthetic curve c_i^eq and its reparameterisation
// c_i^eq o phi (3.31-3.42); the DP cost grid with the optimal path and the depth-m neighbourhood
// of a node (3.24-3.30, Fig. 3.1-3.2); the recovered warp phi-hat against phi.
import type { Curve } from 'lieshape';
import { el } from '../common/dom';
import { viridisTable } from '../common/colors';
import type { ComputeClient } from '../compute/client';
import { hiDpiContext, LABEL_FONT, warpPlot } from './canvas';
import { deviationNote as note } from './deviation';
import { readInt } from './inputs';
import { readState, restoreSelect, urlChoice, urlInt, writeState } from './url-state';

/**
 * The page's DP options: stated in the text, tested against the library (tests/e2e/teaching.test.mjs).
 * `exact`: the full DP the text describes (the package's default multi-resolution DP is the same
 * for up to 257 samples, more than the page allows).
 */
export const TEACHING_DP = { energy: 'squared', lambda: 0, rotationWeight: 1, normalization: 'product', exact: true } as const;


interface Alignment {
  distance: number;
  unalignedDistance: number;
  grid: Float64Array;
  phi: Float64Array;
  path: Int32Array;
  solutionGrid1: Float64Array;
  solutionGrid2: Float64Array;
}

const gcd = (a: number, b: number): number => (b === 0 ? a : gcd(b, a % b));

export async function mountSynthetic(root: HTMLElement, client: ComputeClient): Promise<void> {
  const group = el('select', { id: 'syn-group' }, el('option', { value: 'SO3', text: 'SO(3): u = ω_i' }), el('option', { value: 'SE3', text: 'SE(3): u = ξ_i = (ω_i, v_i)' }));
  const shape = el('select', { id: 'syn-shape' }, ...Array.from({ length: 9 }, (_, k) => el('option', { value: k + 1, text: `i = ${k + 1}` })));
  const seed = el('input', { type: 'number', min: 0, step: 1, value: 2, id: 'syn-seed' });
  const again = el('button', { type: 'button', id: 'syn-random', text: 'Random φ' });
  // The thesis evaluates its curves at 100 time points (Fig. 3.3-3.4): N = 99 segments.
  const samples = el('input', { type: 'number', min: 8, max: 200, step: 1, value: 99, id: 'syn-samples' });
  const depth = el('input', { type: 'number', min: 1, max: 12, step: 1, value: 4, id: 'syn-depth' });
  const curveCanvas = el('canvas', { id: 'syn-curve', role: 'img', 'aria-label': 'the synthetic curve and its reparameterisation' });
  const gridCanvas = el('canvas', { id: 'dp-grid', tabindex: 0, role: 'img', 'aria-label': 'DP grid: arrow keys move the selected node' });
  const phiCanvas = el('canvas', { id: 'phi-hat', role: 'img', 'aria-label': 'phi-hat against phi' });
  const status = el('p', { class: 'summary', 'aria-live': 'polite', id: 'syn-status' });
  const gridNote = el('p', { class: 'summary', 'aria-live': 'polite', id: 'dp-note' });
  const claims = el('p', { class: 'summary', 'aria-live': 'polite', id: 'syn-claims' });
  const initial = readState();
  group.value = urlChoice(initial, 'group', ['SO3', 'SE3'], 'SO3');
  restoreSelect(shape, initial, 'shape');
  // c2: the same shape (c1 is its reparameterisation) or another shape, to see what alignment cannot remove.
  const other = el('select', { id: 'syn-other' }, el('option', { value: 'same', text: 'c_i^eq (the same shape)' }), ...Array.from({ length: 9 }, (_, k) => el('option', { value: k + 1, text: `c_${k + 1}^eq (another shape)` })));
  restoreSelect(other, initial, 'other');
  // The inputs' limits, as update() checks them; a bad value in the URL is the default, noted.
  seed.value = String(urlInt(initial, 'seed', 0, 1e9, Number(seed.value)));
  samples.value = String(urlInt(initial, 'samples', 8, 200, Number(samples.value)));
  depth.value = String(urlInt(initial, 'depth', 1, 12, Number(depth.value)));

  root.append(
    el(
      'article',
      { class: 'teach', id: 'synthetic-section' },
      el('h2', { text: '1. Synthetic curves and a random reparameterisation (3.3.3)' }),
      el('p', {
        text:
          'The thesis builds test curves by solving g′(t) = g(t) û(t), g(0) = e (3.31) with the body velocities ω_i of (3.32) (SO(3)) or ξ_i = (ω_i, v_i) of (3.32)–(3.33) (SE(3)). A random warp φ(x) = x + F(x), F(x) = Σ w_n sin(nπx)/(nπ) (3.34)–(3.36), with weights scaled by (1 − ε)/‖w‖₁ so that φ′ > 0 (3.38)–(3.40), gives the same shape traversed at a different speed: c_i^φ = c_i^eq ∘ φ (3.42). Below, the rotated vector R(t)·e₃ (SO(3), as in Fig. 3.3) or the position (SE(3), Fig. 3.4) is drawn for both; the dots are the samples — same path, different spacing. (R·e₃ shows two of the three degrees of freedom of a rotation: a spin about e₃ is invisible in this view.)',
      }),
      el('div', { class: 'controls' }, el('label', {}, 'group', group), el('label', {}, 'velocity ω_i / v_i', shape), el('label', {}, 'seed of φ', seed), again, el('label', {}, 'segments N (8–200; the thesis uses 100 time points, N = 99)', samples), el('label', {}, 'compare c^eq ∘ φ with', other)),
      status,
      claims,
      el('figure', {}, el('figcaption', { text: 'c^eq (blue) and c^eq ∘ φ (orange), orthographic view' }), curveCanvas),
    ),
    el(
      'article',
      { class: 'teach', id: 'dp-section' },
      el('h2', { text: '2. The DP grid, the optimal path and the search neighbourhood (Fig. 3.1–3.2)' }),
      el('p', {
        text:
          'Algorithm 1 aligns c₂ = c^eq to c₁ = c^φ. On the grid of sample indices (i for c₁ horizontally, j for c₂ vertically) a path from (0, 0) to (N, N) is a piecewise-linear warp; each step (k, l) → (i, j) maps [s_k, s_i] linearly onto [t_l, t_j] (3.24) with slope φ′ = (t_j − t_l)/(s_i − s_k) (3.25). This page computes, for each step, the squared L² edge cost E² = ∫ ‖q₁(s) − √φ′ q₂(φ(s))‖² ds over [s_k, s_i] (3.26 squared), exactly for the piecewise-constant SRVTs, and fills A(i, j) = min over predecessors of A(k, l) + E² (energy “squared”, the direct discretisation of 2.18), with λ = 0: no regulariser (3.28). Only predecessors in the depth-m neighbourhood N(i, j) = {(k, l): i − m ≤ k < i, j − m ≤ l < j, gcd(i − k, j − l) = 1} are tried (3.30), which makes the cost O(N² m²) instead of O(N⁴); the best path is read back from (N, N). Norm: the SRVT q = η/√‖η‖ and all distances use the Euclidean inner product of vee coordinates, ⟨ξ, ξ′⟩ = ω·ω′ + v·v′ for ξ = (ω, v) ∈ se(3) (ω·ω′ for so(3)). The background shows ‖q₁(s_i) − q₂(t_j)‖², the integrand of (3.26) for a step of slope φ′ = 1; a step of another slope weights q₂ by √φ′, so the optimal path (white) follows the valley only roughly. Click a node (or focus the grid and use the arrow keys) to see its neighbourhood (orange).',
      }),
      note('(3.30) as printed has j − m < l (strict), which would leave depth m = 1 without any step; the thesis’s code and this page use j − m ≤ l, i − m ≤ k.'),
      note('the thesis’s code sums the norms E (energy “sum-of-norms”, 3.29), adds λ = 10⁻⁹ times (3.28), and divides by the Frobenius norm ⟨A, B⟩ = tr(AᵀB) = 2 ω·ω′ on so(3); this page uses the squared energy, λ = 0 and the Euclidean norm (for SE(3) the relative weight of ω and v changes the distance, not only its scale).'),
      el('div', { class: 'controls' }, el('label', {}, 'search depth m (1–12)', depth)),
      gridNote,
      el('figure', {}, el('figcaption', { text: 'DP grid: mismatch (viridis), optimal path (white), N(i, j) of the selected node (orange)' }), gridCanvas),
    ),
    el(
      'article',
      { class: 'teach', id: 'phi-section' },
      el('h2', { text: '3. The recovered warp φ̂ against the true φ' }),
      el('p', {
        text:
          'Because c₁ = c₂ ∘ φ, the optimal warp should be φ itself: φ̂ ≈ φ, limited by the grid and by the depth m. The distance d_S* = ‖R(c₁) − R(c₂ ∘ φ̂)‖ (computed after re-sampling c₂ ∘ φ̂ by geodesic interpolation, 3.1, 3.7) is far below the unaligned d_P (2.13) but not 0 although the shapes are equal: a path can only use slopes p/q with p, q ≤ m between grid nodes, so φ̂ is a polygon through nodes that only approximates φ, and near a point where φ′ is close to 0 (or very large) no allowed slope fits. Raising m or N lets φ̂ follow steeper or flatter stretches of φ and lowers d_S*.',
      }),
      el('figure', {}, el('figcaption', { text: 'φ (orange), φ̂ from the DP (blue), identity (dashed)' }), phiCanvas),
    ),
  );

  let state: {
    N: number; m: number; align: Alignment; sel: [number, number]; phiTrue: Float64Array; grid: Float64Array;
    /** The mismatch as an N x N image (one pixel per segment pair, j = 0 at the bottom) and its range. */
    mismatch: HTMLCanvasElement; lo: number; hi: number;
  } | null = null;

  // One pixel per segment pair, drawn scaled: N = 200 as 40,000 fillRects took 170-217 ms per
  // redraw (every arrow key), a long task; the image is built once per solve.
  const mismatchImage = (N: number, cost: Float64Array) => {
    const lut = viridisTable();
    let lo = Infinity, hi = -Infinity;
    for (const v of cost) { lo = Math.min(lo, v); hi = Math.max(hi, v); }
    const image = el('canvas', { width: N, height: N });
    const ctx = image.getContext('2d')!;
    const px = ctx.createImageData(N, N);
    for (let i = 0; i < N; ++i)
      for (let j = 0; j < N; ++j) {
        const c = 3 * Math.round((255 * (cost[i * N + j]! - lo)) / (hi - lo || 1));
        const o = 4 * ((N - 1 - j) * N + i);
        px.data[o] = lut[c]!;
        px.data[o + 1] = lut[c + 1]!;
        px.data[o + 2] = lut[c + 2]!;
        px.data[o + 3] = 255;
      }
    ctx.putImageData(px, 0, 0);
    return { mismatch: image, lo, hi };
  };

  const drawCurves = (a: Curve, b: Curve) => {
    const W = 460, H = 380;
    const ctx = hiDpiContext(curveCanvas, W, H);
    ctx.fillStyle = '#fff';
    ctx.fillRect(0, 0, W, H);
    const pts = (c: Curve): [number, number, number][] =>
      Array.from({ length: c.samples }, (_, k) =>
        c.group === 'SO3' ? [c.rotations[9 * k + 2]!, c.rotations[9 * k + 5]!, c.rotations[9 * k + 8]!] : [c.translations![3 * k]!, c.translations![3 * k + 1]!, c.translations![3 * k + 2]!],
      );
    const pa = pts(a), pb = pts(b);
    // A fixed oblique view: rotate about y by 35 degrees, then about x by 20.
    const cy = Math.cos(0.6), sy = Math.sin(0.6), cx = Math.cos(0.35), sx = Math.sin(0.35);
    const proj = ([x, y, z]: [number, number, number]): [number, number] => {
      const x1 = cy * x + sy * z, z1 = -sy * x + cy * z;
      return [x1, cx * y - sx * z1];
    };
    const all = [...pa, ...pb].map(proj);
    const lo = [Math.min(...all.map((p) => p[0])), Math.min(...all.map((p) => p[1]))];
    const hi = [Math.max(...all.map((p) => p[0])), Math.max(...all.map((p) => p[1]))];
    const s = Math.min((W - 40) / (hi[0]! - lo[0]! || 1), (H - 40) / (hi[1]! - lo[1]! || 1));
    const X = (p: [number, number]) => [20 + (p[0] - lo[0]!) * s, H - 20 - (p[1] - lo[1]!) * s] as const;
    if (a.group === 'SO3') {
      ctx.strokeStyle = '#e3e3ea';
      const c = X([0, 0]);
      ctx.beginPath();
      ctx.arc(c[0], c[1], s, 0, 2 * Math.PI);
      ctx.stroke();
    }
    for (const [p, color] of [[pa, '#2a5bd7'], [pb, '#e07b00']] as const) {
      ctx.strokeStyle = color;
      ctx.fillStyle = color;
      ctx.lineWidth = 1.5;
      ctx.beginPath();
      p.map(proj).forEach((q, k) => {
        const [x, y] = X(q);
        if (k) ctx.lineTo(x, y);
        else ctx.moveTo(x, y);
      });
      ctx.stroke();
      for (const q of p.map(proj)) {
        const [x, y] = X(q);
        ctx.beginPath();
        ctx.arc(x, y, color === '#2a5bd7' ? 3 : 2, 0, 2 * Math.PI);
        ctx.fill();
      }
    }
  };

  const drawGrid = () => {
    if (!state) return;
    const { N, align, sel, m, mismatch, lo, hi } = state;
    const W = 520, pad = 44;
    const ctx = hiDpiContext(gridCanvas, W, W);
    const cell = (W - 2 * pad) / N;
    const X = (i: number) => pad + i * cell;
    const Y = (j: number) => W - pad - j * cell;
    ctx.fillStyle = '#fff';
    ctx.fillRect(0, 0, W, W);
    // Mismatch per segment pair (i, j) in [i, i+1] x [j, j+1].
    const lut = viridisTable();
    ctx.imageSmoothingEnabled = false;
    ctx.drawImage(mismatch, X(0), Y(N), N * cell, N * cell);
    // Neighbourhood (3.30) of the selected node.
    const [si, sj] = sel;
    ctx.fillStyle = '#f0a500';
    let count = 0;
    for (let k = Math.max(0, si - m); k < si; ++k)
      for (let l = Math.max(0, sj - m); l < sj; ++l) {
        if (gcd(si - k, sj - l) !== 1) continue;
        ++count;
        ctx.beginPath();
        ctx.arc(X(k), Y(l), 3.5, 0, 2 * Math.PI);
        ctx.fill();
      }
    ctx.strokeStyle = '#f0a500';
    ctx.lineWidth = 2;
    ctx.strokeRect(X(si) - 5, Y(sj) - 5, 10, 10);
    // Optimal path: node indices into the solution grids.
    const g1 = align.solutionGrid1, g2 = align.solutionGrid2;
    ctx.strokeStyle = '#fff';
    ctx.lineWidth = 2.5;
    ctx.beginPath();
    for (let k = 0; k < align.path.length / 2; ++k) {
      const x = pad + g1[align.path[2 * k]!]! * N * cell, y = W - pad - g2[align.path[2 * k + 1]!]! * N * cell;
      if (k) ctx.lineTo(x, y);
      else ctx.moveTo(x, y);
    }
    ctx.stroke();
    ctx.fillStyle = '#1d1d1f';
    ctx.font = LABEL_FONT;
    ctx.textAlign = 'center';
    ctx.fillText('i (c₁ = c^φ) →', W / 2, W - 10);
    ctx.fillText('0', X(0), W - pad + 18);
    ctx.fillText(String(N), X(N), W - pad + 18);
    ctx.save(); ctx.translate(16, W / 2); ctx.rotate(-Math.PI / 2); ctx.fillText('j (c₂ = c^eq) →', 0, 0); ctx.restore();
    ctx.textAlign = 'right';
    ctx.fillText('0', pad - 4, Y(0) + 5);
    ctx.fillText(String(N), pad - 4, Y(N) + 5);
    ctx.textAlign = 'left';
    // Colour bar: the background's values.
    const bx = W - 16, top = Y(N), bottom = Y(0);
    for (let y = top; y < bottom; ++y) {
      const c = 3 * Math.round((255 * (bottom - y)) / (bottom - top));
      ctx.fillStyle = `rgb(${lut[c]},${lut[c + 1]},${lut[c + 2]})`;
      ctx.fillRect(bx, y, 10, 1.5);
    }
    gridCanvas.dataset['colourbar'] = `${lo.toPrecision(3)}..${hi.toPrecision(3)}`;
    gridNote.textContent = `Node (${si}, ${sj}): |N(i, j)| = ${count} ${count === 1 ? 'predecessor' : 'predecessors'} at depth m = ${m} (3.30); the path has ${align.path.length / 2 - 1} steps. d_P = ${align.unalignedDistance.toPrecision(4)} → d_S* = ${align.distance.toPrecision(4)}. Colour bar (right): ‖q₁(s_i) − q₂(t_j)‖² from ${lo.toPrecision(3)} (dark) to ${hi.toPrecision(3)} (yellow).`;
    gridCanvas.setAttribute('aria-label', `DP grid, ${N} by ${N} segments; ${gridNote.textContent} Arrow keys move the selected node.`);
    gridCanvas.dataset['neighbours'] = String(count);
    gridCanvas.dataset['depth'] = String(m);
    gridCanvas.dataset['pathNodes'] = String(align.path.length / 2);
  };

  const drawPhiHat = () => {
    if (!state) return;
    const { ctx, X, Y, line } = warpPlot(phiCanvas, 460, 380, 48);
    line(state.grid, state.phiTrue, '#e07b00', 3);
    line(state.align.grid, state.align.phi, '#2a5bd7', 1.5);
    let err = 0;
    state.align.phi.forEach((v, k) => (err = Math.max(err, Math.abs(v - state!.phiTrue[k]!))));
    ctx.fillStyle = '#1d1d1f';
    ctx.fillText(`max |φ̂ − φ| = ${err.toFixed(4)}`, X(0) + 6, Y(1) + 20);
    phiCanvas.dataset['maxError'] = String(err);
    phiCanvas.setAttribute('aria-label', `φ̂ from the DP against the true φ on [0, 1]: maximum difference ${err.toFixed(4)}.`);
  };

  let token = 0;
  const update = async () => {
    const my = ++token;
    let N: number, m: number, s: number;
    try {
      N = readInt(samples, 'segments N', 8, 200);
      m = readInt(depth, 'search depth m', 1, 12);
      s = readInt(seed, 'seed of φ', 0, 1e9);
    } catch (e) {
      status.textContent = (e as Error).message;
      status.setAttribute('role', 'alert');
      root.dataset['inputError'] = 'true';
      return;
    }
    status.removeAttribute('role');
    delete root.dataset['inputError'];
    status.textContent = 'Solving (3.31) and aligning…';
    const g = group.value as 'SO3' | 'SE3';
    const i = Number(shape.value);
    const k2 = other.value === 'same' ? i : Number(other.value);
    writeState({ group: g, shape: i, seed: s, samples: N, depth: m, other: other.value });
    const [eq, warped] = await Promise.all([
      client.call<Curve>('syntheticCurve', [g, 1, k2, N + 1, null]),
      client.call<Curve>('syntheticCurve', [g, 1, i, N + 1, s]),
    ]);
    const opts = { depth: m, ...TEACHING_DP };
    const [align, q1, q2, truth, sigInc1, sigInc2, sigPts1, sigPts2] = await Promise.all([
      client.call<Alignment>('align', [warped, eq, opts]),
      client.call<{ rows: number; cols: number; data: Float64Array }>('srvt', [warped, opts]),
      client.call<{ rows: number; cols: number; data: Float64Array }>('srvt', [eq, opts]),
      client.call<{ values: Float64Array }>('sineDiffeomorphism', [s, warped.grid]),
      client.call<Float64Array>('logSignature', [eq, { level: 3, input: 'increments' }]),
      client.call<Float64Array>('logSignature', [warped, { level: 3, input: 'increments' }]),
      client.call<Float64Array>('logSignature', [eq, { level: 3, input: 'thesis' }]),
      client.call<Float64Array>('logSignature', [warped, { level: 3, input: 'thesis' }]),
    ]);
    const [dInc, dPts] = await Promise.all([
      client.call<Float64Array>('featureMatrix', [[sigInc1, sigInc2]]),
      client.call<Float64Array>('featureMatrix', [[sigPts1, sigPts2]]),
    ]);
    if (my !== token) return;
    const sigInc = dInc[1]!, sigPts = dPts[1]!;
    claims.textContent =
      k2 === i
        ? `At these settings d_S* = ${align.distance.toPrecision(3)} ${align.distance < 0.995 * align.unalignedDistance ? `is ${(align.unalignedDistance / align.distance).toPrecision(3)} times smaller than` : 'is no smaller than'} d_P = ${align.unalignedDistance.toPrecision(3)}. ` +
          `Log-signatures (level 3, 4.28) of c^eq and c^eq ∘ φ: d_sig* = ${sigInc.toExponential(2)} for the path of increments (s_{k+1} − s_k) η_k (4.13), which is independent of the parameterisation up to the sampling; ` +
          `d_sig* = ${sigPts.toPrecision(3)} for the thesis code’s path through the points η_k, which is not (it changes with the speed).`
        : `Different shapes, c_${i}^eq ∘ φ against c_${k2}^eq: d_S* = ${align.distance.toPrecision(3)} against d_P = ${align.unalignedDistance.toPrecision(3)} — the best warp removes ${(100 * (1 - align.distance / align.unalignedDistance)).toFixed(0)} % of the distance, and what stays is the difference of shape. ` +
          `Log-signature distances: d_sig* = ${sigInc.toPrecision(3)} (increments) and ${sigPts.toPrecision(3)} (velocity points). φ (orange, below) is the warp of c₁ only; φ̂ is the best warp between the two shapes.`;
    root.dataset['dS'] = String(align.distance);
    root.dataset['dP'] = String(align.unalignedDistance);
    root.dataset['sigIncrements'] = String(sigInc);
    root.dataset['sigPoints'] = String(sigPts);
    const cost = new Float64Array(N * N);
    for (let a = 0; a < N; ++a)
      for (let b = 0; b < N; ++b) {
        let d = 0;
        for (let c = 0; c < q1.cols; ++c) d += (q1.data[a * q1.cols + c]! - q2.data[b * q2.cols + c]!) ** 2;
        cost[a * N + b] = d;
      }
    state = { N, m, align, sel: state?.N === N ? state.sel : [N, N], phiTrue: truth.values, grid: warped.grid, ...mismatchImage(N, cost) };
    drawCurves(eq, warped);
    drawGrid();
    drawPhiHat();
    status.textContent = `c_${k2}^eq and c_${i}^eq ∘ φ in ${g === 'SO3' ? 'SO(3)' : 'SE(3)'}, ${N + 1} samples, φ from seed ${s}.`;
    root.dataset['ready'] = 'true';
  };

  const pick = (e: MouseEvent) => {
    if (!state) return;
    const r = gridCanvas.getBoundingClientRect();
    const W = 520, pad = 44, cell = (W - 2 * pad) / state.N;
    const i = Math.round(((e.clientX - r.left) * (W / r.width) - pad) / cell);
    const j = Math.round((W - pad - (e.clientY - r.top) * (W / r.height)) / cell);
    state.sel = [Math.max(1, Math.min(state.N, i)), Math.max(1, Math.min(state.N, j))];
    drawGrid();
  };
  gridCanvas.addEventListener('click', pick);
  gridCanvas.addEventListener('keydown', (e) => {
    if (!state) return;
    const [i, j] = state.sel;
    const d: Record<string, [number, number]> = { ArrowLeft: [-1, 0], ArrowRight: [1, 0], ArrowUp: [0, 1], ArrowDown: [0, -1] };
    const step = d[e.key];
    if (!step) return;
    e.preventDefault();
    state.sel = [Math.max(1, Math.min(state.N, i + step[0])), Math.max(1, Math.min(state.N, j + step[1]))];
    drawGrid();
  });
  const run = () => void update().catch((e: unknown) => {
    status.textContent = `Error: ${e instanceof Error ? e.message : String(e)}`;
  });
  for (const c of [group, shape, seed, samples, depth, other]) c.addEventListener('change', run);
  again.addEventListener('click', () => {
    seed.value = String(Math.floor(Math.random() * 100000));
    run();
  });
  await update();
}
