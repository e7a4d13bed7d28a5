#include "mocap/heading.hpp"

#include <cmath>

#include "core/error.hpp"

namespace lieshape::mocap {

Heading parse_heading(const std::string& name) {
  if (name == "keep") return Heading::Keep;
  if (name == "initial") return Heading::RemoveInitial;
  if (name == "per-frame") return Heading::RemovePerFrame;
  throw InvalidArgument("unknown heading option '" + name + "' (keep, initial or per-frame)");
}

std::string to_string(Heading heading) {
  switch (heading) {
    case Heading::Keep: return "keep";
    case Heading::RemoveInitial: return "initial";
    case Heading::RemovePerFrame: return "per-frame";
  }
  return "keep";
}

Matrix3 yaw_rotation(double angle) { return rotation_about(Axis::Y, angle); }

double heading_angle(const Matrix3& R) { return std::atan2(R(0, 2) - R(2, 0), R(0, 0) + R(2, 2)); }

curve::DiscreteCurve remove_heading(const curve::DiscreteCurve& c, int root, Heading heading) {
  const lie::ProductGroup& g = c.group();
  if (root < 0 || root >= g.factors)
    throw InvalidArgument("remove_heading: root factor " + std::to_string(root) + " of a curve with " +
                          std::to_string(g.factors) + " factors");
  if (heading == Heading::Keep) return c;
  const bool poses = g.kind == lie::GroupKind::SE3;
  const auto frame_of = [&](const lie::ProductElement& x, Matrix3& Y, Vector3& h) {
    Y = yaw_rotation(heading_angle(x.rotation(root)));
    h = poses ? Vector3(x.translation(root).x(), 0.0, x.translation(root).z()) : Vector3::Zero();
  };
  Matrix3 Y;
  Vector3 h;
  frame_of(c.point(0), Y, h);
  std::vector<lie::ProductElement> points;
  points.reserve(static_cast<size_t>(c.size()));
  for (const lie::ProductElement& x : c.points()) {
    if (heading == Heading::RemovePerFrame) frame_of(x, Y, h);
    lie::ProductElement y = x;
    if (!poses) {
      y.rotation(root) = Y.transpose() * x.rotation(root);
    } else {
      for (int i = 0; i < g.factors; ++i) {
        y.rotation(i) = Y.transpose() * x.rotation(i);
        y.translation(i) = Y.transpose() * (x.translation(i) - h);
      }
    }
    points.push_back(std::move(y));
  }
  return curve::DiscreteCurve::from_trusted(g, c.grid(), std::move(points));
}

}  // namespace lieshape::mocap
