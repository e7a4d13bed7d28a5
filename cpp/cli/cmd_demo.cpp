// `lieshape demo`: the thesis's synthetic SO(3)^3 curve c^eq_(1,2,3) (3.31, 3.32, 3.41) against
// itself reparameterised by a seeded random diffeomorphism phi (3.34-3.40), c^phi = c^eq o phi
// (3.42); aligns c^eq to c^phi with the DP and reports how well phi is recovered. Needs no input files.
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <memory>

#include "cli/alignment_options.hpp"
#include "cli/command_registry.hpp"
#include "cli/flag_checks.hpp"
#include "core/error.hpp"
#include "synthetic/synthetic_curves.hpp"

namespace {

using namespace lieshape;

struct DemoArgs {
  int samples = 100;
  std::int64_t seed = 1;
  cli::AlignmentFlags flags;
};

const cli::RegisterCommand reg([](CLI::App& app) {
  auto args = std::make_shared<DemoArgs>();
  CLI::App* cmd = app.add_subcommand("demo", "align built-in synthetic curves (no input needed)");
  cmd->add_option("--samples", args->samples, "samples per curve")->check(cli::at_least(2))->capture_default_str();
  cmd->add_option("--seed", args->seed, "seed of the random diffeomorphism phi (>= 0)")
      ->check(cli::at_least(0, INT64_MAX))
      ->capture_default_str();
  args->flags.add_to(*cmd, false);
  cmd->callback([args] {
    const lie::ProductGroup g{lie::GroupKind::SO3, 3};
    synthetic::SyntheticCurveOptions curve;
    curve.samples = args->samples;
    const auto phi = synthetic::SineDiffeomorphism::random(static_cast<std::uint64_t>(args->seed));
    const curve::DiscreteCurve c = synthetic::synthetic_curve(g, 1, curve);
    const curve::DiscreteCurve cw = synthetic::synthetic_curve(g, 1, phi, curve);
    // Aligning c to c o phi recovers phi (align_dp reparameterises its second curve).
    const align::Alignment a = align::align_dp(cw, c, args->flags.options());
    double max_err = 0.0, mean_err = 0.0;
    for (Eigen::Index k = 0; k < a.grid.size(); ++k) {
      const double e = std::abs(a.phi[k] - phi(a.grid[k]));
      max_err = std::max(max_err, e);
      mean_err += e / static_cast<double>(a.grid.size());
    }
    std::printf("lieshape demo: the synthetic curve c_(1,2,3) in %s (thesis 3.3.3, %d samples) against\n"
                "itself reparameterised by a random diffeomorphism phi (3.34-3.40, seed %lld), DP depth %d\n",
                g.name().c_str(), args->samples, static_cast<long long>(args->seed), args->flags.depth);
    std::printf("  d_P*  before alignment : %.6f\n", a.unaligned_distance);
    std::printf("  d_S*  after alignment  : %.6f\n", a.distance);
    std::printf("  |phi_hat - phi|  mean %.4f  max %.4f\n", mean_err, max_err);
  });
});

}  // namespace
