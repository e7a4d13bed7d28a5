// The distance-matrix engine: only i < j evaluated, thread-count invariance, progress,
// cancellation, error propagation; and the normalised feature distance (4.28).
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <mutex>
#include <set>
#include <thread>

#include "analysis/distance_matrix.hpp"
#include "analysis/feature_distance_matrix.hpp"
#include "core/error.hpp"
#include "signature/curve_signature.hpp"

using namespace lieshape;
using namespace lieshape::analysis;

namespace {

// A pair value that depends on i and j in a non-trivial, order-sensitive way.
double pair_value(int i, int j) { return std::sqrt(1.0 + i) * 0.37 + std::sin(0.3 * j + i) + 2.0; }

}  // namespace

TEST(DistanceMatrix, EvaluatesEachUpperPairOnceAndMirrors) {
  std::mutex m;
  std::multiset<std::pair<int, int>> calls;
  DistanceMatrixOptions o;
  o.threads = 2;
  const RowMatrix D = distance_matrix(7, [&](int i, int j) {
    std::lock_guard<std::mutex> lock(m);
    calls.insert({i, j});
    return pair_value(i, j);
  }, o);
  EXPECT_EQ(calls.size(), 21u);
  for (int i = 0; i < 7; ++i) {
    EXPECT_EQ(D(i, i), 0.0);
    for (int j = i + 1; j < 7; ++j) {
      EXPECT_EQ(calls.count({i, j}), 1u);
      EXPECT_EQ(D(i, j), pair_value(i, j));
      EXPECT_EQ(D(j, i), pair_value(i, j));
    }
  }
}

TEST(DistanceMatrix, IdenticalForEveryThreadCount) {
  DistanceMatrixOptions o;
  o.threads = 1;
  const RowMatrix ref = distance_matrix(23, pair_value, o);
  for (int t : {0, 2, 3, 8, 500}) {
    o.threads = t;
    const RowMatrix D = distance_matrix(23, pair_value, o);
    EXPECT_EQ(D, ref) << "threads " << t;
  }
}

TEST(DistanceMatrix, ProgressIsSerialisedAndComplete) {
  for (int t : {1, 3}) {
    std::vector<std::size_t> seen;
    std::atomic<int> inside{0};
    bool overlapped = false;
    DistanceMatrixOptions o;
    o.threads = t;
    o.progress = [&](std::size_t done, std::size_t total) {
      if (inside.fetch_add(1) != 0) overlapped = true;
      EXPECT_EQ(total, 45u);
      seen.push_back(done);
      inside.fetch_sub(1);
    };
    distance_matrix(10, pair_value, o);
    EXPECT_FALSE(overlapped);
    ASSERT_EQ(seen.size(), 45u);
    for (std::size_t k = 0; k < seen.size(); ++k) EXPECT_EQ(seen[k], k + 1);
  }
}

TEST(DistanceMatrix, CancellationStopsAndThrows) {
  for (int t : {1, 2}) {
    std::atomic<bool> cancel{false};
    std::atomic<int> evaluated{0};
    DistanceMatrixOptions o;
    o.threads = t;
    o.cancel = &cancel;
    o.progress = [&](std::size_t done, std::size_t) {
      if (done == 5) cancel = true;
    };
    EXPECT_THROW(distance_matrix(30, [&](int i, int j) {
      ++evaluated;
      return pair_value(i, j);
    }, o), Cancelled);
    // At most one further pair per worker can start after the flag is set.
    EXPECT_LE(evaluated.load(), 5 + t) << "threads " << t;
  }
  std::atomic<bool> already{true};
  DistanceMatrixOptions o;
  o.cancel = &already;
  int calls = 0;
  EXPECT_THROW(distance_matrix(4, [&](int, int) { return double(++calls); }, o), Cancelled);
  EXPECT_EQ(calls, 0);
}

TEST(DistanceMatrix, WorkerExceptionReachesTheCaller) {
  for (int t : {1, 2, 4}) {
    DistanceMatrixOptions o;
    o.threads = t;
    try {
      distance_matrix(12, [](int i, int j) -> double {
        if (i == 3 && j == 7) throw DimensionMismatch("pair 3-7 is broken");
        return pair_value(i, j);
      }, o);
      FAIL() << "no exception";
    } catch (const DimensionMismatch& e) {
      EXPECT_EQ(std::string(e.what()), "pair 3-7 is broken");
    }
  }
}

TEST(DistanceMatrix, RejectsBadValuesAndArguments) {
  for (double bad : {std::nan(""), -1.0, std::numeric_limits<double>::infinity()}) {
    try {
      distance_matrix(5, [bad](int i, int j) { return i == 1 && j == 4 ? bad : 1.0; });
      FAIL();
    } catch (const InvalidArgument& e) {
      EXPECT_NE(std::string(e.what()).find("(1, 4)"), std::string::npos) << e.what();
    }
  }
  DistanceMatrixOptions o;
  o.threads = -1;
  EXPECT_THROW(distance_matrix(3, pair_value, o), InvalidArgument);
  EXPECT_THROW(distance_matrix(-2, pair_value), InvalidArgument);
  EXPECT_THROW(distance_matrix(3, PairDistance{}), InvalidArgument);
  EXPECT_EQ(distance_matrix(0, pair_value).size(), 0);
  EXPECT_EQ(distance_matrix(1, pair_value), RowMatrix::Zero(1, 1));
}

TEST(DistanceMatrix, ThreadsAreAvailableNatively) { EXPECT_TRUE(distance_matrix_threads_available()); }

TEST(ValidateDistanceMatrix, NamesTheProblem) {
  RowMatrix D(3, 3);
  D << 0, 1, 2, 1, 0, 3, 2, 3, 0;
  EXPECT_NO_THROW(validate_distance_matrix(D, "D"));
  auto message = [](const RowMatrix& M) {
    try {
      validate_distance_matrix(M, "D");
    } catch (const InvalidArgument& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  RowMatrix M = D;
  M(0, 2) = 2.5;
  EXPECT_NE(message(M).find("not symmetric at (0, 2)"), std::string::npos) << message(M);
  M = D;
  M(1, 1) = 0.1;
  EXPECT_NE(message(M).find("diagonal"), std::string::npos);
  M = D;
  M(2, 0) = std::nan("");
  EXPECT_NE(message(M).find("(2, 0) is not finite"), std::string::npos) << message(M);
  EXPECT_NE(message(RowMatrix::Zero(2, 3)).find("not square"), std::string::npos);
  // Tiny relative asymmetry is tolerated.
  M = D;
  M(0, 1) = 1.0 + 1e-12;
  EXPECT_NO_THROW(validate_distance_matrix(M, "D"));
}

TEST(FeatureDistance, NormalizedEuclideanHandComputed) {
  // a/|a| = (0.6, 0.8), b/|b| = (0, 1): d = sqrt(0.36 + 0.04) = sqrt(0.4), (4.28).
  VectorXd a(2), b(2);
  a << 3, 4;
  b << 0, 2;
  EXPECT_NEAR(signature::normalized_signature_distance(a, b), std::sqrt(0.4), 1e-15);
  EXPECT_NEAR(signature::normalized_signature_distance(a, -a), 2.0, 1e-15);
  EXPECT_EQ(signature::normalized_signature_distance(a, 5.0 * a), 0.0);
}

TEST(FeatureDistance, MatrixEqualsPairwiseAndIsScaleInvariant) {
  std::vector<VectorXd> f;
  for (int i = 0; i < 9; ++i) {
    VectorXd v(5);
    for (int c = 0; c < 5; ++c) v[c] = std::cos(1.7 * i + 0.9 * c) + 0.1 * c;
    f.push_back(v);
  }
  DistanceMatrixOptions o;
  o.threads = 2;
  const RowMatrix D = normalized_feature_distance_matrix(f, o);
  std::vector<VectorXd> scaled = f;
  for (size_t i = 0; i < f.size(); ++i) scaled[i] *= 0.5 + static_cast<double>(i);
  const RowMatrix Ds = normalized_feature_distance_matrix(scaled);
  for (int i = 0; i < 9; ++i)
    for (int j = 0; j < 9; ++j) {
      EXPECT_NEAR(D(i, j), i == j ? 0.0 : signature::normalized_signature_distance(f[static_cast<size_t>(i)], f[static_cast<size_t>(j)]), 1e-15);
      EXPECT_NEAR(Ds(i, j), D(i, j), 1e-14);
      EXPECT_LE(D(i, j), 2.0);
    }
}

TEST(FeatureDistance, RejectsBadInput) {
  VectorXd a(2), z = VectorXd::Zero(2), c(3);
  a << 1, 2;
  c << 1, 2, 3;
  EXPECT_THROW(signature::normalized_signature_distance(a, c), DimensionMismatch);
  EXPECT_THROW(signature::normalized_signature_distance(a, z), InvalidArgument);
  EXPECT_THROW(normalized_feature_distance_matrix({a, c}), DimensionMismatch);
  VectorXd nan = a;
  nan[1] = std::nan("");
  try {
    normalized_feature_distance_matrix({a, a, nan});
    FAIL();
  } catch (const InvalidArgument& e) {
    EXPECT_NE(std::string(e.what()).find("feature vector 2"), std::string::npos) << e.what();
  }
}

TEST(FeatureDistance, MirrorInvariantMatrixTakesTheCloserOfEachObjectAndItsMirror) {
  // Objects 0..5 and their "mirrors": a fixed linear map (swap of the coordinate halves with a
  // sign, as the mirror acts on log-signature coordinates) applied to each vector.
  std::vector<VectorXd> f, m;
  for (int i = 0; i < 6; ++i) {
    VectorXd v(4);
    for (int c = 0; c < 4; ++c) v[c] = std::sin(1.3 * i + 0.7 * c) + 0.2;
    f.push_back(v);
    VectorXd w(4);
    w << v[2], -v[3], v[0], -v[1];
    m.push_back(w);
  }
  const RowMatrix D = mirror_invariant_feature_distance_matrix(f, m);
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j) {
      const auto a = static_cast<size_t>(i), b = static_cast<size_t>(j);
      const double want = i == j ? 0.0
                                 : std::min(signature::normalized_signature_distance(f[a], f[b]),
                                            signature::normalized_signature_distance(f[a], m[b]));
      EXPECT_NEAR(D(i, j), want, 1e-15) << i << " " << j;
    }
  // An object's mirror added as an object of its own is at distance 0 from it.
  std::vector<VectorXd> f2 = {f[0], m[0]}, m2 = {m[0], f[0]};
  EXPECT_NEAR(mirror_invariant_feature_distance_matrix(f2, m2)(0, 1), 0.0, 1e-15);
  EXPECT_GT(normalized_feature_distance_matrix(f2)(0, 1), 0.1);  // and not without the mirror
  EXPECT_THROW(mirror_invariant_feature_distance_matrix(f, {m[0]}), DimensionMismatch);
  VectorXd nan = m[1];
  nan[0] = std::nan("");
  try {
    mirror_invariant_feature_distance_matrix({f[0], f[1]}, {m[0], nan});
    FAIL();
  } catch (const InvalidArgument& e) {
    EXPECT_NE(std::string(e.what()).find("feature vector 3"), std::string::npos) << e.what();
  }
}
