// The only place the CLI opens a file for reading: parsers take the text (io/text_lines.hpp
// checks it); here a path that is a folder, missing, unreadable or larger than the limit is
// refused with a message naming it.
#include "cli/file_io.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <mutex>
#include <random>
#include <system_error>
#include <thread>
#include <vector>

#include "core/error.hpp"
#include "core/user_text.hpp"
#include "mocap/text_tokens.hpp"

namespace lieshape::cli {

namespace {
// Every file this process has read, so that no output overwrites one of its inputs (a manifest,
// a clip or a map given as --out by mistake).
std::mutex inputs_mutex;
std::vector<std::string> inputs_read;

void note_input(const std::string& path) {
  const std::lock_guard<std::mutex> lock(inputs_mutex);
  inputs_read.push_back(path);
}

// `contents` into the new file `temp` (beside `path`, named in errors); removed again on failure.
void write_temporary(const std::string& temp, const std::string& path, const std::string& contents) {
  std::ofstream out(temp, std::ios::binary);
  if (!out) throw Error("cannot open '" + temp + "' for writing (next to '" + path + "')");
  out << contents;
  out.flush();
  if (!out) {
    out.close();
    std::remove(temp.c_str());
    throw Error("error while writing '" + temp + "' (disk full?)");
  }
}

}  // namespace

// Throws when `path` is (the same file as) an input read so far.
void refuse_input_as_output(const std::string& path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (!fs::is_regular_file(fs::status(path, ec))) return;  // new files, devices, FIFOs
  const std::lock_guard<std::mutex> lock(inputs_mutex);
  for (const std::string& input : inputs_read)
    if (fs::equivalent(path, input, ec) && !ec)
      throw InvalidArgument(escape(path, 200) + " is one of the inputs (" + escape(input, 200) +
                            "): writing the output there would overwrite it; give another file name");
}

std::string read_file(const std::string& path, FileRole role) {
  namespace fs = std::filesystem;
  constexpr std::uintmax_t kMaxBytes = std::uintmax_t(1) << 30;  // 1 GiB: no input is that large
  // An empty name (an unset shell variable) said ": cannot open the file (it does not exist)".
  if (path.empty()) throw InvalidArgument("an input file name is empty (an unset shell variable?)");
  const std::string name = escape(path, 200);
  std::error_code ec;
  const fs::file_status status = fs::status(path, ec);
  if (ec || !fs::exists(status)) throw Error(name + ": cannot open the file (it does not exist)");
  if (fs::is_directory(status))
    throw Error(name + ": is a folder (expected a file)");
  std::uintmax_t size = 0;
  if (fs::is_regular_file(status)) {
    size = fs::file_size(path, ec);
    if (!ec && size > kMaxBytes)
      throw ResourceLimit(name + ": the file has " + std::to_string(size) +
                          " bytes (the limit is 1 GiB; is this the right file?)");
    if (ec) size = 0;
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(name + ": cannot open the file for reading (check its permissions)");
  // In blocks, so that a device or pipe without end (/dev/zero) stops at the limit.
  std::string text;
  text.reserve(static_cast<std::size_t>(size));
  std::vector<char> block(std::size_t(1) << 20);
  while (in) {
    in.read(block.data(), static_cast<std::streamsize>(block.size()));
    // Checked before appending: a string grown past 1 GiB would double its capacity to 2 GiB.
    if (text.size() + static_cast<std::size_t>(in.gcount()) > kMaxBytes)
      throw ResourceLimit(name + ": more than " + std::to_string(kMaxBytes) +
                          " bytes were read from it (the limit is 1 GiB; is this the right file?)");
    text.append(block.data(), static_cast<std::size_t>(in.gcount()));
  }
  if (in.bad()) throw Error(name + ": error while reading the file");
  if (role == FileRole::Input && fs::is_regular_file(status)) note_input(path);
  return text;
}

void write_file(const std::string& path, const std::string& contents) {
  // Flushed before the check: a short text sits in the stream's buffer, and a full disk or
  // /dev/full refuses it only when it is written out (before, at the stream's end, unseen: exit 0).
  if (path == "-") {
    std::cout << contents;
    std::cout.flush();
    if (!std::cout) throw Error("error while writing to the standard output (disk full, or a closed pipe?)");
    return;
  }
  refuse_input_as_output(path);
  std::ofstream out(path, std::ios::binary);
  if (!out) throw Error("cannot open '" + path + "' for writing");
  out << contents;
  out.flush();
  if (!out) throw Error("error while writing '" + path + "' (disk full?)");
}

void check_output_path(const std::string& path, const std::string& option) {
  namespace fs = std::filesystem;
  if (path == "-") return;
  if (path.empty()) throw InvalidArgument(option + " is empty: give a file name ('-' = stdout)");
  const std::string name = escape(path, 200);
  std::error_code ec;
  const fs::file_status status = fs::status(path, ec);  // follows symbolic links
  if (fs::is_directory(status)) throw InvalidArgument(option + " " + name + " is a folder (expected a file name)");
  if (fs::exists(status) && !fs::is_regular_file(status)) {
    // A device, FIFO or socket (/dev/null, /dev/stdout, a pipe) is written to directly.
    if (::access(path.c_str(), W_OK) != 0) throw InvalidArgument(option + " " + name + ": cannot write to it (permissions)");
    return;
  }
  fs::path parent = fs::path(path).parent_path();
  if (parent.empty()) parent = ".";
  const fs::file_status dir = fs::status(parent, ec);
  if (!fs::is_directory(dir))
    throw InvalidArgument(option + " " + name + ": the folder " + escape(parent.string(), 200) + " does not exist");
  if (::access(parent.c_str(), W_OK) != 0)
    throw InvalidArgument(option + " " + name + ": cannot create files in the folder " + escape(parent.string(), 200) +
                          " (permissions)");
}

void check_output_folder(const std::string& path, const std::string& option) {
  namespace fs = std::filesystem;
  if (path.empty()) throw InvalidArgument(option + " is empty: give a folder (an unset shell variable?)");
  const std::string name = escape(path, 200);
  std::error_code ec;
  if (fs::exists(fs::status(path, ec))) {
    if (!fs::is_directory(fs::status(path, ec))) throw InvalidArgument(option + " " + name + " is a file (expected a folder)");
    if (::access(path.c_str(), W_OK) != 0) throw InvalidArgument(option + " " + name + ": cannot create files in it (permissions)");
    return;
  }
  // A new folder: the nearest folder above it that exists is where it is created.
  fs::path above = fs::path(path).parent_path();
  while (!above.empty() && !fs::exists(fs::status(above, ec))) above = above.parent_path();
  if (above.empty()) above = ".";
  if (!fs::is_directory(fs::status(above, ec)))
    throw InvalidArgument(option + " " + name + ": " + escape(above.string(), 200) + " is a file, not a folder");
  if (::access(above.c_str(), W_OK) != 0)
    throw InvalidArgument(option + " " + name + ": cannot create a folder in " + escape(above.string(), 200) + " (permissions)");
}

void write_file_atomic(const std::string& path_given, const std::string& contents) {
  namespace fs = std::filesystem;
  if (path_given == "-") {
    write_file(path_given, contents);
    return;
  }
  // A symbolic link is followed: its target gets the text and the link stays. A device, FIFO or
  // socket (/dev/null, a pipe) cannot be replaced by renaming; it is written to directly.
  std::error_code ec;
  fs::path link = path_given;
  for (int hops = 0; hops < 40 && fs::is_symlink(fs::symlink_status(link, ec)); ++hops) {  // a dangling link too
    const fs::path target = fs::read_symlink(link, ec);
    if (ec) break;
    link = target.is_absolute() ? target : link.parent_path() / target;
  }
  const std::string path = link.string();
  refuse_input_as_output(path);
  const fs::file_status status = fs::status(path, ec);
  if (fs::exists(status) && !fs::is_regular_file(status) && !fs::is_directory(status)) {
    write_file(path, contents);
    return;
  }
  const std::string temp = temporary_path(path);
  write_temporary(temp, path, contents);
  std::filesystem::rename(temp, path, ec);
  if (ec) {
    std::remove(temp.c_str());
    throw Error("cannot rename '" + temp + "' to '" + path + "': " + ec.message());
  }
}

std::string temporary_path(const std::string& path) {
  char host[256] = {};
  if (::gethostname(host, sizeof host - 1) != 0 || host[0] == '\0') std::strcpy(host, "host");
  std::string name(host);
  for (char& c : name)
    if (c == '/' || static_cast<unsigned char>(c) < 0x20) c = '_';
  // A random suffix per write: one process's threads (and, in case the hostname is not unique,
  // two machines' processes of equal id) never share a temporary file.
  thread_local std::mt19937_64 random(std::random_device{}() ^
                                      (static_cast<std::uint64_t>(::getpid()) << 32) ^
                                      static_cast<std::uint64_t>(std::hash<std::thread::id>{}(std::this_thread::get_id())) ^
                                      static_cast<std::uint64_t>(std::chrono::steady_clock::now().time_since_epoch().count()));
  char suffix[17];
  std::snprintf(suffix, sizeof suffix, "%016llx", static_cast<unsigned long long>(random()));
  return path + ".tmp." + name.substr(0, 64) + "." + std::to_string(static_cast<long>(::getpid())) + "." + suffix;
}

bool create_file_exclusive(const std::string& path, const std::string& contents) {
  refuse_input_as_output(path);
  const std::string temp = temporary_path(path);
  write_temporary(temp, path, contents);
  const int linked = ::link(temp.c_str(), path.c_str());
  const int error = linked == 0 ? 0 : errno;
  std::remove(temp.c_str());
  if (linked == 0) return true;
  if (error == EEXIST) return false;
  if (error != EPERM && error != ENOTSUP && error != EOPNOTSUPP && error != ENOSYS && error != EXDEV)
    throw Error("cannot create '" + path + "': " + std::strerror(error));
  // No hard links here (some FUSE and SMB mounts): O_EXCL still lets one creator only.
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_EXCL, 0666);
  if (fd < 0) {
    if (errno == EEXIST) return false;
    throw Error("cannot create '" + path + "': " + std::strerror(errno));
  }
  std::size_t written = 0;
  while (written < contents.size()) {
    const ssize_t n = ::write(fd, contents.data() + written, contents.size() - written);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      ::close(fd);
      std::remove(path.c_str());
      throw Error("error while writing '" + path + "' (disk full?)");
    }
    written += static_cast<std::size_t>(n);
  }
  if (::close(fd) != 0) throw Error("error while writing '" + path + "' (disk full?)");
  return true;
}

bool has_extension(const std::string& path, const std::string& ext) {
  return mocap::text::lower(std::filesystem::path(path).extension().string()) == mocap::text::lower(ext);
}

}  // namespace lieshape::cli
