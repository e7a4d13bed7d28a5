#include "mocap/amc_window.hpp"

#include <vector>

#include "core/error.hpp"

namespace lieshape::mocap {

namespace {

bool is_space(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f'; }

/// True when the line's only token (before a '#' comment) is an integer, as parse_amc reads a
/// frame-number line.
bool is_frame_number_line(std::string_view line) {
  size_t i = 0;
  while (i < line.size() && is_space(line[i])) ++i;
  if (i < line.size() && (line[i] == '+' || line[i] == '-')) ++i;
  const size_t digits = i;
  while (i < line.size() && line[i] >= '0' && line[i] <= '9') ++i;
  if (i == digits) return false;
  while (i < line.size() && is_space(line[i])) ++i;
  return i == line.size() || line[i] == '#';
}

/// Byte offsets of the frame-number lines, and the number of '\n' before each.
struct FrameLines {
  std::vector<size_t> offset;
  std::vector<int> newlines_before;
};

FrameLines scan(std::string_view text, size_t stop_after) {
  FrameLines f;
  size_t pos = 0;
  int newlines = 0;
  while (pos < text.size()) {
    const size_t nl = text.find('\n', pos);
    const size_t end = nl == std::string_view::npos ? text.size() : nl;
    if (is_frame_number_line(text.substr(pos, end - pos))) {
      f.offset.push_back(pos);
      f.newlines_before.push_back(newlines);
      if (f.offset.size() > stop_after) break;
    }
    if (nl == std::string_view::npos) break;
    pos = nl + 1;
    ++newlines;
  }
  return f;
}

}  // namespace

int count_amc_frames(std::string_view text) {
  return static_cast<int>(scan(text, std::string_view::npos).offset.size());
}

Motion parse_amc_frames(std::string_view text, const std::string& file, const Skeleton& skeleton,
                        const FrameRange& range, const AmcLimits& limits) {
  if (text.size() > limits.max_text_bytes) return parse_amc(text, file, skeleton, limits);  // its message
  // Scan up to the frame after the window (its line ends the window).
  const FrameLines f = scan(text, range.end > 0 ? static_cast<size_t>(range.end) : 0);
  const int frames_seen = static_cast<int>(f.offset.size());
  if (frames_seen == 0) return parse_amc(text, file, skeleton, limits);  // its message for a file without frames
  if (range.start < 0 || range.end > frames_seen || range.end - range.start < 2) {
    // A bad range: report a malformed file first, as a whole-file parse would, then the range.
    check_frame_range(range, parse_amc(text, file, skeleton, limits).frames(), "frames");
  }
  if (range.start == 0 && range.end == frames_seen) return parse_amc(text, file, skeleton, limits);
  const size_t header_end = f.offset.front();
  const size_t begin = f.offset[static_cast<size_t>(range.start)];
  const size_t end = static_cast<size_t>(range.end) < f.offset.size() ? f.offset[static_cast<size_t>(range.end)] : text.size();
  const int blank_lines = f.newlines_before[static_cast<size_t>(range.start)] - f.newlines_before.front();
  std::string window;
  window.reserve(header_end + static_cast<size_t>(blank_lines) + (end - begin));
  window.append(text.substr(0, header_end));
  window.append(static_cast<size_t>(blank_lines), '\n');
  window.append(text.substr(begin, end - begin));
  return parse_amc(window, file, skeleton, limits);
}

}  // namespace lieshape::mocap
