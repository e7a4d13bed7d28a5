#include "mocap/common_joints.hpp"

#include <algorithm>

#include "mocap/mirror.hpp"

namespace lieshape::mocap {

std::vector<std::string> common_joints(const std::vector<std::vector<std::string>>& mapped,
                                       const std::vector<std::string>& wanted, bool mirror) {
  auto in = [](const std::vector<std::string>& list, const std::string& j) {
    return std::find(list.begin(), list.end(), j) != list.end();
  };
  std::vector<std::string> keep;
  for (const std::string& j : wanted)
    if (std::all_of(mapped.begin(), mapped.end(), [&](const std::vector<std::string>& m) { return in(m, j); }))
      keep.push_back(j);
  if (!mirror) return keep;
  std::vector<std::string> paired;
  for (const std::string& j : keep)
    if (in(keep, mirror_joint_name(j))) paired.push_back(j);
  return paired;
}

}  // namespace lieshape::mocap
