// Subsequence search (align/subsequence_search.hpp): where a query curve occurs inside a long
// recording. js/search.ts is the public API.
#include <emscripten/bind.h>

#include "align/search_resolution.hpp"
#include "mocap/heading.hpp"
#include "study/motion_search.hpp"
#include "binding_options.hpp"
#include "binding_support.hpp"

namespace lieshape::wasm {
namespace {

/// options: the alignment options (binding_options.hpp) plus {unitLength: boolean, top: int,
/// heading: 'keep' | 'initial' | 'per-frame', rootFactor: int} (js/search.ts takes rootFactor from
/// the curves; study::search_heading). The curves' optional `seconds` go to the resolution policy
/// (align/search_resolution.hpp).
/// -> [{start, end, distance, score, grid, phi}], best first.
val search_subsequence(val query, val recording, val options) {
  align::SubsequenceOptions o;
  o.alignment = alignment_options_from_js(options);
  o.unit_length = bool_option(options, "unitLength", false);
  o.top = int_option(options, "top", 1);
  const mocap::Heading heading = mocap::parse_heading(string_option(options, "heading", "keep"));
  const int root = int_option(options, "rootFactor", -1);
  if (heading != mocap::Heading::Keep && root < 0)
    throw InvalidArgument("search option heading '" + mocap::to_string(heading) +
                          "' needs the curves' root factor (rootFactor, which MocapClip.curve sets)");
  study::search_heading(o, root, heading);
  const auto found = align::search_at_resolution(curve_from_js(query, "query"), curve_seconds(query, "query"),
                                                 curve_from_js(recording, "recording"),
                                                 curve_seconds(recording, "recording"), o);
  val out = val::array();
  for (size_t k = 0; k < found.size(); ++k) {
    const auto& m = found[k];
    val v = val::object();
    v.set("start", m.start);
    v.set("end", m.end);
    v.set("distance", m.distance);
    v.set("score", m.score);
    v.set("grid", to_float64_array(m.grid));
    v.set("phi", to_float64_array(m.phi));
    out.set(static_cast<int>(k), v);
  }
  return out;
}

}  // namespace

EMSCRIPTEN_BINDINGS(lieshape_search) { emscripten::function("searchSubsequence", guarded<&search_subsequence>); }

}  // namespace lieshape::wasm
