// The `default` preset on the 35 available CMU clips of the thesis's table B.1 (issue 5, item 8),
// scored on the whole set at once as the thesis scores it, with the clips' durations (the
// resolution policy) as `lieshape distances` uses them. The preset is chosen by
// leave-one-subject-out (docs/evaluation.md), not on this set. Version 4 (30 samples per second)
// gives here PCA(4)-cosine silhouette 0.944 (thesis 0.796), raw silhouette 0.229 (0.147),
// k-medoids (k = 5) ARI PCA-cosine 1.000 (0.950) and raw 0.769 -- below the thesis's 0.786, the one
// score of issue 5's targets it misses; at every frame (120, version 3) 0.890, 0.179, 0.939 and
// raw 0.852. Targets: silhouette >= 0.85, raw silhouette above the thesis's, PCA-cosine ARI >=
// 0.93 at both rates; raw ARI above the thesis's at 120.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "file_text.hpp"
#include "analysis/analysis_pipeline.hpp"
#include "core/error.hpp"
#include "mocap/manifest.hpp"
#include "study/motion_study.hpp"
#include "test_support.hpp"

using namespace lieshape;

namespace {
using lieshape::testutil::slurp;
}  // namespace

TEST(MotionStudy, DefaultPresetBeatsTheThesis) {
  LIESHAPE_SHARED_FILE(manifest_path, "data/cmu/thesis_motions.tsv");
  const std::string folder = std::filesystem::path(manifest_path).parent_path().string();
  auto entries = mocap::parse_manifest(slurp(manifest_path), manifest_path);
#ifdef LIESHAPE_UNDER_SANITIZER
  entries.resize(6);
#endif
  std::vector<study::MotionSource> sources;
  std::vector<std::string> labels;
  for (const auto& e : entries) {
    sources.push_back({e.name(), e.label, folder + "/" + e.asf, slurp(folder + "/" + e.asf), folder + "/" + e.amc,
                       slurp(folder + "/" + e.amc), e.range});
    labels.push_back(e.label);
  }
  const study::StudyOptions preset = study::preset("default", study::Method::Dp);
  ASSERT_LT(preset.dp.resolution.samples_per_second, 120.0);
  analysis::DistanceMatrixOptions threads;
  threads.threads = 2;
  std::vector<double> seconds;  // the resolution policy's durations, as `lieshape distances` passes them
  const std::vector<curve::DiscreteCurve> curves = study::build_curves(sources, preset, &seconds);
  for (const double rate : {preset.dp.resolution.samples_per_second, 120.0}) {
    study::StudyOptions o = preset;
    o.dp.resolution.samples_per_second = rate;
    const RowMatrix D = study::distance_matrix(curves, o, threads, {}, seconds);
    analysis::validate_distance_matrix(D, "default DP matrix");
#ifdef LIESHAPE_UNDER_SANITIZER
    GTEST_SKIP() << "scores need all 35 clips; the sanitized build only checks the pipeline runs";
#endif
    const analysis::AnalysisReport r = analysis::analyze_distance_matrix(D, analysis::encode_labels(labels));
    std::printf("default DP depth 10 at %g samples/s: silhouette raw %.3f, PCA-cosine %.3f; k-medoids ARI raw %.3f, "
                "PCA-cosine %.3f\n",
                rate, *r.raw.silhouette_true_labels, *r.pca_cosine.silhouette_true_labels,
                r.raw.fasterpam.adjusted_rand_index, r.pca_cosine.fasterpam.adjusted_rand_index);
    EXPECT_GE(*r.pca_cosine.silhouette_true_labels, 0.85) << rate;
    EXPECT_GT(*r.raw.silhouette_true_labels, 0.147) << rate;
    EXPECT_GE(r.pca_cosine.fasterpam.adjusted_rand_index, 0.93) << rate;
    if (rate == 120.0) EXPECT_GT(r.raw.fasterpam.adjusted_rand_index, 0.786);
  }
}

TEST(MotionStudy, PresetsAndErrors) {
  EXPECT_THROW(study::preset("fast", study::Method::Dp), InvalidArgument);
  EXPECT_THROW(study::parse_method("dtw"), InvalidArgument);
  EXPECT_THROW(study::parse_curve_kind("quaternions"), InvalidArgument);
  const study::StudyOptions t = study::preset("thesis", study::Method::Dp);
  EXPECT_TRUE(t.dp.dp.thesis_quirks);
  EXPECT_TRUE(t.first_curve_by_name);
  // A bad clip names its file.
  study::MotionSource bad{"x.amc", "l", "x.asf", ":root\n order TX TY TZ RX RY RZ\n", "x.amc", "1\nroot 1 2 3\n", {0, 2}};
  try {
    study::build_curves({bad}, t);
    FAIL() << "no throw";
  } catch (const ParseError& e) {
    EXPECT_NE(std::string(e.what()).find("x.amc"), std::string::npos) << e.what();
  }
}

// StudyPairs computes its log-signatures (with the default preset's mirrors) and prepares its DP
// curves over `threads` (core/parallel_for.hpp): the matrices are the same bit for bit.
TEST(MotionStudy, MatricesDoNotDependOnTheThreadCount) {
  LIESHAPE_SHARED_FILE(manifest_path, "data/cmu/thesis_motions.tsv");
  const std::string folder = std::filesystem::path(manifest_path).parent_path().string();
  auto entries = mocap::parse_manifest(slurp(manifest_path), manifest_path);
  entries.resize(5);
  std::vector<study::MotionSource> sources;
  for (const auto& e : entries)
    sources.push_back({e.name(), e.label, folder + "/" + e.asf, slurp(folder + "/" + e.asf), folder + "/" + e.amc,
                       slurp(folder + "/" + e.amc), e.range});
  for (const study::Method method : {study::Method::LogSignature, study::Method::Dp}) {
    const study::StudyOptions o = study::preset("default", method);
    analysis::DistanceMatrixOptions one, three;
    three.threads = 3;
    // Curves built, log-signatures / prepared curves and pairs, each over 1 and 3 threads.
    const RowMatrix a = study::motion_distance_matrix(sources, o, one);
    const RowMatrix b = study::motion_distance_matrix(sources, o, three);
    EXPECT_TRUE((a.array() == b.array()).all()) << (method == study::Method::Dp ? "dp" : "logsig");
    EXPECT_GT(a.maxCoeff(), 0.1);
  }
  // With several bad clips the error is the first one's in manifest order, on any thread count.
  std::vector<study::MotionSource> bad = sources;
  bad[1].amc_text = ":FULLY-SPECIFIED\n:DEGREES\n1\nroot 1 2 three\n";
  bad[3].asf_file = "broken.asf";
  bad[3].asf_text = ":version 1.10\n:units\n  mass oops\n";
  std::string first;
  for (const int threads : {1, 4}) {
    try {
      study::build_curves(bad, study::preset("default", study::Method::Dp), nullptr, threads);
      ADD_FAILURE() << "expected an error";
    } catch (const Error& e) {
      if (first.empty()) first = e.what();
      EXPECT_EQ(first, e.what()) << threads << " threads";
      EXPECT_NE(std::string(e.what()).find(bad[1].amc_file), std::string::npos) << e.what();
    }
  }
}
