#include "mocap/bvh_positions.hpp"

#include <algorithm>
#include <cmath>

namespace lieshape::mocap {

bool position_channels_include_offset(const BvhClip& clip) {
  if (clip.frame_count < 1) return false;
  const size_t per_frame = static_cast<size_t>(clip.channels_per_frame());
  int whole = 0, added = 0;
  for (size_t j = 1; j < clip.joints.size(); ++j) {  // not the root: its channels carry the motion
    const BvhJoint& joint = clip.joints[j];
    for (size_t c = 0; c < joint.channels.size(); ++c) {
      if (is_rotation(joint.channels[c])) continue;
      const double o = joint.offset[static_cast<int>(channel_axis(joint.channels[c]))];
      if (o == 0.0) continue;
      double lo = INFINITY, hi = -INFINITY;
      for (size_t f = 0; f < static_cast<size_t>(clip.frame_count); ++f) {
        const double v = clip.values[f * per_frame + static_cast<size_t>(clip.channel_offsets[j]) + c];
        lo = std::min(lo, v);
        hi = std::max(hi, v);
      }
      const double tol = 0.01 * std::abs(o);
      if (hi - lo > tol) continue;  // a moving joint (root motion below an extra root): no vote
      if (std::abs(lo - o) <= tol) ++whole;
      else if (std::abs(lo) <= tol) ++added;
    }
  }
  return whole > added;
}

BvhClip with_additive_positions(const BvhClip& clip) {
  BvhClip out = clip;
  const size_t per_frame = static_cast<size_t>(clip.channels_per_frame());
  for (size_t j = 1; j < clip.joints.size(); ++j) {  // the root is read additively (header)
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
