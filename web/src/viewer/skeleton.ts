// Three.js view of skeletons (bone segments + joints) side by side on a ground grid, with orbit
// controls: two for a pair, or a mean and all members of a class. Poses come from the compute worker's forward kinematics (frames x bones x 6 floats:
// bone start xyz, end xyz; metres, Y up). Renders on demand (pose or camera change).
import * as THREE from 'three';
import { OrbitControls } from 'three/examples/jsm/controls/OrbitControls.js';
import { nextTask } from '../common/tasks';

export interface Clip {
  positions: Float32Array;
  bones: number;
  frames: number;
}

const COLORS = [0x2a5bd7, 0xe07b00];

class SkeletonMesh {
  readonly group = new THREE.Group();
  readonly #lines: THREE.LineSegments;
  readonly #joints: THREE.Points;
  #clip: Clip | null = null;
  #origin = new THREE.Vector3();

  constructor(color: number) {
    const g = new THREE.BufferGeometry();
    this.#lines = new THREE.LineSegments(g, new THREE.LineBasicMaterial({ color }));
    const pg = new THREE.BufferGeometry();
    this.#joints = new THREE.Points(pg, new THREE.PointsMaterial({ color, size: 0.045 }));
    this.group.add(this.#lines, this.#joints);
  }

  setClip(clip: Clip | null, offsetX: number): void {
    this.#clip = clip;
    this.group.visible = clip !== null;
    if (!clip) return;
    const b = clip.bones;
    const geo = new THREE.BufferGeometry();
    geo.setAttribute('position', new THREE.BufferAttribute(new Float32Array(b * 6), 3));
    this.#lines.geometry.dispose();
    this.#lines.geometry = geo;
    const pg = new THREE.BufferGeometry();
    pg.setAttribute('position', new THREE.BufferAttribute(new Float32Array(b * 3), 3));
    this.#joints.geometry.dispose();
    this.#joints.geometry = pg;
    // Start each clip at the origin of its lane (root of frame 0 on the floor point (offsetX, 0)).
    const p = clip.positions;
    this.#origin.set(p[0]! - offsetX, 0, p[2]!);
  }

  /** Pose at fractional frame f (linear interpolation between neighbouring frames). */
  pose(f: number): void {
    const c = this.#clip;
    if (!c) return;
    const fc = Math.min(c.frames - 1, Math.max(0, f));
    const f0 = Math.floor(fc);
    const f1 = Math.min(c.frames - 1, f0 + 1);
    const w = fc - f0;
    const stride = c.bones * 6;
    const src = c.positions;
    const line = this.#lines.geometry.getAttribute('position') as THREE.BufferAttribute;
    const pts = this.#joints.geometry.getAttribute('position') as THREE.BufferAttribute;
    const L = line.array as Float32Array;
    const P = pts.array as Float32Array;
    const o = [this.#origin.x, this.#origin.y, this.#origin.z];
    for (let k = 0; k < c.bones * 6; ++k) {
      const v = (1 - w) * src[f0 * stride + k]! + w * src[f1 * stride + k]!;
      L[k] = v - o[k % 3]!;
    }
    for (let b = 0; b < c.bones; ++b) for (let i = 0; i < 3; ++i) P[3 * b + i] = L[6 * b + 3 + i]!;
    line.needsUpdate = true;
    pts.needsUpdate = true;
    this.#lines.geometry.computeBoundingSphere();
  }
}

export class SkeletonView {
  readonly renderer: THREE.WebGLRenderer;
  readonly #scene = new THREE.Scene();
  readonly #camera: THREE.PerspectiveCamera;
  readonly #controls: OrbitControls;
  readonly #skeletons = [new SkeletonMesh(COLORS[0]!), new SkeletonMesh(COLORS[1]!)];
  /** Lanes between skeletons (metres along x). */
  static readonly SPACING = 1.0;
  #lanes = 2;
  #pending = false;
  #visible = false;
  #dirty = true;

  /**
   * A view in `container`, made over several tasks (the renderer, its shaders, the first frame),
   * so that none holds the page's main thread long.
   */
  static async create(container: HTMLElement): Promise<SkeletonView> {
    const view = new SkeletonView(container);
    await nextTask();
    view.#warm();
    await nextTask();
    view.#observe(container);
    return view;
  }

  private constructor(container: HTMLElement) {
    this.renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
    this.renderer.setPixelRatio(Math.min(2, window.devicePixelRatio));
    const w = container.clientWidth || 800, h = container.clientHeight || 420;
    this.renderer.setSize(w, h);
    container.append(this.renderer.domElement);
    this.renderer.domElement.setAttribute('aria-label', 'skeletons A (blue) and B (orange)');
    this.#scene.background = new THREE.Color(0xf2f3f7);
    this.#camera = new THREE.PerspectiveCamera(45, w / h, 0.05, 100);
    this.#camera.position.set(0.8, 1.3, 3.4);
    this.#controls = new OrbitControls(this.#camera, this.renderer.domElement);
    this.#controls.target.set(0, 0.9, 0);
    this.#controls.update();
    this.#controls.addEventListener('change', () => this.render());
    const grid = new THREE.GridHelper(10, 20, 0x9a9aa8, 0xd0d0d8);
    this.#scene.add(grid);
    for (const s of this.#skeletons) this.#scene.add(s.group);
  }

  /** Compiles every shader now (when the view is made), not in the middle of a computation later. */
  #warm(): void {
    const dummy: Clip = { positions: new Float32Array(6), bones: 1, frames: 1 };
    for (const s of this.#skeletons) s.setClip(dummy, 0);
    this.renderer.compile(this.#scene, this.#camera);
    this.renderer.render(this.#scene, this.#camera);
    for (const s of this.#skeletons) s.setClip(null, 0);
  }

  #observe(container: HTMLElement): void {
    // Render only while on screen.
    new IntersectionObserver((entries) => {
      this.#visible = entries.some((e) => e.isIntersecting);
      if (this.#visible && this.#dirty) this.render();
    }).observe(container);
    new ResizeObserver(() => {
      const cw = container.clientWidth, ch = container.clientHeight;
      if (!cw || !ch) return;
      this.renderer.setSize(cw, ch);
      this.#camera.aspect = cw / ch;
      this.#camera.updateProjectionMatrix();
      this.render();
    }).observe(container);
    this.render();
  }

  /**
   * Shows clips side by side (null hides a lane): the first in blue, the others in orange; two
   * clips stand 2 m apart, more stand SPACING apart, centred on the origin.
   */
  setClips(...clips: (Clip | null)[]): void {
    while (this.#skeletons.length < clips.length) {
      const mesh = new SkeletonMesh(COLORS[1]!);
      this.#skeletons.push(mesh);
      this.#scene.add(mesh.group);
    }
    const n = clips.filter((c) => c !== null).length;
    this.renderer.domElement.dataset['skeletons'] = String(n);
    const spacing = n <= 2 ? 2.0 : SkeletonView.SPACING;
    let lane = 0;
    this.#skeletons.forEach((mesh, k) => {
      const clip = clips[k] ?? null;
      mesh.setClip(clip, clip ? (n === 1 ? 0 : (lane++ - (n - 1) / 2) * spacing) : 0);
    });
    // Step back far enough to see every lane (only when their number changes: a user's orbit stays).
    if (Math.max(n, 2) !== this.#lanes) {
      this.#lanes = Math.max(n, 2);
      const width = (this.#lanes - 1) * spacing;
      this.#camera.position.set(0.8, 1.3 + 0.1 * width, Math.max(3.4, 1.1 * width + 1.2));
      this.#controls.update();
    }
  }

  /** Poses the skeletons at fractional frames (in their own clips) and renders. */
  pose(...frames: number[]): void {
    frames.forEach((f, k) => this.#skeletons[k]?.pose(f));
    this.render();
  }

  render(): void {
    if (!this.#visible) {
      this.#dirty = true;
      return;
    }
    this.#dirty = false;
    if (this.#pending) return;
    this.#pending = true;
    requestAnimationFrame(() => {
      this.#pending = false;
      this.renderer.render(this.#scene, this.#camera);
    });
  }
}
