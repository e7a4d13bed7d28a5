#include "mocap/clip_source.hpp"

#include "mocap/amc_parser.hpp"
#include "mocap/asf_parser.hpp"
#include "mocap/bvh_parser.hpp"
#include "mocap/text_tokens.hpp"

namespace lieshape::mocap {

SkeletonMotion parse_clip(std::string_view asf_text, const std::string& asf_file, std::string_view motion_text,
                          const std::string& motion_file, const JointMapOverrides& joint_map) {
  if (is_bvh_path(motion_file)) {
    BvhImportOptions options;
    options.joint_map = joint_map;
    return acclaim_from_bvh(parse_bvh(motion_text, motion_file), options);
  }
  SkeletonMotion out;
  out.skeleton = parse_asf(asf_text, asf_file);
  out.motion = parse_amc(motion_text, motion_file, out.skeleton);
  return out;
}

}  // namespace lieshape::mocap
