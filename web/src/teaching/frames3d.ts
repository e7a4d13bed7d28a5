// Section 1b of the teaching page: a curve in SO(3)ⁿ or SE(3)ⁿ in 3-D — moving frames, rigid
// bodies and the SRVT arrows (frames3d-view.ts) — and η (3.4) of factor 1 against t. The numbers
// are the core's: the curve's samples, Lieshape.rightLogDerivative and Lieshape.srvt. The controls
// and the fragment's values are set up with the page; the drawing (Three.js, its WebGL renderer
// and the curves it shows) only when the section is about to be seen or is first used, so that
// opening the page does not block it (until then a placeholder says so).
import type { Curve } from 'lieshape';
import { el, whenNearViewport } from '../common/dom';
import type { ComputeClient } from '../compute/client';
import { hiDpiContext, LABEL_FONT } from './canvas';
import type { Frames3dView, Loaded } from './frames3d-view';
import { TEACHING_DP } from './synthetic';
import { nextTask } from '../common/tasks';
import { readState, urlChoice, urlInt, writeState } from './url-state';

const SAMPLES = 101;
/** How far below (or above) the window the section starts being drawn: by the time it is seen it is ready. */
const AHEAD = '600px 0px';

export async function mountFrames3d(root: HTMLElement, client: ComputeClient): Promise<void> {
  const initial = readState();
  const group = el('select', { id: 'f3-group' }, ...[['SO3', 'SO(3)'], ['SE3', 'SE(3)'], ['SO3x3', 'SO(3)³'], ['SE3x3', 'SE(3)³']].map(([v, t]) => el('option', { value: v!, text: t! })));
  group.value = urlChoice(initial, 'f3-group', ['SO3', 'SE3', 'SO3x3', 'SE3x3'], 'SO3');
  const time = el('input', { type: 'range', min: 0, max: SAMPLES - 1, step: 1, value: urlInt(initial, 'f3-time', 0, SAMPLES - 1, 0), id: 'f3-time', 'aria-label': 'time sample k (t = k / 100)' });
  const play = el('button', { type: 'button', id: 'f3-play', text: '▶ Play' });
  const showQ = el('input', { type: 'checkbox', id: 'f3-srvt', checked: true });
  const holder = el('div', { class: 'frames3d', id: 'f3-view' });
  const etaCanvas = el('canvas', { id: 'f3-eta', role: 'img', 'aria-label': 'the right logarithmic derivative against time' });
  const status = el('p', { class: 'summary', 'aria-live': 'polite', id: 'f3-status' });
  root.append(
    el(
      'article',
      { class: 'teach', id: 'frames-section' },
      el('h2', { text: '1b. The same curves in 3-D: moving frames, rigid bodies and the SRVT' }),
      el('p', {
        text:
          'A curve in SO(3) is a rotation R(t) for every time t: drawn as the moving frame R(t)e₁, R(t)e₂, R(t)e₃ (red, green, blue), with the path of R(t)e₃ on the unit sphere. A curve in SE(3) is a pose (R(t), p(t)): drawn as a rigid box carried along its path p(t). A product SO(3)³ or SE(3)³ is three such factors side by side — as the joints of a skeleton. The right logarithmic derivative η_k = log(c_{k+1} c_k⁻¹)/(s_{k+1} − s_k) (3.4) is the velocity of segment k carried back to the identity from the right — for SO(3) its ω is the angular velocity in world axes — and is plotted below against t (factor 1). The purple arrow is the rotational part ω of the SRVT q(t) = η(t)/√‖η(t)‖ (3.8) on the segment holding t; in SE(3) the black arrow is its translational part v. Both arrows are drawn at the frame’s origin in world axes, scaled by 0.3. Drag to rotate the view, scroll to zoom.',
      }),
      el('div', { class: 'controls' }, el('label', {}, 'group', group), el('label', {}, 'time', time), play, el('label', {}, showQ, ' SRVT arrows')),
      status,
      el('figure', {}, el('figcaption', { text: 'c₁^eq (and c₂^eq, c₃^eq for the products) in 3-D; the legend is in the text above' }), holder),
      el('figure', {}, el('figcaption', { text: 'η_k (3.4) of factor 1 against t: ω₁, ω₂, ω₃ (solid), v₁, v₂, v₃ in SE(3) (dashed); the grey line is the slider’s time' }), etaCanvas),
    ),
  );

  const W = 900, H = 380;
  // Until the section is near the window: a 2-D canvas in place of the WebGL one (same id, so the
  // figure's PNG export is in place), saying what will be drawn and when.
  const placeholder = el('canvas', { id: 'f3-canvas', role: 'img', 'aria-label': '3-D view of the curve: drawn when this section is scrolled into view' });
  holder.append(placeholder);
  {
    const ctx = hiDpiContext(placeholder, W, H);
    ctx.fillStyle = '#f2f3f7';
    ctx.fillRect(0, 0, W, H);
    ctx.fillStyle = '#5a5a66';
    ctx.textAlign = 'center';
    ctx.fillText('The 3-D view is drawn when this section is scrolled into view.', W / 2, H / 2);
  }
  root.dataset['f3View'] = 'waiting';
  status.textContent = 'The 3-D view and η are computed and drawn when this section is scrolled into view.';

  let view: Frames3dView | null = null;
  let loaded: Loaded | null = null;

  // eta_k of factor 1 against the segment midpoints, with axes, ticks and a marker at segment `seg`.
  const drawEta = (seg: number) => {
    if (!loaded) return;
    const { eta, se3 } = loaded;
    const per = se3 ? 6 : 3;
    const W = 900, H = 260, pl = 56, pr = 16, pt = 14, pb = 40;
    const ctx = hiDpiContext(etaCanvas, W, H);
    ctx.fillStyle = '#fff';
    ctx.fillRect(0, 0, W, H);
    let lo = Infinity, hi = -Infinity;
    for (let k = 0; k < eta.rows; ++k)
      for (let c = 0; c < per; ++c) {
        const v = eta.data[k * eta.cols + c]!;
        lo = Math.min(lo, v);
        hi = Math.max(hi, v);
      }
    if (!(hi > lo)) hi = lo + 1;
    const X = (t: number) => pl + t * (W - pl - pr), Y = (v: number) => pt + ((hi - v) / (hi - lo)) * (H - pt - pb);
    ctx.strokeStyle = '#9a9aa8';
    ctx.strokeRect(X(0), Y(hi), X(1) - X(0), Y(lo) - Y(hi));
    if (lo < 0 && hi > 0) {
      ctx.beginPath(); ctx.moveTo(X(0), Y(0)); ctx.lineTo(X(1), Y(0)); ctx.stroke();
    }
    const colours = ['#d62728', '#2ca02c', '#1f77b4'];
    for (let c = 0; c < per; ++c) {
      ctx.strokeStyle = colours[c % 3]!;
      ctx.lineWidth = 2;
      ctx.setLineDash(c >= 3 ? [6, 4] : []);
      ctx.beginPath();
      for (let k = 0; k < eta.rows; ++k) {
        const x = X((k + 0.5) / eta.rows), y = Y(eta.data[k * eta.cols + c]!);
        if (k) ctx.lineTo(x, y);
        else ctx.moveTo(x, y);
      }
      ctx.stroke();
    }
    ctx.setLineDash([]);
    ctx.strokeStyle = '#5a5a66';
    ctx.beginPath(); ctx.moveTo(X((seg + 0.5) / eta.rows), Y(hi)); ctx.lineTo(X((seg + 0.5) / eta.rows), Y(lo)); ctx.stroke();
    ctx.fillStyle = '#1d1d1f';
    ctx.font = LABEL_FONT;
    ctx.textAlign = 'center';
    for (const t of [0, 0.25, 0.5, 0.75, 1]) ctx.fillText(String(t), X(t), H - pb + 20);
    ctx.fillText('t', X(0.5), H - 4);
    ctx.textAlign = 'right';
    for (const v of [lo, (lo + hi) / 2, hi]) ctx.fillText(v.toPrecision(2), pl - 6, Y(v) + 5);
    ctx.textAlign = 'left';
    const row = Array.from(eta.data.subarray(seg * eta.cols, seg * eta.cols + per), (v) => v.toFixed(2));
    etaCanvas.setAttribute('aria-label', `η of factor 1 against t, from ${lo.toPrecision(3)} to ${hi.toPrecision(3)}; at segment ${seg}: (${row.join(', ')}).`);
  };

  const show = () => {
    if (!loaded || !view) return;
    const { curve, q, factors, se3 } = loaded;
    const k = Number(time.value);
    const seg = Math.min(q.rows - 1, k);
    const per = se3 ? 6 : 3;
    const lines: string[] = [];
    const frames: number[][] = [];
    const srvt: number[][] = [];
    for (let f = 0; f < factors; ++f) {
      const r = curve.rotations.subarray((k * factors + f) * 9, (k * factors + f) * 9 + 9);
      const row = q.data.subarray(seg * q.cols + f * per, seg * q.cols + f * per + per);
      frames.push(Array.from(r));
      srvt.push(Array.from(row));
      lines.push(`factor ${f + 1}: R e₃ = (${[r[2]!, r[5]!, r[8]!].map((x) => x.toFixed(2)).join(', ')})${se3 ? `, p = (${Array.from(curve.translations!.subarray((k * factors + f) * 3, (k * factors + f) * 3 + 3), (x) => x.toFixed(2)).join(', ')})` : ''}, |ω| of q = ${Math.hypot(row[0]!, row[1]!, row[2]!).toFixed(3)}`);
    }
    status.textContent = `t = ${(k / (SAMPLES - 1)).toFixed(2)} (sample ${k}, SRVT segment ${seg}): ${lines.join('; ')}.${se3 ? ` Positions are drawn ×${loaded.scale.toPrecision(3)}.` : ''}`;
    view.canvas.setAttribute('aria-label', `3-D view of the curve at ${status.textContent}`);
    drawEta(seg);
    root.dataset['f3Eta'] = JSON.stringify(Array.from(loaded.eta.data.subarray(seg * loaded.eta.cols, seg * loaded.eta.cols + per)));
    root.dataset['f3Sample'] = String(k);
    root.dataset['f3Frames'] = JSON.stringify(frames);
    root.dataset['f3Srvt'] = JSON.stringify(srvt);
    view.show(loaded, k, seg, showQ.checked);
  };

  let token = 0;
  const load = async () => {
    const my = ++token;
    const g = group.value;
    const se3 = g.startsWith('SE3');
    const factors = g.endsWith('x3') ? 3 : 1;
    writeState({ 'f3-group': g });
    status.removeAttribute('role');
    status.textContent = 'Solving (3.31)…';
    const curve = await client.call<Curve>('syntheticCurve', [se3 ? 'SE3' : 'SO3', factors, 1, SAMPLES, null]);
    const q = await client.call<{ rows: number; cols: number; data: Float64Array }>('srvt', [curve, TEACHING_DP]);
    const eta = await client.call<{ rows: number; cols: number; data: Float64Array }>('rightLogDerivative', [curve]);
    if (my !== token) return;
    let extent = 0;
    if (se3) for (const x of curve.translations!) extent = Math.max(extent, Math.abs(x));
    loaded = { curve, eta, q, factors, se3, scale: se3 && extent > 0 ? 1.2 / extent : 1 };
    view!.build(loaded);
    // The first drawing (Three.js compiles its shaders) in a task of its own.
    await nextTask();
    if (my !== token) return;
    show();
    root.dataset['f3Ready'] = 'true';
    root.dataset['f3Group'] = g;
  };

  let timer = 0;
  const stop = () => {
    if (timer) clearInterval(timer);
    timer = 0;
    play.textContent = '▶ Play';
    keepTime();
  };
  // The slider's sample is part of the address (not on every frame of Play: one history
  // update per 60 ms tick would run into the browser's limit on them).
  const keepTime = () => writeState({ 'f3-time': time.value });
  play.addEventListener('click', () => {
    if (timer) return stop();
    play.textContent = '⏸ Pause';
    timer = window.setInterval(() => {
      time.value = String((Number(time.value) + 1) % SAMPLES);
      show();
    }, 60);
  });
  time.addEventListener('input', show);
  time.addEventListener('change', keepTime);
  showQ.addEventListener('change', show);
  const failed = (e: unknown) => {
    status.textContent = `Error: ${e instanceof Error ? e.message : String(e)}`;
    status.setAttribute('role', 'alert');
  };
  group.addEventListener('change', () => {
    if (view) void load().catch(failed);
    else writeState({ 'f3-group': group.value });
  });
  // The fragment's group as used (a bad value is replaced now, as the other sections do).
  writeState({ 'f3-group': group.value });

  // The drawing, once: when the section comes within AHEAD of the window, or is first used (a
  // control focused from the keyboard, a click), whichever is first.
  const section = root.querySelector<HTMLElement>('#frames-section')!;
  let started = false;
  const start = () => {
    if (started) return;
    started = true;
    stopWatching();
    section.removeEventListener('focusin', start);
    section.removeEventListener('pointerdown', start);
    root.dataset['f3View'] = 'loading';
    status.textContent = 'Loading the 3-D view…';
    void (async () => {
      const { createFrames3dView } = await import('./frames3d-view');
      view = await createFrames3dView(placeholder, W, H);
      root.dataset['f3View'] = 'ready';
      await load();
    })().catch(failed);
  };
  const stopWatching = whenNearViewport(section, AHEAD, start);
  section.addEventListener('focusin', start);
  section.addEventListener('pointerdown', start);
}
