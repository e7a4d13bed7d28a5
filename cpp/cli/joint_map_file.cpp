#include "cli/joint_map_file.hpp"

#include "cli/file_io.hpp"

namespace lieshape::cli {

void add_joint_map_option(CLI::App& cmd, std::string& path) {
  cmd.add_option("--joint-map", path,
                 "mapping file for other skeletons: lines 'canonical<TAB>joint name' (see `lieshape joints`), applied "
                 "to the skeletons that have a joint it names");
}

mocap::JointMapOverrides read_joint_map(const std::string& path) {
  return path.empty() ? mocap::JointMapOverrides{} : mocap::parse_joint_map(read_file(path), path);
}

}  // namespace lieshape::cli
