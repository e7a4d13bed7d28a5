#include "mocap/skeleton.hpp"

#include "core/error.hpp"
#include "mocap/text_tokens.hpp"

namespace lieshape::mocap {

bool parse_dof(std::string_view token, Dof& out) {
  const std::string t = text::lower(token);
  if (t == "rx") out = Dof::RX;
  else if (t == "ry") out = Dof::RY;
  else if (t == "rz") out = Dof::RZ;
  else if (t == "tx") out = Dof::TX;
  else if (t == "ty") out = Dof::TY;
  else if (t == "tz") out = Dof::TZ;
  else if (t == "l") out = Dof::L;
  else return false;
  return true;
}

std::string to_string(Dof dof) {
  switch (dof) {
    case Dof::RX: return "rx";
    case Dof::RY: return "ry";
    case Dof::RZ: return "rz";
    case Dof::TX: return "tx";
    case Dof::TY: return "ty";
    case Dof::TZ: return "tz";
    case Dof::L: return "l";
  }
  return "?";
}

Axis dof_axis(Dof d) {
  switch (d) {
    case Dof::RX:
    case Dof::TX: return Axis::X;
    case Dof::RY:
    case Dof::TY: return Axis::Y;
    case Dof::RZ:
    case Dof::TZ: return Axis::Z;
    case Dof::L: break;
  }
  throw InvalidArgument("the length dof 'l' has no axis");
}

int Skeleton::find_bone(std::string_view name) const {
  for (size_t i = 0; i < bones.size(); ++i)
    if (bones[i].name == name) return static_cast<int>(i);
  return -1;
}

int Skeleton::bone_index(std::string_view name) const {
  const int i = find_bone(name);
  if (i < 0) throw InvalidArgument("skeleton has no bone '" + std::string(name) + "'");
  return i;
}

}  // namespace lieshape::mocap
