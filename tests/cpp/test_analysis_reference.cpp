// Reproduction of the thesis's post-processing on its own distance matrices
// (../shared/reference/thesis/, restricted to the 35 motions of ../shared/data/cmu/thesis_motions.tsv).
//
// Oracles, all independent of lieshape:
//  - ../shared/reference/README.md (computed with sklearn): silhouette raw / PCA-cosine with the
//    true labels 0.147 / 0.796 (DP depth 10) and 0.091 / 0.510 (log-signature level 3);
//    exhaustive PAM k = 5 on DP depth 10: ARI 0.786 raw, 0.950 PCA-cosine.
//  - The same quantities to full precision, from /usr/bin/python3 with Debian's sklearn 1.2.1:
//    labels = order of first appearance of the manifest's label column; M = the CSV restricted to
//    the manifest's AMC basenames in manifest order; P = cosine_distances(PCA(n_components=4)
//    .fit_transform(StandardScaler().fit_transform(M))); silhouette_score(X, labels,
//    metric='precomputed'); exhaustive PAM = min over itertools.combinations(range(35), 5) of
//    X[:, S].min(axis=1).sum(), labels argmin over the medoid columns, adjusted_rand_score.
#include <gtest/gtest.h>

#include <fstream>
#include <iostream>
#include <sstream>

#include "analysis/adjusted_rand_index.hpp"
#include "analysis/analysis_pipeline.hpp"
#include "analysis/distance_csv.hpp"
#include "analysis/kmedoids.hpp"
#include "analysis/pca_cosine.hpp"
#include "analysis/silhouette.hpp"
#include "mocap/manifest.hpp"
#include "test_support.hpp"
#include "file_text.hpp"

using namespace lieshape;
using namespace lieshape::analysis;

namespace {

using lieshape::testutil::slurp;  // the file's text, "" when it cannot be read

struct Study {
  RowMatrix D;
  std::vector<int> labels;
};

Study load(const std::string& csv_path, const std::string& manifest_path) {
  const auto entries = mocap::parse_manifest(slurp(manifest_path), manifest_path);
  std::vector<std::string> names, label_names;
  for (const auto& e : entries) {
    names.push_back(e.name());
    label_names.push_back(e.label);
  }
  const NamedDistanceMatrix all = parse_distance_csv(slurp(csv_path), csv_path);
  return {restrict_distance_matrix(all, names).values, encode_labels(label_names)};
}

struct Expected {
  const char* file;
  double sil_raw, sil_pca;               // README, 3 decimals
  double sil_raw_full, sil_pca_full;     // sklearn, full precision
  double pam_raw_loss, pam_pca_loss;     // exhaustive PAM k = 5 (Python brute force)
  double ari_raw, ari_pca;               // adjusted_rand_score of those PAM labels
};

const Expected kExpected[] = {
    {"dp_depth10.csv", 0.147, 0.796, 0.14716307771691126, 0.79560015163757014, 132.15024099835688,
     2.2368179908564629, 0.78607382550335569, 0.94994700270875043},
    {"logsig_level3.csv", 0.091, 0.510, 0.091149421617784124, 0.50997337579088486, 35.493445588607635,
     2.4667353686497937, 0.6878701729447998, 0.6289109871452826},
};

}  // namespace

TEST(ThesisReference, SilhouettesWithTrueLabels) {
  LIESHAPE_SHARED_FILE(manifest, "data/cmu/thesis_motions.tsv");
  for (const Expected& x : kExpected) {
    LIESHAPE_SHARED_FILE(csv, std::string("reference/thesis/") + x.file);
    const Study s = load(csv, manifest);
    ASSERT_EQ(s.D.rows(), 35);
    const double raw = silhouette_score(s.D, s.labels);
    const double pca = silhouette_score(pca_cosine_distances(s.D, 4), s.labels);
    EXPECT_NEAR(raw, x.sil_raw, 5e-4) << x.file;
    EXPECT_NEAR(pca, x.sil_pca, 5e-4) << x.file;
    EXPECT_NEAR(raw, x.sil_raw_full, 1e-12) << x.file;
    EXPECT_NEAR(pca, x.sil_pca_full, 1e-9) << x.file;
  }
}

TEST(ThesisReference, ExhaustivePamAdjustedRandIndex) {
  LIESHAPE_SHARED_FILE(manifest, "data/cmu/thesis_motions.tsv");
  for (const Expected& x : kExpected) {
    LIESHAPE_SHARED_FILE(csv, std::string("reference/thesis/") + x.file);
    const Study s = load(csv, manifest);
    const KMedoidsResult raw = exhaustive_pam(s.D, 5);
    const KMedoidsResult pca = exhaustive_pam(pca_cosine_distances(s.D, 4), 5);
    EXPECT_NEAR(raw.loss, x.pam_raw_loss, 1e-9) << x.file;
    EXPECT_NEAR(pca.loss, x.pam_pca_loss, 1e-9) << x.file;
    EXPECT_NEAR(adjusted_rand_index(s.labels, raw.labels), x.ari_raw, 1e-12) << x.file;
    EXPECT_NEAR(adjusted_rand_index(s.labels, pca.labels), x.ari_pca, 1e-12) << x.file;
    if (std::string(x.file) == "dp_depth10.csv") {  // the README's figures
      EXPECT_NEAR(adjusted_rand_index(s.labels, raw.labels), 0.786, 5e-4);
      EXPECT_NEAR(adjusted_rand_index(s.labels, pca.labels), 0.950, 5e-4);
    }
  }
}

TEST(ThesisReference, FasterPamAndPipelineReport) {
  LIESHAPE_SHARED_FILE(manifest, "data/cmu/thesis_motions.tsv");
  for (const Expected& x : kExpected) {
    LIESHAPE_SHARED_FILE(csv, std::string("reference/thesis/") + x.file);
    const Study s = load(csv, manifest);
    AnalysisOptions o;  // PCA 4, k 5, BUILD init
    const AnalysisReport r = analyze_distance_matrix(s.D, s.labels, o);
    ASSERT_TRUE(r.raw.silhouette_true_labels && r.pca_cosine.silhouette_true_labels);
    EXPECT_NEAR(*r.raw.silhouette_true_labels, x.sil_raw_full, 1e-12);
    EXPECT_NEAR(*r.pca_cosine.silhouette_true_labels, x.sil_pca_full, 1e-9);
    ASSERT_TRUE(r.raw.exhaustive_pam && r.pca_cosine.exhaustive_pam);
    EXPECT_NEAR(r.raw.exhaustive_pam->adjusted_rand_index, x.ari_raw, 1e-12);
    EXPECT_NEAR(r.pca_cosine.exhaustive_pam->adjusted_rand_index, x.ari_pca, 1e-12);
    // FasterPAM can only match or exceed the optimal loss.
    EXPECT_GE(r.raw.fasterpam.clustering.loss, x.pam_raw_loss - 1e-9);
    EXPECT_GE(r.pca_cosine.fasterpam.clustering.loss, x.pam_pca_loss - 1e-9);
    std::cout << x.file << ": FasterPAM(BUILD) k=5 raw loss " << r.raw.fasterpam.clustering.loss
              << " ARI " << r.raw.fasterpam.adjusted_rand_index << " silhouette "
              << r.raw.fasterpam.silhouette.value_or(-9) << "; PCA-cosine loss "
              << r.pca_cosine.fasterpam.clustering.loss << " ARI " << r.pca_cosine.fasterpam.adjusted_rand_index
              << " silhouette " << r.pca_cosine.fasterpam.silhouette.value_or(-9) << "; cMDS most negative eigenvalue raw "
              << r.raw.mds.most_negative_eigenvalue << " (negative mass " << r.raw.mds.negative_mass << ")\n";
    for (std::uint64_t seed = 0; seed < 5; ++seed) {
      KMedoidsOptions km;
      km.k = 5;
      km.init = KMedoidsInit::Random;
      km.seed = seed;
      const KMedoidsResult a = fasterpam(s.D, km), b = fasterpam(r.pca_cosine.distances, km);
      std::cout << "  random seed " << seed << ": raw loss " << a.loss << " ARI "
                << adjusted_rand_index(s.labels, a.labels) << "; PCA-cosine loss " << b.loss << " ARI "
                << adjusted_rand_index(s.labels, b.labels) << "\n";
    }
  }
}
