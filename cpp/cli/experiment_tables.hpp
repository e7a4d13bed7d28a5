#pragma once
/// \file experiment_tables.hpp
/// Formatting shared by the `lieshape experiment` tables (chapter3, chapter4): numbers with 12
/// significant digits, file-name slugs of group names, and labelled distance-matrix CSVs.
#include <string>
#include <vector>

#include "core/types.hpp"

namespace lieshape::cli {

/// 12 significant digits; "inf", "-inf", "nan" for non-finite values.
std::string table_number(double v);
/// "" for rotation weight 1, else "_w<weight>" (a file-name suffix).
std::string weight_suffix(double w);
/// "SO(3)" -> "so3", "SE(3)^3" -> "se3x3".
std::string group_slug(const std::string& group_name);
/// Header "curve,<labels>", then one row "<label>,<values>" per curve.
std::string labelled_matrix_csv(const std::vector<std::string>& labels, const RowMatrix& D);

}  // namespace lieshape::cli
