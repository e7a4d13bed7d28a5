#pragma once
/// \file skeleton.hpp
/// An Acclaim skeleton (the content of an ASF file) and its degrees of freedom.
///
/// Conventions:
///  - `bones[0]` is always the root (name "root", id 0); the other bones follow in ASF order.
///  - Angles (axis, root orientation, rotational limits) are stored in RADIANS whatever the
///    file's `:units angle` says; lengths, directions, positions in FILE length units (CMU: one
///    unit = 1/length inches, see forward_kinematics.hpp for a metre scale).
///  - `direction` is normalised to a unit vector, given in the skeleton's global rest frame.
///  - `axis_rotation` is C = compose_axis_rotations(axis_order, axis_angles) (axis_rotation.hpp):
///    the rest orientation of the bone's local frame in the global frame. For the root, the ASF
///    `orientation` angles with the `axis` order.
///  - A bone's `dofs` are in the order the AMC lists their values (ASF `dof`, root `order`).
#include <Eigen/Core>
#include <string>
#include <string_view>
#include <vector>

#include "mocap/axis_rotation.hpp"

namespace lieshape::mocap {

/// One Acclaim degree of freedom.
enum class Dof { RX, RY, RZ, TX, TY, TZ, L };

/// "rx", "TY", "l" ... -> Dof (any case); false for anything else.
bool parse_dof(std::string_view token, Dof& out);
std::string to_string(Dof dof);
inline bool is_rotation(Dof d) { return d == Dof::RX || d == Dof::RY || d == Dof::RZ; }
inline bool is_translation(Dof d) { return d == Dof::TX || d == Dof::TY || d == Dof::TZ; }
/// The axis of a rotational or translational dof (X for RX/TX, ...). Not for L.
Axis dof_axis(Dof d);

enum class AngleUnit { Degrees, Radians };

/// ASF `:units`. `length` is the file's length multiplier, kept as written.
struct Units {
  double mass = 1.0;
  double length = 1.0;
  AngleUnit angle = AngleUnit::Degrees;
};

/// Lower/upper limit of one dof (rotations in radians); +-infinity when unbounded ("inf").
struct DofLimit {
  double lower = 0.0;
  double upper = 0.0;
};

struct Bone {
  int id = 0;                          ///< ASF id (root: 0)
  std::string name;
  Vector3 direction = Vector3::Zero(); ///< unit vector (zero only when length == 0), rest frame
  double length = 0.0;                 ///< file length units
  Vector3 axis_angles = Vector3::Zero();  ///< radians, about X, Y, Z
  AxisOrder axis_order;                ///< order the axis angles are applied in
  Matrix3 axis_rotation = Matrix3::Identity();  ///< C (see file comment)
  std::vector<Dof> dofs;               ///< AMC value order
  std::vector<DofLimit> limits;        ///< empty, or one per dof
  int parent = -1;                     ///< index into Skeleton::bones; -1 for the root
  std::vector<int> children;           ///< indices, in hierarchy order
};

struct Skeleton {
  std::string version;
  std::string name;
  std::string documentation;
  Units units;
  Vector3 root_position = Vector3::Zero();  ///< ASF `:root position` (file length units)
  std::vector<Bone> bones;                  ///< bones[0] is the root
  std::vector<int> topological_order;       ///< parents before children, starts with 0

  /// Index of the bone called `name` (exact, case-sensitive), or -1.
  int find_bone(std::string_view name) const;
  /// Index of `name`; throws InvalidArgument naming it if there is no such bone.
  int bone_index(std::string_view name) const;
  int size() const { return static_cast<int>(bones.size()); }
};

}  // namespace lieshape::mocap
