// The thesis preset against the thesis's own numbers: d_P* between two clips with per-joint
// Frobenius SRVT equals the thesis's DP distance at depth 1 (depth 1 allows only the identity
// warp), ../shared/reference/thesis/dp_depth1.csv, for motions of thesis_motions.tsv.
#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include "io/csv_reader.hpp"
#include "mocap/amc_parser.hpp"
#include "mocap/asf_parser.hpp"
#include "mocap/manifest.hpp"
#include "mocap/motion_curve.hpp"
#include "srvt/l2_distance.hpp"
#include "test_asf_amc_data.hpp"

using namespace lieshape;
using namespace lieshape::mocap;

namespace {

// Parses the reference CSV: header `motion,<names>`, rows `<name>,<values>`.
std::map<std::string, std::map<std::string, double>> read_reference(const std::string& text) {
  std::map<std::string, std::map<std::string, double>> out;
  std::istringstream in(text);
  std::string line;
  std::vector<std::string> header;
  bool first = true;
  while (std::getline(in, line)) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) continue;
    std::vector<std::string> f;
    std::stringstream ss(line);
    std::string cell;
    while (std::getline(ss, cell, ',')) f.push_back(cell);
    if (first) {
      header = f;
      first = false;
      continue;
    }
    for (size_t c = 1; c < f.size() && c < header.size(); ++c) out[f[0]][header[c]] = std::stod(f[c]);
  }
  return out;
}

}  // namespace

TEST(ThesisPreset, DepthOneDistancesMatchTheThesisReference) {
  MOCAP_SHARED_TEXT("data/cmu/thesis_motions.tsv", manifest_text);
  MOCAP_SHARED_TEXT("reference/thesis/dp_depth1.csv", reference_text);
  const auto rows = parse_manifest(manifest_text, "thesis_motions.tsv");
  const auto reference = read_reference(reference_text);
  ASSERT_GE(rows.size(), 2u);

  std::map<std::string, Skeleton> skeletons;
  std::vector<std::pair<std::string, curve::DiscreteCurve>> curves;
  for (const ManifestEntry& e : rows) {
    if (!skeletons.count(e.asf)) {
      MOCAP_SHARED_TEXT("data/cmu/" + e.asf, asf);
      skeletons.emplace(e.asf, parse_asf(asf, e.asf));
    }
    MOCAP_SHARED_TEXT("data/cmu/" + e.amc, amc);
    const Skeleton& sk = skeletons.at(e.asf);
    const Motion m = parse_amc(amc, e.amc, sk);
    curves.emplace_back(e.name(), thesis_rotation_curve(sk, m, e.range));
    EXPECT_EQ(curves.back().second.size(), e.range.size());
  }

  srvt::SrvtOptions opt;
  opt.normalization = srvt::SrvtNormalization::PerFactor;
  opt.metric = lie::AlgebraMetric::frobenius();
  opt.zero_tolerance = 1e-6;
  double max_abs = 0, max_rel = 0;
  int pairs = 0;
  for (size_t i = 0; i < curves.size(); ++i) {
    for (size_t j = i + 1; j < curves.size(); ++j) {
      const auto ri = reference.find(curves[i].first);
      ASSERT_NE(ri, reference.end()) << curves[i].first << " not in dp_depth1.csv";
      const auto rij = ri->second.find(curves[j].first);
      ASSERT_NE(rij, ri->second.end()) << curves[j].first << " not in dp_depth1.csv";
      const double expected = rij->second;
      // The thesis's SRVT divides vee(eta) by sqrt(||eta||_F) but measures the L2 distance with
      // the Euclidean norm of the 69 vee coordinates; lieshape's Frobenius SRVT keeps q in
      // Frobenius-weighted coordinates (sqrt(2) * vee for SO(3)), so its L2 distance is exactly
      // sqrt(2) times the thesis's (per pair, independently of the motions).
      const double got = srvt::d_P_star(curves[i].second, curves[j].second, opt) / std::sqrt(2.0);
      const double abs_err = std::abs(got - expected);
      max_abs = std::max(max_abs, abs_err);
      max_rel = std::max(max_rel, abs_err / expected);
      EXPECT_NEAR(got, expected, 1e-6 * std::max(1.0, expected))
          << curves[i].first << " vs " << curves[j].first;
      ++pairs;
    }
  }
  std::cout << "thesis dp_depth1: " << pairs << " pairs, max abs diff " << max_abs
            << ", max rel diff " << max_rel << "\n";
}
