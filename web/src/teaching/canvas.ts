// Canvases of the teaching page, sharp on projectors and HiDPI screens: the backing store is
// devicePixelRatio times the CSS size, and drawing code works in CSS pixels. Labels are drawn at
// LABEL_FONT (>= 16 CSS px, readable from the back of a lecture hall).
export const LABEL_FONT = '16px system-ui, sans-serif';

/** Sizes `canvas` to cssWidth x cssHeight CSS pixels at the device pixel ratio; returns its 2-D context in CSS pixels. */
export function hiDpiContext(canvas: HTMLCanvasElement, cssWidth: number, cssHeight: number): CanvasRenderingContext2D {
  const dpr = Math.max(1, globalThis.devicePixelRatio || 1);
  const w = Math.round(cssWidth * dpr), h = Math.round(cssHeight * dpr);
  if (canvas.width !== w || canvas.height !== h) {
    canvas.width = w;
    canvas.height = h;
  }
  canvas.style.width = `${cssWidth}px`;
  canvas.style.height = `${cssHeight}px`;
  canvas.dataset['dpr'] = String(dpr);
  const ctx = canvas.getContext('2d')!;
  ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
  ctx.font = LABEL_FONT;
  return ctx;
}

/** A warp plot on [0, 1]²: white background, frame, identity (dashed), ticks 0, ½, 1, axis labels s and φ(s). */
export interface WarpPlot {
  ctx: CanvasRenderingContext2D;
  X: (x: number) => number;
  Y: (y: number) => number;
  /** Draws the polyline (xs[k], ys[k]). */
  line: (xs: ArrayLike<number>, ys: ArrayLike<number>, colour: string, width: number, dash?: readonly number[]) => void;
}

export function warpPlot(canvas: HTMLCanvasElement, W: number, H: number, pad: number): WarpPlot {
  const ctx = hiDpiContext(canvas, W, H);
  const X = (x: number) => pad + x * (W - 1.5 * pad), Y = (y: number) => H - pad - y * (H - 1.5 * pad);
  ctx.fillStyle = '#fff';
  ctx.fillRect(0, 0, W, H);
  ctx.strokeStyle = '#9a9aa8';
  ctx.strokeRect(X(0), Y(1), X(1) - X(0), Y(0) - Y(1));
  ctx.setLineDash([4, 4]);
  ctx.beginPath(); ctx.moveTo(X(0), Y(0)); ctx.lineTo(X(1), Y(1)); ctx.stroke();
  ctx.setLineDash([]);
  ctx.fillStyle = '#1d1d1f';
  ctx.font = LABEL_FONT;
  ctx.textAlign = 'center';
  for (const t of [0, 0.5, 1]) ctx.fillText(String(t), X(t), Y(0) + 20);
  ctx.fillText('s', X(0.5), H - 6);
  ctx.textAlign = 'right';
  for (const t of [0, 0.5, 1]) ctx.fillText(String(t), X(0) - 6, Y(t) + 5);
  ctx.textAlign = 'left';
  ctx.fillText('φ(s)', 4, Math.max(16, Y(1) - 6));  // above the axis, clear of the tick labels
  const line = (xs: ArrayLike<number>, ys: ArrayLike<number>, colour: string, width: number, dash: readonly number[] = []) => {
    ctx.strokeStyle = colour;
    ctx.lineWidth = width;
    ctx.setLineDash([...dash]);
    ctx.beginPath();
    for (let k = 0; k < xs.length; ++k) (k ? ctx.lineTo : ctx.moveTo).call(ctx, X(xs[k]!), Y(ys[k]!));
    ctx.stroke();
    ctx.setLineDash([]);
  };
  return { ctx, X, Y, line };
}
