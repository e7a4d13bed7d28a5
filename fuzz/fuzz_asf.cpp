// libFuzzer target: parse_asf on arbitrary bytes, then forward kinematics of the rest pose.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "fuzz_support.hpp"
#include "mocap/asf_parser.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    const lieshape::mocap::Skeleton sk = lieshape::mocap::parse_asf(text, "fuzz.asf");
    fuzz_support::exercise(sk, nullptr);
  } catch (const lieshape::ParseError&) {
  }
  return 0;
}
