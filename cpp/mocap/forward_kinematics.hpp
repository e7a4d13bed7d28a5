#pragma once
/// \file forward_kinematics.hpp
/// Forward kinematics in the Acclaim / CMU mocapPlayer convention.
///
/// For a bone k with parent p, axis rotation C_k (skeleton.hpp) and AMC rotation
/// M_k = the bone's rotational dofs composed in dof order (axis_rotation.hpp: the first listed
/// dof is applied first, so "rx ry rz" gives M = Rz Ry Rx):
///   local rotation   L_k = C_k M_k C_k^{-1}                  (rotation relative to the parent,
///                                                              in the skeleton's rest frame)
///   world rotation   R_k = R_p L_k,   R_root = C_0 M_0 C_0^{-1}
///   start (proximal) S_k = E_p + s R_p C_k t_k               (t_k = the bone's tx ty tz values,
///                                                              given in its axis frame; usually 0)
///   end (distal)     E_k = S_k + s (length_k + l_k) R_k d_k   (d_k = ASF direction, l_k = `l` dof)
///   root             S_0 = E_0 = s (root_position + t_0)      (root tx ty tz in the global frame)
/// This equals mocapPlayer's matrix stack M_k = M_p T(length_p dir_p) rot_parent_current R_amc
/// (its rot_parent_current = C_p^{-1} C_k, its bone directions C_k^{-1} d_k) expressed in the
/// global frame: its modelview at bone k is the affine map x -> S_k + R_k C_k x.
/// `s` is FkOptions::length_scale: 1 keeps ASF/AMC file units. For CMU files, whose
/// `:units length` L means one file unit = 1/L inches, cmu_meters_per_unit() gives metres.
/// The CMU global frame is Y-up (gravity along -Y).
#include <vector>

#include "lie/se3.hpp"
#include "mocap/motion.hpp"
#include "mocap/skeleton.hpp"

namespace lieshape::mocap {

struct FkOptions {
  double length_scale = 1.0;  ///< multiplies every position (finite, > 0)
};

/// World pose of one bone in one frame.
struct BonePose {
  Matrix3 rotation = Matrix3::Identity();  ///< R_k
  Vector3 start = Vector3::Zero();         ///< S_k, the joint the bone rotates about
  Vector3 end = Vector3::Zero();           ///< E_k, where its children attach
  /// (R_k, S_k) as a rigid motion: maps rest-frame offsets from the joint to world points.
  lie::SE3 se3() const { return {rotation, start}; }
};

/// 0.0254 / units.length: metres per file length unit under the CMU reading of `:units length`.
double cmu_meters_per_unit(const Units& units);

/// M_k: the bone's rotational values (radians, its dof order) composed in dof order;
/// translational and `l` values are skipped. `values` has one entry per dof of the bone.
Matrix3 amc_rotation(const Bone& bone, const double* values);
/// L_k = C_k M_k C_k^{-1}.
Matrix3 local_rotation(const Bone& bone, const double* values);
/// The bone's translation values t_k (tx ty tz, 0 where absent) and `l` value (0 if absent).
void bone_translation(const Bone& bone, const double* values, Vector3& t, double& l);

/// Poses of all bones (indexed like skeleton.bones) for one frame's values laid out as in
/// motion.hpp (`frame_values.size()` must equal dof_offsets(skeleton).back()).
std::vector<BonePose> forward_kinematics(const Skeleton& skeleton,
                                         const Eigen::Ref<const Eigen::VectorXd>& frame_values,
                                         const FkOptions& options = {});
/// Poses of all bones in frame `frame` (zero-based) of `motion`.
std::vector<BonePose> forward_kinematics(const Skeleton& skeleton, const Motion& motion, int frame,
                                         const FkOptions& options = {});
/// The rest pose (all dof values zero).
std::vector<BonePose> rest_pose(const Skeleton& skeleton, const FkOptions& options = {});
/// The rest pose of a clip: every rotation 0, the translation and length dofs as in its first
/// frame (all 0 without frames). A BVH joint's offset from its parent's attach point lives in its
/// translation dofs (bvh_acclaim.hpp), so rest_pose(skeleton) puts such joints at their parent's
/// end: LAFAN1's hips (6 channels on every joint) both sat at the pelvis, its sides not apart.
std::vector<BonePose> rest_pose(const Skeleton& skeleton, const Motion& motion, const FkOptions& options = {});

}  // namespace lieshape::mocap
