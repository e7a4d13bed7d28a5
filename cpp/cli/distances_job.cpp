#include "cli/distances_job.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <map>
#include <set>
#include <sstream>

#include "align/multires_dp.hpp"
#include "align/resolution_policy.hpp"
#include "batch/pair_cost.hpp"
#include "batch/sha256.hpp"
#include "cli/checkpoint_folder.hpp"
#include "cli/file_io.hpp"
#include "cli/flag_checks.hpp"
#include "cli/joint_map_file.hpp"
#include "cli/joint_selection.hpp"
#include "cli/manifest_sources.hpp"
#include "cli/study_flag_checks.hpp"
#include "core/error.hpp"
#include "core/user_text.hpp"
#include "mocap/manifest.hpp"

namespace lieshape::cli {

namespace {

// Options that never change a distance and so are not part of the job's identity (an option
// belongs here only if that holds for every method and DP): where the output goes (--out,
// --shard, --checkpoint), how it is scheduled (--threads: each pair on one thread, the same bits
// on any count; lieshape-mpi's --blocks-per-rank: the values do not depend on which rank or block
// computed them), what is printed (--quiet, --help).
// --manifest and --joint-map are paths: their contents are part of the inputs' hash instead.
// --max-table-mib is NOT here: the multi-resolution DP adapts to it (a lower limit coarsens its
// pyramid further, drops the corridor's band and stops the band's doublings earlier), so it
// changes distances (up to 0.4% at 2 MiB on 120-per-second whole recordings).
const std::set<std::string> kNotIdentity = {"--help",  "--manifest", "--joint-map",  "--out",           "--threads",
                                            "--quiet", "--shard",    "--checkpoint", "--blocks-per-rank"};

// Applies the flags the user actually gave on top of the preset.
void apply_overrides(const CLI::App& cmd, const DistancesArgs& a, study::StudyOptions& o) {
  a.flags.override_given(cmd, o.dp);
  auto set = [&](const char* name) { return cmd.get_option(name)->count() > 0; };
  if (set("--rotation-weight")) o.logsig.metric = a.flags.options().srvt.metric;
  if (set("--level")) o.logsig.level = a.level;
  if (set("--curves")) o.curves = study::parse_curve_kind(a.curves);
  o.pose_length_scale = a.pose_scale == "metres" || a.pose_scale == "meters" ? 0.0 : std::stod(a.pose_scale);
  if (set("--unit-length")) o.unit_length = a.unit_length;
  if (set("--heading")) o.heading = mocap::parse_heading(a.heading);
  if (set("--mirror")) o.mirror = a.mirror;
  if (set("--time")) o.logsig.time_augmented = a.time;
  o.joint_map = read_joint_map(a.joint_map);
  if (set("--joints")) apply_joints_option(a.joints, a.preset, study::parse_method(a.method), o);
}

// Options always applied with their value, given or not; the others override the preset only
// when given (apply_overrides).
const std::set<std::string> kAlwaysApplied = {"--method", "--preset", "--pose-scale"};

// "--depth=4 --method=dp --pose-scale=metres --preset=default": the identifying options that decide
// the distances (method, preset, pose scale, and every option given), sorted by name, so shards
// started with the same arguments agree.
std::string identity_options(const CLI::App& cmd) {
  std::vector<std::string> items;
  for (const CLI::Option* opt : cmd.get_options()) {
    const std::string name = opt->get_name();
    if (kNotIdentity.count(name)) continue;
    std::string value;
    if (opt->count() > 0) {
      const std::vector<std::string>& r = opt->results();
      for (std::size_t k = 0; k < r.size(); ++k) value += (k ? "," : "") + r[k];
      if (r.empty()) value = "true";
    } else if (kAlwaysApplied.count(name)) {
      value = opt->get_default_str();
    } else {
      continue;
    }
    for (char& c : value)
      if (c == ' ' || c == '\n' || c == '\r') c = '_';
    items.push_back(name + "=" + value);
  }
  std::sort(items.begin(), items.end());
  std::string out;
  for (const std::string& item : items) out += (out.empty() ? "" : " ") + item;
  return out;
}

}  // namespace

void add_distances_options(CLI::App& cmd, DistancesArgs& a, int default_threads) {
  a.threads = default_threads;
  cmd.add_option("--manifest", a.manifest, "TSV with header 'label amc asf start end' (paths relative to it; start/end '-' or absent: whole files)")
      ->required();
  cmd.add_option("--method", a.method, "dp or logsig")->check(method_check())->capture_default_str();
  cmd.add_option("--preset", a.preset, "thesis (reproduces the thesis's code) or default")
      ->check(preset_check())
      ->capture_default_str();
  cmd.add_option("--curves", a.curves, "override the preset's curves: rotations, thesis or poses")->check(curves_check());
  add_joints_option(cmd, a.joints);
  add_joint_map_option(cmd, a.joint_map);
  cmd.add_option("--level", a.level, "log-signature truncation level")->check(at_least(1))->capture_default_str();
  cmd.add_option("--threads", a.threads, "worker threads (0 = all cores)")->check(at_least(0))->capture_default_str();
  cmd.add_option("--pose-scale", a.pose_scale,
                 "positions of SE(3) pose curves: 'metres' (each file's lengths in metres, from its units; an ASF's "
                 "`:units length`, a BVH file's guessed from its height) or a number to multiply the file's lengths by")
      ->check(CLI::Validator(
          [](std::string& text) -> std::string {
            if (text == "metres" || text == "meters") return {};
            double v = 0;
            if (!CLI::detail::lexical_cast(text, v) || !(v > 0) || !std::isfinite(v))
              return "must be 'metres' or a number > 0, got " + text;
            return {};
          },
          "metres|FLOAT>0"))
      ->capture_default_str();
  cmd.add_option("--out", a.out, "output CSV ('-' = stdout); with --shard, the part file")->capture_default_str();
  cmd.add_flag("--quiet", a.quiet, "no progress lines on stderr");
  cmd.add_flag("--unit-length", a.unit_length, "rescale each curve to unit SRVT length first");
  cmd.add_option("--heading", a.heading, "global heading of the root: keep, initial (remove the first frame's) or per-frame "
                 "(default: the preset's; the default preset removes the first frame's, the thesis preset keeps it)")
      ->check(heading_check());
  cmd.add_flag("--mirror,!--no-mirror", a.mirror,
               "mirror invariance: a pair's distance is the smaller of d(a, b) and d(a, mirrored b) (left <-> right; "
               "default: the preset's: the default preset's log-signature has it, its DP does not, at two DPs a pair)");
  cmd.add_flag("--time,!--no-time", a.time,
               "log-signature: time as one more path coordinate (signature/curve_signature.hpp; default: the "
               "preset's: the default preset has it)");
  cmd.add_option("--shard", a.shard,
                 "compute only shard I of N (I/N, cost-balanced) and write a part file for `lieshape merge`")
      ->check(shard_check());
  cmd.add_option("--checkpoint", a.checkpoint,
                 "folder for finished blocks of pairs: an interrupted run started again with the same "
                 "arguments continues where it stopped")
      ->check(CLI::Validator(
          [](std::string& text) {
            return text.empty() ? std::string("is empty: give a folder (an unset shell variable?)") : std::string();
          },
          "DIR"));
  a.flags.add_to(cmd, true);
}

batch::PairCostFn DistancesJob::cost() const {
  return [this](int i, int j) {
    return batch::estimated_pair_cost(options, samples[static_cast<std::size_t>(i)], samples[static_cast<std::size_t>(j)]);
  };
}

DistancesJob load_distances_job(const CLI::App& cmd, const DistancesArgs& args, const std::string& progress_prefix,
                                bool notes) {
  // Before any clip is read: a run must not end in an output it cannot write.
  check_output_path(args.out);
  check_output_outside(args.out, args.checkpoint);
  DistancesJob job;
  job.options = study::preset(args.preset, study::parse_method(args.method));
  apply_overrides(cmd, args, job.options);

  // "<prefix>: <what>..." before a stage, "<prefix>: <what> done in 1.2 s" after it.
  auto stage_start = std::chrono::steady_clock::now();
  const auto begin = [&](const std::string& what) {
    stage_start = std::chrono::steady_clock::now();
    if (!progress_prefix.empty()) std::fprintf(stderr, "%s: %s...\n", progress_prefix.c_str(), what.c_str());
  };
  const auto done = [&](const std::string& what) {
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - stage_start).count();
    if (!progress_prefix.empty()) std::fprintf(stderr, "%s: %s in %.1f s\n", progress_prefix.c_str(), what.c_str(), s);
  };
  const std::string manifest_text = read_file(args.manifest);
  const std::vector<mocap::ManifestEntry> entries = mocap::parse_manifest(manifest_text, args.manifest);
  begin("reading the files of " + std::to_string(entries.size()) + " clips");
  std::vector<study::MotionSource> sources = manifest_sources(args.manifest, entries);
  std::size_t bytes = 0;
  for (const study::MotionSource& source : sources) bytes += source.amc_text.size();
  char megabytes[32];
  std::snprintf(megabytes, sizeof megabytes, "%.1f", bytes / 1e6);
  done("read " + std::string(megabytes) + " MB of motion files");
  batch::Sha256 inputs;
  inputs.update("manifest " + batch::sha256_hex(manifest_text) + "\n");
  if (!args.joint_map.empty()) inputs.update("joint-map " + batch::sha256_hex(read_file(args.joint_map)) + "\n");
  std::map<std::string, std::string> asf_hashes;
  for (const study::MotionSource& source : sources) {
    auto hash = asf_hashes.find(source.asf_file);
    if (hash == asf_hashes.end()) hash = asf_hashes.emplace(source.asf_file, batch::sha256_hex(source.asf_text)).first;
    inputs.update("clip " + source.name + " " + std::to_string(source.range.start) + " " +
                  std::to_string(source.range.end) + " asf " + hash->second + " amc " +
                  batch::sha256_hex(source.amc_text) + "\n");
    job.names.push_back(source.name);
  }
  // All clips at once: the joints a study uses can depend on every clip's skeleton.
  begin("parsing the clips and building their curves");
  std::vector<double> seconds;
  std::vector<curve::DiscreteCurve> curves = study::build_curves(sources, job.options, &seconds, args.threads);
  const std::vector<curve::DiscreteCurve> mirrored = job.options.mirror
                                                         ? study::build_mirrored_curves(sources, job.options, args.threads)
                                                         : std::vector<curve::DiscreteCurve>{};
  sources.clear();
  sources.shrink_to_fit();
  std::size_t samples = 0;
  for (const curve::DiscreteCurve& c : curves) samples += static_cast<std::size_t>(c.size());
  done("built " + std::to_string(curves.size()) + " curves (" + std::to_string(samples) + " samples)");
  // --joints available keeps the preset's joints that every clip has: say when that drops some.
  if (notes && job.options.joints_available && !curves.empty() &&
      static_cast<std::size_t>(curves.front().group().factors) < job.options.joints.size())
    std::fprintf(stderr,
                 "lieshape distances: note: --joints available compares %d of the %zu joints asked for (the others "
                 "are missing from some clip's skeleton%s; `lieshape joints FILE` shows which a file has)\n",
                 curves.front().group().factors, job.options.joints.size(),
                 job.options.mirror ? ", or their mirror partner is" : "");
  // What each curve is compared at (resolution_policy.hpp rule 1), for the cost model.
  for (size_t k = 0; k < curves.size(); ++k)
    job.samples.push_back(align::effective_samples({curves[k].size(), seconds[k], job.names[k]}, job.options.dp.resolution));
  // Rule 2 caps the common count: say so when it binds, as it changes what such clips compare at.
  const align::ResolutionPolicy& policy = job.options.dp.resolution;
  const auto capped = std::count_if(job.samples.begin(), job.samples.end(), [&](int n) { return n > policy.max_samples; });
  const size_t longest = static_cast<size_t>(std::max_element(job.samples.begin(), job.samples.end()) - job.samples.begin());
  if (notes && capped > 0)
    std::fprintf(stderr,
                 "lieshape distances: note: %zu clip(s) would be compared at more than --max-samples %d samples at %s "
                 "per second (the longest, %s, at %d); their pairs are compared at %d samples\n",
                 static_cast<std::size_t>(capped), policy.max_samples, format_number(policy.samples_per_second).c_str(),
                 job.names[longest].c_str(), job.samples[longest], policy.max_samples);
  begin("preparing the curves for the pairs");
  job.pairs = std::make_shared<const study::StudyPairs>(curves, job.options, job.names, seconds, mirrored, args.threads);
  done("prepared");
  curves.clear();
  curves.shrink_to_fit();
  job.header.inputs_sha256 = inputs.hex();
  // The preset's version and the multi-resolution DP's parameters too: a checkpoint or part file
  // of other preset values, or of another approximation, is not resumed or merged.
  job.header.options = identity_options(cmd) + " preset-version=" + std::to_string(job.options.preset_version);
  if (job.options.method == study::Method::Dp && !job.options.dp.exact)
    job.header.options += " multires=" + align::identity(job.options.dp.multires);
  job.header.names = job.names;
  batch::finish_job_header(job.header);
  return job;
}

batch::PairRange job_range(const DistancesJob& job, const DistancesArgs& args) {
  const analysis::PairIndex index(job.size());
  if (args.shard.empty()) return {0, index.pairs()};
  return batch::shard_range(index, batch::parse_shard(args.shard), job.cost());
}

}  // namespace lieshape::cli
