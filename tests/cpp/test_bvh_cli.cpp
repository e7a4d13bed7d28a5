// CLI end to end: `convert` ASF/AMC -> BVH -> ASF/AMC, `joints`, and `distances` on a manifest
// mixing AMC and BVH rows (the BVH rows' asf column is '-').
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "analysis/distance_csv.hpp"
#include "bvh_text.hpp"
#include "cli_runner.hpp"
#include "mocap/amc_parser.hpp"
#include "mocap/asf_parser.hpp"
#include "mocap/bvh_axes.hpp"
#include "mocap/bvh_parser.hpp"
#include "mocap/bvh_writer.hpp"
#include "mocap/clip_source.hpp"
#include "mocap/forward_kinematics.hpp"
#include "test_asf_amc_data.hpp"

namespace {

namespace fs = std::filesystem;
using lieshape::testutil::run_cli;

std::string slurp(const fs::path& p) {
  std::string s;
  mocap_test::read_file(p.string(), s);
  return s;
}

TEST(BvhCli, ConvertJointsAndMixedManifest) {
  if (!fs::exists(LIESHAPE_CLI_PATH)) GTEST_SKIP() << "CLI not built: " << LIESHAPE_CLI_PATH;
  MOCAP_SHARED_TEXT("data/cmu/subjects/16/16.asf", asf_text);
  const std::string d = mocap_test::shared_path("data/cmu/subjects/16");
  const fs::path tmp = fs::temp_directory_path() / ("lieshape_bvh_cli_" + std::to_string(::getpid()));
  fs::create_directories(tmp);
  // ASF/AMC -> BVH (ZXY) -> ASF/AMC: the same poses.
  auto r = run_cli("convert " + d + "/16.asf " + d + "/16_16.amc --start 0 --end 140 --order ZXY --out " +
                   (tmp / "asfnames.bvh").string());
  ASSERT_EQ(r.status, 0) << r.out;
  r = run_cli("convert " + (tmp / "asfnames.bvh").string() + " --out " + (tmp / "back.amc").string());
  ASSERT_EQ(r.status, 0) << r.out;
  {
    using namespace lieshape::mocap;
    const Skeleton a = parse_asf(asf_text, "16.asf");
    const Motion ma = parse_amc(slurp(d + "/16_16.amc"), "16_16.amc", a);
    const Skeleton b = parse_asf(slurp(tmp / "back.asf"), "back.asf");
    const Motion mb = parse_amc(slurp(tmp / "back.amc"), "back.amc", b);
    ASSERT_EQ(mb.frames(), 140);
    double worst = 0;
    for (int f = 0; f < 140; f += 13) {
      const auto pa = forward_kinematics(a, ma, f), pb = forward_kinematics(b, mb, f);
      for (int k = 0; k < a.size(); ++k) {
        const int kb = b.find_bone(a.bones[k].name);
        ASSERT_GE(kb, 0) << a.bones[k].name;
        worst = std::max(worst, (pa[k].start - pb[kb].start).norm() + (pa[k].rotation - pb[kb].rotation).norm());
      }
    }
    EXPECT_LT(worst, 1e-9);
  }
  // joints: the mapping it found.
  r = run_cli("convert " + d + "/16.asf " + d + "/16_16.amc --start 0 --end 140 --names mixamo --order ZXY --out " +
              (tmp / "walk.bvh").string());
  ASSERT_EQ(r.status, 0) << r.out;
  r = run_cli("joints " + (tmp / "walk.bvh").string());
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("ltibia\tmixamorig:LeftLeg\tMixamo"), std::string::npos) << r.out;
  // A manifest mixing AMC and BVH rows gives the AMC-only matrix.
  r = run_cli("convert " + d + "/16.asf " + d + "/16_05.amc --start 90 --end 220 --names cmu-bvh --out " +
              (tmp / "jump.bvh").string());
  ASSERT_EQ(r.status, 0) << r.out;
  {
    std::ofstream amc(tmp / "amc.tsv"), mixed(tmp / "mixed.tsv");
    amc << "label\tamc\tasf\tstart\tend\nWalk\t" << d << "/16_16.amc\t" << d << "/16.asf\t0\t140\nJump\t" << d
        << "/16_05.amc\t" << d << "/16.asf\t90\t220\nJump\t" << d << "/16_06.amc\t" << d << "/16.asf\t200\t330\n";
    mixed << "label\tamc\tasf\tstart\tend\nWalk\twalk.bvh\t-\t0\t140\nJump\tjump.bvh\t-\t0\t130\nJump\t" << d
          << "/16_06.amc\t" << d << "/16.asf\t200\t330\n";
  }
  r = run_cli("distances --manifest " + (tmp / "amc.tsv").string() + " --depth 4 --quiet --out " + (tmp / "a.csv").string());
  ASSERT_EQ(r.status, 0) << r.out;
  r = run_cli("distances --manifest " + (tmp / "mixed.tsv").string() + " --depth 4 --quiet --out " + (tmp / "m.csv").string());
  ASSERT_EQ(r.status, 0) << r.out;
  const auto A = lieshape::analysis::parse_distance_csv(slurp(tmp / "a.csv"), "a.csv");
  const auto M = lieshape::analysis::parse_distance_csv(slurp(tmp / "m.csv"), "m.csv");
  EXPECT_EQ(M.names[0], "walk.bvh");
  EXPECT_LT((A.values - M.values).cwiseAbs().maxCoeff(), 1e-9 * A.values.cwiseAbs().maxCoeff());
  // A BVH row with an ASF, and an AMC row without: errors naming the manifest line and column.
  {
    std::ofstream bad(tmp / "bad.tsv");
    bad << "label\tamc\tasf\tstart\tend\nWalk\twalk.bvh\t" << d << "/16.asf\t0\t140\n";
  }
  r = run_cli("distances --manifest " + (tmp / "bad.tsv").string() + " --quiet --out " + (tmp / "b.csv").string());
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.out.find("bad.tsv:2: asf: must be '-' for a BVH file"), std::string::npos) << r.out;
  // A window past the clip's end, found when the clip is read: the message names the manifest line
  // too (it named the clip alone), in distances and in mean alike.
  {
    std::ofstream far(tmp / "far.tsv");
    far << "label\tamc\tasf\tstart\tend\nWalk\twalk.bvh\t-\t0\t140\nJump\tjump.bvh\t-\t100\t900\n";
  }
  for (const std::string& cmd : {std::string("distances"), std::string("mean")}) {
    r = run_cli(cmd + " --manifest " + (tmp / "far.tsv").string() + " --quiet --out " + (tmp / "f.csv").string());
    EXPECT_EQ(r.status, 1 << 8) << cmd << r.out;
    EXPECT_NE(r.out.find((tmp / "far.tsv").string() + ":3: clip jump.bvh"), std::string::npos) << cmd << r.out;
  }
  fs::remove_all(tmp);
}

// A joint above the hips (Blender's armature, Unreal's reference joint), here static but turned
// and moved, or rotating: BVH -> ASF/AMC folds it into the ASF root (mocap/reroot.hpp), so every
// world pose and the distances are the BVH's. Before, the static joint became the ASF root and the
// hips an ordinary bone: the round trip was 0.237 from the BVH.
TEST(BvhCli, AJointAboveTheHipsIsFoldedIntoTheAsfRoot) {
  if (!fs::exists(LIESHAPE_CLI_PATH)) GTEST_SKIP() << "CLI not built: " << LIESHAPE_CLI_PATH;
  MOCAP_SHARED_TEXT("data/cmu/subjects/16/16.asf", asf_text);
  const std::string d = mocap_test::shared_path("data/cmu/subjects/16");
  const fs::path tmp = fs::temp_directory_path() / ("lieshape_bvh_reroot_" + std::to_string(::getpid()));
  fs::create_directories(tmp);
  auto r = run_cli("convert " + d + "/16.asf " + d + "/16_16.amc --start 0 --end 140 --names cmu-bvh --extra-root Ref "
                   "--six-channels --out " + (tmp / "ref.bvh").string());
  ASSERT_EQ(r.status, 0) << r.out;
  const std::string bvh = slurp(tmp / "ref.bvh");
  for (const bool rotating : {false, true}) {
    // Ref's six channels lead each frame line: give them a pose (and a turn that grows per frame).
    std::istringstream in(bvh);
    std::string out, line;
    bool motion = false;
    int frame = 0;
    while (std::getline(in, line)) {
      if (motion) {
        std::istringstream values(line);
        std::string skip;
        for (int k = 0; k < 6; ++k) values >> skip;
        std::string rest;
        std::getline(values, rest);
        line = "10 -3 5 " + std::to_string(rotating ? 0.5 * frame : 30.0) + " 20 -10" + rest;
        ++frame;
      }
      if (line.rfind("Frame Time:", 0) == 0) motion = true;
      out += line + "\n";
    }
    const std::string name = rotating ? "rot" : "static";
    std::ofstream(tmp / (name + ".bvh")) << out;
    r = run_cli("convert " + (tmp / (name + ".bvh")).string() + " --out " + (tmp / (name + ".amc")).string());
    ASSERT_EQ(r.status, 0) << r.out;
    EXPECT_NE(r.out.find("the joints above 'Hips' (the hips) are folded into the ASF root"), std::string::npos) << r.out;
    using namespace lieshape::mocap;
    const auto clip = parse_clip("", "", out, name + ".bvh");
    const Skeleton b = parse_asf(slurp(tmp / (name + ".asf")), name + ".asf");
    const Motion mb = parse_amc(slurp(tmp / (name + ".amc")), name + ".amc", b);
    ASSERT_EQ(mb.frames(), 140);
    ASSERT_EQ(b.size() + 1, clip.skeleton.size());  // Ref is gone
    double worst = 0;
    for (int f = 0; f < 140; f += 13) {
      const auto pa = forward_kinematics(clip.skeleton, clip.motion, f), pb = forward_kinematics(b, mb, f);
      for (int k = 1; k < clip.skeleton.size(); ++k) {
        const std::string& n = clip.skeleton.bones[static_cast<size_t>(k)].name;
        const int kb = n == "Hips" ? 0 : b.find_bone(n);
        ASSERT_GE(kb, 0) << n;
        worst = std::max(worst, (pa[k].start - pb[kb].start).norm() + (pa[k].rotation - pb[kb].rotation).norm());
      }
    }
    EXPECT_LT(worst, 1e-9) << name;
    {
      std::ofstream m(tmp / "m.tsv");
      m << "label\tamc\tasf\nA\t" << name << ".bvh\t-\nA\t" << name << ".amc\t" << name << ".asf\nB\t" << d
        << "/16_05.amc\t" << d << "/16.asf\n";
    }
    for (const std::string curves : {"", " --curves poses"}) {
      r = run_cli("distances --manifest " + (tmp / "m.tsv").string() + curves + " --quiet --out " + (tmp / "D.csv").string());
      ASSERT_EQ(r.status, 0) << r.out;
      const auto D = lieshape::analysis::parse_distance_csv(slurp(tmp / "D.csv"), "D.csv");
      EXPECT_LT(D.values(0, 1), 1e-9 * D.values(0, 2)) << name << curves;
      EXPECT_NEAR(D.values(0, 2), D.values(1, 2), 1e-9 * D.values(0, 2)) << name << curves;
    }
  }
  // An AMC states no frame rate: converting a 30 Hz BVH says how to keep it.
  r = run_cli("convert " + d + "/16.asf " + d + "/16_16.amc --end 80 --frame-step 4 --out " + (tmp / "b30.bvh").string());
  ASSERT_EQ(r.status, 0) << r.out;
  r = run_cli("convert " + (tmp / "b30.bvh").string() + " --out " + (tmp / "b30.amc").string());
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("read as 120 Hz, but this clip has 30 frames per second (convert it back with --frame-rate 30)"),
            std::string::npos) << r.out;
  // A joint beside the chain above the hips cannot be kept: refused, naming it.
  std::ofstream(tmp / "prop.bvh") << "HIERARCHY\nROOT Ref\n{\nOFFSET 0 0 0\nCHANNELS 0\nJOINT Hips\n{\nOFFSET 0 1 0\n"
                                     "CHANNELS 6 Xposition Yposition Zposition Zrotation Yrotation Xrotation\n"
                                     "JOINT LeftUpLeg\n{\nOFFSET 1 0 0\nCHANNELS 3 Zrotation Yrotation Xrotation\n"
                                     "End Site\n{\nOFFSET 0 -1 0\n}\n}\n}\nJOINT Prop\n{\nOFFSET 2 0 0\n"
                                     "CHANNELS 3 Zrotation Yrotation Xrotation\nEnd Site\n{\nOFFSET 0 1 0\n}\n}\n}\n"
                                     "MOTION\nFrames: 2\nFrame Time: 0.01\n0 0 0 0 0 0 0 0 0 0 0 0\n0 0 0 1 2 3 4 5 6 7 8 9\n";
  r = run_cli("convert " + (tmp / "prop.bvh").string() + " --out " + (tmp / "prop.amc").string());
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.out.find("with other joints below them ('Prop')"), std::string::npos) << r.out;
  // --extra-root naming an existing joint would write a BVH nobody can read: refused.
  r = run_cli("convert " + d + "/16.asf " + d + "/16_16.amc --end 20 --extra-root lfemur --out " + (tmp / "x.bvh").string());
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.out.find("joint name 'lfemur' would be written twice (it is the extra root's name too"), std::string::npos) << r.out;
  fs::remove_all(tmp);
}

TEST(BvhCli, ConvertRefusesToOverwriteItsInputsAndChecksExtensionsAndFrameRate) {
  if (!fs::exists(LIESHAPE_CLI_PATH)) GTEST_SKIP() << "CLI not built: " << LIESHAPE_CLI_PATH;
  const std::string d = mocap_test::shared_path("data/cmu/subjects/16");
  MOCAP_SHARED_TEXT("data/cmu/subjects/16/16.asf", asf_text);
  const fs::path tmp = fs::temp_directory_path() / ("lieshape_convert_guard_" + std::to_string(::getpid()));
  fs::create_directories(tmp);
  fs::copy_file(d + "/16.asf", tmp / "16.asf");
  fs::copy_file(d + "/16_16.amc", tmp / "16_16.amc");
  const std::string asf = (tmp / "16.asf").string(), amc = (tmp / "16_16.amc").string();
  const std::string amc_text = slurp(amc);
  const auto refused = [&](const std::string& args, const std::string& message) {
    const auto r = run_cli("convert " + args);
    EXPECT_NE(r.status, 0) << args;
    EXPECT_NE(r.out.find(message), std::string::npos) << args << "\n" << r.out;
  };
  refused(asf + " " + amc + " --end 20 --out " + amc, "must be a .bvh file");
  refused(asf + " " + amc + " --end 20 --out " + (tmp / "x").string(), "must be a .bvh file");
  refused(amc + " " + asf + " --out " + (tmp / "x.bvh").string(), "give the skeleton first");
  refused(asf + " " + amc + " --end 20 --frame-rate -5 --out " + (tmp / "x.bvh").string(), "--frame-rate");
  // Files its own reader would refuse are not written: a frame time outside 1e-5 to 60 s; an empty
  // --extra-root is refused rather than ignored.
  refused(asf + " " + amc + " --end 20 --frame-rate 1e12 --out " + (tmp / "x.bvh").string(), "outside 1e-5 to 60 s");
  refused(asf + " " + amc + " --end 20 --frame-rate 0.001 --out " + (tmp / "x.bvh").string(), "outside 1e-5 to 60 s");
  refused(asf + " " + amc + " --end 20 --extra-root '' --out " + (tmp / "x.bvh").string(), "--extra-root is empty");
  EXPECT_FALSE(fs::exists(tmp / "x.bvh"));
  const auto one = run_cli("convert " + asf + " " + amc + " --start 5 --end 6 --out " + (tmp / "one.bvh").string());
  EXPECT_EQ(one.status, 0) << one.out;
  EXPECT_NE(one.out.find("holds 1 frame"), std::string::npos) << one.out;
  auto r = run_cli("convert " + asf + " " + amc + " --end 20 --out " + (tmp / "c.bvh").string());
  ASSERT_EQ(r.status, 0) << r.out;
  const std::string bvh = (tmp / "c.bvh").string(), bvh_text = slurp(bvh);
  // The one-frame file is read, and refused where a curve is built, saying so (it said "frame range
  // [0, 1) is not a range of >= 2 frames within [0, 1)").
  std::ofstream(tmp / "one.tsv") << "label\tamc\tasf\nx\t" << (tmp / "one.bvh").string() << "\t-\ny\t" << bvh << "\t-\n";
  const auto single = run_cli("distances --manifest " + (tmp / "one.tsv").string() + " --method dp --quiet --out -");
  EXPECT_NE(single.status, 0) << single.out;
  EXPECT_NE(single.out.find("the clip has 1 frame; a motion curve needs at least 2"), std::string::npos) << single.out;
  refused(bvh + " --out " + bvh, "must be a .amc file");
  refused(bvh + " --out " + (tmp / "c.amc").string() + " --asf " + bvh, "must be a .asf file");
  refused(bvh + " --out " + (tmp / "d.amc").string() + " --asf " + (tmp / "d.amc").string(), "must be a .asf file");
  // The options of the BVH written from ASF + AMC are refused for a BVH input (exit 2), not
  // ignored: --end 10 wrote all 20 frames.
  for (const std::string& only : {"--end 10", "--start 3", "--frame-step 2", "--frame-rate 30", "--scale 2",
                                  "--order XYZ", "--names mixamo", "--six-channels", "--crlf", "--extra-root Armature"}) {
    const auto ignored = run_cli("convert " + bvh + " " + only + " --out " + (tmp / "e.amc").string());
    EXPECT_EQ(ignored.status, 2 << 8) << only << "\n" << ignored.out;
    EXPECT_NE(ignored.out.find("lieshape: error: convert: " + only.substr(0, only.find(' ')) +
                               " is an option of ASF + AMC -> BVH; a BVH input is converted to ASF + AMC whole"),
              std::string::npos) << only << "\n" << ignored.out;
    EXPECT_FALSE(fs::exists(tmp / "e.amc")) << only;
    EXPECT_FALSE(fs::exists(tmp / "e.asf")) << only;
  }
  // Nothing was overwritten.
  EXPECT_EQ(slurp(amc), amc_text);
  EXPECT_EQ(slurp(asf), asf_text);
  EXPECT_EQ(slurp(bvh), bvh_text);
  fs::remove_all(tmp);
}

// Flag values out of range are option errors (exit status 2, naming the flag: it said "frame_step
// must be >= 1" with status 1); a --scale whose lengths are no longer finite is refused, and nothing
// is written (it wrote OFFSET inf); the frame-rate note on BVH -> AMC is for a rate of its own only.
TEST(BvhCli, ConvertFlagsOutOfRangeAndLengthsBeyondNumbers) {
  if (!fs::exists(LIESHAPE_CLI_PATH)) GTEST_SKIP() << "CLI not built: " << LIESHAPE_CLI_PATH;
  MOCAP_SHARED_TEXT("data/cmu/subjects/16/16.asf", asf_text);
  const std::string d = mocap_test::shared_path("data/cmu/subjects/16");
  const std::string in = d + "/16.asf " + d + "/16_16.amc --end 20";
  const fs::path tmp = fs::temp_directory_path() / ("lieshape_convert_flags_" + std::to_string(::getpid()));
  fs::create_directories(tmp);
  const std::string out = " --out " + (tmp / "x.bvh").string();
  for (const auto& [flag, message] : std::vector<std::pair<std::string, std::string>>{
           {"--frame-step 0", "--frame-step: must be >= 1, got 0"},
           {"--start -1", "--start: must be >= 0, got -1"},
           {"--end -2", "--end: must be >= -1, got -2"},
           {"--frame-rate -1", "--frame-rate: must be a finite number >= 0, got -1"},
           {"--frame-rate nan", "--frame-rate: must be a finite number >= 0, got nan"},
           {"--scale -1", "--scale: must be a finite number > 0, got -1"},
           {"--scale 0", "--scale: must be a finite number > 0, got 0"},
           {"--scale inf", "--scale: must be a finite number > 0, got inf"}}) {
    const auto r = run_cli("convert " + in + " " + flag + out);
    EXPECT_EQ(r.status, 2 * 256) << flag << "\n" << r.out;
    EXPECT_NE(r.out.find(message), std::string::npos) << flag << "\n" << r.out;
  }
  const auto big = run_cli("convert " + in + " --scale 1e308" + out);
  EXPECT_EQ(big.status, 256) << big.out;
  EXPECT_NE(big.out.find("the length scale 1e308 makes the OFFSET of joint 'ltibia' infinity, which a BVH file "
                         "cannot hold; choose a smaller scale"),
            std::string::npos)
      << big.out;
  EXPECT_FALSE(fs::exists(tmp / "x.bvh"));
  // A large scale whose lengths stay finite is written and read back.
  ASSERT_EQ(run_cli("convert " + in + " --scale 1e100" + out).status, 0);
  EXPECT_EQ(run_cli("joints " + (tmp / "x.bvh").string()).status, 0);
  // BVH -> AMC: CMU's BVH conversions write Frame Time .008333 (120.0048 Hz): no note. 29.97 Hz: a
  // note with the rate as people write it.
  ASSERT_EQ(run_cli("convert " + in + " --out " + (tmp / "c.bvh").string()).status, 0);
  std::string bvh = slurp(tmp / "c.bvh");
  const size_t at = bvh.find("Frame Time:");
  ASSERT_NE(at, std::string::npos);
  const size_t eol = bvh.find('\n', at);
  for (const auto& [frame_time, note] : std::vector<std::pair<std::string, std::string>>{
           {".008333", ""}, {"0.0333667", "this clip has 29.97 frames per second (convert it back with --frame-rate 29.97)"}}) {
    std::ofstream(tmp / "t.bvh") << bvh.substr(0, at) + "Frame Time: " + frame_time + bvh.substr(eol);
    const auto r = run_cli("convert " + (tmp / "t.bvh").string() + " --out " + (tmp / "t.amc").string());
    ASSERT_EQ(r.status, 0) << r.out;
    if (note.empty()) EXPECT_EQ(r.out.find("note"), std::string::npos) << frame_time << "\n" << r.out;
    else EXPECT_NE(r.out.find(note), std::string::npos) << frame_time << "\n" << r.out;
  }
  fs::remove_all(tmp);
}

// convert --joint-map: a Z-up BVH whose joint names only the map knows (j0, j1, ...) is written
// as an upright ASF/AMC, the same poses as the clip it came from; without the map it stays Z up.
TEST(BvhCli, ConvertWithAJointMapReadsTheWorldAxesThroughIt) {
  if (!fs::exists(LIESHAPE_CLI_PATH)) GTEST_SKIP() << "CLI not built: " << LIESHAPE_CLI_PATH;
  using namespace lieshape::mocap;
  MOCAP_SHARED_TEXT("data/cmu/subjects/16/16.asf", asf_text);
  MOCAP_SHARED_TEXT("data/cmu/subjects/16/16_16.amc", amc_text);
  const Skeleton a = parse_asf(asf_text, "16.asf");
  const Motion ma = parse_amc(amc_text, "16_16.amc", a);
  const fs::path tmp = fs::temp_directory_path() / ("lieshape_bvh_map_" + std::to_string(::getpid()));
  fs::create_directories(tmp);
  BvhWriteOptions w;
  w.range = {0, 40};
  std::string map;
  for (int k = 0; k < a.size(); ++k) {
    w.names[a.bones[static_cast<size_t>(k)].name] = "j" + std::to_string(k);
    map += a.bones[static_cast<size_t>(k)].name + "\tj" + std::to_string(k) + "\n";
  }
  std::ofstream(tmp / "zup.bvh") << lieshape::testutil::bvh_text(
      with_world_axes(parse_bvh(write_bvh(a, ma, w), "y.bvh"), lieshape::testutil::y_up_to_z_up()));
  std::ofstream(tmp / "map.tsv") << map;
  std::string said;
  const auto worst_against_source = [&](const std::string& extra) {
    const auto r = run_cli("convert " + (tmp / "zup.bvh").string() + extra + " --out " + (tmp / "back.amc").string());
    EXPECT_EQ(r.status, 0) << r.out;
    said = r.out;
    const Skeleton b = parse_asf(slurp(tmp / "back.asf"), "back.asf");
    const Motion mb = parse_amc(slurp(tmp / "back.amc"), "back.amc", b);
    double worst = 0;
    for (int f = 0; f < 40; f += 9) {
      const auto pa = forward_kinematics(a, ma, f), pb = forward_kinematics(b, mb, f);
      for (int k = 0; k < a.size(); ++k) {
        const int kb = b.find_bone(k == 0 ? std::string("root") : "j" + std::to_string(k));  // an ASF root is "root"
        EXPECT_GE(kb, 0) << k;
        if (kb >= 0) worst = std::max(worst, (pa[k].start - pb[kb].start).norm() + (pa[k].rotation - pb[kb].rotation).norm());
      }
    }
    return worst;
  };
  EXPECT_LT(worst_against_source(" --joint-map " + (tmp / "map.tsv").string()), 1e-9);
  EXPECT_EQ(said.find("warning"), std::string::npos) << said;
  // The ASF/AMC it wrote keeps the rig's names but calls its root "root", as every ASF does: it
  // reads back with the same map (whose root line names j0), at distance 0 from the BVH file.
  std::ofstream(tmp / "pair.tsv") << "label\tamc\tasf\nz\tzup.bvh\t-\nback\tback.amc\tback.asf\n";
  {
    const auto d = run_cli("distances --manifest " + (tmp / "pair.tsv").string() + " --joint-map " +
                           (tmp / "map.tsv").string() + " --quiet --out " + (tmp / "D.csv").string());
    ASSERT_EQ(d.status, 0) << d.out;
    std::istringstream csv(slurp(tmp / "D.csv"));
    std::string header, row;
    std::getline(csv, header);
    std::getline(csv, row);
    EXPECT_LT(std::stod(row.substr(row.rfind(',') + 1)), 1e-9) << row;
  }
  // Without it the axes cannot be read, and convert says so (it used to write the file silently).
  EXPECT_GT(worst_against_source(""), 0.5);
  EXPECT_NE(said.find("convert: warning: " + (tmp / "zup.bvh").string() +
                      ": its world axes could not be read from its rest pose (no head (or neck, or thorax) was found among its joints)"),
            std::string::npos)
      << said;
  // A map line the hierarchy check drops is named (the file is written without it).
  {  // lfemur on the head's joint (and no head line, a joint stands for one canonical joint)
    std::string bad = map;
    const size_t at = bad.find("lfemur\t");
    bad.replace(at, bad.find('\n', at) - at, "lfemur\tj" + std::to_string(a.find_bone("head")));
    bad.erase(bad.find("head\t"), bad.find('\n', bad.find("head\t")) - bad.find("head\t") + 1);
    std::ofstream(tmp / "knee.tsv") << bad;
  }
  const auto dropped = run_cli("convert " + (tmp / "zup.bvh").string() + " --joint-map " + (tmp / "knee.tsv").string() +
                               " --out " + (tmp / "k.amc").string());
  EXPECT_NE(dropped.out.find("convert: warning: " + (tmp / "zup.bvh").string() + ": the mapping's lfemur -> 'j"),
            std::string::npos)
      << dropped.out;
  EXPECT_NE(dropped.out.find("(" + (tmp / "knee.tsv").string() + " line "), std::string::npos) << dropped.out;
  // A map for another skeleton, and a map for an ASF input, are refused by name.
  std::ofstream(tmp / "other.tsv") << "lfemur\tthigh.L\n";
  auto r = run_cli("convert " + (tmp / "zup.bvh").string() + " --joint-map " + (tmp / "other.tsv").string() + " --out " +
                   (tmp / "x.amc").string());
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.out.find("names no joint of"), std::string::npos) << r.out;
  const std::string d = mocap_test::shared_path("data/cmu/subjects/16");
  r = run_cli("convert " + d + "/16.asf " + d + "/16_16.amc --joint-map " + (tmp / "map.tsv").string() + " --out " +
              (tmp / "x.bvh").string());
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.out.find("--joint-map reads a BVH input's joints"), std::string::npos) << r.out;
  fs::remove_all(tmp);
}

// --joints available on skeletons that have few of the preset's joints: computed, with a note of
// how many joints are compared (a hips-and-spine BVH: the root alone; 0-distance matrices looked
// like a result before).
TEST(BvhCli, JointsAvailableSaysHowManyJointsItCompares) {
  if (!fs::exists(LIESHAPE_CLI_PATH)) GTEST_SKIP() << "CLI not built: " << LIESHAPE_CLI_PATH;
  const fs::path tmp = fs::temp_directory_path() / ("lieshape_joints_available_" + std::to_string(::getpid()));
  fs::create_directories(tmp);
  for (int s : {1, 2}) {
    std::ofstream f(tmp / ("c" + std::to_string(s) + ".bvh"));
    f << "HIERARCHY\nROOT Hips\n{\nOFFSET 0 0 0\nCHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation\n"
         "JOINT Spine\n{\nOFFSET 0 10 0\nCHANNELS 3 Zrotation Xrotation Yrotation\nEnd Site\n{\nOFFSET 0 10 0\n}\n}\n}\n"
         "MOTION\nFrames: 3\nFrame Time: 0.0333333\n";
    for (int k = 0; k < 3; ++k)
      f << "0 0 0 " << k * s << ' ' << 2 * k * s << ' ' << 3 * k << ' ' << 4 * k << ' ' << 5 * k * s << ' ' << 6 * k << '\n';
  }
  std::ofstream(tmp / "m.tsv") << "label\tamc\tasf\na\tc1.bvh\t-\nb\tc2.bvh\t-\n";
  const auto r = run_cli("distances --quiet --joints available --manifest " + (tmp / "m.tsv").string() + " --out -");
  EXPECT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("note: --joints available compares 1 of the 21 joints asked for"), std::string::npos) << r.out;
  fs::remove_all(tmp);
}

TEST(BvhCli, AManifestWithoutFrameRangesUsesWholeFiles) {
  if (!fs::exists(LIESHAPE_CLI_PATH)) GTEST_SKIP() << "CLI not built: " << LIESHAPE_CLI_PATH;
  const std::string d = mocap_test::shared_path("data/cmu/subjects/16");
  MOCAP_SHARED_TEXT("data/cmu/subjects/16/16.asf", asf_text);
  using namespace lieshape::mocap;
  const Skeleton sk = parse_asf(asf_text, "16.asf");
  const fs::path tmp = fs::temp_directory_path() / ("lieshape_whole_manifest_" + std::to_string(::getpid()));
  fs::create_directories(tmp);
  const std::vector<std::string> clips = {"16_05", "16_16", "16_35"};
  {
    std::ofstream ranges(tmp / "ranges.tsv"), dashes(tmp / "dashes.tsv"), three(tmp / "three.tsv");
    ranges << "label\tamc\tasf\tstart\tend\n";
    dashes << "label\tamc\tasf\tstart\tend\n";
    three << "label\tamc\tasf\n";
    for (const std::string& c : clips) {
      const int frames = parse_amc(slurp(d + "/" + c + ".amc"), c + ".amc", sk).frames();
      const std::string row = "M\t" + d + "/" + c + ".amc\t" + d + "/16.asf";
      ranges << row << "\t0\t" << frames << "\n";
      dashes << row << "\t-\t-\n";
      three << row << "\n";
    }
  }
  std::string expected;
  for (const char* m : {"ranges", "dashes", "three"}) {
    const auto r = run_cli(std::string("distances --manifest ") + (tmp / (std::string(m) + ".tsv")).string() +
                           " --quiet --out " + (tmp / (std::string(m) + ".csv")).string());
    ASSERT_EQ(r.status, 0) << m << ": " << r.out;
    const std::string out = slurp(tmp / (std::string(m) + ".csv"));
    if (expected.empty()) expected = out;
    EXPECT_EQ(out, expected) << m;  // whole files = the explicit ranges [0, frames), byte for byte
  }
  fs::remove_all(tmp);
}

}  // namespace

namespace {

// The numbers of a text (CSV or TSV cells, Markdown table cells), in order.
std::vector<double> numbers_in(const std::string& text) {
  std::vector<double> out;
  for (size_t i = 0; i < text.size();) {
    char* end = nullptr;
    const double v = std::strtod(text.c_str() + i, &end);
    const size_t used = static_cast<size_t>(end - (text.c_str() + i));
    if (used > 0 && (i == 0 || std::string(",\t| \n").find(text[i - 1]) != std::string::npos)) {
      out.push_back(v);
      i += used;
    } else {
      ++i;
    }
  }
  return out;
}

}  // namespace

// mean, modes and evaluate take --joint-map as distances and search do: BVH exports whose joint
// names only a map knows (j0, j1, ...) give the numbers of their ASF/AMC sources; without the map
// they are refused (mean, modes) or their candidate fails (evaluate).
TEST(BvhCli, MeanModesAndEvaluateTakeAJointMap) {
  if (!fs::exists(LIESHAPE_CLI_PATH)) GTEST_SKIP() << "CLI not built: " << LIESHAPE_CLI_PATH;
  using namespace lieshape::mocap;
  const fs::path tmp = fs::temp_directory_path() / ("lieshape_bvh_map_study_" + std::to_string(::getpid()));
  fs::create_directories(tmp);
  const std::string cmu = mocap_test::shared_path("data/cmu/subjects");
  struct Row {
    const char* label;
    const char* subject;
    const char* clip;
  };
  const std::vector<Row> rows = {{"Walk", "16", "16_16"}, {"Run", "16", "16_45"}, {"Walk", "35", "35_12"},
                                 {"Run", "35", "35_26"},  {"Jump", "13", "13_11"}, {"Jump", "13", "13_13"}};
  std::string asf_manifest = "label\tamc\tasf\tstart\tend\n", bvh_manifest = "label\tamc\tasf\n", map;
  for (const Row& row : rows) {
    const std::string dir = cmu + "/" + row.subject + "/";
    MOCAP_SHARED_TEXT(std::string("data/cmu/subjects/") + row.subject + "/" + row.subject + ".asf", asf_text);
    const Skeleton s = parse_asf(asf_text, "x.asf");
    std::string amc_text;
    ASSERT_TRUE(mocap_test::read_file(dir + row.clip + ".amc", amc_text));
    BvhWriteOptions w;
    w.range = {0, 40};
    std::string this_map;
    for (int k = 0; k < s.size(); ++k) {
      w.names[s.bones[static_cast<size_t>(k)].name] = "j" + std::to_string(k);
      this_map += s.bones[static_cast<size_t>(k)].name + "\tj" + std::to_string(k) + "\n";
    }
    ASSERT_TRUE(map.empty() || map == this_map) << "the subjects' ASF files list their bones alike";
    map = this_map;
    std::ofstream(tmp / (std::string(row.clip) + ".bvh")) << write_bvh(s, parse_amc(amc_text, "x.amc", s), w);
    asf_manifest += std::string(row.label) + "\t" + dir + row.clip + ".amc\t" + dir + row.subject + ".asf\t0\t40\n";
    bvh_manifest += std::string(row.label) + "\t" + row.clip + ".bvh\t-\n";
  }
  std::ofstream(tmp / "asf.tsv") << asf_manifest;
  std::ofstream(tmp / "bvh.tsv") << bvh_manifest;
  std::ofstream(tmp / "map.tsv") << map;
  const auto same_numbers = [](const std::string& a, const std::string& b, double tol, const std::string& what) {
    const std::vector<double> x = numbers_in(a), y = numbers_in(b);
    ASSERT_EQ(x.size(), y.size()) << what << "\n" << a << "\n" << b;
    ASSERT_GT(x.size(), 4u) << what;
    for (size_t i = 0; i < x.size(); ++i) EXPECT_NEAR(x[i], y[i], tol * std::max(1.0, std::abs(x[i]))) << what << " #" << i;
  };
  for (const char* manifest : {"asf", "bvh"}) {
    const std::string m = (tmp / (std::string(manifest) + ".tsv")).string(), out = (tmp / manifest).string();
    // (A map that names no joint of any clip is refused: the ASF rows go without it.)
    const std::string with_map = std::string(manifest) == "bvh" ? " --joint-map " + (tmp / "map.tsv").string() : "";
    auto r = run_cli("mean --manifest " + m + " --label Walk --quiet --out " + out + "_mean.csv" + with_map);
    ASSERT_EQ(r.status, 0) << r.out;
    r = run_cli("modes --manifest " + m + " --components 1 --quiet --out " + out + "_modes" + with_map);
    ASSERT_EQ(r.status, 0) << r.out;
    r = run_cli("evaluate --manifest " + m + " --candidates dp:default --pca 2 --threads 1 --quiet --out " + out +
                "_eval.md" + with_map);
    ASSERT_EQ(r.status, 0) << r.out;
  }
  const auto body = [](std::string t) { return t.substr(t.find('\n') + 1); };  // mean.csv's first line names it
  same_numbers(body(slurp(tmp / "asf_mean.csv")), body(slurp(tmp / "bvh_mean.csv")), 1e-9, "mean");
  same_numbers(slurp(tmp / "asf_modes" / "pca.tsv"), slurp(tmp / "bvh_modes" / "pca.tsv"), 1e-9, "modes");
  const auto table = [](std::string t) {  // the report's candidate row (its time column left out)
    const size_t at = t.find("| dp:default |");
    const std::string row = t.substr(at, t.find('\n', at) - at);
    return row.substr(0, row.rfind('|', row.size() - 2));
  };
  same_numbers(table(slurp(tmp / "asf_eval.md")), table(slurp(tmp / "bvh_eval.md")), 0.0, "evaluate");
  // Without the map: refused, naming the joints.
  const std::string m = (tmp / "bvh.tsv").string();
  auto r = run_cli("mean --manifest " + m + " --label Walk --quiet --out " + (tmp / "x.csv").string());
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.out.find("the skeleton has no joint for"), std::string::npos) << r.out;
  r = run_cli("evaluate --manifest " + m + " --candidates dp:default --pca 2 --quiet");
  EXPECT_NE(r.out.find("| dp:default | failed:"), std::string::npos) << r.out;
  // An empty --joint-map is refused, not read as no map.
  const auto empty = run_cli("distances --manifest " + m + " --joint-map '' --quiet --out " + (tmp / "e.csv").string());
  EXPECT_NE(empty.status, 0);
  EXPECT_NE(empty.out.find("--joint-map: needs the mapping file's path, got ''"), std::string::npos) << empty.out;
  // Every candidate failed: said on stderr despite --quiet, and the exit status is not 0.
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.out.find("lieshape evaluate: dp:default failed: "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("none of the 1 candidates could be computed"), std::string::npos) << r.out;
  fs::remove_all(tmp);
}
