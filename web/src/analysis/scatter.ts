// cMDS scatter (thesis 5.3-5.6): one point per motion, coloured by its label, annotated with its
// k-medoids cluster number (medoids drawn with a ring); hover shows the motion.
import { byId, clear, el } from '../common/dom';
import { labelColor } from '../common/colors';

export interface ScatterData {
  names: string[];
  labels: string[];
  labelCodes: Int32Array;
  /** n x 2, row-major. */
  coordinates: Float64Array;
  clusters: Int32Array;
  medoids: Int32Array;
}

export class Scatter {
  readonly canvas: HTMLCanvasElement;
  readonly #legend: HTMLElement;
  #data: ScatterData | null = null;
  #pts: [number, number][] = [];

  constructor(wrap: HTMLElement) {
    this.canvas = el('canvas', { width: 460, height: 420, role: 'img', 'aria-label': 'classical MDS scatter plot' });
    this.#legend = el('div', { class: 'legend' });
    wrap.append(this.canvas, this.#legend);
    const tip = byId('tooltip');
    this.canvas.addEventListener('mousemove', (e) => {
      const d = this.#data;
      if (!d) return;
      const r = this.canvas.getBoundingClientRect();
      const x = ((e.clientX - r.left) * this.canvas.width) / r.width;
      const y = ((e.clientY - r.top) * this.canvas.height) / r.height;
      let best = -1, bd = 64;
      this.#pts.forEach(([px, py], i) => {
        const dd = (px - x) ** 2 + (py - y) ** 2;
        if (dd < bd) { bd = dd; best = i; }
      });
      if (best < 0) { tip.hidden = true; return; }
      tip.textContent = `${d.names[best]} (${d.labels[best]})\ncluster ${d.clusters[best]! + 1}${d.medoids.includes(best) ? ' (medoid)' : ''}`;
      tip.style.left = `${e.clientX + 14}px`;
      tip.style.top = `${e.clientY + 14}px`;
      tip.hidden = false;
    });
    this.canvas.addEventListener('mouseleave', () => (tip.hidden = true));
  }

  set(d: ScatterData): void {
    this.#data = d;
    const n = d.names.length;
    const ctx = this.canvas.getContext('2d')!;
    const W = this.canvas.width, H = this.canvas.height, pad = 36;
    ctx.fillStyle = '#fff';
    ctx.fillRect(0, 0, W, H);
    let x0 = Infinity, x1 = -Infinity, y0 = Infinity, y1 = -Infinity;
    for (let i = 0; i < n; ++i) {
      const x = d.coordinates[2 * i]!, y = d.coordinates[2 * i + 1]!;
      x0 = Math.min(x0, x); x1 = Math.max(x1, x); y0 = Math.min(y0, y); y1 = Math.max(y1, y);
    }
    const span = Math.max(x1 - x0, y1 - y0) || 1;
    const sx = (W - 2 * pad) / span;
    const cx = (x0 + x1) / 2, cy = (y0 + y1) / 2;
    this.#pts = [];
    ctx.strokeStyle = '#e3e3ea';
    ctx.beginPath();
    ctx.moveTo(pad, H / 2); ctx.lineTo(W - pad, H / 2); ctx.moveTo(W / 2, pad); ctx.lineTo(W / 2, H - pad);
    ctx.stroke();
    ctx.font = '10px system-ui, sans-serif';
    ctx.fillStyle = '#5a5a66';
    ctx.fillText('cMDS coordinate 1', W - pad - 80, H / 2 - 4);
    ctx.save(); ctx.translate(W / 2 + 12, pad + 70); ctx.rotate(-Math.PI / 2); ctx.fillText('cMDS coordinate 2', 0, 0); ctx.restore();
    for (let i = 0; i < n; ++i) {
      const px = W / 2 + (d.coordinates[2 * i]! - cx) * sx;
      const py = H / 2 - (d.coordinates[2 * i + 1]! - cy) * sx;
      this.#pts.push([px, py]);
      ctx.beginPath();
      ctx.arc(px, py, 6, 0, 2 * Math.PI);
      ctx.fillStyle = labelColor(d.labelCodes[i]!);
      ctx.fill();
      if (d.medoids.includes(i)) {
        ctx.lineWidth = 2;
        ctx.strokeStyle = '#1d1d1f';
        ctx.beginPath();
        ctx.arc(px, py, 9, 0, 2 * Math.PI);
        ctx.stroke();
      }
      ctx.fillStyle = '#1d1d1f';
      ctx.font = '10px system-ui, sans-serif';
      ctx.fillText(String(d.clusters[i]! + 1), px + 8, py - 6);
    }
    clear(this.#legend);
    const seen = new Set<number>();
    d.labelCodes.forEach((c, i) => {
      if (seen.has(c)) return;
      seen.add(c);
      this.#legend.append(el('span', {}, el('span', { class: 'swatch', style: `background:${labelColor(c)}` }), d.labels[i]!));
    });
    this.#legend.append(el('span', { text: '· number = k-medoids cluster, ring = medoid' }));
  }
}
