// cli/checkpoint_folder and cli/file_io in-process (lieshape_cli_support): two runs of different
// jobs creating one new checkpoint folder at the same moment, one of them gets it and the
// other is refused, never both (job.part is created exclusively); temporary files have names
// of their own per write, so the threads of one process (or processes of equal id on two
// machines sharing a folder) never write one temporary file.
#include <gtest/gtest.h>
#include <unistd.h>

#include <atomic>
#include <filesystem>
#include <set>
#include <string>
#include <thread>

#include "batch/part_file.hpp"
#include "batch/sha256.hpp"
#include "cli/checkpoint_folder.hpp"
#include "cli/file_io.hpp"
#include "core/error.hpp"
#include "file_text.hpp"

namespace fs = std::filesystem;
using namespace lieshape;

namespace {

fs::path temp_dir(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("lieshape_test_checkpoint_folder_" + std::to_string(::getpid())) / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

batch::JobHeader job(const std::string& options) {
  batch::JobHeader h;
  h.inputs_sha256 = batch::sha256_hex("inputs");
  h.options = options;
  h.names = {"a.amc", "b.amc", "c.amc"};
  batch::finish_job_header(h);
  return h;
}

}  // namespace

TEST(CheckpointFolder, OfTwoJobsCreatingOneFolderAtOnceExactlyOneGetsIt) {
  const fs::path base = temp_dir("race");
  const batch::JobHeader jobs[2] = {job("--method=dp"), job("--depth=4 --method=dp")};
  int both = 0, neither = 0;
  for (int attempt = 0; attempt < 300; ++attempt) {
    const std::string dir = (base / std::to_string(attempt)).string();
    std::atomic<int> ready{0};
    bool accepted[2] = {false, false};
    std::string refused[2];
    std::thread runs[2];
    for (int k = 0; k < 2; ++k)
      runs[k] = std::thread([&, k] {
        ready.fetch_add(1);
        while (ready.load() < 2) {
        }
        try {
          cli::CheckpointFolder folder(dir, jobs[k]);
          accepted[k] = true;
        } catch (const Error& e) {
          refused[k] = e.what();
        }
      });
    for (std::thread& t : runs) t.join();
    both += accepted[0] && accepted[1];
    neither += !accepted[0] && !accepted[1];
    if (accepted[0] == accepted[1]) continue;
    const int winner = accepted[0] ? 0 : 1;
    // The loser was told why; the folder records the winner's job, whole.
    EXPECT_NE(refused[1 - winner].find("holds the results of another job"), std::string::npos) << refused[1 - winner];
    const batch::Part stored = batch::parse_part(testutil::slurp(dir + "/job.part"), dir + "/job.part");
    EXPECT_EQ(stored.header.job, jobs[winner].job) << "attempt " << attempt;
    for (const fs::directory_entry& e : fs::directory_iterator(dir))
      EXPECT_EQ(e.path().filename(), "job.part") << "a temporary file was left";
  }
  EXPECT_EQ(both, 0) << "both jobs accepted one folder";
  EXPECT_EQ(neither, 0) << "neither job got the folder";
  fs::remove_all(base);
}

#ifndef LIESHAPE_TEST_BEFORE_EXCLUSIVE
TEST(CheckpointFolder, CreateFileExclusiveNeverReplacesAFile) {
  const fs::path dir = temp_dir("exclusive");
  const std::string file = (dir / "job.part").string();
  EXPECT_TRUE(cli::create_file_exclusive(file, "first\n"));
  EXPECT_FALSE(cli::create_file_exclusive(file, "second\n"));
  EXPECT_EQ(testutil::slurp(file), "first\n");
  std::size_t files = 0;
  for (const fs::directory_entry& e : fs::directory_iterator(dir)) files += e.is_regular_file();
  EXPECT_EQ(files, 1u) << "its temporary file is removed";
  // Every write has a temporary name of its own, beside the file, with the host and process.
  char host[256] = {};
  ::gethostname(host, sizeof host - 1);
  std::set<std::string> names;
  for (int k = 0; k < 100; ++k) names.insert(cli::temporary_path(file));
  EXPECT_EQ(names.size(), 100u);
  const std::string name = *names.begin();
  EXPECT_EQ(name.rfind(file + ".tmp." + std::string(host) + "." + std::to_string(::getpid()) + ".", 0), 0u) << name;
  EXPECT_NE(fs::path(name).extension(), ".part") << "a checkpoint folder must not take it for a block";
  fs::remove_all(dir);
}
#endif
