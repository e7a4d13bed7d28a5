#include "mocap/forward_kinematics.hpp"

#include <cmath>

#include "core/error.hpp"

namespace lieshape::mocap {

double cmu_meters_per_unit(const Units& units) {
  if (!(units.length > 0) || !std::isfinite(units.length))
    throw InvalidArgument("the skeleton's units length must be finite and > 0");
  return 0.0254 / units.length;
}

Matrix3 amc_rotation(const Bone& bone, const double* values) {
  Matrix3 M = Matrix3::Identity();
  for (size_t i = 0; i < bone.dofs.size(); ++i)
    if (is_rotation(bone.dofs[i])) M = rotation_about(dof_axis(bone.dofs[i]), values[i]) * M;
  return M;
}

Matrix3 local_rotation(const Bone& bone, const double* values) {
  const Matrix3& C = bone.axis_rotation;
  return C * amc_rotation(bone, values) * C.transpose();
}

void bone_translation(const Bone& bone, const double* values, Vector3& t, double& l) {
  t.setZero();
  l = 0.0;
  for (size_t i = 0; i < bone.dofs.size(); ++i) {
    if (is_translation(bone.dofs[i])) t[static_cast<int>(dof_axis(bone.dofs[i]))] = values[i];
    else if (bone.dofs[i] == Dof::L) l = values[i];
  }
}

std::vector<BonePose> forward_kinematics(const Skeleton& skeleton,
                                         const Eigen::Ref<const Eigen::VectorXd>& frame_values,
                                         const FkOptions& options) {
  const double s = options.length_scale;
  if (!(s > 0) || !std::isfinite(s))
    throw InvalidArgument("forward kinematics: length_scale must be finite and > 0");
  const std::vector<int> offsets = dof_offsets(skeleton);
  if (frame_values.size() != offsets.back())
    throw DimensionMismatch("forward kinematics: " + std::to_string(frame_values.size()) +
                            " frame values for a skeleton with " + std::to_string(offsets.back()) +
                            " dofs");
  if (skeleton.bones.empty() || skeleton.topological_order.size() != skeleton.bones.size())
    throw InvalidArgument("forward kinematics: skeleton has no root or no topological order");
  for (Eigen::Index i = 0; i < frame_values.size(); ++i)
    if (!std::isfinite(frame_values[i]))
      throw InvalidArgument("forward kinematics: frame value " + std::to_string(i) +
                            " is not finite");
  std::vector<BonePose> poses(skeleton.bones.size());
  for (int k : skeleton.topological_order) {
    const Bone& bone = skeleton.bones[static_cast<size_t>(k)];
    const double* v = frame_values.data() + offsets[static_cast<size_t>(k)];
    Vector3 t;
    double l;
    bone_translation(bone, v, t, l);
    BonePose& pose = poses[static_cast<size_t>(k)];
    const Matrix3 L = local_rotation(bone, v);
    if (bone.parent < 0) {
      pose.rotation = L;
      pose.start = s * (skeleton.root_position + t);
    } else {
      const BonePose& parent = poses[static_cast<size_t>(bone.parent)];
      pose.rotation = parent.rotation * L;
      pose.start = parent.end + s * (parent.rotation * (bone.axis_rotation * t));
    }
    pose.end = bone.parent < 0 ? pose.start
                               : Vector3(pose.start + s * (bone.length + l) * (pose.rotation * bone.direction));
    if (!pose.start.allFinite() || !pose.end.allFinite())
      throw InvalidArgument("forward kinematics: position of bone '" + bone.name +
                            "' overflows (translation or length values too large)");
  }
  return poses;
}

std::vector<BonePose> forward_kinematics(const Skeleton& skeleton, const Motion& motion, int frame,
                                         const FkOptions& options) {
  check_motion_matches(skeleton, motion, "forward kinematics");
  return forward_kinematics(skeleton, motion.frame(frame), options);
}

std::vector<BonePose> rest_pose(const Skeleton& skeleton, const FkOptions& options) {
  const Eigen::VectorXd zeros = Eigen::VectorXd::Zero(dof_offsets(skeleton).back());
  return forward_kinematics(skeleton, zeros, options);
}

std::vector<BonePose> rest_pose(const Skeleton& skeleton, const Motion& motion, const FkOptions& options) {
  const std::vector<int> offsets = dof_offsets(skeleton);
  if (motion.frames() == 0) return rest_pose(skeleton, options);
  if (motion.values_per_frame() != offsets.back())
    throw DimensionMismatch("rest_pose: the motion has " + std::to_string(motion.values_per_frame()) +
                            " values per frame, the skeleton " + std::to_string(offsets.back()) + " dofs");
  Eigen::VectorXd values = motion.frame(0);
  for (size_t k = 0; k < skeleton.bones.size(); ++k) {
    const std::vector<Dof>& dofs = skeleton.bones[k].dofs;
    for (size_t i = 0; i < dofs.size(); ++i)
      if (is_rotation(dofs[i])) values[offsets[k] + static_cast<Eigen::Index>(i)] = 0.0;
  }
  return forward_kinematics(skeleton, values, options);
}

}  // namespace lieshape::mocap
