// Section 6 of the teaching page: from a planar path (2 letters) to its log-signature in the
// Lyndon basis, step by step (4.6-4.9, 4.19, Table 4.1), with the Lévy area drawn. The numbers
// are the core's (Lieshape.signatureSteps, cpp/signature/signature_steps.hpp); this file only
// parses the points, labels words and lays out tables.
import type { LyndonWords, SignatureSteps } from 'lieshape';
import { el } from '../common/dom';
import type { ComputeClient } from '../compute/client';
import { hiDpiContext, LABEL_FONT } from './canvas';
import { deviationNote } from './deviation';
import { noteBadValue, own, readState, urlChoice, urlInt, writeState } from './url-state';

const DEFAULT_POINTS = '0 0\n1 0\n1 1\n0.5 1.5';
const STAGES = [
  '1. Increments Δ_k = x_k − x_{k−1}',
  '2. The signature of each segment, exp(Δ_k) = 1 + Δ_k + Δ_k⊗Δ_k/2! + … (4.6–4.7)',
  '3. Chen’s identity: S_k = S_{k−1} ⊗ exp(Δ_k) (4.8–4.9)',
  '4. The logarithm log S = Σ (−1)^{n+1} (S − 1)^{⊗n}/n (4.19): a Lie element',
  '5. Lyndon coordinates of log S (Table 4.1)',
];

/** Words of length 1..level over letters 1..d, in the tensor's order (by length, then lexicographic). */
function words(d: number, level: number): string[] {
  const out: string[] = [];
  let current = [''];
  for (let m = 1; m <= level; ++m) {
    current = current.flatMap((w) => Array.from({ length: d }, (_, a) => w + String(a + 1)));
    out.push(...current);
  }
  return out;
}

/** Parses "x y" lines; throws naming the line. */
const MAX_COORDINATE = 1e6;

export function parsePlanarPoints(text: string): number[] {
  const out: number[] = [];
  const lines = text.split('\n');
  lines.forEach((line, k) => {
    if (line.trim() === '') return;
    // Not ';': the URL keeps the lines joined by ';'.
    const parts = line.trim().split(/[\s,]+/);
    const xy = parts.map(Number);
    if (parts.length !== 2 || !xy.every(Number.isFinite))
      throw new RangeError(`points, line ${k + 1}: expected two numbers “x y”, got “${line.trim()}”. Nothing was recomputed.`);
    // Level 3 multiplies three coordinates (and the log divides sums of such products): beyond
    // 1e6 the numbers leave what the table shows meaningfully, and near 1e100 they overflow.
    if (!xy.every((v) => Math.abs(v) <= MAX_COORDINATE))
      throw new RangeError(`points, line ${k + 1}: coordinates must be between −${MAX_COORDINATE.toExponential()} and ${MAX_COORDINATE.toExponential()}, got “${line.trim()}”. Nothing was recomputed.`);
    out.push(xy[0]!, xy[1]!);
  });
  if (out.length < 4) throw new RangeError('points: a path needs at least 2 points (one “x y” per line). Nothing was recomputed.');
  if (out.length > 2 * 64) throw new RangeError(`points: at most 64 points, got ${out.length / 2}. Nothing was recomputed.`);
  return out;
}

/**
 * A coefficient as shown. `scale` is the size of the terms it is a sum of (ℓ^k at level k, ℓ the
 * 1-norm length of the path so far): a sum with cancellation carries a rounding error of about
 * 1e-16 · scale, so |v| ≤ 1e-12 · scale is shown as 0 (a Lie element's 111 at coordinates 1e6 came
 * out as −32 against terms of 1e19). The cell's data-value keeps the computed number.
 */
const ZERO_RELATIVE = 1e-12;
const num = (v: number, scale = 0) => (v === 0 || Math.abs(v) <= ZERO_RELATIVE * scale ? '0' : v.toPrecision(4));
const cell = (v: number, scale = 0) => el('td', { text: num(v, scale), 'data-value': String(v) });
/** The level (word length) of each index of a tensor over d letters truncated at level L (index 0: ∅). */
function levelsOf(d: number, L: number): number[] {
  const out = [0];
  for (let k = 1; k <= L; ++k) out.push(...Array.from({ length: d ** k }, () => k));
  return out;
}
/** 1-norm length of the first `count` increments of a planar path. */
function length1(increments: Float64Array, count: number): number {
  let l = 0;
  for (let k = 0; k < 2 * count; ++k) l += Math.abs(increments[k]!);
  return l;
}

export async function mountSignatureSteps(root: HTMLElement, client: ComputeClient): Promise<void> {
  const initial = readState();
  const points = el('textarea', { id: 'sig-points', rows: 6, cols: 18, spellcheck: 'false', 'aria-label': 'path points, one “x y” per line' });
  points.value = own(initial, 'sig-points')?.replace(/;/g, '\n') ?? DEFAULT_POINTS;
  try {
    parsePlanarPoints(points.value);
  } catch {
    noteBadValue('sig-points', own(initial, 'sig-points') ?? '', DEFAULT_POINTS.split('\n').join(';'));
    points.value = DEFAULT_POINTS;
  }
  const level = el('select', { id: 'sig-level' }, el('option', { value: 2, text: 'level 2' }), el('option', { value: 3, text: 'level 3' }));
  level.value = urlChoice(initial, 'sig-level', ['2', '3'], '3');
  const apply = el('button', { type: 'button', id: 'sig-apply', text: 'Compute' });
  const prev = el('button', { type: 'button', id: 'sig-prev', text: '◀ Previous step' });
  const next = el('button', { type: 'button', id: 'sig-next', text: 'Next step ▶' });
  const all = el('button', { type: 'button', id: 'sig-all', text: 'Show all steps' });
  const status = el('p', { class: 'summary', 'aria-live': 'polite', id: 'sig-status' });
  const canvas = el('canvas', { id: 'sig-path', role: 'img', 'aria-label': 'the path, its chord and its Lévy area' });
  const bodies = STAGES.map(() => el('div'));
  const stages = STAGES.map((title, k) => el('section', { class: 'sig-stage exportable', id: `sig-stage-${k + 1}`, hidden: true }, el('h3', { text: title }), bodies[k]!));
  root.append(
    el(
      'article',
      { class: 'teach', id: 'signature-section' },
      el('h2', { text: '6. From a path to its log-signature, step by step (4.6–4.9, 4.19; the Lévy area)' }),
      el('p', {
        text:
          'A piecewise-linear path x₀, …, x_N in ℝ² (two letters, 1 = the x direction, 2 = the y direction). Its signature is the product of its segments’ signatures (Chen’s identity); each segment’s signature is the tensor exponential of its increment; the log-signature is the tensor logarithm, which lies in the free Lie algebra, so it is fixed by its coordinates in the Lyndon basis: at level 2 the words 1, 2 and 12, where the coordinate of [1,2] is the Lévy area — the signed area between the path and its chord, ½ ∮ (x dy − y dx) around the path closed by the chord (positive counter-clockwise). Level 3 adds 112 = [1,[1,2]] and 122 = [[1,2],2]. Edit the points and step through. Tensors are listed by word: 11 is the coefficient of e₁⊗e₁, 12 of e₁⊗e₂, and so on.',
      }),
      deviationNote('(4.19) as printed has the factor (−1)ⁿ/n, which would give log(1 + y) = −y + y²/2 − …, the negative of the logarithm (for (4.20) it would give −λe₁, not the λe₁ the thesis states). This page and the core use (−1)ⁿ⁺¹/n, as iisignature does.'),
      el('div', { class: 'controls' }, el('label', {}, 'points x y (one per line)', points), el('label', {}, 'truncation', level), apply, prev, next, all),
      status,
      el('div', { class: 'figures' }, el('figure', {}, el('figcaption', { text: 'the path (blue), its chord (dashed) and the Lévy area (orange: counter-clockwise, positive; purple: negative)' }), canvas), el('div', { class: 'sig-stages' }, ...stages)),
    ),
  );

  // The step shown; the first computation opens at the address's step, a new path at step 0.
  let shown = urlInt(initial, 'sig-step', 0, STAGES.length, 0);
  let data: { s: SignatureSteps; pts: number[]; lyndon: LyndonWords } | null = null;

  const drawPath = (pts: number[], area: number, areaScale: number) => {
    const W = 420, H = 420, pad = 40;
    const ctx = hiDpiContext(canvas, W, H);
    ctx.fillStyle = '#fff';
    ctx.fillRect(0, 0, W, H);
    const xs = pts.filter((_, k) => k % 2 === 0), ys = pts.filter((_, k) => k % 2 === 1);
    const lo = [Math.min(...xs), Math.min(...ys)], hi = [Math.max(...xs), Math.max(...ys)];
    const span = Math.max(hi[0]! - lo[0]!, hi[1]! - lo[1]!) || 1;
    const X = (x: number) => pad + ((x - lo[0]!) / span) * (W - 2 * pad), Y = (y: number) => H - pad - ((y - lo[1]!) / span) * (H - 2 * pad);
    const n = xs.length;
    // The closed polygon path + chord, filled by its signed area's colour (even-odd for self-crossings).
    ctx.beginPath();
    for (let k = 0; k < n; ++k) (k ? ctx.lineTo : ctx.moveTo).call(ctx, X(xs[k]!), Y(ys[k]!));
    ctx.closePath();
    ctx.fillStyle = area >= 0 ? 'rgba(224,123,0,0.25)' : 'rgba(120,60,200,0.25)';
    ctx.fill('evenodd');
    ctx.setLineDash([5, 5]);
    ctx.strokeStyle = '#9a9aa8';
    ctx.beginPath(); ctx.moveTo(X(xs[n - 1]!), Y(ys[n - 1]!)); ctx.lineTo(X(xs[0]!), Y(ys[0]!)); ctx.stroke();
    ctx.setLineDash([]);
    ctx.strokeStyle = '#2a5bd7';
    ctx.lineWidth = 2.5;
    ctx.beginPath();
    for (let k = 0; k < n; ++k) (k ? ctx.lineTo : ctx.moveTo).call(ctx, X(xs[k]!), Y(ys[k]!));
    ctx.stroke();
    ctx.fillStyle = '#1d1d1f';
    ctx.font = LABEL_FONT;
    for (let k = 0; k < n; ++k) {
      ctx.beginPath(); ctx.arc(X(xs[k]!), Y(ys[k]!), 4, 0, 2 * Math.PI); ctx.fill();
      ctx.fillText(`x${k}`, X(xs[k]!) + 6, Y(ys[k]!) - 6);
    }
    ctx.fillText(`Lévy area [1,2] = ${num(area, areaScale)}`, pad, H - 10);
    canvas.setAttribute('aria-label', `The path through ${n} points, its chord, and its Lévy area ${num(area, areaScale)}.`);
  };

  // `length`: the 1-norm length of the path the row's tensor sums over (0: no cancellation, show as computed).
  const tensorTable = (rows: { label: string; t: Float64Array; length: number }[], d: number, L: number, id: string) => {
    const ws = words(d, L);
    const lv = levelsOf(d, L);
    return el(
      'table',
      { class: 'teach-table', id },
      el('thead', {}, el('tr', {}, el('th', { text: '' }), el('th', { text: '∅' }), ...ws.map((w) => el('th', { scope: 'col', text: w })))),
      el('tbody', {}, ...rows.map((r) => el('tr', {}, el('th', { scope: 'row', text: r.label }), ...Array.from(r.t, (v, k) => cell(v, r.length ** lv[k]!))))),
    );
  };

  const render = () => {
    if (!data) return;
    const { s, pts, lyndon } = data;
    const d = s.dim, L = s.level, n = pts.length / 2;
    const body = (k: number, ...content: HTMLElement[]) => {
      bodies[k]!.replaceChildren(...content);
      stages[k]!.hidden = k >= shown;
    };
    body(0, el('table', { class: 'teach-table', id: 'sig-increments' },
      el('thead', {}, el('tr', {}, ...['k', 'Δ_k (letter 1)', 'Δ_k (letter 2)'].map((t) => el('th', { text: t })))),
      el('tbody', {}, ...Array.from({ length: n - 1 }, (_, k) => el('tr', {}, el('th', { scope: 'row', text: String(k + 1) }), cell(s.increments[2 * k]!), cell(s.increments[2 * k + 1]!))))));
    // exp(Δ_k) is a product of coordinates (no cancellation); S_k and log S are sums of such terms.
    const ell = length1(s.increments, n - 1);
    body(1, tensorTable(s.segments.map((t, k) => ({ label: `exp(Δ_${k + 1})`, t, length: 0 })), d, L, 'sig-segments'));
    body(2, tensorTable(s.partial.map((t, k) => ({ label: `S_${k + 1}`, t, length: length1(s.increments, k + 1) })), d, L, 'sig-partial'),
      el('p', { text: `S_${n - 1} is the signature of the whole path.` }));
    const sym = Math.abs(s.log[3]!) + Math.abs(s.log[6]!);
    body(3, tensorTable([{ label: 'log S', t: s.log, length: ell }], d, L, 'sig-log'),
      el('p', { text: `Level 2 is antisymmetric, as for any Lie element: 11 and 22 vanish (|11| + |22| = ${num(sym, ell ** 2)}) and 12 = −21 = ${num(s.log[4]!, ell ** 2)}.${L >= 3 ? ' At level 3, 111 and 222 vanish too.' : ''} A coefficient of level k smaller than 10⁻¹² ℓ^k (ℓ = ${num(ell)}, the path’s length in the 1-norm) is shown as 0: it is a sum of terms of size up to about ℓ^k, and below that its rounding error is as large as the value (the CSV keeps the computed number).` }));
    body(4, el('table', { class: 'teach-table', id: 'sig-lyndon' },
      el('thead', {}, el('tr', {}, ...['Lyndon word', 'bracketing', 'coordinate'].map((t) => el('th', { text: t })))),
      el('tbody', {}, ...Array.from(s.lyndon, (v, k) => el('tr', {}, el('td', { text: Array.from(lyndon.words[k]!).join('') }), el('td', { text: lyndon.labels[k]! }), cell(v, ell ** lyndon.words[k]!.length))))),
      el('p', { text: `These ${s.lyndon.length} numbers are the log-signature (W(2, ${L}) = ${s.lyndon.length}, 4.29). The coordinate of 12 = [1,2] is the Lévy area ${num(s.lyndon[2]!, ell ** 2)}, equal to the 12-coefficient of log S because 12 is the only level-2 Lyndon word; the coordinates of 1 and 2 are the total increment.` }));
    drawPath(pts, s.lyndon[2]!, ell ** 2);
    status.textContent = shown === 0 ? 'Press “Next step” to go through the five steps.' : `Step ${shown} of 5: ${STAGES[shown - 1]}.`;
    root.dataset['sigShown'] = String(shown);
    writeState({ 'sig-step': shown });  // a shared link opens at this step
    root.dataset['sigArea'] = String(s.lyndon[2]);
    prev.disabled = shown === 0;
    next.disabled = all.disabled = shown === STAGES.length;
  };

  let token = 0;
  const load = async () => {
    const my = ++token;
    let pts: number[];
    try {
      pts = parsePlanarPoints(points.value);
    } catch (e) {
      status.textContent = (e as Error).message;
      status.setAttribute('role', 'alert');
      points.setAttribute('aria-invalid', 'true');
      return;
    }
    points.setAttribute('aria-invalid', 'false');
    status.removeAttribute('role');
    const L = Number(level.value);
    const [s, lyndon] = await Promise.all([
      client.call<SignatureSteps>('signatureSteps', [Float64Array.from(pts), { dim: 2, level: L }]),
      client.call<LyndonWords>('lyndonWords', [2, L]),
    ]);
    if (my !== token) return;
    writeState({ 'sig-points': points.value.trim().split('\n').join(';'), 'sig-level': L });
    if (data) shown = 0;
    data = { s, pts, lyndon };
    render();
    root.dataset['sigReady'] = 'true';
  };
  const run = () => void load().catch((e: unknown) => {
    status.textContent = `Error: ${e instanceof Error ? e.message : String(e)}`;
    status.setAttribute('role', 'alert');
  });
  apply.addEventListener('click', run);
  level.addEventListener('change', run);
  next.addEventListener('click', () => { shown = Math.min(STAGES.length, shown + 1); render(); });
  prev.addEventListener('click', () => { shown = Math.max(0, shown - 1); render(); });
  all.addEventListener('click', () => { shown = STAGES.length; render(); });
  await load();
}
