#pragma once
/// \file parallel_for.hpp
/// body(0) ... body(n - 1) on `threads` workers (the calling thread is one of them), each index
/// once, in no fixed order: for loops whose iterations write their own slots.
///  - threads = 0: std::thread::hardware_concurrency(); 1 (or a build without threads: Emscripten
///    without -pthread) runs every index on the calling thread, in order, without a std::thread.
///  - An exception thrown by a body stops the handing out of further indices; once the running
///    ones finish, that of the lowest index is rethrown. Indices are handed out in increasing
///    order, so every lower index has run: it is the error a serial loop would throw, on any
///    thread count. `stop` (asked before each index) returning true stops the loop the same way
///    without an exception: the caller knows why it stopped.
#include <cstddef>
#include <functional>

namespace lieshape {

/// Runs the loop described above. Throws InvalidArgument for threads < 0.
void parallel_for(std::size_t n, int threads, const std::function<void(std::size_t)>& body,
                  const std::function<bool()>& stop = {});

}  // namespace lieshape
