// `lieshape experiment chapter4 --out DIR`: the log-signature experiments of thesis chapter 4
// (signature/chapter4_experiments.hpp) on the chapter-3 synthetic curves, written as CSV tables
// plus summary.json, with a short summary on stdout.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>

#include "cli/cmd_experiment.hpp"
#include "cli/flag_checks.hpp"
#include "cli/experiment_tables.hpp"
#include "cli/file_io.hpp"
#include "core/error.hpp"
#include "signature/chapter4_experiments.hpp"

namespace {

using lieshape::cli::group_slug;
using lieshape::cli::labelled_matrix_csv;
using lieshape::cli::table_number;
using lieshape::cli::weight_suffix;

using namespace lieshape;

struct Chapter4Args {
  std::string out;
  int samples = 100;
  std::vector<int> levels{3, 5};
  int max_sweep_level = 5;
  std::vector<std::string> groups{"so3", "se3", "so3x3", "se3x3"};
  std::vector<std::string> inputs{"increments", "thesis"};
  std::vector<double> se3_weights{2.0};
  int perturbation_level = 3;
  std::int64_t perturbation_seed = 7;
  bool quiet = false;
};

lie::ProductGroup parse_group(const std::string& name) {
  const auto x = name.find('x');
  if (x == std::string::npos) return {lie::parse_group_kind(name), 1};
  if (name.substr(x + 1) != "3")
    throw InvalidArgument("group '" + name + "': the thesis's product sets have 3 factors (so3x3, se3x3)");
  return {lie::parse_group_kind(name.substr(0, x)), 3};
}

signature::LogSignatureInput parse_input(const std::string& s) {
  if (s == "increments") return signature::LogSignatureInput::Increments;
  if (s == "thesis") return signature::LogSignatureInput::ThesisVelocityPoints;
  throw InvalidArgument("--inputs: '" + s + "' is neither 'increments' nor 'thesis'");
}

void write_tables(const std::string& dir, const signature::Chapter4Results& r) {
  std::filesystem::create_directories(dir);
  auto path = [&](const std::string& f) { return (std::filesystem::path(dir) / f).string(); };
  std::ostringstream summary;
  summary << "group,input,rotation_weight,level,max_intra,min_inter,ratio,separated,note\n";
  for (const auto& m : r.matrices) {
    summary << m.group << ',' << m.input << ',' << table_number(m.rotation_weight) << ',' << m.level << ',' << table_number(m.max_intra) << ','
            << table_number(m.min_inter) << ',' << table_number(m.ratio) << ',' << (m.ratio < 1 ? "yes" : "no") << ",\"" << m.note << "\"\n";
    cli::write_file(path("logsig_distances_" + group_slug(m.group) + "_" + m.input + "_L" + std::to_string(m.level) +
                         weight_suffix(m.rotation_weight) + ".csv"),
                    labelled_matrix_csv(m.labels, m.distances));
  }
  cli::write_file(path("logsig_distance_summary.csv"), summary.str());
  std::ostringstream t;
  t << "group,input,rotation_weight,level,logsig_length,mean_raw_intra,mean_raw_inter,max_intra,min_inter,ratio,raw_non_decreasing\n";
  for (const auto& x : r.truncation)
    t << x.group << ',' << x.input << ',' << table_number(x.rotation_weight) << ',' << x.level << ',' << x.logsig_length << ','
      << table_number(x.mean_raw_intra) << ',' << table_number(x.mean_raw_inter) << ',' << table_number(x.max_intra) << ',' << table_number(x.min_inter) << ','
      << table_number(x.ratio) << ',' << (x.raw_non_decreasing ? "yes" : "no") << '\n';
  cli::write_file(path("truncation.csv"), t.str());
  std::ostringstream p, f;
  p << "group,input,shape,epsilon,d_sig\n";
  for (const auto& x : r.perturbation)
    p << x.group << ',' << x.input << ',' << x.shape << ',' << table_number(x.epsilon) << ',' << table_number(x.distance) << '\n';
  cli::write_file(path("logsig_perturbation.csv"), p.str());
  f << "group,input,order\n";
  for (const auto& x : r.fits) f << x.group << ',' << x.input << ',' << table_number(x.order) << '\n';
  cli::write_file(path("logsig_perturbation_fit.csv"), f.str());
}

nlohmann::json summarise(const signature::Chapter4Results& r, double seconds, std::ostream& out) {
  nlohmann::json j;
  j["seconds"] = seconds;
  char buf[256];
  out << "(a) 12x12 d_sig* matrices, max(intra-class) / min(inter-class) (< 1: blocks separated):\n";
  for (const auto& m : r.matrices) {
    std::snprintf(buf, sizeof buf, "  %-8s %-10s w=%-3g L=%d  %.4g / %.4g = %.4f%s\n", m.group.c_str(), m.input.c_str(),
                  m.rotation_weight, m.level, m.max_intra, m.min_inter, m.ratio, m.note.empty() ? "" : "  (some undefined)");
    out << buf;
    j["matrices"].push_back({{"group", m.group}, {"input", m.input}, {"rotation_weight", m.rotation_weight}, {"level", m.level},
                             {"max_intra", m.max_intra}, {"min_inter", m.min_inter}, {"ratio", m.ratio}, {"note", m.note}});
  }
  out << "(b) truncation level (4.31): ratio and mean raw |LS(x) - LS(y)| (intra / inter) per level:\n";
  for (const auto& x : r.truncation) {
    std::snprintf(buf, sizeof buf, "  %-8s %-10s w=%-3g L=%d  ratio %.4f  raw %.4g / %.4g%s\n", x.group.c_str(), x.input.c_str(),
                  x.rotation_weight, x.level, x.ratio, x.mean_raw_intra, x.mean_raw_inter,
                  x.raw_non_decreasing ? "" : "  (raw distance decreased!)");
    out << buf;
    j["truncation"].push_back({{"group", x.group}, {"input", x.input}, {"rotation_weight", x.rotation_weight}, {"level", x.level},
                               {"ratio", x.ratio}, {"mean_raw_intra", x.mean_raw_intra}, {"mean_raw_inter", x.mean_raw_inter},
                               {"raw_non_decreasing", x.raw_non_decreasing}});
  }
  out << "(c) perturbation: slope of log d_sig*(c^eq, c^eps) against log eps:\n";
  for (const auto& x : r.fits) {
    std::snprintf(buf, sizeof buf, "  %-8s %-10s %.3f\n", x.group.c_str(), x.input.c_str(), x.order);
    out << buf;
    j["perturbation_order"].push_back({{"group", x.group}, {"input", x.input}, {"order", std::isnan(x.order) ? -1.0 : x.order}});
  }
  return j;
}

const cli::RegisterExperiment reg([](CLI::App& experiment) {
  auto args = std::make_shared<Chapter4Args>();
  CLI::App* cmd = experiment.add_subcommand("chapter4", "log-signature distances d_sig* on the synthetic curves (thesis ch. 4)");
  cmd->add_option("--out", args->out, "output directory")->required();
  cmd->add_option("--samples", args->samples, "samples per curve")->check(cli::at_least(3))->capture_default_str();
  cmd->add_option("--levels", args->levels, "truncation levels of the 12x12 matrices")
      ->check(cli::at_least(1))
      ->capture_default_str();
  cmd->add_option("--max-sweep-level", args->max_sweep_level, "truncation sweep 1..this level (4.31)")
      ->check(cli::at_least(1))
      ->capture_default_str();
  cmd->add_option("--groups", args->groups, "so3 se3 so3x3 se3x3")->capture_default_str();
  cmd->add_option("--inputs", args->inputs, "increments (the text, 4.13) and/or thesis (velocities as points)")->capture_default_str();
  cmd->add_option("--se3-weights", args->se3_weights, "extra rotational weights for SE(3) (2 = Frobenius, 2.45)")
      ->check(cli::finite_above(0.0, false))
      ->capture_default_str();
  cmd->add_option("--perturbation-level", args->perturbation_level, "truncation level of the perturbation study")
      ->check(cli::at_least(1))
      ->capture_default_str();
  cmd->add_option("--perturbation-seed", args->perturbation_seed, "seed of the time perturbations")
      ->check(cli::at_least(0, INT64_MAX))
      ->capture_default_str();
  cmd->add_flag("--quiet", args->quiet, "no progress messages on stderr");
  cmd->callback([args] {
    cli::check_output_folder(args->out, "--out");  // before the work
    signature::Chapter4Options o;
    o.curves.curve.samples = args->samples;
    o.matrix_levels = args->levels;
    o.level_sweep.clear();
    for (int L = 1; L <= args->max_sweep_level; ++L) o.level_sweep.push_back(L);
    o.groups.clear();
    for (const auto& g : args->groups) o.groups.push_back(parse_group(g));
    o.inputs.clear();
    for (const auto& s : args->inputs) o.inputs.push_back(parse_input(s));
    o.extra_se3_rotation_weights = args->se3_weights;
    o.perturbation_level = args->perturbation_level;
    o.perturbation_seed = static_cast<std::uint64_t>(args->perturbation_seed);
    if (!args->quiet) o.progress = [](const std::string& m) { std::cerr << m << "\n"; };
    const auto start = std::chrono::steady_clock::now();
    const signature::Chapter4Results r = signature::run_chapter4(o);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    write_tables(args->out, r);
    std::ostringstream text;
    nlohmann::json j = summarise(r, seconds, text);
    cli::write_file((std::filesystem::path(args->out) / "summary.json").string(), j.dump(2) + "\n");
    std::cout << text.str();
  });
});

}  // namespace
