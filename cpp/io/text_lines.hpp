#pragma once
/// \file text_lines.hpp
/// The one reader of input text, used by every parser (ASF, AMC, BVH, manifests, curve and
/// numeric CSV), so that every format treats these the same way:
///  - a UTF-8 byte order mark at the very start is skipped (spreadsheets write one), and so is a
///    DOS end-of-file mark (Ctrl-Z, 0x1A) at the very end (old Windows tools write one);
///  - lines end at "\n", "\r\n" or a lone "\r"; line numbers are 1-based;
///  - trailing whitespace (space, tab, \v, \f) is removed from every line, so a trailing tab is
///    never an extra empty field;
///  - a NUL byte anywhere, or bytes that are not UTF-8 (e.g. Latin-1), are a ParseError naming the
///    line and column, raised before any line is returned (the whole text is checked once, on
///    construction). Text is never silently truncated at a NUL.
/// Reading files (and rejecting directories) is the caller's job: see cli/input_file.hpp.
#include <string>
#include <string_view>

namespace lieshape::io {

struct TextLine {
  int number = 0;         ///< 1-based line number
  std::string_view text;  ///< without the line ending and trailing whitespace
};

class TextLines {
 public:
  /// Checks `text` (see the file comment); `file` names it in messages. Throws ParseError.
  TextLines(std::string_view text, std::string file);
  /// Reads the next line; false at the end of the text.
  bool next(TextLine& line);
  /// 1-based number of the last line read (0 before the first).
  int line_number() const { return line_no_; }
  const std::string& file() const { return file_; }

 private:
  std::string_view text_;
  std::string file_;
  std::size_t pos_ = 0;
  int line_no_ = 0;
};

/// The checks of TextLines on their own: returns `text` without its BOM, or throws ParseError.
std::string_view checked_text(std::string_view text, const std::string& file);

/// True for the characters removed at line ends and used to separate tokens: ' ', '\t', '\v', '\f'.
inline bool is_blank(char c) { return c == ' ' || c == '\t' || c == '\v' || c == '\f'; }

}  // namespace lieshape::io
