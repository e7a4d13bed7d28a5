#pragma once
/// \file curve_csv.hpp
/// The curve file format of the CLI: CSV, one row per sample,
///   s, then for each factor its rotation R row-major (9 numbers)        -- SO(3)^n,
///   s, then for each factor R row-major followed by t (12 numbers)     -- SE(3)^n.
/// The number of factors follows from the column count. The s column may use any strictly
/// increasing values (frame numbers, seconds); it is mapped affinely onto [0, 1].
/// The s column is rescaled without overflow for any finite s. Rotations are accepted within
/// curve::kInputRotationTolerance (1e-4: >= 5 significant digits) and re-projected onto SO(3)
/// (curve/input_curve.hpp). Text handling (BOM, CRLF, header line, ...) is io::read_numeric_csv's.
#include <optional>
#include <string>
#include <string_view>

#include "curve/discrete_curve.hpp"

namespace lieshape::io {

/// Throws ParseError (file, line, column or sample) for malformed text and invalid samples.
curve::DiscreteCurve read_curve_csv(std::string_view text, const std::string& file,
                                    lie::GroupKind kind);

/// Writes `c` in the same format (17 significant digits, round-trips exactly), after a first line
/// naming its group ("# lieshape curve: SE(3)^2, columns: ...").
std::string write_curve_csv(const curve::DiscreteCurve& c);

/// The group a curve CSV's first line names (as write_curve_csv writes it), if it names one.
std::optional<lie::GroupKind> curve_csv_group(std::string_view text);

/// The group to read a curve CSV as: `given` (a front end's option) or else the file's own first
/// line, else SO(3). Throws InvalidArgument naming the file when both are there and differ.
lie::GroupKind curve_csv_kind(std::string_view text, const std::string& file, std::optional<lie::GroupKind> given);

}  // namespace lieshape::io
