// Search benchmark (issue 10): one 130-frame query (the thesis's 16_05 jump window) searched in a
// 5,000-frame clip (the first 5,000 frames of 14_02.amc, 5,423 frames), default preset, 1 thread.
// Peer in the same run: one pairwise alignment of two 130-frame windows (W1-like), so the figure
// can be quoted as a ratio on this shared machine.
#include <benchmark/benchmark.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "file_text.hpp"
#include "study/motion_search.hpp"

using namespace lieshape;

namespace {
using lieshape::testutil::slurp;

study::MotionSource source(const std::string& subject, const std::string& clip, mocap::FrameRange range) {
  const std::string dir = std::string(LIESHAPE_SHARED_DIR) + "/data/cmu/subjects/" + subject + "/";
  return {clip + ".amc", "", dir + subject + ".asf", slurp(dir + subject + ".asf"), dir + clip + ".amc",
          slurp(dir + clip + ".amc"), range};
}

bool have_data() { return std::filesystem::exists(std::string(LIESHAPE_SHARED_DIR) + "/data/cmu/subjects/14/14_02.amc"); }

void BM_Search130In5000(benchmark::State& state) {
  if (!have_data()) return state.SkipWithError("../shared/data/cmu not found");
  const study::StudyOptions o = study::preset("default", study::Method::Dp);
  const curve::DiscreteCurve query = study::search_query_curve(source("16", "16_05", {90, 220}), o);
  study::StudyOptions raw = o;
  raw.unit_length = false;
  const curve::DiscreteCurve rec = study::build_curves({source("14", "14_02", {0, 5000})}, raw).front();
  const align::SubsequenceOptions so = study::search_options(o, 1);
  align::SubsequenceMatch m;
  for (auto _ : state) m = align::search_subsequence(query, rec, so).front();
  state.SetLabel("default preset: 131-sample query, 5000-sample recording; best [" + std::to_string(m.start) + ", " +
                 std::to_string(m.end) + ") d = " + std::to_string(m.distance));
}
BENCHMARK(BM_Search130In5000)->Unit(benchmark::kMillisecond)->MinTime(2.0);

void BM_PeerPair130(benchmark::State& state) {
  if (!have_data()) return state.SkipWithError("../shared/data/cmu not found");
  const study::StudyOptions o = study::preset("default", study::Method::Dp);
  const auto c = study::build_curves({source("16", "16_05", {90, 220}), source("16", "16_06", {200, 330})}, o);
  const auto a = align::prepare_curve(c[0], o.dp.srvt), b = align::prepare_curve(c[1], o.dp.srvt);
  for (auto _ : state) benchmark::DoNotOptimize(align::align_prepared(a, b, o.dp).distance);
  state.SetLabel("peer: one 131 x 131 pairwise alignment, default preset");
}
BENCHMARK(BM_PeerPair130)->Unit(benchmark::kMillisecond)->MinTime(1.0);

}  // namespace

BENCHMARK_MAIN();
