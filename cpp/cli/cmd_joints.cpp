// `lieshape joints FILE.bvh | FILE.asf [--joint-map MAP.tsv]`: prints the joint mapping lieshape
// finds for a skeleton (mocap/joint_mapping.hpp) as a table `canonical joint how`, which can be
// edited and passed back as a mapping file (--joint-map).
#include <iostream>
#include <memory>

#include "cli/command_registry.hpp"
#include "cli/file_io.hpp"
#include "cli/joint_map_file.hpp"
#include "core/error.hpp"
#include "mocap/asf_parser.hpp"
#include "mocap/bvh_acclaim.hpp"
#include "mocap/bvh_parser.hpp"
#include "mocap/clip_source.hpp"
#include "mocap/joint_mapping.hpp"

namespace {

using namespace lieshape;

const cli::RegisterCommand reg([](CLI::App& app) {
  auto file = std::make_shared<std::string>();
  auto map = std::make_shared<std::string>();
  auto out = std::make_shared<std::string>("-");
  CLI::App* cmd = app.add_subcommand("joints", "print the mapping of a skeleton's joints to the canonical (CMU ASF) joints");
  cmd->add_option("file", *file, "a .bvh or .asf file")->required();
  cli::add_joint_map_option(*cmd, *map, "mapping file to apply first (lines 'canonical<TAB>joint name')");
  cmd->add_option("--out", *out, "output ('-' = stdout)")->capture_default_str();
  cmd->callback([file, map, out] {
    cli::check_output_path(*out);
    if (cli::has_extension(*file, ".amc"))
      throw InvalidArgument("joints: " + *file + " is a motion (AMC); give its skeleton, the .asf file (or a .bvh)");
    const std::string text = cli::read_file(*file);
    const mocap::JointMapOverrides overrides = cli::read_joint_map(*map);
    mocap::BvhLimits rest_pose;  // only the hierarchy is needed: a file of no frames will do
    rest_pose.min_frames = 0;
    mocap::BvhImportOptions bvh;
    bvh.joint_map = overrides;  // as distances reads the file with the map (its world axes)
    mocap::Skeleton sk = mocap::is_bvh_path(*file) ? mocap::acclaim_from_bvh(mocap::parse_bvh(text, *file, rest_pose), bvh).skeleton
                                                   : mocap::parse_asf(text, *file);
    const mocap::JointMapping m = mocap::match_joints(sk, overrides, *file);
    cli::write_file(*out, mocap::describe_mapping(m, sk));
  });
});

}  // namespace
