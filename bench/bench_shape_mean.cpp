// The elastic mean of a class of CMU motions under the default preset, 1 thread: the 10 walks of
// the thesis manifest (130-frame windows) and its 9 forward jumps on their WHOLE files, with the
// iterations to convergence and F(mean) / F(medoid) as counters. Peer in the same run: the
// distance matrix of the same curves (n(n-1)/2 DP alignments), so the ratio mean / matrix is
// what to quote on this shared machine.
// Measured 2026-12-16 (2 cores, load average ~25, CPU times): walks 3.50 s, 3 updates (the third
// rejected), F(mean)/F(medoid) 0.61, peer 0.41 s (ratio 8.6); jumps on whole files (295-496
// frames, 3,697 in all) 48.8 s, 6 updates, F ratio 0.56, peer 2.79 s (ratio 17.5). The mean
// needs n^2 alignments for the medoid plus n per update, and an alignment to a mean costs ~2-3x
// one between two clips (measured with `lieshape align` on the walks' mean).
#include <benchmark/benchmark.h>

#include <filesystem>
#include <map>
#include <fstream>
#include <sstream>

#include "file_text.hpp"
#include "mocap/manifest.hpp"
#include "shape/elastic_mean.hpp"
#include "study/motion_study.hpp"

using namespace lieshape;

namespace {
using lieshape::testutil::slurp;

// The curves of one label; whole = the whole files instead of the manifest's windows.
const std::vector<curve::DiscreteCurve>& curves(const std::string& label, bool whole) {
  static std::map<std::string, std::vector<curve::DiscreteCurve>> cache;
  const std::string key = label + (whole ? "/whole" : "");
  auto it = cache.find(key);
  if (it != cache.end()) return it->second;
  std::vector<study::MotionSource> sources;
  const std::string manifest = std::string(LIESHAPE_SHARED_DIR) + "/data/cmu/thesis_motions.tsv";
  if (std::filesystem::exists(manifest)) {
    const std::string folder = std::filesystem::path(manifest).parent_path().string();
    for (const auto& e : mocap::parse_manifest(slurp(manifest), manifest)) {
      if (e.label != label) continue;
      sources.push_back({e.name(), e.label, folder + "/" + e.asf, slurp(folder + "/" + e.asf), folder + "/" + e.amc,
                         slurp(folder + "/" + e.amc), whole ? mocap::FrameRange{0, 0} : e.range});
    }
  }
  const study::StudyOptions o = study::preset("default", study::Method::Dp);
  return cache[key] = sources.empty() ? std::vector<curve::DiscreteCurve>{} : study::build_curves(sources, o);
}

void run_mean(benchmark::State& state, const std::string& label, bool whole) {
  const auto& cs = curves(label, whole);
  if (cs.empty()) return state.SkipWithError("../shared/data/cmu not found");
  shape::ElasticMeanOptions o;
  o.alignment = study::preset("default", study::Method::Dp).dp;
  double iterations = 0, ratio = 0;
  for (auto _ : state) {
    const shape::ElasticMean m = shape::elastic_mean(cs, o);
    iterations = static_cast<double>(m.history.size() - 1);
    ratio = m.frechet / m.history.front().frechet;
  }
  long frames = 0;
  for (const auto& c : cs) frames += c.size();
  state.counters["updates"] = iterations;
  state.counters["F_mean/F_medoid"] = ratio;
  state.counters["frames"] = static_cast<double>(frames);
  state.SetLabel(label + (whole ? " (whole files)" : " (130-frame windows)") + ", default preset, 1 thread");
}

void run_matrix(benchmark::State& state, const std::string& label, bool whole) {
  const auto& cs = curves(label, whole);
  if (cs.empty()) return state.SkipWithError("../shared/data/cmu not found");
  const study::StudyOptions o = study::preset("default", study::Method::Dp);
  for (auto _ : state) benchmark::DoNotOptimize(study::distance_matrix(cs, o).sum());
  state.SetLabel("peer: distance matrix of the same curves, 1 thread");
}

void BM_MeanWalks(benchmark::State& s) { run_mean(s, "Walk", false); }
void BM_MatrixWalks(benchmark::State& s) { run_matrix(s, "Walk", false); }
void BM_MeanJumpsWhole(benchmark::State& s) { run_mean(s, "Forward Jump", true); }
void BM_MatrixJumpsWhole(benchmark::State& s) { run_matrix(s, "Forward Jump", true); }
}  // namespace

BENCHMARK(BM_MeanWalks)->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK(BM_MatrixWalks)->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK(BM_MeanJumpsWhole)->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK(BM_MatrixJumpsWhole)->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK_MAIN();
