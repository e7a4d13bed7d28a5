#pragma once
/// \file dp_options.hpp
/// The options of the DP (thesis 3.3): its depth (3.30), its energy -- the thesis code's sum of
/// norms or the squared L2 distance (2.18) -- the regulariser weight lambda of (3.28), the thesis
/// code's quirks (elastic_dp.hpp lists them) and the table limit. Shared by the exact DP
/// (elastic_dp.hpp), the banded recursion (banded_dp.hpp) and the multi-resolution DP.

namespace lieshape::align {

enum class DpEnergy { SumOfNorms, SquaredL2 };

struct DpOptions {
  int depth = 10;
  DpEnergy energy = DpEnergy::SquaredL2;
  double lambda = 0.0;
  bool thesis_quirks = false;
  /// Memory the DP may allocate for its tables; checked before allocating (ResourceLimit).
  /// 512 MiB keeps a wasm module (4 GiB address space, usually less available) usable.
  double max_table_bytes = 512.0 * 1024 * 1024;
};

/// Throws InvalidArgument for a lambda that is not finite and >= 0 or a table limit <= 0 (the
/// options' checks that need no curves; the depth's are check_step_memory's).
void check_dp_options(const DpOptions& options);

}  // namespace lieshape::align
