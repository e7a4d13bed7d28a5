// `lieshape convert IN.asf IN.amc --out OUT.bvh [...]`: an ASF/AMC clip as BVH (mocap/bvh_writer.hpp);
// `lieshape convert IN.bvh --out OUT.amc [--asf OUT.asf]`: a BVH clip as ASF/AMC
// (mocap/bvh_acclaim.hpp + mocap/acclaim_writer.hpp).
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>

#include "cli/command_registry.hpp"
#include "cli/flag_checks.hpp"
#include "cli/joint_map_file.hpp"
#include "core/error.hpp"
#include "core/user_text.hpp"
#include "mocap/acclaim_writer.hpp"
#include "mocap/bvh_writer.hpp"
#include "mocap/clip_source.hpp"
#include "mocap/bvh_axes.hpp"
#include "mocap/bvh_parser.hpp"
#include "mocap/joint_mapping.hpp"
#include "mocap/reroot.hpp"
#include "mocap/text_tokens.hpp"
#include "mocap/axis_rotation.hpp"

namespace {

using namespace lieshape;

struct ConvertArgs {
  std::vector<std::string> inputs;
  std::string out, asf_out, order = "ZYX", extra_root, names = "asf", joint_map;
  bool six = false, crlf = false;
  int step = 1, start = 0, end = -1;
  double rate = 0.0, scale = 1.0;
};

// ASF name -> BVH name under a built-in convention (bones it does not list keep their name).
std::map<std::string, std::string> convention_names(const std::string& which) {
  std::map<std::string, std::string> out;
  if (which == "asf") return out;
  for (const auto& c : mocap::builtin_conventions()) {
    std::string slug = mocap::text::lower(c.name);
    for (char& ch : slug)
      if (ch == ' ') ch = '-';
    if (slug != which) continue;
    const std::string prefix = slug == "mixamo" ? "mixamorig:" : "";
    for (const auto& cj : mocap::canonical_joints()) out[cj.name] = prefix + cj.name;
    for (const auto& [canon, joint] : c.joints) out[canon] = prefix + joint;
    return out;
  }
  throw InvalidArgument("unknown joint names '" + which + "' (asf, cmu-bvh, mixamo or lafan1)");
}

// Refuses an output that is missing its extension or would overwrite an input (or the other output).
void check_output(const std::string& out, const std::string& ext, const std::string& flag,
                  const std::vector<std::string>& others) {
  if (!cli::has_extension(out, ext))
    throw InvalidArgument("convert: " + flag + " '" + out + "' must be a " + ext + " file");
  for (const std::string& other : others) {
    std::error_code ec;
    const bool same = std::filesystem::equivalent(out, other, ec) ||
                      std::filesystem::weakly_canonical(out, ec) == std::filesystem::weakly_canonical(other, ec);
    if (same)
      throw InvalidArgument("convert: " + flag + " '" + out + "' is the same file as '" + other +
                            "'; it would be overwritten, choose another name");
  }
}

const cli::RegisterCommand reg([](CLI::App& app) {
  auto a = std::make_shared<ConvertArgs>();
  CLI::App* cmd = app.add_subcommand("convert", "convert a clip: ASF + AMC -> BVH, or BVH -> ASF + AMC");
  cmd->add_option("inputs", a->inputs, "IN.asf IN.amc (-> BVH), or IN.bvh (-> AMC)")->required()->expected(1, 2);
  cmd->add_option("--out", a->out, "output file: .bvh, or .amc for a BVH input")->required();
  cmd->add_option("--asf", a->asf_out, "BVH -> AMC: the ASF to write (default: --out with .asf)");
  cmd->add_option("--order", a->order, "BVH rotation channel order as written (ZYX = Rz Ry Rx)")
      ->check(cli::name_check("--order",
                              [](const std::string& v) {
                                mocap::AxisOrder order;
                                if (!mocap::AxisOrder::parse(v, order))
                                  throw InvalidArgument("'" + escape(v, 80) + "' is not a permutation of XYZ");
                              }))
      ->capture_default_str();
  cmd->add_flag("--six-channels", a->six, "position + rotation channels on every joint");
  CLI::Option* extra_root = cmd->add_option("--extra-root", a->extra_root, "add a joint of this name above the root");
  cmd->add_option("--names", a->names, "joint names: asf, cmu-bvh, mixamo or lafan1")
      ->check(cli::name_check("--names", [](const std::string& v) { (void)convention_names(v); }))
      ->capture_default_str();
  cmd->add_option("--frame-step", a->step, "write every N-th frame (30 Hz from 120 Hz: 4)")
      ->check(cli::at_least(1))
      ->capture_default_str();
  cmd->add_option("--start", a->start, "first frame (zero-based)")->check(cli::at_least(0))->capture_default_str();
  cmd->add_option("--end", a->end, "end frame (exclusive; -1 = the last)")->check(cli::at_least(-1))->capture_default_str();
  cmd->add_option("--frame-rate", a->rate, "frames per second of the AMC (0 = 120, CMU)")
      ->check(cli::finite_above(0.0, true))
      ->capture_default_str();
  cmd->add_option("--scale", a->scale, "multiply lengths")->check(cli::finite_above(0.0, false))->capture_default_str();
  cmd->add_flag("--crlf", a->crlf, "CRLF line endings");
  cli::add_joint_map_option(*cmd, a->joint_map,
                            "BVH -> AMC: mapping file (lines 'canonical<TAB>joint name') for joint names only it knows: "
                            "it finds the hips and the joints the world axes are read from");
  cmd->callback([a, extra_root, cmd] {
    if (extra_root->count() > 0 && a->extra_root.empty())
      cli::usage_error("convert: --extra-root is empty: give the joint's name (e.g. Armature), or leave the option out");
    if (a->inputs.size() == 1) {
      if (!mocap::is_bvh_path(a->inputs[0]))
        cli::usage_error("convert: one input must be a .bvh file (for ASF/AMC give IN.asf IN.amc)");
      // The options of the BVH that ASF + AMC -> BVH writes: a BVH input is converted whole, as it
      // is (before, they were ignored in silence: --end 10 wrote every frame).
      for (const char* bvh_only : {"--order", "--six-channels", "--extra-root", "--names", "--frame-step", "--start",
                                   "--end", "--frame-rate", "--scale", "--crlf"})
        if (cmd->get_option(bvh_only)->count() > 0)
          cli::usage_error(std::string("convert: ") + bvh_only +
                           " is an option of ASF + AMC -> BVH; a BVH input is converted to ASF + AMC whole, as it is");
      const mocap::JointMapOverrides map = cli::read_joint_map(a->joint_map);
      const mocap::BvhClip bvh = mocap::parse_bvh(cli::read_file(a->inputs[0]), a->inputs[0]);
      mocap::BvhImportOptions import;
      import.joint_map = map;
      auto clip = mocap::acclaim_from_bvh(bvh, import);
      // The ASF is written in CMU's axes only when the rest pose tells the file's (bvh_axes.hpp).
      const mocap::AxesDetection axes = mocap::detect_cmu_axes(bvh, map);
      if (!axes.found)
        std::fprintf(stderr,
                     "convert: warning: %s: its world axes could not be read from its rest pose (%s), so it is "
                     "written as it is, taken to be in CMU's axes (Y up, left along +X); if it is not, give "
                     "--joint-map naming its root, head and hips\n",
                     a->inputs[0].c_str(), axes.why.c_str());
      if (!mocap::mapping_applies(clip.skeleton, map))
        throw InvalidArgument("convert: " + a->joint_map + " names no joint of " + a->inputs[0]);
      // A joint above the hips (Blender's armature, Unreal's reference joint) is folded into the
      // ASF root, so the written clip maps its root as the BVH does (mocap/reroot.hpp).
      const mocap::JointMapping mapping = mocap::match_joints(clip.skeleton, map, a->inputs[0]);
      // The map's lines the hierarchy check dropped: the file is written, but they were not used.
      for (const auto& dropped : mapping.dropped_from_file)
        for (const std::string& note : mapping.notes)
          if (note.rfind(dropped.first + " -> ", 0) == 0)
            std::fprintf(stderr, "convert: warning: %s: the mapping's %s\n", a->inputs[0].c_str(), note.c_str());
      const int root = mapping.bone("root");
      if (root > 0) {
        const std::string hips = clip.skeleton.bones[static_cast<size_t>(root)].name;
        clip = mocap::reroot(clip.skeleton, clip.motion, root);
        std::fprintf(stderr, "convert: the joints above '%s' (the hips) are folded into the ASF root\n", hips.c_str());
      }
      std::string asf = a->asf_out;
      if (asf.empty()) asf = std::filesystem::path(a->out).replace_extension(".asf").string();
      check_output(a->out, ".amc", "--out", {a->inputs[0]});
      check_output(asf, ".asf", a->asf_out.empty() ? "the ASF (--out with .asf)" : "--asf", {a->inputs[0], a->out});
      const std::string stem = std::filesystem::path(a->inputs[0]).stem().string();
      cli::write_file_atomic(asf, mocap::write_asf(clip.skeleton, stem));
      cli::write_file_atomic(a->out, mocap::write_amc(clip.skeleton, clip.motion));
      // An AMC states no frame rate: it is read as CMU's 120 Hz. A Frame Time written to 6 decimals
      // (CMU's BVH conversions: .008333, 120.0048 Hz) is off 120 by up to 6e-5 relative from its
      // rounding alone, so only a larger deviation is a rate of its own; it is printed to 6 digits.
      const double rate = clip.motion.frame_rate;
      if (rate > 0 && std::abs(rate - 120.0) > 1e-4 * 120.0) {
        char digits[32];
        std::snprintf(digits, sizeof digits, "%.6g", rate);
        const std::string shown = format_number(std::strtod(digits, nullptr));
        std::fprintf(stderr,
                     "convert: note: AMC files state no frame rate and are read as 120 Hz, but this clip has %s frames "
                     "per second (convert it back with --frame-rate %s)\n",
                     shown.c_str(), shown.c_str());
      }
      return;
    }
    const std::string& asf = a->inputs[0];
    const std::string& amc = a->inputs[1];
    if (cli::has_extension(asf, ".amc") && cli::has_extension(amc, ".asf"))
      throw InvalidArgument("convert: give the skeleton first: IN.asf IN.amc (got '" + asf + "' '" + amc + "')");
    check_output(a->out, ".bvh", "--out", {asf, amc});
    if (cmd->get_option("--asf")->count() > 0)
      cli::usage_error("convert: --asf names the ASF to write for a BVH input; for IN.asf IN.amc -> BVH leave it out");
    if (cmd->get_option("--joint-map")->count() > 0)
      cli::usage_error("convert: --joint-map reads a BVH input's joints; an ASF names CMU's joints already");
    const auto clip = mocap::parse_clip(cli::read_file(asf), asf, cli::read_file(amc), amc);
    mocap::BvhWriteOptions o;
    o.rotation_order = a->order;
    o.position_channels_everywhere = a->six;
    o.extra_root = a->extra_root;
    o.names = convention_names(a->names);
    o.range = {a->start, a->end};
    o.frame_step = a->step;
    o.frame_rate = a->rate;
    o.length_scale = a->scale;
    o.newline = a->crlf ? "\r\n" : "\n";
    cli::write_file_atomic(a->out, mocap::write_bvh(clip.skeleton, clip.motion, o));
    const int end = a->end < 0 ? clip.motion.frames() : a->end;
    if ((end - a->start + a->step - 1) / a->step == 1)
      std::fprintf(stderr, "convert: warning: %s holds 1 frame (--start, --end and --frame-step leave one): it can be "
                   "read, but lieshape compares clips of at least 2 frames\n", a->out.c_str());
  });
});

}  // namespace
