#pragma once
/// \file mpi_pair_job.hpp
/// A distances job over MPI ranks (lieshape-mpi). Every rank loads the job (curves built once per
/// rank; lieshape_mpi.cpp has checked that every rank loaded rank 0's job); rank 0 splits the pairs to compute into blocks of about equal estimated cost
/// (batch/pair_partition.hpp) and hands them out on request (a rank asks for the next block when
/// it has sent its last result), computes blocks itself on a second thread, gathers every value,
/// saves blocks to the checkpoint folder, prints progress and writes the output. The values do
/// not depend on which rank computed them, so the bytes equal the single-process run's.
///
/// Failure: a pair that throws on any rank stops the run with "rank R failed on pair P (a, b):
/// ..." and MPI_Abort; a rank that crashes prints the pair it was computing; in both cases no
/// output file is written (blocks finished before stay in the checkpoint folder).
#include <mpi.h>

#include "cli/distances_job.hpp"
#include "cli/pair_job_runner.hpp"

namespace lieshape::mpi {

struct MpiRunOptions {
  cli::PairRunOptions run;
  std::string out;
  batch::ShardSpec shard{0, 0};
  /// Blocks per rank for the dynamic distribution (more: better balance, more messages).
  int blocks_per_rank = 16;
};

/// Runs `job` on all ranks of `comm`; returns the process exit status (0 on every rank on success).
int run_mpi_distances(MPI_Comm comm, const cli::DistancesJob& job, batch::PairRange range, const MpiRunOptions& options);

/// This process's peak resident memory in bytes (getrusage).
long peak_memory_bytes();

}  // namespace lieshape::mpi
