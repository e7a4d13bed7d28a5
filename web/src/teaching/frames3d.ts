// Section 1b of the teaching page: a curve in SO(3)ⁿ or SE(3)ⁿ in 3-D (Three.js). In SO(3) each
// factor is a moving frame (R(t)e₁, R(t)e₂, R(t)e₃ as red, green, blue arrows) with the trace of
// R(t)e₃; in SE(3) each factor is a moving rigid body (a box carried by (R(t), p(t))) with the
// trace of p(t). The SRVT q(t) = η/√‖η‖ (3.8) of the segment holding t is drawn as arrows from
// the frame's origin: its rotational part ω (purple) and, in SE(3), its translational part v
// (black). The numbers are the core's: the curve's samples and Lieshape.srvt.
import * as THREE from 'three';
import { OrbitControls } from 'three/examples/jsm/controls/OrbitControls.js';
import type { Curve } from 'lieshape';
import { el } from '../common/dom';
import type { ComputeClient } from '../compute/client';
import { hiDpiContext, LABEL_FONT } from './canvas';
import { TEACHING_DP } from './synthetic';
import { readState, urlChoice, urlInt, writeState } from './url-state';

const SAMPLES = 101;
const SPACING = 2.6;  // between factors along x

interface Loaded {
  curve: Curve;
  eta: { rows: number; cols: number; data: Float64Array };
  q: { rows: number; cols: number; data: Float64Array };
  factors: number;
  se3: boolean;
  /** SE(3): positions are drawn times this (so that each path spans about the unit sphere's size). */
  scale: number;
}

function arrow(color: number): THREE.ArrowHelper {
  return new THREE.ArrowHelper(new THREE.Vector3(1, 0, 0), new THREE.Vector3(), 1, color, 0.18, 0.1);
}

/** p(t_k) of factor f, times the drawing scale. */
function position(L: Loaded, k: number, f: number): THREE.Vector3 {
  const t = L.curve.translations!, o = (k * L.factors + f) * 3;
  return new THREE.Vector3(t[o]!, t[o + 1]!, t[o + 2]!).multiplyScalar(L.scale);
}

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
  const renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
  renderer.setPixelRatio(Math.min(2, window.devicePixelRatio || 1));
  renderer.setSize(W, H);
  renderer.setClearColor(0xffffff);
  renderer.domElement.id = 'f3-canvas';
  renderer.domElement.setAttribute('role', 'img');
  holder.append(renderer.domElement);
  const scene = new THREE.Scene();
  const camera = new THREE.PerspectiveCamera(40, W / H, 0.05, 100);
  camera.position.set(2.2, 2.6, 7.5);
  const controls = new OrbitControls(camera, renderer.domElement);
  scene.add(new THREE.AmbientLight(0xffffff, 0.8));
  const sun = new THREE.DirectionalLight(0xffffff, 1.2);
  sun.position.set(3, 5, 4);
  scene.add(sun);
  const content = new THREE.Group();
  scene.add(content);
  const render = () => renderer.render(scene, camera);
  controls.addEventListener('change', render);

  let loaded: Loaded | null = null;
  let parts: { frame: THREE.Group; omega: THREE.ArrowHelper; v: THREE.ArrowHelper | null }[] = [];

  const build = (L: Loaded) => {
    content.clear();
    parts = [];
    const { curve, factors, se3 } = L;
    for (let f = 0; f < factors; ++f) {
      const origin = new THREE.Vector3((f - (factors - 1) / 2) * SPACING, 0, 0);
      // Trace: R e3 on the sphere (SO(3)) or p (SE(3)).
      const pts: THREE.Vector3[] = [];
      for (let k = 0; k < curve.samples; ++k) {
        const r = curve.rotations.subarray((k * factors + f) * 9, (k * factors + f) * 9 + 9);
        pts.push(se3 ? position(L, k, f).add(origin) : new THREE.Vector3(r[2]!, r[5]!, r[8]!).add(origin));
      }
      content.add(new THREE.Line(new THREE.BufferGeometry().setFromPoints(pts), new THREE.LineBasicMaterial({ color: 0x2a5bd7 })));
      if (!se3) {
        const sphere = new THREE.Mesh(new THREE.SphereGeometry(1, 32, 16), new THREE.MeshBasicMaterial({ color: 0xd8d8e0, wireframe: true, transparent: true, opacity: 0.35 }));
        sphere.position.copy(origin);
        content.add(sphere);
      }
      const frame = new THREE.Group();
      // e1, e2, e3 in the frame's own coordinates; the frame's rotation is R(t).
      const axes = [arrow(0xd62728), arrow(0x2ca02c), arrow(0x1f77b4)];
      axes.forEach((a, c) => a.setDirection(new THREE.Vector3(c === 0 ? 1 : 0, c === 1 ? 1 : 0, c === 2 ? 1 : 0)));
      if (se3) {
        const box = new THREE.Mesh(new THREE.BoxGeometry(0.3, 0.18, 0.09), new THREE.MeshStandardMaterial({ color: 0xe07b00 }));
        frame.add(box);
        axes.forEach((a) => a.setLength(0.45, 0.1, 0.06));
      }
      axes.forEach((a) => frame.add(a));
      content.add(frame);
      const omega = arrow(0x7b3fbf);
      content.add(omega);
      const v = se3 ? arrow(0x1d1d1f) : null;
      if (v) content.add(v);
      parts.push({ frame, omega, v });
      frame.userData['origin'] = origin;
    }
    // Fit the view to the drawing's bounding box, seen from the front and a little above.
    const bounds = new THREE.Box3().setFromObject(content);
    const size = bounds.getSize(new THREE.Vector3()), center = bounds.getCenter(new THREE.Vector3());
    const tanV = Math.tan((camera.fov * Math.PI) / 360), tanH = tanV * camera.aspect;
    const distance = 1.45 * Math.max(size.x / 2 / tanH, size.y / 2 / tanV) + size.z;
    controls.target.copy(center);
    camera.position.copy(center).add(new THREE.Vector3(0.15, 0.3, 1).normalize().multiplyScalar(distance));
    controls.update();
  };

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
    if (!loaded) return;
    const { curve, q, factors, se3 } = loaded;
    const k = Number(time.value);
    const seg = Math.min(q.rows - 1, k);
    const per = se3 ? 6 : 3;
    const lines: string[] = [];
    const frames: number[][] = [];
    const srvt: number[][] = [];
    parts.forEach((p, f) => {
      const r = curve.rotations.subarray((k * factors + f) * 9, (k * factors + f) * 9 + 9);
      const origin = p.frame.userData['origin'] as THREE.Vector3;
      const pos = se3 ? position(loaded!, k, f).add(origin) : origin.clone();
      // Row-major R: column c is R e_c.
      const m = new THREE.Matrix4().set(r[0]!, r[1]!, r[2]!, 0, r[3]!, r[4]!, r[5]!, 0, r[6]!, r[7]!, r[8]!, 0, 0, 0, 0, 1);
      p.frame.position.copy(pos);
      p.frame.quaternion.setFromRotationMatrix(m);
      const row = q.data.subarray(seg * q.cols + f * per, seg * q.cols + f * per + per);
      const w = new THREE.Vector3(row[0]!, row[1]!, row[2]!);
      p.omega.position.copy(pos);
      p.omega.setDirection(w.lengthSq() > 0 ? w.clone().normalize() : new THREE.Vector3(1, 0, 0));
      p.omega.setLength(Math.max(1e-3, 0.3 * w.length()), 0.12, 0.07);
      p.omega.visible = showQ.checked;
      if (p.v) {
        const vv = new THREE.Vector3(row[3]!, row[4]!, row[5]!);
        p.v.position.copy(pos);
        p.v.setDirection(vv.lengthSq() > 0 ? vv.clone().normalize() : new THREE.Vector3(1, 0, 0));
        p.v.setLength(Math.max(1e-3, 0.3 * vv.length()), 0.12, 0.07);
        p.v.visible = showQ.checked;
      }
      frames.push(Array.from(r));
      srvt.push(Array.from(row));
      lines.push(`factor ${f + 1}: R e₃ = (${[r[2]!, r[5]!, r[8]!].map((x) => x.toFixed(2)).join(', ')})${se3 ? `, p = (${Array.from(curve.translations!.subarray((k * factors + f) * 3, (k * factors + f) * 3 + 3), (x) => x.toFixed(2)).join(', ')})` : ''}, |ω| of q = ${w.length().toFixed(3)}`);
    });
    status.textContent = `t = ${(k / (SAMPLES - 1)).toFixed(2)} (sample ${k}, SRVT segment ${seg}): ${lines.join('; ')}.${se3 ? ` Positions are drawn ×${loaded.scale.toPrecision(3)}.` : ''}`;
    renderer.domElement.setAttribute('aria-label', `3-D view of the curve at ${status.textContent}`);
    drawEta(seg);
    root.dataset['f3Eta'] = JSON.stringify(Array.from(loaded.eta.data.subarray(seg * loaded.eta.cols, seg * loaded.eta.cols + per)));
    root.dataset['f3Sample'] = String(k);
    root.dataset['f3Frames'] = JSON.stringify(frames);
    root.dataset['f3Srvt'] = JSON.stringify(srvt);
    render();
  };

  let token = 0;
  const load = async () => {
    const my = ++token;
    const g = group.value;
    const se3 = g.startsWith('SE3');
    const factors = g.endsWith('x3') ? 3 : 1;
    writeState({ 'f3-group': g });
    status.textContent = 'Solving (3.31)…';
    const curve = await client.call<Curve>('syntheticCurve', [se3 ? 'SE3' : 'SO3', factors, 1, SAMPLES, null]);
    const q = await client.call<{ rows: number; cols: number; data: Float64Array }>('srvt', [curve, TEACHING_DP]);
    const eta = await client.call<{ rows: number; cols: number; data: Float64Array }>('rightLogDerivative', [curve]);
    if (my !== token) return;
    let extent = 0;
    if (se3) for (const x of curve.translations!) extent = Math.max(extent, Math.abs(x));
    loaded = { curve, eta, q, factors, se3, scale: se3 && extent > 0 ? 1.2 / extent : 1 };
    build(loaded);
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
  group.addEventListener('change', () => void load().catch((e: unknown) => (status.textContent = `Error: ${e instanceof Error ? e.message : String(e)}`)));
  await load();
}
