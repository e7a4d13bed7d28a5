// W2: log-signature of a d = 69 path with 131 points at level 3 (iisignature 0.24, method 'S':
// 0.135 s on this machine). Reads ../shared/reference/iisignature/path_d69_n131.csv when present,
// otherwise uses a random path of the same size.
#include <benchmark/benchmark.h>

#include <fstream>
#include <random>
#include <sstream>

#include "io/csv_reader.hpp"
#include "signature/log_signature.hpp"
#include "signature/lyndon_basis.hpp"
#include "signature/path_signature.hpp"

using namespace lieshape;
using namespace lieshape::signature;

namespace {

RowMatrix random_path(int points, int dim, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> step(0.0, 0.05);
  RowMatrix p = RowMatrix::Zero(points, dim);
  for (int r = 1; r < points; ++r)
    for (int c = 0; c < dim; ++c) p(r, c) = p(r - 1, c) + step(rng);
  return p;
}

const RowMatrix& w2_path() {
  static const RowMatrix path = [] {
    const std::string file = std::string(LIESHAPE_SHARED_DIR) + "/reference/iisignature/path_d69_n131.csv";
    std::ifstream in(file);
    if (!in) return random_path(131, 69, 7);
    std::ostringstream ss;
    ss << in.rdbuf();
    return io::read_numeric_csv(ss.str(), file).values;
  }();
  return path;
}

// The whole W2 computation with the Lyndon basis cached (as iisignature's prepare()).
void BM_LogSignature_W2(benchmark::State& state) {
  const RowMatrix& path = w2_path();
  LyndonBasis::cached(69, 3);
  for (auto _ : state) benchmark::DoNotOptimize(log_signature(path, 3));
  state.counters["logsig_length"] = static_cast<double>(LyndonBasis::cached(69, 3)->size());
}
BENCHMARK(BM_LogSignature_W2)->Unit(benchmark::kMillisecond);

// Its parts: the Chen products (signature), log (4.19), Lyndon projection.
void BM_Signature_W2(benchmark::State& state) {
  const RowMatrix& path = w2_path();
  for (auto _ : state) benchmark::DoNotOptimize(path_signature(path, 3));
}
BENCHMARK(BM_Signature_W2)->Unit(benchmark::kMillisecond);

void BM_TensorLog_W2(benchmark::State& state) {
  const TruncatedTensor S = path_signature(w2_path(), 3);
  for (auto _ : state) benchmark::DoNotOptimize(tensor_log(S));
}
BENCHMARK(BM_TensorLog_W2)->Unit(benchmark::kMillisecond);

void BM_LyndonProjection_W2(benchmark::State& state) {
  const TruncatedTensor logS = tensor_log(path_signature(w2_path(), 3));
  const auto basis = LyndonBasis::cached(69, 3);
  for (auto _ : state) benchmark::DoNotOptimize(basis->coordinates(logS));
}
BENCHMARK(BM_LyndonProjection_W2)->Unit(benchmark::kMillisecond);

// One-off preparation of the basis (iisignature's prepare(69, 3)); cached in normal use.
void BM_LyndonBasisBuild_W2(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(LyndonBasis(69, 3));
}
BENCHMARK(BM_LyndonBasisBuild_W2)->Unit(benchmark::kMillisecond);

// A few other sizes: (d, L).
void BM_LogSignature(benchmark::State& state) {
  const int d = static_cast<int>(state.range(0)), L = static_cast<int>(state.range(1));
  const RowMatrix path = random_path(131, d, 11);
  LyndonBasis::cached(d, L);
  for (auto _ : state) benchmark::DoNotOptimize(log_signature(path, L));
}
BENCHMARK(BM_LogSignature)->Args({3, 5})->Args({12, 4})->Args({69, 2})->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
