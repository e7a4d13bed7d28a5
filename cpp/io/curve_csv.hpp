#pragma once
/// \file curve_csv.hpp
/// The curve file format of the CLI: CSV, one row per sample,
///   s, then for each factor its rotation R row-major (9 numbers)        -- SO(3)^n,
///   s, then for each factor R row-major followed by t (12 numbers)     -- SE(3)^n.
/// The number of factors follows from the column count. The s column may use any strictly
/// increasing values (frame numbers, seconds); it is mapped affinely onto [0, 1].
/// Blank lines and lines starting with '#' are ignored; an optional header line is skipped.
#include <string>
#include <string_view>

#include "curve/discrete_curve.hpp"

namespace lieshape::io {

/// Throws ParseError (file, line, column) for malformed text and InvalidArgument for curves that
/// are not valid (e.g. a non-orthogonal rotation, whose message names the line).
curve::DiscreteCurve read_curve_csv(std::string_view text, const std::string& file,
                                    lie::GroupKind kind);

/// Writes `c` in the same format (17 significant digits, round-trips exactly).
std::string write_curve_csv(const curve::DiscreteCurve& c);

}  // namespace lieshape::io
