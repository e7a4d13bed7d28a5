#pragma once
/// \file decimal.hpp
/// The one strict parser of numbers in input text (all formats): "C" notation
/// [+-]digits[.digits][e[+-]digits] only; anything else (hex, "nan", "inf", "1,5", trailing
/// garbage) is not a number. A value beyond the double range is NonFinite; a value below the
/// smallest double (underflow) reads as the nearest double (a denormal or 0), never as an error.
#include <string_view>

namespace lieshape::io {

enum class DecimalStatus { Ok, NotANumber, NonFinite };

DecimalStatus parse_decimal(std::string_view token, double& out);

/// True for the words people use for non-finite values ("nan", "inf", "infinity", "-inf", any case).
bool is_non_finite_word(std::string_view token);

}  // namespace lieshape::io
