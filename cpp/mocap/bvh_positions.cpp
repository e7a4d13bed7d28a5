#include "mocap/bvh_positions.hpp"

#include <cmath>

namespace lieshape::mocap {

bool position_channels_include_offset(const BvhClip& clip) {
  if (clip.frame_count < 1) return false;
  int nearer_offset = 0, nearer_zero = 0;
  for (size_t j = 0; j < clip.joints.size(); ++j) {
    const BvhJoint& joint = clip.joints[j];
    for (size_t c = 0; c < joint.channels.size(); ++c) {
      if (is_rotation(joint.channels[c])) continue;
      const double o = joint.offset[static_cast<int>(channel_axis(joint.channels[c]))];
      if (o == 0.0) continue;
      const double v = clip.values[static_cast<size_t>(clip.channel_offsets[j]) + c];
      if (std::abs(v - o) < std::abs(v)) ++nearer_offset;
      else ++nearer_zero;
    }
  }
  return nearer_offset > nearer_zero;
}

BvhClip with_additive_positions(const BvhClip& clip) {
  BvhClip out = clip;
  const size_t per_frame = static_cast<size_t>(clip.channels_per_frame());
  for (size_t j = 0; j < clip.joints.size(); ++j) {
    const BvhJoint& joint = clip.joints[j];
    for (size_t c = 0; c < joint.channels.size(); ++c) {
      if (is_rotation(joint.channels[c])) continue;
      const double o = joint.offset[static_cast<int>(channel_axis(joint.channels[c]))];
      if (o == 0.0) continue;
      for (size_t f = 0; f < static_cast<size_t>(clip.frame_count); ++f)
        out.values[f * per_frame + static_cast<size_t>(clip.channel_offsets[j]) + c] -= o;
    }
  }
  return out;
}

}  // namespace lieshape::mocap
