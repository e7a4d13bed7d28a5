#pragma once
/// \file checkpoint_folder.hpp
/// `--checkpoint DIR`: finished blocks of a job's pairs kept as part files
/// (batch/part_file.hpp), so an interrupted run continues without recomputing them.
///
/// DIR/job.part   the job's header (a part with no pairs); a folder holding another job's
///                header is refused, so results of different inputs or options never mix. It
///                is created exclusively (cli::create_file_exclusive): of two runs starting on
///                one new folder at once, one records its job, the other compares with it
/// DIR/pairs-<first>-<end>.part   one finished block each, written atomically (temporary file +
///                rename), so a killed process leaves whole blocks only
///
/// Any set of blocks can be resumed from, whatever split produced them (a single-process run
/// can finish what an MPI run started, shards can share one folder): pairs are matched by
/// number and a pair found twice must have the same value. An unreadable block file is reported
/// and ignored (its pairs are computed again).
#include <functional>
#include <string>
#include <vector>

#include "batch/pair_store.hpp"

namespace lieshape::cli {

/// Checks, before any work, that the output `out` (--out) and the checkpoint folder `dir`
/// (--checkpoint) do not overlap: `out` is not the folder, not a file inside it (its job.part or a
/// block: the output would replace it; the folder's files are the run's own state, not inputs an
/// output may not overwrite), and the folder is not inside `out`. Paths are compared after
/// following symbolic links, so a link into the folder counts. Throws InvalidArgument naming both.
void check_output_outside(const std::string& out, const std::string& dir);

class CheckpointFolder {
 public:
  /// Creates DIR if needed and records the job, or checks that DIR holds this job. Throws
  /// lieshape::Error naming DIR when it belongs to another job or cannot be written.
  CheckpointFolder(std::string dir, const batch::JobHeader& header);

  /// Puts every stored pair inside store.range() into `store`; returns the number of block files
  /// used. Warnings (damaged files) go to `warn` when given.
  std::size_t load_into(batch::PairStore& store, const std::function<void(const std::string&)>& warn = {}) const;

  /// Saves one finished block of this job's pairs.
  void save(const batch::PairRange& range, const std::vector<double>& values) const;

  const std::string& dir() const { return dir_; }

 private:
  std::string dir_;
  batch::JobHeader header_;
};

}  // namespace lieshape::cli
