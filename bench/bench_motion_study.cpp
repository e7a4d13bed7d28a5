// W3-native: the 35-clip chapter-5 study on ../shared/data/cmu/thesis_motions.tsv -- parse, build
// curves, DP depth 10 matrix + log-signature level 3 matrix + analysis -- with 2 threads, and the
// per-pair DP time on 1 thread including the cost of building the two curves (target <= 10 ms).
#include <benchmark/benchmark.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "file_text.hpp"
#include "analysis/analysis_pipeline.hpp"
#include "mocap/manifest.hpp"
#include "study/motion_study.hpp"

using namespace lieshape;

namespace {
using lieshape::testutil::slurp;

struct Clips {
  std::vector<study::MotionSource> sources;
  std::vector<std::string> labels;
};

const Clips& clips() {
  static const Clips c = [] {
    Clips out;
    const std::string manifest = std::string(LIESHAPE_SHARED_DIR) + "/data/cmu/thesis_motions.tsv";
    if (!std::filesystem::exists(manifest)) return out;
    const std::string folder = std::filesystem::path(manifest).parent_path().string();
    for (const auto& e : mocap::parse_manifest(slurp(manifest), manifest)) {
      out.sources.push_back({e.name(), e.label, folder + "/" + e.asf, slurp(folder + "/" + e.asf),
                             folder + "/" + e.amc, slurp(folder + "/" + e.amc), e.range});
      out.labels.push_back(e.label);
    }
    return out;
  }();
  return c;
}

void BM_WholeStudy(benchmark::State& state) {
  const Clips& c = clips();
  if (c.sources.empty()) return state.SkipWithError("../shared/data/cmu not found");
  const std::string preset = state.range(0) ? "thesis" : "default";
  analysis::DistanceMatrixOptions threads;
  threads.threads = 2;
  for (auto _ : state) {
    for (study::Method m : {study::Method::Dp, study::Method::LogSignature}) {
      // With the preset's mirrors (the default log-signature's), as `lieshape distances` runs it.
      const RowMatrix D = study::motion_distance_matrix(c.sources, study::preset(preset, m), threads);
      benchmark::DoNotOptimize(analysis::analyze_distance_matrix(D, analysis::encode_labels(c.labels)).raw.mds.most_negative_eigenvalue);
    }
  }
  state.SetLabel(preset + " preset, 35 clips, DP depth 10 + log-signature level 3 + analysis, 2 threads");
}

void BM_DpPairIncludingCurves(benchmark::State& state) {
  const Clips& c = clips();
  if (c.sources.size() < 2) return state.SkipWithError("../shared/data/cmu not found");
  const std::string preset = state.range(0) ? "thesis" : "default";
  const study::StudyOptions o = study::preset(preset, study::Method::Dp);
  const std::vector<study::MotionSource> two{c.sources[0], c.sources[20]};
  analysis::DistanceMatrixOptions one;
  one.threads = 1;
  const std::vector<std::string> names{two[0].name, two[1].name};
  for (auto _ : state) benchmark::DoNotOptimize(study::distance_matrix(study::build_curves(two, o), o, one, names)(0, 1));
  state.SetLabel(preset + " preset, parse + curves + DP depth 10, 1 thread");
}
}  // namespace

BENCHMARK(BM_WholeStudy)->ArgNames({"thesis"})->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(2);
BENCHMARK(BM_DpPairIncludingCurves)->ArgNames({"thesis"})->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
