// Post-processing of distance matrices (cpp/analysis/, thesis 5.1-5.7): PCA-cosine, k-medoids
// (FasterPAM), classical MDS, silhouettes, ARI; and the normalised feature distance (4.28).
#include <emscripten/bind.h>

#include <set>

#include "analysis/analysis_pipeline.hpp"
#include "analysis/classical_mds.hpp"
#include "analysis/pca_cosine.hpp"
#include "analysis/feature_distance_matrix.hpp"
#include "analysis/kmedoids.hpp"
#include "analysis/silhouette.hpp"
#include "binding_support.hpp"

namespace lieshape::wasm {
namespace {

RowMatrix square_from_js(const val& data, int n, const std::string& what) {
  const std::vector<double> v = to_vector(data, what);
  if (n < 1 || v.size() != static_cast<size_t>(n) * static_cast<size_t>(n))
    throw DimensionMismatch(what + " has " + std::to_string(v.size()) + " numbers, expected n*n with n = " + std::to_string(n));
  RowMatrix D(n, n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) D(i, j) = v[static_cast<size_t>(i) * static_cast<size_t>(n) + static_cast<size_t>(j)];
  return D;
}

// options.init ('build' or 'random') and options.seed, as the CLI's --init / --seed: a seed
// given without init means the random start it seeds (BUILD uses none).
void kmedoids_start_from_js(const val& options, analysis::KMedoidsInit& init, std::uint64_t& seed) {
  seed = seed_value(number_option(options, "seed", 0.0), "option 'seed'");
  const bool seeded = has_option(options, "seed");
  const std::string name = string_option(options, "init", seeded ? "random" : "build");
  if (name == "build") init = analysis::KMedoidsInit::Build;
  else if (name == "random") init = analysis::KMedoidsInit::Random;
  else throw InvalidArgument("option 'init' must be 'build' or 'random', got '" + name + "'");
}

val clustering_to_js(const analysis::ClusteringSummary& s) {
  val out = val::object();
  out.set("medoids", to_int32_array(s.clustering.medoids.data(), s.clustering.medoids.size()));
  out.set("labels", to_int32_array(s.clustering.labels.data(), s.clustering.labels.size()));
  out.set("loss", s.clustering.loss);
  out.set("silhouette", s.silhouette ? val(*s.silhouette) : val::null());
  out.set("adjustedRandIndex", s.adjusted_rand_index);
  return out;
}

val matrix_analysis_to_js(const analysis::MatrixAnalysis& a, const std::vector<int>& labels) {
  val out = val::object();
  out.set("distances", to_float64_array(a.distances.data(), static_cast<size_t>(a.distances.size())));
  out.set("silhouetteTrueLabels", a.silhouette_true_labels ? val(*a.silhouette_true_labels) : val::null());
  if (a.silhouette_true_labels) {
    out.set("silhouetteSamples", to_float64_array(analysis::silhouette_samples(a.distances, labels)));
  } else {
    out.set("silhouetteSamples", val::null());
  }
  out.set("kMedoids", clustering_to_js(a.fasterpam));
  out.set("exhaustivePam", a.exhaustive_pam ? clustering_to_js(*a.exhaustive_pam) : val::null());
  val mds = val::object();
  mds.set("dimensions", static_cast<int>(a.mds.coordinates.cols()));
  mds.set("coordinates", to_float64_array(a.mds.coordinates.data(), static_cast<size_t>(a.mds.coordinates.size())));
  mds.set("eigenvalues", to_float64_array(a.mds.eigenvalues));
  mds.set("mostNegativeEigenvalue", a.mds.most_negative_eigenvalue);
  mds.set("negativeMass", a.mds.negative_mass);
  out.set("mds", mds);
  return out;
}

/// analyze_distance_matrix (analysis_pipeline.hpp) for the row-major n x n `D` and integer class
/// labels -> {raw, pcaCosine}, each {distances, silhouetteTrueLabels, silhouetteSamples, kMedoids,
/// exhaustivePam, mds}. Options: pcaComponents (4), k (5), init ('build'), seed, mdsDimensions (2),
/// exhaustivePamLimit (0 = off).
val analyze(val data, int n, val labels_js, val options) {
  const RowMatrix D = square_from_js(data, n, "distance matrix");
  const std::vector<int> labels = to_int_vector(labels_js, "labels");
  analysis::AnalysisOptions o;
  o.pca_components = int_option(options, "pcaComponents", o.pca_components);
  o.k = int_option(options, "k", o.k);
  kmedoids_start_from_js(options, o.init, o.seed);
  o.mds_dimensions = int_option(options, "mdsDimensions", o.mds_dimensions);
  o.exhaustive_pam_limit = static_cast<std::uint64_t>(number_option(options, "exhaustivePamLimit", 0));
  const analysis::AnalysisReport r = analysis::analyze_distance_matrix(D, labels, o);
  val out = val::object();
  out.set("raw", matrix_analysis_to_js(r.raw, labels));
  out.set("pcaCosine", matrix_analysis_to_js(r.pca_cosine, labels));
  return out;
}

/// FasterPAM alone (options k, init, seed, maxIterations) -> {medoids, labels, loss}.
val k_medoids(val data, int n, val options) {
  const RowMatrix D = square_from_js(data, n, "distance matrix");
  analysis::KMedoidsOptions o;
  o.k = int_option(options, "k", o.k);
  kmedoids_start_from_js(options, o.init, o.seed);
  o.max_iterations = int_option(options, "maxIterations", o.max_iterations);
  const analysis::KMedoidsResult r = analysis::fasterpam(D, o);
  val out = val::object();
  out.set("medoids", to_int32_array(r.medoids.data(), r.medoids.size()));
  out.set("labels", to_int32_array(r.labels.data(), r.labels.size()));
  out.set("loss", r.loss);
  return out;
}

/// The PCA(components)-cosine distance matrix (5.1) -> row-major Float64Array.
val pca_cosine(val data, int n, int components) {
  const RowMatrix P = analysis::pca_cosine_distances(square_from_js(data, n, "distance matrix"), components);
  return to_float64_array(P.data(), static_cast<size_t>(P.size()));
}

/// Classical MDS (5.3-5.6) -> {dimensions, coordinates (n x d row-major), eigenvalues,
/// mostNegativeEigenvalue, negativeMass}.
val classical_mds(val data, int n, int dimensions) {
  const analysis::ClassicalMds m = analysis::classical_mds(square_from_js(data, n, "distance matrix"), dimensions);
  val out = val::object();
  out.set("dimensions", static_cast<int>(m.coordinates.cols()));
  out.set("coordinates", to_float64_array(m.coordinates.data(), static_cast<size_t>(m.coordinates.size())));
  out.set("eigenvalues", to_float64_array(m.eigenvalues));
  out.set("mostNegativeEigenvalue", m.most_negative_eigenvalue);
  out.set("negativeMass", m.negative_mass);
  return out;
}

/// Silhouettes (5.7) of integer labels -> {mean, samples: Float64Array}.
val silhouette(val data, int n, val labels_js) {
  const RowMatrix D = square_from_js(data, n, "distance matrix");
  const VectorXd s = analysis::silhouette_samples(D, to_int_vector(labels_js, "labels"));
  val out = val::object();
  out.set("mean", s.size() ? s.mean() : 0.0);
  out.set("samples", to_float64_array(s));
  return out;
}

std::vector<VectorXd> feature_vectors(val features, const std::string& what) {
  if (!features.isArray()) throw InvalidArgument(what + " must be an array of Float64Array");
  const unsigned n = features["length"].as<unsigned>();
  std::vector<VectorXd> f;
  f.reserve(n);
  for (unsigned i = 0; i < n; ++i) f.push_back(to_eigen(features[i], what + "[" + std::to_string(i) + "]"));
  return f;
}

/// (4.28) between all pairs of feature vectors (an array of Float64Array) -> row-major Float64Array.
/// mirrored (null, or one vector per object: its mirror's features): the mirror-invariant matrix.
val feature_distance_matrix(val features, val mirrored) {
  const std::vector<VectorXd> f = feature_vectors(features, "features");
  const RowMatrix D = mirrored.isUndefined() || mirrored.isNull()
                          ? analysis::normalized_feature_distance_matrix(f)
                          : analysis::mirror_invariant_feature_distance_matrix(f, feature_vectors(mirrored, "mirrored"));
  return to_float64_array(D.data(), static_cast<size_t>(D.size()));
}

}  // namespace

EMSCRIPTEN_BINDINGS(lieshape_analysis) {
  emscripten::function("analyzeDistanceMatrix", guarded<&analyze>);
  emscripten::function("kMedoids", guarded<&k_medoids>);
  emscripten::function("pcaCosine", guarded<&pca_cosine>);
  emscripten::function("classicalMds", guarded<&classical_mds>);
  emscripten::function("silhouette", guarded<&silhouette>);
  emscripten::function("featureDistanceMatrix", guarded<&feature_distance_matrix>);
}

}  // namespace lieshape::wasm
