// The chapter-4 experiments (signature/chapter4_experiments.hpp) on a small configuration:
// structure of the outputs, reparameterisation invariance separating the shape classes in the
// increments mode, (4.31) monotonicity, and d_sig* -> 0 under vanishing time perturbations.
#include <gtest/gtest.h>

#include <cmath>

#include "core/error.hpp"
#include "signature/chapter4_experiments.hpp"
#include "signature/lyndon_words.hpp"

using namespace lieshape;
using namespace lieshape::signature;

namespace {
Chapter4Options small_options() {
  Chapter4Options o;
  o.curves.curve.samples = 30;
  o.groups = {{lie::GroupKind::SO3, 1}, {lie::GroupKind::SE3, 1}};
  o.matrix_levels = {2, 3};
  o.level_sweep = {1, 2, 3};
  o.epsilons = {4e-3, 1e-3, 2.5e-4};
  return o;
}
}  // namespace

TEST(Chapter4Experiments, MatricesTruncationAndPerturbation) {
  const Chapter4Results r = run_chapter4(small_options());
  // 2 groups x (2 inputs, SE(3) with an extra weight) x 2 levels
  ASSERT_EQ(r.matrices.size(), (2u + 4u) * 2u);
  for (const auto& m : r.matrices) {
    SCOPED_TRACE(m.group + " " + m.input + " L=" + std::to_string(m.level));
    ASSERT_EQ(m.distances.rows(), 12);
    EXPECT_TRUE(m.note.empty()) << m.note;
    for (int i = 0; i < 12; ++i) {
      EXPECT_EQ(m.distances(i, i), 0.0);
      for (int j = 0; j < 12; ++j) {
        EXPECT_NEAR(m.distances(i, j), m.distances(j, i), 1e-15);
        EXPECT_LE(m.distances(i, j), 2.0);
      }
    }
    // d_sig* of the increments path is invariant under c -> c o phi, so the four warps of a
    // shape nearly coincide (up to the ODE and sampling error) and the classes separate.
    if (m.input == "increments") EXPECT_LT(m.ratio, 0.1);
  }
  for (const auto& t : r.truncation) {
    EXPECT_TRUE(t.raw_non_decreasing) << t.group << " " << t.input << " " << t.level;
    EXPECT_EQ(t.logsig_length, witt_dimension(t.group == "SO(3)" ? 3 : 6, t.level));
  }
  ASSERT_EQ(r.perturbation.size(), 2u * 2u * 3u * 3u);  // groups x inputs x shapes x epsilons
  for (size_t i = 0; i + 2 < r.perturbation.size(); i += 3) {
    // same (group, input, shape), eps decreasing by 4 each time: the distance decreases
    EXPECT_TRUE(std::isfinite(r.perturbation[i].distance));
    EXPECT_GT(r.perturbation[i].distance, r.perturbation[i + 2].distance) << r.perturbation[i].group;
  }
  for (const auto& f : r.fits) EXPECT_GT(f.order, 0.5) << f.group << " " << f.input;
}

TEST(Chapter4Experiments, BlockSeparationIgnoresDiagonalAndNaN) {
  RowMatrix m = RowMatrix::Constant(8, 8, 5.0);
  for (int i = 0; i < 8; ++i)
    for (int j = 0; j < 8; ++j)
      if (i / 4 == j / 4) m(i, j) = 1.0 + 0.1 * (i + j);
  m(0, 0) = 100.0;
  m(0, 5) = std::nan("");
  double intra = 0, inter = 0;
  signature_block_separation(m, 4, intra, inter);
  EXPECT_DOUBLE_EQ(intra, 1.0 + 0.1 * 13);  // (6, 7)
  EXPECT_DOUBLE_EQ(inter, 5.0);
}

TEST(Chapter4Experiments, RejectsBadLevels) {
  Chapter4Options o = small_options();
  o.matrix_levels = {0};
  EXPECT_THROW(run_chapter4(o), InvalidArgument);
}
