#pragma once
/// \file progress_printer.hpp
/// Progress lines on stderr about every 5% of the pairs (and at the end), with an ETA from this
/// run's pace: "<prefix>: 120/595 pairs (20%), 3.1 s elapsed, ETA 12.3 s". Pairs found in a
/// checkpoint count as done but not towards the pace. `unit` names what is counted ("pairs", or
/// "alignments" for the mean's medoid search).
#include <chrono>
#include <cstddef>
#include <string>

namespace lieshape::cli {

class ProgressPrinter {
 public:
  ProgressPrinter(std::string prefix, bool quiet, std::size_t total, std::size_t already_done = 0,
                  std::string unit = "pairs");
  /// `done_now`: pairs finished by this run so far.
  void operator()(std::size_t done_now);
  /// Prints a free-form line with the prefix (unless quiet).
  void note(const std::string& text) const;

 private:
  std::string prefix_, unit_;
  bool quiet_;
  std::size_t total_, before_, next_ = 0;
  std::chrono::steady_clock::time_point start_;
};

}  // namespace lieshape::cli
