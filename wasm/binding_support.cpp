#include "binding_support.hpp"

#include "core/user_text.hpp"

#include "curve/input_curve.hpp"

#include <emscripten/bind.h>

#include <cmath>
#include <exception>
#include <new>
#include <typeinfo>

namespace lieshape::wasm {

namespace {

struct PendingError {
  bool set = false;
  std::string kind, message, file, field;
  int line = 0;
};
PendingError pending;

void record(const char* kind, const std::string& message, const ParseError* parse = nullptr) {
  pending.set = true;
  pending.kind = kind;
  pending.message = message;
  pending.file = parse ? parse->file() : std::string();
  pending.field = parse ? parse->field() : std::string();
  pending.line = parse ? parse->line() : 0;
}

}  // namespace

// Why errors are recorded rather than thrown from C++ as JS Errors (val::throw_()): a JS exception
// unwinding through wasm frames built with Emscripten's JS-based exception handling runs no C++
// destructors and frees no exception object, so each error would leak heap memory and emval
// handles. Here the C++ exception is caught and finished in C++, and JS throws afterwards.
void record_current_exception() {
  try {
    throw;
  } catch (const ParseError& e) {
    record("ParseError", e.what(), &e);
  } catch (const InvalidArgument& e) {
    record("InvalidArgument", e.what());
  } catch (const DimensionMismatch& e) {
    record("DimensionMismatch", e.what());
  } catch (const ResourceLimit& e) {
    record("ResourceLimit", e.what());
  } catch (const Error& e) {
    record("Error", e.what());
  } catch (const std::bad_alloc&) {
    record("OutOfMemory", "out of memory: the wasm heap could not grow (32-bit wasm is limited to 2 GiB)");
  } catch (const std::exception& e) {
    record("std::exception", e.what());
  } catch (...) {
    record("unknown", "unknown C++ exception");
  }
}

val take_error() {
  if (!pending.set) return val::null();
  val out = val::object();
  out.set("kind", pending.kind);
  out.set("message", pending.message);
  if (pending.kind == "ParseError") {
    out.set("file", pending.file);
    out.set("line", pending.line);
    out.set("field", pending.field);
  }
  pending = PendingError{};
  return out;
}

void require_typed_array(const val& v, const std::string& what, const char* type) {
  if (v.instanceof(val::global(type))) return;
  // Name what was given: "a plain Array", "a Float32Array", "null", "a string".
  std::string got = v.isNull() ? "null" : v.typeOf().as<std::string>();
  if (got == "object") {
    const val ctor = v["constructor"];
    const std::string name = ctor.isUndefined() || ctor.isNull() || ctor["name"].typeOf().as<std::string>() != "string"
                                 ? "" : ctor["name"].as<std::string>();
    got = name == "Array" ? "a plain Array" : name.empty() || name == "Object" ? "an object" : "a " + name;
  } else if (got != "undefined" && got != "null") {
    got = "a " + got;
  }
  throw InvalidArgument(what + " must be a " + type + ", got " + got +
                        (std::string(type) == "Float64Array" ? " (new Float64Array(values) makes one)" : ""));
}

std::vector<double> to_vector(const val& array, const std::string& what) {
  require_typed_array(array, what);
  // convertJSArrayToNumberVector calls set() even for no elements, which throws a TypeError on a
  // detached array (one transferred to a worker); an empty one is reported by the caller instead.
  if (array["length"].as<size_t>() == 0) return {};
  return emscripten::convertJSArrayToNumberVector<double>(array);
}

VectorXd to_eigen(const val& array, const std::string& what) {
  require_typed_array(array, what);
  const size_t n = array["length"].as<size_t>();
  VectorXd out(static_cast<Eigen::Index>(n));
  if (n > 0) val(emscripten::typed_memory_view(n, out.data())).call<void>("set", array);
  return out;
}

std::vector<int> to_int_vector(const val& array, const std::string& what) {
  require_typed_array(array, what, "Int32Array");
  return emscripten::convertJSArrayToNumberVector<int>(array);
}

val to_float64_array(const double* data, size_t n) {
  // new Float64Array(view) copies the view's contents into a fresh JS-owned buffer.
  return val::global("Float64Array").new_(emscripten::typed_memory_view(n, data));
}

val to_int32_array(const int* data, size_t n) {
  return val::global("Int32Array").new_(emscripten::typed_memory_view(n, data));
}

val to_string_array(const std::vector<std::string>& v) {
  val out = val::array();
  for (size_t i = 0; i < v.size(); ++i) out.set(static_cast<unsigned>(i), v[i]);
  return out;
}

val to_js_matrix(const RowMatrix& m) {
  val out = val::object();
  out.set("rows", static_cast<int>(m.rows()));
  out.set("cols", static_cast<int>(m.cols()));
  out.set("data", to_float64_array(m.data(), static_cast<size_t>(m.size())));
  return out;
}

val own_option(const val& options, const char* name) {
  if (options.isUndefined() || options.isNull()) return val::undefined();
  // Object.prototype.hasOwnProperty.call(options, name): a property inherited from the prototype
  // (Object.prototype.depth = 3 set by other code) is not an option given.
  static const val has_own = val::global("Object")["prototype"]["hasOwnProperty"];
  if (!has_own.call<bool>("call", options, std::string(name))) return val::undefined();
  return options[name];
}

bool has_option(const val& options, const char* name) { return !own_option(options, name).isUndefined(); }

std::uint64_t seed_value(double seed, const std::string& what) {
  if (!(seed >= 0) || seed != std::floor(seed) || seed > 9007199254740991.0)
    throw InvalidArgument(what + " must be an integer in [0, 2^53)");
  return static_cast<std::uint64_t>(seed);
}

double number_option(const val& options, const char* name, double fallback) {
  const val v = own_option(options, name);
  if (v.isUndefined()) return fallback;
  if (!v.isNumber()) throw InvalidArgument(std::string("option '") + name + "' must be a number");
  return v.as<double>();
}

int int_option(const val& options, const char* name, int fallback) {
  const double d = number_option(options, name, fallback);
  if (!std::isfinite(d) || d != std::floor(d))
    throw InvalidArgument(std::string("option '") + name + "' must be an integer, got " + format_number(d));
  if (std::abs(d) > 2147483647.0)
    throw InvalidArgument(std::string("option '") + name + "' is " + format_number(d) + ", beyond any sensible value");
  return static_cast<int>(d);
}

bool bool_option(const val& options, const char* name, bool fallback) {
  const val v = own_option(options, name);
  if (v.isUndefined()) return fallback;
  if (!v.isTrue() && !v.isFalse()) throw InvalidArgument(std::string("option '") + name + "' must be a boolean");
  return v.as<bool>();
}

std::string string_option(const val& options, const char* name, const std::string& fallback) {
  const val v = own_option(options, name);
  if (v.isUndefined()) return fallback;
  if (!v.isString()) throw InvalidArgument(std::string("option '") + name + "' must be a string");
  return v.as<std::string>();
}

double curve_seconds(const val& c, const std::string& what) {
  if (c.isUndefined() || c.isNull() || !c.hasOwnProperty("seconds") || c["seconds"].isUndefined()) return 0.0;
  if (!c["seconds"].isNumber()) throw InvalidArgument(what + ": 'seconds' must be a number");
  const double seconds = c["seconds"].as<double>();
  if (!(std::isfinite(seconds) && seconds >= 0.0)) throw InvalidArgument(what + ": 'seconds' must be finite and >= 0");
  return seconds;
}

curve::DiscreteCurve curve_from_js(const val& c, const std::string& what) {
  if (c.isUndefined() || c.isNull() || c.typeOf().as<std::string>() != "object")
    throw InvalidArgument(what + " must be a curve object {group, factors, grid, rotations[, translations]}");
  const val group_name = c["group"];
  if (!group_name.isString()) {
    const val inner = c["curve"];
    if (!inner.isUndefined() && !inner.isNull() && inner.typeOf().as<std::string>() == "object")
      throw InvalidArgument(what + " must be a curve object {group, factors, grid, rotations[, translations]}, got an "
                                   "object holding one in .curve (a labelled curve of syntheticCurveSet? pass its .curve)");
    throw InvalidArgument(what + ".group must be \"SO3\" or \"SE3\"");
  }
  const lie::GroupKind kind = lie::parse_group_kind(group_name.as<std::string>());
  const val factors_js = own_option(c, "factors");
  if (!factors_js.isNumber() || !(factors_js.as<double>() >= 1) || factors_js.as<double>() != std::floor(factors_js.as<double>()) ||
      factors_js.as<double>() > 2147483647.0)
    throw InvalidArgument(what + ".factors must be an integer >= 1, got " +
                          (factors_js.isNumber()   ? format_number(factors_js.as<double>())
                           : factors_js.isString() ? "the string " + quote(factors_js.as<std::string>())
                                                   : factors_js.typeOf().as<std::string>()));
  const int factors = factors_js.as<int>();
  const VectorXd grid = to_eigen(c["grid"], what + ".grid");
  const val samples_field = c["samples"];
  if (!samples_field.isUndefined() && grid.size() > 0 &&
      !(samples_field.isNumber() && samples_field.as<double>() == static_cast<double>(grid.size())))
    throw DimensionMismatch(what + ".samples says " + (samples_field.isNumber() ? format_number(samples_field.as<double>()) : "a non-number") +
                            " but its grid has " + std::to_string(grid.size()) + " values");
  if (grid.size() == 0)
    throw InvalidArgument(what + ".grid is empty: a curve needs at least 2 samples (a curve sent to a DistancePool with "
                                 "transferCurves: true has its arrays transferred, and they are empty here)");
  const std::vector<double> R = to_vector(c["rotations"], what + ".rotations");
  const size_t samples = static_cast<size_t>(grid.size());
  const size_t nf = static_cast<size_t>(factors);
  if (R.size() != samples * nf * 9)
    throw DimensionMismatch(what + ".rotations has " + std::to_string(R.size()) + " numbers, expected " +
                            std::to_string(samples * nf * 9) + " (" + std::to_string(samples) + " samples x " +
                            std::to_string(factors) + " factors x 9)");
  std::vector<double> t;
  if (kind == lie::GroupKind::SO3 && !c["translations"].isUndefined() && !c["translations"].isNull())
    throw InvalidArgument(what + " is a curve in SO(3) but has translations, which it would ignore: give group \"SE3\" "
                                 "to use them, or translations: null");
  if (kind == lie::GroupKind::SE3) {
    t = to_vector(c["translations"], what + ".translations");
    if (t.size() != samples * nf * 3)
      throw DimensionMismatch(what + ".translations has " + std::to_string(t.size()) + " numbers, expected " +
                              std::to_string(samples * nf * 3) + " (" + std::to_string(samples) +
                              " samples x " + std::to_string(factors) + " factors x 3)");
  }
  const lie::ProductGroup group{kind, factors};
  std::vector<lie::ProductElement> points;
  points.reserve(samples);
  for (size_t k = 0; k < samples; ++k) {
    lie::ProductElement p(group);
    for (size_t f = 0; f < nf; ++f) {
      const double* r = &R[(k * nf + f) * 9];
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) p.rotation(static_cast<int>(f))(i, j) = r[3 * i + j];
      if (kind == lie::GroupKind::SE3)
        for (int i = 0; i < 3; ++i) p.translation(static_cast<int>(f))[i] = t[(k * nf + f) * 3 + static_cast<size_t>(i)];
    }
    points.push_back(std::move(p));
  }
  try {
    return curve::curve_from_input(group, grid, std::move(points));
  } catch (const InvalidArgument& e) {
    throw InvalidArgument(what + ": " + e.what());
  } catch (const DimensionMismatch& e) {
    throw DimensionMismatch(what + ": " + e.what());
  }
}

val curve_to_js(const curve::DiscreteCurve& c) {
  const size_t samples = static_cast<size_t>(c.size());
  const size_t nf = static_cast<size_t>(c.group().factors);
  std::vector<double> R(samples * nf * 9);
  std::vector<double> t;
  const bool se3 = c.group().kind == lie::GroupKind::SE3;
  if (se3) t.resize(samples * nf * 3);
  for (size_t k = 0; k < samples; ++k)
    for (size_t f = 0; f < nf; ++f) {
      const auto& Rk = c.point(static_cast<int>(k)).rotation(static_cast<int>(f));
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) R[(k * nf + f) * 9 + static_cast<size_t>(3 * i + j)] = Rk(i, j);
      if (se3)
        for (int i = 0; i < 3; ++i)
          t[(k * nf + f) * 3 + static_cast<size_t>(i)] = c.point(static_cast<int>(k)).translation(static_cast<int>(f))[i];
    }
  val out = val::object();
  out.set("group", std::string(se3 ? "SE3" : "SO3"));
  out.set("factors", c.group().factors);
  out.set("samples", c.size());
  out.set("grid", to_float64_array(c.grid()));
  out.set("rotations", to_float64_array(R));
  out.set("translations", se3 ? to_float64_array(t) : val::null());
  return out;
}

}  // namespace lieshape::wasm
