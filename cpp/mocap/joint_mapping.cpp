#include "mocap/joint_mapping.hpp"

#include <algorithm>
#include <cctype>
#include <limits>
#include <numeric>
#include <set>
#include <sstream>

#include "core/error.hpp"
#include "io/text_lines.hpp"
#include "mocap/bvh_parser.hpp"  // is_bvh_path
#include "mocap/text_tokens.hpp"

namespace lieshape::mocap {

const std::vector<CanonicalJoint>& canonical_joints() {
  static const std::vector<CanonicalJoint> joints = {
      {"root", nullptr},          {"lhipjoint", "root"},      {"lfemur", "lhipjoint"},  {"ltibia", "lfemur"},
      {"lfoot", "ltibia"},        {"ltoes", "lfoot"},         {"rhipjoint", "root"},    {"rfemur", "rhipjoint"},
      {"rtibia", "rfemur"},       {"rfoot", "rtibia"},        {"rtoes", "rfoot"},       {"lowerback", "root"},
      {"upperback", "lowerback"}, {"thorax", "upperback"},    {"lowerneck", "thorax"},  {"upperneck", "lowerneck"},
      {"head", "upperneck"},      {"lclavicle", "thorax"},    {"lhumerus", "lclavicle"}, {"lradius", "lhumerus"},
      {"lwrist", "lradius"},      {"lhand", "lwrist"},        {"lfingers", "lhand"},    {"lthumb", "lwrist"},
      {"rclavicle", "thorax"},    {"rhumerus", "rclavicle"},  {"rradius", "rhumerus"},  {"rwrist", "rradius"},
      {"rhand", "rwrist"},        {"rfingers", "rhand"},      {"rthumb", "rwrist"}};
  return joints;
}

bool is_canonical(const std::string& name) {
  for (const auto& j : canonical_joints())
    if (name == j.name) return true;
  return false;
}

std::string canonical_parent(const std::string& name) {
  for (const auto& j : canonical_joints())
    if (name == j.name) return j.parent ? j.parent : "";
  throw InvalidArgument("'" + name + "' is not a canonical (CMU ASF) joint name");
}

namespace {

// Left-side convention entries; the right side follows by replacing Left/L with Right/R.
NamingConvention sided(std::string name, std::vector<std::pair<std::string, std::string>> trunk,
                       std::vector<std::pair<std::string, std::string>> left) {
  NamingConvention c{std::move(name), std::move(trunk)};
  for (const auto& [canon, joint] : left) {
    c.joints.emplace_back(canon, joint);
    std::string r = joint;
    if (r.rfind("Left", 0) == 0) r = "Right" + r.substr(4);
    else if (r.rfind("L", 0) == 0) r = "R" + r.substr(1);
    c.joints.emplace_back("r" + canon.substr(1), r);
  }
  return c;
}

}  // namespace

const std::vector<NamingConvention>& builtin_conventions() {
  static const std::vector<NamingConvention> conventions = {
      sided("CMU BVH",
            {{"root", "Hips"}, {"lowerback", "LowerBack"}, {"upperback", "Spine"}, {"thorax", "Spine1"},
             {"lowerneck", "Neck"}, {"upperneck", "Neck1"}, {"head", "Head"}},
            {{"lhipjoint", "LHipJoint"}, {"lfemur", "LeftUpLeg"}, {"ltibia", "LeftLeg"}, {"lfoot", "LeftFoot"},
             {"ltoes", "LeftToeBase"}, {"lclavicle", "LeftShoulder"}, {"lhumerus", "LeftArm"},
             {"lradius", "LeftForeArm"}, {"lwrist", "LeftHand"}, {"lhand", "LeftFingerBase"},
             {"lfingers", "LeftHandIndex1"}, {"lthumb", "LThumb"}}),
      sided("Mixamo",
            {{"root", "Hips"}, {"lowerback", "Spine"}, {"upperback", "Spine1"}, {"thorax", "Spine2"},
             {"lowerneck", "Neck"}, {"head", "Head"}},
            {{"lfemur", "LeftUpLeg"}, {"ltibia", "LeftLeg"}, {"lfoot", "LeftFoot"}, {"ltoes", "LeftToeBase"},
             {"lclavicle", "LeftShoulder"}, {"lhumerus", "LeftArm"}, {"lradius", "LeftForeArm"},
             {"lwrist", "LeftHand"}, {"lthumb", "LeftHandThumb1"}, {"lfingers", "LeftHandIndex1"}}),
      sided("LAFAN1",
            {{"root", "Hips"}, {"lowerback", "Spine"}, {"upperback", "Spine1"}, {"thorax", "Spine2"},
             {"lowerneck", "Neck"}, {"head", "Head"}},
            {{"lfemur", "LeftUpLeg"}, {"ltibia", "LeftLeg"}, {"lfoot", "LeftFoot"}, {"ltoes", "LeftToe"},
             {"lclavicle", "LeftShoulder"}, {"lhumerus", "LeftArm"}, {"lradius", "LeftForeArm"},
             {"lwrist", "LeftHand"}}),
  };
  return conventions;
}

int JointMapping::bone(const std::string& canonical) const {
  const auto it = bones.find(canonical);
  return it == bones.end() ? -1 : it->second;
}

std::vector<std::string> JointMapping::mapped_joints() const {
  std::vector<std::string> names;
  for (const auto& [canonical, b] : bones)
    if (b >= 0) names.push_back(canonical);
  return names;
}

bool JointMapping::identity(const Skeleton& skeleton) const {
  for (const auto& [canon, b] : bones)
    if (skeleton.bones[static_cast<size_t>(b)].name != canon) return false;
  return true;
}

namespace {

// "; the closest of <what>: 'LeftUpLeg', 'LeftLeg'" (edit distance, case ignored; at most 3 of
// the nearest, within max(2, |name| / 3) edits), or "".
std::string closest_names(const std::vector<std::string>& names, const std::string& name, const std::string& what) {
  const auto lower = [](std::string t) {
    for (char& ch : t) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
    return t;
  };
  if (name.size() > 200) return "";  // not a name
  const std::string a = lower(name);
  const auto distance = [&](const std::string& b) {
    std::vector<size_t> row(b.size() + 1);
    std::iota(row.begin(), row.end(), size_t{0});
    for (size_t i = 1; i <= a.size(); ++i) {
      size_t diag = row[0];
      row[0] = i;
      for (size_t j = 1; j <= b.size(); ++j) {
        const size_t up = row[j];
        row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (a[i - 1] == b[j - 1] ? 0 : 1)});
        diag = up;
      }
    }
    return row[b.size()];
  };
  size_t best = std::numeric_limits<size_t>::max();
  std::vector<std::string> nearest;
  for (const std::string& n : names) {
    const size_t d = distance(lower(n));
    if (d < best) best = d, nearest.clear();
    if (d == best) nearest.push_back(n);
  }
  if (nearest.empty() || best > std::max<size_t>(2, a.size() / 3)) return "";
  std::string out = "; the closest of " + what + ": ";
  for (size_t k = 0; k < nearest.size() && k < 3; ++k) out += (k ? ", " : "") + text::quote(nearest[k]);
  return out;
}

std::vector<std::string> canonical_names() {
  std::vector<std::string> out;
  for (const auto& cj : canonical_joints()) out.push_back(cj.name);
  return out;
}

std::vector<std::string> bone_names(const Skeleton& sk) {
  std::vector<std::string> out;
  for (const Bone& b : sk.bones) out.push_back(b.name);
  return out;
}

}  // namespace

std::string JointMapOverrides::where(const std::string& canonical) const {
  const auto it = line.find(canonical);
  if (it == line.end()) return "";
  return " (" + (file.empty() ? std::string("mapping file") : file) + " line " + std::to_string(it->second) + ")";
}

JointMapOverrides parse_joint_map(std::string_view text, const std::string& file) {
  JointMapOverrides out;
  out.file = file;
  int last = 0;
  std::map<std::string, int> lines;
  std::map<std::string, std::pair<std::string, int>> joints;  // joint -> (canonical, line)
  io::TextLines reader(text, file);
  io::TextLine tl;
  while (reader.next(tl)) {
    const int no = tl.number;
    last = no;
    const std::string_view line = tl.text;
    const size_t first = line.find_first_not_of(" \t");
    if (first == std::string_view::npos || line[first] == '#') continue;
    const size_t tab = line.find('\t', first);
    if (tab == std::string_view::npos)
      throw ParseError(file, no, "mapping", "expected 'canonical<TAB>joint name', got " + text::quote(line));
    std::string canon(line.substr(first, tab - first));
    while (!canon.empty() && canon.back() == ' ') canon.pop_back();
    std::string_view joint = line.substr(tab + 1);
    joint = joint.substr(0, joint.find('\t'));  // further columns (describe_mapping's "how") are ignored
    if (canon == "canonical") continue;  // describe_mapping's header
    while (!joint.empty() && (joint.front() == ' ' || joint.front() == '\t')) joint.remove_prefix(1);
    while (!joint.empty() && (joint.back() == ' ' || joint.back() == '\t')) joint.remove_suffix(1);
    if (!is_canonical(canon))
      throw ParseError(file, no, "canonical",
                       text::quote(canon) + " is not a canonical (CMU ASF) joint name such as lfemur, ltibia, root" +
                           closest_names(canonical_names(), canon, "the canonical names"));
    if (joint.empty()) throw ParseError(file, no, "joint", "is empty (write '-' for a joint the skeleton lacks)");
    const auto [it, inserted] = lines.emplace(canon, no);
    if (!inserted)
      throw ParseError(file, no, "canonical", "'" + canon + "' already mapped on line " + std::to_string(it->second));
    if (joint != "-") {
      const auto [at, fresh] = joints.emplace(std::string(joint), std::make_pair(canon, no));
      if (!fresh)
        throw ParseError(file, no, "joint",
                         text::quote(joint) + " is already mapped to " + at->second.first + " on line " +
                             std::to_string(at->second.second) + "; a joint can stand for one canonical joint only");
    }
    out[canon] = joint == "-" ? std::nullopt : std::optional<std::string>(std::string(joint));
    out.line[canon] = no;
  }
  if (out.empty())
    throw ParseError(file, std::max(1, last), "mapping",
                     "the file has no mapping line (only comments, blank lines or the header); write one "
                     "'canonical<TAB>joint name' line per joint, e.g. as `lieshape joints` prints them");
  return out;
}

namespace {

// ---- names -> (side, limb word) ----

enum class Side { None, Left, Right };

struct NameInfo {
  Side side = Side::None;
  std::string word;  // the remaining letters, lower case, digits dropped
};

std::string strip_namespace(const std::string& name) {
  const size_t p = name.find_last_of(":|");
  return p == std::string::npos ? name : name.substr(p + 1);
}

// A skeleton-wide name prefix such as MotionBuilder's "Character1_" (Character1_Hips,
// Character1_LeftUpLeg, ...): the text up to the first '_', '.', '-' or space that at least three
// quarters (and at least 3) of the joints' names (without namespace) start with and go on after.
// Side prefixes ("L_", "R_") cover at most about half of a skeleton and are never taken.
std::string common_prefix(const Skeleton& sk) {
  std::map<std::string, int> count;
  for (const Bone& b : sk.bones) {
    const std::string name = strip_namespace(b.name);
    const size_t p = name.find_first_of("_.- ");
    if (p != std::string::npos && p > 0 && p + 1 < name.size()) ++count[name.substr(0, p + 1)];
  }
  for (const auto& [prefix, n] : count)
    if (n >= 3 && 4 * n >= 3 * static_cast<int>(sk.bones.size())) return prefix;
  return {};
}

// The names the joints are matched by (bone order): without namespace and without the
// skeleton's common prefix.
std::vector<std::string> local_names(const Skeleton& sk) {
  const std::string prefix = common_prefix(sk);
  std::vector<std::string> out;
  for (const Bone& b : sk.bones) {
    std::string name = strip_namespace(b.name);
    if (!prefix.empty() && name.size() > prefix.size() && name.compare(0, prefix.size(), prefix) == 0)
      name.erase(0, prefix.size());
    out.push_back(std::move(name));
  }
  return out;
}

std::vector<std::string> split_tokens(const std::string& s) {
  std::vector<std::string> out;
  std::string cur;
  auto flush = [&] {
    if (!cur.empty()) out.push_back(cur);
    cur.clear();
  };
  for (size_t i = 0; i < s.size(); ++i) {
    const unsigned char c = static_cast<unsigned char>(s[i]);
    if (!std::isalnum(c)) {
      flush();
      continue;
    }
    if (!cur.empty()) {
      const unsigned char p = static_cast<unsigned char>(cur.back());
      const bool digit_change = std::isdigit(p) != std::isdigit(c);
      const bool lower_upper = std::islower(p) && std::isupper(c);
      // "LThumb": an upper-case letter followed by upper+lower starts a new token.
      const bool acronym_end = std::isupper(p) && std::isupper(c) && i + 1 < s.size() &&
                               std::islower(static_cast<unsigned char>(s[i + 1]));
      if (digit_change || lower_upper || acronym_end) flush();
    }
    cur.push_back(static_cast<char>(c));
  }
  flush();
  return out;
}

const std::set<std::string>& known_words() {
  static const std::set<std::string> w = {
      "hipjoint", "hip",      "thigh",    "upleg",  "upperleg", "femur",   "uleg",     "leg",      "calf",
      "lowerleg", "tibia",    "shin",     "knee",   "loleg",    "foot",    "ankle",    "toe",      "toes",
      "toebase",  "ball",     "clavicle", "collar", "collarbone", "clav",  "shoulder", "upperarm", "humerus",
      "uparm",    "arm",      "forearm",  "lowerarm", "radius", "elbow",   "loarm",    "hand",     "wrist",
      "thumb",    "femur",    "fingers",  "fingerbase"};
  return w;
}

// `name`: a joint's local_name.
NameInfo name_info(const std::string& name) {
  static const std::set<std::string> ignore = {"cc", "base", "bip", "mixamorig", "def", "jnt", "bone", "b", "j",
                                               "sk", "bn", "mch", "org", "rig", "char", "ctrl"};
  NameInfo info;
  std::vector<std::string> tokens = split_tokens(name);
  std::string word;
  for (const std::string& t0 : tokens) {
    const std::string t = text::lower(t0);
    if (std::isdigit(static_cast<unsigned char>(t[0]))) continue;
    if (info.side == Side::None && (t == "left" || t == "l" || t == "lf" || t == "lft")) {
      info.side = Side::Left;
      continue;
    }
    if (info.side == Side::None && (t == "right" || t == "r" || t == "rt" || t == "rgt" || t == "rht")) {
      info.side = Side::Right;
      continue;
    }
    if (ignore.count(t)) continue;
    word += t;
  }
  // ASF style "lfemur", "rtibia": a side letter glued to a known limb word.
  if (info.side == Side::None && word.size() > 2 && (word[0] == 'l' || word[0] == 'r') &&
      known_words().count(word.substr(1))) {
    info.side = word[0] == 'l' ? Side::Left : Side::Right;
    word = word.substr(1);
  }
  info.word = word;
  return info;
}

// ---- the matcher ----

class Matcher {
 public:
  // `names`: local_names(sk).
  Matcher(const Skeleton& sk, JointMapping& m, const std::vector<std::string>& names) : sk_(sk), m_(m) {
    info_.reserve(names.size());
    for (const std::string& name : names) info_.push_back(name_info(name));
    depth_.assign(sk.bones.size(), 0);
    for (int k : sk.topological_order) {
      const int p = sk.bones[static_cast<size_t>(k)].parent;
      depth_[static_cast<size_t>(k)] = p < 0 ? 0 : depth_[static_cast<size_t>(p)] + 1;
    }
  }

  bool is_ancestor(int a, int b) const {  // a strictly above b
    for (int p = sk_.bones[static_cast<size_t>(b)].parent; p >= 0; p = sk_.bones[static_cast<size_t>(p)].parent)
      if (p == a) return true;
    return false;
  }
  int lca(int a, int b) const {
    std::set<int> up;
    for (int p = a; p >= 0; p = sk_.bones[static_cast<size_t>(p)].parent) up.insert(p);
    for (int p = b; p >= 0; p = sk_.bones[static_cast<size_t>(p)].parent)
      if (up.count(p)) return p;
    return -1;
  }
  bool used(int b) const {
    for (const auto& [c, x] : m_.bones)
      if (x == b) return true;
    return false;
  }
  void set(const std::string& canon, int b, const std::string& how) {
    if (b < 0 || m_.how.count(canon) || used(b)) return;
    m_.bones[canon] = b;
    m_.how[canon] = how;
  }
  // Highest (closest to the root) unused bone of `side` whose word is in `words`, optionally
  // below `below` (-1: anywhere).
  int find(Side side, std::initializer_list<const char*> words, int below = -1) const {
    int best = -1;
    for (size_t k = 0; k < sk_.bones.size(); ++k) {
      if (info_[k].side != side || used(static_cast<int>(k))) continue;
      bool ok = false;
      for (const char* w : words) ok = ok || info_[k].word == w;
      if (!ok) continue;
      if (below >= 0 && !is_ancestor(below, static_cast<int>(k))) continue;
      if (best < 0 || depth_[k] < depth_[static_cast<size_t>(best)]) best = static_cast<int>(k);
    }
    return best;
  }
  int mapped(const std::string& canon) const { return m_.bone(canon); }

  void limbs(Side side, char s) {
    const std::string p(1, s);
    const std::string how = "matched by name";
    // Legs.
    if (mapped(p + "femur") < 0) {
      int f = find(side, {"thigh", "upleg", "upperleg", "femur", "uleg"});
      if (f < 0) {
        const int hip = find(side, {"hip"});
        if (hip >= 0 && find(side, {"knee", "calf", "lowerleg", "tibia", "shin", "leg"}, hip) >= 0) f = hip;
      }
      if (f < 0) {
        const int leg = find(side, {"leg"});
        if (leg >= 0 && find(side, {"knee", "calf", "lowerleg", "tibia", "shin"}, leg) >= 0) f = leg;
      }
      set(p + "femur", f, how);
    }
    const int femur = mapped(p + "femur");
    if (mapped(p + "hipjoint") < 0) {
      int h = find(side, {"hipjoint"});
      if (h < 0 && femur >= 0) {
        const int hip = find(side, {"hip"});
        if (hip >= 0 && is_ancestor(hip, femur)) h = hip;
      }
      set(p + "hipjoint", h, how);
    }
    if (mapped(p + "tibia") < 0 && femur >= 0)
      set(p + "tibia", find(side, {"calf", "lowerleg", "tibia", "shin", "knee", "loleg", "leg"}, femur), how);
    const int tibia = mapped(p + "tibia");
    if (mapped(p + "foot") < 0 && tibia >= 0) {
      int f = find(side, {"ankle"}, tibia);
      if (f < 0) f = find(side, {"foot"}, tibia);
      set(p + "foot", f, how);
    }
    const int foot = mapped(p + "foot");
    if (mapped(p + "toes") < 0 && foot >= 0) {
      int t = find(side, {"toe", "toes", "toebase", "ball"}, foot);
      if (t < 0) t = find(side, {"foot"}, foot);  // SMPL-style ankle -> foot
      set(p + "toes", t, how);
    }
    // Arms.
    if (mapped(p + "clavicle") < 0) {
      int c = find(side, {"clavicle", "collar", "collarbone", "clav"});
      if (c < 0) {
        const int sh = find(side, {"shoulder"});
        if (sh >= 0 && find(side, {"arm", "upperarm", "humerus", "uparm"}, sh) >= 0) c = sh;
      }
      set(p + "clavicle", c, how);
    }
    const int clav = mapped(p + "clavicle");
    if (mapped(p + "humerus") < 0) {
      int h = find(side, {"upperarm", "humerus", "uparm", "arm"}, clav);
      if (h < 0) h = find(side, {"shoulder"}, clav);
      set(p + "humerus", h, how);
    }
    const int hum = mapped(p + "humerus");
    if (mapped(p + "radius") < 0 && hum >= 0)
      set(p + "radius", find(side, {"forearm", "lowerarm", "radius", "elbow", "loarm"}, hum), how);
    const int rad = mapped(p + "radius");
    if (mapped(p + "wrist") < 0 && rad >= 0) {
      int w = find(side, {"wrist"}, rad);
      if (w < 0) w = find(side, {"hand"}, rad);
      set(p + "wrist", w, how);
    }
    const int wrist = mapped(p + "wrist");
    if (wrist >= 0) {
      if (mapped(p + "hand") < 0) set(p + "hand", find(side, {"hand", "fingerbase"}, wrist), how);
      if (mapped(p + "thumb") < 0) set(p + "thumb", find(side, {"thumb"}, wrist), how);
    }
  }

  void trunk() {
    const std::string how = "structure";
    const int lf = mapped("lfemur"), rf = mapped("rfemur");
    if (mapped("root") < 0) {
      int root = -1;
      if (lf >= 0 && rf >= 0) root = lca(lf, rf);
      if (root < 0) root = find(Side::None, {"hips", "pelvis", "root", "hip"});
      if (root < 0) root = 0;
      set("root", root, how);
    }
    const int root = mapped("root");
    auto arm = [&](char s) {
      const int c = mapped(std::string(1, s) + "clavicle");
      return c >= 0 ? c : mapped(std::string(1, s) + "humerus");
    };
    const int la = arm('l'), ra = arm('r');
    if (root < 0 || la < 0 || ra < 0) return;
    const int chest = lca(la, ra);
    if (chest < 0 || (chest != root && !is_ancestor(root, chest))) return;
    std::vector<int> chain;  // root (excl) .. chest (incl)
    for (int p = chest; p >= 0 && p != root; p = sk_.bones[static_cast<size_t>(p)].parent) chain.push_back(p);
    std::reverse(chain.begin(), chain.end());
    const size_t n = chain.size();
    if (n >= 1) set("thorax", chain[n - 1], how);
    if (n >= 2) set("lowerback", chain[0], how);
    if (n >= 3) set("upperback", chain[1], how);
    // Neck: chest (excl) .. head (excl).
    int head = mapped("head");
    if (head < 0) head = find(Side::None, {"head"}, chest);
    if (head < 0) return;
    set("head", head, how);
    std::vector<int> neck;
    for (int p = sk_.bones[static_cast<size_t>(head)].parent; p >= 0 && p != chest; p = sk_.bones[static_cast<size_t>(p)].parent)
      neck.push_back(p);
    std::reverse(neck.begin(), neck.end());
    if (!neck.empty()) set("lowerneck", neck.front(), how);
    if (neck.size() >= 2) set("upperneck", neck.back(), how);
  }

 private:
  const Skeleton& sk_;
  JointMapping& m_;
  std::vector<NameInfo> info_;
  std::vector<int> depth_;
};

// Drops joints whose nearest mapped canonical ancestor is not their ancestor in the skeleton.
void check_hierarchy(const Skeleton& sk, JointMapping& m, const std::vector<std::string>& names,
                     const JointMapOverrides& overrides) {
  Matcher helper(sk, m, names);
  for (const auto& cj : canonical_joints()) {
    const int b = m.bone(cj.name);
    if (b < 0) continue;
    std::string a = cj.parent ? cj.parent : "";
    while (!a.empty() && m.bone(a) < 0) a = canonical_parent(a);
    if (a.empty()) continue;
    const int ab = m.bone(a);
    if (!helper.is_ancestor(ab, b)) {
      const auto how = m.how.find(cj.name);
      const bool from_file = how != m.how.end() && how->second == "file";
      m.notes.push_back(std::string(cj.name) + " -> '" + sk.bones[static_cast<size_t>(b)].name +
                        "'" + (from_file ? overrides.where(cj.name) : std::string()) + " dropped: it is not below '" +
                        sk.bones[static_cast<size_t>(ab)].name + "' (" + a + ") in the hierarchy");
      if (from_file) {
        m.dropped_from_file[cj.name] = overrides.where(cj.name);
        if (a == "root" && overrides.count("root")) {
          m.dropped_below_file_root.push_back(cj.name);
          m.file_root_where = "'" + sk.bones[static_cast<size_t>(m.bone("root"))].name + "'" + overrides.where("root");
        }
      }
      m.bones.erase(cj.name);
      m.how.erase(cj.name);
    }
  }
}

}  // namespace

bool mapping_applies(const Skeleton& sk, const JointMapOverrides& overrides) {
  // Lines that rename decide; an identity line ("root<TAB>root", which every CMU ASF skeleton
  // has) only when there are none.
  for (const bool renaming : {true, false}) {
    bool names_any = false;
    for (const auto& [canon, joint] : overrides) {
      if (!joint || (*joint != canon) != renaming) continue;
      names_any = true;
      if (sk.find_bone(*joint) >= 0) return true;
    }
    if (names_any) return false;
  }
  return true;  // only "-" lines (joints no skeleton has): every skeleton
}

JointMapping match_joints(const Skeleton& sk, const JointMapOverrides& overrides, const std::string& file) {
  JointMapping m;
  // User overrides first.
  for (const auto& [canon, joint] : overrides) {
    if (!joint) {
      m.how[canon] = "file: not in this skeleton";
      continue;
    }
    int b = sk.find_bone(*joint);
    // An ASF names its root "root" whatever the rig called it (`convert` writes a rig's hips so):
    // a map's root line holds for it.
    if (b < 0 && canon == "root" && sk.size() > 0 && sk.bones[0].name == "root") b = 0;
    if (b < 0)
      throw InvalidArgument((file.empty() ? std::string("skeleton") : file) + ": the joint mapping names " +
                            text::quote(*joint) + " for " + canon + overrides.where(canon) + ", but the skeleton has no such joint" +
                            closest_names(bone_names(sk), *joint, "its joint names"));
    m.bones[canon] = b;
    m.how[canon] = "file";
  }
  // A root that does not rotate leaves the root factor constant: the pelvis's motion (and the
  // heading) would be lost without a word, 0.23 from the right mapping on a rig whose hips hang
  // below a channel-less armature joint.
  if (const auto root = m.bones.find("root"); root != m.bones.end() && overrides.count("root")) {
    const Bone& r = sk.bones[static_cast<size_t>(root->second)];
    if (std::none_of(r.dofs.begin(), r.dofs.end(), [](Dof d) { return is_rotation(d); })) {
      std::string fix = "map root to the joint where the legs and the spine branch";
      if (r.children.size() == 1) fix += ", probably its one child '" + sk.bones[static_cast<size_t>(r.children[0])].name + "'";
      throw InvalidArgument((file.empty() ? std::string("skeleton") : file) + ": the joint mapping names '" + r.name +
                            "' for root" + overrides.where("root") + ", but that joint does not rotate (it has no "
                            "rotation channels), so the root's motion would be lost; " + fix);
    }
  }
  auto unset = [&](const std::string& canon) { return !m.how.count(canon); };
  const std::vector<std::string> names = local_names(sk);
  // A map's left line naming a joint whose name says right (or the other way round): a map with
  // its sides swapped gives a valid hierarchy, and the mirrored clip (0.75 from the right map).
  for (const auto& [canon, joint] : overrides) {
    if (!joint || canon.size() < 2 || (canon[0] != 'l' && canon[0] != 'r')) continue;
    const std::string partner = (canon[0] == 'l' ? "r" : "l") + canon.substr(1);
    if (!is_canonical(partner)) continue;  // lowerback, root, ...
    const Side want = canon[0] == 'l' ? Side::Left : Side::Right;
    const Side says = name_info(names[static_cast<size_t>(m.bones.at(canon))]).side;
    if (says != Side::None && says != want)
      throw InvalidArgument((file.empty() ? std::string("skeleton") : file) + ": the joint mapping names " +
                            text::quote(*joint) + " for " + canon + overrides.where(canon) + ", but its name says " +
                            (says == Side::Left ? "left" : "right") + ": CMU's " + canon + " is on the subject's own " +
                            (want == Side::Left ? "left" : "right") +
                            " side; a map with left and right swapped compares the mirrored motion (swap its lines)");
  }
  // 1. CMU ASF names.
  for (const auto& cj : canonical_joints()) {
    const int b = sk.find_bone(cj.name);
    if (b >= 0 && unset(cj.name)) {
      m.bones[cj.name] = b;
      m.how[cj.name] = "CMU ASF";
    }
  }
  // 2. The best built-in convention.
  if (m.bones.size() < 5) {
    std::map<std::string, int> stripped;  // local name -> bone
    for (int k = 0; k < sk.size(); ++k) stripped.emplace(names[static_cast<size_t>(k)], k);
    const NamingConvention* best = nullptr;
    size_t best_hits = 0;
    for (const auto& c : builtin_conventions()) {
      size_t hits = 0;
      for (const auto& [canon, joint] : c.joints) hits += stripped.count(joint);
      if (hits * 10 >= c.joints.size() * 7 && hits > best_hits) {
        best = &c;
        best_hits = hits;
      }
    }
    if (best)
      for (const auto& [canon, joint] : best->joints) {
        const auto it = stripped.find(joint);
        if (it != stripped.end() && unset(canon)) {
          m.bones[canon] = it->second;
          m.how[canon] = best->name;
        }
      }
  }
  // 3. Names and structure for the rest.
  Matcher matcher(sk, m, names);
  matcher.limbs(Side::Left, 'l');
  matcher.limbs(Side::Right, 'r');
  matcher.trunk();
  for (auto it = m.how.begin(); it != m.how.end();) {  // "not in this skeleton" entries leave no bone
    if (it->second == "file: not in this skeleton") m.bones.erase(it->first);
    ++it;
  }
  // A reference joint above the hips that carries a root's name (Unreal's `root` above `pelvis`,
  // an extra `Hips` above Mixamo's): the canonical root is where the legs and the spine branch. So
  // when the joint taken as root has one child joint, which branches, and no mapping file names
  // the root, the mapping is made again with that child as the root.
  if (!overrides.count("root") && m.bone("root") >= 0) {
    const Bone& r = sk.bones[static_cast<size_t>(m.bone("root"))];
    if (r.children.size() == 1 && sk.bones[static_cast<size_t>(r.children[0])].children.size() >= 2) {
      const std::string hips = sk.bones[static_cast<size_t>(r.children[0])].name;
      JointMapOverrides again = overrides;
      again["root"] = hips;
      JointMapping moved = match_joints(sk, again, file);
      moved.how["root"] = "structure (below '" + r.name + "', where the legs and spine branch)";
      moved.notes.push_back("'" + r.name + "' has the single child joint '" + hips +
                            "', where the skeleton branches: that is taken as the root (a mapping file can name another)");
      return moved;
    }
  }
  check_hierarchy(sk, m, names, overrides);
  return m;
}

std::string describe_mapping(const JointMapping& m, const Skeleton& sk) {
  std::ostringstream out;
  out << "canonical\tjoint\thow\n";
  std::set<int> used;
  for (const auto& cj : canonical_joints()) {
    const int b = m.bone(cj.name);
    if (b >= 0) used.insert(b);
    const auto how = m.how.find(cj.name);
    out << cj.name << '\t' << (b >= 0 ? sk.bones[static_cast<size_t>(b)].name : "-") << '\t'
        << (b >= 0 && how != m.how.end() ? how->second : "not found") << '\n';
  }
  std::string rest;
  for (int k = 0; k < sk.size(); ++k)
    if (!used.count(k)) rest += (rest.empty() ? "" : ", ") + sk.bones[static_cast<size_t>(k)].name;
  if (!rest.empty()) out << "# joints not mapped: " << rest << '\n';
  for (const auto& n : m.notes) out << "# " << n << '\n';
  return out.str();
}

void require_joints(const JointMapping& m, const std::vector<std::string>& wanted, const std::string& file) {
  std::string missing;
  for (const auto& w : wanted)
    if (m.bone(w) < 0) missing += (missing.empty() ? "" : ", ") + w;
  if (missing.empty()) return;
  // `lieshape joints` reads skeletons: a BVH file itself, or the ASF file of an AMC motion.
  const std::string see = is_bvh_path(file) ? "`lieshape joints " + file + "`" : "`lieshape joints` on its .asf skeleton";
  // Joints the mapping file named but the hierarchy check dropped: that file's lines need fixing.
  std::string dropped;
  bool all_dropped = true;
  for (const auto& w : wanted) {
    if (m.bone(w) >= 0) continue;
    const auto it = m.dropped_from_file.find(w);
    if (it == m.dropped_from_file.end()) all_dropped = false;
    else dropped += (dropped.empty() ? "" : ", ") + w + it->second;
  }
  std::string msg = file + ": the skeleton has no joint for " + missing + " (CMU ASF names; see " + see +
                    " for the mapping found). Fix: ";
  if (m.dropped_below_file_root.size() >= 3) {
    // Many lines "not below the root": the root's line is the likelier mistake.
    msg += std::to_string(m.dropped_below_file_root.size()) + " of the mapping file's lines were dropped for not being "
           "below the joint it names for root, " + m.file_root_where + ": check that line first; ";
  }
  if (!dropped.empty())
    msg += "the mapping file's lines for " + dropped + " name joints that break the hierarchy (below); correct "
           "them, or map the joints above them too" + std::string(all_dropped ? "" : "; for the others, ");
  if (!all_dropped)
    msg += "list them in a mapping file, lines 'canonical<TAB>joint name' "
           "(CLI: --joint-map FILE; npm package: the jointMap option), or, in `lieshape distances`, compare "
           "only the joints every clip has (--joints available) or every joint of one shared skeleton "
           "(--joints all)";
  for (const auto& n : m.notes) msg += "; " + n;
  throw InvalidArgument(msg);
}

}  // namespace lieshape::mocap
