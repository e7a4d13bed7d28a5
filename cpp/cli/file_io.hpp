#pragma once
/// \file file_io.hpp
/// Whole-file reading and writing for the CLI front ends (lieshape, lieshape-mpi).
#include <string>

namespace lieshape::cli {

/// What a file read is to the run: an input (never overwritten by an output: write_file refuses
/// it), or the run's own state that it rewrites (a checkpoint folder's parts).
enum class FileRole { Input, OwnState };

/// Reads a whole file; throws lieshape::Error naming the path if it cannot be read.
std::string read_file(const std::string& path, FileRole role = FileRole::Input);
/// Writes a whole file (or stdout for "-"); throws lieshape::Error naming the path on failure, and
/// InvalidArgument when the path is a file this process has read (an input: never overwritten).
void write_file(const std::string& path, const std::string& contents);
/// Checks, before any work, that `path` (the value of `option`) can be written: not empty, not a
/// folder, in an existing folder where files can be created (or an existing device, FIFO or socket
/// that can be written, or "-"). Throws InvalidArgument naming the option, the path and why.
void check_output_path(const std::string& path, const std::string& option = "--out");
/// Writes `path` so that it either has all of `contents` or is left as it was: the text goes to
/// a temporary file beside it, which is then renamed over `path` ("-" = stdout). A process killed
/// midway never leaves a partial file under `path`. A symbolic link is followed (its target is
/// written, the link stays); a device, FIFO or socket (/dev/null, a pipe) is written directly. An
/// input of this process is refused as write_file refuses it.
void write_file_atomic(const std::string& path, const std::string& contents);
/// True when `path` ends with `ext` (case-insensitive, e.g. ".bvh").
bool has_extension(const std::string& path, const std::string& ext);

}  // namespace lieshape::cli
