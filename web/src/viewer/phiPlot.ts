// The warp phi found by the DP (B's normalised time against A's) with the identity, and a
// marker at the current time: (t, phi(t)) when tb is null (aligned), else (t, tb) (raw).
export function drawPhi(canvas: HTMLCanvasElement, grid: Float64Array | null, phi: Float64Array | null, t: number, tb: number | null): void {
  const ctx = canvas.getContext('2d')!;
  const W = canvas.width, H = canvas.height, p = 34;
  const X = (x: number) => p + x * (W - 1.5 * p);
  const Y = (y: number) => H - p - y * (H - 1.5 * p);
  ctx.fillStyle = '#fff';
  ctx.fillRect(0, 0, W, H);
  ctx.strokeStyle = '#9a9aa8';
  ctx.lineWidth = 1;
  ctx.strokeRect(X(0), Y(1), X(1) - X(0), Y(0) - Y(1));
  ctx.fillStyle = '#5a5a66';
  ctx.font = '11px system-ui, sans-serif';
  ctx.fillText('t (motion A)', W / 2 - 30, H - 8);
  ctx.save(); ctx.translate(12, H / 2 + 30); ctx.rotate(-Math.PI / 2); ctx.fillText('φ(t) (motion B)', 0, 0); ctx.restore();
  ctx.fillText('0', X(0) - 4, Y(0) + 14); ctx.fillText('1', X(1) - 4, Y(0) + 14); ctx.fillText('1', X(0) - 12, Y(1) + 4);
  ctx.setLineDash([4, 4]);
  ctx.strokeStyle = '#9a9aa8';
  ctx.beginPath(); ctx.moveTo(X(0), Y(0)); ctx.lineTo(X(1), Y(1)); ctx.stroke();
  ctx.setLineDash([]);
  if (grid && phi) {
    ctx.strokeStyle = '#e07b00';
    ctx.lineWidth = 2;
    ctx.beginPath();
    for (let i = 0; i < grid.length; ++i) (i ? ctx.lineTo : ctx.moveTo).call(ctx, X(grid[i]!), Y(phi[i]!));
    ctx.stroke();
  }
  const y = tb !== null ? tb : grid && phi ? evalPhi(grid, phi, t) : t;
  ctx.fillStyle = '#2a5bd7';
  ctx.beginPath(); ctx.arc(X(t), Y(y), 4, 0, 2 * Math.PI); ctx.fill();
  ctx.fillStyle = '#1d1d1f';
  ctx.fillText(grid && phi ? 'φ (orange), identity (dashed)' : 'identity (dashed); φ after alignment', X(0) + 4, Y(1) + 14);
}

/** Piecewise-linear phi(t) on its grid. */
export function evalPhi(grid: Float64Array, phi: Float64Array, t: number): number {
  const n = grid.length;
  if (t <= grid[0]!) return phi[0]!;
  if (t >= grid[n - 1]!) return phi[n - 1]!;
  let lo = 0, hi = n - 1;
  while (hi - lo > 1) {
    const mid = (lo + hi) >> 1;
    if (grid[mid]! <= t) lo = mid; else hi = mid;
  }
  const w = (t - grid[lo]!) / (grid[hi]! - grid[lo]!);
  return phi[lo]! + w * (phi[hi]! - phi[lo]!);
}
