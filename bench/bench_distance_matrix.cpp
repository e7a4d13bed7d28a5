// Distance matrices over a study-sized set of curves: 35 synthetic curves in SO(3)^23 with 130
// samples (the shape of the thesis's 35 CMU clips), DP depth 10, thesis preset (per-joint SRVT,
// Frobenius metric, sum-of-norms energy, lambda 1e-9, its two DP quirks) and the squared-L2
// default; 1 and 2 threads. Also one pair through align::align_dp versus the prepared-curve
// routine, to show what computing each SRVT once saves.
#include <benchmark/benchmark.h>

#include <random>

#include "align/dp_alignment.hpp"
#include "analysis/dp_distance_matrix.hpp"

using namespace lieshape;

namespace {

constexpr int kCurves = 35, kSamples = 130, kFactors = 23, kDepth = 10;

curve::DiscreteCurve smooth_random_curve(std::mt19937_64& rng, const lie::ProductGroup& g, int samples) {
  std::normal_distribution<double> n(0.0, 3.0);
  auto random_xi = [&] {
    Eigen::VectorXd xi(g.dim());
    for (Eigen::Index i = 0; i < xi.size(); ++i) xi[i] = n(rng);
    return xi;
  };
  const VectorXd grid = curve::uniform_grid(samples);
  std::vector<lie::ProductElement> pts{lie::ProductElement::exp(g, random_xi() / 3.0)};
  Eigen::VectorXd xi = random_xi();
  for (int k = 0; k + 1 < samples; ++k) {
    xi = 0.9 * xi + 0.45 * random_xi();
    pts.push_back(lie::ProductElement::exp(g, (grid[k + 1] - grid[k]) * xi) * pts.back());
  }
  return curve::DiscreteCurve(g, grid, std::move(pts));
}

const std::vector<curve::DiscreteCurve>& study_curves() {
  static const std::vector<curve::DiscreteCurve> curves = [] {
    std::mt19937_64 rng(35);
    const lie::ProductGroup g{lie::GroupKind::SO3, kFactors};
    std::vector<curve::DiscreteCurve> out;
    for (int i = 0; i < kCurves; ++i) out.push_back(smooth_random_curve(rng, g, kSamples));
    return out;
  }();
  return curves;
}

align::AlignmentOptions options(bool thesis) {
  align::AlignmentOptions o;
  o.dp.depth = kDepth;
  if (thesis) {
    o.srvt = {srvt::SrvtNormalization::PerFactor, lie::AlgebraMetric::frobenius(), 1e-6};
    o.dp = {kDepth, align::DpEnergy::SumOfNorms, 1e-9, true};
  }
  return o;
}

void BM_DpDistanceMatrix(benchmark::State& state) {
  const int threads = static_cast<int>(state.range(0));
  const bool thesis = state.range(1) != 0;
  const auto& curves = study_curves();
  analysis::DistanceMatrixOptions m;
  m.threads = threads;
  const auto o = options(thesis);
  for (auto _ : state) benchmark::DoNotOptimize(analysis::dp_distance_matrix(curves, o, m).sum());
  const double pairs = kCurves * (kCurves - 1) / 2.0;
  state.counters["pairs"] = pairs;
  // Pairs per second of the measured (real) time: 1000 / this = wall milliseconds per pair.
  state.counters["pairs_per_s"] = benchmark::Counter(pairs, benchmark::Counter::kIsIterationInvariantRate);
  state.SetLabel(std::string(thesis ? "thesis preset" : "squared L2") + ", 35 x SO(3)^23, 130 samples, depth 10");
}

void BM_DpPair(benchmark::State& state) {
  const bool prepared = state.range(0) != 0;
  const bool thesis = state.range(1) != 0;
  const auto& curves = study_curves();
  const auto o = options(thesis);
  const auto a = analysis::prepare_for_dp(curves[0], o.srvt), b = analysis::prepare_for_dp(curves[1], o.srvt);
  for (auto _ : state) {
    if (prepared) benchmark::DoNotOptimize(analysis::dp_pair_distance(a, b, o));
    else benchmark::DoNotOptimize(align::align_dp(curves[0], curves[1], o).distance);
  }
  state.SetLabel(std::string(prepared ? "prepared curves" : "align_dp") + (thesis ? ", thesis preset" : ", squared L2"));
}

}  // namespace

BENCHMARK(BM_DpDistanceMatrix)
    ->ArgNames({"threads", "thesis"})
    ->Args({1, 1})
    ->Args({2, 1})
    ->Args({1, 0})
    ->Args({2, 0})
    ->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime()
    ->UseRealTime()
    ->Iterations(2);
BENCHMARK(BM_DpPair)
    ->ArgNames({"prepared", "thesis"})
    ->Args({0, 1})
    ->Args({1, 1})
    ->Args({0, 0})
    ->Args({1, 0})
    ->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
