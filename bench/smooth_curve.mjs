// The benchmarks' smooth SO(3)^factors test curve: exp of a sum of four sines per coordinate,
// seeded LCG coefficients, n samples on the uniform grid. `ls` is a created lieshape package.
export function smoothCurve(ls, n, seed, factors) {
  const rotations = new Float64Array(n * factors * 9), grid = new Float64Array(n);
  let s = seed;
  const rnd = () => (s = (s * 1103515245 + 12345) % 2147483648) / 2147483648 - 0.5;
  const c = Array.from({ length: factors * 3 * 4 }, rnd);
  for (let k = 0; k < n; ++k) {
    const t = k / (n - 1);
    grid[k] = t;
    for (let f = 0; f < factors; ++f) {
      const w = [0, 1, 2].map((a) => c.slice((f * 3 + a) * 4, (f * 3 + a) * 4 + 4).reduce((v, x, h) => v + x * Math.sin((h + 1) * 3 * t + a), 0));
      rotations.set(ls.so3Exp(w), (k * factors + f) * 9);
    }
  }
  return { group: 'SO3', factors, grid, rotations };
}
