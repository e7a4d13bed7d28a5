#pragma once
/// \file tensor_algebra.hpp
/// The truncated tensor algebra T^(L)(R^d) = R + R^d + (R^d)^{(x)2} + ... + (R^d)^{(x)L}
/// (thesis 4.1, 4.4), stored densely by level.
///
/// Conventions (tested in tests/cpp/test_signature_tensor.cpp):
///  - Letters are 0-based internally (e_0 .. e_{d-1}); printed labels use iisignature's 1-based
///    letters. A word i_1 ... i_m of level m sits at index i_1 d^{m-1} + ... + i_m inside its level
///    (lexicographic order, first letter most significant), i.e. the level is the row-major
///    flattening of a d x ... x d array. This is iisignature's order.
///  - All levels 0..L are stored in one vector, level m starting at offset (d^m - 1)/(d - 1)
///    (sum of d^j for j < m); coefficient 0 is the scalar (level 0). iisignature's `sig` output
///    is this vector without the leading scalar.
///  - Products are truncated at level L: (a (x) b)_m = sum_{i+j=m} a_i (x) b_j.
///  - A shape whose total size exceeds `max_coefficients` (default kDefaultMaxTensorCoefficients)
///    is refused with ResourceLimit before anything is allocated.
#include <Eigen/Core>
#include <cstddef>
#include <vector>

#include "core/types.hpp"

namespace lieshape::signature {

/// 2^25 doubles = 256 MiB per tensor (d = 69 at level 4 fits, d = 69 at level 5 does not).
inline constexpr std::size_t kDefaultMaxTensorCoefficients = std::size_t(1) << 25;

/// Dimension d and truncation level L of a truncated tensor algebra, with level offsets.
class TensorShape {
 public:
  /// Throws InvalidArgument unless dim >= 1 and level >= 1, ResourceLimit if the algebra has more
  /// than `max_coefficients` coefficients (checked without overflow).
  TensorShape(int dim, int level, std::size_t max_coefficients = kDefaultMaxTensorCoefficients);

  int dim() const { return dim_; }
  int level() const { return level_; }
  /// d^m, the number of words of length m (0 <= m <= L).
  std::size_t level_size(int m) const { return offsets_[m + 1] - offsets_[m]; }
  /// Index of the first coefficient of level m in the flat vector.
  std::size_t level_offset(int m) const { return offsets_[m]; }
  /// Number of coefficients including the scalar: sum_{m=0}^{L} d^m.
  std::size_t size() const { return offsets_.back(); }
  /// Length of iisignature's `sig` output: size() - 1 = d (d^L - 1)/(d - 1), (4.5).
  std::size_t signature_length() const { return size() - 1; }

  bool operator==(const TensorShape& o) const { return dim_ == o.dim_ && level_ == o.level_; }
  bool operator!=(const TensorShape& o) const { return !(*this == o); }

 private:
  int dim_;
  int level_;
  std::vector<std::size_t> offsets_;  // L + 2 entries
};

/// An element of T^(L)(R^d): all levels 0..L in one vector (see the file comment).
class TruncatedTensor {
 public:
  /// The zero element.
  explicit TruncatedTensor(const TensorShape& shape);
  /// Takes `coefficients` (size shape.size()); throws DimensionMismatch otherwise.
  TruncatedTensor(const TensorShape& shape, VectorXd coefficients);

  /// The unit 1 (scalar 1, all other levels 0).
  static TruncatedTensor unit(const TensorShape& shape);
  /// The element with level-1 part `x` and all other levels 0. Throws DimensionMismatch.
  static TruncatedTensor from_vector(const TensorShape& shape,
                                     const Eigen::Ref<const VectorXd>& x);

  const TensorShape& shape() const { return shape_; }
  const VectorXd& coefficients() const { return c_; }
  VectorXd& coefficients() { return c_; }
  double scalar() const { return c_[0]; }
  double& scalar() { return c_[0]; }
  /// Level m (0 <= m <= L) as a vector of d^m coefficients.
  Eigen::VectorBlock<const VectorXd> level(int m) const;
  Eigen::VectorBlock<VectorXd> level(int m);
  /// Everything except the scalar: iisignature's `sig` layout.
  VectorXd without_unit() const { return c_.tail(c_.size() - 1); }

  TruncatedTensor& operator+=(const TruncatedTensor& o);
  TruncatedTensor& operator-=(const TruncatedTensor& o);
  TruncatedTensor& operator*=(double s);

 private:
  TensorShape shape_;
  VectorXd c_;
};

TruncatedTensor operator+(TruncatedTensor a, const TruncatedTensor& b);
TruncatedTensor operator-(TruncatedTensor a, const TruncatedTensor& b);
TruncatedTensor operator*(double s, TruncatedTensor a);

/// The truncated product a (x) b. Throws DimensionMismatch if the shapes differ.
TruncatedTensor tensor_product(const TruncatedTensor& a, const TruncatedTensor& b);
TruncatedTensor operator*(const TruncatedTensor& a, const TruncatedTensor& b);

/// exp_(x)(x) = sum_n x^{(x)n} / n! (4.7), truncated; a nonzero scalar part factors out as
/// e^{x_0} (it commutes with everything).
TruncatedTensor tensor_exp(const TruncatedTensor& x);

/// log_(x)(x) = log(x_0) + sum_{n>=1} (-1)^{n+1}/n (x/x_0 - 1)^{(x)n} (4.19), truncated.
/// Throws InvalidArgument unless the scalar part x_0 is finite and > 0.
TruncatedTensor tensor_log(const TruncatedTensor& x);

/// S <- S (x) exp_(x)(delta) for a level-1 vector delta (d numbers), in place and without forming
/// exp_(x)(delta): the Chen step (4.8)-(4.9) for one linear segment with increment delta. Costs
/// about one multiply-add per coefficient of S (Horner in delta).
/// Throws DimensionMismatch if delta.size() != d.
void multiply_by_segment_exp(TruncatedTensor& S, const Eigen::Ref<const VectorXd>& delta);

}  // namespace lieshape::signature
