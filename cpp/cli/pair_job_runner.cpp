#include "cli/pair_job_runner.hpp"

#include <algorithm>
#include <cstdio>
#include <memory>

#include "cli/checkpoint_folder.hpp"
#include "cli/progress_printer.hpp"
#include "core/error.hpp"

namespace lieshape::cli {

std::string pair_failure(const DistancesJob& job, int i, int j, const std::string& what) {
  const analysis::PairIndex index(job.size());
  return "pair " + std::to_string(index.index_of(i, j)) + " (" + job.names[static_cast<std::size_t>(i)] + ", " +
         job.names[static_cast<std::size_t>(j)] + "): " + what;
}

analysis::PairDistance named_pair_distance(const DistancesJob& job) {
  return [&job](int i, int j) {
    try {
      return (*job.pairs)(i, j);
    } catch (const std::exception& e) {
      throw Error(pair_failure(job, i, j, e.what()));
    }
  };
}

std::vector<batch::PairRange> checkpoint_blocks(const DistancesJob& job, const std::vector<batch::PairRange>& todo,
                                                batch::PairRange range) {
  const analysis::PairIndex index(job.size());
  const auto cost = job.cost();
  const std::uint64_t total = batch::range_cost(index, range, cost);
  const std::uint64_t target = std::max<std::uint64_t>(1, total / 256);
  return batch::split_into_blocks(index, todo, target, 1, cost);
}

batch::PairStore run_pair_range(const DistancesJob& job, batch::PairRange range, const PairRunOptions& options) {
  batch::PairStore store(job.header, range);
  std::unique_ptr<CheckpointFolder> folder;
  std::size_t resumed_files = 0;
  if (!options.checkpoint.empty()) {
    folder = std::make_unique<CheckpointFolder>(options.checkpoint, job.header);
    resumed_files = folder->load_into(store, [&](const std::string& w) {
      if (!options.quiet) std::fprintf(stderr, "%s: warning: %s\n", options.progress_prefix.c_str(), w.c_str());
    });
  }
  ProgressPrinter progress(options.progress_prefix, options.quiet, range.size(), store.present());
  if (resumed_files > 0)
    progress.note("resuming from " + options.checkpoint + ": " + std::to_string(store.present()) + " of " +
                  std::to_string(range.size()) + " pairs done in " + std::to_string(resumed_files) + " block files");

  const std::vector<batch::PairRange> todo = store.missing();
  const std::vector<batch::PairRange> blocks = folder ? checkpoint_blocks(job, todo, range) : todo;
  const analysis::PairDistance pair = named_pair_distance(job);
  // One run over each range still to do, so that no worker waits at a block's end; the blocks of
  // that range (in pair order) are saved as their last pair finishes. pair_done and progress are
  // called under one lock.
  std::size_t done_before_range = 0, next_block = 0;
  std::vector<std::vector<double>> values(blocks.size());
  std::vector<std::size_t> finished(blocks.size(), 0);
  for (const batch::PairRange& r : todo) {
    analysis::DistanceMatrixOptions matrix;
    matrix.threads = options.threads;
    matrix.progress = [&](std::size_t done, std::size_t) { progress(done_before_range + done); };
    const std::size_t first_block = next_block;
    while (next_block < blocks.size() && blocks[next_block].first < r.end) ++next_block;
    matrix.pair_done = [&](std::size_t p, double d) {
      const auto b = static_cast<std::size_t>(
          std::upper_bound(blocks.begin() + static_cast<std::ptrdiff_t>(first_block),
                           blocks.begin() + static_cast<std::ptrdiff_t>(next_block), p,
                           [](std::size_t x, const batch::PairRange& block) { return x < block.first; }) -
          blocks.begin() - 1);
      std::vector<double>& v = values[b];
      if (v.empty()) v.assign(blocks[b].size(), 0.0);
      v[p - blocks[b].first] = d;
      if (++finished[b] < blocks[b].size()) return;
      store.put(blocks[b], v, "this run");
      if (folder) folder->save(blocks[b], v);
      std::vector<double>().swap(v);
    };
    analysis::pair_distances(job.size(), pair, r.first, r.end, matrix);
    done_before_range += r.size();
  }
  return store;
}

}  // namespace lieshape::cli
