// `lieshape modes --manifest M.tsv [--label L] --out DIR`: elastic PCA at the elastic mean of the
// motions of a manifest (shape/elastic_pca.hpp). Writes to DIR:
//   pca.tsv     component, variance, sigma, explained, cumulative (over all components)
//   scores.tsv  amc, label, then the score on each component
//   mean.csv    the mean curve (curve CSV); history.tsv its iterations
//   pc<k>_<t>sigma.csv  the curve at mean + t sigma_k along component k (k from 1), e.g. pc1_-2sigma.csv
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <sstream>

#include "cli/class_mean.hpp"
#include "cli/command_registry.hpp"
#include "cli/file_io.hpp"
#include "cli/flag_checks.hpp"
#include "core/error.hpp"
#include "core/user_text.hpp"
#include "io/curve_csv.hpp"
#include "shape/elastic_pca.hpp"

namespace {

using namespace lieshape;

struct ModesArgs {
  cli::ClassMeanFlags flags;
  std::string out, steps = "-2,-1,0,1,2";
  int components = 3;
};

/// The --steps list; a value given twice is refused (its mode curve would be written twice to the
/// same file). Errors are usage errors.
std::vector<double> parse_steps(const std::string& text) {
  std::vector<double> out;
  std::stringstream ss(text);
  for (std::string item; std::getline(ss, item, ',');) {
    std::size_t used = 0;
    double v = 0;
    try {
      v = std::stod(item, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used == 0 || used != item.size() || !std::isfinite(v))
      cli::usage_error("--steps: '" + escape(item, 80) + "' is not a number (expected e.g. -2,-1,0,1,2)");
    if (std::find(out.begin(), out.end(), v) != out.end())
      cli::usage_error("--steps: " + format_number(v) + " is given twice");
    out.push_back(v);
  }
  if (out.empty()) cli::usage_error("--steps: no values (expected e.g. -2,-1,0,1,2)");
  return out;
}

/// The step in a file name: the shortest text that reads back as it, so that two steps are two
/// files (%g wrote 1 and 1.0000001 both as "1").
std::string step_name(double t) { return format_number(t); }

const cli::RegisterCommand reg([](CLI::App& app) {
  auto args = std::make_shared<ModesArgs>();
  CLI::App* cmd = app.add_subcommand("modes", "elastic PCA at the elastic mean of the motions of a manifest");
  args->flags.add_to(*cmd, false);
  cmd->add_option("--out", args->out, "output folder (pca.tsv, scores.tsv, mean.csv, pc<k>_<t>sigma.csv)")->required();
  cmd->add_option("--components", args->components, "number of principal components")
      ->check(cli::at_least(1))
      ->capture_default_str();
  cmd->add_option("--steps", args->steps, "multiples of sigma for the mode curves")->capture_default_str();
  cmd->callback([args] {
    shape::ElasticPcaOptions po;
    po.components = args->components;
    po.mode_components = args->components;
    po.steps = parse_steps(args->steps);
    cli::check_output_folder(args->out, "--out");  // before the work
    const cli::ClassCurves set = cli::load_class(args->flags);
    if (set.curves.size() < 2)
      throw InvalidArgument(args->flags.manifest + ": modes need at least 2 rows" +
                            (args->flags.label.empty() ? "" : " with label '" + args->flags.label + "'"));
    const shape::ElasticMean m = cli::class_mean(set, args->flags);
    const shape::ElasticPca pca = shape::elastic_pca(m, po);
    if (pca.variance.size() < args->components)
      std::fprintf(stderr, "lieshape modes: note: %zu motions have %d principal components of nonzero variance "
                   "(at most n); writing %d, not the %d asked for\n", set.curves.size(),
                   static_cast<int>(pca.variance.size()), static_cast<int>(pca.variance.size()), args->components);
    const std::vector<std::string> stems = cli::member_stems(set.sources);

    const std::filesystem::path dir(args->out);
    std::error_code ec;
    std::filesystem::create_directories(dir, ec);
    if (ec) throw Error(args->out + ": cannot create the folder (" + ec.message() + ")");
    std::string table = "component\tvariance\tsigma\texplained\tcumulative\n";
    double cumulative = 0.0;
    for (Eigen::Index k = 0; k < pca.variance.size(); ++k) {
      cumulative += pca.explained[k];
      table += std::to_string(k + 1) + "\t" + cli::exact_number(pca.variance[k]) + "\t" +
               cli::exact_number(std::sqrt(pca.variance[k])) + "\t" + cli::exact_number(pca.explained[k]) + "\t" +
               cli::exact_number(cumulative) + "\n";
    }
    std::string scores = "amc\tlabel";
    for (Eigen::Index k = 0; k < pca.scores.cols(); ++k) scores += "\tpc" + std::to_string(k + 1);
    scores += "\n";
    for (std::size_t i = 0; i < stems.size(); ++i) {
      scores += stems[i] + "\t" + set.sources[i].label;
      for (Eigen::Index k = 0; k < pca.scores.cols(); ++k)
        scores += "\t" + cli::exact_number(pca.scores(static_cast<Eigen::Index>(i), k));
      scores += "\n";
    }
    // A mode curve has the mean's samples: on long recordings 15 of them take a minute to write.
    // Each file is written whole or not at all (a stopped run leaves no cut-off curve).
    if (!args->flags.quiet)
      std::fprintf(stderr, "lieshape modes: writing pca.tsv, scores.tsv, mean.csv, history.tsv and %zu mode curves of %d samples to %s...\n",
                   pca.modes.size(), m.curve.size(), args->out.c_str());
    cli::write_file_atomic((dir / "pca.tsv").string(), table);
    cli::write_file_atomic((dir / "scores.tsv").string(), scores);
    cli::write_file_atomic((dir / "mean.csv").string(), io::write_curve_csv(m.curve));
    cli::write_file_atomic((dir / "history.tsv").string(), cli::history_tsv(m));
    for (const auto& mode : pca.modes)
      cli::write_file_atomic((dir / ("pc" + std::to_string(mode.component + 1) + "_" + step_name(mode.step) + "sigma.csv")).string(),
                             io::write_curve_csv(mode.curve));
    std::printf("elastic PCA of %zu curves (total variance %s):\n%s", set.curves.size(),
                cli::exact_number(pca.total_variance).c_str(), table.c_str());
  });
});

}  // namespace
