#pragma once
/// \file error_context.hpp
/// Naming the clip and file in curve-level errors: a function deep in the core knows only "a
/// curve"; the caller that knows which clip (file, manifest line) wraps the call:
///
///     with_context("clip 16_05.amc (subjects/16/16_05.amc)", [&] { return build(...); });
///
/// An InvalidArgument / DimensionMismatch / ResourceLimit / Error from f is rethrown as the same
/// type with "context: " in front. A ParseError already names its file and line and passes
/// unchanged; other exceptions (std::bad_alloc ...) pass unchanged too.
#include <string>
#include <utility>

#include "core/error.hpp"

namespace lieshape {

/// "context: what", or `what` itself when it already starts with "context: " (a core function
/// that names the file itself).
inline std::string in_context(const std::string& context, const char* what) {
  const std::string w = what;
  return w.compare(0, context.size() + 2, context + ": ") == 0 ? w : context + ": " + w;
}

template <class F>
auto with_context(const std::string& context, F&& f) -> decltype(f()) {
  try {
    return std::forward<F>(f)();
  } catch (const ParseError&) {
    throw;
  } catch (const InvalidArgument& e) {
    throw InvalidArgument(in_context(context, e.what()));
  } catch (const DimensionMismatch& e) {
    throw DimensionMismatch(in_context(context, e.what()));
  } catch (const ResourceLimit& e) {
    throw ResourceLimit(in_context(context, e.what()));
  } catch (const Error& e) {
    throw Error(in_context(context, e.what()));
  }
}

}  // namespace lieshape
