// `lieshape search --manifest M.tsv --query ROW --out R.tsv [--top K] [--preset default|thesis]
// [--samples-per-second R] [--joints thesis|available|all|NAME,...] [--joint-map MAP.tsv]`: searches the clip of manifest row ROW (zero-based data row, its frame
// range) in the WHOLE file of every other row (study/motion_search.hpp), at the preset's
// resolution or R (align/search_resolution.hpp). R.tsv: header `amc start end distance`, one row
// per other clip in manifest order (K rows with --top K, best first), frames zero-based and
// end-exclusive in the whole file; distance = the preset's pairwise DP distance between the
// query and the window cut out as its own clip. A clip that cannot be searched is reported on
// stderr (naming its file) and written with start = end = -1 and distance nan; the others' rows
// are written too, and the exit status is then 1. --threads: one clip per thread, and the threads
// left over when fewer clips remain search within a clip (the windows do not depend on them).
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <sstream>
#include <thread>

#include "align/resolution_policy.hpp"
#include "cli/alignment_options.hpp"
#include "cli/command_registry.hpp"
#include "cli/file_io.hpp"
#include "cli/flag_checks.hpp"
#include "cli/joint_map_file.hpp"
#include "cli/joint_selection.hpp"
#include "cli/manifest_sources.hpp"
#include "cli/study_flag_checks.hpp"
#include "core/error.hpp"
#include "mocap/manifest.hpp"
#include "study/motion_search.hpp"

namespace {

using namespace lieshape;

struct SearchArgs {
  std::string manifest, preset = "default", out = "-", joint_map, joints;
  int query = 0, top = 1, threads = 0;
  double samples_per_second = 0.0;  // 0: the preset's
  bool quiet = false;
};

// Fewer samples than this for the query under the resolution policy draw a warning.
constexpr int kFewQuerySamples = 16;

std::string number(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.9g", x);
  return buf;
}

const cli::RegisterCommand reg([](CLI::App& app) {
  auto args = std::make_shared<SearchArgs>();
  CLI::App* cmd = app.add_subcommand("search", "find a manifest row's motion inside the whole files of the other rows");
  cmd->add_option("--manifest", args->manifest, "TSV with header 'label amc asf start end' (paths relative to it; start/end '-' or absent: whole files)")
      ->required();
  cmd->add_option("--query", args->query, "zero-based data row of the manifest whose frame range is the query")
      ->required()
      ->check(cli::at_least(0));
  cmd->add_option("--top", args->top,
                  "the K closest non-overlapping windows per clip that the search finds (K + 2 candidates are "
                  "compared; where a clip holds no copy, a larger K can find a closer one)")
      ->check(cli::at_least(1))
      ->capture_default_str();
  cmd->add_option("--preset", args->preset, "motion-study preset: default or thesis")
      ->check(cli::preset_check())
      ->capture_default_str();
  cmd->add_option("--samples-per-second", args->samples_per_second,
                  "resolution policy: samples per second of motion the clips are searched and compared at (default: the "
                  "preset's)")
      ->check(cli::samples_per_second_check());
  cmd->add_option("--threads", args->threads,
                  "worker threads (0 = all cores): one clip each, and the ones left over when fewer clips remain "
                  "search within a clip (the rows do not depend on it)")->check(cli::at_least(0))->capture_default_str();
  cmd->add_option("--out", args->out, "output TSV ('-' = stdout)")->capture_default_str();
  cli::add_joint_map_option(*cmd, args->joint_map);
  cli::add_joints_option(*cmd, args->joints);
  cmd->add_flag("--quiet", args->quiet, "no progress lines on stderr");
  cmd->callback([args, cmd] {
    cli::check_output_path(args->out);
    study::StudyOptions options = study::preset(args->preset, study::Method::Dp);
    if (cmd->get_option("--samples-per-second")->count() > 0)  // (checked by the parser)
      options.dp.resolution.samples_per_second = args->samples_per_second;
    options.joint_map = cli::read_joint_map(args->joint_map);
    if (cmd->get_option("--joints")->count() > 0) cli::apply_joints_option(args->joints, args->preset, study::Method::Dp, options);
    const std::vector<mocap::ManifestEntry> entries =
        mocap::parse_manifest(cli::read_file(args->manifest), args->manifest);
    const int rows = static_cast<int>(entries.size());
    if (args->query < 0 || args->query >= rows)
      throw InvalidArgument("--query " + std::to_string(args->query) + ": " + args->manifest + " has " +
                            std::to_string(rows) + " data rows (0 to " + std::to_string(rows - 1) + ")");
    if (rows < 2) throw InvalidArgument(args->manifest + ": search needs at least one row besides the query");
    std::vector<study::MotionSource> sources = cli::manifest_sources(args->manifest, entries);
    for (study::MotionSource& s : sources) s.origin.clear();  // search names each row's line itself (below)
    const mocap::ManifestEntry& query_row = entries[static_cast<size_t>(args->query)];
    const study::SearchQuery query = [&] {
      try {
        return study::search_query(sources[static_cast<size_t>(args->query)], options);
      } catch (const Error& e) {  // the query row's clip: name its line, as the other rows' errors do
        throw InvalidArgument(args->manifest + ":" + std::to_string(query_row.line) + ": query: " + e.what());
      }
    }();
    // A query compared at a handful of samples cannot tell windows apart well (touching copies
    // of a 6-frame query at 30 per second: 1 of 2 found): say so, and how to compare it finer.
    const align::ResolutionPolicy& policy = options.dp.resolution;
    const int compared = align::effective_samples({query.curve.size(), query.seconds, "the query"}, policy);
    if (compared < kFewQuerySamples && compared < query.curve.size()) {  // (so its duration is known)
      const double own_rate = (query.curve.size() - 1) / query.seconds;
      const double finer = std::min(own_rate, std::ceil((kFewQuerySamples - 1) / query.seconds));
      std::fprintf(stderr,
                   "lieshape search: warning: the query (%s:%d) has %d frames and is compared at %d samples at %s "
                   "samples per second; windows this coarse are hard to tell apart (copies next to each other can be "
                   "missed). Give --samples-per-second %s to compare it at %d samples.\n",
                   args->manifest.c_str(), entries[static_cast<size_t>(args->query)].line, query.curve.size(), compared,
                   number(policy.samples_per_second).c_str(), number(finer).c_str(),
                   align::effective_samples({query.curve.size(), query.seconds, "the query"},
                                            align::ResolutionPolicy{finer, policy.max_samples}));
    } else if (compared < kFewQuerySamples) {  // compared at all its frames, and still so few
      std::fprintf(stderr,
                   "lieshape search: warning: the query (%s:%d) has only %d frames; windows this short are hard to tell "
                   "apart (copies next to each other can be missed): a query of %d frames or more is searched more "
                   "reliably.\n",
                   args->manifest.c_str(), entries[static_cast<size_t>(args->query)].line, query.curve.size(),
                   kFewQuerySamples);
    }

    std::vector<size_t> others;
    for (size_t r = 0; r < sources.size(); ++r)
      if (static_cast<int>(r) != args->query) others.push_back(r);
    std::vector<study::RecordingMatches> results(others.size());
    const int threads =
        std::max(1, args->threads == 0 ? static_cast<int>(std::thread::hardware_concurrency()) : args->threads);
    // One worker per clip; a clip taken when fewer clips are left than threads searches with the
    // threads no other clip needs (those beyond the clips still waiting and the ones being
    // searched), so one long recording uses them all (the windows do not depend on it).
    std::atomic<size_t> next{0}, done{0};
    std::atomic<int> busy{0};
    const auto work = [&] {
      for (;;) {
        ++busy;
        const size_t k = next++;
        if (k >= others.size()) {
          --busy;
          return;
        }
        const int waiting = static_cast<int>(others.size() - k - 1);
        const int inner = std::max(1, threads - waiting - (busy.load() - 1));
        // Progress within a clip that takes longer than a second, e.g. "open DP 5 of 12", at most
        // two lines a second (the search tells one step at a time).
        using Clock = std::chrono::steady_clock;
        const Clock::time_point began = Clock::now();
        auto printed = std::make_shared<Clock::time_point>(began);
        const std::string clip = entries[others[k]].amc + " (clip " + std::to_string(k + 1) + " of " +
                                 std::to_string(others.size()) + ")";
        const align::SearchProgress progress = [began, printed, clip](const std::string& what) {
          const Clock::time_point now = Clock::now();
          if (now - began < std::chrono::seconds(1) || now - *printed < std::chrono::milliseconds(500)) return;
          *printed = now;
          std::fprintf(stderr, "lieshape search: %s: %s\n", clip.c_str(), what.c_str());
        };
        results[k] = study::search_recording(query, sources[others[k]], options, args->top, inner,
                                             args->quiet ? align::SearchProgress{} : progress);
        --busy;
        const size_t d = ++done;
        if (!args->quiet) std::fprintf(stderr, "lieshape search: %zu/%zu clips\n", d, others.size());
      }
    };
    std::vector<std::thread> helpers;
    for (int t = 1; t < std::min(threads, static_cast<int>(others.size())); ++t) helpers.emplace_back(work);
    work();
    for (auto& t : helpers) t.join();

    std::ostringstream os;
    os << "amc\tstart\tend\tdistance\n";
    size_t failed = 0;
    for (size_t k = 0; k < others.size(); ++k) {
      const mocap::ManifestEntry& e = entries[others[k]];
      if (!results[k].error.empty()) {
        std::fprintf(stderr, "lieshape search: %s:%d: amc: %s\n", args->manifest.c_str(), e.line,
                     results[k].error.c_str());
        os << e.amc << "\t-1\t-1\tnan\n";
        ++failed;
        continue;
      }
      for (const align::SubsequenceMatch& m : results[k].windows)
        os << e.amc << '\t' << m.start << '\t' << m.end << '\t' << number(m.distance) << '\n';
    }
    cli::write_file(args->out, os.str());
    if (failed > 0)  // the others' rows are written; the exit status says that some are missing
      throw Error(std::to_string(failed) + " of " + std::to_string(others.size()) +
                  " clips could not be searched (the reasons are above; their rows in " +
                  (args->out == "-" ? std::string("the output") : args->out) + " read -1 -1 nan)");
  });
});

}  // namespace
