#pragma once
// The whole text of a file, for tests and benchmarks (no GoogleTest dependency, so bench/ uses it
// too). An unreadable path gives "" (the callers check what they read).
#include <fstream>
#include <sstream>
#include <string>

namespace lieshape::testutil {

inline std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

}  // namespace lieshape::testutil
