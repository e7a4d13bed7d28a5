// Module-level bindings: the pending-error slot (binding_support.hpp), heap statistics, version.
#include <emscripten/bind.h>
#include <emscripten/heap.h>
#include <malloc.h>

#include "binding_support.hpp"

namespace lieshape::wasm {
namespace {

/// {heapSize: bytes of wasm linear memory, allocated: bytes in live malloc blocks}.
val heap_stats() {
  const struct mallinfo info = mallinfo();
  val out = val::object();
  out.set("heapSize", static_cast<double>(emscripten_get_heap_size()));
  out.set("allocated", static_cast<double>(info.uordblks));
  return out;
}

/// Throws on purpose (tests use it to check error reporting for every exception class).
val throw_for_test(std::string kind) {
  if (kind == "InvalidArgument") throw InvalidArgument("test: invalid argument");
  if (kind == "ParseError") throw ParseError("test.csv", 3, "column 2", "test: not a number");
  if (kind == "bad_alloc") throw std::bad_alloc();
  if (kind == "std") throw std::runtime_error("test: std::runtime_error");
  if (kind == "int") throw 42;
  return val::undefined();
}

val version() { return val(std::string(LIESHAPE_VERSION)); }

}  // namespace

EMSCRIPTEN_BINDINGS(lieshape_core) {
  emscripten::function("takeError", &take_error);
  emscripten::function("heapStats", guarded<&heap_stats>);
  emscripten::function("throwForTest", guarded<&throw_for_test>);
  emscripten::function("version", guarded<&version>);
}

}  // namespace lieshape::wasm
