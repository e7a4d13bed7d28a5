#include "mocap/reroot.hpp"

#include <cmath>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "mocap/axis_rotation.hpp"
#include "mocap/forward_kinematics.hpp"

namespace lieshape::mocap {

namespace {

bool has_dof(const Bone& b, Dof d) {
  for (Dof x : b.dofs)
    if (x == d) return true;
  return false;
}

}  // namespace

SkeletonMotion reroot(const Skeleton& sk, const Motion& m, int r) {
  if (r == 0) return {sk, m};
  if (r < 0 || r >= sk.size()) throw InvalidArgument("reroot: bone " + std::to_string(r) + " does not exist");
  check_motion_matches(sk, m, "reroot");
  const Bone& old_root = sk.bones[static_cast<size_t>(r)];
  for (int a = r; a != 0;) {
    const int p = sk.bones[static_cast<size_t>(a)].parent;
    const Bone& parent = sk.bones[static_cast<size_t>(p)];
    if (parent.children.size() != 1) {
      const int other = parent.children[0] == a ? parent.children[1] : parent.children[0];
      throw InvalidArgument("the skeleton's root '" + old_root.name + "' has joints above it ('" + parent.name +
                            "') with other joints below them ('" + sk.bones[static_cast<size_t>(other)].name +
                            "'), which an ASF with '" + old_root.name + "' as its root cannot keep");
    }
    a = p;
  }
  // Bone r and its descendants, in their order (a parent before its children).
  std::vector<int> keep, index(sk.bones.size(), -1);
  std::vector<char> below(sk.bones.size(), 0);
  below[static_cast<size_t>(r)] = 1;
  for (int k : sk.topological_order)
    if (k != r && sk.bones[static_cast<size_t>(k)].parent >= 0 && below[static_cast<size_t>(sk.bones[static_cast<size_t>(k)].parent)])
      below[static_cast<size_t>(k)] = 1;
  for (size_t k = 0; k < sk.bones.size(); ++k)
    if (below[k]) {
      index[k] = static_cast<int>(keep.size());
      keep.push_back(static_cast<int>(k));
    }

  SkeletonMotion out;
  Skeleton& ns = out.skeleton;
  ns.version = sk.version;
  ns.name = sk.name;
  ns.documentation = sk.documentation;
  ns.units = sk.units;
  ns.root_position = Vector3::Zero();
  for (int k : keep) {
    Bone b = sk.bones[static_cast<size_t>(k)];
    b.id = index[static_cast<size_t>(k)];
    b.parent = k == r ? -1 : index[static_cast<size_t>(b.parent)];
    for (int& c : b.children) c = index[static_cast<size_t>(c)];
    ns.bones.push_back(std::move(b));
  }
  Bone& root = ns.bones[0];
  root.dofs = {Dof::TX, Dof::TY, Dof::TZ, Dof::RX, Dof::RY, Dof::RZ};
  root.limits.clear();
  root.axis_angles = Vector3::Zero();
  root.axis_order = AxisOrder{};
  root.axis_rotation = Matrix3::Identity();
  root.direction = Vector3::Zero();
  root.length = 0.0;
  // r's children attached at (length_r + l_r) d_r from its joint: nonzero unless r has no length and no `l` dof.
  const bool shifted = old_root.length != 0.0 || has_dof(old_root, Dof::L);
  if (shifted)
    for (int c : root.children) {
      Bone& child = ns.bones[static_cast<size_t>(c)];
      for (Dof d : {Dof::TX, Dof::TY, Dof::TZ})
        if (!has_dof(child, d)) {
          child.dofs.push_back(d);
          if (!child.limits.empty()) child.limits.push_back({-INFINITY, INFINITY});
        }
    }
  for (size_t k = 0; k < ns.bones.size(); ++k) ns.topological_order.push_back(static_cast<int>(k));

  Motion& nm = out.motion;
  nm.fully_specified = m.fully_specified;
  nm.file_angle_unit = m.file_angle_unit;
  nm.first_frame_number = m.first_frame_number;
  nm.frame_rate = m.frame_rate;
  nm.frame_count = m.frame_count;
  nm.offsets = dof_offsets(ns);
  const int per = nm.values_per_frame();
  nm.values.assign(static_cast<size_t>(per) * static_cast<size_t>(m.frames()), 0.0);
  for (int f = 0; f < m.frames(); ++f) {
    const auto v = m.frame(f);
    const std::vector<BonePose> pose = forward_kinematics(sk, v);
    double* out_v = &nm.values[static_cast<size_t>(f) * static_cast<size_t>(per)];
    const BonePose& p = pose[static_cast<size_t>(r)];
    const Vector3 angles = decompose_axis_rotations(AxisOrder{}, p.rotation);
    for (int i = 0; i < 3; ++i) out_v[i] = p.start[i];
    for (int i = 0; i < 3; ++i) out_v[3 + i] = angles[i];
    Vector3 t_r;
    double l_r;
    bone_translation(old_root, v.data() + m.offsets[static_cast<size_t>(r)], t_r, l_r);
    for (size_t nk = 1; nk < ns.bones.size(); ++nk) {
      const int k = keep[nk];
      const Bone& ob = sk.bones[static_cast<size_t>(k)];
      const Bone& nb = ns.bones[nk];
      const double* in = v.data() + m.offsets[static_cast<size_t>(k)];
      double* dst = out_v + nm.offsets[nk];
      for (size_t i = 0; i < ob.dofs.size(); ++i) dst[i] = in[i];
      if (nb.parent != 0 || !shifted) continue;
      const Vector3 shift = nb.axis_rotation.transpose() * ((old_root.length + l_r) * old_root.direction);
      for (size_t i = 0; i < nb.dofs.size(); ++i)
        if (is_translation(nb.dofs[i])) dst[i] += shift[nb.dofs[i] == Dof::TX ? 0 : nb.dofs[i] == Dof::TY ? 1 : 2];
    }
  }
  return out;
}

}  // namespace lieshape::mocap
