// Motion capture input path on one CMU clip (16_15: 16.asf + 16_15.amc, 471 frames, CRLF):
// ASF parse, AMC parse, forward kinematics of every frame, and curve building for a 130-frame
// range (the thesis preset, the default SO(3)^n curve, the SE(3)^n pose curve).
// Reads ../shared/data/cmu via LIESHAPE_SHARED_DIR; reports an error when it is absent.
#include <benchmark/benchmark.h>

#include <fstream>
#include <sstream>
#include <string>

#include "mocap/amc_parser.hpp"
#include "mocap/asf_parser.hpp"
#include "mocap/forward_kinematics.hpp"
#include "mocap/motion_curve.hpp"

using namespace lieshape::mocap;

namespace {

bool read(const std::string& rel, std::string& out) {
  std::ifstream in(std::string(LIESHAPE_SHARED_DIR) + "/data/cmu/" + rel, std::ios::binary);
  if (!in) return false;
  std::ostringstream ss;
  ss << in.rdbuf();
  out = ss.str();
  return true;
}

struct Clip {
  std::string asf, amc;
  bool ok = read("subjects/16/16.asf", asf) && read("subjects/16/16_15.amc", amc);
};

const Clip& clip() {
  static const Clip c;
  return c;
}

constexpr FrameRange kRange{40, 170};

#define REQUIRE_CLIP(state)                                                     \
  if (!clip().ok) {                                                             \
    state.SkipWithError("CMU clip subjects/16/16_15.amc not found in ../shared"); \
    return;                                                                     \
  }

void BM_ParseAsf(benchmark::State& state) {
  REQUIRE_CLIP(state);
  for (auto _ : state) benchmark::DoNotOptimize(parse_asf(clip().asf, "16.asf"));
}

void BM_ParseAmc(benchmark::State& state) {
  REQUIRE_CLIP(state);
  const Skeleton sk = parse_asf(clip().asf, "16.asf");
  int frames = 0;
  for (auto _ : state) {
    const Motion m = parse_amc(clip().amc, "16_15.amc", sk);
    frames = m.frames();
    benchmark::DoNotOptimize(m.values.data());
  }
  state.counters["frames"] = frames;
  state.SetBytesProcessed(static_cast<int64_t>(state.iterations()) * static_cast<int64_t>(clip().amc.size()));
}

void BM_ForwardKinematicsAllFrames(benchmark::State& state) {
  REQUIRE_CLIP(state);
  const Skeleton sk = parse_asf(clip().asf, "16.asf");
  const Motion m = parse_amc(clip().amc, "16_15.amc", sk);
  for (auto _ : state)
    for (int f = 0; f < m.frames(); ++f) benchmark::DoNotOptimize(forward_kinematics(sk, m, f));
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations()) * m.frames());
}

void BM_ThesisCurve(benchmark::State& state) {
  REQUIRE_CLIP(state);
  const Skeleton sk = parse_asf(clip().asf, "16.asf");
  const Motion m = parse_amc(clip().amc, "16_15.amc", sk);
  for (auto _ : state) benchmark::DoNotOptimize(thesis_rotation_curve(sk, m, kRange));
}

void BM_DefaultRotationCurve(benchmark::State& state) {
  REQUIRE_CLIP(state);
  const Skeleton sk = parse_asf(clip().asf, "16.asf");
  const Motion m = parse_amc(clip().amc, "16_15.amc", sk);
  for (auto _ : state) benchmark::DoNotOptimize(joint_rotation_curve(sk, m, kRange));
}

void BM_PoseCurve(benchmark::State& state) {
  REQUIRE_CLIP(state);
  const Skeleton sk = parse_asf(clip().asf, "16.asf");
  const Motion m = parse_amc(clip().amc, "16_15.amc", sk);
  PoseCurveOptions opt;
  opt.length_scale = cmu_meters_per_unit(sk.units);
  for (auto _ : state) benchmark::DoNotOptimize(joint_pose_curve(sk, m, kRange, opt));
}

// Everything a distance-matrix job does per clip: parse both files, build the thesis curve.
void BM_ParseAndThesisCurve(benchmark::State& state) {
  REQUIRE_CLIP(state);
  for (auto _ : state) {
    const Skeleton sk = parse_asf(clip().asf, "16.asf");
    const Motion m = parse_amc(clip().amc, "16_15.amc", sk);
    benchmark::DoNotOptimize(thesis_rotation_curve(sk, m, kRange));
  }
}

}  // namespace

BENCHMARK(BM_ParseAsf)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_ParseAmc)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ForwardKinematicsAllFrames)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ThesisCurve)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_DefaultRotationCurve)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_PoseCurve)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_ParseAndThesisCurve)->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();
