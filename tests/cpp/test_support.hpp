#pragma once
// Helpers shared by the GoogleTest suites: seeded random group elements and curves, and access
// to ../shared (skip when absent, fail when LIESHAPE_REQUIRE_DATA=1).
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <random>
#include <string>
#include <vector>

#include "curve/discrete_curve.hpp"
#include "lie/product_group.hpp"

namespace lieshape::testutil {

inline lie::Vector3 random_vector3(std::mt19937_64& rng, double scale = 1.0) {
  std::normal_distribution<double> n(0.0, scale);
  return {n(rng), n(rng), n(rng)};
}

inline Eigen::VectorXd random_tangent(std::mt19937_64& rng, const lie::ProductGroup& g, double scale = 1.0) {
  std::normal_distribution<double> n(0.0, scale);
  Eigen::VectorXd xi(g.dim());
  for (Eigen::Index i = 0; i < xi.size(); ++i) xi[i] = n(rng);
  return xi;
}

inline lie::ProductElement random_element(std::mt19937_64& rng, const lie::ProductGroup& g) {
  return lie::ProductElement::exp(g, random_tangent(rng, g, 1.0));
}

/// A smooth-ish random curve: c_{k+1} = exp(h * xi_k) c_k with xi_k a slowly varying random
/// velocity, started at a random element.
inline curve::DiscreteCurve random_curve(std::mt19937_64& rng, const lie::ProductGroup& g, int samples,
                                         const Eigen::VectorXd* grid_in = nullptr, double speed = 3.0) {
  const Eigen::VectorXd grid = grid_in ? *grid_in : curve::uniform_grid(samples);
  std::vector<lie::ProductElement> pts{random_element(rng, g)};
  Eigen::VectorXd xi = random_tangent(rng, g, speed);
  for (Eigen::Index k = 0; k + 1 < grid.size(); ++k) {
    xi = 0.8 * xi + 0.6 * random_tangent(rng, g, speed);
    pts.push_back(lie::ProductElement::exp(g, (grid[k + 1] - grid[k]) * xi) * pts.back());
  }
  return curve::DiscreteCurve(g, grid, std::move(pts));
}

/// A strictly increasing random grid from 0 to 1 with `samples` points.
inline Eigen::VectorXd random_grid(std::mt19937_64& rng, int samples) {
  std::uniform_real_distribution<double> u(0.5, 1.5);
  Eigen::VectorXd g(samples);
  g[0] = 0.0;
  for (int k = 1; k < samples; ++k) g[k] = g[k - 1] + u(rng);
  g /= g[samples - 1];
  g[samples - 1] = 1.0;
  return g;
}

inline bool data_required() {
  const char* v = std::getenv("LIESHAPE_REQUIRE_DATA");
  return v && std::string(v) == "1";
}

/// Path of a file under ../shared, or "" (after GTEST_SKIP or FAIL) when it is absent.
/// Use as: const auto p = shared_file("reference/x.csv"); if (p.empty()) return;
#define LIESHAPE_SHARED_FILE(var, relative)                                                   \
  const std::string var = std::string(LIESHAPE_SHARED_DIR) + "/" + (relative);               \
  if (!std::filesystem::exists(var)) {                                                        \
    if (::lieshape::testutil::data_required()) {                                               \
      FAIL() << "required data file missing (LIESHAPE_REQUIRE_DATA=1): " << var;              \
    } else {                                                                                  \
      GTEST_SKIP() << "data file not found, skipping: " << var;                               \
    }                                                                                         \
  }

}  // namespace lieshape::testutil
