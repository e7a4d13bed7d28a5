#include "cli/alignment_report.hpp"

#include <cstdio>
#include <nlohmann/json.hpp>

#include "core/error.hpp"

namespace lieshape::cli {

std::string render_alignment(const align::Alignment& a, const std::string& format) {
  if (format == "json") {
    nlohmann::json j;
    j["distance"] = a.distance;
    j["unaligned_distance"] = a.unaligned_distance;
    j["energy"] = a.energy;
    j["grid"] = std::vector<double>(a.grid.data(), a.grid.data() + a.grid.size());
    j["phi"] = std::vector<double>(a.phi.data(), a.phi.data() + a.phi.size());
    j["path"] = a.path;
    return j.dump(1) + "\n";
  }
  if (format != "text") throw InvalidArgument("unknown --format '" + format + "' (text or json)");
  std::string out;
  char buf[160];
  std::snprintf(buf, sizeof buf, "distance %.17g\nunaligned_distance %.17g\nenergy %.17g\nphi\n",
                a.distance, a.unaligned_distance, a.energy);
  out += buf;
  for (Eigen::Index m = 0; m < a.phi.size(); ++m) {
    std::snprintf(buf, sizeof buf, "%.17g %.17g\n", a.grid[m], a.phi[m]);
    out += buf;
  }
  return out;
}

}  // namespace lieshape::cli
