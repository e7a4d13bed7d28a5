#include "mocap/axis_rotation.hpp"

#include <cmath>

namespace lieshape::mocap {

Matrix3 rotation_about(Axis axis, double angle) {
  const double c = std::cos(angle), s = std::sin(angle);
  Matrix3 R;
  switch (axis) {
    case Axis::X:
      R << 1, 0, 0, 0, c, -s, 0, s, c;
      break;
    case Axis::Y:
      R << c, 0, s, 0, 1, 0, -s, 0, c;
      break;
    case Axis::Z:
    default:
      R << c, -s, 0, s, c, 0, 0, 0, 1;
      break;
  }
  return R;
}

bool AxisOrder::parse(std::string_view text, AxisOrder& out) {
  if (text.size() != 3) return false;
  Axis axes[3];
  bool seen[3] = {false, false, false};
  for (int i = 0; i < 3; ++i) {
    const char c = text[static_cast<size_t>(i)];
    int a;
    if (c == 'x' || c == 'X') a = 0;
    else if (c == 'y' || c == 'Y') a = 1;
    else if (c == 'z' || c == 'Z') a = 2;
    else return false;
    if (seen[a]) return false;
    seen[a] = true;
    axes[i] = static_cast<Axis>(a);
  }
  out = {axes[0], axes[1], axes[2]};
  return true;
}

std::string AxisOrder::to_string() const {
  const char names[3] = {'X', 'Y', 'Z'};
  return {names[static_cast<int>(first)], names[static_cast<int>(second)],
          names[static_cast<int>(third)]};
}

Matrix3 compose_axis_rotations(const AxisOrder& order, const Vector3& angles) {
  auto R = [&](Axis a) { return rotation_about(a, angles[static_cast<int>(a)]); };
  return R(order.third) * R(order.second) * R(order.first);
}

}  // namespace lieshape::mocap
