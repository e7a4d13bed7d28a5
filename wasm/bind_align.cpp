// Alignment of two curves: SRVT + dynamic programming (thesis Algorithm 1, align/dp_alignment.hpp)
// and geodesic interpolation with Levenberg-Marquardt (3.4, align/geodesic_lm_alignment.hpp).
#include <emscripten/bind.h>

#include <cmath>

#include "align/dp_alignment.hpp"
#include "align/dp_trace.hpp"
#include "align/geodesic_lm_alignment.hpp"
#include "binding_options.hpp"
#include "binding_support.hpp"

namespace lieshape::wasm {
namespace {

/// -> {distance, unalignedDistance, energy, grid, phi, path: Int32Array (i0, j0, i1, j1, ...),
///     solutionGrid1, solutionGrid2[, aligned: curve when options.aligned]}
val align_dp(val a, val b, val options) {
  const curve::DiscreteCurve c1 = curve_from_js(a, "curve a");
  const curve::DiscreteCurve c2 = curve_from_js(b, "curve b");
  const align::Alignment r =
      align::align_dp(c1, c2, alignment_options_from_js(options), curve_seconds(a, "curve a"), curve_seconds(b, "curve b"));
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

/// The exact DP of a small pair recorded node by node (align/dp_trace.hpp), for the teaching
/// page's step-through: both curves are moved to start at the identity (2.15) and transformed at
/// their own samples (3.8). Nodes are row-major over (n1 + 1) x (n2 + 1); node n's candidates are
/// offsets[n] .. offsets[n + 1] - 1 of k, l, edge, total.
/// -> {n1, n2, energy, path (i0, j0, ...), value, chosen, offsets, k, l, edge, total}
val trace_dp(val a, val b, val options) {
  const align::AlignmentOptions o = alignment_options_from_js(options);
  const align::PreparedCurve p1 = align::prepare_curve(curve_from_js(a, "curve a"), o.srvt);
  const align::PreparedCurve p2 = align::prepare_curve(curve_from_js(b, "curve b"), o.srvt);
  const align::DpTrace t = align::trace_dp(p1.q, p2.q, o.dp);
  std::vector<int> path, chosen, offsets{0}, ks, ls;
  std::vector<double> value, edge, total;
  for (const auto& node : t.path) {
    path.push_back(node[0]);
    path.push_back(node[1]);
  }
  for (const align::DpTraceNode& node : t.nodes) {
    value.push_back(node.value);
    chosen.push_back(node.chosen);
    for (const align::DpCandidate& c : node.candidates) {
      ks.push_back(c.k);
      ls.push_back(c.l);
      edge.push_back(c.edge);
      total.push_back(c.total);
    }
    offsets.push_back(static_cast<int>(ks.size()));
  }
  val out = val::object();
  out.set("n1", t.n1);
  out.set("n2", t.n2);
  out.set("energy", t.energy);
  out.set("path", to_int32_array(path.data(), path.size()));
  out.set("value", to_float64_array(value));
  out.set("chosen", to_int32_array(chosen.data(), chosen.size()));
  out.set("offsets", to_int32_array(offsets.data(), offsets.size()));
  out.set("k", to_int32_array(ks.data(), ks.size()));
  out.set("l", to_int32_array(ls.data(), ls.size()));
  out.set("edge", to_float64_array(edge));
  out.set("total", to_float64_array(total));
  return out;
}

/// {pieces, restarts, seed, initialSpread, rotationWeight (default 2, Frobenius), maxEvaluations,
///  tolerance, jacobian: "chain-rule"|"numerical"}
align::GeodesicLmOptions geodesic_options_from_js(const val& o) {
  align::GeodesicLmOptions g;
  g.pieces = int_option(o, "pieces", g.pieces);
  g.restarts = int_option(o, "restarts", g.restarts);
  g.seed = seed_value(number_option(o, "seed", 0.0), "option 'seed'");
  g.initial_spread = number_option(o, "initialSpread", g.initial_spread);
  g.metric.rotation_weight = number_option(o, "rotationWeight", g.metric.rotation_weight);
  g.metric.validate();
  g.max_evaluations = int_option(o, "maxEvaluations", g.max_evaluations);
  g.tolerance = number_option(o, "tolerance", g.tolerance);
  const std::string jacobian = string_option(o, "jacobian", "chain-rule");
  if (jacobian == "chain-rule") g.jacobian = align::LmJacobian::ChainRule;
  else if (jacobian == "numerical") g.jacobian = align::LmJacobian::NumericalDiff;
  else throw InvalidArgument("unknown jacobian '" + jacobian + "' (chain-rule or numerical)");
  return g;
}

/// Aligns g to h (h(s_k) ~ g(phi(s_k))) -> {cost, identityCost, grid, phi, nodes, nodeValues,
/// bestStart, startCosts, evaluations}
val align_geodesic(val g, val h, val options) {
  const align::GeodesicLmAlignment r =
      align::align_geodesic_lm(curve_from_js(g, "curve g"), curve_from_js(h, "curve h"), geodesic_options_from_js(options));
  val out = val::object();
  out.set("cost", r.cost);
  out.set("identityCost", r.identity_cost);
  out.set("grid", to_float64_array(r.grid));
  out.set("phi", to_float64_array(r.phi));
  out.set("nodes", to_float64_array(r.nodes));
  out.set("nodeValues", to_float64_array(r.node_values));
  out.set("bestStart", r.best_start);
  out.set("startCosts", to_float64_array(r.start_costs));
  out.set("evaluations", static_cast<double>(r.evaluations));
  return out;
}

/// C(phi) (3.44) for phi on h's grid.
val geodesic_cost(val g, val h, val phi, double rotation_weight) {
  lie::AlgebraMetric metric{rotation_weight};
  metric.validate();
  return val(align::geodesic_interpolation_cost(curve_from_js(g, "curve g"), curve_from_js(h, "curve h"),
                                                to_eigen(phi, "phi"), metric));
}

}  // namespace

EMSCRIPTEN_BINDINGS(lieshape_align) {
  emscripten::function("alignDp", guarded<&align_dp>);
  emscripten::function("traceDp", guarded<&trace_dp>);
  emscripten::function("alignGeodesic", guarded<&align_geodesic>);
  emscripten::function("geodesicCost", guarded<&geodesic_cost>);
}

}  // namespace lieshape::wasm
