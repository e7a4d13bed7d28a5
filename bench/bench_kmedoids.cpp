// k-medoids on random points in the plane (Euclidean distances): FasterPAM against exhaustive PAM,
// whose cost is C(n, k) subsets of n rows each. n = 35, k = 5 is the thesis's study; n = 2,000,
// k = 2 is the largest C(n, 2) below the CLI's default --exhaustive-limit (2,000,000).
#include <benchmark/benchmark.h>

#include <random>

#include "analysis/kmedoids.hpp"

using namespace lieshape;


namespace {

RowMatrix random_plane_distances(int n) {
  std::mt19937_64 rng(static_cast<std::uint64_t>(n));
  std::uniform_real_distribution<double> u(0.0, 1.0);
  Eigen::MatrixX2d p(n, 2);
  for (int i = 0; i < n; ++i) p.row(i) << u(rng), u(rng);
  RowMatrix D(n, n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) D(i, j) = (p.row(i) - p.row(j)).norm();
  return D;
}

void BM_ExhaustivePam(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0)), k = static_cast<int>(state.range(1));
  const RowMatrix D = random_plane_distances(n);
  for (auto _ : state) benchmark::DoNotOptimize(analysis::exhaustive_pam(D, k, 2'000'000));
}
BENCHMARK(BM_ExhaustivePam)->Args({35, 3})->Args({35, 5})->Args({2000, 2})->Unit(benchmark::kMillisecond);

void BM_FasterPam(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0)), k = static_cast<int>(state.range(1));
  const RowMatrix D = random_plane_distances(n);
  analysis::KMedoidsOptions o;
  o.k = k;
  for (auto _ : state) benchmark::DoNotOptimize(analysis::fasterpam(D, o));
}
BENCHMARK(BM_FasterPam)->Args({35, 5})->Args({2000, 2})->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
