// libFuzzer target: parse_amc on arbitrary bytes against a skeleton, then forward kinematics
// and every curve builder on the result.
// Input: if it contains a line "%%", the text before it is parsed as the ASF (so the skeleton is
// fuzzed too) and the rest as the AMC; otherwise the whole input is an AMC for a fixed synthetic
// skeleton holding the thesis's joints (generated here, not a CMU file).
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "fuzz_support.hpp"
#include "mocap/amc_parser.hpp"
#include "mocap/asf_parser.hpp"

namespace {

std::string synthetic_asf() {
  std::string asf =
      ":version 1.10\n:name synthetic\n:units\n mass 1.0\n length 0.45\n angle deg\n"
      ":root\n order TX TY TZ RX RY RZ\n axis XYZ\n position 0 0 0\n orientation 0 0 0\n"
      ":bonedata\n";
  const char* names[] = {"lowerback", "upperback", "thorax", "lowerneck", "upperneck", "head",
                         "lclavicle", "lhumerus", "lradius", "lwrist", "rclavicle", "rhumerus",
                         "rradius", "rwrist", "lfemur", "ltibia", "lfoot", "rfemur", "rtibia",
                         "rfoot", "hip", "toe"};
  const char* dofs[] = {"rx ry rz", "rx", "rz ry", "ry rz", "rx rz tx", "l rx"};
  std::string hierarchy = ":hierarchy\n begin\n";
  int id = 1;
  for (const char* n : names) {
    asf += " begin\n id " + std::to_string(id) + "\n name " + n +
           "\n direction 0 1 0\n length 2\n axis 10 -20 30 XYZ\n";
    if (std::string(n) != "hip") asf += " dof " + std::string(dofs[id % 6]) + "\n";
    asf += " end\n";
    hierarchy += std::string(" ") + (id == 1 ? "root" : names[id - 2]) + " " + n + "\n";
    ++id;
  }
  return asf + hierarchy + " end\n";
}

const lieshape::mocap::Skeleton& fixed_skeleton() {
  static const lieshape::mocap::Skeleton sk = lieshape::mocap::parse_asf(synthetic_asf(), "synthetic.asf");
  return sk;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    lieshape::mocap::Skeleton own;
    const lieshape::mocap::Skeleton* sk = &fixed_skeleton();
    const size_t split = text.find("\n%%\n");
    if (split != std::string_view::npos) {
      own = lieshape::mocap::parse_asf(text.substr(0, split + 1), "fuzz.asf");
      sk = &own;
      text = text.substr(split + 4);
    }
    const lieshape::mocap::Motion m = lieshape::mocap::parse_amc(text, "fuzz.amc", *sk);
    fuzz_support::exercise(*sk, &m);
  } catch (const lieshape::ParseError&) {
  }
  return 0;
}
