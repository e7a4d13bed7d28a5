#include "mocap/acclaim_writer.hpp"

#include <cctype>
#include <cstdio>
#include <set>

#include "core/constants.hpp"
#include "core/error.hpp"

namespace lieshape::mocap {

namespace {

std::string num(double v) {
  char buf[32];
  if (v == 0.0) v = 0.0;
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

std::vector<std::string> asf_names(const Skeleton& sk) {
  std::vector<std::string> names;
  std::set<std::string> seen{"root"};
  names.push_back("root");
  for (size_t k = 1; k < sk.bones.size(); ++k) {
    std::string n = sk.bones[k].name;
    for (char& c : n)
      if (std::isspace(static_cast<unsigned char>(c)) || c == '#') c = '_';
    if (n.empty()) throw InvalidArgument("ASF export: bone " + std::to_string(k) + " has no name");
    if (!seen.insert(n).second)
      throw InvalidArgument("ASF export: bone name '" + n + "' is not unique (or is 'root') in ASF form");
    names.push_back(n);
  }
  return names;
}

std::string dof_line(const Bone& b, bool upper) {
  std::string s;
  for (Dof d : b.dofs) {
    std::string t = to_string(d);
    if (upper)
      for (char& c : t) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
    s += (s.empty() ? "" : " ") + t;
  }
  return s;
}

}  // namespace

std::string write_asf(const Skeleton& sk, const std::string& name) {
  if (sk.bones.empty()) throw InvalidArgument("ASF export: the skeleton has no bones");
  const std::vector<std::string> names = asf_names(sk);
  const Bone& root = sk.bones[0];
  std::string o = "# written by lieshape\n:version 1.10\n:name " + name + "\n:units\n  mass " + num(sk.units.mass) +
                  "\n  length " + num(sk.units.length) + "\n  angle deg\n:documentation\n  written by lieshape\n:root\n";
  if (!root.dofs.empty()) o += "  order " + dof_line(root, true) + "\n";
  o += "  axis " + root.axis_order.to_string() + "\n  position " + num(sk.root_position[0]) + " " +
       num(sk.root_position[1]) + " " + num(sk.root_position[2]) + "\n  orientation";
  for (int i = 0; i < 3; ++i) o += " " + num(root.axis_angles[i] * 180.0 / kPi);
  o += "\n:bonedata\n";
  for (size_t k = 1; k < sk.bones.size(); ++k) {
    const Bone& b = sk.bones[k];
    o += "  begin\n    id " + std::to_string(k) + "\n    name " + names[k] + "\n    direction " + num(b.direction[0]) +
         " " + num(b.direction[1]) + " " + num(b.direction[2]) + "\n    length " + num(b.length) + "\n    axis";
    for (int i = 0; i < 3; ++i) o += " " + num(b.axis_angles[i] * 180.0 / kPi);
    o += " " + b.axis_order.to_string() + "\n";
    if (!b.dofs.empty()) o += "    dof " + dof_line(b, false) + "\n";
    o += "  end\n";
  }
  o += ":hierarchy\n  begin\n";
  for (size_t k = 0; k < sk.bones.size(); ++k) {
    if (sk.bones[k].children.empty()) continue;
    o += "    " + names[k];
    for (int c : sk.bones[k].children) o += " " + names[static_cast<size_t>(c)];
    o += "\n";
  }
  return o + "  end\n";
}

std::string write_amc(const Skeleton& sk, const Motion& m) {
  check_motion_matches(sk, m, "AMC export");
  const std::vector<std::string> names = asf_names(sk);
  std::string o = "# written by lieshape\n:FULLY-SPECIFIED\n:DEGREES\n";
  for (int f = 0; f < m.frames(); ++f) {
    o += std::to_string(f + 1) + "\n";
    const auto v = m.frame(f);
    for (size_t k = 0; k < sk.bones.size(); ++k) {
      const Bone& b = sk.bones[k];
      if (b.dofs.empty()) continue;
      o += names[k];
      for (size_t i = 0; i < b.dofs.size(); ++i)
        o += " " + num(v[m.offsets[k] + static_cast<int>(i)] * (is_rotation(b.dofs[i]) ? 180.0 / kPi : 1.0));
      o += "\n";
    }
  }
  return o;
}

}  // namespace lieshape::mocap
