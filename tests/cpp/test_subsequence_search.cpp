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
    // At the curves' own rate the policy changes nothing: the plain search, bit for bit.
    o.alignment.resolution.samples_per_second = fps;
    const auto own = align::search_at_resolution(query, qs, rec, rs, o);
    const auto plain = align::search_subsequence(query, rec, o);
    ASSERT_EQ(own.size(), plain.size());
    for (size_t k = 0; k < own.size(); ++k) {
      EXPECT_EQ(own[k].start, plain[k].start);
      EXPECT_EQ(own[k].end, plain[k].end);
      EXPECT_EQ(own[k].distance, plain[k].distance);
    }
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
      // Rule 4: below the recording's own rate each end moved by at most ceil(r) samples, to a
      // distance no larger than the mapped window's; above it (480) the mapped windows as they are.
      const int reach = static_cast<int>(std::ceil(r - 1e-9));
      if (r == 1.0) EXPECT_EQ(got, mapped) << "rate " << rate;
      for (size_t k = 0; k < got.size(); ++k) {
        EXPECT_LE(std::abs(got[k].first - mapped[k].first), reach) << "rate " << rate;
        EXPECT_LE(std::abs(got[k].second - mapped[k].second), reach) << "rate " << rate;
        if (r > 1.0) {
          const double before = distance(mapped[k].first, mapped[k].second).distance;
          const double after = distance(got[k].first, got[k].second).distance;
          EXPECT_LE(after, before) << "rate " << rate << " window " << k;
        }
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
      // The best window is a local minimum: moving either end by one sample (where the window
      // keeps 2 samples, its room and each end within reach of the mapped one) does not lower its
      // distance.
      if (r > 1.0) {
        const auto& m = found[0];
        const auto origin = *std::min_element(mapped.begin(), mapped.end(), [&](const auto& a, const auto& b) {
          return std::abs(a.first - m.start) < std::abs(b.first - m.start);
        });
        int lo = 0, hi = 361;
        for (size_t l = 1; l < found.size(); ++l) {
          if (found[l].end <= m.start) lo = std::max(lo, found[l].end);
          if (found[l].start >= m.end) hi = std::min(hi, found[l].start);
        }
        int checked = 0;
        for (const auto& [s, e] : {std::pair{m.start - 1, m.end}, std::pair{m.start + 1, m.end},
                                   std::pair{m.start, m.end - 1}, std::pair{m.start, m.end + 1}}) {
          if (s < lo || e > hi || e - s < 2 || std::abs(s - origin.first) > reach || std::abs(e - origin.second) > reach)
            continue;
          EXPECT_GE(distance(s, e).distance, m.distance) << s << " " << e;
          ++checked;
        }
        EXPECT_GE(checked, 2);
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
// that are exactly still would make every trimmed window the same shape: no test of that.)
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
