#pragma once
/// \file distances_job.hpp
/// The `distances` command's arguments and the job they describe, shared by `lieshape distances`
/// and `lieshape-mpi distances` (same arguments, same bytes): options, manifest -> clips ->
/// curves -> the study's pair distance, the clip names, each curve's sample count (for the cost
/// model, batch/pair_cost.hpp) and the job header that part files and checkpoints carry.
#include <CLI/CLI.hpp>
#include <memory>
#include <string>
#include <vector>

#include "batch/part_file.hpp"
#include "batch/pair_partition.hpp"
#include "cli/alignment_options.hpp"
#include "study/motion_study.hpp"

namespace lieshape::cli {

struct DistancesArgs {
  std::string manifest, method = "dp", preset = "default", curves, joints, joint_map, out = "-";
  int level = 3, threads = 0;
  std::string pose_scale = "metres";  // or a number > 0
  bool quiet = false, unit_length = false;
  std::string heading;  ///< --heading (mocap::parse_heading)
  bool mirror = false;  ///< --mirror / --no-mirror
  bool time = false;    ///< --time / --no-time (log-signature time augmentation)
  AlignmentFlags flags;
  std::string shard;       ///< "I/N" or empty
  std::string checkpoint;  ///< folder or empty
};

/// Adds every option of `distances` to `cmd` (including --shard and --checkpoint).
/// `default_threads` is the --threads default (0 = all cores; lieshape-mpi uses 1 per rank).
void add_distances_options(CLI::App& cmd, DistancesArgs& args, int default_threads = 0);

struct DistancesJob {
  study::StudyOptions options;
  std::vector<std::string> names;  ///< the clips' names, matrix order
  std::vector<int> samples;        ///< each curve's effective sample count (the resolution policy's)
  std::shared_ptr<const study::StudyPairs> pairs;
  batch::JobHeader header;

  int size() const { return static_cast<int>(names.size()); }
  /// batch::estimated_pair_cost for pair (i, j).
  batch::PairCostFn cost() const;
};

/// Reads the manifest and the clips, builds the curves once and prepares the pair distance (the
/// clip texts and the curves themselves are dropped afterwards: only what the pairs need stays).
/// `cmd` is the parsed command (for the options that identify the job: every option except
/// --manifest and --joint-map (their contents are hashed instead), --out, --threads, --quiet, --shard,
/// --checkpoint and lieshape-mpi's --blocks-per-rank).
/// Errors name the manifest line and field, or the file. With a `progress_prefix`, each stage
/// (reading the files, building the curves, preparing them) is announced on stderr before it
/// starts and timed when it ends: long recordings take seconds to load before any pair runs.
/// `notes`: print the notes on what the run compares (one MPI rank does, not every one).
DistancesJob load_distances_job(const CLI::App& cmd, const DistancesArgs& args, const std::string& progress_prefix = "",
                                bool notes = true);

/// The range of pairs this run computes: all pairs, or the shard's (--shard I/N).
batch::PairRange job_range(const DistancesJob& job, const DistancesArgs& args);

}  // namespace lieshape::cli
