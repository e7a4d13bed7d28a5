#pragma once
/// \file distance_matrix.hpp
/// Symmetric pairwise distance matrices over n objects with a pluggable pair method.
///
/// Only the pairs i < j are evaluated; D(j, i) = D(i, j) and D(i, i) = 0. Each pair's value is
/// written to its own slot, so the result does not depend on the number of threads or on the
/// order in which pairs finish (tested in tests/cpp/test_distance_matrix.cpp).
///
/// Threads: `threads` = 1 runs everything on the calling thread without creating a std::thread
/// (the path used under Emscripten without -pthread, where std::thread is not compiled in and a
/// larger count falls back to 1); `threads` = 0 uses std::thread::hardware_concurrency().
/// The calling thread works as one of the `threads` workers.
#include <atomic>
#include <cstddef>
#include <functional>
#include <string>

#include <vector>

#include "analysis/pair_index.hpp"
#include "core/error.hpp"
#include "core/types.hpp"

namespace lieshape::analysis {

/// The distance between objects i and j (called with i < j only). May throw; the first
/// exception thrown by any worker stops the others and is rethrown to the caller.
using PairDistance = std::function<double(int i, int j)>;

/// Called after each finished pair with (pairs done, total pairs). Calls are serialised (never
/// concurrent) and `pairs_done` increases by one per call; it may run on any worker thread.
using ProgressCallback = std::function<void(std::size_t pairs_done, std::size_t total_pairs)>;

/// Thrown by distance_matrix() when the cancellation flag was set.
class Cancelled : public Error {
 public:
  explicit Cancelled(const std::string& what) : Error(what) {}
};

struct DistanceMatrixOptions {
  /// Worker count (>= 0; 0 = hardware concurrency). Results are identical for every value.
  int threads = 1;
  /// Optional progress report.
  ProgressCallback progress;
  /// Optional: called after each pair with its pair number (PairIndex order, over the whole matrix)
  /// and its distance, before `progress` and under the same lock (calls never overlap), so that a
  /// caller can keep pairs as they finish (a checkpoint saving its blocks). An exception thrown
  /// from it stops the run as a failing pair does.
  std::function<void(std::size_t pair, double distance)> pair_done;
  /// Optional cancellation flag, checked before each pair; when it becomes true, no further pair
  /// is started and distance_matrix() throws Cancelled.
  const std::atomic<bool>* cancel = nullptr;
};

/// True if this build can run more than one worker thread (false under Emscripten without
/// pthreads).
bool distance_matrix_threads_available();

/// The n x n matrix of `pair(i, j)` for i < j, mirrored, zero diagonal. Throws InvalidArgument
/// for n < 0, threads < 0, an empty `pair`, or a pair value that is NaN, infinite or negative
/// (naming the pair); rethrows a worker's exception; throws Cancelled when cancelled.
RowMatrix distance_matrix(int n, const PairDistance& pair, const DistanceMatrixOptions& options = {});

/// The distances of the pairs numbered first..end-1 (analysis/pair_index.hpp), in that order, on
/// `options.threads` workers: the same values distance_matrix() puts at those pairs, bit for bit.
/// Progress counts the pairs of this range. Throws as distance_matrix() does, and InvalidArgument
/// for first > end or end > n (n - 1) / 2.
std::vector<double> pair_distances(int n, const PairDistance& pair, std::size_t first, std::size_t end,
                                   const DistanceMatrixOptions& options = {});

/// Whether entries a = D(i,j) and b = D(j,i) of a matrix whose largest entry is `largest` agree:
/// |a - b| <= tolerance * max(|a|, |b|) + 4 eps largest. Relative, so a matrix of small numbers is
/// held to the same standard, with rounding at the matrix's own scale forgiven (0 vs 1e-17).
bool symmetric_entries(double a, double b, double largest, double tolerance);

/// Throws InvalidArgument naming `what` unless D is square, finite, has a zero diagonal, no
/// negative entries and is symmetric (symmetric_entries).
void validate_distance_matrix(const RowMatrix& D, const std::string& what,
                              double symmetry_tolerance = 1e-9);

}  // namespace lieshape::analysis
