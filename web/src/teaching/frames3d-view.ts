// The Three.js drawing of section 1b (frames3d.ts), loaded and created only when the section is
// about to be seen: creating a WebGL renderer took 740-860 ms of the main thread (software GL),
// building the scene about 220 ms, and Three.js is most of the page's script. In SO(3) each factor
// is a moving frame (R(t)e₁, R(t)e₂, R(t)e₃ as red, green, blue arrows) with the trace of R(t)e₃;
// in SE(3) a box carried by (R(t), p(t)) with the trace of p(t). The SRVT q(t) = η/√‖η‖ (3.8) of
// the segment holding t is drawn from the frame's origin: ω (purple) and, in SE(3), v (black).
import * as THREE from 'three';
import { OrbitControls } from 'three/examples/jsm/controls/OrbitControls.js';
import type { Curve } from 'lieshape';
import { nextTask } from '../common/tasks';

const SPACING = 2.6;  // between factors along x

/** One curve of section 1b with the core's η (3.4) and SRVT (3.8) of it. */
export interface Loaded {
  curve: Curve;
  eta: { rows: number; cols: number; data: Float64Array };
  q: { rows: number; cols: number; data: Float64Array };
  factors: number;
  se3: boolean;
  /** SE(3): positions are drawn times this (so that each path spans about the unit sphere's size). */
  scale: number;
}

export interface Frames3dView {
  /** The WebGL canvas (id f3-canvas), in place of the placeholder it was created for. */
  readonly canvas: HTMLCanvasElement;
  /** Replaces the drawing by the curve `L` and fits the camera to it. */
  build(L: Loaded): void;
  /** Moves the frames to sample k and the SRVT arrows to segment `seg`, and draws. */
  show(L: Loaded, k: number, seg: number, arrows: boolean): void;
}

function arrow(color: number): THREE.ArrowHelper {
  return new THREE.ArrowHelper(new THREE.Vector3(1, 0, 0), new THREE.Vector3(), 1, color, 0.18, 0.1);
}

/** p(t_k) of factor f, times the drawing scale. */
function position(L: Loaded, k: number, f: number): THREE.Vector3 {
  const t = L.curve.translations!, o = (k * L.factors + f) * 3;
  return new THREE.Vector3(t[o]!, t[o + 1]!, t[o + 2]!).multiplyScalar(L.scale);
}

/** Creates the renderer (one task: WebGL context creation cannot be split) and, in later tasks, the scene; replaces `placeholder`. */
export async function createFrames3dView(placeholder: HTMLCanvasElement, W: number, H: number): Promise<Frames3dView> {
  const renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
  await nextTask();
  renderer.setPixelRatio(Math.min(2, window.devicePixelRatio || 1));
  renderer.setSize(W, H);
  renderer.setClearColor(0xffffff);
  const canvas = renderer.domElement;
  canvas.id = placeholder.id;
  canvas.setAttribute('role', 'img');
  canvas.setAttribute('aria-label', placeholder.getAttribute('aria-label') ?? '3-D view');
  const scene = new THREE.Scene();
  const camera = new THREE.PerspectiveCamera(40, W / H, 0.05, 100);
  camera.position.set(2.2, 2.6, 7.5);
  const controls = new OrbitControls(camera, canvas);
  scene.add(new THREE.AmbientLight(0xffffff, 0.8));
  const sun = new THREE.DirectionalLight(0xffffff, 1.2);
  sun.position.set(3, 5, 4);
  scene.add(sun);
  const content = new THREE.Group();
  scene.add(content);
  const render = () => renderer.render(scene, camera);
  controls.addEventListener('change', render);
  placeholder.replaceWith(canvas);
  await nextTask();

  let parts: { frame: THREE.Group; omega: THREE.ArrowHelper; v: THREE.ArrowHelper | null; origin: THREE.Vector3 }[] = [];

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
      parts.push({ frame, omega, v, origin });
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

  const show = (L: Loaded, k: number, seg: number, arrows: boolean) => {
    const { curve, q, factors, se3 } = L;
    const per = se3 ? 6 : 3;
    parts.forEach((p, f) => {
      const r = curve.rotations.subarray((k * factors + f) * 9, (k * factors + f) * 9 + 9);
      const pos = se3 ? position(L, k, f).add(p.origin) : p.origin.clone();
      // Row-major R: column c is R e_c.
      const m = new THREE.Matrix4().set(r[0]!, r[1]!, r[2]!, 0, r[3]!, r[4]!, r[5]!, 0, r[6]!, r[7]!, r[8]!, 0, 0, 0, 0, 1);
      p.frame.position.copy(pos);
      p.frame.quaternion.setFromRotationMatrix(m);
      const row = q.data.subarray(seg * q.cols + f * per, seg * q.cols + f * per + per);
      const w = new THREE.Vector3(row[0]!, row[1]!, row[2]!);
      p.omega.position.copy(pos);
      p.omega.setDirection(w.lengthSq() > 0 ? w.clone().normalize() : new THREE.Vector3(1, 0, 0));
      p.omega.setLength(Math.max(1e-3, 0.3 * w.length()), 0.12, 0.07);
      p.omega.visible = arrows;
      if (p.v) {
        const vv = new THREE.Vector3(row[3]!, row[4]!, row[5]!);
        p.v.position.copy(pos);
        p.v.setDirection(vv.lengthSq() > 0 ? vv.clone().normalize() : new THREE.Vector3(1, 0, 0));
        p.v.setLength(Math.max(1e-3, 0.3 * vv.length()), 0.12, 0.07);
        p.v.visible = arrows;
      }
    });
    render();
  };

  return { canvas, build, show };
}
