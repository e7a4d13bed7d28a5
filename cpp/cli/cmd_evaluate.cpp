// `lieshape evaluate --manifest M.tsv [--candidates all|dp|logsig|combined|NAME,...] [--out table.md]`:
// the leave-one-subject-out protocol (study/leave_one_subject_out.hpp) over the candidates of
// cli/evaluate_candidates.hpp. One distance matrix per candidate; prints a Markdown report: per
// candidate the mean and worst fold of each score, the candidate each group's protocol chooses,
// the nested selection (choice made without the scored fold) and the per-fold table of the choices.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <map>
#include <memory>
#include <sstream>

#include "analysis/analysis_pipeline.hpp"
#include "analysis/combined_distance.hpp"
#include "cli/command_registry.hpp"
#include "cli/evaluate_candidates.hpp"
#include "cli/file_io.hpp"
#include "cli/flag_checks.hpp"
#include "cli/joint_map_file.hpp"
#include "cli/manifest_sources.hpp"
#include "core/error.hpp"
#include "study/leave_one_subject_out.hpp"

namespace {

using namespace lieshape;

struct EvaluateArgs {
  std::string manifest, candidates = "all", out = "-", joint_map;
  int threads = 0, pca = 4;
  bool quiet = false;
};

struct Evaluated {
  cli::Candidate candidate;
  RowMatrix D;
  std::string error;  // non-empty when the candidate could not be computed
  double seconds = 0.0;
  study::ScoreSummary loso;
  double all_silhouette_pca = 0.0, all_ari_pca = 0.0;  // the whole set scored at once (transductive)
};

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3f", v);
  return buf;
}

std::string scores_cells(const study::FoldScores& f) {
  return num(f.silhouette_raw) + " | " + num(f.silhouette_pca) + " | " + num(f.ari_raw) + " | " + num(f.ari_pca);
}

const cli::RegisterCommand reg([](CLI::App& app) {
  auto args = std::make_shared<EvaluateArgs>();
  CLI::App* cmd = app.add_subcommand(
      "evaluate", "leave-one-subject-out comparison of methods; chooses the defaults without the test fold");
  cmd->add_option("--manifest", args->manifest, "TSV with header 'label amc asf start end' ('-' '-' or no start/end columns: whole files; CMU names NN_MM.amc)")
      ->required();
  cmd->add_option("--candidates", args->candidates, "all, dp, logsig, combined or candidate names, comma-separated")
      ->check(cli::name_check("--candidates", [](const std::string& v) { (void)cli::select_candidates(v); }))
      ->capture_default_str();
  cmd->add_option("--threads", args->threads, "worker threads (0 = all cores)")->check(cli::at_least(0))->capture_default_str();
  cmd->add_option("--pca", args->pca, "PCA components of the PCA-cosine scores")->check(cli::at_least(1))->capture_default_str();
  cmd->add_option("--out", args->out, "Markdown report ('-' = stdout)")->capture_default_str();
  cli::add_joint_map_option(*cmd, args->joint_map);
  cmd->add_flag("--quiet", args->quiet, "no progress lines on stderr");
  cmd->callback([args] {
    cli::check_output_path(args->out);
    const mocap::JointMapOverrides joint_map = cli::read_joint_map(args->joint_map);
    const std::vector<cli::Candidate> candidates = cli::select_candidates(args->candidates);
    const std::vector<study::MotionSource> sources = cli::manifest_sources(
        args->manifest, mocap::parse_manifest(cli::read_file(args->manifest), args->manifest));
    std::vector<std::string> labels, subjects;
    for (const auto& s : sources) {
      labels.push_back(s.label);
      subjects.push_back(study::cmu_subject(s.name));
    }
    study::ProtocolOptions protocol;
    protocol.pca_components = args->pca;
    analysis::AnalysisOptions whole;
    whole.pca_components = args->pca;
    const std::vector<int> codes = analysis::encode_labels(labels);
    whole.k = codes.empty() ? 1 : *std::max_element(codes.begin(), codes.end()) + 1;
    whole.exhaustive_pam_limit = 0;

    std::vector<Evaluated> results;
    std::map<std::string, size_t> by_name;
    for (const cli::Candidate& c : candidates) {
      Evaluated e{c, {}, "", 0.0, {}, 0.0, 0.0};
      const auto t0 = std::chrono::steady_clock::now();
      try {
        if (c.group == "combined") {
          const Evaluated& a = results.at(by_name.at(c.combine_a));
          const Evaluated& b = results.at(by_name.at(c.combine_b));
          if (!a.error.empty() || !b.error.empty()) throw InvalidArgument("a part failed");
          e.D = analysis::mean_scaled_sum(a.D, b.D, c.combine_weight);
        } else {
          analysis::DistanceMatrixOptions matrix;
          matrix.threads = args->threads;
          study::StudyOptions options = c.options;
          options.joint_map = joint_map;
          e.D = study::motion_distance_matrix(sources, options, matrix);
        }
      } catch (const Error& err) {  // a candidate that cannot be computed is reported, not fatal
        e.error = err.what();
      }
      if (e.error.empty()) {  // protocol errors (e.g. one subject only) stop the command
        e.loso = study::leave_one_subject_out(e.D, labels, subjects, protocol);
        const analysis::AnalysisReport r = analysis::analyze_distance_matrix(e.D, codes, whole);
        e.all_silhouette_pca = *r.pca_cosine.silhouette_true_labels;
        e.all_ari_pca = r.pca_cosine.fasterpam.adjusted_rand_index;
      }
      e.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      if (!args->quiet || !e.error.empty())  // a failure is reported even with --quiet
        std::fprintf(stderr, "lieshape evaluate: %s %s (%.1f s)\n", c.name.c_str(),
                     e.error.empty() ? ("mean PCA-cosine silhouette " + num(e.loso.mean.silhouette_pca) + ", ARI " +
                                        num(e.loso.mean.ari_pca))
                                           .c_str()
                                     : ("failed: " + e.error).c_str(),
                     e.seconds);
      by_name[c.name] = results.size();
      results.push_back(std::move(e));
    }

    std::ostringstream md;
    std::vector<std::string> order;
    for (const auto& s : subjects)
      if (std::find(order.begin(), order.end(), s) == order.end()) order.push_back(s);
    md << "# Leave-one-subject-out evaluation\n\n" << sources.size() << " clips of " << order.size()
       << " subjects (";
    for (size_t i = 0; i < order.size(); ++i) md << (i ? ", " : "") << order[i];
    md << ") from `" << args->manifest << "`; PCA(" << args->pca << ")-cosine; k-medoids k = " << whole.k
       << ".\n\nScores per fold: silhouette (true labels) of the held-out subject's clips among all clips, raw "
          "and PCA-cosine (PCA fitted without them); ARI of k-medoids fitted without them, the held-out clips "
          "joining their nearest medoid. `all` = the whole set scored at once (PCA-cosine silhouette / ARI, "
          "what the thesis reports; it sees every clip).\n\n"
          "| candidate | mean sil raw | mean sil PCA | mean ARI raw | mean ARI PCA | worst sil raw | worst sil PCA "
          "| worst ARI raw | worst ARI PCA | all sil PCA / ARI | s |\n"
          "|---|---|---|---|---|---|---|---|---|---|---|\n";
    for (const Evaluated& e : results) {
      if (!e.error.empty()) {
        md << "| " << e.candidate.name << " | failed: " << e.error << " |||||||||\n";
        continue;
      }
      md << "| " << e.candidate.name << " | " << scores_cells(e.loso.mean) << " | " << scores_cells(e.loso.worst)
         << " | " << num(e.all_silhouette_pca) << " / " << num(e.all_ari_pca) << " | " << num(e.seconds) << " |\n";
    }
    md << "\nCandidates:\n\n";
    for (const Evaluated& e : results) md << "- `" << e.candidate.name << "`: " << e.candidate.description << "\n";

    for (const std::string group : {"dp", "logsig", "combined"}) {
      std::vector<const Evaluated*> members;
      std::vector<RowMatrix> matrices;
      for (const Evaluated& e : results)
        if (e.candidate.group == group && e.error.empty()) members.push_back(&e), matrices.push_back(e.D);
      if (members.empty()) continue;
      const int chosen = study::choose_candidate(matrices, labels, subjects, protocol);
      md << "\n## " << group << "\n\nChosen by the protocol over all folds (best mean (sil PCA + ARI PCA) / 2): `"
         << members[static_cast<size_t>(chosen)]->candidate.name << "`.\n";
      std::string nested_problem;
      try {
        study::check_nested_subjects(subjects);
      } catch (const InvalidArgument& e) {
        nested_problem = e.what();
      }
      if (!nested_problem.empty()) {
        md << "\nNested selection: not run (" << nested_problem << ").\n";
      } else {
        const study::NestedSelection nested = study::nested_selection(matrices, labels, subjects, protocol);
        md << "\nNested selection (each fold scored with the candidate chosen on the other subjects only):\n\n"
              "| held-out subject | clips | chosen without it | sil raw | sil PCA | ARI raw | ARI PCA |\n"
              "|---|---|---|---|---|---|---|\n";
        for (const study::NestedFold& f : nested.folds)
          md << "| " << f.scores.subject << " | " << f.scores.clips << " | "
             << members[static_cast<size_t>(f.chosen)]->candidate.name << " | " << scores_cells(f.scores) << " |\n";
        md << "| **mean** | | | " << scores_cells(nested.mean) << " |\n| **worst** | | | " << scores_cells(nested.worst)
           << " |\n";
      }
      const Evaluated& c = *members[static_cast<size_t>(chosen)];
      md << "\nPer fold, `" << c.candidate.name << "`:\n\n| held-out subject | clips | sil raw | sil PCA | ARI raw | ARI PCA |\n"
            "|---|---|---|---|---|---|\n";
      for (const study::FoldScores& f : c.loso.folds)
        md << "| " << f.subject << " | " << f.clips << " | " << scores_cells(f) << " |\n";
    }
    cli::write_file(args->out, md.str());
    // The report is written; when no candidate could be computed the command still failed.
    if (std::all_of(results.begin(), results.end(), [](const Evaluated& e) { return !e.error.empty(); }))
      throw Error("evaluate: none of the " + std::to_string(results.size()) +
                  " candidates could be computed (the reasons are above and in the report)");
  });
});

}  // namespace
