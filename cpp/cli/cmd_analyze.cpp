// `lieshape analyze D.csv --manifest FILE.tsv [--pca 4] [--k K] [--seed S] --out report.json`:
// chapter 5.3's post-processing of a named distance matrix (analysis/analysis_pipeline.hpp) with
// the manifest's labels as ground truth. Rows of D.csv are matched to manifest rows by the file
// each names (mocap/manifest_matrix_rows.hpp: "16_05.amc", or a path where files share a name);
// D.csv may hold more motions than the manifest (they are ignored), but every manifest motion must
// be in it, as exactly one of its motions.
#include <algorithm>
#include <cstdio>
#include <memory>
#include <set>
#include <nlohmann/json.hpp>
#include <optional>

#include "analysis/analysis_pipeline.hpp"
#include "analysis/distance_csv.hpp"
#include "cli/command_registry.hpp"
#include "cli/file_io.hpp"
#include "cli/flag_checks.hpp"
#include "core/error.hpp"
#include "mocap/manifest.hpp"
#include "mocap/manifest_matrix_rows.hpp"

namespace {

using namespace lieshape;
using nlohmann::json;

struct AnalyzeArgs {
  std::string distances, manifest, out = "-", init = "build";
  int pca = 4, k = 0, mds_dimensions = 2;  // k 0: the number of distinct labels
  std::uint64_t seed = 0;
  std::uint64_t exhaustive_limit = 2'000'000;
};

json optional_number(const std::optional<double>& v) { return v ? json(*v) : json(nullptr); }

json clustering_json(const analysis::ClusteringSummary& s, const std::vector<std::string>& names,
                     const std::string& method) {
  json j;
  j["method"] = method;
  std::vector<std::string> medoid_names;
  for (int m : s.clustering.medoids) medoid_names.push_back(names[static_cast<size_t>(m)]);
  j["medoids"] = medoid_names;
  j["medoid_indices"] = s.clustering.medoids;
  j["labels"] = s.clustering.labels;
  j["loss"] = s.clustering.loss;
  j["silhouette"] = optional_number(s.silhouette);
  j["adjusted_rand_index"] = s.adjusted_rand_index;
  if (method == "fasterpam") {
    j["swaps"] = s.clustering.swaps;
    j["iterations"] = s.clustering.iterations;
  }
  return j;
}

json matrix_json(const analysis::MatrixAnalysis& m, const std::vector<std::string>& names,
                 const std::string& init) {
  json j;
  j["silhouette_true_labels"] = optional_number(m.silhouette_true_labels);
  j["kmedoids"] = clustering_json(m.fasterpam, names, "fasterpam");
  j["kmedoids"]["init"] = init;
  j["kmedoids_exhaustive"] = m.exhaustive_pam ? clustering_json(*m.exhaustive_pam, names, "exhaustive_pam") : json(nullptr);
  json mds;
  std::vector<std::vector<double>> coords;
  for (Eigen::Index i = 0; i < m.mds.coordinates.rows(); ++i) {
    coords.emplace_back();
    for (Eigen::Index c = 0; c < m.mds.coordinates.cols(); ++c) coords.back().push_back(m.mds.coordinates(i, c));
  }
  mds["coordinates"] = coords;
  mds["eigenvalues"] = std::vector<double>(m.mds.eigenvalues.data(), m.mds.eigenvalues.data() + m.mds.eigenvalues.size());
  mds["most_negative_eigenvalue"] = m.mds.most_negative_eigenvalue;
  mds["negative_mass"] = m.mds.negative_mass;
  j["cmds"] = mds;
  return j;
}

const cli::RegisterCommand reg([](CLI::App& app) {
  auto args = std::make_shared<AnalyzeArgs>();
  CLI::App* cmd = app.add_subcommand(
      "analyze", "post-process a distance matrix (5.3): silhouettes, PCA-cosine, k-medoids, cMDS");
  cmd->add_option("D", args->distances, "distance matrix CSV (header motion,<names>; one row per motion)")
      ->required();
  cmd->add_option("--manifest", args->manifest, "motion manifest TSV (label amc asf [start end])")->required();
  CLI::Option* pca = cmd->add_option("--pca", args->pca, "PCA components before the cosine distances (5.3.1; "
                                                          "default 4, or n for fewer than 4 motions)")
                         ->check(cli::at_least(1))
                         ->capture_default_str();
  CLI::Option* k = cmd->add_option("--k", args->k, "number of k-medoids clusters (default: the number of distinct "
                                                   "labels, as the npm package's analyze)")
                       ->check(cli::at_least(1));
  CLI::Option* init = cmd->add_option("--init", args->init, "k-medoids initialisation: build or random")
                          ->check(cli::one_of({"build", "random"}))
                          ->capture_default_str();
  CLI::Option* seed = cmd->add_option("--seed", args->seed, "seed of the random k-medoids initialisation "
                                                              "(implies --init random unless --init is given)")
                            ->check(cli::unsigned_64());
  cmd->add_option("--mds-dims", args->mds_dimensions, "cMDS output dimensions")
      ->check(cli::at_least(1))
      ->capture_default_str();
  cmd->add_option("--exhaustive-limit", args->exhaustive_limit,
                  "also run exhaustive PAM when C(n, k) is at most this (0: never)")
      ->check(cli::unsigned_64())
      ->capture_default_str();
  cmd->add_option("--out", args->out, "report JSON ('-' = stdout)")->capture_default_str();
  cmd->callback([args, init, seed, pca, k] {
    cli::check_output_path(args->out);
    const std::string init_name = (seed->count() > 0 && init->count() == 0) ? "random" : args->init;
    analysis::AnalysisOptions o;
    if (init_name == "build") o.init = analysis::KMedoidsInit::Build;
    else if (init_name == "random") o.init = analysis::KMedoidsInit::Random;
    else throw InvalidArgument("unknown --init '" + init_name + "' (build or random)");
    o.pca_components = args->pca;
    o.k = args->k;
    o.seed = args->seed;
    o.mds_dimensions = args->mds_dimensions;
    o.exhaustive_pam_limit = args->exhaustive_limit;

    const auto entries = mocap::parse_manifest(cli::read_file(args->manifest), args->manifest);
    const analysis::NamedDistanceMatrix all =
        analysis::parse_distance_csv(cli::read_file(args->distances), args->distances);
    // Each row's motion as D.csv names it (the subset's own names can denote another file).
    std::vector<std::string> names, label_names;
    for (const size_t i : mocap::match_matrix_rows(entries, all.names, args->manifest, args->distances))
      names.push_back(all.names[i]);
    for (const auto& e : entries) label_names.push_back(e.label);
    const analysis::NamedDistanceMatrix D = analysis::restrict_distance_matrix(all, names);
    if (all.names.size() > names.size()) {  // a subset is analysed: say which motions are left out
      const std::set<std::string> kept(names.begin(), names.end());
      std::string left;
      size_t count = 0;
      for (const std::string& name : all.names)
        if (!kept.count(name)) left += (count++ == 0 ? "" : ", ") + name;
      std::fprintf(stderr, "lieshape analyze: note: %s has %zu motions that %s does not list, left out: %s\n",
                   args->distances.c_str(), count, args->manifest.c_str(), left.c_str());
    }
    const int n = static_cast<int>(names.size());
    if (n < 2)  // before the options' ranges, which a single motion leaves empty of sense
      throw InvalidArgument(args->manifest + " lists " + std::to_string(n) + " motion; an analysis needs at least 2");
    if (pca->count() == 0) o.pca_components = std::min(o.pca_components, n);
    // k: one cluster per class unless given (the thesis's 5 labels give its k = 5).
    if (k->count() == 0) o.k = static_cast<int>(std::set<std::string>(label_names.begin(), label_names.end()).size());
    if (o.k < 1 || o.k > n)
      throw InvalidArgument("--k " + std::to_string(o.k) + " must be in [1, " + std::to_string(n) + "] for " +
                            std::to_string(n) + " motions");
    if (o.pca_components < 1 || o.pca_components > n)
      throw InvalidArgument("--pca " + std::to_string(o.pca_components) + " must be in [1, " + std::to_string(n) +
                            "] for " + std::to_string(n) + " motions");
    if (o.mds_dimensions < 1 || o.mds_dimensions > n)
      throw InvalidArgument("--mds-dims " + std::to_string(o.mds_dimensions) + " must be in [1, " +
                            std::to_string(n) + "]");
    const std::vector<int> truth = analysis::encode_labels(label_names);
    analysis::AnalysisReport r;
    try {
      r = analysis::analyze_distance_matrix(D.values, truth, o);
    } catch (const InvalidArgument& e) {
      throw InvalidArgument(args->distances + ": " + e.what());
    }

    json j;
    j["distances"] = args->distances;
    j["manifest"] = args->manifest;
    j["motions"] = names;
    j["labels"] = label_names;
    j["true_labels"] = truth;
    j["options"] = {{"pca", o.pca_components}, {"k", o.k}, {"init", init_name}, {"seed", o.seed},
                    {"mds_dimensions", o.mds_dimensions}};
    j["raw"] = matrix_json(r.raw, names, init_name);
    j["pca_cosine"] = matrix_json(r.pca_cosine, names, init_name);
    cli::write_file(args->out, j.dump(1) + "\n");
  });
});

}  // namespace
