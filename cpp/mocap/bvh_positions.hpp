#pragma once
/// \file bvh_positions.hpp
/// What a BVH position channel holds. This project's reader and writer, and CMU's conversions,
/// ADD it to the joint's OFFSET (bvh_clip.hpp: p_J = p_P + R_P (offset_J + t_J)). Many tools
/// write the whole translation instead, OFFSET included (Mixamo's and MotionBuilder's roots,
/// exporters that key translation on every joint; three.js's and Blender's readers take the
/// channels so). Read additively, such a file puts every joint at twice its offset: a copy whose
/// channels hold the offsets was 0.18 from its source in pose curves.
///
/// The rule, per file: bones do not stretch, so the channels of a joint below the root that hold
/// the whole translation are constant and equal to its OFFSET, and added ones constant near 0.
/// Over the joints other than the root, and the axes with both a channel and a non-zero OFFSET
/// component whose values stay within 1 % of that component over the clip: the channels hold the
/// offset when more such axes sit at the OFFSET (within 1 %) than at 0. Such a file is rewritten
/// to the additive form (each such joint's channel values minus its OFFSET components). The root, and joints
/// whose channels move (root motion below an extra root), do not vote: from their values alone
/// the two readings cannot be told apart (a root 8.6 above its OFFSET of 8.6 is either), and they
/// are read additively.
#include "mocap/bvh_clip.hpp"

namespace lieshape::mocap {

/// True when the clip's position channels hold the whole translation, OFFSET included (above).
bool position_channels_include_offset(const BvhClip& clip);

/// The clip with every position channel value of a joint below the root minus its joint's OFFSET
/// component on that axis.
BvhClip with_additive_positions(const BvhClip& clip);

}  // namespace lieshape::mocap
