// The leave-one-subject-out protocol (study/leave_one_subject_out.hpp): scores against hand
// computations, the out-of-sample PCA, and the property that matters -- nothing of the held-out
// subject decides the choice that is scored on it.
#include <gtest/gtest.h>

#include <random>

#include "analysis/combined_distance.hpp"
#include "analysis/pca_cosine.hpp"
#include "core/error.hpp"
#include "study/leave_one_subject_out.hpp"

using namespace lieshape;

namespace {

// Points on a line: class c at 10 c, plus a small offset per clip; |x_i - x_j| as distances.
RowMatrix line_matrix(const std::vector<double>& x) {
  const auto n = static_cast<Eigen::Index>(x.size());
  RowMatrix D(n, n);
  for (Eigen::Index i = 0; i < n; ++i)
    for (Eigen::Index j = 0; j < n; ++j) D(i, j) = std::abs(x[size_t(i)] - x[size_t(j)]);
  return D;
}

const std::vector<std::string> kLabels = {"a", "a", "a", "b", "b", "b", "c", "c", "c"};
const std::vector<std::string> kSubjects = {"01", "02", "03", "01", "02", "03", "01", "02", "03"};

}  // namespace

TEST(LeaveOneSubjectOut, CmuSubjectFromTheFileName) {
  EXPECT_EQ(study::cmu_subject("16_05.amc"), "16");
  EXPECT_EQ(study::cmu_subject("subjects/02/02_03.amc"), "02");
  EXPECT_THROW(study::cmu_subject("walk.amc"), InvalidArgument);
  EXPECT_THROW(study::cmu_subject("_05.amc"), InvalidArgument);
}

TEST(LeaveOneSubjectOut, SilhouetteAndAriOfASeparatedSet) {
  // Classes at 0, 10, 20; clips at offsets 0, 1, 2. For clip 0 of class a (x = 0):
  // a = mean(1, 2) = 1.5, b = mean distance to class b = mean(10, 11, 12) = 11, s = 9.5 / 11.
  const RowMatrix D = line_matrix({0, 1, 2, 10, 11, 12, 20, 21, 22});
  const study::FoldScores f = study::score_fold(D, kLabels, kSubjects, "01");
  // Subject 01 holds x = 0, 10, 20: s(0) = 9.5/11; s(10) = (b - a)/b with a = 1.5, b = min(mean
  // (10, 11, 12) - ... ) computed below by hand.
  const double s0 = (11.0 - 1.5) / 11.0;
  const double s10 = ((10.0 + 9.0 + 8.0) / 3.0 - 1.5) / 9.0;    // nearest other class: a at 10, 9, 8
  const double s20 = ((10.0 + 9.0 + 8.0) / 3.0 - 1.5) / 9.0;    // b at 10, 9, 8
  EXPECT_NEAR(f.silhouette_raw, (s0 + s10 + s20) / 3.0, 1e-12);
  EXPECT_EQ(f.clips, 3);
  EXPECT_DOUBLE_EQ(f.ari_raw, 1.0);
  EXPECT_DOUBLE_EQ(f.ari_pca, 1.0);
  const study::ScoreSummary s = study::leave_one_subject_out(D, kLabels, kSubjects);
  ASSERT_EQ(s.folds.size(), 3u);
  double mean = 0.0, worst = 1.0;
  for (const auto& fold : s.folds) mean += fold.silhouette_raw / 3.0, worst = std::min(worst, fold.silhouette_raw);
  EXPECT_NEAR(s.mean.silhouette_raw, mean, 1e-15);
  EXPECT_DOUBLE_EQ(s.worst.silhouette_raw, worst);
}

TEST(LeaveOneSubjectOut, PcaFittedOnAllEqualsTheThesisPostProcessing) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(0.0, 30.0);
  std::vector<double> x;
  for (int i = 0; i < 9; ++i) x.push_back(u(rng));
  const RowMatrix D = line_matrix(x) + RowMatrix::Constant(9, 9, 1.0) - RowMatrix::Identity(9, 9);
  EXPECT_LE((analysis::pca_cosine_distances_fitted_on(D, 3, {0, 1, 2, 3, 4, 5, 6, 7, 8}) -
             analysis::pca_cosine_distances(D, 3))
                .cwiseAbs()
                .maxCoeff(),
            1e-10);
  // Out of sample: the held-out rows do not move the fitted clips' distances.
  const std::vector<int> fit = {1, 2, 4, 5, 7, 8};
  RowMatrix E = D;
  for (int i : {0, 3, 6})
    for (int j = 0; j < 9; ++j)
      if (i != j) E(i, j) = E(j, i) = D(i, j) * 1.7 + 2.0;
  const RowMatrix P = analysis::pca_cosine_distances_fitted_on(D, 3, fit);
  const RowMatrix Q = analysis::pca_cosine_distances_fitted_on(E, 3, fit);
  for (int i : fit)
    for (int j : fit) EXPECT_NEAR(P(i, j), Q(i, j), 1e-12);
  EXPECT_GT((P - Q).cwiseAbs().maxCoeff(), 1e-3);
  EXPECT_THROW(analysis::pca_cosine_distances_fitted_on(D, 3, {0, 0, 1, 2}), InvalidArgument);
  EXPECT_THROW(analysis::pca_cosine_distances_fitted_on(D, 7, fit), InvalidArgument);
}

TEST(LeaveOneSubjectOut, NestedChoiceNeverSeesTheScoredSubject) {
  // Candidate 0 separates the classes for every subject; candidate 1 is the same except that it
  // scrambles subject 03. Outer folds 01 and 02 see subject 03 in their inner folds and must
  // choose candidate 0. Then candidate 1 is made better than candidate 0 on subjects 01 and 02:
  // the choice for fold 03, made on 01 and 02 only, must be candidate 1 although it is bad on 03.
  std::vector<double> good = {0, 1, 2, 10, 11, 12, 20, 21, 22};
  std::vector<double> bad = good;
  bad[2] = 21.5, bad[8] = 2.5;  // subject 03's a and c swapped places
  const RowMatrix A = line_matrix(good), B = line_matrix(bad);
  const study::NestedSelection n = study::nested_selection({A, B}, kLabels, kSubjects);
  ASSERT_EQ(n.folds.size(), 3u);
  EXPECT_EQ(n.folds[0].chosen, 0);
  EXPECT_EQ(n.folds[1].chosen, 0);
  std::vector<double> better = bad;
  for (int i : {0, 1, 3, 4, 6, 7}) better[size_t(i)] = 10.0 * (i / 3);  // subjects 01, 02 collapsed per class
  const RowMatrix C = line_matrix(better);
  const study::NestedSelection m = study::nested_selection({A, C}, kLabels, kSubjects);
  EXPECT_EQ(m.folds[2].chosen, 1);
  EXPECT_LT(m.folds[2].scores.silhouette_raw, 0.5);
  EXPECT_EQ(study::choose_candidate({A, C}, kLabels, kSubjects), 0) << "over all folds the scrambled one loses";
}

TEST(LeaveOneSubjectOut, ErrorsNameTheProblem) {
  const RowMatrix D = line_matrix({0, 1, 10, 11});
  try {
    study::leave_one_subject_out(D, {"a", "a", "b", "b"}, {"01", "01", "01", "01"});
    ADD_FAILURE();
  } catch (const InvalidArgument& e) {
    EXPECT_NE(std::string(e.what()).find("two subjects"), std::string::npos) << e.what();
  }
  EXPECT_THROW(study::leave_one_subject_out(D, {"a", "b"}, {"01", "02"}), InvalidArgument);
  EXPECT_THROW(study::score_fold(D, {"a", "a", "b", "b"}, {"01", "02", "01", "02"}, "09"), InvalidArgument);
  EXPECT_THROW(study::nested_selection({D}, {"a", "a", "b", "b"}, {"01", "02", "01", "02"}), InvalidArgument);
  // Nested: holding out 16 and choosing without 35 leaves 2 clips; said with both subjects.
  const std::vector<std::string> subjects = {"16", "16", "16", "16", "35", "35", "13", "13"};
  try {
    study::check_nested_subjects(subjects);
    ADD_FAILURE();
  } catch (const InvalidArgument& e) {
    EXPECT_NE(std::string(e.what()).find("without subjects '16' and '35' only 2 clips remain"), std::string::npos) << e.what();
  }
  EXPECT_NO_THROW(study::check_nested_subjects({"16", "16", "16", "35", "35", "35", "13", "13", "13"}));
}

TEST(CombinedDistance, MeanScaledSum) {
  const RowMatrix A = line_matrix({0, 1, 3}), B = line_matrix({0, 10, 40});
  const RowMatrix C = analysis::mean_scaled_sum(A, B, 0.25);
  // Off-diagonal means: A (1 + 3 + 2) * 2 / 6 = 2, B (10 + 40 + 30) * 2 / 6 = 80 / 3.
  EXPECT_NEAR(C(0, 2), 0.25 * 3.0 / 2.0 + 0.75 * 40.0 / (80.0 / 3.0), 1e-14);
  EXPECT_THROW(analysis::mean_scaled_sum(A, B, 1.5), InvalidArgument);
  EXPECT_THROW(analysis::mean_scaled_sum(A, RowMatrix::Zero(3, 3), 0.5), InvalidArgument);
}
