#include "shape/multiple_alignment.hpp"

#include <exception>
#include <mutex>
#include <optional>

#include "analysis/distance_matrix.hpp"
#include "core/error.hpp"

#if defined(__EMSCRIPTEN__) && !defined(__EMSCRIPTEN_PTHREADS__)
#define LIESHAPE_NO_THREADS 1
#else
#include <thread>
#endif

namespace lieshape::shape {

namespace {

// The one place the elastic mean calls the pairwise alignment.
AlignedCurve align_one(const align::PreparedCurve& reference, const align::PreparedCurve& c,
                       const align::AlignmentOptions& options) {
  align::Alignment a = align::align_prepared(reference, c, options);
  srvt::Srvt q = srvt::srvt(a.aligned, options.srvt);
  return {a.distance, std::move(a.phi), std::move(a.aligned), std::move(q)};
}

}  // namespace

MultipleAlignment align_to_template(const align::PreparedCurve& reference,
                                    const std::vector<align::PreparedCurve>& curves,
                                    const align::AlignmentOptions& options, const ParallelOptions& parallel) {
  if (parallel.threads < 0) throw InvalidArgument("align_to_template: thread count < 0");
  const std::size_t n = curves.size();
  std::vector<std::optional<AlignedCurve>> slots(n);
  std::atomic<std::size_t> next{0};
  std::atomic<bool> stop{false};
  std::mutex mutex;
  std::size_t done = 0;
  std::exception_ptr error;
  bool cancelled = false;

  const auto work = [&] {
    while (!stop.load()) {
      if (parallel.cancel && parallel.cancel->load()) {
        std::lock_guard<std::mutex> lock(mutex);
        cancelled = true;
        stop = true;
        return;
      }
      const std::size_t i = next.fetch_add(1);
      if (i >= n) return;
      try {
        slots[i] = align_one(reference, curves[i], options);
        std::lock_guard<std::mutex> lock(mutex);
        ++done;
        if (parallel.progress) parallel.progress(done, n);
      } catch (...) {
        std::lock_guard<std::mutex> lock(mutex);
        if (!error) error = std::current_exception();
        stop = true;
        return;
      }
    }
  };

#ifndef LIESHAPE_NO_THREADS  // else this thread alone (wasm)
  int threads = parallel.threads;
  if (threads == 0) threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  if (static_cast<std::size_t>(threads) > n) threads = static_cast<int>(std::max<std::size_t>(n, 1));
  std::vector<std::thread> helpers;
  for (int t = 1; t < threads; ++t) helpers.emplace_back(work);
#endif
  work();
#ifndef LIESHAPE_NO_THREADS
  for (auto& h : helpers) h.join();
#endif
  if (error) std::rethrow_exception(error);
  if (cancelled) throw analysis::Cancelled("multiple alignment cancelled");

  MultipleAlignment out;
  out.grid = reference.translated.grid();
  out.curves.reserve(n);
  for (auto& s : slots) out.curves.push_back(std::move(*s));
  return out;
}

}  // namespace lieshape::shape
