// Search benchmark (issue 10): one 130-frame query (the thesis's 16_05 jump window) searched in a
// 5,000-frame clip (the first 5,000 frames of 14_02.amc, 5,423 frames), default preset, on 1 and on
// 2 threads (SubsequenceOptions::threads: the same window either way).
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
  const study::SearchQuery query = study::search_query(source("16", "16_05", {90, 220}), o);
  study::StudyOptions raw = o;
  raw.unit_length = false;
  raw.heading = mocap::Heading::Keep;  // as the search builds its curves (motion_search.cpp)
  std::vector<double> seconds;
  const curve::DiscreteCurve rec = study::build_curves({source("14", "14_02", {0, 5000})}, raw, &seconds).front();
  align::SubsequenceOptions so = study::search_options(o, 1);
  // range(0): the resolution policy's samples per second (the preset's first, then 120: every frame).
  if (state.range(0) > 0) so.alignment.resolution.samples_per_second = static_cast<double>(state.range(0));
  so.threads = static_cast<int>(state.range(1));  // range(1): threads
  align::SubsequenceMatch m;
  for (auto _ : state) m = align::search_at_resolution(query.curve, query.seconds, rec, seconds.front(), so).front();
  state.SetLabel("default preset at " + std::to_string(static_cast<int>(so.alignment.resolution.samples_per_second)) +
                 " samples/s, " + std::to_string(so.threads) + " thread(s): 130-frame query, 5000-frame recording; best [" + std::to_string(m.start) + ", " +
                 std::to_string(m.end) + ") d = " + std::to_string(m.distance));
}
BENCHMARK(BM_Search130In5000)
    ->Args({0, 1})
    ->Args({0, 2})
    ->Args({120, 1})
    ->Args({120, 2})
    ->Unit(benchmark::kMillisecond)
    ->MinTime(2.0)
    ->MeasureProcessCPUTime()
    ->UseRealTime();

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
