#pragma once
// Test helpers for the mocap suites: reading ../shared data (never copied into the repo).
// MOCAP_SHARED_TEXT(rel, var) reads LIESHAPE_SHARED_DIR/rel into `var`, or skips the test with a
// message when it is absent — and fails instead when env LIESHAPE_REQUIRE_DATA=1.
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>

namespace mocap_test {

inline std::string shared_path(const std::string& rel) {
  return std::string(LIESHAPE_SHARED_DIR) + "/" + rel;
}

inline bool read_file(const std::string& path, std::string& out) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return false;
  std::ostringstream ss;
  ss << in.rdbuf();
  out = ss.str();
  return true;
}

inline bool data_required() {
  const char* v = std::getenv("LIESHAPE_REQUIRE_DATA");
  return v != nullptr && std::string(v) == "1";
}

}  // namespace mocap_test

#define MOCAP_SHARED_TEXT(rel, var)                                                     \
  std::string var;                                                                      \
  if (!mocap_test::read_file(mocap_test::shared_path(rel), var)) {                      \
    if (mocap_test::data_required()) {                                                  \
      FAIL() << "LIESHAPE_REQUIRE_DATA=1 but " << mocap_test::shared_path(rel)          \
             << " is missing";                                                          \
    }                                                                                   \
    GTEST_SKIP() << "shared data not available: " << mocap_test::shared_path(rel);      \
  }
