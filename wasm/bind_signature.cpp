// Log-signatures of curves (cpp/signature/, thesis 4.2-4.3, 4.28) and the Lyndon words / Witt
// dimensions behind them (Tables 4.1-4.2, 4.29).
#include <emscripten/bind.h>

#include "binding_options.hpp"
#include "binding_support.hpp"
#include "signature/log_signature.hpp"
#include "signature/curve_signature.hpp"
#include "signature/lyndon_words.hpp"
#include "signature/signature_steps.hpp"

namespace lieshape::wasm {
namespace {

/// Lyndon-basis log-signature of a curve (curve_signature.hpp) -> Float64Array.
val log_signature(val c, val options) {
  return to_float64_array(signature::curve_log_signature(curve_from_js(c, "curve"), signature_options_from_js(options)));
}

/// A path's points from a Float64Array of points x dim numbers, row-major.
RowMatrix points_from_js(const val& points, int dim) {
  const std::vector<double> v = to_vector(points, "points");
  if (dim < 1) throw InvalidArgument("dim must be >= 1, got " + std::to_string(dim));
  if (v.size() % static_cast<size_t>(dim) != 0 || v.size() < static_cast<size_t>(dim))
    throw DimensionMismatch("points has " + std::to_string(v.size()) + " numbers, not a positive multiple of dim = " +
                            std::to_string(dim));
  const Eigen::Index rows = static_cast<Eigen::Index>(v.size() / static_cast<size_t>(dim));
  return Eigen::Map<const RowMatrix>(v.data(), rows, dim);
}

/// The Lyndon-basis log-signature (iisignature's logsig) of a path in R^dim given by its points
/// (Float64Array, points x dim, row-major) -> Float64Array of Witt-dimension length.
val path_log_signature(val points, int dim, int level) {
  return to_float64_array(signature::log_signature(points_from_js(points, dim), level));
}

/// The log-signature of a short path in R^dim step by step (signature_steps.hpp) -> {dim, level,
/// increments (rows of dim), segments, partial: arrays of tensors, log: tensor, lyndon}; a tensor
/// is a Float64Array of all levels 0..L, words in lexicographic order within each level.
val signature_steps(val points, int dim, int level) {
  const signature::SignatureSteps s = signature::signature_steps(points_from_js(points, dim), level);
  const auto tensors = [](const std::vector<signature::TruncatedTensor>& ts) {
    val a = val::array();
    for (size_t k = 0; k < ts.size(); ++k) a.set(static_cast<unsigned>(k), to_float64_array(ts[k].coefficients()));
    return a;
  };
  val out = val::object();
  out.set("dim", s.dim);
  out.set("level", s.level);
  out.set("increments", to_float64_array(s.increments.data(), static_cast<size_t>(s.increments.size())));
  out.set("segments", tensors(s.segments));
  out.set("partial", tensors(s.partial));
  out.set("log", to_float64_array(s.log.coefficients()));
  out.set("lyndon", to_float64_array(s.lyndon));
  return out;
}

/// The Lyndon words over `dim` letters up to `level` -> {words: [[letters 1-based]], labels:
/// [bracketings], levels: Int32Array}.
val lyndon_words(int dim, int level) {
  const auto words = signature::lyndon_words(dim, level, 100000);
  val ws = val::array(), labels = val::array();
  std::vector<int> levels;
  for (size_t i = 0; i < words.size(); ++i) {
    std::vector<int> w1(words[i]);
    for (int& x : w1) ++x;
    ws.set(static_cast<unsigned>(i), to_int32_array(w1.data(), w1.size()));
    labels.set(static_cast<unsigned>(i), signature::bracket_label(words[i], signature::LetterStyle::Numbers));
    levels.push_back(static_cast<int>(words[i].size()));
  }
  val out = val::object();
  out.set("words", ws);
  out.set("labels", labels);
  out.set("levels", to_int32_array(levels.data(), levels.size()));
  return out;
}

/// Witt's formula (4.29) for d letters, truncated at `level`; also the per-level counts.
val witt_dimension(int dim, int level) {
  if (level < 1) throw InvalidArgument("level must be >= 1");
  val out = val::object();
  out.set("total", static_cast<double>(signature::witt_dimension(dim, level)));
  val per = val::array();
  for (int m = 1; m <= level; ++m) per.set(static_cast<unsigned>(m - 1), static_cast<double>(signature::lyndon_word_count(dim, m)));
  out.set("perLevel", per);
  return out;
}

}  // namespace

EMSCRIPTEN_BINDINGS(lieshape_signature) {
  emscripten::function("logSignature", guarded<&log_signature>);
  emscripten::function("pathLogSignature", guarded<&path_log_signature>);
  emscripten::function("signatureSteps", guarded<&signature_steps>);
  emscripten::function("lyndonWords", guarded<&lyndon_words>);
  emscripten::function("wittDimension", guarded<&witt_dimension>);
}

}  // namespace lieshape::wasm
