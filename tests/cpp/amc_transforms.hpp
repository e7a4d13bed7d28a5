#pragma once
// Transformed copies of real ASF/AMC texts for the invariance tests (issue 11): the AMC's root
// turned by a yaw, left and right channels swapped (mirror), the ASF's bone lengths scaled, the
// AMC resampled in time. Everything works on the text, as a user's edited file would.
#include <cmath>
#include <cstdio>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "mocap/heading.hpp"
#include "mocap/mirror.hpp"
#include "mocap/skeleton.hpp"

namespace lieshape::testutil {

struct AmcText {
  std::vector<std::string> header;  // lines before the first frame number
  using Line = std::pair<std::string, std::vector<double>>;
  std::vector<std::vector<Line>> frames;
};

inline AmcText read_amc_text(const std::string& text) {
  AmcText out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) continue;
    if (line[0] == '#' || line[0] == ':') {
      out.header.push_back(line);
      continue;
    }
    std::istringstream fields(line);
    std::string first;
    fields >> first;
    if (std::isdigit(static_cast<unsigned char>(first[0]))) {
      out.frames.emplace_back();
      continue;
    }
    std::vector<double> values;
    for (double v; fields >> v;) values.push_back(v);
    out.frames.back().push_back({first, values});
  }
  return out;
}

inline std::string write_amc_text(const AmcText& amc) {
  std::string out;
  for (const auto& h : amc.header) out += h + "\n";
  char buf[40];
  for (size_t f = 0; f < amc.frames.size(); ++f) {
    out += std::to_string(f + 1) + "\n";
    for (const auto& [bone, values] : amc.frames[f]) {
      out += bone;
      for (double v : values) {
        std::snprintf(buf, sizeof buf, " %.17g", v);
        out += buf;
      }
      out += "\n";
    }
  }
  return out;
}

/// The whole recording turned about the vertical axis by `yaw` radians: root orientation
/// R -> Y R and root position t -> Y t. Needs the CMU root (order TX TY TZ RX RY RZ, axis
/// XYZ, orientation 0 0 0, so R = Rz Ry Rx of its angles).
inline AmcText turn_root(AmcText amc, double yaw) {
  const double deg = M_PI / 180.0;
  const Eigen::Matrix3d Y = mocap::yaw_rotation(yaw);
  for (auto& frame : amc.frames)
    for (auto& [bone, v] : frame) {
      if (bone != "root") continue;
      const Eigen::Vector3d t = Y * Eigen::Vector3d(v[0], v[1], v[2]);
      const Eigen::Matrix3d R = Y * mocap::rotation_about(mocap::Axis::Z, v[5] * deg) *
                                mocap::rotation_about(mocap::Axis::Y, v[4] * deg) *
                                mocap::rotation_about(mocap::Axis::X, v[3] * deg);
      // R = Rz(c) Ry(b) Rx(a): R20 = -sin b, R21 = cos b sin a, R22 = cos b cos a, R10 = sin c cos b.
      const double b = std::asin(-R(2, 0)), a = std::atan2(R(2, 1), R(2, 2)), c = std::atan2(R(1, 0), R(0, 0));
      v = {t[0], t[1], t[2], a / deg, b / deg, c / deg};
    }
  return amc;
}

/// Left and right swapped (mocap/mirror.hpp): each bone takes its partner's values with ry and
/// rz (and the root's tx) negated.
inline AmcText mirror_amc(AmcText amc, const mocap::Skeleton& skeleton) {
  for (auto& frame : amc.frames) {
    std::vector<AmcText::Line> swapped;
    for (const auto& [bone, v] : frame) {
      const std::string partner = mocap::mirror_joint_name(bone);
      const mocap::Bone& b = skeleton.bones[static_cast<size_t>(skeleton.bone_index(partner))];
      std::vector<double> w = v;
      for (size_t d = 0; d < b.dofs.size(); ++d)
        if (b.dofs[d] == mocap::Dof::RY || b.dofs[d] == mocap::Dof::RZ || b.dofs[d] == mocap::Dof::TX) w[d] = -w[d];
      swapped.push_back({partner, w});
    }
    frame = swapped;
  }
  return amc;
}

/// The recording resampled to `frames` frames over the same time span: every value linearly
/// interpolated between the neighbouring frames (angles unwrapped, so a step from 179 to -179
/// degrees interpolates through 180).
inline AmcText resample_amc(const AmcText& amc, int frames) {
  AmcText out;
  out.header = amc.header;
  const int n = static_cast<int>(amc.frames.size());
  for (int j = 0; j < frames; ++j) {
    const double t = double(j) * (n - 1) / (frames - 1);
    const int k = std::min(static_cast<int>(t), n - 2);
    const double u = t - k;
    std::vector<AmcText::Line> frame = amc.frames[static_cast<size_t>(k)];
    for (size_t l = 0; l < frame.size(); ++l)
      for (size_t d = 0; d < frame[l].second.size(); ++d) {
        const double a = amc.frames[static_cast<size_t>(k)][l].second[d];
        const double b = amc.frames[static_cast<size_t>(k) + 1][l].second[d];
        const double step = std::remainder(b - a, 360.0);  // translations move far less than 180 units per frame
        frame[l].second[d] = a + u * step;
      }
    out.frames.push_back(frame);
  }
  return out;
}

/// The ASF with every bone length (the `length` lines after :bonedata) multiplied by `factor`.
inline std::string scale_asf_lengths(const std::string& asf, double factor) {
  std::istringstream in(asf);
  std::string out;
  bool bonedata = false;
  for (std::string line; std::getline(in, line);) {
    if (line.rfind(":bonedata", 0) == 0) bonedata = true;
    std::istringstream fields(line);
    std::string key;
    double value = 0.0;
    if (bonedata && (fields >> key) && key == "length" && (fields >> value)) {
      char buf[64];
      std::snprintf(buf, sizeof buf, "     length %.17g", value * factor);
      line = buf;
    }
    out += line + "\n";
  }
  return out;
}

}  // namespace lieshape::testutil
