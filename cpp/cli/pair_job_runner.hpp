#pragma once
/// \file pair_job_runner.hpp
/// Running a range of a distances job in one process: on `threads` workers, which take the pairs
/// in order; with a checkpoint folder the pairs are grouped in blocks of about equal estimated
/// cost, and each block is saved as soon as its last pair finishes, while the workers go on with
/// the next blocks' pairs (blocks already in the folder are not computed again).
#include <string>

#include "batch/pair_store.hpp"
#include "cli/distances_job.hpp"

namespace lieshape::cli {

struct PairRunOptions {
  int threads = 0;
  std::string checkpoint;  ///< empty: none
  bool quiet = false;
  std::string progress_prefix = "lieshape distances";
};

/// The values of `range` (complete). A failing pair stops the run with an error naming the pair
/// by its clips; blocks finished before stay in the checkpoint folder.
batch::PairStore run_pair_range(const DistancesJob& job, batch::PairRange range, const PairRunOptions& options);

/// Checkpoint blocks for a range: about 1/256 of its cost each (one pair at least). The workers
/// do not wait at a block's end, so a block may hold a single pair: a study of a few long
/// recordings, whose pairs take minutes, keeps each finished pair.
std::vector<batch::PairRange> checkpoint_blocks(const DistancesJob& job, const std::vector<batch::PairRange>& todo,
                                                batch::PairRange range);

/// lieshape's error for a pair that failed: "pair 17 (16_05.amc, 16_09.amc): <what>".
std::string pair_failure(const DistancesJob& job, int i, int j, const std::string& what);

/// `job.pairs` wrapped so that an exception names the pair's clips (pair_failure).
analysis::PairDistance named_pair_distance(const DistancesJob& job);

}  // namespace lieshape::cli
