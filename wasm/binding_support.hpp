#pragma once
/// \file binding_support.hpp
/// What every bind_*.cpp shares: turning C++ exceptions into JS `Error`s, and bulk conversion
/// between typed arrays / plain JS objects and the core's types.
///
/// Conventions of the raw module (the TypeScript layer in js/ is the public API):
///  - Every bound function returns a `val` and is wrapped in `guarded<...>`: a C++ exception is
///    caught in C++ (-fexceptions), recorded as the pending error and the call returns undefined.
///    JS then calls `takeError()` (bound in bind_core.cpp), which returns
///    null or {kind, message, file, line, field} and clears it; js/ turns that into a thrown
///    `LieshapeError` (an `Error`) carrying the C++ message. kind is the exception's class:
///    "InvalidArgument", "DimensionMismatch", "ResourceLimit", "ParseError", "Error",
///    "OutOfMemory", "std::exception", "unknown". Throwing a JS exception out of C++ frames
///    instead would skip their destructors and leak (see the note in binding_support.cpp).
///  - Bulk data crosses the boundary as typed arrays, copied in one `TypedArray.set` (in) or one
///    `new Float64Array(view)` (out); there are no per-element calls.
///  - A curve is the plain object {group: "SO3"|"SE3", factors, grid: Float64Array(N+1),
///    rotations: Float64Array((N+1)*factors*9) row-major 3x3 per sample then factor,
///    translations: Float64Array((N+1)*factors*3) for SE3 (ignored for SO3)}.
#include <emscripten/val.h>

#include <cstdint>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "core/error.hpp"
#include "core/types.hpp"
#include "curve/discrete_curve.hpp"

namespace lieshape::wasm {

using emscripten::val;

/// Records the exception currently being handled as the pending error. Call only inside catch.
void record_current_exception();

/// The pending error as {kind, message[, file, line, field]}, or null; clears it.
val take_error();

/// Runs `f`; a C++ exception is caught here, fully unwound (destructors run, the exception object
/// is freed), recorded as the pending error, and `undefined` is returned. Nothing is thrown across
/// the wasm boundary, so the heap, the emval handle table and the stack stay clean.
template <class F>
val guarded_call(F&& f) {
  try {
    return f();
  } catch (...) {
    record_current_exception();
  }
  return val::undefined();
}

/// Wraps a free function `val fn(Args...)` so that it runs through guarded_call; use in
/// emscripten::function("name", guarded<&fn>).
template <auto Fn>
struct Guarded;
template <class... Args, val (*Fn)(Args...)>
struct Guarded<Fn> {
  static val call(Args... args) {
    return guarded_call([&]() -> val { return Fn(std::forward<Args>(args)...); });
  }
};
template <auto Fn>
constexpr auto guarded = &Guarded<Fn>::call;

/// Throws InvalidArgument naming `what` unless `v` is a Float64Array (or, if `allow_any_array`,
/// any array-like of numbers).
void require_typed_array(const val& v, const std::string& what, const char* type = "Float64Array");

/// Copies a Float64Array (or number array) into a std::vector in one call.
std::vector<double> to_vector(const val& array, const std::string& what);
/// Copies a Float64Array into an Eigen vector in one call.
VectorXd to_eigen(const val& array, const std::string& what);
/// Copies an Int32Array into a std::vector in one call.
std::vector<int> to_int_vector(const val& array, const std::string& what);

/// A new Float64Array holding a copy of `n` doubles from `data`.
val to_float64_array(const double* data, size_t n);
inline val to_float64_array(const VectorXd& v) { return to_float64_array(v.data(), static_cast<size_t>(v.size())); }
inline val to_float64_array(const std::vector<double>& v) { return to_float64_array(v.data(), v.size()); }
/// A new Int32Array holding a copy of `n` ints.
val to_int32_array(const int* data, size_t n);
/// A JS array of strings.
val to_string_array(const std::vector<std::string>& v);
/// {rows, cols, data: Float64Array(rows*cols) row-major}.
val to_js_matrix(const RowMatrix& m);

/// Reads property `name` of a plain options object, or returns `fallback` if it is undefined.
/// Throws InvalidArgument if it has the wrong JS type.
/// A seed given as a JS number: an integer in [0, 2^53) (above, doubles skip integers), else
/// InvalidArgument "<what> must be an integer in [0, 2^53)".
std::uint64_t seed_value(double seed, const std::string& what);

/// True when `options` (an object, undefined or null) has `name` set (not undefined).
/// options[name] when `options` is an object with that property of its own, else undefined (never
/// a property inherited from a prototype). Every option is read through it.
val own_option(const val& options, const char* name);
bool has_option(const val& options, const char* name);
double number_option(const val& options, const char* name, double fallback);
int int_option(const val& options, const char* name, int fallback);
bool bool_option(const val& options, const char* name, bool fallback);
std::string string_option(const val& options, const char* name, const std::string& fallback);

/// The JS curve object (file comment) -> a validated DiscreteCurve. `what` names it in errors.
curve::DiscreteCurve curve_from_js(const val& curve, const std::string& what);
/// A curve object's optional `seconds` (its duration for the resolution policy,
/// align/resolution_policy.hpp); 0 when absent. Throws InvalidArgument naming `what` otherwise.
double curve_seconds(const val& curve, const std::string& what);
/// DiscreteCurve -> the JS curve object.
val curve_to_js(const curve::DiscreteCurve& c);

}  // namespace lieshape::wasm
