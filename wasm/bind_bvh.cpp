// BVH clips and joint mapping (cpp/mocap/bvh_*.hpp, joint_mapping.hpp): a BVH file is loaded into
// the same MocapClip handle as an ASF/AMC pair (its exact Acclaim model, bvh_acclaim.hpp), so
// jointPositions() and curve() work unchanged; js/mocap.ts exposes loadBvhClip.
#include <emscripten/bind.h>

#include "binding_support.hpp"
#include "mocap/bvh_acclaim.hpp"
#include "mocap/bvh_axes.hpp"
#include "mocap/bvh_parser.hpp"
#include "mocap/joint_mapping.hpp"
#include "mocap_clip.hpp"

namespace lieshape::wasm {

val skeleton_to_js(const mocap::Skeleton& s);  // bind_mocap.cpp

namespace {

/// Parses BVH text into the clip, its world axes detected with the mapping file `map_text` ("" =
/// none); -> {skeleton, frames, firstFrameNumber: 0, fullySpecified: false, frameRate,
/// jointMapApplies (with a map: mocap::mapping_applies)}.
val clip_load_bvh(MocapClip& clip, std::string text, std::string file, std::string map_text) {
  clip.loaded = false;
  mocap::BvhImportOptions options;
  options.joint_map = overrides_of(map_text);
  const mocap::BvhClip bvh = mocap::parse_bvh(text, file);
  const mocap::Matrix3 W = mocap::cmu_axes_change(bvh, options.joint_map);
  mocap::SkeletonMotion sm = mocap::acclaim_from_bvh(bvh, options);
  clip.skeleton = std::move(sm.skeleton);
  clip.motion = std::move(sm.motion);
  clip.motion_file = file;
  clip.bvh_rest = mocap::bvh_rest_positions(bvh);
  for (mocap::Vector3& p : clip.bvh_rest) p = W * p;  // as acclaim_from_bvh turned the clip
  clip.loaded = true;
  val out = val::object();
  out.set("skeleton", skeleton_to_js(clip.skeleton));
  out.set("frames", clip.motion.frames());
  out.set("firstFrameNumber", 0);
  out.set("fullySpecified", false);
  out.set("frameRate", clip.motion.frame_rate);
  if (!options.joint_map.empty()) out.set("jointMapApplies", mocap::mapping_applies(clip.skeleton, options.joint_map));
  return out;
}

/// The clip's joint mapping (optionally with a mapping file's text) -> {table, joints: [{canonical, joint, how}]}.
val clip_joint_mapping(MocapClip& clip, std::string map_text) {
  if (!clip.loaded) throw InvalidArgument("MocapClip: load() has not succeeded");
  const mocap::JointMapOverrides overrides = overrides_of(map_text);
  const mocap::JointMapping m = mocap::match_joints(clip.skeleton, overrides, clip.motion_file);
  val joints = val::array();
  unsigned n = 0;
  for (const auto& cj : mocap::canonical_joints()) {
    const int b = m.bone(cj.name);
    if (b < 0) continue;
    val row = val::object();
    row.set("canonical", std::string(cj.name));
    row.set("joint", clip.skeleton.bones[static_cast<size_t>(b)].name);
    row.set("how", m.how.at(cj.name));
    joints.set(n++, row);
  }
  val out = val::object();
  out.set("table", mocap::describe_mapping(m, clip.skeleton));
  out.set("joints", joints);
  return out;
}

}  // namespace

mocap::JointMapOverrides overrides_of(const std::string& map_text) {
  return map_text.empty() ? mocap::JointMapOverrides{} : mocap::parse_joint_map(map_text, "jointMap");
}

void check_bvh_axes(const MocapClip& clip, const mocap::JointMapOverrides& joint_map) {
  if (clip.bvh_rest.empty() || joint_map.empty()) return;
  // The rule as the load ran it: the rest pose, or the frames' poses when the rest pose does not stand.
  if (!mocap::detect_cmu_axes(clip.skeleton, clip.motion, clip.bvh_rest, joint_map).W.isIdentity())
    throw InvalidArgument(clip.motion_file + ": with this joint map the file's world axes read differently than when "
                          "it was loaded (the axes are found from the mapped joints' rest pose, or their poses in the frames "
                          "when the rest pose does not stand): give the map when "
                          "loading the clip, loadBvhClip({ bvh, bvhFile, jointMap })");
}

EMSCRIPTEN_BINDINGS(lieshape_bvh) {
  emscripten::function("mocapClipLoadBvh", guarded<&clip_load_bvh>);
  emscripten::function("mocapClipJointMapping", guarded<&clip_joint_mapping>);
}

}  // namespace lieshape::wasm
