// Pairwise elastic distances over a set of curves: the unit of work of distance matrices, both
// single-threaded and in the worker pool (js/pool/), so both give bit-identical numbers.
// The set is a handle (embind class) because converting, validating, right-translating and
// SRVT-transforming each curve once per set (analysis::prepare_for_dp), rather than once per pair,
// matters for n^2 pairs; js/ deletes it in a finally block. analysis::dp_pair_distance returns
// align::align_dp(c_i, c_j).distance bit for bit (tested in tests/cpp and tests/js).
#include <emscripten/bind.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <new>
#include <optional>
#include <tuple>

#include "align/dp_alignment.hpp"
#include "align/resolution_policy.hpp"
#include "analysis/dp_distance_matrix.hpp"
#include "batch/pair_cost.hpp"
#include "binding_options.hpp"
#include "binding_support.hpp"
#include "core/error_context.hpp"

namespace lieshape::wasm {
namespace {

class CurveSet {
 public:
  std::vector<curve::DiscreteCurve> curves;
  std::vector<double> seconds;  ///< durations for the resolution policy (0 = unknown)
  /// Empty, or the mirrored curve of every curve (mocap/mirror.hpp): then the distance of a pair
  /// is min(d(c_i, c_j), d(c_i, mirror c_j)), as study::StudyPairs computes it (`--mirror`).
  std::vector<curve::DiscreteCurve> mirrors;

  /// The curves prepared for `o` (recomputed only when the SRVT options change), then the mirrors.
  const std::vector<analysis::DpPreparedCurve>& prepared(const srvt::SrvtOptions& o) {
    if (!mirrors.empty() && mirrors.size() != curves.size())
      throw InvalidArgument("the set has " + std::to_string(mirrors.size()) + " mirrored curves for " +
                            std::to_string(curves.size()) + " curves: give one per curve, or none");
    const auto key = std::make_tuple(static_cast<int>(o.normalization), o.metric.rotation_weight, o.zero_tolerance,
                                     o.normalization_metric ? o.normalization_metric->rotation_weight : -1.0);
    if (!prepared_ || key != key_ || prepared_->size() != curves.size() + mirrors.size()) {
      prepared_.reset();
      std::vector<analysis::DpPreparedCurve> p;
      p.reserve(curves.size() + mirrors.size());
      for (size_t k = 0; k < curves.size(); ++k) p.push_back(align::prepare_curve(curves[k], o, seconds[k]));
      for (size_t k = 0; k < mirrors.size(); ++k)
        p.push_back(with_context("mirrored curve " + std::to_string(k),
                                 [&] { return align::prepare_curve(mirrors[k], o, seconds[k]); }));
      prepared_ = std::move(p);
      key_ = key;
    }
    return *prepared_;
  }

  /// The distance of pair (i, j) (mirror invariant when the set has mirrors).
  double distance(const std::vector<analysis::DpPreparedCurve>& p, int i, int j, const align::AlignmentOptions& o) const {
    const size_t n = curves.size(), a = static_cast<size_t>(i), b = static_cast<size_t>(j);
    const double d = analysis::dp_pair_distance(p[a], p[b], o);
    return mirrors.empty() ? d : std::min(d, analysis::dp_pair_distance(p[a], p[n + b], o));
  }

 private:
  std::optional<std::vector<analysis::DpPreparedCurve>> prepared_;
  std::tuple<int, double, double, double> key_;
};

/// c: a curve object; its optional `seconds` (duration, e.g. frames / frame rate) is used by the
/// resolution policy (align/resolution_policy.hpp).
val curve_set_add(CurveSet& set, val c) {
  const std::string what = "curve " + std::to_string(set.curves.size());
  const double seconds = curve_seconds(c, what);
  set.curves.push_back(curve_from_js(c, what));
  set.seconds.push_back(seconds);
  return val(static_cast<int>(set.curves.size()) - 1);
}

/// The mirrored curve of curve set.mirrors.size() (add them in the curves' order).
val curve_set_add_mirrored(CurveSet& set, val c) {
  const size_t k = set.mirrors.size();
  if (k >= set.curves.size())
    throw InvalidArgument("mirrored curve " + std::to_string(k) + " has no curve " + std::to_string(k) +
                          " to belong to (add the curves first)");
  set.mirrors.push_back(curve_from_js(c, "mirrored curve " + std::to_string(k)));
  return val(static_cast<int>(k));
}

val curve_set_size(CurveSet& set) { return val(static_cast<int>(set.curves.size())); }

/// pairs = Int32Array (i0, j0, i1, j1, ...) -> Float64Array of align_dp(c_i, c_j).distance (with
/// mirrors: the smaller of it and align_dp(c_i, mirror c_j).distance).
val curve_set_align_pairs(CurveSet& set, val pairs, val options) {
  const std::vector<int> p = to_int_vector(pairs, "pairs");
  if (p.size() % 2 != 0) throw InvalidArgument("pairs must hold an even number of indices (i, j pairs)");
  const align::AlignmentOptions opts = alignment_options_from_js(options);
  const int n = static_cast<int>(set.curves.size());
  const std::vector<analysis::DpPreparedCurve>& prepared = set.prepared(opts.srvt);
  std::vector<double> out(p.size() / 2);
  for (size_t k = 0; k < out.size(); ++k) {
    const int i = p[2 * k], j = p[2 * k + 1];
    if (i < 0 || i >= n || j < 0 || j >= n)
      throw InvalidArgument("pair " + std::to_string(k) + " = (" + std::to_string(i) + ", " + std::to_string(j) +
                            ") is out of range for " + std::to_string(n) + " curves");
    try {
      out[k] = set.distance(prepared, i, j, opts);
    } catch (const InvalidArgument& e) {
      throw InvalidArgument("curves " + std::to_string(i) + " and " + std::to_string(j) + ": " + e.what());
    } catch (const DimensionMismatch& e) {
      throw DimensionMismatch("curves " + std::to_string(i) + " and " + std::to_string(j) + ": " + e.what());
    } catch (const ResourceLimit& e) {
      throw ResourceLimit("curves " + std::to_string(i) + " and " + std::to_string(j) + ": " + e.what());
    }
  }
  return to_float64_array(out);
}

/// Like alignPairs, but a pair that cannot be computed does not fail the block: its distance is
/// NaN and it is listed in `errors` as {pair: index into the block, kind, message} (kind as in
/// binding_support.hpp). Bad `pairs` / options still throw. -> {distances, errors}
val curve_set_align_pairs_report(CurveSet& set, val pairs, val options) {
  const std::vector<int> p = to_int_vector(pairs, "pairs");
  if (p.size() % 2 != 0) throw InvalidArgument("pairs must hold an even number of indices (i, j pairs)");
  const align::AlignmentOptions opts = alignment_options_from_js(options);
  const int n = static_cast<int>(set.curves.size());
  for (size_t k = 0; k < p.size(); ++k)
    if (p[k] < 0 || p[k] >= n)
      throw InvalidArgument("pair " + std::to_string(k / 2) + " refers to curve " + std::to_string(p[k]) +
                            ", out of range for " + std::to_string(n) + " curves");
  const std::vector<analysis::DpPreparedCurve>& prepared = set.prepared(opts.srvt);
  std::vector<double> out(p.size() / 2);
  val errors = val::array();
  int failed = 0;
  for (size_t k = 0; k < out.size(); ++k) {
    const int i = p[2 * k], j = p[2 * k + 1];
    const char* kind = nullptr;
    std::string message;
    try {
      out[k] = set.distance(prepared, i, j, opts);
    } catch (const InvalidArgument& e) {
      kind = "InvalidArgument", message = e.what();
    } catch (const DimensionMismatch& e) {
      kind = "DimensionMismatch", message = e.what();
    } catch (const ResourceLimit& e) {
      kind = "ResourceLimit", message = e.what();
    } catch (const std::bad_alloc&) {
      kind = "OutOfMemory", message = "out of memory aligning this pair";
    } catch (const std::exception& e) {
      kind = "Error", message = e.what();
    }
    if (kind) {
      out[k] = std::numeric_limits<double>::quiet_NaN();
      val err = val::object();
      err.set("pair", static_cast<int>(k));
      err.set("kind", std::string(kind));
      err.set("message", "curves " + std::to_string(i) + " and " + std::to_string(j) + ": " + message);
      errors.set(failed++, err);
    }
  }
  val result = val::object();
  result.set("distances", to_float64_array(out));
  result.set("errors", errors);
  return result;
}

}  // namespace

/// samples (Int32Array), seconds (Float64Array, 0 = unknown), pairs (Int32Array i0, j0, ...) ->
/// Float64Array of the cumulative estimated costs (n pairs + 1, starting at 0) under `options`:
/// batch::estimated_pair_cost at each curve's effective count, the model sharding uses. The worker
/// pool balances its blocks and weighs its progress by it (js/pool/pool.ts).
val estimated_pair_costs(val samples, val seconds, val pairs, val options) {
  const std::vector<int> n = to_int_vector(samples, "samples");
  const std::vector<double> s = to_vector(seconds, "seconds");
  const std::vector<int> p = to_int_vector(pairs, "pairs");
  if (s.size() != n.size())
    throw InvalidArgument(std::to_string(s.size()) + " durations for " + std::to_string(n.size()) + " curves");
  if (p.size() % 2 != 0) throw InvalidArgument("pairs must hold an even number of indices (i, j pairs)");
  study::StudyOptions study;
  study.method = study::Method::Dp;
  study.dp = alignment_options_from_js(options);
  std::vector<int> effective(n.size());
  for (size_t k = 0; k < n.size(); ++k) {
    // A curve the policy refuses (bad duration, too many samples) is reported where it is
    // compared, as before; its estimate here is its own count.
    try {
      effective[k] = align::effective_samples({std::max(n[k], 2), s[k], "curve " + std::to_string(k)}, study.dp.resolution);
    } catch (const Error&) {
      effective[k] = std::max(n[k], 2);
    }
  }
  std::vector<double> out(p.size() / 2 + 1, 0.0);
  for (size_t k = 0; k + 1 < out.size(); ++k) {
    const int i = p[2 * k], j = p[2 * k + 1];
    if (i < 0 || j < 0 || static_cast<size_t>(i) >= n.size() || static_cast<size_t>(j) >= n.size())
      throw InvalidArgument("pair " + std::to_string(k) + " is out of range for " + std::to_string(n.size()) + " curves");
    out[k + 1] = out[k] + static_cast<double>(batch::estimated_pair_cost(study, effective[static_cast<size_t>(i)],
                                                                          effective[static_cast<size_t>(j)]));
  }
  return to_float64_array(out);
}

EMSCRIPTEN_BINDINGS(lieshape_distances) {
  emscripten::function("estimatedPairCosts", guarded<&estimated_pair_costs>);
  emscripten::class_<CurveSet>("CurveSet")
      .constructor<>()
      .function("add", guarded<&curve_set_add>)
      .function("addMirrored", guarded<&curve_set_add_mirrored>)
      .function("size", guarded<&curve_set_size>)
      .function("alignPairs", guarded<&curve_set_align_pairs>)
      .function("alignPairsReport", guarded<&curve_set_align_pairs_report>);
}

}  // namespace lieshape::wasm
