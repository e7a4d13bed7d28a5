#include "mocap/rotation_curve_pose.hpp"

#include <cmath>

#include "core/error.hpp"

namespace lieshape::mocap {

std::vector<BonePose> pose_from_rotation_curve(const Skeleton& skeleton, const std::vector<std::string>& joints,
                                               const curve::DiscreteCurve& c, double t, const FkOptions& options) {
  const double s = options.length_scale;
  if (!(s > 0) || !std::isfinite(s)) throw InvalidArgument("skeleton of a rotation curve: the length scale must be finite and > 0");
  if (c.group().kind != lie::GroupKind::SO3 || c.group().factors != static_cast<int>(joints.size()))
    throw DimensionMismatch("skeleton of a rotation curve: the curve is in " + c.group().name() + ", the joints need SO(3)^" +
                            std::to_string(joints.size()));
  std::vector<int> factor_of(skeleton.bones.size(), -1);
  for (std::size_t i = 0; i < joints.size(); ++i) factor_of[static_cast<std::size_t>(skeleton.bone_index(joints[i]))] = static_cast<int>(i);
  const lie::ProductElement g = curve::evaluate(c, t);
  std::vector<BonePose> poses(skeleton.bones.size());
  for (int k : skeleton.topological_order) {
    const Bone& bone = skeleton.bones[static_cast<std::size_t>(k)];
    const int f = factor_of[static_cast<std::size_t>(k)];
    const Matrix3 L = f >= 0 ? g.rotation(f) : Matrix3::Identity();
    BonePose& pose = poses[static_cast<std::size_t>(k)];
    if (bone.parent < 0) {
      pose.rotation = L;
      pose.start = s * skeleton.root_position;
      pose.end = pose.start;
    } else {
      const BonePose& parent = poses[static_cast<std::size_t>(bone.parent)];
      pose.rotation = parent.rotation * L;
      pose.start = parent.end;
      pose.end = pose.start + s * bone.length * (pose.rotation * bone.direction);
    }
  }
  return poses;
}

}  // namespace lieshape::mocap
