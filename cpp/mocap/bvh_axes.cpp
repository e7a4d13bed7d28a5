#include "mocap/bvh_axes.hpp"

#include <cmath>
#include <initializer_list>
#include <string>

#include <Eigen/LU>

#include "core/constants.hpp"
#include "core/error.hpp"
#include "mocap/joint_mapping.hpp"

namespace lieshape::mocap {

namespace {

// The signed coordinate axis nearest to v within 35 degrees: (index, sign), or index -1.
std::pair<int, double> snapped_axis(const Vector3& v) {
  const double n = v.norm();
  if (!(n > 0.0) || !std::isfinite(n)) return {-1, 0.0};
  int k = 0;
  v.cwiseAbs().maxCoeff(&k);
  if (std::abs(v[k]) < std::cos(35.0 * kPi / 180.0) * n) return {-1, 0.0};
  return {k, v[k] > 0 ? 1.0 : -1.0};
}

// The joints the rule reads, found by the mapping (-1: not found).
struct PoseJoints {
  int root = -1, head = -1, left = -1, right = -1, lfoot = -1, rfoot = -1;
  JointMapping mapping;
};

PoseJoints pose_joints(const Skeleton& sk, const JointMapOverrides& joint_map) {
  PoseJoints j;
  // A mapping file that names a joint the skeleton lacks is reported where the curve needs it
  // (match_joints with the file name); the axes are then found without it.
  try {
    j.mapping = match_joints(sk, mapping_applies(sk, joint_map) ? joint_map : JointMapOverrides{});
  } catch (const InvalidArgument&) {
    j.mapping = match_joints(sk);
  }
  const JointMapping& m = j.mapping;
  const auto first = [&](std::initializer_list<const char*> names) {
    for (const char* n : names)
      if (m.bone(n) >= 0) return m.bone(n);
    return -1;
  };
  j.root = m.bone("root");
  j.head = first({"head", "upperneck", "lowerneck", "thorax"});
  for (const auto& [l, r] : {std::pair{"lfemur", "rfemur"}, {"lhipjoint", "rhipjoint"}, {"lhumerus", "rhumerus"}})
    if (m.bone(l) >= 0 && m.bone(r) >= 0) {
      j.left = m.bone(l);
      j.right = m.bone(r);
      break;
    }
  j.lfoot = first({"lfoot", "ltibia"});
  j.rfoot = first({"rfoot", "rtibia"});
  return j;
}

std::string missing_joint(const PoseJoints& j) {
  return std::string("no ") +
         (j.root < 0 ? "root" : j.head < 0 ? "head (or neck, or thorax)" : "left and right hip (or shoulder)") +
         " was found among its joints";
}

// Root to head in pose p, and whether the pose stands: the feet (when found) lie opposite the
// head, more than 120 degrees from it.
std::pair<Vector3, bool> up_of_pose(const PoseJoints& j, const std::vector<Vector3>& p) {
  const Vector3 root = p[static_cast<size_t>(j.root)];
  const Vector3 up = p[static_cast<size_t>(j.head)] - root;
  if (j.lfoot < 0 || j.rfoot < 0) return {up, true};
  const Vector3 down = 0.5 * (p[static_cast<size_t>(j.lfoot)] + p[static_cast<size_t>(j.rfoot)]) - root;
  return {up, up.dot(down) < -0.5 * up.norm() * down.norm()};
}

}  // namespace

Matrix3 cmu_axes_change(const Skeleton& sk, const std::vector<Vector3>& p, const JointMapOverrides& joint_map) {
  return detect_cmu_axes(sk, p, joint_map).W;
}

AxesDetection detect_cmu_axes(const Skeleton& sk, const std::vector<Vector3>& p, const JointMapOverrides& joint_map) {
  const Matrix3 I = Matrix3::Identity();
  if (sk.bones.empty() || p.size() != sk.bones.size()) return {I, false, "the skeleton has no joints"};
  const PoseJoints j = pose_joints(sk, joint_map);
  const JointMapping& m = j.mapping;
  const int root = j.root, head = j.head, left = j.left, right = j.right;
  if (root < 0 || head < 0 || left < 0) return {I, false, missing_joint(j)};
  const auto [up, stands] = up_of_pose(j, p);
  if (!stands)
    return {I, false, "its rest pose does not stand (its feet are not opposite its head, seen from its root)", false};
  const auto [ku, su] = snapped_axis(up);
  if (ku < 0) return {I, false, "its root-to-head direction is not within 35 degrees of an axis"};
  Vector3 lateral = p[static_cast<size_t>(left)] - p[static_cast<size_t>(right)];
  lateral[ku] = 0.0;  // its part along the (snapped) up axis
  const auto [kl, sl] = snapped_axis(lateral);
  if (kl < 0 || kl == ku) return {I, false, "its right-to-left hip direction is not within 35 degrees of an axis"};
  Matrix3 W = Matrix3::Zero();
  W(1, ku) = su;  // up -> +Y
  W(0, kl) = sl;  // left -> +X
  const int kf = 3 - ku - kl;
  // Forward: from a foot to its toes, when both are found; else the axis that makes W a rotation.
  double sf = 0.0;
  for (const auto& [foot, toes] : {std::pair{"lfoot", "ltoes"}, {"rfoot", "rtoes"}})
    if (sf == 0.0 && m.bone(foot) >= 0 && m.bone(toes) >= 0) {
      Vector3 forward = p[static_cast<size_t>(m.bone(toes))] - p[static_cast<size_t>(m.bone(foot))];
      forward[ku] = forward[kl] = 0.0;
      const auto [k, sign] = snapped_axis(forward);
      if (k == kf) sf = sign;
    }
  W(2, kf) = sf != 0.0 ? sf : 1.0;
  if (sf == 0.0 && W.determinant() < 0) W(2, kf) = -1.0;
  return {W, true, ""};
}

AxesDetection detect_cmu_up(const Skeleton& sk, const std::vector<std::vector<Vector3>>& poses,
                            const JointMapOverrides& joint_map) {
  const Matrix3 I = Matrix3::Identity();
  if (sk.bones.empty() || poses.empty()) return {I, false, "the clip has no joints or no frames", false};
  const PoseJoints j = pose_joints(sk, joint_map);
  if (j.root < 0 || j.head < 0) return {I, false, missing_joint(j), false};
  int votes[3][2] = {};  // [axis][sign > 0]
  for (const std::vector<Vector3>& p : poses) {
    if (p.size() != sk.bones.size()) throw InvalidArgument("detect_cmu_up: a pose's size is not the skeleton's");
    const auto [up, stands] = up_of_pose(j, p);
    const auto [k, sign] = snapped_axis(up);
    if (stands && k >= 0) ++votes[k][sign > 0];
  }
  int ku = 0, pos = 0;
  for (int k = 0; k < 3; ++k)
    for (int s = 0; s < 2; ++s)
      if (votes[k][s] > votes[ku][pos]) ku = k, pos = s;
  if (2 * votes[ku][pos] <= static_cast<int>(poses.size()))
    return {I, false, "its rest pose does not stand, and in fewer than half of its frames does its head stand above its "
                      "feet along one axis", false};
  // Up -> +Y; the other two axes keep their order (the first -> +X), the last's sign makes W a rotation.
  const int a = ku == 0 ? 1 : 0, b = ku == 2 ? 1 : 2;
  Matrix3 W = Matrix3::Zero();
  W(1, ku) = pos ? 1.0 : -1.0;
  W(0, a) = 1.0;
  W(2, b) = 1.0;
  if (W.determinant() < 0) W(2, b) = -1.0;
  AxesDetection out{W, true, ""};
  out.from_pose = true;
  return out;
}

BvhClip with_world_axes(const BvhClip& clip, const Matrix3& W) {
  // pi(i) and s_i of every axis: W e_i = s_i e_pi(i).
  int pi[3];
  double s[3];
  for (int i = 0; i < 3; ++i) {
    int r = -1, nonzero = 0;
    for (int k = 0; k < 3; ++k)
      if (W(k, i) != 0.0) {
        ++nonzero;
        r = k;
      }
    if (nonzero != 1 || std::abs(W(r, i)) != 1.0) throw InvalidArgument("with_world_axes: W must be a signed permutation matrix");
    pi[i] = r;
    s[i] = W(r, i);
  }
  // W R_n(a) W^T = R_{W n}(det(W) a): a reflection also turns the angles' sense.
  const double det = W.determinant();
  BvhClip out = clip;
  std::vector<double> sign(static_cast<size_t>(clip.channels_per_frame()), 1.0);
  for (size_t j = 0; j < out.joints.size(); ++j) {
    BvhJoint& joint = out.joints[j];
    joint.offset = W * joint.offset;
    for (Vector3& e : joint.end_sites) e = W * e;
    for (size_t c = 0; c < joint.channels.size(); ++c) {
      const int i = static_cast<int>(channel_axis(joint.channels[c]));
      const int base = is_rotation(joint.channels[c]) ? static_cast<int>(BvhChannel::Xrotation) : 0;
      joint.channels[c] = static_cast<BvhChannel>(base + pi[i]);
      sign[static_cast<size_t>(clip.channel_offsets[j]) + c] = is_rotation(clip.joints[j].channels[c]) ? s[i] * det : s[i];
    }
  }
  const size_t per_frame = sign.size();
  for (size_t v = 0; v < out.values.size(); ++v)
    if (sign[v % per_frame] < 0) out.values[v] = -out.values[v];
  return out;
}

}  // namespace lieshape::mocap
