// `lieshape merge PART... --out D.csv`: joins the part files of a sharded `distances` run
// (batch/part_file.hpp) into the D.csv the unsharded run writes, byte for byte. The parts must
// come from the same job (inputs, options and clips), must not overlap and must cover every pair.
#include <map>
#include <memory>
#include <set>

#include "analysis/distance_csv.hpp"
#include "batch/pair_store.hpp"
#include "cli/command_registry.hpp"
#include "cli/file_io.hpp"
#include "core/error.hpp"

namespace {

using namespace lieshape;

struct MergeArgs {
  std::vector<std::string> parts;
  std::string out = "-";
};

// "shards 2/4 and 4/4 are missing" when the parts are shards of one split, else "".
std::string missing_shards(const std::vector<batch::Part>& parts) {
  std::set<int> counts, seen;
  for (const batch::Part& p : parts) {
    counts.insert(p.shard.count);
    seen.insert(p.shard.index);
  }
  if (counts.size() != 1 || *counts.begin() == 0) return "";
  const int n = *counts.begin();
  std::string list;
  int missing = 0;
  for (int k = 1; k <= n; ++k)
    if (!seen.count(k)) {
      list += (missing ? ", " : "") + std::to_string(k) + "/" + std::to_string(n);
      ++missing;
    }
  if (!missing) return "";
  return (missing == 1 ? "shard " + list + " is missing: " : "shards " + list + " are missing: ");
}

const cli::RegisterCommand reg([](CLI::App& app) {
  auto args = std::make_shared<MergeArgs>();
  CLI::App* cmd = app.add_subcommand("merge", "join the part files of `distances --shard I/N` runs into D.csv");
  cmd->add_option("parts", args->parts, "part files (any order)")->required();
  cmd->add_option("--out", args->out, "output CSV ('-' = stdout)")->capture_default_str();
  cmd->callback([args] {
    cli::check_output_path(args->out);
    std::vector<batch::Part> parts;
    std::map<std::pair<int, int>, std::string> shard_files;
    for (const std::string& file : args->parts) {
      parts.push_back(batch::parse_part(cli::read_file(file), file));
      // Another job's part is named as such first, even when its shard index collides.
      if (parts.size() > 1) batch::check_same_job(parts.front().header, parts.back().header, file, args->parts.front());
      const batch::ShardSpec s = parts.back().shard;
      if (s.count > 0) {
        const auto [it, fresh] = shard_files.emplace(std::make_pair(s.index, s.count), file);
        if (!fresh)
          throw InvalidArgument(file + ": shard " + std::to_string(s.index) + "/" + std::to_string(s.count) +
                                " is given twice (also " + it->second + ")");
      }
    }
    const analysis::PairIndex index(static_cast<int>(parts.front().header.names.size()));
    batch::PairStore store(parts.front().header, {0, index.pairs()});
    for (std::size_t k = 0; k < parts.size(); ++k) store.add(parts[k], args->parts[k]);
    if (!store.complete()) {
      try {
        store.values();
      } catch (const Error& e) {
        throw InvalidArgument("the parts do not cover the job: " + missing_shards(parts) + e.what());
      }
    }
    cli::write_file_atomic(args->out, analysis::write_distance_csv(store.matrix()));
  });
});

}  // namespace
