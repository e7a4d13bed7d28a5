#include "io/text_lines.hpp"

#include "core/error.hpp"
#include "core/user_text.hpp"

namespace lieshape::io {

std::string_view checked_text(std::string_view text, const std::string& file) {
  if (text.size() >= 3 && text.substr(0, 3) == "\xEF\xBB\xBF") text.remove_prefix(3);
  if (!text.empty() && text.back() == '\x1A') text.remove_suffix(1);
  int line = 1;
  std::size_t line_start = 0;
  for (std::size_t i = 0; i < text.size();) {
    const char c = text[i];
    if (c == '\n' || c == '\r') {
      if (c == '\r' && i + 1 < text.size() && text[i + 1] == '\n') ++i;
      ++i;
      ++line;
      line_start = i;
      continue;
    }
    const auto column = [&] { return "column " + std::to_string(i - line_start + 1); };
    if (c == '\0')
      throw ParseError(file, line, column(), "contains a NUL byte",
                       "expected a text file; is this a binary file?");
    if (static_cast<unsigned char>(c) < 0x80) {
      ++i;
      continue;
    }
    const std::size_t n = utf8_sequence_length(text, i);
    if (n == 0)
      throw ParseError(file, line, column(),
                       "byte " + escape(text.substr(i, 1)) + " is not UTF-8 text",
                       "expected UTF-8 or ASCII; save the file as UTF-8");
    i += n;
  }
  return text;
}

TextLines::TextLines(std::string_view text, std::string file)
    : text_(checked_text(text, file)), file_(std::move(file)) {}

bool TextLines::next(TextLine& line) {
  if (pos_ >= text_.size()) return false;
  std::size_t eol = text_.find_first_of("\r\n", pos_);
  if (eol == std::string_view::npos) eol = text_.size();
  std::string_view raw = text_.substr(pos_, eol - pos_);
  pos_ = eol;
  if (pos_ < text_.size()) {
    if (text_[pos_] == '\r' && pos_ + 1 < text_.size() && text_[pos_ + 1] == '\n') ++pos_;
    ++pos_;
  }
  while (!raw.empty() && is_blank(raw.back())) raw.remove_suffix(1);
  line.number = ++line_no_;
  line.text = raw;
  return true;
}

}  // namespace lieshape::io
