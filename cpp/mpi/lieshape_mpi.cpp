// lieshape-mpi: the `distances` command over MPI ranks (mpi_pair_job.hpp).
//   mpirun -np K build/bin/lieshape-mpi distances <the arguments of lieshape distances> --out D.csv
// Same arguments and same output bytes as `lieshape distances`; --threads is per rank (default 1:
// start one rank per core); --shard and --checkpoint work as there.
#include <mpi.h>

#include <algorithm>
#include <cstdio>
#include <map>
#include <string>
#include <vector>

#include "batch/rank_job_check.hpp"
#include "cli/distances_job.hpp"
#include "cli/flag_checks.hpp"
#include "core/error.hpp"
#include "mpi/mpi_pair_job.hpp"

namespace {

using namespace lieshape;

// Every rank loads the job; a rank that cannot stops all, reported by rank 0 (each distinct
// message once, followed by the ranks it came from when `name_ranks` and not from all).
bool all_loaded(MPI_Comm comm, int rank, int ranks, const std::string& error, bool name_ranks = true) {
  int ok = error.empty() ? 1 : 0, all = 0;
  MPI_Allreduce(&ok, &all, 1, MPI_INT, MPI_MIN, comm);
  if (all) return true;
  // Gather each rank's message length, then the messages, on rank 0.
  int length = static_cast<int>(error.size());
  std::vector<int> lengths(static_cast<std::size_t>(ranks));
  MPI_Gather(&length, 1, MPI_INT, lengths.data(), 1, MPI_INT, 0, comm);
  std::vector<int> offsets(static_cast<std::size_t>(ranks), 0);
  int total = 0;
  for (int r = 0; r < ranks; ++r) {
    offsets[static_cast<std::size_t>(r)] = total;
    total += lengths[static_cast<std::size_t>(r)];
  }
  std::string all_text(static_cast<std::size_t>(rank == 0 ? total : 0), '\0');
  MPI_Gatherv(error.data(), length, MPI_CHAR, all_text.data(), lengths.data(), offsets.data(), MPI_CHAR, 0, comm);
  if (rank == 0) {
    // Each distinct message once, with the ranks it came from unless it came from all.
    std::map<std::string, std::string> by_message;
    std::map<std::string, int> count;
    for (int r = 0; r < ranks; ++r) {
      const int n = lengths[static_cast<std::size_t>(r)];
      if (n == 0) continue;
      const std::string msg = all_text.substr(static_cast<std::size_t>(offsets[static_cast<std::size_t>(r)]),
                                              static_cast<std::size_t>(n));
      by_message[msg] += (count[msg]++ ? ", " : "") + std::to_string(r);
    }
    for (const auto& [msg, list] : by_message)
      std::fprintf(stderr, "lieshape-mpi: error: %s%s\n", msg.c_str(),
                   count[msg] == ranks || !name_ranks ? "" : (" (rank " + list + ")").c_str());
  }
  return false;
}

// `text` of rank 0 on every rank.
std::string broadcast(MPI_Comm comm, std::string text) {
  int length = static_cast<int>(text.size());
  MPI_Bcast(&length, 1, MPI_INT, 0, comm);
  text.resize(static_cast<std::size_t>(length));
  MPI_Bcast(text.data(), length, MPI_CHAR, 0, comm);
  return text;
}

std::string host_name() {
  char name[MPI_MAX_PROCESSOR_NAME] = {};
  int length = 0;
  MPI_Get_processor_name(name, &length);
  return std::string(name, static_cast<std::size_t>(std::max(0, length)));
}

// "" when this rank loaded rank 0's job, else why not (batch/rank_job_check.hpp): rank 0's job
// header, as the text of its checkpoint's job.part, is sent to every rank.
std::string differs_from_rank_0(MPI_Comm comm, int rank, const batch::JobHeader& header) {
  const std::string host = host_name();
  batch::Part job;
  job.header = header;
  const std::string root_host = broadcast(comm, rank == 0 ? host : std::string());
  const std::string root_job = broadcast(comm, rank == 0 ? batch::write_part(job) : std::string());
  if (rank == 0) return "";
  try {
    return batch::rank_job_mismatch(batch::parse_part(root_job, "rank 0's job").header, root_host, header, rank, host);
  } catch (const std::exception& e) {
    return "rank " + std::to_string(rank) + " (host " + host + "): cannot read rank 0's job: " + e.what();
  }
}

}  // namespace

int main(int argc, char** argv) {
  int provided = 0;
  MPI_Init_thread(&argc, &argv, MPI_THREAD_FUNNELED, &provided);
  int rank = 0, ranks = 1;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &ranks);

  CLI::App app{"lieshape-mpi: the lieshape distances command over MPI ranks"};
  app.require_subcommand(1);
  cli::DistancesArgs args;
  int blocks_per_rank = 16;
  CLI::App* cmd = app.add_subcommand("distances", "distance matrix of the motions of a manifest, over MPI ranks");
  cli::add_distances_options(*cmd, args, /*default_threads=*/1);
  cmd->add_option("--blocks-per-rank", blocks_per_rank, "blocks of pairs per rank for the dynamic distribution")
      ->capture_default_str()
      ->check(cli::at_least(1, 100000));
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // --help ends here too (rank 0 prints it). A mistake in the options: in the words and exit
    // status of `lieshape` (2; CLI11's own codes are 100+), said once.
    int status = 0;
    if (e.get_exit_code() == static_cast<int>(CLI::ExitCodes::Success)) {
      if (rank == 0) app.exit(e);
    } else {
      if (rank == 0) {
        const std::vector<CLI::App*> given = app.get_subcommands();
        std::fprintf(stderr, "lieshape-mpi: error: %s (lieshape-mpi%s --help lists the options)\n", e.what(),
                     given.empty() ? "" : (" " + given.front()->get_name()).c_str());
      }
      status = 2;
    }
    MPI_Finalize();
    return status;
  }

  std::string error;
  bool usage = false;  // the error is in the options (as found after parsing: flag_checks.hpp usage_error)
  cli::DistancesJob job;
  batch::PairRange range;
  mpi::MpiRunOptions options;
  try {
    options.shard = args.shard.empty() ? batch::ShardSpec{0, 0} : batch::parse_shard(args.shard);
    job = cli::load_distances_job(*cmd, args, rank == 0 && !args.quiet ? "lieshape-mpi" : "", /*notes=*/rank == 0);
    range = cli::job_range(job, args);
  } catch (const CLI::Error& e) {
    error = e.what();
    usage = true;
  } catch (const std::exception& e) {
    error = e.what();
    if (error.empty()) error = "unknown error";
  }
  if (!all_loaded(MPI_COMM_WORLD, rank, ranks, error)) {
    MPI_Finalize();
    return usage ? 2 : 1;
  }
  // Each rank read its own copies of the inputs (node-local on a cluster): before any pair,
  // every rank checks that it loaded rank 0's job, or its values would land in rank 0's matrix
  // and checkpoint as pairs of other clips. The messages name the rank already.
  if (!all_loaded(MPI_COMM_WORLD, rank, ranks, differs_from_rank_0(MPI_COMM_WORLD, rank, job.header),
                  /*name_ranks=*/false)) {
    MPI_Finalize();
    return 1;
  }
  options.run.threads = args.threads;
  options.run.checkpoint = args.checkpoint;
  options.run.quiet = args.quiet;
  options.run.progress_prefix = "lieshape-mpi";
  options.out = args.out;
  options.blocks_per_rank = blocks_per_rank;
  const int status = mpi::run_mpi_distances(MPI_COMM_WORLD, job, range, options);
  MPI_Finalize();
  return status;
}
