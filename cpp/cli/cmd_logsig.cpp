// `lieshape logsig --level L --in path.csv` and `lieshape sig --level L --in path.csv`: the
// log-signature (Lyndon basis) / signature (without the leading 1) of the piecewise-linear path
// through the CSV's rows, one value per line in iisignature's order, printed with %.17g.
#include <cstdio>
#include <memory>
#include <string>

#include "cli/command_registry.hpp"
#include "cli/file_io.hpp"
#include "cli/flag_checks.hpp"
#include "core/error.hpp"
#include "io/csv_reader.hpp"
#include "signature/log_signature.hpp"
#include "signature/lyndon_basis.hpp"
#include "signature/path_signature.hpp"

namespace {

using namespace lieshape;

struct SignatureArgs {
  int level = 3;
  std::string in, out = "-";
  bool labels = false;
};

std::string render(const VectorXd& values, const std::vector<std::string>* labels) {
  std::string text;
  text.reserve(static_cast<size_t>(values.size()) * 24);
  char buf[64];
  for (Eigen::Index i = 0; i < values.size(); ++i) {
    if (labels) text += (*labels)[static_cast<size_t>(i)] + "\t";
    std::snprintf(buf, sizeof buf, "%.17g\n", values[i]);
    text += buf;
  }
  return text;
}

void add_signature_command(CLI::App& app, bool log) {
  auto args = std::make_shared<SignatureArgs>();
  CLI::App* cmd = app.add_subcommand(
      log ? "logsig" : "sig",
      log ? "log-signature (Lyndon basis, iisignature order) of the piecewise-linear path in a CSV"
          : "signature (without the leading 1, iisignature order) of the piecewise-linear path in a CSV");
  cmd->add_option("--level", args->level, "truncation level L >= 1")->check(cli::at_least(1))->capture_default_str();
  cmd->add_option("--in", args->in, "CSV file, one point per row (d columns)")->required();
  cmd->add_option("--out", args->out, "output file ('-' = stdout)")->capture_default_str();
  if (log)
    cmd->add_flag("--labels", args->labels,
                  "prefix each value with its Lyndon bracket and a tab (iisignature's, e.g. [1,[1,2]]; from 10 "
                  "dimensions on the letters are numbers, [1,10], where iisignature writes ?)");
  cmd->callback([args, log] {
    cli::check_output_path(args->out);
    const RowMatrix path = io::read_numeric_csv(cli::read_file(args->in), args->in).values;
    if (path.rows() == 0 || path.cols() == 0)
      throw ParseError(args->in, 0, "rows", "the file has no points (expected one point per row, its d coordinates "
                                            "comma-separated)");
    if (log) {
      const VectorXd ls = signature::log_signature(path, args->level);
      std::vector<std::string> labels;
      if (args->labels)
        labels = signature::LyndonBasis::cached(static_cast<int>(path.cols()), args->level)
                     ->labels(path.cols() < 10 ? signature::LetterStyle::IISignature : signature::LetterStyle::Numbers);
      cli::write_file(args->out, render(ls, args->labels ? &labels : nullptr));
    } else {
      cli::write_file(args->out, render(signature::path_signature(path, args->level).without_unit(), nullptr));
    }
  });
}

const cli::RegisterCommand reg_logsig([](CLI::App& app) { add_signature_command(app, true); });
const cli::RegisterCommand reg_sig([](CLI::App& app) { add_signature_command(app, false); });

}  // namespace
