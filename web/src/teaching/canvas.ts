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
