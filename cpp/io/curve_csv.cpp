#include "io/curve_csv.hpp"

#include <cstdio>

#include "core/error.hpp"
#include "curve/input_curve.hpp"
#include "io/csv_reader.hpp"

namespace lieshape::io {

curve::DiscreteCurve read_curve_csv(std::string_view text, const std::string& file,
                                    lie::GroupKind kind) {
  const NumericTable table = read_numeric_csv(text, file);
  const RowMatrix& v = table.values;
  const int per_factor = kind == lie::GroupKind::SO3 ? 9 : 12;
  if (v.rows() < 2)
    throw ParseError(file, 0, "", "has " + std::to_string(v.rows()) + " sample rows",
                     "expected at least 2 for a curve");
  if (v.cols() < 1 + per_factor || (v.cols() - 1) % per_factor != 0)
    throw ParseError(file, table.source_lines.front(), "row",
                     "has " + std::to_string(v.cols()) + " columns",
                     "expected s and then " + std::to_string(per_factor) + " per " + lie::to_string(kind) +
                         " factor: " + std::to_string(1 + per_factor) + ", " + std::to_string(1 + 2 * per_factor) +
                         ", ... columns; is --group right?");
  const lie::ProductGroup group{kind, static_cast<int>((v.cols() - 1) / per_factor)};
  VectorXd grid = v.col(0);
  const auto line_of = [&](Eigen::Index k) { return table.source_lines[static_cast<size_t>(k)]; };
  for (Eigen::Index k = 1; k < grid.size(); ++k)
    if (!(grid[k] > grid[k - 1]))
      throw ParseError(file, line_of(k), "column 1",
                       "s = " + format_number(grid[k]) + " after s = " + format_number(grid[k - 1]) +
                           " on line " + std::to_string(line_of(k - 1)),
                       "expected s strictly increasing");
  // Rescale s to [0, 1]. Halving first keeps s1 - s0 finite for any finite s (e.g. -1e308..1e308).
  const double s0 = grid[0] / 2, span = grid[grid.size() - 1] / 2 - s0;
  grid = (grid.array() / 2 - s0) / span;
  grid[0] = 0.0;
  grid[grid.size() - 1] = 1.0;
  for (Eigen::Index k = 1; k < grid.size(); ++k)
    if (!(grid[k] > grid[k - 1]))
      throw ParseError(file, line_of(k), "column 1",
                       "s = " + format_number(v(k, 0)) + " is too close to s = " + format_number(v(k - 1, 0)) +
                           " for the range of s to tell them apart after rescaling to [0, 1]",
                       "expected steps of s larger than 1e-15 times its range");

  std::vector<lie::ProductElement> points;
  points.reserve(static_cast<size_t>(v.rows()));
  for (Eigen::Index k = 0; k < v.rows(); ++k) {
    lie::ProductElement p(group);
    for (int f = 0; f < group.factors; ++f) {
      const Eigen::Index c0 = 1 + static_cast<Eigen::Index>(f) * per_factor;
      for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) p.rotation(f)(r, c) = v(k, c0 + 3 * r + c);
      if (kind == lie::GroupKind::SE3) p.translation(f) = v.row(k).segment<3>(c0 + 9).transpose();
    }
    const std::string problem = curve::take_input_sample(p);
    if (!problem.empty()) {
      // 1 + 36 m columns are m SE(3) factors as well as 4m/3 SO(3) ones: the group may be the mistake.
      const int other = per_factor == 9 ? 12 : 9;
      const std::string hint =
          (v.cols() - 1) % other == 0
              ? "; its " + std::to_string(v.cols()) + " columns also fit " +
                    lie::to_string(kind == lie::GroupKind::SO3 ? lie::GroupKind::SE3 : lie::GroupKind::SO3) + "^" +
                    std::to_string((v.cols() - 1) / other) + ": is --group right?"
              : std::string();
      throw ParseError(file, line_of(k), "sample " + std::to_string(k), problem,
                       "expected rotation matrices to within 1e-4, i.e. at least 5 significant digits" + hint);
    }
    points.push_back(std::move(p));
  }
  // Every sample is now finite and on SO(3)^n to rounding (curve/input_curve.hpp).
  return curve::DiscreteCurve::from_trusted(group, std::move(grid), std::move(points));
}

std::optional<lie::GroupKind> curve_csv_group(std::string_view text) {
  constexpr std::string_view kBom = "\xEF\xBB\xBF", kHead = "# lieshape curve: ";
  if (text.substr(0, kBom.size()) == kBom) text.remove_prefix(kBom.size());
  if (text.substr(0, kHead.size()) != kHead) return std::nullopt;
  const std::string_view group = text.substr(kHead.size(), 5);
  if (group == "SO(3)") return lie::GroupKind::SO3;
  if (group == "SE(3)") return lie::GroupKind::SE3;
  return std::nullopt;
}

lie::GroupKind curve_csv_kind(std::string_view text, const std::string& file, std::optional<lie::GroupKind> given) {
  const std::optional<lie::GroupKind> own = curve_csv_group(text);
  if (given && own && *given != *own)
    throw InvalidArgument(file + ": its first line says it is a curve in " + lie::to_string(*own) +
                          ", but it was to be read as one in " + lie::to_string(*given) +
                          " (leave the group out to read it as the file says)");
  return given ? *given : own ? *own : lie::GroupKind::SO3;
}

std::string write_curve_csv(const curve::DiscreteCurve& c) {
  std::string out = "# lieshape curve: " + c.group().name() +
                    ", columns: s, then per factor R row-major" +
                    (c.group().kind == lie::GroupKind::SE3 ? " and t" : "") + "\n";
  char buf[40];
  for (int k = 0; k < c.size(); ++k) {
    std::snprintf(buf, sizeof buf, "%.17g", c.grid()[k]);
    out += buf;
    const lie::ProductElement& p = c.point(k);
    for (int f = 0; f < c.group().factors; ++f) {
      for (int r = 0; r < 3; ++r)
        for (int col = 0; col < 3; ++col) {
          std::snprintf(buf, sizeof buf, ",%.17g", p.rotation(f)(r, col));
          out += buf;
        }
      if (c.group().kind == lie::GroupKind::SE3)
        for (int r = 0; r < 3; ++r) {
          std::snprintf(buf, sizeof buf, ",%.17g", p.translation(f)[r]);
          out += buf;
        }
    }
    out += '\n';
  }
  return out;
}

}  // namespace lieshape::io
