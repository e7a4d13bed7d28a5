#include "mocap/thesis_axes.hpp"

#include <algorithm>
#include <cmath>
#include <map>

#include "core/error.hpp"
#include "core/user_text.hpp"
#include "mocap/motion_curve.hpp"

namespace lieshape::mocap {

namespace {

constexpr double kPi = 3.14159265358979323846;

// CMU's `axis ... XYZ` of the thesis's joints in degrees (every subject's ASF; the root's
// `orientation 0 0 0`). Angles printed as 7.6e-16 or 2e-14 in the files are 0 here.
const std::map<std::string, Vector3>& cmu_axes() {
  static const std::map<std::string, Vector3> axes = {
      {"root", {0, 0, 0}},          {"lfemur", {0, 0, 20}},       {"ltibia", {0, 0, 20}},
      {"lfoot", {-90, 0, 20}},      {"rfemur", {0, 0, -20}},      {"rtibia", {0, 0, -20}},
      {"rfoot", {-90, 0, -20}},     {"lowerback", {0, 0, 0}},     {"upperback", {0, 0, 0}},
      {"thorax", {0, 0, 0}},        {"lowerneck", {0, 0, 0}},     {"upperneck", {0, 0, 0}},
      {"head", {0, 0, 0}},          {"lclavicle", {0, 0, 0}},     {"lhumerus", {180, -30, -90}},
      {"lradius", {180, -30, -90}}, {"lwrist", {0, 90, 90}},      {"rclavicle", {0, 0, 0}},
      {"rhumerus", {180, 30, 90}},  {"rradius", {180, 30, 90}},   {"rwrist", {0, -90, -90}}};
  return axes;
}

Matrix3 cmu_axis(const Vector3& degrees) { return compose_axis_rotations(AxisOrder{}, degrees * (kPi / 180.0)); }

// Angle of the rotation A^T B, in radians.
double angle_between(const Matrix3& a, const Matrix3& b) {
  const double c = std::clamp(((a.transpose() * b).trace() - 1.0) / 2.0, -1.0, 1.0);
  return std::acos(c);
}

std::string degrees_text(const Vector3& radians, const std::string& order) {
  std::string out;
  for (int k = 0; k < 3; ++k) out += format_number(std::round(radians[k] * 180.0 / kPi * 1e6) / 1e6 + 0.0) + " ";
  return out + order;
}

}  // namespace

void check_thesis_axes(const Skeleton& skeleton) {
  std::string first;
  int differ = 0;
  for (const std::string& joint : thesis_joint_names()) {
    const int b = skeleton.find_bone(joint);
    if (b < 0) continue;  // thesis_rotation_curve names a missing joint
    const Bone& bone = skeleton.bones[static_cast<size_t>(b)];
    const Vector3& cmu = cmu_axes().at(joint);
    if (angle_between(bone.axis_rotation, cmu_axis(cmu)) <= kThesisAxisTolerance) continue;
    if (differ++ == 0)
      first = "joint '" + joint + "' has " + (joint == "root" ? "orientation " : "axis ") +
              degrees_text(bone.axis_angles, bone.axis_order.to_string()) + ", CMU's " +
              degrees_text(cmu * (kPi / 180.0), "XYZ");
  }
  if (differ == 0) return;
  throw InvalidArgument(
      "the thesis preset holds the raw AMC angles, which mean the motion only in the bone axes of CMU's ASF files, "
      "and this skeleton's are others: " + first + " (" + std::to_string(differ) + " of the " +
      std::to_string(thesis_joint_names().size()) +
      " joints differ; an ASF written by `lieshape convert` has every axis 0), so its curve would be another "
      "motion's; use --preset default (joint-local rotations, which do not depend on the axes)");
}

}  // namespace lieshape::mocap
