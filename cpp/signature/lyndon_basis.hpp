#pragma once
/// \file lyndon_basis.hpp
/// The Lyndon basis {P_w} of the free Lie algebra truncated at level L (thesis 4.3.2), and the
/// coordinates of a Lie element of T^(L)(R^d) (e.g. a log-signature) in it, exactly as
/// iisignature's `logsig` (Lyndon basis, method 'S') computes them.
///
/// P_w is the standard bracketing of the Lyndon word w expanded in the tensor algebra
/// ([a, b] = a b - b a). P_w = w + (words lexicographically greater than w, anagrams of w), so for
/// a Lie element x = sum_u c_u P_u the coefficient of each Lyndon word w in x is
/// <x, w> = c_w + sum_{u < w} c_u <P_u, w>: a unit lower-triangular system that is solved in
/// increasing word order (iisignature's "triangle" blocks). Coordinates are ordered as the words
/// of lyndon_words(): by level, then lexicographically.
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "core/types.hpp"
#include "signature/lyndon_words.hpp"
#include "signature/tensor_algebra.hpp"

namespace lieshape::signature {

class LyndonBasis {
 public:
  /// Builds the basis for d letters up to `level` (cost ~ number of words x 2^(level-1)).
  /// Throws like TensorShape for bad or too large (dim, level).
  LyndonBasis(int dim, int level, std::size_t max_coefficients = kDefaultMaxTensorCoefficients);

  /// A process-wide cached instance per (dim, level) (thread-safe), built on first use; the most
  /// recently used bases stay cached, 256 MiB of them at most (bytes()).
  static std::shared_ptr<const LyndonBasis> cached(int dim, int level);
  /// The cache's budget in bytes (default 256 MiB); lowering it drops the least recently used
  /// bases at once. Handles already returned stay valid.
  static void set_cache_budget(std::size_t bytes);
  /// Memory the basis holds, about.
  std::size_t bytes() const;

  const TensorShape& shape() const { return shape_; }
  int dim() const { return shape_.dim(); }
  int level() const { return shape_.level(); }
  /// Number of basis elements: Witt's formula (4.29).
  std::size_t size() const { return flat_index_.size(); }

  /// The Lyndon word of basis element i (0-based letters).
  Word word(std::size_t i) const;
  /// Its length.
  int word_level(std::size_t i) const { return level_of_[i]; }
  /// Position of the word in the flat tensor vector (tensor_algebra.hpp layout).
  std::size_t flat_index(std::size_t i) const { return flat_index_[i]; }
  /// iisignature's label of element i, e.g. "[1,[1,2]]".
  std::string label(std::size_t i, LetterStyle style = LetterStyle::IISignature) const;
  std::vector<std::string> labels(LetterStyle style = LetterStyle::IISignature) const;

  /// P_{w_i} expanded in the tensor algebra: (flat index, coefficient) pairs sorted by index.
  std::vector<std::pair<std::size_t, double>> bracket_expansion(std::size_t i) const;

  /// Lyndon coordinates of a Lie element `x` (only its coefficients at Lyndon words are read;
  /// the scalar part is ignored). Throws DimensionMismatch if x has another shape.
  VectorXd coordinates(const TruncatedTensor& x) const;
  /// sum_i coords_i P_{w_i} in the tensor algebra (the inverse of coordinates() on Lie elements).
  TruncatedTensor expand(const VectorXd& coords) const;

 private:
  using Expansion = std::vector<std::pair<std::uint64_t, double>>;  // (index within level, coef)
  /// Coordinate of the word with in-level index `index` at level m, or -1 if it is not Lyndon.
  long find(int m, std::uint64_t index) const;
  Expansion expansion_in_level(std::size_t i) const;

  struct Correction {
    std::uint32_t target, source;
    double coefficient;  // <P_source, w_target>
  };

  TensorShape shape_;
  std::vector<std::size_t> flat_index_;
  std::vector<int> level_of_;
  std::vector<std::uint32_t> left_, right_;    // standard factors (coordinates), level >= 2
  std::vector<std::size_t> level_begin_;       // first coordinate of each level, L + 2 entries
  std::vector<Expansion> expansions_;          // cached for levels < L
  std::vector<Correction> corrections_;        // sorted by source
};

}  // namespace lieshape::signature
