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

curve::DiscreteCurve heading_frame_curve(const curve::DiscreteCurve& c, int root) {
  const lie::ProductGroup& g = c.group();
  if (root < 0 || root >= g.factors)
    throw InvalidArgument("heading_frame_curve: root factor " + std::to_string(root) + " of a curve with " +
                          std::to_string(g.factors) + " factors");
  const bool poses = g.kind == lie::GroupKind::SE3;
  const int first = poses ? 0 : root, last = poses ? g.factors : root + 1;  // the factors g_k acts on
  std::vector<lie::ProductElement> points = c.points();
  Matrix3 Y = yaw_rotation(heading_angle(c.point(0).rotation(root)));
  Vector3 h = poses ? Vector3(c.point(0).translation(root).x(), 0.0, c.point(0).translation(root).z()) : Vector3::Zero();
  for (int i = first; i < last; ++i) {  // c'_0 = g_0^{-1} c_0
    points[0].rotation(i) = Y.transpose() * c.point(0).rotation(i);
    if (poses) points[0].translation(i) = Y.transpose() * (c.point(0).translation(i) - h);
  }
  for (int k = 0; k + 1 < c.size(); ++k) {
    const lie::ProductElement &x = c.point(k), &y = c.point(k + 1);
    if (k > 0) {
      Y = yaw_rotation(heading_angle(x.rotation(root)));
      if (poses) h = Vector3(x.translation(root).x(), 0.0, x.translation(root).z());
    }
    const lie::ProductElement& prev = points[static_cast<size_t>(k)];
    lie::ProductElement& next = points[static_cast<size_t>(k) + 1];
    for (int i = first; i < last; ++i) {
      // The increment (R, t) = c_{k+1} c_k^{-1} and D = g_k^{-1} (R, t) g_k = (Y^T R Y, Y^T (R h + t - h)).
      const Matrix3 R = y.rotation(i) * x.rotation(i).transpose();
      const Matrix3 RD = Y.transpose() * R * Y;
      next.rotation(i) = RD * prev.rotation(i);
      if (poses) {
        const Vector3 t = y.translation(i) - R * x.translation(i);
        next.translation(i) = RD * prev.translation(i) + Y.transpose() * (R * h + t - h);
      }
    }
  }
  return curve::DiscreteCurve::from_trusted(g, c.grid(), std::move(points));
}

}  // namespace lieshape::mocap
