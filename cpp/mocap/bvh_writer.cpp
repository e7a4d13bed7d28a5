#include "mocap/bvh_writer.hpp"

#include <cctype>
#include <cmath>
#include <cstdio>
#include <set>

#include "core/constants.hpp"
#include "core/error.hpp"
#include "core/frame_rate.hpp"
#include "mocap/forward_kinematics.hpp"

namespace lieshape::mocap {

namespace {

void append_number(std::string& out, double v) {
  char buf[32];
  if (v == 0.0) v = 0.0;  // no "-0"
  std::snprintf(buf, sizeof buf, "%.17g", v);
  out += buf;
}

bool needs_position(const Skeleton& sk, const Bone& b) {
  for (Dof d : b.dofs)
    if (is_translation(d)) return true;
  if (b.parent >= 0)
    for (Dof d : sk.bones[static_cast<size_t>(b.parent)].dofs)
      if (d == Dof::L) return true;
  return false;
}

class Writer {
 public:
  Writer(const Skeleton& sk, const Motion& m, const BvhWriteOptions& o) : sk_(sk), m_(m), o_(o) {}

  std::string write() {
    if (!AxisOrder::parse(o_.rotation_order, listed_))
      throw InvalidArgument("BVH export: rotation order '" + o_.rotation_order + "' is not a permutation of XYZ");
    apply_ = {listed_.third, listed_.second, listed_.first};
    if (o_.frame_step < 1) throw InvalidArgument("BVH export: the frame step must be >= 1, got " + std::to_string(o_.frame_step));
    if (!(o_.frame_rate >= 0.0) || !std::isfinite(o_.frame_rate))
      throw InvalidArgument("BVH export: the frame rate must be a finite number of frames per second > 0 "
                            "(or 0: the clip's own, else 120), got " + format_number(o_.frame_rate));
    if (!(o_.length_scale > 0) || !std::isfinite(o_.length_scale))
      throw InvalidArgument("BVH export: the length scale must be finite and > 0, got " + format_number(o_.length_scale));
    if (o_.newline != "\n" && o_.newline != "\r\n") throw InvalidArgument("BVH export: newline must be \\n or \\r\\n");
    check_motion_matches(sk_, m_, "BVH export");
    if (sk_.bones.empty()) throw InvalidArgument("BVH export: the skeleton has no bones");
    FrameRange r = o_.range;
    if (r.end < 0) r.end = m_.frames();
    if (r.start < 0 || r.end > m_.frames() || r.end <= r.start)
      throw InvalidArgument("BVH export: frames " + std::to_string(r.start) + " to " + std::to_string(r.end) +
                            " (zero-based, end exclusive) are not a non-empty range of the motion's " +
                            std::to_string(m_.frames()) + " frames");
    // Joint names must fit on their JOINT line and be unique, or the file cannot be read back.
    const auto check_name = [](const std::string& n, const std::string& what) {
      if (n.empty() || n.find_first_of("\r\n{}") != std::string::npos)
        throw InvalidArgument("BVH export: " + what + " '" + n + "' is empty or has a line break or brace");
    };
    std::set<std::string> written;
    if (!o_.extra_root.empty()) {
      check_name(o_.extra_root, "the extra root's name");
      written.insert(o_.extra_root);
    }
    for (const Bone& b : sk_.bones) {
      const std::string n = name(b);
      check_name(n, "joint name");
      if (!written.insert(n).second)
        throw InvalidArgument("BVH export: joint name '" + n + "' would be written twice" +
                              (n == o_.extra_root ? std::string(" (it is the extra root's name too; choose another)") : ""));
    }
    double rate = o_.frame_rate > 0 ? o_.frame_rate : (m_.frame_rate > 0 ? m_.frame_rate : 120.0);
    // The frame time written must be one a BVH reader takes (ours: core/frame_rate.hpp).
    const double frame_time = o_.frame_step / rate;
    if (!(frame_time >= kMinFrameSeconds && frame_time <= kMaxFrameSeconds))
      throw InvalidArgument("BVH export: " + format_number(rate) + " frames per second" +
                            (o_.frame_step > 1 ? " every " + std::to_string(o_.frame_step) + " frames" : std::string()) +
                            " gives a frame time of " + format_number(frame_time) + " s, outside " +
                            format_number(kMinFrameSeconds) + " to " + format_number(kMaxFrameSeconds) +
                            " s (what BVH files hold)");
    position_.resize(sk_.bones.size());
    for (size_t k = 0; k < sk_.bones.size(); ++k)
      position_[k] = o_.position_channels_everywhere || sk_.bones[k].parent < 0 || needs_position(sk_, sk_.bones[k]);
    // A root without translation dofs still gets position channels (zeros): most readers expect them.
    out_ = "HIERARCHY" + o_.newline;
    int depth = 0;
    if (!o_.extra_root.empty()) {
      line(depth, "ROOT " + o_.extra_root);
      line(depth, "{");
      line(depth + 1, "OFFSET 0 0 0");
      line(depth + 1, o_.position_channels_everywhere ? "CHANNELS 6 Xposition Yposition Zposition " + rotation_channels()
                                                      : std::string("CHANNELS 0"));
      ++depth;
    }
    joint(0, depth, o_.extra_root.empty());
    if (!o_.extra_root.empty()) line(0, "}");
    const int frames = (r.size() + o_.frame_step - 1) / o_.frame_step;
    out_ += "MOTION" + o_.newline + "Frames: " + std::to_string(frames) + o_.newline + "Frame Time: ";
    append_number(out_, o_.frame_step / rate);
    out_ += o_.newline;
    for (int f = r.start; f < r.end; f += o_.frame_step) frame(f);
    return std::move(out_);
  }

 private:
  std::string name(const Bone& b) const {
    const auto it = o_.names.find(b.name);
    return it == o_.names.end() ? b.name : it->second;
  }
  std::string rotation_channels() const {
    std::string s;
    for (char c : o_.rotation_order) s += std::string(s.empty() ? "" : " ") + static_cast<char>(std::toupper(c)) + "rotation";
    return s;
  }
  void line(int depth, const std::string& text) { out_ += std::string(static_cast<size_t>(depth), '\t') + text + o_.newline; }
  // A length as written (times the scale): one that is no longer finite is refused, or the file
  // could not be read back (`convert --scale 1e308` wrote OFFSET inf).
  // `what` of `joint` names it in the message.
  double scaled(double v, const char* what, const Bone& joint) const {
    const double s = o_.length_scale * v;
    if (!std::isfinite(s))
      throw InvalidArgument("BVH export: the length scale " + format_number(o_.length_scale) + " makes " + what +
                            " of joint '" + name(joint) + "' " + format_number(s) +
                            ", which a BVH file cannot hold; choose a smaller scale");
    return s;
  }
  // An OFFSET line; `what` and `joint` name it in scaled's message.
  void offset_line(int depth, const Vector3& v, const char* what, const Bone& joint) {
    std::string s = "OFFSET";
    for (int i = 0; i < 3; ++i) {
      s += ' ';
      append_number(s, scaled(v[i], what, joint));
    }
    line(depth, s);
  }
  void joint(int k, int depth, bool is_root) {
    const Bone& b = sk_.bones[static_cast<size_t>(k)];
    line(depth, std::string(is_root ? "ROOT " : "JOINT ") + name(b));
    line(depth, "{");
    Vector3 offset = Vector3::Zero();
    if (b.parent < 0) offset = sk_.root_position;
    else if (sk_.bones[static_cast<size_t>(b.parent)].parent >= 0) {
      const Bone& p = sk_.bones[static_cast<size_t>(b.parent)];
      offset = p.length * p.direction;
    }
    offset_line(depth + 1, offset, "the OFFSET", b);
    line(depth + 1, position_[static_cast<size_t>(k)] ? "CHANNELS 6 Xposition Yposition Zposition " + rotation_channels()
                                                       : "CHANNELS 3 " + rotation_channels());
    for (int c : b.children) joint(c, depth + 1, false);
    if (b.children.empty()) {
      line(depth + 1, "End Site");
      line(depth + 1, "{");
      offset_line(depth + 2, b.parent < 0 ? Vector3::Zero() : Vector3(b.length * b.direction), "the End Site OFFSET", b);
      line(depth + 1, "}");
    }
    line(depth, "}");
  }
  void frame(int f) {
    const auto values = m_.frame(f);
    std::string s;
    auto put = [&](double v) {
      if (!s.empty()) s += ' ';
      append_number(s, v);
    };
    if (!o_.extra_root.empty() && o_.position_channels_everywhere)
      for (int i = 0; i < 6; ++i) put(0.0);
    write_joint_values(0, values.data(), put);
    out_ += s;
    out_ += o_.newline;
  }
  template <class Put>
  void write_joint_values(int k, const double* frame_values, Put& put) {
    const Bone& b = sk_.bones[static_cast<size_t>(k)];
    const double* v = frame_values + m_.offsets[static_cast<size_t>(k)];
    if (position_[static_cast<size_t>(k)]) {
      Vector3 t;
      double l;
      bone_translation(b, v, t, l);
      Vector3 p = b.parent < 0 ? t : Vector3(b.axis_rotation * t);
      if (b.parent >= 0) {
        const Bone& parent = sk_.bones[static_cast<size_t>(b.parent)];
        Vector3 pt;
        double pl;
        bone_translation(parent, frame_values + m_.offsets[static_cast<size_t>(b.parent)], pt, pl);
        if (parent.parent >= 0) p += pl * parent.direction;
      }
      for (int i = 0; i < 3; ++i) put(scaled(p[i], "a position", b));
    }
    const Vector3 angles = decompose_axis_rotations(apply_, local_rotation(b, v));
    for (char c : o_.rotation_order) {
      const int axis = (c == 'x' || c == 'X') ? 0 : (c == 'y' || c == 'Y') ? 1 : 2;
      put(angles[axis] * (180.0 / kPi));
    }
    for (int c : b.children) write_joint_values(c, frame_values, put);
  }

  const Skeleton& sk_;
  const Motion& m_;
  const BvhWriteOptions& o_;
  AxisOrder listed_, apply_;
  std::vector<bool> position_;
  std::string out_;
};

}  // namespace

std::string write_bvh(const Skeleton& skeleton, const Motion& motion, const BvhWriteOptions& options) {
  return Writer(skeleton, motion, options).write();
}

}  // namespace lieshape::mocap
