#include "mocap/bvh_acclaim.hpp"

#include <algorithm>
#include <cmath>

#include "core/constants.hpp"
#include "core/error.hpp"
#include "mocap/bvh_axes.hpp"
#include "mocap/bvh_positions.hpp"
#include "mocap/forward_kinematics.hpp"

namespace lieshape::mocap {

namespace {

Dof rotation_dof(Axis a) { return a == Axis::X ? Dof::RX : a == Axis::Y ? Dof::RY : Dof::RZ; }

bool has_position_channels(const BvhJoint& j) {
  for (BvhChannel c : j.channels)
    if (!is_rotation(c)) return true;
  return false;
}

// Where bone j's children attach relative to its joint, in its rest frame: length * direction.
Vector3 attach_point(const BvhClip& clip, int j) {
  const BvhJoint& joint = clip.joints[static_cast<size_t>(j)];
  if (joint.parent < 0) return Vector3::Zero();  // the Acclaim root has no length
  if (!joint.children.empty()) return clip.joints[static_cast<size_t>(joint.children[0])].offset;
  if (!joint.end_sites.empty()) return joint.end_sites[0];
  return Vector3::Zero();
}

}  // namespace

std::vector<Vector3> bvh_rest_positions(const BvhClip& clip) {
  std::vector<Vector3> p(clip.joints.size());
  for (size_t j = 0; j < clip.joints.size(); ++j) {
    const BvhJoint& joint = clip.joints[j];
    p[j] = joint.offset + (joint.parent < 0 ? Vector3::Zero() : p[static_cast<size_t>(joint.parent)]);
  }
  return p;
}

AxesDetection detect_cmu_axes(const BvhClip& clip, const JointMapOverrides& joint_map) {
  if (clip.joints.empty()) return {Matrix3::Identity(), false, "the file has no joints"};
  // The mapping and forward kinematics need the hierarchy and a few frames: a copy with those.
  constexpr int kPoseFrames = 64;
  const int frames = std::min(clip.frame_count, kPoseFrames);
  const auto per_frame = static_cast<size_t>(clip.channels_per_frame());
  BvhClip sampled;
  sampled.joints = clip.joints;
  sampled.channel_offsets = clip.channel_offsets;
  sampled.frame_time = clip.frame_time;
  sampled.frame_count = frames;
  for (int f = 0; f < frames; ++f) {
    const auto from = static_cast<size_t>(static_cast<long>(f) * clip.frame_count / frames) * per_frame;
    sampled.values.insert(sampled.values.end(), clip.values.begin() + static_cast<long>(from),
                          clip.values.begin() + static_cast<long>(from + per_frame));
  }
  BvhImportOptions plain;
  plain.cmu_axes = false;
  const SkeletonMotion sm = acclaim_from_bvh(sampled, plain);
  return detect_cmu_axes(sm.skeleton, sm.motion, bvh_rest_positions(clip), joint_map);
}

AxesDetection detect_cmu_axes(const Skeleton& skeleton, const Motion& motion, const std::vector<Vector3>& rest_positions,
                              const JointMapOverrides& joint_map) {
  AxesDetection rest = detect_cmu_axes(skeleton, rest_positions, joint_map);
  const int frames = motion.frames();
  if (rest.upright || frames == 0) return rest;
  constexpr int kPoseFrames = 64;
  const int used = std::min(frames, kPoseFrames);
  std::vector<std::vector<Vector3>> poses;
  for (int i = 0; i < used; ++i) {
    const int f = static_cast<int>(static_cast<long>(i) * frames / used);
    std::vector<Vector3> p;
    for (const BonePose& bone : forward_kinematics(skeleton, motion, f)) p.push_back(bone.start);
    poses.push_back(std::move(p));
  }
  return detect_cmu_up(skeleton, poses, joint_map);
}

Matrix3 cmu_axes_change(const BvhClip& clip, const JointMapOverrides& joint_map) {
  return detect_cmu_axes(clip, joint_map).W;
}

double bvh_rest_height(const BvhClip& clip) {
  const std::vector<Vector3> p = bvh_rest_positions(clip);
  Vector3 lo = Vector3::Constant(INFINITY), hi = Vector3::Constant(-INFINITY);
  auto add = [&](const Vector3& x) {
    lo = lo.cwiseMin(x);
    hi = hi.cwiseMax(x);
  };
  for (size_t j = 0; j < clip.joints.size(); ++j) {
    add(p[j]);
    for (const Vector3& e : clip.joints[j].end_sites) add(p[j] + e);
  }
  return clip.joints.empty() ? 0.0 : (hi - lo).maxCoeff();
}

double guess_meters_per_unit(double height) {
  if (!(height > 0) || !std::isfinite(height)) return 1.0;
  for (double unit : {1.0, 0.01, 0.001, 0.0254, 0.0254 / 0.45}) {
    const double h = height * unit;
    if (h >= 1.0 && h <= 2.5) return unit;
  }
  return 1.75 / height;
}

SkeletonMotion acclaim_from_bvh(const BvhClip& clip, const BvhImportOptions& options) {
  if (clip.joints.empty()) throw InvalidArgument("acclaim_from_bvh: the clip has no joints");
  if (clip.values.size() != static_cast<size_t>(clip.frame_count) * static_cast<size_t>(clip.channels_per_frame()))
    throw DimensionMismatch("acclaim_from_bvh: value count does not equal frames x channels");
  if (options.detect_absolute_positions && position_channels_include_offset(clip)) {
    BvhImportOptions additive = options;
    additive.detect_absolute_positions = false;
    return acclaim_from_bvh(with_additive_positions(clip), additive);
  }
  if (options.cmu_axes) {
    const Matrix3 W = cmu_axes_change(clip, options.joint_map);
    BvhImportOptions as_is = options;
    as_is.cmu_axes = false;
    if (!W.isIdentity()) return acclaim_from_bvh(with_world_axes(clip, W), as_is);
  }
  double mpu = options.meters_per_unit;
  if (mpu == 0.0) mpu = guess_meters_per_unit(bvh_rest_height(clip));
  if (!(mpu > 0) || !std::isfinite(mpu)) throw InvalidArgument("BVH file: the metres-per-unit scale must be finite and > 0");

  SkeletonMotion out;
  Skeleton& sk = out.skeleton;
  sk.version = "BVH";
  sk.units.angle = AngleUnit::Degrees;
  sk.units.length = 0.0254 / mpu;
  sk.root_position = clip.joints[0].offset;
  const size_t n = clip.joints.size();
  // Translation of each joint relative to its parent's attach point (constant part).
  std::vector<Vector3> t_const(n, Vector3::Zero());
  std::vector<bool> translates(n, false);
  for (size_t j = 0; j < n; ++j) {
    const BvhJoint& joint = clip.joints[j];
    Bone b;
    b.id = static_cast<int>(j);
    b.name = joint.name;
    b.parent = joint.parent;
    b.children = joint.children;
    const Vector3 a = attach_point(clip, static_cast<int>(j));
    b.length = a.norm();
    b.direction = b.length > 0 ? Vector3(a / b.length) : Vector3::Zero();
    for (auto it = joint.channels.rbegin(); it != joint.channels.rend(); ++it)
      if (is_rotation(*it)) b.dofs.push_back(rotation_dof(channel_axis(*it)));
    if (joint.parent >= 0) t_const[j] = joint.offset - attach_point(clip, joint.parent);
    translates[j] = has_position_channels(joint) || (joint.parent >= 0 && t_const[j] != Vector3::Zero());
    if (translates[j]) b.dofs.insert(b.dofs.end(), {Dof::TX, Dof::TY, Dof::TZ});
    sk.bones.push_back(std::move(b));
    sk.topological_order.push_back(static_cast<int>(j));  // the file lists parents first
  }

  Motion& m = out.motion;
  m.first_frame_number = 0;
  m.frame_count = clip.frame_count;
  m.frame_rate = clip.frame_rate();
  m.file_angle_unit = AngleUnit::Degrees;
  m.offsets = dof_offsets(sk);
  const size_t per_frame = static_cast<size_t>(m.values_per_frame());
  m.values.resize(static_cast<size_t>(clip.frame_count) * per_frame);
  const size_t channels = static_cast<size_t>(clip.channels_per_frame());
  for (size_t f = 0; f < static_cast<size_t>(clip.frame_count); ++f) {
    const double* in = clip.values.data() + f * channels;
    double* out_frame = m.values.data() + f * per_frame;
    for (size_t j = 0; j < n; ++j) {
      const BvhJoint& joint = clip.joints[j];
      const double* v = in + clip.channel_offsets[j];
      double* o = out_frame + m.offsets[j];
      Vector3 t = t_const[j];
      for (size_t c = joint.channels.size(); c-- > 0;)
        if (is_rotation(joint.channels[c])) *o++ = v[c] * (kPi / 180.0);
      for (size_t c = 0; c < joint.channels.size(); ++c)
        if (!is_rotation(joint.channels[c])) t[static_cast<int>(channel_axis(joint.channels[c]))] += v[c];
      if (translates[j])
        for (int i = 0; i < 3; ++i) *o++ = t[i];
    }
  }
  return out;
}

}  // namespace lieshape::mocap
