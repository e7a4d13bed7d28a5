#include "batch/rank_job_check.hpp"

#include "core/error.hpp"

namespace lieshape::batch {

std::string rank_job_mismatch(const JobHeader& root, const std::string& root_host, const JobHeader& mine, int rank,
                              const std::string& host) {
  try {
    // The same comparison as merge and checkpoints make (it names inputs, options or clips).
    check_same_job(root, mine, "rank " + std::to_string(rank) + " (host " + host + ")",
                   "rank 0 (host " + root_host + ")");
    return "";
  } catch (const InvalidArgument& e) {
    return std::string(e.what()) + ". Every rank must load the same job: the same manifest and clip files, byte for " +
           "byte (check the copies that host " + host + " reads), the same options and the same lieshape-mpi build. " +
           "Nothing was computed";
  }
}

}  // namespace lieshape::batch
