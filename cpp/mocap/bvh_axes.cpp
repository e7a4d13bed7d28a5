#include "mocap/bvh_axes.hpp"

#include <cmath>
#include <initializer_list>
#include <string>

#include <Eigen/LU>

#include "core/constants.hpp"
#include "core/error.hpp"
#include "mocap/bvh_acclaim.hpp"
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

}  // namespace

AxesDetection detect_cmu_axes(const BvhClip& clip, const JointMapOverrides& joint_map) {
  if (clip.joints.empty()) return {Matrix3::Identity(), false, "the file has no joints"};
  // The mapping needs only the hierarchy: a copy without frames.
  BvhClip hierarchy;
  hierarchy.joints = clip.joints;
  hierarchy.channel_offsets = clip.channel_offsets;
  hierarchy.frame_time = clip.frame_time;
  BvhImportOptions plain;
  plain.cmu_axes = false;
  plain.detect_absolute_positions = false;
  return detect_cmu_axes(acclaim_from_bvh(hierarchy, plain).skeleton, bvh_rest_positions(clip), joint_map);
}

Matrix3 cmu_axes_change(const BvhClip& clip, const JointMapOverrides& joint_map) {
  return detect_cmu_axes(clip, joint_map).W;
}

Matrix3 cmu_axes_change(const Skeleton& sk, const std::vector<Vector3>& p, const JointMapOverrides& joint_map) {
  return detect_cmu_axes(sk, p, joint_map).W;
}

AxesDetection detect_cmu_axes(const Skeleton& sk, const std::vector<Vector3>& p, const JointMapOverrides& joint_map) {
  const Matrix3 I = Matrix3::Identity();
  if (sk.bones.empty() || p.size() != sk.bones.size()) return {I, false, "the skeleton has no joints"};
  // A mapping file that names a joint the skeleton lacks is reported where the curve needs it
  // (match_joints with the file name); the axes are then found without it.
  JointMapping m;
  try {
    m = match_joints(sk, mapping_applies(sk, joint_map) ? joint_map : JointMapOverrides{});
  } catch (const InvalidArgument&) {
    m = match_joints(sk);
  }
  const auto first = [&](std::initializer_list<const char*> names) {
    for (const char* n : names)
      if (m.bone(n) >= 0) return m.bone(n);
    return -1;
  };
  const int root = m.bone("root"), head = first({"head", "upperneck", "lowerneck", "thorax"});
  int left = -1, right = -1;
  for (const auto& [l, r] : {std::pair{"lfemur", "rfemur"}, {"lhipjoint", "rhipjoint"}, {"lhumerus", "rhumerus"}})
    if (m.bone(l) >= 0 && m.bone(r) >= 0) {
      left = m.bone(l);
      right = m.bone(r);
      break;
    }
  if (root < 0 || head < 0 || left < 0)
    return {I, false,
            std::string("no ") + (root < 0 ? "root" : head < 0 ? "head (or neck, or thorax)" : "left and right hip (or shoulder)") +
                " was found among its joints"};
  const Vector3 up = p[static_cast<size_t>(head)] - p[static_cast<size_t>(root)];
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
