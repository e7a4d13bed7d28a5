#include "cli/class_mean.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <mutex>
#include <set>

#include "cli/alignment_options.hpp"
#include "cli/command_registry.hpp"
#include "cli/flag_checks.hpp"
#include "cli/joint_map_file.hpp"
#include "cli/joint_selection.hpp"
#include "cli/manifest_sources.hpp"
#include "cli/progress_printer.hpp"
#include "cli/study_flag_checks.hpp"
#include "core/error.hpp"
#include "core/user_text.hpp"
#include "mocap/manifest.hpp"

namespace lieshape::cli {

void ClassMeanFlags::add_to(CLI::App& cmd, bool with_median) {
  cmd.add_option("--manifest", manifest, "TSV with header 'label amc asf start end' (paths relative to it; start/end '-' or absent: whole files)")
      ->required();
  cmd.add_option("--label", label, "use only the rows with this label (default: all rows)");
  cmd.add_option("--preset", preset, "motion-study preset: default or thesis (curves and DP options)")
      ->check(preset_check())
      ->capture_default_str();
  add_joint_map_option(cmd, joint_map);
  add_joints_option(cmd, joints);
  cmd.add_option("--samples-per-second", samples_per_second,
                 "resolution policy: samples per second of curves with a known duration (motion clips); default: the "
                 "preset's (default 30, thesis 120)")
      ->check(samples_per_second_check());
  cmd.add_option("--threads", threads, "worker threads (0 = all cores)")->check(at_least(0))->capture_default_str();
  cmd.add_option("--max-iterations", max_iterations, "at most this many mean updates")
      ->check(at_least(0))
      ->capture_default_str();
  cmd.add_option("--tolerance", tolerance, "stop when the Frechet function decreases by less than this fraction")
      ->check(finite_above(0.0, true))
      ->capture_default_str();
  if (with_median) cmd.add_flag("--median", median, "the elastic median (Weiszfeld) instead of the mean");
  cmd.add_flag("--quiet", quiet, "no progress lines on stderr");
}

ClassCurves load_class(const ClassMeanFlags& flags) {
  ClassCurves out;
  out.options = study::preset(flags.preset, study::Method::Dp);
  out.options.joint_map = read_joint_map(flags.joint_map);
  if (!flags.joints.empty()) apply_joints_option(flags.joints, flags.preset, study::Method::Dp, out.options);
  if (flags.samples_per_second > 0.0) out.options.dp.resolution.samples_per_second = flags.samples_per_second;
  const std::vector<mocap::ManifestEntry> all = mocap::parse_manifest(read_file(flags.manifest), flags.manifest);
  std::vector<mocap::ManifestEntry> chosen;
  std::set<std::string> labels;
  for (const auto& e : all) {
    labels.insert(e.label);
    if (flags.label.empty() || e.label == flags.label) chosen.push_back(e);
  }
  if (chosen.empty()) {
    std::string known;
    for (const auto& l : labels) known += (known.empty() ? "'" : ", '") + l + "'";
    throw InvalidArgument(flags.manifest + ": no row has the label '" + flags.label + "' (labels: " + known + ")");
  }
  const auto start = std::chrono::steady_clock::now();
  if (!flags.quiet) std::fprintf(stderr, "lieshape: reading and parsing %zu clips...\n", chosen.size());
  out.sources = manifest_sources(flags.manifest, chosen);
  out.curves = study::build_curves(out.sources, out.options, &out.seconds, flags.threads);
  if (!flags.quiet)
    std::fprintf(stderr, "lieshape: built %zu curves in %.1f s\n", out.curves.size(),
                 std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  return out;
}

shape::ElasticMean class_mean(const ClassCurves& set, const ClassMeanFlags& flags) {
  shape::ElasticMeanOptions o;
  o.alignment = set.options.dp;
  o.seconds = set.seconds;
  o.statistic = flags.median ? shape::Statistic::Median : shape::Statistic::Mean;
  o.max_iterations = flags.max_iterations;
  o.relative_tolerance = flags.tolerance;
  o.parallel.threads = flags.threads;
  const auto start = std::chrono::steady_clock::now();
  std::mutex mutex;
  // The medoid search (n^2 alignments) is most of a mean's time on long recordings: its progress
  // every 5%, as `distances` reports pairs.
  const std::size_t n = set.curves.size();
  ProgressPrinter medoid_search("lieshape: medoid search", flags.quiet, n * n, 0, "alignments");
  if (!flags.quiet)
    o.progress = [&](int iteration, std::size_t done, std::size_t total) {
      std::lock_guard<std::mutex> lock(mutex);
      if (iteration < 0) return medoid_search(done);
      if (done != total) return;
      const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      std::fprintf(stderr, "lieshape: iteration %d aligned %zu curves, %.1f s\n", iteration, total, s);
    };
  return shape::elastic_mean(set.curves, o);
}

std::vector<std::string> member_stems(const std::vector<study::MotionSource>& sources,
                                      const std::set<std::string>& reserved) {
  // The motion's name without the file's extension: "16_05", or "16_05_90-220" for a window the
  // manifest names "16_05.amc:90-220" (mocap/manifest.hpp); a clash left is numbered.
  std::vector<std::string> out;
  std::map<std::string, int> count;
  for (const auto& s : sources) {
    const std::filesystem::path file(s.amc_file);
    std::string stem = file.stem().string();
    const std::string prefix = file.filename().string() + ":";
    if (s.name.size() > prefix.size() && s.name.compare(0, prefix.size(), prefix) == 0) stem += "_" + s.name.substr(prefix.size());
    out.push_back(stem);
    ++count[stem];
  }
  std::set<std::string> taken = reserved;
  std::vector<bool> renamed(out.size());
  for (std::size_t i = 0; i < out.size(); ++i) {
    renamed[i] = count[out[i]] > 1 || reserved.count(out[i]) > 0;
    if (!renamed[i]) taken.insert(out[i]);
  }
  for (std::size_t i = 0; i < out.size(); ++i) {
    if (!renamed[i]) continue;
    std::string name = out[i] + "_" + std::to_string(i);
    while (taken.count(name)) name += "_" + std::to_string(i);
    taken.insert(name);
    out[i] = name;
  }
  return out;
}

std::string exact_number(double x) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", x);
  return buf;
}

std::string history_tsv(const shape::ElasticMean& mean) {
  std::string out = "iteration\tfrechet\tstep\twarp_deviation\taccepted\n";
  for (std::size_t k = 0; k < mean.history.size(); ++k) {
    const auto& h = mean.history[k];
    out += std::to_string(k) + "\t" + exact_number(h.frechet) + "\t" + exact_number(h.step) + "\t" +
           exact_number(h.warp_deviation) + "\t" + (h.accepted ? "yes" : "no") + "\n";
  }
  return out;
}

}  // namespace lieshape::cli
