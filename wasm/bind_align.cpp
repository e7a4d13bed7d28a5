// Elastic alignment by SRVT + dynamic programming (thesis Algorithm 1, align/dp_alignment.hpp).
#include <emscripten/bind.h>

#include "align/dp_alignment.hpp"
#include "binding_options.hpp"
#include "binding_support.hpp"

namespace lieshape::wasm {
namespace {

/// -> {distance, unalignedDistance, energy, grid, phi, path: Int32Array (i0, j0, i1, j1, ...),
///     solutionGrid1, solutionGrid2[, aligned: curve when options.aligned]}
val align_dp(val a, val b, val options) {
  const curve::DiscreteCurve c1 = curve_from_js(a, "curve a");
  const curve::DiscreteCurve c2 = curve_from_js(b, "curve b");
  const align::Alignment r = align::align_dp(c1, c2, alignment_options_from_js(options));
  std::vector<int> path;
  path.reserve(r.path.size() * 2);
  for (const auto& node : r.path) {
    path.push_back(node[0]);
    path.push_back(node[1]);
  }
  val out = val::object();
  out.set("distance", r.distance);
  out.set("unalignedDistance", r.unaligned_distance);
  out.set("energy", r.energy);
  out.set("grid", to_float64_array(r.grid));
  out.set("phi", to_float64_array(r.phi));
  out.set("path", to_int32_array(path.data(), path.size()));
  out.set("solutionGrid1", to_float64_array(r.solution_grid1));
  out.set("solutionGrid2", to_float64_array(r.solution_grid2));
  if (bool_option(options, "aligned", false)) out.set("aligned", curve_to_js(r.aligned));
  return out;
}

}  // namespace

EMSCRIPTEN_BINDINGS(lieshape_align) { emscripten::function("alignDp", guarded<&align_dp>); }

}  // namespace lieshape::wasm
