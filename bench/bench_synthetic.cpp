// Synthetic curves and geodesic-interpolation alignment (thesis 3.3.3, 3.4):
//  - solving g' = g u^ (3.31) for one shape at 100 samples: RKMK4 vs classical RK4, max step 1e-3
//    and one step per grid gap;
//  - the 12-curve set of a group;
//  - LM alignment (3.44) of c^eq to c^1 with the chain-rule Jacobian vs Eigen's NumericalDiff.
#include <benchmark/benchmark.h>

#include <limits>

#include "align/geodesic_lm_alignment.hpp"
#include "synthetic/synthetic_curves.hpp"

using namespace lieshape;

namespace {

lie::ProductGroup group_of(int64_t code) {
  return {code % 2 == 0 ? lie::GroupKind::SO3 : lie::GroupKind::SE3, code < 2 ? 1 : 3};
}

// args: group code (0 SO(3), 1 SE(3), 2 SO(3)^3, 3 SE(3)^3), method (0 RKMK4, 1 RK4), coarse (0/1)
void BM_SolveShape(benchmark::State& state) {
  const lie::ProductGroup g = group_of(state.range(0));
  synthetic::OdeOptions o;
  o.method = state.range(1) == 0 ? synthetic::OdeMethod::Rkmk4 : synthetic::OdeMethod::Rk4Matrix;
  if (state.range(2)) o.max_step = std::numeric_limits<double>::infinity();
  const Eigen::VectorXd times = curve::uniform_grid(100);
  for (auto _ : state) benchmark::DoNotOptimize(synthetic::solve_shape(g, 1, times, o));
  state.SetLabel(g.name() + (state.range(1) == 0 ? " rkmk4" : " rk4") + (state.range(2) ? " 1 step/gap" : " h<=1e-3"));
}
BENCHMARK(BM_SolveShape)->ArgsProduct({{0, 3}, {0, 1}, {0, 1}})->Unit(benchmark::kMicrosecond);

void BM_CurveSet(benchmark::State& state) {
  const lie::ProductGroup g = group_of(state.range(0));
  for (auto _ : state) benchmark::DoNotOptimize(synthetic::chapter3_curve_set(g));
  state.SetLabel(g.name());
}
BENCHMARK(BM_CurveSet)->DenseRange(0, 3)->Unit(benchmark::kMillisecond);

// args: group code, jacobian (0 chain rule, 1 NumericalDiff)
void BM_GeodesicLm(benchmark::State& state) {
  const lie::ProductGroup g = group_of(state.range(0));
  const auto ceq = synthetic::synthetic_curve(g, 1);
  const auto c1 = synthetic::synthetic_curve(g, 1, synthetic::SineDiffeomorphism::random(1));
  align::GeodesicLmOptions o;
  o.jacobian = state.range(1) == 0 ? align::LmJacobian::ChainRule : align::LmJacobian::NumericalDiff;
  double cost = 0.0;
  for (auto _ : state) cost = align::align_geodesic_lm(ceq, c1, o).cost;
  state.counters["cost"] = cost;
  state.SetLabel(g.name() + (state.range(1) == 0 ? " chain-rule J" : " NumericalDiff J") + ", 20 pieces, 4 starts");
}
BENCHMARK(BM_GeodesicLm)->ArgsProduct({{0, 3}, {0, 1}})->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
