#include "mocap/mapped_curve.hpp"

#include <algorithm>

#include "core/error.hpp"
#include "mocap/forward_kinematics.hpp"

namespace lieshape::mocap {

using curve::DiscreteCurve;
using lie::GroupKind;
using lie::ProductElement;
using lie::ProductGroup;

MappedJoints resolve_mapped_joints(const Skeleton& skeleton, const JointMapping& mapping,
                                   const std::vector<std::string>& wanted, const std::string& file) {
  if (wanted.empty()) throw InvalidArgument(file + ": no joints selected");
  std::vector<std::string> canonical;
  for (const std::string& name : wanted) {
    if (is_canonical(name)) canonical.push_back(name);
    else if (skeleton.find_bone(name) < 0)
      throw InvalidArgument(file + ": skeleton has no joint '" + name + "' (and it is not a canonical CMU ASF name)");
  }
  require_joints(mapping, canonical, file);
  MappedJoints out;
  for (const std::string& name : wanted) {
    if (std::find(out.names.begin(), out.names.end(), name) != out.names.end())
      throw InvalidArgument(file + ": joint '" + name + "' selected twice");
    if (!is_canonical(name)) {  // a bone of this skeleton by its own name: its local rotation
      out.names.push_back(name);
      out.bones.push_back(skeleton.find_bone(name));
      out.paths.push_back({out.bones.back()});
      continue;
    }
    const int b = mapping.bone(name);
    std::string a = canonical_parent(name);
    while (!a.empty() && mapping.bone(a) < 0) a = canonical_parent(a);
    const int stop = a.empty() ? -1 : mapping.bone(a);
    std::vector<int> path;
    for (int p = b; p >= 0 && p != stop; p = skeleton.bones[static_cast<size_t>(p)].parent) path.push_back(p);
    if (stop >= 0 && (path.empty() || skeleton.bones[static_cast<size_t>(path.back())].parent != stop))
      throw InvalidArgument(file + ": joint '" + skeleton.bones[static_cast<size_t>(b)].name + "' (" + name +
                            ") is not below '" + skeleton.bones[static_cast<size_t>(stop)].name + "' (" + a + ")");
    std::reverse(path.begin(), path.end());
    if (std::find(out.bones.begin(), out.bones.end(), b) != out.bones.end())
      throw InvalidArgument(file + ": joint '" + skeleton.bones[static_cast<size_t>(b)].name + "' selected twice");
    out.names.push_back(name);
    out.bones.push_back(b);
    out.paths.push_back(std::move(path));
  }
  return out;
}

DiscreteCurve mapped_rotation_curve(const Skeleton& skeleton, const Motion& motion, const FrameRange& range,
                                    const MappedJoints& joints, JointRotation rotation) {
  check_motion_matches(skeleton, motion, "joint rotations");
  check_frame_range(range, motion.frames(), "joint rotations");
  const ProductGroup group{GroupKind::SO3, static_cast<int>(joints.paths.size())};
  std::vector<ProductElement> points;
  points.reserve(static_cast<size_t>(range.size()));
  for (int f = range.start; f < range.end; ++f) {
    ProductElement g(group);
    const auto values = motion.frame(f);
    for (size_t i = 0; i < joints.paths.size(); ++i) {
      Matrix3 R = Matrix3::Identity();  // every path has a joint (resolve_mapped_joints)
      bool first = true;
      for (int k : joints.paths[i]) {
        const Bone& bone = skeleton.bones[static_cast<size_t>(k)];
        const double* v = values.data() + motion.offsets[static_cast<size_t>(k)];
        const Matrix3 L = rotation == JointRotation::Local ? local_rotation(bone, v) : amc_rotation(bone, v);
        R = first ? L : Matrix3(R * L);
        first = false;
      }
      g.rotation(static_cast<int>(i)) = R;
    }
    points.push_back(std::move(g));
  }
  return DiscreteCurve::uniform(group, std::move(points));
}

DiscreteCurve mapped_pose_curve(const Skeleton& skeleton, const Motion& motion, const FrameRange& range,
                                const MappedJoints& joints, double length_scale) {
  check_motion_matches(skeleton, motion, "joint poses");
  check_frame_range(range, motion.frames(), "joint poses");
  const ProductGroup group{GroupKind::SE3, static_cast<int>(joints.bones.size())};
  FkOptions fk;
  fk.length_scale = length_scale;
  std::vector<ProductElement> points;
  points.reserve(static_cast<size_t>(range.size()));
  for (int f = range.start; f < range.end; ++f) {
    const std::vector<BonePose> poses = forward_kinematics(skeleton, motion.frame(f), fk);
    ProductElement g(group);
    for (size_t i = 0; i < joints.bones.size(); ++i) {
      const BonePose& p = poses[static_cast<size_t>(joints.bones[i])];
      g.rotation(static_cast<int>(i)) = p.rotation;
      g.translation(static_cast<int>(i)) = p.start;
    }
    points.push_back(std::move(g));
  }
  return DiscreteCurve::uniform(group, std::move(points));
}

}  // namespace lieshape::mocap
