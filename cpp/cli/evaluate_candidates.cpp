#include "cli/evaluate_candidates.hpp"

#include <algorithm>
#include <sstream>

#include "core/error.hpp"
#include "mocap/forward_kinematics.hpp"

namespace lieshape::cli {

namespace {

using study::Method;
using study::StudyOptions;

// Extremities of the thesis's 21 joints (noisy markers, small segments).
const std::vector<std::string> kExtremities = {"head", "lwrist", "rwrist", "lfoot", "rfoot"};
// Eight large joints, for log-signature levels whose size grows as dim^L.
const std::vector<std::string> kMajorJoints = {"root",   "thorax", "lfemur",   "rfemur",
                                               "ltibia", "rtibia", "lhumerus", "rhumerus"};

std::vector<std::string> without(std::vector<std::string> v, const std::string& x) {
  v.erase(std::remove(v.begin(), v.end(), x), v.end());
  return v;
}

}  // namespace

// The base every candidate edits: the `default` preset of version 1 (no heading removal,
// sum-of-norms DP energy, no mirror, no time augmentation, 120 samples per second), so that
// candidate names keep their meaning when the preset changes.
static StudyOptions base(Method method) {
  StudyOptions o = study::preset("default", method);
  o.heading = mocap::Heading::Keep;
  o.dp.dp.energy = align::DpEnergy::SumOfNorms;
  o.mirror = false;
  o.logsig.time_augmented = false;
  o.dp.resolution.samples_per_second = 120.0;
  return o;
}

std::vector<Candidate> evaluate_candidates() {
  std::vector<Candidate> c;
  const auto dp = [&](const std::string& name, const std::string& what, auto edit) {
    StudyOptions o = base(Method::Dp);
    edit(o);
    c.push_back({"dp:" + name, "dp", what, o, "", "", 0.5});
  };
  const auto ls = [&](const std::string& name, const std::string& what, auto edit) {
    StudyOptions o = base(Method::LogSignature);
    edit(o);
    c.push_back({"logsig:" + name, "logsig", what, o, "", "", 0.5});
  };
  const auto keep = [](StudyOptions&) {};
  const auto heading = [](StudyOptions& o) { o.heading = mocap::Heading::RemoveInitial; };
  // Metres: CMU ASF units are 1/0.45 in (forward_kinematics.hpp: 0.0254 / 0.45).
  const double metres = 0.0;  // each clip in metres, by its units (StudyOptions::pose_length_scale)

  c.push_back({"dp:thesis", "dp", "the thesis's code (23 slots, Frobenius SRVT, quirks)",
               study::preset("thesis", Method::Dp), "", "", 0.5});
  dp("default", "preset default version 1: 21 joints' local rotations, unit SRVT length, sum-of-norms depth 10", keep);
  dp("default+heading", "default, root heading of the first frame removed", heading);
  dp("default+heading-per-frame", "default, root heading removed at every frame",
     [](StudyOptions& o) { o.heading = mocap::Heading::RemovePerFrame; });
  dp("default-root", "default without the root (heading-free: local rotations only)",
     [](StudyOptions& o) { o.joints = without(o.joints, "root"); });
  dp("default+heading+mirror", "default+heading, and min over the mirrored clip", [](StudyOptions& o) {
    o.heading = mocap::Heading::RemoveInitial;
    o.mirror = true;
  });
  dp("default+heading+extremities-0.5", "default+heading, head/wrists/feet weight 0.5", [](StudyOptions& o) {
    o.heading = mocap::Heading::RemoveInitial;
    for (const auto& j : kExtremities) o.joint_weights[j] = 0.5;
  });
  dp("default+heading+extremities-0.25", "default+heading, head/wrists/feet weight 0.25", [](StudyOptions& o) {
    o.heading = mocap::Heading::RemoveInitial;
    for (const auto& j : kExtremities) o.joint_weights[j] = 0.25;
  });
  dp("default+heading+root-0.5", "default+heading, root weight 0.5", [](StudyOptions& o) {
    o.heading = mocap::Heading::RemoveInitial;
    o.joint_weights["root"] = 0.5;
  });
  dp("default+heading-unit-length", "default+heading without unit SRVT length", [](StudyOptions& o) {
    o.heading = mocap::Heading::RemoveInitial;
    o.unit_length = false;
  });
  dp("default+heading+squared", "default+heading with the squared-L2 DP energy", [](StudyOptions& o) {
    o.heading = mocap::Heading::RemoveInitial;
    o.dp.dp.energy = align::DpEnergy::SquaredL2;
  });
  dp("default+heading+squared+objective",
     "default+heading+squared at 30 per second, reporting the square root of the DP objective instead of d_S*",
     [](StudyOptions& o) {
       o.heading = mocap::Heading::RemoveInitial;
       o.dp.dp.energy = align::DpEnergy::SquaredL2;
       o.dp.resolution.samples_per_second = 30;
       o.dp.distance = align::ReportedDistance::Objective;
     });
  // The resolution policy's rate (align/resolution_policy.hpp) under the shipped DP default: a
  // clip of n frames at 120 Hz is compared at about n / 2 or n / 4 samples.
  for (const int hz : {60, 30})
    dp("default+heading+squared+" + std::to_string(hz) + "hz",
       "default+heading+squared, resolution policy at " + std::to_string(hz) + " samples per second",
       [hz](StudyOptions& o) {
         o.heading = mocap::Heading::RemoveInitial;
         o.dp.dp.energy = align::DpEnergy::SquaredL2;
         o.dp.resolution.samples_per_second = hz;
       });
  dp("default+heading+all-joints", "default+heading with every rotating joint (fingers, toes, ...)",
     [](StudyOptions& o) {
       o.heading = mocap::Heading::RemoveInitial;
       o.joints.clear();
     });
  dp("default+heading+mirror+squared", "default+heading+mirror with the squared-L2 DP energy", [](StudyOptions& o) {
    o.heading = mocap::Heading::RemoveInitial;
    o.mirror = true;
    o.dp.dp.energy = align::DpEnergy::SquaredL2;
  });
  dp("default+heading+mirror+extremities-0.5", "default+heading+mirror, head/wrists/feet weight 0.5",
     [](StudyOptions& o) {
       o.heading = mocap::Heading::RemoveInitial;
       o.mirror = true;
       for (const auto& j : kExtremities) o.joint_weights[j] = 0.5;
     });
  dp("default+heading+mirror+squared+extremities-0.5", "the three changes together", [](StudyOptions& o) {
    o.heading = mocap::Heading::RemoveInitial;
    o.mirror = true;
    o.dp.dp.energy = align::DpEnergy::SquaredL2;
    for (const auto& j : kExtremities) o.joint_weights[j] = 0.5;
  });
  dp("poses+heading-per-frame+mirror", "SE(3) poses per-frame heading, mirror", [&](StudyOptions& o) {
    o.curves = study::CurveKind::JointPoses;
    o.pose_length_scale = metres;
    o.heading = mocap::Heading::RemovePerFrame;
    o.mirror = true;
  });
  dp("poses", "SE(3)^21 world poses of the 21 joints (metres), unit SRVT length", [&](StudyOptions& o) {
    o.curves = study::CurveKind::JointPoses;
    o.pose_length_scale = metres;
  });
  dp("poses+heading", "SE(3) poses relative to the first frame's heading and position", [&](StudyOptions& o) {
    o.curves = study::CurveKind::JointPoses;
    o.pose_length_scale = metres;
    o.heading = mocap::Heading::RemoveInitial;
  });
  dp("poses+heading-per-frame", "SE(3) poses relative to each frame's heading and position", [&](StudyOptions& o) {
    o.curves = study::CurveKind::JointPoses;
    o.pose_length_scale = metres;
    o.heading = mocap::Heading::RemovePerFrame;
  });

  c.push_back({"logsig:thesis", "logsig", "the thesis's code (velocities as points, L3)",
               study::preset("thesis", Method::LogSignature), "", "", 0.5});
  ls("default", "preset default version 1: 21 joints' local rotations, increments, L3", keep);
  ls("default+heading", "default, root heading of the first frame removed", heading);
  ls("default-root", "default without the root", [](StudyOptions& o) { o.joints = without(o.joints, "root"); });
  ls("default+heading+mirror", "default+heading, min over the mirrored clip", [](StudyOptions& o) {
    o.heading = mocap::Heading::RemoveInitial;
    o.mirror = true;
  });
  ls("default+heading+mirror+time", "default+heading+mirror, time augmentation", [](StudyOptions& o) {
    o.heading = mocap::Heading::RemoveInitial;
    o.mirror = true;
    o.logsig.time_augmented = true;
  });
  ls("default+heading+mirror+extremities-0.5", "default+heading+mirror, head/wrists/feet weight 0.5",
     [](StudyOptions& o) {
       o.heading = mocap::Heading::RemoveInitial;
       o.mirror = true;
       for (const auto& j : kExtremities) o.joint_weights[j] = 0.5;
     });
  ls("L3+heading+mirror+lead-lag", "level 3, lead-lag path, mirror", [](StudyOptions& o) {
    o.heading = mocap::Heading::RemoveInitial;
    o.mirror = true;
    o.logsig.lead_lag = true;
  });
  ls("L2+heading", "level 2", [](StudyOptions& o) {
    o.heading = mocap::Heading::RemoveInitial;
    o.logsig.level = 2;
  });
  ls("L1+heading", "level 1 (the total increment)", [](StudyOptions& o) {
    o.heading = mocap::Heading::RemoveInitial;
    o.logsig.level = 1;
  });
  ls("velocities+heading", "velocities eta_k as path points (the thesis's input) on the default curves",
     [](StudyOptions& o) {
       o.heading = mocap::Heading::RemoveInitial;
       o.logsig.input = signature::LogSignatureInput::ThesisVelocityPoints;
     });
  ls("velocities+heading+unit-length", "velocities as points, unit SRVT length", [](StudyOptions& o) {
    o.heading = mocap::Heading::RemoveInitial;
    o.logsig.input = signature::LogSignatureInput::ThesisVelocityPoints;
    o.unit_length = true;
  });
  ls("default+heading+unit-length", "increments, unit SRVT length", [](StudyOptions& o) {
    o.heading = mocap::Heading::RemoveInitial;
    o.unit_length = true;
  });
  ls("default+heading+time", "increments with time augmentation", [](StudyOptions& o) {
    o.heading = mocap::Heading::RemoveInitial;
    o.logsig.time_augmented = true;
  });
  ls("L2+heading+lead-lag", "level 2, lead-lag path", [](StudyOptions& o) {
    o.heading = mocap::Heading::RemoveInitial;
    o.logsig.level = 2;
    o.logsig.lead_lag = true;
  });
  ls("L3+heading+lead-lag", "level 3, lead-lag path", [](StudyOptions& o) {
    o.heading = mocap::Heading::RemoveInitial;
    o.logsig.lead_lag = true;
  });
  ls("major8-L3+heading", "8 large joints, level 3", [](StudyOptions& o) {
    o.heading = mocap::Heading::RemoveInitial;
    o.joints = kMajorJoints;
  });
  ls("major8-L4+heading", "8 large joints, level 4", [](StudyOptions& o) {
    o.heading = mocap::Heading::RemoveInitial;
    o.joints = kMajorJoints;
    o.logsig.level = 4;
  });

  c.push_back({"combined:dp+logsig", "combined", "0.5 dp:default+heading + 0.5 logsig:default+heading (mean-scaled)",
               {}, "dp:default+heading", "logsig:default+heading", 0.5});
  c.push_back({"combined:dp+logsig+mirror", "combined",
               "0.5 dp:default+heading+mirror + 0.5 logsig:default+heading+mirror (mean-scaled)", {},
               "dp:default+heading+mirror", "logsig:default+heading+mirror", 0.5});
  c.push_back({"combined:dp+logsig-0.75", "combined", "0.75 dp:default+heading + 0.25 logsig:default+heading",
               {}, "dp:default+heading", "logsig:default+heading", 0.75});
  return c;
}

std::vector<Candidate> select_candidates(const std::string& list) {
  const std::vector<Candidate> all = evaluate_candidates();
  std::vector<std::string> wanted;
  std::stringstream ss(list);
  for (std::string w; std::getline(ss, w, ',');)
    if (!w.empty()) wanted.push_back(w);
  if (wanted.empty()) throw InvalidArgument("--candidates: empty list");
  std::vector<bool> take(all.size(), false);
  const auto mark = [&](const std::string& name) {
    bool found = false;
    for (size_t i = 0; i < all.size(); ++i)
      if (name == "all" || all[i].name == name || all[i].group == name) take[i] = true, found = true;
    return found;
  };
  for (const std::string& w : wanted)
    if (!mark(w)) {
      std::string names;
      for (const Candidate& c : all) names += " " + c.name;
      throw InvalidArgument("--candidates: unknown candidate or group '" + w + "' (all, dp, logsig, combined or:" +
                            names + ")");
    }
  for (size_t i = 0; i < all.size(); ++i)
    if (take[i] && all[i].group == "combined") mark(all[i].combine_a), mark(all[i].combine_b);
  std::vector<Candidate> out;
  for (size_t i = 0; i < all.size(); ++i)
    if (take[i]) out.push_back(all[i]);
  return out;
}

}  // namespace lieshape::cli
