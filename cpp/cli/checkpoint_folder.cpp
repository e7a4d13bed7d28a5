#include "cli/checkpoint_folder.hpp"

#include <algorithm>
#include <filesystem>
#include <functional>

#include "cli/file_io.hpp"
#include "core/error.hpp"
#include "core/user_text.hpp"

namespace lieshape::cli {

namespace fs = std::filesystem;

namespace {
// `path` absolute, links followed where it exists, without "." or ".." or a trailing "/".
fs::path resolved(const std::string& path) {
  std::error_code ec;
  fs::path p = fs::weakly_canonical(fs::absolute(path, ec), ec);
  if (ec) p = fs::absolute(path, ec).lexically_normal();
  if (p.filename().empty() && p.has_parent_path()) p = p.parent_path();
  return p;
}

// True when `inner` is `outer` or lies inside it.
bool within(const fs::path& inner, const fs::path& outer) {
  auto i = inner.begin();
  for (auto o = outer.begin(); o != outer.end(); ++o, ++i)
    if (i == inner.end() || *i != *o) return false;
  return true;
}
}  // namespace

void check_output_outside(const std::string& out, const std::string& dir) {
  if (out == "-" || out.empty() || dir.empty()) return;
  const fs::path o = resolved(out), d = resolved(dir);
  const std::string given = "--out " + quote(out, 200) + " ";
  const std::string folder = "--checkpoint folder " + quote(dir, 200);
  if (o == d)
    throw InvalidArgument(given + "is the " + folder +
                          " (the run would compute every pair and then fail to write it): give the output a file "
                          "name outside the folder");
  if (within(o, d))
    throw InvalidArgument(given + "is inside the " + folder +
                          ", which holds the run's job.part and finished blocks (the output could replace one of "
                          "them): write the output outside the folder");
  if (within(d, o))
    throw InvalidArgument("the " + folder + " is inside --out " + quote(out, 200) +
                          " (a file name): give the checkpoint folder another place");
}

CheckpointFolder::CheckpointFolder(std::string dir, const batch::JobHeader& header)
    : dir_(std::move(dir)), header_(header) {
  std::error_code ec;
  fs::create_directories(dir_, ec);
  if (ec || !fs::is_directory(dir_))
    throw Error("--checkpoint '" + dir_ + "': cannot create the folder" + (ec ? ": " + ec.message() : std::string()));
  const std::string job_file = (fs::path(dir_) / "job.part").string();
  batch::Part job;
  job.header = header;
  // Created exclusively: of two runs starting on one new folder at once, one records its job and
  // the other finds it below (and is refused if it is another job) instead of both accepting it.
  if (!fs::exists(job_file) && create_file_exclusive(job_file, batch::write_part(job))) return;
  batch::Part stored;
  try {
    stored = batch::parse_part(read_file(job_file, FileRole::OwnState), job_file);
  } catch (const Error& e) {
    // The blocks carry the job in their own headers (checked against this run's when loaded),
    // so only job.part needs to go: deleting the folder would throw away every finished block.
    throw Error("--checkpoint '" + dir_ + "': its job.part is damaged (" + e.what() + "); delete " + job_file +
                " (the finished blocks are kept: each is checked against this run's job when loaded)");
  }
  try {
    batch::check_same_job(header, stored.header, job_file, "this run");
  } catch (const Error& e) {
    throw Error("--checkpoint '" + dir_ + "' holds the results of another job: " + e.what() +
                ". Use another folder, or delete this one to start afresh.");
  }
}

std::size_t CheckpointFolder::load_into(batch::PairStore& store,
                                        const std::function<void(const std::string&)>& warn) const {
  std::vector<std::string> files;
  for (const fs::directory_entry& e : fs::directory_iterator(dir_)) {
    const std::string name = e.path().filename().string();
    if (e.is_regular_file() && name.rfind("pairs-", 0) == 0 && e.path().extension() == ".part")
      files.push_back(e.path().string());
  }
  std::sort(files.begin(), files.end());
  std::size_t used = 0;
  for (const std::string& file : files) {
    batch::Part part;
    try {
      part = batch::parse_part(read_file(file, FileRole::OwnState), file);
    } catch (const Error& e) {
      if (warn) warn(std::string("ignoring a damaged checkpoint file (its pairs are computed again): ") + e.what());
      continue;
    }
    if (part.range.end <= store.range().first || part.range.first >= store.range().end) continue;
    store.add(part, file, /*allow_same_overlap=*/true);
    ++used;
  }
  return used;
}

void CheckpointFolder::save(const batch::PairRange& range, const std::vector<double>& values) const {
  batch::Part block;
  block.header = header_;
  block.range = range;
  block.values = values;
  const std::string file = (fs::path(dir_) / ("pairs-" + std::to_string(block.range.first) + "-" +
                                              std::to_string(block.range.end) + ".part"))
                               .string();
  write_file_atomic(file, batch::write_part(block));
}

}  // namespace lieshape::cli
