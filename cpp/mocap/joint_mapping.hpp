#pragma once
/// \file joint_mapping.hpp
/// Which joint of a skeleton plays which role of the canonical joint set (the CMU ASF bone
/// names, e.g. `lfemur`, that presets and `--joints` use), for skeletons from any source.
///
/// match_joints() tries, in order:
///  1. the CMU ASF names themselves (a CMU ASF skeleton maps onto itself);
///  2. the built-in conventions (builtin_conventions(): CMU's BVH conversions
///     `Hips/LHipJoint/LeftUpLeg/LeftLeg/LeftFoot/LowerBack/Spine/Spine1/Neck/Neck1/...`, Mixamo
///     `mixamorig:Hips/Spine/Spine1/Spine2/...`, LAFAN1 `Hips/.../LeftToe`), names compared after
///     dropping a namespace prefix (`mixamorig:`); the convention with the most names present
///     (at least 70% of its list) is used;
///  3. for what is still unmapped, a name-based matcher: names are split into tokens (at `_ - . :
///     |` and spaces, lower/upper-case and letter/digit changes; `L_Thigh`, `thigh_l`,
///     `LeftUpLeg`, `CC_Base_L_Thigh`, `lfemur`), a side token (left/l/lf/lft, right/r/rt/rgt) and
///     a limb word (thigh/upleg/upperleg/femur/hip, calf/leg/lowerleg/tibia/shin/knee,
///     foot/ankle, toe/toes/toebase/ball, clavicle/collar/shoulder,
///     upperarm/arm/humerus/shoulder, forearm/lowerarm/radius/elbow, hand/wrist, thumb) are
///     recognised; ambiguous words are settled by the hierarchy (`shoulder` above an `arm` is the
///     clavicle, below a `collar` the humerus; `leg` below an `upleg` is the tibia; `foot` below an
///     `ankle` is the toes). The trunk is matched by structure: root = the lowest common ancestor
///     of the two thighs (so an extra joint above the hips is skipped); the spine chain runs from
///     the root to the lowest common ancestor of the two arms (lowerback = first, upperback =
///     second, thorax = last); the neck chain from there to the `head` (lowerneck = first,
///     upperneck = last when there are two or more).
/// Every result is checked against the hierarchy: a canonical joint's nearest mapped canonical
/// ancestor must be an ancestor of it in the skeleton (a left knee below the left hip);
/// a joint that breaks this is dropped and the reason kept in `notes`.
///
/// A mapping file (parse_joint_map) lists `canonical<TAB>joint name` lines (further tab columns
/// and a `canonical<TAB>joint...` header line are ignored, so describe_mapping's output can be
/// edited and passed back; '#' comments, `-` for
/// "not in this skeleton"); the joints it lists replace the automatic choice, the others are
/// matched as above. Its root line also holds for an ASF skeleton, whose root is always called
/// `root` (so a rig's files converted to ASF/AMC read back with the rig's map).
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "mocap/skeleton.hpp"

namespace lieshape::mocap {

/// The canonical joint set: CMU ASF bone names and their parents (root first, parents first).
struct CanonicalJoint {
  const char* name;
  const char* parent;  ///< nullptr for the root
};
const std::vector<CanonicalJoint>& canonical_joints();
/// Parent of a canonical joint ("" for the root); throws InvalidArgument for an unknown name.
std::string canonical_parent(const std::string& name);
bool is_canonical(const std::string& name);

/// A built-in naming convention: canonical name -> joint name.
struct NamingConvention {
  std::string name;  ///< e.g. "Mixamo"
  std::vector<std::pair<std::string, std::string>> joints;
};
const std::vector<NamingConvention>& builtin_conventions();

struct JointMapping {
  std::map<std::string, int> bones;     ///< canonical name -> bone index
  std::map<std::string, std::string> how;  ///< canonical name -> "CMU ASF", "Mixamo", "matched by name", "structure", "file"
  std::vector<std::string> notes;       ///< what was dropped and why, ambiguities
  /// Canonical joints a mapping file named that were dropped (the hierarchy check), with where
  /// the file names them (JointMapOverrides::where).
  std::map<std::string, std::string> dropped_from_file;
  /// Of those, the ones dropped for not being below the root, when a mapping file names the root
  /// (its line then is the likelier mistake).
  std::vector<std::string> dropped_below_file_root;
  std::string file_root_where;  ///< "'j3' (map.tsv line 2)": the root a mapping file names, and where
  /// Bone index of a canonical joint, or -1.
  int bone(const std::string& canonical) const;
  /// The canonical joints mapped to a bone (in name order).
  std::vector<std::string> mapped_joints() const;
  /// True when every mapped canonical joint is a bone of the same name (a CMU ASF skeleton).
  bool identity(const Skeleton& skeleton) const;
};

/// User overrides: canonical name -> joint name (nullopt = "not in this skeleton"), and where
/// each line came from, for messages.
struct JointMapOverrides : std::map<std::string, std::optional<std::string>> {
  using std::map<std::string, std::optional<std::string>>::map;
  std::string file;                 ///< the mapping file ("" when built in code)
  std::map<std::string, int> line;  ///< canonical name -> its line in `file`
  /// " (map.tsv line 3)" for a canonical joint parse_joint_map read, else "".
  std::string where(const std::string& canonical) const;
};

/// Parses a mapping file (see file comment). Errors: ParseError naming the file, line, field;
/// also for a file without a mapping line (only comments and blank lines).
JointMapOverrides parse_joint_map(std::string_view text, const std::string& file);

/// True when `skeleton` has at least one joint that `overrides` names under another name than its
/// canonical one (identity lines such as "root<TAB>root" count only when there are no others: a
/// rig that keeps CMU's name for its root is still not a CMU ASF skeleton), or when it names
/// none (only "-" lines, which hold for every skeleton). A study applies a mapping
/// file only to such skeletons, so CMU ASF clips and a BVH export that needs a map can be compared
/// together; inside a skeleton it applies to, every joint it names must exist (match_joints).
bool mapping_applies(const Skeleton& skeleton, const JointMapOverrides& overrides);

/// The mapping of `skeleton` (see file comment); `overrides` win over the automatic choice.
/// `file` names the skeleton's source in errors (an override naming a joint the skeleton lacks).
JointMapping match_joints(const Skeleton& skeleton, const JointMapOverrides& overrides = {},
                          const std::string& file = "");

/// A table "canonical  joint  how" of the mapping, the skeleton's unmapped joints and the notes.
std::string describe_mapping(const JointMapping& mapping, const Skeleton& skeleton);

/// Throws InvalidArgument naming `file`, the canonical joints of `wanted` that `mapping` lacks
/// and the ways to fix it, unless all are mapped.
void require_joints(const JointMapping& mapping, const std::vector<std::string>& wanted, const std::string& file);

}  // namespace lieshape::mocap
