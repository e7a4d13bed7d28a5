#pragma once
/// \file bvh_parser.hpp
/// Parser for Biovision Hierarchy (BVH) motion files (layout and conventions: bvh_clip.hpp).
///
/// Accepted structure (keywords case-insensitive; tabs, CRLF, a UTF-8 BOM and blank lines allowed;
/// the last frame line may lack its newline):
///   HIERARCHY
///   ROOT name                      the name is the rest of the line (spaces and ':' allowed,
///   {                              e.g. `mixamorig:Hips`); a '{' may also end the ROOT line
///     OFFSET x y z
///     CHANNELS n c1 ... cn         n in 0..6, distinct {X,Y,Z}position / {X,Y,Z}rotation, any order
///     JOINT name { ... }           any depth
///     End Site { OFFSET x y z }
///   }
///   MOTION
///   Frames: N
///   Frame Time: t                  seconds per frame (> 0); frame rate 1/t
///   N lines of numbers, each with exactly the total channel count (degrees for rotations)
/// Errors: lieshape::ParseError(file, line, field, message) for any other structure, a missing
/// OFFSET, a count that disagrees with the channels listed, a repeated channel, duplicate joint
/// names, unbalanced braces, a non-number or non-finite value, a frame line with too few or too
/// many values, fewer or more frame lines than `Frames:` says, and inputs beyond `BvhLimits`
/// (checked before anything is allocated for them).
#include <string>
#include <string_view>

#include "core/frame_rate.hpp"

#include "mocap/bvh_clip.hpp"

namespace lieshape::mocap {

struct BvhLimits {
  int max_joints = 2000;
  int max_depth = 500;
  long long max_frames = kMaxRecordingFrames;  // core/frame_rate.hpp
  /// 0 accepts a hierarchy without motion (`Frames: 0`, a rest pose), for reading the skeleton.
  long long min_frames = 1;
  long long max_values = 400000000;          ///< frames x channels (3.2 GB of doubles)
  size_t max_text_bytes = size_t(1) << 31;   ///< 2 GiB
};

/// True when `path` ends in ".bvh" (any case): the front ends read such a file as BVH, any other
/// motion file as AMC.
bool is_bvh_path(std::string_view path);

BvhClip parse_bvh(std::string_view text, const std::string& file, const BvhLimits& limits = {});

}  // namespace lieshape::mocap
