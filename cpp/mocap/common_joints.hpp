#pragma once
/// \file common_joints.hpp
/// The joints a set of skeletons has in common (`lieshape distances --joints available`, the
/// demo, npm `Lieshape.commonJoints` and `loadStudy({ joints: 'available' })`): BVH rigs of other
/// tools lack some of a preset's canonical joints (LAFAN1, Mixamo and Bandai rigs have no
/// upperneck), and a curve over all of them would refuse every such clip.
#include <string>
#include <vector>

namespace lieshape::mocap {

/// The joints of `wanted` (canonical names) that every list of `mapped` holds (each one clip's
/// canonical joints, mocap::match_joints), in `wanted`'s order. With `mirror` (mirror-invariant
/// curves swap left and right, mirror.hpp), a joint whose mirror partner is left out goes too,
/// or every clip's mirror would be undefined.
std::vector<std::string> common_joints(const std::vector<std::vector<std::string>>& mapped,
                                       const std::vector<std::string>& wanted, bool mirror);

}  // namespace lieshape::mocap
