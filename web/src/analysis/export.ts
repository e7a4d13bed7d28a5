// Exports: a matrix as CSV (the CLI's distance CSV layout: header motion,<names>), everything as
// JSON, canvases as PNG.
import { download } from '../common/dom';

function csvField(s: string): string {
  return /[",\n\r]/.test(s) ? `"${s.replace(/"/g, '""')}"` : s;
}

export function matrixCsv(names: readonly string[], m: Float64Array): string {
  const n = names.length;
  const lines = [['motion', ...names].map(csvField).join(',')];
  for (let i = 0; i < n; ++i) {
    const row = [csvField(names[i]!)];
    for (let j = 0; j < n; ++j) row.push(String(m[i * n + j]));
    lines.push(row.join(','));
  }
  return lines.join('\n') + '\n';
}

export function downloadText(filename: string, text: string, type: string): void {
  download(filename, new Blob([text], { type }));
}

export function downloadCanvas(filename: string, canvas: HTMLCanvasElement): void {
  canvas.toBlob((b) => {
    if (b) download(filename, b);
  }, 'image/png');
}

/** Plain-JSON copy of typed arrays (for JSON.stringify). */
export function plain(v: unknown): unknown {
  if (ArrayBuffer.isView(v)) return Array.from(v as unknown as ArrayLike<number>);
  if (Array.isArray(v)) return v.map(plain);
  if (v && typeof v === 'object') return Object.fromEntries(Object.entries(v).map(([k, x]) => [k, plain(x)]));
  return v;
}
