#pragma once
/// \file bvh_positions.hpp
/// What a BVH position channel holds. This project's reader and writer, and CMU's conversions,
/// ADD it to the joint's OFFSET (bvh_clip.hpp: p_J = p_P + R_P (offset_J + t_J)). Many tools
/// write the whole translation instead, OFFSET included (Mixamo's and MotionBuilder's roots,
/// exporters that key translation on every joint; three.js's and Blender's readers take the
/// channels so). Read additively, such a file puts every joint at twice its offset: a copy whose
/// channels hold the offsets was 0.18 from its source in pose curves.
///
/// The rule, per file: the channels hold the offset when, over the joints with position channels
/// and the axes where both a channel and a non-zero OFFSET component exist, frame 0's value is
/// nearer the OFFSET component than 0 on more axes than not. Such a file is rewritten to the
/// additive form (each such channel value minus its OFFSET component), exactly where the values
/// allow. Files without such axes (OFFSET 0 where the channels are, the usual root) read the same
/// either way.
#include "mocap/bvh_clip.hpp"

namespace lieshape::mocap {

/// True when the clip's position channels hold the whole translation, OFFSET included (above).
bool position_channels_include_offset(const BvhClip& clip);

/// The clip with every position channel value minus its joint's OFFSET component on that axis.
BvhClip with_additive_positions(const BvhClip& clip);

}  // namespace lieshape::mocap
