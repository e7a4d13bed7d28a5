#include "cli/progress_printer.hpp"

#include <algorithm>
#include <cstdio>

namespace lieshape::cli {

ProgressPrinter::ProgressPrinter(std::string prefix, bool quiet, std::size_t total, std::size_t already_done,
                                 std::string unit)
    : prefix_(std::move(prefix)), unit_(std::move(unit)), quiet_(quiet), total_(total), before_(already_done),
      start_(std::chrono::steady_clock::now()) {}

void ProgressPrinter::operator()(std::size_t done_now) {
  if (quiet_ || total_ == 0) return;
  const std::size_t done = before_ + done_now;
  const std::size_t step = std::max<std::size_t>(1, total_ / 20);
  if (done < next_ && done != total_) return;
  next_ = (done / step + 1) * step;
  const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  const std::size_t left = total_ - std::min(total_, done);
  const double eta = done_now ? elapsed * static_cast<double>(left) / static_cast<double>(done_now) : 0.0;
  std::fprintf(stderr, "%s: %zu/%zu %s (%.0f%%), %.1f s elapsed, ETA %.1f s\n", prefix_.c_str(), done, total_, unit_.c_str(),
               100.0 * static_cast<double>(done) / static_cast<double>(total_), elapsed, eta);
}

void ProgressPrinter::note(const std::string& text) const {
  if (!quiet_) std::fprintf(stderr, "%s: %s\n", prefix_.c_str(), text.c_str());
}

}  // namespace lieshape::cli
