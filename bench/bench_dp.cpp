// W1: elastic DP alignment of two curves in SO(3)^23 (131 samples; also 500), depths 1, 4, 10.
// Reference figures on this machine (issue 2): the thesis's Python 46.5 s per pair at depth 10,
// fdasrsf's C DP 249 ms (63 neighbours, d = 69, N = 131). Target: <= 10 ms at depth 10.
#include <benchmark/benchmark.h>

#include <random>

#include "align/banded_dp.hpp"
#include "align/dp_alignment.hpp"
#include "align/elastic_dp.hpp"

using namespace lieshape;

namespace {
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

void BM_AlignDp(benchmark::State& state) {
  const int samples = static_cast<int>(state.range(0));
  const int depth = static_cast<int>(state.range(1));
  const bool thesis = state.range(2) != 0;
  std::mt19937_64 rng(2024);
  const lie::ProductGroup g{lie::GroupKind::SO3, 23};
  const curve::DiscreteCurve a = smooth_random_curve(rng, g, samples), b = smooth_random_curve(rng, g, samples);
  align::AlignmentOptions opt;
  opt.dp.depth = depth;
  if (thesis) {
    opt.srvt = {srvt::SrvtNormalization::PerFactor, lie::AlgebraMetric::euclidean(), 1e-6, lie::AlgebraMetric::frobenius()};
    opt.dp = {depth, align::DpEnergy::SumOfNorms, 1e-9, true};
  }
  for (auto _ : state) benchmark::DoNotOptimize(align::align_dp(a, b, opt).distance);
  state.SetLabel(std::string(thesis ? "thesis preset" : "squared L2") + ", SO(3)^23");
}

// Issue 10 item 4: the thesis preset on unequal lengths against the same preset on equal lengths
// (the resolution policy resamples the shorter curve to the longer one's count, so both run the
// uniform recursion). Compare the two rows' times: the goal is a ratio <= 2.
void BM_ThesisPresetLengths(benchmark::State& state) {
  const int n1 = static_cast<int>(state.range(0)), n2 = static_cast<int>(state.range(1));
  std::mt19937_64 rng(316);
  const lie::ProductGroup g{lie::GroupKind::SO3, 23};
  const curve::DiscreteCurve a = smooth_random_curve(rng, g, n1), b = smooth_random_curve(rng, g, n2);
  align::AlignmentOptions opt;
  opt.srvt = {srvt::SrvtNormalization::PerFactor, lie::AlgebraMetric::euclidean(), 1e-6, lie::AlgebraMetric::frobenius()};
  opt.dp = {10, align::DpEnergy::SumOfNorms, 1e-9, true};
  opt.exact = true;
  for (auto _ : state) benchmark::DoNotOptimize(align::align_dp(a, b, opt).distance);
  state.SetLabel(n1 == n2 ? "thesis preset, equal lengths" : "thesis preset, unequal lengths");
}

// W1 with each register width of the DP's step kernels this CPU runs (align::dp_kernels_supported:
// avx512, avx2, sse2 on x86-64), widest first: what a machine without AVX-512 or AVX2 measures.
void BM_AlignDpKernel(benchmark::State& state) {
  const std::vector<std::string> kernels = align::dp_kernels_supported();
  const size_t which = static_cast<size_t>(state.range(0));
  if (which >= kernels.size()) {
    state.SkipWithError("this CPU runs fewer kernels");
    return;
  }
  std::mt19937_64 rng(2024);
  const lie::ProductGroup g{lie::GroupKind::SO3, 23};
  const curve::DiscreteCurve a = smooth_random_curve(rng, g, 131), b = smooth_random_curve(rng, g, 131);
  align::AlignmentOptions opt;
  opt.dp.depth = 10;
  const std::string before = align::dp_kernel();
  align::set_dp_kernel(kernels[which]);
  for (auto _ : state) benchmark::DoNotOptimize(align::align_dp(a, b, opt).distance);
  align::set_dp_kernel(before);
  state.SetLabel("W1, " + kernels[which] + " kernels");
}

void BM_SolveDpOnly(benchmark::State& state) {
  const int samples = static_cast<int>(state.range(0));
  const int depth = static_cast<int>(state.range(1));
  std::mt19937_64 rng(7);
  const lie::ProductGroup g{lie::GroupKind::SO3, 23};
  const srvt::Srvt q1 = srvt::srvt(smooth_random_curve(rng, g, samples));
  const srvt::Srvt q2 = srvt::srvt(smooth_random_curve(rng, g, samples));
  for (auto _ : state) benchmark::DoNotOptimize(align::solve_dp(q1, q2, align::DpOptions{depth}).energy);
}
}  // namespace

BENCHMARK(BM_AlignDp)
    ->ArgNames({"samples", "depth", "thesis"})
    ->Args({131, 1, 0})->Args({131, 4, 0})->Args({131, 10, 0})
    ->Args({131, 1, 1})->Args({131, 4, 1})->Args({131, 10, 1})
    ->Args({500, 10, 0})
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ThesisPresetLengths)->ArgNames({"n1", "n2"})->Args({316, 484})->Args({484, 484})->Unit(benchmark::kMillisecond);
BENCHMARK(BM_AlignDpKernel)->ArgName("kernel")->DenseRange(0, 2)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SolveDpOnly)->ArgNames({"samples", "depth"})->Args({131, 10})->Args({500, 10})->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
