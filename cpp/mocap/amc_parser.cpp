#include "mocap/amc_parser.hpp"

#include <climits>
#include <cmath>
#include <limits>
#include <unordered_map>

#include "core/constants.hpp"
#include "core/error.hpp"
#include "mocap/text_tokens.hpp"

namespace lieshape::mocap {

namespace {

std::string dof_list(const Bone& b) {
  std::string s;
  for (Dof d : b.dofs) s += (s.empty() ? "" : " ") + to_string(d);
  return s.empty() ? "none" : s;
}

}  // namespace

Motion parse_amc(std::string_view text, const std::string& file, const Skeleton& skeleton,
                 const AmcLimits& limits) {
  if (text.size() > limits.max_text_bytes)
    throw ParseError(file, 0, "", "AMC text of " + std::to_string(text.size()) +
                                      " bytes exceeds the limit of " +
                                      std::to_string(limits.max_text_bytes));
  auto fail = [&](int line, const std::string& field, const std::string& msg) {
    throw ParseError(file, line, field, msg);
  };

  Motion m;
  m.offsets = dof_offsets(skeleton);
  const int per_frame = m.values_per_frame();
  const size_t nb = skeleton.bones.size();
  std::unordered_map<std::string_view, int> index;
  index.reserve(nb * 2);
  for (size_t i = 0; i < nb; ++i) index.emplace(skeleton.bones[i].name, static_cast<int>(i));

  bool degrees_flag = false, radians_flag = false;
  std::vector<int> seen_line(nb, 0);  // line a bone appeared on in the current frame, 0 = not yet
  long long frame_number = -1;        // number of the current frame; -1 before the first
  int frame_line = 0;
  double to_rad = 1.0;

  auto finish_frame = [&](int next_line, const char* where) {
    for (size_t b = 0; b < nb; ++b)
      if (!skeleton.bones[b].dofs.empty() && seen_line[b] == 0)
        fail(frame_line, "frame " + std::to_string(frame_number),
             "no line for bone '" + skeleton.bones[b].name + "' between the frame number (line " +
                 std::to_string(frame_line) + ") and " + where + " (line " +
                 std::to_string(next_line) + ")");
    std::fill(seen_line.begin(), seen_line.end(), 0);
  };

  text::LineScanner scanner(text, file);
  text::Line ln;
  while (scanner.next_nonblank(ln)) {
    const std::string_view first = ln.tokens[0];
    if (first.front() == ':') {
      if (frame_number >= 0)
        fail(ln.number, "header", text::quote(first) + " after the first frame");
      const std::string kw = text::lower(first);
      if (kw == ":fully-specified") m.fully_specified = true;
      else if (kw == ":degrees") degrees_flag = true;
      else if (kw == ":radians") radians_flag = true;
      else fail(ln.number, "header", "unknown keyword " + text::quote(first));
      if (ln.tokens.size() != 1) fail(ln.number, kw, "unexpected text after the keyword");
      if (degrees_flag && radians_flag) fail(ln.number, "header", "both :DEGREES and :RADIANS");
      continue;
    }
    long long number;
    if (ln.tokens.size() == 1 && text::parse_integer(first, number)) {
      // A frame-number line.
      if (frame_number < 0) {
        if (number < 0) fail(ln.number, "frame number", "must be >= 0, got " + text::quote(first));
        if (number > INT_MAX) fail(ln.number, "frame number", text::quote(first) + " is too large");
        m.first_frame_number = static_cast<int>(number);
        m.file_angle_unit = degrees_flag   ? AngleUnit::Degrees
                            : radians_flag ? AngleUnit::Radians
                                           : skeleton.units.angle;
        to_rad = m.file_angle_unit == AngleUnit::Degrees ? kPi / 180.0 : 1.0;
      } else {
        finish_frame(ln.number, "the next frame number");
        if (number != frame_number + 1)
          fail(ln.number, "frame number",
               "expected frame " + std::to_string(frame_number + 1) + ", got " + text::quote(first) +
                   (number <= frame_number ? " (repeated or out of order)" : " (frames missing)"));
      }
      if (m.frame_count >= limits.max_frames)
        fail(ln.number, "frame number",
             "more than " + std::to_string(limits.max_frames) + " frames");
      frame_number = number;
      frame_line = ln.number;
      ++m.frame_count;
      m.values.resize(m.values.size() + static_cast<size_t>(per_frame),
                      std::numeric_limits<double>::quiet_NaN());
      continue;
    }
    // A bone line.
    if (frame_number < 0)
      fail(ln.number, "frame number",
           "expected a frame number before bone data, got " + text::quote(first));
    const auto it = index.find(first);
    if (it == index.end())
      fail(ln.number, "bone", "unknown bone " + text::quote(first) + " (not in the skeleton)");
    const int b = it->second;
    const Bone& bone = skeleton.bones[static_cast<size_t>(b)];
    if (seen_line[static_cast<size_t>(b)] != 0)
      fail(ln.number, bone.name,
           "given twice in frame " + std::to_string(frame_number) + " (first on line " +
               std::to_string(seen_line[static_cast<size_t>(b)]) + ")");
    seen_line[static_cast<size_t>(b)] = ln.number;
    const size_t got = ln.tokens.size() - 1;
    if (got != bone.dofs.size()) {
      // Short on the file's last line: the file was cut off (a download or copy that stopped).
      const std::string_view last = ln.tokens.back();
      const bool at_end = got < bone.dofs.size() &&
                          text.find_first_not_of(" \t\r\n", static_cast<size_t>(last.data() + last.size() - text.data())) ==
                              std::string_view::npos;
      fail(ln.number, bone.name,
           "has " + std::to_string(got) + " values, the skeleton expects " + std::to_string(bone.dofs.size()) +
               " (dof " + dof_list(bone) + ")" +
               (at_end ? "; the file ends here, in the middle of frame " + std::to_string(frame_number) +
                             ": it looks cut off"
                       : std::string()));
    }
    double* out = m.values.data() + (m.values.size() - static_cast<size_t>(per_frame)) +
                  m.offsets[static_cast<size_t>(b)];
    for (size_t i = 0; i < got; ++i) {
      double v = 0.0;
      const std::string field = bone.name + " " + to_string(bone.dofs[i]);
      switch (text::parse_number(ln.tokens[i + 1], v)) {
        case text::NumberStatus::Ok: break;
        case text::NumberStatus::NonFinite:
          fail(ln.number, field, text::quote(ln.tokens[i + 1]) + " is not a finite number");
          break;
        case text::NumberStatus::NotANumber:
          fail(ln.number, field, text::quote(ln.tokens[i + 1]) + " is not a number");
          break;
      }
      if (is_rotation(bone.dofs[i]) && std::abs(v * to_rad) > kMaxFileAngleDegrees * (kPi / 180.0))
        fail(ln.number, field,
             text::quote(ln.tokens[i + 1]) + (to_rad == 1.0 ? " radians" : " degrees") +
                 " is not a recorded angle (at most 1e9 degrees): the file looks damaged");
      out[i] = is_rotation(bone.dofs[i]) ? v * to_rad : v;
    }
  }
  if (frame_number < 0) fail(scanner.line_number(), "frames", "the motion has no frames");
  finish_frame(scanner.line_number(), "the end of the file");
  return m;
}

}  // namespace lieshape::mocap
