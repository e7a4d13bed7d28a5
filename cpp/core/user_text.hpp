#pragma once
/// \file user_text.hpp
/// How values appear in messages meant for people (every error message of lieshape goes through
/// these; the message format itself is in error.hpp).
///  - `escape`: text from an input file or a path, made safe to print: valid UTF-8 is kept,
///    control bytes become \t \r \n \0 or \xHH, bytes that are not UTF-8 become \xHH; cut after
///    `max_chars` characters with "...". Nothing is ever cut at an embedded NUL.
///  - `quote`: `escape` in single quotes.
///  - `format_number`: a double as a person writes it: the shortest decimal that reads back to the
///    same double ("-1", "0.1", "1e-7", "1.5e308"), "NaN", "infinity", "-infinity"; integers below
///    1e15 in plain digits. Never C's "%f" ("-1.000000").
///  - `format_bytes`: a size in binary units, one decimal ("1.5 GiB", "512 B").
#include <cstddef>
#include <string>
#include <string_view>

namespace lieshape {

std::string escape(std::string_view text, std::size_t max_chars = 60);
std::string quote(std::string_view text, std::size_t max_chars = 40);
/// `quote` for a path: a path longer than `max_chars` keeps its file name whole and loses the
/// start of its folders instead ('.../subjects/16/16_45.amc'), so the file is still named.
std::string quote_path(std::string_view path, std::size_t max_chars = 60);
std::string format_number(double value);
std::string format_bytes(double bytes);

/// Length (1..4) of the valid UTF-8 sequence that starts at text[i], or 0 when the bytes there are
/// not UTF-8 (overlong forms, surrogates and code points above U+10FFFF are not).
std::size_t utf8_sequence_length(std::string_view text, std::size_t i);

}  // namespace lieshape
