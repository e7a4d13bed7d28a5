#pragma once
/// \file sine_diffeomorphism.hpp
/// Random diffeomorphisms of [0, 1] from a sine basis (thesis 3.34-3.40).
///
///   phi(x) = x + F(x),  F(x) = sum_{n=1}^M a_n sin(n pi x) / (n pi)            (3.34)-(3.36)
///   phi'(x) = 1 + sum_n a_n cos(n pi x)                                        (3.39)
///   a_n = w_n (1 - eps) / ||w||_1, so |F'| <= 1 - eps and phi' >= eps > 0     (3.38), (3.40)
///
/// Conventions (tested in tests/cpp/test_diffeomorphism.cpp):
///  - Weights w_n ~ N(0, 2) are read as numpy's np.random.normal(0, 2): standard deviation 2
///    (variance 4). The reading does not matter for phi: the rescaling by 1/||w||_1 cancels any
///    common scale of w, so phi depends only on the direction of w (tested).
///  - Draws: w_n = 2 z_n, n = 1..M, with z_n the first M draws of NormalSampler(seed)
///    (normal_sampler.hpp). The thesis's own phi_1..phi_3 came from numpy's generator and cannot
///    be reproduced; ours are seeds 1, 2, 3 by default.
///  - Evaluation uses sin_cos_turns (portable_math.hpp): sin(n pi x) = sin(2 pi (n x / 2)), so
///    phi is the same bits in native and wasm builds, phi(0) = 0 and phi(1) = 1 exactly.
#include <cstdint>
#include <vector>

#include "core/types.hpp"

namespace lieshape::synthetic {

struct SineDiffeomorphismOptions {
  int basis_size = 4;         ///< M in (3.36), >= 1
  double epsilon = 1e-8;      ///< eps in (3.40), in (0, 1)
  double weight_stddev = 2.0; ///< standard deviation of w_n (N(0, 2) read as std 2); > 0
};

class SineDiffeomorphism {
 public:
  /// From raw weights w_1..w_M (not all zero, finite); scales them by (1 - eps)/||w||_1.
  SineDiffeomorphism(const std::vector<double>& raw_weights, double epsilon = 1e-8);
  /// Seeded random weights as documented above.
  static SineDiffeomorphism random(std::uint64_t seed, const SineDiffeomorphismOptions& options = {});

  /// The drawn weights w_n before scaling.
  const std::vector<double>& raw_weights() const { return raw_; }
  /// The scaled weights a_n = w_n (1 - eps)/||w||_1 used in F.
  const std::vector<double>& weights() const { return a_; }
  double epsilon() const { return epsilon_; }

  /// phi(x) for x in [0, 1] (throws InvalidArgument outside or for NaN).
  double operator()(double x) const;
  /// phi'(x), (3.39).
  double derivative(double x) const;
  /// phi at every entry of `x`.
  VectorXd operator()(const VectorXd& x) const;

 private:
  std::vector<double> raw_, a_;
  double epsilon_;
};

}  // namespace lieshape::synthetic
