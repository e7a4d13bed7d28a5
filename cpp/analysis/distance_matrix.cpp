#include "analysis/distance_matrix.hpp"

#include <algorithm>
#include <cmath>
#include <exception>
#include <limits>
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

// Shared state of one pair_distances() call. Workers take the next pair number from `next`.
struct Job {
  const PairIndex* index = nullptr;
  const PairDistance* pair = nullptr;
  const DistanceMatrixOptions* options = nullptr;
  std::size_t first = 0, total = 0;
  std::vector<double>* out = nullptr;  // out[p - first]
  std::atomic<std::size_t> next{0};
  std::atomic<bool> stop{false};
  std::mutex mutex;  // guards `done`, `error`, `cancelled` and progress calls
  std::size_t done = 0;
  std::exception_ptr error;
  bool cancelled = false;

  void work() {
    while (!stop.load(std::memory_order_relaxed)) {
      if (options->cancel && options->cancel->load()) {
        std::lock_guard<std::mutex> lock(mutex);
        cancelled = true;
        stop = true;
        return;
      }
      const std::size_t k = next.fetch_add(1);
      if (k >= total) return;
      const auto [i, j] = index->pair_at(first + k);
      try {
        const double d = (*pair)(i, j);
        if (!std::isfinite(d) || d < 0.0)
          throw InvalidArgument("distance of pair " + pair_name(i, j) + " is " + std::to_string(d) +
                                " (must be finite and >= 0)");
        (*out)[k] = d;
        std::lock_guard<std::mutex> lock(mutex);
        ++done;
        if (options->pair_done) options->pair_done(first + k, d);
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

std::vector<double> pair_distances(int n, const PairDistance& pair, std::size_t first, std::size_t end,
                                   const DistanceMatrixOptions& options) {
  if (n < 0) throw InvalidArgument("distance matrix: object count " + std::to_string(n) + " < 0");
  if (options.threads < 0)
    throw InvalidArgument("distance matrix: thread count " + std::to_string(options.threads) + " < 0");
  if (!pair) throw InvalidArgument("distance matrix: no pair distance given");
  const PairIndex index(n);
  if (first > end || end > index.pairs())
    throw InvalidArgument("pair range [" + std::to_string(first) + ", " + std::to_string(end) + ") is not within the " +
                          std::to_string(index.pairs()) + " pairs of " + std::to_string(n) + " objects");

  std::vector<double> values(end - first, 0.0);
  Job job;
  job.index = &index;
  job.pair = &pair;
  job.options = &options;
  job.first = first;
  job.total = end - first;
  job.out = &values;

  int threads = options.threads;
#ifdef LIESHAPE_NO_THREADS
  threads = 1;
#else
  if (threads == 0) threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
#endif
  if (static_cast<std::size_t>(threads) > job.total) threads = static_cast<int>(std::max<std::size_t>(job.total, 1));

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
                    std::to_string(job.total) + " pairs");
  return values;
}

RowMatrix distance_matrix(int n, const PairDistance& pair, const DistanceMatrixOptions& options) {
  if (n < 0) throw InvalidArgument("distance_matrix: object count " + std::to_string(n) + " < 0");
  const PairIndex index(n);
  const std::vector<double> values = pair_distances(n, pair, 0, index.pairs(), options);
  RowMatrix D = RowMatrix::Zero(n, n);
  std::size_t p = 0;
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j, ++p) {
      D(i, j) = values[p];
      D(j, i) = values[p];
    }
  return D;
}

bool symmetric_entries(double a, double b, double largest, double tolerance) {
  return std::abs(a - b) <= tolerance * std::max(std::abs(a), std::abs(b)) +
                                4.0 * std::numeric_limits<double>::epsilon() * largest;
}

void validate_distance_matrix(const RowMatrix& D, const std::string& what, double symmetry_tolerance) {
  if (D.rows() != D.cols())
    throw InvalidArgument(what + ": distance matrix is " + std::to_string(D.rows()) + " x " +
                          std::to_string(D.cols()) + ", not square");
  const Eigen::Index n = D.rows();
  const double largest = D.size() > 0 && D.allFinite() ? D.cwiseAbs().maxCoeff() : 0.0;  // else refused below
  for (Eigen::Index i = 0; i < n; ++i)
    for (Eigen::Index j = 0; j < n; ++j) {
      const double v = D(i, j);
      const std::string at = "(" + std::to_string(i) + ", " + std::to_string(j) + ")";
      if (!std::isfinite(v)) throw InvalidArgument(what + ": entry " + at + " is not finite");
      if (v < 0.0) throw InvalidArgument(what + ": entry " + at + " = " + format_number(v) + " is negative");
      if (i == j && v != 0.0)
        throw InvalidArgument(what + ": diagonal entry " + at + " = " + format_number(v) + " is not 0");
      if (j > i) {
        const double w = D(j, i);
        if (!std::isfinite(w)) continue;  // reported when (j, i) is visited
        if (!symmetric_entries(v, w, largest, symmetry_tolerance))
          throw InvalidArgument(what + ": not symmetric at " + at + ": " + format_number(v) + " vs " + format_number(w));
      }
    }
}

}  // namespace lieshape::analysis
