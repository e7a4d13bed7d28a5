// `lieshape demo`: aligns a built-in synthetic curve in SO(3)^3 with a known reparameterisation of
// itself and reports how well the DP recovers the warp. Needs no input files.
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>

#include "cli/alignment_options.hpp"
#include "cli/command_registry.hpp"
#include "curve/discrete_curve.hpp"

namespace {

using namespace lieshape;

// c(t) = exp(t a_i) exp(sin(2 pi t) b_i) per factor: a smooth closed-form curve.
lie::ProductElement sample(const lie::ProductGroup& g, double t) {
  lie::ProductElement p(g);
  for (int i = 0; i < g.factors; ++i) {
    const lie::Vector3 a(1.0 + i, -0.5 * i, 2.0), b(0.3, 0.8 - 0.2 * i, -0.4 * i);
    p.rotation(i) = lie::so3_exp(t * a) * lie::so3_exp(std::sin(2.0 * M_PI * t) * b);
  }
  return p;
}

struct DemoArgs {
  int samples = 100;
  cli::AlignmentFlags flags;
};

const cli::RegisterCommand reg([](CLI::App& app) {
  auto args = std::make_shared<DemoArgs>();
  CLI::App* cmd = app.add_subcommand("demo", "align built-in synthetic curves (no input needed)");
  cmd->add_option("--samples", args->samples, "samples per curve")->capture_default_str();
  args->flags.add_to(*cmd);
  cmd->callback([args] {
    const lie::ProductGroup g{lie::GroupKind::SO3, 3};
    const VectorXd grid = curve::uniform_grid(args->samples);
    auto warp = [](double t) { return t + 0.9 * std::sin(2.0 * M_PI * t) / (2.0 * M_PI); };
    std::vector<lie::ProductElement> plain, warped;
    for (Eigen::Index k = 0; k < grid.size(); ++k) {
      plain.push_back(sample(g, grid[k]));
      warped.push_back(sample(g, warp(grid[k])));
    }
    const curve::DiscreteCurve c(g, grid, plain), cw(g, grid, warped);
    // Aligning c to c o warp recovers phi = warp.
    const align::Alignment a = align::align_dp(cw, c, args->flags.options());
    double max_err = 0.0, mean_err = 0.0;
    for (Eigen::Index k = 0; k < grid.size(); ++k) {
      const double e = std::abs(a.phi[k] - warp(grid[k]));
      max_err = std::max(max_err, e);
      mean_err += e / grid.size();
    }
    std::printf("lieshape demo: a curve in %s (%d samples) against itself reparameterised by\n"
                "phi(t) = t + 0.9 sin(2 pi t) / (2 pi), DP depth %d\n",
                g.name().c_str(), args->samples, args->flags.depth);
    std::printf("  d_P*  before alignment : %.6f\n", a.unaligned_distance);
    std::printf("  d_S*  after alignment  : %.6f\n", a.distance);
    std::printf("  |phi_hat - phi|  mean %.4f  max %.4f\n", mean_err, max_err);
  });
});

}  // namespace
