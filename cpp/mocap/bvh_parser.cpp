#include "mocap/bvh_parser.hpp"

#include <cmath>
#include <unordered_map>

#include "core/error.hpp"
#include "core/frame_rate.hpp"
#include "core/user_text.hpp"
#include "mocap/text_tokens.hpp"

namespace lieshape::mocap {

std::string to_string(BvhChannel c) {
  static const char* const names[] = {"Xposition", "Yposition", "Zposition",
                                      "Xrotation", "Yrotation", "Zrotation"};
  return names[static_cast<int>(c)];
}

namespace {

using text::Line;

bool parse_channel(std::string_view token, BvhChannel& out) {
  const std::string t = text::lower(token);
  static const char* const names[] = {"xposition", "yposition", "zposition",
                                      "xrotation", "yrotation", "zrotation"};
  for (int i = 0; i < 6; ++i)
    if (t == names[i]) {
      out = static_cast<BvhChannel>(i);
      return true;
    }
  return false;
}

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t' || s.front() == '\r')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r')) s.remove_suffix(1);
  return s;
}

class BvhParser {
 public:
  BvhParser(std::string_view text, const std::string& file, const BvhLimits& limits)
      : text_(text), scanner_(text, file), file_(file), limits_(limits) {}

  BvhClip parse();

 private:
  [[noreturn]] void fail(int line, const std::string& field, const std::string& msg) const {
    throw ParseError(file_, line, field, msg);
  }
  bool next(Line& ln) { return scanner_.next_nonblank(ln); }
  std::string keyword(const Line& ln) const { return text::lower(ln.tokens[0]); }
  // Whether the line ends with a '{' token (which it then drops from `ln.tokens`).
  static bool take_open_brace(Line& ln) {
    if (ln.tokens.size() > 1 && ln.tokens.back() == "{") {
      ln.tokens.pop_back();
      return true;
    }
    return false;
  }
  void expect_open_brace(const std::string& what, int line) {
    Line ln;
    if (!next(ln)) fail(line, what, "expected '{' after it, the file ends");
    if (ln.tokens.size() != 1 || ln.tokens[0] != "{")
      fail(ln.number, what, "expected '{' on the line after line " + std::to_string(line) + ", got " +
                                text::quote(ln.raw));
  }
  double number(const Line& ln, size_t i, const std::string& field) const {
    double v = 0.0;
    switch (text::parse_number(ln.tokens[i], v)) {
      case text::NumberStatus::Ok: return v;
      case text::NumberStatus::NonFinite:
        fail(ln.number, field, text::quote(ln.tokens[i]) + " is not a finite number");
      case text::NumberStatus::NotANumber: break;
    }
    fail(ln.number, field, text::quote(ln.tokens[i]) + " is not a number");
  }
  Vector3 offset(const Line& ln, const std::string& who) const {
    const std::string field = who + " OFFSET";
    if (ln.tokens.size() != 4)
      fail(ln.number, field, "expected 3 numbers (x y z), got " + std::to_string(ln.tokens.size() - 1));
    return {number(ln, 1, field), number(ln, 2, field), number(ln, 3, field)};
  }
  std::string joint_name(const Line& ln, const char* keyword_text) const;
  void parse_joint(const Line& header, int parent, int depth);
  void parse_end_site(const Line& header, int joint);
  void parse_motion();

  std::string_view text_;
  text::LineScanner scanner_;
  const std::string& file_;
  BvhLimits limits_;
  BvhClip clip_;
  std::unordered_map<std::string, int> names_;  // joint name -> line
};

std::string BvhParser::joint_name(const Line& ln, const char* keyword_text) const {
  std::string_view raw = trim(ln.raw);
  raw.remove_prefix(std::min(raw.size(), ln.tokens[0].size()));
  raw = trim(raw);
  if (!raw.empty() && raw.back() == '{') raw = trim(raw.substr(0, raw.size() - 1));
  if (raw.empty()) fail(ln.number, keyword_text, "missing joint name");
  return std::string(raw);
}

void BvhParser::parse_joint(const Line& header_line, int parent, int depth) {
  Line header = header_line;
  const bool brace = take_open_brace(header);
  const char* kw = parent < 0 ? "ROOT" : "JOINT";
  std::string name = joint_name(header_line, kw);
  if (depth > limits_.max_depth)
    fail(header.number, kw, "hierarchy deeper than " + std::to_string(limits_.max_depth) + " joints");
  if (static_cast<int>(clip_.joints.size()) >= limits_.max_joints)
    fail(header.number, kw, "more than " + std::to_string(limits_.max_joints) + " joints");
  const auto [it, inserted] = names_.emplace(name, header.number);
  if (!inserted)
    fail(header.number, kw, "joint name " + text::quote(name) + " already used on line " + std::to_string(it->second));
  const int index = static_cast<int>(clip_.joints.size());
  {
    BvhJoint j;
    j.name = std::move(name);
    j.parent = parent;
    j.line = header.number;
    clip_.joints.push_back(std::move(j));
  }
  if (parent >= 0) clip_.joints[static_cast<size_t>(parent)].children.push_back(index);
  const std::string who = clip_.joints[static_cast<size_t>(index)].name;
  if (!brace) expect_open_brace(kw + std::string(" ") + who, header.number);
  bool have_offset = false, have_channels = false;
  Line ln;
  while (true) {
    if (!next(ln)) fail(scanner_.line_number(), who, "the file ends inside the block of joint " + text::quote(who) +
                                                        " (line " + std::to_string(header.number) + "): missing '}'");
    const std::string k = keyword(ln);
    if (k == "}") {
      if (ln.tokens.size() != 1) fail(ln.number, who, "unexpected text after '}'");
      break;
    }
    if (k == "offset") {
      if (have_offset) fail(ln.number, who + " OFFSET", "given twice");
      if (have_channels || !clip_.joints[static_cast<size_t>(index)].children.empty())
        fail(ln.number, who + " OFFSET", "must come first in the joint's block");
      clip_.joints[static_cast<size_t>(index)].offset = offset(ln, who);
      have_offset = true;
    } else if (k == "channels") {
      const std::string field = who + " CHANNELS";
      if (have_channels) fail(ln.number, field, "given twice");
      if (!have_offset) fail(ln.number, field, "OFFSET must come before CHANNELS");
      long long n = 0;
      if (ln.tokens.size() < 2 || !text::parse_integer(ln.tokens[1], n) || n < 0 || n > 6)
        fail(ln.number, field, "expected a channel count 0..6, got " +
                                   (ln.tokens.size() < 2 ? std::string("nothing") : text::quote(ln.tokens[1])));
      if (static_cast<long long>(ln.tokens.size()) - 2 != n)
        fail(ln.number, field, "says " + std::to_string(n) + " channels but lists " + std::to_string(ln.tokens.size() - 2));
      auto& channels = clip_.joints[static_cast<size_t>(index)].channels;
      for (size_t i = 2; i < ln.tokens.size(); ++i) {
        BvhChannel c;
        if (!parse_channel(ln.tokens[i], c))
          fail(ln.number, field, text::quote(ln.tokens[i]) +
                                     " is not a channel (Xposition Yposition Zposition Xrotation Yrotation Zrotation)");
        for (BvhChannel seen : channels)
          if (seen == c) fail(ln.number, field, "channel " + to_string(c) + " listed twice");
        channels.push_back(c);
      }
      have_channels = true;
    } else if (k == "joint") {
      if (!have_offset || !have_channels)
        fail(ln.number, who, std::string("OFFSET and CHANNELS must come before its child joints (missing ") +
                                 (have_offset ? "CHANNELS" : "OFFSET") + ")");
      parse_joint(ln, index, depth + 1);
    } else if (k == "end") {
      if (ln.tokens.size() < 2 || text::lower(ln.tokens[1]) != "site")
        fail(ln.number, who, "expected 'End Site', got " + text::quote(ln.raw));
      if (!have_offset) fail(ln.number, who, "OFFSET must come before End Site");
      parse_end_site(ln, index);
    } else if (k == "root") {
      fail(ln.number, who, "ROOT inside the block of joint " + text::quote(who) + " (missing '}'?)");
    } else if (k == "motion") {
      fail(ln.number, who, "MOTION inside the block of joint " + text::quote(who) + " (line " +
                               std::to_string(header.number) + "): missing '}'");
    } else {
      fail(ln.number, who, "expected OFFSET, CHANNELS, JOINT, End Site or '}', got " + text::quote(ln.tokens[0]));
    }
  }
  if (!have_offset) fail(ln.number, who, "joint has no OFFSET");
  if (!have_channels) fail(ln.number, who, "joint has no CHANNELS line (write 'CHANNELS 0' for none)");
}

void BvhParser::parse_end_site(const Line& header_line, int joint) {
  Line header = header_line;
  const std::string who = "End Site of " + clip_.joints[static_cast<size_t>(joint)].name;
  if (!take_open_brace(header) || header.tokens.size() != 2) {
    if (header.tokens.size() != 2) fail(header.number, who, "unexpected text after 'End Site'");
    expect_open_brace(who, header.number);
  }
  Line ln;
  bool have_offset = false;
  while (true) {
    if (!next(ln)) fail(scanner_.line_number(), who, "the file ends inside the End Site block: missing '}'");
    const std::string k = keyword(ln);
    if (k == "}") break;
    if (k != "offset") fail(ln.number, who, "expected OFFSET or '}', got " + text::quote(ln.tokens[0]));
    if (have_offset) fail(ln.number, who + " OFFSET", "given twice");
    clip_.joints[static_cast<size_t>(joint)].end_sites.push_back(offset(ln, who));
    have_offset = true;
  }
  if (!have_offset) fail(ln.number, who, "End Site has no OFFSET");
}

void BvhParser::parse_motion() {
  Line ln;
  if (!next(ln)) fail(scanner_.line_number(), "Frames", "the file ends after MOTION: expected 'Frames: N'");
  // "Frames: N" (also "Frames:N").
  long long frames = -1;
  {
    const std::string k = keyword(ln);
    std::string_view value;
    if (k == "frames:" && ln.tokens.size() == 2) value = ln.tokens[1];
    else if (k.rfind("frames:", 0) == 0 && ln.tokens.size() == 1) value = ln.tokens[0].substr(7);
    else fail(ln.number, "Frames", "expected 'Frames: N', got " + text::quote(ln.raw));
    if (!text::parse_integer(value, frames) || frames < limits_.min_frames)
      fail(ln.number, "Frames", "expected a frame count >= " + std::to_string(limits_.min_frames) + ", got " + text::quote(value));
  }
  const int frames_line = ln.number;
  if (!next(ln)) fail(scanner_.line_number(), "Frame Time", "the file ends: expected 'Frame Time: t'");
  {
    if (ln.tokens.size() < 2 || text::lower(ln.tokens[0]) != "frame")
      fail(ln.number, "Frame Time", "expected 'Frame Time: t' (seconds per frame), got " + text::quote(ln.raw));
    std::string_view value;
    const std::string t1 = text::lower(ln.tokens[1]);
    if (t1 == "time:" && ln.tokens.size() == 3) value = ln.tokens[2];
    else if (t1.rfind("time:", 0) == 0 && ln.tokens.size() == 2) value = ln.tokens[1].substr(5);
    else fail(ln.number, "Frame Time", "expected 'Frame Time: t' (seconds per frame), got " + text::quote(ln.raw));
    double t = 0.0;
    if (text::parse_number(value, t) != text::NumberStatus::Ok || !(t > 0.0))
      fail(ln.number, "Frame Time", "expected a positive number of seconds, got " + text::quote(value));
    if (!(t >= kMinFrameSeconds && t <= kMaxFrameSeconds))
      fail(ln.number, "Frame Time",
           "a frame time of " + text::quote(value) + " seconds is outside " + format_number(kMinFrameSeconds) + " to " +
               format_number(kMaxFrameSeconds) + " s (" + format_number(1.0 / t) + " frames per second)");
    clip_.frame_time = t;
  }
  const long long per_frame = clip_.channels_per_frame();
  if (per_frame == 0) fail(frames_line, "Frames", "the hierarchy has no channels, so there is no motion to read");
  if (frames > limits_.max_frames)
    fail(frames_line, "Frames", std::to_string(frames) + " frames exceeds the limit of " + std::to_string(limits_.max_frames));
  if (frames > limits_.max_values / per_frame)
    fail(frames_line, "Frames", std::to_string(frames) + " frames x " + std::to_string(per_frame) +
                                    " channels exceeds the limit of " + std::to_string(limits_.max_values) + " values");
  // Every value takes at least two bytes ("0 "), so a count the text cannot hold is an error
  // before anything is allocated for it.
  const size_t rest = text_.size();
  if (static_cast<unsigned long long>(frames) * static_cast<unsigned long long>(per_frame) > rest / 2 + 1)
    fail(frames_line, "Frames", "says " + std::to_string(frames) + " frames of " + std::to_string(per_frame) +
                                    " values, more than the file's " + std::to_string(rest) + " bytes can hold");
  clip_.values.reserve(static_cast<size_t>(frames * per_frame));
  // Field names for messages: "<joint> <channel>" per value.
  std::vector<std::pair<int, int>> owner;  // value index -> (joint, channel)
  owner.reserve(static_cast<size_t>(per_frame));
  for (size_t j = 0; j < clip_.joints.size(); ++j)
    for (size_t c = 0; c < clip_.joints[j].channels.size(); ++c) owner.emplace_back(static_cast<int>(j), static_cast<int>(c));
  int count = 0;
  while (next(ln)) {
    if (count == frames)
      fail(ln.number, "frame " + std::to_string(count),
           "more frame lines than 'Frames: " + std::to_string(frames) + "' (line " + std::to_string(frames_line) + ")");
    if (static_cast<long long>(ln.tokens.size()) != per_frame)
      fail(ln.number, "frame " + std::to_string(count),
           "has " + std::to_string(ln.tokens.size()) + " values, the hierarchy has " + std::to_string(per_frame) + " channels");
    for (size_t i = 0; i < ln.tokens.size(); ++i) {
      double v = 0.0;
      const auto status = text::parse_number(ln.tokens[i], v);
      if (status != text::NumberStatus::Ok) {
        const BvhJoint& j = clip_.joints[static_cast<size_t>(owner[i].first)];
        fail(ln.number, j.name + " " + to_string(j.channels[static_cast<size_t>(owner[i].second)]),
             "frame " + std::to_string(count) + ": " + text::quote(ln.tokens[i]) +
                 (status == text::NumberStatus::NonFinite ? " is not a finite number" : " is not a number"));
      }
      const BvhChannel channel = clip_.joints[static_cast<size_t>(owner[i].first)].channels[static_cast<size_t>(owner[i].second)];
      if (is_rotation(channel) && std::abs(v) > kMaxFileAngleDegrees) {
        const BvhJoint& j = clip_.joints[static_cast<size_t>(owner[i].first)];
        fail(ln.number, j.name + " " + to_string(channel),
             "frame " + std::to_string(count) + ": " + text::quote(ln.tokens[i]) +
                 " degrees is not a recorded angle (at most 1e9 degrees): the file looks damaged");
      }
      clip_.values.push_back(v);
    }
    ++count;
  }
  if (count != frames)
    fail(scanner_.line_number(), "Frames",
         "'Frames: " + std::to_string(frames) + "' (line " + std::to_string(frames_line) + ") but the file has " +
             std::to_string(count) + " frame lines");
  clip_.frame_count = count;
}

BvhClip BvhParser::parse() {
  if (text_.size() > limits_.max_text_bytes)
    fail(0, "", "BVH text of " + std::to_string(text_.size()) + " bytes exceeds the limit of " +
                    std::to_string(limits_.max_text_bytes));
  Line ln;
  if (!next(ln)) fail(0, "HIERARCHY", "the file is empty");
  if (keyword(ln) != "hierarchy" || ln.tokens.size() != 1)
    fail(ln.number, "HIERARCHY", "a BVH file starts with the line 'HIERARCHY', got " + text::quote(ln.raw));
  if (!next(ln)) fail(ln.number, "ROOT", "the file ends after HIERARCHY: expected 'ROOT name'");
  if (keyword(ln) != "root") fail(ln.number, "ROOT", "expected 'ROOT name', got " + text::quote(ln.raw));
  parse_joint(ln, -1, 0);
  clip_.channel_offsets.reserve(clip_.joints.size() + 1);
  int total = 0;
  for (const BvhJoint& j : clip_.joints) {
    clip_.channel_offsets.push_back(total);
    total += static_cast<int>(j.channels.size());
  }
  clip_.channel_offsets.push_back(total);
  if (!next(ln)) fail(scanner_.line_number(), "MOTION", "the file ends after the hierarchy: expected 'MOTION'");
  if (keyword(ln) == "root")
    fail(ln.number, "ROOT", "a second hierarchy: files with several ROOTs are not supported");
  if (keyword(ln) != "motion" || ln.tokens.size() != 1)
    fail(ln.number, "MOTION", "expected 'MOTION' after the hierarchy, got " + text::quote(ln.raw));
  parse_motion();
  return std::move(clip_);
}

}  // namespace

bool is_bvh_path(std::string_view path) {
  return path.size() >= 4 && text::lower(path.substr(path.size() - 4)) == ".bvh";
}

BvhClip parse_bvh(std::string_view text, const std::string& file, const BvhLimits& limits) {
  if (text.size() >= 3 && text.substr(0, 3) == "\xEF\xBB\xBF") text.remove_prefix(3);  // UTF-8 BOM
  return BvhParser(text, file, limits).parse();
}

}  // namespace lieshape::mocap
