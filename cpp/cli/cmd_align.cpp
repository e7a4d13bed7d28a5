// `lieshape align A.csv B.csv`: elastic DP alignment of two curves stored as CSV (io/curve_csv.hpp).
#include <memory>

#include "cli/alignment_options.hpp"
#include "cli/alignment_report.hpp"
#include "cli/command_registry.hpp"
#include "io/curve_csv.hpp"

namespace {

struct AlignArgs {
  std::string a, b, group = "so3", format = "text", out = "-";
  lieshape::cli::AlignmentFlags flags;
};

const lieshape::cli::RegisterCommand reg([](CLI::App& app) {
  auto args = std::make_shared<AlignArgs>();
  CLI::App* cmd = app.add_subcommand("align", "align curve B to curve A (SRVT + DP) and print d_S* and phi");
  cmd->add_option("A", args->a, "first curve (CSV: s, then per factor R row-major [, t])")->required();
  cmd->add_option("B", args->b, "second curve")->required();
  cmd->add_option("--group", args->group, "so3 or se3")->capture_default_str();
  cmd->add_option("--format", args->format, "text or json")->capture_default_str();
  cmd->add_option("--out", args->out, "output file ('-' = stdout)")->capture_default_str();
  args->flags.add_to(*cmd);
  cmd->callback([args] {
    using namespace lieshape;
    const lie::GroupKind kind = lie::parse_group_kind(args->group);
    const auto c1 = io::read_curve_csv(cli::read_file(args->a), args->a, kind);
    const auto c2 = io::read_curve_csv(cli::read_file(args->b), args->b, kind);
    const align::Alignment result = align::align_dp(c1, c2, args->flags.options());
    cli::write_file(args->out, cli::render_alignment(result, args->format));
  });
});

}  // namespace
