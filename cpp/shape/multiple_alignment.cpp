#include "shape/multiple_alignment.hpp"

#include <atomic>
#include <mutex>
#include <optional>

#include "analysis/distance_matrix.hpp"
#include "core/error.hpp"
#include "core/parallel_for.hpp"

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
  std::mutex mutex;
  std::size_t done = 0;
  std::atomic<bool> cancelled{false};
  parallel_for(
      n, parallel.threads,
      [&](std::size_t i) {
        slots[i] = align_one(reference, curves[i], options);
        std::lock_guard<std::mutex> lock(mutex);
        ++done;
        if (parallel.progress) parallel.progress(done, n);
      },
      [&] {
        if (parallel.cancel && parallel.cancel->load()) cancelled = true;
        return cancelled.load();
      });
  if (cancelled) throw analysis::Cancelled("multiple alignment cancelled");

  MultipleAlignment out;
  out.grid = reference.translated.grid();
  out.curves.reserve(n);
  for (auto& s : slots) out.curves.push_back(std::move(*s));
  return out;
}

}  // namespace lieshape::shape
