#pragma once
// The parsed clip behind the embind class MocapClip (bind_mocap.cpp), shared with bind_bvh.cpp,
// which loads BVH files into it.
#include <vector>

#include "mocap/joint_mapping.hpp"
#include "mocap/motion.hpp"
#include "mocap/skeleton.hpp"

namespace lieshape::wasm {

class MocapClip {
 public:
  mocap::Skeleton skeleton;
  mocap::Motion motion;
  std::string motion_file;  ///< for messages
  /// A BVH clip's rest-pose bone positions in the world axes it was read in (empty for AMC).
  std::vector<mocap::Vector3> bvh_rest;
  bool loaded = false;
};

/// The overrides of a mapping file's text given as options.jointMap ("" = none).
mocap::JointMapOverrides overrides_of(const std::string& map_text);

/// Throws InvalidArgument when `joint_map` would have read a BVH clip in other world axes than
/// it was loaded in (bvh_axes.hpp): the axes are fixed at load, so the map belongs there too.
void check_bvh_axes(const MocapClip& clip, const mocap::JointMapOverrides& joint_map);

}  // namespace lieshape::wasm
