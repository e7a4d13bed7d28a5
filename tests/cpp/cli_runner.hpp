#pragma once
// Runs the built `lieshape` CLI (LIESHAPE_CLI_PATH) with arguments, capturing stdout+stderr and
// the exit status, for the CLI end-to-end tests; and the folders their files go to.
#include <unistd.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <string>

namespace lieshape::testutil {

struct CliRun {
  int status;
  std::string out;
};

inline CliRun run_cli(const std::string& args) {
  const std::string cmd = std::string(LIESHAPE_CLI_PATH) + " " + args + " 2>&1";
  CliRun r{0, ""};
  FILE* p = popen(cmd.c_str(), "r");
  if (!p) return {-1, "popen failed"};
  std::array<char, 4096> buf{};
  while (fgets(buf.data(), buf.size(), p)) r.out += buf.data();
  r.status = pclose(p);
  return r;
}

/// <tmp>/lieshape_<name>_<pid>, created if absent: the process id keeps the files of test runs of
/// two checkouts (or two users) on one machine apart (a fixed name let one run remove another's).
inline std::filesystem::path test_temp_dir(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / ("lieshape_" + name + "_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  return dir;
}

}  // namespace lieshape::testutil
