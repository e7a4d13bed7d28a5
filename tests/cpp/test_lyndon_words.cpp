// Lyndon words, standard bracketing (Table 4.1), Witt's formula (4.29)-(4.30, Table 4.2) and the
// Lyndon basis of the free Lie algebra (expansions, triangularity, coordinates round trip, 4.27).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <random>

#include "core/error.hpp"
#include "signature/log_signature.hpp"
#include "signature/lyndon_basis.hpp"
#include "signature/lyndon_words.hpp"
#include "signature/path_signature.hpp"

using namespace lieshape;
using namespace lieshape::signature;

namespace {

// All words of length 1..L over d letters, by length then lexicographically.
std::vector<Word> all_words(int d, int L) {
  std::vector<Word> out;
  for (int m = 1; m <= L; ++m) {
    Word w(static_cast<size_t>(m), 0);
    while (true) {
      out.push_back(w);
      int k = m - 1;
      while (k >= 0 && w[static_cast<size_t>(k)] == d - 1) w[static_cast<size_t>(k--)] = 0;
      if (k < 0) break;
      ++w[static_cast<size_t>(k)];
    }
  }
  return out;
}

// Brute-force Lyndon test from the definition: strictly smaller than every proper suffix.
bool lyndon_by_suffixes(const Word& w) {
  for (size_t i = 1; i < w.size(); ++i)
    if (!std::lexicographical_compare(w.begin(), w.end(), w.begin() + static_cast<long>(i), w.end())) return false;
  return !w.empty();
}

// P_w computed independently with the tensor product: P_w = P_u P_v - P_v P_u.
TruncatedTensor bracket_by_products(const Word& w, const TensorShape& s) {
  if (w.size() == 1) {
    TruncatedTensor t(s);
    t.level(1)[w[0]] = 1.0;
    return t;
  }
  const size_t k = standard_factorization(w);
  const TruncatedTensor u = bracket_by_products(Word(w.begin(), w.begin() + static_cast<long>(k)), s);
  const TruncatedTensor v = bracket_by_products(Word(w.begin() + static_cast<long>(k), w.end()), s);
  return u * v - v * u;
}

RowMatrix random_path(int points, int dim, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> n(0.0, 0.5);
  RowMatrix p(points, dim);
  for (int r = 0; r < points; ++r)
    for (int c = 0; c < dim; ++c) p(r, c) = n(rng);
  return p;
}

}  // namespace

TEST(LyndonWords, Table41ForThreeLettersUpToLevel3) {
  const std::vector<std::string> expected = {"1",         "2",         "3",         "[1,2]",     "[1,3]",
                                             "[2,3]",     "[1,[1,2]]", "[1,[1,3]]", "[[1,2],2]", "[1,[2,3]]",
                                             "[[1,3],2]", "[[1,3],3]", "[2,[2,3]]", "[[2,3],3]"};
  const std::vector<Word> words = lyndon_words(3, 3);
  ASSERT_EQ(words.size(), expected.size());
  for (size_t i = 0; i < words.size(); ++i) EXPECT_EQ(bracket_label(words[i]), expected[i]) << i;
  EXPECT_EQ(words[8], (Word{0, 1, 1}));  // u = 122
}

TEST(LyndonWords, AgreeWithBruteForceEnumeration) {
  for (int d : {1, 2, 3, 4}) {
    for (int L : {1, 3, 5}) {
      std::vector<Word> brute;
      for (const Word& w : all_words(d, L))
        if (lyndon_by_suffixes(w)) brute.push_back(w);
      EXPECT_EQ(lyndon_words(d, L), brute) << d << " " << L;
      for (const Word& w : all_words(d, L)) EXPECT_EQ(is_lyndon(w), lyndon_by_suffixes(w));
    }
  }
  EXPECT_FALSE(is_lyndon(Word{}));
  EXPECT_TRUE(is_lyndon((Word{0, 0, 1})));
  EXPECT_FALSE(is_lyndon((Word{0, 1, 0})));
  EXPECT_FALSE(is_lyndon((Word{1, 1})));
}

TEST(LyndonWords, StandardFactorisationIsLongestLyndonSuffix) {
  for (const Word& w : lyndon_words(3, 6)) {
    if (w.size() < 2) continue;
    const size_t k = standard_factorization(w);
    const Word u(w.begin(), w.begin() + static_cast<long>(k)), v(w.begin() + static_cast<long>(k), w.end());
    EXPECT_TRUE(is_lyndon(u));
    EXPECT_TRUE(is_lyndon(v));
    EXPECT_TRUE(std::lexicographical_compare(u.begin(), u.end(), v.begin(), v.end()));
    for (size_t i = 1; i < k; ++i) EXPECT_FALSE(is_lyndon(Word(w.begin() + static_cast<long>(i), w.end())));
  }
  EXPECT_EQ(standard_factorization(Word{0, 1, 0, 2}), 2u);  // 1213 = 12 . 13
  EXPECT_EQ(standard_factorization(Word{0, 0, 1, 1}), 1u);  // 1122 = 1 . 122
  EXPECT_EQ(bracket_label(Word{0, 1, 0, 2}), "[[1,2],[1,3]]");
  EXPECT_THROW(standard_factorization(Word{1, 0}), InvalidArgument);
  EXPECT_THROW(standard_factorization(Word{0}), InvalidArgument);
  EXPECT_THROW(bracket_label(Word{1, 1}), InvalidArgument);
}

TEST(LyndonWords, LabelsAboveNineFollowIisignature) {
  EXPECT_EQ(bracket_label(Word{0, 9}), "[1,?]");
  EXPECT_EQ(bracket_label(Word{0, 9}, LetterStyle::Numbers), "[1,10]");
  EXPECT_EQ(bracket_label(Word{11}, LetterStyle::Numbers), "12");
}

TEST(WittFormula, Table42AndMoebius) {
  const std::vector<std::uint64_t> cumulative = {3, 6, 14, 32, 80, 196, 508};
  for (int L = 1; L <= 7; ++L) EXPECT_EQ(witt_dimension(3, L), cumulative[static_cast<size_t>(L - 1)]) << L;
  const std::vector<int> mu = {1, -1, -1, 0, -1, 1, -1, 0, 0, 1, -1, 0};  // mu(1..12)
  for (int n = 1; n <= 12; ++n) EXPECT_EQ(mobius(n), mu[static_cast<size_t>(n - 1)]) << n;
  EXPECT_EQ(mobius(30), -1);
  EXPECT_THROW(mobius(0), InvalidArgument);
  // Necklace identity: sum_{m | n} m * (#Lyndon words of length m) = d^n.
  for (int d : {2, 5, 69})
    for (int n = 1; n <= 6; ++n) {
      std::uint64_t sum = 0;
      for (int m = 1; m <= n; ++m)
        if (n % m == 0) sum += static_cast<std::uint64_t>(m) * lyndon_word_count(d, m);
      EXPECT_EQ(sum, static_cast<std::uint64_t>(std::llround(std::pow(double(d), n)))) << d << " " << n;
    }
  EXPECT_EQ(witt_dimension(69, 3), 111895u);
  for (int d : {1, 2, 4}) EXPECT_EQ(lyndon_words(d, 5).size(), witt_dimension(d, 5));
  EXPECT_THROW(witt_dimension(1000, 10), ResourceLimit);
  EXPECT_THROW(witt_dimension(3, 0), InvalidArgument);
  EXPECT_THROW(lyndon_words(1000, 10), ResourceLimit);
  EXPECT_THROW(LyndonBasis(1000, 10), ResourceLimit);
}

// The brackets' expansions grow about as 2^level per word, far faster than the tensor (d = 2 at
// level 20: 2^21 coefficients, but gigabytes of expansion terms): their count is limited too, and
// the basis is refused as it reaches the limit, not after it has taken the memory.
TEST(LyndonBasis, ExpansionTermsAreLimited) {
  std::size_t terms = 0;
  {
    const LyndonBasis b(2, 12);
    for (std::size_t i = 0; i < b.size(); ++i) terms += b.bracket_expansion(i).size();
  }
  EXPECT_GT(terms, 2 * TensorShape(2, 12).size());
  EXPECT_NO_THROW(LyndonBasis(2, 12, terms));
  try {
    LyndonBasis(2, 12, terms - 1);
    ADD_FAILURE() << "no error";
  } catch (const ResourceLimit& e) {
    EXPECT_NE(std::string(e.what()).find("the Lyndon basis of dimension 2 at level 12 needs more than " +
                                         std::to_string(terms - 1) + " terms of its brackets' expansions"),
              std::string::npos) << e.what();
  }
}

// The cache keeps the most recently used bases within its budget: a module that met many shapes
// kept every basis (1.6 GiB after d = 2..58 at level 4) and then ran out of memory.
TEST(LyndonBasis, TheCacheKeepsTheMostRecentlyUsedWithinItsBudget) {
  const std::size_t sa = LyndonBasis(3, 4).bytes(), sb = LyndonBasis(2, 5).bytes(), sd = LyndonBasis(4, 3).bytes();
  const std::size_t budget = sa + sb + sd / 2;  // a and b fit, a, b and d do not, a and d do
  ASSERT_LE(sa + sd, budget);
  LyndonBasis::set_cache_budget(budget);
  const auto a = LyndonBasis::cached(3, 4);
  EXPECT_EQ(LyndonBasis::cached(3, 4), a);  // a hit
  const auto b = LyndonBasis::cached(2, 5);
  EXPECT_EQ(LyndonBasis::cached(3, 4), a);  // both kept; a is now the most recent
  EXPECT_EQ(LyndonBasis::cached(2, 5), b);
  EXPECT_EQ(LyndonBasis::cached(3, 4), a);
  const auto c = LyndonBasis::cached(4, 5);  // larger than the budget: returned, not kept
  ASSERT_GT(c->bytes(), budget);
  EXPECT_NE(LyndonBasis::cached(4, 5), c);
  EXPECT_EQ(LyndonBasis::cached(3, 4), a);
  const auto d = LyndonBasis::cached(4, 3);  // pushes out the least recently used, b
  EXPECT_EQ(LyndonBasis::cached(4, 3), d);
  EXPECT_EQ(LyndonBasis::cached(3, 4), a);
  EXPECT_NE(LyndonBasis::cached(2, 5), b);
  EXPECT_EQ(b->size(), LyndonBasis(2, 5).size());  // a handle stays valid after its eviction
  LyndonBasis::set_cache_budget(0);
  EXPECT_NE(LyndonBasis::cached(3, 4), a);
  LyndonBasis::set_cache_budget(std::size_t(256) << 20);
}

TEST(LyndonBasis, ExpansionsAreUnitriangularAndMatchProductBrackets) {
  const LyndonBasis basis(3, 5);
  const TensorShape& s = basis.shape();
  const std::vector<Word> words = lyndon_words(3, 5);
  ASSERT_EQ(basis.size(), words.size());
  std::vector<std::size_t> lyndon_flat;
  for (std::size_t i = 0; i < basis.size(); ++i) lyndon_flat.push_back(basis.flat_index(i));
  for (std::size_t i = 0; i < basis.size(); ++i) {
    EXPECT_EQ(basis.word(i), words[i]);
    const auto e = basis.bracket_expansion(i);
    // P_w = w + (greater words): the smallest term is w itself, with coefficient 1
    ASSERT_FALSE(e.empty());
    EXPECT_EQ(e.front().first, basis.flat_index(i));
    EXPECT_EQ(e.front().second, 1.0);
    for (std::size_t k = 1; k < e.size(); ++k) EXPECT_GT(e[k].first, e[k - 1].first);
    // equal to the bracket computed with tensor products
    const TruncatedTensor p = bracket_by_products(words[i], s);
    TruncatedTensor q(s);
    for (const auto& [index, c] : e) q.coefficients()[static_cast<Eigen::Index>(index)] = c;
    EXPECT_EQ((p.coefficients() - q.coefficients()).cwiseAbs().maxCoeff(), 0.0) << basis.label(i);
  }
}

TEST(LyndonBasis, CoordinatesRoundTripAndReconstructTheLogSignature) {
  for (auto [d, L] : {std::pair{2, 6}, std::pair{3, 4}, std::pair{5, 3}}) {
    const auto basis = LyndonBasis::cached(d, L);
    std::mt19937 rng(static_cast<unsigned>(d * 10 + L));
    std::normal_distribution<double> n(0.0, 1.0);
    VectorXd c(static_cast<Eigen::Index>(basis->size()));
    for (Eigen::Index i = 0; i < c.size(); ++i) c[i] = n(rng);
    EXPECT_LT((basis->coordinates(basis->expand(c)) - c).cwiseAbs().maxCoeff(), 1e-12);
    // log S of a path is a Lie element: it is exactly sum_w c_w P_w with c its coordinates.
    const TruncatedTensor logS = tensor_log(path_signature(random_path(7, d, 3), L));
    TruncatedTensor rebuilt = basis->expand(basis->coordinates(logS));
    rebuilt.scalar() = logS.scalar();
    EXPECT_LT((rebuilt.coefficients() - logS.coefficients()).cwiseAbs().maxCoeff(), 1e-12) << d << " " << L;
  }
  EXPECT_THROW(LyndonBasis::cached(3, 3)->coordinates(TruncatedTensor(TensorShape(3, 2))), DimensionMismatch);
  EXPECT_THROW(LyndonBasis::cached(3, 3)->expand(VectorXd::Zero(3)), DimensionMismatch);
}

TEST(LogSignature, TwoDimensionalLevelTwoIsEq426Eq427) {
  const RowMatrix p = random_path(6, 2, 8);
  const TruncatedTensor S = path_signature(p, 2);
  const VectorXd ls = log_signature(p, 2);
  ASSERT_EQ(ls.size(), 3);
  EXPECT_NEAR(ls[0], S.level(1)[0], 1e-15);
  EXPECT_NEAR(ls[1], S.level(1)[1], 1e-15);
  EXPECT_NEAR(ls[2], 0.5 * (S.level(2)[1] - S.level(2)[2]), 1e-14);  // (S^(1,2) - S^(2,1)) / 2
}

TEST(LogSignature, OfOneSegmentIsTheIncrement) {
  // log exp(a) = a: the log-signature of a straight segment has only level-1 coordinates.
  RowMatrix p(2, 4);
  p.row(0) << 0.1, 0.2, 0.3, 0.4;
  p.row(1) << -0.5, 1.0, 0.0, 2.0;
  const VectorXd ls = log_signature(p, 4);
  EXPECT_EQ(static_cast<std::uint64_t>(ls.size()), witt_dimension(4, 4));
  EXPECT_LT((ls.head(4) - (p.row(1) - p.row(0)).transpose()).cwiseAbs().maxCoeff(), 1e-15);
  EXPECT_LT(ls.tail(ls.size() - 4).cwiseAbs().maxCoeff(), 1e-14);
}

TEST(LogSignature, LowerTruncationIsAPrefix) {
  // Lyndon coordinates of level m do not depend on the truncation L >= m (used by 4.31).
  const RowMatrix p = random_path(9, 3, 17);
  const VectorXd l5 = log_signature(p, 5);
  for (int L = 1; L < 5; ++L) {
    const VectorXd lL = log_signature(p, L);
    EXPECT_LT((l5.head(lL.size()) - lL).cwiseAbs().maxCoeff(), 1e-13) << L;
  }
}
