#include "mocap/asf_parser.hpp"

#include <cmath>
#include <map>
#include <set>

#include "core/constants.hpp"
#include "core/error.hpp"
#include "mocap/text_tokens.hpp"

namespace lieshape::mocap {

namespace {

using text::Line;
using text::LineScanner;

bool is_section(const Line& ln) { return !ln.tokens.empty() && ln.tokens[0].front() == ':'; }

class AsfParser {
 public:
  AsfParser(std::string_view text, const std::string& file, const AsfLimits& limits)
      : scanner_(text, file), file_(file), limits_(limits) {}

  Skeleton parse();

 private:
  [[noreturn]] void fail(int line, const std::string& field, const std::string& msg) const {
    throw ParseError(file_, line, field, msg);
  }

  double number(const Line& ln, size_t i, const std::string& field, bool allow_inf = false) const {
    if (i >= ln.tokens.size()) fail(ln.number, field, "missing value");
    double v = 0.0;
    switch (text::parse_number(ln.tokens[i], v, allow_inf)) {
      case text::NumberStatus::Ok: return v;
      case text::NumberStatus::NonFinite:
        fail(ln.number, field, text::quote(ln.tokens[i]) + " is not a finite number");
      case text::NumberStatus::NotANumber: break;
    }
    fail(ln.number, field, text::quote(ln.tokens[i]) + " is not a number");
  }

  void expect_count(const Line& ln, size_t count, const std::string& field) const {
    if (ln.tokens.size() != count)
      fail(ln.number, field,
           "expected " + std::to_string(count - 1) + " value(s), got " +
               std::to_string(ln.tokens.size() - 1));
  }

  Vector3 vector3(const Line& ln, const std::string& field) const {
    return {number(ln, 1, field), number(ln, 2, field), number(ln, 3, field)};
  }

  std::string rest_of_line(const Line& ln) const {
    std::string out;
    for (size_t i = 1; i < ln.tokens.size(); ++i) {
      if (i > 1) out += ' ';
      out += ln.tokens[i];
    }
    return out;
  }

  void parse_units(const Line& header);
  void parse_documentation();
  void parse_root(const Line& header);
  void parse_bonedata();
  void parse_bone(const Line& begin);
  void parse_limits(const Line& ln, size_t first_token, Bone& bone, int dof_line);
  void parse_hierarchy(const Line& header);
  void skip_section();
  void finish();

  LineScanner scanner_;
  const std::string& file_;
  AsfLimits limits_;
  Skeleton sk_;
  std::set<std::string> sections_;
  std::vector<int> bone_lines_;  // begin line of each bone (index = bone index)
  std::map<int, int> ids_;       // ASF id -> line
  bool have_root_ = false, have_hierarchy_ = false;
  int hierarchy_line_ = 0;
};

Skeleton AsfParser::parse() {
  Bone root;
  root.name = "root";
  root.id = 0;
  sk_.bones.push_back(root);
  bone_lines_.push_back(0);
  Line ln;
  while (scanner_.next_nonblank(ln)) {
    if (!is_section(ln))
      fail(ln.number, "section",
           "expected a ':keyword' section header, got " + text::quote(ln.tokens[0]));
    const std::string kw = text::lower(ln.tokens[0]);
    if (kw != ":skin" && !sections_.insert(kw).second)
      fail(ln.number, kw, "section appears twice");
    if (kw == ":version") {
      if (ln.tokens.size() < 2) fail(ln.number, kw, "missing value");
      sk_.version = rest_of_line(ln);
    } else if (kw == ":name") {
      if (ln.tokens.size() < 2) fail(ln.number, kw, "missing value");
      sk_.name = rest_of_line(ln);
    } else if (kw == ":units") {
      parse_units(ln);
    } else if (kw == ":documentation") {
      parse_documentation();
    } else if (kw == ":root") {
      parse_root(ln);
    } else if (kw == ":bonedata") {
      parse_bonedata();
    } else if (kw == ":hierarchy") {
      parse_hierarchy(ln);
    } else if (kw == ":skin") {
      skip_section();
    } else {
      fail(ln.number, "section", "unknown section " + text::quote(ln.tokens[0]));
    }
  }
  finish();
  return std::move(sk_);
}

void AsfParser::parse_units(const Line& header) {
  if (header.tokens.size() != 1) fail(header.number, ":units", "unexpected text after ':units'");
  Line ln;
  std::set<std::string> seen;
  while (scanner_.next_nonblank(ln)) {
    if (is_section(ln)) {
      scanner_.push_back(ln);
      break;
    }
    const std::string key = text::lower(ln.tokens[0]);
    const std::string field = "units " + key;
    if (!seen.insert(key).second) fail(ln.number, field, "given twice");
    if (key == "mass" || key == "length") {
      expect_count(ln, 2, field);
      const double v = number(ln, 1, field);
      if (!(v > 0)) fail(ln.number, field, "must be > 0, got " + text::quote(ln.tokens[1]));
      (key == "mass" ? sk_.units.mass : sk_.units.length) = v;
    } else if (key == "angle") {
      expect_count(ln, 2, field);
      const std::string u = text::lower(ln.tokens[1]);
      if (u == "deg" || u == "degree" || u == "degrees") sk_.units.angle = AngleUnit::Degrees;
      else if (u == "rad" || u == "radian" || u == "radians") sk_.units.angle = AngleUnit::Radians;
      else fail(ln.number, field, "expected 'deg' or 'rad', got " + text::quote(ln.tokens[1]));
    } else {
      fail(ln.number, "units", "unknown unit " + text::quote(ln.tokens[0]));
    }
  }
}

void AsfParser::parse_documentation() {
  Line ln;
  std::string doc;
  while (scanner_.next(ln)) {
    if (is_section(ln)) {
      scanner_.push_back(ln);
      break;
    }
    if (doc.size() < (size_t(1) << 16)) {
      if (!doc.empty()) doc += '\n';
      doc += std::string(ln.raw);
    }
  }
  while (!doc.empty() && (doc.back() == '\n' || doc.back() == ' ')) doc.pop_back();
  sk_.documentation = doc;
}

void AsfParser::parse_root(const Line& header) {
  if (header.tokens.size() != 1) fail(header.number, ":root", "unexpected text after ':root'");
  have_root_ = true;
  Bone& root = sk_.bones[0];
  Line ln;
  std::set<std::string> seen;
  while (scanner_.next_nonblank(ln)) {
    if (is_section(ln)) {
      scanner_.push_back(ln);
      break;
    }
    const std::string key = text::lower(ln.tokens[0]);
    const std::string field = "root " + key;
    if (!seen.insert(key).second) fail(ln.number, field, "given twice");
    if (key == "order") {
      std::set<int> dup;
      for (size_t i = 1; i < ln.tokens.size(); ++i) {
        Dof d;
        if (!parse_dof(ln.tokens[i], d) || d == Dof::L)
          fail(ln.number, field,
               text::quote(ln.tokens[i]) + " is not a root dof (tx ty tz rx ry rz)");
        if (!dup.insert(static_cast<int>(d)).second)
          fail(ln.number, field, text::quote(ln.tokens[i]) + " listed twice");
        root.dofs.push_back(d);
      }
    } else if (key == "axis") {
      expect_count(ln, 2, field);
      if (!AxisOrder::parse(ln.tokens[1], root.axis_order))
        fail(ln.number, field,
             "expected an axis order such as XYZ, got " + text::quote(ln.tokens[1]));
    } else if (key == "position") {
      expect_count(ln, 4, field);
      sk_.root_position = vector3(ln, field);
    } else if (key == "orientation") {
      expect_count(ln, 4, field);
      root.axis_angles = vector3(ln, field);
    } else {
      fail(ln.number, "root", "unknown keyword " + text::quote(ln.tokens[0]));
    }
  }
}

void AsfParser::parse_bonedata() {
  Line ln;
  while (scanner_.next_nonblank(ln)) {
    if (is_section(ln)) {
      scanner_.push_back(ln);
      break;
    }
    if (text::lower(ln.tokens[0]) != "begin" || ln.tokens.size() != 1)
      fail(ln.number, "bonedata", "expected 'begin', got " + text::quote(ln.tokens[0]));
    if (static_cast<int>(sk_.bones.size()) - 1 >= limits_.max_bones)
      fail(ln.number, "bonedata", "more than " + std::to_string(limits_.max_bones) + " bones");
    parse_bone(ln);
  }
}

void AsfParser::parse_limits(const Line& ln, size_t first_token, Bone& bone, int dof_line) {
  // Re-join the tokens so "(-160.0 20.0)", "( -160 20 )" and "(-160,20)" all read the same.
  std::string s;
  for (size_t i = first_token; i < ln.tokens.size(); ++i) {
    s += ' ';
    s += ln.tokens[i];
  }
  size_t i = 0;
  auto skip = [&] {
    while (i < s.size() && (s[i] == ' ' || s[i] == ',')) ++i;
  };
  while (true) {
    skip();
    if (i == s.size()) break;
    const std::string field = "limits of " + bone.name;
    if (bone.limits.size() >= bone.dofs.size())
      fail(ln.number, field,
           "more limit pairs than the " + std::to_string(bone.dofs.size()) + " dofs" +
               (dof_line ? "" : " (no 'dof' line before 'limits')"));
    if (s[i] != '(') fail(ln.number, field, "expected '(' to open a limit pair");
    ++i;
    double v[2];
    for (double& x : v) {
      skip();
      const size_t j = i;
      while (i < s.size() && s[i] != ' ' && s[i] != ',' && s[i] != ')' && s[i] != '(') ++i;
      Line tmp;
      tmp.number = ln.number;
      tmp.tokens.push_back(std::string_view(s).substr(j, i - j));
      if (i == j) fail(ln.number, field, "a limit pair needs two numbers");
      x = number(tmp, 0, field, /*allow_inf=*/true);
    }
    skip();
    if (i == s.size() || s[i] != ')') fail(ln.number, field, "expected ')' to close a limit pair");
    ++i;
    if (v[0] > v[1]) fail(ln.number, field, "lower limit exceeds upper limit");
    bone.limits.push_back({v[0], v[1]});
  }
}

void AsfParser::parse_bone(const Line& begin) {
  Bone bone;
  const int begin_line = begin.number;
  const std::string where = "bone block starting at line " + std::to_string(begin_line);
  std::set<std::string> seen;
  int dof_line = 0;
  Line ln;
  bool closed = false;
  while (scanner_.next_nonblank(ln)) {
    if (is_section(ln))
      fail(ln.number, "bonedata", where + " has no 'end' before " + text::quote(ln.tokens[0]));
    const std::string key = text::lower(ln.tokens[0]);
    if (key == "end") {
      if (ln.tokens.size() != 1) fail(ln.number, "end", "unexpected text after 'end'");
      closed = true;
      break;
    }
    if (key == "begin") fail(ln.number, "bonedata", where + " has no 'end' before the next 'begin'");
    const std::string field = key + (bone.name.empty() ? std::string() : " of " + bone.name);
    if (!seen.insert(key).second) fail(ln.number, field, "given twice in one bone block");
    if (key == "id") {
      expect_count(ln, 2, field);
      long long id;
      if (!text::parse_integer(ln.tokens[1], id) || id < 0 || id > 1000000000)
        fail(ln.number, field, text::quote(ln.tokens[1]) + " is not a non-negative integer id");
      bone.id = static_cast<int>(id);
    } else if (key == "name") {
      expect_count(ln, 2, field);
      const std::string_view name = ln.tokens[1];
      if (name.size() > 256) fail(ln.number, field, "name longer than 256 characters");
      if (text::lower(name) == "root") fail(ln.number, field, "a bone may not be called 'root'");
      if (name.front() == ':')
        fail(ln.number, field, "a bone name may not start with ':' (it would read as a keyword)");
      if (sk_.find_bone(name) >= 0)
        fail(ln.number, field, "bone name " + text::quote(name) + " is used twice");
      bone.name = std::string(name);
    } else if (key == "direction") {
      expect_count(ln, 4, field);
      bone.direction = vector3(ln, field);
    } else if (key == "length") {
      expect_count(ln, 2, field);
      bone.length = number(ln, 1, field);
      if (bone.length < 0) fail(ln.number, field, "must be >= 0");
    } else if (key == "axis") {
      expect_count(ln, 5, field);
      bone.axis_angles = {number(ln, 1, field), number(ln, 2, field), number(ln, 3, field)};
      if (!AxisOrder::parse(ln.tokens[4], bone.axis_order))
        fail(ln.number, field,
             "expected an axis order such as XYZ, got " + text::quote(ln.tokens[4]));
    } else if (key == "dof") {
      if (ln.tokens.size() < 2) fail(ln.number, field, "no dofs listed");
      std::set<int> dup;
      for (size_t i = 1; i < ln.tokens.size(); ++i) {
        Dof d;
        if (!parse_dof(ln.tokens[i], d))
          fail(ln.number, field,
               text::quote(ln.tokens[i]) + " is not a dof (rx ry rz tx ty tz l)");
        if (!dup.insert(static_cast<int>(d)).second)
          fail(ln.number, field, text::quote(ln.tokens[i]) + " listed twice");
        bone.dofs.push_back(d);
      }
      dof_line = ln.number;
    } else if (key == "limits") {
      if (bone.name.empty()) bone.name = "<unnamed>";
      parse_limits(ln, 1, bone, dof_line);
      Line more;
      while (bone.limits.size() < bone.dofs.size() && scanner_.next_nonblank(more)) {
        if (more.tokens[0].front() != '(') {
          scanner_.push_back(more);
          break;
        }
        parse_limits(more, 0, bone, dof_line);
      }
      if (bone.name == "<unnamed>") bone.name.clear();
    } else if (key == "bodymass" || key == "cofmass") {
      // Not needed for kinematics; only checked to be numeric.
      for (size_t i = 1; i < ln.tokens.size(); ++i) number(ln, i, field);
    } else if (ln.tokens[0].front() == '(') {
      // A limits pair after the bone's limits are complete: more limits than dofs.
      fail(ln.number, "limits",
           "more limits than the bone's " + std::to_string(bone.dofs.size()) + " dof" +
               (bone.dofs.size() == 1 ? "" : "s") + (dof_line > 0 ? " (dof, line " + std::to_string(dof_line) + ")" : "") +
               ": one (min max) pair per dof");
    } else {
      fail(ln.number, "bonedata", "unknown bone keyword " + text::quote(ln.tokens[0]));
    }
  }
  if (!closed) fail(scanner_.line_number(), "bonedata", where + " ends without 'end' (truncated file?)");
  auto require = [&](const char* key) {
    if (!seen.count(key))
      fail(begin_line, "bonedata",
           where + (bone.name.empty() ? "" : " (" + bone.name + ")") + " has no '" + key + "'");
  };
  require("name");
  require("direction");
  require("length");
  if (!bone.limits.empty() && bone.limits.size() != bone.dofs.size())
    fail(begin_line, "limits of " + bone.name,
         "has " + std::to_string(bone.limits.size()) + " limit pairs for " +
             std::to_string(bone.dofs.size()) + " dofs");
  if (!seen.count("id")) bone.id = static_cast<int>(sk_.bones.size());
  const auto id_it = ids_.find(bone.id);
  if (id_it != ids_.end())
    fail(begin_line, "id of " + bone.name,
         "id " + std::to_string(bone.id) + " already used by the bone at line " +
             std::to_string(id_it->second));
  ids_[bone.id] = begin_line;
  // Scale by the largest entry before normalising: the norm of (1e200, 0, 0) overflows and that
  // of (1e-200, 0, 0) underflows, yet both are the direction (1, 0, 0).
  const double largest = bone.direction.cwiseAbs().maxCoeff();
  if (largest > 0) {
    bone.direction /= largest;
    bone.direction.normalize();
  } else if (bone.length > 0) {
    fail(begin_line, "direction of " + bone.name, "is the zero vector for a bone of length > 0");
  }
  sk_.bones.push_back(std::move(bone));
  bone_lines_.push_back(begin_line);
}

void AsfParser::parse_hierarchy(const Line& header) {
  if (header.tokens.size() != 1)
    fail(header.number, ":hierarchy", "unexpected text after ':hierarchy'");
  have_hierarchy_ = true;
  hierarchy_line_ = header.number;
  Line ln;
  if (!scanner_.next_nonblank(ln))
    fail(scanner_.line_number(), "hierarchy", "expected 'begin' after ':hierarchy' (truncated file?)");
  if (text::lower(ln.tokens[0]) != "begin" || ln.tokens.size() != 1)
    fail(ln.number, "hierarchy", "expected 'begin', got " + text::quote(ln.tokens[0]));
  std::vector<int> line_of_parent_link(sk_.bones.size(), 0);
  bool closed = false;
  while (scanner_.next_nonblank(ln)) {
    if (is_section(ln)) {
      scanner_.push_back(ln);
      break;
    }
    if (text::lower(ln.tokens[0]) == "end" && ln.tokens.size() == 1) {
      closed = true;
      break;
    }
    const int parent = sk_.find_bone(ln.tokens[0]);
    if (parent < 0)
      fail(ln.number, "hierarchy", "unknown bone " + text::quote(ln.tokens[0]) + " (not in :bonedata)");
    if (ln.tokens.size() < 2)
      fail(ln.number, "hierarchy", "parent " + text::quote(ln.tokens[0]) + " has no children listed");
    for (size_t i = 1; i < ln.tokens.size(); ++i) {
      const int child = sk_.find_bone(ln.tokens[i]);
      if (child < 0)
        fail(ln.number, "hierarchy", "unknown bone " + text::quote(ln.tokens[i]) + " (not in :bonedata)");
      if (child == 0) fail(ln.number, "hierarchy", "the root cannot be a child");
      if (child == parent) fail(ln.number, "hierarchy", "bone " + text::quote(ln.tokens[i]) + " is its own parent");
      Bone& c = sk_.bones[static_cast<size_t>(child)];
      if (c.parent >= 0)
        fail(ln.number, "hierarchy",
             "bone " + text::quote(ln.tokens[i]) + " already has parent '" +
                 sk_.bones[static_cast<size_t>(c.parent)].name + "' (line " +
                 std::to_string(line_of_parent_link[static_cast<size_t>(child)]) + ")");
      c.parent = parent;
      line_of_parent_link[static_cast<size_t>(child)] = ln.number;
      sk_.bones[static_cast<size_t>(parent)].children.push_back(child);
    }
  }
  if (!closed) fail(scanner_.line_number(), "hierarchy", "no 'end' (truncated file?)");
}

void AsfParser::skip_section() {
  Line ln;
  while (scanner_.next_nonblank(ln)) {
    if (is_section(ln)) {
      scanner_.push_back(ln);
      break;
    }
  }
}

void AsfParser::finish() {
  const int last = scanner_.line_number();
  if (!have_root_) fail(last, ":root", "the file has no :root section");
  if (sk_.bones.size() > 1 && !have_hierarchy_)
    fail(last, ":hierarchy", "the file has bones but no :hierarchy section");
  // Topological order by breadth-first search from the root; anything not reached is detached
  // (no parent, or on a cycle).
  std::vector<int>& order = sk_.topological_order;
  order.push_back(0);
  for (size_t k = 0; k < order.size(); ++k)
    for (int c : sk_.bones[static_cast<size_t>(order[k])].children) order.push_back(c);
  if (order.size() != sk_.bones.size()) {
    std::vector<bool> reached(sk_.bones.size(), false);
    for (int i : order) reached[static_cast<size_t>(i)] = true;
    for (size_t i = 1; i < sk_.bones.size(); ++i)
      if (!reached[i])
        fail(hierarchy_line_ ? hierarchy_line_ : bone_lines_[i], "hierarchy",
             "bone '" + sk_.bones[i].name + "' (line " + std::to_string(bone_lines_[i]) +
                 ") is not connected to the root");
  }
  // Angles to radians, then the axis rotations C.
  const double to_rad = sk_.units.angle == AngleUnit::Degrees ? kPi / 180.0 : 1.0;
  for (Bone& b : sk_.bones) {
    b.axis_angles *= to_rad;
    for (size_t i = 0; i < b.limits.size() && i < b.dofs.size(); ++i)
      if (is_rotation(b.dofs[i])) {
        b.limits[i].lower *= to_rad;
        b.limits[i].upper *= to_rad;
      }
    b.axis_rotation = compose_axis_rotations(b.axis_order, b.axis_angles);
  }
}

}  // namespace

Skeleton parse_asf(std::string_view text, const std::string& file, const AsfLimits& limits) {
  if (text.size() > limits.max_text_bytes)
    throw ParseError(file, 0, "", "ASF text of " + std::to_string(text.size()) +
                                      " bytes exceeds the limit of " +
                                      std::to_string(limits.max_text_bytes));
  return AsfParser(text, file, limits).parse();
}

}  // namespace lieshape::mocap
