// `lieshape align A.csv B.csv [--preset default|thesis] [flags]`: elastic DP alignment of two curves
// stored as CSV (io/curve_csv.hpp), with the DP options of a motion-study preset (the curves are
// used as they are: the preset's choice of joints and unit length applies to clips, not to CSVs).
#include <memory>
#include <optional>

#include "cli/alignment_options.hpp"
#include "cli/alignment_report.hpp"
#include "cli/command_registry.hpp"
#include "cli/file_io.hpp"
#include "cli/study_flag_checks.hpp"
#include "core/error_context.hpp"
#include "io/curve_csv.hpp"
#include "study/motion_study.hpp"
#include "cli/flag_checks.hpp"

namespace {

struct AlignArgs {
  std::string a, b, group = "so3", format = "text", out = "-", preset = "default";
  lieshape::cli::AlignmentFlags flags;
};

const lieshape::cli::RegisterCommand reg([](CLI::App& app) {
  auto args = std::make_shared<AlignArgs>();
  CLI::App* cmd = app.add_subcommand("align", "align curve B to curve A (SRVT + DP) and print d_S* and phi");
  cmd->add_option("A", args->a, "first curve (CSV: s, then per factor R row-major [, t])")->required();
  cmd->add_option("B", args->b, "second curve")->required();
  cmd->add_option("--group", args->group, "so3 or se3 (default: what the files' first line says, else so3)")
      ->check(lieshape::cli::name_check("--group", [](const std::string& v) { (void)lieshape::lie::parse_group_kind(v); }));
  cmd->add_option("--format", args->format, "text or json")->check(lieshape::cli::one_of({"text", "json"}))->capture_default_str();
  cmd->add_option("--out", args->out, "output file ('-' = stdout)")->capture_default_str();
  cmd->add_option("--preset", args->preset,
                  "DP options of a motion-study preset, as in `distances`: default or thesis; the flags below override it")
      ->check(lieshape::cli::preset_check())
      ->capture_default_str();
  args->flags.add_to(*cmd, true);
  cmd->callback([args, cmd] {
    using namespace lieshape;
    cli::check_output_path(args->out);
    align::AlignmentOptions options = study::preset(args->preset, study::Method::Dp).dp;
    args->flags.override_given(*cmd, options);
    // --group when given, else each file's first line (write_curve_csv names the group), else so3.
    const std::optional<lie::GroupKind> given =
        cmd->get_option("--group")->count() > 0 ? std::optional(lie::parse_group_kind(args->group)) : std::nullopt;
    const auto read = [&](const std::string& file) {
      const std::string text = cli::read_file(file);
      return io::read_curve_csv(text, file, io::curve_csv_kind(text, file, given));
    };
    const auto c1 = read(args->a);
    const auto c2 = read(args->b);
    const auto describe = [](const std::string& file, const curve::DiscreteCurve& c) {
      return escape(file, 200) + " (" + c.group().name() + ", " + std::to_string(c.size()) + " samples)";
    };
    const align::Alignment result =
        with_context("aligning " + describe(args->b, c2) + " to " + describe(args->a, c1),
                     [&] { return align::align_dp(c1, c2, options); });
    cli::write_file(args->out, cli::render_alignment(result, args->format));
  });
});

}  // namespace
