#pragma once
// The parsed clip behind the embind class MocapClip (bind_mocap.cpp), shared with bind_bvh.cpp,
// which loads BVH files into it.
#include "mocap/motion.hpp"
#include "mocap/skeleton.hpp"

namespace lieshape::wasm {

class MocapClip {
 public:
  mocap::Skeleton skeleton;
  mocap::Motion motion;
  std::string motion_file;  ///< for messages
  bool loaded = false;
};

}  // namespace lieshape::wasm
