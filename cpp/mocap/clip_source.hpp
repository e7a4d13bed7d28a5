#pragma once
/// \file clip_source.hpp
/// One motion clip from either format: an ASF + AMC pair, or a BVH file (bvh_acclaim.hpp). The
/// format follows the motion file's name: `*.bvh` (any case) is BVH, anything else AMC.
#include <string>
#include <string_view>

#include "mocap/bvh_acclaim.hpp"
#include "mocap/bvh_parser.hpp"  // is_bvh_path

namespace lieshape::mocap {

/// Parses the clip. For BVH, `asf_text`/`asf_file` are ignored (pass ""); for AMC, the ASF text
/// is parsed for it. Errors are ParseErrors naming the file. `joint_map`: a mapping file's
/// overrides, with which a BVH file's world axes are detected (BvhImportOptions::joint_map).
SkeletonMotion parse_clip(std::string_view asf_text, const std::string& asf_file, std::string_view motion_text,
                          const std::string& motion_file, const JointMapOverrides& joint_map = {});

}  // namespace lieshape::mocap
