// Subsequence search (align/subsequence_search.hpp): the open DP against brute force over every
// window, the reported distance against the pairwise alignment of the cut-out window, and the
// thesis manifest's jump windows found in the other jumps' whole files.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>

#include "file_text.hpp"
#include "align/search_resolution.hpp"
#include "align/subsequence_search.hpp"
#include "amc_transforms.hpp"
#include "core/error.hpp"
#include "mocap/manifest.hpp"
#include "srvt/unit_length.hpp"
#include "study/motion_search.hpp"
#include "test_support.hpp"

using namespace lieshape;

namespace {

using lieshape::testutil::slurp;

align::SubsequenceOptions squared_options(int depth, bool unit) {
  align::SubsequenceOptions o;
  o.alignment.dp = {depth, align::DpEnergy::SquaredL2, 0.0, false};
  o.unit_length = unit;
  o.top = 1;
  o.extra_candidates = 0;  // the candidate of best score is the answer
  return o;
}

struct Best {
  int start = -1, end = -1;
  double score = std::numeric_limits<double>::infinity();
};

// min over all windows [a, b) the DP can align with the query: the pairwise squared-L2 energy
// (raw) or (E - |q1|^2 - 1) / 2 of the unit-length pair.
Best brute_force(const curve::DiscreteCurve& query, const curve::DiscreteCurve& rec, const align::SubsequenceOptions& o) {
  const auto& so = o.alignment.srvt;
  const auto pq = align::prepare_curve(o.unit_length ? srvt::unit_length_curve(query, so) : query, so);
  double q1 = 0.0;
  for (Eigen::Index a = 0; a < pq.q.q.rows(); ++a) q1 += pq.q.q.row(a).squaredNorm() / pq.q.q.rows();
  const int n1 = query.segments(), depth = o.alignment.dp.depth;
  Best best;
  for (int a = 0; a < rec.size(); ++a)
    for (int b = a + 2; b <= rec.size(); ++b) {
      const int m = b - a - 1;
      if (m * depth < n1 || m > depth * n1) continue;
      curve::DiscreteCurve cut = align::cut_window(rec, a, b);
      if (o.unit_length) cut = srvt::unit_length_curve(cut, so);
      const double e = align::solve_dp(pq.q, align::prepare_curve(cut, so).q, o.alignment.dp).energy;
      const double s = o.unit_length ? (e - q1 - 1.0) / 2.0 : e;
      if (s < best.score) best = {a, b, s};
    }
  return best;
}

// A recording of `samples` with a time-warped copy of `query`'s motion planted at each of `at`
// (warp u -> u^warp; with warp 1 and copy = query.size(), the query's own samples).
curve::DiscreteCurve planted(std::mt19937_64& rng, const curve::DiscreteCurve& query, int samples,
                             const std::vector<int>& at, int copy, double warp = 1.3) {
  const auto& g = query.group();
  const curve::DiscreteCurve noise = testutil::random_curve(rng, g, samples, nullptr, 6.0);
  const RowMatrix eta_noise = curve::right_log_derivative(noise);
  std::vector<lie::ProductElement> pts{noise.point(0)};
  const double h = 1.0 / (samples - 1);
  for (int k = 0; k + 1 < samples; ++k) {
    VectorXd step = h * eta_noise.row(k).transpose();
    for (const int first : at) {
      if (k < first || k >= first + copy - 1) continue;
      // query sampled along a warp u -> u^warp of the copy's own parameter
      const double u0 = std::pow(static_cast<double>(k - first) / (copy - 1), warp);
      const double u1 = std::pow(static_cast<double>(k + 1 - first) / (copy - 1), warp);
      const auto a = curve::evaluate(query, u0), b = curve::evaluate(query, u1);
      step = (b * a.inverse()).log();
    }
    pts.push_back(lie::ProductElement::exp(g, step) * pts.back());
  }
  return curve::DiscreteCurve::from_trusted(g, noise.grid(), std::move(pts));
}

curve::DiscreteCurve planted(std::mt19937_64& rng, const curve::DiscreteCurve& query, int samples, int at, int copy,
                             double warp = 1.3) {
  return planted(rng, query, samples, std::vector<int>{at}, copy, warp);
}

}  // namespace

TEST(SubsequenceSearch, CutWindowIsItsOwnClip) {
  std::mt19937_64 rng(3);
  const lie::ProductGroup g = lie::ProductGroup{lie::GroupKind::SO3, 2};
  const auto c = testutil::random_curve(rng, g, 30);
  const auto w = align::cut_window(c, 5, 17);
  ASSERT_EQ(w.size(), 12);
  EXPECT_EQ(w.grid()[0], 0.0);
  EXPECT_EQ(w.grid()[11], 1.0);
  EXPECT_NEAR(w.grid()[3], 3.0 / 11.0, 1e-15);
  EXPECT_EQ(w.point(0).rotation(1), c.point(5).rotation(1));
  EXPECT_EQ(w.point(11).rotation(0), c.point(16).rotation(0));
  EXPECT_THROW(align::cut_window(c, 5, 6), InvalidArgument);
  EXPECT_THROW(align::cut_window(c, 20, 31), InvalidArgument);
}

TEST(SubsequenceSearch, RawOpenDpIsTheBestWindowOfThePairwiseDp) {
  std::mt19937_64 rng(11);
  const lie::ProductGroup g = lie::ProductGroup{lie::GroupKind::SO3, 2};
  for (int trial = 0; trial < 3; ++trial) {
    const auto query = testutil::random_curve(rng, g, 7);
    const auto rec = testutil::random_curve(rng, g, 26);
    const auto o = squared_options(3, false);
    const auto found = align::search_subsequence(query, rec, o);
    const Best best = brute_force(query, rec, o);
    ASSERT_EQ(found.size(), 1u);
    EXPECT_NEAR(found[0].score, best.score, 1e-9 * best.score) << "trial " << trial;
    EXPECT_EQ(found[0].start, best.start);
    EXPECT_EQ(found[0].end, best.end);
  }
}

TEST(SubsequenceSearch, UnitLengthScoreIsThePairwiseEnergyAndFindsThePlantedCopy) {
  std::mt19937_64 rng(5);
  const lie::ProductGroup g = lie::ProductGroup{lie::GroupKind::SO3, 2};
  const auto query = testutil::random_curve(rng, g, 9);
  const auto rec = planted(rng, query, 40, 17, 12);  // the copy spans samples 17..28
  const auto o = squared_options(3, true);
  const auto found = align::search_subsequence(query, rec, o);
  ASSERT_EQ(found.size(), 1u);
  const Best best = brute_force(query, rec, o);
  // The found window's score is its own pairwise energy, and it is the best of all windows.
  const auto& so = o.alignment.srvt;
  const auto pq = align::prepare_curve(srvt::unit_length_curve(query, so), so);
  const auto pw = align::prepare_curve(srvt::unit_length_curve(align::cut_window(rec, found[0].start, found[0].end), so), so);
  double q1 = 0.0;
  for (Eigen::Index a = 0; a < pq.q.q.rows(); ++a) q1 += pq.q.q.row(a).squaredNorm() / pq.q.q.rows();
  EXPECT_NEAR(found[0].score, (align::solve_dp(pq.q, pw.q, o.alignment.dp).energy - q1 - 1.0) / 2.0, 1e-9);
  EXPECT_NEAR(found[0].score, best.score, 1e-9);
  EXPECT_EQ(found[0].start, best.start);
  EXPECT_EQ(found[0].end, best.end);
  EXPECT_LE(std::abs(found[0].start - 17), 1);
  EXPECT_LE(std::abs(found[0].end - 29), 1);
}

TEST(SubsequenceSearch, DistanceAndPhiAreThoseOfAligningTheCutWindow) {
  std::mt19937_64 rng(8);
  const lie::ProductGroup g = lie::ProductGroup{lie::GroupKind::SO3, 3};
  const auto query = testutil::random_curve(rng, g, 15);
  const auto rec = planted(rng, query, 120, 50, 20);
  for (bool unit : {false, true}) {
    align::SubsequenceOptions o;
    o.alignment.srvt.normalization = srvt::SrvtNormalization::PerFactor;
    o.alignment.dp = {6, align::DpEnergy::SumOfNorms, 0.0, false};
    o.unit_length = unit;
    o.top = 3;
    const auto found = align::search_subsequence(query, rec, o);
    ASSERT_EQ(found.size(), 3u);
    for (size_t k = 0; k < found.size(); ++k) {
      const auto& m = found[k];
      auto q = query;
      auto w = align::cut_window(rec, m.start, m.end);
      if (unit) {
        q = srvt::unit_length_curve(q, o.alignment.srvt);
        w = srvt::unit_length_curve(w, o.alignment.srvt);
      }
      const auto al = align::align_dp(q, w, o.alignment);
      EXPECT_DOUBLE_EQ(m.distance, al.distance) << "unit " << unit << " window " << k;
      EXPECT_TRUE(m.phi.isApprox(al.phi, 0.0));
      if (k > 0) EXPECT_LE(found[k - 1].distance, m.distance);
      for (size_t l = 0; l < k; ++l) EXPECT_TRUE(m.end <= found[l].start || found[l].end <= m.start) << "overlap";
    }
    EXPECT_LE(std::abs(found[0].start - 50), 2) << "unit " << unit;
    EXPECT_LE(std::abs(found[0].end - 70), 2) << "unit " << unit;
  }
}

// align/search_resolution.hpp: the rate of the resolution policy decides the samples searched
// (never more than a curve's own), windows come back in the recording's own samples, and each
// distance is the pairwise comparison of the query and the cut window with their durations.
TEST(SubsequenceSearch, AtResolutionSearchesAtThePolicysRateAndReportsThePairwiseDistance) {
  std::mt19937_64 rng(21);
  const lie::ProductGroup g = lie::ProductGroup{lie::GroupKind::SO3, 3};
  const auto query = testutil::random_curve(rng, g, 41);
  const auto rec = planted(rng, query, 361, 150, 81);  // the copy spans samples 150..230
  const double fps = 120.0, qs = 40 / fps, rs = 360 / fps;
  for (bool unit : {false, true}) {
    align::SubsequenceOptions o = squared_options(6, unit);
    o.top = 3;
    o.extra_candidates = 2;
    // At the curves' own rate the policy resamples nothing: the plain search's windows, each then
    // refined (rule 4 at r = 1), so the k-th best is at least as close as the plain k-th best.
    o.alignment.resolution.samples_per_second = fps;
    const auto own = align::search_at_resolution(query, qs, rec, rs, o);
    const auto plain = align::search_subsequence(query, rec, o);
    ASSERT_EQ(own.size(), plain.size());
    for (size_t k = 0; k < own.size(); ++k) EXPECT_LE(own[k].distance, plain[k].distance) << "unit " << unit << " " << k;
    for (double rate : {30.0, 40.0, 10.0, 480.0}) {  // 10: a reach of 12, refined coarse to fine
      o.alignment.resolution.samples_per_second = rate;
      const auto found = align::search_at_resolution(query, qs, rec, rs, o);
      ASSERT_EQ(found.size(), 3u) << rate;
      // Rule 1 and 2: the windows of the plain search over the resampled curves (none for a rate
      // above the curves' own), mapped to the recording's samples.
      const int nq = std::min(41, static_cast<int>(std::lround(qs * rate)) + 1);
      const int nr = std::min(361, static_cast<int>(std::lround(rs * rate)) + 1);
      const auto coarse = align::search_subsequence(curve::resample(query, curve::uniform_grid(nq)),
                                                    curve::resample(rec, curve::uniform_grid(nr)), o);
      const double r = 360.0 / (nr - 1);
      std::vector<std::pair<int, int>> mapped, got;
      for (const auto& m : coarse)
        mapped.push_back({static_cast<int>(std::lround(m.start * r)), static_cast<int>(std::lround((m.end - 1) * r)) + 1});
      for (const auto& m : found) got.push_back({m.start, m.end});
      std::sort(mapped.begin(), mapped.end());
      std::sort(got.begin(), got.end());
      // Rule 3: the pairwise distance of the two clips under the policy.
      const auto distance = [&](int start, int end) {
        auto q = query;
        auto w = align::cut_window(rec, start, end);
        if (unit) {
          q = srvt::unit_length_curve(q, o.alignment.srvt);
          w = srvt::unit_length_curve(w, o.alignment.srvt);
        }
        return align::align_dp(q, w, o.alignment, qs, (end - start - 1) / fps);
      };
      // Rule 4, at every rate (480: the mapped windows are at the recording's own samples): the
      // ends move to a distance no larger than the mapped window's.
      for (size_t k = 0; k < got.size(); ++k) {
        const double before = distance(mapped[k].first, mapped[k].second).distance;
        const double after = distance(got[k].first, got[k].second).distance;
        EXPECT_LE(after, before) << "rate " << rate << " window " << k;
      }
      for (size_t k = 0; k < found.size(); ++k) {
        const auto& m = found[k];
        EXPECT_GE(m.end - m.start, 2);
        const auto al = distance(m.start, m.end);
        EXPECT_EQ(m.distance, al.distance) << "rate " << rate << " window " << k;
        EXPECT_TRUE(m.phi.isApprox(al.phi, 0.0));
        if (k > 0) EXPECT_LE(found[k - 1].distance, m.distance);
        for (size_t l = 0; l < k; ++l) EXPECT_TRUE(m.end <= found[l].start || found[l].end <= m.start) << "overlap";
      }
      // The best window is a local minimum: moving one end or both by one sample (where the
      // window keeps 2 samples and its room) does not lower its distance.
      {
        const auto& m = found[0];
        int lo = 0, hi = 361;
        for (size_t l = 1; l < found.size(); ++l) {
          if (found[l].end <= m.start) lo = std::max(lo, found[l].end);
          if (found[l].start >= m.end) hi = std::min(hi, found[l].start);
        }
        int checked = 0;
        for (int ds = -1; ds <= 1; ++ds)
          for (int de = -1; de <= 1; ++de) {
            const int s = m.start + ds, e = m.end + de;
            if ((ds == 0 && de == 0) || s < lo || e > hi || e - s < 2) continue;
            EXPECT_GE(distance(s, e).distance, m.distance) << "rate " << rate << ": " << s << " " << e;
            ++checked;
          }
        EXPECT_GE(checked, 3);
      }
      EXPECT_LE(std::abs(found[0].start - 150), 2 * r) << "unit " << unit << " rate " << rate;
      EXPECT_LE(std::abs(found[0].end - 231), 2 * r) << "unit " << unit << " rate " << rate;
    }
  }
  align::SubsequenceOptions o = squared_options(6, false);
  // A recording too short at the searched rate: the message names both counts and the rate.
  o.alignment.resolution.samples_per_second = 2.0;
  try {
    align::search_at_resolution(query, 0.0, align::cut_window(rec, 0, 31), 30 / fps, o);
    ADD_FAILURE() << "a recording of 2 samples was searched for a query of 41";
  } catch (const InvalidArgument& e) {
    EXPECT_NE(std::string(e.what()).find("too short"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("(query and recording of 41 and 31 samples, searched at 41 and 2: the "
                                          "resolution policy's 2 samples per second)"),
              std::string::npos)
        << e.what();
  }
  o.alignment.resolution.samples_per_second = 30.0;
  EXPECT_THROW(align::search_at_resolution(query, -1.0, rec, rs, o), InvalidArgument);
  EXPECT_THROW(align::search_at_resolution(query, qs, rec, std::nan(""), o), InvalidArgument);
}

// Rule 4 on an exact copy: the query's own samples inside a recording at 120 samples per second,
// searched at 30. The search's window, mapped back, is off by up to 4 samples, which the noise
// floor of resampling turns into a sizeable distance; refined, it is the copy itself.
TEST(SubsequenceSearch, AtResolutionFindsAnExactCopyToTheSample) {
  std::mt19937_64 rng(23);
  const lie::ProductGroup g = lie::ProductGroup{lie::GroupKind::SO3, 3};
  const auto query = testutil::random_curve(rng, g, 121);
  const auto rec = planted(rng, query, 601, 237, 121, 1.0);  // the copy is samples 237..357
  const double fps = 120.0;
  for (bool unit : {false, true}) {
    align::SubsequenceOptions o = squared_options(6, unit);
    o.alignment.resolution.samples_per_second = 30.0;
    const auto found = align::search_at_resolution(query, 120 / fps, rec, 600 / fps, o);
    ASSERT_EQ(found.size(), 1u);
    EXPECT_EQ(found[0].start, 237) << "unit " << unit;
    EXPECT_EQ(found[0].end, 358) << "unit " << unit;
    EXPECT_LT(found[0].distance, 1e-9) << "unit " << unit;
  }
}

// ... also when the query begins and ends nearly still (a jump's run-up and landing): the coarse
// search cannot tell where a still part begins (compressing it costs almost nothing) and found
// such a copy 7 frames late and 9 short, at the resampling noise floor (0.22 on a CMU jump). The
// refinement's search at the recording's own samples around the window finds the copy. (Parts
// that are exactly still: ExactCopyWithHeldEndsIsFound.)
TEST(SubsequenceSearch, AtResolutionFindsAnExactCopyThatStartsAndEndsStill) {
  std::mt19937_64 rng(29);
  const lie::ProductGroup g = lie::ProductGroup{lie::GroupKind::SO3, 3};
  const auto moving = testutil::random_curve(rng, g, 131);
  const RowMatrix eta = curve::right_log_derivative(moving);
  std::vector<lie::ProductElement> pts{moving.point(0)};
  for (int k = 0; k + 1 < moving.size(); ++k) {
    const double speed = k < 30 || k >= 110 ? 0.03 : 1.0;  // standing: a little sway, as in mocap
    const VectorXd step = speed * eta.row(k).transpose() / (moving.size() - 1.0);
    pts.push_back(lie::ProductElement::exp(g, step) * pts.back());
  }
  const auto query = curve::DiscreteCurve::from_trusted(g, moving.grid(), std::move(pts));
  const double fps = 120.0;
  for (int at : {601, 1499, 1502}) {
    const auto rec = planted(rng, query, 3001, at, 131, 1.0);
    for (bool unit : {false, true}) {
      align::SubsequenceOptions o = squared_options(10, unit);
      o.alignment.resolution.samples_per_second = 30.0;
      const auto found = align::search_at_resolution(query, 130 / fps, rec, 3000 / fps, o);
      ASSERT_EQ(found.size(), 1u);
      EXPECT_EQ(found[0].start, at) << "at " << at << " unit " << unit;
      EXPECT_EQ(found[0].end, at + 131) << "at " << at << " unit " << unit;
      EXPECT_LT(found[0].distance, 1e-9) << "at " << at << " unit " << unit;
    }
  }
}

// Rule 5 on repeated motions: exact copies next to each other (3 samples apart, and three
// touching). The first pass's coarse windows spill a cell or two into the neighbouring copy, which
// then overlaps them and is passed over (found: 2 of 5, and a noise window); the free stretches
// searched again once the windows are refined hold every copy, each found to the sample.
TEST(SubsequenceSearch, AtResolutionTopFindsCopiesNextToEachOther) {
  std::mt19937_64 rng(31);
  const lie::ProductGroup g = lie::ProductGroup{lie::GroupKind::SO3, 3};
  const auto query = testutil::random_curve(rng, g, 121);
  const std::vector<int> at{200, 324, 700, 821, 942};  // samples 200..320, 324..444; 700..820, 821..941, 942..1062
  const auto rec = planted(rng, query, 1501, at, 121, 1.0);
  const double fps = 120.0;
  // Also at 10 samples per second (a reach of 12 samples).
  for (double rate : {30.0, 10.0})
    for (bool unit : {false, true}) {
      align::SubsequenceOptions o = squared_options(6, unit);
      o.alignment.resolution.samples_per_second = rate;
      o.top = 5;
      o.extra_candidates = 2;
      const auto found = align::search_at_resolution(query, 120 / fps, rec, 1500 / fps, o);
      ASSERT_EQ(found.size(), 5u) << "unit " << unit << " rate " << rate;
      std::vector<int> starts;
      for (const auto& m : found) {
        starts.push_back(m.start);
        EXPECT_EQ(m.end, m.start + 121) << "unit " << unit << " rate " << rate << " start " << m.start;
        EXPECT_LT(m.distance, 1e-9) << "unit " << unit << " rate " << rate << " start " << m.start;
      }
      std::sort(starts.begin(), starts.end());
      EXPECT_EQ(starts, at) << "unit " << unit << " rate " << rate;
    }
}

TEST(SubsequenceSearch, RejectsBadInput) {
  std::mt19937_64 rng(1);
  const auto q = testutil::random_curve(rng, lie::ProductGroup{lie::GroupKind::SO3, 2}, 40);
  const auto r = testutil::random_curve(rng, lie::ProductGroup{lie::GroupKind::SO3, 2}, 60);
  auto o = squared_options(3, false);
  EXPECT_THROW(align::search_subsequence(q, testutil::random_curve(rng, lie::ProductGroup{lie::GroupKind::SO3, 3}, 60), o), DimensionMismatch);
  EXPECT_THROW(align::search_subsequence(q, testutil::random_curve(rng, lie::ProductGroup{lie::GroupKind::SO3, 2}, 10), o), InvalidArgument);
  const VectorXd grid = testutil::random_grid(rng, 60);
  EXPECT_THROW(align::search_subsequence(q, testutil::random_curve(rng, lie::ProductGroup{lie::GroupKind::SO3, 2}, 60, &grid), o), InvalidArgument);
  o.top = 0;
  EXPECT_THROW(align::search_subsequence(q, r, o), InvalidArgument);
}

// The thesis manifest's jump windows, searched with the default preset in the other jumps'
// WHOLE files, land on those files' jumps; each distance is the preset's pairwise distance of
// the query and the window built as its own clip from the file (build_curves with that range).
TEST(SubsequenceSearch, ThesisJumpsLandOnTheOtherJumps) {
  LIESHAPE_SHARED_FILE(manifest_path, "data/cmu/thesis_motions.tsv");
  const std::string folder = std::filesystem::path(manifest_path).parent_path().string();
  std::vector<study::MotionSource> jumps;
  for (const auto& e : mocap::parse_manifest(slurp(manifest_path), manifest_path))
    if (e.label == "Forward Jump")
      jumps.push_back({e.name(), e.label, folder + "/" + e.asf, slurp(folder + "/" + e.asf), folder + "/" + e.amc,
                       slurp(folder + "/" + e.amc), e.range});
  ASSERT_EQ(jumps.size(), 9u);
  const study::StudyOptions options = study::preset("default", study::Method::Dp);
#ifdef LIESHAPE_UNDER_SANITIZER
  const std::vector<size_t> queries{0};
  jumps.resize(3);
#else
  const std::vector<size_t> queries{0, 5};  // one of subject 16, one of subject 13
#endif
  for (size_t qi : queries) {
    const auto query = study::search_query(jumps[qi], options);
    for (size_t r = 0; r < jumps.size(); ++r) {
      if (r == qi) continue;
      const auto res = study::search_recording(query, jumps[r], options, 1);
      ASSERT_TRUE(res.error.empty()) << res.error;
      ASSERT_EQ(res.windows.size(), 1u);
      const auto& m = res.windows[0];
      const auto& want = jumps[r].range;
      EXPECT_TRUE(m.start < want.end && want.start < m.end)
          << jumps[qi].name << " in " << jumps[r].name << ": found [" << m.start << ", " << m.end
          << "), jump at [" << want.start << ", " << want.end << ")";
      study::MotionSource cut = jumps[r];
      cut.range = {m.start, m.end};
      // The pair as `distances` compares it: each clip with its own initial heading removed.
      std::vector<double> seconds;
      const auto curves = study::build_curves({jumps[qi], cut}, options, &seconds);
      const double pairwise = align::align_prepared(align::prepare_curve(curves[0], options.dp.srvt, seconds[0]),
                                                    align::prepare_curve(curves[1], options.dp.srvt, seconds[1]),
                                                    options.dp)
                                  .distance;
      EXPECT_NEAR(m.distance, pairwise, 1e-12 * pairwise) << jumps[r].name;
    }
  }
}

// Rule 4 skips windows that cannot be compared: in a recording that is still except for one
// step, windows that leave the step out do not move under unit length (an error for a pair), and
// the refined window keeps the step.
TEST(SubsequenceSearch, AtResolutionRefinementSkipsWindowsThatDoNotMove) {
  std::mt19937_64 rng(29);
  const lie::ProductGroup g = lie::ProductGroup{lie::GroupKind::SO3, 2};
  const auto query = testutil::random_curve(rng, g, 9);
  std::vector<lie::ProductElement> pts(81, lie::ProductElement(g));  // the identity
  Eigen::VectorXd xi(g.dim());
  for (Eigen::Index i = 0; i < xi.size(); ++i) xi[i] = 0.3 + 0.1 * static_cast<double>(i);
  for (int k = 41; k < 81; ++k) pts[static_cast<size_t>(k)] = lie::ProductElement::exp(g, xi);  // one step, 40 -> 41
  const curve::DiscreteCurve rec(g, curve::uniform_grid(81), std::move(pts));
  align::SubsequenceOptions o = squared_options(3, true);
  o.alignment.resolution.samples_per_second = 30.0;
  const auto found = align::search_at_resolution(query, 8 / 120.0, rec, 80 / 120.0, o);
  ASSERT_EQ(found.size(), 1u);
  EXPECT_LE(found[0].start, 40);
  EXPECT_GE(found[0].end, 42);
  EXPECT_TRUE(std::isfinite(found[0].distance));
}

// The default preset removes each clip's initial heading, so the search compares the query with
// each window so and searches both curves in their heading frames (study::search_heading): a
// copy of the query facing elsewhere, planted in a recording, is found to the frame at distance
// 0, as `distances` would compare it. With the heading kept it is not.
TEST(SubsequenceSearch, DefaultPresetFindsACopyFacingElsewhere) {
  LIESHAPE_SHARED_FILE(asf_path, "data/cmu/subjects/16/16.asf");
  const std::string dir = std::filesystem::path(asf_path).parent_path().string();
  const std::string asf = slurp(asf_path), jump = slurp(dir + "/16_05.amc");
  testutil::AmcText query_frames = testutil::read_amc_text(jump);
  query_frames.frames = {query_frames.frames.begin() + 90, query_frames.frames.begin() + 220};
  const testutil::AmcText other = testutil::read_amc_text(slurp(dir + "/16_06.amc"));
  const study::MotionSource query{"16_05.amc", "Forward Jump", "16.asf", asf, "16_05.amc", jump, {90, 220}};
  const study::StudyOptions options = study::preset("default", study::Method::Dp);
  study::StudyOptions keep = options;
  keep.heading = mocap::Heading::Keep;
  for (const double yaw : {0.0, 1.3, -2.6}) {
    testutil::AmcText rec = other;
    rec.frames.resize(200);
    const testutil::AmcText turned = testutil::turn_root(query_frames, yaw);
    rec.frames.insert(rec.frames.end(), turned.frames.begin(), turned.frames.end());
    rec.frames.insert(rec.frames.end(), other.frames.begin() + 330, other.frames.end());
    const study::MotionSource recording{"planted.amc", "", "16.asf", asf, "planted.amc", testutil::write_amc_text(rec), {}};
    const auto found = study::search_recording(study::search_query(query, options), recording, options, 1);
    ASSERT_TRUE(found.error.empty()) << found.error;
    ASSERT_EQ(found.windows.size(), 1u);
    EXPECT_EQ(found.windows[0].start, 200) << "yaw " << yaw;
    EXPECT_EQ(found.windows[0].end, 330) << "yaw " << yaw;
    EXPECT_LE(found.windows[0].distance, 1e-9) << "yaw " << yaw;
    const auto kept = study::search_recording(study::search_query(query, keep), recording, keep, 1);
    ASSERT_EQ(kept.windows.size(), 1u);
    std::printf("yaw %.1f: found [%d, %d) at %.3g; with the heading kept [%d, %d) at %.3g\n", yaw,
                found.windows[0].start, found.windows[0].end, found.windows[0].distance, kept.windows[0].start,
                kept.windows[0].end, kept.windows[0].distance);
    if (yaw != 0.0) EXPECT_GT(kept.windows[0].distance, 1e-2) << "yaw " << yaw << ": the heading should matter without it";
  }
}

// --top near INT_MAX: `top + extra_candidates` overflowed int, and the search returned no window
// at all (nor did the CLI's `--top 2147483646`). Every window that fits is returned instead, the
// same as for a large but modest top.
TEST(SubsequenceSearch, TopNearIntMaxReturnsTheWindowsThatFit) {
  std::mt19937_64 rng(41);
  const lie::ProductGroup g = lie::ProductGroup{lie::GroupKind::SO3, 2};
  const auto query = testutil::random_curve(rng, g, 9);
  const auto rec = planted(rng, query, 60, 20, 12);
  for (bool unit : {false, true}) {
    auto o = squared_options(3, unit);
    o.extra_candidates = 2;
    o.top = 1000;
    const auto modest = align::search_subsequence(query, rec, o);
    ASSERT_GE(modest.size(), 2u);
    for (int top : {std::numeric_limits<int>::max() - 1, std::numeric_limits<int>::max()}) {
      o.top = top;
      const auto all = align::search_subsequence(query, rec, o);
      ASSERT_EQ(all.size(), modest.size()) << "top " << top << " unit " << unit;
      for (size_t k = 0; k < all.size(); ++k) {
        EXPECT_EQ(all[k].start, modest[k].start);
        EXPECT_EQ(all[k].end, modest[k].end);
      }
      o.alignment.resolution.samples_per_second = 30.0;
      EXPECT_FALSE(align::search_at_resolution(query, 8 / 120.0, rec, 59 / 120.0, o).empty()) << "top " << top;
      o.alignment.resolution = {};
    }
  }
}

namespace {

// 16_05[90:220] (a jump, held still `hold` frames at either end when hold > 0: its first and
// last frames repeated, as exported or cleaned clips hold them), optionally with Gaussian noise of
// `noise_deg` on every rotation channel, planted at frame `at` of 16_16 (the frames before and
// after it 16_16's own). The query and the recording as MotionSources.
struct PlantedJump {
  study::MotionSource query, recording;
  int start = 0, end = 0;  // the copy in the recording
};

PlantedJump planted_jump(const std::string& dir, int hold, int at, double noise_deg = 0.0, unsigned seed = 7) {
  const std::string asf = slurp(dir + "/16.asf"), jump = slurp(dir + "/16_05.amc");
  testutil::AmcText q = testutil::read_amc_text(jump);
  q.frames = {q.frames.begin() + 90, q.frames.begin() + 220};
  if (hold > 0) {
    const auto first = q.frames.front(), last = q.frames.back();
    q.frames.insert(q.frames.begin(), static_cast<size_t>(hold), first);
    q.frames.insert(q.frames.end(), static_cast<size_t>(hold), last);
  }
  testutil::AmcText copy = q;
  if (noise_deg > 0.0) {
    std::mt19937_64 rng(seed);
    std::normal_distribution<double> n(0.0, noise_deg);
    for (auto& frame : copy.frames)
      for (auto& [bone, v] : frame)
        for (size_t k = bone == "root" ? 3 : 0; k < v.size(); ++k) v[k] += n(rng);
  }
  testutil::AmcText rec = testutil::read_amc_text(slurp(dir + "/16_16.amc"));
  const auto rest = std::vector<std::vector<testutil::AmcText::Line>>(rec.frames.begin() + at, rec.frames.end());
  rec.frames.resize(static_cast<size_t>(at));
  rec.frames.insert(rec.frames.end(), copy.frames.begin(), copy.frames.end());
  rec.frames.insert(rec.frames.end(), rest.begin(), rest.end());
  PlantedJump p;
  p.query = {"query.amc", "Forward Jump", "16.asf", asf, "query.amc", testutil::write_amc_text(q), {}};
  p.recording = {"planted.amc", "", "16.asf", asf, "planted.amc", testutil::write_amc_text(rec), {}};
  p.start = at;
  p.end = at + static_cast<int>(copy.frames.size());
  return p;
}

// The distance `distances` gives for the query and frames [start, end) of the recording.
double pairwise(const PlantedJump& p, int start, int end, const study::StudyOptions& options) {
  study::MotionSource cut = p.recording;
  cut.range = {start, end};
  std::vector<double> seconds;
  const auto curves = study::build_curves({p.query, cut}, options, &seconds);
  return align::align_prepared(align::prepare_curve(curves[0], options.dp.srvt, seconds[0]),
                               align::prepare_curve(curves[1], options.dp.srvt, seconds[1]), options.dp)
      .distance;
}

}  // namespace

// A recording at or below the search's rate is searched at its own frames (the query resampled,
// the recording not: r = 1), and its windows used to be taken as the open DP found them: the
// exact copy in a 30 Hz recording came out 2 frames short at 0.18. Refined in the file's own
// frames, it is found to the frame.
TEST(SubsequenceSearch, ExactCopyInARecordingAtTheSearchRateIsFoundToTheFrame) {
  LIESHAPE_SHARED_FILE(asf_path, "data/cmu/subjects/16/16.asf");
  PlantedJump p = planted_jump(std::filesystem::path(asf_path).parent_path().string(), 0, 200);
  for (double fps : {30.0, 24.0}) {
    p.recording.frames_per_second = fps;  // the query stays at 120 (resampled to 33 samples)
    const study::StudyOptions options = study::preset("default", study::Method::Dp);
    const auto found = study::search_recording(study::search_query(p.query, options), p.recording, options, 1);
    ASSERT_TRUE(found.error.empty()) << found.error;
    ASSERT_EQ(found.windows.size(), 1u);
    const auto& m = found.windows[0];
    EXPECT_EQ(m.start, p.start) << fps << " fps";
    EXPECT_EQ(m.end, p.end) << fps << " fps";
    EXPECT_LT(m.distance, 1e-9) << fps << " fps: [" << m.start << ", " << m.end << ")";
  }
}

// An exact copy of a query whose first and last frames are held: inside a hold the SRVT is 0,
// so the open DP scores trimmed windows as the copy, but their distances are not 0 (found: 3 to
// 36 frames short at 0.13-0.19, at 30 and at 120 samples per second). The refinement tries the
// holds' ends and finds the copy.
TEST(SubsequenceSearch, ExactCopyWithHeldEndsIsFound) {
  LIESHAPE_SHARED_FILE(asf_path, "data/cmu/subjects/16/16.asf");
  const std::string dir = std::filesystem::path(asf_path).parent_path().string();
#ifdef LIESHAPE_UNDER_SANITIZER
  const std::vector<int> holds{10};
#else
  const std::vector<int> holds{2, 10, 40};
#endif
  for (int hold : holds) {
    const PlantedJump p = planted_jump(dir, hold, 150);
    for (double rate : {30.0, 120.0}) {
      study::StudyOptions options = study::preset("default", study::Method::Dp);
      options.dp.resolution.samples_per_second = rate;
      EXPECT_LT(pairwise(p, p.start, p.end, options), 1e-9) << "the copy itself";
      const auto found = study::search_recording(study::search_query(p.query, options), p.recording, options, 1);
      ASSERT_TRUE(found.error.empty()) << found.error;
      ASSERT_EQ(found.windows.size(), 1u);
      const auto& m = found.windows[0];
      EXPECT_LT(m.distance, 1e-9) << "hold " << hold << " rate " << rate << ": [" << m.start << ", " << m.end << ")";
      EXPECT_EQ(m.start, p.start) << "hold " << hold << " rate " << rate;
      EXPECT_EQ(m.end, p.end) << "hold " << hold << " rate " << rate;
    }
  }
}

// A noisy copy (0.5 degrees on every channel): the refinement moved one end at a time and
// stopped at [201, 329) at 0.4169, where each single move was worse but the planted [200, 330) was
// 4.5% closer (0.3980). It now also moves both ends together, so no window with both ends within
// 2 frames of the one found is closer.
TEST(SubsequenceSearch, NoisyCopyIsAJointLocalMinimum) {
  LIESHAPE_SHARED_FILE(asf_path, "data/cmu/subjects/16/16.asf");
  const PlantedJump p = planted_jump(std::filesystem::path(asf_path).parent_path().string(), 0, 200, 0.5, 1);
  const study::StudyOptions options = study::preset("default", study::Method::Dp);
  const auto found = study::search_recording(study::search_query(p.query, options), p.recording, options, 1);
  ASSERT_TRUE(found.error.empty()) << found.error;
  ASSERT_EQ(found.windows.size(), 1u);
  const auto& m = found.windows[0];
  EXPECT_NEAR(m.distance, pairwise(p, m.start, m.end, options), 1e-12);
  std::printf("noisy copy at [%d, %d): found [%d, %d) at %.6g, the planted window at %.6g\n", p.start, p.end, m.start,
              m.end, m.distance, pairwise(p, p.start, p.end, options));
  EXPECT_LE(m.distance, pairwise(p, p.start, p.end, options) + 1e-12);
  for (int ds = -2; ds <= 2; ++ds)
    for (int de = -2; de <= 2; ++de)
      if (ds != 0 || de != 0)
        EXPECT_GE(pairwise(p, m.start + ds, m.end + de, options), m.distance) << ds << " " << de;
}

// The thesis preset compares a pair with the clip whose name sorts first as the first curve
// (StudyOptions::first_curve_by_name; the DP is not symmetric). Search reported d(query, window)
// for every window: 4.684 for 13_11's best window where `distances` gives 4.574. It reports the
// number `distances` gives (its matrix of the two clips, named as in a manifest of them).
TEST(SubsequenceSearch, ThesisPresetReportsTheDistanceOfDistances) {
  LIESHAPE_SHARED_FILE(manifest_path, "data/cmu/thesis_motions.tsv");
  const std::string folder = std::filesystem::path(manifest_path).parent_path().string();
  const auto source = [&](const std::string& subject, const std::string& clip, mocap::FrameRange range) {
    const std::string dir = folder + "/subjects/" + subject + "/";
    return study::MotionSource{clip + ".amc", "", dir + subject + ".asf", slurp(dir + subject + ".asf"),
                               dir + clip + ".amc", slurp(dir + clip + ".amc"), range};
  };
  const study::StudyOptions options = study::preset("thesis", study::Method::Dp);
  ASSERT_TRUE(options.first_curve_by_name);
  const study::MotionSource query = source("16", "16_05", {90, 220});
  const study::SearchQuery sq = study::search_query(query, options);
  // 13_11 sorts before 16_05 (the window is the first curve); 16_06 after it; and a window of the
  // query's own file before the query's frames ("16_05.amc:0-20" < "16_05.amc:90-220").
  for (const auto& rec : {source("13", "13_11", {}), source("16", "16_06", {}), source("16", "16_05", {})}) {
    const auto found = study::search_recording(sq, rec, options, 2);
    ASSERT_TRUE(found.error.empty()) << found.error;
    ASSERT_FALSE(found.windows.empty());
    for (size_t k = 0; k < found.windows.size(); ++k) {
      const auto& m = found.windows[k];
      if (k > 0) EXPECT_LE(found.windows[k - 1].distance, m.distance);
      study::MotionSource cut = rec;
      cut.range = {m.start, m.end};
      const auto [qname, wname] = study::search_pair_names(sq, rec.amc_file, m.start, m.end);
      std::vector<double> seconds;
      const auto curves = study::build_curves({query, cut}, options, &seconds);
      const RowMatrix d = study::distance_matrix(curves, options, {}, {qname, wname}, seconds);
      // (to rounding: a window cut from the whole file's curve, not built from its frames alone)
      EXPECT_NEAR(m.distance, d(0, 1), 1e-12 * std::max(1.0, d(0, 1))) << wname << " against " << qname;
      const double query_first = align::align_prepared(align::prepare_curve(curves[0], options.dp.srvt, seconds[0]),
                                                       align::prepare_curve(curves[1], options.dp.srvt, seconds[1]),
                                                       options.dp)
                                     .distance;
      if (wname < qname) EXPECT_GT(std::abs(m.distance - query_first), 1e-6) << wname << ": the order matters here";
      else EXPECT_NEAR(m.distance, query_first, 1e-12 * std::max(1.0, query_first)) << wname;
    }
  }
}

// A recording (or query) of bit-identical samples does not move, yet rounding (R R^T is not
// exactly I) gives it increments of about 1e-16, which the native search rescaled to unit length
// and compared as a shape (an all-still CMU file at 1.226; wasm refused it). Under unit length it
// is refused, as a curve that does not move.
TEST(SubsequenceSearch, BitIdenticalSamplesDoNotMove) {
  std::mt19937_64 rng(43);
  const lie::ProductGroup g = lie::ProductGroup{lie::GroupKind::SO3, 3};
  const auto query = testutil::random_curve(rng, g, 9);
  const auto mover = testutil::random_curve(rng, g, 2);
  const std::vector<lie::ProductElement> same(60, mover.point(1));
  const curve::DiscreteCurve still = curve::DiscreteCurve::from_trusted(g, curve::uniform_grid(60), same);
  double rounding = 0.0;  // the increments are rounding, not exactly 0
  const RowMatrix eta = curve::right_log_derivative(still);
  for (Eigen::Index k = 0; k < eta.rows(); ++k) rounding = std::max(rounding, eta.row(k).norm());
  std::printf("largest increment of bit-identical samples: %.3g\n", rounding);
  for (bool unit : {true, false}) {
    auto o = squared_options(3, unit);
    if (unit) {
      EXPECT_THROW(align::search_subsequence(query, still, o), InvalidArgument);
      EXPECT_THROW(align::search_subsequence(align::cut_window(still, 0, 9), query, o), InvalidArgument);
      o.alignment.resolution.samples_per_second = 30.0;
      EXPECT_THROW(align::search_at_resolution(query, 8 / 120.0, still, 59 / 120.0, o), InvalidArgument);
    } else {
      EXPECT_FALSE(align::search_subsequence(query, still, o).empty()) << "raw curves need no length";
    }
  }
}

// --threads: the ladder's rungs, the candidates' refinements and the window refinement's
// comparisons run in parallel, and the windows found are those of the serial search to the bit
// (windows, scores, distances and warps), raw and under unit length, at the recording's own rate
// and at coarser ones (window refinement by single samples and coarse to fine), with --top 3 over
// copies next to each other and a warped one among noise.
TEST(SubsequenceSearch, ThreadsFindTheWindowsOfTheSerialSearchToTheBit) {
  std::mt19937_64 rng(37);
  const lie::ProductGroup g = lie::ProductGroup{lie::GroupKind::SO3, 3};
  const auto query = testutil::random_curve(rng, g, 121);
  const auto rec = planted(rng, query, 1501, std::vector<int>{200, 324, 900}, 121, 1.15);
  const double fps = 120.0;
  const auto same = [](const std::vector<align::SubsequenceMatch>& a, const std::vector<align::SubsequenceMatch>& b,
                       const std::string& what) {
    ASSERT_EQ(a.size(), b.size()) << what;
    for (size_t k = 0; k < a.size(); ++k) {
      EXPECT_EQ(a[k].start, b[k].start) << what << " window " << k;
      EXPECT_EQ(a[k].end, b[k].end) << what << " window " << k;
      EXPECT_EQ(a[k].distance, b[k].distance) << what << " window " << k;  // bit for bit
      EXPECT_EQ(a[k].score, b[k].score) << what << " window " << k;
      EXPECT_TRUE(a[k].phi == b[k].phi && a[k].grid == b[k].grid) << what << " window " << k;
    }
  };
  for (bool unit : {false, true}) {
    align::SubsequenceOptions o = squared_options(6, unit);
    o.top = 3;
    o.extra_candidates = 2;
    const auto serial = align::search_subsequence(query, rec, o);
    ASSERT_EQ(serial.size(), 3u);
    for (int threads : {2, 3, 0}) {
      align::SubsequenceOptions t = o;
      t.threads = threads;
      same(serial, align::search_subsequence(query, rec, t), "own rate, unit " + std::to_string(unit) + ", threads " +
                                                                 std::to_string(threads));
    }
    for (double rate : {30.0, 10.0}) {
      o.alignment.resolution.samples_per_second = rate;
      const auto coarse = align::search_at_resolution(query, 120 / fps, rec, 1500 / fps, o);
      ASSERT_EQ(coarse.size(), 3u);
      align::SubsequenceOptions t = o;
      t.threads = 2;
      same(coarse, align::search_at_resolution(query, 120 / fps, rec, 1500 / fps, t),
           "rate " + std::to_string(rate) + ", unit " + std::to_string(unit));
    }
  }
  align::SubsequenceOptions bad = squared_options(6, true);
  bad.threads = -1;
  EXPECT_THROW(align::search_subsequence(query, rec, bad), InvalidArgument);
}

// Progress: each of the ladder's open DPs once, counted in order (from whichever thread), then
// each window's refinement.
TEST(SubsequenceSearch, ProgressCountsTheOpenDpsAndTheRefinements) {
  std::mt19937_64 rng(41);
  const lie::ProductGroup g = lie::ProductGroup{lie::GroupKind::SO3, 3};
  const auto query = testutil::random_curve(rng, g, 61);
  const auto rec = planted(rng, query, 601, 237, 61, 1.0);
  for (int threads : {1, 2}) {
    align::SubsequenceOptions o = squared_options(6, true);
    o.alignment.resolution.samples_per_second = 30.0;
    o.threads = threads;
    std::vector<std::string> told;
    o.progress = [&](const std::string& what) { told.push_back(what); };
    ASSERT_EQ(align::search_at_resolution(query, 60 / 120.0, rec, 600 / 120.0, o).size(), 1u);
    ASSERT_GE(told.size(), 3u) << "threads " << threads;
    const std::string last_dp = told[told.size() - 2];  // "open DP R of R", then the refinement
    const std::string rungs = last_dp.substr(last_dp.rfind(' ') + 1);
    ASSERT_GE(std::stoi(rungs), 2) << last_dp;
    ASSERT_EQ(told.size(), static_cast<size_t>(std::stoi(rungs)) + 1) << "threads " << threads;
    for (int k = 0; k < std::stoi(rungs); ++k)
      EXPECT_EQ(told[static_cast<size_t>(k)], "open DP " + std::to_string(k + 1) + " of " + rungs);
    EXPECT_EQ(told.back(), "refining window 1 of 1");
  }
}
