#include "analysis/kmedoids.hpp"

#include <algorithm>
#include <limits>
#include <numeric>
#include <random>
#include <string>

#include "analysis/distance_matrix.hpp"
#include "core/error.hpp"

namespace lieshape::analysis {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

void check_k(const RowMatrix& D, int k, const char* who) {
  validate_distance_matrix(D, who);
  if (k < 1 || k > D.rows())
    throw InvalidArgument(std::string(who) + ": k = " + std::to_string(k) + " must be in [1, n = " +
                          std::to_string(D.rows()) + "]");
}

// Uniform integer in [0, m) from a 64-bit generator by rejection (platform independent, unlike
// std::uniform_int_distribution).
std::uint64_t uniform_below(std::mt19937_64& rng, std::uint64_t m) {
  const std::uint64_t reject_from = std::numeric_limits<std::uint64_t>::max() - (std::numeric_limits<std::uint64_t>::max() % m);
  std::uint64_t x;
  do x = rng(); while (x >= reject_from);
  return x % m;
}

// Sum over o of min(near[o], row[o]) (row[o] when near is null): the loss of a subset whose last
// medoid's distances are row. Eight running sums in a fixed order, the same on every platform.
double last_level_loss(const double* row, const double* near, int n) {
  constexpr int kLanes = 8;
  double sums[kLanes] = {};
  const auto add = [&](auto value) {
    int o = 0;
    for (; o + kLanes <= n; o += kLanes)
      for (int l = 0; l < kLanes; ++l) sums[l] += value(o + l);
    for (int l = 0; o < n; ++o, ++l) sums[l] += value(o);
  };
  if (near)
    add([&](int o) { return std::min(near[o], row[o]); });
  else
    add([&](int o) { return row[o]; });
  double loss = 0.0;
  for (double s : sums) loss += s;
  return loss;
}

std::vector<int> random_medoids(int n, int k, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::vector<int> idx(static_cast<size_t>(n));
  std::iota(idx.begin(), idx.end(), 0);
  for (int i = 0; i < k; ++i) {
    const auto r = static_cast<size_t>(i) + uniform_below(rng, static_cast<std::uint64_t>(n - i));
    std::swap(idx[static_cast<size_t>(i)], idx[r]);
  }
  idx.resize(static_cast<size_t>(k));
  return idx;
}

// Nearest and second-nearest medoid of every point (slots into `medoids`; first slot on ties).
struct Assignment {
  std::vector<int> near_slot, second_slot;
  std::vector<double> near_d, second_d;
  double loss = 0.0;
};

Assignment assign(const RowMatrix& D, const std::vector<int>& medoids) {
  const auto n = static_cast<size_t>(D.rows());
  Assignment a;
  a.near_slot.assign(n, -1);
  a.second_slot.assign(n, -1);
  a.near_d.assign(n, kInf);
  a.second_d.assign(n, kInf);
  for (size_t o = 0; o < n; ++o) {
    for (size_t s = 0; s < medoids.size(); ++s) {
      const double d = D(static_cast<Eigen::Index>(o), medoids[s]);
      if (d < a.near_d[o]) {
        a.second_d[o] = a.near_d[o];
        a.second_slot[o] = a.near_slot[o];
        a.near_d[o] = d;
        a.near_slot[o] = static_cast<int>(s);
      } else if (d < a.second_d[o]) {
        a.second_d[o] = d;
        a.second_slot[o] = static_cast<int>(s);
      }
    }
    a.loss += a.near_d[o];
  }
  return a;
}

// Delta_m = sum over points o nearest to m of (d_second(o) - d_nearest(o)): the loss increase if
// medoid m were removed (Schubert & Rousseeuw 2021).
std::vector<double> removal_loss(const Assignment& a, int k) {
  std::vector<double> loss(static_cast<size_t>(k), 0.0);
  for (size_t o = 0; o < a.near_slot.size(); ++o)
    loss[static_cast<size_t>(a.near_slot[o])] += a.second_d[o] - a.near_d[o];
  return loss;
}

KMedoidsResult to_result(const std::vector<int>& medoids, const Assignment& a) {
  KMedoidsResult r;
  r.medoids = medoids;
  r.labels = a.near_slot;
  r.loss = a.loss;
  return r;
}

}  // namespace

KMedoidsResult assign_to_medoids(const RowMatrix& D, const std::vector<int>& medoids) {
  validate_distance_matrix(D, "k-medoids");
  if (medoids.empty()) throw InvalidArgument("k-medoids: no medoids");
  std::vector<bool> seen(static_cast<size_t>(D.rows()), false);
  for (int m : medoids) {
    if (m < 0 || m >= D.rows())
      throw InvalidArgument("k-medoids: medoid index " + std::to_string(m) + " out of range");
    if (seen[static_cast<size_t>(m)])
      throw InvalidArgument("k-medoids: medoid " + std::to_string(m) + " listed twice");
    seen[static_cast<size_t>(m)] = true;
  }
  return to_result(medoids, assign(D, medoids));
}

std::vector<int> pam_build(const RowMatrix& D, int k) {
  check_k(D, k, "k-medoids (BUILD)");
  const Eigen::Index n = D.rows();
  std::vector<int> medoids;
  std::vector<bool> is_medoid(static_cast<size_t>(n), false);
  Eigen::Index first = 0;
  D.colwise().sum().minCoeff(&first);  // first index on ties
  medoids.push_back(static_cast<int>(first));
  is_medoid[static_cast<size_t>(first)] = true;
  VectorXd near = D.col(first);
  while (static_cast<int>(medoids.size()) < k) {
    double best_gain = -1.0;
    Eigen::Index best = -1;
    for (Eigen::Index c = 0; c < n; ++c) {
      if (is_medoid[static_cast<size_t>(c)]) continue;
      double gain = 0.0;
      for (Eigen::Index o = 0; o < n; ++o) gain += std::max(near[o] - D(o, c), 0.0);
      if (gain > best_gain) {
        best_gain = gain;
        best = c;
      }
    }
    medoids.push_back(static_cast<int>(best));
    is_medoid[static_cast<size_t>(best)] = true;
    near = near.cwiseMin(D.col(best));
  }
  return medoids;
}

KMedoidsResult fasterpam(const RowMatrix& D, const KMedoidsOptions& options) {
  check_k(D, options.k, "k-medoids (FasterPAM)");
  if (options.max_iterations < 0)
    throw InvalidArgument("k-medoids (FasterPAM): max_iterations " + std::to_string(options.max_iterations) + " < 0");
  const int n = static_cast<int>(D.rows()), k = options.k;
  std::vector<int> medoids =
      options.init == KMedoidsInit::Build ? pam_build(D, k) : random_medoids(n, k, options.seed);

  if (k == 1) {  // The exact optimum: the point of least total distance.
    Eigen::Index best = 0;
    D.colwise().sum().minCoeff(&best);
    KMedoidsResult r = to_result({static_cast<int>(best)}, assign(D, {static_cast<int>(best)}));
    r.swaps = static_cast<int>(best) != medoids[0] ? 1 : 0;
    r.iterations = 1;
    return r;
  }

  std::vector<bool> is_medoid(static_cast<size_t>(n), false);
  for (int m : medoids) is_medoid[static_cast<size_t>(m)] = true;
  Assignment a = assign(D, medoids);
  std::vector<double> removal = removal_loss(a, k);

  int swaps = 0, iterations = 0, last_swap = n;
  std::vector<double> change(static_cast<size_t>(k));
  while (iterations < options.max_iterations) {
    ++iterations;
    const int swaps_before = swaps;
    const double loss_before = a.loss;
    for (int c = 0; c < n; ++c) {
      if (c == last_swap) break;  // a full cycle without improvement since the last swap
      if (is_medoid[static_cast<size_t>(c)]) continue;
      // Delta TD(m, c) for all medoids m at once: change[m] + shared.
      change = removal;
      double shared = 0.0;
      for (int o = 0; o < n; ++o) {
        const double d = D(o, c);
        const auto so = static_cast<size_t>(o);
        const auto near = static_cast<size_t>(a.near_slot[so]);
        if (d < a.near_d[so]) {
          shared += d - a.near_d[so];               // o moves to c
          change[near] += a.near_d[so] - a.second_d[so];  // ... so removing its medoid costs nothing
        } else if (d < a.second_d[so]) {
          change[near] += d - a.second_d[so];       // if its medoid goes, o moves to c, not further
        }
      }
      size_t best = 0;
      for (size_t s = 1; s < change.size(); ++s)
        if (change[s] < change[best]) best = s;
      if (!(change[best] + shared < 0.0)) continue;
      ++swaps;
      last_swap = c;
      is_medoid[static_cast<size_t>(medoids[best])] = false;
      is_medoid[static_cast<size_t>(c)] = true;
      medoids[best] = c;
      a = assign(D, medoids);
      removal = removal_loss(a, k);
    }
    if (swaps == swaps_before || a.loss >= loss_before) break;
  }
  KMedoidsResult r = to_result(medoids, a);
  r.swaps = swaps;
  r.iterations = iterations;
  return r;
}

KMedoidsResult exhaustive_pam(const RowMatrix& D, int k, std::uint64_t max_subsets) {
  check_k(D, k, "k-medoids (exhaustive search)");
  const int n = static_cast<int>(D.rows());
  // C(n, k) with an overflow-safe early exit.
  double subsets = 1.0;
  for (int i = 1; i <= k; ++i) subsets = subsets * (n - k + i) / i;
  if (subsets > static_cast<double>(max_subsets))
    throw ResourceLimit("k-medoids (exhaustive search): C(" + std::to_string(n) + ", " + std::to_string(k) + ") = " +
                        std::to_string(subsets) + " subsets exceed the limit " + std::to_string(max_subsets));
  // Subsets in lexicographic order. near[i] holds min over subset[0..i] of D(o, subset[j]) for every o,
  // so a step that changes subset[i] recomputes levels i.. only; the last level is fused with the
  // loss. Columns of D are read as rows of its transpose (contiguous).
  const RowMatrix Dt = D.transpose();
  const auto un = static_cast<size_t>(n);
  std::vector<std::vector<double>> near(static_cast<size_t>(std::max(k - 1, 0)), std::vector<double>(un));
  std::vector<int> subset(static_cast<size_t>(k));
  std::iota(subset.begin(), subset.end(), 0);
  std::vector<int> best_subset = subset;
  double best_loss = kInf;
  int changed = 0;  // the first level whose medoid changed since the last subset
  while (true) {
    for (int i = changed; i < k - 1; ++i) {
      const double* row = Dt.row(subset[static_cast<size_t>(i)]).data();
      double* out = near[static_cast<size_t>(i)].data();
      if (i == 0)
        std::copy(row, row + n, out);
      else
        for (size_t o = 0, prev = static_cast<size_t>(i - 1); o < un; ++o) out[o] = std::min(near[prev][o], row[o]);
    }
    const double loss = last_level_loss(Dt.row(subset.back()).data(), k > 1 ? near.back().data() : nullptr, n);
    // Ties stay with the earlier subset; a loss equal up to its summation's rounding is a tie.
    if (best_loss == kInf || loss < best_loss - kTieTolerance * best_loss) {
      best_loss = loss;
      best_subset = subset;
    }
    // Next subset in lexicographic order.
    int i = k - 1;
    while (i >= 0 && subset[static_cast<size_t>(i)] == n - k + i) --i;
    if (i < 0) break;
    ++subset[static_cast<size_t>(i)];
    for (int j = i + 1; j < k; ++j) subset[static_cast<size_t>(j)] = subset[static_cast<size_t>(j - 1)] + 1;
    changed = i;
  }
  return to_result(best_subset, assign(D, best_subset));
}

}  // namespace lieshape::analysis
