// Sharded, merged, checkpointed and MPI runs of `distances` end to end on the thesis's CMU
// windows (../shared/data/cmu/thesis_motions.tsv): every route writes the bytes of the plain
// single-process run; missing, foreign and overlapping parts are clear errors; a run killed
// midway resumes from its checkpoint without recomputing finished blocks; a failing pair names
// the rank and the pair and leaves no output file.
#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <thread>

#include "align/multires_dp.hpp"
#include "align/resolution_policy.hpp"
#include "batch/pair_cost.hpp"
#include "batch/pair_partition.hpp"
#include "study/motion_study.hpp"
#include "file_text.hpp"
#include "cli_runner.hpp"
#include "test_support.hpp"

extern char** environ;

namespace fs = std::filesystem;
using lieshape::testutil::run_cli;

namespace {

// kSmall clips for shards and checkpoints, kAll (the thesis's 35 windows) for the MPI bytes.
#ifdef LIESHAPE_UNDER_SANITIZER
constexpr int kSmall = 6, kMedium = 10, kAll = 12;
#else
constexpr int kSmall = 12, kMedium = 20, kAll = 35;
#endif

std::string temp_dir(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("lieshape_test_batch_cli_" + std::to_string(::getpid())) / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir.string();
}

using lieshape::testutil::slurp;

// The first `rows` clips of the thesis manifest, with absolute paths, in `dir`.
std::string manifest_of(const std::string& thesis, int rows, const std::string& dir, int last_end = 0) {
  std::ifstream in(thesis);
  std::string line, out;
  std::getline(in, line);
  out = line + "\n";
  const std::string folder = fs::path(thesis).parent_path().string() + "/";
  for (int k = 0; k < rows && std::getline(in, line); ++k) {
    std::vector<std::string> f;
    std::stringstream ss(line);
    for (std::string x; std::getline(ss, x, '\t');) f.push_back(x);
    if (last_end > 0 && k == rows - 1) f[4] = std::to_string(std::stoi(f[3]) + last_end);
    out += f[0] + "\t" + folder + f[1] + "\t" + folder + f[2] + "\t" + f[3] + "\t" + f[4] + "\n";
  }
  const std::string path = dir + "/clips.tsv";
  std::ofstream(path) << out;
  return path;
}

#define REQUIRE_CLI() \
  if (!fs::exists(LIESHAPE_CLI_PATH)) GTEST_SKIP() << "CLI not built: " << LIESHAPE_CLI_PATH

std::string mpirun_prefix(int ranks) {
#ifdef LIESHAPE_UNDER_SANITIZER
  // OpenMPI's own allocations at exit are reported by LeakSanitizer; they are not ours.
  std::string cmd = "ASAN_OPTIONS=detect_leaks=0 mpirun -x ASAN_OPTIONS --oversubscribe -np " + std::to_string(ranks) + " ";
#else
  std::string cmd = "mpirun --oversubscribe -np " + std::to_string(ranks) + " ";
#endif
  if (::geteuid() == 0) cmd += "--allow-run-as-root ";
  return cmd + LIESHAPE_MPI_PATH + " ";
}

// Two ranks started in folders of their own (as on two nodes, each reading its local copy of
// the data): the same command line `args` with its relative paths, run in `dir_a` and `dir_b`.
// Bounded by `timeout`, so a rank left waiting fails the test instead of hanging it.
std::string mpirun_two_folders(const std::string& dir_a, const std::string& dir_b, const std::string& args) {
  std::string cmd = "timeout 300 mpirun --oversubscribe ";
  if (::geteuid() == 0) cmd += "--allow-run-as-root ";
#ifdef LIESHAPE_UNDER_SANITIZER
  cmd = "ASAN_OPTIONS=detect_leaks=0 " + cmd + "-x ASAN_OPTIONS ";
#endif
  return cmd + "-np 1 -wdir " + dir_a + " " + LIESHAPE_MPI_PATH + " " + args + " : -np 1 -wdir " + dir_b + " " +
         LIESHAPE_MPI_PATH + " " + args;
}

bool mpi_available() {
  if (fs::exists(LIESHAPE_MPI_PATH) && std::system("command -v mpirun >/dev/null 2>&1") == 0) return true;
  return false;
}

#define REQUIRE_MPI()                                                                                   \
  if (!mpi_available()) {                                                                               \
    if (LIESHAPE_HAVE_MPI) FAIL() << "MPI was found at configure time but lieshape-mpi or mpirun is missing"; \
    GTEST_SKIP() << "MPI not found when configuring (apt-get install libopenmpi-dev openmpi-bin)";    \
  }

}  // namespace

TEST(ShardMergeCli, MergedShardsAreByteIdenticalToTheUnshardedRun) {
  REQUIRE_CLI();
  LIESHAPE_SHARED_FILE(thesis, "data/cmu/thesis_motions.tsv");
  const std::string dir = temp_dir("shards");
  const std::string m = manifest_of(thesis, kSmall, dir);
  const auto r = run_cli("distances --manifest " + m + " --quiet --out " + dir + "/D.csv");
  ASSERT_EQ(r.status, 0) << r.out;
  for (int shards : {1, 3}) {
    std::string parts;
    for (int i = shards; i >= 1; --i) {  // any order
      const std::string part = dir + "/s" + std::to_string(i) + "of" + std::to_string(shards) + ".part";
      const auto s = run_cli("distances --manifest " + m + " --threads 1 --quiet --shard " + std::to_string(i) + "/" +
                             std::to_string(shards) + " --out " + part);
      ASSERT_EQ(s.status, 0) << s.out;
      parts += part + " ";
    }
    const auto merged = run_cli("merge " + parts + "--out " + dir + "/M.csv");
    ASSERT_EQ(merged.status, 0) << merged.out;
    EXPECT_EQ(slurp(dir + "/M.csv"), slurp(dir + "/D.csv")) << shards << " shards";
  }
  // The log-signature method too.
  const auto l = run_cli("distances --manifest " + m + " --method logsig --quiet --out " + dir + "/L.csv");
  ASSERT_EQ(l.status, 0) << l.out;
  std::string parts;
  for (int i = 1; i <= 2; ++i) {
    const std::string part = dir + "/l" + std::to_string(i) + ".part";
    ASSERT_EQ(run_cli("distances --manifest " + m + " --method logsig --quiet --shard " + std::to_string(i) +
                      "/2 --out " + part).status, 0);
    parts += part + " ";
  }
  ASSERT_EQ(run_cli("merge " + parts + "--out " + dir + "/LM.csv").status, 0);
  EXPECT_EQ(slurp(dir + "/LM.csv"), slurp(dir + "/L.csv"));
}

// Shards are balanced by the cost model at the counts the pairs are compared at: each clip's
// effective count under the resolution policy (30 samples per second by default), not its own
// frames. Whole clips of 138 to 496 frames: by their own counts the longer ones would be modelled
// as full-band searches (S^2 / 2) against exact DPs for the shorter, and the split would differ.
TEST(ShardMergeCli, ShardsAreBalancedAtTheComparedSampleCounts) {
  REQUIRE_CLI();
  LIESHAPE_SHARED_FILE(asf16, "data/cmu/subjects/16/16.asf");
  const std::string cmu = std::string(LIESHAPE_SHARED_DIR) + "/data/cmu/subjects/";
  const std::string dir = temp_dir("balance");
  const std::vector<std::string> clips = {"35/35_26", "35/35_22", "02/02_03", "16/16_05",
                                          "16/16_22", "13/13_11", "16/16_15", "16/16_09"};  // by length
  std::string manifest = "label\tamc\tasf\n";
  std::vector<int> own, effective;
  const lieshape::study::StudyOptions o = lieshape::study::preset("default", lieshape::study::Method::Dp);
  for (const std::string& c : clips) {
    const std::string subject = c.substr(0, 2);
    manifest += "x\t" + cmu + c + ".amc\t" + cmu + subject + "/" + subject + ".asf\n";
    int frames = 0;
    std::istringstream in(slurp(cmu + c + ".amc"));
    for (std::string line; std::getline(in, line);) {
      if (!line.empty() && line.back() == '\r') line.pop_back();
      frames += !line.empty() && line.find_first_not_of("0123456789") == std::string::npos;
    }
    own.push_back(frames);
    effective.push_back(lieshape::align::effective_samples({frames, (frames - 1) / 120.0, c}, o.dp.resolution));
  }
  std::ofstream(dir + "/m.tsv") << manifest;
  const lieshape::analysis::PairIndex index(static_cast<int>(clips.size()));
  const auto range_of = [&](const std::vector<int>& samples) {
    return lieshape::batch::shard_range(index, {1, 2}, [&](int i, int j) {
      return lieshape::batch::estimated_pair_cost(o, samples[static_cast<size_t>(i)], samples[static_cast<size_t>(j)]);
    });
  };
  const lieshape::batch::PairRange want = range_of(effective), by_frames = range_of(own);
  ASSERT_NE(want.end, by_frames.end) << "these clips no longer tell the two models apart";
  const auto r = run_cli("distances --manifest " + dir + "/m.tsv --quiet --shard 1/2 --out " + dir + "/a.part");
  ASSERT_EQ(r.status, 0) << r.out;
  std::smatch m;
  const std::string part = slurp(dir + "/a.part");
  ASSERT_TRUE(std::regex_search(part, m, std::regex("\nrange ([0-9]+) ([0-9]+)\n"))) << part.substr(0, 400);
  EXPECT_EQ(std::stoul(m[1]), want.first);
  EXPECT_EQ(std::stoul(m[2]), want.end) << "by frames the shard would end at " << by_frames.end;
}

TEST(ShardMergeCli, MissingForeignAndOverlappingPartsAreClearErrors) {
  REQUIRE_CLI();
  LIESHAPE_SHARED_FILE(thesis, "data/cmu/thesis_motions.tsv");
  const std::string dir = temp_dir("errors");
  const std::string m = manifest_of(thesis, 6, dir);
  const auto shard = [&](const std::string& spec, const std::string& out, const std::string& extra = "") {
    const auto r = run_cli("distances --manifest " + m + " --quiet --shard " + spec + extra + " --out " + dir + "/" + out);
    EXPECT_EQ(r.status, 0) << r.out;
  };
  shard("1/3", "a1.part");
  shard("2/3", "a2.part");
  shard("3/3", "a3.part");
  shard("2/3", "d2.part", " --depth 4");
  // --max-table-mib changes what the multi-resolution DP computes (it coarsens further and
  // narrows its band to stay within the limit): another job.
  shard("2/3", "m2.part", " --max-table-mib 300");
  // A part's job identity names the multi-resolution DP's parameters, so results of another
  // approximation (another build's defaults) are not merged with these.
  EXPECT_NE(slurp(dir + "/a1.part").find(" multires=" + lieshape::align::identity(lieshape::align::MultiresOptions{}) + "\n"),
            std::string::npos);
  const std::string out = dir + "/M.csv";
  auto r = run_cli("merge " + dir + "/a1.part " + dir + "/m2.part " + dir + "/a3.part --out " + dir + "/M2.csv");
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.out.find("m2.part: belongs to another job"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("--max-table-mib=300"), std::string::npos) << r.out;
  EXPECT_FALSE(fs::exists(dir + "/M2.csv"));
  // ... and a checkpoint folder of another limit is not resumed.
  ASSERT_EQ(run_cli("distances --manifest " + m + " --quiet --max-table-mib 300 --checkpoint " + dir + "/ck300 --out " +
                    dir + "/C300.csv").status, 0);
  r = run_cli("distances --manifest " + m + " --quiet --checkpoint " + dir + "/ck300 --out " + dir + "/C.csv");
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.out.find("holds the results of another job"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("--max-table-mib=300"), std::string::npos) << r.out;
  r = run_cli("merge " + dir + "/a1.part " + dir + "/a3.part --out " + out);
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.out.find("shard 2/3 is missing"), std::string::npos) << r.out;
  r = run_cli("merge " + dir + "/a1.part " + dir + "/d2.part " + dir + "/a3.part --out " + out);
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.out.find("d2.part: belongs to another job"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("--depth=4"), std::string::npos) << r.out;
  r = run_cli("merge " + dir + "/a1.part " + dir + "/a2.part " + dir + "/a2.part " + dir + "/a3.part --out " + out);
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.out.find("given twice"), std::string::npos) << r.out;
  // Other clips (a different window of the last clip): foreign inputs.
  const std::string other_dir = temp_dir("errors_other");
  const std::string other = manifest_of(thesis, 6, other_dir, 100);
  ASSERT_EQ(run_cli("distances --manifest " + other + " --quiet --shard 2/3 --out " + dir + "/o2.part").status, 0);
  r = run_cli("merge " + dir + "/a1.part " + dir + "/o2.part " + dir + "/a3.part --out " + out);
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.out.find("its inputs (manifest, clip files or joint map) differ"), std::string::npos) << r.out;
  // ... also when its shard index is one of this job's (not "given twice").
  r = run_cli("merge " + dir + "/a1.part " + dir + "/a2.part " + dir + "/o2.part " + dir + "/a3.part --out " + out);
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.out.find("o2.part: belongs to another job"), std::string::npos) << r.out;
  // An empty --joints list is refused, not taken as "every joint".
  r = run_cli("distances --manifest " + m + " --quiet --joints , --out " + dir + "/J.csv");
  EXPECT_NE(r.status, 0);
  EXPECT_EQ(r.status, 2 << 8);
  EXPECT_NE(r.out.find("--joints: ',' names no joint"), std::string::npos) << r.out;
  // A truncated part, a D.csv given as a part, a bad --shard.
  const std::string text = slurp(dir + "/a2.part");
  std::ofstream(dir + "/t2.part") << text.substr(0, text.size() - 20);
  r = run_cli("merge " + dir + "/a1.part " + dir + "/t2.part " + dir + "/a3.part --out " + out);
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.out.find("t2.part:"), std::string::npos) << r.out;
  r = run_cli("distances --manifest " + m + " --quiet --shard 4/3 --out " + dir + "/x.part");
  EXPECT_NE(r.status, 0);
  EXPECT_EQ(r.status, 2 << 8);
  EXPECT_NE(r.out.find("--shard: '4/3': I must be between 1 and N"), std::string::npos) << r.out;
  EXPECT_FALSE(fs::exists(out));
}

// Outputs are checked before any clip is read, and written through symbolic links and to
// devices and FIFOs instead of being replaced by a renamed regular file.
TEST(ShardMergeCli, OutputPathsAreCheckedFirstAndLinksAndDevicesAreWrittenThrough) {
  REQUIRE_CLI();
  LIESHAPE_SHARED_FILE(thesis, "data/cmu/thesis_motions.tsv");
  const std::string dir = temp_dir("outputs");
  const std::string m = manifest_of(thesis, 3, dir);
  const auto refused = [&](const std::string& args, const std::string& message) {
    const auto r = run_cli("distances --manifest " + m + " --quiet " + args);
    EXPECT_NE(r.status, 0) << args;
    EXPECT_NE(r.out.find(message), std::string::npos) << args << ": " << r.out;
  };
  refused("--out " + dir + "/no/such/D.csv", "the folder " + dir + "/no/such does not exist");
  refused("--out " + dir, "is a folder");
  refused("--out ''", "--out is empty");
  refused("--out " + dir + "/D.csv --checkpoint ''", "--checkpoint: is empty");
  // --out and --checkpoint must not overlap: refused before any clip is read (before, --out equal
  // to a new checkpoint folder failed only after every pair, and a file inside the folder, e.g.
  // its job.part, was accepted and replaced by the matrix).
  refused("--out " + dir + "/ck --checkpoint " + dir + "/ck", "is the --checkpoint folder");
  EXPECT_FALSE(fs::exists(dir + "/ck"));
  ASSERT_EQ(run_cli("distances --manifest " + m + " --quiet --checkpoint " + dir + "/ck --out " + dir + "/C.csv").status, 0);
  const std::string job = slurp(dir + "/ck/job.part");
  refused("--checkpoint " + dir + "/ck --out " + dir + "/ck/job.part", "is inside the --checkpoint folder");
  refused("--checkpoint " + dir + "/ck/ --out " + dir + "/ck/../ck/pairs-0-3.part", "is inside the --checkpoint folder");
  fs::create_symlink(dir + "/ck/job.part", dir + "/job-link.csv");
  refused("--checkpoint " + dir + "/ck --out " + dir + "/job-link.csv", "is inside the --checkpoint folder");
  EXPECT_EQ(slurp(dir + "/ck/job.part"), job);
  // A damaged job.part: the advice is to delete it alone, which keeps the finished blocks.
  std::ofstream(dir + "/ck/job.part") << "not a part file\n";
  refused("--checkpoint " + dir + "/ck --out " + dir + "/C2.csv", "its job.part is damaged");
  refused("--checkpoint " + dir + "/ck --out " + dir + "/C2.csv", "delete " + dir + "/ck/job.part (the finished blocks are kept");
  fs::remove(dir + "/ck/job.part");
  auto r = run_cli("distances --manifest " + m + " --checkpoint " + dir + "/ck --out " + dir + "/C2.csv");
  EXPECT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("3 of 3 pairs done"), std::string::npos) << r.out;
  EXPECT_EQ(slurp(dir + "/C2.csv"), slurp(dir + "/C.csv"));
  refused("--out " + dir + "/new --checkpoint " + dir + "/new/ck", "is inside --out");
  EXPECT_FALSE(fs::exists(dir + "/new"));
  fs::create_directories(dir + "/sub");
  r = run_cli("merge " + dir + "/none.part --out " + dir + "/sub");
  EXPECT_NE(r.out.find("is a folder"), std::string::npos) << r.out;

  const std::string plain = dir + "/D.csv";
  ASSERT_EQ(run_cli("distances --manifest " + m + " --quiet --out " + plain).status, 0);
  // Without --quiet, loading is announced stage by stage before the first pair's line.
  r = run_cli("distances --manifest " + m + " --out " + dir + "/D2.csv");
  ASSERT_EQ(r.status, 0) << r.out;
  for (const char* stage : {"reading the files of 3 clips...", "parsing the clips and building their curves...",
                            "built 3 curves (", "preparing the curves for the pairs...", "prepared in "})
    EXPECT_LT(r.out.find(std::string("lieshape distances: ") + stage), r.out.find("pairs (")) << stage << "\n" << r.out;
  EXPECT_EQ(slurp(dir + "/D2.csv"), slurp(plain));
  // A link (to a file not yet there): the target gets the matrix, the link stays a link.
  fs::create_symlink(dir + "/target.csv", dir + "/link.csv");
  ASSERT_EQ(run_cli("distances --manifest " + m + " --quiet --out " + dir + "/link.csv").status, 0);
  EXPECT_TRUE(fs::is_symlink(dir + "/link.csv"));
  EXPECT_EQ(slurp(dir + "/target.csv"), slurp(plain));
  // A FIFO is written to, not replaced (a reader on the other end gets the matrix).
  const std::string fifo = dir + "/pipe";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  std::string piped;
  std::thread reader([&] { piped = slurp(fifo); });
  r = run_cli("distances --manifest " + m + " --quiet --out " + fifo);
  reader.join();
  EXPECT_EQ(r.status, 0) << r.out;
  EXPECT_TRUE(fs::is_fifo(fifo));
  EXPECT_EQ(piped, slurp(plain));
  // /dev/null stays the device (as root the rename used to replace it with a regular file).
  r = run_cli("distances --manifest " + m + " --quiet --out /dev/null");
  EXPECT_EQ(r.status, 0) << r.out;
  EXPECT_TRUE(fs::is_character_file("/dev/null"));
}

TEST(CheckpointCli, KilledRunResumesWithoutRecomputingAndGivesTheSameBytes) {
  REQUIRE_CLI();
  LIESHAPE_SHARED_FILE(thesis, "data/cmu/thesis_motions.tsv");
  const std::string dir = temp_dir("checkpoint");
  const std::string m = manifest_of(thesis, kMedium, dir);
  const auto plain = run_cli("distances --manifest " + m + " --quiet --out " + dir + "/D.csv");
  ASSERT_EQ(plain.status, 0) << plain.out;

  // Start a one-thread run with a checkpoint, kill -9 it once a block is saved.
  const std::string ck = dir + "/ck", out = dir + "/C.csv";
  std::vector<std::string> argv_s = {LIESHAPE_CLI_PATH, "distances", "--manifest", m, "--threads", "1", "--quiet",
                                     "--checkpoint", ck, "--out", out};
  std::vector<char*> argv;
  for (auto& a : argv_s) argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t pid = 0;
  ASSERT_EQ(posix_spawn(&pid, argv[0], nullptr, nullptr, argv.data(), environ), 0);
  const auto blocks = [&] {
    std::size_t n = 0;
    if (fs::exists(ck))
      for (const auto& e : fs::directory_iterator(ck))
        // A finished block only: the temporary file a block is written to before its rename
        // (pairs-<first>-<end>.part.tmp.<host>.<pid>.<random>) also starts with "pairs-".
        if (e.path().filename().string().rfind("pairs-", 0) == 0 && e.path().extension() == ".part") ++n;
    return n;
  };
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  while (blocks() == 0 && std::chrono::steady_clock::now() < deadline) {
    int status = 0;
    if (waitpid(pid, &status, WNOHANG) == pid) FAIL() << "the run ended before it saved a block";
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  ASSERT_EQ(::kill(pid, SIGKILL), 0);
  int status = 0;
  waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFSIGNALED(status)) << "the run finished before it could be killed";
  EXPECT_FALSE(fs::exists(out)) << "a killed run must not leave an output file";

  const auto resumed = run_cli("distances --manifest " + m + " --threads 1 --checkpoint " + ck + " --out " + out);
  ASSERT_EQ(resumed.status, 0) << resumed.out;
  std::smatch match;
  ASSERT_TRUE(std::regex_search(resumed.out, match, std::regex("resuming from .*: (\\d+) of (\\d+) pairs done")))
      << resumed.out;
  const int done = std::stoi(match[1]), total = std::stoi(match[2]);
  EXPECT_GT(done, 0);
  EXPECT_LT(done, total);
  EXPECT_EQ(total, kMedium * (kMedium - 1) / 2);
  // The first progress line counts from the resumed pairs, not from zero.
  EXPECT_EQ(resumed.out.find("lieshape distances: 1/"), std::string::npos) << resumed.out;
  EXPECT_EQ(slurp(out), slurp(dir + "/D.csv"));

  // A damaged block is ignored, computed again and saved under its own name (the checkpoint's
  // files are the run's state, not inputs an output may not overwrite).
  std::string damaged;
  for (const auto& e : fs::directory_iterator(ck))
    if (e.path().filename().string().rfind("pairs-", 0) == 0 && e.path().extension() == ".part") damaged = e.path().string();
  ASSERT_FALSE(damaged.empty());
  std::ofstream(damaged) << "not a part file\n";
  const std::string again_out = dir + "/again.csv";
  const auto again = run_cli("distances --manifest " + m + " --threads 1 --checkpoint " + ck + " --out " + again_out);
  ASSERT_EQ(again.status, 0) << again.out;
  EXPECT_NE(again.out.find("ignoring a damaged checkpoint file"), std::string::npos) << again.out;
  EXPECT_EQ(slurp(again_out), slurp(dir + "/D.csv"));
  EXPECT_NE(slurp(damaged), "not a part file\n");

  // A checkpoint folder of another job is refused.
  const auto other = run_cli("distances --manifest " + m + " --depth 4 --quiet --checkpoint " + ck + " --out " + dir + "/X.csv");
  EXPECT_NE(other.status, 0);
  EXPECT_NE(other.out.find("holds the results of another job"), std::string::npos) << other.out;
}

// A study of a few long recordings has few pairs, each of minutes: its checkpoint blocks held at
// least 8 pairs per worker (so that the workers did not wait at a block's end), so 21 pairs on 2
// threads were one block, saved only after the last pair: a run stopped after 10 of them kept
// nothing. Now the workers go on across blocks and each block (here one pair) is saved when it
// finishes. Shown with a run that fails at pair 3: the 33-sample windows' exact DP fits the table
// limit, the 51-sample window's does not.
TEST(CheckpointCli, AStudyOfFewPairsKeepsEveryFinishedPair) {
  REQUIRE_CLI();
  LIESHAPE_SHARED_FILE(thesis, "data/cmu/thesis_motions.tsv");
  const std::string dir = temp_dir("few_pairs");
  const std::string m = manifest_of(thesis, 5, dir, 200);
  const std::string run = "distances --manifest " + m + " --exact --max-table-mib 0.015 --threads 2 --checkpoint " +
                          dir + "/ck --out " + dir + "/D.csv";
  const auto failed = run_cli(run + " --quiet");
  EXPECT_EQ(failed.status, 1 << 8) << failed.out;
  // Pair 3 (16_05, 16_10) is the first to fail; a worker delayed there can let a later one report first.
  EXPECT_TRUE(std::regex_search(failed.out, std::regex("pair \\d+ \\([0-9_]+\\.amc, 16_10\\.amc\\): DP between curves of 51 and 51 samples")))
      << failed.out;
  EXPECT_FALSE(fs::exists(dir + "/D.csv"));
  const auto again = run_cli(run);
  std::smatch match;
  ASSERT_TRUE(std::regex_search(again.out, match, std::regex("resuming from .*: (\\d+) of 10 pairs done"))) << again.out;
  EXPECT_GE(std::stoi(match[1]), 1) << again.out;  // of pairs 0 to 2, started before pair 3 failed
}

TEST(MpiCli, TwoRanksWriteTheSingleProcessBytes) {
  REQUIRE_CLI();
  REQUIRE_MPI();
  LIESHAPE_SHARED_FILE(thesis, "data/cmu/thesis_motions.tsv");
  const std::string dir = temp_dir("mpi");
  const std::string m = manifest_of(thesis, kAll, dir);
  const auto plain = run_cli("distances --manifest " + m + " --quiet --out " + dir + "/D.csv");
  ASSERT_EQ(plain.status, 0) << plain.out;
  const std::string cmd = mpirun_prefix(2) + "distances --manifest " + m + " --out " + dir + "/P.csv 2>&1";
  FILE* p = popen(cmd.c_str(), "r");
  ASSERT_NE(p, nullptr);
  std::string log;
  char buf[4096];
  while (fgets(buf, sizeof buf, p)) log += buf;
  ASSERT_EQ(pclose(p), 0) << log;
  EXPECT_EQ(slurp(dir + "/P.csv"), slurp(dir + "/D.csv"));
  EXPECT_NE(log.find("lieshape-mpi: " + std::to_string(kAll * (kAll - 1) / 2) + "/"), std::string::npos) << log;
  EXPECT_NE(log.find("peak memory per rank (0: "), std::string::npos) << log;
  // --blocks-per-rank only schedules: a checkpoint it wrote is resumed by a single process.
  const std::string ck = dir + "/ck";
  p = popen((mpirun_prefix(2) + "distances --manifest " + m + " --quiet --blocks-per-rank 4 --checkpoint " + ck +
             " --out " + dir + "/B.csv 2>&1").c_str(), "r");
  ASSERT_NE(p, nullptr);
  log.clear();
  while (fgets(buf, sizeof buf, p)) log += buf;
  ASSERT_EQ(pclose(p), 0) << log;
  const auto resumed = run_cli("distances --manifest " + m + " --checkpoint " + ck + " --out " + dir + "/R.csv");
  ASSERT_EQ(resumed.status, 0) << resumed.out;
  EXPECT_NE(resumed.out.find("pairs done in"), std::string::npos) << resumed.out;
  EXPECT_EQ(slurp(dir + "/R.csv"), slurp(dir + "/D.csv"));
}

TEST(MpiCli, AFailingPairNamesTheRankAndThePairAndWritesNothing) {
  REQUIRE_CLI();
  REQUIRE_MPI();
  LIESHAPE_SHARED_FILE(thesis, "data/cmu/thesis_motions.tsv");
  const std::string dir = temp_dir("mpi_fail");
  // The last clip has 200 frames: at every frame (120 samples per second) its pairs need
  // 201 x 201 DP nodes, above a 100 KiB table limit that the 131 x 131 pairs of the others stay under.
  const std::string m = manifest_of(thesis, 5, dir, 200);
  const std::string out = dir + "/P.csv";
  const std::string cmd = mpirun_prefix(2) + "distances --manifest " + m +
                          " --samples-per-second 120 --max-table-mib 0.1 --quiet --out " + out + " 2>&1";
  FILE* p = popen(cmd.c_str(), "r");
  ASSERT_NE(p, nullptr);
  std::string log;
  char buf[4096];
  while (fgets(buf, sizeof buf, p)) log += buf;
  EXPECT_NE(pclose(p), 0) << log;
  EXPECT_TRUE(std::regex_search(log, std::regex("lieshape-mpi: error: rank [01] failed on pair \\d+ \\(16_0\\d\\.amc, "
                                                "16_10\\.amc\\): DP .* needs .* of tables")))
      << log;
  EXPECT_NE(log.find("no output was written"), std::string::npos) << log;
  EXPECT_FALSE(fs::exists(out));
  // A bad manifest is reported once by rank 0, and nothing runs.
  std::ofstream(dir + "/bad.tsv") << "label\tamc\tasf\tstart\n";
  const std::string bad = mpirun_prefix(2) + "distances --manifest " + dir + "/bad.tsv --out " + out + " 2>&1";
  p = popen(bad.c_str(), "r");
  log.clear();
  while (fgets(buf, sizeof buf, p)) log += buf;
  EXPECT_NE(pclose(p), 0) << log;
  EXPECT_NE(log.find("bad.tsv:1"), std::string::npos) << log;
  EXPECT_FALSE(fs::exists(out));
}

// Option mistakes exit with status 2 as `lieshape distances` does, said once in its words (before,
// the parser's exit code, 105 or 109 from rank 0 or 1 from rank 1, and CLI11's own text); the
// notes on what the run compares come once, not once per rank.
TEST(MpiCli, OptionErrorsExitTwoAndNotesComeOnce) {
  REQUIRE_CLI();
  REQUIRE_MPI();
  LIESHAPE_SHARED_FILE(thesis, "data/cmu/thesis_motions.tsv");
  const std::string dir = temp_dir("mpi_usage");
  const std::string m = manifest_of(thesis, 3, dir);
  const auto run = [&](const std::string& extra) {
    FILE* p = popen((mpirun_prefix(2) + "distances --manifest " + m + " --quiet --out " + dir + "/P.csv " + extra +
                     " 2>&1").c_str(), "r");
    std::string log;
    char buf[4096];
    while (p && fgets(buf, sizeof buf, p)) log += buf;
    const int status = p ? pclose(p) : -1;
    return std::make_pair(status, log);
  };
  for (const auto& [args, message] : std::vector<std::pair<std::string, std::string>>{
           {"--blocks-per-rank 0", "lieshape-mpi: error: --blocks-per-rank: must be >= 1, got 0 (lieshape-mpi "
                                   "distances --help lists the options)"},
           {"--bogus", "lieshape-mpi: error: The following argument was not expected: --bogus"},
           {"--depth 0", "lieshape-mpi: error: --depth: must be >= 1, got 0"},
           {"--depth 1000", "lieshape-mpi: error: --depth 1000 needs 40.8 GiB"}}) {
    const auto [status, log] = run(args);
    EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 2) << args << ": " << status << "\n" << log;
    EXPECT_NE(log.find(message), std::string::npos) << args << "\n" << log;
    EXPECT_EQ(log.find(message), log.rfind(message)) << args << "\n" << log;
  }
  EXPECT_FALSE(fs::exists(dir + "/P.csv"));
  // --joints available on clips that all have the thesis's joints keeps them all (no note); a
  // --max-samples below the clips' counts notes the cap, once.
  const auto [status, log] = run("--max-samples 20");
  ASSERT_EQ(status, 0) << log;
  const std::string note = "lieshape distances: note: ";
  ASSERT_NE(log.find(note), std::string::npos) << log;
  EXPECT_EQ(log.find(note), log.rfind(note)) << log;
}

// A rank that loaded other inputs than rank 0 (its node's copy of a clip differs, or its
// manifest has a row more) stops every rank before any pair, with a message naming the rank,
// its host and what differs; nothing is written. (Before, rank 0 took its values as pairs of
// its own job: rc 0 and wrong distances.)
TEST(MpiCli, RanksThatLoadedDifferentInputsStopBeforeAnyPair) {
  REQUIRE_CLI();
  REQUIRE_MPI();
  LIESHAPE_SHARED_FILE(thesis, "data/cmu/thesis_motions.tsv");
  const std::string a = temp_dir("mpi_inputs_a"), b = temp_dir("mpi_inputs_b"), out = temp_dir("mpi_inputs") + "/P.csv";
  char host[256] = {};
  ::gethostname(host, sizeof host - 1);
  const auto run = [&](const std::string& extra) {
    const std::string cmd = mpirun_two_folders(a, b, "distances --manifest clips.tsv --quiet " + extra + "--out " + out) + " 2>&1";
    FILE* p = popen(cmd.c_str(), "r");
    std::string log;
    char buf[4096];
    while (p && fgets(buf, sizeof buf, p)) log += buf;
    const int status = p ? pclose(p) : -1;
    return std::make_pair(status, log);
  };
  manifest_of(thesis, 4, a);
  manifest_of(thesis, 4, b, 100);  // node B's last clip: another window of the file
  auto [status, log] = run("");
  EXPECT_NE(status, 0) << log;
  EXPECT_EQ(WEXITSTATUS(status), 1) << "124: timed out (a rank hung)\n" << log;
  EXPECT_NE(log.find("lieshape-mpi: error: rank 1 (host " + std::string(host) + "): belongs to another job than rank 0"),
            std::string::npos)
      << log;
  EXPECT_NE(log.find("its inputs (manifest, clip files or joint map) differ"), std::string::npos) << log;
  EXPECT_EQ(log.find("failed on pair"), std::string::npos) << log;
  EXPECT_FALSE(fs::exists(out));
  // A manifest with a row more: pair numbers would mean other pairs on rank 1.
  manifest_of(thesis, 5, b);
  std::tie(status, log) = run("--checkpoint ck ");
  EXPECT_NE(status, 0) << log;
  EXPECT_NE(log.find("rank 1 (host " + std::string(host) + "): belongs to another job than rank 0"), std::string::npos)
      << log;
  EXPECT_FALSE(fs::exists(out));
  EXPECT_FALSE(fs::exists(a + "/ck")) << "no checkpoint folder before the ranks agree";
  // The same inputs in both folders: the run goes ahead.
  manifest_of(thesis, 4, b);
  std::tie(status, log) = run("");
  EXPECT_EQ(status, 0) << log;
  EXPECT_TRUE(fs::exists(out));
}
