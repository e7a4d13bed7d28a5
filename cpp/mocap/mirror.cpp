#include "mocap/mirror.hpp"

#include "core/error.hpp"

namespace lieshape::mocap {

std::string mirror_joint_name(const std::string& name) {
  static const char* const lateral[] = {"hipjoint", "femur", "tibia",  "foot", "toes",    "clavicle",
                                        "humerus",  "radius", "wrist", "hand", "fingers", "thumb"};
  if (name.size() < 2 || (name[0] != 'l' && name[0] != 'r')) return name;
  for (const char* part : lateral)
    if (name.compare(1, std::string::npos, part) == 0) return std::string(1, name[0] == 'l' ? 'r' : 'l') + part;
  return name;
}

std::vector<int> mirror_partners(const std::vector<std::string>& joints) {
  std::vector<int> partners;
  partners.reserve(joints.size());
  for (size_t i = 0; i < joints.size(); ++i) {
    const std::string p = mirror_joint_name(joints[i]);
    int found = -1;
    for (size_t j = 0; j < joints.size(); ++j)
      if (joints[j] == p) found = static_cast<int>(j);
    if (found < 0)
      throw InvalidArgument("mirror: joint '" + joints[i] + "' is selected but its mirror partner '" + p +
                            "' is not; select both sides");
    partners.push_back(found);
  }
  return partners;
}

curve::DiscreteCurve mirror_curve(const curve::DiscreteCurve& c, const std::vector<int>& partners) {
  const lie::ProductGroup& g = c.group();
  if (static_cast<int>(partners.size()) != g.factors)
    throw DimensionMismatch("mirror: " + std::to_string(partners.size()) + " partners for a curve with " +
                            std::to_string(g.factors) + " factors");
  const Eigen::Matrix3d P = Eigen::Vector3d(-1.0, 1.0, 1.0).asDiagonal();
  std::vector<lie::ProductElement> points;
  points.reserve(static_cast<size_t>(c.size()));
  for (const lie::ProductElement& x : c.points()) {
    lie::ProductElement m(g);
    for (int i = 0; i < g.factors; ++i) {
      const int p = partners[static_cast<size_t>(i)];
      m.rotation(i) = P * x.rotation(p) * P;
      if (g.kind == lie::GroupKind::SE3) m.translation(i) = P * x.translation(p);
    }
    points.push_back(std::move(m));
  }
  return curve::DiscreteCurve::from_trusted(g, c.grid(), std::move(points));
}

}  // namespace lieshape::mocap
