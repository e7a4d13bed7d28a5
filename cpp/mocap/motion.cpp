#include "mocap/motion.hpp"

#include "core/error.hpp"

namespace lieshape::mocap {

std::vector<int> dof_offsets(const Skeleton& skeleton) {
  std::vector<int> offsets;
  offsets.reserve(skeleton.bones.size() + 1);
  int total = 0;
  for (const Bone& b : skeleton.bones) {
    offsets.push_back(total);
    total += static_cast<int>(b.dofs.size());
  }
  offsets.push_back(total);
  return offsets;
}

Eigen::Map<const Eigen::VectorXd> Motion::frame(int index) const {
  if (index < 0 || index >= frames())
    throw InvalidArgument("motion frame " + std::to_string(index) + " is outside [0, " +
                          std::to_string(frames()) + ")");
  const int v = values_per_frame();
  return {values.data() + static_cast<size_t>(index) * static_cast<size_t>(v), v};
}

Eigen::Map<const Eigen::VectorXd> Motion::bone_values(int index, int bone) const {
  if (bone < 0 || bone + 1 >= static_cast<int>(offsets.size()))
    throw InvalidArgument("motion has no bone index " + std::to_string(bone));
  const auto f = frame(index);
  const int a = offsets[static_cast<size_t>(bone)], b = offsets[static_cast<size_t>(bone) + 1];
  return {f.data() + a, b - a};
}

void check_motion_matches(const Skeleton& skeleton, const Motion& motion, const char* what) {
  if (motion.offsets != dof_offsets(skeleton))
    throw DimensionMismatch(std::string(what) +
                            ": the motion was not parsed with this skeleton (bone/dof layout "
                            "differs)");
  if (motion.frame_count < 0 ||
      motion.values.size() !=
          static_cast<size_t>(motion.frame_count) * static_cast<size_t>(motion.values_per_frame()))
    throw DimensionMismatch(std::string(what) +
                            ": motion value count does not equal frames x values per frame");
}

}  // namespace lieshape::mocap
