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
/// What write_file checks first, for checking every output before the work: throws InvalidArgument
/// when `path` is (the same file as) an input this process has read so far.
void refuse_input_as_output(const std::string& path);
/// Checks, before any work, that `path` (the value of `option`) can be written: not empty, not a
/// folder, in an existing folder where files can be created (or an existing device, FIFO or socket
/// that can be written, or "-"). Throws InvalidArgument naming the option, the path and why.
void check_output_path(const std::string& path, const std::string& option = "--out");
/// check_output_path for an output folder (created by the command if new): not empty, not an
/// existing file, and the nearest existing folder at or above it can be written to.
void check_output_folder(const std::string& path, const std::string& option);
/// Writes `path` so that it either has all of `contents` or is left as it was: the text goes to
/// a temporary file beside it, which is then renamed over `path` ("-" = stdout). A process killed
/// midway never leaves a partial file under `path`. A symbolic link is followed (its target is
/// written, the link stays); a device, FIFO or socket (/dev/null, a pipe) is written directly. An
/// input of this process is refused as write_file refuses it.
void write_file_atomic(const std::string& path, const std::string& contents);
/// Creates `path` holding all of `contents` unless a file of that name exists: the text goes to a
/// temporary file beside it, which is then hard-linked to `path` (link() does not replace an
/// existing name, and is atomic on local and NFS file systems). Of several processes creating
/// `path` at once exactly one succeeds, and the others find the whole file. Returns false when
/// `path` existed. Where the file system has no hard links, `path` is created with O_EXCL and
/// written (one creator still wins, but another may see it before it is complete). Throws
/// lieshape::Error naming the path on failure, InvalidArgument for an input (as write_file).
bool create_file_exclusive(const std::string& path, const std::string& contents);
/// The name of a temporary file beside `path` for one write: `path`.tmp.<host>.<pid>.<random>.
/// Not the process id alone: processes on several machines (containers, where it is often 1)
/// can write one shared folder, and one process's threads share it.
std::string temporary_path(const std::string& path);
/// True when `path` ends with `ext` (case-insensitive, e.g. ".bvh").
bool has_extension(const std::string& path, const std::string& ext);

}  // namespace lieshape::cli
