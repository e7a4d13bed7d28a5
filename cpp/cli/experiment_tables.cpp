#include "cli/experiment_tables.hpp"

#include <cctype>
#include <cmath>
#include <sstream>

namespace lieshape::cli {

std::string table_number(double v) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  std::ostringstream s;
  s.precision(12);
  s << v;
  return s.str();
}

std::string weight_suffix(double w) { return w == 1.0 ? "" : "_w" + table_number(w); }

std::string group_slug(const std::string& group_name) {
  std::string out;
  for (char c : group_name) {
    if (c == '(' || c == ')') continue;
    out += c == '^' ? 'x' : static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  }
  return out;
}

std::string labelled_matrix_csv(const std::vector<std::string>& labels, const RowMatrix& D) {
  std::ostringstream s;
  s << "curve";
  for (const auto& l : labels) s << ',' << l;
  s << '\n';
  for (Eigen::Index a = 0; a < D.rows(); ++a) {
    s << labels[static_cast<size_t>(a)];
    for (Eigen::Index b = 0; b < D.cols(); ++b) s << ',' << table_number(D(a, b));
    s << '\n';
  }
  return s.str();
}

}  // namespace lieshape::cli
