#include "signature/tensor_algebra.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>

#include "core/error.hpp"

namespace lieshape::signature {

namespace {

using RowMap = Eigen::Map<RowMatrix>;
using ConstRowMap = Eigen::Map<const RowMatrix>;
using ConstVecMap = Eigen::Map<const VectorXd>;

void require_same_shape(const TensorShape& a, const TensorShape& b, const char* op) {
  if (a != b)
    throw DimensionMismatch(std::string(op) + ": tensors of dimension " + std::to_string(a.dim()) +
                            " level " + std::to_string(a.level()) + " and dimension " +
                            std::to_string(b.dim()) + " level " + std::to_string(b.level()));
}

/// out_m += alpha sum_{i+j=m} a_i (x) b_j for a_min <= m <= max_level, i >= a_min, j <= b_max.
/// a, b, out are flat level vectors in `s`'s layout; b and out need only hold the levels used.
void accumulate_product(const TensorShape& s, const double* a, double alpha, const double* b, double* out,
                        int a_min, int b_max, int max_level) {
  for (int m = a_min; m <= max_level; ++m) {
    for (int i = std::max(a_min, m - b_max); i <= m; ++i) {
      const int j = m - i;
      const auto rows = static_cast<Eigen::Index>(s.level_size(i));
      const auto cols = static_cast<Eigen::Index>(s.level_size(j));
      RowMap(out + s.level_offset(m), rows, cols).noalias() +=
          alpha * (ConstVecMap(a + s.level_offset(i), rows) * ConstVecMap(b + s.level_offset(j), cols).transpose());
    }
  }
}

}  // namespace

TensorShape::TensorShape(int dim, int level, std::size_t max_coefficients)
    : dim_(dim), level_(level) {
  if (dim < 1) throw InvalidArgument("tensor algebra: dimension must be >= 1, got " + std::to_string(dim));
  if (level < 1)
    throw InvalidArgument("tensor algebra: truncation level must be >= 1, got " + std::to_string(level));
  // Sum d^0 + ... + d^L without overflow: stop as soon as it exceeds the limit.
  if (dim == 1 && static_cast<std::size_t>(level) >= max_coefficients)
    throw ResourceLimit("tensor algebra of dimension 1 truncated at level " + std::to_string(level) +
                        " exceeds the limit of " + std::to_string(max_coefficients) + " coefficients");
  offsets_.reserve(static_cast<std::size_t>(std::min(level, 64)) + 2);
  offsets_.push_back(0);
  std::size_t power = 1, total = 0;
  for (int m = 0; m <= level; ++m) {
    if (m > 0) {
      if (power > max_coefficients / static_cast<std::size_t>(dim)) power = max_coefficients + 1;
      else power *= static_cast<std::size_t>(dim);
    }
    if (power > max_coefficients || total > max_coefficients - power) {
      const double estimate =
          dim == 1 ? level + 1.0
                   : (std::pow(double(dim), double(level) + 1.0) - 1.0) / (double(dim) - 1.0);
      char amount[96];
      std::snprintf(amount, sizeof amount, "%.3g coefficients (%.3g MiB per tensor)", estimate,
                    estimate * 8.0 / double(1 << 20));
      throw ResourceLimit("tensor algebra of dimension " + std::to_string(dim) + " truncated at level " +
                          std::to_string(level) + " needs about " + amount + "; the limit is " +
                          std::to_string(max_coefficients) + " coefficients");
    }
    total += power;
    offsets_.push_back(total);
  }
}

TruncatedTensor::TruncatedTensor(const TensorShape& shape)
    : shape_(shape), c_(VectorXd::Zero(static_cast<Eigen::Index>(shape.size()))) {}

TruncatedTensor::TruncatedTensor(const TensorShape& shape, VectorXd coefficients)
    : shape_(shape), c_(std::move(coefficients)) {
  if (static_cast<std::size_t>(c_.size()) != shape_.size())
    throw DimensionMismatch("truncated tensor of dimension " + std::to_string(shape.dim()) + " level " +
                            std::to_string(shape.level()) + " needs " + std::to_string(shape.size()) +
                            " coefficients, got " + std::to_string(c_.size()));
}

TruncatedTensor TruncatedTensor::unit(const TensorShape& shape) {
  TruncatedTensor t(shape);
  t.c_[0] = 1.0;
  return t;
}

TruncatedTensor TruncatedTensor::from_vector(const TensorShape& shape,
                                             const Eigen::Ref<const VectorXd>& x) {
  if (x.size() != shape.dim())
    throw DimensionMismatch("level-1 vector has " + std::to_string(x.size()) +
                            " entries, tensor dimension is " + std::to_string(shape.dim()));
  TruncatedTensor t(shape);
  t.level(1) = x;
  return t;
}

Eigen::VectorBlock<const VectorXd> TruncatedTensor::level(int m) const {
  if (m < 0 || m > shape_.level())
    throw InvalidArgument("tensor level " + std::to_string(m) + " is outside 0.." +
                          std::to_string(shape_.level()));
  return c_.segment(static_cast<Eigen::Index>(shape_.level_offset(m)),
                    static_cast<Eigen::Index>(shape_.level_size(m)));
}

Eigen::VectorBlock<VectorXd> TruncatedTensor::level(int m) {
  if (m < 0 || m > shape_.level())
    throw InvalidArgument("tensor level " + std::to_string(m) + " is outside 0.." +
                          std::to_string(shape_.level()));
  return c_.segment(static_cast<Eigen::Index>(shape_.level_offset(m)),
                    static_cast<Eigen::Index>(shape_.level_size(m)));
}

TruncatedTensor& TruncatedTensor::operator+=(const TruncatedTensor& o) {
  require_same_shape(shape_, o.shape_, "tensor sum");
  c_ += o.c_;
  return *this;
}

TruncatedTensor& TruncatedTensor::operator-=(const TruncatedTensor& o) {
  require_same_shape(shape_, o.shape_, "tensor difference");
  c_ -= o.c_;
  return *this;
}

TruncatedTensor& TruncatedTensor::operator*=(double s) {
  c_ *= s;
  return *this;
}

TruncatedTensor operator+(TruncatedTensor a, const TruncatedTensor& b) { return a += b; }
TruncatedTensor operator-(TruncatedTensor a, const TruncatedTensor& b) { return a -= b; }
TruncatedTensor operator*(double s, TruncatedTensor a) { return a *= s; }

TruncatedTensor tensor_product(const TruncatedTensor& a, const TruncatedTensor& b) {
  require_same_shape(a.shape(), b.shape(), "tensor product");
  const TensorShape& s = a.shape();
  TruncatedTensor out(s);
  accumulate_product(s, a.coefficients().data(), 1.0, b.coefficients().data(), out.coefficients().data(), 0,
                     s.level(), s.level());
  return out;
}

TruncatedTensor operator*(const TruncatedTensor& a, const TruncatedTensor& b) {
  return tensor_product(a, b);
}

namespace {
/// Levels 0..m of a flat tensor: sum_{k<=m} d^k coefficients.
VectorXd truncated_zero(const TensorShape& s, int m) {
  return VectorXd::Zero(static_cast<Eigen::Index>(s.level_offset(m + 1)));
}
}  // namespace

TruncatedTensor tensor_exp(const TruncatedTensor& x) {
  const TensorShape& s = x.shape();
  const int L = s.level();
  const double x0 = x.scalar();
  if (!std::isfinite(x0)) throw InvalidArgument("tensor exp: scalar part is not finite");
  // exp(y), y = x - x_0 nilpotent: exp(y) = 1 + y (1 + y/2 (1 + y/3 (...))), i.e.
  // r_n = 1 + y r_{n+1} / n; only levels <= L - n + 1 of r_n are needed (r_n is multiplied by y
  // n - 1 more times), so the partial sums are short and only the result is full size.
  const double* y = x.coefficients().data();  // read from level 1 on: y_0 = 0
  VectorXd r = truncated_zero(s, 0);
  r[0] = 1.0;
  for (int n = L; n >= 2; --n) {
    VectorXd next = truncated_zero(s, L - n + 1);
    next[0] = 1.0;
    accumulate_product(s, y, 1.0 / n, r.data(), next.data(), 1, L - n, L - n + 1);
    r = std::move(next);
  }
  TruncatedTensor out(s);
  out.scalar() = 1.0;
  accumulate_product(s, y, 1.0, r.data(), out.coefficients().data(), 1, L - 1, L);
  if (x0 != 0.0) out *= std::exp(x0);
  return out;
}

TruncatedTensor tensor_log(const TruncatedTensor& x) {
  const TensorShape& s = x.shape();
  const int L = s.level();
  const double x0 = x.scalar();
  if (!(std::isfinite(x0) && x0 > 0.0))
    throw InvalidArgument("tensor log (4.19): scalar part must be finite and > 0, got " +
                          std::to_string(x0));
  // y = x / x_0 - 1 (levels >= 1 of x, scaled by 1/x_0 inside the products).
  // log(1 + y) = y (c_1 + y (c_2 + ... + y c_L)), c_n = (-1)^{n+1}/n; r_n needs levels <= L - n.
  auto coeff = [](int n) { return (n % 2 == 1 ? 1.0 : -1.0) / n; };
  const double* y = x.coefficients().data();
  const double alpha = 1.0 / x0;
  VectorXd r = truncated_zero(s, 0);
  r[0] = coeff(L);
  for (int n = L - 1; n >= 1; --n) {
    VectorXd next = truncated_zero(s, L - n);
    next[0] = coeff(n);
    accumulate_product(s, y, alpha, r.data(), next.data(), 1, L - n - 1, L - n);
    r = std::move(next);
  }
  TruncatedTensor out(s);
  accumulate_product(s, y, alpha, r.data(), out.coefficients().data(), 1, L - 1, L);
  out.scalar() = std::log(x0);
  return out;
}

void multiply_by_segment_exp(TruncatedTensor& S, const Eigen::Ref<const VectorXd>& delta) {
  const TensorShape& s = S.shape();
  const int L = s.level();
  const auto d = static_cast<Eigen::Index>(s.dim());
  if (delta.size() != d)
    throw DimensionMismatch("segment increment has " + std::to_string(delta.size()) +
                            " entries, signature dimension is " + std::to_string(d));
  double* c = S.coefficients().data();
  const double s0 = c[0];
  // Scratch for the Horner partial sums; thread_local so repeated calls do not reallocate.
  thread_local std::vector<double> scratch_a, scratch_b;
  const std::size_t top = s.level_size(L - 1);
  if (scratch_a.size() < top) scratch_a.resize(top);
  if (scratch_b.size() < top) scratch_b.resize(top);
  // New S_m = sum_{k=0}^{m} S_{m-k} (x) delta^{(x)k} / k!  (4.7, 4.8), by Horner:
  // u_0 = S_0, u_j = S_j + u_{j-1} (x) delta / (m - j + 1), S_m += u_{m-1} (x) delta.
  // Levels are updated from the top down so lower levels still hold their old values.
  for (int m = L; m >= 1; --m) {
    const double* u = &s0;
    double* buffers[2] = {scratch_a.data(), scratch_b.data()};
    int which = 0;
    for (int j = 1; j < m; ++j) {
      const auto rows = static_cast<Eigen::Index>(s.level_size(j - 1));
      const double factor = 1.0 / double(m - j + 1);
      RowMap out(buffers[which], rows, d);
      out = ConstRowMap(c + s.level_offset(j), rows, d);
      out.noalias() += factor * (ConstVecMap(u, rows) * delta.transpose());
      u = buffers[which];
      which ^= 1;
    }
    const auto rows = static_cast<Eigen::Index>(s.level_size(m - 1));
    RowMap(c + s.level_offset(m), rows, d).noalias() += ConstVecMap(u, rows) * delta.transpose();
  }
}

}  // namespace lieshape::signature
