#pragma once
/// \file distance_csv.hpp
/// The named distance-matrix CSV format of ../shared/reference/thesis/*.csv and of
/// `lieshape distances`: a header `motion,<name_1>,...,<name_n>`, then n rows `<name_i>,v_i1,...,v_in`
/// with the rows in header order. Comma separated; blank lines are accepted; fields are trimmed of
/// spaces and tabs; the text is read by io::TextLines (a UTF-8 BOM, CRLF or CR line ends).
#include <string>
#include <string_view>
#include <vector>

#include "core/types.hpp"

namespace lieshape::analysis {

struct NamedDistanceMatrix {
  std::vector<std::string> names;
  RowMatrix values;
};

/// Parses and validates: header first field `motion`, names non-empty and unique, one row per
/// name in header order with n finite numbers, zero diagonal, non-negative, symmetric
/// (symmetric_entries of distance_matrix.hpp). Throws ParseError(file, line, field, ...)
/// naming the line and the column (or the row/column names).
NamedDistanceMatrix parse_distance_csv(std::string_view text, const std::string& file,
                                       double symmetry_tolerance = 1e-9);

/// The CSV text (values with 17 significant digits, so parsing it back is exact). Throws
/// DimensionMismatch if names and matrix sizes differ, InvalidArgument for a name containing a
/// comma, quote or line break.
std::string write_distance_csv(const NamedDistanceMatrix& m);

/// The sub-matrix of the given names, in that order. Throws InvalidArgument naming a missing or
/// repeated name.
NamedDistanceMatrix restrict_distance_matrix(const NamedDistanceMatrix& m,
                                             const std::vector<std::string>& names);

}  // namespace lieshape::analysis
