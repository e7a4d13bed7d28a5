#pragma once
// A parsed BVH clip written back as BVH text, for tests that build files other tools write
// (other world axes, other joint names) from a parsed clip.
#include <functional>
#include <sstream>
#include <string>

#include "mocap/bvh_clip.hpp"

namespace lieshape::testutil {

/// The world change that turns a Y-up file into a Z-up one: Rx(90 degrees), (x, y, z) -> (x, -z, y).
inline mocap::Matrix3 y_up_to_z_up() {
  mocap::Matrix3 R;
  R << 1, 0, 0, 0, 0, -1, 0, 1, 0;
  return R;
}

// A parsed BVH clip written back as BVH text (17 significant digits).
inline std::string bvh_text(const mocap::BvhClip& c) {
  std::ostringstream s;
  s.precision(17);
  const auto vec = [&](const mocap::Vector3& v) { s << v.x() << ' ' << v.y() << ' ' << v.z() << '\n'; };
  s << "HIERARCHY\n";
  const std::function<void(int)> joint = [&](int j) {
    const mocap::BvhJoint& J = c.joints[static_cast<size_t>(j)];
    s << (J.parent < 0 ? "ROOT " : "JOINT ") << J.name << "\n{\nOFFSET ";
    vec(J.offset);
    s << "CHANNELS " << J.channels.size();
    for (mocap::BvhChannel ch : J.channels) s << ' ' << mocap::to_string(ch);
    s << '\n';
    for (int k : J.children) joint(k);
    for (const mocap::Vector3& e : J.end_sites) {
      s << "End Site\n{\nOFFSET ";
      vec(e);
      s << "}\n";
    }
    s << "}\n";
  };
  joint(0);
  s << "MOTION\nFrames: " << c.frame_count << "\nFrame Time: " << c.frame_time << '\n';
  const int n = c.channels_per_frame();
  for (int f = 0; f < c.frame_count; ++f)
    for (int k = 0; k < n; ++k) s << c.values[static_cast<size_t>(f) * n + k] << (k + 1 < n ? ' ' : '\n');
  return s.str();
}

}  // namespace lieshape::testutil
