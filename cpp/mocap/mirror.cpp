#include "mocap/mirror.hpp"

#include <cmath>

#include "core/error.hpp"
#include "core/user_text.hpp"
#include "mocap/forward_kinematics.hpp"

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

int mirror_axis(const Skeleton& skeleton, const Motion& motion, const JointMapping& mapping, const std::string& file) {
  // Hips first: the widest and most reliably symmetric pair.
  static const char* const pairs[] = {"hipjoint", "femur", "tibia", "clavicle", "humerus", "foot", "radius"};
  const std::vector<BonePose> rest = rest_pose(skeleton, motion);
  for (const char* part : pairs) {
    const int l = mapping.bone(std::string("l") + part), r = mapping.bone(std::string("r") + part);
    if (l < 0 || r < 0) continue;
    const Vector3 d = rest[static_cast<size_t>(l)].end - rest[static_cast<size_t>(r)].end;
    if (!(d.norm() > 0.0)) continue;
    Eigen::Index axis = 0;
    d.cwiseAbs().maxCoeff(&axis);
    if (axis != 1 && std::abs(d[axis]) >= 0.8 * d.norm()) return static_cast<int>(axis);
    throw InvalidArgument("mirror: in " + escape(file, 200) + " the left and right " + part + " (bones " +
                          quote(skeleton.bones[static_cast<size_t>(l)].name) + ", " +
                          quote(skeleton.bones[static_cast<size_t>(r)].name) + ") lie apart along (" + format_number(d.x()) + ", " + format_number(d.y()) + ", " +
                          format_number(d.z()) + ") in the rest pose; the mirror needs the sides apart along X or Z "
                          "(Y up), so leave mirror invariance off for this skeleton (--no-mirror; npm mirror: false)");
  }
  throw InvalidArgument("mirror: " + escape(file, 200) +
                        " has no left/right pair of hips, legs or arms that is mapped (see `lieshape joints`) and lies "
                        "apart in the rest pose, so its mirror is not defined; map its joints (--joint-map) or leave "
                        "mirror invariance off (--no-mirror; npm mirror: false)");
}

curve::DiscreteCurve mirror_curve(const curve::DiscreteCurve& c, const std::vector<int>& partners, int axis) {
  if (axis != 0 && axis != 2) throw InvalidArgument("mirror: the axis must be 0 (X) or 2 (Z), got " + std::to_string(axis));
  const lie::ProductGroup& g = c.group();
  if (static_cast<int>(partners.size()) != g.factors)
    throw DimensionMismatch("mirror: " + std::to_string(partners.size()) + " partners for a curve with " +
                            std::to_string(g.factors) + " factors");
  Eigen::Vector3d diagonal = Eigen::Vector3d::Ones();
  diagonal[axis] = -1.0;
  const Eigen::Matrix3d P = diagonal.asDiagonal();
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
