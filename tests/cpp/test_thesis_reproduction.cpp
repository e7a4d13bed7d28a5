// Reproduction of the thesis's chapter-5 distance matrices (issue 5, item 7): our `thesis` preset
// on the CMU clips of ../shared/data/cmu/thesis_motions.tsv against the thesis's own matrices in
// ../shared/reference/thesis (computed by its Python code), restricted to the clips available.
// Measured on the 35 clips: DP depth 1 identical to ~1e-15; depth 4 and 10 identical to ~1e-15
// on 593 of 595 pairs (r = 0.999997 / 0.999999), the other two pairs differ by < 1.1% (a different
// optimal path through a near-tie, decided by floating-point rounding); log-signature levels 1-3
// identical to ~1e-14.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "file_text.hpp"
#include "analysis/distance_csv.hpp"
#include "mocap/manifest.hpp"
#include "study/motion_study.hpp"
#include "test_support.hpp"

using namespace lieshape;

namespace {

using lieshape::testutil::slurp;

struct Comparison {
  double pearson = 0.0, median_relative = 0.0, max_relative = 0.0;
  double fraction_identical = 0.0;  // pairs within 1e-9 relative
};

Comparison compare(const RowMatrix& ours, const RowMatrix& ref) {
  std::vector<double> x, y, rel;
  for (Eigen::Index i = 0; i < ours.rows(); ++i)
    for (Eigen::Index j = i + 1; j < ours.cols(); ++j) {
      x.push_back(ours(i, j));
      y.push_back(ref(i, j));
      rel.push_back(std::abs(ours(i, j) - ref(i, j)) / std::abs(ref(i, j)));
    }
  const double n = static_cast<double>(x.size());
  double mx = 0, my = 0;
  for (size_t k = 0; k < x.size(); ++k) mx += x[k] / n, my += y[k] / n;
  double sxy = 0, sxx = 0, syy = 0;
  for (size_t k = 0; k < x.size(); ++k) {
    sxy += (x[k] - mx) * (y[k] - my);
    sxx += (x[k] - mx) * (x[k] - mx);
    syy += (y[k] - my) * (y[k] - my);
  }
  Comparison c;
  c.pearson = sxy / std::sqrt(sxx * syy);
  c.fraction_identical = static_cast<double>(std::count_if(rel.begin(), rel.end(), [](double r) { return r < 1e-9; })) / n;
  std::sort(rel.begin(), rel.end());
  c.median_relative = rel[rel.size() / 2];
  c.max_relative = rel.back();
  return c;
}

class ThesisReproduction : public ::testing::Test {
 protected:
  void load() {
    LIESHAPE_SHARED_FILE(manifest_path, "data/cmu/thesis_motions.tsv");
    const std::string folder = std::filesystem::path(manifest_path).parent_path().string();
    auto entries = mocap::parse_manifest(slurp(manifest_path), manifest_path);
#ifdef LIESHAPE_UNDER_SANITIZER
    entries.resize(8);  // a sanitized build checks the same code paths on fewer pairs
#endif
    for (const auto& e : entries) {
      sources_.push_back({e.name(), e.label, folder + "/" + e.asf, slurp(folder + "/" + e.asf), folder + "/" + e.amc,
                          slurp(folder + "/" + e.amc), e.range});
      names_.push_back(e.name());
    }
    loaded_ = true;
  }

  RowMatrix reference(const std::string& file) {
    const std::string path = std::string(LIESHAPE_SHARED_DIR) + "/reference/thesis/" + file;
    const auto m = analysis::parse_distance_csv(slurp(path), path, 1e-6);
    return analysis::restrict_distance_matrix(m, names_).values;
  }

  RowMatrix ours(const study::StudyOptions& o) {
    analysis::DistanceMatrixOptions threads;
    threads.threads = 2;
    return study::distance_matrix(study::build_curves(sources_, o), o, threads, names_);
  }

  std::vector<study::MotionSource> sources_;
  std::vector<std::string> names_;
  bool loaded_ = false;
};

}  // namespace

TEST_F(ThesisReproduction, DynamicProgrammingMatrices) {
  load();
  if (!loaded_) return;
  for (int depth : {1, 4, 10}) {
    study::StudyOptions o = study::preset("thesis", study::Method::Dp);
    o.dp.dp.depth = depth;
    const Comparison c = compare(ours(o), reference("dp_depth" + std::to_string(depth) + ".csv"));
    std::printf("DP depth %2d: r = %.7f, median rel diff %.2e, max rel diff %.2e, identical %.1f%%\n", depth,
                c.pearson, c.median_relative, c.max_relative, 100 * c.fraction_identical);
    EXPECT_GT(c.pearson, 0.9999) << "depth " << depth;
    EXPECT_LT(c.median_relative, 1e-12) << "depth " << depth;
    EXPECT_GE(c.fraction_identical, 0.99) << "depth " << depth;
    EXPECT_LT(c.max_relative, 0.02) << "depth " << depth;
    if (depth == 1) EXPECT_LT(c.max_relative, 1e-12);
  }
}

TEST_F(ThesisReproduction, LogSignatureMatrices) {
  load();
  if (!loaded_) return;
  for (int level : {1, 2, 3}) {
    study::StudyOptions o = study::preset("thesis", study::Method::LogSignature);
    o.logsig.level = level;
    const Comparison c = compare(ours(o), reference("logsig_level" + std::to_string(level) + ".csv"));
    std::printf("log-signature level %d: r = %.7f, max rel diff %.2e\n", level, c.pearson, c.max_relative);
    EXPECT_LT(c.max_relative, 1e-10) << "level " << level;
  }
}
