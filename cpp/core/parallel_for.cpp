#include "core/parallel_for.hpp"

#include <algorithm>
#include <atomic>
#include <exception>
#include <mutex>
#include <string>
#include <vector>

#include "core/error.hpp"

#if defined(__EMSCRIPTEN__) && !defined(__EMSCRIPTEN_PTHREADS__)
#define LIESHAPE_NO_THREADS 1
#else
#include <thread>
#endif

namespace lieshape {

void parallel_for(std::size_t n, int threads, const std::function<void(std::size_t)>& body,
                  const std::function<bool()>& stop) {
  if (threads < 0) throw InvalidArgument("thread count " + std::to_string(threads) + " < 0");
  std::atomic<std::size_t> next{0};
  std::atomic<bool> halt{false};
  std::mutex mutex;
  std::exception_ptr error;
  std::size_t error_index = 0;
  const auto work = [&] {
    while (!halt.load()) {
      if (stop && stop()) {
        halt = true;
        return;
      }
      const std::size_t i = next.fetch_add(1);
      if (i >= n) return;
      try {
        body(i);
      } catch (...) {
        std::lock_guard<std::mutex> lock(mutex);
        if (!error || i < error_index) {
          error = std::current_exception();
          error_index = i;
        }
        halt = true;
        return;
      }
    }
  };
#ifdef LIESHAPE_NO_THREADS
  threads = 1;
#else
  if (threads == 0) threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
#endif
  threads = static_cast<int>(std::min<std::size_t>(static_cast<std::size_t>(threads), std::max<std::size_t>(n, 1)));
#ifndef LIESHAPE_NO_THREADS
  std::vector<std::thread> helpers;
  helpers.reserve(static_cast<std::size_t>(threads - 1));
  for (int t = 1; t < threads; ++t) helpers.emplace_back(work);
#endif
  work();
#ifndef LIESHAPE_NO_THREADS
  for (auto& h : helpers) h.join();
#endif
  if (error) std::rethrow_exception(error);
}

}  // namespace lieshape
