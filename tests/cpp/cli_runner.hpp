#pragma once
// Runs the built `lieshape` CLI (LIESHAPE_CLI_PATH) with arguments, capturing stdout+stderr and
// the exit status, for the CLI end-to-end tests.
#include <array>
#include <cstdio>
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

}  // namespace lieshape::testutil
