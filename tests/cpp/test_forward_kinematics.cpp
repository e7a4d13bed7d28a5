// Forward kinematics: axis-rotation conventions, hand-computed poses of tiny skeletons, an
// independent re-implementation of mocapPlayer's OpenGL matrix stack, the rest pose, bad input,
// and real CMU walks (upright, moving forward, human-sized in metres).
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include <Eigen/Geometry>

#include "core/error.hpp"
#include "mocap/amc_parser.hpp"
#include "mocap/asf_parser.hpp"
#include "mocap/forward_kinematics.hpp"
#include "test_asf_amc_data.hpp"

using namespace lieshape;
using namespace lieshape::mocap;

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;

std::string two_link_asf(const std::string& upper_axis, const std::string& upper_dof,
                         const std::string& root_orientation = "0 0 0") {
  return ":units\n length 1\n angle deg\n"
         ":root\n order TX TY TZ RX RY RZ\n axis XYZ\n position 0 0 0\n orientation " +
         root_orientation +
         "\n:bonedata\n"
         " begin\n id 1\n name upper\n direction 1 0 0\n length 2\n axis " + upper_axis +
         "\n dof " + upper_dof + "\n end\n"
         " begin\n id 2\n name lower\n direction 1 0 0\n length 1\n axis 0 0 0 XYZ\n dof rz\n end\n"
         ":hierarchy\n begin\n root upper\n upper lower\n end\n";
}

Motion one_frame(const Skeleton& sk, const std::string& lines) {
  return parse_amc(":FULLY-SPECIFIED\n:DEGREES\n1\n" + lines, "t.amc", sk);
}

void expect_vec(const Vector3& got, const Vector3& want, const char* what) {
  EXPECT_LT((got - want).norm(), 1e-12) << what << ": got " << got.transpose() << ", want "
                                        << want.transpose();
}

}  // namespace

TEST(AxisRotation, ElementaryRotationsAreRightHanded) {
  expect_vec(rotation_about(Axis::Z, kPi / 2) * Vector3::UnitX(), Vector3::UnitY(), "Rz x");
  expect_vec(rotation_about(Axis::X, kPi / 2) * Vector3::UnitY(), Vector3::UnitZ(), "Rx y");
  expect_vec(rotation_about(Axis::Y, kPi / 2) * Vector3::UnitZ(), Vector3::UnitX(), "Ry z");
}

TEST(AxisRotation, FirstListedAxisIsAppliedFirst) {
  AxisOrder xyz, zyx;
  ASSERT_TRUE(AxisOrder::parse("XYZ", xyz));
  ASSERT_TRUE(AxisOrder::parse("zyx", zyx));
  EXPECT_FALSE(AxisOrder::parse("XY", xyz));
  EXPECT_FALSE(AxisOrder::parse("XYX", xyz));
  ASSERT_TRUE(AxisOrder::parse("XYZ", xyz));
  const Vector3 a(kPi / 2, kPi / 2, 0);
  // XYZ with 90 deg about X then 90 about Y: x -> x -> -z.
  expect_vec(compose_axis_rotations(xyz, a) * Vector3::UnitX(), -Vector3::UnitZ(), "XYZ");
  // ZYX: Y first (x -> -z), then X (-z -> y).
  expect_vec(compose_axis_rotations(zyx, a) * Vector3::UnitX(), Vector3::UnitY(), "ZYX");
}

TEST(ForwardKinematics, HandComputedPlanarChain) {
  const Skeleton sk = parse_asf(two_link_asf("0 0 0 XYZ", "rz"), "t.asf");
  const Motion m = one_frame(sk, "root 1 2 3 0 0 0\nupper 90\nlower 90\n");
  const auto p = forward_kinematics(sk, m, 0);
  const int up = sk.bone_index("upper"), lo = sk.bone_index("lower");
  expect_vec(p[0].start, {1, 2, 3}, "root");
  expect_vec(p[0].end, {1, 2, 3}, "root end");
  expect_vec(p[up].start, {1, 2, 3}, "upper start");
  // upper: Rz(90) (1,0,0) * 2 = (0, 2, 0).
  expect_vec(p[up].end, {1, 4, 3}, "upper end");
  // lower: Rz(90) Rz(90) (1,0,0) = (-1, 0, 0).
  expect_vec(p[lo].start, {1, 4, 3}, "lower start");
  expect_vec(p[lo].end, {0, 4, 3}, "lower end");
  EXPECT_TRUE(p[lo].rotation.isApprox(rotation_about(Axis::Z, kPi), 1e-14));
  // The SE(3) pose maps rest offsets from the joint to world points.
  const lie::SE3 g = p[lo].se3();
  expect_vec(g.R * Vector3(1, 0, 0) + g.t, p[lo].end, "se3 of lower");
}

TEST(ForwardKinematics, AsfAxisChangesTheRotationAxis) {
  // axis 0 0 90: the bone's local x axis is the global y axis, so rx = 90 deg rotates about
  // global y: (1,0,0) -> (0,0,-1).
  const Skeleton sk = parse_asf(two_link_asf("0 0 90 XYZ", "rx"), "t.asf");
  const Motion m = one_frame(sk, "root 0 0 0 0 0 0\nupper 90\nlower 0\n");
  const auto p = forward_kinematics(sk, m, 0);
  const int up = sk.bone_index("upper"), lo = sk.bone_index("lower");
  expect_vec(p[up].end, {0, 0, -2}, "upper end");
  expect_vec(p[lo].end, {0, 0, -3}, "lower end");
  EXPECT_TRUE(local_rotation(sk.bones[up], m.bone_values(0, up).data())
                  .isApprox(rotation_about(Axis::Y, kPi / 2), 1e-14));
  EXPECT_TRUE(amc_rotation(sk.bones[up], m.bone_values(0, up).data())
                  .isApprox(rotation_about(Axis::X, kPi / 2), 1e-14));
}

TEST(ForwardKinematics, DofOrderIsTheCompositionOrder) {
  // dof rx rz: rx applied first. 90 deg each: (1,0,0) -rx-> (1,0,0) -rz-> (0,1,0).
  // dof rz rx: (1,0,0) -rz-> (0,1,0) -rx-> (0,0,1).
  const Skeleton a = parse_asf(two_link_asf("0 0 0 XYZ", "rx rz"), "a.asf");
  const Skeleton b = parse_asf(two_link_asf("0 0 0 XYZ", "rz rx"), "b.asf");
  const Motion ma = one_frame(a, "root 0 0 0 0 0 0\nupper 90 90\nlower 0\n");
  const Motion mb = one_frame(b, "root 0 0 0 0 0 0\nupper 90 90\nlower 0\n");
  expect_vec(forward_kinematics(a, ma, 0)[1].end, {0, 2, 0}, "rx rz");
  expect_vec(forward_kinematics(b, mb, 0)[1].end, {0, 0, 2}, "rz rx");
}

TEST(ForwardKinematics, RootOrientationTranslationScaleLengthAndBoneTranslation) {
  // Root orientation 0 0 90 (C0 = Rz 90): root rx rotates about global y.
  std::string asf = two_link_asf("0 0 0 XYZ", "rz l tx", "0 0 90");
  asf.replace(asf.find("position 0 0 0"), 14, "position 10 0 0");
  const Skeleton sk = parse_asf(asf, "t.asf");
  const Motion m = one_frame(sk, "root 1 2 3 90 0 0\nupper 0 0.5 4\nlower 0\n");
  FkOptions opt;
  opt.length_scale = 0.5;
  const auto p = forward_kinematics(sk, m, 0, opt);
  const int up = sk.bone_index("upper"), lo = sk.bone_index("lower");
  const Matrix3 Ry = rotation_about(Axis::Y, kPi / 2);
  EXPECT_TRUE(p[0].rotation.isApprox(Ry, 1e-14));
  expect_vec(p[0].start, 0.5 * Vector3(11, 2, 3), "root = s (position + translation)");
  // upper: translated by tx = 4 along its axis frame x (= global x here), rotated by the root:
  // start = root + s R0 (4,0,0); end = start + s (2 + 0.5) R0 (1,0,0).
  const Vector3 start = p[0].start + 0.5 * (Ry * Vector3(4, 0, 0));
  expect_vec(p[up].start, start, "upper start");
  expect_vec(p[up].end, start + 0.5 * 2.5 * (Ry * Vector3::UnitX()), "upper end with l");
  expect_vec(p[lo].end, p[up].end + 0.5 * (Ry * Vector3::UnitX()), "lower end");
}

namespace {

// mocapPlayer's rendering recursion, written with 4x4 matrices as in its displaySkeleton.cpp:
// M_child = M_parent * T(length_p * dir_local_p) * rot_parent_current * T(t) * R_amc, with
// rot_parent_current = C_p^{-1} C_k and dir_local = C_k^{-1} dir. The joint sits at M * 0.
using Matrix4 = Eigen::Matrix4d;
Matrix4 affine(const Matrix3& R, const Vector3& t) {
  Matrix4 M = Matrix4::Identity();
  M.topLeftCorner<3, 3>() = R;
  M.topRightCorner<3, 1>() = t;
  return M;
}

void matrix_stack(const Skeleton& sk, const Eigen::VectorXd& values, int k, const Matrix4& parent,
                  std::vector<Matrix4>& out) {
  const Bone& b = sk.bones[static_cast<size_t>(k)];
  const double* v = values.data() + dof_offsets(sk)[static_cast<size_t>(k)];
  Matrix4 M = parent;
  if (b.parent < 0) {
    Vector3 t = sk.root_position;
    for (size_t i = 0; i < b.dofs.size(); ++i)
      if (is_translation(b.dofs[i])) t[static_cast<int>(dof_axis(b.dofs[i]))] += v[i];
    M = affine(Matrix3::Identity(), t) * affine(b.axis_rotation, Vector3::Zero());
  } else {
    const Bone& p = sk.bones[static_cast<size_t>(b.parent)];
    M = M * affine(Matrix3::Identity(), p.length * (p.axis_rotation.transpose() * p.direction));
    M = M * affine(p.axis_rotation.transpose() * b.axis_rotation, Vector3::Zero());
    Vector3 t = Vector3::Zero();
    for (size_t i = 0; i < b.dofs.size(); ++i)
      if (is_translation(b.dofs[i])) t[static_cast<int>(dof_axis(b.dofs[i]))] = v[i];
    M = M * affine(Matrix3::Identity(), t);
  }
  for (size_t i = b.dofs.size(); i-- > 0;)  // glRotatef calls: last dof first
    if (is_rotation(b.dofs[i])) M = M * affine(rotation_about(dof_axis(b.dofs[i]), v[i]), Vector3::Zero());
  out[static_cast<size_t>(k)] = M;
  for (int c : b.children) matrix_stack(sk, values, c, M, out);
}

}  // namespace

TEST(ForwardKinematics, AgreesWithMocapPlayersMatrixStackOnRandomSkeletons) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1, 1);
  const char* orders[] = {"XYZ", "ZYX", "YZX", "XZY"};
  const char* dofsets[] = {"rx ry rz", "rz rx", "ry", "rx ry rz tx ty tz", "rz ry rx"};
  for (int trial = 0; trial < 20; ++trial) {
    std::string asf = ":units\n angle deg\n:root\n order TX TY TZ RX RY RZ\n axis " +
                      std::string(orders[trial % 4]) + "\n position 1 -2 3\n orientation " +
                      std::to_string(90 * u(rng)) + " " + std::to_string(90 * u(rng)) + " " +
                      std::to_string(90 * u(rng)) + "\n:bonedata\n";
    std::string hierarchy = ":hierarchy\n begin\n";
    const int n = 6;
    for (int b = 1; b <= n; ++b) {
      asf += " begin\n name b" + std::to_string(b) + "\n direction " + std::to_string(u(rng)) + " " +
             std::to_string(u(rng)) + " " + std::to_string(u(rng)) + "\n length " +
             std::to_string(1 + u(rng)) + "\n axis " + std::to_string(180 * u(rng)) + " " +
             std::to_string(180 * u(rng)) + " " + std::to_string(180 * u(rng)) + " " +
             orders[(trial + b) % 4] + "\n dof " + dofsets[(trial * 3 + b) % 5] + "\n end\n";
      const int parent = b == 1 ? 0 : static_cast<int>(rng() % static_cast<unsigned>(b));
      hierarchy += " " + (parent == 0 ? std::string("root") : "b" + std::to_string(parent)) + " b" +
                   std::to_string(b) + "\n";
    }
    const Skeleton sk = parse_asf(asf + hierarchy + " end\n", "random.asf");
    Eigen::VectorXd values(dof_offsets(sk).back());
    for (Eigen::Index i = 0; i < values.size(); ++i) values[i] = 2 * u(rng);
    const auto poses = forward_kinematics(sk, values);
    std::vector<Matrix4> stack(sk.bones.size());
    matrix_stack(sk, values, 0, Matrix4::Identity(), stack);
    for (size_t k = 0; k < sk.bones.size(); ++k) {
      const Bone& b = sk.bones[k];
      const Matrix4& M = stack[k];
      EXPECT_LT((M.topRightCorner<3, 1>() - poses[k].start).norm(), 1e-12) << trial << " " << b.name;
      const Vector3 end = (M * Eigen::Vector4d(0, 0, 0, 1)).head<3>() +
                          M.topLeftCorner<3, 3>() * (b.length * (b.axis_rotation.transpose() * b.direction));
      EXPECT_LT((end - poses[k].end).norm(), 1e-12) << trial << " " << b.name;
      // mocapPlayer's frame is R_k C_k.
      EXPECT_LT((M.topLeftCorner<3, 3>() - poses[k].rotation * b.axis_rotation).norm(), 1e-12);
      EXPECT_LT(lie::orthogonality_error(poses[k].rotation), 1e-12);
    }
  }
}

TEST(ForwardKinematics, RestPoseIsTheChainOfOffsets) {
  const Skeleton sk = parse_asf(two_link_asf("30 40 50 ZXY", "rx ry"), "t.asf");
  const auto p = rest_pose(sk);
  expect_vec(p[1].end, {2, 0, 0}, "upper");
  expect_vec(p[2].end, {3, 0, 0}, "lower");
  for (const BonePose& b : p) EXPECT_TRUE(b.rotation.isApprox(Matrix3::Identity(), 1e-14));
}

TEST(ForwardKinematics, RejectsBadInput) {
  const Skeleton sk = parse_asf(two_link_asf("0 0 0 XYZ", "rz"), "t.asf");
  const Motion m = one_frame(sk, "root 0 0 0 0 0 0\nupper 0\nlower 0\n");
  EXPECT_THROW(forward_kinematics(sk, m, 1), InvalidArgument);
  EXPECT_THROW(forward_kinematics(sk, m, -1), InvalidArgument);
  EXPECT_THROW(forward_kinematics(sk, Eigen::VectorXd::Zero(7)), DimensionMismatch);
  Eigen::VectorXd v = Eigen::VectorXd::Zero(8);
  v[6] = std::nan("");
  EXPECT_THROW(forward_kinematics(sk, v), InvalidArgument);
  FkOptions bad;
  bad.length_scale = 0;
  EXPECT_THROW(forward_kinematics(sk, m, 0, bad), InvalidArgument);
  bad.length_scale = std::nan("");
  EXPECT_THROW(forward_kinematics(sk, m, 0, bad), InvalidArgument);
  const Skeleton other = parse_asf(two_link_asf("0 0 0 XYZ", "rx rz"), "o.asf");
  EXPECT_THROW(forward_kinematics(other, m, 0), DimensionMismatch);
  Units u;
  u.length = 0;
  EXPECT_THROW(cmu_meters_per_unit(u), InvalidArgument);
}

namespace {

void check_walk(const std::string& asf_text, const std::string& amc_text, const std::string& name) {
  const Skeleton sk = parse_asf(asf_text, name + ".asf");
  const Motion m = parse_amc(amc_text, name, sk);
  FkOptions opt;
  opt.length_scale = cmu_meters_per_unit(sk.units);
  const int head = sk.bone_index("head");
  const int feet[] = {sk.bone_index("lfoot"), sk.bone_index("rfoot"), sk.bone_index("ltoes"),
                      sk.bone_index("rtoes")};
  const int lhip = sk.bone_index("lhipjoint"), rhip = sk.bone_index("rhipjoint");
  Vector3 forward_sum = Vector3::Zero();
  for (int f = 0; f < m.frames(); ++f) {
    const auto p = forward_kinematics(sk, m, f, opt);
    double lowest = 1e9;
    for (int b : feet) lowest = std::min(lowest, p[static_cast<size_t>(b)].end.y());
    const double height = p[static_cast<size_t>(head)].end.y() - lowest;  // CMU is Y-up
    ASSERT_GT(height, 1.0) << name << " frame " << f << ": head not well above the feet";
    ASSERT_LT(height, 2.3) << name << " frame " << f << ": implausible height in metres";
    // Facing direction: left (from the right hip to the left hip) x up.
    const Vector3 left = p[static_cast<size_t>(lhip)].end - p[static_cast<size_t>(rhip)].end;
    forward_sum += left.cross(Vector3::UnitY()).normalized();
  }
  const auto first = forward_kinematics(sk, m, 0, opt), last = forward_kinematics(sk, m, m.frames() - 1, opt);
  Vector3 travel = last[0].start - first[0].start;
  travel.y() = 0;
  const double seconds = m.frames() / 120.0;
  EXPECT_GT(travel.norm() / seconds, 0.5) << name << ": the root should move at walking speed (m/s)";
  EXPECT_LT(travel.norm() / seconds, 2.5) << name;
  forward_sum.y() = 0;
  std::cout << name << ": " << travel.norm() / seconds << " m/s, alignment with facing "
            << travel.normalized().dot(forward_sum.normalized()) << "\n";
  EXPECT_GT(travel.normalized().dot(forward_sum.normalized()), 0.8)
      << name << ": the walk should move the way the body faces";
}

}  // namespace

TEST(ForwardKinematics, CmuWalksStandUprightAndMoveForward) {
  MOCAP_SHARED_TEXT("data/cmu/subjects/16/16.asf", asf16);
  MOCAP_SHARED_TEXT("data/cmu/subjects/16/16_15.amc", walk16);
  MOCAP_SHARED_TEXT("data/cmu/subjects/35/35.asf", asf35);
  MOCAP_SHARED_TEXT("data/cmu/subjects/35/35_12.amc", walk35);
  check_walk(asf16, walk16, "16_15.amc");
  check_walk(asf35, walk35, "35_12.amc");
}
