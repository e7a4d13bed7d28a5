#pragma once
/// \file part_file.hpp
/// Part files: the distances of a contiguous range of a job's pairs, with what is needed to
/// check that parts belong together. Written by `lieshape distances --shard I/N`, by checkpoints
/// and by lieshape-mpi; read by `lieshape merge`. Text, one record per line:
///
///     lieshape-pairs 2
///     job <sha256 of the three lines below and the names>
///     inputs <sha256 over the manifest and every clip's files and range>
///     options <the job's options, one line>
///     objects <n>
///     name <name of object 0>          (n lines, in matrix order)
///     range <first> <end>              (pair numbers, analysis/pair_index.hpp; end exclusive)
///     shard <I> <N>                    (0 0 when the part is not a shard)
///     pair <i> <j> <distance>          (end - first lines, in pair order; %.17g, exact on reading)
///     end <end - first> <sha256>       (sha256 of every byte above this line; a truncated file
///                                       has no such line, an edited one another checksum)
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "analysis/distance_csv.hpp"
#include "batch/pair_partition.hpp"

namespace lieshape::batch {

/// What makes two parts parts of the same job.
struct JobHeader {
  std::string inputs_sha256;
  std::string options;
  std::vector<std::string> names;
  /// sha256 of the fields above (job_hash()).
  std::string job;
};

/// Fills header.job from the other fields. Throws InvalidArgument for an option text or a name
/// with a line break, or an empty name.
void finish_job_header(JobHeader& header);

struct Part {
  JobHeader header;
  PairRange range;
  ShardSpec shard{0, 0};  ///< {0, 0}: not a shard
  std::vector<double> values;  ///< values[p - range.first]
};

/// The text of a part. Throws InvalidArgument if values.size() != range.size() or the range does
/// not fit the names.
std::string write_part(const Part& part);

/// Parses a part; `file` names it in errors. Throws ParseError(file, line, field, ...) for any
/// deviation from the format above, a pair line whose (i, j) is not the pair its position means,
/// a distance that is not a finite number >= 0, a job line that does not match the header, a
/// missing `end` line ("truncated"), an `end` checksum that does not match, or format 1 (older
/// lieshape, no checksum).
Part parse_part(std::string_view text, const std::string& file);

/// Throws InvalidArgument naming `file` and the first difference (inputs, options or names)
/// unless `header` is the job `expected` describes.
void check_same_job(const JobHeader& expected, const JobHeader& header, const std::string& file,
                    const std::string& expected_from);

}  // namespace lieshape::batch
