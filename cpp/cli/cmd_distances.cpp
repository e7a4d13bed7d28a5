// `lieshape distances --manifest FILE.tsv --method dp|logsig [--preset thesis|default] ... --out D.csv`:
// the distance matrix of a set of motion-capture clips (study/motion_study.hpp), written in the
// named CSV format of ../shared/reference/thesis/*.csv (analysis/distance_csv.hpp).
// `--shard I/N` computes only a cost-balanced share of the pairs and writes a part file instead
// (batch/part_file.hpp; `lieshape merge` joins the parts); `--checkpoint DIR` makes the run
// resumable (cli/checkpoint_folder.hpp). The output is written atomically: never a partial file.
#include <algorithm>
#include <cstdio>
#include <memory>

#include "analysis/distance_csv.hpp"
#include "cli/command_registry.hpp"
#include "cli/distances_job.hpp"
#include "cli/pair_job_runner.hpp"

namespace {

using namespace lieshape;

const cli::RegisterCommand reg([](CLI::App& app) {
  auto args = std::make_shared<cli::DistancesArgs>();
  CLI::App* cmd = app.add_subcommand("distances", "distance matrix of the motions of a manifest (chapter 5)");
  cli::add_distances_options(*cmd, *args);
  cmd->callback([args, cmd] {
    const batch::ShardSpec shard = args->shard.empty() ? batch::ShardSpec{0, 0} : batch::parse_shard(args->shard);
    const cli::DistancesJob job = cli::load_distances_job(*cmd, *args, args->quiet ? "" : "lieshape distances");
    const batch::PairRange range = cli::job_range(job, *args);
    if (shard.count > 0 && !args->quiet) {
      const analysis::PairIndex index(job.size());
      const double share = static_cast<double>(batch::range_cost(index, range, job.cost())) /
                           static_cast<double>(std::max<std::uint64_t>(1, batch::range_cost(index, {0, index.pairs()}, job.cost())));
      std::fprintf(stderr, "lieshape distances: shard %d/%d: %s, %zu of %zu pairs, %.4f%% of the estimated cost\n",
                   shard.index, shard.count, batch::describe_range(index, range, job.names).c_str(), range.size(),
                   index.pairs(), 100.0 * share);
    }
    cli::PairRunOptions run;
    run.threads = args->threads;
    run.checkpoint = args->checkpoint;
    run.quiet = args->quiet;
    const batch::PairStore store = cli::run_pair_range(job, range, run);
    if (shard.count > 0)
      cli::write_file_atomic(args->out, batch::write_part(store.as_part(shard)));
    else
      cli::write_file_atomic(args->out, analysis::write_distance_csv(store.matrix()));
  });
});

}  // namespace
