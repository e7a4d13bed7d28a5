#include "analysis/distance_matrix.hpp"

#include <algorithm>
#include <cmath>
#include <exception>
#include <mutex>
#include <utility>
#include <vector>

#if defined(__EMSCRIPTEN__) && !defined(__EMSCRIPTEN_PTHREADS__)
#define LIESHAPE_NO_THREADS 1
#else
#include <thread>
#endif

namespace lieshape::analysis {

namespace {

std::string pair_name(int i, int j) {
  return "(" + std::to_string(i) + ", " + std::to_string(j) + ")";
}

// Shared state of one distance_matrix() call. Pairs are numbered 0..total-1 in row-major order of
// the strict upper triangle; workers take the next number from `next`.
struct Job {
  int n = 0;
  const PairDistance* pair = nullptr;
  const DistanceMatrixOptions* options = nullptr;
  std::vector<std::size_t> row_start;  // number of the first pair (i, i+1) of row i; O(n) memory
  std::size_t total = 0;
  RowMatrix* out = nullptr;
  std::atomic<std::size_t> next{0};
  std::atomic<bool> stop{false};
  std::mutex mutex;  // guards `done`, `error`, `cancelled` and progress calls
  std::size_t done = 0;
  std::exception_ptr error;
  bool cancelled = false;

  // Pair number p -> (i, j) by binary search in row_start.
  std::pair<int, int> pair_at(std::size_t p) const {
    const auto it = std::upper_bound(row_start.begin(), row_start.end(), p);
    const int i = static_cast<int>(it - row_start.begin()) - 1;
    return {i, i + 1 + static_cast<int>(p - row_start[static_cast<std::size_t>(i)])};
  }

  void work() {
    while (!stop.load(std::memory_order_relaxed)) {
      if (options->cancel && options->cancel->load()) {
        std::lock_guard<std::mutex> lock(mutex);
        cancelled = true;
        stop = true;
        return;
      }
      const std::size_t p = next.fetch_add(1);
      if (p >= total) return;
      const auto [i, j] = pair_at(p);
      try {
        const double d = (*pair)(i, j);
        if (!std::isfinite(d) || d < 0.0)
          throw InvalidArgument("distance of pair " + pair_name(i, j) + " is " + std::to_string(d) +
                                " (must be finite and >= 0)");
        (*out)(i, j) = d;
        (*out)(j, i) = d;
        std::lock_guard<std::mutex> lock(mutex);
        ++done;
        if (options->progress) options->progress(done, total);
      } catch (...) {
        std::lock_guard<std::mutex> lock(mutex);
        if (!error) error = std::current_exception();
        stop = true;
        return;
      }
    }
  }
};

}  // namespace

bool distance_matrix_threads_available() {
#ifdef LIESHAPE_NO_THREADS
  return false;
#else
  return true;
#endif
}

RowMatrix distance_matrix(int n, const PairDistance& pair, const DistanceMatrixOptions& options) {
  if (n < 0) throw InvalidArgument("distance_matrix: object count " + std::to_string(n) + " < 0");
  if (options.threads < 0)
    throw InvalidArgument("distance_matrix: thread count " + std::to_string(options.threads) + " < 0");
  if (!pair) throw InvalidArgument("distance_matrix: no pair distance given");

  RowMatrix D = RowMatrix::Zero(n, n);
  Job job;
  job.n = n;
  job.pair = &pair;
  job.options = &options;
  job.out = &D;
  job.row_start.resize(static_cast<std::size_t>(n > 1 ? n - 1 : 0));
  std::size_t total = 0;
  for (std::size_t i = 0; i < job.row_start.size(); ++i) {
    job.row_start[i] = total;
    total += static_cast<std::size_t>(n) - 1 - i;
  }
  job.total = total;

  int threads = options.threads;
#ifdef LIESHAPE_NO_THREADS
  threads = 1;
#else
  if (threads == 0) threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
#endif
  if (static_cast<std::size_t>(threads) > total) threads = static_cast<int>(std::max<std::size_t>(total, 1));

#ifndef LIESHAPE_NO_THREADS
  std::vector<std::thread> helpers;
  helpers.reserve(static_cast<std::size_t>(threads - 1));
  for (int t = 1; t < threads; ++t) helpers.emplace_back([&job] { job.work(); });
#endif
  job.work();
#ifndef LIESHAPE_NO_THREADS
  for (auto& h : helpers) h.join();
#endif

  if (job.error) std::rethrow_exception(job.error);
  if (job.cancelled)
    throw Cancelled("distance matrix cancelled after " + std::to_string(job.done) + " of " +
                    std::to_string(total) + " pairs");
  return D;
}

void validate_distance_matrix(const RowMatrix& D, const std::string& what, double symmetry_tolerance) {
  if (D.rows() != D.cols())
    throw InvalidArgument(what + ": distance matrix is " + std::to_string(D.rows()) + " x " +
                          std::to_string(D.cols()) + ", not square");
  const Eigen::Index n = D.rows();
  for (Eigen::Index i = 0; i < n; ++i)
    for (Eigen::Index j = 0; j < n; ++j) {
      const double v = D(i, j);
      const std::string at = "(" + std::to_string(i) + ", " + std::to_string(j) + ")";
      if (!std::isfinite(v)) throw InvalidArgument(what + ": entry " + at + " is not finite");
      if (v < 0.0) throw InvalidArgument(what + ": entry " + at + " = " + std::to_string(v) + " is negative");
      if (i == j && v != 0.0)
        throw InvalidArgument(what + ": diagonal entry " + at + " = " + std::to_string(v) + " is not 0");
      if (j > i) {
        const double w = D(j, i);
        if (!std::isfinite(w)) continue;  // reported when (j, i) is visited
        if (std::abs(v - w) > symmetry_tolerance * std::max({1.0, std::abs(v), std::abs(w)}))
          throw InvalidArgument(what + ": not symmetric at " + at + ": " + std::to_string(v) +
                                " vs " + std::to_string(w));
      }
    }
}

}  // namespace lieshape::analysis
