#include "signature/curve_signature.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/error.hpp"
#include "signature/log_signature.hpp"
#include "signature/path_signature.hpp"

namespace lieshape::signature {

namespace {

/// Time and lead-lag augmentation of the increments x (file comment of the header); dt = the
/// time increment of each row.
RowMatrix augment(const RowMatrix& x, const VectorXd& dt, const CurveSignatureOptions& options) {
  RowMatrix out = x;
  if (options.time_augmented) {
    out.conservativeResize(x.rows(), x.cols() + 1);
    out.col(x.cols()) = dt;
  }
  if (!options.lead_lag) return out;
  const Eigen::Index d = out.cols();
  RowMatrix ll = RowMatrix::Zero(2 * out.rows(), 2 * d);
  for (Eigen::Index k = 0; k < out.rows(); ++k) {
    ll.block(2 * k, 0, 1, d) = out.row(k);
    ll.block(2 * k + 1, d, 1, d) = out.row(k);
  }
  return ll;
}

/// The increments of the signature path and the largest norm of its points (for rounding bounds).
RowMatrix path_increments(const curve::DiscreteCurve& c, const CurveSignatureOptions& options,
                          double& point_scale) {
  options.metric.validate();
  if (options.level < 1)
    throw InvalidArgument("signature truncation level must be >= 1, got " + std::to_string(options.level));
  RowMatrix eta = curve::right_log_derivative(curve::right_translate_to_identity(c));  // (3.4), c*
  options.metric.apply(c.group(), eta);
  if (options.input == LogSignatureInput::ThesisVelocityPoints) {
    point_scale = eta.rowwise().norm().maxCoeff();
    if (eta.rows() < 2) return augment(RowMatrix(0, eta.cols()), VectorXd(0), options);
    const Eigen::Index rows = eta.rows() - 1;
    return augment(eta.bottomRows(rows) - eta.topRows(rows), VectorXd::Constant(rows, 1.0 / double(rows)),
                   options);
  }
  const VectorXd& s = c.grid();
  for (Eigen::Index k = 0; k < eta.rows(); ++k) eta.row(k) *= s[k + 1] - s[k];  // (4.12)-(4.13)
  point_scale = 0.0;  // the path starts at 0; its points are bounded by its length
  return augment(eta, s.tail(s.size() - 1) - s.head(s.size() - 1), options);
}

}  // namespace

RowMatrix curve_path_increments(const curve::DiscreteCurve& c, const CurveSignatureOptions& options) {
  double point_scale = 0.0;
  return path_increments(c, options, point_scale);
}

TruncatedTensor curve_signature(const curve::DiscreteCurve& c, const CurveSignatureOptions& options) {
  // Check the size of the algebra before computing anything.
  const TensorShape shape(options.path_dim(c.group()), options.level);
  return increments_signature(curve_path_increments(c, options), shape.dim(), options.level);
}

VectorXd curve_log_signature(const curve::DiscreteCurve& c, const CurveSignatureOptions& options) {
  return log_signature_of_signature(curve_signature(c, options));
}

namespace {

/// LS(c*), checked before (4.28) normalises it. A log-signature that is zero up to rounding (|LS| below 1e-12 of
/// max(l, l^L), l = length of the path + largest norm of its points, which bounds level m by l^m
/// and the rounding of the increments by eps l) cannot be normalised: InvalidArgument naming
/// `what` instead of a direction made of rounding noise.
VectorXd checked_log_signature(const curve::DiscreteCurve& c, const CurveSignatureOptions& options,
                                  const std::string& what) {
  double point_scale = 0.0;
  const RowMatrix inc = path_increments(c, options, point_scale);
  const VectorXd ls = log_signature_of_signature(increments_signature(inc, options.path_dim(c.group()), options.level));
  const double length = inc.rowwise().norm().sum() + point_scale;
  const double norm = ls.norm();
  const double noise = 1e-12 * std::max(length, std::pow(length, options.level));
  if (!std::isfinite(norm) || norm <= noise)
    throw InvalidArgument("d_sig* (4.28): the log-signature of " + what + " is zero up to rounding (norm " +
                          std::to_string(norm) + ", path scale " + std::to_string(length) +
                          "); the normalised distance is undefined");
  return ls;
}

}  // namespace

VectorXd unit_log_signature(const VectorXd& ls, const std::string& what) {
  const double norm = ls.norm();
  if (!std::isfinite(norm)) throw InvalidArgument("d_sig* (4.28): " + what + " is not finite");
  if (norm == 0.0)
    throw InvalidArgument("d_sig* (4.28): " + what +
                          " is zero (constant curve?); the normalised distance is undefined");
  return ls / norm;
}

double normalized_signature_distance(const VectorXd& a, const VectorXd& b) {
  if (a.size() != b.size())
    throw DimensionMismatch("d_sig* (4.28): log-signatures of lengths " + std::to_string(a.size()) +
                            " and " + std::to_string(b.size()));
  return (unit_log_signature(a, "the first log-signature") - unit_log_signature(b, "the second log-signature"))
      .norm();
}

double signature_distance(const curve::DiscreteCurve& c1, const curve::DiscreteCurve& c2,
                          const CurveSignatureOptions& options) {
  if (c1.group() != c2.group())
    throw DimensionMismatch("d_sig* (4.28): curves in " + c1.group().name() + " and " + c2.group().name());
  return normalized_signature_distance(checked_log_signature(c1, options, "the first curve"),
                                       checked_log_signature(c2, options, "the second curve"));
}

}  // namespace lieshape::signature
