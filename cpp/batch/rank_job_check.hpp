#pragma once
/// \file rank_job_check.hpp
/// lieshape-mpi loads the job on every rank from the files that rank sees: on a cluster often a
/// node's own copy of the manifest and clips (node-local scratch, a stale rsync). Rank 0 takes
/// every rank's values as pairs of its own job, so a rank that loaded other clips, another
/// manifest (more or fewer rows: pair numbers meaning other pairs) or other options would put
/// wrong values into the matrix and the checkpoint without any error. Before any pair is
/// computed, rank 0's job header (the one its part files and checkpoints carry) is therefore
/// sent to every rank, which compares its own with it here.
#include <string>

#include "batch/part_file.hpp"

namespace lieshape::batch {

/// "" when `mine`, the job this rank (`rank`, on `host`) loaded, is the job `root` that rank 0
/// (on `root_host`) loaded; otherwise the error for this rank: "rank 1 (host node07): belongs to
/// another job than rank 0 (host node01): its inputs (manifest, clip files or joint map) differ
/// (...); ..." with what to check.
std::string rank_job_mismatch(const JobHeader& root, const std::string& root_host, const JobHeader& mine, int rank,
                              const std::string& host);

}  // namespace lieshape::batch
