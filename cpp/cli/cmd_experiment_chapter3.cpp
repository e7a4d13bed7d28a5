// `lieshape experiment chapter3 --out DIR`: the synthetic experiments of thesis chapter 3
// (synthetic/chapter3_experiments.hpp) written as CSV tables plus summary.json, with a short
// summary on stdout. Timings are wall-clock seconds of this process.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>

#include "cli/alignment_options.hpp"
#include "cli/cmd_experiment.hpp"
#include "cli/flag_checks.hpp"
#include "cli/experiment_tables.hpp"
#include "cli/file_io.hpp"
#include "core/error.hpp"
#include "synthetic/chapter3_experiments.hpp"

namespace {

using lieshape::cli::group_slug;
using lieshape::cli::labelled_matrix_csv;
using lieshape::cli::table_number;
using lieshape::cli::weight_suffix;

using namespace lieshape;
using synthetic::Chapter3Results;

struct Chapter3Args {
  std::string out;
  int samples = 100;
  std::vector<std::int64_t> warp_seeds{1, 2, 3};
  std::vector<std::string> groups{"so3", "se3", "so3x3", "se3x3"};
  int max_depth = 10;
  int lm_pieces = 20;
  int lm_restarts = 4;
  std::int64_t lm_seed = 0;
  std::int64_t perturbation_seed = 7;
  std::string lm_matrices = "single";
  bool quiet = false;
  cli::AlignmentFlags flags;
};

lie::ProductGroup parse_group(const std::string& name) {
  const auto x = name.find('x');
  if (x == std::string::npos) return {lie::parse_group_kind(name), 1};
  const std::string count = name.substr(x + 1);
  if (count != "3") throw InvalidArgument("group '" + name + "': the thesis's product sets have 3 factors (so3x3, se3x3)");
  return {lie::parse_group_kind(name.substr(0, x)), 3};
}

std::uint64_t non_negative_seed(std::int64_t v, const char* what) {
  if (v < 0) throw InvalidArgument(std::string(what) + " must be >= 0, got " + std::to_string(v));
  return static_cast<std::uint64_t>(v);
}

void write_tables(const std::string& dir, const Chapter3Results& r, const synthetic::Chapter3Options& o) {
  std::filesystem::create_directories(dir);
  auto path = [&](const std::string& f) { return (std::filesystem::path(dir) / f).string(); };
  {
    std::ostringstream s;
    s << "group,method,max_step,drift,max_error_vs_reference\n";
    for (const auto& d : r.drift) s << d.group << ',' << d.method << ',' << table_number(d.max_step) << ',' << table_number(d.drift) << ',' << table_number(d.max_error) << '\n';
    cli::write_file(path("drift.csv"), s.str());
  }
  {
    std::ostringstream s;
    s << "s,phi_1,phi_2,phi_3\n";
    const VectorXd grid = curve::uniform_grid(o.curves.curve.samples);
    for (Eigen::Index k = 0; k < grid.size(); ++k) {
      s << table_number(grid[k]);
      for (const auto& w : r.warps) s << ',' << table_number(w(grid[k]));
      s << '\n';
    }
    cli::write_file(path("warps.csv"), s.str());
  }
  {
    std::ostringstream s;
    s << "group,method,rotation_weight,shape,warp,mean_abs_phi_error,max_abs_phi_error,distance,seconds\n";
    for (const auto& x : r.recovery)
      s << x.group << ',' << x.method << ',' << table_number(x.rotation_weight) << ',' << x.shape << ',' << x.warp << ',' << table_number(x.mean_error) << ','
        << table_number(x.max_error) << ',' << table_number(x.distance) << ',' << table_number(x.seconds) << '\n';
    cli::write_file(path("recovery.csv"), s.str());
  }
  {
    std::ostringstream summary;
    summary << "group,method,rotation_weight,max_intra,min_inter,ratio,separated\n";
    for (const auto& m : r.matrices) {
      summary << m.group << ',' << m.method << ',' << table_number(m.rotation_weight) << ',' << table_number(m.max_intra) << ',' << table_number(m.min_inter) << ','
              << table_number(m.ratio) << ',' << (m.ratio < 1 ? "yes" : "no") << '\n';
      cli::write_file(path("distances_" + group_slug(m.group) + "_" + m.method + (m.method == "dp" ? weight_suffix(m.rotation_weight) : std::string()) + ".csv"), labelled_matrix_csv(m.labels, m.distances));
    }
    cli::write_file(path("distance_summary.csv"), summary.str());
  }
  {
    std::ostringstream s;
    s << "group,depth,shape,warp,d_S,seconds,mean_abs_phi_error\n";
    for (const auto& d : r.depth)
      s << d.group << ',' << d.depth << ',' << d.shape << ',' << d.warp << ',' << table_number(d.distance) << ',' << table_number(d.seconds) << ','
        << table_number(d.mean_error) << '\n';
    cli::write_file(path("depth_sweep.csv"), s.str());
  }
  {
    std::ostringstream s, f;
    s << "group,shape,epsilon,d_P,d_S\n";
    for (const auto& p : r.perturbation)
      s << p.group << ',' << p.shape << ',' << table_number(p.epsilon) << ',' << table_number(p.d_p) << ',' << table_number(p.d_s) << '\n';
    cli::write_file(path("perturbation.csv"), s.str());
    f << "group,shape,metric,order\n";
    for (const auto& x : r.fits) f << x.group << ',' << (x.shape ? std::to_string(x.shape) : std::string("all")) << ',' << x.metric << ',' << table_number(x.order) << '\n';
    cli::write_file(path("perturbation_fit.csv"), f.str());
  }
}

struct Aggregate {
  double mean = 0, max = 0;
  int n = 0;
};

nlohmann::json summarise(const Chapter3Results& r, const synthetic::Chapter3Options& o, double seconds, std::ostream& out) {
  nlohmann::json j;
  j["samples"] = o.curves.curve.samples;
  j["dp"] = {{"depth", o.dp.dp.depth}, {"rotation_weight", o.dp.srvt.metric.rotation_weight}};
  j["lm"] = {{"pieces", o.lm.pieces}, {"restarts", o.lm.restarts}, {"seed", o.lm.seed}};
  j["seconds"] = seconds;
  for (size_t i = 0; i < r.warps.size(); ++i)
    j["warps"].push_back({{"seed", o.curves.warp_seeds[i]}, {"raw_weights", r.warps[i].raw_weights()}, {"weights", r.warps[i].weights()}});

  char buf[256];
  out << "drift from the group, max ||R^T R - I||_F over the 3 shapes (100 samples):\n";
  std::snprintf(buf, sizeof buf, "  %-9s %14s %14s %14s %14s\n", "group", "RKMK4 h<=1e-3", "RKMK4 1 step", "RK4 h<=1e-3", "RK4 1 step");
  out << buf;
  for (size_t i = 0; i + 3 < r.drift.size() + 3 && i < r.drift.size(); i += 4) {
    std::snprintf(buf, sizeof buf, "  %-9s %14.2e %14.2e %14.2e %14.2e\n", r.drift[i].group.c_str(), r.drift[i].drift, r.drift[i + 1].drift,
                  r.drift[i + 2].drift, r.drift[i + 3].drift);
    out << buf;
  }
  for (const auto& d : r.drift)
    j["drift"].push_back({{"group", d.group}, {"method", d.method}, {"max_step", std::isinf(d.max_step) ? -1.0 : d.max_step},
                          {"drift", d.drift}, {"max_error", d.max_error}});

  // (a)
  std::map<std::string, Aggregate> rec;
  std::vector<std::string> keys;
  for (const auto& x : r.recovery) {
    const std::string key = x.group + " " + x.method + (x.method == "dp" && x.rotation_weight != 1.0 ? " w=" + table_number(x.rotation_weight) : "");
    if (!rec.count(key)) keys.push_back(key);
    auto& a = rec[key];
    a.mean += x.mean_error;
    a.max = std::max(a.max, x.max_error);
    ++a.n;
  }
  out << "(a) phi recovery over the 9 (shape, phi_j) pairs, |phi_hat - phi| on the grid:\n";
  for (const auto& k : keys) {
    const auto& a = rec[k];
    std::snprintf(buf, sizeof buf, "  %-22s mean %.4f  max %.4f\n", k.c_str(), a.mean / a.n, a.max);
    out << buf;
    j["recovery"].push_back({{"case", k}, {"mean_abs_error", a.mean / a.n}, {"max_abs_error", a.max}});
  }
  // (b)
  out << "(b) 12x12 distance matrices, max(intra-class) / min(inter-class) (< 1: blocks separated):\n";
  for (const auto& m : r.matrices) {
    const std::string k = m.group + " " + m.method + (m.method == "dp" && m.rotation_weight != 1.0 ? " w=" + table_number(m.rotation_weight) : "");
    std::snprintf(buf, sizeof buf, "  %-22s %.4g / %.4g = %.4f\n", k.c_str(), m.max_intra, m.min_inter, m.ratio);
    out << buf;
    j["distance_ratio"].push_back({{"case", k}, {"max_intra", m.max_intra}, {"min_inter", m.min_inter}, {"ratio", m.ratio}});
  }
  // (c)
  std::map<std::pair<std::string, int>, Aggregate> dep, tim;
  std::vector<std::string> groups;
  for (const auto& d : r.depth) {
    if (std::find(groups.begin(), groups.end(), d.group) == groups.end()) groups.push_back(d.group);
    auto& a = dep[{d.group, d.depth}];
    a.mean += d.distance;
    a.max = std::max(a.max, d.distance);
    ++a.n;
    auto& t = tim[{d.group, d.depth}];
    t.mean += d.seconds;
    ++t.n;
  }
  out << "(c) depth sweep: mean d_S*(c^j, c^eq) over 9 pairs / mean ms per pair:\n  depth";
  for (const auto& g : groups) {
    std::snprintf(buf, sizeof buf, " %20s", g.c_str());
    out << buf;
  }
  out << '\n';
  for (int depth = 1; depth <= o.max_depth; ++depth) {
    std::snprintf(buf, sizeof buf, "  %5d", depth);
    out << buf;
    for (const auto& g : groups) {
      const auto& a = dep[{g, depth}];
      const auto& t = tim[{g, depth}];
      std::snprintf(buf, sizeof buf, "   %8.5f / %6.2fms", a.mean / a.n, 1e3 * t.mean / t.n);
      out << buf;
      j["depth_sweep"].push_back({{"group", g}, {"depth", depth}, {"mean_d_S", a.mean / a.n}, {"max_d_S", a.max},
                                  {"mean_seconds", t.mean / t.n}});
    }
    out << '\n';
  }
  // (d)
  out << "(d) perturbation eps = " << table_number(o.epsilons.front()) << " .. " << table_number(o.epsilons.back())
      << ": fitted order of d against eps (all 3 shapes pooled):\n";
  for (const auto& f : r.fits) {
    j["perturbation_order"].push_back({{"group", f.group}, {"shape", f.shape}, {"metric", f.metric}, {"order", f.order}});
    if (f.shape != 0) continue;
    std::snprintf(buf, sizeof buf, "  %-9s %-5s order %.3f\n", f.group.c_str(), f.metric.c_str(), f.order);
    out << buf;
  }
  return j;
}

const cli::RegisterExperiment reg([](CLI::App& experiment) {
  auto args = std::make_shared<Chapter3Args>();
  CLI::App* cmd = experiment.add_subcommand("chapter3", "thesis chapter 3 synthetic study: phi recovery, distance matrices, depth sweep, perturbation");
  cmd->add_option("--out", args->out, "output directory for the CSV/JSON tables")->required();
  cmd->add_option("--samples", args->samples, "samples per curve")->check(cli::at_least(2))->capture_default_str();
  cmd->add_option("--groups", args->groups, "groups among so3, se3, so3x3, se3x3")->delimiter(',')->capture_default_str();
  cmd->add_option("--warp-seeds", args->warp_seeds, "seeds of phi_1, phi_2, phi_3")
      ->delimiter(',')
      ->expected(3)
      ->check(cli::at_least(0, INT64_MAX))
      ->capture_default_str();
  cmd->add_option("--max-depth", args->max_depth, "depth sweep 1..max-depth")->check(cli::at_least(1))->capture_default_str();
  cmd->add_option("--lm-pieces", args->lm_pieces, "linear pieces of the LM warp")->capture_default_str();
  cmd->add_option("--lm-restarts", args->lm_restarts, "LM starts (identity + random)")->capture_default_str();
  cmd->add_option("--lm-seed", args->lm_seed, "seed of the LM random starts")
      ->check(cli::at_least(0, INT64_MAX))
      ->capture_default_str();
  cmd->add_option("--perturbation-seed", args->perturbation_seed, "seed of the time-grid noise")
      ->check(cli::at_least(0, INT64_MAX))
      ->capture_default_str();
  cmd->add_option("--lm-matrices", args->lm_matrices, "LM distance matrices for: none, single (SO(3), SE(3), as the thesis) or all")
      ->check(cli::one_of({"none", "single", "all"}))
      ->capture_default_str();
  cmd->add_flag("--quiet", args->quiet, "no progress messages on stderr");
  args->flags.add_to(*cmd, false);
  cmd->callback([args] {
    cli::check_output_folder(args->out, "--out");  // before the work
    const auto t0 = std::chrono::steady_clock::now();
    synthetic::Chapter3Options o;
    o.curves.curve.samples = args->samples;
    for (size_t i = 0; i < 3; ++i) o.curves.warp_seeds[i] = non_negative_seed(args->warp_seeds.at(i), "--warp-seeds");
    o.groups.clear();
    for (const auto& g : args->groups) o.groups.push_back(parse_group(g));
    if (o.groups.empty()) throw InvalidArgument("--groups is empty");
    o.dp = args->flags.options();
    o.max_depth = args->max_depth;
    o.lm.pieces = args->lm_pieces;
    o.lm.restarts = args->lm_restarts;
    o.lm.seed = non_negative_seed(args->lm_seed, "--lm-seed");
    o.perturbation_seed = non_negative_seed(args->perturbation_seed, "--perturbation-seed");
    using LmMatrices = synthetic::Chapter3Options::LmMatrices;
    if (args->lm_matrices == "none") o.lm_matrices = LmMatrices::None;
    else if (args->lm_matrices == "single") o.lm_matrices = LmMatrices::SingleFactor;
    else if (args->lm_matrices == "all") o.lm_matrices = LmMatrices::All;
    else throw InvalidArgument("unknown --lm-matrices '" + args->lm_matrices + "' (none, single or all)");
    if (!args->quiet) o.progress = [](const std::string& m) { std::cerr << "  .. " << m << std::endl; };
    if (o.curves.curve.samples < 2) throw InvalidArgument("--samples must be >= 2, got " + std::to_string(o.curves.curve.samples));
    if (o.lm.pieces < 1) throw InvalidArgument("--lm-pieces must be >= 1, got " + std::to_string(o.lm.pieces));
    if (o.lm.restarts < 1) throw InvalidArgument("--lm-restarts must be >= 1, got " + std::to_string(o.lm.restarts));
    if (o.dp.dp.depth < 1) throw InvalidArgument("--depth must be >= 1, got " + std::to_string(o.dp.dp.depth));
    o.dp.srvt.metric.validate();

    std::printf("lieshape experiment chapter3: %zu groups, %d samples, DP depth %d (rotation weight %s), LM %d pieces x %d starts\n",
                o.groups.size(), o.curves.curve.samples, o.dp.dp.depth, table_number(o.dp.srvt.metric.rotation_weight).c_str(), o.lm.pieces,
                o.lm.restarts);
    std::fflush(stdout);
    const Chapter3Results r = synthetic::run_chapter3(o);
    write_tables(args->out, r, o);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::ostringstream text;
    nlohmann::json j = summarise(r, o, seconds, text);
    cli::write_file((std::filesystem::path(args->out) / "summary.json").string(), j.dump(2) + "\n");
    std::cout << text.str();
    std::printf("tables in %s (drift, warps, recovery, distances_*, distance_summary, depth_sweep, perturbation[_fit], summary.json); %.1f s\n",
                args->out.c_str(), seconds);
  });
});

}  // namespace
