// The "Skeleton viewer" section: choose motions A and B, play them side by side either as
// recorded (raw: real time, each at its own frame rate, the shorter one holding its last frame)
// or with B time-warped by the DP's phi so matching phases coincide (B is shown at phi(t) when A
// is at normalised time t, over A's duration); scrubber, speed, orbit camera, phi plot.
import type { Curve } from 'lieshape';
import { byId, clear, el } from '../common/dom';
import { clipCurves, type ComputeClient, describeError, overPresetJoints } from '../compute/client';
import type { Motion, MotionStore } from '../load/motions';
import { alignOptions, type CurveOptions, curveOptions, type Method } from '../analysis/method';
import { drawPhi, evalPhi } from './phiPlot';
import { LazySkeletonView } from './lazy_view';
import type { Clip } from './skeleton';

export interface ViewerPanel {
  /** `curve`: the DP curves the pair was compared with (the matrix's), aligned over the same joints. */
  showPair(a: number, b: number, mode?: 'raw' | 'aligned', curve?: CurveOptions): Promise<void>;
  /** Motion a (its range) and frames [start, end) of motion b's whole file, time-aligned. */
  showMatch(a: number, b: number, start: number, end: number): Promise<void>;
}

export function mountViewer(store: MotionStore, client: ComputeClient, method: () => Method): ViewerPanel {
  const selA = byId<HTMLSelectElement>('viewer-a');
  const selB = byId<HTMLSelectElement>('viewer-b');
  const play = byId<HTMLButtonElement>('play');
  const speed = byId<HTMLSelectElement>('speed');
  const timeline = byId<HTMLInputElement>('timeline');
  const status = byId('viewer-status');
  const phiCanvas = byId<HTMLCanvasElement>('phi-plot');
  const modeInputs = [...document.querySelectorAll<HTMLInputElement>('input[name=viewer-mode]')];
  const container = byId('viewer-canvas');
  const view = new LazySkeletonView(container, (e) => container.append(el('p', { text: `3D view unavailable (WebGL): ${describeError(e)}` })));

  const cache = new Map<string, Promise<Clip>>();
  let clipA: Clip | null = null, clipB: Clip | null = null;
  let motionA: Motion | null = null, motionB: Motion | null = null;
  let phi: { grid: Float64Array; phi: Float64Array; key: string; distance: number } | null = null;
  let t = 0;
  let playing = false;
  let last = 0;
  let token = 0;
  /** A search match shown as B instead of B's own range (cleared when the user picks B). */
  let windowB: { id: number; start: number; end: number } | null = null;
  /** The curves the matrix compared the shown pair with (cleared when the user picks A or B). */
  let given: CurveOptions | null = null;

  const mode = (): 'raw' | 'aligned' => (modeInputs.find((i) => i.checked)?.value === 'aligned' ? 'aligned' : 'raw');

  const clipOf = (m: Motion): Promise<Clip> => {
    const key = `${m.id}:${m.start}:${m.end}`;
    let p = cache.get(key);
    if (!p) {
      p = client.call<Float32Array>('positions', [m.id, m.start, m.end], { worker: m.worker }).then((positions) => ({ positions, bones: m.bones.length, frames: m.end - m.start }));
      p.catch(() => cache.delete(key));
      cache.set(key, p);
    }
    return p;
  };

  const fillSelects = () => {
    const ready = store.motions.filter((m) => m.status === 'ok');
    for (const [sel, fallback] of [[selA, 0], [selB, 1]] as const) {
      const prev = sel.value;
      clear(sel);
      sel.append(el('option', { value: '', text: sel === selB ? '(none)' : '(choose)' }));
      for (const m of ready) sel.append(el('option', { value: String(m.id), text: `${m.name} — ${m.label}` }));
      if (ready.some((m) => String(m.id) === prev)) sel.value = prev;
      else if (ready[fallback]) sel.value = String(ready[fallback]!.id);
    }
  };

  // Seconds from a clip's first frame to its last.
  const duration = (c: Clip | null, m: Motion | null) => (c && m ? Math.max(1, c.frames - 1) / m.frameRate : 0);
  // What the timeline's t in [0, 1] spans: A's duration (aligned), or the longer clip's (raw).
  const span = () => Math.max(duration(clipA, motionA), mode() === 'raw' ? duration(clipB, motionB) : 0) || 1;

  // The frames shown at t, fractional, and each clip's normalised time.
  const frames = () => {
    const a = clipA, b = clipB;
    if (mode() === 'aligned') {
      const tb = phi ? evalPhi(phi.grid, phi.phi, t) : t;
      return { fa: a ? t * (a.frames - 1) : 0, fb: b ? tb * (b.frames - 1) : 0, ta: t, tb, seconds: t * span() };
    }
    const seconds = t * span();
    const at = (c: Clip | null, m: Motion | null) => (c && m ? Math.min(c.frames - 1, seconds * m.frameRate) : 0);
    const fa = at(a, motionA), fb = at(b, motionB);
    return { fa, fb, ta: a ? fa / Math.max(1, a.frames - 1) : 0, tb: b ? fb / Math.max(1, b.frames - 1) : 0, seconds };
  };

  const update = () => {
    const { fa, fb, ta, tb, seconds } = frames();
    view.pose(fa, fb);
    timeline.value = String(Math.round(t * 1000));
    drawPhi(phiCanvas, phi?.grid ?? null, phi?.phi ?? null, ta, mode() === 'aligned' ? null : tb);
    if (motionA) {
      const a = `A ${motionA.name} frame ${motionA.start + Math.round(fa)}`;
      const b = motionB && clipB ? ` · B ${motionB.name} frame ${motionB.start + Math.round(fb)} (t = ${tb.toFixed(3)})` : '';
      const d = phi && mode() === 'aligned' ? ` · d_S* = ${phi.distance.toPrecision(4)}` : ` · ${seconds.toFixed(2)} s`;
      status.textContent = `${a}${b}${d}`;
    }
  };

  const ensurePhi = async (my: number) => {
    if (mode() !== 'aligned' || !motionA || !motionB) return;
    const m = method();
    // The given curves while the method still asks for that kind of curve; else the preset's over
    // the joints both clips have (rigs of other tools lack some: a curve over all is refused).
    const wanted = curveOptions(m);
    const base = (c: CurveOptions) => JSON.stringify({ ...c, joints: undefined });
    const curve = given && base(given) === base(wanted) ? given : (await overPresetJoints(client, [motionA, motionB], wanted, 'dp')).curve;
    if (my !== token) return;
    const key = `${motionA.id}:${motionA.start}:${motionA.end}|${motionB.id}:${motionB.start}:${motionB.end}|${JSON.stringify(alignOptions(m))}|${JSON.stringify(curve)}`;
    if (phi?.key === key) return;
    status.textContent = 'Aligning B to A (DP)…';
    const curves = await clipCurves<Curve>(client, [motionA, motionB], curve);
    const r = await client.call<{ grid: Float64Array; phi: Float64Array; distance: number }>('align', [curves[0], curves[1], alignOptions(m)]);
    if (my !== token) return;
    phi = { grid: r.grid, phi: r.phi, key, distance: r.distance };
  };

  let shownKey = '';
  const load = async () => {
    const my = ++token;
    motionA = store.byId(Number(selA.value)) ?? null;
    motionB = selB.value ? store.byId(Number(selB.value)) ?? null : null;
    if (motionB && windowB?.id === motionB.id) motionB = { ...motionB, start: windowB.start, end: windowB.end };
    shownKey = `${motionA?.id}:${motionA?.start}:${motionA?.end}|${motionB?.id}:${motionB?.start}:${motionB?.end}`;
    if (motionA?.status !== 'ok') motionA = null;
    if (motionB?.status !== 'ok') motionB = null;
    try {
      const [a, b] = await Promise.all([motionA ? clipOf(motionA) : null, motionB ? clipOf(motionB) : null]);
      if (my !== token) return;
      clipA = a;
      clipB = b;
      view.setClips(a, b);
      if (!motionA) status.textContent = 'Load motions to view them.';
      await ensurePhi(my);
      if (my !== token) return;
      update();
    } catch (e) {
      if (my === token) status.textContent = `Viewer: ${describeError(e)}`;
    }
  };

  const tick = (now: number) => {
    if (!playing) return;
    const dt = (now - last) / 1000;
    last = now;
    t += (dt * Number(speed.value)) / span();
    if (t > 1) t -= Math.floor(t);
    update();
    requestAnimationFrame(tick);
  };
  const setPlaying = (on: boolean) => {
    playing = on && clipA !== null;
    play.textContent = playing ? 'Pause' : 'Play';
    play.setAttribute('aria-pressed', String(playing));
    if (playing) {
      last = performance.now();
      requestAnimationFrame(tick);
    }
  };
  play.addEventListener('click', () => setPlaying(!playing));
  timeline.addEventListener('input', () => {
    t = Number(timeline.value) / 1000;
    update();
  });
  selA.addEventListener('change', () => {
    windowB = null;
    given = null;
    void load();
  });
  selB.addEventListener('change', () => {
    windowB = null;
    given = null;
    void load();
  });
  for (const i of modeInputs) i.addEventListener('change', () => void load());

  // Refresh the motion lists (and the shown clips) once things settle, not on every change.
  let lastSig = '';
  let timer = 0;
  store.addEventListener('change', () => {
    clearTimeout(timer);
    timer = window.setTimeout(() => {
      const sig = store.motions.map((m) => `${m.id}:${m.status}:${m.start}:${m.end}:${m.label}`).join(',');
      if (sig === lastSig) return;
      lastSig = sig;
      fillSelects();
      const a = store.byId(Number(selA.value)), b = store.byId(Number(selB.value));
      const key = `${a?.id}:${a?.start}:${a?.end}|${b?.id}:${windowB?.id === b?.id ? windowB?.start : b?.start}:${windowB?.id === b?.id ? windowB?.end : b?.end}`;
      if (key !== shownKey) void load();
    }, 250);
  });
  fillSelects();
  drawPhi(phiCanvas, null, null, 0, 0);

  return {
    async showMatch(a, b, start, end) {
      windowB = { id: b, start, end };
      given = null;
      selA.value = String(a);
      selB.value = String(b);
      for (const i of modeInputs) i.checked = i.value === 'aligned';
      t = 0;
      await load();
      byId('viewer-section').scrollIntoView({ behavior: 'smooth', block: 'start' });
    },
    async showPair(a, b, m = 'aligned', curve) {
      windowB = null;
      given = curve ?? null;
      selA.value = String(a);
      selB.value = String(b);
      for (const i of modeInputs) i.checked = i.value === m;
      t = 0;
      await load();
      byId('viewer-section').scrollIntoView({ behavior: 'smooth', block: 'start' });
    },
  };
}
